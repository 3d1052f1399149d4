//! Damped-least-squares (Levenberg–Marquardt) inverse kinematics of the fingertip
//! centres, within the joint limits. For the plant's and the initial-grasp solver's
//! set-up; it allocates (not a per-tick call).

use nalgebra::{Matrix3, Vector3};

use crate::{Chain, FingerFrames, FingerState, HandError, HandModel, check_finite, check_len};

/// Options of [`HandModel::solve_ik`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    /// Iteration limit per finger.
    pub max_iterations: usize,
    /// Convergence tolerance on each fingertip-centre position error [m].
    pub tolerance_m: f64,
    /// Initial damping λ as a fraction of the length scale (λ = damping · length_scale,
    /// in m); adapted Levenberg–Marquardt style.
    pub damping: f64,
    /// Largest joint step per iteration [rad].
    pub max_step_rad: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            max_iterations: 500,
            tolerance_m: 1e-9,
            damping: 1e-3,
            max_step_rad: 0.2,
        }
    }
}

/// Result of [`HandModel::solve_ik`]: the joint angles and the residual report.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// Joint angles [rad], length m, within the joint limits.
    pub q: Vec<f64>,
    /// ‖p_t,i(q) − target_i‖ per finger [m].
    pub residual_m: Vec<f64>,
    /// The largest residual [m].
    pub max_residual_m: f64,
    /// Iterations used (the largest over the fingers).
    pub iterations: usize,
    /// Whether every finger reached `tolerance_m`.
    pub converged: bool,
}

impl HandModel {
    /// Finds q within the joint limits that places each fingertip centre p_t,i at
    /// `targets_P[i]` (in P), starting from `q0` (clamped to the limits). Each finger is
    /// solved independently (the palm is fixed). Unreachable targets give the
    /// closest point found and `converged = false`; errors only for bad input.
    pub fn solve_ik(
        &self,
        targets_P: &[Vector3<f64>],
        q0: &[f64],
        opts: &IkOptions,
    ) -> Result<IkSolution, HandError> {
        let n = self.n_fingers();
        check_len("targets_P", targets_P.len(), n)?;
        check_len("q0", q0.len(), self.n_joints())?;
        check_finite("q0", q0)?;
        for t in targets_P {
            check_finite("targets_P", t.as_slice())?;
        }
        if !(opts.tolerance_m > 0.0 && opts.damping > 0.0 && opts.max_step_rad > 0.0) {
            return Err(HandError::Config(
                "ik options: tolerance_m, damping and max_step_rad must be > 0".into(),
            ));
        }
        let lam0 = opts.damping * self.config.length_scale;
        let mut q: Vec<f64> = q0
            .iter()
            .zip(&self.limits)
            .map(|(x, (lo, hi))| x.clamp(*lo, *hi))
            .collect();
        let mut residual_m = vec![0.0; n];
        let mut iterations = 0;
        let mut converged = true;
        let mut st = FingerState::default();
        let mut fr = FingerFrames {
            X_PF: nalgebra::Isometry3::identity(),
            p_t_P: Vector3::zeros(),
        };
        for (i, ch) in self.chains.iter().enumerate() {
            let lim = &self.limits[3 * i..3 * i + 3];
            let qi = &mut q[3 * i..3 * i + 3];
            let target = targets_P[i];
            ch.fk(qi, &mut st, &mut fr);
            let mut err = target - fr.p_t_P;
            let mut lam = lam0;
            let mut it = 0;
            while err.norm() > opts.tolerance_m && it < opts.max_iterations {
                it += 1;
                let (J, _) = Chain::point_jac(&st, &fr.p_t_P);
                let A = J * J.transpose() + Matrix3::identity() * (lam * lam);
                let Some(chol) = A.cholesky() else {
                    lam *= 10.0;
                    continue;
                };
                let mut dq = J.transpose() * chol.solve(&err);
                let big = dq.amax();
                if big > opts.max_step_rad {
                    dq *= opts.max_step_rad / big;
                }
                let mut trial = [0.0; 3];
                for k in 0..3 {
                    trial[k] = (qi[k] + dq[k]).clamp(lim[k].0, lim[k].1);
                }
                let mut st2 = st.clone();
                let mut fr2 = fr.clone();
                ch.fk(&trial, &mut st2, &mut fr2);
                let err2 = target - fr2.p_t_P;
                if err2.norm() < err.norm() {
                    qi.copy_from_slice(&trial);
                    st = st2;
                    fr = fr2;
                    err = err2;
                    lam = (lam / 3.0).max(1e-9 * lam0);
                } else {
                    lam *= 4.0;
                    if lam > 1e6 * lam0 {
                        break; // stuck at a limit or at the closest reachable point
                    }
                }
            }
            residual_m[i] = err.norm();
            iterations = iterations.max(it);
            converged &= residual_m[i] <= opts.tolerance_m;
        }
        let max_residual_m = residual_m.iter().cloned().fold(0.0, f64::max);
        Ok(IkSolution {
            q,
            residual_m,
            max_residual_m,
            iterations,
            converged,
        })
    }
}
