//! The equality-constrained problem on a set of rows, solved directly: the Cholesky
//! factor H = L Lᵀ (step 1 of a solve), its triangular solves, and the Schur complement
//! M = (L⁻¹N)ᵀ(L⁻¹N) on the set (the warm start, step 2, and the fault injection).

use super::ActiveSetQp;

impl ActiveSetQp {
    /// H = L Lᵀ into `l` (lower, column-major); false if a pivot is ≤ 1e-14 · max H_ii
    /// or not finite.
    pub(super) fn cholesky(&mut self) -> bool {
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
    pub(super) fn l_solve(l: &[f64], n: usize, v: &mut [f64]) {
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
    pub(super) fn lt_solve(l: &[f64], n: usize, v: &mut [f64]) {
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
    pub(super) fn solve_on_set(&mut self, k: usize) -> bool {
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
}
