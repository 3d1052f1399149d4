//! A joint-space "holding controller" for tests and benchmarks (not the paper's
//! controller): PD to a posture, gravity compensation and a constant squeeze,
//!
//! `u = K_p (q_ref − q) − K_d q̇ + g(q) + τ_sq`, with τ_sq = Σ J_v,iᵀ f_c,i,
//!
//! the feed-forward that makes each fingertip press with the contact force f_c,i it has
//! in the initial grasp (so that the initial state is an equilibrium of the hand).
//! Sampled like a digital controller: call [`HoldingController::torques`] once per
//! period T_s and hold u.

use nalgebra::Vector3;

use crate::{PlantError, PlantModel, PlantState, PlantWorkspace};

#[derive(Debug, Clone)]
pub struct HoldingController {
    pub q_ref: Vec<f64>,
    pub kp: Vec<f64>,
    pub kd: Vec<f64>,
    /// Squeeze feed-forward torques τ_sq [N m].
    pub tau_sq: Vec<f64>,
    g: Vec<f64>,
}

impl HoldingController {
    /// Explicit gains and squeeze.
    pub fn new(q_ref: Vec<f64>, kp: Vec<f64>, kd: Vec<f64>, tau_sq: Vec<f64>) -> Self {
        let m = q_ref.len();
        Self {
            q_ref,
            kp,
            kd,
            tau_sq,
            g: vec![0.0; m],
        }
    }

    /// Holds the posture of `state` (usually the initial grasp) with scalar gains and
    /// squeezes with `squeeze_scale` × the contact forces present in `state` (normal
    /// and tangential, as reported), so that at `squeeze_scale = 1` the hand is in
    /// equilibrium at t = 0.
    pub fn hold_state(
        model: &PlantModel,
        state: &PlantState,
        kp: f64,
        kd: f64,
        squeeze_scale: f64,
    ) -> Result<Self, PlantError> {
        let n = model.n_fingers();
        let m = model.n_joints();
        let mut p = vec![Vector3::zeros(); n];
        let mut f = vec![Vector3::zeros(); n];
        for i in 0..n {
            let r = &state.reports[i];
            if r.active {
                p[i] = r.p_c_P_m;
                f[i] = r.f_P_N * squeeze_scale;
            }
        }
        let mut tau = vec![0.0; m];
        model.jacobian_transpose_times(state, &mut model.workspace(), &p, &f, &mut tau)?;
        Ok(Self::new(state.q.clone(), vec![kp; m], vec![kd; m], tau))
    }

    /// The torque command for the current state, into `u` (length m), on the buffers
    /// of `ws` (the plant's workspace: its kinematics at the state's q are then the
    /// first stage's of the next step). Allocation-free.
    pub fn torques(
        &mut self,
        model: &PlantModel,
        state: &PlantState,
        ws: &mut PlantWorkspace,
        u: &mut [f64],
    ) -> Result<(), PlantError> {
        model.hand_gravity(ws, &state.q, &mut self.g)?;
        for j in 0..u.len() {
            u[j] = self.kp[j] * (self.q_ref[j] - state.q[j]) - self.kd[j] * state.qd[j]
                + self.g[j]
                + self.tau_sq[j];
        }
        Ok(())
    }
}
