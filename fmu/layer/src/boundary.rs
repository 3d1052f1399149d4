//! The C boundary, written once for both front ends: the handle check, panic
//! containment, the checks of array and C-string arguments, and the FMU-state
//! registry with the bodies of the six FMU-state functions
//! (`fmi3GetFMUState` ... `fmi3DeserializeFMUState`, `fmi2GetFMUstate` ...
//! `fmi2DeSerializeFMUstate`).
//!
//! A front end's instance implements `Handle` (its magic number, its table,
//! its logger, what a panic does to it) and `Stateful` (what a saved state
//! is, how it is taken, restored, encoded and decoded); its entry points are
//! then `with_instance` around a few lines.
//!
//! # Safety
//! The functions taking raw pointers are `unsafe`: the caller (the importer)
//! passes C pointers that must be valid for the lengths it states, as the FMI
//! standards require. NULL arrays with a non-zero length, misaligned arrays,
//! NULL instances and instances of another FMU are detected and refused.

use std::any::Any;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::abi::{fmi3OK, fmi3Status};
use crate::error::Res;
use crate::logger::Logger;

/// The message of a panic payload.
pub(crate) fn panic_message(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".into()
    }
}

/// An instance of a front end as the C boundary sees it. `#[repr(C)]` with the
/// magic number as its first field (a `u64`).
pub(crate) trait Handle: Sized {
    /// The magic number at the start of every instance of this front end.
    const MAGIC: u64;
    /// The table every instance of this FMU points to (`None`: the table is
    /// invalid, there are no instances).
    fn own_table() -> Option<*const ()>;
    /// The table this instance points to.
    fn table(&self) -> *const ();
    /// The instance's logger.
    fn logger(&self) -> &Logger;
    /// The instance's logger, to switch categories.
    fn logger_mut(&mut self) -> &mut Logger;
    /// A panic inside a call: the instance goes to its error state.
    fn panicked(&mut self);
    /// Clears the magic number (the instance is being freed: a stale handle
    /// is then refused).
    fn invalidate(&mut self);
}

/// The instance behind a handle, if it is one of this front end and FMU.
///
/// # Safety
/// `p` must be null or a pointer returned by this front end's instantiate
/// function and not yet freed.
pub(crate) unsafe fn check_instance<H: Handle>(p: *mut c_void) -> Option<*mut H> {
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<H>()) {
        return None;
    }
    let own = H::own_table()?;
    // SAFETY: per the contract p points to a live H, whose first field is the
    // u64 magic (repr(C)); magic and table pointer guard against handles of
    // other front ends and other FMUs.
    unsafe {
        if p.cast::<u64>().read() != H::MAGIC || !std::ptr::eq((*p.cast::<H>()).table(), own) {
            return None;
        }
    }
    Some(p.cast::<H>())
}

/// Runs `f` on the instance behind `p`; `refused` for a handle that is not
/// one. A panic inside `f` is caught: logged, the instance put into its error
/// state ([`Handle::panicked`]), and `refused` returned.
///
/// # Safety
/// As [`check_instance`]; no concurrent calls on one instance (FMI 3.0 2.1.7,
/// FMI 2.0 2.1.5).
pub(crate) unsafe fn with_instance<H: Handle, S>(
    p: *mut c_void,
    func: &'static str,
    refused: S,
    f: impl FnOnce(&mut H) -> S,
) -> S {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { check_instance::<H>(p) }) else {
        return refused;
    };
    // SAFETY: checked above.
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *p }))) {
        Ok(s) => s,
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the closure that panicked no longer borrows it.
                let inst = unsafe { &mut *p };
                inst.panicked();
                inst.logger()
                    .error(&format!("{func}: panic inside the FMU: {msg}"));
            }));
            refused
        }
    }
}

/// Frees an instance made by `Box::into_raw`, with every FMU state it handed
/// out; catches a panic of the drop. A handle that is not one is ignored.
///
/// # Safety
/// As [`check_instance`]; the handle is not used after.
pub(crate) unsafe fn free_instance<H: Handle>(p: *mut c_void, func: &str) {
    // SAFETY: forwarded.
    let Some(p) = (unsafe { check_instance::<H>(p) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: p came from Box::into_raw in instantiate and is live.
        let mut b = unsafe { Box::from_raw(p) };
        b.invalidate();
        b.logger().event(func);
        drop(b);
    }));
    crate::unload::release_instance();
}

