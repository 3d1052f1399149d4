#![deny(clippy::unwrap_used)]
//! `BlindGraspController`: the blind-grasping control law of the `blind-grasp`
//! crate as an FMI 3.0 Co-Simulation FMU with clocks (the public interface is
//! `fmu/INTERFACE.md`).
//!
//! This crate is the FMU's model library (no C symbols): the model type, its
//! variable table, the modelDescription (FMI 3.0 and 2.0) and the documentation
//! page. The binaries are the thin cdylib crates `blind-grasp-controller-fmu`
//! (`fmi3*`, `libBlindGraspController.so`) and `blind-grasp-controller-fmi2`.
//!
//! # Clocks, ticks and commits
//!
//! - `joints_clock` (periodic, `fixed`, interval = `sample_period`): at each tick
//!   the law runs once on `q`, `n_g` and the contact sample. The tick is computed
//!   at the first evaluation while the clock is active (the layer evaluates
//!   before a `fmi3Get*` of `tau`, or before `fmi3UpdateDiscreteStates`) into a
//!   *pending* output; every output (clocked `tau`, `tau_hold`, diagnostics) shows
//!   the pending values while the clock is active. The pending tick is committed
//!   exactly once, in `fmi3UpdateDiscreteStates` (or, if an importer skips that, at
//!   the next `fmi3DoStep`, with a warning).
//! - If clocked inputs change after the tick was computed (within the same Event
//!   Mode), the tick is recomputed from the committed state (a copy of the
//!   committed [`blind_grasp::ControllerState`]; nothing is replayed), then the
//!   tick runs on the new inputs.
//! - `contacts_clock` (triggered): `p_fc` and `contact_valid` are latched in
//!   `fmi3UpdateDiscreteStates` and used by every later control tick. A contacts
//!   tick in the same Event Mode as a joints tick is used by that joints tick
//!   (`contact_sample_age` = 0). Before the first contacts tick the latched sample
//!   is "no contact" (status 22).
//!
//! # FMU state
//!
//! The model state is [`ControllerFmuState`], plain data of constant size: the
//! parameters the controller was built from, the committed
//! [`blind_grasp::ControllerState`] (PID sum and previous error, reference, last
//! torques, safe-output counter, QP warm start), the latched contact sample, the
//! held outputs, the tick count, the log-episode counters and the pending tick
//! (its inputs, outputs and the law state after it). The layer copies, serialises
//! and restores it; restoring into an instance built from other parameters
//! rebuilds the controller first. No tick history is kept.

pub mod status;

use blind_grasp::{
    Controller, ControllerParams, CostKind, FrictionModel, InputError, IntegralStop, LawKind,
    ParamError, TickOutput, TorqueLimits,
};
use fmi_layer::model_description as md;
use fmi_layer::table::Start;
use fmi_layer::{
    ClockSpec, Context, DiscreteStatesUpdate, FmuDescription, FmuModel, InstantiateContext,
    ModelError, StepResult, Values, Variable,
};
use hand_model::{HandConfig, HandModel, HandSensors};
use nalgebra::{DVector, Vector3, Vector6};

use serde::{Deserialize, Serialize};

use blind_grasp::ControllerState;

/// Number of contacts (fingers) the FMU is built for.
pub const N: usize = 3;
/// Number of joints the FMU is built for.
pub const M: usize = 9;
/// Torque bounds with |value| ≥ this are "no limit" (±∞ for the law).
pub const NO_LIMIT: f64 = 1e10;
/// The smallest `sample_period` [s] (the XML `min`): 100 kHz, 300 times the
/// Allegro hand's 333 Hz CAN cycle.
/// A smaller period makes every step of an importer run billions of ticks
/// (1e-12 s: 3·10¹⁰ ticks for the 0.03 s of ten default steps).
pub const MIN_SAMPLE_PERIOD: f64 = 1e-5;

/// Value references (`fmu/INTERFACE.md`).
pub mod vr {
    pub const JOINTS_CLOCK: u32 = 1001;
    pub const CONTACTS_CLOCK: u32 = 1002;
    pub const Q: u32 = 2001;
    pub const N_G: u32 = 2002;
    pub const P_FC: u32 = 2003;
    pub const CONTACT_VALID: u32 = 2004;
    pub const REFERENCE: u32 = 2005;
    pub const TAU: u32 = 3001;
    pub const TAU_HOLD: u32 = 3002;
    pub const TASK_STATE: u32 = 3003;
    pub const TASK_ERROR: u32 = 3004;
    pub const PLANNED_CONTACT_FORCES: u32 = 3005;
    pub const SOLVER_STATUS: u32 = 3006;
    pub const TICK_COUNT: u32 = 3007;
    pub const CONTACT_SAMPLE_AGE: u32 = 3008;
    pub const LAW: u32 = 4001;
    pub const SAMPLE_PERIOD: u32 = 4002;
    pub const KP: u32 = 4003;
    pub const KI: u32 = 4004;
    pub const KD: u32 = 4005;
    pub const KF: u32 = 4006;
    pub const MU_HAT: u32 = 4007;
    pub const ROLLING_ANGLE: u32 = 4008;
    pub const EPSILON: u32 = 4009;
    pub const TAU_MIN: u32 = 4010;
    pub const TAU_MAX: u32 = 4011;
    pub const FRICTION_CONE: u32 = 4012;
    pub const COST: u32 = 4013;
    pub const ERROR_BOUND_POSITION: u32 = 4014;
    pub const ERROR_BOUND_ORIENTATION: u32 = 4015;
    pub const HOLD_INITIAL_POSE: u32 = 4016;
    pub const LENGTH_SCALE: u32 = 4017;
    pub const GRAVITY: u32 = 4018;
    pub const MASS_SCALE: u32 = 4019;
    pub const JOINT_LIMIT_TOLERANCE: u32 = 4020;
    pub const TANGENT_ROTATION: u32 = 4021;
}

/// Items of the `Law` enumeration.
pub mod law {
    pub const CONVENTIONAL_CENTROID: i64 = 0;
    pub const CONVENTIONAL_GFO: i64 = 1;
    pub const PROPOSED: i64 = 2;
}

/// Items of the `FrictionCone` enumeration.
pub mod friction_cone {
    pub const PYRAMID: i64 = 0;
    pub const EXACT: i64 = 1;
}

