//! Bonded contacts (`friction_enforced = false`, the paper's method): constraint
//! forces instead of contact springs (`src/bond.rs`).
#![allow(non_snake_case)]
mod common;
use common::*;
use hand_object_plant::*;
use nalgebra::{Vector3, Vector6};

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

fn bonded_model(g: Vector3<f64>, damping: f64) -> PlantModel {
    let mut cfg = config(paper_box(), contact(0.9, false), g, vec![]);
    cfg.joint_damping_Nms_per_rad = damping;
    PlantModel::new(cfg, point_hand(3)).unwrap()
}

fn momentum(st: &PlantState) -> Vector3<f64> {
    let mut p = st.object.v_P_m_per_s * paper_box().mass_kg;
    for i in 0..3 {
        p += Vector3::new(st.qd[3 * i], st.qd[3 * i + 1], st.qd[3 * i + 2]) * M_TIP;
    }
    p
}

/// Bond forces are internal: with no gravity, torque or damping the total momentum of
/// fingers + object is conserved while the moving object drags the resting fingers
/// along, and the contacts neither open nor slide.
#[test]
fn bonds_conserve_momentum_and_hold_the_contacts() {
    let model = bonded_model(Vector3::zeros(), 0.0);
    let mut st = pinch(&model, 0.4, 1.0);
    let mut ws = model.workspace();
    let pen0: Vec<f64> = st.reports.iter().map(|r| r.penetration_m).collect();
    st.object.v_P_m_per_s = Vector3::new(0.1, 0.05, -0.02);
    st.object.w_P_rad_per_s = Vector3::new(0.0, 0.0, 0.2);
    model.refresh(&mut st, &mut ws).unwrap();
    let p0 = momentum(&st);
    let inp = PlantInput::zeros(9);
    for _ in 0..300 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
        assert!(
            (momentum(&st) - p0).norm() < 1e-10,
            "{:?}",
            momentum(&st) - p0
        );
        assert!(st.reports.iter().all(|r| r.active));
    }
    // after the 5 ms Baumgarte transient, the contact points move together
    for (i, r) in st.reports.iter().enumerate() {
        assert!((r.penetration_m - pen0[i]).abs() < 1e-5, "contact {i}");
        assert!(st.contacts[i].anchor_O_m.norm() < 2e-3, "contact {i}");
        assert!(!r.slipping);
    }
    // the fingers were dragged: every one moves
    for i in 0..3 {
        assert!(st.qd[3 * i].abs() > 1e-3, "finger {i}");
    }
}

/// Static hold: the fingers' torques carry their own weight and a share of the box's
/// (1/4, 1/4, 1/2: no moment about the box's centre); the bond forces then carry the box's weight exactly, and the squeeze the
/// torques apply is what the contacts report.
#[test]
fn bond_forces_carry_the_weight_of_a_held_object() {
    let model = bonded_model(G, 0.001);
    let mut st = pinch(&model, 0.4, 1.0);
    let mut ws = model.workspace();
    let w_o = paper_box().mass_kg * 9.81;
    let squeeze = 1.0;
    // finger 1, 2 on +y, finger 3 on −y: push −y / −y / +2y, and lift the box
    let push = [-squeeze, -squeeze, 2.0 * squeeze];
    let lift = [0.25 * w_o, 0.25 * w_o, 0.5 * w_o];
    let mut u = vec![0.0; 9];
    for i in 0..3 {
        u[3 * i + 1] = push[i];
        u[3 * i + 2] = M_TIP * 9.81 + lift[i];
    }
    let inp = PlantInput {
        u_Nm: u,
        w_extra_P: Vector6::zeros(),
    };
    // rigid bonds: the static forces hold from the first step (squeezing with fixed
    // world-frame forces is unstable about the box's long axis, so only a short hold)
    for _ in 0..10 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
    }
    let total: Vector3<f64> = st.reports.iter().map(|r| r.f_P_N).sum();
    assert!(
        (total - Vector3::new(0.0, 0.0, w_o)).norm() < 1e-5,
        "{total:?}"
    );
    for (i, r) in st.reports.iter().enumerate() {
        assert!(
            (r.f_C_N.z - push[i].abs()).abs() < 1e-5,
            "contact {i}: {:?}",
            r.f_C_N
        );
        let beta = lift[i] / push[i].abs();
        assert!((r.beta - beta).abs() < 1e-5, "contact {i}");
    }
    assert!(
        st.object.v_P_m_per_s.norm() < 1e-4,
        "{:?}",
        st.object.v_P_m_per_s
    );
}

