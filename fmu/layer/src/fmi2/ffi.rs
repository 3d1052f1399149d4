//! The bodies of the exported `fmi2*` functions: each a few lines over
//! [`Instance2`] and the shared C boundary (`crate::boundary`: handle check,
//! panic containment, array checks, the FMU-state functions).
//!
//! # Safety
//! All functions are `unsafe`: the caller (the importer) passes C pointers that
//! must be valid for the lengths it states, as the FMI standard requires. NULL
//! arrays with a non-zero length, NULL instances and instances of another FMU
//! are detected and answered with `fmi2Error`.

use std::ffi::{CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::abi::*;
use super::instance::{Instance2, LogEnv, MAGIC2, Saved, State};
use super::table::{Exported2, Kind, Scalar2};
use crate::abi::{fmi3Error, fmi3InstanceEnvironment, fmi3OK, fmi3Status, fmi3String};
use crate::boundary::{self, Handle, Registry, Stateful, c_str, input, output, panic_message};
use crate::core::Core;
use crate::core::values::Slot;
use crate::error::{LayerError, Res};
use crate::logger::Logger;

pub use super::sampler::MAX_TICKS_PER_STEP;

impl<M: Exported2> Handle for Instance2<M> {
    const MAGIC: u64 = MAGIC2;
    fn own_table() -> Option<*const ()> {
        M::info2().ok().map(|i| std::ptr::from_ref(i).cast())
    }
    fn table(&self) -> *const () {
        std::ptr::from_ref(self.info2).cast()
    }
    fn logger(&self) -> &Logger {
        &self.core.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.core.logger
    }
    fn panicked(&mut self) {
        self.state = State::Error;
    }
    fn invalidate(&mut self) {
        self.magic = 0;
    }
}

impl<M: Exported2> Stateful for Instance2<M> {
    type Saved = Saved<M::State>;
    const STATE: &'static str = "FMUstate";
    const SIZE_NAME: &'static str = "fmi2SerializedFMUstateSize";
    const REFUSED: &'static str = "invalid serialized state";
    const DESERIALIZE_OVERWRITES: bool = false;
    fn registry(&mut self) -> &mut Registry<Self::Saved> {
        &mut self.states
    }
    fn registry_ref(&self) -> &Registry<Self::Saved> {
        &self.states
    }
    fn save(&self, func: &str) -> Res<Self::Saved> {
        Instance2::save(self, func)
    }
    fn load(&mut self, func: &str, s: &Self::Saved) -> Res {
        self.restore(func, s)
    }
    fn encoded<'a>(&self, s: &'a Self::Saved) -> Result<&'a [u8], String> {
        Instance2::encoded(self, s)
    }
    fn decode(&self, bytes: &[u8]) -> Result<Self::Saved, String> {
        Instance2::decode(self, bytes)
    }
}

/// The layer's status as the FMI 2.0 one (they agree numerically).
fn s2(s: fmi3Status) -> fmi2Status {
    #[allow(clippy::cast_possible_wrap)]
    let s = s as fmi2Status;
    s
}

/// Runs `f` on the instance behind a handle ([`boundary::with_instance`]):
/// `fmi2Error` for a handle that is not one, or a panic.
unsafe fn with<M: Exported2>(
    c: fmi2Component,
    func: &'static str,
    f: impl FnOnce(&mut Instance2<M>) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { boundary::with_instance(c, func, fmi2Error, f) }
}

/// The status of a result, its error logged.
fn status<M: Exported2>(r: Res, i: &Instance2<M>) -> fmi2Status {
    s2(i.core.status(r))
}

/// Logs the error of `func` and returns `fmi2Error`.
fn refuse<M: Exported2>(i: &Instance2<M>, func: &str, msg: impl std::fmt::Display) -> fmi2Status {
    s2(Stateful::refuse(i, func, msg))
}