/// Items of the `Cost` enumeration.
pub mod cost {
    pub const TORQUE: i64 = 0;
    pub const INTERNAL_FORCE: i64 = 1;
}

/// Length of one tick's input record: q, n_g, p_fc, contact_valid, reference.
const REC: usize = M + 3 + 3 * N + N + 6;
const R_Q: usize = 0;
const R_NG: usize = M;
const R_PFC: usize = M + 3;
const R_VALID: usize = M + 3 + 3 * N;
const R_REF: usize = M + 3 + 4 * N;

/// The FMU's parameters as set (defaults: the paper's Table I, law 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RawParams {
    pub law: i64,
    pub sample_period: f64,
    pub kp: [f64; 6],
    pub ki: [f64; 6],
    pub kd: [f64; 6],
    pub kf: f64,
    pub mu_hat: f64,
    pub rolling_angle: f64,
    pub epsilon: f64,
    pub tau_min: [f64; M],
    pub tau_max: [f64; M],
    pub friction_cone: i64,
    pub cost: i64,
    pub error_bound_position: f64,
    pub error_bound_orientation: f64,
    pub hold_initial_pose: bool,
    pub length_scale: f64,
    pub mass_scale: f64,
    pub gravity: f64,
    /// Joint-range check tolerance [rad]; < 0 turns the check off.
    pub joint_limit_tolerance: f64,
    /// Rotation of the contact frames' tangent axes about the normal [rad].
    pub tangent_rotation: f64,
    /// The `reference` input at `fmi3ExitInitializationMode`.
    pub reference: [f64; 6],
}

impl Default for RawParams {
    fn default() -> Self {
        let t = ControllerParams::table_i(LawKind::Proposed);
        RawParams {
            law: law::PROPOSED,
            sample_period: t.ts,
            kp: t.kp,
            ki: t.ki,
            kd: t.kd,
            kf: t.kf,
            mu_hat: t.mu_hat,
            rolling_angle: t.alpha_rad,
            epsilon: t.epsilon,
            tau_min: [-NO_LIMIT; M],
            tau_max: [NO_LIMIT; M],
            friction_cone: friction_cone::PYRAMID,
            cost: cost::TORQUE,
            error_bound_position: 0.0,
            error_bound_orientation: 0.0,
            hold_initial_pose: true,
            length_scale: 10.0,
            mass_scale: 10.0,
            gravity: t.gravity,
            joint_limit_tolerance: t.joint_limit_tol,
            tangent_rotation: t.tangent_rule.rotation_rad,
            reference: [0.0; 6],
        }
    }
}

fn arr<const K: usize>(s: &[f64]) -> Result<[f64; K], ModelError> {
    s.try_into()
        .map_err(|_| ModelError::new(format!("expected {K} values, got {}", s.len())))
}

/// The FMU parameter that a `blind-grasp` parameter field comes from.
fn fmu_parameter_of(field: &str) -> &str {
    match field {
        "kp" => "Kp",
        "ki" => "Ki",
        "kd" => "Kd",
        "kf" => "Kf",
        "alpha_rad" | "mu_tilde" => "rolling_angle",
        "ts" => "sample_period",
        "integral_stop" => "error_bound_position/error_bound_orientation",
        "torque_limits" => "tau_min/tau_max",
        "torque_limits.min" => "tau_min",
        "torque_limits.max" => "tau_max",
        "fingertip_radius" => "length_scale",
        "tangent_rule.rotation_rad" => "tangent_rotation",
        other => other,
    }
}

fn param_error(e: ParamError) -> ModelError {
    match e {
        ParamError::Invalid { field, reason } => ModelError::new(format!(
            "invalid parameter `{}`: {reason} (blind-grasp field `{field}`)",
            fmu_parameter_of(field)
        )),
        other => ModelError::new(format!("controller setup: {other}")),
    }
}

impl RawParams {
    /// Reads the parameters (and the `reference` input) from the variables.
    pub fn from_values(v: &Values) -> Result<RawParams, ModelError> {
        Ok(RawParams {
            law: v.i64(vr::LAW)?,
            sample_period: v.f64(vr::SAMPLE_PERIOD)?,
            kp: arr(v.f64s(vr::KP)?)?,
            ki: arr(v.f64s(vr::KI)?)?,
            kd: arr(v.f64s(vr::KD)?)?,
            kf: v.f64(vr::KF)?,
            mu_hat: v.f64(vr::MU_HAT)?,
            rolling_angle: v.f64(vr::ROLLING_ANGLE)?,
            epsilon: v.f64(vr::EPSILON)?,
            tau_min: arr(v.f64s(vr::TAU_MIN)?)?,
            tau_max: arr(v.f64s(vr::TAU_MAX)?)?,
            friction_cone: v.i64(vr::FRICTION_CONE)?,
            cost: v.i64(vr::COST)?,
            error_bound_position: v.f64(vr::ERROR_BOUND_POSITION)?,
            error_bound_orientation: v.f64(vr::ERROR_BOUND_ORIENTATION)?,
            hold_initial_pose: v.bool(vr::HOLD_INITIAL_POSE)?,
            length_scale: v.f64(vr::LENGTH_SCALE)?,
            mass_scale: v.f64(vr::MASS_SCALE)?,
            gravity: v.f64(vr::GRAVITY)?,
            joint_limit_tolerance: v.f64(vr::JOINT_LIMIT_TOLERANCE)?,
            tangent_rotation: v.f64(vr::TANGENT_ROTATION)?,
            reference: arr(v.f64s(vr::REFERENCE)?)?,
        })
    }

