//! The active-set solver's certificate and warm start: a corrupted active set is
//! caught and clarabel answers; a wrong warm start costs only the cold start; the
//! warm start is plain data that can be saved and restored.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use blind_grasp::active_set::{ActiveSetFault, AsPath, AsStatus};
use blind_grasp::geometry::{TangentRule, contact_frame, manipulation_matrix, task_frame};
use blind_grasp::qp::{
    CostKind, GfoSpec, GraspForceQp, QpMethod, QpSettings, QpStatus, QpWarmStart,
};
use blind_grasp::{
    ControlCore, ControllerParams, FrictionModel, GraspSample, LawKind, TickStatus, TorqueLimits,
};
use clarabel::solver::SolverStatus;
use common::{Rng, block_mask, random_grasp, random_um};
use nalgebra::{DMatrix, Matrix3, Vector3};

struct Inst {
    g: common::Grasp,
    R: Vec<Matrix3<f64>>,
    W: DMatrix<f64>,
    u_m: nalgebra::Vector6<f64>,
}

fn instance(rng: &mut Rng, n: usize) -> Inst {
    loop {
        let g = random_grasp(rng, n);
        let Ok(tf) = task_frame(&g.p_t) else { continue };
        let rule = TangentRule::default();
        let R: Vec<_> = (0..n)
            .map(|i| contact_frame(&g.p_t[i], &g.p_c[i], g.radius, 0.5, &rule).unwrap())
            .collect();
        let mut W = DMatrix::zeros(6, 3 * n);
        manipulation_matrix(&g.p_c, &tf.p_a, &tf.gamma, &R, &mut W);
        let u_m = random_um(rng, 1.0);
        return Inst { g, R, W, u_m };
    }
}

fn qp(n: usize, method: QpMethod, cost: CostKind) -> GraspForceQp {
    GraspForceQp::new(GfoSpec {
        n,
        m: 3 * n,
        friction: FrictionModel::Pyramid,
        cost,
        mu_tilde: 0.9,
        epsilon: 0.3,
        tau_min: vec![f64::NEG_INFINITY; 3 * n],
        tau_max: vec![f64::INFINITY; 3 * n],
        jh_mask: Some(block_mask(n)),
        settings: QpSettings {
            method,
            ..QpSettings::default()
        },
    })
    .unwrap()
}

fn solve(q: &mut GraspForceQp, c: &Inst) -> blind_grasp::QpReport {
    q.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m)
}

/// Corrupt the active set after the solve (drop the row with the largest multiplier,
/// or add the row with the largest slack): the certificate fails every time, clarabel
/// runs and its answer (the optimum) is returned.
#[test]
fn corrupted_active_set_is_caught_and_clarabel_answers() {
    for fault in [
        ActiveSetFault::DropActiveRow,
        ActiveSetFault::AddInactiveRow,
    ] {
        for n in [3usize, 4] {
            for cost in [CostKind::MinTorque, CostKind::MinForce] {
                let mut good = qp(n, QpMethod::ActiveSet, cost);
                let mut bad = qp(n, QpMethod::ActiveSet, cost);
                bad.inject_active_set_fault(Some(fault));
                let mut rng = Rng(700 + n as u64);
                let mut caught = 0;
                for _ in 0..60 {
                    let c = instance(&mut rng, n);
                    let rg = solve(&mut good, &c);
                    if rg.status != QpStatus::Solved || rg.hard_status.is_some() {
                        continue;
                    }
                    let rb = solve(&mut bad, &c);
                    let asr = rb.active_set.unwrap();
                    assert_eq!(asr.status, AsStatus::Optimal);
                    assert!(
                        !asr.certified,
                        "{fault:?}: corrupted answer certified: {asr:?}"
                    );
                    assert_eq!(rb.hard_status, Some(SolverStatus::Solved), "{rb:?}");
                    assert_eq!(rb.status, QpStatus::Solved);
                    let d = (bad.z() - good.z()).amax();
                    assert!(
                        d <= 1e-7,
                        "{fault:?}: clarabel's answer differs by {d:.3e} N"
                    );
                    caught += 1;
                }
                assert!(
                    caught >= 50,
                    "{fault:?} n={n} {cost:?}: only {caught} instances"
                );
            }
        }
    }
}

