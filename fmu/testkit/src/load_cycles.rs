//! Load–use–unload cycles of an FMU's shared library through the dynamic loader
//! (`dlopen`/`dlclose`), as importers that unload the library in
//! `fmi3FreeInstance`/`fmi2FreeInstance` do (fmpy among them): the figure of the
//! "no leak per load" tests.

use std::ffi::{CString, c_char, c_void};
use std::path::Path;
use std::ptr::{null, null_mut};

use fmi_layer::abi::{fmi3Boolean, fmi3Float64, fmi3Instance, fmi3OK, fmi3Status, fmi3String};
use fmi_layer::fmi2::abi::{
    fmi2CallbackFunctions, fmi2CoSimulation, fmi2Component, fmi2ComponentEnvironment, fmi2OK,
    fmi2Status, fmi2String,
};

/// Which C API the library exports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    /// `fmi3*`: instantiate (Co-Simulation, Event Mode), initialise, terminate, free.
    Fmi3,
    /// `fmi2*`: instantiate (Co-Simulation), set up, initialise, terminate, free.
    Fmi2,
}

/// What the cycles did to the process's memory.
#[derive(Debug, Clone, Copy)]
pub struct Growth {
    /// Cycles measured (after the warm-up).
    pub cycles: usize,
    /// Resident set size after the warm-up [bytes].
    pub rss_before: u64,
    /// Resident set size after the measured cycles [bytes].
    pub rss_after: u64,
}

impl Growth {
    /// RSS growth over the measured cycles [bytes] (0 if it shrank).
    pub fn bytes(&self) -> u64 {
        self.rss_after.saturating_sub(self.rss_before)
    }
}

type Inst3 = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const u32,
    usize,
    *mut c_void,
    Option<unsafe extern "C" fn(*mut c_void, fmi3Status, fmi3String, fmi3String)>,
    *const c_void,
) -> fmi3Instance;
type EnterInit3 = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Boolean,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    fmi3Float64,
) -> fmi3Status;
type Call3 = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
type Free3 = unsafe extern "C" fn(fmi3Instance);

type Inst2 = unsafe extern "C" fn(
    fmi2String,
    i32,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    i32,
    i32,
) -> fmi2Component;
type Setup2 = unsafe extern "C" fn(fmi2Component, i32, f64, f64, i32, f64) -> fmi2Status;
type Call2 = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Free2 = unsafe extern "C" fn(fmi2Component);

/// A logger that drops every message (the cycles check statuses, not text).
unsafe extern "C" fn quiet3(_: *mut c_void, _: fmi3Status, _: fmi3String, _: fmi3String) {}

unsafe extern "C" fn quiet2(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
    _: *const c_char,
) {
}