    /// The `blind-grasp` parameters and the controller's hand model; errors name
    /// the FMU parameter.
    pub fn to_setup(&self) -> Result<(ControllerParams, HandModel), ModelError> {
        let law = match self.law {
            law::CONVENTIONAL_CENTROID => LawKind::ConventionalCentroid,
            law::CONVENTIONAL_GFO => LawKind::ConventionalGfo,
            law::PROPOSED => LawKind::Proposed,
            x => {
                return Err(ModelError::new(format!(
                    "invalid parameter `law` = {x}: 0 conventional_centroid, 1 conventional_gfo or 2 proposed"
                )));
            }
        };
        let ts = self.sample_period;
        if !(ts.is_finite() && ts >= MIN_SAMPLE_PERIOD) {
            return Err(ModelError::new(format!(
                "invalid parameter `sample_period` = {ts}: must be finite and >= {MIN_SAMPLE_PERIOD} s"
            )));
        }
        let mut p = ControllerParams::table_i(law);
        p.ts = ts;
        p.kp = self.kp;
        p.ki = self.ki;
        p.kd = self.kd;
        p.kf = self.kf;
        p.mu_hat = self.mu_hat;
        p.alpha_rad = self.rolling_angle;
        p.epsilon = self.epsilon;
        p.friction_model = match self.friction_cone {
            friction_cone::PYRAMID => FrictionModel::Pyramid,
            friction_cone::EXACT => FrictionModel::SecondOrderCone,
            x => {
                return Err(ModelError::new(format!(
                    "invalid parameter `friction_cone` = {x}: 0 pyramid or 1 exact"
                )));
            }
        };
        p.cost = match self.cost {
            cost::TORQUE => CostKind::MinTorque,
            cost::INTERNAL_FORCE => CostKind::MinForce,
            x => {
                return Err(ModelError::new(format!(
                    "invalid parameter `cost` = {x}: 0 torque or 1 internal_force"
                )));
            }
        };
        let (vp, vo) = (self.error_bound_position, self.error_bound_orientation);
        if !(vp.is_finite() && vp >= 0.0) {
            return Err(ModelError::new(format!(
                "invalid parameter `error_bound_position` = {vp}: must be finite and >= 0"
            )));
        }
        if !(vo.is_finite() && vo >= 0.0) {
            return Err(ModelError::new(format!(
                "invalid parameter `error_bound_orientation` = {vo}: must be finite and >= 0"
            )));
        }
        p.integral_stop = (vp > 0.0 || vo > 0.0).then_some(IntegralStop { v_p: vp, v_o: vo });
        let lo: Vec<f64> = self
            .tau_min
            .iter()
            .map(|&x| if x <= -NO_LIMIT { f64::NEG_INFINITY } else { x })
            .collect();
        let hi: Vec<f64> = self
            .tau_max
            .iter()
            .map(|&x| if x >= NO_LIMIT { f64::INFINITY } else { x })
            .collect();
        for j in 0..M {
            if lo[j].is_nan() || hi[j].is_nan() || lo[j] >= hi[j] {
                return Err(ModelError::new(format!(
                    "invalid parameter `tau_min`/`tau_max` at joint {j}: need tau_min < tau_max, got {} and {}",
                    self.tau_min[j], self.tau_max[j]
                )));
            }
        }
        p.torque_limits =
            if lo.iter().all(|x| x.is_infinite()) && hi.iter().all(|x| x.is_infinite()) {
                TorqueLimits::Unbounded
            } else {
                TorqueLimits::PerJoint { min: lo, max: hi }
            };
        p.gravity = self.gravity;
        let jt = self.joint_limit_tolerance;
        if jt.is_nan() {
            return Err(ModelError::new(
                "invalid parameter `joint_limit_tolerance` = NaN: give a tolerance in rad, or < 0 for no check".to_owned(),
            ));
        }
        p.joint_limit_tol = if jt < 0.0 { f64::INFINITY } else { jt };
        p.reference = (!self.hold_initial_pose).then_some(self.reference);
        p.tangent_rule.rotation_rad = self.tangent_rotation;
        p.validate().map_err(param_error)?;
        // `HandConfig::validate` (inside `HandModel::allegro`) checks both scales
        // (finite, > 0); its message names the parameter.
        let mut cfg = HandConfig::paper_default(self.length_scale);
        cfg.mass_scale = self.mass_scale;
        let hand = HandModel::allegro(&cfg).map_err(|e| {
            ModelError::new(format!(
                "invalid parameter `length_scale`/`mass_scale`: {e}"
            ))
        })?;
        if hand.n_fingers() != N || hand.n_joints() != M {
            return Err(ModelError::new(format!(
                "hand model has n = {}, m = {}; this FMU is built for n = {N}, m = {M}",
                hand.n_fingers(),
                hand.n_joints()
            )));
        }
        Ok((p, hand))
    }
}

/// The outputs of one control tick (what `tau`, `tau_hold` and the diagnostics
/// show).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub tau: [f64; M],
    pub task_state: [f64; 6],
    pub task_error: [f64; 6],
    pub planned_contact_forces: [f64; 3 * N],
    pub solver_status: i32,
    pub contact_sample_age: f64,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            tau: [0.0; M],
            task_state: [0.0; 6],
            task_error: [0.0; 6],
            planned_contact_forces: [0.0; 3 * N],
            solver_status: status::NO_TICK,
            contact_sample_age: -1.0,
        }
    }
}

impl Outputs {
    /// From a tick's output; any non-finite value makes tau and the diagnostics zero
    /// with status [`status::NON_FINITE_OUTPUT`]. A tick that rejected its inputs
    /// computes no task frame: `task_state` and `task_error` keep the committed
    /// outputs `held` (part of the FMU state), not the law's scratch of whatever tick
    /// it last computed (which an FMU-state restore does not carry).
    fn of(out: &TickOutput, age: f64, held: &Outputs) -> Outputs {
        let mut o = Outputs {
            solver_status: status::code_of(&out.status),
            contact_sample_age: age,
            ..Outputs::default()
        };
        let rejected = matches!(out.status, blind_grasp::TickStatus::InvalidInput(_));
        let (x, e) = if rejected {
            (held.task_state, held.task_error)
        } else {
            let mut x = [0.0; 6];
            let mut e = [0.0; 6];
            x.copy_from_slice(out.x.as_slice());
            e.copy_from_slice(out.e.as_slice());
            (x, e)
        };
        let finite = out.u.len() == M
            && out.z.len() == 3 * N
            && out
                .u
                .iter()
                .chain(x.iter())
                .chain(e.iter())
                .chain(out.z.iter())
                .all(|v| v.is_finite());
        if finite {
            o.tau.copy_from_slice(out.u.as_slice());
            o.task_state = x;
            o.task_error = e;
            o.planned_contact_forces.copy_from_slice(out.z.as_slice());
        } else {
            o.solver_status = status::NON_FINITE_OUTPUT;
        }
        o
    }
}

