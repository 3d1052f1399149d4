//! The FMI 2.0 misuse matrix of the controller build, called through the
//! exported C functions: the shared suite (`fmu_testkit::fmi2_misuse_suite!`: wrong
//! state, NULL pointers, wrong sizes, unknown value references, NaN, bad Booleans,
//! foreign FMU states, 1000 instantiate/free cycles with flat memory; run with
//! `--nocapture` for the figures), then the controller's own cases: an enumeration
//! item that does not exist, a sensor NaN (data, not a call error), the sampled
//! ticks for any step size.

extern crate BlindGraspController_fmi2 as c2;

fmu_testkit::fmi2_misuse_suite! {
    fmu: c2,
    input_real: "q[1]",
    output_real: "tau[1]",
    fixed_real: "epsilon",
    boolean: "contact_valid[1]",
    step: 0.003,
}

#[test]
fn controller_cases_enumeration_and_sensor_nan() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let cb = callbacks();
    let c = instantiate(&cb);
    let q1 = vr_of("q[1]");
    let tau1 = vr_of("tau[1]");
    let ticks = vr_of("tick_count");
    let law = vr_of("law");
    // SAFETY: deliberate misuse of a live instance; the pointers are valid.
    unsafe {
        // enumeration item that does not exist
        assert_error(fmi2SetInteger(c, &law, 1, [7].as_ptr()), "not an item");
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        take_log();
        // a sensor NaN is data, not a call error: the tick reports status 20
        let q = [f64::NAN; 9];
        let qs: Vec<u32> = (0..9).map(|k| q1 + k).collect();
        assert_eq!(fmi2SetReal(c, qs.as_ptr(), 9, q.as_ptr()), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, H, 0), fmi2OK);
        let st = vr_of("solver_status");
        let mut s = [0i32];
        assert_eq!(fmi2GetInteger(c, &st, 1, s.as_mut_ptr()), fmi2OK);
        assert_eq!(s[0], 20);
        let mut tau = [f64::NAN; 9];
        let taus: Vec<u32> = (0..9).map(|k| tau1 + k).collect();
        assert_eq!(fmi2GetReal(c, taus.as_ptr(), 9, tau.as_mut_ptr()), fmi2OK);
        assert!(tau.iter().all(|t| t.is_finite()), "{tau:?}");
        assert_eq!(fmi2DoStep(c, H, H, 0), fmi2OK);
        let mut n = [0i32];
        assert_eq!(fmi2GetInteger(c, &ticks, 1, n.as_mut_ptr()), fmi2OK);
        assert_eq!(n[0], 2);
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
