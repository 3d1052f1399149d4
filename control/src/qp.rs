//! Grasp-force optimisation (20) under (14), (17), (18): an in-house active-set solver
//! with a per-tick KKT certificate (pyramid), clarabel as its fallback and for the
//! exact cone, plus the soft-wrench fallback.
//!
//! # Solvers
//!
//! For the pyramid (17) with [`QpMethod::ActiveSet`] (the default) the hard QP is
//! solved by the dense Goldfarb–Idnani dual active-set method of
//! [`crate::active_set`], warm-started from the previous tick's active set
//! ([`QpWarmStart`], see [`GraspForceQp::warm_start`]) and allocation-free. Its answer
//! is used only when its KKT certificate passes ([`crate::active_set::KktCertificate`]:
//! primal feasibility of (14), (17), (18), dual feasibility, stationarity and
//! complementarity, each within `QpSettings::certificate_tol` relative to the stated
//! scales) and the physical check of (14), (17), (18) below holds. Otherwise (not
//! certified, infeasible, H not positive definite, step cap) clarabel solves the same
//! hard QP exactly as before, and the soft fallback follows if that fails too. The
//! exact-cone variant (`FrictionModel::SecondOrderCone`) always uses clarabel;
//! [`QpMethod::Clarabel`] forces clarabel for the pyramid as well (the reference).
//! Why the active-set solver is in-house: see [`crate::active_set`].
//!
//! # Formulation (the "hard" QP, eq. 20)
//!
//! Variables z ∈ R^{3n} (contact forces in the contact frames C_i, (f_x, f_y, f_n)).
//!
//! ```text
//! minimise   ½ zᵀ Q̂ z,          Q̂ = Q / tr Q,  Q = TᵀT (min torque) or I (min force)
//! subject to W z = u_m                                   (14)  W = Pᵀ Ĝ R_pc
//!            Λ(μ̃′) z ≥ ε           (pyramid)             (17)
//!         or μ̃ f_n,i − ‖f_t,i‖ ≥ √2 ε for every i (SOC)   beyond the paper
//!            τ_min ≤ T z + ĝ ≤ τ_max                     (18)  T = Ĵ_hᵀ R_pc
//! ```
//! Rows with an infinite torque bound are omitted. Every linear row is scaled to unit
//! 2-norm (the SOC blocks are left unscaled, they are already O(1)); clarabel's own
//! equilibration is disabled so that the solver built once at construction from
//! placeholder data stays well scaled for every later tick. Presolve is off and the
//! CSC patterns come from structural masks (the Jacobian's block structure), so
//! `update_P`/`update_A`/`update_b` are accepted in place every tick.
//!
//! # Fallback (the "soft" QP)
//!
//! When the hard QP is not solved (primal infeasible, iteration limit, numerical
//! error, or the returned point fails the post-solve check of (14), (17), (18)), a
//! second pre-built solver minimises
//!
//! ```text
//! ½ zᵀ Q̂ z + w_t Σ t_i + w_σ σ
//! s.t. −t ≤ W̄ z − ū_m ≤ t          (W̄, ū_m: the unit-row-scaled (14), t ∈ R⁶)
//!      Λ z ≥ (ε − σ)·1  or  μ̃ f_n − ‖f_t‖ ≥ √2 (ε − σ),   0 ≤ σ ≤ ε   (only if ε > 0)
//!      τ_min ≤ T z + ĝ ≤ τ_max      (hard)
//! ```
//! The L1 penalty on the wrench residual is exact for w_t above the multiplier norm,
//! so for a feasible instance the soft QP returns the hard solution; with w_σ ≫ w_t the
//! friction margin is only reduced when the torque box leaves no other choice. The
//! soft problem is feasible whenever ĝ itself lies in the torque box (z = 0, σ = ε).
//! Statuses: [`QpStatus::WrenchRelaxed`] (σ = 0: (17)/(18) hold, (14) relaxed),
//! [`QpStatus::MarginRelaxed`] ((17) holds with the reduced margin ε − σ ≥ 0, i.e. the
//! linearised cone still holds), [`QpStatus::Failed`] (no usable point, z = 0).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus,
    SupportedConeT, ZeroConeT,
};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3, Vector6};

pub use crate::active_set::QpWarmStart;
use crate::active_set::{
    ActiveSetFault, ActiveSetQp, AsReport, AsStatus, AsTolerances, WARM_START_MAX_ROWS,
};
use crate::error::ParamError;
use crate::friction::{FrictionModel, linearised_friction, pyramid_block, soc_margin};

/// Which solver answers the hard pyramid QP first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum QpMethod {
    /// The certified active-set solver, clarabel only when its certificate fails.
    #[default]
    ActiveSet,
    /// clarabel every tick (the reference; the behaviour before the active-set solver).
    Clarabel,
}

/// Cost matrix choice of (20).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CostKind {
    /// Q = R_pcᵀ Ĵ_h Ĵ_hᵀ R_pc: minimise actuator torque (the paper's choice).
    #[default]
    MinTorque,
    /// Q = I: minimise internal force.
    MinForce,
}

