//! A small dense strictly convex QP solver: the Goldfarb–Idnani dual active-set
//! method, warm-started from the previous solve's active set, allocation-free, with
//! a KKT certificate for every answer. Used by [`crate::qp::GraspForceQp`] for the
//! pyramid variant of (20) under (14), (17), (18).
//!
//! # Why in-house
//!
//! The grasp-force QP has 9–12 variables and 18–46 rows and is solved once per control
//! tick. What the tick needs is a solver that (a) is dense and exact for such tiny
//! problems (an active-set answer is the optimum to rounding, not to an interior-point
//! tolerance), (b) starts from the previous tick's active set, (c) allocates nothing
//! per solve and (d) hands back the multipliers so that every answer can be certified.
//! No Rust crate offers that combination: clarabel (kept as the reference and
//! fallback) is an interior-point method with no active-set warm start, OSQP is a
//! first-order ADMM method (1e-3..1e-6 accuracy unless polished), and the
//! Goldfarb–Idnani ports on crates.io allocate per call and expose neither a warm start
//! nor the multipliers needed for a certificate. The method here is textbook
//! (Goldfarb & Idnani, "A numerically stable dual method for solving strictly convex
//! quadratic programs", Math. Programming 27, 1983), written for this crate.
//!
//! # Problem
//!
//! ```text
//! minimise   ½ xᵀ H x                 H symmetric positive definite (nv × nv)
//! subject to n_iᵀ x = b_i   i < n_eq  (equality rows first)
//!            n_iᵀ x ≥ b_i   i ≥ n_eq
//! ```
//!
//! (20) has no linear cost term, so the unconstrained minimiser is x = 0.
//!
//! # One solve
//!
//! 1. Cholesky H = L Lᵀ (failure: [`AsStatus::NotPositiveDefinite`]).
//! 2. Warm start: if the [`QpWarmStart`] names a set W of inequality rows, the
//!    equality-constrained problem on E ∪ W is solved directly (Schur complement
//!    M = (L⁻¹N)ᵀ(L⁻¹N), Cholesky of M). If its multipliers on W are ≥ 0 and every
//!    other row holds, the point satisfies the KKT conditions and is the optimum
//!    ([`AsPath::Warm`]); otherwise the guess is discarded.
//! 3. Cold start (Goldfarb–Idnani): from x = 0 add the equality rows, then repeatedly
//!    add the most violated inequality row, taking partial steps and dropping rows
//!    whose multiplier would turn negative, keeping J = L⁻ᵀQ and the triangular R of
//!    L⁻¹N = Q[R; 0] up to date with Givens rotations ([`AsPath::Cold`]).
//! 4. The certificate ([`KktCertificate`]) is computed from (x, λ) and the problem
//!    data alone, independently of the factorisations of steps 2–3.
//!
//! The warm start is state: it changes which floating-point path produces the answer
//! (both paths give the same optimum to rounding, not bit-for-bit).
//!
//! Files: this module holds the types and [`ActiveSetQp::solve`]; `equality.rs` the
//! Cholesky factor and the equality-constrained solve on a set (steps 1–2), `dual.rs`
//! the Goldfarb–Idnani iteration (step 3), `certificate.rs` the certificate (step 4)
//! and the test faults.

mod certificate;
mod dual;
mod equality;

pub use certificate::KktCertificate;

/// Largest number of rows a [`QpWarmStart`] can name (the bit set's size).
pub const WARM_START_MAX_ROWS: usize = 256;
const WORDS: usize = WARM_START_MAX_ROWS / 64;

/// The active set of the previous solve: the warm start of the next one.
///
/// Plain data (fixed size, no heap): a bit set over the solver's rows plus the row
/// count it was made for. It is part of the controller's per-tick state: the next
/// tick's floating-point result depends on it (a warm-started answer and a cold one
/// agree to rounding, not bit-for-bit), so a saved and restored controller must save
/// and restore it too. [`crate::qp::GraspForceQp::warm_start`] /
/// [`crate::qp::GraspForceQp::set_warm_start`] read and write it, so that it can live
/// in a controller state struct. A warm start from another problem layout (other
/// `rows`) is ignored; a wrong guess of the same layout only costs the cold start,
/// since a guess is used only when it certifies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct QpWarmStart {
    /// Row count of the problem the set belongs to (0: empty warm start).
    pub rows: u16,
    /// Bit r of word r / 64 set: inequality row r was active.
    pub active: [u64; WORDS],
}