/// The importer's variadic logger, called by the layer's logger with a
/// [`LogEnv`] as its environment; the message goes through `"%s"`, so a '%' in
/// it is never read as a format directive.
pub(crate) unsafe extern "C" fn trampoline(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogEnv box owned by the live FMI 2 instance (or the
    // stack value of fmi2Instantiate) that created this logger.
    let e = unsafe { &*env.cast::<LogEnv>() };
    if let Some(cb) = e.logger {
        // SAFETY: the importer's C-variadic logger, with a "%s" format.
        unsafe {
            cb(
                e.env,
                e.name.as_ptr(),
                s2(status),
                category,
                c"%s".as_ptr(),
                message,
            )
        };
    }
}

/// `file:` URI of `fmuResourceLocation` to a path (spec 2.1.5): `file:///p`,
/// `file:/p`, `file://localhost/p`, percent-decoded.
fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = (uri.strip_prefix("file://localhost/"))
        .or_else(|| uri.strip_prefix("file:///"))
        .or_else(|| uri.strip_prefix("file:/"))
        .ok_or_else(|| format!("{uri:?} is not a file: URI"))?;
    let bytes = rest.as_bytes();
    let mut out = vec![b'/'];
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let h = std::str::from_utf8(&bytes[i + 1..i + 3]).map_err(|e| e.to_string())?;
            out.push(u8::from_str_radix(h, 16).map_err(|_| format!("bad escape %{h} in {uri:?}"))?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out)
        .map(PathBuf::from)
        .map_err(|e| format!("{uri:?}: {e}"))
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

/// The importer's logger, as a [`LogEnv`].
///
/// # Safety
/// `functions` non-null and valid.
unsafe fn log_env(functions: *const fmi2CallbackFunctions, name: &str) -> LogEnv {
    // SAFETY: per the contract.
    let f = unsafe { *functions };
    let name = CString::new(name.replace('\0', "")).unwrap_or_default();
    LogEnv {
        logger: f.logger,
        env: f.componentEnvironment,
        name,
    }
}

/// The layer's logger over a [`LogEnv`].
fn logger_of(env: &LogEnv, categories: &'static [String], on: bool) -> Logger {
    let p: *const LogEnv = env;
    Logger::new(
        Some(trampoline),
        p.cast_mut().cast::<c_void>(),
        categories,
        on,
    )
}

/// `fmi2Instantiate` (spec 2.1.5): NULL, always with a log message saying why,
/// for Model Exchange, a wrong GUID, NULL callbacks, a bad resource location or a
/// failing model.
///
/// # Safety
/// Strings null or NUL-terminated; `functions` null or valid.
pub unsafe fn instantiate<M: Exported2>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    // SAFETY: per the contract.
    let name = unsafe { c_str(instance_name) }.unwrap_or("").to_string();
    let r = catch_unwind(AssertUnwindSafe(|| -> Result<fmi2Component, String> {
        // counted from here: the library's tables stay while it lives
        let live = crate::unload::LiveGuard::new();
        let info2 = M::info2().map_err(|e| format!("the FMU's variable table is invalid: {e}"))?;
        let info = info2.info;
        if functions.is_null() {
            return Err("functions (fmi2CallbackFunctions) is NULL".into());
        }
        if name.is_empty() {
            return Err("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmuType {fmu_type}: this FMU implements only Co-Simulation (fmi2CoSimulation = 1)"
            ));
        }
        // SAFETY: per the contract.
        match unsafe { c_str(guid) } {
            Ok(g) if g == info2.guid => {}
            Ok(g) => {
                return Err(format!(
                    "fmuGUID {g:?} does not match this binary's {:?} (modelDescription.xml of another build?)",
                    info2.guid
                ));
            }
            Err(e) => return Err(format!("fmuGUID: {e}")),
        }
        // SAFETY: per the contract.
        let resources =
            match (!resource_location.is_null()).then(|| unsafe { c_str(resource_location) }) {
                None | Some(Ok("")) => None,
                Some(Ok(s)) => Some(resource_path(s)?),
                Some(Err(e)) => return Err(format!("fmuResourceLocation: {e}")),
            };
        // SAFETY: checked non-null above.
        let env = Box::new(unsafe { log_env(functions, &name) });
        let logger = logger_of(&env, &info.log_categories, logging_on != fmi2False);
        let core = Core::<M>::instantiate(info, logger, &name, resources, "fmuResourceLocation")?;
        let inst = Box::new(Instance2::new(info2, core, env));
        inst.core
            .logger
            .event(&format!("fmi2Instantiate: {name:?}"));
        live.keep();
        Ok(Box::into_raw(inst).cast())
    }));
    let msg = match r {
        Ok(Ok(p)) => return p,
        Ok(Err(msg)) => format!("{F}: {msg}; returning NULL"),
        Err(payload) => format!(
            "{F}: panic inside the FMU: {}; returning NULL",
            panic_message(payload.as_ref())
        ),
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        static NONE: [String; 0] = [];
        if !functions.is_null() {
            // SAFETY: non-null; the importer passes a valid struct (spec 2.1.5).
            let env = unsafe { log_env(functions, &name) };
            logger_of(&env, &NONE, true).error(&msg);
        }
    }));
    std::ptr::null_mut()
}