/// The clocked inputs of one control tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickInputs {
    pub q: [f64; M],
    pub n_g: [f64; 3],
    /// The contact sample of a `contacts_clock` tick at the same instant; `None` =
    /// use the latched sample.
    pub contacts: Option<([f64; 3 * N], [bool; N])>,
    /// The `reference` input (used when `hold_initial_pose` is false).
    pub reference: [f64; 6],
}

/// A computed, not yet committed control tick.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pending {
    /// The tick's time [s].
    pub time: f64,
    /// Its inputs: q, n_g, p_fc, contact_valid, reference.
    pub record: [f64; REC],
    /// Its outputs.
    pub out: Outputs,
    /// The law state after the tick (becomes the committed state).
    pub law: ControllerState,
}

/// The controller FMU's model state (the [`FmuModel::State`]): plain data, constant
/// size, no history (see the crate docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerFmuState {
    /// The parameters the controller was built from (`None` before
    /// `fmi3ExitInitializationMode`).
    pub raw: Option<RawParams>,
    /// The committed law state (`Some` iff `raw` is).
    pub law: Option<ControllerState>,
    pub latched_p_fc: [f64; 3 * N],
    pub latched_valid: [bool; N],
    /// Time of the latched contact sample [s].
    pub latch_time: Option<f64>,
    /// The committed outputs.
    pub held: Outputs,
    pub tick_count: u64,
    pub pending: Option<Pending>,
    /// Status of the current logged episode (SOLVED when none).
    pub episode: i32,
    pub episode_start: u64,
}

impl Default for ControllerFmuState {
    fn default() -> Self {
        ControllerFmuState {
            raw: None,
            law: None,
            latched_p_fc: [0.0; 3 * N],
            latched_valid: [false; N],
            latch_time: None,
            held: Outputs::default(),
            tick_count: 0,
            pending: None,
            episode: status::SOLVED,
            episode_start: 0,
        }
    }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// One tick of the law on a record, advancing the law state `st`.
fn apply<'a>(
    ctl: &'a mut Controller,
    st: &mut ControllerState,
    sensors: &mut HandSensors,
    hold_initial_pose: bool,
    rec: &[f64],
) -> &'a TickOutput {
    sensors.q.as_mut_slice().copy_from_slice(&rec[R_Q..R_Q + M]);
    sensors.n_g_P = Vector3::new(rec[R_NG], rec[R_NG + 1], rec[R_NG + 2]);
    for i in 0..N {
        let k = R_PFC + 3 * i;
        sensors.p_fc_F[i] = Vector3::new(rec[k], rec[k + 1], rec[k + 2]);
        sensors.contact_valid[i] = rec[R_VALID + i] != 0.0;
    }
    if !hold_initial_pose {
        let r = Vector6::from_column_slice(&rec[R_REF..R_REF + 6]);
        if st.set_reference(r).is_err() {
            return ctl.reject_with(st, InputError::NonFinite("reference"));
        }
    }
    ctl.tick_with(st, sensors)
}

/// What the adapter wants logged after a commit.
#[derive(Debug, Clone, PartialEq)]
pub enum Note {
    /// A bad-status episode starts (a warning).
    Warning(String),
    /// The status is back to solved (an event message).
    Event(String),
}

/// The controller model behind the FMU. Its methods without `Context` are the
/// adapter's logic, usable without the FMI layer (tests).
pub struct BlindGraspController {
    st: ControllerFmuState,
    /// The law built from `st.raw` (constant) with its scratch.
    ctl: Option<Controller>,
    sensors: HandSensors,
    /// A pending-tick buffer kept across ticks (no allocation per tick).
    spare: Option<Pending>,
}

impl std::fmt::Debug for BlindGraspController {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BlindGraspController")
            .field("tick_count", &self.st.tick_count)
            .field("held", &self.st.held)
            .finish_non_exhaustive()
    }
}

impl Default for BlindGraspController {
    fn default() -> Self {
        Self::new()
    }
}

impl BlindGraspController {
    /// A model before `fmi3ExitInitializationMode` (no controller yet).
    pub fn new() -> Self {
        BlindGraspController {
            st: ControllerFmuState::default(),
            ctl: None,
            sensors: HandSensors {
                q: DVector::zeros(M),
                qd: DVector::zeros(M),
                p_fc_F: vec![Vector3::zeros(); N],
                contact_valid: vec![false; N],
                n_g_P: Vector3::zeros(),
            },
            spare: None,
        }
    }

    /// Validates the parameters and builds the controller
    /// (`fmi3ExitInitializationMode`); errors name the parameter.
    pub fn configure(&mut self, raw: &RawParams) -> Result<(), ModelError> {
        let (params, hand) = raw.to_setup()?;
        let ctl = Controller::new(hand, params).map_err(param_error)?;
        self.st.law = Some(ctl.initial_state());
        self.st.raw = Some(raw.clone());
        self.st.pending = None;
        self.ctl = Some(ctl);
        Ok(())
    }

    /// The committed (held) outputs.
    pub fn held(&self) -> &Outputs {
        &self.st.held
    }

    /// Committed control ticks.
    pub fn tick_count(&self) -> u64 {
        self.st.tick_count
    }

    /// The model state (what the FMU state holds besides the variables).
    pub fn state(&self) -> &ControllerFmuState {
        &self.st
    }

    /// Restores a model state: checks everything it says first (the parameters
    /// as `fmi3ExitInitializationMode` would, the law states against the law,
    /// outputs finite with a known status, counters in order, finite times),
    /// then rebuilds the controller if the state's parameters differ from the
    /// current ones. A refused state changes nothing; the error names the field.
    pub fn restore(&mut self, s: &ControllerFmuState) -> Result<(), ModelError> {
        Self::check_state(s)?;
        match &s.raw {
            Some(raw) => {
                if self.ctl.is_none() || self.st.raw.as_ref() != Some(raw) {
                    let (params, hand) = raw.to_setup()?;
                    let ctl = Controller::new(hand, params).map_err(param_error)?;
                    self.ctl = Some(ctl);
                }
            }
            None => self.ctl = None,
        }
        self.st.clone_from(s);
        Ok(())
    }

