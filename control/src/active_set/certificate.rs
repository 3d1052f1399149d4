//! The KKT certificate of an answer (step 4 of a solve), computed from (x, λ) and the
//! problem data alone, and the deliberate faults that tests of the certificate inject.

use super::equality::{DENSE, max_from_zero};
use super::{ActiveSetFault, ActiveSetQp};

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

impl ActiveSetQp {
    /// KKT residuals of (x, λ) from H, the rows and b.
    pub fn certificate(&mut self) -> KktCertificate {
        match self.nv {
            9 => self.certificate_c::<9>(),
            12 => self.certificate_c::<12>(),
            n => self.certificate_n(n),
        }
    }

    /// [`Self::certificate`] for `nv = N`: the same sums in the same order as
    /// [`Self::certificate_n`]; a row declared zero off its block
    /// ([`Self::set_rows_block3`]) enters n_iᵀx and Σ λ_i n_i by its block only (the
    /// skipped terms are exact zeros, so the residuals are the same, bit for bit).
    fn certificate_c<const N: usize>(&self) -> KktCertificate {
        let mut c = KktCertificate::default();
        let (h, _) = self.h.as_chunks::<N>();
        let (a, _) = self.a.as_chunks::<N>();
        let mut x = [0.0; N];
        x.copy_from_slice(&self.x[..N]);
        // a non-finite x: the dense sums (0 · ∞ = NaN) decide
        let sparse = self.rows_block3 && x.iter().all(|v| v.is_finite());
        // H x − Σ λ_i n_i
        let mut w = [0.0; N];
        for p in 0..N {
            let s = if self.block3 {
                let k0 = 3 * (p / 3);
                0.0 + h[k0][p] * x[k0] + h[k0 + 1][p] * x[k0 + 1] + h[k0 + 2][p] * x[k0 + 2]
            } else {
                let mut s = 0.0;
                for k in 0..N {
                    s += h[k][p] * x[k];
                }
                s
            };
            w[p] = s;
            c.hx_scale = max_from_zero(c.hx_scale, s.abs());
        }
        let (x3, _) = x.as_chunks::<3>();
        let (w3, _) = w.as_chunks_mut::<3>();
        for (i, row) in a.iter().enumerate().take(self.rows) {
            let li = self.lam[i];
            // (a non-finite λ_i too: 0 · ∞ in its dense Σ λ_i n_i)
            let b = if sparse && li.is_finite() {
                self.row_block[i]
            } else {
                DENSE
            };
            let acc = if b == DENSE {
                let mut acc = 0.0;
                for k in 0..N {
                    acc += row[k] * x[k];
                }
                acc
            } else {
                let (r3, _) = row.as_chunks::<3>();
                let (r, xb) = (&r3[b], &x3[b]);
                0.0 + r[0] * xb[0] + r[1] * xb[1] + r[2] * xb[2]
            };
            let res = acc - self.b[i];
            c.b_scale = max_from_zero(c.b_scale, self.b[i].abs());
            c.lambda_scale = max_from_zero(c.lambda_scale, li.abs());
            if i < self.n_eq {
                c.primal = max_from_zero(c.primal, res.abs());
            } else {
                c.primal = max_from_zero(c.primal, -res);
                c.dual = max_from_zero(c.dual, -li);
                c.complementarity = max_from_zero(c.complementarity, (li * res).abs());
            }
            if li != 0.0 {
                if b == DENSE {
                    for (wk, rk) in w3.as_flattened_mut().iter_mut().zip(row) {
                        *wk -= li * rk;
                    }
                } else {
                    let (r3, _) = row.as_chunks::<3>();
                    let (r, wb) = (&r3[b], &mut w3[b]);
                    wb[0] -= li * r[0];
                    wb[1] -= li * r[1];
                    wb[2] -= li * r[2];
                }
            }
        }
        for v in &w {
            c.stationarity = max_from_zero(c.stationarity, v.abs());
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

    #[inline(always)]
    fn certificate_n(&mut self, n: usize) -> KktCertificate {
        let mut c = KktCertificate::default();
        // H x − Σ λ_i n_i
        let block = self.block3;
        for p in 0..n {
            // H block diagonal: the other terms are exact zeros (see `cholesky`)
            let (k0, k1) = if block {
                (3 * (p / 3), 3 * (p / 3) + 3)
            } else {
                (0, n)
            };
            let mut s = 0.0;
            for k in k0..k1 {
                s += self.h[p + k * n] * self.x[k];
            }
            self.work[p] = s;
            c.hx_scale = c.hx_scale.max(s.abs());
        }
        let x = &self.x[..n];
        for i in 0..self.rows {
            let li = self.lam[i];
            // n_iᵀx with the dimension a constant (same order as `dot_row`)
            let row = &self.a[i * n..(i + 1) * n];
            let mut acc = 0.0;
            for (r, v) in row.iter().zip(x) {
                acc += r * v;
            }
            let res = acc - self.b[i];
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
                for (w, v) in self.work[..n].iter_mut().zip(row) {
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

    pub(super) fn apply_fault(&mut self, f: ActiveSetFault) {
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
}
