//! The FMI 2.0 misuse matrix of the controller build, called through the
//! exported C functions: wrong state, NULL pointers, wrong sizes, unknown value
//! references, NaN, bad Booleans, foreign FMU states. Every misuse returns
//! `fmi2Error` (or NULL from `fmi2Instantiate`) with a log line, and the instance
//! stays usable. Then: the sampled ticks, FMU state, and 1000 instantiate/free
//! cycles with flat memory (run with `--nocapture` for the figures).

extern crate BlindGraspController_fmi2 as c2;
use c2::*;
use fmi_layer::fmi2::abi::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

/// Log lines of the current test thread: (status, message).
static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
/// Tests share the log and the RSS figures: one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

/// The logger, defined with the one `%s` argument the layer always passes. The
/// layer calls `fmi2CallbackLogger` as `(env, name, status, category, "%s", msg)`:
/// on x86-64 System V a variadic call with integer/pointer arguments is
/// register-compatible with this non-variadic definition (Rust cannot define a
/// C-variadic function on stable).
unsafe extern "C" fn logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    // SAFETY: the layer passes NUL-terminated strings.
    let fmt = unsafe { CStr::from_ptr(format) }
        .to_string_lossy()
        .into_owned();
    assert_eq!(fmt, "%s", "the message must never be the format");
    // SAFETY: as above.
    let msg = unsafe { CStr::from_ptr(arg) }
        .to_string_lossy()
        .into_owned();
    LOG.lock()
        .unwrap_or_else(|e| e.into_inner())
        .push((status, msg));
}

fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    let f: Fixed = logger;
    fmi2CallbackFunctions {
        // SAFETY: see `logger` (same calling convention for these arguments).
        logger: Some(unsafe {
            std::mem::transmute::<
                Fixed,
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(f)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

fn take_log() -> Vec<(i32, String)> {
    std::mem::take(&mut *LOG.lock().unwrap_or_else(|e| e.into_inner()))
}

/// Asserts an `fmi2Error` with exactly the error lines logged naming `what`.
fn assert_error(status: fmi2Status, what: &str) {
    let log = take_log();
    assert_eq!(status, fmi2Error, "{what}: status {status}, log {log:?}");
    assert!(
        log.iter().any(|(s, m)| *s == fmi2Error && m.contains(what)),
        "no error line containing {what:?}: {log:?}"
    );
}

fn guid() -> CString {
    let xml = model::model_description_xml_fmi2();
    let g = xml
        .split("guid=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .expect("guid in the XML");
    CString::new(g).expect("guid")
}

fn vr_of(name: &str) -> u32 {
    let xml = model::model_description_xml_fmi2();
    let key = format!("name=\"{name}\" valueReference=\"");
    xml.split(&key)
        .nth(1)
        .and_then(|r| r.split('"').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn instantiate(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let g = guid();
    // SAFETY: valid arguments.
    let c = unsafe {
        fmi2Instantiate(
            c"ctl".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            null(),
            cb,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{:?}", take_log());
    c
}

fn initialized(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let c = instantiate(cb);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    }
    take_log();
    c
}

#[test]
fn instantiate_refusals_return_null_with_a_log_line() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let cb = callbacks();
    let g = guid();
    // SAFETY: the FMU must cope with each of these.
    unsafe {
        let c = fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            c"{bad}".as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(
            take_log()
                .iter()
                .any(|(s, m)| *s == fmi2Error && m.contains("fmuGUID"))
        );
        let c = fmi2Instantiate(
            c"x".as_ptr(),
            fmi2ModelExchange,
            g.as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(
            take_log()
                .iter()
                .any(|(_, m)| m.contains("only Co-Simulation"))
        );
        let c = fmi2Instantiate(null(), fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(take_log().iter().any(|(_, m)| m.contains("instanceName")));
        let c = fmi2Instantiate(c"x".as_ptr(), fmi2CoSimulation, null(), null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(take_log().iter().any(|(_, m)| m.contains("fmuGUID")));
        let c = fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            c"http://x/".as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(
            take_log()
                .iter()
                .any(|(_, m)| m.contains("not a file: URI"))
        );
        // no callbacks at all: NULL, nothing to log to, no crash
        let c = fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(c.is_null());
        // NULL and foreign instances
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 0.003, 0), fmi2Error);
        let mut x = 0u64;
        assert_eq!(fmi2Terminate((&raw mut x).cast::<c_void>()), fmi2Error);
        fmi2FreeInstance(null_mut());
    }
}

#[test]
fn misuse_matrix_errors_with_a_log_line_and_stays_usable() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let cb = callbacks();
    let c = instantiate(&cb);
    let q1 = vr_of("q[1]");
    let tau1 = vr_of("tau[1]");
    let eps = vr_of("epsilon");
    let ticks = vr_of("tick_count");
    let valid1 = vr_of("contact_valid[1]");
    let law = vr_of("law");
    let mut x = [0.0f64; 2];
    // SAFETY: deliberate misuse of a live instance; the pointers are valid where
    // the FMU may read them.
    unsafe {
        // wrong state
        assert_error(fmi2DoStep(c, 0.0, 0.003, 0), "fmi2DoStep");
        assert_error(fmi2GetReal(c, &tau1, 1, x.as_mut_ptr()), "fmi2GetReal");
        assert_error(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
        assert_error(
            fmi2SetReal(c, &tau1, 1, [1.0].as_ptr()),
            "cannot set \"tau[1]\"",
        );
        // NaN / out-of-range parameters, checked before anything is written
        assert_error(fmi2SetReal(c, &eps, 1, [f64::NAN].as_ptr()), "non-finite");
        // enumeration item that does not exist, Boolean not 0/1
        assert_error(fmi2SetInteger(c, &law, 1, [7].as_ptr()), "not an item");
        assert_error(
            fmi2SetBoolean(c, &valid1, 1, [2].as_ptr()),
            "not fmi2True or fmi2False",
        );
        // unknown value reference, wrong type
        assert_error(
            fmi2SetReal(c, &12345, 1, [1.0].as_ptr()),
            "unknown value reference 12345",
        );
        assert_error(
            fmi2SetInteger(c, &q1, 1, [1].as_ptr()),
            "is Real, not Integer",
        );
        // NULL arrays with a length
        assert_error(fmi2SetReal(c, null(), 1, [1.0].as_ptr()), "vr is NULL");
        assert_error(fmi2SetReal(c, &eps, 1, null()), "value is NULL");
        // Model Exchange and unsupported functions
        assert_error(fmi2EnterEventMode(c), "Model Exchange");
        assert_error(
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            "providesDirectionalDerivative",
        );
        assert_error(fmi2CancelStep(c), "fmi2CancelStep");

        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_error(
            fmi2EnterInitializationMode(c),
            "fmi2EnterInitializationMode",
        );
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        take_log();
        // after initialization: fixed parameters are refused, inputs accepted
        assert_error(fmi2SetReal(c, &eps, 1, [0.5].as_ptr()), "fixed parameters");
        // a sensor NaN is data, not a call error: the tick reports status 20
        let q = [f64::NAN; 9];
        let qs: Vec<u32> = (0..9).map(|k| q1 + k).collect();
        assert_eq!(fmi2SetReal(c, qs.as_ptr(), 9, q.as_ptr()), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.003, 0), fmi2OK);
        let st = vr_of("solver_status");
        let mut s = [0i32];
        assert_eq!(fmi2GetInteger(c, &st, 1, s.as_mut_ptr()), fmi2OK);
        assert_eq!(s[0], 20);
        let mut tau = [f64::NAN; 9];
        let taus: Vec<u32> = (0..9).map(|k| tau1 + k).collect();
        assert_eq!(fmi2GetReal(c, taus.as_ptr(), 9, tau.as_mut_ptr()), fmi2OK);
        assert!(tau.iter().all(|t| t.is_finite()), "{tau:?}");
        // wrong communication point, bad step sizes
        assert_error(
            fmi2DoStep(c, 1.0, 0.003, 0),
            "differs from the slave's time",
        );
        assert_error(fmi2DoStep(c, 0.003, -1.0, 0), "step > 0");
        assert_error(fmi2DoStep(c, 0.003, f64::NAN, 0), "step > 0");
        // FMU state: wrong sizes, foreign pointers, garbage bytes
        let mut fs: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut fs), fmi2OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, fs, &mut size), fmi2OK);
        let mut buf: Vec<c_char> = vec![0; size + 1];
        assert_error(
            fmi2SerializeFMUstate(c, fs, buf.as_mut_ptr(), size + 1),
            "differs from fmi2SerializedFMUstateSize",
        );
        let mut other = 0u64;
        assert_error(
            fmi2SetFMUstate(c, (&raw mut other).cast()),
            "not a state of this instance",
        );
        let junk: [c_char; 64] = [7; 64];
        let mut fs2: fmi2FMUstate = null_mut();
        assert_error(
            fmi2DeSerializeFMUstate(c, junk.as_ptr(), 64, &mut fs2),
            "invalid serialized state",
        );
        assert_error(
            fmi2SerializedFMUstateSize(c, fs, null_mut()),
            "size is NULL",
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut fs), fmi2OK);
        assert!(fs.is_null());
        // still usable: steps on, one tick per period
        assert_eq!(fmi2DoStep(c, 0.003, 0.003, 0), fmi2OK);
        let mut n = [0i32];
        assert_eq!(fmi2GetInteger(c, &ticks, 1, n.as_mut_ptr()), fmi2OK);
        assert_eq!(n[0], 2);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_error(fmi2DoStep(c, 0.006, 0.003, 0), "fmi2DoStep");
        fmi2FreeInstance(c);
    }
}

#[test]
fn ticks_inside_do_step_for_any_step_size() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let ticks = vr_of("tick_count");
    // (step size, steps, expected ticks): T_s, 4 T_s, T_s / 3, 0.005 s (not a
    // multiple): ticks at k * 0.003 with t <= t_k < t + h
    for (h, steps, expected) in [
        (0.003, 10, 10),
        (0.012, 5, 20),
        (0.001, 30, 10),
        (0.005, 6, 10),
    ] {
        let c = initialized(&cb);
        // SAFETY: live instance.
        unsafe {
            for k in 0..steps {
                assert_eq!(
                    fmi2DoStep(c, k as f64 * h, h, 0),
                    fmi2OK,
                    "{:?}",
                    take_log()
                );
            }
            let mut n = [0i32];
            assert_eq!(fmi2GetInteger(c, &ticks, 1, n.as_mut_ptr()), fmi2OK);
            assert_eq!(n[0], expected, "h = {h}");
            fmi2FreeInstance(c);
        }
    }
}

fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").expect("statm");
    let pages: u64 = s
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .expect("rss");
    pages * 4096
}

#[test]
fn thousand_instantiate_free_cycles_keep_memory_flat() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let cycle = || {
        let c = initialized(&cb);
        // SAFETY: live instance, freed at the end with its state.
        unsafe {
            assert_eq!(fmi2DoStep(c, 0.0, 0.003, 0), fmi2OK);
            let mut fs: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut fs), fmi2OK);
            assert_eq!(fmi2SetFMUstate(c, fs), fmi2OK);
            fmi2FreeInstance(c);
        }
        take_log();
    };
    for _ in 0..50 {
        cycle();
    }
    let before = rss_bytes();
    for _ in 0..1000 {
        cycle();
    }
    let after = rss_bytes();
    let growth = after.saturating_sub(before);
    println!(
        "FMI 2 controller: 1000 instantiate/initialise/step/state/free cycles: RSS {before} -> {after} bytes (+{growth})"
    );
    assert!(
        growth < 4 << 20,
        "RSS grew by {growth} bytes over 1000 cycles"
    );
}
