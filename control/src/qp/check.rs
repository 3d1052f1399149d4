//! The post-solve check of a QP answer z against (14), (17), (18) in physical units
//! (the rows unscaled), at `QpSettings::verify_tol` relative to 1 + |rhs|.

use nalgebra::{DMatrix, DVector, Vector3, Vector6};

use super::GraspForceQp;
use crate::friction::{FrictionModel, pyramid_block, soc_margin};

impl GraspForceQp {
    /// ‖W z − u_m‖∞ of (14) for `self.z`.
    pub(super) fn wrench_residual(&self, W: &DMatrix<f64>, u_m: &Vector6<f64>) -> f64 {
        let mut worst: f64 = 0.0;
        for r in 0..6 {
            let v = row_dot(W, r, &self.z) - u_m[r];
            worst = worst.max(v.abs());
        }
        worst
    }

    /// Checks (14), (17) with margin `eps`, (18) on `self.z`.
    /// On success, `self.verified_wrench_residual` is [`Self::wrench_residual`] of z.
    pub(super) fn verify(
        &mut self,
        W: &DMatrix<f64>,
        g: &DVector<f64>,
        u_m: &Vector6<f64>,
        eps: f64,
    ) -> bool {
        let tol = self.settings.verify_tol;
        // W z, the six rows in one pass over W's columns (each row's sum in order)
        let mut wz = [0.0; 6];
        for (col, x) in W.as_slice().chunks_exact(6).zip(self.z.as_slice()) {
            for (acc, w) in wz.iter_mut().zip(col) {
                *acc += w * x;
            }
        }
        let mut worst: f64 = 0.0;
        for r in 0..6 {
            let v = wz[r] - u_m[r];
            if v.is_nan() || v.abs() > tol * (1.0 + u_m[r].abs()) {
                return false;
            }
            worst = worst.max(v.abs());
        }
        self.verified_wrench_residual = worst;
        self.verify_constraints(g, eps)
    }

    /// Checks friction with margin `eps` and the torque box on `self.z`.
    pub(super) fn verify_constraints(&mut self, g: &DVector<f64>, eps: f64) -> bool {
        let tol = self.settings.verify_tol;
        let z = self.z.as_slice();
        if !z.iter().all(|v| v.is_finite()) {
            return false;
        }
        match self.friction {
            FrictionModel::Pyramid => {
                let L = pyramid_block(self.mu_prime);
                let lo = eps - tol * (1.0 + eps);
                for f in z.chunks_exact(3) {
                    let lz = L * Vector3::new(f[0], f[1], f[2]);
                    if !lz.iter().all(|&v| v >= lo) {
                        return false;
                    }
                }
            }
            FrictionModel::SecondOrderCone => {
                let e = soc_margin(eps);
                for f in z.chunks_exact(3) {
                    let f = Vector3::new(f[0], f[1], f[2]);
                    let ok = crate::friction::soc_slack(&f, self.mu_tilde, e) >= -tol * (1.0 + e);
                    if !ok {
                        return false;
                    }
                }
            }
        }
        let torque_ok = |tau: f64, lo: f64, hi: f64| {
            (tau >= lo - tol * (1.0 + lo.abs()) || lo == f64::NEG_INFINITY)
                && (tau <= hi + tol * (1.0 + hi.abs()) || hi == f64::INFINITY)
        };
        if self.block_tick {
            // T block diagonal: the three non-zero terms of each row (its block of the
            // last `form_blocks`), in the order of the dense product (which adds
            // exact zeros elsewhere)
            for (i, (tb, zb)) in self.t_blocks.iter().zip(z.chunks_exact(3)).enumerate() {
                // jt indexes the blocks' rows (tb[c][jt]), not tb
                #[allow(clippy::needless_range_loop)]
                for jt in 0..3 {
                    let j = 3 * i + jt;
                    let tz = 0.0 + tb[0][jt] * zb[0] + tb[1][jt] * zb[1] + tb[2][jt] * zb[2];
                    if !torque_ok(tz + g[j], self.tau_min[j], self.tau_max[j]) {
                        return false;
                    }
                }
            }
        } else {
            self.T.mul_to(&self.z, &mut self.tz);
            for j in 0..self.m {
                if !torque_ok(self.tz[j] + g[j], self.tau_min[j], self.tau_max[j]) {
                    return false;
                }
            }
        }
        true
    }
}

fn row_dot(M: &DMatrix<f64>, r: usize, v: &DVector<f64>) -> f64 {
    // on the column-major storage ((r, c) at c·rows + r)
    let rows = M.nrows();
    let mut acc = 0.0;
    for (col, x) in M.as_slice().chunks_exact(rows).zip(v.as_slice()) {
        acc += col[r] * x;
    }
    acc
}
