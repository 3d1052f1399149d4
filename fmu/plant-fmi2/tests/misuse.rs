//! The FMI 2.0 misuse matrix of the plant build, called through the exported C
//! functions (the shared suite `fmu_testkit::fmi2_misuse_suite!`: wrong state, NULL
//! pointers, wrong sizes, unknown value references, NaN, bad Booleans, foreign FMU
//! states, 1000 instantiate/free cycles with flat memory; `--nocapture` prints the
//! figures), then the plant's own cases: its String and Integer parameters, and a
//! non-finite torque.

extern crate HandObjectPlant_fmi2 as p2;

fmu_testkit::fmi2_misuse_suite! {
    fmu: p2,
    input_real: "tau[1]",
    output_real: "q[1]",
    fixed_real: "mu",
    boolean: "friction_enforced",
    step: 0.003,
}

#[test]
fn plant_cases_string_and_integer_parameters() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let cb = callbacks();
    let c = instantiate(&cb);
    let scenario = vr_of("scenario");
    let substeps = vr_of("substeps");
    // SAFETY: deliberate misuse of a live instance; the pointers are valid where
    // the FMU may read them.
    unsafe {
        // a NULL string, a string set on a Real, NULL array
        assert_error(
            fmi2SetString(c, &scenario, 1, [std::ptr::null()].as_ptr()),
            "NULL",
        );
        assert_error(
            fmi2SetString(c, &12345, 1, [c"x".as_ptr()].as_ptr()),
            "unknown value reference",
        );
        assert_error(fmi2SetReal(c, &substeps, 1, [1.0].as_ptr()), "not Real");
        // an unknown scenario is refused when the plant is built, with the name
        assert_eq!(
            fmi2SetString(c, &scenario, 1, [c"no-such-scenario".as_ptr()].as_ptr()),
            fmi2OK
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        let st = fmi2EnterInitializationMode(c);
        let st = if st == fmi2OK {
            fmi2ExitInitializationMode(c)
        } else {
            st
        };
        assert_error(st, "no-such-scenario");
        fmi2FreeInstance(c);
    }
}

#[test]
fn plant_non_finite_torque_is_refused_and_the_plant_steps_on() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = initialized(&cb);
    let tau1 = vr_of("tau[1]");
    let q1 = vr_of("q[1]");
    let mut q = [0.0f64];
    // SAFETY: live instance; the pointers are valid.
    unsafe {
        assert_eq!(fmi2GetReal(c, &q1, 1, q.as_mut_ptr()), fmi2OK);
        // a torque is a command, not data: NaN and ∞ are refused at the call and
        // the previous value stays
        assert_error(
            fmi2SetReal(c, &tau1, 1, [f64::NAN].as_ptr()),
            "non-finite value NaN",
        );
        assert_error(
            fmi2SetReal(c, &tau1, 1, [f64::INFINITY].as_ptr()),
            "non-finite",
        );
        assert_eq!(fmi2DoStep(c, 0.0, H, 0), fmi2OK, "{:?}", take_log());
        assert_eq!(fmi2GetReal(c, &q1, 1, q.as_mut_ptr()), fmi2OK);
        assert!(q[0].is_finite());
        fmi2FreeInstance(c);
    }
}
