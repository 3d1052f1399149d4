//! The generic bodies of the exported `fmi3*` functions.
//!
//! [`crate::export_fmi3_functions!`] emits one `extern "C"` symbol per function of
//! `fmi3Functions.h`, each calling the function of the same name here. Each one:
//! - checks the instance pointer (null, or not an instance of this FMU: `fmi3Error`),
//! - checks every array pointer against its length (null with `n > 0`,
//!   misaligned: `fmi3Error`, never a read past a buffer),
//! - runs the operation inside `std::panic::catch_unwind`: a panic becomes
//!   `fmi3Error` with a log message and puts the instance into the error state.
//!
//! # Safety
//! All functions are `unsafe`: the caller (the importer) passes C pointers that
//! must be valid for the lengths it states, as the FMI standard requires.

use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::abi::*;
use crate::boundary::{self, Handle, Registry, Stateful, c_str, input, output, panic_message, put};
use crate::core::Core;
use crate::core::scalar::Scalar;
use crate::core::snapshot::{self, Snapshot};
use crate::error::Res;
use crate::fmi3::instance::{Func, Instance, MAGIC, Mode};
use crate::logger::Logger;
use crate::model::Exported;

static NO_CATEGORIES: [String; 0] = [];

impl<M: Exported> Handle for Instance<M> {
    const MAGIC: u64 = MAGIC;
    fn own_table() -> Option<*const ()> {
        M::info().ok().map(|i| std::ptr::from_ref(i).cast())
    }
    fn table(&self) -> *const () {
        std::ptr::from_ref(self.core.info).cast()
    }
    fn logger(&self) -> &Logger {
        &self.core.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.core.logger
    }
    fn panicked(&mut self) {
        self.mode = Mode::Error;
    }
    fn invalidate(&mut self) {
        self.magic = 0;
    }
}

impl<M: Exported> Stateful for Instance<M> {
    type Saved = Snapshot<M::State>;
    const STATE: &'static str = "FMUState";
    const SIZE_NAME: &'static str = "the serialized size";
    const REFUSED: &'static str = "state refused";
    const DESERIALIZE_OVERWRITES: bool = true;
    fn registry(&mut self) -> &mut Registry<Self::Saved> {
        &mut self.states
    }
    fn registry_ref(&self) -> &Registry<Self::Saved> {
        &self.states
    }
    fn save(&self, func: &str) -> Res<Self::Saved> {
        self.require(func, Func::GetSetFmuState)?;
        self.snapshot()
            .ok_or_else(|| self.fail(func, "no model (fatal state)"))
    }
    fn load(&mut self, func: &str, s: &Self::Saved) -> Res {
        self.require(func, Func::GetSetFmuState)?;
        self.restore(func, s)
    }
    fn encoded<'a>(&self, s: &'a Self::Saved) -> Result<&'a [u8], String> {
        snapshot::encoded(self.core.info, s)
    }
    fn decode(&self, bytes: &[u8]) -> Result<Self::Saved, String> {
        let s = snapshot::decode::<M::State>(self.core.info, bytes)?;
        Instance::<M>::check_phase(self.core.info, &s)?;
        Ok(s)
    }
}

/// Runs `f` on the instance behind a handle ([`boundary::with_instance`]):
/// `fmi3Error` for a handle that is not one, or a panic.
unsafe fn with_instance<M: Exported>(
    instance: fmi3Instance,
    func: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> fmi3Status,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { boundary::with_instance(instance, func, fmi3Error, f) }
}

/// The status of a result of `i`, its error logged.
fn status<M: Exported>(r: Res, i: &Instance<M>) -> fmi3Status {
    i.core.status(r)
}

