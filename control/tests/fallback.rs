//! Infeasible instances return the documented fallback with its status, every time;
//! invalid inputs return an error status and the safe output without touching state.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use blind_grasp::active_set::AsStatus;
use blind_grasp::friction::{linearised_friction, pyramid_block, soc_margin, soc_slack};
use blind_grasp::geometry::{TangentRule, contact_frame, manipulation_matrix, task_frame};
use blind_grasp::qp::{CostKind, GfoSpec, GraspForceQp, QpFailure, QpReport, QpSettings, QpStatus};
use blind_grasp::{
    ControlCore, ControllerParams, FrictionModel, GraspSample, InputError, LawKind, SafeOutput,
    TickStatus, TorqueLimits,
};
use common::{Rng, block_mask, random_grasp, random_um};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

fn setup(rng: &mut Rng, n: usize) -> (common::Grasp, Vec<Matrix3<f64>>, DMatrix<f64>) {
    loop {
        let g = random_grasp(rng, n);
        let Ok(tf) = task_frame(&g.p_t) else { continue };
        let rule = TangentRule::default();
        let R: Vec<_> = (0..n)
            .map(|i| contact_frame(&g.p_t[i], &g.p_c[i], g.radius, 0.5, &rule).unwrap())
            .collect();
        let mut W = DMatrix::zeros(6, 3 * n);
        manipulation_matrix(&g.p_c, &tf.p_a, &tf.gamma, &R, &mut W);
        return (g, R, W);
    }
}

fn qp(n: usize, friction: FrictionModel, eps: f64, lim: f64) -> GraspForceQp {
    GraspForceQp::new(GfoSpec {
        n,
        m: 3 * n,
        friction,
        cost: CostKind::MinTorque,
        mu_tilde: 0.9,
        epsilon: eps,
        tau_min: vec![-lim; 3 * n],
        tau_max: vec![lim; 3 * n],
        jh_mask: Some(block_mask(n)),
        settings: QpSettings::default(),
    })
    .unwrap()
}

fn check_fallback(
    q: &GraspForceQp,
    g: &common::Grasp,
    R: &[Matrix3<f64>],
    lim: f64,
    friction: FrictionModel,
    margin: f64,
) {
    let n = g.n;
    let z = q.z();
    let mut f_c = DVector::zeros(3 * n);
    for i in 0..n {
        f_c.fixed_rows_mut::<3>(3 * i)
            .copy_from(&(R[i] * z.fixed_rows::<3>(3 * i)));
    }
    let tau = g.J_h.transpose() * &f_c + &g.g_hat;
    assert!(
        tau.amax() <= lim + 1e-6,
        "torque box violated: {}",
        tau.amax()
    );
    let mp = linearised_friction(0.9);
    for i in 0..n {
        let f = Vector3::new(z[3 * i], z[3 * i + 1], z[3 * i + 2]);
        match friction {
            FrictionModel::Pyramid => assert!((pyramid_block(mp) * f).min() >= margin - 1e-6),
            FrictionModel::SecondOrderCone => {
                assert!(soc_slack(&f, 0.9, soc_margin(margin)) >= -1e-6)
            }
        }
    }
}

/// The active-set solver (pyramid) detects the infeasibility itself and hands over to
/// clarabel, whose hard solve runs and fails before the soft fallback answers; the exact
/// cone goes to clarabel directly.
fn assert_active_set_infeasible(rep: &QpReport, friction: FrictionModel) {
    match friction {
        FrictionModel::Pyramid => {
            let asr = rep.active_set.expect("the active-set solver ran");
            assert_eq!(asr.status, AsStatus::Infeasible, "{rep:?}");
        }
        FrictionModel::SecondOrderCone => assert!(rep.active_set.is_none()),
    }
    assert!(
        rep.hard_status.is_some(),
        "clarabel's hard solve ran: {rep:?}"
    );
    assert!(rep.soft_status.is_some(), "the soft fallback ran: {rep:?}");
}