/// The certificate's verdict on a corrupted answer, for each residual: dropping an
/// active row breaks primal feasibility, adding a slack row breaks dual feasibility.
#[test]
fn each_fault_fails_its_own_condition() {
    let n = 3;
    let mut rng = Rng(31);
    for (fault, primal) in [
        (ActiveSetFault::DropActiveRow, true),
        (ActiveSetFault::AddInactiveRow, false),
    ] {
        let mut q = qp(n, QpMethod::ActiveSet, CostKind::MinTorque);
        q.inject_active_set_fault(Some(fault));
        let c = instance(&mut rng, n);
        let rep = solve(&mut q, &c);
        let cert = rep.active_set.unwrap().certificate;
        let tol = QpSettings::default().certificate_tol;
        if primal {
            assert!(cert.primal > tol * (1.0 + cert.b_scale), "{cert:?}");
        } else {
            assert!(cert.dual > tol * (1.0 + cert.lambda_scale), "{cert:?}");
        }
    }
}

/// A garbage warm start (every row, or rows of another layout) is rejected or
/// ignored; the cold start answers with the same optimum.
#[test]
fn wrong_warm_start_costs_only_the_cold_start() {
    let n = 3;
    let mut rng = Rng(32);
    let mut q = qp(n, QpMethod::ActiveSet, CostKind::MinTorque);
    let mut reference = qp(n, QpMethod::Clarabel, CostKind::MinTorque);
    let rows = q.hard_rows().len();
    for k in 0..40 {
        let c = instance(&mut rng, n);
        let mut w = QpWarmStart::cold();
        if k % 2 == 0 {
            w.rows = rows as u16;
            for r in 6..rows {
                w.insert(r);
            }
        } else {
            w.rows = rows as u16 + 1; // another layout
            w.insert(7);
        }
        q.set_warm_start(w);
        let rep = solve(&mut q, &c);
        let rr = solve(&mut reference, &c);
        assert_eq!(rep.status, QpStatus::Solved);
        assert_eq!(rr.status, QpStatus::Solved);
        let asr = rep.active_set.unwrap();
        assert_eq!(asr.path, AsPath::Cold);
        assert_eq!(asr.warm_rejected, k % 2 == 0);
        assert!((q.z() - reference.z()).amax() <= 1e-7);
        // the warm start now holds the answer's active set
        assert_eq!(usize::from(q.warm_start().rows), rows);
    }
}

fn moving_sample(g0: &common::Grasp, k: usize) -> common::Grasp {
    let mut g = g0.clone();
    // a slow bounded motion (±2 mm, period 200 ticks), so that the PID's u_m stays moderate
    let ph = std::f64::consts::TAU * k as f64 / 200.0;
    let shift = Vector3::new(
        0.002 * ph.sin(),
        -0.001 * (2.0 * ph).sin(),
        0.001 * ph.cos(),
    );
    for i in 0..g.n {
        g.p_t[i] += shift;
        g.p_c[i] += shift;
    }
    g
}

