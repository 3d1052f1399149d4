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

/// `q` after 100 steps of `H` from `t0` (the importer's times `t0 + k H`).
fn q_after_100_steps(cb: &fmi2CallbackFunctions, t0: f64) -> Vec<f64> {
    let c = instantiate(cb);
    let qs: Vec<u32> = (1..=9).map(|k| vr_of(&format!("q[{k}]"))).collect();
    let mut q = vec![0.0; 9];
    // SAFETY: live instance; the pointers are valid.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, t0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
        for k in 0..100 {
            let (t, t1) = (t0 + k as f64 * H, t0 + (k + 1) as f64 * H);
            assert_eq!(
                fmi2DoStep(c, t, t1 - t, 0),
                fmi2OK,
                "t0 = {t0}: {:?}",
                take_log()
            );
        }
        assert_eq!(fmi2GetReal(c, qs.as_ptr(), 9, q.as_mut_ptr()), fmi2OK);
        fmi2FreeInstance(c);
    }
    q
}

#[test]
fn plant_integrates_at_large_start_times() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let q0 = q_after_100_steps(&cb, 0.0);
    let c = initialized(&cb);
    let qs: Vec<u32> = (1..=9).map(|k| vr_of(&format!("q[{k}]"))).collect();
    let mut q_start = vec![0.0; 9];
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2GetReal(c, qs.as_ptr(), 9, q_start.as_mut_ptr()), fmi2OK);
        fmi2FreeInstance(c);
    }
    assert_ne!(q0, q_start, "the plant moves in 0.3 s");
    for t0 in [1.7e9, 1e12] {
        let q = q_after_100_steps(&cb, t0);
        let err = q
            .iter()
            .zip(&q0)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // at 1e12 s the times are resolved to 1.2e-4 s: the steps are 2.93 or
        // 3.05 ms, not 3 ms, and the motion differs by that much
        let tol = if t0 > 1e10 { 1e-3 } else { 1e-6 };
        println!("t0 = {t0}: max |q - q(t0 = 0)| = {err:.2e} rad after 0.3 s");
        assert!(
            err < tol,
            "t0 = {t0}: q {q:?} against {q0:?} (start {q_start:?})"
        );
    }
}

#[test]
fn plant_step_discarded_again_reports_terminated() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = instantiate(&cb);
    let fe = vr_of("friction_enforced");
    let tau: Vec<u32> = (1..=9).map(|k| vr_of(&format!("tau[{k}]"))).collect();
    // SAFETY: live instance; the pointers are valid.
    unsafe {
        assert_eq!(fmi2SetBoolean(c, &fe, 1, [fmi2False].as_ptr()), fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
        assert_eq!(fmi2SetReal(c, tau.as_ptr(), 9, [1e12; 9].as_ptr()), fmi2OK);
        let terminated = || {
            let mut b = fmi2False;
            assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), fmi2OK);
            b == fmi2True
        };
        let mut t = 0.0;
        let mut discarded = false;
        for _ in 0..400 {
            let s = fmi2DoStep(c, t, H, 0);
            if s == fmi2Discard {
                discarded = true;
                break;
            }
            assert_eq!(s, fmi2OK, "{:?}", take_log());
            t += H;
        }
        assert!(discarded, "1e12 N m on bonded contacts never diverged");
        assert!(!terminated(), "terminated at the first discard");
        // what fmpy does: the same step again; now the run ends
        assert_eq!(fmi2DoStep(c, t, H, 0), fmi2Discard);
        assert!(terminated(), "discarded again and not terminated");
        let mut last = -1.0;
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut last),
            fmi2OK
        );
        assert_eq!(last, t);
        fmi2FreeInstance(c);
    }
}

#[test]
fn plant_step_below_the_time_resolution_is_refused_not_skipped() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = instantiate(&cb);
    // SAFETY: live instance.
    unsafe {
        // at 1e15 s the times are resolved to 0.125 s: a 3 ms step is no step
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 1e15, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
        take_log();
        assert_error(fmi2DoStep(c, 1e15, H, 0), "cannot be represented");
        fmi2FreeInstance(c);
    }
}

/// The calculated parameters `length_scale`, `mass_scale`, `contact_mu` (FMI 2.0
/// value references 4101000-4103000) after the parameters are set: in
/// Initialization Mode and after it, for a built-in scenario, a scenario file with
/// other scales and the default; a scenario that cannot be built makes the read an
/// error naming it.
#[test]
fn plant_publishes_the_scales_of_the_scenario_it_built() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let vrs = [
        vr_of("length_scale"),
        vr_of("mass_scale"),
        vr_of("contact_mu"),
    ];
    assert_eq!(vrs, [4_101_000, 4_102_000, 4_103_000]);
    let scenario = vr_of("scenario");
    let mu = vr_of("mu");
    let dir = std::env::temp_dir().join(format!("plant-fmi2-scales-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("other-scales.toml");
    let text = include_str!("../../../examples/scenarios/paper-sim.toml")
        .replace("length_scale = 10.0", "length_scale = 9.5")
        .replace("mass_scale = 10.0", "mass_scale = 3.0");
    std::fs::write(&file, text).expect("write");
    let file = CString::new(file.to_str().expect("utf-8")).expect("path");
    let read = |c: fmi2Component| {
        let mut x = [0.0; 3];
        // SAFETY: live instance; three references, three values.
        let st = unsafe { fmi2GetReal(c, vrs.as_ptr(), 3, x.as_mut_ptr()) };
        (st, x)
    };
    // (scenario, mu override, expected)
    let cases: [(Option<&CStr>, f64, [f64; 3]); 4] = [
        (None, -1.0, [10.0, 10.0, 0.9]),
        (Some(c"experiment-sphere"), -1.0, [1.0, 1.0, 1.0]),
        (Some(&file), -1.0, [9.5, 3.0, 0.9]),
        (Some(c"experiment-box"), 0.4, [1.0, 1.0, 0.4]),
    ];
    for (name, m, want) in cases {
        let c = instantiate(&cb);
        // SAFETY: live instance; the pointers are valid.
        unsafe {
            if let Some(n) = name {
                assert_eq!(
                    fmi2SetString(c, &scenario, 1, [n.as_ptr()].as_ptr()),
                    fmi2OK
                );
            }
            assert_eq!(fmi2SetReal(c, &mu, 1, [m].as_ptr()), fmi2OK);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            assert_eq!(read(c), (fmi2OK, want), "{name:?}: Initialization Mode");
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
            assert_eq!(read(c), (fmi2OK, want), "{name:?}: after initialization");
            assert_eq!(fmi2DoStep(c, 0.0, H, 0), fmi2OK, "{:?}", take_log());
            assert_eq!(read(c), (fmi2OK, want), "{name:?}: after a step");
            fmi2FreeInstance(c);
        }
    }
    // an unknown scenario set in Initialization Mode after a read of the default:
    // the next read builds it and fails
    let c = instantiate(&cb);
    take_log();
    // SAFETY: live instance; the pointers are valid.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(read(c), (fmi2OK, [10.0, 10.0, 0.9]));
        assert_eq!(
            fmi2SetString(c, &scenario, 1, [c"no-such-scenario".as_ptr()].as_ptr()),
            fmi2OK
        );
        assert_error(read(c).0, "no-such-scenario");
        // and never paper-sim's numbers after it (the error state, where a read
        // is diagnostic only)
        let (st, x) = read(c);
        assert!(
            st == fmi2Error || x.iter().all(|v| v.is_nan()),
            "read {x:?} with status {st}"
        );
        fmi2FreeInstance(c);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