/// `fmi2FreeInstance`: frees the instance and all FMU states it handed out.
///
/// # Safety
/// See the module.
pub unsafe fn free_instance<M: Exported2>(c: fmi2Component) {
    // SAFETY: forwarded.
    unsafe { boundary::free_instance::<Instance2<M>>(c, "fmi2FreeInstance") }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module.
pub unsafe fn set_debug_logging<M: Exported2>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded.
    unsafe {
        with::<M>(c, F, |i| {
            let fatal = i.state == State::Fatal;
            s2(boundary::set_debug_logging(
                i,
                F,
                fatal,
                on != fmi2False,
                (n, categories),
            ))
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module.
pub unsafe fn setup_experiment<M: Exported2>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> fmi2Status {
    let tol = (tolerance_defined != fmi2False).then_some(tolerance);
    let stop = (stop_time_defined != fmi2False).then_some(stop_time);
    // SAFETY: forwarded.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |i| {
            status(i.setup_experiment(tol, start_time, stop), i)
        })
    }
}

macro_rules! simple {
    ($($(#[$m:meta])* $fn:ident, $name:literal;)*) => {$(
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe { with::<M>(c, $name, |i| status(i.$fn(), i)) }
        }
    )*};
}

simple! {
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode, "fmi2EnterInitializationMode";
    /// `fmi2ExitInitializationMode`: the FMU is then slaveInitialized.
    exit_initialization_mode, "fmi2ExitInitializationMode";
    /// `fmi2Terminate`.
    terminate, "fmi2Terminate";
    /// `fmi2Reset`: back to instantiated with the start values.
    reset, "fmi2Reset";
}

/// The check of a C array argument (`input` or `output`).
type Cast<P, T> = unsafe fn(P, usize, &str) -> Result<T, String>;

/// One get or set: the arrays checked, then `f` on the instance and them.
///
/// # Safety
/// `vr` and `value` valid for `nvr` elements when non-null.
unsafe fn values<M: Exported2, P, T>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    (value, cast): (P, Cast<P, T>),
    f: impl FnOnce(&mut Instance2<M>, &[u32], T) -> Res,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        with::<M>(c, func, |i| {
            match (input(vr, nvr, "vr"), cast(value, nvr, "value")) {
                (Ok(vrs), Ok(v)) => status(f(i, vrs, v), i),
                (Err(e), _) | (_, Err(e)) => refuse(i, func, e),
            }
        })
    }
}