/// An input array.
///
/// # Safety
/// `p` must be valid for `n` reads when non-null.
pub(crate) unsafe fn input<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p, n, what)?;
    // SAFETY: non-null, aligned, and valid for n elements per the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array.
///
/// # Safety
/// `p` must be valid for `n` writes when non-null.
pub(crate) unsafe fn output<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p, n, what)?;
    // SAFETY: non-null, aligned, and valid for n elements per the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A non-empty C array: not NULL, aligned, of a length that fits the address
/// space.
fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<(), String> {
    if p.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    if !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(format!("{what} is misaligned"));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("{what}: length {n} is too large"));
    }
    Ok(())
}

/// A NUL-terminated UTF-8 C string.
///
/// # Safety
/// `p` null or NUL-terminated.
pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Result<&'a str, String> {
    if p.is_null() {
        return Err("NULL".into());
    }
    // SAFETY: non-null and NUL-terminated per the contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|e| format!("not UTF-8: {e}"))
}

/// An array of C strings, copied (`fmi3SetDebugLogging`'s categories).
///
/// # Safety
/// As [`input`], each pointer as [`c_str`].
pub(crate) unsafe fn c_strs(
    p: *const *const c_char,
    n: usize,
    what: &str,
) -> Result<Vec<String>, String> {
    // SAFETY: forwarded.
    let ptrs = unsafe { input(p, n, what)? };
    let mut owned = Vec::with_capacity(n);
    for &c in ptrs {
        // SAFETY: forwarded.
        owned.push(
            unsafe { c_str(c) }
                .map_err(|e| format!("category: {e}"))?
                .to_string(),
        );
    }
    Ok(owned)
}

/// `fmi3SetDebugLogging` / `fmi2SetDebugLogging`: the categories copied and
/// checked, then switched; `fmi3Error` without a log line in the fatal state.
///
/// # Safety
/// As [`c_strs`].
pub(crate) unsafe fn set_debug_logging<H: Handle>(
    i: &mut H,
    func: &str,
    fatal: bool,
    on: bool,
    (n, categories): (usize, *const *const c_char),
) -> fmi3Status {
    if fatal {
        return crate::abi::fmi3Error;
    }
    // SAFETY: forwarded.
    let names = unsafe { c_strs(categories, n, "categories") };
    match names.and_then(|names| i.logger_mut().set_debug_logging(on, &names)) {
        Ok(()) => fmi3OK,
        Err(e) => crate::error::LayerError::error(func, e).report(i.logger()),
    }
}

/// Writes through an out-pointer, ignoring NULL.
///
/// # Safety
/// `p` must be null or valid for one write.
pub(crate) unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-null and valid per the contract.
        unsafe { p.write(v) };
    }
}

/// The FMU states an instance handed out and has not freed: boxed, known by
/// their address (an importer's handle that is not in the list is refused).
/// Dropping the registry (with its instance) frees them all.
#[derive(Debug)]
pub(crate) struct Registry<T> {
    states: Vec<*mut T>,
}

impl<T> Default for Registry<T> {
    fn default() -> Self {
        Registry { states: Vec::new() }
    }
}

impl<T> Registry<T> {
    /// The state behind a handle, if it is one of these.
    fn find(&self, p: *mut c_void) -> Option<*mut T> {
        let p = p.cast::<T>();
        self.states.iter().copied().find(|s| std::ptr::eq(*s, p))
    }

    /// A new state; its handle.
    fn add(&mut self, s: T) -> *mut c_void {
        let p = Box::into_raw(Box::new(s));
        self.states.push(p);
        p.cast()
    }

    /// Frees a state of the registry.
    fn remove(&mut self, p: *mut T) {
        self.states.retain(|s| !std::ptr::eq(*s, p));
        // SAFETY: every registered state came from Box::into_raw, once.
        drop(unsafe { Box::from_raw(p) });
    }
}

