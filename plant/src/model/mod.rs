//! The constant plant model, its mutable state, and the step: equations (2) and (3) of
//! the paper with the contact model of [`crate::contact`], integrated by fixed-step RK4
//! (the deterministic co-simulation integrator), the linearly implicit ROS2 for stiff
//! compliant contacts ([`crate::rosenbrock`], opt-in) or adaptive Dormand–Prince 5(4)
//! (the reference, what Matlab's ode45 is).
//!
//! State layout of the flat ODE vector x (length 2m + 13 + 3n):
//! `q (m) | q̇ (m) | p_o (3) | quaternion w,x,y,z (4) | v_o (3) | ω_o in P (3) | anchors in O (3n)`.
//!
//! Stick/slip modes are decided at the start of each substep (return-mapping the
//! anchors of contacts whose trial force left the cone) and frozen within it.

use hand_model::HandSensors;
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

use crate::PlantError;
use crate::contact::{ContactParams, ContactReport, Mode};
use crate::hand::{self, HandKind, HandScratch};
use crate::object::{ObjectParams, ObjectState};

mod eval;
mod integrate;

/// One event of the external wrench schedule on the object w_e (3), in P, applied at
/// the centre of mass: force [N] then torque [N m]. Events add up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WrenchEvent {
    /// w for t ≥ t_s (the paper: w_e = (0, 0, −1, 0, 0, 0) N, a step at t = 0).
    Step { t_s: f64, w: Vector6<f64> },
    /// Linear ramp from 0 at t0_s to w at t1_s, held afterwards.
    Ramp {
        t0_s: f64,
        t1_s: f64,
        w: Vector6<f64>,
    },
}

/// Most integrator substeps (RK4 or ROS2 substeps, or accepted plus rejected DP45 steps) one
/// [`PlantModel::step`] may take: a longer step is refused before any work (bounded
/// work per call, about a second of wall time at most).
pub const MAX_SUBSTEPS_PER_STEP: usize = 200_000;

/// Substep multipliers tried, in order, when a fixed-step RK4 or ROS2 step diverges (a
/// non-finite state, a bond system that cannot be solved): the step is integrated
/// again from the unchanged state with this many times the configured substeps. A
/// legal input (finite torques) on a stiff moment of the motion, e.g. a hand driven
/// hard against its bonded contacts, then still gets an answer; only when the finest
/// fails too does the step return the error, with the state left unchanged. Bounded
/// work: at most 1 + 4 + 16 = 21 times a normal step's, and only on a failing step.
pub const DIVERGENCE_REFINEMENTS: [usize; 2] = [4, 16];
/// Largest turn of a joint or of the object in one ROS2 substep at the rates of
/// the step's start (see [`Integrator::Ros2MaxSubstep`]): 0.05 keeps Heun's growth of an
/// undamped oscillation below 1 + 10⁻⁶ per substep.
pub const ROS2_MAX_TURN_RAD: f64 = 0.05;
/// Smallest RK4 maximum substep / DP45 minimum step [s].
pub const MIN_SUBSTEP_S: f64 = 1e-9;
/// Tightest DP45 tolerances accepted (relative, absolute).
pub const DP45_MIN_TOL: (f64, f64) = (1e-12, 1e-14);

/// Integrator of [`PlantModel::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical RK4, `substeps` equal substeps per step.
    Rk4Substeps(usize),
    /// Classical RK4, the fewest equal substeps no longer than `max_substep_s`.
    Rk4MaxSubstep(f64),
    /// The linearly implicit Rosenbrock-W method ROS2 ([`crate::rosenbrock`]) for
    /// compliant contacts, the fewest equal substeps no longer than `max_substep_s`:
    /// second order, with the contact springs and dampers treated implicitly.
    Ros2MaxSubstep(f64),
    /// Adaptive Dormand–Prince 5(4) with mixed error tolerance atol + rtol |x|.
    Dp45 {
        rtol: f64,
        atol: f64,
        h_max_s: f64,
        h_min_s: f64,
    },
}

/// Optional tactile-location noise: p̃_fc = p_fc + bias + N(0, σ²) per component,
/// from a seeded generator in the state (reproducible). Off when σ = 0 and bias = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TactileNoise {
    pub std_m: f64,
    pub bias_F_m: Vector3<f64>,
    pub seed: u64,
}

impl Default for TactileNoise {
    fn default() -> Self {
        Self {
            std_m: 0.0,
            bias_F_m: Vector3::zeros(),
            seed: 1,
        }
    }
}

