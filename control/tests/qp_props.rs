//! Property tests of the grasp-force QP (20) over hundreds of random feasible grasps.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use std::cell::RefCell;

use blind_grasp::active_set::{AsPath, AsStatus};
use blind_grasp::friction::{linearised_friction, soc_margin, soc_slack};
use blind_grasp::geometry::{
    TangentRule, contact_frame, grasp_map_hat, manipulation_matrix, p_matrix, task_frame,
};
use blind_grasp::qp::{CostKind, GfoSpec, GraspForceQp, QpMethod, QpSettings, QpStatus, RowKind};
use blind_grasp::{
    ControlCore, ControllerParams, FrictionModel, GraspSample, LawKind, TickStatus, TorqueLimits,
};
use common::{Rng, block_mask, random_grasp, random_um};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3, Vector6};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

const CASES: u32 = 300;

struct Case {
    g: common::Grasp,
    R: Vec<Matrix3<f64>>,
    W: DMatrix<f64>,
    u_m: Vector6<f64>,
    lim: f64,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

fn make_case(seed: u64, n: usize, lim_range: (f64, f64)) -> Option<Case> {
    let mut rng = Rng(seed);
    let g = random_grasp(&mut rng, n);
    let tf = task_frame(&g.p_t).ok()?;
    let rule = TangentRule::default();
    let R: Vec<_> = (0..n)
        .map(|i| contact_frame(&g.p_t[i], &g.p_c[i], g.radius, 0.5, &rule).unwrap())
        .collect();
    let mut W = DMatrix::zeros(6, 3 * n);
    manipulation_matrix(&g.p_c, &tf.p_a, &tf.gamma, &R, &mut W);
    // independent construction of W = Pᵀ Ĝ R_pc with dense products
    let mut G = DMatrix::zeros(6, 3 * n);
    grasp_map_hat(&g.p_c, &tf.p_a, &mut G);
    let mut Rpc = DMatrix::zeros(3 * n, 3 * n);
    for i in 0..n {
        Rpc.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&R[i]);
    }
    let P = DMatrix::from_fn(6, 6, |r, c| p_matrix(&tf.gamma)[(r, c)]);
    let W2 = P.transpose() * G * Rpc;
    assert!((&W - W2).amax() < 1e-12);
    let u_m = random_um(&mut rng, 2.0);
    let lim = rng.range(lim_range.0, lim_range.1);
    Some(Case {
        g,
        R,
        W,
        u_m,
        lim,
        lo: vec![f64::NEG_INFINITY; 3 * n],
        hi: vec![f64::INFINITY; 3 * n],
    })
}

fn spec(n: usize, friction: FrictionModel, cost: CostKind, eps: f64, limited: bool) -> GfoSpec {
    let m = 3 * n;
    GfoSpec {
        n,
        m,
        friction,
        cost,
        mu_tilde: 0.9,
        epsilon: eps,
        tau_min: vec![if limited { -1.0 } else { f64::NEG_INFINITY }; m],
        tau_max: vec![if limited { 1.0 } else { f64::INFINITY }; m],
        jh_mask: Some(block_mask(n)),
        settings: QpSettings::default(),
    }
}

fn T_of(c: &Case) -> DMatrix<f64> {
    let n = c.g.n;
    let mut Rpc = DMatrix::zeros(3 * n, 3 * n);
    for i in 0..n {
        Rpc.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&c.R[i]);
    }
    c.g.J_h.transpose() * Rpc
}

/// Pyramid row r of one contact, written independently of the crate.
fn lam_row(mu_p: f64, r: usize) -> [f64; 3] {
    match r {
        0 => [-1.0, 0.0, mu_p],
        1 => [1.0, 0.0, mu_p],
        2 => [0.0, -1.0, mu_p],
        _ => [0.0, 1.0, mu_p],
    }
}