/// A C `bool` array read as bytes first: anything but 0 or 1 is an error (a
/// Rust `bool` with another bit pattern would be undefined behaviour).
///
/// # Safety
/// As [`input`].
unsafe fn input_bools<'a>(p: *const bool, n: usize, what: &str) -> Result<&'a [bool], String> {
    // SAFETY: forwarded.
    let bytes = unsafe { input(p.cast::<u8>(), n, what)? };
    if let Some(b) = bytes.iter().find(|b| **b > 1) {
        return Err(format!("{what} holds {b}, not fmi3True/fmi3False"));
    }
    // SAFETY: every byte is 0 or 1, valid bools.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `fmi3GetVersion` (spec 2.3.1).
pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// `fmi3InstantiateModelExchange` / `ScheduledExecution`: not supported; returns
/// NULL and logs why.
pub fn refuse_instantiation(
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    interface: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        Logger::new(log, env, &NO_CATEGORIES, true).error(&format!(
            "fmi3Instantiate{}: this FMU implements only Co-Simulation, not {interface}",
            interface.replace(' ', "")
        ));
    }));
    std::ptr::null_mut()
}

/// `fmi3InstantiateCoSimulation` (spec 4.2.1). Returns NULL, always with a log
/// message saying why, on a bad instantiationToken, a missing or bad instance
/// name, a bad resource location, `eventModeUsed = false` for an FMU with clocks,
/// requested intermediate variables, or a failing model.
///
/// # Safety
/// The string arguments must be null or NUL-terminated; the array must be valid
/// for its length.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Exported>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let r = catch_unwind(AssertUnwindSafe(|| -> Result<fmi3Instance, String> {
        // counted from here: the library's tables stay while it lives
        let live = crate::unload::LiveGuard::new();
        let info = M::info().map_err(|e| format!("the FMU's variable table is invalid: {e}"))?;
        let logger = Logger::new(log, env, &info.log_categories, logging_on);
        let bad = |msg: String| -> Result<fmi3Instance, String> {
            logger.error(&format!("{F}: {msg}; returning NULL"));
            Ok(std::ptr::null_mut())
        };
        // SAFETY: per the contract.
        let name = match unsafe { c_str(instance_name) } {
            Ok(s) if !s.is_empty() => s.to_string(),
            Ok(_) => return bad("instanceName is empty".into()),
            Err(e) => return bad(format!("instanceName: {e}")),
        };
        // SAFETY: per the contract.
        match unsafe { c_str(token) } {
            Ok(t) if t == info.instantiation_token => {}
            Ok(t) => {
                return bad(format!(
                    "instantiationToken {t:?} does not match this binary's {:?} (modelDescription.xml of another build?)",
                    info.instantiation_token
                ));
            }
            Err(e) => return bad(format!("instantiationToken: {e}")),
        }
        let resources = if resource_path.is_null() {
            None
        } else {
            // SAFETY: per the contract.
            match unsafe { c_str(resource_path) } {
                Ok(s) => {
                    let s = s.strip_prefix("file://").unwrap_or(s);
                    Some(PathBuf::from(s))
                }
                Err(e) => return bad(format!("resourcePath: {e}")),
            }
        };
        if info.requires_event_mode && !event_mode_used {
            return bad(
                "the FMU has periodic input clocks and needs Event Mode: instantiate with eventModeUsed = fmi3True"
                    .into(),
            );
        }
        if n_required_intermediate > 0 {
            // SAFETY: per the contract.
            let vrs = match unsafe {
                input(
                    required_intermediate,
                    n_required_intermediate,
                    "requiredIntermediateVariables",
                )
            } {
                Ok(v) => v,
                Err(e) => return bad(e),
            };
            return bad(format!(
                "requiredIntermediateVariables {vrs:?}: this FMU provides no intermediate update variables"
            ));
        }
        let core = Core::<M>::instantiate(info, logger, &name, resources, "resourcePath")?;
        let inst = Box::new(Instance::new(core, event_mode_used));
        inst.core.logger.event(&format!(
            "instantiated {name:?} (eventModeUsed = {event_mode_used})"
        ));
        live.keep();
        Ok(Box::into_raw(inst).cast())
    }));
    match r {
        Ok(Ok(p)) => p,
        Ok(Err(msg)) => {
            Logger::new(log, env, &NO_CATEGORIES, true)
                .error(&format!("{F}: {msg}; returning NULL"));
            std::ptr::null_mut()
        }
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                Logger::new(log, env, &NO_CATEGORIES, true)
                    .error(&format!("{F}: panic inside the FMU: {msg}; returning NULL"));
            }));
            std::ptr::null_mut()
        }
    }
}

