//! Active-set polishing of clarabel's interior-point answer to the hard pyramid QP
//! (20): the equality-constrained KKT system on a guessed active set, solved by dense
//! LU in place, accepted only when it is the exact optimum.

use nalgebra::{DMatrix, DVector};

use super::GraspForceQp;

impl GraspForceQp {
    /// Active-set polishing of the hard pyramid QP (like OSQP's "polish"): take the rows
    /// whose clarabel dual exceeds its slack as active, solve the equality-constrained
    /// KKT system [Q̂ Aₐᵀ; Aₐ 0][z; y] = [0; bₐ] (dense LU with partial pivoting, in
    /// place), and accept the result only if it is primal feasible for every row and
    /// the active inequality multipliers are ≥ 0 (i.e. it is the exact optimum).
    /// Otherwise the interior-point z is kept. Allocation-free.
    pub(super) fn polish(&mut self) -> bool {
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