/// Everything constant about a plant except the hand.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantConfig {
    pub object: ObjectParams,
    pub contact: ContactParams,
    /// Gravity acceleration vector in P [m/s²] (9.81 n_g).
    pub gravity_P_m_per_s2: Vector3<f64>,
    /// Viscous joint friction b: τ_e = −b q̇ [N m s/rad] (paper: 0.001).
    pub joint_damping_Nms_per_rad: f64,
    /// Joint armature a [kg m²]: reflected drive (rotor) inertia added to every diagonal
    /// entry of M_h, (M_h + a I) q̈ = … (0 = links only).
    pub joint_armature_kgm2: f64,
    pub wrench: Vec<WrenchEvent>,
    pub integrator: Integrator,
    pub tactile: TactileNoise,
}

/// The constant plant model (built once, shared; `step` takes `&self`).
#[derive(Debug, Clone)]
pub struct PlantModel {
    cfg: PlantConfig,
    hand: HandKind,
    n: usize,
    m: usize,
    r_tip: f64,
    hemi_F: Vec<Option<Vector3<f64>>>,
    /// Identity of the hand this model was built with (unique per [`PlantModel::new`],
    /// shared by its clones): a workspace of another model is re-sized and its
    /// kinematics cache dropped, never reused.
    id: u64,
}

/// Source of [`PlantModel`] identities.
static NEXT_MODEL_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Per-step input: joint torques u of (2), held over the step, plus an extra wrench on
/// the object (in P, at the centre of mass) on top of the schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantInput {
    pub u_Nm: Vec<f64>,
    pub w_extra_P: Vector6<f64>,
}

impl PlantInput {
    pub fn zeros(m: usize) -> Self {
        Self {
            u_Nm: vec![0.0; m],
            w_extra_P: Vector6::zeros(),
        }
    }
}

/// Per-contact persistent state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ContactState {
    /// Tangential anchor (elastic tangential displacement finger vs object) in O [m].
    pub anchor_O_m: Vector3<f64>,
    pub mode: Mode,
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    pub substeps: usize,
    pub rejected: usize,
    /// 0: the step went as configured; otherwise the substep count was multiplied by
    /// this factor after the configured one diverged ([`DIVERGENCE_REFINEMENTS`]).
    pub refined: usize,
}

/// The mutable plant state: plain data (serde), everything the next step depends on
/// and nothing else. The per-step buffers are a separate [`PlantWorkspace`] that the
/// caller keeps beside the state and lends to [`PlantModel::step`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantState {
    pub t_s: f64,
    /// Actuated joint angles [rad].
    pub q: Vec<f64>,
    /// Joint velocities [rad/s].
    pub qd: Vec<f64>,
    pub object: ObjectState,
    pub contacts: Vec<ContactState>,
    /// Contact reports at `t_s` (updated by `step` and [`PlantModel::refresh`]).
    pub reports: Vec<ContactReport>,
    /// Tactile noise generator state.
    pub rng: u64,
    /// Last accepted DP45 step size (reference integrator).
    pub dp45_h_s: f64,
}

/// Per-step scratch of the plant: buffers only, sized for one model
/// ([`PlantModel::workspace`]), kept by the caller beside its [`PlantState`]s and lent
/// to [`PlantModel::step`], [`PlantModel::refresh`] and the hand queries. No value
/// survives a call except a cache of the hand kinematics keyed by the bits of q (a
/// pure function of q, so reusing it changes nothing): one workspace may serve any
/// number of states of its model, in any order, with bit-identical results.
#[derive(Debug, Clone, Default)]
pub struct PlantWorkspace {
    /// The model whose sizes and hand this workspace has (0: none yet).
    model_id: u64,
    es: EvalScratch,
    x: Vec<f64>,
    tmp: Vec<f64>,
    k: [Vec<f64>; 7],
    y: Vec<f64>,
    reports: Vec<ContactReport>,
    ros2: crate::rosenbrock::Ros2Scratch,
}

/// What one right-hand side evaluation writes besides the derivative: the hand's
/// scratch, the joint torques u − τ_c and the contact modes it decides.
#[derive(Debug, Clone, Default)]
struct EvalScratch {
    hs: HandScratch,
    tau: Vec<f64>,
    modes: Vec<Mode>,
}

fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl PlantModel {
    /// Validates and builds a model.
    pub fn new(cfg: PlantConfig, hand: HandKind) -> Result<Self, PlantError> {
        hand.validate()?;
        cfg.contact.validate()?;
        if !finite3(&cfg.gravity_P_m_per_s2) {
            return Err(PlantError::Config("gravity: not finite".into()));
        }
        let b = cfg.joint_damping_Nms_per_rad;
        if !(b.is_finite() && b >= 0.0) {
            return Err(PlantError::Config(
                "hand.joint_damping_Nms_per_rad: must be finite and >= 0".into(),
            ));
        }
        let a = cfg.joint_armature_kgm2;
        if !(a.is_finite() && a >= 0.0) {
            return Err(PlantError::Config(
                "hand.joint_armature_kgm2: must be finite and >= 0".into(),
            ));
        }
        for (k, e) in cfg.wrench.iter().enumerate() {
            let ok = match e {
                WrenchEvent::Step { t_s, w } => t_s.is_finite() && w.iter().all(|v| v.is_finite()),
                WrenchEvent::Ramp { t0_s, t1_s, w } => {
                    t0_s.is_finite()
                        && t1_s.is_finite()
                        && t1_s > t0_s
                        && w.iter().all(|v| v.is_finite())
                }
            };
            if !ok {
                return Err(PlantError::Config(format!(
                    "wrench[{k}]: times and wrench must be finite, ramps need t1_s > t0_s"
                )));
            }
        }
        match cfg.integrator {
            Integrator::Rk4Substeps(n) if !(1..=MAX_SUBSTEPS_PER_STEP).contains(&n) => {
                return Err(PlantError::Config(format!(
                    "integrator.substeps: must lie in 1..={MAX_SUBSTEPS_PER_STEP}"
                )));
            }
            Integrator::Rk4MaxSubstep(h) | Integrator::Ros2MaxSubstep(h)
                if !(h.is_finite() && h >= MIN_SUBSTEP_S) =>
            {
                return Err(PlantError::Config(format!(
                    "integrator.max_substep_s: must be finite and >= {MIN_SUBSTEP_S} s"
                )));
            }
            Integrator::Dp45 {
                rtol,
                atol,
                h_max_s,
                h_min_s,
            } if !(rtol.is_finite()
                && atol.is_finite()
                && h_max_s.is_finite()
                && rtol >= DP45_MIN_TOL.0
                && atol >= DP45_MIN_TOL.1
                && h_min_s >= MIN_SUBSTEP_S
                && h_min_s < h_max_s) =>
            {
                return Err(PlantError::Config(format!(
                    "integrator: dp45 needs rtol >= {}, atol >= {}, h_max_s > h_min_s >= {MIN_SUBSTEP_S} s (all finite)",
                    DP45_MIN_TOL.0, DP45_MIN_TOL.1
                )));
            }
            _ => {}
        }
        let t = cfg.tactile;
        if !(t.std_m.is_finite() && t.std_m >= 0.0 && finite3(&t.bias_F_m)) {
            return Err(PlantError::Config(
                "sensors: tactile_noise_std_m must be >= 0 and the bias finite".into(),
            ));
        }
        let n = hand.n_fingers();
        let m = hand.n_joints();
        if m != 3 * n {
            return Err(PlantError::Config("hand: need m = 3n joints".into()));
        }
        let hemi_F = (0..n).map(|i| hand.hemisphere_axis_F(i)).collect();
        Ok(Self {
            r_tip: hand.fingertip_radius(),
            hand,
            n,
            m,
            hemi_F,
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

    fn nx(&self) -> usize {
        2 * self.m + 13 + 3 * self.n
    }

    /// A state at time 0 with the given joint state and object state; anchors zero;
    /// reports computed. Validates lengths and finiteness.
    pub fn initial_state(
        &self,
        q: &[f64],
        qd: &[f64],
        object: ObjectState,
    ) -> Result<PlantState, PlantError> {
        let m = self.m;
        let mut st = PlantState {
            t_s: 0.0,
            q: vec![0.0; m],
            qd: vec![0.0; m],
            object,
            contacts: vec![ContactState::default(); self.n],
            reports: vec![ContactReport::default(); self.n],
            rng: self.cfg.tactile.seed,
            dp45_h_s: 1e-4,
        };
        self.check_vec("q", q)?;
        self.check_vec("qd", qd)?;
        st.q.copy_from_slice(q);
        st.qd.copy_from_slice(qd);
        Self::check_object(&object)?;
        self.refresh(&mut st, &mut self.workspace())?;
        Ok(st)
    }

    /// A workspace of the right sizes for this model.
    pub fn workspace(&self) -> PlantWorkspace {
        let nx = self.nx();
        PlantWorkspace {
            model_id: self.id,
            es: EvalScratch {
                hs: HandScratch::new(&self.hand),
                tau: vec![0.0; self.m],
                modes: vec![Mode::Open; self.n],
            },
            x: vec![0.0; nx],
            tmp: vec![0.0; nx],
            k: std::array::from_fn(|_| vec![0.0; nx]),
            y: vec![0.0; nx],
            reports: vec![ContactReport::default(); self.n],
            ros2: crate::rosenbrock::Ros2Scratch::new(self.n),
        }
    }

    /// Re-sizes a workspace that does not fit this model (a default one, or one of
    /// another model); allocation only then.
    fn ensure_workspace(&self, ws: &mut PlantWorkspace) {
        if !self.fits(ws) {
            *ws = self.workspace();
        }
    }

    /// Whether `ws` was made by this model (or a clone of it): its sizes and hand.
    fn fits(&self, ws: &PlantWorkspace) -> bool {
        ws.model_id == self.id
    }

    /// Checks that a state (e.g. a de-serialised one) fits this model: sizes of the
    /// joint, contact and report vectors, finite joint and object states.
    pub fn check_state(&self, st: &PlantState) -> Result<(), PlantError> {
        for (what, got) in [
            ("state.contacts", st.contacts.len()),
            ("state.reports", st.reports.len()),
        ] {
            if got != self.n {
                return Err(PlantError::Length {
                    what,
                    expected: self.n,
                    got,
                });
            }
        }
        self.check_vec("state.q", &st.q)?;
        self.check_vec("state.qd", &st.qd)?;
        Self::check_object(&st.object)?;
        if !st.t_s.is_finite() {
            return Err(PlantError::NonFinite("state.t_s".into()));
        }
        Ok(())
    }

    fn check_vec(&self, what: &'static str, v: &[f64]) -> Result<(), PlantError> {
        if v.len() != self.m {
            return Err(PlantError::Length {
                what,
                expected: self.m,
                got: v.len(),
            });
        }
        if let Some(j) = v.iter().position(|x| !x.is_finite()) {
            return Err(PlantError::NonFinite(format!("{what}[{j}]")));
        }
        Ok(())
    }

    fn check_object(o: &ObjectState) -> Result<(), PlantError> {
        let ok = finite3(&o.p_P_m)
            && finite3(&o.v_P_m_per_s)
            && finite3(&o.w_P_rad_per_s)
            && o.q_PO.coords.iter().all(|v| v.is_finite());
        if ok {
            Ok(())
        } else {
            Err(PlantError::NonFinite("object state".into()))
        }
    }

    /// The external wrench schedule w_e(t) (3) in P.
    pub fn wrench_at(&self, t: f64) -> Vector6<f64> {
        let mut w = Vector6::zeros();
        for e in &self.cfg.wrench {
            match *e {
                WrenchEvent::Step { t_s, w: we } => {
                    if t >= t_s {
                        w += we;
                    }
                }
                WrenchEvent::Ramp { t0_s, t1_s, w: we } => {
                    let s = ((t - t0_s) / (t1_s - t0_s)).clamp(0.0, 1.0);
                    w += we * s;
                }
            }
        }
        w
    }

    fn pack(&self, st: &PlantState, x: &mut [f64]) {
        let m = self.m;
        x[..m].copy_from_slice(&st.q);
        x[m..2 * m].copy_from_slice(&st.qd);
        let o = &st.object;
        let b = 2 * m;
        x[b..b + 3].copy_from_slice(o.p_P_m.as_slice());
        let qc = o.q_PO.quaternion();
        x[b + 3] = qc.w;
        x[b + 4] = qc.i;
        x[b + 5] = qc.j;
        x[b + 6] = qc.k;
        x[b + 7..b + 10].copy_from_slice(o.v_P_m_per_s.as_slice());
        x[b + 10..b + 13].copy_from_slice(o.w_P_rad_per_s.as_slice());
        for (i, c) in st.contacts.iter().enumerate() {
            x[b + 13 + 3 * i..b + 16 + 3 * i].copy_from_slice(c.anchor_O_m.as_slice());
        }
    }

    fn unpack(&self, x: &[f64], st: &mut PlantState) {
        let m = self.m;
        st.q.copy_from_slice(&x[..m]);
        st.qd.copy_from_slice(&x[m..2 * m]);
        let b = 2 * m;
        let o = &mut st.object;
        o.p_P_m = Vector3::from_column_slice(&x[b..b + 3]);
        o.q_PO =
            UnitQuaternion::new_normalize(Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]));
        o.v_P_m_per_s = Vector3::from_column_slice(&x[b + 7..b + 10]);
        o.w_P_rad_per_s = Vector3::from_column_slice(&x[b + 10..b + 13]);
        for (i, c) in st.contacts.iter_mut().enumerate() {
            c.anchor_O_m = Vector3::from_column_slice(&x[b + 13 + 3 * i..b + 16 + 3 * i]);
        }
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
        for i in 0..self.n {
            sc.es.modes[i] = st.contacts[i].mode;
        }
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
            for i in 0..self.n {
                st.contacts[i].mode = sc.es.modes[i];
            }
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
                    for i in 0..self.n {
                        state.contacts[i].mode = ws.es.modes[i];
                    }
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