/// Checks (14), (17)/(SOC), (18) on z with tolerance 1e-6.
fn check_constraints(
    c: &Case,
    z: &DVector<f64>,
    friction: FrictionModel,
    eps: f64,
    limited: bool,
) -> Result<(), TestCaseError> {
    let n = c.g.n;
    let w = &c.W * z;
    for k in 0..6 {
        prop_assert!(
            (w[k] - c.u_m[k]).abs() <= 1e-6,
            "(14) row {k}: {} vs {}",
            w[k],
            c.u_m[k]
        );
    }
    let mu_p = linearised_friction(0.9);
    for i in 0..n {
        let f = Vector3::new(z[3 * i], z[3 * i + 1], z[3 * i + 2]);
        match friction {
            FrictionModel::Pyramid => {
                for r in 0..4 {
                    let l = lam_row(mu_p, r);
                    let v = l[0] * f.x + l[1] * f.y + l[2] * f.z;
                    prop_assert!(v >= eps - 1e-6, "(17) contact {i} row {r}: {v} < {eps}");
                }
            }
            FrictionModel::SecondOrderCone => {
                let s = soc_slack(&f, 0.9, soc_margin(eps));
                prop_assert!(s >= -1e-6, "SOC margin contact {i}: {s}");
            }
        }
    }
    if limited {
        let tau = T_of(c) * z + &c.g.g_hat;
        for j in 0..3 * n {
            prop_assert!(
                tau[j] <= c.hi[j] + 1e-6 && tau[j] >= c.lo[j] - 1e-6,
                "(18) joint {j}: {} vs [{}, {}]",
                tau[j],
                c.lo[j],
                c.hi[j]
            );
        }
    }
    Ok(())
}

/// Independent optimality check: a KKT solve (nalgebra SVD) on a given active set
/// (indices into `hard_rows`); returns the KKT z and checks the multiplier signs.
fn kkt_check(
    c: &Case,
    qp: &GraspForceQp,
    active: &[usize],
    eps: f64,
    cost: CostKind,
) -> Result<DVector<f64>, TestCaseError> {
    let n = c.g.n;
    let nz = 3 * n;
    let T = T_of(c);
    let H = match cost {
        CostKind::MinTorque => T.transpose() * &T,
        CostKind::MinForce => DMatrix::identity(nz, nz),
    };
    let mu_p = linearised_friction(0.9);
    // rows a_iᵀ z = c_i; the first 6 are (14), the rest active inequalities a_iᵀ z ≥ c_i
    let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
    for k in 0..6 {
        rows.push(((0..nz).map(|col| c.W[(k, col)]).collect(), c.u_m[k]));
    }
    for &idx in active {
        match qp.hard_rows()[idx] {
            RowKind::Wrench(_) => {}
            RowKind::Pyramid { contact, row } => {
                let l = lam_row(mu_p, row);
                let mut a = vec![0.0; nz];
                a[3 * contact..3 * contact + 3].copy_from_slice(&l);
                rows.push((a, eps));
            }
            RowKind::Torque { joint, upper } => {
                let sign = if upper { -1.0 } else { 1.0 };
                let a: Vec<f64> = (0..nz).map(|col| sign * T[(joint, col)]).collect();
                let rhs = if upper {
                    -(c.hi[joint] - c.g.g_hat[joint])
                } else {
                    c.lo[joint] - c.g.g_hat[joint]
                };
                rows.push((a, rhs));
            }
            RowKind::Soc { .. } => unreachable!(),
        }
    }
    let k = rows.len();
    let mut K = DMatrix::zeros(nz + k, nz + k);
    let mut rhs = DVector::zeros(nz + k);
    K.view_mut((0, 0), (nz, nz)).copy_from(&H);
    for (r, (a, ci)) in rows.iter().enumerate() {
        for col in 0..nz {
            K[(nz + r, col)] = a[col];
            K[(col, nz + r)] = -a[col];
        }
        rhs[nz + r] = *ci;
    }
    let sol = K.svd(true, true).solve(&rhs, 1e-13).unwrap();
    let z = sol.rows(0, nz).into_owned();
    // H z = Σ ν_i a_i with ν_i ≥ 0 for the inequality rows (sign of the optimality certificate)
    let nu = sol.rows(nz, k);
    let scale = 1.0 + nu.amax();
    // multipliers are unique (and their sign meaningful) only for independent rows
    let Ea = DMatrix::from_fn(k, nz, |r, col| rows[r].0[col]);
    let full_rank = k <= nz && Ea.svd(false, false).singular_values.min() > 1e-9;
    for r in (6..k).filter(|_| full_rank) {
        prop_assert!(
            nu[r] >= -1e-6 * scale,
            "KKT multiplier of active row {r} negative: {} (nu {nu:?})",
            nu[r],
        );
    }
    Ok(z)
}

/// The active set read from clarabel's slacks and duals (dual > slack), optionally
/// without the ambiguous rows (slack and dual both < 1e-4).
fn clarabel_active(qp: &GraspForceQp, drop_ambiguous: bool) -> Vec<usize> {
    let (s, d) = qp.hard_slacks_duals();
    (6..qp.hard_rows().len())
        .filter(|&i| d[i] > s[i] && !(drop_ambiguous && s[i].max(d[i]) < 1e-4))
        .collect()
}

