//! Controller parameters (serde) with the paper's Table I as defaults.

use crate::error::ParamError;
use crate::friction::{FrictionModel, effective_friction};
use crate::geometry::TangentRule;
use crate::pid::IntegralStop;
use crate::qp::{CostKind, QpSettings};

/// Which of the paper's three laws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LawKind {
    /// A, conventional-centroid: (11) with the pseudo-inverse and the squeeze (13).
    ConventionalCentroid,
    /// B, conventional-gfo: (19), (20) with ε = 0 and α = 0 (μ̃ = μ̂).
    ConventionalGfo,
    /// C, proposed: (19), (20) with `epsilon` and the rolling margin `alpha_rad`.
    #[default]
    Proposed,
}

/// Torque box of (18) (and the output clamp of every law).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TorqueLimits {
    /// No limits (Table I gives none). Default.
    #[default]
    Unbounded,
    /// |u_j| ≤ value for every joint [N m] (the real Allegro: 0.7).
    Symmetric(f64),
    /// Per-joint bounds [N m], length m each; ±∞ allowed.
    PerJoint {
        /// Lower bounds.
        min: Vec<f64>,
        /// Upper bounds.
        max: Vec<f64>,
    },
}

impl TorqueLimits {
    /// Expands to per-joint (min, max) for m joints.
    pub fn expand(&self, m: usize) -> Result<(Vec<f64>, Vec<f64>), ParamError> {
        let (lo, hi) = match self {
            Self::Unbounded => (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]),
            Self::Symmetric(t) => {
                if !(t.is_finite() && *t > 0.0) {
                    return Err(ParamError::invalid(
                        "torque_limits",
                        "symmetric limit must be finite and > 0",
                    ));
                }
                (vec![-t; m], vec![*t; m])
            }
            Self::PerJoint { min, max } => (min.clone(), max.clone()),
        };
        crate::qp::validate_limits(&lo, &hi, m)?;
        box_contains_zero(&lo, &hi)?;
        Ok((lo, hi))
    }
}

/// Largest |p_i| [m] of a reference position r = (p, γ): far beyond any hand's
/// reach (the ×10 Allegro spans under 2 m), small enough that the task error and the
/// PID sum (12) stay well inside f64.
pub const REFERENCE_MAX_POSITION_M: f64 = 100.0;
/// Largest |γ_i| [rad] of a reference orientation (7): one full turn.
pub const REFERENCE_MAX_ANGLE_RAD: f64 = std::f64::consts::TAU;

/// A reference r = (p [m], γ [rad]) must be finite with |p_i| ≤
/// [`REFERENCE_MAX_POSITION_M`] and |γ_i| ≤ [`REFERENCE_MAX_ANGLE_RAD`]: a finite but
/// absurd set-point (1e300) would otherwise poison the PID sum of (12) and leave
/// every later QP unsolvable.
pub fn check_reference(r: &[f64; 6]) -> Result<(), ParamError> {
    if !r.iter().all(|v| v.is_finite()) {
        return Err(ParamError::invalid("reference", "must be finite"));
    }
    if r[..3].iter().any(|p| p.abs() > REFERENCE_MAX_POSITION_M)
        || r[3..].iter().any(|g| g.abs() > REFERENCE_MAX_ANGLE_RAD)
    {
        return Err(ParamError::invalid(
            "reference",
            format!(
                "out of range: need |p_i| <= {REFERENCE_MAX_POSITION_M} m and |gamma_i| <= 2 pi rad, got {r:?}"
            ),
        ));
    }
    Ok(())
}

/// Refuses a torque box that excludes zero: the safe output (zero torque before the
/// first law tick, then the held torque or gravity compensation, all clamped to the
/// box) must lie in the box and start from zero, so every joint needs
/// τ_min ≤ 0 ≤ τ_max (and no NaN). The error names the bound and the joint.
pub fn box_contains_zero(tau_min: &[f64], tau_max: &[f64]) -> Result<(), ParamError> {
    for (j, (lo, hi)) in tau_min.iter().zip(tau_max).enumerate() {
        if lo.is_nan() || *lo > 0.0 {
            return Err(ParamError::invalid(
                "torque_limits.min",
                format!(
                    "joint {j}: τ_min = {lo} excludes zero; the box must contain zero \
                     (the safe output is zero torque, then gravity compensation, clamped to the box)"
                ),
            ));
        }
        if hi.is_nan() || *hi < 0.0 {
            return Err(ParamError::invalid(
                "torque_limits.max",
                format!(
                    "joint {j}: τ_max = {hi} excludes zero; the box must contain zero \
                     (the safe output is zero torque, then gravity compensation, clamped to the box)"
                ),
            ));
        }
    }
    Ok(())
}

