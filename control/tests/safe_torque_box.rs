//! The safe output lies in the torque box (18) for every status that emits it, and a
//! box that excludes zero is refused at construction, naming the bound.
//!
//! INTERFACE.md: every status other than 0–2 emits the safe output — zero before the
//! first law tick, then the last law torque (or gravity compensation ĝ) clamped to
//! the box, never NaN.
#![allow(non_snake_case, clippy::needless_range_loop)]

use blind_grasp::demo::pinch_sensors;
use blind_grasp::{
    Controller, ControllerParams, InputError, LawKind, ParamError, QpFailure, SafeOutput,
    TickStatus, TorqueLimits,
};
use hand_model::{HandConfig, HandModel, HandSensors};
use nalgebra::Vector3;

fn hand() -> HandModel {
    HandModel::allegro(&HandConfig::paper_default(1.0)).unwrap()
}

fn per_joint(m: usize, lo: f64, hi: f64) -> TorqueLimits {
    TorqueLimits::PerJoint {
        min: vec![lo; m],
        max: vec![hi; m],
    }
}

fn field_of(e: &ParamError) -> &'static str {
    match e {
        ParamError::Invalid { field, .. } => field,
        other => panic!("not a field error: {other:?}"),
    }
}

#[test]
fn a_box_that_excludes_zero_is_refused_naming_the_bound() {
    let h = hand();
    let m = h.n_joints();
    for (lo, hi, field) in [
        (f64::NEG_INFINITY, -1.0, "torque_limits.max"),
        (-1e11, -1e10, "torque_limits.max"),
        (0.5, 1.0, "torque_limits.min"),
        (1e-12, f64::INFINITY, "torque_limits.min"),
    ] {
        let p = ControllerParams {
            torque_limits: per_joint(m, lo, hi),
            ..ControllerParams::default()
        };
        let e = p.validate().expect_err("validate must refuse");
        assert_eq!(field_of(&e), field, "[{lo}, {hi}]");
        assert!(e.to_string().contains("excludes zero"), "{e}");
        let e = Controller::new(h.clone(), p).expect_err("construction must refuse");
        assert_eq!(field_of(&e), field);
    }
    // one bad joint among good ones is named by its index
    let mut max = vec![1.0; m];
    max[5] = -0.1;
    let p = ControllerParams {
        torque_limits: TorqueLimits::PerJoint {
            min: vec![-1.0; m],
            max,
        },
        ..ControllerParams::default()
    };
    assert!(p.validate().unwrap_err().to_string().contains("joint 5"));
    // boxes with zero on their edge are fine
    for (lo, hi) in [(0.0, 1.0), (-1.0, 0.0), (-0.2, 0.3)] {
        let p = ControllerParams {
            torque_limits: per_joint(m, lo, hi),
            ..ControllerParams::default()
        };
        p.validate().unwrap();
        Controller::new(h.clone(), p).unwrap();
    }
}

/// One way to provoke each safe-output status from the sensors.
fn provoke(code: &str, good: &HandSensors, h: &HandModel) -> HandSensors {
    let mut s = good.clone();
    match code {
        "20 q not finite" => s.q[3] = f64::NAN,
        "21 joint out of range" => s.q[1] = 10.0,
        "22 contact invalid" => s.contact_valid[0] = false,
        "23 p_fc not finite" => s.p_fc_F[1].x = f64::INFINITY,
        "24 p_fc off the fingertip (1e300)" => s.p_fc_F[2] = Vector3::new(1e300, 0.0, 0.0),
        "24 p_fc off the fingertip" => s.p_fc_F[2] *= 3.0,
        "27 n_g zero" => s.n_g_P = Vector3::zeros(),
        "29 sizes" => s.p_fc_F.truncate(h.n_fingers() - 1),
        other => panic!("{other}"),
    }
    s
}

fn expected_error(code: &str) -> fn(&TickStatus) -> bool {
    match code {
        "20 q not finite" => |s| *s == TickStatus::InvalidInput(InputError::NonFinite("q")),
        "21 joint out of range" => {
            |s| matches!(s, TickStatus::InvalidInput(InputError::JointOutOfRange(_)))
        }
        "22 contact invalid" => {
            |s| matches!(s, TickStatus::InvalidInput(InputError::ContactInvalid(0)))
        }
        "23 p_fc not finite" => |s| *s == TickStatus::InvalidInput(InputError::NonFinite("p_fc_F")),
        "24 p_fc off the fingertip (1e300)" | "24 p_fc off the fingertip" => {
            |s| *s == TickStatus::InvalidInput(InputError::ContactOffFingertip)
        }
        "27 n_g zero" => |s| *s == TickStatus::InvalidInput(InputError::GravityDirection),
        "29 sizes" => |s| matches!(s, TickStatus::InvalidInput(InputError::Length { .. })),
        other => panic!("{other}"),
    }
}

