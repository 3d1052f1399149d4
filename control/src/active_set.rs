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

/// Residuals of the KKT conditions of the returned (x, λ), from the problem data.
///
/// With the row norms ‖n_i‖ = 1 (the caller scales them) all are in the same units:
/// - `primal`: max over rows of |n_iᵀx − b_i| (equalities) and max(0, b_i − n_iᵀx)
///   (inequalities): (14), (17), (18);
/// - `dual`: max over inequality rows of max(0, −λ_i) (dual feasibility);
/// - `stationarity`: ‖H x − Σ λ_i n_i‖∞;
/// - `complementarity`: max over inequality rows of |λ_i (n_iᵀx − b_i)|.
///
/// Exact zeros mean x is the unique optimum (H ≻ 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct KktCertificate {
    /// Primal infeasibility.
    pub primal: f64,
    /// Dual infeasibility.
    pub dual: f64,
    /// Stationarity residual.
    pub stationarity: f64,
    /// Complementarity residual.
    pub complementarity: f64,
    /// ‖b‖∞ (scale of the primal residual).
    pub b_scale: f64,
    /// ‖λ‖∞ (scale of the dual residuals).
    pub lambda_scale: f64,
    /// ‖H x‖∞ (scale of the stationarity residual).
    pub hx_scale: f64,
}

