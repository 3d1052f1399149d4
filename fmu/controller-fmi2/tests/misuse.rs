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

// ---------------------------------------------------------------------------
// Hardening (issue 24): bounded steps, the sample_period bound, large start
// times, FMU states restored elsewhere or forged.
// ---------------------------------------------------------------------------

/// An instance handle moved to the thread of [`within`].
struct Handle(fmi2Component);
// SAFETY: the instance is used by one thread at a time (the caller waits).
unsafe impl Send for Handle {}

/// Runs `f` on another thread; a call that does not return within `secs`
/// fails the test instead of hanging it.
fn within<T: Send + 'static>(secs: u64, what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs))
        .unwrap_or_else(|_| panic!("{what}: no return within {secs} s"))
}

fn do_step_within(c: fmi2Component, t: f64, h: f64) -> fmi2Status {
    let hd = Handle(c);
    within(60, &format!("fmi2DoStep({t}, {h})"), move || {
        let hd = hd;
        // SAFETY: live instance, used by this thread only while the caller waits.
        unsafe { fmi2DoStep(hd.0, t, h, 0) }
    })
}

fn tick_count(c: fmi2Component) -> i32 {
    let vr = vr_of("tick_count");
    let mut n = [0i32];
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2GetInteger(c, &vr, 1, n.as_mut_ptr()) }, fmi2OK);
    n[0]
}

/// An instance initialised at `t0`.
fn initialized_at(cb: &fmi2CallbackFunctions, t0: f64) -> fmi2Component {
    let c = instantiate(cb);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, t0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
    }
    take_log();
    c
}

#[test]
fn a_step_of_too_many_ticks_is_refused_at_once() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = initialized(&cb);
    for h in [1e5, 1e300] {
        assert_error(do_step_within(c, 0.0, h), "ticks");
    }
    // nothing changed: the instance steps on from t = 0
    assert_eq!(do_step_within(c, 0.0, H), fmi2OK, "{:?}", take_log());
    assert_eq!(tick_count(c), 1);
    // SAFETY: live instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn sample_period_below_its_minimum_is_refused_and_the_minimum_steps() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = instantiate(&cb);
    let ts = vr_of("sample_period");
    // SAFETY: live instance.
    unsafe {
        assert_error(fmi2SetReal(c, &ts, 1, [1e-12].as_ptr()), "sample_period");
        assert_eq!(fmi2SetReal(c, &ts, 1, [1e-5].as_ptr()), fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
    }
    assert_eq!(do_step_within(c, 0.0, 1e-3), fmi2OK, "{:?}", take_log());
    assert_eq!(tick_count(c), 100);
    // SAFETY: live instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn large_start_times_tick_every_period() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    for t0 in [1.7e9, 1e12] {
        let c = initialized_at(&cb, t0);
        for k in 0..1000 {
            let t = t0 + k as f64 * H;
            let h = (t0 + (k + 1) as f64 * H) - t;
            // SAFETY: live instance.
            let s = unsafe { fmi2DoStep(c, t, h, 0) };
            assert_eq!(s, fmi2OK, "t0 = {t0}, k = {k}: {:?}", take_log());
        }
        assert_eq!(tick_count(c), 1000, "t0 = {t0}");
        // SAFETY: live instance.
        unsafe { fmi2FreeInstance(c) };
    }
}

#[test]
fn a_start_time_that_cannot_resolve_the_sample_period_is_refused() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = instantiate(&cb);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 1e15, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_error(fmi2ExitInitializationMode(c), "startTime");
        fmi2FreeInstance(c);
    }
}

/// The serialised state of `c`.
fn serialized(c: fmi2Component) -> Vec<u8> {
    // SAFETY: live instance; the buffers are sized by the FMU.
    unsafe {
        let mut fs: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut fs), fmi2OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, fs, &mut size), fmi2OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, fs, buf.as_mut_ptr().cast(), size),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut fs), fmi2OK);
        buf
    }
}