/// One load, one instance through initialisation and termination, one unload.
fn cycle(so: &Path, api: Api, token: &CString) -> Result<(), String> {
    // SAFETY: the library is one of the project's FMUs; its initialisers and
    // destructors are the Rust runtime's and the layer's.
    let lib = unsafe { libloading::Library::new(so) }.map_err(|e| format!("dlopen: {e}"))?;
    let sym = |name: &str| format!("{}: no symbol {name}", so.display());
    match api {
        Api::Fmi3 => {
            // SAFETY: the symbols have these C signatures (fmi3Functions.h).
            unsafe {
                let inst = lib
                    .get::<Inst3>(b"fmi3InstantiateCoSimulation\0")
                    .map_err(|_| sym("fmi3InstantiateCoSimulation"))?;
                let enter = lib
                    .get::<EnterInit3>(b"fmi3EnterInitializationMode\0")
                    .map_err(|_| sym("fmi3EnterInitializationMode"))?;
                let exit = lib
                    .get::<Call3>(b"fmi3ExitInitializationMode\0")
                    .map_err(|_| sym("fmi3ExitInitializationMode"))?;
                let term = lib
                    .get::<Call3>(b"fmi3Terminate\0")
                    .map_err(|_| sym("fmi3Terminate"))?;
                let free = lib
                    .get::<Free3>(b"fmi3FreeInstance\0")
                    .map_err(|_| sym("fmi3FreeInstance"))?;
                let type_quiet: unsafe extern "C" fn(_, _, _, _) = quiet3;
                let i = inst(
                    c"cycle".as_ptr(),
                    token.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    0,
                    null_mut(),
                    Some(type_quiet),
                    null(),
                );
                if i.is_null() {
                    return Err("fmi3InstantiateCoSimulation returned NULL".into());
                }
                let s = [enter(i, false, 0.0, 0.0, false, 0.0), exit(i), term(i)];
                free(i);
                if s.iter().any(|&s| s != fmi3OK) {
                    return Err(format!("statuses {s:?} (enter, exit, terminate)"));
                }
            }
        }
        Api::Fmi2 => {
            let functions = fmi2CallbackFunctions {
                // SAFETY: the layer calls the logger as (env, name, status,
                // category, "%s", msg): register-compatible with `quiet2` on the
                // System V and Windows x64 conventions for these arguments.
                logger: Some(unsafe {
                    std::mem::transmute::<
                        unsafe extern "C" fn(_, _, _, _, _, *const c_char),
                        unsafe extern "C" fn(
                            fmi2ComponentEnvironment,
                            fmi2String,
                            fmi2Status,
                            fmi2String,
                            fmi2String,
                            ...
                        ),
                    >(quiet2)
                }),
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: null_mut(),
            };
            // SAFETY: the symbols have these C signatures (fmi2Functions.h).
            unsafe {
                let inst = lib
                    .get::<Inst2>(b"fmi2Instantiate\0")
                    .map_err(|_| sym("fmi2Instantiate"))?;
                let setup = lib
                    .get::<Setup2>(b"fmi2SetupExperiment\0")
                    .map_err(|_| sym("fmi2SetupExperiment"))?;
                let enter = lib
                    .get::<Call2>(b"fmi2EnterInitializationMode\0")
                    .map_err(|_| sym("fmi2EnterInitializationMode"))?;
                let exit = lib
                    .get::<Call2>(b"fmi2ExitInitializationMode\0")
                    .map_err(|_| sym("fmi2ExitInitializationMode"))?;
                let term = lib
                    .get::<Call2>(b"fmi2Terminate\0")
                    .map_err(|_| sym("fmi2Terminate"))?;
                let free = lib
                    .get::<Free2>(b"fmi2FreeInstance\0")
                    .map_err(|_| sym("fmi2FreeInstance"))?;
                let c = inst(
                    c"cycle".as_ptr(),
                    fmi2CoSimulation,
                    token.as_ptr(),
                    null(),
                    &functions,
                    0,
                    0,
                );
                if c.is_null() {
                    return Err("fmi2Instantiate returned NULL".into());
                }
                let s = [setup(c, 0, 0.0, 0.0, 0, 0.0), enter(c), exit(c), term(c)];
                free(c);
                if s.iter().any(|&s| s != fmi2OK) {
                    return Err(format!("statuses {s:?} (setup, enter, exit, terminate)"));
                }
            }
        }
    }
    lib.close().map_err(|e| format!("dlclose: {e}"))
}

/// Runs `warmup` then `cycles` load–instantiate–initialise–terminate–free–unload
/// cycles of the library `so` (its instantiation token or GUID `token`) and
/// returns the RSS before and after the measured cycles.
///
/// # Errors
/// The first cycle that fails (library, symbol, NULL instance, a non-OK status).
pub fn load_unload_growth(
    so: &Path,
    api: Api,
    token: &str,
    warmup: usize,
    cycles: usize,
) -> Result<Growth, String> {
    let token = CString::new(token).map_err(|e| format!("token: {e}"))?;
    for k in 0..warmup {
        cycle(so, api, &token).map_err(|e| format!("warm-up cycle {k}: {e}"))?;
    }
    let rss_before = crate::rss_bytes();
    for k in 0..cycles {
        cycle(so, api, &token).map_err(|e| format!("cycle {k}: {e}"))?;
    }
    Ok(Growth {
        cycles,
        rss_before,
        rss_after: crate::rss_bytes(),
    })
}
