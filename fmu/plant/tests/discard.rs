//! A step the plant cannot integrate is discarded, not fatal (hardening issue, item
//! 2): `fmi3DoStep` returns `fmi3Discard` with a logged reason, the state and the
//! outputs stay those of the step's start, and the instance stays usable.

mod common;

use HandObjectPlant::{M, vr};
use common::raw::Raw;
use fmi_layer::abi::{fmi3Discard, fmi3Error, fmi3OK};

const T_S: f64 = 0.003;

#[test]
fn a_diverging_step_is_discarded_with_the_state_intact_and_the_instance_alive() {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    // bonded contacts (the paper's method): a legal but absurd torque drives the
    // fingers against their bonds until the integration fails
    assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[false]), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.set_f64(vr::TAU, &[1e12; M]), fmi3OK);
    let mut t = 0.0;
    let mut discarded = None;
    for _ in 0..400 {
        let q_before = r.f64s(vr::Q, M);
        let s = r.do_step(t, T_S);
        assert_ne!(s, fmi3Error, "a dead instance: {:?}", r.messages());
        if s == fmi3Discard {
            discarded = Some(q_before);
            break;
        }
        assert_eq!(s, fmi3OK);
        t += T_S;
    }
    let q_before = discarded.expect("1e12 N m on bonded contacts never diverged");
    println!("discarded at t = {t}: {:?}", r.messages().last());
    // the outputs are those of the step's start, the reason is logged
    assert_eq!(r.f64s(vr::Q, M), q_before);
    assert!(
        r.messages()
            .iter()
            .any(|(_, m)| m.contains("discarded, the state is that of t =")),
        "{:?}",
        r.messages()
    );
    // alive: a gentler input steps on from the same time
    assert_eq!(r.set_f64(vr::TAU, &[0.0; M]), fmi3OK);
    let s = r.do_step(t, T_S);
    assert!(
        s == fmi3OK || s == fmi3Discard,
        "status {s}: {:?}",
        r.messages()
    );
}

/// `fmi3DoStep` with its `terminateSimulation` output.
fn step_terminate(r: &Raw, t: f64, h: f64) -> (fmi_layer::abi::fmi3Status, bool) {
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: live instance, valid out-pointers.
    let s = unsafe {
        HandObjectPlant::fmi3DoStep(
            r.inst, t, h, true, &mut ev, &mut term, &mut early, &mut last,
        )
    };
    (s, term)
}

#[test]
fn the_same_step_discarded_again_ends_the_run_with_terminate_simulation() {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[false]), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.set_f64(vr::TAU, &[1e12; M]), fmi3OK);
    let mut t = 0.0;
    for _ in 0..400 {
        let (s, term) = step_terminate(&r, t, T_S);
        if s == fmi3Discard {
            // the first discard leaves the decision to the importer
            assert!(!term, "terminateSimulation at the first discard");
            break;
        }
        assert_eq!(s, fmi3OK, "{:?}", r.messages());
        t += T_S;
    }
    // a shorter retry is a retry, not the end
    let (s, term) = step_terminate(&r, t, T_S / 2.0);
    assert_eq!(s, fmi3Discard);
    assert!(!term, "a shorter retry ended the run");
    // inputs set again make the retry a new attempt
    let at_discard = r.get_state();
    assert_eq!(r.set_f64(vr::TAU, &[1e12; M]), fmi3OK);
    let (s, term) = step_terminate(&r, t, T_S);
    assert_eq!(s, fmi3Discard);
    assert!(!term, "a retry with its inputs set again ended the run");
    // so does a restored state
    assert_eq!(r.set_state(at_discard), fmi3OK, "{:?}", r.messages());
    let (s, term) = step_terminate(&r, t, T_S);
    assert_eq!(s, fmi3Discard);
    assert!(!term, "a retry from a restored state ended the run");
    r.free_state(at_discard);
    // the same step again cannot succeed either: the run ends there
    let (s, term) = step_terminate(&r, t, T_S);
    assert_eq!(s, fmi3Discard);
    assert!(term, "discarded again without terminateSimulation");
    assert!(
        r.messages()
            .iter()
            .any(|(_, m)| m.contains("discarded again")),
        "{:?}",
        r.messages()
    );
}

#[test]
fn the_plant_integrates_at_large_start_times() {
    let run = |t0: f64| {
        let r = Raw::new(true);
        assert_eq!(r.enter_init(t0, t0 + 15.0), fmi3OK);
        assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
        for k in 0..100 {
            let (t, t1) = (t0 + k as f64 * T_S, t0 + (k + 1) as f64 * T_S);
            assert_eq!(
                r.do_step(t, t1 - t),
                fmi3OK,
                "t0 = {t0}: {:?}",
                r.messages()
            );
        }
        r.f64s(vr::Q, M)
    };
    let q0 = run(0.0);
    for t0 in [1.7e9, 1e12] {
        let q = run(t0);
        // the same motion: the plant's dynamics do not depend on the clock; at
        // 1e12 s the times are resolved to 1.2e-4 s, so the steps are 2.93 or
        // 3.05 ms instead of 3 ms and the motion differs by that much
        let err = q
            .iter()
            .zip(&q0)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let tol = if t0 > 1e10 { 1e-3 } else { 1e-6 };
        assert!(err < tol, "t0 = {t0}: q {q:?} against {q0:?}");
    }
}

#[test]
fn a_step_below_the_time_resolution_is_refused() {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(1e12, 1e12 + 15.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.do_step(1e12, 1e-6), fmi3Error);
    assert!(
        r.messages()
            .iter()
            .any(|(s, m)| *s == fmi3Error && m.contains("cannot be represented")),
        "{:?}",
        r.messages()
    );
    assert_eq!(r.do_step(1e12, T_S), fmi3OK, "{:?}", r.messages());
}