/// Solver settings of the grasp-force QP.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QpSettings {
    /// clarabel iteration limit (default 50).
    pub max_iter: u32,
    /// clarabel gap and feasibility tolerances (default 1e-8).
    pub tol: f64,
    /// clarabel time limit per solve [s]; `None` = unlimited (default).
    pub time_limit_s: Option<f64>,
    /// L1 weight w_t on the wrench residual in the soft fallback (default 1e3).
    pub wrench_penalty: f64,
    /// Weight w_σ on the friction-margin reduction in the soft fallback (default 1e5).
    pub margin_penalty: f64,
    /// Post-solve check tolerance on (14), (17), (18), relative to 1 + |rhs| (default 1e-6).
    pub verify_tol: f64,
    /// Solver of the hard pyramid QP (default: active set, clarabel as fallback).
    pub method: QpMethod,
    /// Tolerance τ of the active-set KKT certificate (default 1e-9; the rows are scaled
    /// to unit norm, see [`crate::active_set::KktCertificate::passes`]).
    pub certificate_tol: f64,
}

impl Default for QpSettings {
    fn default() -> Self {
        Self {
            max_iter: 50,
            tol: 1e-10,
            time_limit_s: None,
            wrench_penalty: 1e3,
            margin_penalty: 1e5,
            verify_tol: 1e-6,
            method: QpMethod::ActiveSet,
            certificate_tol: 1e-9,
        }
    }
}

/// Construction data of [`GraspForceQp`].
#[derive(Debug, Clone, PartialEq)]
pub struct GfoSpec {
    /// Contacts n ≥ 3.
    pub n: usize,
    /// Joints m (3n under Assumption 1, but any m ≥ 1 is accepted here).
    pub m: usize,
    /// Pyramid (17) or exact cone with margin.
    pub friction: FrictionModel,
    /// Cost choice.
    pub cost: CostKind,
    /// Effective friction μ̃ (the pyramid uses μ̃′ = μ̃/√2).
    pub mu_tilde: f64,
    /// Margin ε ≥ 0 of (17) (pyramid units; the SOC uses √2 ε).
    pub epsilon: f64,
    /// Lower torque bounds (length m, −∞ allowed = no row).
    pub tau_min: Vec<f64>,
    /// Upper torque bounds (length m, +∞ allowed = no row).
    pub tau_max: Vec<f64>,
    /// Structural pattern of Ĵ_h (3n × m); `None` = dense.
    pub jh_mask: Option<DMatrix<bool>>,
    /// Solver settings.
    pub settings: QpSettings,
}

/// Outcome class of one QP solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpStatus {
    /// The hard QP (20) solved and passed the check of (14), (17), (18).
    Solved,
    /// Fallback: soft QP solved with σ = 0; (17), (18) hold, (14) is relaxed (L1).
    WrenchRelaxed,
    /// Fallback: the friction margin was reduced as well (ε − σ, σ > 0); (18) holds.
    MarginRelaxed,
    /// Neither QP produced a usable point (e.g. ĝ alone violates the torque box).
    Failed(QpFailure),
}

/// Why the fallback failed as well.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpFailure {
    /// The soft problem is infeasible: the torque box cannot hold (even with z = 0).
    TorqueBoxInfeasible,
    /// clarabel stopped without a solution (iterations, time, numerics).
    Solver(SolverStatus),
    /// clarabel reported a solution that failed the post-solve constraint check.
    Verification,
    /// Inputs had wrong sizes (programming error in the caller; nothing computed).
    Dimensions,
}

/// Diagnostics of one [`GraspForceQp::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QpReport {
    /// Outcome.
    pub status: QpStatus,
    /// clarabel status of the hard QP (`None`: clarabel did not run, the certified
    /// active-set answer was used).
    pub hard_status: Option<SolverStatus>,
    /// The active-set solve of this tick (`None`: not used, i.e. exact cone or
    /// [`QpMethod::Clarabel`]).
    pub active_set: Option<AsReport>,
    /// clarabel status of the soft QP, if it ran.
    pub soft_status: Option<SolverStatus>,
    /// Iterations of the hard QP (clarabel's, or the active-set add/drop steps).
    pub iterations: u32,
    /// Iterations of the soft QP (0 if it did not run).
    pub soft_iterations: u32,
    /// clarabel's solve time, both solves [s] (0 when clarabel did not run).
    pub solve_time_s: f64,
    /// ‖W z − u_m‖∞ of the returned z (physical units: N and N m in Pᵀ coordinates).
    pub wrench_residual: f64,
    /// Friction margin that holds for the returned z (ε, or ε − σ after relaxation).
    pub margin_used: f64,
}

/// Meaning of one constraint row of the hard QP (for checks and diagnostics).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowKind {
    /// Row k of (14).
    Wrench(usize),
    /// Pyramid row r (0..4, [`pyramid_block`] order) of contact i.
    Pyramid { contact: usize, row: usize },
    /// SOC component r (0..3: s0 = μ̃ f_n − √2ε, s1 = f_x, s2 = f_y) of contact i.
    Soc { contact: usize, row: usize },
    /// Torque row of joint j: upper bound (T_j z ≤ τ_max − ĝ) or lower bound.
    Torque { joint: usize, upper: bool },
}

