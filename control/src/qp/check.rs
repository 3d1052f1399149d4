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
    pub(super) fn verify_constraints(&mut self, g: &DVector<f64>, eps: f64) -> bool {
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
        if self.block_tick {
            // T block diagonal: the three non-zero terms of each row, in the order
            // of the dense product (which adds exact zeros elsewhere)
            let (m, t, z) = (self.m, self.T.as_slice(), self.z.as_slice());
            for j in 0..m {
                let c0 = 3 * (j / 3);
                let mut acc = 0.0;
                for c in c0..c0 + 3 {
                    acc += t[c * m + j] * z[c];
                }
                self.tz[j] = acc;
            }
        } else {
            self.T.mul_to(&self.z, &mut self.tz);
        }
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