macro_rules! get {
    ($($(#[$m:meta])* $fn:ident($t:ty) = $name:literal, $kind:ident, |$s:ident, $k:ident| $read:expr;)*) => {$(
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(c: fmi2Component, vr: *const u32, n: usize, v: *mut $t) -> fmi2Status {
            let read = |$s: &Slot, $k: usize| $read;
            let f = |i: &mut Instance2<M>, vrs: &[u32], out| i.get($name, vrs, out, Kind::$kind, read);
            // SAFETY: forwarded.
            unsafe { values::<M, _, _>(c, $name, vr, n, (v, output), f) }
        }
    )*};
}

get! {
    /// `fmi2GetReal`.
    get_real(fmi2Real) = "fmi2GetReal", Real, |s, k| match s {
        Slot::Float64(x) => Some(x[k]),
        _ => None,
    };
    /// `fmi2GetInteger` (Integer and Enumeration scalars).
    get_integer(fmi2Integer) = "fmi2GetInteger", Integer, |s, k| match s {
        Slot::Int32(x) => Some(x[k]),
        Slot::Int64(x) => Some(i32::try_from(x[k]).unwrap_or(if x[k] < 0 { i32::MIN } else { i32::MAX })),
        Slot::UInt64(x) => Some(i32::try_from(x[k]).unwrap_or(i32::MAX)),
        _ => None,
    };
    /// `fmi2GetBoolean`.
    get_boolean(fmi2Boolean) = "fmi2GetBoolean", Boolean, |s, k| match s {
        Slot::Boolean(x) => Some(fmi2Boolean::from(x[k])),
        _ => None,
    };
    /// `fmi2GetString`: the pointers stay valid until the value changes or the
    /// instance is freed.
    get_string(fmi2String) = "fmi2GetString", String, |s, k| match s {
        Slot::String(x) => Some(x[k].as_ptr()),
        _ => None,
    };
}

macro_rules! set {
    ($($(#[$m:meta])* $fn:ident($t:ty) = $name:literal, $kind:ident,
        check |$i:ident, $sc:ident, $x:ident| $check:expr, write |$d:ident, $k:ident, $y:ident| $write:expr;)*) => {$(
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(c: fmi2Component, vr: *const u32, n: usize, v: *const $t) -> fmi2Status {
            let check = |$i: &Instance2<M>, $sc: &Scalar2, $x: $t| $check;
            let write = |$d: &mut Slot, $k: usize, $y: $t| $write;
            let f = |i: &mut Instance2<M>, vrs: &[u32], x| i.set($name, vrs, x, Kind::$kind, check, write);
            // SAFETY: forwarded.
            unsafe { values::<M, _, _>(c, $name, vr, n, (v, input), f) }
        }
    )*};
}

set! {
    /// `fmi2SetReal`: all values are checked (finite unless the variable accepts
    /// non-finite sensor values, min/max) before any is written.
    set_real(fmi2Real) = "fmi2SetReal", Real,
        check |i, s, x| i.check_number(s, x, None),
        write |d, k, x| if let Slot::Float64(d) = d { d[k] = x };
    /// `fmi2SetInteger` (Integer and Enumeration scalars; enumeration values
    /// must be items).
    set_integer(fmi2Integer) = "fmi2SetInteger", Integer,
        check |i, s, x| i.check_number(s, f64::from(x), Some(x)),
        write |d, k, x| match d {
            Slot::Int32(d) => d[k] = x,
            Slot::Int64(d) => d[k] = i64::from(x),
            Slot::UInt64(d) => d[k] = u64::try_from(x).unwrap_or(0),
            _ => {}
        };
    /// `fmi2SetBoolean`: only `fmi2True` (1) and `fmi2False` (0).
    set_boolean(fmi2Boolean) = "fmi2SetBoolean", Boolean,
        check |_i, _s, x| (x == fmi2True || x == fmi2False)
            .then_some(())
            .ok_or_else(|| format!("{x} is not fmi2True or fmi2False")),
        write |d, k, x| if let Slot::Boolean(d) = d { d[k] = x == fmi2True };
}

/// `fmi2SetString`: every pointer must be non-NULL UTF-8.
///
/// # Safety
/// See the module.
pub unsafe fn set_string<M: Exported2>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    v: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    let copy = |ptrs: &[fmi2String]| -> Result<Vec<CString>, LayerError> {
        let strs = ptrs.iter().enumerate().map(|(k, &p)| {
            // SAFETY: per the contract, each pointer null or NUL-terminated.
            let s = unsafe { c_str(p) }
                .map_err(|e| LayerError::error(F, format!("value[{k}]: {e}")))?;
            Ok(CString::new(s).unwrap_or_default())
        });
        strs.collect()
    };
    // SAFETY: forwarded.
    unsafe {
        values::<M, _, _>(c, F, vr, n, (v, input), |i, vrs, p| {
            i.set_string(F, vrs, copy(p)?)
        })
    }
}

macro_rules! fmu_state {
    ($($(#[$m:meta])* $fn:ident($($a:ident: $t:ty),*) => $body:ident($($e:expr),*), $name:literal;)*) => {$(
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(c: fmi2Component, $($a: $t),*) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe { with::<M>(c, $name, |i| s2(boundary::$body(i, $name, $($e),*))) }
        }
    )*};
}

fmu_state! {
    /// `fmi2GetFMUstate`: a new state, or overwrites `*FMUstate` if it is one of
    /// this instance's.
    get_fmu_state(s: *mut fmi2FMUstate) => get_state(s), "fmi2GetFMUstate";
    /// `fmi2SetFMUstate`.
    set_fmu_state(s: fmi2FMUstate) => set_state(s), "fmi2SetFMUstate";
    /// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL; NULL is ignored.
    free_fmu_state(s: *mut fmi2FMUstate) => free_state(s), "fmi2FreeFMUstate";
    /// `fmi2SerializedFMUstateSize`.
    serialized_fmu_state_size(s: fmi2FMUstate, size: *mut usize) => serialized_size(s, size), "fmi2SerializedFMUstateSize";
    /// `fmi2DeSerializeFMUstate`: a new state from bytes of this FMU.
    deserialize_fmu_state(b: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) => deserialize(b.cast(), size, s), "fmi2DeSerializeFMUstate";
    /// `fmi2SerializeFMUstate`: `size` must be the size reported.
    serialize_fmu_state(s: fmi2FMUstate, b: *mut fmi2Byte, size: usize) => serialize(s, b.cast(), size), "fmi2SerializeFMUstate";
}

/// `fmi2DoStep`: runs the ticks inside the step (see the module docs). Never
/// returns `fmi2Pending` (no asynchronous steps).
///
/// # Safety
/// See the module.
pub unsafe fn do_step<M: Exported2>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        with::<M>(c, "fmi2DoStep", |i| {
            i.do_step(t, h)
                .unwrap_or_else(|e| s2(e.report(&i.core.logger)))
        })
    }
}