/// What the controller outputs when it cannot compute the law (invalid input or both
/// QPs failed).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SafeOutput {
    /// Repeat the last torque that came from a successful (Solved / relaxed) tick,
    /// clamped to the torque box; zero before the first successful tick. Default: it
    /// keeps the current squeeze, so a one-sample sensor glitch does not drop the object.
    /// After `hold_last_max_s` of safe ticks in a row it falls back to
    /// `GravityCompensation` (a lost object must not leave the fingers pushing).
    #[default]
    HoldLast,
    /// Gravity compensation only, u = clamp(ĝ): ĝ of this tick when it could be
    /// computed (solver failure), else of the last valid tick (invalid input), else 0.
    GravityCompensation,
}

/// All controller parameters. Defaults are the paper's Table I (simulation):
/// K_p = 10.02 I₆, K_i = 4.00 I₆, K_d = 4.05 I₆, K_f = 10, μ̂ = 0.9, α = 0, ε = 0.3,
/// T_s = 0.003 s, law = proposed with the pyramid and the min-torque cost, no
/// integral stop, no torque limits, reference = hold the initial task pose.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerParams {
    /// Which law (A, B, C).
    pub law: LawKind,
    /// Diagonal of K_p (12).
    pub kp: [f64; 6],
    /// Diagonal of K_i (12).
    pub ki: [f64; 6],
    /// Diagonal of K_d (12).
    pub kd: [f64; 6],
    /// Squeeze gain K_f of (13) (law A only).
    pub kf: f64,
    /// Friction lower bound μ̂ (Assumption 9).
    pub mu_hat: f64,
    /// Rolling angle α [rad] between samples (law C only): μ̃ = tan(atan μ̂ − α).
    pub alpha_rad: f64,
    /// Friction margin ε of (17) [N] (law C only; law B uses 0).
    pub epsilon: f64,
    /// Friction constraint model of (20) (laws B, C).
    pub friction_model: FrictionModel,
    /// Cost of (20) (laws B, C).
    pub cost: CostKind,
    /// Sample time T_s [s].
    pub ts: f64,
    /// Integral stop bounds (Table II experiments); `None` = always sum (Table I).
    pub integral_stop: Option<IntegralStop>,
    /// Torque box (18) and output clamp.
    pub torque_limits: TorqueLimits,
    /// Gravity acceleration magnitude [m/s²]; ĝ = g(q, gravity · n_g).
    pub gravity: f64,
    /// Set-point r = (p, γ) [m, rad]; `None` = hold the initial task pose r = x(0).
    pub reference: Option<[f64; 6]>,
    /// Accepted relative deviation of ‖p_c − p_t‖ from the fingertip radius.
    pub contact_radius_tol: f64,
    /// Tangent axes of the contact frames.
    pub tangent_rule: TangentRule,
    /// Joint-limit tolerance [rad] for rejecting q (∞ disables the check).
    pub joint_limit_tol: f64,
    /// Output when the law cannot be computed.
    pub safe_output: SafeOutput,
    /// Longest run of safe ticks [s] for which `SafeOutput::HoldLast` repeats the last
    /// torque before it falls back to gravity compensation (∞: hold for ever).
    pub hold_last_max_s: f64,
    /// QP solver settings.
    pub qp: QpSettings,
}

impl Default for ControllerParams {
    fn default() -> Self {
        Self {
            law: LawKind::Proposed,
            kp: [10.02; 6],
            ki: [4.00; 6],
            kd: [4.05; 6],
            kf: 10.0,
            mu_hat: 0.9,
            alpha_rad: 0.0,
            epsilon: 0.3,
            friction_model: FrictionModel::Pyramid,
            cost: CostKind::MinTorque,
            ts: 0.003,
            integral_stop: None,
            torque_limits: TorqueLimits::Unbounded,
            gravity: 9.81,
            reference: None,
            contact_radius_tol: 0.5,
            tangent_rule: TangentRule::default(),
            joint_limit_tol: 0.05,
            safe_output: SafeOutput::HoldLast,
            hold_last_max_s: 0.1,
            qp: QpSettings::default(),
        }
    }
}

impl ControllerParams {
    /// The paper's Table I for one law (ε = 0.3 for proposed).
    pub fn table_i(law: LawKind) -> Self {
        Self {
            law,
            ..Self::default()
        }
    }

    /// Effective (ε, μ̃) used by the grasp-force QP for this law: law B forces ε = 0 and
    /// α = 0 (μ̃ = μ̂); law C uses `epsilon` and μ̃ = tan(atan μ̂ − α).
    pub fn effective_margin_and_friction(&self) -> Result<(f64, f64), ParamError> {
        match self.law {
            LawKind::ConventionalGfo | LawKind::ConventionalCentroid => Ok((0.0, self.mu_hat)),
            LawKind::Proposed => {
                let mu = effective_friction(self.mu_hat, self.alpha_rad).ok_or_else(|| {
                    ParamError::invalid(
                        "alpha_rad",
                        "effective friction cone is empty: need 0 ≤ α < atan(μ̂) (Assumption 10)",
                    )
                })?;
                Ok((self.epsilon, mu))
            }
        }
    }