impl QpWarmStart {
    /// Empty warm start (the next solve starts cold).
    pub fn cold() -> Self {
        Self::default()
    }
    /// Whether row r is in the set.
    pub fn contains(&self, r: usize) -> bool {
        r < WARM_START_MAX_ROWS && (self.active[r / 64] >> (r % 64)) & 1 == 1
    }
    /// Adds row r (ignored beyond [`WARM_START_MAX_ROWS`]).
    pub fn insert(&mut self, r: usize) {
        if r < WARM_START_MAX_ROWS {
            self.active[r / 64] |= 1 << (r % 64);
        }
    }
    /// Removes row r.
    pub fn remove(&mut self, r: usize) {
        if r < WARM_START_MAX_ROWS {
            self.active[r / 64] &= !(1 << (r % 64));
        }
    }
    /// Number of rows in the set.
    pub fn len(&self) -> usize {
        self.active.iter().map(|w| w.count_ones() as usize).sum()
    }
    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Tolerances of the solver and of its certificate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AsTolerances {
    /// A row counts as violated (to be added) when n_iᵀx − b_i < −`violation`.
    pub violation: f64,
    /// A new row is linearly dependent on the active ones when the part of L⁻¹n_i
    /// outside their span is below `dependence` · ‖L⁻¹n_i‖.
    pub dependence: f64,
    /// Certificate tolerance τ (see [`KktCertificate::passes`]).
    pub certificate: f64,
    /// Cap on add/drop steps of one cold solve.
    pub max_steps: u32,
}

impl Default for AsTolerances {
    fn default() -> Self {
        Self {
            violation: 1e-11,
            dependence: 1e-9,
            certificate: 1e-9,
            max_steps: 200,
        }
    }
}

/// Outcome of [`ActiveSetQp::solve`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AsStatus {
    /// A KKT point was found (see the certificate for how well it holds).
    Optimal,
    /// A violated row can be satisfied by no step: the problem is infeasible (the
    /// dual is unbounded along the last direction).
    Infeasible,
    /// The equality rows are linearly dependent (or inconsistent).
    DependentEqualities,
    /// H is not (numerically) positive definite.
    NotPositiveDefinite,
    /// The step cap was reached (cycling under degeneracy).
    StepLimit,
}

/// Which path produced the answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AsPath {
    /// The previous active set, solved directly and certified.
    Warm,
    /// The Goldfarb–Idnani iteration from x = 0.
    Cold,
}

/// Report of one solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AsReport {
    /// Outcome.
    pub status: AsStatus,
    /// Path that produced x (meaningful when `status` is `Optimal`).
    pub path: AsPath,
    /// Add/drop steps of the cold iteration (0 on the warm path).
    pub steps: u32,
    /// Whether a warm start was offered and rejected.
    pub warm_rejected: bool,
    /// KKT residuals of the returned point (only when `status` is `Optimal`).
    pub certificate: KktCertificate,
    /// Whether the certificate passed at the configured tolerance.
    pub certified: bool,
}

/// Deliberate faults for tests of the certificate (never used in production).
#[doc(hidden)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActiveSetFault {
    /// After the solve, remove the active inequality row with the largest multiplier
    /// and re-solve the equality problem on the remaining set.
    DropActiveRow,
    /// After the solve, add the inactive inequality row with the largest slack and
    /// re-solve the equality problem on the enlarged set.
    AddInactiveRow,
}

