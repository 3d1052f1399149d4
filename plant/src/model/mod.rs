//! The constant plant model, its mutable state, and the step: equations (2) and (3) of
//! the paper with the contact model of [`crate::contact`], integrated by fixed-step RK4
//! (the deterministic co-simulation integrator), the linearly implicit ROS2 for stiff
//! compliant contacts ([`crate::rosenbrock`], opt-in) or adaptive Dormand–Prince 5(4)
//! (the reference, what Matlab's ode45 is).
//!
//! State layout of the flat ODE vector x (length 2m + 13 + 3n + 3k):
//! `q (m) | q̇ (m) | p_o (3) | quaternion w,x,y,z (4) | v_o (3) | ω_o in P (3) | anchors in O (3n)
//! | support anchors in P (3k)`, k the support plane's points (0 without a plane, 8
//! for a box, 1 for a sphere: [`SupportPlane`]).
//!
//! Stick/slip modes are decided at the start of each substep (return-mapping the
//! anchors of contacts whose trial force left the cone) and frozen within it.
//!
//! Files: this module holds [`PlantModel`] (construction, [`PlantModel::step`],
//! [`PlantModel::refresh`], the sensors and the hand queries); `config.rs` the
//! configuration and its validation, `state.rs` the state, input, workspace and the
//! layout of x, `eval.rs` the right-hand side (2), (3) in named steps, `integrate.rs`
//! RK4, ROS2 and DP45.

use hand_model::HandSensors;
use nalgebra::{Vector3, Vector6};

use crate::PlantError;
use crate::hand::{self, HandKind};

mod config;
mod eval;
mod integrate;
mod state;

pub use config::*;
pub use state::*;

/// The constant plant model (built once, shared; `step` takes `&self`).
#[derive(Debug, Clone)]
pub struct PlantModel {
    cfg: PlantConfig,
    hand: HandKind,
    n: usize,
    m: usize,
    r_tip: f64,
    hemi_F: Vec<Option<Vector3<f64>>>,
    /// The support plane's points in O ([`SupportPlane`]; empty without a plane).
    sup_pts_O: Vec<Vector3<f64>>,
    /// The support plane's normal dashpot d_n [N s/m] ([`SupportPlane`]).
    sup_d_n: f64,
    /// Identity of the hand this model was built with (unique per [`PlantModel::new`],
    /// shared by its clones): a workspace of another model is re-sized and its
    /// kinematics cache dropped, never reused.
    id: u64,
}

/// Source of [`PlantModel`] identities.
static NEXT_MODEL_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

impl PlantModel {
    /// Validates and builds a model.
    pub fn new(cfg: PlantConfig, hand: HandKind) -> Result<Self, PlantError> {
        hand.validate()?;
        cfg.validate()?;
        let n = hand.n_fingers();
        let m = hand.n_joints();
        if m != 3 * n {
            return Err(PlantError::Config("hand: need m = 3n joints".into()));
        }
        let hemi_F = (0..n).map(|i| hand.hemisphere_axis_F(i)).collect();
        let (sup_pts_O, sup_d_n) = match &cfg.support {
            Some(_) => {
                let shape = &cfg.object.shape;
                let resting = match shape {
                    crate::object::Shape::Box { .. } => 4.0,
                    crate::object::Shape::Sphere { .. } => 1.0,
                };
                let d = 2.0
                    * SUPPORT_DAMPING_RATIO
                    * (cfg.contact.k_n * cfg.object.mass_kg / resting).sqrt();
                (config::support_points(shape), d)
            }
            None => (Vec::new(), 0.0),
        };
        Ok(Self {
            r_tip: hand.fingertip_radius(),
            hand,
            n,
            m,
            hemi_F,
            sup_pts_O,
            sup_d_n,
            cfg,
            id: NEXT_MODEL_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        })
    }