/// De-serialises `b` into `c` and sets it: the status of the first call that
/// refuses it, else that of `fmi2SetFMUstate`.
fn restore(c: fmi2Component, b: &[u8]) -> fmi2Status {
    // SAFETY: live instance; `b` is valid for its length.
    unsafe {
        let mut fs: fmi2FMUstate = null_mut();
        let s = fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), &mut fs);
        if s != fmi2OK {
            return s;
        }
        let s = fmi2SetFMUstate(c, fs);
        assert_eq!(fmi2FreeFMUstate(c, &mut fs), fmi2OK);
        s
    }
}

/// Recomputes the trailing FNV-1a 64 checksum of a serialised state (FMI 2 and
/// the wrapped FMI 3 part use the same form).
fn reseal(b: &mut [u8]) {
    let n = b.len() - 8;
    let sum = fmi_layer::fnv::fnv1a64(&b[..n], fmi_layer::fnv::FNV_OFFSET);
    b[n..].copy_from_slice(&sum.to_le_bytes());
}

/// Offsets in a serialised FMI 2 state: the state byte (8), the start time (9),
/// the next-tick indices (25..), and the wrapped FMI 3 state (its start, length).
fn inner_of(b: &[u8]) -> (usize, usize) {
    let n = u64::from_le_bytes(b[17..25].try_into().expect("8 bytes")) as usize;
    let at = 25 + 8 * n;
    let len = u64::from_le_bytes(b[at..at + 8].try_into().expect("8 bytes")) as usize;
    (at + 8, len)
}

#[test]
fn a_state_restored_into_an_instance_with_another_start_time_ticks_on() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let a = initialized(&cb);
    for k in 0..10 {
        assert_eq!(do_step_within(a, k as f64 * H, H), fmi2OK);
    }
    let saved = serialized(a);
    let b = initialized_at(&cb, 100.0);
    assert_eq!(restore(b, &saved), fmi2OK, "{:?}", take_log());
    for k in 10..20 {
        assert_eq!(
            do_step_within(b, k as f64 * H, H),
            fmi2OK,
            "{:?}",
            take_log()
        );
        assert_eq!(do_step_within(a, k as f64 * H, H), fmi2OK);
    }
    assert_eq!(tick_count(b), 20, "the restored instance ticks on");
    let taus: Vec<u32> = (1..=9).map(|k| vr_of(&format!("tau_hold[{k}]"))).collect();
    let (mut ta, mut tb) = ([0.0; 9], [1.0; 9]);
    // SAFETY: live instances.
    unsafe {
        assert_eq!(fmi2GetReal(a, taus.as_ptr(), 9, ta.as_mut_ptr()), fmi2OK);
        assert_eq!(fmi2GetReal(b, taus.as_ptr(), 9, tb.as_mut_ptr()), fmi2OK);
    }
    assert_eq!(
        ta.map(f64::to_bits),
        tb.map(f64::to_bits),
        "both go on identically"
    );
    // SAFETY: live instances.
    unsafe {
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn forged_states_with_a_recomputed_checksum_are_refused_naming_the_field() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cb = callbacks();
    let c = initialized(&cb);
    for k in 0..100 {
        assert_eq!(do_step_within(c, k as f64 * H, H), fmi2OK);
    }
    let good = serialized(c);
    assert_eq!(restore(c, &good), fmi2OK, "{:?}", take_log());
    let forge = |edit: &dyn Fn(&mut Vec<u8>)| {
        let mut b = good.clone();
        edit(&mut b);
        reseal(&mut b);
        b
    };
    let next_tick = |n: u64| move |b: &mut Vec<u8>| b[25..33].copy_from_slice(&n.to_le_bytes());
    let inner_mode = |m: u8| {
        move |b: &mut Vec<u8>| {
            let (at, len) = inner_of(b);
            let inner = &mut b[at..at + len];
            let id_len = usize::from(u16::from_le_bytes([inner[12], inner[13]]));
            inner[14 + id_len + 16] = m;
            reseal(inner);
        }
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "next tick u64::MAX",
            forge(&next_tick(u64::MAX)),
            "next tick",
        ),
        ("next tick 0", forge(&next_tick(0)), "next tick"),
        ("next tick 101", forge(&next_tick(101)), "next tick"),
        ("fatal state byte", forge(&|b| b[8] = 5), "state"),
        ("fatal inner mode", forge(&inner_mode(6)), "mode"),
        (
            "start time 1",
            forge(&|b| b[9..17].copy_from_slice(&1.0f64.to_le_bytes())),
            "start time",
        ),
    ];
    for (what, bytes, field) in cases {
        let log = take_log();
        drop(log);
        let s = restore(c, &bytes);
        let log = take_log();
        assert_eq!(s, fmi2Error, "{what}: accepted ({log:?})");
        assert!(
            log.iter()
                .any(|(s, m)| *s == fmi2Error && m.contains(field)),
            "{what}: no error line naming {field:?}: {log:?}"
        );
    }
    // the instance is still usable and where it was
    let c2 = initialized(&cb);
    assert_eq!(restore(c2, &good), fmi2OK, "{:?}", take_log());
    assert_eq!(do_step_within(c2, 100.0 * H, H), fmi2OK, "{:?}", take_log());
    assert_eq!(tick_count(c2), 101);
    // SAFETY: live instances.
    unsafe {
        fmi2FreeInstance(c);
        fmi2FreeInstance(c2);
    }
}

