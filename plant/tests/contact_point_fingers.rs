//! Contact model and integrators with the point-finger stand-in hand.
#![allow(non_snake_case)]
mod common;
use common::*;
use hand_object_plant::*;
use nalgebra::{UnitQuaternion, Vector3, Vector6};

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

#[test]
fn object_without_contact_falls_as_the_analytic_solution() {
    let model = PlantModel::new(
        config(paper_box(), contact(0.9, true), G, vec![]),
        point_hand(3),
    )
    .unwrap();
    let far = [10.0, 10.0, 10.0, 20.0, 20.0, 20.0, 30.0, 30.0, 30.0];
    let p0 = Vector3::new(0.1, -0.2, 1.0);
    let v0 = Vector3::new(0.3, 0.0, 2.0);
    let w0 = Vector3::new(1.5, 0.0, 0.0); // spin about the principal x axis
    let mut o = ObjectState::at_rest(p0, UnitQuaternion::identity());
    o.v_P_m_per_s = v0;
    o.w_P_rad_per_s = w0;
    let mut st = model.initial_state(&far, &[0.0; 9], o).unwrap();
    let mut ws = model.workspace();
    let inp = PlantInput {
        u_Nm: (0..9).map(|j| -M_TIP * G[j % 3]).collect(), // fingers float
        w_extra_P: Vector6::zeros(),
    };
    let dt = 0.003;
    let mut max_err: f64 = 0.0;
    let mut max_rot: f64 = 0.0;
    for k in 1..=1000 {
        model.step(&mut st, &mut ws, &inp, dt).unwrap();
        let t = k as f64 * dt;
        let p = p0 + v0 * t + G * (0.5 * t * t);
        max_err = max_err.max((st.object.p_P_m - p).norm());
        let R = UnitQuaternion::from_scaled_axis(w0 * t);
        max_rot = max_rot.max(st.object.q_PO.angle_to(&R));
        assert!(st.reports.iter().all(|r| !r.active));
    }
    // RK4 is exact on the quadratic; rounding only
    assert!(max_err < 1e-10, "position error {max_err}");
    assert!(max_rot < 1e-10, "rotation error {max_rot}");
    assert!((st.object.w_P_rad_per_s - w0).norm() < 1e-12);
    // the fingers stayed where they were (gravity compensated, no contact)
    assert!((st.q[0] - 10.0).abs() < 1e-12);
}

#[test]
fn point_finger_without_contact_follows_its_damped_dynamics() {
    let model = PlantModel::new(
        config(paper_box(), contact(0.9, true), G, vec![]),
        point_hand(1),
    )
    .unwrap();
    let q0 = [5.0, 5.0, 5.0];
    let st0 = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    let mut st = model.initial_state(&q0, &[0.0; 3], st0).unwrap();
    let mut ws = model.workspace();
    let u = [0.2, -0.1, 0.0];
    let inp = PlantInput {
        u_Nm: u.to_vec(),
        w_extra_P: Vector6::zeros(),
    };
    let (m, b) = (M_TIP, 0.001);
    for _ in 0..1000 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
    }
    let t: f64 = 3.0;
    for k in 0..3 {
        let a = u[k] / m + G[k];
        let vinf = a * m / b;
        let tau = m / b;
        let v = vinf * (1.0 - (-t / tau).exp());
        let x = q0[k] + vinf * (t - tau * (1.0 - (-t / tau).exp()));
        assert!((st.qd[k] - v).abs() < 1e-9 * (1.0 + v.abs()), "v {k}");
        assert!((st.q[k] - x).abs() < 1e-9 * (1.0 + x.abs()), "x {k}");
    }
}

fn hold_drift(enforced: bool, integrator: Integrator) -> (f64, f64, f64) {
    // 0.05 kg box, gravity and the paper's 1 N step: 1.49 N shared by three contacts,
    // f_n = 3 N (thumb 6 N) → β ≈ 0.04–0.1, well inside μ = 0.9.
    let model = PlantModel::new(
        config(
            paper_box(),
            contact(0.9, enforced),
            G,
            step_wrench([0.0, 0.0, -1.0, 0.0, 0.0, 0.0]),
        ),
        point_hand(3),
    )
    .unwrap()
    .with_integrator(integrator);
    let mut st = pinch(&model, 0.4, 3.0);
    let mut hold = HoldingController::hold_state(&model, &st, 500.0, 5.0, 1.0).unwrap();
    let dt = 0.003;
    let mut p_ref = Vector3::zeros();
    let mut rel_ref = Vector3::zeros();
    let (mut drift, mut rel_drift, mut beta_max) = (0.0f64, 0.0f64, 0.0f64);
    run_hold(&model, &mut st, &mut hold, dt, 5000, |k, s| {
        let c = (Vector3::new(s.q[0], s.q[1], s.q[2])
            + Vector3::new(s.q[3], s.q[4], s.q[5])
            + Vector3::new(s.q[6], s.q[7], s.q[8]))
            / 3.0;
        let rel = s.object.p_P_m - c;
        if k == 333 {
            p_ref = s.object.p_P_m;
            rel_ref = rel;
        }
        if k > 333 {
            drift = drift.max((s.object.p_P_m - p_ref).norm());
            rel_drift = rel_drift.max((rel - rel_ref).norm());
        }
        for r in &s.reports {
            assert!(r.active && !r.slipping);
            beta_max = beta_max.max(r.beta);
        }
    });
    (drift, rel_drift, beta_max)
}