/// Dense Goldfarb–Idnani solver with its workspace (allocated once in [`Self::new`]).
///
/// Storage: H, L, J, R, V, M are column-major `nv × nv` (`k × k` for M) in `Vec<f64>`;
/// the constraint rows are row-major (`rows × nv`).
pub struct ActiveSetQp {
    nv: usize,
    n_eq: usize,
    rows: usize,
    tol: AsTolerances,
    h: Vec<f64>,
    a: Vec<f64>,
    b: Vec<f64>,
    // factorisations and work vectors
    l: Vec<f64>,
    j: Vec<f64>,
    r: Vec<f64>,
    d: Vec<f64>,
    zdir: Vec<f64>,
    rdir: Vec<f64>,
    u: Vec<f64>,
    act: Vec<usize>,
    q: usize,
    in_act: Vec<bool>,
    x: Vec<f64>,
    lam: Vec<f64>,
    work: Vec<f64>,
    // Schur-complement (warm start, fault injection)
    set: Vec<usize>,
    v: Vec<f64>,
    m: Vec<f64>,
    y: Vec<f64>,
    fault: Option<ActiveSetFault>,
    /// H (so L) is block diagonal in 3 × 3 blocks this solve (see `cholesky`).
    block3: bool,
    /// The caller's promise that H is exactly zero off its 3 × 3 diagonal blocks
    /// (see [`Self::set_h_block3`]): `cholesky` skips its scan of H.
    h_block3_known: bool,
    /// L is exactly zero off its 3 × 3 diagonal blocks (the last factor was a block
    /// one, which writes the blocks only).
    l_off_blocks_zero: bool,
    /// Row i's 3 × 3 column block ([`Self::set_row_blocks`]; `DENSE`: none).
    row_block: Vec<usize>,
    /// The caller's promise that every row with a block is exactly zero off it this
    /// solve (see [`Self::set_rows_block3`]).
    rows_block3: bool,
}

impl std::fmt::Debug for ActiveSetQp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ActiveSetQp")
            .field("nv", &self.nv)
            .field("n_eq", &self.n_eq)
            .field("rows", &self.rows)
            .finish_non_exhaustive()
    }
}

impl ActiveSetQp {
    /// Workspace for `nv` variables, `n_eq` equality rows and `rows` rows in total
    /// (`n_eq ≤ rows`, `n_eq ≤ nv`). All data start at zero.
    pub fn new(nv: usize, n_eq: usize, rows: usize, tol: AsTolerances) -> Self {
        assert!(
            nv > 0 && n_eq <= rows && n_eq <= nv,
            "ActiveSetQp dimensions"
        );
        let nn = nv * nv;
        Self {
            nv,
            n_eq,
            rows,
            tol,
            h: vec![0.0; nn],
            a: vec![0.0; rows * nv],
            b: vec![0.0; rows],
            l: vec![0.0; nn],
            j: vec![0.0; nn],
            r: vec![0.0; nn],
            d: vec![0.0; nv],
            zdir: vec![0.0; nv],
            rdir: vec![0.0; nv],
            u: vec![0.0; nv],
            act: vec![0; nv],
            q: 0,
            in_act: vec![false; rows],
            x: vec![0.0; nv],
            lam: vec![0.0; rows],
            work: vec![0.0; nv],
            set: vec![0; nv],
            v: vec![0.0; nn],
            m: vec![0.0; nn],
            y: vec![0.0; nv],
            fault: None,
            block3: false,
            h_block3_known: false,
            l_off_blocks_zero: false,
            row_block: vec![equality::DENSE; rows],
            rows_block3: false,
        }
    }

