//! The FMI 2.0 misuse matrix shared by the FMI 2.0 builds' tests: [`fmi2_misuse_suite!`].

/// Expands, inside a test file of an FMI 2.0 cdylib crate (its rlib: the same code
/// as the `.so`), to helpers over the crate's `fmi2*` functions and three tests:
///
/// - `instantiate_refusals_return_null_with_a_log_line`: bad GUID, Model Exchange,
///   NULL name or GUID, a non-file resource URI, no callbacks; NULL and foreign
///   instance handles;
/// - `misuse_matrix_errors_with_a_log_line_and_stays_usable`: every call in the
///   wrong state, NaN in a parameter, a Boolean other than 0/1, an unknown value
///   reference, a wrong type, NULL arrays, the Model Exchange and unsupported
///   functions, a fixed parameter after initialization, a wrong communication
///   point and bad step sizes, FMU-state misuse (wrong size, foreign pointer,
///   garbage bytes, NULL size); each returns `fmi2Error` with an error line naming
///   the problem, and the instance steps on afterwards; then the `fmi2Get*Status`
///   queries (the kind each answers, `fmi2Discard` for the others);
/// - `thousand_instantiate_free_cycles_keep_memory_flat`.
///
/// Arguments: the crate (`fmu:`), whose `model::model_description_xml_fmi2` gives
/// the XML; the structured names of a Real input, a Real output, a fixed Real
/// parameter and a Boolean variable settable before initialization; and the
/// communication step `h` to use.
#[macro_export]
macro_rules! fmi2_misuse_suite {
    (
        fmu: $fmu:ident,
        input_real: $input:literal,
        output_real: $output:literal,
        fixed_real: $fixed:literal,
        boolean: $boolean:literal,
        step: $h:expr $(,)?
    ) => {
        use $crate::fmi_layer::fmi2::abi::*;
        use $fmu::*;
        use std::ffi::{CStr, CString, c_char, c_void};
        use std::ptr::{null, null_mut};
        use std::sync::Mutex;

        /// Log lines of the current test: (status, message).
        static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
        /// Tests share the log and the RSS figures: one at a time.
        pub static SERIAL: Mutex<()> = Mutex::new(());
        /// The communication step of the suite.
        pub const H: f64 = $h;

        /// The logger, defined with the one `%s` argument the layer always passes.
        /// The layer calls `fmi2CallbackLogger` as `(env, name, status, category,
        /// "%s", msg)`: on x86-64 System V a variadic call with integer/pointer
        /// arguments is register-compatible with this non-variadic definition (Rust
        /// cannot define a C-variadic function on stable).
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

        pub fn callbacks() -> fmi2CallbackFunctions {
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

        pub fn take_log() -> Vec<(i32, String)> {
            std::mem::take(&mut *LOG.lock().unwrap_or_else(|e| e.into_inner()))
        }

        /// Asserts an `fmi2Error` with an error line logged naming `what`.
        pub fn assert_error(status: fmi2Status, what: &str) {
            let log = take_log();
            assert_eq!(status, fmi2Error, "{what}: status {status}, log {log:?}");
            assert!(
                log.iter().any(|(s, m)| *s == fmi2Error && m.contains(what)),
                "no error line containing {what:?}: {log:?}"
            );
        }

        pub fn guid() -> CString {
            let xml = model::model_description_xml_fmi2();
            let g = xml
                .split("guid=\"")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .expect("guid in the XML");
            CString::new(g).expect("guid")
        }

        pub fn vr_of(name: &str) -> u32 {
            let xml = model::model_description_xml_fmi2();
            let key = format!("name=\"{name}\" valueReference=\"");
            xml.split(&key)
                .nth(1)
                .and_then(|r| r.split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no variable {name}"))
        }

        pub fn instantiate(cb: &fmi2CallbackFunctions) -> fmi2Component {
            let g = guid();
            // SAFETY: valid arguments.
            let c = unsafe {
                fmi2Instantiate(
                    c"fmu".as_ptr(),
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

        pub fn initialized(cb: &fmi2CallbackFunctions) -> fmi2Component {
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

        pub use $crate::rss_bytes;

        #[test]
        fn instantiate_refusals_return_null_with_a_log_line() {
            let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
            take_log();
            let cb = callbacks();
            let g = guid();
            let refused = |c: fmi2Component, what: &str| {
                assert!(c.is_null(), "{what}: not refused");
                let log = take_log();
                assert!(
                    log.iter().any(|(s, m)| *s == fmi2Error && m.contains(what)),
                    "no error line containing {what:?}: {log:?}"
                );
            };
            // SAFETY: the FMU must cope with each of these.
            unsafe {
                let bad = c"{bad}";
                let co = fmi2CoSimulation;
                let x = c"x".as_ptr();
                refused(fmi2Instantiate(x, co, bad.as_ptr(), null(), &cb, 0, 0), "fmuGUID");
                refused(
                    fmi2Instantiate(x, fmi2ModelExchange, g.as_ptr(), null(), &cb, 0, 0),
                    "only Co-Simulation",
                );
                refused(fmi2Instantiate(null(), co, g.as_ptr(), null(), &cb, 0, 0), "instanceName");
                refused(fmi2Instantiate(x, co, null(), null(), &cb, 0, 0), "fmuGUID");
                refused(
                    fmi2Instantiate(x, co, g.as_ptr(), c"http://x/".as_ptr(), &cb, 0, 0),
                    "not a file: URI",
                );
                // no callbacks at all: NULL, nothing to log to, no crash
                let c = fmi2Instantiate(x, co, g.as_ptr(), null(), null(), 0, 0);
                assert!(c.is_null());
                // NULL and foreign instances
                assert_eq!(fmi2DoStep(null_mut(), 0.0, H, 0), fmi2Error);
                let mut other = 0u64;
                assert_eq!(fmi2Terminate((&raw mut other).cast::<c_void>()), fmi2Error);
                fmi2FreeInstance(null_mut());
            }
        }

        #[test]
        fn misuse_matrix_errors_with_a_log_line_and_stays_usable() {
            let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
            take_log();
            let cb = callbacks();
            let c = instantiate(&cb);
            let input = vr_of($input);
            let output = vr_of($output);
            let fixed = vr_of($fixed);
            let boolean = vr_of($boolean);
            let mut x = [0.0f64; 2];
            // SAFETY: deliberate misuse of a live instance; the pointers are valid
            // where the FMU may read them.
            unsafe {
                // wrong state
                assert_error(fmi2DoStep(c, 0.0, H, 0), "fmi2DoStep");
                assert_error(fmi2GetReal(c, &output, 1, x.as_mut_ptr()), "fmi2GetReal");
                assert_error(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
                assert_error(fmi2Terminate(c), "fmi2Terminate");
                assert_error(
                    fmi2SetReal(c, &output, 1, [1.0].as_ptr()),
                    concat!("cannot set \"", $output, "\""),
                );
                // NaN in a parameter, checked before anything is written
                assert_error(fmi2SetReal(c, &fixed, 1, [f64::NAN].as_ptr()), "non-finite");
                assert_error(
                    fmi2SetReal(c, &fixed, 1, [f64::INFINITY].as_ptr()),
                    "non-finite",
                );
                // a Boolean other than fmi2True / fmi2False
                assert_error(
                    fmi2SetBoolean(c, &boolean, 1, [2].as_ptr()),
                    "not fmi2True or fmi2False",
                );
                // unknown value reference, wrong type
                assert_error(
                    fmi2SetReal(c, &12345, 1, [1.0].as_ptr()),
                    "unknown value reference 12345",
                );
                assert_error(fmi2SetInteger(c, &input, 1, [1].as_ptr()), "is Real, not Integer");
                assert_error(
                    fmi2SetBoolean(c, &input, 1, [1].as_ptr()),
                    "is Real, not Boolean",
                );
                // NULL arrays with a length
                assert_error(fmi2SetReal(c, null(), 1, [1.0].as_ptr()), "vr is NULL");
                assert_error(fmi2SetReal(c, &fixed, 1, null()), "value is NULL");
                assert_error(fmi2GetReal(c, &fixed, 1, null_mut()), "value is NULL");
                // Model Exchange and unsupported functions
                assert_error(fmi2EnterEventMode(c), "Model Exchange");
                assert_error(
                    fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
                    "providesDirectionalDerivative",
                );
                assert_error(fmi2CancelStep(c), "fmi2CancelStep");

                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
                assert_error(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
                assert_error(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
                assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
                take_log();
                // after initialization: fixed parameters are refused, inputs accepted
                assert_error(fmi2SetReal(c, &fixed, 1, [0.5].as_ptr()), "fixed parameters");
                assert_eq!(fmi2SetReal(c, &input, 1, [0.0].as_ptr()), fmi2OK);
                assert_error(
                    fmi2GetReal(c, &12345, 1, x.as_mut_ptr()),
                    "unknown value reference 12345",
                );
                assert_eq!(fmi2DoStep(c, 0.0, H, 0), fmi2OK, "{:?}", take_log());
                // wrong communication point, bad step sizes
                assert_error(fmi2DoStep(c, 1.0, H, 0), "differs from the slave's time");
                assert_error(fmi2DoStep(c, H, -1.0, 0), "step > 0");
                assert_error(fmi2DoStep(c, H, 0.0, 0), "step > 0");
                assert_error(fmi2DoStep(c, H, f64::NAN, 0), "step > 0");
                assert_error(fmi2DoStep(c, f64::INFINITY, H, 0), "must be finite");
                // FMU state: wrong sizes, foreign pointers, garbage bytes, NULLs
                let mut fs: fmi2FMUstate = null_mut();
                assert_error(fmi2GetFMUstate(c, null_mut()), "NULL");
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
                assert!(fs2.is_null());
                assert_error(fmi2SerializedFMUstateSize(c, fs, null_mut()), "size is NULL");
                assert_eq!(fmi2FreeFMUstate(c, &mut fs), fmi2OK);
                assert!(fs.is_null());
                // still usable: steps on
                assert_eq!(fmi2DoStep(c, H, H, 0), fmi2OK, "{:?}", take_log());
                // the status queries: the one kind each answers, Discard otherwise
                let mut t = f64::NAN;
                assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
                assert_eq!(t, 2.0 * H);
                let mut st: fmi2Status = -1;
                assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut st), fmi2OK);
                assert_eq!(st, fmi2OK);
                let mut b: fmi2Boolean = 7;
                assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), fmi2OK);
                assert_eq!(b, fmi2False);
                take_log();
                let discarded = |status: fmi2Status, what: &str| {
                    let log = take_log();
                    assert_eq!(status, fmi2Discard, "{what}: {log:?}");
                    assert!(log.iter().any(|(_, m)| m.contains(what)), "{what}: {log:?}");
                };
                discarded(fmi2GetRealStatus(c, fmi2PendingStatus, &mut t), "not a Real status");
                discarded(fmi2GetBooleanStatus(c, fmi2DoStepStatus, &mut b), "not a Boolean status");
                discarded(fmi2GetStatus(c, fmi2PendingStatus, &mut st), "fmi2GetStatus");
                assert_error(
                    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, null_mut()),
                    "value is NULL",
                );
                assert_error(
                    fmi2GetIntegerStatus(c, fmi2DoStepStatus, null_mut()),
                    "fmi2GetIntegerStatus",
                );
                assert_eq!(fmi2GetReal(c, &output, 1, x.as_mut_ptr()), fmi2OK);
                assert!(x[0].is_finite());
                assert_eq!(fmi2Terminate(c), fmi2OK);
                assert_error(fmi2DoStep(c, 2.0 * H, H, 0), "fmi2DoStep");
                fmi2FreeInstance(c);
            }
        }

        #[test]
        fn thousand_instantiate_free_cycles_keep_memory_flat() {
            let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
            let cb = callbacks();
            let cycle = || {
                let c = initialized(&cb);
                // SAFETY: live instance, freed at the end with its state.
                unsafe {
                    assert_eq!(fmi2DoStep(c, 0.0, H, 0), fmi2OK);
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
            let xml = model::model_description_xml_fmi2();
            let name = xml
                .split("modelName=\"")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .unwrap_or("?");
            println!(
                "{name} (FMI 2): 1000 instantiate/initialise/step/state/free cycles: RSS {before} -> {after} bytes (+{growth})"
            );
            assert!(growth < 4 << 20, "RSS grew by {growth} bytes over 1000 cycles");
        }
    };
}
