//! Ctrl-C on Windows: a console control handler (`SetConsoleCtrlHandler`), in
//! place of signal-hook, for `grasp-runner run`'s recording ([`crate::record`]) and
//! `grasp-runner hil`.
//!
//! Why not signal-hook: its first registration of a signal asks the C runtime for
//! the current handler with `signal(sig, SIG_GET)`. wine's msvcrt.dll does not know
//! `SIG_GET` (2) and installs it as the handler (`signal(SIGINT, SIG_GET)` returns
//! 0, the next `signal(SIGINT, h)` returns 2), so signal-hook keeps 2 as the
//! previous handler and calls it after its own actions: the first Ctrl-C ends in a
//! page fault at address 2.
//!
//! Windows runs a console control handler in a thread of its own, started for the
//! event, so the actions may lock, allocate and exit. Ctrl-C and Ctrl-Break count
//! as SIGINT: the first calls every registered action; a later one, while an action
//! is registered, ends the process at once with status 130 (as the second signal
//! does on Linux). With no action registered the event goes on to Windows' default
//! (the process ends). Closing the console, logoff and shutdown are not handled
//! (Windows has no SIGTERM; the process ends).

use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use windows_sys::Win32::System::Console::{CTRL_BREAK_EVENT, CTRL_C_EVENT, SetConsoleCtrlHandler};

/// The C runtime's number of SIGINT, which the actions report (status 128 + 2).
pub const SIGINT: i32 = 2;

type Action = Box<dyn Fn() + Send>;

struct State {
    installed: bool,
    next_id: u64,
    actions: Vec<(u64, Action)>,
}

static STATE: Mutex<State> = Mutex::new(State {
    installed: false,
    next_id: 0,
    actions: Vec::new(),
});
/// Ctrl-C / Ctrl-Break events seen while an action was registered.
static EVENTS: AtomicU64 = AtomicU64::new(0);

extern "system" fn handler(ctrl: u32) -> windows_sys::core::BOOL {
    if ctrl != CTRL_C_EVENT && ctrl != CTRL_BREAK_EVENT {
        return 0;
    }
    let Ok(state) = STATE.lock() else { return 0 };
    if state.actions.is_empty() {
        return 0;
    }
    if EVENTS.fetch_add(1, Ordering::SeqCst) > 0 {
        std::process::exit(130);
    }
    for (_, action) in &state.actions {
        action();
    }
    1
}

/// A registered action; dropping it removes the action.
#[derive(Debug)]
pub struct Registration {
    id: u64,
}

impl Drop for Registration {
    fn drop(&mut self) {
        if let Ok(mut state) = STATE.lock() {
            state.actions.retain(|(id, _)| *id != self.id);
        }
    }
}

/// From here on (until the [`Registration`] is dropped) the first Ctrl-C calls
/// `action`, a second one ends the process with status 130.
pub fn on_ctrl_c(action: impl Fn() + Send + 'static) -> std::io::Result<Registration> {
    let mut state = STATE
        .lock()
        .map_err(|_| std::io::Error::other("the Ctrl-C handler's state is poisoned"))?;
    if !state.installed {
        // SAFETY: a handler of the required signature, alive as long as the process.
        if unsafe { SetConsoleCtrlHandler(Some(handler), 1) } == 0 {
            return Err(std::io::Error::last_os_error());
        }
        state.installed = true;
    }
    let id = state.next_id;
    state.next_id += 1;
    state.actions.push((id, Box::new(action)));
    Ok(Registration { id })
}
