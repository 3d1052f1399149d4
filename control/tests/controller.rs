//! The hand-model layer: Controller::tick on the Allegro model (3 and 4 fingers).
#![allow(non_snake_case, clippy::needless_range_loop)]

use blind_grasp::demo::pinch_sensors;
use blind_grasp::{Controller, ControllerParams, InputError, LawKind, TickStatus, TorqueLimits};
use hand_model::{HandConfig, HandModel};
use nalgebra::{DVector, Point3};

fn hand(four: bool, scale: f64) -> HandModel {
    let cfg = if four {
        HandConfig::four_finger(scale)
    } else {
        HandConfig::paper_default(scale)
    };
    HandModel::allegro(&cfg).unwrap()
}

#[test]
fn tick_on_the_allegro_model_all_laws() {
    for four in [false, true] {
        for law in [
            LawKind::ConventionalCentroid,
            LawKind::ConventionalGfo,
            LawKind::Proposed,
        ] {
            let h = hand(four, 1.0);
            let q0 = h.nominal_q();
            let p = ControllerParams {
                law,
                epsilon: 0.3,
                torque_limits: TorqueLimits::Symmetric(0.7),
                ..ControllerParams::default()
            };
            let mut c = Controller::new(h.clone(), p).unwrap();
            let n = h.n_fingers();
            let m = h.n_joints();
            for k in 0..60 {
                let q: Vec<f64> = q0
                    .iter()
                    .enumerate()
                    .map(|(j, v)| v + 0.002 * ((k + j) as f64 * 0.1).sin())
                    .collect();
                let s = pinch_sensors(&h, &q).unwrap();
                let out = c.tick(&s).clone();
                // the synthetic motion is not a physical object motion, so the manipulation
                // wrench can leave the feasible set: any law output (solved or relaxed) is fine
                assert!(
                    out.status.is_law_output(),
                    "law {law:?} four={four} tick {k}: {:?}",
                    out.status
                );
                if k == 0 {
                    assert_eq!(out.status, TickStatus::Solved);
                }
                assert_eq!(out.u.len(), m);
                assert_eq!(out.z.len(), 3 * n);
                assert!(out.u.iter().all(|v| v.is_finite() && v.abs() <= 0.7 + 1e-9));
                if k == 0 {
                    // r latched to x(0): zero error, zero manipulation term
                    assert_eq!(out.e, nalgebra::Vector6::zeros());
                    assert_eq!(out.r, out.x);
                }
                // independent re-computation of (11)/(19): u = Ĵ_hᵀ f_c + ĝ
                let mut ws = h.workspace();
                h.forward_kinematics(&q, &mut ws).unwrap();
                let mut J = nalgebra::DMatrix::zeros(3 * n, m);
                h.contact_jacobian(&ws, &s.p_fc_F, &mut J).unwrap();
                let mut g = DVector::zeros(m);
                h.gravity_torques(&mut ws, &(s.n_g_P * 9.81), &mut g);
                let u = J.transpose() * &out.f_c + &g;
                if !out.diagnostics.saturated {
                    assert!((u - &out.u).amax() < 1e-9);
                }
                // the contact points fed to the law are on the hemispheres
                for i in 0..n {
                    let pc = ws.frames[i]
                        .X_PF
                        .transform_point(&Point3::from(s.p_fc_F[i]))
                        .coords;
                    assert!(
                        ((pc - ws.frames[i].p_t_P).norm() - h.fingertip_radius()).abs() < 1e-12
                    );
                }
                if law == LawKind::Proposed && out.status == TickStatus::Solved {
                    // (17): every contact pushes with at least ε/μ̃′ of normal force
                    for i in 0..n {
                        assert!(
                            out.z[3 * i + 2]
                                >= 0.3 / (0.9 * std::f64::consts::FRAC_1_SQRT_2) - 1e-6
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn paper_scale_ten_and_reference_change() {
    let h = hand(false, 10.0);
    let mut c = Controller::new(h.clone(), ControllerParams::default()).unwrap();
    let s = pinch_sensors(&h, &h.nominal_q()).unwrap();
    let o = c.tick(&s).clone();
    assert_eq!(o.status, TickStatus::Solved);
    let mut r = o.x;
    r[0] += 0.01;
    c.set_reference(r).unwrap();
    let o2 = c.tick(&s).clone();
    assert_eq!(o2.status, TickStatus::Solved);
    assert!((o2.e[0] + 0.01).abs() < 1e-12);
    // (12) at e = (−0.01, 0…): u_m,x = −K_p e − K_i T_s Σe − K_d/T_s Δe
    let expect = 10.02 * 0.01 + 4.0 * 0.003 * 0.01 + 4.05 / 0.003 * 0.01;
    assert!((o2.u_m[0] - expect).abs() < 1e-9);
    assert!(
        c.set_reference(nalgebra::Vector6::repeat(f64::NAN))
            .is_err()
    );
}

#[test]
fn invalid_sensors_give_error_status_and_safe_output() {
    let h = hand(false, 1.0);
    let mut c = Controller::new(h.clone(), ControllerParams::default()).unwrap();
    let good = pinch_sensors(&h, &h.nominal_q()).unwrap();
    let u0 = c.tick(&good).u.clone();
    let mut s = good.clone();
    s.q[2] = f64::NAN;
    let o = c.tick(&s);
    assert_eq!(
        o.status,
        TickStatus::InvalidInput(InputError::NonFinite("q"))
    );
    assert_eq!(o.u, u0);
    let mut s = good.clone();
    s.contact_valid[1] = false;
    assert_eq!(
        c.tick(&s).status,
        TickStatus::InvalidInput(InputError::ContactInvalid(1))
    );
    let mut s = good.clone();
    s.q[0] = 3.0;
    assert_eq!(
        c.tick(&s).status,
        TickStatus::InvalidInput(InputError::JointOutOfRange(0))
    );
    let mut s = good.clone();
    s.q = DVector::zeros(4);
    assert!(matches!(
        c.tick(&s).status,
        TickStatus::InvalidInput(InputError::Length { .. })
    ));
    let mut s = good.clone();
    s.n_g_P = nalgebra::Vector3::zeros();
    assert_eq!(
        c.tick(&s).status,
        TickStatus::InvalidInput(InputError::GravityDirection)
    );
    let mut s = good.clone();
    s.p_fc_F[0] *= 3.0;
    assert_eq!(
        c.tick(&s).status,
        TickStatus::InvalidInput(InputError::ContactOffFingertip)
    );
    assert_eq!(c.tick(&good).status, TickStatus::Solved);
}

/// `SafeOutput::HoldLast` keeps the last law torque through a short dropout
/// (`hold_last_max_s`, 0.1 s = 33 ticks at 3 ms), then falls back to gravity
/// compensation: a lost object must not leave the fingers pushing for ever. A valid
/// tick restarts the count.
#[test]
fn hold_last_falls_back_to_gravity_compensation_after_its_time_limit() {
    let h = hand(false, 1.0);
    let p = ControllerParams::default();
    assert_eq!(p.hold_last_max_s, 0.1);
    let mut c = Controller::new(h.clone(), p).unwrap();
    let good = pinch_sensors(&h, &h.nominal_q()).unwrap();
    let u_law = c.tick(&good).u.clone();
    let mut lost = good.clone();
    lost.contact_valid[0] = false;
    for k in 0..33 {
        assert_eq!(c.tick(&lost).u, u_law, "tick {k} holds");
    }
    // the gravity compensation of the last valid tick (the fingers stay up, no squeeze)
    let g = {
        let mut free = Controller::new(
            h.clone(),
            ControllerParams {
                safe_output: blind_grasp::SafeOutput::GravityCompensation,
                ..ControllerParams::default()
            },
        )
        .unwrap();
        free.tick(&good);
        free.tick(&lost).u.clone()
    };
    let u = c.tick(&lost).u.clone();
    assert_eq!(u, g);
    assert!((u.clone() - u_law.clone()).amax() > 1e-6);
    // a valid tick restarts the count
    let u_law2 = c.tick(&good).u.clone();
    assert_eq!(c.tick(&lost).u, u_law2);
    assert!((u_law2 - g).amax() > 1e-6);
    // ∞ holds for ever
    let mut c = Controller::new(
        h.clone(),
        ControllerParams {
            hold_last_max_s: f64::INFINITY,
            ..ControllerParams::default()
        },
    )
    .unwrap();
    let u_law = c.tick(&good).u.clone();
    for _ in 0..1000 {
        assert_eq!(c.tick(&lost).u, u_law);
    }
}