    /// The content checks of [`Self::restore`] (no side effect).
    fn check_state(s: &ControllerFmuState) -> Result<(), ModelError> {
        let bad =
            |field: &str, why: String| Err(ModelError::new(format!("FMU state: `{field}` {why}")));
        match &s.raw {
            Some(raw) => {
                raw.to_setup()?;
                let law_bad = |e: ParamError| ModelError::new(format!("FMU state: {e}"));
                let Some(law) = &s.law else {
                    return Err(ModelError::new(
                        "FMU state: parameters without a controller state",
                    ));
                };
                law.validate(M).map_err(law_bad)?;
                if let Some(p) = &s.pending {
                    p.law.validate(M).map_err(law_bad)?;
                }
            }
            None => {
                if s.law.is_some() || s.pending.is_some() {
                    return Err(ModelError::new(
                        "FMU state: a controller state without parameters",
                    ));
                }
            }
        }
        let check_out = |field: &str, o: &Outputs| -> Result<(), ModelError> {
            let finite = o
                .tau
                .iter()
                .chain(&o.task_state)
                .chain(&o.task_error)
                .chain(&o.planned_contact_forces)
                .all(|x| x.is_finite());
            if !finite {
                return bad(field, "holds a non-finite output".into());
            }
            if !status::CODES.iter().any(|(c, _)| *c == o.solver_status) {
                return bad(
                    field,
                    format!("has an unknown solver_status {}", o.solver_status),
                );
            }
            let age = o.contact_sample_age;
            if !(age.is_finite() && age >= -1.0) {
                return bad(
                    field,
                    format!("has a contact_sample_age {age} (finite, >= -1)"),
                );
            }
            Ok(())
        };
        check_out("held", &s.held)?;
        if let Some(p) = &s.pending {
            check_out("pending.out", &p.out)?;
            if !p.time.is_finite() {
                return bad("pending.time", format!("= {} is not finite", p.time));
            }
        }
        if !status::CODES.iter().any(|(c, _)| *c == s.episode) {
            return bad(
                "episode",
                format!("= {} is not a solver_status code", s.episode),
            );
        }
        if s.episode_start > s.tick_count {
            return bad(
                "episode_start",
                format!("= {} is after tick_count {}", s.episode_start, s.tick_count),
            );
        }
        if let Some(t) = s.latch_time
            && !t.is_finite()
        {
            return bad("latch_time", format!("= {t} is not finite"));
        }
        if s.raw.is_none() && s.tick_count != 0 {
            return bad(
                "tick_count",
                format!("= {} before the controller was configured", s.tick_count),
            );
        }
        Ok(())
    }

    /// The pending (computed, not yet committed) tick's outputs.
    pub fn pending(&self) -> Option<&Outputs> {
        self.st.pending.as_ref().map(|p| &p.out)
    }

    fn record_of(&self, inp: &TickInputs) -> [f64; REC] {
        let mut rec = [0.0; REC];
        rec[R_Q..R_Q + M].copy_from_slice(&inp.q);
        rec[R_NG..R_NG + 3].copy_from_slice(&inp.n_g);
        let (p, valid) = inp
            .contacts
            .unwrap_or((self.st.latched_p_fc, self.st.latched_valid));
        rec[R_PFC..R_PFC + 3 * N].copy_from_slice(&p);
        for i in 0..N {
            rec[R_VALID + i] = if valid[i] { 1.0 } else { 0.0 };
        }
        rec[R_REF..R_REF + 6].copy_from_slice(&inp.reference);
        rec
    }

    /// Computes the control tick at `time` into the pending output (once per tick;
    /// again, from the committed state, if the inputs differ from the pending
    /// tick's). Never changes the committed state.
    pub fn control_tick(&mut self, time: f64, inp: &TickInputs) -> Result<&Outputs, ModelError> {
        if self.ctl.is_none() {
            return Err(ModelError::new(
                "control tick before fmi3ExitInitializationMode",
            ));
        }
        let rec = self.record_of(inp);
        let age = if inp.contacts.is_some() {
            0.0
        } else {
            self.st.latch_time.map_or(-1.0, |t| time - t)
        };
        match &self.st.pending {
            Some(p) if p.time.to_bits() == time.to_bits() && same_bits(&p.record, &rec) => {}
            Some(p) => {
                if p.time.to_bits() == time.to_bits() {
                    // inputs changed within the tick: recompute from the committed state
                    self.spare = self.st.pending.take();
                } else {
                    // a pending tick of an earlier instant was never committed
                    return Err(ModelError::new(format!(
                        "the control tick at t = {} was not committed before the tick at t = {time}",
                        p.time
                    )));
                }
                self.compute(time, rec, age)?;
            }
            None => self.compute(time, rec, age)?,
        }
        match &self.st.pending {
            Some(p) => Ok(&p.out),
            None => Err(ModelError::new("no pending tick")),
        }
    }

    fn compute(&mut self, time: f64, rec: [f64; REC], age: f64) -> Result<(), ModelError> {
        let hold = self.st.raw.as_ref().is_none_or(|r| r.hold_initial_pose);
        let (Some(ctl), Some(committed)) = (self.ctl.as_mut(), self.st.law.as_ref()) else {
            return Err(ModelError::new("the controller is not configured"));
        };
        let mut p = match self.spare.take() {
            Some(mut p) => {
                p.law.clone_from(committed);
                p
            }
            None => Pending {
                time,
                record: rec,
                out: Outputs::default(),
                law: committed.clone(),
            },
        };
        p.time = time;
        p.record = rec;
        let out = apply(ctl, &mut p.law, &mut self.sensors, hold, &rec);
        p.out = Outputs::of(out, age, &self.st.held);
        self.st.pending = Some(p);
        Ok(())
    }