#[test]
fn static_pinch_inside_the_cones_holds_without_creep() {
    for integrator in COMPLIANT_INTEGRATORS {
        let (drift, rel, beta) = hold_drift(true, integrator);
        println!(
            "{integrator:?}: drift after 1 s settling: object {drift:.3e} m, object vs fingertips {rel:.3e} m, beta max {beta:.3}"
        );
        assert!(drift < 1e-4 && rel < 1e-4);
        assert!(beta < 0.5);
    }
}

/// The compliant contacts' integrators: the RK4 of `common::config` and the linearly
/// implicit ROS2 with 1 ms substeps.
const COMPLIANT_INTEGRATORS: [Integrator; 2] = [
    Integrator::Rk4Substeps(12),
    Integrator::Ros2MaxSubstep(1e-3),
];

/// Ramped tangential load until the contacts slip: slip starts when β reaches μ, with
/// either integrator of the compliant contacts.
#[test]
fn slip_starts_when_beta_reaches_mu() {
    for integrator in COMPLIANT_INTEGRATORS {
        slip_onset(integrator);
    }
}

fn slip_onset(integrator: Integrator) {
    let mu = 0.5;
    let ramp = vec![WrenchEvent::Ramp {
        t0_s: 0.0,
        t1_s: 3.0,
        w: Vector6::new(0.0, 0.0, -12.0, 0.0, 0.0, 0.0),
    }];
    let mk = |enf| {
        PlantModel::new(
            config(
                paper_box(),
                contact(mu, enf),
                Vector3::zeros(),
                ramp.clone(),
            ),
            point_hand(3),
        )
        .unwrap()
    };
    let (capped, ideal) = (mk(true).with_integrator(integrator), mk(false));
    let mut a = pinch(&capped, 0.4, 3.0);
    let mut b = pinch(&ideal, 0.4, 3.0);
    let (mut wsa, mut wsb) = (capped.workspace(), ideal.workspace());
    let mut ha = HoldingController::hold_state(&capped, &a, 500.0, 5.0, 1.0).unwrap();
    let mut hb = ha.clone();
    let mut inp = PlantInput::zeros(9);
    let dt = 0.003;
    let mut t_cross = None; // ideal: first step with max β ≥ μ
    let mut t_slip = None; // capped: first step reporting a slip
    let mut beta_before = 0.0;
    for k in 1..=1000 {
        hb.torques(&ideal, &b, &mut wsb, &mut inp.u_Nm).unwrap();
        ideal.step(&mut b, &mut wsb, &inp, dt).unwrap();
        ha.torques(&capped, &a, &mut wsa, &mut inp.u_Nm).unwrap();
        capped.step(&mut a, &mut wsa, &inp, dt).unwrap();
        let bmax = b.reports.iter().map(|r| r.beta).fold(0.0, f64::max);
        if t_cross.is_none() && bmax >= mu {
            t_cross = Some(k);
        }
        if t_slip.is_none() {
            if a.reports.iter().any(|r| r.slipping) {
                t_slip = Some(k);
            } else {
                beta_before = a.reports.iter().map(|r| r.beta).fold(0.0, f64::max);
            }
        }
    }
    let (tc, ts) = (t_cross.unwrap(), t_slip.unwrap());
    println!(
        "{integrator:?}: beta crosses mu at step {tc}, slip at step {ts}, beta one step before slip {beta_before:.5}"
    );
    assert!((tc as i64 - ts as i64).abs() <= 1, "onset {tc} vs {ts}");
    assert!(beta_before <= mu && beta_before > mu - 0.01);
    // after the onset the object really slides (the ideal one does not)
    assert!(
        a.object.p_P_m.z < b.object.p_P_m.z - 0.05,
        "capped {} ideal {}",
        a.object.p_P_m.z,
        b.object.p_P_m.z
    );
}

#[test]
fn load_outside_the_cones_drops_the_object() {
    for integrator in COMPLIANT_INTEGRATORS {
        drops(integrator);
    }
}

fn drops(integrator: Integrator) {
    let model = PlantModel::new(
        config(
            paper_box(),
            contact(0.3, true),
            G,
            step_wrench([0.0, 0.0, -5.0, 0.0, 0.0, 0.0]),
        ),
        point_hand(3),
    )
    .unwrap()
    .with_integrator(integrator);
    let mut st = pinch(&model, 0.4, 2.0);
    let mut hold = HoldingController::hold_state(&model, &st, 500.0, 5.0, 1.0).unwrap();
    let mut slipped = false;
    run_hold(&model, &mut st, &mut hold, 0.003, 300, |_, s| {
        slipped |= s.reports.iter().any(|r| r.slipping);
    });
    assert!(slipped);
    // 5.5 N down vs at most 0.3·(2+2+4) = 2.4 N of friction
    assert!(
        st.object.p_P_m.z < -0.3,
        "{integrator:?}: z = {}",
        st.object.p_P_m.z
    );
}