    /// Validates every field (sizes that depend on the hand are checked by the
    /// constructors).
    pub fn validate(&self) -> Result<(), ParamError> {
        let pos6 = |v: &[f64; 6], field: &'static str, strict: bool| -> Result<(), ParamError> {
            for x in v {
                if !x.is_finite() || *x < 0.0 || (strict && *x == 0.0) {
                    return Err(ParamError::invalid(
                        field,
                        if strict {
                            "entries must be finite and > 0 (positive definite)"
                        } else {
                            "entries must be finite and ≥ 0"
                        },
                    ));
                }
            }
            Ok(())
        };
        pos6(&self.kp, "kp", true)?;
        pos6(&self.ki, "ki", false)?;
        pos6(&self.kd, "kd", false)?;
        if !(self.kf.is_finite() && self.kf >= 0.0) {
            return Err(ParamError::invalid("kf", "must be finite and ≥ 0"));
        }
        if !(self.mu_hat.is_finite() && self.mu_hat > 0.0) {
            return Err(ParamError::invalid("mu_hat", "must be finite and > 0"));
        }
        if !(self.alpha_rad.is_finite() && self.alpha_rad >= 0.0) {
            return Err(ParamError::invalid("alpha_rad", "must be finite and ≥ 0"));
        }
        if !(self.epsilon.is_finite() && self.epsilon >= 0.0) {
            return Err(ParamError::invalid("epsilon", "must be finite and ≥ 0"));
        }
        self.effective_margin_and_friction()?;
        if !(self.ts.is_finite() && self.ts > 0.0) {
            return Err(ParamError::invalid("ts", "must be finite and > 0"));
        }
        if let Some(s) = &self.integral_stop
            && !(s.v_p.is_finite() && s.v_p >= 0.0 && s.v_o.is_finite() && s.v_o >= 0.0)
        {
            return Err(ParamError::invalid(
                "integral_stop",
                "v_p and v_o must be finite and ≥ 0",
            ));
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return Err(ParamError::invalid("gravity", "must be finite and ≥ 0"));
        }
        if let Some(r) = &self.reference {
            check_reference(r)?;
        }
        if !(self.contact_radius_tol.is_finite() && self.contact_radius_tol > 0.0) {
            return Err(ParamError::invalid(
                "contact_radius_tol",
                "must be finite and > 0",
            ));
        }
        let tr = &self.tangent_rule;
        let a = nalgebra::Vector3::from(tr.primary_P);
        let b = nalgebra::Vector3::from(tr.secondary_P);
        if !(a.iter().chain(b.iter()).all(|v| v.is_finite()) && a.norm() > 0.0 && b.norm() > 0.0) {
            return Err(ParamError::invalid(
                "tangent_rule",
                "axes must be finite and non-zero",
            ));
        }
        if a.normalize().dot(&b.normalize()).abs() > 0.1 {
            return Err(ParamError::invalid(
                "tangent_rule",
                "primary and secondary axes must be (nearly) perpendicular",
            ));
        }
        if !(tr.rotation_rad.is_finite() && tr.rotation_rad.abs() <= std::f64::consts::PI) {
            return Err(ParamError::invalid(
                "tangent_rule.rotation_rad",
                "must be finite with |rotation| <= pi",
            ));
        }
        if !(tr.switch_cos > 0.5 && tr.switch_cos < 0.99) {
            return Err(ParamError::invalid(
                "tangent_rule.switch_cos",
                "must be in (0.5, 0.99)",
            ));
        }
        if self.hold_last_max_s.is_nan() || self.hold_last_max_s < 0.0 {
            return Err(ParamError::invalid(
                "hold_last_max_s",
                "must be ≥ 0 (∞: hold for ever)",
            ));
        }
        if self.joint_limit_tol.is_nan() || self.joint_limit_tol < 0.0 {
            return Err(ParamError::invalid("joint_limit_tol", "must be ≥ 0"));
        }
        if let TorqueLimits::Symmetric(t) = self.torque_limits
            && !(t.is_finite() && t > 0.0)
        {
            return Err(ParamError::invalid(
                "torque_limits",
                "symmetric limit must be finite and > 0",
            ));
        }
        if let TorqueLimits::PerJoint { min, max } = &self.torque_limits {
            if min.len() != max.len() {
                return Err(ParamError::invalid(
                    "torque_limits",
                    format!(
                        "{} lower and {} upper bounds: need one of each per joint",
                        min.len(),
                        max.len()
                    ),
                ));
            }
            box_contains_zero(min, max)?;
        }
        Ok(())
    }
}
