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
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3, Vector6};

use crate::PlantError;
use crate::bond::{self, Bond, ObjectFree};
use crate::contact::{ContactParams, ContactReport, Mode, contact_frame, required_friction};
use crate::hand::{self, HandKind, HandScratch};
use crate::object::{ObjectParams, ObjectState, proximity};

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

    /// Right-hand side of (2), (3) and the anchor ODE at time t for state x.
    ///
    /// With `decide`, the stick/slip modes are decided here (start of a substep): open
    /// contacts get their anchor reset, contacts whose trial force exceeds the cone are
    /// return-mapped (x is modified) and set to slip; otherwise modes are frozen.
    /// With `reports`, the per-contact reports are filled and `dx` is left partly
    /// unwritten (callers with reports never read it).
    #[allow(clippy::too_many_arguments)]
    fn eval(
        &self,
        t: f64,
        x: &mut [f64],
        w_extra: &Vector6<f64>,
        u: &[f64],
        es: &mut EvalScratch,
        dx: &mut [f64],
        decide: bool,
        mut reports: Option<&mut [ContactReport]>,
    ) -> Result<(), PlantError> {
        let EvalScratch { hs, tau, modes } = es;
        let m = self.m;
        let b = 2 * m;
        let cp = &self.cfg.contact;
        let obj = &self.cfg.object;
        let p_o = Vector3::new(x[b], x[b + 1], x[b + 2]);
        let quat =
            UnitQuaternion::new_normalize(Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]));
        let R = *quat.to_rotation_matrix().matrix();
        let v_o = Vector3::new(x[b + 7], x[b + 8], x[b + 9]);
        let w_o = Vector3::new(x[b + 10], x[b + 11], x[b + 12]);
        hand::kinematics(&self.hand, &x[..m], hs)?;

        let g_P = self.cfg.gravity_P_m_per_s2;
        let we = self.wrench_at(t) + w_extra;
        let mut F = g_P * obj.mass_kg + we.fixed_rows::<3>(0);
        let mut T = we.fixed_rows::<3>(3).into_owned();
        tau.copy_from_slice(u);

        let bonded = !cp.friction_enforced;
        // the contact geometry the ROS2 integrator linearises, at the substep start
        // (`crate::rosenbrock`)
        let linearize = decide && matches!(self.cfg.integrator, Integrator::Ros2MaxSubstep(_));
        let mut any_bond = false;
        for i in 0..self.n {
            let ai = b + 13 + 3 * i;
            let (X_PF, c) = hand::finger_frame(&self.hand, &x[..m], hs, i);
            let pr = proximity(&obj.shape, &p_o, &R, &c, self.r_tip);
            // A bonded contact, once made, stays: its "penetration" may go negative.
            let bond = bonded && (modes[i] != Mode::Open || pr.gap < 0.0);
            hs.bonds[i].on = false;
            if linearize {
                hs.lin[i].on = false;
            }
            let delta = if bond { -pr.gap } else { (-pr.gap).max(0.0) };
            if !bond && delta <= 0.0 {
                if linearize {
                    // an open contact's geometry too: it is linearised if it closes
                    // within the substep
                    let n = pr.n_P;
                    let p = c - n * self.r_tip;
                    let Jv = hand::point_jacobian(&self.hand, hs, i, &p);
                    let qd_i = Vector3::new(x[m + 3 * i], x[m + 3 * i + 1], x[m + 3 * i + 2]);
                    let v_rel = Jv * qd_i - (v_o + w_o.cross(&(p - p_o)));
                    hs.lin[i] = crate::rosenbrock::ContactLin {
                        on: true,
                        touching: false,
                        stick: true,
                        delta: -pr.gap,
                        v_n: n.dot(&v_rel),
                        n,
                        r: p - p_o,
                        Jv,
                    };
                }
                dx[ai..ai + 3].fill(0.0);
                if decide {
                    x[ai..ai + 3].fill(0.0);
                    modes[i] = Mode::Open;
                }
                if let Some(r) = reports.as_deref_mut() {
                    r[i] = ContactReport {
                        gap_m: pr.gap,
                        on_face: pr.on_face,
                        ..ContactReport::default()
                    };
                }
                continue;
            }
            let n = pr.n_P;
            let p = c - n * (self.r_tip - 0.5 * delta);
            let Jv = hand::point_jacobian(&self.hand, hs, i, &p);
            let qd_i = Vector3::new(x[m + 3 * i], x[m + 3 * i + 1], x[m + 3 * i + 2]);
            let v_f = Jv * qd_i;
            let v_rel = v_f - (v_o + w_o.cross(&(p - p_o)));
            let s_O = Vector3::new(x[ai], x[ai + 1], x[ai + 2]);
            if bond {
                if decide {
                    modes[i] = Mode::Stick;
                }
                if !any_bond {
                    // The contact-free accelerations of the hand (2), q̈_free, once per
                    // evaluation at the first bond: with bonded contacts every touching
                    // contact is a bond, so `tau` still holds u here. They also leave the
                    // Cholesky factor of each finger's M_h,i + aI in the workspace, which
                    // gives the bond rows (M_h,i + aI)⁻¹ J_v,iᵀ below without forming
                    // or inverting the block again.
                    hs.tau_free.copy_from_slice(tau);
                    let mut tau_free = std::mem::take(&mut hs.tau_free);
                    let mut qdd_free = std::mem::take(&mut hs.qdd_free);
                    let res = hand::joint_accelerations(
                        &self.hand,
                        &x[m..2 * m],
                        &g_P,
                        self.cfg.joint_damping_Nms_per_rad,
                        self.cfg.joint_armature_kgm2,
                        hs,
                        &mut tau_free,
                        &mut qdd_free,
                    );
                    hs.tau_free = tau_free;
                    hs.qdd_free = qdd_free;
                    res?;
                }
                let MinvJt = hand::finger_mass_solve(
                    &self.hand,
                    hs,
                    i,
                    self.cfg.joint_armature_kgm2,
                    &Jv.transpose(),
                )
                .ok_or(PlantError::Diverged("finger mass matrix singular"))?;
                // field by field in place (a whole `Bond` built and then moved into
                // the array is a memcpy of about 400 bytes): the values of
                // `Bond { on: true, p, .., ..Bond::default() }`, every field named (a new
                // one does not compile until it is set here)
                let Bond {
                    on: b_on,
                    p: b_p,
                    r: b_r,
                    Jv: b_jv,
                    MinvJt: b_minv,
                    A: b_a,
                    bias: b_bias,
                    a_free: b_free,
                    v_rel: b_v,
                    e: b_e,
                    f: b_f,
                    Ir: b_ir,
                    released: b_rel,
                } = &mut hs.bonds[i];
                *b_on = true;
                *b_p = p;
                *b_r = p - p_o;
                *b_jv = Jv;
                *b_a = Jv * MinvJt;
                *b_minv = MinvJt;
                *b_bias = Vector3::zeros();
                *b_free = Vector3::zeros();
                *b_v = v_rel;
                *b_e = R * s_O;
                *b_f = Vector3::zeros();
                *b_ir = Matrix3::zeros();
                *b_rel = false;
                // ė = v_rel (stored in O)
                let sd = R.transpose() * v_rel;
                dx[ai..ai + 3].copy_from_slice(sd.as_slice());
                any_bond = true;
                continue;
            }
            let vn = n.dot(&v_rel);
            let v_t = v_rel - n * vn;
            let f_n = cp.normal_force(delta, -vn);
            let mut s_P = R * s_O;
            s_P -= n * n.dot(&s_P);
            let mut f_t = s_P * cp.k_t + v_t * cp.d_t;
            let cap = cp.mu * f_n;
            if decide {
                let ft_norm = f_t.norm();
                if cp.friction_enforced && ft_norm > cap {
                    let f_cap = if ft_norm > 0.0 {
                        f_t * (cap / ft_norm)
                    } else {
                        f_t
                    };
                    s_P = (f_cap - v_t * cp.d_t) / cp.k_t;
                    let s_new = R.transpose() * s_P;
                    x[ai..ai + 3].copy_from_slice(s_new.as_slice());
                    f_t = f_cap;
                    modes[i] = Mode::Slip;
                } else {
                    modes[i] = Mode::Stick;
                }
            } else if modes[i] == Mode::Slip && cp.friction_enforced {
                let ft_norm = f_t.norm();
                if ft_norm > 0.0 {
                    f_t *= cap / ft_norm;
                }
            }
            if linearize {
                hs.lin[i] = crate::rosenbrock::ContactLin {
                    on: true,
                    touching: true,
                    stick: modes[i] == Mode::Stick,
                    delta,
                    v_n: vn,
                    n,
                    r: p - p_o,
                    Jv,
                };
            }
            let Fi = f_t - n * f_n;
            F += Fi;
            T += (p - p_o).cross(&Fi);
            let tq = Jv.transpose() * Fi;
            for k in 0..3 {
                tau[3 * i + k] -= tq[k];
            }
            let sd = R.transpose() * v_t;
            dx[ai..ai + 3].copy_from_slice(sd.as_slice());
            if let Some(r) = reports.as_deref_mut() {
                let slipping = modes[i] == Mode::Slip;
                r[i] = self.report(i, &X_PF, &R, &p_o, &p, &n, &Fi, delta, &pr, slipping);
                r[i].slip_speed_m_per_s = if slipping { v_t.norm() } else { 0.0 };
            }
        }

        if any_bond {
            // Contact-free accelerations of the hand (2) (computed at the first bond)
            // and the object (3), then the constraint forces of `crate::bond`.
            hand::bond_bias_accelerations(&self.hand, &x[m..2 * m], hs);
            let qdd_free = &hs.qdd_free;
            for (i, bd) in hs.bonds.iter_mut().enumerate() {
                if bd.on {
                    let qdd_i =
                        Vector3::new(qdd_free[3 * i], qdd_free[3 * i + 1], qdd_free[3 * i + 2]);
                    bd.a_free = bd.Jv * qdd_i + bd.bias;
                }
            }
            let free = if obj.fixed {
                None
            } else {
                let I_P: Matrix3<f64> = R * obj.inertia_O() * R.transpose();
                let I_P_inv = obj.inertia_inv_P(&R);
                Some(ObjectFree {
                    inv_mass: 1.0 / obj.mass_kg,
                    a: F / obj.mass_kg,
                    wd: I_P_inv * (T - w_o.cross(&(I_P * w_o))),
                    w: w_o,
                    I_P_inv,
                })
            };
            bond::solve(
                &mut hs.bonds,
                free.as_ref(),
                &mut hs.bond_k,
                &mut hs.bond_rhs,
            )?;
            for i in 0..self.n {
                let bd = &hs.bonds[i];
                if bd.released {
                    // A degenerate bond (`bond::solve`): released, no force; the
                    // contact is open from here (it bonds again when it touches anew).
                    let ai = b + 13 + 3 * i;
                    dx[ai..ai + 3].fill(0.0);
                    if decide {
                        x[ai..ai + 3].fill(0.0);
                        modes[i] = Mode::Open;
                    }
                    if let Some(r) = reports.as_deref_mut() {
                        let (_, c) = hand::finger_frame(&self.hand, &x[..m], hs, i);
                        let pr = proximity(&obj.shape, &p_o, &R, &c, self.r_tip);
                        r[i] = ContactReport {
                            gap_m: pr.gap,
                            on_face: pr.on_face,
                            ..ContactReport::default()
                        };
                    }
                    continue;
                }
                if !bd.on {
                    continue;
                }
                let Fi = bd.f;
                F += Fi;
                T += bd.r.cross(&Fi);
                let tq = bd.Jv.transpose() * Fi;
                for k in 0..3 {
                    tau[3 * i + k] -= tq[k];
                }
                if let Some(r) = reports.as_deref_mut() {
                    let (X_PF, c) = hand::finger_frame(&self.hand, &x[..m], hs, i);
                    let pr = proximity(&obj.shape, &p_o, &R, &c, self.r_tip);
                    r[i] =
                        self.report(i, &X_PF, &R, &p_o, &bd.p, &pr.n_P, &Fi, -pr.gap, &pr, false);
                }
            }
        }

        if reports.is_some() {
            // Report-only evaluation (end of a step, `refresh`): the derivative is never
            // read, so the dynamics are skipped; only their input checks are kept so that
            // the same errors surface.
            return hand::check_dynamics_inputs(&self.hand, &x[m..2 * m], tau);
        }

        // hand (2)
        let (head, rest) = dx.split_at_mut(m);
        head.copy_from_slice(&x[m..2 * m]);
        if any_bond {
            // every contact force is a bond force: q̈ = q̈_free − (M_h,i + aI)⁻¹ J_v,iᵀ f_i
            rest[..m].copy_from_slice(&hs.qdd_free);
            for (i, bd) in hs.bonds.iter().enumerate() {
                if bd.on {
                    let d = bd.MinvJt * bd.f;
                    for k in 0..3 {
                        rest[3 * i + k] -= d[k];
                    }
                }
            }
        } else {
            hand::joint_accelerations(
                &self.hand,
                &x[m..2 * m],
                &g_P,
                self.cfg.joint_damping_Nms_per_rad,
                self.cfg.joint_armature_kgm2,
                hs,
                tau,
                &mut rest[..m],
            )?;
        }

        // object (3): Newton–Euler, ω in P
        let o = &mut dx[b..b + 13];
        if obj.fixed {
            o.fill(0.0);
        } else {
            let a = F / obj.mass_kg;
            // I_P = R I_O Rᵀ with I_O diagonal and positive (validated): ω̇ = R I_O⁻¹ Rᵀ
            // (T − ω × I_P ω), two rotations instead of a general factorisation
            let I_O = obj.inertia_diag_kgm2;
            let w_O = R.transpose() * w_o;
            let h = R * I_O.component_mul(&w_O);
            let wd = R * (R.transpose() * (T - w_o.cross(&h))).component_div(&I_O);
            o[..3].copy_from_slice(v_o.as_slice());
            // q̇ = ½ (0, ω) ⊗ q  (ω in P, quaternion R_PO) on the raw stage quaternion
            let qr = Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]);
            let qd = Quaternion::new(0.0, w_o.x, w_o.y, w_o.z) * qr * 0.5;
            o[3] = qd.w;
            o[4] = qd.i;
            o[5] = qd.j;
            o[6] = qd.k;
            o[7..10].copy_from_slice(a.as_slice());
            o[10..13].copy_from_slice(wd.as_slice());
        }
        Ok(())
    }

    /// The report of one touching contact with force `Fi` (finger on object, P).
    #[allow(clippy::too_many_arguments)]
    fn report(
        &self,
        i: usize,
        X_PF: &nalgebra::Isometry3<f64>,
        R: &Matrix3<f64>,
        p_o: &Vector3<f64>,
        p: &Vector3<f64>,
        n: &Vector3<f64>,
        Fi: &Vector3<f64>,
        delta: f64,
        pr: &crate::object::Proximity,
        slipping: bool,
    ) -> ContactReport {
        let R_PC = contact_frame(&(-n), R);
        let f_C = R_PC.transpose() * Fi;
        let on_hemisphere = match self.hemi_F[i] {
            Some(a) => (X_PF.rotation * a).dot(&(-n)) >= 0.0,
            None => true,
        };
        ContactReport {
            active: true,
            f_C_N: f_C,
            f_P_N: *Fi,
            beta: required_friction(f_C.xy().norm(), f_C.z),
            slipping,
            slip_speed_m_per_s: 0.0,
            penetration_m: delta,
            gap_m: pr.gap,
            on_hemisphere,
            on_face: pr.on_face,
            p_c_P_m: *p,
            p_fc_F_m: X_PF.inverse_transform_point(&(*p).into()).coords,
            p_co_O_m: R.transpose() * (p - p_o),
            R_PC,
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

    // the state, its scratch, the output buffer and the step's four parameters: a
    // struct for them would be built and taken apart at the one call site
    #[allow(clippy::too_many_arguments)]
    fn integrate(
        &self,
        st: &PlantState,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        dp45_h: &mut f64,
        input: &PlantInput,
        dt: f64,
        refine: usize,
    ) -> Result<StepInfo, PlantError> {
        self.pack(st, x);
        let t0 = st.t_s;
        for i in 0..self.n {
            sc.es.modes[i] = st.contacts[i].mode;
        }
        let u = &input.u_Nm[..];
        let w = &input.w_extra_P;
        let nx = x.len();
        let b = 2 * self.m;
        let mut info = StepInfo::default();
        match self.cfg.integrator {
            Integrator::Rk4Substeps(_) | Integrator::Rk4MaxSubstep(_) => {
                let ns = match self.cfg.integrator {
                    Integrator::Rk4Substeps(n) => n,
                    Integrator::Rk4MaxSubstep(h) => {
                        ((dt / h) * (1.0 - 1e-12)).ceil().max(1.0) as usize
                    }
                    _ => unreachable!(),
                };
                let ns = ns.saturating_mul(refine).min(MAX_SUBSTEPS_PER_STEP.max(ns));
                let h = dt / ns as f64;
                for s in 0..ns {
                    let t = t0 + s as f64 * h;
                    let [k1, k2, k3, k4, ..] = &mut sc.k;
                    self.eval(t, x, w, u, &mut sc.es, k1, true, None)?;
                    axpy_to(&mut sc.tmp, x, 0.5 * h, k1);
                    self.eval(t + 0.5 * h, &mut sc.tmp, w, u, &mut sc.es, k2, false, None)?;
                    axpy_to(&mut sc.tmp, x, 0.5 * h, k2);
                    self.eval(t + 0.5 * h, &mut sc.tmp, w, u, &mut sc.es, k3, false, None)?;
                    axpy_to(&mut sc.tmp, x, h, k3);
                    self.eval(t + h, &mut sc.tmp, w, u, &mut sc.es, k4, false, None)?;
                    let h6 = h / 6.0;
                    for ((((xj, a), b2), c), d) in
                        x.iter_mut().zip(&*k1).zip(&*k2).zip(&*k3).zip(&*k4)
                    {
                        *xj += h6 * (a + 2.0 * b2 + 2.0 * c + d);
                    }
                    normalize_quat(&mut x[b + 3..b + 7]);
                }
                info.substeps = ns;
            }
            Integrator::Ros2MaxSubstep(hmax) => {
                // The explicit part of ROS2 (Heun's method where A is zero) amplifies
                // undamped oscillations, |1 + iy − y²/2| > 1: the gyroscopic terms of a
                // fast finger or a tumbling object (rates of order |q̇|, |ω_o|) get
                // substeps that turn them by at most ROS2_MAX_TURN_RAD.
                let rate = x[self.m..b]
                    .iter()
                    .chain(&x[b + 10..b + 13])
                    .fold(0.0f64, |a, v| a.max(v.abs()));
                let ns_rate = (dt * rate / ROS2_MAX_TURN_RAD).ceil();
                let ns_rate = if ns_rate.is_finite() {
                    ns_rate.min(MAX_SUBSTEPS_PER_STEP as f64)
                } else {
                    1.0
                };
                let ns = (((dt / hmax) * (1.0 - 1e-12)).ceil().max(ns_rate).max(1.0)) as usize;
                let ns = ns.saturating_mul(refine).min(MAX_SUBSTEPS_PER_STEP.max(ns));
                let h = dt / ns as f64;
                for s in 0..ns {
                    let t = t0 + s as f64 * h;
                    let [k1, k2, f, ..] = &mut sc.k;
                    // stage 1: modes decided (and anchors return-mapped) at x, the
                    // contacts linearised there, I − γhA factored
                    self.eval(t, x, w, u, &mut sc.es, f, true, None)?;
                    let setup = crate::rosenbrock::Setup {
                        hand: &self.hand,
                        hs: &sc.es.hs,
                        armature: self.cfg.joint_armature_kgm2,
                        object: &self.cfg.object,
                        contact: &self.cfg.contact,
                        b,
                    };
                    sc.ros2.factor(&setup, x, h)?;
                    sc.ros2.solve(&sc.es.hs.lin, self.m, f, k1);
                    // stage 2
                    axpy_to(&mut sc.tmp, x, h, k1);
                    self.eval(t + h, &mut sc.tmp, w, u, &mut sc.es, f, false, None)?;
                    for (fj, k1j) in f.iter_mut().zip(&*k1) {
                        *fj -= 2.0 * k1j;
                    }
                    sc.ros2.solve(&sc.es.hs.lin, self.m, f, k2);
                    let (h1, h2) = (1.5 * h, 0.5 * h);
                    for ((xj, a), c) in x.iter_mut().zip(&*k1).zip(&*k2) {
                        *xj += h1 * a + h2 * c;
                    }
                    normalize_quat(&mut x[b + 3..b + 7]);
                }
                info.substeps = ns;
            }
            Integrator::Dp45 {
                rtol,
                atol,
                h_max_s,
                h_min_s,
            } => {
                let t_end = t0 + dt;
                let mut t = t0;
                let mut h = dp45_h.clamp(h_min_s, h_max_s);
                while t_end - t > 1e-15 * t_end.abs().max(1.0) {
                    if info.substeps + info.rejected >= MAX_SUBSTEPS_PER_STEP {
                        return Err(PlantError::Diverged(
                            "dp45: more substeps in one step than MAX_SUBSTEPS_PER_STEP",
                        ));
                    }
                    let last = h >= t_end - t;
                    let hh = if last { t_end - t } else { h };
                    self.eval(t, x, w, u, &mut sc.es, &mut sc.k[0], true, None)?;
                    for s in 1..7 {
                        for j in 0..nx {
                            let mut acc = x[j];
                            for (l, a) in DP_A[s].iter().enumerate().take(s) {
                                if *a != 0.0 {
                                    acc += hh * a * sc.k[l][j];
                                }
                            }
                            sc.tmp[j] = acc;
                        }
                        let (ks, kr) = sc.k.split_at_mut(s);
                        let _ = ks;
                        self.eval(
                            t + DP_C[s] * hh,
                            &mut sc.tmp,
                            w,
                            u,
                            &mut sc.es,
                            &mut kr[0],
                            false,
                            None,
                        )?;
                    }
                    // 5th-order solution is the stage-7 argument (FSAL): tmp
                    let mut err2 = 0.0;
                    for j in 0..nx {
                        let mut e = 0.0;
                        for l in 0..7 {
                            e += DP_E[l] * sc.k[l][j];
                        }
                        e *= hh;
                        let sc_j = atol + rtol * x[j].abs().max(sc.tmp[j].abs());
                        err2 += (e / sc_j) * (e / sc_j);
                    }
                    let err = (err2 / nx as f64).sqrt();
                    if err <= 1.0 && err.is_finite() {
                        x.copy_from_slice(&sc.tmp);
                        normalize_quat(&mut x[b + 3..b + 7]);
                        t = if last { t_end } else { t + hh };
                        info.substeps += 1;
                        let fac = if err > 0.0 { 0.9 * err.powf(-0.2) } else { 5.0 };
                        if !last {
                            h = (hh * fac.clamp(0.2, 5.0)).clamp(h_min_s, h_max_s);
                        }
                    } else {
                        info.rejected += 1;
                        let fac = if err.is_finite() {
                            (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
                        } else {
                            0.1
                        };
                        h = hh * fac;
                        if h < h_min_s {
                            return Err(PlantError::Diverged("dp45 step size below h_min_s"));
                        }
                    }
                }
                *dp45_h = h;
            }
        }
        // end of step: decide modes (return map) and report at t0 + dt
        self.eval(
            t0 + dt,
            x,
            w,
            u,
            &mut sc.es,
            &mut sc.k[0],
            true,
            Some(&mut sc.reports),
        )?;
        Ok(info)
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

/// `out = x + a k` (RK4 stage arguments), bounds-check free.
#[inline]
fn axpy_to(out: &mut [f64], x: &[f64], a: f64, k: &[f64]) {
    for ((o, xj), kj) in out.iter_mut().zip(x).zip(k) {
        *o = xj + a * kj;
    }
}

fn normalize_quat(q: &mut [f64]) {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    for v in q.iter_mut() {
        *v /= n;
    }
}

// Dormand–Prince 5(4) tableau.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
// b5 − b4
const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];