/// The Integer forms of the enumerations (`law_code`, `friction_cone_code`,
/// `cost_code`, `tangent_reference_code`, value reference = the Enumeration's + 500) are the same
/// parameters: a write through either is the value of both, the last write wins
/// (also within one `fmi2SetInteger` call), non-items are refused through either.
#[test]
fn integer_forms_are_the_enumerations() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let cb = callbacks();
    let c = instantiate(&cb);
    // SAFETY: live instance. (Reads need Initialization Mode; fixed parameters
    // can still be set there.)
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    }
    let get = |vr: u32| -> i32 {
        let mut x = [i32::MIN];
        // SAFETY: live instance, valid pointers.
        let st = unsafe { fmi2GetInteger(c, &vr, 1, x.as_mut_ptr()) };
        assert_eq!(st, fmi2OK, "{vr}: {:?}", take_log());
        x[0]
    };
    let set = |vrs: &[u32], xs: &[i32]| -> fmi2Status {
        // SAFETY: live instance, valid pointers of equal length.
        unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    };
    for (e, start) in [
        ("law", 2),
        ("friction_cone", 0),
        ("cost", 0),
        ("tangent_reference", 0),
    ] {
        let (ve, vi) = (vr_of(e), vr_of(&format!("{e}_code")));
        assert_eq!(vi, ve + 500, "{e}");
        assert_eq!((get(ve), get(vi)), (start, start), "{e}: start values");
    }
    let (law, code) = (vr_of("law"), vr_of("law_code"));
    assert_eq!(set(&[code], &[0]), fmi2OK);
    assert_eq!((get(law), get(code)), (0, 0), "written through law_code");
    assert_eq!(set(&[law], &[1]), fmi2OK);
    assert_eq!((get(law), get(code)), (1, 1), "written through law");
    assert_eq!(set(&[law, code], &[2, 0]), fmi2OK);
    assert_eq!((get(law), get(code)), (0, 0), "the last of one call");
    assert_eq!(set(&[code, law], &[1, 2]), fmi2OK);
    assert_eq!((get(law), get(code)), (2, 2), "the last of one call");
    assert_error(set(&[code], &[7]), "not an item");
    assert_error(set(&[code], &[-1]), "law_code");
    assert_eq!(get(law), 2, "a refused write changes nothing");
    let fc = vr_of("friction_cone_code");
    assert_eq!(set(&[fc], &[1]), fmi2OK);
    assert_eq!(get(vr_of("friction_cone")), 1);
    let tr = vr_of("tangent_reference_code");
    assert_eq!(set(&[tr], &[1]), fmi2OK);
    assert_eq!(get(vr_of("tangent_reference")), 1);
    assert_error(set(&[tr], &[2]), "tangent_reference_code");
    // an Integer, not a Real
    let mut r = [0.0];
    // SAFETY: live instance, valid pointers.
    unsafe {
        assert_error(fmi2GetReal(c, &code, 1, r.as_mut_ptr()), "law_code");
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{:?}", take_log());
        // fixed parameters: no longer settable through either name
        assert_error(fmi2SetInteger(c, &code, 1, [0].as_ptr()), "law_code");
        assert_error(fmi2SetInteger(c, &law, 1, [0].as_ptr()), "law");
        assert_eq!(get(code), 2);
        fmi2FreeInstance(c);
    }
}