/// The active set of the last active-set solve (rows with a nonzero multiplier).
fn active_set_rows(qp: &GraspForceQp) -> Vec<usize> {
    let lam = qp.active_set_multipliers().unwrap();
    (6..lam.len()).filter(|&i| lam[i] != 0.0).collect()
}

/// Largest planned contact force of a "realistic" grasp; draws whose unconstrained
/// optimum needs more are near-degenerate geometry and skipped (counted).
const MAX_REALISTIC_FORCE: f64 = 30.0;

/// Agreement required between the active-set answer and clarabel's [N].
const AGREE_N: f64 = 1e-7;

#[derive(Debug, Default)]
struct Stats {
    solved: u32,
    skipped: u32,
    active_torque: u32,
    /// answered by the active-set solver (certified), cold / warm path
    as_cold: u32,
    as_warm: u32,
    /// the certificate or the physical check failed and clarabel answered
    as_fallback: u32,
    /// largest |z_as − z_clarabel| among the agreeing instances [N]
    worst_vs_clarabel: f64,
    /// instances where clarabel's unpolished point is off by more than 1e-7 N
    clarabel_inexact: u32,
    worst_clarabel_inexact: f64,
    /// second-pass instances both solvers found infeasible
    infeasible_agreed: u32,
    worst_kkt: f64,
    degenerate_1e4: u32,
}

fn ref_settings() -> QpSettings {
    QpSettings {
        method: QpMethod::Clarabel,
        ..QpSettings::default()
    }
}