struct Structure {
    rows: usize,
    cols: usize,
    /// (row, col) of each CSC entry of A, in CSC order.
    a_entries: Vec<(usize, usize)>,
    /// (row, col) of each CSC entry of P (upper triangle), in CSC order.
    p_entries: Vec<(usize, usize)>,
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

/// The grasp-force QP (20) with its fallback, built once and updated in place.
///
/// Per-tick state: the active-set warm start ([`Self::warm_start`],
/// [`Self::set_warm_start`]); everything else is workspace overwritten every solve.
pub struct GraspForceQp {
    n: usize,
    m: usize,
    friction: FrictionModel,
    cost: CostKind,
    mu_tilde: f64,
    mu_prime: f64,
    epsilon: f64,
    tau_min: Vec<f64>,
    tau_max: Vec<f64>,
    /// torque rows: (joint, upper)
    torque_rows: Vec<(usize, bool)>,
    settings: QpSettings,
    has_sigma: bool,
    hard: DefaultSolver<f64>,
    soft: DefaultSolver<f64>,
    hard_s: Structure,
    soft_s: Structure,
    // per-tick buffers
    T: DMatrix<f64>,
    Q: DMatrix<f64>,
    A_h: DMatrix<f64>,
    b_h: Vec<f64>,
    A_s: DMatrix<f64>,
    b_s: Vec<f64>,
    p_nz_h: Vec<f64>,
    a_nz_h: Vec<f64>,
    p_nz_s: Vec<f64>,
    a_nz_s: Vec<f64>,
    tz: DVector<f64>,
    /// the wrench residual of the last z that passed [`Self::verify`]
    verified_wrench_residual: f64,
    /// squared row norms of T (m)
    t_row_norm: Vec<f64>,
    z: DVector<f64>,
    row_kinds: Vec<RowKind>,
    // active-set polishing buffers (pyramid only)
    kkt: DMatrix<f64>,
    kkt_rhs: DVector<f64>,
    active: Vec<usize>,
    polished: bool,
    // active-set solver (pyramid only) and its warm start
    aset: Option<ActiveSetQp>,
    warm: QpWarmStart,
}

impl std::fmt::Debug for GraspForceQp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GraspForceQp")
            .field("n", &self.n)
            .field("m", &self.m)
            .field("friction", &self.friction)
            .field("cost", &self.cost)
            .field("mu_tilde", &self.mu_tilde)
            .field("epsilon", &self.epsilon)
            .finish_non_exhaustive()
    }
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