/// Torque box far too small for the manipulation wrench: (14) cannot hold.
#[test]
fn tight_torque_box_gives_wrench_relaxed_every_time() {
    for friction in [FrictionModel::Pyramid, FrictionModel::SecondOrderCone] {
        for n in [3usize, 4] {
            let lim = 0.05;
            let mut q = qp(n, friction, 0.3, lim);
            let mut rng = Rng(1000 + n as u64);
            let mut counts = [0u32; 2];
            for _ in 0..150 {
                let (mut g, R, W) = setup(&mut rng, n);
                g.g_hat.fill(0.0);
                let u_m = random_um(&mut rng, 20.0); // tens of newtons: impossible with 0.05 N m
                let rep = q.solve(&W, &R, &g.J_h, &g.g_hat, &u_m);
                assert_ne!(
                    rep.hard_status,
                    Some(clarabel::solver::SolverStatus::Solved)
                );
                assert_active_set_infeasible(&rep, friction);
                match rep.status {
                    QpStatus::WrenchRelaxed => counts[0] += 1,
                    QpStatus::MarginRelaxed => counts[1] += 1,
                    s => panic!("unexpected {s:?}"),
                }
                assert!(rep.wrench_residual > 1e-3);
                assert!((0.0..=0.3 + 1e-12).contains(&rep.margin_used));
                check_fallback(&q, &g, &R, lim, friction, rep.margin_used);
            }
            eprintln!(
                "{friction:?} n={n}: wrench-relaxed {} margin-relaxed {}",
                counts[0], counts[1]
            );
        }
    }
}

/// ε so large that the torque box cannot hold the margin: the margin is reduced.
#[test]
fn huge_margin_gives_margin_relaxed_every_time() {
    for friction in [FrictionModel::Pyramid, FrictionModel::SecondOrderCone] {
        let n = 3;
        let lim = 0.3;
        let mut q = qp(n, friction, 200.0, lim);
        let mut rng = Rng(77);
        for _ in 0..100 {
            let (mut g, R, W) = setup(&mut rng, n);
            g.g_hat.fill(0.0);
            let u_m = random_um(&mut rng, 0.5);
            let rep = q.solve(&W, &R, &g.J_h, &g.g_hat, &u_m);
            assert_eq!(rep.status, QpStatus::MarginRelaxed, "{rep:?}");
            assert_active_set_infeasible(&rep, friction);
            assert!(rep.margin_used < 200.0 && rep.margin_used >= 0.0);
            check_fallback(&q, &g, &R, lim, friction, rep.margin_used);
        }
    }
}

/// ĝ such that (18) would need pulling contact forces (f_n ≈ −100 N): no z in the
/// friction cones can hold the torque box → Failed(TorqueBoxInfeasible), z = 0.
#[test]
fn gravity_outside_box_fails_with_status() {
    let n = 3;
    let mut q = qp(n, FrictionModel::Pyramid, 0.3, 0.2);
    let mut rng = Rng(5);
    for _ in 0..50 {
        let (mut g, R, W) = setup(&mut rng, n);
        for i in 0..n {
            let Ji = g.J_h.view((3 * i, 3 * i), (3, 3)).into_owned();
            let gi = Ji.transpose() * R[i] * Vector3::new(0.0, 0.0, 100.0);
            g.g_hat.fixed_rows_mut::<3>(3 * i).copy_from(&gi);
        }
        let u_m = random_um(&mut rng, 1.0);
        let rep = q.solve(&W, &R, &g.J_h, &g.g_hat, &u_m);
        assert_eq!(
            rep.status,
            QpStatus::Failed(QpFailure::TorqueBoxInfeasible),
            "{rep:?}"
        );
        assert_active_set_infeasible(&rep, FrictionModel::Pyramid);
        assert_eq!(q.z().amax(), 0.0);
    }
}

fn core(law: LawKind, safe: SafeOutput, lim: f64, n: usize) -> ControlCore {
    let p = ControllerParams {
        law,
        safe_output: safe,
        torque_limits: TorqueLimits::Symmetric(lim),
        ..ControllerParams::default()
    };
    ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap()
}

#[test]
fn controller_solver_failure_gives_safe_output() {
    let n = 3;
    let mut rng = Rng(42);
    let g = random_grasp(&mut rng, n);
    for safe in [SafeOutput::HoldLast, SafeOutput::GravityCompensation] {
        let mut c = core(LawKind::Proposed, safe, 0.4, n);
        let s = GraspSample {
            p_t: &g.p_t,
            p_c: &g.p_c,
            J_h: &g.J_h,
            g_hat: &g.g_hat,
        };
        let good = c.step(&s).clone();
        assert_eq!(good.status, TickStatus::Solved);
        let mut bad_g = g.g_hat.clone();
        bad_g[0] = 2.0; // outside ±0.4
        let s2 = GraspSample { g_hat: &bad_g, ..s };
        let out = c.step(&s2).clone();
        assert_eq!(
            out.status,
            TickStatus::SolverFailed(QpFailure::TorqueBoxInfeasible)
        );
        match safe {
            SafeOutput::HoldLast => assert_eq!(out.u, good.u),
            SafeOutput::GravityCompensation => {
                let mut e = bad_g.clone();
                e[0] = 0.4; // clamped
                assert_eq!(out.u, e);
            }
        }
        assert_eq!(out.z.amax(), 0.0);
    }
}

