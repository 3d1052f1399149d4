//! Construction of the grasp-force QP (20): the spec validated, the row structure of
//! the hard and the soft problem from the structural masks (which entries of T = Ĵ_hᵀ
//! R_pc, Q̂ and each row can be non-zero), and the two clarabel solvers built once on
//! placeholder data of that structure, so that every later tick updates them in place.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, NonnegativeConeT, SecondOrderConeT, SupportedConeT, ZeroConeT,
};
use nalgebra::{DMatrix, DVector};

use super::{CostKind, GfoSpec, GraspForceQp, QpSettings, QpWarmStart, RowKind};
use crate::active_set::{ActiveSetQp, AsTolerances, WARM_START_MAX_ROWS};
use crate::error::ParamError;
use crate::friction::{FrictionModel, linearised_friction};

/// The fixed CSC layout of one problem: its size and which (row, col) each stored
/// entry of A and of P is.
pub(super) struct Structure {
    pub(super) rows: usize,
    pub(super) cols: usize,
    /// (row, col) of each CSC entry of A, in CSC order.
    pub(super) a_entries: Vec<(usize, usize)>,
    /// (row, col) of each CSC entry of P (upper triangle), in CSC order.
    pub(super) p_entries: Vec<(usize, usize)>,
}

/// One problem's constraint layout before its solver is built: the structural mask of
/// A (rows × cols) and clarabel's cones over its rows.
struct RowLayout {
    mask: DMatrix<bool>,
    cones: Vec<SupportedConeT<f64>>,
}

impl GraspForceQp {
    /// Validates the spec and builds both clarabel solvers (the only allocations).
    pub fn new(spec: GfoSpec) -> Result<Self, ParamError> {
        validate_spec(&spec)?;
        let GfoSpec {
            n,
            m,
            friction,
            cost,
            mu_tilde,
            epsilon,
            tau_min,
            tau_max,
            jh_mask,
            settings,
        } = spec;
        let nz = 3 * n;
        let jh_mask = match jh_mask {
            Some(mk) => {
                if mk.shape() != (nz, m) {
                    return Err(ParamError::invalid("jh_mask", "must be 3n × m"));
                }
                mk
            }
            None => DMatrix::from_element(nz, m, true),
        };
        let block_jh =
            m == nz && (0..nz).all(|r| (0..m).all(|j| !jh_mask[(r, j)] || r / 3 == j / 3));
        let t_mask = torque_map_mask(&jh_mask, n, m);
        let q_mask = cost_mask(&t_mask, cost);
        let torque_rows = torque_rows(&tau_min, &tau_max);
        let has_sigma = epsilon > 0.0;

        let (hard_rows, row_kinds) = hard_layout(n, friction, &torque_rows, &t_mask);
        let (hard, hard_s) = build_solver(&q_mask, &vec![0.0; nz], &hard_rows, 6, &settings)?;
        let (soft_rows, p_mask_s, q_s) = soft_layout(
            n,
            friction,
            &torque_rows,
            &t_mask,
            &q_mask,
            &settings,
            has_sigma,
        );
        let (soft, soft_s) = build_solver(&p_mask_s, &q_s, &soft_rows, 0, &settings)?;
        if !hard.is_data_update_allowed() || !soft.is_data_update_allowed() {
            return Err(ParamError::Qp("clarabel refuses in-place updates".into()));
        }

        let (rows_h, rows_s, cols_s) = (hard_s.rows, soft_s.rows, soft_s.cols);
        let blocks = row_blocks(&row_kinds, block_jh);
        Ok(Self {
            n,
            m,
            friction,
            cost,
            mu_tilde,
            mu_prime: linearised_friction(mu_tilde),
            epsilon,
            tau_min,
            tau_max,
            torque_rows,
            settings,
            has_sigma,
            hard,
            soft,
            p_nz_h: vec![0.0; hard_s.p_entries.len()],
            a_nz_h: vec![0.0; hard_s.a_entries.len()],
            p_nz_s: vec![0.0; soft_s.p_entries.len()],
            a_nz_s: vec![0.0; soft_s.a_entries.len()],
            hard_s,
            soft_s,
            block_jh,
            block_tick: false,
            off_blocks_zero: false,
            off_block_mask: if block_jh {
                super::off_block_mask(n)
            } else {
                Vec::new()
            },
            t_blocks: vec![[[0.0; 3]; 3]; n],
            torque_rows_off_zero: false,
            friction_rows_written: false,
            T: DMatrix::zeros(m, nz),
            Q: DMatrix::zeros(nz, nz),
            a_rows: vec![0.0; rows_h * nz],
            A_h: DMatrix::zeros(rows_h, nz),
            a_h_synced: true,
            rows_in_aset: false,
            b_h: vec![0.0; rows_h],
            A_s: DMatrix::zeros(rows_s, cols_s),
            b_s: vec![0.0; rows_s],
            tz: DVector::zeros(m),
            t_row_norm: vec![0.0; m],
            verified_wrench_residual: f64::INFINITY,
            z: DVector::zeros(nz),
            row_kinds,
            kkt: DMatrix::zeros(nz + rows_h, nz + rows_h),
            kkt_rhs: DVector::zeros(nz + rows_h),
            active: Vec::with_capacity(rows_h),
            polished: false,
            aset: active_set_solver(friction, nz, rows_h, &settings).map(|mut a| {
                a.set_row_blocks(&blocks);
                a
            }),
            warm: QpWarmStart::cold(),
        })
    }
}