/// A finger that pulls away stays bonded: the contact reports a pulling (negative)
/// normal force and β = ∞, which is how the paper's method shows a grasp that a real
/// contact would have lost.
#[test]
fn a_pulling_finger_stays_bonded_and_reports_infinite_required_friction() {
    let model = bonded_model(Vector3::zeros(), 0.001);
    let mut st = pinch(&model, 0.4, 1.0);
    let mut ws = model.workspace();
    let mut u = vec![0.0; 9];
    u[1] = 0.5; // finger 1 pulls away from the +y face
    let inp = PlantInput {
        u_Nm: u,
        w_extra_P: Vector6::zeros(),
    };
    for _ in 0..100 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
    }
    let r = &st.reports[0];
    assert!(r.active && r.f_C_N.z < 0.0, "{:?}", r.f_C_N);
    assert!(r.beta.is_infinite());
    assert!(st.reports.iter().all(|r| r.active));
}

/// The same pull with friction enforced (compliant, unilateral contacts) opens the
/// contact.
#[test]
fn the_same_pull_opens_a_real_contact() {
    let mut cfg = config(paper_box(), contact(0.9, true), Vector3::zeros(), vec![]);
    cfg.joint_damping_Nms_per_rad = 0.001;
    let model = PlantModel::new(cfg, point_hand(3)).unwrap();
    let mut st = pinch(&model, 0.4, 1.0);
    let mut ws = model.workspace();
    let mut u = vec![0.0; 9];
    u[1] = 0.5;
    let inp = PlantInput {
        u_Nm: u,
        w_extra_P: Vector6::zeros(),
    };
    for _ in 0..100 {
        model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
    }
    assert!(!st.reports[0].active);
}

/// On the Allegro paper grasp with bonded contacts and no gravity or load, joint
/// torques that apply a pure internal force (a squeeze in the null space of the grasp
/// map: equal and opposite along the line between two contacts) move nothing: the
/// rigid hand-object system has only the object's six degrees of freedom, and an
/// internal force does no work on them. This is why laws B and C, which satisfy (14)
/// with different internal forces, give the same motion.
#[test]
fn internal_forces_do_not_move_a_bonded_allegro_grasp() {
    let sc = Scenario::by_name("paper-sim")
        .unwrap()
        .with_friction_enforced(false)
        .unwrap();
    assert!(!sc.model.config().contact.friction_enforced);
    // rebuilt from the file: the bonded integrator of paper-sim
    assert_eq!(
        sc.model.config().integrator,
        Integrator::Rk4MaxSubstep(0.003)
    );
    let mut cfg = sc.model.config().clone();
    cfg.wrench.clear();
    cfg.gravity_P_m_per_s2 = Vector3::zeros();
    cfg.joint_damping_Nms_per_rad = 0.0;
    let model = PlantModel::new(cfg, sc.model.hand().clone()).unwrap();
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    st.qd.iter_mut().for_each(|v| *v = 0.0);
    let p: Vec<Vector3<f64>> = st.reports.iter().map(|r| r.p_c_P_m).collect();
    let o0 = st.object;
    let mut max_move = 0.0f64;
    for (a, b, k) in [(0, 1, 2.0), (0, 2, 1.0), (1, 2, 3.0)] {
        let mut f = vec![Vector3::zeros(); 3];
        let d = (p[b] - p[a]).normalize() * k;
        f[a] = -d; // finger a pushes away from b into the object ...
        f[b] = d; // ... and b away from a: a squeeze, sum and moment zero
        let mut u = vec![0.0; 9];
        model
            .jacobian_transpose_times(&st, &mut ws, &p, &f, &mut u)
            .unwrap();
        let mut s = st.clone();
        let inp = PlantInput {
            u_Nm: u,
            w_extra_P: Vector6::zeros(),
        };
        for _ in 0..200 {
            model.step(&mut s, &mut ws, &inp, 0.003).unwrap();
        }
        max_move = max_move.max((s.object.p_P_m - o0.p_P_m).norm());
        let qd = s.qd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(qd < 1e-6, "pair ({a}, {b}): joint speed {qd}");
        // the contacts carry the squeeze
        let fc = s.reports[a].f_P_N;
        assert!(
            (fc - f[a]).norm() < 1e-6 * k,
            "pair ({a}, {b}): {fc:?} vs {:?}",
            f[a]
        );
    }
    assert!(max_move < 1e-6, "object moved {max_move} m");
}