fn run_props(
    n: usize,
    friction: FrictionModel,
    cost: CostKind,
    limited: bool,
    eps: f64,
    seed_base: u64,
) {
    let free = RefCell::new(GraspForceQp::new(spec(n, friction, cost, eps, false)).unwrap());
    let other_cost = if cost == CostKind::MinTorque {
        CostKind::MinForce
    } else {
        CostKind::MinTorque
    };
    let other = RefCell::new(GraspForceQp::new(spec(n, friction, other_cost, eps, false)).unwrap());
    // the solver under test (active set for the pyramid) and clarabel on the same problem
    let qp = RefCell::new(GraspForceQp::new(spec(n, friction, cost, eps, limited)).unwrap());
    let reference = RefCell::new(
        GraspForceQp::new(GfoSpec {
            settings: ref_settings(),
            ..spec(n, friction, cost, eps, limited)
        })
        .unwrap(),
    );
    let pyramid = friction == FrictionModel::Pyramid;
    assert_eq!(qp.borrow().uses_active_set(), pyramid);
    assert!(!reference.borrow().uses_active_set());
    let stats = RefCell::new(Stats::default());
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: CASES,
            failure_persistence: None,
            ..Config::default()
        },
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    runner
        .run(&any::<u64>(), |seed| {
            let Some(mut c) = make_case(seed ^ seed_base, n, (0.9, 1.6)) else {
                return Ok(());
            };
            let mut st = stats.borrow_mut();
            // reference solves without torque limits, with this cost (z*) and the other (z_f)
            let mut free = free.borrow_mut();
            let rep = free.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
            if rep.status != QpStatus::Solved || free.z().amax() > MAX_REALISTIC_FORCE {
                st.skipped += 1;
                return Ok(());
            }
            let T = T_of(&c);
            let tau_star = &T * free.z() + &c.g.g_hat;
            let mut other = other.borrow_mut();
            let rep = other.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
            prop_assert_eq!(rep.status, QpStatus::Solved);
            let tau_f = &T * other.z() + &c.g.g_hat;
            // torque box: contains τ(z_f) (so the problem stays feasible) and, in about
            // half of the draws, cuts τ* off half-way (so torque rows become active);
            // otherwise a loose box around both
            let tight = c.lim < 1.25;
            for j in 0..3 * n {
                let mid = 0.5 * (tau_star[j] + tau_f[j]);
                if tight {
                    c.hi[j] = tau_f[j].max(mid) + 1e-4;
                    c.lo[j] = tau_f[j].min(mid) - 1e-4;
                } else {
                    c.hi[j] = tau_f[j].max(tau_star[j]) + 0.05;
                    c.lo[j] = tau_f[j].min(tau_star[j]) - 0.05;
                }
            }
            let mut qp = qp.borrow_mut();
            let mut reference = reference.borrow_mut();
            if limited {
                qp.set_torque_limits(&c.lo, &c.hi).unwrap();
                reference.set_torque_limits(&c.lo, &c.hi).unwrap();
            } else {
                c.lo.fill(f64::NEG_INFINITY);
                c.hi.fill(f64::INFINITY);
            }
            // two solves: this draw (the warm start is the previous, unrelated draw's),
            // then the same grasp with u_m changed by 1e-5 relative (a next tick: the
            // warm path). The second may leave the tight torque box: then both solvers
            // must agree that it is infeasible.
            for pass in 0..2 {
                if pass == 1 {
                    c.u_m *= 1.0 + 1e-5;
                }
                let rep = qp.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
                let rep_ref = reference.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
                if pass == 1 && rep_ref.status != QpStatus::Solved {
                    prop_assert_eq!(rep.status, rep_ref.status);
                    if pyramid {
                        prop_assert_eq!(rep.active_set.unwrap().status, AsStatus::Infeasible);
                    }
                    st.infeasible_agreed += 1;
                    continue;
                }
                // every first-pass instance is feasible by construction
                prop_assert!(
                    rep.status == QpStatus::Solved && rep_ref.status == QpStatus::Solved,
                    "feasible problem not solved: {:?} / {:?}; clarabel {:?}",
                    rep.status,
                    rep.hard_status,
                    rep_ref.status
                );
                st.solved += 1;
                let z = qp.z().clone();
                check_constraints(&c, &z, friction, eps, limited)?;
                if !pyramid {
                    continue;
                }
                let asr = rep.active_set.unwrap();
                if rep.hard_status.is_none() {
                    prop_assert!(asr.certified);
                    match asr.path {
                        AsPath::Cold => st.as_cold += 1,
                        AsPath::Warm => st.as_warm += 1,
                    }
                } else {
                    st.as_fallback += 1;
                    eprintln!("clarabel answered: {asr:?}");
                }
                if rep.active_set.is_some_and(|_| {
                    active_set_rows(&qp)
                        .iter()
                        .any(|&i| matches!(qp.hard_rows()[i], RowKind::Torque { .. }))
                }) {
                    st.active_torque += 1;
                }
                // (1) the active-set answer equals clarabel's. Where it does not, clarabel's
                // polish failed (a degenerate instance), the active-set point is certified
                // (and checked by (2) below) and its cost is not above clarabel's: the
                // difference is clarabel's interior-point error; counted and bounded.
                let diff_ref = (&z - reference.z()).amax();
                if diff_ref > AGREE_N {
                    let cost_of = |v: &DVector<f64>| match cost {
                        CostKind::MinTorque => (&T * v).norm_squared(),
                        CostKind::MinForce => v.norm_squared(),
                    };
                    let (ca, cc) = (cost_of(&z), cost_of(reference.z()));
                    eprintln!(
                        "differ by {diff_ref:.3e} N: cost active set {ca:.15e}, clarabel \
                         {cc:.15e}, clarabel polished {}, clarabel iterations {}",
                        reference.last_polished(),
                        rep_ref.iterations
                    );
                    prop_assert!(
                        rep.hard_status.is_none()
                            && !reference.last_polished()
                            && ca <= cc * (1.0 + 1e-12),
                        "active set and clarabel differ by {diff_ref:.3e} N (pass {pass}, \
                         {asr:?}, clarabel polished {})",
                        reference.last_polished()
                    );
                    st.clarabel_inexact += 1;
                    st.worst_clarabel_inexact = st.worst_clarabel_inexact.max(diff_ref);
                } else {
                    st.worst_vs_clarabel = st.worst_vs_clarabel.max(diff_ref);
                }
                // (2) an independent KKT solve on the active set the solver reports
                if rep.hard_status.is_none() {
                    let zk = kkt_check(&c, &qp, &active_set_rows(&qp), eps, cost)?;
                    check_constraints(&c, &zk, friction, eps, limited)?;
                    let diff = (&zk - &z).amax();
                    st.worst_kkt = st.worst_kkt.max(diff);
                    // (the SVD solve with its 1e-13 cut-off is the less accurate of the
                    // two on nearly dependent active rows, hence 1e-6 N here)
                    prop_assert!(
                        diff <= 1e-6,
                        "KKT solve disagrees by {diff} N; certificate {:?}",
                        asr.certificate
                    );
                }
                // (3) clarabel's own active set, as before: the KKT point on it is the
                // optimum (retry without ambiguous rows when it does not certify)
                let zk = match kkt_check(
                    &c,
                    &reference,
                    &clarabel_active(&reference, false),
                    eps,
                    cost,
                )
                .and_then(|zk| check_constraints(&c, &zk, friction, eps, limited).map(|_| zk))
                {
                    Ok(zk) => zk,
                    Err(_) => {
                        let zk = kkt_check(
                            &c,
                            &reference,
                            &clarabel_active(&reference, true),
                            eps,
                            cost,
                        )?;
                        check_constraints(&c, &zk, friction, eps, limited)?;
                        zk
                    }
                };
                let diff = (&zk - reference.z()).amax();
                let (s, d) = reference.hard_slacks_duals();
                let amb = s
                    .iter()
                    .zip(d)
                    .skip(6)
                    .map(|(a, b)| a.max(*b))
                    .fold(f64::INFINITY, f64::min);
                let tol = if amb < 1e-4 && diff > 1e-6 {
                    st.degenerate_1e4 += 1;
                    1e-4
                } else {
                    1e-6
                };
                prop_assert!(
                    diff <= tol,
                    "KKT solve on clarabel's set disagrees by {diff} N; min max(s,d) = {amb:.3e}"
                );
            }
            Ok(())
        })
        .unwrap();
    let st = stats.into_inner();
    eprintln!(
        "n={n} {friction:?} {cost:?} limited={limited} eps={eps}: {st:?} (worst |z_as − z_clarabel| \
         {:.2e} N)",
        st.worst_vs_clarabel
    );
    assert!(
        st.skipped <= CASES / 10,
        "too many degenerate draws: {st:?}"
    );
    assert!(
        st.degenerate_1e4 <= CASES / 100,
        "too many degenerate instances: {st:?}"
    );
    if pyramid {
        assert!(st.clarabel_inexact <= CASES / 100, "{st:?}");
        // the certified active-set answer is the rule, clarabel the exception
        assert!(st.as_fallback <= st.solved / 100, "{st:?}");
        // the second pass of each draw is a next tick: the warm start holds there
        assert!(
            st.as_warm >= st.solved * 2 / 5 - st.infeasible_agreed,
            "{st:?}"
        );
        assert!(st.as_cold >= st.solved / 4, "{st:?}");
        if limited {
            assert!(
                st.active_torque >= CASES / 20,
                "too few cases with an active torque row: {st:?}"
            );
        }
    }
}