/// The in-house active-set solver of the hard pyramid QP (H = Q̂, the six wrench rows
/// (14) as equalities), if the problem is a pyramid one small enough for its warm
/// start; `None` for the exact cone.
fn active_set_solver(
    friction: FrictionModel,
    nz: usize,
    rows_h: usize,
    settings: &QpSettings,
) -> Option<ActiveSetQp> {
    (friction == FrictionModel::Pyramid && rows_h <= WARM_START_MAX_ROWS).then(|| {
        ActiveSetQp::new(
            nz,
            6,
            rows_h,
            AsTolerances {
                certificate: settings.certificate_tol,
                ..AsTolerances::default()
            },
        )
    })
}

/// The 3 × 3 column block each hard row can be non-zero in (see
/// [`ActiveSetQp::set_row_blocks`]): a contact's pyramid rows (17) its own block, a
/// torque row (18) its joint's finger's block when Ĵ_h is block diagonal, the wrench
/// rows (14) none.
fn row_blocks(row_kinds: &[RowKind], block_jh: bool) -> Vec<Option<usize>> {
    row_kinds
        .iter()
        .map(|k| match *k {
            RowKind::Pyramid { contact, .. } => Some(contact),
            RowKind::Torque { joint, .. } if block_jh => Some(joint / 3),
            _ => None,
        })
        .collect()
}

/// Checks the spec's sizes (n ≥ 3 contacts, m ≥ 1 joints), μ̃ > 0 and ε ≥ 0 of (17),
/// the torque limits of (18) and the solver settings.
fn validate_spec(spec: &GfoSpec) -> Result<(), ParamError> {
    let GfoSpec {
        n,
        m,
        mu_tilde,
        epsilon,
        ..
    } = *spec;
    if n < 3 {
        return Err(ParamError::Size(format!(
            "n = {n}: need at least 3 contacts"
        )));
    }
    if m == 0 {
        return Err(ParamError::Size("m = 0".into()));
    }
    if !(mu_tilde.is_finite() && mu_tilde > 0.0) {
        return Err(ParamError::invalid("mu_tilde", "must be finite and > 0"));
    }
    if !(epsilon.is_finite() && epsilon >= 0.0) {
        return Err(ParamError::invalid("epsilon", "must be finite and ≥ 0"));
    }
    validate_limits(&spec.tau_min, &spec.tau_max, m)?;
    validate_settings(&spec.settings)
}

/// Structural mask of T = Ĵ_hᵀ R_pc (m × 3n) of (18): joint j and contact i interact
/// when any row of Ĵ_h's block i is non-zero in column j (R_pc mixes the three).
fn torque_map_mask(jh_mask: &DMatrix<bool>, n: usize, m: usize) -> DMatrix<bool> {
    let nz = 3 * n;
    let mut t_mask = DMatrix::from_element(m, nz, false);
    for j in 0..m {
        for i in 0..n {
            let any = (0..3).any(|k| jh_mask[(3 * i + k, j)]);
            for c in 0..3 {
                t_mask[(j, 3 * i + c)] = any;
            }
        }
    }
    t_mask
}