impl GraspForceQp {
    /// Validates the spec and builds both clarabel solvers (the only allocations).
    pub fn new(spec: GfoSpec) -> Result<Self, ParamError> {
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
        validate_limits(&tau_min, &tau_max, m)?;
        validate_settings(&settings)?;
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
        // structural mask of T = Jᵀ R (m × 3n)
        let mut t_mask = DMatrix::from_element(m, nz, false);
        for j in 0..m {
            for i in 0..n {
                let any = (0..3).any(|k| jh_mask[(3 * i + k, j)]);
                for c in 0..3 {
                    t_mask[(j, 3 * i + c)] = any;
                }
            }
        }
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
        let k_tau = torque_rows.len();
        let n_fric = match friction {
            FrictionModel::Pyramid => 4 * n,
            FrictionModel::SecondOrderCone => 3 * n,
        };
        let has_sigma = epsilon > 0.0;

        // ---- hard structure: rows [wrench 6 | torque k | pyramid 4n] or [wrench | torque | soc 3n]
        let rows_h = 6 + k_tau + n_fric;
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
        let (P_h, p_entries_h) = csc_from_mask(&q_mask, true);
        let (A_h_csc, a_entries_h) = csc_from_mask(&mask_h, false);
        let b_h = placeholder_b(rows_h, 6);
        let hard = DefaultSolver::new(
            &P_h,
            &vec![0.0; nz],
            &A_h_csc,
            &b_h,
            &cones_h,
            clarabel_settings(&settings),
        )
        .map_err(|e| ParamError::Qp(e.to_string()))?;

        // ---- soft structure: cols [z 3n | t 6 | σ?], rows [wrench ±12 | σ 2? | torque k | friction]
        let n_sig = usize::from(has_sigma);
        let cols_s = nz + 6 + n_sig;
        let sig_rows = 2 * n_sig;
        let rows_s = 12 + sig_rows + k_tau + n_fric;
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
        p_mask_s.view_mut((0, 0), (nz, nz)).copy_from(&q_mask);
        let (P_s, p_entries_s) = csc_from_mask(&p_mask_s, true);
        let (A_s_csc, a_entries_s) = csc_from_mask(&mask_s, false);
        let b_s = placeholder_b(rows_s, 0);
        let mut q_s = vec![0.0; cols_s];
        for v in q_s.iter_mut().skip(nz).take(6) {
            *v = settings.wrench_penalty;
        }
        if has_sigma {
            q_s[nz + 6] = settings.margin_penalty;
        }
        let soft = DefaultSolver::new(
            &P_s,
            &q_s,
            &A_s_csc,
            &b_s,
            &cones_s,
            clarabel_settings(&settings),
        )
        .map_err(|e| ParamError::Qp(e.to_string()))?;
        if !hard.is_data_update_allowed() || !soft.is_data_update_allowed() {
            return Err(ParamError::Qp("clarabel refuses in-place updates".into()));
        }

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
            p_nz_h: vec![0.0; p_entries_h.len()],
            a_nz_h: vec![0.0; a_entries_h.len()],
            p_nz_s: vec![0.0; p_entries_s.len()],
            a_nz_s: vec![0.0; a_entries_s.len()],
            hard_s: Structure {
                rows: rows_h,
                cols: nz,
                a_entries: a_entries_h,
                p_entries: p_entries_h,
            },
            soft_s: Structure {
                rows: rows_s,
                cols: cols_s,
                a_entries: a_entries_s,
                p_entries: p_entries_s,
            },
            T: DMatrix::zeros(m, nz),
            Q: DMatrix::zeros(nz, nz),
            A_h: DMatrix::zeros(rows_h, nz),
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
            aset: (friction == FrictionModel::Pyramid && rows_h <= WARM_START_MAX_ROWS).then(
                || {
                    ActiveSetQp::new(
                        nz,
                        6,
                        rows_h,
                        AsTolerances {
                            certificate: settings.certificate_tol,
                            ..AsTolerances::default()
                        },
                    )
                },
            ),
            warm: QpWarmStart::cold(),
        })
    }

    /// Replaces the torque limits. Which bounds are finite must match construction
    /// (the row structure is fixed).
    pub fn set_torque_limits(
        &mut self,
        tau_min: &[f64],
        tau_max: &[f64],
    ) -> Result<(), ParamError> {
        validate_limits(tau_min, tau_max, self.m)?;
        let same = tau_min
            .iter()
            .zip(&self.tau_min)
            .chain(tau_max.iter().zip(&self.tau_max))
            .all(|(a, b)| a.is_finite() == b.is_finite());
        if !same {
            return Err(ParamError::invalid(
                "tau_min/tau_max",
                "finite/infinite pattern differs from construction",
            ));
        }
        self.tau_min.copy_from_slice(tau_min);
        self.tau_max.copy_from_slice(tau_max);
        Ok(())
    }

    /// The contact forces z* of the last solve (contact frames; zero after a failure).
    pub fn z(&self) -> &DVector<f64> {
        &self.z
    }

    /// Effective friction μ̃ used by the constraint.
    pub fn mu_tilde(&self) -> f64 {
        self.mu_tilde
    }

    /// Margin ε (pyramid units).
    pub fn epsilon(&self) -> f64 {
        self.epsilon
    }

    /// Row meanings of the hard QP in clarabel's order.
    pub fn hard_rows(&self) -> &[RowKind] {
        &self.row_kinds
    }

    /// clarabel's primal slacks s and duals of the last hard solve, in [`Self::hard_rows`]
    /// order (rows are scaled to unit norm, so these are in scaled units).
    pub fn hard_slacks_duals(&self) -> (&[f64], &[f64]) {
        (&self.hard.solution.s, &self.hard.solution.z)
    }

    /// Re-runs the hard solve on the current data only (for allocation accounting in
    /// tests: separates clarabel's own allocations from this crate's).
    #[doc(hidden)]
    pub fn resolve_hard_only(&mut self) {
        self.hard.solve();
    }

    /// The warm start of the next solve: the active set of the last active-set answer
    /// (empty after a failure or when the active-set solver is not used).
    ///
    /// It is per-tick state (it changes the next tick's floating-point result, not its
    /// optimum): a controller that saves and restores its state must include it.
    pub fn warm_start(&self) -> &QpWarmStart {
        &self.warm
    }

    /// Replaces the warm start (e.g. from a restored controller state). Any value is
    /// safe: a guess is used only when it certifies, and one of another layout is
    /// ignored.
    pub fn set_warm_start(&mut self, w: QpWarmStart) {
        self.warm = w;
    }

    /// Whether the hard pyramid QP goes to the active-set solver first.
    pub fn uses_active_set(&self) -> bool {
        self.aset.is_some() && self.settings.method == QpMethod::ActiveSet
    }

    /// Test hook: corrupt every following active-set answer (see [`ActiveSetFault`]).
    #[doc(hidden)]
    pub fn inject_active_set_fault(&mut self, fault: Option<ActiveSetFault>) {
        if let Some(a) = self.aset.as_mut() {
            a.inject_fault(fault);
        }
    }

    /// Multipliers of the last active-set solve, in [`Self::hard_rows`] order, for the
    /// rows scaled to unit norm and written as n_iᵀ z ≥ b_i (equalities: any sign).
    pub fn active_set_multipliers(&self) -> Option<&[f64]> {
        self.aset.as_ref().map(|a| a.multipliers())
    }

    /// Solves (20) for this tick. `W` = Pᵀ Ĝ R_pc (6 × 3n), `R_pc` the n contact
    /// frames, `J_h` (3n × m), `g_hat` (m), `u_m` from (12). The result is in
    /// [`Self::z`]. Allocates nothing.
    pub fn solve(
        &mut self,
        W: &DMatrix<f64>,
        R_pc: &[Matrix3<f64>],
        J_h: &DMatrix<f64>,
        g_hat: &DVector<f64>,
        u_m: &Vector6<f64>,
    ) -> QpReport {
        let nz = 3 * self.n;
        let mut report = QpReport {
            status: QpStatus::Failed(QpFailure::Dimensions),
            hard_status: None,
            active_set: None,
            soft_status: None,
            iterations: 0,
            soft_iterations: 0,
            solve_time_s: 0.0,
            wrench_residual: f64::INFINITY,
            margin_used: 0.0,
        };
        if W.shape() != (6, nz)
            || R_pc.len() != self.n
            || J_h.shape() != (nz, self.m)
            || g_hat.len() != self.m
        {
            self.z.fill(0.0);
            return report;
        }
        // T = Jᵀ R_pc (block i of columns: J[rows of i, :]ᵀ R_i)
        for (i, R) in R_pc.iter().enumerate() {
            let Ji = J_h.fixed_rows::<3>(3 * i);
            let mut Tb = self.T.fixed_columns_mut::<3>(3 * i);
            Ji.tr_mul_to(R, &mut Tb);
        }
        // Q̂
        match self.cost {
            CostKind::MinTorque => {
                // Q = TᵀT: entry (a, b) is the dot product of columns a and b of T,
                // contiguous in its column-major storage; the lower triangle mirrors
                // the upper one (exactly symmetric)
                let m = self.m;
                let t = self.T.as_slice();
                for a in 0..nz {
                    let ca = &t[a * m..(a + 1) * m];
                    for b in a..nz {
                        let cb = &t[b * m..(b + 1) * m];
                        let v = ca.iter().zip(cb).fold(0.0, |s, (x, y)| s + x * y);
                        self.Q[(a, b)] = v;
                        self.Q[(b, a)] = v;
                    }
                }
            }
            CostKind::MinForce => {
                self.Q.fill_with_identity();
            }
        }
        let tr = self.Q.trace();
        let scale = if tr > 0.0 && tr.is_finite() {
            1.0 / tr
        } else {
            1.0
        };
        // on the storage slice: nalgebra's matrix iterator is several times slower
        for v in self.Q.as_mut_slice() {
            *v *= scale;
        }

        self.assemble_hard(W, g_hat, u_m);
        self.polished = false;
        if self.uses_active_set() && self.solve_active_set(&mut report) {
            if self.verify(W, g_hat, u_m, self.epsilon) {
                report.status = QpStatus::Solved;
                report.wrench_residual = self.verified_wrench_residual;
                report.margin_used = self.epsilon;
                return report;
            }
            // certified in scaled units but not in physical ones: clarabel decides
            self.warm = QpWarmStart::cold();
        }
        gather(&self.A_h, &self.hard_s.a_entries, &mut self.a_nz_h);
        gather(&self.Q, &self.hard_s.p_entries, &mut self.p_nz_h);
        let ok = self.push_hard();
        if ok {
            self.hard.solve();
        }
        let sol = &self.hard.solution;
        report.hard_status = Some(sol.status);
        report.iterations = sol.iterations;
        report.solve_time_s = sol.solve_time;
        if ok
            && matches!(
                sol.status,
                SolverStatus::Solved | SolverStatus::AlmostSolved
            )
        {
            for (zi, xi) in self.z.iter_mut().zip(&sol.x) {
                *zi = *xi;
            }
            if self.friction == FrictionModel::Pyramid {
                self.polished = self.polish();
            }
            if self.verify(W, g_hat, u_m, self.epsilon) {
                report.status = QpStatus::Solved;
                report.wrench_residual = self.verified_wrench_residual;
                report.margin_used = self.epsilon;
                return report;
            }
        }
        // ---- fallback
        self.assemble_soft(g_hat);
        let ok = self.push_soft();
        if ok {
            self.soft.solve();
        }
        let sol = &self.soft.solution;
        report.soft_status = Some(sol.status);
        report.soft_iterations = sol.iterations;
        report.solve_time_s += sol.solve_time;
        if ok
            && matches!(
                sol.status,
                SolverStatus::Solved | SolverStatus::AlmostSolved
            )
        {
            for (zi, xi) in self.z.iter_mut().zip(&sol.x) {
                *zi = *xi;
            }
            let sigma = if self.has_sigma {
                sol.x[nz + 6].clamp(0.0, self.epsilon)
            } else {
                0.0
            };
            let margin = self.epsilon - sigma;
            // check friction (with the reduced margin) and torque rows; the wrench is soft
            if self.verify_constraints(g_hat, margin) {
                report.wrench_residual = self.wrench_residual(W, u_m);
                report.margin_used = margin;
                let tol = self.settings.verify_tol * (1.0 + self.epsilon);
                report.status = if sigma > tol {
                    QpStatus::MarginRelaxed
                } else {
                    QpStatus::WrenchRelaxed
                };
                return report;
            }
            report.status = QpStatus::Failed(QpFailure::Verification);
        } else if ok
            && matches!(
                sol.status,
                SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible
            )
        {
            report.status = QpStatus::Failed(QpFailure::TorqueBoxInfeasible);
        } else {
            report.status = QpStatus::Failed(QpFailure::Solver(sol.status));
        }
        self.z.fill(0.0);
        report
    }

    fn assemble_hard(&mut self, W: &DMatrix<f64>, g: &DVector<f64>, u_m: &Vector6<f64>) {
        let nz = 3 * self.n;
        self.A_h.as_mut_slice().fill(0.0);
        // squared row norms of W (6 × nz) and T (m × nz), one pass over each
        // column-major storage (a strided `row(r).norm()` per row cost several times more)
        let mut w_norm2 = [0.0; 6];
        for col in W.as_slice().chunks_exact(6) {
            for (acc, v) in w_norm2.iter_mut().zip(col) {
                *acc += v * v;
            }
        }
        let m = self.m;
        self.t_row_norm.fill(0.0);
        for col in self.T.as_slice().chunks_exact(m) {
            for (acc, v) in self.t_row_norm.iter_mut().zip(col) {
                *acc += v * v;
            }
        }
        for r in 0..6 {
            let s = row_scale(w_norm2[r].sqrt());
            for c in 0..nz {
                self.A_h[(r, c)] = W[(r, c)] * s;
            }
            self.b_h[r] = u_m[r] * s;
        }
        for (k, &(j, upper)) in self.torque_rows.iter().enumerate() {
            let s = row_scale(self.t_row_norm[j].sqrt());
            let sign = if upper { 1.0 } else { -1.0 };
            for c in 0..nz {
                self.A_h[(6 + k, c)] = sign * self.T[(j, c)] * s;
            }
            self.b_h[6 + k] = if upper {
                (self.tau_max[j] - g[j]) * s
            } else {
                (g[j] - self.tau_min[j]) * s
            };
        }
        let f0 = 6 + self.torque_rows.len();
        fill_friction_rows(
            &mut self.A_h,
            &mut self.b_h,
            f0,
            self.n,
            self.friction,
            self.mu_prime,
            self.mu_tilde,
            self.epsilon,
            None,
        );
    }

    /// Loads the hard pyramid QP into the active-set solver (H = Q̂, rows n_iᵀz ≥ b_i
    /// = the unit-norm rows of clarabel's A z ≤ b with the sign flipped; the six
    /// wrench rows (14) as equalities), solves it from the warm start and, when the
    /// certificate passes, writes z. Returns whether z is a certified optimum.
    fn solve_active_set(&mut self, report: &mut QpReport) -> bool {
        let nz = 3 * self.n;
        let rows = self.hard_s.rows;
        let Some(a) = self.aset.as_mut() else {
            return false;
        };
        a.h_mut().copy_from_slice(self.Q.as_slice());
        for r in 0..rows {
            let sign = if r < 6 { 1.0 } else { -1.0 };
            let row = a.row_mut(r);
            for (c, v) in row.iter_mut().enumerate() {
                *v = sign * self.A_h[(r, c)];
            }
            a.b_mut()[r] = sign * self.b_h[r];
        }
        let rep = a.solve(&mut self.warm);
        report.active_set = Some(rep);
        report.iterations = rep.steps;
        if rep.status != AsStatus::Optimal || !rep.certified {
            return false;
        }
        for (zi, xi) in self.z.iter_mut().zip(a.x()).take(nz) {
            *zi = *xi;
        }
        true
    }

    fn assemble_soft(&mut self, g: &DVector<f64>) {
        // reuses the hard rows (already scaled) from assemble_hard
        let nz = 3 * self.n;
        let k_tau = self.torque_rows.len();
        self.A_s.as_mut_slice().fill(0.0);
        for r in 0..6 {
            for c in 0..nz {
                let v = self.A_h[(r, c)];
                self.A_s[(r, c)] = v;
                self.A_s[(6 + r, c)] = -v;
            }
            self.A_s[(r, nz + r)] = -1.0;
            self.A_s[(6 + r, nz + r)] = -1.0;
            self.b_s[r] = self.b_h[r];
            self.b_s[6 + r] = -self.b_h[r];
        }
        let mut row = 12;
        if self.has_sigma {
            self.A_s[(12, nz + 6)] = 1.0;
            self.b_s[12] = self.epsilon;
            self.A_s[(13, nz + 6)] = -1.0;
            self.b_s[13] = 0.0;
            row = 14;
        }
        let _ = g;
        for k in 0..k_tau {
            for c in 0..nz {
                self.A_s[(row + k, c)] = self.A_h[(6 + k, c)];
            }
            self.b_s[row + k] = self.b_h[6 + k];
        }
        let f0 = row + k_tau;
        fill_friction_rows(
            &mut self.A_s,
            &mut self.b_s,
            f0,
            self.n,
            self.friction,
            self.mu_prime,
            self.mu_tilde,
            self.epsilon,
            self.has_sigma.then_some(nz + 6),
        );
        gather(&self.A_s, &self.soft_s.a_entries, &mut self.a_nz_s);
        // P of the soft problem: the z block is Q̂, same order restricted to z columns
        for (k, &(r, c)) in self.soft_s.p_entries.iter().enumerate() {
            self.p_nz_s[k] = self.Q[(r, c)];
        }
    }

    fn push_hard(&mut self) -> bool {
        if !all_finite(&self.a_nz_h) || !all_finite(&self.b_h) || !all_finite(&self.p_nz_h) {
            return false;
        }
        self.hard.update_P(&self.p_nz_h).is_ok()
            && self.hard.update_A(&self.a_nz_h).is_ok()
            && self.hard.update_b(&self.b_h).is_ok()
    }

    fn push_soft(&mut self) -> bool {
        if !all_finite(&self.a_nz_s) || !all_finite(&self.b_s) || !all_finite(&self.p_nz_s) {
            return false;
        }
        self.soft.update_P(&self.p_nz_s).is_ok()
            && self.soft.update_A(&self.a_nz_s).is_ok()
            && self.soft.update_b(&self.b_s).is_ok()
    }

    fn wrench_residual(&self, W: &DMatrix<f64>, u_m: &Vector6<f64>) -> f64 {
        let mut worst: f64 = 0.0;
        for r in 0..6 {
            let v = row_dot(W, r, &self.z) - u_m[r];
            worst = worst.max(v.abs());
        }
        worst
    }

    /// Checks (14), (17) with margin `eps`, (18) on `self.z`.
    /// On success, `self.verified_wrench_residual` is [`Self::wrench_residual`] of z.
    fn verify(&mut self, W: &DMatrix<f64>, g: &DVector<f64>, u_m: &Vector6<f64>, eps: f64) -> bool {
        let tol = self.settings.verify_tol;
        let mut worst: f64 = 0.0;
        for r in 0..6 {
            let v = row_dot(W, r, &self.z) - u_m[r];
            if v.is_nan() || v.abs() > tol * (1.0 + u_m[r].abs()) {
                return false;
            }
            worst = worst.max(v.abs());
        }
        self.verified_wrench_residual = worst;
        self.verify_constraints(g, eps)
    }

    /// Checks friction with margin `eps` and the torque box on `self.z`.
    fn verify_constraints(&mut self, g: &DVector<f64>, eps: f64) -> bool {
        let tol = self.settings.verify_tol;
        if !self.z.iter().all(|v| v.is_finite()) {
            return false;
        }
        for i in 0..self.n {
            let f = Vector3::new(self.z[3 * i], self.z[3 * i + 1], self.z[3 * i + 2]);
            let ok = match self.friction {
                FrictionModel::Pyramid => {
                    let lz = pyramid_block(self.mu_prime) * f;
                    lz.iter().all(|&v| v >= eps - tol * (1.0 + eps))
                }
                FrictionModel::SecondOrderCone => {
                    let e = soc_margin(eps);
                    crate::friction::soc_slack(&f, self.mu_tilde, e) >= -tol * (1.0 + e)
                }
            };
            if !ok {
                return false;
            }
        }
        self.T.mul_to(&self.z, &mut self.tz);
        for j in 0..self.m {
            let tau = self.tz[j] + g[j];
            let lo = self.tau_min[j];
            let hi = self.tau_max[j];
            if !(tau >= lo - tol * (1.0 + lo.abs()) || lo == f64::NEG_INFINITY) {
                return false;
            }
            if !(tau <= hi + tol * (1.0 + hi.abs()) || hi == f64::INFINITY) {
                return false;
            }
        }
        true
    }

    /// Whether the last hard solution was refined by the active-set KKT solve.
    pub fn last_polished(&self) -> bool {
        self.polished
    }

    /// Active-set polishing of the hard pyramid QP (like OSQP's "polish"): take the rows
    /// whose clarabel dual exceeds its slack as active, solve the equality-constrained
    /// KKT system [Q̂ Aₐᵀ; Aₐ 0][z; y] = [0; bₐ] (dense LU with partial pivoting, in
    /// place), and accept the result only if it is primal feasible for every row and
    /// the active inequality multipliers are ≥ 0 (i.e. it is the exact optimum).
    /// Otherwise the interior-point z is kept. Allocation-free.
    fn polish(&mut self) -> bool {
        // candidate active sets, tried in order until one certifies optimality:
        // 0: dual > slack; 1: same without weakly active rows (dual ≤ 1e-6 max dual);
        // 2: nearly tight rows (slack ≤ 1e-7)
        (0..3).any(|rule| self.polish_with(rule))
    }

    fn polish_with(&mut self, rule: u8) -> bool {
        let nz = 3 * self.n;
        let rows = self.hard_s.rows;
        let (s, y) = (&self.hard.solution.s, &self.hard.solution.z);
        let dmax = y.iter().skip(6).fold(0.0_f64, |a, v| a.max(v.abs()));
        self.active.clear();
        for r in 0..rows {
            let take = r < 6
                || match rule {
                    0 => y[r] > s[r],
                    1 => y[r] > s[r] && y[r] > 1e-6 * dmax,
                    _ => s[r] <= 1e-7,
                };
            if take {
                self.active.push(r);
            }
        }
        let k = self.active.len();
        if k > nz {
            return false;
        }
        let dim = nz + k;
        let K = &mut self.kkt;
        for a in 0..dim {
            for b in 0..dim {
                K[(a, b)] = if a < nz && b < nz {
                    self.Q[(a, b)]
                } else {
                    0.0
                };
            }
            self.kkt_rhs[a] = 0.0;
        }
        for (t, &r) in self.active.iter().enumerate() {
            for c in 0..nz {
                let v = self.A_h[(r, c)];
                K[(nz + t, c)] = v;
                K[(c, nz + t)] = v;
            }
            self.kkt_rhs[nz + t] = self.b_h[r];
        }
        if !lu_solve_in_place(K, &mut self.kkt_rhs, dim) {
            return false;
        }
        let sol = &self.kkt_rhs;
        let ymax = (nz..dim).map(|i| sol[i].abs()).fold(0.0, f64::max);
        if !sol.rows(0, dim).iter().all(|v| v.is_finite()) {
            return false;
        }
        for t in 6..k {
            if sol[nz + t] < -1e-7 * (1.0 + ymax) {
                return false;
            }
        }
        for r in 6..rows {
            let mut acc = 0.0;
            for c in 0..nz {
                acc += self.A_h[(r, c)] * sol[c];
            }
            if acc > self.b_h[r] + 1e-9 * (1.0 + self.b_h[r].abs()) {
                return false;
            }
        }
        for c in 0..nz {
            self.z[c] = sol[c];
        }
        true
    }

    /// Number of rows/columns of the hard and soft problems (for diagnostics/tests).
    pub fn dimensions(&self) -> [(usize, usize); 2] {
        [
            (self.hard_s.rows, self.hard_s.cols),
            (self.soft_s.rows, self.soft_s.cols),
        ]
    }
}