#[test]
fn pyramid_min_torque_unlimited_n3() {
    run_props(
        3,
        FrictionModel::Pyramid,
        CostKind::MinTorque,
        false,
        0.3,
        1,
    );
}

// The property suite of the active-set solver against clarabel: n = 3 and 4, both
// costs, ε = 0 and 0.3, with torque boxes that make (18) active in many draws.

#[test]
fn pyramid_min_torque_limited_n3() {
    run_props(3, FrictionModel::Pyramid, CostKind::MinTorque, true, 0.3, 2);
}

#[test]
fn pyramid_min_force_limited_n3() {
    run_props(3, FrictionModel::Pyramid, CostKind::MinForce, true, 0.3, 3);
}

#[test]
fn pyramid_min_torque_limited_n4() {
    run_props(4, FrictionModel::Pyramid, CostKind::MinTorque, true, 0.3, 4);
}

#[test]
fn pyramid_min_force_limited_n4() {
    run_props(4, FrictionModel::Pyramid, CostKind::MinForce, true, 0.3, 8);
}

#[test]
fn pyramid_no_margin_n3() {
    run_props(3, FrictionModel::Pyramid, CostKind::MinTorque, true, 0.0, 5);
}

#[test]
fn pyramid_no_margin_min_force_n3() {
    run_props(3, FrictionModel::Pyramid, CostKind::MinForce, true, 0.0, 9);
}

#[test]
fn pyramid_no_margin_n4() {
    run_props(
        4,
        FrictionModel::Pyramid,
        CostKind::MinTorque,
        true,
        0.0,
        10,
    );
}

#[test]
fn pyramid_no_margin_min_force_n4() {
    run_props(4, FrictionModel::Pyramid, CostKind::MinForce, true, 0.0, 11);
}

#[test]
fn soc_limited_n3_and_n4() {
    run_props(
        3,
        FrictionModel::SecondOrderCone,
        CostKind::MinTorque,
        true,
        0.3,
        6,
    );
    run_props(
        4,
        FrictionModel::SecondOrderCone,
        CostKind::MinTorque,
        false,
        0.3,
        7,
    );
}