    pub fn config(&self) -> &PlantConfig {
        &self.cfg
    }
    pub fn hand(&self) -> &HandKind {
        &self.hand
    }
    pub fn n_fingers(&self) -> usize {
        self.n
    }
    pub fn n_joints(&self) -> usize {
        self.m
    }
    /// Same model with another integrator (e.g. the DP45 reference).
    pub fn with_integrator(&self, integrator: Integrator) -> Self {
        let mut s = self.clone();
        s.cfg.integrator = integrator;
        s
    }
    /// Same model with the Coulomb cap switched on or off.
    pub fn with_friction_enforced(&self, on: bool) -> Self {
        let mut s = self.clone();
        s.cfg.contact.friction_enforced = on;
        s
    }

    /// Recomputes the contact reports (and modes) of `state` at its current time
    /// without advancing it (e.g. after editing the state).
    pub fn refresh(&self, st: &mut PlantState, ws: &mut PlantWorkspace) -> Result<(), PlantError> {
        self.check_state(st)?;
        self.ensure_workspace(ws);
        let sc = ws;
        let mut x = std::mem::take(&mut sc.x);
        self.pack(st, &mut x);
        let mut uz = std::mem::take(&mut sc.y); // scratch for u = 0
        uz.fill(0.0);
        self.modes_in(st, &mut sc.es);
        let r = self.eval(
            st.t_s,
            &mut x,
            &Vector6::zeros(),
            &uz[..self.m],
            &mut sc.es,
            &mut sc.k[0],
            true,
            Some(&mut sc.reports),
        );
        sc.y = uz;
        if r.is_ok() {
            self.unpack(&x, st);
            self.modes_out(&sc.es, st);
            st.reports.copy_from_slice(&sc.reports);
        }
        sc.x = x;
        r
    }