#[test]
fn invalid_inputs_give_error_and_leave_state_untouched() {
    let n = 3;
    let mut rng = Rng(43);
    let g = random_grasp(&mut rng, n);
    for law in [
        LawKind::ConventionalCentroid,
        LawKind::ConventionalGfo,
        LawKind::Proposed,
    ] {
        let mut a = core(law, SafeOutput::HoldLast, 5.0, n);
        let mut b = core(law, SafeOutput::HoldLast, 5.0, n);
        let s = GraspSample {
            p_t: &g.p_t,
            p_c: &g.p_c,
            J_h: &g.J_h,
            g_hat: &g.g_hat,
        };
        let first = a.step(&s).clone();
        b.step(&s);
        assert!(first.status.is_law_output());
        // NaN fingertip
        let mut pt = g.p_t.clone();
        pt[1].x = f64::NAN;
        let bad = GraspSample { p_t: &pt, ..s };
        let out = a.step(&bad).clone();
        assert!(matches!(
            out.status,
            TickStatus::InvalidInput(InputError::NonFinite(_))
        ));
        assert_eq!(out.u, first.u);
        // collinear fingertips (and contacts moved consistently)
        let mut pt = g.p_t.clone();
        let mut pc = g.p_c.clone();
        let d = pt[1] - pt[0];
        let shift = pt[0] + d * 2.0 - pt[2];
        pt[2] += shift;
        pc[2] += shift;
        let bad = GraspSample {
            p_t: &pt,
            p_c: &pc,
            ..s
        };
        assert_eq!(
            a.step(&bad).status,
            TickStatus::InvalidInput(InputError::DegenerateTaskFrame)
        );
        // contact point not on the fingertip
        let mut pc = g.p_c.clone();
        pc[0].x += 0.05;
        let bad = GraspSample { p_c: &pc, ..s };
        assert_eq!(
            a.step(&bad).status,
            TickStatus::InvalidInput(InputError::ContactOffFingertip)
        );
        // Jacobian outside its block structure
        let mut J = g.J_h.clone();
        J[(0, 5)] = 0.1;
        let bad = GraspSample { J_h: &J, ..s };
        assert_eq!(
            a.step(&bad).status,
            TickStatus::InvalidInput(InputError::JacobianStructure)
        );
        // wrong sizes
        let short = DVector::zeros(2);
        let bad = GraspSample { g_hat: &short, ..s };
        assert!(matches!(
            a.step(&bad).status,
            TickStatus::InvalidInput(InputError::Length { .. })
        ));
        // the PID state was not touched: a and b agree on the next valid tick
        let mut pt = g.p_t.clone();
        let mut pc = g.p_c.clone();
        for i in 0..n {
            pt[i].x += 0.002;
            pc[i].x += 0.002;
        }
        let s3 = GraspSample {
            p_t: &pt,
            p_c: &pc,
            ..s
        };
        let oa = a.step(&s3).clone();
        let ob = b.step(&s3).clone();
        assert_eq!(oa.u, ob.u);
        assert_eq!(oa.e, ob.e);
    }
}

#[test]
fn construction_rejects_bad_sizes_and_params() {
    let p = ControllerParams::default();
    assert!(ControlCore::new(&p, 2, 6, None, 0.012).is_err());
    assert!(ControlCore::new(&p, 3, 8, None, 0.012).is_err());
    assert!(ControlCore::new(&p, 3, 9, None, 0.0).is_err());
    assert!(ControlCore::new(&p, 3, 9, Some(DMatrix::from_element(3, 3, true)), 0.012).is_err());
    let bad = ControllerParams {
        torque_limits: TorqueLimits::PerJoint {
            min: vec![0.0; 4],
            max: vec![1.0; 4],
        },
        ..p
    };
    assert!(ControlCore::new(&bad, 3, 9, None, 0.012).is_err());
    // 4 and 5 fingers work
    for n in [4usize, 5] {
        ControlCore::new(&ControllerParams::default(), n, 3 * n, None, 0.012).unwrap();
    }
}
