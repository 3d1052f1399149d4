//! The controller's clock semantics, parameters, status codes and FMU state
//! through the C ABI (the `fmi` crate has no FMU-state or interval API).

mod common;

use BlindGraspController::{M, N, status, vr};
use common::raw::Raw;
use fmi_layer::abi::{fmi3Error, fmi3OK, fmi3Warning};

const T_S: f64 = 0.003;

struct Sensors {
    q: Vec<f64>,
    ng: Vec<f64>,
    p: Vec<f64>,
    valid: Vec<bool>,
}

fn sensors() -> Sensors {
    let (q, ng, p, valid) = common::initial_sensors();
    Sensors { q, ng, p, valid }
}

/// q of tick k: the initial q, slightly moved so that the PID state evolves.
fn q_at(s: &Sensors, k: usize) -> Vec<f64> {
    s.q.iter()
        .enumerate()
        .map(|(j, q)| q + 1e-3 * ((k as f64) * 0.37 + j as f64).sin())
        .collect()
}

fn started(params: impl FnOnce(&Raw)) -> Raw {
    let r = Raw::new(true);
    params(&r);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    r
}

/// One tick k (Event Mode entered unless `first`), both clocks, then Step Mode and
/// one doStep; returns tau read while the clock was active and the status.
fn tick(r: &Raw, s: &Sensors, k: usize, first: bool, contacts: bool) -> (Vec<f64>, i32) {
    if !first {
        assert_eq!(r.enter_event(), fmi3OK);
    }
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    if contacts {
        assert_eq!(r.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
        assert_eq!(r.set_f64(vr::P_FC, &s.p), fmi3OK);
        assert_eq!(r.set_bool(vr::CONTACT_VALID, &s.valid), fmi3OK);
    }
    assert_eq!(r.set_f64(vr::Q, &q_at(s, k)), fmi3OK);
    assert_eq!(r.set_f64(vr::N_G, &s.ng), fmi3OK);
    let tau = r.f64s(vr::TAU, M);
    let st = r.i32(vr::SOLVER_STATUS);
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK);
    (tau, st)
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn interval_comes_from_sample_period() {
    let r = Raw::new(true);
    assert_eq!(r.set_f64(vr::SAMPLE_PERIOD, &[0.002]), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    let (st, x) = r.interval(vr::JOINTS_CLOCK);
    assert_eq!(st, fmi3OK);
    assert_eq!(x, 0.002);
    let r = started(|_| {});
    let _ = r;
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.interval(vr::JOINTS_CLOCK), (fmi3OK, 0.003));
}

#[test]
fn ticks_commit_once_and_hold() {
    let s = sensors();
    let r = started(|_| {});
    let mut taus = Vec::new();
    for k in 0..6 {
        let (tau, st) = tick(&r, &s, k, k == 0, true);
        assert_eq!(st, status::SOLVED);
        assert_eq!(r.f64s(vr::TAU_HOLD, M), tau);
        assert_eq!(r.u64(vr::TICK_COUNT), k as u64 + 1);
        taus.push(tau);
    }
    // contacts latched: ticks without a contacts tick use the latched sample
    let (tau, st) = tick(&r, &s, 6, false, false);
    assert_eq!(st, status::SOLVED);
    assert!(tau.iter().all(|x| x.is_finite()));
    let age = r.f64s(vr::CONTACT_SAMPLE_AGE, 1)[0];
    assert!((age - T_S).abs() < 1e-12, "{age}");
    // reading tau twice in one tick, and tau_hold and diagnostics in between,
    // does not advance the law: a second instance without the extra reads agrees
    let r2 = started(|_| {});
    for (k, t) in taus.iter().enumerate() {
        if k > 0 {
            assert_eq!(r2.enter_event(), fmi3OK);
        }
        assert_eq!(r2.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
        assert_eq!(r2.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
        assert_eq!(r2.set_f64(vr::P_FC, &s.p), fmi3OK);
        assert_eq!(r2.set_bool(vr::CONTACT_VALID, &s.valid), fmi3OK);
        assert_eq!(r2.set_f64(vr::Q, &q_at(&s, k)), fmi3OK);
        assert_eq!(r2.set_f64(vr::N_G, &s.ng), fmi3OK);
        for _ in 0..3 {
            assert_eq!(&r2.f64s(vr::TAU, M), t);
            r2.f64s(vr::TASK_ERROR, 6);
            assert_eq!(r2.set_f64(vr::N_G, &s.ng), fmi3OK); // same value again
        }
        assert_eq!(r2.update(), fmi3OK);
        assert_eq!(r2.enter_step(), fmi3OK);
        assert_eq!(r2.do_step(k as f64 * T_S, T_S), fmi3OK);
    }
}

#[test]
fn changed_inputs_within_a_tick_recompute_from_the_committed_state() {
    let s = sensors();
    let plain = started(|_| {});
    let changed = started(|_| {});
    let mut a = Vec::new();
    let mut b = Vec::new();
    for k in 0..5 {
        a.push(tick(&plain, &s, k, k == 0, true).0);
        // `changed` first sees a wrong q, reads tau, then the right q
        let r = &changed;
        if k > 0 {
            assert_eq!(r.enter_event(), fmi3OK);
        }
        assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
        assert_eq!(r.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
        assert_eq!(r.set_f64(vr::P_FC, &s.p), fmi3OK);
        assert_eq!(r.set_bool(vr::CONTACT_VALID, &s.valid), fmi3OK);
        assert_eq!(r.set_f64(vr::N_G, &s.ng), fmi3OK);
        assert_eq!(r.set_f64(vr::Q, &q_at(&s, k + 100)), fmi3OK);
        let wrong = r.f64s(vr::TAU, M);
        assert_eq!(r.set_f64(vr::Q, &q_at(&s, k)), fmi3OK);
        let right = r.f64s(vr::TAU, M);
        assert_ne!(wrong, right);
        assert_eq!(r.update(), fmi3OK);
        assert_eq!(r.enter_step(), fmi3OK);
        assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK);
        b.push(right);
    }
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn fmu_state_restore_and_rerun_is_identical() {
    let s = sensors();
    let r = started(|_| {});
    for k in 0..10 {
        tick(&r, &s, k, k == 0, true);
    }
    let st = r.get_state();
    let run = |r: &Raw| -> Vec<Vec<f64>> {
        (10..25)
            .map(|k| {
                let (mut tau, code) = tick(r, &s, k, false, k % 3 == 0);
                tau.extend(r.f64s(vr::TASK_STATE, 6));
                tau.extend(r.f64s(vr::TASK_ERROR, 6));
                tau.extend(r.f64s(vr::PLANNED_CONTACT_FORCES, 3 * N));
                tau.push(f64::from(code));
                tau.push(r.u64(vr::TICK_COUNT) as f64);
                tau
            })
            .collect()
    };
    let first = run(&r);
    assert_eq!(r.set_state(st), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.u64(vr::TICK_COUNT), 10);
    let again = run(&r);
    assert_eq!(bits(&first), bits(&again));
    // serialised into a fresh instance with other parameters
    let bytes = r.serialize(st);
    r.free_state(st);
    let r2 = started(|r| {
        assert_eq!(r.set_i64(vr::LAW, 0), fmi3OK);
    });
    let (code, st2) = r2.deserialize(&bytes);
    assert_eq!(code, fmi3OK);
    assert_eq!(r2.set_state(st2), fmi3OK, "{:?}", r2.messages());
    let third = run(&r2);
    assert_eq!(bits(&first), bits(&third));
    r2.free_state(st2);
}

#[test]
fn invalid_parameters_fail_exit_initialization_naming_the_parameter() {
    type Setter = Box<dyn Fn(&Raw)>;
    let cases: [(&str, Setter); 5] = [
        (
            "Kp",
            Box::new(|r: &Raw| assert_eq!(r.set_f64(vr::KP, &[0.0; 6]), fmi3OK)),
        ),
        (
            "mu_hat",
            Box::new(|r: &Raw| assert_eq!(r.set_f64(vr::MU_HAT, &[-1.0]), fmi3OK)),
        ),
        (
            "rolling_angle",
            Box::new(|r: &Raw| assert_eq!(r.set_f64(vr::ROLLING_ANGLE, &[1.2]), fmi3OK)),
        ),
        (
            "tau_min",
            Box::new(|r: &Raw| {
                assert_eq!(r.set_f64(vr::TAU_MIN, &[1.0; M]), fmi3OK);
                assert_eq!(r.set_f64(vr::TAU_MAX, &[0.5; M]), fmi3OK);
            }),
        ),
        (
            "length_scale",
            Box::new(|r: &Raw| assert_eq!(r.set_f64(vr::LENGTH_SCALE, &[0.0]), fmi3OK)),
        ),
    ];
    for (name, set) in cases {
        let r = Raw::new(true);
        set(&r);
        assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
        assert_eq!(r.exit_init(), fmi3Error, "{name}");
        let m: Vec<String> = r
            .messages()
            .into_iter()
            .filter(|(s, _)| *s == fmi3Error)
            .map(|(_, m)| m)
            .collect();
        assert!(
            m.iter().any(|m| m.contains(&format!("`{name}"))),
            "{name}: {m:?}"
        );
    }
}

/// `tangent_reference` through the C ABI: the value set reaches the law (the paper's
/// initial grasp, where the palm's z and the task frame's ρ_z differ), `palm` is the
/// default bit for bit, and a value outside the enumeration is refused at the set.
#[test]
fn tangent_reference_is_set_through_the_abi_and_reaches_the_law() {
    use BlindGraspController::tangent_reference::{PALM, TASK_NORMAL};
    let s = sensors();
    let run = |reference: Option<i64>| -> Vec<Vec<f64>> {
        let r = started(|r| {
            if let Some(x) = reference {
                assert_eq!(r.set_i64(vr::TANGENT_REFERENCE, x), fmi3OK);
            }
        });
        (0..5)
            .map(|k| {
                let (tau, st) = tick(&r, &s, k, k == 0, true);
                assert_eq!(st, status::SOLVED, "tick {k}");
                tau
            })
            .collect()
    };
    let (default, palm, task) = (run(None), run(Some(PALM)), run(Some(TASK_NORMAL)));
    assert_eq!(bits(&default), bits(&palm), "the start value is palm");
    let d = default
        .iter()
        .flatten()
        .zip(task.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        d > 1e-6,
        "task_normal did not reach the law (max tau diff {d})"
    );
    // not an item: refused at the set, the value unchanged
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.set_i64(vr::TANGENT_REFERENCE, 2), fmi3Error);
    assert!(
        r.messages()
            .iter()
            .any(|(st, m)| *st == fmi3Error && m.contains("tangent_reference")),
        "{:?}",
        r.messages()
    );
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
}

#[test]
fn bad_statuses_give_a_safe_tau_and_are_logged_once_per_episode() {
    let s = sensors();
    // no contacts_clock tick yet: contacts invalid, tau = 0 (no law torque yet)
    let r = started(|_| {});
    for k in 0..4 {
        let (tau, st) = tick(&r, &s, k, k == 0, false);
        assert_eq!(st, status::CONTACT_INVALID);
        assert_eq!(tau, vec![0.0; M]);
    }
    let (tau, st) = tick(&r, &s, 4, false, true);
    assert_eq!(st, status::SOLVED);
    assert!(tau.iter().any(|x| *x != 0.0));
    // invalid contact flags again: the safe output holds the last law torque
    let mut bad = sensors();
    bad.valid[1] = false;
    let (tau2, st) = tick(&r, &bad, 5, false, true);
    assert_eq!(st, status::CONTACT_INVALID);
    assert_eq!(tau2, tau);
    let warnings: Vec<String> = r
        .messages()
        .into_iter()
        .filter(|(s, m)| *s == fmi3Warning && m.contains("solver_status 22"))
        .map(|(_, m)| m)
        .collect();
    assert_eq!(warnings.len(), 2, "{warnings:?}"); // two episodes, one line each

    // a torque box that gravity compensation alone violates: QP unsolvable
    let r = started(|r| {
        assert_eq!(r.set_f64(vr::TAU_MIN, &[-1e-6; M]), fmi3OK);
        assert_eq!(r.set_f64(vr::TAU_MAX, &[1e-6; M]), fmi3OK);
    });
    let (tau, st) = tick(&r, &s, 0, true, true);
    assert!(
        (10..=13).contains(&st) || st == status::WRENCH_RELAXED || st == status::MARGIN_RELAXED,
        "{st}"
    );
    assert!(tau.iter().all(|x| x.is_finite() && x.abs() <= 1e-6));
}

/// A sensor fault reaches the controller through `fmi3SetFloat64` (the sensor
/// inputs accept non-finite values): a documented status and a finite, safe tau,
/// then recovery when the sensor is good again.
#[test]
fn non_finite_sensor_values_give_a_status_and_a_safe_tau_through_the_c_abi() {
    let s = sensors();
    let r = started(|_| {});
    let (tau0, st) = tick(&r, &s, 0, true, true);
    assert_eq!(st, status::SOLVED);
    let mut bad = sensors();
    bad.q[4] = f64::NAN;
    let (tau1, st) = tick_with_q(&r, &bad, 1);
    assert_eq!(st, status::Q_NON_FINITE, "{:?}", r.messages());
    assert!(tau1.iter().all(|x| x.is_finite()));
    assert_eq!(tau1, tau0, "the safe output holds the last law torque");
    bad.q[4] = f64::INFINITY;
    let (tau2, st) = tick_with_q(&r, &bad, 2);
    assert_eq!(st, status::Q_NON_FINITE);
    assert_eq!(tau2, tau0);
    let (_, st) = tick(&r, &s, 3, false, false);
    assert_eq!(st, status::SOLVED, "recovers with good sensors");
}

/// As [`tick`] without a contacts tick, with `s.q` as given (no perturbation).
fn tick_with_q(r: &Raw, s: &Sensors, k: usize) -> (Vec<f64>, i32) {
    assert_eq!(r.enter_event(), fmi3OK);
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    assert_eq!(r.set_f64(vr::Q, &s.q), fmi3OK, "non-finite q is accepted");
    assert_eq!(r.set_f64(vr::N_G, &s.ng), fmi3OK);
    let tau = r.f64s(vr::TAU, M);
    let st = r.i32(vr::SOLVER_STATUS);
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK);
    (tau, st)
}

#[test]
fn clocked_variables_without_their_clock_are_errors() {
    let s = sensors();
    let r = started(|_| {});
    // Event Mode at t0, no clock set yet
    assert_eq!(r.set_f64(vr::Q, &s.q), fmi3Error);
    assert_eq!(r.get_f64(vr::TAU, M).0, fmi3Error);
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    assert_eq!(r.set_f64(vr::P_FC, &s.p), fmi3Error); // contacts_clock inactive
    assert_eq!(r.set_f64(vr::Q, &s.q), fmi3OK);
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.get_f64(vr::TAU, M).0, fmi3Error);
    assert_eq!(r.set_f64(vr::Q, &s.q), fmi3Error);
    assert_eq!(r.do_step(0.0, T_S), fmi3OK);
    assert_eq!(r.u64(vr::TICK_COUNT), 1);
}