impl KktCertificate {
    /// The stated tolerances, for τ = `tol`:
    /// primal ≤ τ (1 + ‖b‖∞), dual ≤ τ (1 + ‖λ‖∞),
    /// stationarity ≤ τ (1 + ‖Hx‖∞ + ‖λ‖∞), complementarity ≤ τ (1 + ‖λ‖∞)(1 + ‖b‖∞).
    /// Non-finite residuals fail.
    pub fn passes(&self, tol: f64) -> bool {
        let lb = 1.0 + self.lambda_scale;
        let bb = 1.0 + self.b_scale;
        self.primal <= tol * bb
            && self.dual <= tol * lb
            && self.stationarity <= tol * (1.0 + self.hx_scale + self.lambda_scale)
            && self.complementarity <= tol * lb * bb
    }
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
    /// Row i's normal n_i (length nv).
    pub fn row_mut(&mut self, i: usize) -> &mut [f64] {
        &mut self.a[i * self.nv..(i + 1) * self.nv]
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
    fn dot_row(&self, i: usize, v: &[f64]) -> f64 {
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
            let mut fits = true;
            for i in self.n_eq..self.rows {
                if warm.contains(i) {
                    if k == self.nv {
                        fits = false;
                        break;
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

    /// H = L Lᵀ into `l` (lower, column-major); false if a pivot is ≤ 1e-14 · max H_ii
    /// or not finite.
    fn cholesky(&mut self) -> bool {
        let n = self.nv;
        let mut dmax: f64 = 0.0;
        for i in 0..n {
            dmax = dmax.max(self.h[i + i * n]);
        }
        if !(dmax > 0.0 && dmax.is_finite()) {
            return false;
        }
        let tiny = 1e-14 * dmax;
        let l = &mut self.l;
        l.fill(0.0);
        for c in 0..n {
            let mut s = self.h[c + c * n];
            for k in 0..c {
                s -= l[c + k * n] * l[c + k * n];
            }
            if !(s > tiny && s.is_finite()) {
                return false;
            }
            let piv = s.sqrt();
            l[c + c * n] = piv;
            for rr in c + 1..n {
                let mut s = self.h[rr + c * n];
                for k in 0..c {
                    s -= l[rr + k * n] * l[c + k * n];
                }
                l[rr + c * n] = s / piv;
            }
        }
        true
    }

    /// Forward substitution L y = v in place.
    #[inline(always)]
    fn l_solve(l: &[f64], n: usize, v: &mut [f64]) {
        for i in 0..n {
            let mut s = v[i];
            for k in 0..i {
                s -= l[i + k * n] * v[k];
            }
            v[i] = s / l[i + i * n];
        }
    }

    /// Back substitution Lᵀ y = v in place.
    #[inline(always)]
    fn lt_solve(l: &[f64], n: usize, v: &mut [f64]) {
        for i in (0..n).rev() {
            let mut s = v[i];
            for k in i + 1..n {
                s -= l[k + i * n] * v[k];
            }
            v[i] = s / l[i + i * n];
        }
    }

    /// Solves the equality-constrained problem on rows `set[..k]` (all as equalities)
    /// by the Schur complement; writes x and λ (λ = 0 off the set). False if the rows
    /// are (numerically) dependent.
    fn solve_on_set(&mut self, k: usize) -> bool {
        // the laws' sizes with a constant dimension (inner loops unrolled)
        match self.nv {
            9 => self.solve_on_set_n(k, 9),
            12 => self.solve_on_set_n(k, 12),
            n => self.solve_on_set_n(k, n),
        }
    }

    #[inline(always)]
    fn solve_on_set_n(&mut self, k: usize, n: usize) -> bool {
        // V = L⁻¹ N, column t = L⁻¹ n_{set[t]}
        for t in 0..k {
            let i = self.set[t];
            let (vcol, _) = self.v[t * n..].split_at_mut(n);
            vcol.copy_from_slice(&self.a[i * n..(i + 1) * n]);
            Self::l_solve(&self.l, n, vcol);
        }
        // M = Vᵀ V (k × k, column-major with stride k), Cholesky in place (lower)
        let mut mmax: f64 = 0.0;
        for c in 0..k {
            for rr in c..k {
                let mut s = 0.0;
                for p in 0..n {
                    s += self.v[p + rr * n] * self.v[p + c * n];
                }
                self.m[rr + c * k] = s;
            }
            mmax = mmax.max(self.m[c + c * k]);
        }
        if !(mmax > 0.0 && mmax.is_finite()) {
            return k == 0 && self.zero_solution();
        }
        let tiny = (self.tol.dependence * self.tol.dependence) * mmax;
        for c in 0..k {
            let mut s = self.m[c + c * k];
            for p in 0..c {
                s -= self.m[c + p * k] * self.m[c + p * k];
            }
            if !(s > tiny && s.is_finite()) {
                return false;
            }
            let piv = s.sqrt();
            self.m[c + c * k] = piv;
            for rr in c + 1..k {
                let mut s = self.m[rr + c * k];
                for p in 0..c {
                    s -= self.m[rr + p * k] * self.m[c + p * k];
                }
                self.m[rr + c * k] = s / piv;
            }
        }
        // y = M⁻¹ b_set
        for t in 0..k {
            self.y[t] = self.b[self.set[t]];
        }
        Self::l_solve(&self.m, k, &mut self.y[..k]);
        // (stride k for M: l_solve/lt_solve index with n = k)
        Self::lt_solve(&self.m, k, &mut self.y[..k]);
        // x = L⁻ᵀ V y
        self.work.fill(0.0);
        for t in 0..k {
            let yt = self.y[t];
            for p in 0..n {
                self.work[p] += self.v[p + t * n] * yt;
            }
        }
        Self::lt_solve(&self.l, n, &mut self.work);
        self.x.copy_from_slice(&self.work);
        self.lam.fill(0.0);
        for t in 0..k {
            self.lam[self.set[t]] = self.y[t];
        }
        self.x.iter().all(|v| v.is_finite()) && self.y[..k].iter().all(|v| v.is_finite())
    }

    fn zero_solution(&mut self) -> bool {
        self.x.fill(0.0);
        self.lam.fill(0.0);
        true
    }

    /// λ from the Goldfarb–Idnani state (u at the active positions).
    fn multipliers_from_active(&mut self) {
        self.lam.fill(0.0);
        for t in 0..self.q {
            self.lam[self.act[t]] = self.u[t];
        }
    }

    fn apply_fault(&mut self, f: ActiveSetFault) {
        let n_eq = self.n_eq;
        let mut k = 0;
        for i in 0..n_eq {
            self.set[k] = i;
            k += 1;
        }
        match f {
            ActiveSetFault::DropActiveRow => {
                let mut worst = None;
                let mut best = 0.0;
                for i in n_eq..self.rows {
                    if self.lam[i] > best {
                        best = self.lam[i];
                        worst = Some(i);
                    }
                }
                for i in n_eq..self.rows {
                    if self.lam[i] != 0.0 && Some(i) != worst && k < self.nv {
                        self.set[k] = i;
                        k += 1;
                    }
                }
            }
            ActiveSetFault::AddInactiveRow => {
                let mut extra = None;
                let mut best = f64::NEG_INFINITY;
                for i in n_eq..self.rows {
                    if self.lam[i] == 0.0 {
                        let s = self.dot_row(i, &self.x) - self.b[i];
                        if s > best {
                            best = s;
                            extra = Some(i);
                        }
                    }
                }
                // the extra row first, so that it is in even when the set is full
                if let Some(e) = extra
                    && k < self.nv
                {
                    self.set[k] = e;
                    k += 1;
                }
                for i in n_eq..self.rows {
                    if self.lam[i] != 0.0 && k < self.nv {
                        self.set[k] = i;
                        k += 1;
                    }
                }
            }
        }
        if !self.solve_on_set(k) {
            // dependent corrupted set: leave an obviously wrong point behind
            self.x.fill(0.0);
            self.lam.fill(0.0);
        }
    }

    /// KKT residuals of (x, λ) from H, the rows and b.
    pub fn certificate(&mut self) -> KktCertificate {
        match self.nv {
            9 => self.certificate_n(9),
            12 => self.certificate_n(12),
            n => self.certificate_n(n),
        }
    }

    #[inline(always)]
    fn certificate_n(&mut self, n: usize) -> KktCertificate {
        let mut c = KktCertificate::default();
        // H x − Σ λ_i n_i
        for p in 0..n {
            let mut s = 0.0;
            for k in 0..n {
                s += self.h[p + k * n] * self.x[k];
            }
            self.work[p] = s;
            c.hx_scale = c.hx_scale.max(s.abs());
        }
        for i in 0..self.rows {
            let li = self.lam[i];
            let res = self.dot_row(i, &self.x) - self.b[i];
            c.b_scale = c.b_scale.max(self.b[i].abs());
            c.lambda_scale = c.lambda_scale.max(li.abs());
            if i < self.n_eq {
                c.primal = c.primal.max(res.abs());
            } else {
                c.primal = c.primal.max(-res);
                c.dual = c.dual.max(-li);
                c.complementarity = c.complementarity.max((li * res).abs());
            }
            if li != 0.0 {
                let row = &self.a[i * n..(i + 1) * n];
                for (w, v) in self.work.iter_mut().zip(row) {
                    *w -= li * v;
                }
            }
        }
        for w in &self.work {
            c.stationarity = c.stationarity.max(w.abs());
        }
        if !(c.primal.is_finite()
            && c.dual.is_finite()
            && c.stationarity.is_finite()
            && c.complementarity.is_finite())
        {
            c.primal = f64::INFINITY;
        }
        c
    }

    // ---------------------------------------------------------------- Goldfarb–Idnani

    /// J = L⁻ᵀ (upper triangular), q = 0, x = 0.
    fn gi_init(&mut self) {
        let n = self.nv;
        // column c of L⁻ᵀ is row c of L⁻¹: solve L w = e_c for every c and scatter
        self.j.fill(0.0);
        for c in 0..n {
            self.work.fill(0.0);
            self.work[c] = 1.0;
            Self::l_solve(&self.l, n, &mut self.work);
            // w = L⁻¹ e_c is column c of L⁻¹ → row c of L⁻ᵀ
            for p in 0..n {
                self.j[c + p * n] = self.work[p];
            }
        }
        self.q = 0;
        self.in_act.fill(false);
        self.x.fill(0.0);
        self.u.fill(0.0);
    }

    /// d = Jᵀ n_i, z = J₂ d₂ (primal direction), r = R⁻¹ d₁ (dual direction);
    /// returns (‖d₂‖², ‖d‖²).
    fn gi_directions(&mut self, i: usize) -> (f64, f64) {
        let n = self.nv;
        let q = self.q;
        let row = &self.a[i * n..(i + 1) * n];
        let mut dn2 = 0.0;
        let mut d2 = 0.0;
        for k in 0..n {
            let col = &self.j[k * n..(k + 1) * n];
            let mut s = 0.0;
            for (p, v) in col.iter().zip(row) {
                s += p * v;
            }
            self.d[k] = s;
            dn2 += s * s;
            if k >= q {
                d2 += s * s;
            }
        }
        self.zdir.fill(0.0);
        for k in q..n {
            let dk = self.d[k];
            let col = &self.j[k * n..(k + 1) * n];
            for (z, p) in self.zdir.iter_mut().zip(col) {
                *z += dk * p;
            }
        }
        for t in (0..q).rev() {
            let mut s = self.d[t];
            for c in t + 1..q {
                s -= self.r[t + c * n] * self.rdir[c];
            }
            self.rdir[t] = s / self.r[t + t * n];
        }
        (d2, dn2)
    }

    /// Appends row i (its d from [`Self::gi_directions`]) to the active set with
    /// multiplier `ui`: Givens rotations zero d[q+1..], J's columns follow.
    fn gi_add(&mut self, i: usize, ui: f64) {
        let n = self.nv;
        let q = self.q;
        for k in (q + 1..n).rev() {
            let (a, b) = (self.d[k - 1], self.d[k]);
            if b == 0.0 {
                continue;
            }
            let h = a.hypot(b);
            let (c, s) = (a / h, b / h);
            self.d[k - 1] = h;
            self.d[k] = 0.0;
            let (left, right) = self.j.split_at_mut(k * n);
            let c0 = &mut left[(k - 1) * n..k * n];
            let c1 = &mut right[..n];
            for (x0, x1) in c0.iter_mut().zip(c1.iter_mut()) {
                let (p, w) = (*x0, *x1);
                *x0 = c * p + s * w;
                *x1 = -s * p + c * w;
            }
        }
        for t in 0..=q {
            self.r[t + q * n] = self.d[t];
        }
        self.act[q] = i;
        self.u[q] = ui;
        self.in_act[i] = true;
        self.q = q + 1;
    }

    /// Removes the active row at position `pos`, restoring R's triangle with Givens
    /// rotations on its rows (and J's columns).
    fn gi_drop(&mut self, pos: usize) {
        let n = self.nv;
        let q = self.q;
        self.in_act[self.act[pos]] = false;
        for c in pos..q - 1 {
            self.act[c] = self.act[c + 1];
            self.u[c] = self.u[c + 1];
            for t in 0..=c + 1 {
                self.r[t + c * n] = self.r[t + (c + 1) * n];
            }
        }
        let qn = q - 1;
        for i in pos..qn {
            let (a, b) = (self.r[i + i * n], self.r[i + 1 + i * n]);
            if b == 0.0 {
                continue;
            }
            let h = a.hypot(b);
            let (c, s) = (a / h, b / h);
            for col in i..qn {
                let (p, w) = (self.r[i + col * n], self.r[i + 1 + col * n]);
                self.r[i + col * n] = c * p + s * w;
                self.r[i + 1 + col * n] = -s * p + c * w;
            }
            self.r[i + 1 + i * n] = 0.0;
            let (left, right) = self.j.split_at_mut((i + 1) * n);
            let c0 = &mut left[i * n..(i + 1) * n];
            let c1 = &mut right[..n];
            for (x0, x1) in c0.iter_mut().zip(c1.iter_mut()) {
                let (p, w) = (*x0, *x1);
                *x0 = c * p + s * w;
                *x1 = -s * p + c * w;
            }
        }
        self.q = qn;
    }

    /// The dual active-set iteration from x = 0. Returns the status and step count.
    fn goldfarb_idnani(&mut self) -> (AsStatus, u32) {
        let n = self.nv;
        let dep2 = self.tol.dependence * self.tol.dependence;
        self.gi_init();
        let mut steps = 0u32;
        // equality rows: full steps, multipliers of any sign, never dropped
        for i in 0..self.n_eq {
            let (d2, dn2) = self.gi_directions(i);
            let s = self.dot_row(i, &self.x) - self.b[i];
            let independent = d2 > dep2 * dn2; // false for NaN
            if !independent || self.q >= n {
                return (AsStatus::DependentEqualities, steps);
            }
            let zn = self.dot_row(i, &self.zdir);
            let t = -s / zn;
            for (x, z) in self.x.iter_mut().zip(&self.zdir) {
                *x += t * z;
            }
            for k in 0..self.q {
                self.u[k] -= t * self.rdir[k];
            }
            self.gi_add(i, t);
            steps += 1;
        }
        loop {
            // most violated inequality row
            let mut p = usize::MAX;
            let mut worst = -self.tol.violation;
            for i in self.n_eq..self.rows {
                if self.in_act[i] {
                    continue;
                }
                let s = self.dot_row(i, &self.x) - self.b[i];
                if s < worst || s.is_nan() {
                    worst = s;
                    p = i;
                    if s.is_nan() {
                        break;
                    }
                }
            }
            if p == usize::MAX {
                return (AsStatus::Optimal, steps);
            }
            if worst.is_nan() {
                return (AsStatus::NotPositiveDefinite, steps);
            }
            let mut sp = worst;
            let mut up = 0.0;
            loop {
                steps += 1;
                if steps > self.tol.max_steps {
                    return (AsStatus::StepLimit, steps);
                }
                let (d2, dn2) = self.gi_directions(p);
                let full = d2 > dep2 * dn2;
                // t1: largest dual step keeping the active inequality multipliers ≥ 0
                let mut t1 = f64::INFINITY;
                let mut l = usize::MAX;
                for k in 0..self.q {
                    if self.act[k] >= self.n_eq && self.rdir[k] > 0.0 {
                        let t = self.u[k] / self.rdir[k];
                        if t < t1 {
                            t1 = t;
                            l = k;
                        }
                    }
                }
                // t2: full step to make row p active
                let t2 = if full {
                    -sp / self.dot_row(p, &self.zdir)
                } else {
                    f64::INFINITY
                };
                if t1 == f64::INFINITY && t2 == f64::INFINITY {
                    return (AsStatus::Infeasible, steps);
                }
                if !full {
                    for k in 0..self.q {
                        self.u[k] -= t1 * self.rdir[k];
                    }
                    up += t1;
                    self.gi_drop(l);
                    continue;
                }
                let t = t1.min(t2);
                for (x, z) in self.x.iter_mut().zip(&self.zdir) {
                    *x += t * z;
                }
                for k in 0..self.q {
                    self.u[k] -= t * self.rdir[k];
                }
                up += t;
                if t2 <= t1 {
                    self.gi_add(p, up);
                    break;
                }
                self.gi_drop(l);
                // (after a partial step row p is still violated in exact arithmetic; a
                // rounding-level sp ≥ 0 gives t2 ≤ 0 next time and p is added)
                sp = self.dot_row(p, &self.x) - self.b[p];
            }
        }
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