impl<T> Drop for Registry<T> {
    fn drop(&mut self) {
        for s in self.states.drain(..) {
            // SAFETY: every registered state came from Box::into_raw, once.
            drop(unsafe { Box::from_raw(s) });
        }
    }
}

/// A front end's instance with FMU states: what a state is and how it is
/// taken, restored, encoded and decoded. The FMU-state functions below are
/// written once over it.
pub(crate) trait Stateful: Handle {
    /// A saved state.
    type Saved;
    /// The standard's spelling of the argument (`FMUState`, `FMUstate`).
    const STATE: &'static str;
    /// Whether de-serialising into a `*FMUState` that is a state of this
    /// instance overwrites it (FMI 3.0) or always makes a new one (FMI 2.0).
    const DESERIALIZE_OVERWRITES: bool;
    /// What the size a serialisation needs is called in a refusal.
    const SIZE_NAME: &'static str;
    /// How a refusal of serialised bytes begins.
    const REFUSED: &'static str;
    /// The instance's states.
    fn registry(&mut self) -> &mut Registry<Self::Saved>;
    /// The instance's states.
    fn registry_ref(&self) -> &Registry<Self::Saved>;
    /// The instance as a state (checks that `func` is allowed now).
    fn save(&self, func: &str) -> Res<Self::Saved>;
    /// Restores a state (checks that `func` is allowed now, applies a failure).
    fn load(&mut self, func: &str, s: &Self::Saved) -> Res;
    /// The serialised bytes of a state.
    fn encoded<'a>(&self, s: &'a Self::Saved) -> Result<&'a [u8], String>;
    /// A state from serialised bytes, checked.
    fn decode(&self, bytes: &[u8]) -> Result<Self::Saved, String>;

    /// Logs the error of `func` and returns `fmi3Error` (`fmi2Error`).
    fn refuse(&self, func: &str, msg: impl std::fmt::Display) -> fmi3Status {
        crate::error::LayerError::error(func, msg).report(self.logger())
    }
}

/// A new state into `*slot`, or overwrites `*slot` if it is a state of `i`.
///
/// # Safety
/// `slot` null or valid for a read and a write.
unsafe fn store<I: Stateful>(
    i: &mut I,
    func: &str,
    slot: *mut *mut c_void,
    s: I::Saved,
) -> fmi3Status {
    // SAFETY: checked non-null by the callers; valid per the contract.
    let cur = unsafe { *slot };
    if !cur.is_null() {
        return match i.registry_ref().find(cur) {
            // SAFETY: a live state of the registry.
            Some(p) => unsafe {
                *p = s;
                fmi3OK
            },
            None => i.refuse(
                func,
                format!("*{} is not NULL and not a state of this instance", I::STATE),
            ),
        };
    }
    let p = i.registry().add(s);
    // SAFETY: as above.
    unsafe { *slot = p };
    fmi3OK
}

/// `fmi3GetFMUState` / `fmi2GetFMUstate`: a new state, or overwrites `*slot` if
/// it is one of this instance's.
///
/// # Safety
/// `slot` null or valid for a read and a write.
pub(crate) unsafe fn get_state<I: Stateful>(
    i: &mut I,
    func: &str,
    slot: *mut *mut c_void,
) -> fmi3Status {
    let s = match i.save(func) {
        Ok(s) => s,
        Err(e) => return e.report(i.logger()),
    };
    if slot.is_null() {
        return i.refuse(func, format!("{} is NULL", I::STATE));
    }
    // SAFETY: forwarded.
    unsafe { store(i, func, slot, s) }
}

/// `fmi3SetFMUState` / `fmi2SetFMUstate`.
///
/// # Safety
/// `state` any pointer (only a registered one is used).
pub(crate) unsafe fn set_state<I: Stateful>(i: &mut I, func: &str, state: *mut c_void) -> fmi3Status
where
    I::Saved: Clone,
{
    let Some(p) = i.registry_ref().find(state) else {
        return i.refuse(
            func,
            format!("{} is NULL or not a state of this instance", I::STATE),
        );
    };
    // SAFETY: a live state of the registry; cloned, so that restoring cannot
    // alias it.
    let s = unsafe { (*p).clone() };
    match i.load(func, &s) {
        Ok(()) => fmi3OK,
        Err(e) => e.report(i.logger()),
    }
}