/// Structural mask of the cost Q̂ of (20) (3n × 3n): the diagonal, and for the minimum
/// torque cost Q = TᵀT every pair of columns of T that share a joint.
fn cost_mask(t_mask: &DMatrix<bool>, cost: CostKind) -> DMatrix<bool> {
    let (m, nz) = t_mask.shape();
    let mut q_mask = DMatrix::from_element(nz, nz, false);
    for a in 0..nz {
        q_mask[(a, a)] = true;
        if cost == CostKind::MinTorque {
            for b in 0..nz {
                if (0..m).any(|j| t_mask[(j, a)] && t_mask[(j, b)]) {
                    q_mask[(a, b)] = true;
                }
            }
        }
    }
    q_mask
}

/// The torque rows of (18), (joint, upper): every finite upper bound, then every finite
/// lower bound (an infinite bound has no row).
fn torque_rows(tau_min: &[f64], tau_max: &[f64]) -> Vec<(usize, bool)> {
    let mut torque_rows = Vec::new();
    for (j, &t) in tau_max.iter().enumerate() {
        if t.is_finite() {
            torque_rows.push((j, true));
        }
    }
    for (j, &t) in tau_min.iter().enumerate() {
        if t.is_finite() {
            torque_rows.push((j, false));
        }
    }
    torque_rows
}

/// Friction rows per contact: 4 for the pyramid (17), 3 for the exact cone.
fn friction_rows(friction: FrictionModel, n: usize) -> usize {
    match friction {
        FrictionModel::Pyramid => 4 * n,
        FrictionModel::SecondOrderCone => 3 * n,
    }
}

/// The hard QP's rows: [wrench (14) 6 | torque (18) k | pyramid (17) 4n] or [wrench |
/// torque | SOC 3n], their cones and what each row means.
fn hard_layout(
    n: usize,
    friction: FrictionModel,
    torque_rows: &[(usize, bool)],
    t_mask: &DMatrix<bool>,
) -> (RowLayout, Vec<RowKind>) {
    let nz = 3 * n;
    let k_tau = torque_rows.len();
    let rows_h = 6 + k_tau + friction_rows(friction, n);
    let mut mask_h = DMatrix::from_element(rows_h, nz, false);
    let mut row_kinds = Vec::with_capacity(rows_h);
    for r in 0..6 {
        for c in 0..nz {
            mask_h[(r, c)] = true;
        }
        row_kinds.push(RowKind::Wrench(r));
    }
    for (k, &(j, upper)) in torque_rows.iter().enumerate() {
        for c in 0..nz {
            mask_h[(6 + k, c)] = t_mask[(j, c)];
        }
        row_kinds.push(RowKind::Torque { joint: j, upper });
    }
    let f0 = 6 + k_tau;
    fill_friction_mask(&mut mask_h, f0, n, friction, None);
    for i in 0..n {
        match friction {
            FrictionModel::Pyramid => {
                for row in 0..4 {
                    row_kinds.push(RowKind::Pyramid { contact: i, row });
                }
            }
            FrictionModel::SecondOrderCone => {
                for row in 0..3 {
                    row_kinds.push(RowKind::Soc { contact: i, row });
                }
            }
        }
    }
    let mut cones_h: Vec<SupportedConeT<f64>> = vec![ZeroConeT(6)];
    match friction {
        FrictionModel::Pyramid => cones_h.push(NonnegativeConeT(k_tau + 4 * n)),
        FrictionModel::SecondOrderCone => {
            if k_tau > 0 {
                cones_h.push(NonnegativeConeT(k_tau));
            }
            cones_h.extend((0..n).map(|_| SecondOrderConeT(3)));
        }
    }
    (
        RowLayout {
            mask: mask_h,
            cones: cones_h,
        },
        row_kinds,
    )
}

