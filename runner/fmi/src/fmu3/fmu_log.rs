//! The FMUs' log messages, kept so that an error carries the FMU's reason.
//!
//! The `fmi` crate passes every `fmi3LogMessageCallback` message to the `log`
//! crate (target = category, module path `fmu`), without the instance. An FMU
//! calls back on the thread that made the call, so a thread-local buffer of the
//! last messages of Warning level or worse, drained when a call fails, holds the
//! failing call's reason even with several runs on parallel threads.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;

/// Messages kept per thread (the oldest are dropped).
const KEPT: usize = 16;

thread_local! {
    static MESSAGES: RefCell<VecDeque<(log::Level, String)>> =
        const { RefCell::new(VecDeque::new()) };
    /// Whether `MESSAGES` may hold a message (a flag without a destructor: the
    /// check after every successful call is a plain thread-local read).
    static HELD: Cell<bool> = const { Cell::new(false) };
}

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, m: &log::Metadata<'_>) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record<'_>) {
        if r.module_path() != Some("fmu") || r.level() > log::Level::Warn {
            return;
        }
        let text = r.args().to_string();
        MESSAGES.with(|m| {
            if let Ok(mut m) = m.try_borrow_mut() {
                if m.len() == KEPT {
                    m.pop_front();
                }
                m.push_back((r.level(), text));
                HELD.with(|h| h.set(true));
            }
        });
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

/// Installs the capture as the process's logger (once; if another logger is
/// already installed, errors carry no reason).
pub fn install() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&CAPTURE).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
    });
}

/// The messages logged on this thread since the last call, errors first
/// (warnings only if there was no error), joined with `; `; clears them.
pub fn take_reason() -> String {
    HELD.with(|h| h.set(false));
    MESSAGES.with(|m| {
        let Ok(mut m) = m.try_borrow_mut() else {
            return String::new();
        };
        let all: Vec<(log::Level, String)> = m.drain(..).collect();
        let errors: Vec<&str> = all
            .iter()
            .filter(|(l, _)| *l == log::Level::Error)
            .map(|(_, s)| s.as_str())
            .collect();
        if errors.is_empty() {
            all.iter()
                .map(|(_, s)| s.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        } else {
            errors.join("; ")
        }
    })
}

/// Forgets this thread's messages (after a call that succeeded).
#[inline]
pub fn clear() {
    if !HELD.with(Cell::get) {
        return;
    }
    HELD.with(|h| h.set(false));
    MESSAGES.with(|m| {
        if let Ok(mut m) = m.try_borrow_mut()
            && !m.is_empty()
        {
            m.clear();
        }
    });
}