    /// Number of variables.
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// H, column-major nv × nv (only read as a symmetric matrix: both triangles).
    pub fn h_mut(&mut self) -> &mut [f64] {
        &mut self.h
    }
    /// Declares that H, as written through [`Self::h_mut`] for the next solve, is
    /// exactly zero off its 3 × 3 diagonal blocks (the grasp QP's Q̂ formed from its
    /// blocks), so that the Cholesky step need not scan H for it. `false` (the
    /// default) makes it scan. A precondition, not a guess: the factor and the
    /// certificate's H x then visit the blocks only (debug builds check it).
    pub fn set_h_block3(&mut self, known: bool) {
        self.h_block3_known = known && self.nv.is_multiple_of(3);
    }
    /// Declares, once, which rows can be zero off one 3 × 3 column block:
    /// `blocks[i] = Some(b)` for a row whose non-zeros lie in columns 3b..3b+3 (the
    /// grasp QP's torque row of a finger's joint, a contact's pyramid rows), `None`
    /// for a dense row. Used only in the solves declared by [`Self::set_rows_block3`].
    /// Ignored unless `nv` is a multiple of 3 and every block lies inside 0..nv.
    pub fn set_row_blocks(&mut self, blocks: &[Option<usize>]) {
        let ok = self.nv.is_multiple_of(3)
            && blocks.len() == self.rows
            && blocks
                .iter()
                .all(|b| b.is_none_or(|b| 3 * b + 3 <= self.nv));
        for (rb, b) in self.row_block.iter_mut().zip(blocks) {
            *rb = match b {
                Some(b) if ok => *b,
                _ => equality::DENSE,
            };
        }
    }
    /// Declares that the rows, as written for the next solve, are exactly zero off
    /// the blocks of [`Self::set_row_blocks`], so that the row products of the solve
    /// on the warm set and of the certificate visit the blocks only (the skipped
    /// terms are exact zeros: the same sums, bit for bit). A precondition, not a
    /// guess (debug builds check it); `false` (the default) treats every row as dense.
    pub fn set_rows_block3(&mut self, known: bool) {
        self.rows_block3 = known;
    }
    /// Row i's normal n_i (length nv).
    pub fn row_mut(&mut self, i: usize) -> &mut [f64] {
        &mut self.a[i * self.nv..(i + 1) * self.nv]
    }
    /// Every row's normal, row-major (`rows × nv`; row i at `i·nv..(i+1)·nv`).
    pub fn row_data_mut(&mut self) -> &mut [f64] {
        &mut self.a
    }
    /// Every row's normal, row-major (see [`Self::row_data_mut`]).
    pub fn row_data(&self) -> &[f64] {
        &self.a
    }
    /// Row i's normal.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.a[i * self.nv..(i + 1) * self.nv]
    }
    /// Right-hand sides b (length rows).
    pub fn b_mut(&mut self) -> &mut [f64] {
        &mut self.b
    }
    /// The solution x of the last solve.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Multipliers λ of the last solve, one per row (0 for inactive rows; H x = Σ λ_i n_i).
    pub fn multipliers(&self) -> &[f64] {
        &self.lam
    }
    /// Tolerances.
    pub fn tolerances(&self) -> &AsTolerances {
        &self.tol
    }
    /// Test hook: corrupt the next solve's answer (see [`ActiveSetFault`]).
    #[doc(hidden)]
    pub fn inject_fault(&mut self, fault: Option<ActiveSetFault>) {
        self.fault = fault;
    }

    #[inline]
    pub(super) fn dot_row(&self, i: usize, v: &[f64]) -> f64 {
        let row = &self.a[i * self.nv..(i + 1) * self.nv];
        let mut acc = 0.0;
        for (p, q) in row.iter().zip(v) {
            acc += p * q;
        }
        acc
    }

    /// Solves the QP with the current data. `warm` is read as the starting guess and
    /// overwritten with the active set of the answer (emptied on failure).
    pub fn solve(&mut self, warm: &mut QpWarmStart) -> AsReport {
        let mut rep = AsReport {
            status: AsStatus::Optimal,
            path: AsPath::Cold,
            steps: 0,
            warm_rejected: false,
            certificate: KktCertificate::default(),
            certified: false,
        };
        debug_assert!(!self.rows_block3 || self.rows_zero_off_blocks());
        if !self.cholesky() {
            rep.status = AsStatus::NotPositiveDefinite;
            *warm = QpWarmStart::cold();
            return rep;
        }
        let warm_ok = usize::from(warm.rows) == self.rows
            && self.rows <= WARM_START_MAX_ROWS
            && !warm.is_empty();
        let mut done = false;
        // the warm path's certificate, reused below when no fault is injected
        let mut warm_cert = None;
        if warm_ok {
            let mut k = 0;
            for i in 0..self.n_eq {
                self.set[k] = i;
                k += 1;
            }
            // the set's rows n_eq ≤ i < rows in increasing order, from the set bits
            let mut fits = true;
            'words: for (w, &word) in warm.active.iter().enumerate() {
                let mut bits = word;
                while bits != 0 {
                    let i = 64 * w + bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    if i < self.n_eq || i >= self.rows {
                        continue;
                    }
                    if k == self.nv {
                        fits = false;
                        break 'words;
                    }
                    self.set[k] = i;
                    k += 1;
                }
            }
            if fits && self.solve_on_set(k) {
                let c = self.certificate();
                if c.passes(self.tol.certificate) {
                    rep.path = AsPath::Warm;
                    done = true;
                    warm_cert = Some(c);
                }
            }
            rep.warm_rejected = !done;
        }
        if !done {
            let (status, steps) = self.goldfarb_idnani();
            rep.status = status;
            rep.steps = steps;
            if status != AsStatus::Optimal {
                *warm = QpWarmStart::cold();
                return rep;
            }
            self.multipliers_from_active();
        }
        if let Some(f) = self.fault {
            self.apply_fault(f);
            warm_cert = None;
        }
        // (x, λ) are unchanged since the warm path's certificate: it is this answer's
        rep.certificate = match warm_cert {
            Some(c) => c,
            None => self.certificate(),
        };
        rep.certified = rep.certificate.passes(self.tol.certificate);
        *warm = QpWarmStart::cold();
        if self.rows <= WARM_START_MAX_ROWS {
            warm.rows = self.rows as u16;
            for i in self.n_eq..self.rows {
                if self.lam[i] != 0.0 {
                    warm.insert(i);
                }
            }
        }
        rep
    }

    /// Whether every row with a block is exactly zero off it (the debug check of
    /// [`Self::set_rows_block3`]).
    fn rows_zero_off_blocks(&self) -> bool {
        (0..self.rows).all(|i| {
            let b = self.row_block[i];
            b == equality::DENSE
                || self
                    .row(i)
                    .iter()
                    .enumerate()
                    .all(|(c, &v)| c / 3 == b || v == 0.0)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> ActiveSetQp {
        // min ½(x0² + x1²) s.t. x0 + x1 = 1, x0 ≥ 0.8 → x = (0.8, 0.2)
        let mut s = ActiveSetQp::new(2, 1, 3, AsTolerances::default());
        s.h_mut().copy_from_slice(&[1.0, 0.0, 0.0, 1.0]);
        let r = std::f64::consts::FRAC_1_SQRT_2;
        s.row_mut(0).copy_from_slice(&[r, r]);
        s.row_mut(1).copy_from_slice(&[1.0, 0.0]);
        s.row_mut(2).copy_from_slice(&[0.0, 1.0]);
        s.b_mut().copy_from_slice(&[r, 0.8, -5.0]);
        s
    }

    #[test]
    fn tiny_problem_cold_and_warm() {
        let mut s = small();
        let mut w = QpWarmStart::cold();
        let rep = s.solve(&mut w);
        assert_eq!(rep.status, AsStatus::Optimal);
        assert_eq!(rep.path, AsPath::Cold);
        assert!(rep.certified, "{rep:?}");
        assert!((s.x()[0] - 0.8).abs() < 1e-14 && (s.x()[1] - 0.2).abs() < 1e-14);
        assert!(w.contains(1) && !w.contains(2) && w.len() == 1);
        // λ: H x = λ0 n0 + λ1 n1 → (0.8, 0.2) = λ0 (r, r) + λ1 (1, 0)
        let lam = s.multipliers();
        assert!((lam[0] - 0.2 / std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-14);
        assert!((lam[1] - 0.6).abs() < 1e-14);
        let rep = s.solve(&mut w);
        assert_eq!(rep.path, AsPath::Warm);
        assert!(rep.certified);
        assert!((s.x()[0] - 0.8).abs() < 1e-14);
    }

    #[test]
    fn wrong_warm_start_is_rejected() {
        let mut s = small();
        let mut w = QpWarmStart::cold();
        w.rows = 3;
        w.insert(2); // x1 ≥ −5 active: multiplier negative
        let rep = s.solve(&mut w);
        assert!(rep.warm_rejected);
        assert_eq!(rep.path, AsPath::Cold);
        assert!(rep.certified);
        assert!((s.x()[0] - 0.8).abs() < 1e-14);
    }

    #[test]
    fn infeasible_is_reported() {
        let mut s = small();
        // x0 ≥ 0.8 and x1 ≥ 0.5 with x0 + x1 = 1: infeasible
        s.b_mut()[2] = 0.5;
        let rep = s.solve(&mut QpWarmStart::cold());
        assert_eq!(rep.status, AsStatus::Infeasible);
    }

    #[test]
    fn faults_fail_the_certificate() {
        for f in [
            ActiveSetFault::DropActiveRow,
            ActiveSetFault::AddInactiveRow,
        ] {
            let mut s = small();
            s.inject_fault(Some(f));
            let rep = s.solve(&mut QpWarmStart::cold());
            assert!(!rep.certified, "{f:?}: {rep:?}");
        }
    }

    #[test]
    fn indefinite_h_is_reported() {
        let mut s = small();
        s.h_mut().copy_from_slice(&[1.0, 0.0, 0.0, -1.0]);
        let rep = s.solve(&mut QpWarmStart::cold());
        assert_eq!(rep.status, AsStatus::NotPositiveDefinite);
    }
}