/// `fmi3FreeInstance` (spec 2.3.1): frees the instance and every FMU state it
/// handed out. NULL is ignored.
///
/// # Safety
/// See the module.
pub unsafe fn free_instance<M: Exported>(instance: fmi3Instance) {
    // SAFETY: forwarded.
    unsafe { boundary::free_instance::<Instance<M>>(instance, "freeing instance") }
}

/// `fmi3SetDebugLogging` (spec 2.3.1).
///
/// # Safety
/// See the module.
pub unsafe fn set_debug_logging<M: Exported>(
    instance: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            let fatal = i.mode == Mode::Fatal;
            boundary::set_debug_logging(i, F, fatal, on, (n, categories))
        })
    }
}

/// `fmi3EnterInitializationMode`.
///
/// # Safety
/// See the module.
pub unsafe fn enter_initialization_mode<M: Exported>(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3Boolean,
    stop_time: f64,
) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, "fmi3EnterInitializationMode", |i| {
            status(
                i.enter_initialization_mode(
                    tolerance_defined.then_some(tolerance),
                    start_time,
                    stop_time_defined.then_some(stop_time),
                ),
                i,
            )
        })
    }
}

macro_rules! simple {
    ($(#[$m:meta])* $fn:ident, $name:literal, $method:ident) => {
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported>(instance: fmi3Instance) -> fmi3Status {
            // SAFETY: forwarded.
            unsafe { with_instance::<M>(instance, $name, |i| status(i.$method(), i)) }
        }
    };
}
simple!(
    /// `fmi3ExitInitializationMode`.
    exit_initialization_mode, "fmi3ExitInitializationMode", exit_initialization_mode);
simple!(
    /// `fmi3EnterEventMode`.
    enter_event_mode, "fmi3EnterEventMode", enter_event_mode);
simple!(
    /// `fmi3EnterStepMode`.
    enter_step_mode, "fmi3EnterStepMode", enter_step_mode);
simple!(
    /// `fmi3Terminate`.
    terminate, "fmi3Terminate", terminate);
simple!(
    /// `fmi3Reset`.
    reset, "fmi3Reset", reset);

/// A function this FMU does not support (Model Exchange, Scheduled Execution,
/// derivatives, configuration mode, ...): `fmi3Error` with a log message.
///
/// # Safety
/// See the module.
pub unsafe fn unsupported<M: Exported>(
    instance: fmi3Instance,
    func: &'static str,
    why: &'static str,
) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, func, |i| {
            i.refuse(func, format!("not supported: {why}"))
        })
    }
}

/// `fmi3Get{Float32..Boolean}` (spec 2.2.6.2).
///
/// # Safety
/// See the module.
pub unsafe fn get_numeric<M: Exported, T: Scalar>(
    instance: fmi3Instance,
    func: &'static str,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *mut T,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, func, |i| {
            let vrs = match input(vrs, n_vrs, "valueReferences") {
                Ok(v) => v,
                Err(e) => return i.refuse(func, e),
            };
            let out = match output(values, n_values, "values") {
                Ok(v) => v,
                Err(e) => return i.refuse(func, e),
            };
            status(i.get_numeric(func, vrs, out), i)
        })
    }
}