    /// Advances `state` by `dt_s` under `input` (torques held constant over the step),
    /// with the buffers of `ws` (a [`PlantModel::workspace`] of this model; one of
    /// other sizes is re-sized first, allocating only then).
    ///
    /// Validates the input and the state before touching anything and integrates on
    /// the workspace: on any error the state is unchanged. Allocation-free.
    pub fn step(
        &self,
        state: &mut PlantState,
        ws: &mut PlantWorkspace,
        input: &PlantInput,
        dt_s: f64,
    ) -> Result<StepInfo, PlantError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(PlantError::NonFinite(format!(
                "dt_s = {dt_s} (must be finite and > 0)"
            )));
        }
        self.check_vec("u_Nm", &input.u_Nm)?;
        if let Integrator::Rk4MaxSubstep(h) | Integrator::Ros2MaxSubstep(h) = self.cfg.integrator
            && dt_s / h > MAX_SUBSTEPS_PER_STEP as f64
        {
            return Err(PlantError::Config(format!(
                "step of {dt_s} s needs more than {MAX_SUBSTEPS_PER_STEP} substeps of at most {h} s: use shorter communication steps"
            )));
        }
        if input.w_extra_P.iter().any(|v| !v.is_finite()) {
            return Err(PlantError::NonFinite("w_extra_P".into()));
        }
        self.check_state(state)?;
        self.ensure_workspace(ws);

        let mut x = std::mem::take(&mut ws.x);
        let mut res = Err(PlantError::Diverged("not integrated"));
        let mut refined = 0;
        for refine in std::iter::once(1).chain(DIVERGENCE_REFINEMENTS) {
            let mut dp45_h = state.dp45_h_s;
            res = self
                .integrate(state, ws, &mut x, &mut dp45_h, input, dt_s, refine)
                .and_then(|info| {
                    if x.iter().all(|v| v.is_finite()) {
                        Ok(info)
                    } else {
                        Err(PlantError::Diverged("non-finite state after the step"))
                    }
                });
            match &res {
                Ok(_) => {
                    if refine > 1 {
                        refined = refine;
                    }
                    self.unpack(&x, state);
                    state.t_s += dt_s;
                    state.dp45_h_s = dp45_h;
                    self.modes_out(&ws.es, state);
                    state.reports.copy_from_slice(&ws.reports);
                    break;
                }
                // numerical failures only: retry from the unchanged state with finer
                // substeps (fixed-step RK4 and ROS2 only; DP45 adapts its own step)
                Err(PlantError::Diverged(_) | PlantError::NonFinite(_))
                    if matches!(
                        self.cfg.integrator,
                        Integrator::Rk4Substeps(_)
                            | Integrator::Rk4MaxSubstep(_)
                            | Integrator::Ros2MaxSubstep(_)
                            | Integrator::Trapezoidal { .. }
                    ) => {}
                Err(_) => break,
            }
        }
        ws.x = x;
        match res {
            Ok(mut info) => {
                info.refined = refined;
                Ok(info)
            }
            Err(e) => Err(e),
        }
    }

    /// Sensor sample (Assumption 3) of the current state, filled in place: q, q̇, p_fc
    /// in F_i (with the optional seeded noise), contact-valid (active and on the
    /// hemisphere), n_g. Advances the noise generator when noise is on.
    pub fn sense(&self, st: &mut PlantState, out: &mut HandSensors) {
        out.q.as_mut_slice().copy_from_slice(&st.q);
        out.qd.as_mut_slice().copy_from_slice(&st.qd);
        let g = self.cfg.gravity_P_m_per_s2;
        out.n_g_P = if g.norm() > 0.0 {
            g.normalize()
        } else {
            Vector3::zeros()
        };
        let nz = self.cfg.tactile;
        let noisy = nz.std_m > 0.0 || nz.bias_F_m != Vector3::zeros();
        for i in 0..self.n {
            let r = &st.reports[i];
            out.contact_valid[i] = r.active && r.on_hemisphere;
            let mut p = r.p_fc_F_m;
            if noisy && out.contact_valid[i] {
                p += nz.bias_F_m;
                if nz.std_m > 0.0 {
                    for k in 0..3 {
                        p[k] += nz.std_m * crate::rng::normal(&mut st.rng);
                    }
                }
            }
            out.p_fc_F[i] = p;
        }
    }

    /// A sensor sample buffer of the right sizes.
    pub fn sensors_buffer(&self) -> HandSensors {
        HandSensors {
            q: nalgebra::DVector::zeros(self.m),
            qd: nalgebra::DVector::zeros(self.m),
            p_fc_F: vec![Vector3::zeros(); self.n],
            contact_valid: vec![false; self.n],
            n_g_P: Vector3::zeros(),
        }
    }

    /// Generalised gravity force g(q) of the hand (for gravity compensation) on the
    /// buffers of `ws`. Allocation-free.
    pub fn hand_gravity(
        &self,
        ws: &mut PlantWorkspace,
        q: &[f64],
        out: &mut [f64],
    ) -> Result<(), PlantError> {
        self.ensure_workspace(ws);
        hand::gravity_torques(
            &self.hand,
            q,
            &self.cfg.gravity_P_m_per_s2,
            &mut ws.es.hs,
            out,
        )
    }

    /// `out = Σ_i J_v,iᵀ F_i`: joint torques that make finger i push with force `F_P[i]`
    /// (in P) at the point `p_P[i]` of its distal link (J_v from the hand model at the
    /// state's q). Used for squeeze feed-forward. Allocation-free.
    pub fn jacobian_transpose_times(
        &self,
        st: &PlantState,
        ws: &mut PlantWorkspace,
        p_P: &[Vector3<f64>],
        F_P: &[Vector3<f64>],
        out: &mut [f64],
    ) -> Result<(), PlantError> {
        self.ensure_workspace(ws);
        hand::kinematics(&self.hand, &st.q, &mut ws.es.hs)?;
        for i in 0..self.n {
            let J = hand::point_jacobian(&self.hand, &ws.es.hs, i, &p_P[i]);
            let t = J.transpose() * F_P[i];
            out[3 * i..3 * i + 3].copy_from_slice(t.as_slice());
        }
        Ok(())
    }

    /// The object's kinetic energy [J] (for tests).
    pub fn object_kinetic_energy(&self, st: &PlantState) -> f64 {
        let o = &st.object;
        let R = o.q_PO.to_rotation_matrix();
        let I_P = R.matrix() * self.cfg.object.inertia_O() * R.matrix().transpose();
        0.5 * self.cfg.object.mass_kg * o.v_P_m_per_s.norm_squared()
            + 0.5 * o.w_P_rad_per_s.dot(&(I_P * o.w_P_rad_per_s))
    }
}