/// `fmi2CancelStep`: there is never a step in progress.
///
/// # Safety
/// See the module.
pub unsafe fn cancel_step<M: Exported2>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        unsupported::<M>(
            c,
            "fmi2CancelStep",
            "fmi2DoStep never returns fmi2Pending: no step to cancel",
        )
    }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is answered with `fmi2OK` (steps are
/// synchronous); another kind gives `fmi2Discard`.
///
/// # Safety
/// See the module.
pub unsafe fn get_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let supported = (fmi2DoStepStatus, "available (no asynchronous steps)");
    // SAFETY: forwarded.
    unsafe { status_query::<M, _>(c, "fmi2GetStatus", kind, supported, value, |_| fmi2OK) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// See the module.
pub unsafe fn get_real_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let supported = (fmi2LastSuccessfulTime, "a Real status");
    // SAFETY: forwarded.
    unsafe {
        status_query::<M, _>(c, "fmi2GetRealStatus", kind, supported, value, |i| {
            i.core.time()
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` (the model asked to stop).
///
/// # Safety
/// See the module.
pub unsafe fn get_boolean_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let supported = (fmi2Terminated, "a Boolean status");
    // SAFETY: forwarded.
    unsafe {
        status_query::<M, _>(c, "fmi2GetBooleanStatus", kind, supported, value, |i| {
            fmi2Boolean::from(i.terminated_by_model)
        })
    }
}

/// One `fmi2Get*Status` query: the value of the one kind this function answers
/// (`supported.0`, read by `read`) into `*value`, or `fmi2Discard` with a log line
/// saying that the kind is not `supported.1`.
///
/// # Safety
/// `value` null or valid for one write; see the module.
unsafe fn status_query<M: Exported2, T>(
    c: fmi2Component,
    func: &'static str,
    kind: fmi2StatusKind,
    supported: (fmi2StatusKind, &str),
    value: *mut T,
    read: impl FnOnce(&Instance2<M>) -> T,
) -> fmi2Status {
    // SAFETY: forwarded; `value` is checked for NULL before the write.
    unsafe {
        with::<M>(c, func, |i| {
            if value.is_null() {
                return refuse(i, func, "value is NULL");
            }
            if kind == supported.0 {
                *value = read(i);
                return fmi2OK;
            }
            let msg = format!("{func}: status kind {kind} is not {}", supported.1);
            i.core
                .logger
                .log(crate::abi::fmi3Discard, "logStatusDiscard", &msg);
            fmi2Discard
        })
    }
}

/// A function this FMU does not provide: `fmi2Error` with a log message saying
/// why (Model Exchange, derivatives, asynchronous status).
///
/// # Safety
/// See the module.
pub unsafe fn unsupported<M: Exported2>(
    c: fmi2Component,
    func: &'static str,
    why: &str,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { with::<M>(c, func, |i| refuse(i, func, why)) }
}

/// The FMI 3 and FMI 2 status codes agree numerically.
pub const _STATUS_CODES_AGREE: () =
    assert!(fmi3OK as i32 == fmi2OK && fmi3Error as i32 == fmi2Error);