/// `fmi3Set{Float32..Boolean}` (spec 2.2.6.2).
///
/// # Safety
/// See the module.
pub unsafe fn set_numeric<M: Exported, T: Scalar>(
    instance: fmi3Instance,
    func: &'static str,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const T,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, func, |i| {
            let vrs = match input(vrs, n_vrs, "valueReferences") {
                Ok(v) => v,
                Err(e) => return i.refuse(func, e),
            };
            let vals = if T::NAME == "Boolean" {
                input_bools(values.cast::<bool>(), n_values, "values")
                    .map(|b| std::slice::from_raw_parts(b.as_ptr().cast::<T>(), b.len()))
            } else {
                input(values, n_values, "values")
            };
            let vals = match vals {
                Ok(v) => v,
                Err(e) => return i.refuse(func, e),
            };
            status(i.set_numeric(func, vrs, vals), i)
        })
    }
}

/// `fmi3SetString`: every string must be non-NULL UTF-8.
///
/// # Safety
/// See the module.
pub unsafe fn set_string<M: Exported>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            let vrs = match input(vrs, n_vrs, "valueReferences") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let ptrs = match input(values, n_values, "values") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let mut owned = Vec::with_capacity(ptrs.len());
            for (k, &p) in ptrs.iter().enumerate() {
                match c_str(p) {
                    Ok(s) => owned.push(CString::new(s).unwrap_or_default()),
                    Err(e) => return i.refuse(F, format!("values[{k}]: {e}")),
                }
            }
            status(i.set_string(F, vrs, owned), i)
        })
    }
}

/// `fmi3SetBinary`: the bytes are copied.
///
/// # Safety
/// See the module.
pub unsafe fn set_binary<M: Exported>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetBinary";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            let vrs = match input(vrs, n_vrs, "valueReferences") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let sizes = match input(sizes, n_values, "valueSizes") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let ptrs = match input(values, n_values, "values") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let mut owned = Vec::with_capacity(n_values);
            for k in 0..n_values {
                match input(ptrs[k], sizes[k], "values[k]") {
                    Ok(b) => owned.push(b.to_vec()),
                    Err(e) => return i.refuse(F, format!("element {k}: {e}")),
                }
            }
            status(i.set_binary(F, vrs, owned), i)
        })
    }
}