/// The exact cone contains the pyramid set (soc_margin), so its optimum is never worse.
#[test]
fn soc_cost_never_above_pyramid() {
    let n = 3;
    let mut pyr = GraspForceQp::new(spec(
        n,
        FrictionModel::Pyramid,
        CostKind::MinTorque,
        0.3,
        false,
    ))
    .unwrap();
    let mut soc = GraspForceQp::new(spec(
        n,
        FrictionModel::SecondOrderCone,
        CostKind::MinTorque,
        0.3,
        false,
    ))
    .unwrap();
    let mut both = 0;
    for seed in 0..200u64 {
        let Some(c) = make_case(seed * 7919 + 3, n, (1.0, 1.0)) else {
            continue;
        };
        let a = pyr.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
        let b = soc.solve(&c.W, &c.R, &c.g.J_h, &c.g.g_hat, &c.u_m);
        if a.status == QpStatus::Solved && b.status == QpStatus::Solved {
            both += 1;
            let T = T_of(&c);
            let cost = |z: &DVector<f64>| (&T * z).norm_squared();
            assert!(cost(soc.z()) <= cost(pyr.z()) * (1.0 + 1e-6) + 1e-12);
        }
    }
    assert!(both > 150);
}

fn core_for(law: LawKind, eps: f64, n: usize) -> ControlCore {
    let p = ControllerParams {
        law,
        epsilon: eps,
        alpha_rad: 0.0,
        torque_limits: TorqueLimits::Symmetric(0.6),
        ..ControllerParams::default()
    };
    ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap()
}

/// Laws B and C coincide at ε = 0 and α = 0 (same z, u over a sequence of ticks).
#[test]
fn laws_b_and_c_coincide_at_zero_margin() {
    for n in [3usize, 4] {
        let mut b = core_for(LawKind::ConventionalGfo, 0.3, n); // B ignores ε
        let mut c = core_for(LawKind::Proposed, 0.0, n);
        let mut rng = Rng(99 + n as u64);
        let g0 = random_grasp(&mut rng, n);
        for k in 0..50 {
            // a slowly moving grasp (the task frame drifts, so e ≠ 0 and the PID acts)
            let mut g = g0.clone();
            let shift = Vector3::new(0.001 * k as f64, -0.0005 * k as f64, 0.0);
            for i in 0..n {
                g.p_t[i] += shift;
                g.p_c[i] += shift;
            }
            let s = GraspSample {
                p_t: &g.p_t,
                p_c: &g.p_c,
                J_h: &g.J_h,
                g_hat: &g.g_hat,
            };
            let ob = b.step(&s).clone();
            let oc = c.step(&s).clone();
            assert_eq!(ob.status, oc.status);
            assert!((&ob.u - &oc.u).amax() <= 1e-12, "tick {k}");
            assert!((&ob.z - &oc.z).amax() <= 1e-12, "tick {k}");
            assert!(ob.status.is_law_output());
        }
    }
}

/// Law A: the planned force realises u_m exactly through PᵀĜ (the squeeze is in Ker Ĝ).
#[test]
fn law_a_realises_um() {
    for n in [3usize, 4] {
        let p = ControllerParams {
            law: LawKind::ConventionalCentroid,
            ..ControllerParams::default()
        };
        let mut core = ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
        let mut rng = Rng(5 + n as u64);
        let g = random_grasp(&mut rng, n);
        core.set_reference(Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
            .unwrap();
        let s = GraspSample {
            p_t: &g.p_t,
            p_c: &g.p_c,
            J_h: &g.J_h,
            g_hat: &g.g_hat,
        };
        let out = core.step(&s).clone();
        assert_eq!(out.status, TickStatus::Solved);
        let tf = task_frame(&g.p_t).unwrap();
        let mut W = DMatrix::zeros(6, 3 * n);
        manipulation_matrix(
            &g.p_c,
            &tf.p_a,
            &tf.gamma,
            &vec![Matrix3::identity(); n],
            &mut W,
        );
        let w = &W * &out.f_c;
        for k in 0..6 {
            assert!((w[k] - out.u_m[k]).abs() < 1e-9 * (1.0 + out.u_m[k].abs()));
        }
        let u = g.J_h.transpose() * &out.f_c + &g.g_hat;
        assert!((u - &out.u).amax() < 1e-12);
    }
}