/// The soft fallback's layout: columns [z 3n | t 6 | σ?], rows [wrench ±12 | σ 2? |
/// torque k | friction], its cones, the mask of its P (Q̂ on the z block) and its linear
/// cost (w_t on t, w_σ on σ).
#[allow(clippy::too_many_arguments)]
fn soft_layout(
    n: usize,
    friction: FrictionModel,
    torque_rows: &[(usize, bool)],
    t_mask: &DMatrix<bool>,
    q_mask: &DMatrix<bool>,
    settings: &QpSettings,
    has_sigma: bool,
) -> (RowLayout, DMatrix<bool>, Vec<f64>) {
    let nz = 3 * n;
    let k_tau = torque_rows.len();
    let n_sig = usize::from(has_sigma);
    let cols_s = nz + 6 + n_sig;
    let sig_rows = 2 * n_sig;
    let rows_s = 12 + sig_rows + k_tau + friction_rows(friction, n);
    let mut mask_s = DMatrix::from_element(rows_s, cols_s, false);
    for r in 0..6 {
        for c in 0..nz {
            mask_s[(r, c)] = true;
            mask_s[(6 + r, c)] = true;
        }
        mask_s[(r, nz + r)] = true;
        mask_s[(6 + r, nz + r)] = true;
    }
    if has_sigma {
        mask_s[(12, nz + 6)] = true;
        mask_s[(13, nz + 6)] = true;
    }
    let t0 = 12 + sig_rows;
    for (k, &(j, _)) in torque_rows.iter().enumerate() {
        for c in 0..nz {
            mask_s[(t0 + k, c)] = t_mask[(j, c)];
        }
    }
    let f0s = t0 + k_tau;
    fill_friction_mask(&mut mask_s, f0s, n, friction, has_sigma.then_some(nz + 6));
    let mut cones_s: Vec<SupportedConeT<f64>> = Vec::new();
    match friction {
        FrictionModel::Pyramid => cones_s.push(NonnegativeConeT(12 + sig_rows + k_tau + 4 * n)),
        FrictionModel::SecondOrderCone => {
            cones_s.push(NonnegativeConeT(12 + sig_rows + k_tau));
            cones_s.extend((0..n).map(|_| SecondOrderConeT(3)));
        }
    }
    let mut p_mask_s = DMatrix::from_element(cols_s, cols_s, false);
    p_mask_s.view_mut((0, 0), (nz, nz)).copy_from(q_mask);
    let mut q_s = vec![0.0; cols_s];
    for v in q_s.iter_mut().skip(nz).take(6) {
        *v = settings.wrench_penalty;
    }
    if has_sigma {
        q_s[nz + 6] = settings.margin_penalty;
    }
    (
        RowLayout {
            mask: mask_s,
            cones: cones_s,
        },
        p_mask_s,
        q_s,
    )
}

/// One clarabel solver on placeholder data of the given structure (P from the upper
/// triangle of `p_mask`, linear cost `q`, A from `rows`, b 0 on the first `n_eq` rows),
/// and the structure that later ticks fill in place.
fn build_solver(
    p_mask: &DMatrix<bool>,
    q: &[f64],
    rows: &RowLayout,
    n_eq: usize,
    settings: &QpSettings,
) -> Result<(DefaultSolver<f64>, Structure), ParamError> {
    let (P, p_entries) = csc_from_mask(p_mask, true);
    let (A, a_entries) = csc_from_mask(&rows.mask, false);
    let (n_rows, n_cols) = rows.mask.shape();
    let b = placeholder_b(n_rows, n_eq);
    let solver = DefaultSolver::new(&P, q, &A, &b, &rows.cones, clarabel_settings(settings))
        .map_err(|e| ParamError::Qp(e.to_string()))?;
    Ok((
        solver,
        Structure {
            rows: n_rows,
            cols: n_cols,
            a_entries,
            p_entries,
        },
    ))
}

fn csc_from_mask(mask: &DMatrix<bool>, upper_only: bool) -> (CscMatrix<f64>, Vec<(usize, usize)>) {
    let (m, n) = mask.shape();
    let mut colptr = Vec::with_capacity(n + 1);
    let mut rowval = Vec::new();
    let mut entries = Vec::new();
    colptr.push(0);
    for c in 0..n {
        for r in 0..m {
            if mask[(r, c)] && (!upper_only || r <= c) {
                rowval.push(r);
                entries.push((r, c));
            }
        }
        colptr.push(rowval.len());
    }
    let nz = rowval.len();
    // placeholder values: 1 on the diagonal of P / every structural entry of A
    let nzval = vec![1.0; nz];
    (CscMatrix::new(m, n, colptr, rowval, nzval), entries)
}

