//! The controller FMU's parameters as set ([`RawParams`]: read from the
//! variables, defaults from the paper's Table I) and their checks: the
//! translation into `blind-grasp`'s [`ControllerParams`] and hand model, with
//! errors that name the FMU parameter.

use blind_grasp::geometry::TangentReference;
use blind_grasp::{
    ControllerParams, CostKind, FrictionModel, IntegralStop, LawKind, ParamError, TorqueLimits,
};
use fmi_layer::{ModelError, Values};
use hand_model::{HandConfig, HandModel};
use serde::{Deserialize, Serialize};

use crate::types::{cost, friction_cone, law, tangent_reference};
use crate::vr;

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
    /// Where the tangent axes come from: `tangent_reference::PALM` or `TASK_NORMAL`.
    pub tangent_reference: i64,
    /// The `reference` input at `fmi3ExitInitializationMode`.
    pub reference: [f64; 6],
    /// The CAN bus terminal's parameters (`coupling`, `bus_*`).
    pub bus: crate::bus::BusParams,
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
            tangent_reference: tangent_reference::PALM,
            reference: [0.0; 6],
            bus: crate::bus::BusParams::default(),
        }
    }
}

/// The fixed-size array of a variable's values.
pub(crate) fn arr<const K: usize>(s: &[f64]) -> Result<[f64; K], ModelError> {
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

pub(crate) fn param_error(e: ParamError) -> ModelError {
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
            tangent_reference: v.i64(vr::TANGENT_REFERENCE)?,
            reference: arr(v.f64s(vr::REFERENCE)?)?,
            bus: crate::bus::BusParams::from_values(v)?,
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
        p.tangent_rule.reference = match self.tangent_reference {
            tangent_reference::PALM => TangentReference::Palm,
            tangent_reference::TASK_NORMAL => TangentReference::TaskNormal,
            x => {
                return Err(ModelError::new(format!(
                    "invalid parameter `tangent_reference` = {x}: 0 palm or 1 task_normal"
                )));
            }
        };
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