/// `fmi3FreeFMUState` / `fmi2FreeFMUstate`: frees `*slot` and sets it to NULL;
/// `*slot == NULL` is ignored.
///
/// # Safety
/// `slot` null or valid for a read and a write.
pub(crate) unsafe fn free_state<I: Stateful>(
    i: &mut I,
    func: &str,
    slot: *mut *mut c_void,
) -> fmi3Status {
    if slot.is_null() {
        return i.refuse(func, format!("{} is NULL", I::STATE));
    }
    // SAFETY: non-null, valid per the contract.
    let cur = unsafe { *slot };
    if cur.is_null() {
        return fmi3OK;
    }
    let Some(p) = i.registry_ref().find(cur) else {
        return i.refuse(
            func,
            format!("*{} is not a state of this instance", I::STATE),
        );
    };
    i.registry().remove(p);
    // SAFETY: as above.
    unsafe { *slot = std::ptr::null_mut() };
    fmi3OK
}

/// The serialised bytes of a registered state, or the refusal's status.
fn registered_bytes<'a, I: Stateful>(
    i: &'a I,
    func: &str,
    state: *mut c_void,
) -> Result<&'a [u8], fmi3Status> {
    let Some(p) = i.registry_ref().find(state) else {
        return Err(i.refuse(
            func,
            format!("{} is NULL or not a state of this instance", I::STATE),
        ));
    };
    // SAFETY: a live state of the registry, not freed while `i` is borrowed.
    let s = unsafe { &*p };
    i.encoded(s).map_err(|e| i.refuse(func, e))
}

/// `fmi3SerializedFMUStateSize` / `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `size` null or valid for a write.
pub(crate) unsafe fn serialized_size<I: Stateful>(
    i: &I,
    func: &str,
    state: *mut c_void,
    size: *mut usize,
) -> fmi3Status {
    if i.registry_ref().find(state).is_some() && size.is_null() {
        return i.refuse(func, "size is NULL");
    }
    match registered_bytes(i, func, state) {
        Ok(b) => {
            // SAFETY: checked non-null above (a registered state).
            unsafe { *size = b.len() };
            fmi3OK
        }
        Err(s) => s,
    }
}

/// `fmi3SerializeFMUState` / `fmi2SerializeFMUstate`: `size` must be the size
/// reported.
///
/// # Safety
/// `buffer` null or valid for `size` writes.
pub(crate) unsafe fn serialize<I: Stateful>(
    i: &I,
    func: &str,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
) -> fmi3Status {
    let bytes = match registered_bytes(i, func, state) {
        Ok(b) => b,
        Err(s) => return s,
    };
    if size != bytes.len() {
        return i.refuse(
            func,
            format!("size {size} differs from {} {}", I::SIZE_NAME, bytes.len()),
        );
    }
    // SAFETY: forwarded.
    match unsafe { output(buffer, size, "serializedState") } {
        Ok(out) => {
            out.copy_from_slice(bytes);
            fmi3OK
        }
        Err(e) => i.refuse(func, e),
    }
}

/// `fmi3DeserializeFMUState` / `fmi2DeSerializeFMUstate`: a state from bytes
/// of this FMU, checked before it is registered.
///
/// # Safety
/// `buffer` null or valid for `size` reads; `slot` null or valid for a read
/// and a write.
pub(crate) unsafe fn deserialize<I: Stateful>(
    i: &mut I,
    func: &str,
    buffer: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> fmi3Status {
    if slot.is_null() {
        return i.refuse(func, format!("{} is NULL", I::STATE));
    }
    // SAFETY: forwarded.
    let bytes = match unsafe { input(buffer, size, "serializedState") } {
        Ok(b) => b,
        Err(e) => return i.refuse(func, e),
    };
    let s = match i.decode(bytes) {
        Ok(s) => s,
        Err(e) => return i.refuse(func, format!("{}: {e}", I::REFUSED)),
    };
    if !I::DESERIALIZE_OVERWRITES {
        // SAFETY: non-null, valid per the contract.
        unsafe { *slot = std::ptr::null_mut() };
    }
    // SAFETY: forwarded.
    unsafe { store(i, func, slot, s) }
}