/// Entry points of a few lines: every array argument checked against its
/// length (`input`, `output`, `input_bools`), then the instance's method.
macro_rules! entry {
    ($($(#[$m:meta])* $fn:ident($($p:ident: $pt:ty),*) = $name:literal,
        [$($a:ident = $check:ident($ptr:ident, $len:ident, $what:literal)),*] |$i:ident| $call:expr;)*) => {$(
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported>(instance: fmi3Instance, $($p: $pt),*) -> fmi3Status {
            const F: &str = $name;
            // SAFETY: forwarded.
            unsafe {
                with_instance::<M>(instance, F, |$i| {
                    let r = (|| -> Result<_, String> { Ok(($($check($ptr, $len, $what)?,)*)) })();
                    match r {
                        Ok(($($a,)*)) => status($call, $i),
                        Err(e) => $i.refuse(F, e),
                    }
                })
            }
        }
    )*};
}

entry! {
    /// `fmi3GetString`: the pointers stay valid until the value changes or the
    /// instance is freed.
    get_string(vrs: *const fmi3ValueReference, n_vrs: usize, values: *mut fmi3String, n_values: usize)
        = "fmi3GetString", [v = input(vrs, n_vrs, "valueReferences"), out = output(values, n_values, "values")]
        |i| i.get_string(F, v, out);
    /// `fmi3GetBinary`.
    get_binary(
        vrs: *const fmi3ValueReference,
        n_vrs: usize,
        sizes: *mut usize,
        values: *mut fmi3Binary,
        n_values: usize
    ) = "fmi3GetBinary", [
        v = input(vrs, n_vrs, "valueReferences"),
        sz = output(sizes, n_values, "valueSizes"),
        out = output(values, n_values, "values")
    ] |i| i.get_binary(F, v, sz, out);
    /// `fmi3GetClock`.
    get_clock(vrs: *const fmi3ValueReference, n: usize, values: *mut fmi3Clock) = "fmi3GetClock",
        [v = input(vrs, n, "valueReferences"), out = output(values, n, "values")] |i| i.get_clock(F, v, out);
    /// `fmi3SetClock`.
    set_clock(vrs: *const fmi3ValueReference, n: usize, values: *const fmi3Clock) = "fmi3SetClock",
        [v = input(vrs, n, "valueReferences"), x = input_bools(values, n, "values")] |i| i.set_clock(F, v, x);
    /// `fmi3GetIntervalDecimal`.
    get_interval_decimal(vrs: *const fmi3ValueReference, n: usize, intervals: *mut f64, qualifiers: *mut fmi3IntervalQualifier)
        = "fmi3GetIntervalDecimal", [
            v = input(vrs, n, "valueReferences"),
            x = output(intervals, n, "intervals"),
            q = output(qualifiers, n, "qualifiers")
        ] |i| i.get_interval_decimal(F, v, x, q);
    /// `fmi3GetIntervalFraction`.
    get_interval_fraction(
        vrs: *const fmi3ValueReference,
        n: usize,
        counters: *mut u64,
        resolutions: *mut u64,
        qualifiers: *mut fmi3IntervalQualifier
    ) = "fmi3GetIntervalFraction", [
        v = input(vrs, n, "valueReferences"),
        c = output(counters, n, "counters"),
        r = output(resolutions, n, "resolutions"),
        q = output(qualifiers, n, "qualifiers")
    ] |i| i.get_interval_fraction(F, v, c, r, q);
    /// `fmi3GetShiftDecimal`.
    get_shift_decimal(vrs: *const fmi3ValueReference, n: usize, shifts: *mut f64) = "fmi3GetShiftDecimal",
        [v = input(vrs, n, "valueReferences"), x = output(shifts, n, "shifts")] |i| i.get_shift_decimal(F, v, x);
    /// `fmi3GetShiftFraction`.
    get_shift_fraction(vrs: *const fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64)
        = "fmi3GetShiftFraction", [
            v = input(vrs, n, "valueReferences"),
            c = output(counters, n, "counters"),
            r = output(resolutions, n, "resolutions")
        ] |i| i.get_shift_fraction(F, v, c, r);
    /// `fmi3SetIntervalDecimal`.
    set_interval_decimal(vrs: *const fmi3ValueReference, n: usize, intervals: *const f64) = "fmi3SetIntervalDecimal",
        [v = input(vrs, n, "valueReferences"), x = input(intervals, n, "intervals")] |i| i.set_intervals(F, v, x);
    /// `fmi3SetIntervalFraction`.
    set_interval_fraction(vrs: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64)
        = "fmi3SetIntervalFraction", [
            v = input(vrs, n, "valueReferences"),
            c = input(counters, n, "counters"),
            r = input(resolutions, n, "resolutions")
        ] |i| fractions(F, c, r).and_then(|x| i.set_intervals(F, v, &x));
    /// `fmi3SetShiftDecimal`.
    set_shift_decimal(vrs: *const fmi3ValueReference, n: usize, shifts: *const f64) = "fmi3SetShiftDecimal",
        [v = input(vrs, n, "valueReferences"), x = input(shifts, n, "shifts")] |i| i.set_shifts(F, v, x);
    /// `fmi3SetShiftFraction`.
    set_shift_fraction(vrs: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64)
        = "fmi3SetShiftFraction", [
            v = input(vrs, n, "valueReferences"),
            c = input(counters, n, "counters"),
            r = input(resolutions, n, "resolutions")
        ] |i| fractions(F, c, r).and_then(|x| i.set_shifts(F, v, &x));
}

/// Counters over resolutions as seconds (a resolution 0 is refused).
fn fractions(func: &str, counters: &[u64], resolutions: &[u64]) -> Res<Vec<f64>> {
    counters
        .iter()
        .zip(resolutions)
        .map(|(&c, &r)| {
            if r == 0 {
                Err(crate::error::LayerError::error(func, "resolution 0"))
            } else {
                #[allow(clippy::cast_precision_loss)]
                Ok(c as f64 / r as f64)
            }
        })
        .collect()
}

/// `fmi3UpdateDiscreteStates` (spec 2.3.5): all out-pointers are required.
///
/// # Safety
/// See the module.
pub unsafe fn update_discrete_states<M: Exported>(
    instance: fmi3Instance,
    need_update: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_defined: *mut fmi3Boolean,
    next_time: *mut f64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            if need_update.is_null()
                || terminate.is_null()
                || nominals_changed.is_null()
                || values_changed.is_null()
                || next_defined.is_null()
                || next_time.is_null()
            {
                return i.refuse(F, "an out-pointer argument is NULL");
            }
            match i.update_discrete_states() {
                Ok(r) => {
                    put(need_update, r.discrete_states_need_update);
                    put(terminate, r.terminate_simulation);
                    put(nominals_changed, false);
                    put(values_changed, false);
                    put(next_defined, r.next_event_time.is_some());
                    put(next_time, r.next_event_time.unwrap_or(0.0));
                    fmi3OK
                }
                Err(e) => e.report(&i.core.logger),
            }
        })
    }
}