/// Solves K[..dim, ..dim] x = rhs[..dim] in place (Gaussian elimination with partial
/// pivoting); `rhs` receives x. Returns false for a (numerically) singular K.
fn lu_solve_in_place(K: &mut DMatrix<f64>, rhs: &mut DVector<f64>, dim: usize) -> bool {
    let mut kmax: f64 = 0.0;
    for a in 0..dim {
        for b in 0..dim {
            kmax = kmax.max(K[(a, b)].abs());
        }
    }
    if !(kmax > 0.0 && kmax.is_finite()) {
        return false;
    }
    let tiny = 1e-13 * kmax;
    for col in 0..dim {
        let mut p = col;
        let mut best = K[(col, col)].abs();
        for r in col + 1..dim {
            let v = K[(r, col)].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
        if best <= tiny {
            return false;
        }
        if p != col {
            K.swap_rows(p, col);
            rhs.swap_rows(p, col);
        }
        let piv = K[(col, col)];
        for r in col + 1..dim {
            let f = K[(r, col)] / piv;
            if f != 0.0 {
                for c in col..dim {
                    K[(r, c)] -= f * K[(col, c)];
                }
                rhs[r] -= f * rhs[col];
            }
        }
    }
    for col in (0..dim).rev() {
        let mut acc = rhs[col];
        for c in col + 1..dim {
            acc -= K[(col, c)] * rhs[c];
        }
        rhs[col] = acc / K[(col, col)];
    }
    true
}

fn row_dot(M: &DMatrix<f64>, r: usize, v: &DVector<f64>) -> f64 {
    let mut acc = 0.0;
    for (c, x) in v.iter().enumerate() {
        acc += M[(r, c)] * x;
    }
    acc
}

fn row_scale(norm: f64) -> f64 {
    if norm > 1e-12 && norm.is_finite() {
        1.0 / norm
    } else {
        1.0
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn gather(M: &DMatrix<f64>, entries: &[(usize, usize)], out: &mut [f64]) {
    for (o, &(r, c)) in out.iter_mut().zip(entries) {
        *o = M[(r, c)];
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

#[allow(clippy::too_many_arguments)]
fn fill_friction_rows(
    A: &mut DMatrix<f64>,
    b: &mut [f64],
    f0: usize,
    n: usize,
    friction: FrictionModel,
    mu_prime: f64,
    mu_tilde: f64,
    eps: f64,
    sigma_col: Option<usize>,
) {
    match friction {
        FrictionModel::Pyramid => {
            // Λ z + σ ≥ ε  ⇔  −Λ z − σ + s = −ε, s ≥ 0, scaled by 1/‖Λ row‖
            let L = pyramid_block(mu_prime);
            let s = 1.0 / (1.0 + mu_prime * mu_prime).sqrt();
            for i in 0..n {
                let r0 = f0 + 4 * i;
                for r in 0..4 {
                    for c in 0..3 {
                        A[(r0 + r, 3 * i + c)] = -L[(r, c)] * s;
                    }
                    if let Some(sc) = sigma_col {
                        A[(r0 + r, sc)] = -s;
                    }
                    b[r0 + r] = -eps * s;
                }
            }
        }
        FrictionModel::SecondOrderCone => {
            // s0 = μ̃ f_n − √2(ε − σ), s1 = f_x, s2 = f_y, (s0, s1, s2) ∈ SOC(3)
            let e = soc_margin(eps);
            for i in 0..n {
                let r0 = f0 + 3 * i;
                A[(r0, 3 * i + 2)] = -mu_tilde;
                b[r0] = -e;
                if let Some(sc) = sigma_col {
                    A[(r0, sc)] = -std::f64::consts::SQRT_2;
                }
                A[(r0 + 1, 3 * i)] = -1.0;
                b[r0 + 1] = 0.0;
                A[(r0 + 2, 3 * i + 1)] = -1.0;
                b[r0 + 2] = 0.0;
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