fn clarabel_settings(s: &QpSettings) -> DefaultSettings<f64> {
    DefaultSettings {
        max_iter: s.max_iter,
        time_limit: s.time_limit_s.unwrap_or(f64::INFINITY),
        verbose: false,
        tol_gap_abs: s.tol,
        tol_gap_rel: s.tol,
        tol_feas: s.tol,
        equilibrate_enable: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        direct_solve_method: "qdldl".to_string(),
        max_threads: 1,
        ..DefaultSettings::default()
    }
}

fn placeholder_b(rows: usize, n_zero: usize) -> Vec<f64> {
    // placeholder right-hand side: 0 on the equality rows, 1 elsewhere
    let mut b = vec![1.0; rows];
    for v in b.iter_mut().take(n_zero) {
        *v = 0.0;
    }
    b
}

fn fill_friction_mask(
    mask: &mut DMatrix<bool>,
    f0: usize,
    n: usize,
    friction: FrictionModel,
    sigma_col: Option<usize>,
) {
    for i in 0..n {
        match friction {
            FrictionModel::Pyramid => {
                let r0 = f0 + 4 * i;
                for r in 0..4 {
                    mask[(r0 + r, 3 * i + 2)] = true;
                    mask[(r0 + r, 3 * i + if r < 2 { 0 } else { 1 })] = true;
                    if let Some(sc) = sigma_col {
                        mask[(r0 + r, sc)] = true;
                    }
                }
            }
            FrictionModel::SecondOrderCone => {
                let r0 = f0 + 3 * i;
                mask[(r0, 3 * i + 2)] = true;
                mask[(r0 + 1, 3 * i)] = true;
                mask[(r0 + 2, 3 * i + 1)] = true;
                if let Some(sc) = sigma_col {
                    mask[(r0, sc)] = true;
                }
            }
        }
    }
}

pub(crate) fn validate_limits(
    tau_min: &[f64],
    tau_max: &[f64],
    m: usize,
) -> Result<(), ParamError> {
    if tau_min.len() != m || tau_max.len() != m {
        return Err(ParamError::invalid(
            "torque_limits",
            format!("need {m} lower and upper bounds"),
        ));
    }
    for (lo, hi) in tau_min.iter().zip(tau_max) {
        if lo.is_nan()
            || hi.is_nan()
            || *lo == f64::INFINITY
            || *hi == f64::NEG_INFINITY
            || lo >= hi
        {
            return Err(ParamError::invalid(
                "torque_limits",
                "each joint needs τ_min < τ_max (±∞ allowed for no bound), no NaN",
            ));
        }
    }
    Ok(())
}

fn validate_settings(s: &QpSettings) -> Result<(), ParamError> {
    if s.max_iter == 0 {
        return Err(ParamError::invalid("qp.max_iter", "must be > 0"));
    }
    if !(s.tol.is_finite() && s.tol > 0.0 && s.tol < 1e-2) {
        return Err(ParamError::invalid("qp.tol", "must be in (0, 1e-2)"));
    }
    if let Some(t) = s.time_limit_s
        && (t.is_nan() || t <= 0.0)
    {
        return Err(ParamError::invalid("qp.time_limit_s", "must be > 0"));
    }
    if !(s.wrench_penalty.is_finite() && s.wrench_penalty > 0.0) {
        return Err(ParamError::invalid(
            "qp.wrench_penalty",
            "must be finite and > 0",
        ));
    }
    if !(s.margin_penalty.is_finite() && s.margin_penalty > 0.0) {
        return Err(ParamError::invalid(
            "qp.margin_penalty",
            "must be finite and > 0",
        ));
    }
    if !(s.verify_tol.is_finite() && s.verify_tol > 0.0) {
        return Err(ParamError::invalid(
            "qp.verify_tol",
            "must be finite and > 0",
        ));
    }
    Ok(())
}