/// Along a slowly moving grasp the warm start holds on most ticks; the warm-started
/// law agrees with clarabel's to 1e-7 N and with a cold-started one to rounding.
#[test]
fn warm_start_along_a_trajectory() {
    for n in [3usize, 4] {
        let mk = |method| {
            let p = ControllerParams {
                law: LawKind::Proposed,
                torque_limits: TorqueLimits::Symmetric(5.0),
                qp: QpSettings {
                    method,
                    ..QpSettings::default()
                },
                ..ControllerParams::default()
            };
            ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap()
        };
        let (mut warm, mut cold, mut clar) = (
            mk(QpMethod::ActiveSet),
            mk(QpMethod::ActiveSet),
            mk(QpMethod::Clarabel),
        );
        // the first random grasp that can hold the squeeze of (17) at all (some draws
        // cannot: their contacts admit no internal force inside the pyramids)
        let mut rng = Rng(900 + n as u64);
        let g0 = loop {
            let g = random_grasp(&mut rng, n);
            let s = GraspSample {
                p_t: &g.p_t,
                p_c: &g.p_c,
                J_h: &g.J_h,
                g_hat: &g.g_hat,
            };
            if mk(QpMethod::Clarabel).step(&s).status == TickStatus::Solved {
                break g;
            }
        };
        let (mut hits, mut ticks) = (0, 0);
        let (mut unpolished, mut worst_unpolished) = (0, 0.0_f64);
        for k in 0..200 {
            let g = moving_sample(&g0, k);
            let s = GraspSample {
                p_t: &g.p_t,
                p_c: &g.p_c,
                J_h: &g.J_h,
                g_hat: &g.g_hat,
            };
            // the warm start lives in the controller state: clear it there
            cold.parts_mut().1.qp_warm = QpWarmStart::cold();
            let ow = warm.step(&s).clone();
            let oc = cold.step(&s).clone();
            let ol = clar.step(&s).clone();
            assert_eq!(ow.status, TickStatus::Solved, "tick {k}: {:?}", ow.u_m);
            assert_eq!(oc.status, TickStatus::Solved);
            assert_eq!(ol.status, TickStatus::Solved);
            let rw = ow.diagnostics.qp.unwrap();
            assert!(rw.hard_status.is_none(), "tick {k}: clarabel ran: {rw:?}");
            assert_eq!(
                oc.diagnostics.qp.unwrap().active_set.unwrap().path,
                AsPath::Cold
            );
            if rw.active_set.unwrap().path == AsPath::Warm {
                hits += 1;
            }
            ticks += 1;
            // clarabel's point is exact only when its polish succeeded; on degenerate
            // ticks (a contact with f_t = 0 has all four pyramid rows active, dependent)
            // it stays an interior-point answer to ~1e-7 N: compared at 1e-5, counted
            let d = (&ow.z - &ol.z).amax();
            assert!(rw.active_set.unwrap().certified);
            if clar.qp().unwrap().last_polished() {
                assert!(d <= 1e-7, "tick {k}: {d:.3e} N");
            } else {
                unpolished += 1;
                worst_unpolished = worst_unpolished.max(d);
                assert!(d <= 1e-5, "tick {k}: {d:.3e} N");
            }
            assert!((&ow.z - &oc.z).amax() <= 1e-9, "tick {k}");
            // the controllers' PID states are identical, so u follows z
            assert!((&ow.u - &ol.u).amax() <= 1e-6, "tick {k}");
        }
        eprintln!(
            "n={n}: warm path on {hits} of {ticks} ticks; clarabel unpolished on {unpolished} \
             (worst difference there {worst_unpolished:.2e} N)"
        );
        assert!(
            hits * 10 >= ticks * 9,
            "warm path on only {hits} of {ticks} ticks"
        );
    }
}

/// The warm start is plain data: serialised, restored into another solver, it gives
/// the same next answer bit for bit.
#[test]
fn warm_start_round_trips_and_restores() {
    let n = 3;
    let mut rng = Rng(33);
    let mut a = qp(n, QpMethod::ActiveSet, CostKind::MinTorque);
    let mut b = qp(n, QpMethod::ActiveSet, CostKind::MinTorque);
    let c0 = instance(&mut rng, n);
    solve(&mut a, &c0);
    assert!(!a.warm_start().is_empty());
    let text = serde_json::to_string(a.warm_start()).unwrap();
    let w: QpWarmStart = serde_json::from_str(&text).unwrap();
    assert_eq!(&w, a.warm_start());
    b.set_warm_start(w);
    let mut c1 = c0;
    c1.u_m *= 1.002;
    let ra = solve(&mut a, &c1);
    let rb = solve(&mut b, &c1);
    assert_eq!(ra.active_set.unwrap().path, AsPath::Warm);
    assert_eq!(ra.active_set, rb.active_set);
    assert_eq!(a.z(), b.z());
    assert_eq!(a.warm_start(), b.warm_start());
}
