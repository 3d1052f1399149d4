//! The per-tick data of the grasp-force QP (20): T = Ĵ_hᵀ R_pc and the cost Q̂, the
//! hard problem's rows (14), (17), (18) scaled to unit 2-norm, the soft fallback's rows
//! built from them, and both pushed into their clarabel solvers in place.

use nalgebra::{DMatrix, DVector, Matrix3, Vector6};

use super::{CostKind, GraspForceQp};
use crate::friction::{FrictionModel, pyramid_block, soc_margin};

impl GraspForceQp {
    /// T = Ĵ_hᵀ R_pc (block i of columns: J[rows of i, :]ᵀ R_i) of (18), and the cost
    /// Q̂ = Q / tr Q of (20) (Q = TᵀT for the minimum torque cost, I for the minimum
    /// force cost).
    pub(super) fn form_torque_map_and_cost(&mut self, R_pc: &[Matrix3<f64>], J_h: &DMatrix<f64>) {
        let nz = 3 * self.n;
        // T = Jᵀ R_pc (block i of columns: J[rows of i, :]ᵀ R_i)
        if self.block_tick {
            self.form_blocks(R_pc, J_h);
            if self.cost == CostKind::MinTorque {
                return;
            }
        } else {
            self.off_blocks_zero = false;
            for (i, R) in R_pc.iter().enumerate() {
                let Ji = J_h.fixed_rows::<3>(3 * i);
                let mut Tb = self.T.fixed_columns_mut::<3>(3 * i);
                Ji.tr_mul_to(R, &mut Tb);
            }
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
    }

    /// [`Self::form_torque_map_and_cost`] when this tick's Ĵ_h is exactly zero off
    /// its 3 × 3 blocks (finger i's joints 3i..3i+3 move contact i only): T and, for
    /// the minimum torque cost, Q = TᵀT are block diagonal, T_i = J_iᵀ R_i and
    /// Q_i = T_iᵀ T_i, and so are formed, traced and scaled by their blocks (the
    /// off-block entries stay exact zeros); the squared row norms of T for
    /// [`Self::assemble_hard`] come from the same blocks. Each entry is the sum of its
    /// three non-zero terms in the order of the dense sums (which add exact zeros
    /// elsewhere), so everything is the same, bit for bit.
    fn form_blocks(&mut self, R_pc: &[Matrix3<f64>], J_h: &DMatrix<f64>) {
        let nz = 3 * self.n;
        let min_torque = self.cost == CostKind::MinTorque;
        if !self.off_blocks_zero {
            self.T.as_mut_slice().fill(0.0);
            self.Q.as_mut_slice().fill(0.0);
            self.off_blocks_zero = true;
        }
        let (j, t, q) = (J_h.as_slice(), self.T.as_mut_slice(), self.Q.as_mut_slice());
        let mut tr = 0.0;
        for (i, R) in R_pc.iter().enumerate() {
            let r0 = 3 * i;
            let r = R.as_slice(); // (row, col) at 3 col + row
            // tb[c][jt] = T(r0 + jt, r0 + c) = column jt of J_i dotted with column c of R_i
            let mut tb = [[0.0; 3]; 3];
            for jt in 0..3 {
                let o = (r0 + jt) * nz + r0;
                let col = &j[o..o + 3];
                for (c, tc) in tb.iter_mut().enumerate() {
                    tc[jt] = col[0] * r[3 * c] + col[1] * r[3 * c + 1] + col[2] * r[3 * c + 2];
                }
            }
            for (c, tc) in tb.iter().enumerate() {
                let o = (r0 + c) * nz + r0;
                t[o..o + 3].copy_from_slice(tc);
            }
            for (jt, n2) in self.t_row_norm[r0..r0 + 3].iter_mut().enumerate() {
                *n2 = 0.0 + tb[0][jt] * tb[0][jt] + tb[1][jt] * tb[1][jt] + tb[2][jt] * tb[2][jt];
            }
            self.t_blocks[i] = tb;
            if min_torque {
                for a in 0..3 {
                    for b in a..3 {
                        let (ca, cb) = (&tb[a], &tb[b]);
                        let v = 0.0 + ca[0] * cb[0] + ca[1] * cb[1] + ca[2] * cb[2];
                        q[(r0 + b) * nz + r0 + a] = v;
                        q[(r0 + a) * nz + r0 + b] = v;
                    }
                    // tr Q̂ in the order of its diagonal
                    tr += q[(r0 + a) * nz + r0 + a];
                }
            }
        }
        if !min_torque {
            return;
        }
        let scale = if tr > 0.0 && tr.is_finite() {
            1.0 / tr
        } else {
            1.0
        };
        if scale.is_finite() {
            // the blocks only: the off-block entries are exact zeros (0 · scale = 0)
            for c in 0..nz {
                let o = c * nz + 3 * (c / 3);
                for v in &mut q[o..o + 3] {
                    *v *= scale;
                }
            }
        } else {
            for v in q.iter_mut() {
                *v *= scale;
            }
        }
    }

    /// The hard QP's rows: the wrench rows (14) W z = u_m, the torque rows (18) and
    /// the friction rows (17), each scaled to unit 2-norm.
    pub(super) fn assemble_hard(&mut self, W: &DMatrix<f64>, g: &DVector<f64>, u_m: &Vector6<f64>) {
        let nz = 3 * self.n;
        // Every tick writes the same entries of A_h (the wrench and torque rows whole,
        // the friction rows' fixed pattern); the others stay at the construction's 0.
        // squared row norms of W (6 × nz) and T (m × nz), one pass over each
        // column-major storage (a strided `row(r).norm()` per row cost several times more)
        let mut w_norm2 = [0.0; 6];
        for col in W.as_slice().chunks_exact(6) {
            for (acc, v) in w_norm2.iter_mut().zip(col) {
                *acc += v * v;
            }
        }
        let m = self.m;
        if !self.block_tick {
            // (on a block tick, `form_blocks` has them)
            self.t_row_norm.fill(0.0);
            for col in self.T.as_slice().chunks_exact(m) {
                for (acc, v) in self.t_row_norm.iter_mut().zip(col) {
                    *acc += v * v;
                }
            }
        }
        // into the row-major a_rows ((r, c) at r·nz + c), read from the column-major
        // storage slices of W and T: indexing the matrices entry by entry cost
        // several times more, and the active-set solver takes rows
        // With the active-set solver the rows go straight into its storage, as it
        // takes them (n_iᵀz ≥ b_i: the rows after the six equalities negated);
        // `rows_in_aset` says which.
        let into_aset = self.uses_active_set();
        if self.rows_in_aset != into_aset {
            // the other storage: its rows are written whole first
            self.torque_rows_off_zero = false;
            self.friction_rows_written = false;
        }
        self.rows_in_aset = into_aset;
        let a = match self.aset.as_mut() {
            Some(x) if into_aset => x.row_data_mut(),
            _ => self.a_rows.as_mut_slice(),
        };
        // the sign of row r in `a`: −1 for the inequality rows in the solver's storage
        let neg = if into_aset { -1.0 } else { 1.0 };
        // W's columns as arrays of six (the rows' entries of column c)
        let (w, _) = W.as_slice().as_chunks::<6>();
        let (a_w, a_rest) = a.split_at_mut(6 * nz);
        for (r, row) in a_w.chunks_exact_mut(nz).enumerate() {
            let s = row_scale(w_norm2[r].sqrt());
            for (v, col) in row.iter_mut().zip(w) {
                *v = col[r] * s;
            }
            self.b_h[r] = u_m[r] * s;
        }
        let t = self.T.as_slice();
        let block = self.block_tick;
        let k_tau = self.torque_rows.len();
        let torque = self.torque_rows.iter().zip(a_rest.chunks_exact_mut(nz));
        for ((&(j, upper), row), bk) in torque.zip(&mut self.b_h[6..6 + k_tau]) {
            let s = row_scale(self.t_row_norm[j].sqrt());
            let sign = if upper { 1.0 } else { -1.0 };
            if block {
                // T block diagonal: the entries off joint j's block are zero (still
                // zero from the last tick when that was a block tick too)
                if !self.torque_rows_off_zero {
                    row.fill(0.0);
                }
                let (i, jt) = (j / 3, j % 3);
                let tb = &self.t_blocks[i];
                let rb = &mut row[3 * i..3 * i + 3];
                rb[0] = neg * (sign * tb[0][jt] * s);
                rb[1] = neg * (sign * tb[1][jt] * s);
                rb[2] = neg * (sign * tb[2][jt] * s);
            } else {
                for (c, v) in row.iter_mut().enumerate() {
                    *v = neg * (sign * t[c * m + j] * s);
                }
            }
            *bk = if upper {
                (self.tau_max[j] - g[j]) * s
            } else {
                (g[j] - self.tau_min[j]) * s
            };
        }
        self.torque_rows_off_zero = block;
        // the friction rows (17) and their right-hand sides are constant: written
        // once (their entries off the pattern stay the construction's 0)
        if !self.friction_rows_written {
            let f0 = 6 + self.torque_rows.len();
            fill_friction_rows(
                &mut |r, c, v| a[r * nz + c] = neg * v,
                &mut self.b_h,
                f0,
                self.n,
                self.friction,
                self.mu_prime,
                self.mu_tilde,
                self.epsilon,
                None,
            );
            self.friction_rows_written = true;
        }
        self.a_h_synced = false;
    }

    /// Copies the hard rows into the column-major A_h that clarabel's gather, the
    /// polish and the soft rows read (only when clarabel runs).
    pub(super) fn sync_a_h(&mut self) {
        if self.a_h_synced {
            return;
        }
        let nz = 3 * self.n;
        let rows = self.A_h.nrows();
        let ah = self.A_h.as_mut_slice();
        let (a, neg) = match self.aset.as_ref() {
            Some(x) if self.rows_in_aset => (x.row_data(), -1.0),
            _ => (self.a_rows.as_slice(), 1.0),
        };
        for (r, row) in a.chunks_exact(nz).enumerate() {
            let sign = if r < 6 { 1.0 } else { neg };
            for (c, v) in row.iter().enumerate() {
                ah[c * rows + r] = sign * *v;
            }
        }
        self.a_h_synced = true;
    }

    /// The soft fallback's rows from the hard ones (already scaled): ±(14) with the
    /// residual bound t, 0 ≤ σ ≤ ε, the torque rows (18), the friction rows with ε − σ.
    pub(super) fn assemble_soft(&mut self, g: &DVector<f64>) {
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
        let a_s = &mut self.A_s;
        fill_friction_rows(
            &mut |r, c, v| a_s[(r, c)] = v,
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

    pub(super) fn push_hard(&mut self) -> bool {
        if !all_finite(&self.a_nz_h) || !all_finite(&self.b_h) || !all_finite(&self.p_nz_h) {
            return false;
        }
        self.hard.update_P(&self.p_nz_h).is_ok()
            && self.hard.update_A(&self.a_nz_h).is_ok()
            && self.hard.update_b(&self.b_h).is_ok()
    }

    pub(super) fn push_soft(&mut self) -> bool {
        if !all_finite(&self.a_nz_s) || !all_finite(&self.b_s) || !all_finite(&self.p_nz_s) {
            return false;
        }
        self.soft.update_P(&self.p_nz_s).is_ok()
            && self.soft.update_A(&self.a_nz_s).is_ok()
            && self.soft.update_b(&self.b_s).is_ok()
    }
}

#[allow(clippy::too_many_arguments)]
fn fill_friction_rows(
    put: &mut impl FnMut(usize, usize, f64),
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
                        put(r0 + r, 3 * i + c, -L[(r, c)] * s);
                    }
                    if let Some(sc) = sigma_col {
                        put(r0 + r, sc, -s);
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
                put(r0, 3 * i + 2, -mu_tilde);
                b[r0] = -e;
                if let Some(sc) = sigma_col {
                    put(r0, sc, -std::f64::consts::SQRT_2);
                }
                put(r0 + 1, 3 * i, -1.0);
                b[r0 + 1] = 0.0;
                put(r0 + 2, 3 * i + 1, -1.0);
                b[r0 + 2] = 0.0;
            }
        }
    }
}

pub(super) fn gather(M: &DMatrix<f64>, entries: &[(usize, usize)], out: &mut [f64]) {
    for (o, &(r, c)) in out.iter_mut().zip(entries) {
        *o = M[(r, c)];
    }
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