    /// Commits the pending tick (if any) and latches a contact sample (if given):
    /// `fmi3UpdateDiscreteStates`. Returns what to log (once per episode).
    pub fn commit(
        &mut self,
        time: f64,
        contacts: Option<([f64; 3 * N], [bool; N])>,
    ) -> Option<Note> {
        let mut note = None;
        if let Some(p) = self.st.pending.take() {
            if let Some(law) = self.st.law.as_mut() {
                law.clone_from(&p.law);
            }
            self.st.held = p.out;
            let k = self.st.tick_count;
            self.st.tick_count += 1;
            let code = p.out.solver_status;
            if code != status::SOLVED && code != self.st.episode {
                note = Some(Note::Warning(format!(
                    "tick {k} at t = {}: solver_status {code} ({}); tau = {}; not logged again until the status changes",
                    p.time,
                    status::text(code),
                    if status::is_law_output(code) {
                        "the law's (fallback) output"
                    } else {
                        "the safe output (last law torque, clamped; zero before the first; gravity compensation after 0.1 s)"
                    }
                )));
                self.st.episode = code;
                self.st.episode_start = k;
            } else if code == status::SOLVED && self.st.episode != status::SOLVED {
                note = Some(Note::Event(format!(
                    "tick {k} at t = {}: solved again after {} ticks with solver_status {}",
                    p.time,
                    k - self.st.episode_start,
                    self.st.episode
                )));
                self.st.episode = status::SOLVED;
            }
            self.spare = Some(p);
        }
        if let Some((p, v)) = contacts {
            self.st.latched_p_fc = p;
            self.st.latched_valid = v;
            self.st.latch_time = Some(time);
        }
        note
    }

    fn write_outputs(&self, v: &mut Values, joints_active: bool) -> Result<(), ModelError> {
        let (o, count) = match (&self.st.pending, joints_active) {
            (Some(p), true) => (&p.out, self.st.tick_count + 1),
            _ => (&self.st.held, self.st.tick_count),
        };
        if joints_active {
            v.set_f64s(vr::TAU, &o.tau)?;
        }
        v.set_f64s(vr::TAU_HOLD, &o.tau)?;
        v.set_f64s(vr::TASK_STATE, &o.task_state)?;
        v.set_f64s(vr::TASK_ERROR, &o.task_error)?;
        v.set_f64s(vr::PLANNED_CONTACT_FORCES, &o.planned_contact_forces)?;
        v.set_i32s(vr::SOLVER_STATUS, &[o.solver_status])?;
        v.set_u64s(vr::TICK_COUNT, &[count])?;
        v.set_f64s(vr::CONTACT_SAMPLE_AGE, &[o.contact_sample_age])?;
        Ok(())
    }

    fn contacts_of(v: &Values) -> Result<([f64; 3 * N], [bool; N]), ModelError> {
        let p = arr(v.f64s(vr::P_FC)?)?;
        let b = v.bools(vr::CONTACT_VALID)?;
        let valid: [bool; N] = b
            .try_into()
            .map_err(|_| ModelError::new("contact_valid: wrong size"))?;
        Ok((p, valid))
    }

    fn note(cx: &Context<'_>, n: Option<Note>) {
        match n {
            Some(Note::Warning(m)) => cx.warn(&m),
            Some(Note::Event(m)) => cx.log_event(&m),
            None => {}
        }
    }
}

fn units() -> Vec<md::Unit> {
    fmi_layer::units::si(&["s", "rad", "m", "1", "N", "N.m", "m/s2"])
}

fn enum_type(name: &str, desc: &str, items: &[(&str, i64, &str)]) -> md::TypeDefinition {
    md::TypeDefinition::EnumerationType(md::EnumerationType {
        name: name.into(),
        description: Some(desc.into()),
        quantity: None,
        items: items
            .iter()
            .map(|(n, v, d)| md::EnumerationItem {
                name: (*n).into(),
                value: *v,
                description: Some((*d).into()),
            })
            .collect(),
    })
}