#[test]
fn two_runs_give_identical_bits() {
    let run = || {
        let model = PlantModel::new(
            config(
                paper_box(),
                contact(0.9, true),
                G,
                step_wrench([0.3, 0.0, -1.0, 0.0, 0.05, 0.0]),
            ),
            point_hand(3),
        )
        .unwrap();
        let mut st = pinch(&model, 0.4, 3.0);
        let mut hold = HoldingController::hold_state(&model, &st, 500.0, 5.0, 0.7).unwrap();
        run_hold(&model, &mut st, &mut hold, 0.003, 500, |_, _| {});
        st
    };
    let (a, b) = (run(), run());
    assert!(a == b);
    let bits = |s: &PlantState| {
        s.q.iter()
            .chain(s.qd.iter())
            .chain(s.object.p_P_m.iter())
            .chain(s.object.q_PO.coords.iter())
            .map(|v| v.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn non_finite_inputs_are_rejected_and_leave_the_state_untouched() {
    let model = PlantModel::new(
        config(paper_box(), contact(0.9, true), G, vec![]),
        point_hand(3),
    )
    .unwrap();
    let mut st = pinch(&model, 0.4, 3.0);
    let mut ws = model.workspace();
    let before = st.clone();
    let mut inp = PlantInput::zeros(9);
    inp.u_Nm[4] = f64::NAN;
    let e = model.step(&mut st, &mut ws, &inp, 0.003).unwrap_err();
    assert!(e.to_string().contains("u_Nm[4]"), "{e}");
    assert!(st == before);
    let inp = PlantInput::zeros(8);
    let e = model.step(&mut st, &mut ws, &inp, 0.003).unwrap_err();
    assert!(e.to_string().contains("u_Nm"), "{e}");
    let inp = PlantInput::zeros(9);
    for dt in [0.0, -1.0, f64::INFINITY, f64::NAN] {
        assert!(model.step(&mut st, &mut ws, &inp, dt).is_err());
    }
    let mut inp = PlantInput::zeros(9);
    inp.w_extra_P[5] = f64::INFINITY;
    let e = model.step(&mut st, &mut ws, &inp, 0.003).unwrap_err();
    assert!(e.to_string().contains("w_extra_P"), "{e}");
    // a huge torque that makes the integration blow up: error, state unchanged
    let mut inp = PlantInput::zeros(9);
    inp.u_Nm[0] = 1e308;
    assert!(model.step(&mut st, &mut ws, &inp, 0.003).is_err());
    assert!(st == before);
    // a corrupted state is refused too
    let mut bad = st.clone();
    bad.q[2] = f64::NAN;
    let e = model
        .step(&mut bad, &mut ws, &PlantInput::zeros(9), 0.003)
        .unwrap_err();
    assert!(e.to_string().contains("state.q[2]"), "{e}");
}

#[test]
fn contact_breaks_and_makes_again_with_a_fresh_anchor() {
    // one fingertip pressed on top of a fixed box, pulled away, pushed back
    let fixed = ObjectParams::new(
        Shape::Box {
            size_m: Vector3::new(1.0, 1.0, 0.2),
        },
        1.0,
        None,
        true,
    )
    .unwrap();
    let model = PlantModel::new(
        config(fixed, contact(0.5, true), Vector3::zeros(), vec![]),
        point_hand(1),
    )
    .unwrap();
    let z0 = 0.1 + R_TIP - 1e-4;
    let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    let mut st = model.initial_state(&[0.0, 0.0, z0], &[0.0; 3], o).unwrap();
    let mut ws = model.workspace();
    assert!(st.reports[0].active);
    // slide sideways while pressing: anchor builds up
    let mut inp = PlantInput::zeros(3);
    inp.u_Nm = vec![2.0, 0.0, -3.0];
    for _ in 0..50 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
    }
    assert!(st.reports[0].active && st.reports[0].slipping);
    assert!(st.contacts[0].anchor_O_m.norm() > 0.0);
    // lift off
    inp.u_Nm = vec![0.0, 0.0, 5.0];
    let mut opened = false;
    for _ in 0..20 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
        if !st.reports[0].active {
            opened = true;
            assert_eq!(st.contacts[0].anchor_O_m, Vector3::zeros());
            assert_eq!(st.contacts[0].mode, Mode::Open);
        }
    }
    assert!(opened);
    // push back down: contact made again
    inp.u_Nm = vec![0.0, 0.0, -5.0];
    let mut remade = false;
    for _ in 0..300 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
        remade |= st.reports[0].active;
    }
    assert!(remade && st.reports[0].active);
}