const CODES: [&str; 8] = [
    "20 q not finite",
    "21 joint out of range",
    "22 contact invalid",
    "23 p_fc not finite",
    "24 p_fc off the fingertip (1e300)",
    "24 p_fc off the fingertip",
    "27 n_g zero",
    "29 sizes",
];

fn in_box(u: &[f64], lo: f64, hi: f64) -> bool {
    u.iter().all(|v| v.is_finite() && *v >= lo && *v <= hi)
}

#[test]
fn every_rejected_input_gives_zero_first_then_a_torque_in_the_box() {
    let h = hand();
    let q0 = h.nominal_q();
    let good = pinch_sensors(&h, &q0).unwrap();
    for safe in [SafeOutput::HoldLast, SafeOutput::GravityCompensation] {
        for (lo, hi) in [(0.0, 0.5), (-0.5, 0.0), (-0.05, 0.02), (-0.7, 0.7)] {
            for code in CODES {
                let p = ControllerParams {
                    law: LawKind::Proposed,
                    safe_output: safe,
                    torque_limits: per_joint(h.n_joints(), lo, hi),
                    ..ControllerParams::default()
                };
                let mut c = Controller::new(h.clone(), p).unwrap();
                let bad = provoke(code, &good, &h);
                // before any law tick: exactly zero
                let out = c.tick(&bad).clone();
                assert!(
                    expected_error(code)(&out.status),
                    "{code}: {:?}",
                    out.status
                );
                assert!(out.u.iter().all(|v| *v == 0.0), "{code}: {:?}", out.u);
                // after law ticks: in the box, finite
                for _ in 0..3 {
                    let o = c.tick(&good).clone();
                    assert!(in_box(o.u.as_slice(), lo, hi), "{code}: law {:?}", o.u);
                }
                for k in 0..80 {
                    // 80 ticks = 0.24 s: past hold_last_max_s (0.1 s), so both the held
                    // torque and the gravity fallback are checked
                    let out = c.tick(&bad).clone();
                    assert!(expected_error(code)(&out.status), "{code} tick {k}");
                    assert!(
                        in_box(out.u.as_slice(), lo, hi),
                        "{code} [{lo}, {hi}] {safe:?} tick {k}: {:?}",
                        out.u
                    );
                }
            }
        }
    }
}

#[test]
fn solver_failure_and_reference_rejection_stay_in_the_box() {
    let h = hand();
    let q0 = h.nominal_q();
    let good = pinch_sensors(&h, &q0).unwrap();
    // a box so tight that ĝ does not fit: status 10, safe output in the box
    for (lo, hi) in [(0.0, 1e-6), (-1e-6, 0.0)] {
        let p = ControllerParams {
            torque_limits: per_joint(h.n_joints(), lo, hi),
            safe_output: SafeOutput::GravityCompensation,
            gravity: 9.81,
            ..ControllerParams::default()
        };
        let mut c = Controller::new(h.clone(), p).unwrap();
        for _ in 0..5 {
            let out = c.tick(&good).clone();
            assert_eq!(
                out.status,
                TickStatus::SolverFailed(QpFailure::TorqueBoxInfeasible)
            );
            assert!(in_box(out.u.as_slice(), lo, hi), "{:?}", out.u);
        }
    }
    // a finite but absurd reference is refused (status 28 in the FMU), and the law
    // keeps running on the old one
    let mut c = Controller::new(h.clone(), ControllerParams::default()).unwrap();
    let first = c.tick(&good).clone();
    assert!(first.status.is_law_output());
    for r in [
        [1e300, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 7.0],
        [0.0, 101.0, 0.0, 0.0, 0.0, 0.0],
    ] {
        let e = c
            .set_reference(nalgebra::Vector6::from_row_slice(&r))
            .unwrap_err();
        assert_eq!(field_of(&e), "reference");
    }
    let again = c.tick(&good).clone();
    assert!(again.status.is_law_output(), "{:?}", again.status);
    let p = ControllerParams {
        reference: Some([1e300, 0.0, 0.0, 0.0, 0.0, 0.0]),
        ..ControllerParams::default()
    };
    assert_eq!(field_of(&p.validate().unwrap_err()), "reference");
}