impl FmuModel for BlindGraspController {
    fn description() -> FmuDescription {
        use vr::*;
        let d0 = RawParams::default();
        let mut d = FmuDescription::new("BlindGraspController", "BlindGraspController");
        d.description = Some(
            "Tactile blind-grasping controller (Shaw-Cortez et al., RA-L 2018): task frame (6, 7), PID (12), laws A (11, 13) and B/C (19, 20)"
                .into(),
        );
        d.version = Some(env!("CARGO_PKG_VERSION").into());
        d.default_experiment = Some((0.0, 15.0, d0.sample_period));
        d.units = units();
        d.type_definitions = vec![
            enum_type(
                "Law",
                "Control law",
                &[
                    (
                        "conventional_centroid",
                        law::CONVENTIONAL_CENTROID,
                        "A: pseudo-inverse (11) with the centroid squeeze (13)",
                    ),
                    (
                        "conventional_gfo",
                        law::CONVENTIONAL_GFO,
                        "B: grasp-force optimisation (19), (20) with epsilon = 0, alpha = 0",
                    ),
                    (
                        "proposed",
                        law::PROPOSED,
                        "C: (19), (20) with the margin epsilon and the rolling angle alpha",
                    ),
                ],
            ),
            enum_type(
                "FrictionCone",
                "Friction constraint of (20)",
                &[
                    (
                        "pyramid",
                        friction_cone::PYRAMID,
                        "the paper's inscribed 4-sided pyramid (17)",
                    ),
                    (
                        "exact",
                        friction_cone::EXACT,
                        "second-order cone with margin sqrt(2) epsilon",
                    ),
                ],
            ),
            enum_type(
                "Cost",
                "Cost of (20)",
                &[
                    (
                        "torque",
                        cost::TORQUE,
                        "minimise actuator torque (the paper's)",
                    ),
                    (
                        "internal_force",
                        cost::INTERNAL_FORCE,
                        "minimise contact force",
                    ),
                ],
            ),
        ];
        d.log_categories = vec![];
        d.variables = vec![
            Variable::clock(
                "joints_clock",
                JOINTS_CLOCK,
                ClockSpec::fixed_from_parameter(SAMPLE_PERIOD).with_resolution(1_000_000),
            )
            .description("Control tick: the law runs once per tick; interval = sample_period"),
            Variable::clock("contacts_clock", CONTACTS_CLOCK, ClockSpec::triggered())
                .description("A tactile sample arrives: p_fc and contact_valid are latched for the next control ticks"),
            Variable::float64("q", Q)
                .input()
                .discrete()
                .clocked_by(&[JOINTS_CLOCK])
                .accept_non_finite()
                .dims(&[M])
                .unit("rad")
                .start_f64(&[0.0; M])
                .description("Joint angles"),
            Variable::float64("n_g", N_G)
                .input()
                .discrete()
                .clocked_by(&[JOINTS_CLOCK])
                .accept_non_finite()
                .dims(&[3])
                .unit("1")
                .start_f64(&[0.0, 0.0, -1.0])
                .description("Unit gravity direction in the palm frame P"),
            Variable::float64("p_fc", P_FC)
                .input()
                .discrete()
                .clocked_by(&[CONTACTS_CLOCK])
                .accept_non_finite()
                .dims(&[3 * N])
                .unit("m")
                .start_f64(&[0.0; 3 * N])
                .description("Contact points in the fingertip base frames F_i (x, y, z per contact)"),
            Variable::boolean("contact_valid", CONTACT_VALID)
                .input()
                .discrete()
                .clocked_by(&[CONTACTS_CLOCK])
                .dims(&[N])
                .start(Start::Boolean(vec![false; N]))
                .description("Contact i's tactile sensor reports a contact"),
            Variable::float64("reference", REFERENCE)
                .input()
                .continuous()
                .accept_non_finite()
                .dims(&[6])
                .element_units(&["m", "m", "m", "rad", "rad", "rad"])
                .start_f64(&d0.reference)
                .description("Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false"),
            Variable::float64("tau", TAU)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .clocked_by(&[JOINTS_CLOCK])
                .dims(&[M])
                .unit("N.m")
                .description("Joint torques of this control tick"),
            Variable::float64("tau_hold", TAU_HOLD)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .dims(&[M])
                .unit("N.m")
                .description("Zero-order hold of tau (the last tick's), readable in Step Mode"),
            Variable::float64("task_state", TASK_STATE)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .dims(&[6])
                .element_units(&["m", "m", "m", "rad", "rad", "rad"])
                .description("Task state x = (p_a [m], gamma_a [rad]) of the last tick"),
            Variable::float64("task_error", TASK_ERROR)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .dims(&[6])
                .element_units(&["m", "m", "m", "rad", "rad", "rad"])
                .description("Task error e = x - r of the last tick [m, rad]"),
            Variable::float64("planned_contact_forces", PLANNED_CONTACT_FORCES)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .dims(&[3 * N])
                .unit("N")
                .description("Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output"),
            Variable::int32("solver_status", SOLVER_STATUS)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .description("Status of the last tick: -1 no tick, 0 solved, 1-2 relaxed fallback, 10-13 QP unsolvable, 20-29 input rejected, 30 non-finite law output (see the documentation)"),
            Variable::uint64("tick_count", TICK_COUNT)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .description("Number of control ticks (including the current one while joints_clock is active)"),
            Variable::float64("contact_sample_age", CONTACT_SAMPLE_AGE)
                .output()
                .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
                .discrete()
                .unit("s")
                .description("Time from the latched tactile sample to the last control tick; -1 = no sample yet"),
            Variable::enumeration("law", LAW, "Law")
                .parameter()
                .start(Start::Int64(vec![d0.law]))
                .description("Control law"),
            Variable::float64("sample_period", SAMPLE_PERIOD)
                .parameter()
                .unit("s")
                .min(MIN_SAMPLE_PERIOD)
                .start_f64(&[d0.sample_period])
                .description("T_s: interval of joints_clock (>= 1e-5 s)"),
            Variable::float64("Kp", KP)
                .parameter()
                .dims(&[6])
                .start_f64(&d0.kp)
                .description("Diagonal of K_p (12)"),
            Variable::float64("Ki", KI)
                .parameter()
                .dims(&[6])
                .start_f64(&d0.ki)
                .description("Diagonal of K_i (12)"),
            Variable::float64("Kd", KD)
                .parameter()
                .dims(&[6])
                .start_f64(&d0.kd)
                .description("Diagonal of K_d (12)"),
            Variable::float64("Kf", KF)
                .parameter()
                .start_f64(&[d0.kf])
                .description("Squeeze gain K_f of (13) (law conventional_centroid)"),
            Variable::float64("mu_hat", MU_HAT)
                .parameter()
                .unit("1")
                .start_f64(&[d0.mu_hat])
                .description("Friction coefficient lower bound (Assumption 9)"),
            Variable::float64("rolling_angle", ROLLING_ANGLE)
                .parameter()
                .unit("rad")
                .start_f64(&[d0.rolling_angle])
                .description("alpha: rolling angle between samples (law proposed): mu_tilde = tan(atan(mu_hat) - alpha)"),
            Variable::float64("epsilon", EPSILON)
                .parameter()
                .unit("N")
                .start_f64(&[d0.epsilon])
                .description("Friction margin epsilon of (17) (law proposed)"),
            Variable::float64("tau_min", TAU_MIN)
                .parameter()
                .dims(&[M])
                .unit("N.m")
                .start_f64(&d0.tau_min)
                .description("Lower torque bounds (18); <= -1e10 = no bound"),
            Variable::float64("tau_max", TAU_MAX)
                .parameter()
                .dims(&[M])
                .unit("N.m")
                .start_f64(&d0.tau_max)
                .description("Upper torque bounds (18); >= 1e10 = no bound"),
            Variable::enumeration("friction_cone", FRICTION_CONE, "FrictionCone")
                .parameter()
                .start(Start::Int64(vec![d0.friction_cone]))
                .description("Friction constraint of (20)"),
            Variable::enumeration("cost", COST, "Cost")
                .parameter()
                .start(Start::Int64(vec![d0.cost]))
                .description("Cost of (20)"),
            Variable::float64("error_bound_position", ERROR_BOUND_POSITION)
                .parameter()
                .unit("m")
                .start_f64(&[d0.error_bound_position])
                .description("v_p: the integral sum stops while |e_p| <= v_p and |e_o| <= v_o (both 0 = never stop)"),
            Variable::float64("error_bound_orientation", ERROR_BOUND_ORIENTATION)
                .parameter()
                .unit("rad")
                .start_f64(&[d0.error_bound_orientation])
                .description("v_o: see error_bound_position"),
            Variable::boolean("hold_initial_pose", HOLD_INITIAL_POSE)
                .parameter()
                .start(Start::Boolean(vec![d0.hold_initial_pose]))
                .description("true: r = the task state of the first valid tick; false: r = the reference input"),
            Variable::float64("length_scale", LENGTH_SCALE)
                .parameter()
                .unit("1")
                .start_f64(&[d0.length_scale])
                .description("Length scale of the controller's Allegro hand model (10 the paper's simulation, 1 the real hand)"),
            Variable::float64("mass_scale", MASS_SCALE)
                .parameter()
                .unit("1")
                .start_f64(&[d0.mass_scale])
                .description("Link-mass scale of the controller's hand model (10 the paper's simulation, 1 the real hand); inertias scale by mass_scale * length_scale^2"),
            Variable::float64("gravity", GRAVITY)
                .parameter()
                .unit("m/s2")
                .start_f64(&[d0.gravity])
                .description("Gravity magnitude used with n_g for the gravity compensation g_hat"),
            Variable::float64("joint_limit_tolerance", JOINT_LIMIT_TOLERANCE)
                .parameter()
                .unit("rad")
                .start_f64(&[d0.joint_limit_tolerance])
                .description("q outside the Allegro joint limits by more than this is rejected (status 21); < 0: no joint-range check (the paper's simulation has no joint limits)"),
            Variable::float64("tangent_rotation", TANGENT_ROTATION)
                .parameter()
                .unit("rad")
                .start_f64(&[d0.tangent_rotation])
                .description("Rotation of each contact frame's tangent axes about the contact normal, |value| <= pi; 0 = primary tangent axis along the palm's z (the paper does not specify the tangent axes; the friction pyramid of (17) turns with them)"),
        ];
        d
    }

