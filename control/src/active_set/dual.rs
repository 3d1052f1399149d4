//! The cold start (step 3 of a solve): the Goldfarb–Idnani dual iteration from x = 0,
//! adding the most violated row, taking partial steps and dropping rows whose
//! multiplier would turn negative, with J = L⁻ᵀQ and the triangular R of L⁻¹N = Q[R; 0]
//! kept up to date by Givens rotations.

use super::{ActiveSetQp, AsStatus};

impl ActiveSetQp {
    /// The dual active-set iteration from x = 0. Returns the status and step count.
    pub(super) fn goldfarb_idnani(&mut self) -> (AsStatus, u32) {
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

    /// J = L⁻ᵀ (upper triangular), q = 0, x = 0.
    fn gi_init(&mut self) {
        let n = self.nv;
        // column c of L⁻ᵀ is row c of L⁻¹: solve L w = e_c for every c and scatter
        self.j.fill(0.0);
        for c in 0..n {
            self.work.fill(0.0);
            self.work[c] = 1.0;
            Self::l_solve_h(&self.l, self.block3, n, &mut self.work);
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

    /// λ from the Goldfarb–Idnani state (u at the active positions).
    pub(super) fn multipliers_from_active(&mut self) {
        self.lam.fill(0.0);
        for t in 0..self.q {
            self.lam[self.act[t]] = self.u[t];
        }
    }
}