/// `fmi3DoStep` (spec 4.2.4): all out-pointers are required.
///
/// # Safety
/// See the module.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Exported>(
    instance: fmi3Instance,
    current: f64,
    h: f64,
    _no_set_fmu_state_prior: fmi3Boolean,
    event_needed: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_time: *mut f64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            if event_needed.is_null()
                || terminate.is_null()
                || early_return.is_null()
                || last_time.is_null()
            {
                return i.refuse(F, "an out-pointer argument is NULL");
            }
            match i.do_step(current, h) {
                Ok((r, s)) => {
                    put(event_needed, r.event_handling_needed);
                    put(terminate, r.terminate_simulation);
                    put(early_return, false);
                    put(last_time, i.core.time);
                    s
                }
                Err(e) => e.report(&i.core.logger),
            }
        })
    }
}

/// `fmi3GetFMUState` (spec 2.2.7.1): a new state, or overwrite `*FMUState` if it
/// is a state of this instance.
///
/// # Safety
/// See the module.
pub unsafe fn get_fmu_state<M: Exported>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    // SAFETY: forwarded.
    unsafe { with_instance::<M>(instance, F, |i| boundary::get_state(i, F, state)) }
}

/// `fmi3SetFMUState` (spec 2.2.7.1): restores mode, time, all variables, clocks
/// and the model's state.
///
/// # Safety
/// See the module.
pub unsafe fn set_fmu_state<M: Exported>(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    // SAFETY: forwarded.
    unsafe { with_instance::<M>(instance, F, |i| boundary::set_state(i, F, state)) }
}

/// `fmi3FreeFMUState` (spec 2.2.7.1): `*FMUState == NULL` is ignored.
///
/// # Safety
/// See the module.
pub unsafe fn free_fmu_state<M: Exported>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    // SAFETY: forwarded.
    unsafe { with_instance::<M>(instance, F, |i| boundary::free_state(i, F, state)) }
}

/// `fmi3SerializedFMUStateSize` (spec 2.2.7.2).
///
/// # Safety
/// See the module.
pub unsafe fn serialized_fmu_state_size<M: Exported>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            boundary::serialized_size(i, F, state, size)
        })
    }
}

/// `fmi3SerializeFMUState` (spec 2.2.7.2): `size` must be the serialised size.
///
/// # Safety
/// See the module.
pub unsafe fn serialize_fmu_state<M: Exported>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    buffer: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            boundary::serialize(i, F, state, buffer, size)
        })
    }
}

/// `fmi3DeserializeFMUState` (spec 2.2.7.2): a new state, or overwrite
/// `*FMUState` if it is a state of this instance.
///
/// # Safety
/// See the module.
pub unsafe fn deserialize_fmu_state<M: Exported>(
    instance: fmi3Instance,
    buffer: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(instance, F, |i| {
            boundary::deserialize(i, F, buffer, size, state)
        })
    }
}