    fn instantiate(_cx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(BlindGraspController::new())
    }

    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let joints = cx.values.clock_active(vr::JOINTS_CLOCK)? && self.ctl.is_some();
        if joints {
            let v = &*cx.values;
            let contacts = if v.clock_active(vr::CONTACTS_CLOCK)? {
                Some(Self::contacts_of(v)?)
            } else {
                None
            };
            let inp = TickInputs {
                q: arr(v.f64s(vr::Q)?)?,
                n_g: arr(v.f64s(vr::N_G)?)?,
                contacts,
                reference: arr(v.f64s(vr::REFERENCE)?)?,
            };
            self.control_tick(cx.time, &inp)?;
        }
        self.write_outputs(cx.values, joints)
    }

    fn update_discrete_states(
        &mut self,
        cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        let joints = cx.values.clock_active(vr::JOINTS_CLOCK)? && self.ctl.is_some();
        if joints {
            // computes the tick if no evaluation did (no-op otherwise)
            self.evaluate(cx)?;
        }
        let contacts = if cx.values.clock_active(vr::CONTACTS_CLOCK)? {
            Some(Self::contacts_of(cx.values)?)
        } else {
            None
        };
        let note = self.commit(cx.time, contacts);
        Self::note(cx, note);
        self.write_outputs(cx.values, false)?;
        Ok(DiscreteStatesUpdate::default())
    }

    fn exit_initialization_mode(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let raw = RawParams::from_values(cx.values)?;
        self.configure(&raw)?;
        cx.log_event(&format!(
            "controller configured: law {}, T_s = {} s, length scale {}, mass scale {}",
            raw.law, raw.sample_period, raw.length_scale, raw.mass_scale
        ));
        self.write_outputs(cx.values, false)
    }

    fn do_step(&mut self, cx: &mut Context<'_>, _step_size: f64) -> Result<StepResult, ModelError> {
        if self.st.pending.is_some() {
            cx.warn("fmi3UpdateDiscreteStates was not called after the control tick: committed at fmi3DoStep");
            let note = self.commit(cx.time, None);
            Self::note(cx, note);
            self.write_outputs(cx.values, false)?;
        }
        Ok(StepResult::default())
    }

    type State = ControllerFmuState;

    fn get_state(&self) -> ControllerFmuState {
        self.st.clone()
    }

    fn set_state(&mut self, state: &ControllerFmuState) -> Result<(), ModelError> {
        self.restore(state)
    }

    fn documentation_html() -> Option<String> {
        Some(documentation())
    }
}

fn documentation() -> String {
    let table = match <BlindGraspController as fmi_layer::Exported>::info() {
        Ok(i) => fmi_layer::default_documentation_html(i),
        Err(e) => format!("<p>invalid variable table: {e}</p>"),
    };
    let mut s = String::from(
        "<h2>solver_status codes</h2>\n<table border=\"1\"><tr><th>code</th><th>meaning</th></tr>\n",
    );
    for (c, t) in status::CODES {
        s.push_str(&format!("<tr><td>{c}</td><td>{t}</td></tr>\n"));
    }
    s.push_str("</table>\n<p>Codes 0-2: tau is the law's output. Other codes: tau is the safe output (the last law torque, clamped to the torque box; zero before the first; after 0.1 s of safe ticks in a row, gravity compensation only), never NaN; the first tick of each episode with a non-zero status is logged as a warning, the return to 0 as an event.</p>\n");
    s.push_str("<h2>Clocks and ticks</h2>\n<ul>\n\
<li><code>joints_clock</code>: periodic (fixed, interval = <code>sample_period</code>, answered by fmi3GetIntervalDecimal/Fraction in Initialization Mode). At a tick set <code>q</code> and <code>n_g</code>, read <code>tau</code> (this tick's value), then call fmi3UpdateDiscreteStates, which commits the tick exactly once. Inputs changed after <code>tau</code> was read are handled by recomputing the tick from the committed state.</li>\n\
<li><code>contacts_clock</code>: triggered. <code>p_fc</code> and <code>contact_valid</code> are latched at fmi3UpdateDiscreteStates and used by the following control ticks; a contacts tick in the same Event Mode as a joints tick is used by that tick. Before the first sample the contacts count as invalid (status 22).</li>\n\
<li><code>tau_hold</code> and the diagnostics are readable in Step Mode; clocked variables are not (fmi3Error).</li>\n\
<li>The controller's hand model is the nominal Allegro hand at <code>length_scale</code> and <code>mass_scale</code> (index, middle, thumb; n = 3, m = 9), in the palm frame P. Set both to 1 for the real hand.</li>\n\
<li>FMU state: parameters, the controller state (PID sum and previous error, reference, last torques, safe-output counter), latched contacts, held outputs, tick count and the pending tick: constant size, no history; a restore gives identical outputs.</li>\n</ul>\n");
    table.replacen("</body>", &format!("{s}</body>"), 1)
}

fmi_layer::describe_fmu!(BlindGraspController, "BlindGraspController");
fmi_layer::impl_fmi2!(BlindGraspController);
