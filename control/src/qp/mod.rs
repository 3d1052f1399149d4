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

//!
//! # Files
//!
//! This module holds the public types and the per-tick driver [`GraspForceQp::solve`];
//! `construct.rs` validates the spec and builds the row structure and both solvers,
//! `assemble.rs` writes each tick's data (T, Q̂, the scaled rows) into them,
//! `check.rs` is the post-solve check of (14), (17), (18), and `polish.rs` the
//! active-set polishing of clarabel's answer.

use clarabel::solver::{DefaultSolver, IPSolver, SolverStatus};
use nalgebra::{DMatrix, DVector, Matrix3, Vector6};

pub use crate::active_set::QpWarmStart;
use crate::active_set::{ActiveSetFault, ActiveSetQp, AsReport, AsStatus};
use crate::error::ParamError;
use crate::friction::FrictionModel;

mod assemble;
mod check;
mod construct;
mod polish;

use assemble::gather;
use construct::Structure;
pub(crate) use construct::validate_limits;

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
    /// Pyramid row r (0..4, [`crate::friction::pyramid_block`] order) of contact i.
    Pyramid { contact: usize, row: usize },
    /// SOC component r (0..3: s0 = μ̃ f_n − √2ε, s1 = f_x, s2 = f_y) of contact i.
    Soc { contact: usize, row: usize },
    /// Torque row of joint j: upper bound (T_j z ≤ τ_max − ĝ) or lower bound.
    Torque { joint: usize, upper: bool },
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
    /// Ĵ_h's structural mask is block diagonal: m = 3n and joints 3i..3i+3 move
    /// contact i only (the hand model's Jacobian).
    block_jh: bool,
    /// This tick's Ĵ_h is exactly zero off those blocks (T, Q̂ block diagonal).
    block_tick: bool,
    /// T and Q are exactly zero off their 3 × 3 diagonal blocks (the last formation
    /// was a block tick's, `form_blocks`, which writes the blocks only).
    off_blocks_zero: bool,
    /// [`off_block_mask`] of n (empty unless `block_jh`).
    off_block_mask: Vec<u64>,
    /// The 3 × 3 blocks of T of the last block tick, `t_blocks[i][c][jt]` = T(3i + jt,
    /// 3i + c).
    t_blocks: Vec<[[f64; 3]; 3]>,
    /// The torque rows in the hard rows' storage are exactly zero off their joint's
    /// block (the last tick was a block tick).
    torque_rows_off_zero: bool,
    /// The constant friction rows and their right-hand sides are in the hard rows'
    /// storage and `b_h`.
    friction_rows_written: bool,
    // per-tick buffers
    T: DMatrix<f64>,
    Q: DMatrix<f64>,
    /// The hard rows, row-major (rows × 3n): what [`Self::assemble_hard`] writes.
    a_rows: Vec<f64>,
    /// The hard rows, column-major, copied from `a_rows` when clarabel runs.
    A_h: DMatrix<f64>,
    /// Whether this tick's hard rows were written into the active-set solver's row
    /// storage (signed as it takes them) instead of `a_rows`.
    rows_in_aset: bool,
    /// Whether `A_h` holds this tick's hard rows.
    a_h_synced: bool,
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

impl GraspForceQp {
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
    ///
    /// Steps: T and Q̂ (`form_torque_map_and_cost`), the hard rows, the
    /// certified active-set answer (pyramid), else clarabel on the hard QP, else the
    /// soft fallback; every answer passes the check of (14), (17), (18) first.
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
        self.block_tick = self.block_jh && off_block_zero(J_h, &self.off_block_mask);
        self.form_torque_map_and_cost(R_pc, J_h);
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
        if self.solve_hard_clarabel(W, g_hat, u_m, &mut report) {
            return report;
        }
        self.solve_soft(W, g_hat, u_m, &mut report);
        report
    }

    /// The hard QP (20) by clarabel, polished for the pyramid; writes z and returns
    /// true when the answer passes the check of (14), (17), (18).
    fn solve_hard_clarabel(
        &mut self,
        W: &DMatrix<f64>,
        g_hat: &DVector<f64>,
        u_m: &Vector6<f64>,
        report: &mut QpReport,
    ) -> bool {
        self.sync_a_h();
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
                return true;
            }
        }
        false
    }

    /// The soft fallback (see the module documentation): the wrench (14) relaxed in
    /// L1, the margin of (17) reduced only when the torque box (18) leaves no other
    /// choice; z = 0 and a failure status when it gives no usable point.
    fn solve_soft(
        &mut self,
        W: &DMatrix<f64>,
        g_hat: &DVector<f64>,
        u_m: &Vector6<f64>,
        report: &mut QpReport,
    ) {
        let nz = 3 * self.n;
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
                return;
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
        // Q̂ formed from its 3 × 3 blocks only (`form_torque_map_and_cost`), or I
        a.set_h_block3(
            (self.block_tick && self.cost == CostKind::MinTorque)
                || self.cost == CostKind::MinForce,
        );
        if !self.rows_in_aset {
            for r in 0..rows {
                let sign = if r < 6 { 1.0 } else { -1.0 };
                let row = a.row_mut(r);
                for (v, x) in row.iter_mut().zip(&self.a_rows[r * nz..(r + 1) * nz]) {
                    *v = sign * x;
                }
            }
        }
        let (b_eq, b_in) = a.b_mut().split_at_mut(6);
        for (b, x) in b_eq.iter_mut().zip(&self.b_h) {
            *b = 1.0 * x;
        }
        for (b, x) in b_in.iter_mut().zip(&self.b_h[6..]) {
            *b = -1.0 * x;
        }
        // the torque rows are zero off their finger's block when this tick's Ĵ_h is
        // (and have no block otherwise), the pyramid rows always
        a.set_rows_block3(self.block_tick || !self.block_jh);
        let rep = a.solve(&mut self.warm);
        report.active_set = Some(rep);
        report.iterations = rep.steps;
        if rep.status != AsStatus::Optimal || !rep.certified {
            return false;
        }
        self.z.as_mut_slice().copy_from_slice(&a.x()[..nz]);
        true
    }

    /// Whether the last hard solution was refined by the active-set KKT solve.
    pub fn last_polished(&self) -> bool {
        self.polished
    }

    /// Number of rows/columns of the hard and soft problems (for diagnostics/tests).
    pub fn dimensions(&self) -> [(usize, usize); 2] {
        [
            (self.hard_s.rows, self.hard_s.cols),
            (self.soft_s.rows, self.soft_s.cols),
        ]
    }
}

/// Whether Ĵ_h (3n × 3n) is exactly zero off its 3 × 3 diagonal blocks (contact i,
/// joints 3i..3i+3). `off` is [`off_block_mask`] of n: one pass over the storage, an
/// entry's bits shifted past the sign (zero for ±0 only, NaN included) and masked.
fn off_block_zero(J_h: &DMatrix<f64>, off: &[u64]) -> bool {
    let s = J_h.as_slice();
    if s.len() != off.len() {
        return false;
    }
    let mut acc = 0u64;
    for (v, m) in s.iter().zip(off) {
        acc |= (v.to_bits() << 1) & m;
    }
    acc == 0
}

/// All ones at the entries of a column-major 3n × 3n matrix off its 3 × 3 diagonal
/// blocks, zero on them (for [`off_block_zero`]).
pub(super) fn off_block_mask(n: usize) -> Vec<u64> {
    let nz = 3 * n;
    (0..nz * nz)
        .map(|k| {
            if (k % nz) / 3 == (k / nz) / 3 {
                0
            } else {
                u64::MAX
            }
        })
        .collect()
}
