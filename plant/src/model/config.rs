//! The plant's constant configuration ([`PlantConfig`]): object, contact, gravity,
//! joint damping and armature, the external wrench schedule w_e (3) ([`WrenchEvent`],
//! [`PlantModel::wrench_at`]), the integrator and its limits ([`Integrator`],
//! [`MAX_SUBSTEPS_PER_STEP`], [`DIVERGENCE_REFINEMENTS`]) and the tactile noise, with
//! their validation; the optional support plane under the object ([`SupportPlane`])
//! and the smooth onset of the disturbances ([`PlantConfig::disturbance_rise_time_s`],
//! [`rise_scale`]).

use nalgebra::{Vector3, Vector6};

use super::PlantModel;
use crate::PlantError;
use crate::contact::ContactParams;
use crate::object::ObjectParams;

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
    /// The trapezoidal Rosenbrock-W method for compliant contacts
    /// ([`crate::trapezoidal`]): ROS2's two stages with γ = 1/2 (A-stable, no numerical
    /// damping), the contact springs and dampers implicit, substeps chosen by the local
    /// error of the positions, at most `tol_m` [m] for the object's position and the
    /// contact anchors and `tol_rad` [rad] for the joints and the object's attitude,
    /// and at most `h_max_s` long.
    Trapezoidal {
        tol_m: f64,
        tol_rad: f64,
        h_max_s: f64,
    },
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
    /// Rise time T_r [s] of the disturbances (Assumption 6 of the paper: continuously
    /// differentiable): for T_r > 0 the external wrench w_e, the joint disturbance
    /// τ_e = −b q̇ and the object's weight m_o g are scaled by s(t/T_r)
    /// ([`rise_scale`]); 0 = no scaling (the step at t = 0).
    pub disturbance_rise_time_s: f64,
    /// The optional support plane (a table under the object); `None` = no plane.
    pub support: Option<SupportPlane>,
}

/// s(u) = 3u² − 2u³ on [0, 1], 0 before, 1 after: the smooth onset of the disturbances
/// (value and slope continuous, s(0) = 0, s(1) = 1, s'(0) = s'(1) = 0).
#[inline]
pub fn smooth_step(u: f64) -> f64 {
    if u <= 0.0 {
        0.0
    } else if u >= 1.0 {
        1.0
    } else {
        u * u * (3.0 - 2.0 * u)
    }
}

/// The disturbances' scale at time t for the rise time `rise_time_s`: s(t/T_r)
/// ([`smooth_step`]) for T_r > 0, exactly 1 for T_r = 0.
#[inline]
pub fn rise_scale(rise_time_s: f64, t: f64) -> f64 {
    if rise_time_s > 0.0 {
        smooth_step(t / rise_time_s)
    } else {
        1.0
    }
}

/// The support plane: a table fixed in P (the world), normal against gravity in the
/// scenario, that carries the object when the fingers do not.
///
/// Contact model (per support point: the box's 8 corners, the sphere's lowest point):
/// gap g = n·p − h, penetration δ = max(0, −g), δ̇ = −n·v of the object's material
/// point at p;
///
/// - normal: f_n = max(0, k_n δ^e + d_n δ̇): the elastic law of the fingertip contacts
///   (their k_n and exponent e, [`ContactParams`]) so that the plane's contact modes
///   are as fast as the fingertip-object ones (≈ 1.3 kHz for k_n = 10⁶ N/m and the paper
///   box) and resolved by the same RK4 substeps (T_s/24), with a linear dashpot
///   d_n = 2 ζ √(k_n m_o / N) (N = 4 corners of a box face, 1 for a sphere; ζ =
///   [`SUPPORT_DAMPING_RATIO`]) instead of the fingertips' Hunt–Crossley damping:
///   Hunt–Crossley's restitution tends to 1 at low impact speed, so a dropped object
///   would go on bouncing for seconds; ζ = 0.5 gives a restitution of about 0.16 and
///   keeps the overdamped rocking modes of a resting box inside RK4's stability region;
/// - tangential: the stick anchor and Coulomb cap of the fingertip contacts (their k_t
///   and d_t, `crate::contact`) with μ = `mu`, always enforced: anchor s in P, ṡ = v_t
///   (the plane's velocity relative to the object point, tangential), f_t = k_t s + d_t
///   v_t, capped at μ f_n with the anchor return-mapped at each substep's start. Below
///   the cap the tangential motion is elastic only: no creep.
///
/// The force n f_n + f_t acts on the object at p (an extra wrench of (3)), in both
/// contact models of the fingertips.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportPlane {
    /// Unit normal n of the plane in P, pointing to the object's side.
    pub normal_P: Vector3<f64>,
    /// h: the plane is {p : n·p = h} [m].
    pub offset_m: f64,
    /// Object–plane friction coefficient μ_s.
    pub mu: f64,
}

/// Damping ratio ζ of the support plane's normal dashpot ([`SupportPlane`]).
pub const SUPPORT_DAMPING_RATIO: f64 = 0.5;

impl SupportPlane {
    /// The plane with unit normal `normal_P` (any length > 0 accepted, normalised) at
    /// `depth_m` along −n below the lowest support point of `shape` at the pose
    /// (`p_o`, `R_PO`): the gap between the object's lowest point and the plane.
    pub fn below(
        shape: &crate::object::Shape,
        p_o: &Vector3<f64>,
        R_PO: &nalgebra::Matrix3<f64>,
        normal_P: &Vector3<f64>,
        depth_m: f64,
        mu: f64,
    ) -> Result<Self, PlantError> {
        let nn = normal_P.norm();
        if !(finite3(normal_P) && nn > 0.0) {
            return Err(PlantError::Config(
                "support: the plane normal (against gravity) must be finite and non-zero: a support plane needs gravity".into(),
            ));
        }
        if !depth_m.is_finite() {
            return Err(PlantError::Config("support.depth_m: must be finite".into()));
        }
        let n = normal_P / nn;
        let lowest = support_points(shape)
            .iter()
            .map(|c| support_gap_point(shape, p_o, R_PO, c, &n))
            .fold(f64::INFINITY, f64::min);
        Ok(Self {
            normal_P: n,
            offset_m: lowest - depth_m,
            mu,
        })
    }

    fn validate(&self) -> Result<(), PlantError> {
        let n = self.normal_P.norm();
        if !(finite3(&self.normal_P) && (n - 1.0).abs() < 1e-9) {
            return Err(PlantError::Config(
                "support.normal_P: must be a unit vector".into(),
            ));
        }
        if !self.offset_m.is_finite() {
            return Err(PlantError::Config(
                "support.offset_m: must be finite".into(),
            ));
        }
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return Err(PlantError::Config(
                "support.mu: must be finite and >= 0".into(),
            ));
        }
        Ok(())
    }
}

/// The support points of a shape in O: the box's 8 corners; for a sphere one entry
/// (its centre, the point of contact being the lowest point along n).
pub(crate) fn support_points(shape: &crate::object::Shape) -> Vec<Vector3<f64>> {
    match *shape {
        crate::object::Shape::Box { size_m } => {
            let h = size_m * 0.5;
            (0..8)
                .map(|k| {
                    let sg = |b: usize| if k & b != 0 { 1.0 } else { -1.0 };
                    Vector3::new(sg(1) * h.x, sg(2) * h.y, sg(4) * h.z)
                })
                .collect()
        }
        crate::object::Shape::Sphere { .. } => vec![Vector3::zeros()],
    }
}

/// n·p of the support point `c_O` (for a sphere: its lowest point along n).
fn support_gap_point(
    shape: &crate::object::Shape,
    p_o: &Vector3<f64>,
    R_PO: &nalgebra::Matrix3<f64>,
    c_O: &Vector3<f64>,
    n: &Vector3<f64>,
) -> f64 {
    match *shape {
        crate::object::Shape::Box { .. } => n.dot(&(p_o + R_PO * c_O)),
        crate::object::Shape::Sphere { radius_m } => n.dot(p_o) - radius_m,
    }
}

impl PlantConfig {
    /// Checks everything but the hand ([`PlantModel::new`] checks that first): the
    /// contact parameters, gravity, joint damping and armature, the wrench schedule
    /// (3), the integrator and the tactile noise; errors name the field.
    pub(super) fn validate(&self) -> Result<(), PlantError> {
        self.contact.validate()?;
        if !finite3(&self.gravity_P_m_per_s2) {
            return Err(PlantError::Config("gravity: not finite".into()));
        }
        let b = self.joint_damping_Nms_per_rad;
        if !(b.is_finite() && b >= 0.0) {
            return Err(PlantError::Config(
                "hand.joint_damping_Nms_per_rad: must be finite and >= 0".into(),
            ));
        }
        let a = self.joint_armature_kgm2;
        if !(a.is_finite() && a >= 0.0) {
            return Err(PlantError::Config(
                "hand.joint_armature_kgm2: must be finite and >= 0".into(),
            ));
        }
        validate_wrench(&self.wrench)?;
        self.integrator.validate()?;
        let tr = self.disturbance_rise_time_s;
        if !(tr.is_finite() && tr >= 0.0) {
            return Err(PlantError::Config(
                "disturbance_rise_time_s: must be finite and >= 0".into(),
            ));
        }
        if let Some(sp) = &self.support {
            sp.validate()?;
            if self.integrator.linearises_contacts() {
                return Err(PlantError::Config(
                    "support: the support plane's contacts are not in ROS2's linearisation: integrate with RK4 (integrator.compliant = \"rk4\", the plant FMU's implicit_contacts = false)".into(),
                ));
            }
        }
        let t = self.tactile;
        if !(t.std_m.is_finite() && t.std_m >= 0.0 && finite3(&t.bias_F_m)) {
            return Err(PlantError::Config(
                "sensors: tactile_noise_std_m must be >= 0 and the bias finite".into(),
            ));
        }
        Ok(())
    }
}

impl Integrator {
    /// Whether the integrator treats the contacts implicitly (ROS2 and its trapezoidal
    /// variant): the right-hand side then linearises them at each substep's start.
    pub fn linearises_contacts(&self) -> bool {
        matches!(
            self,
            Integrator::Ros2MaxSubstep(_) | Integrator::Trapezoidal { .. }
        )
    }

    /// Substep counts, sizes and DP45 tolerances within their bounds
    /// ([`MAX_SUBSTEPS_PER_STEP`], [`MIN_SUBSTEP_S`], [`DP45_MIN_TOL`]).
    pub(crate) fn validate(&self) -> Result<(), PlantError> {
        match *self {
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
            Integrator::Trapezoidal {
                tol_m,
                tol_rad,
                h_max_s,
            } if !(tol_m.is_finite()
                && tol_m > 0.0
                && tol_rad.is_finite()
                && tol_rad > 0.0
                && h_max_s.is_finite()
                && h_max_s >= MIN_SUBSTEP_S) =>
            {
                return Err(PlantError::Config(format!(
                    "integrator (trapezoidal): tol_m and tol_rad must be finite and > 0, max_substep_s finite and >= {MIN_SUBSTEP_S} s"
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
        Ok(())
    }
}

/// Finite times and wrenches of the schedule w_e (3), ramps with t1_s > t0_s.
fn validate_wrench(wrench: &[WrenchEvent]) -> Result<(), PlantError> {
    for (k, e) in wrench.iter().enumerate() {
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
    Ok(())
}

pub(super) fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl PlantModel {
    /// The external wrench w_e(t) (3) in P: the schedule times the onset scale
    /// [`PlantModel::disturbance_scale`].
    pub fn wrench_at(&self, t: f64) -> Vector6<f64> {
        let w = self.wrench_schedule_at(t);
        if self.cfg.disturbance_rise_time_s > 0.0 {
            w * self.disturbance_scale(t)
        } else {
            w
        }
    }

    /// The disturbances' onset scale s(t/T_r) at time t ([`rise_scale`]; 1 for T_r = 0).
    pub fn disturbance_scale(&self, t: f64) -> f64 {
        rise_scale(self.cfg.disturbance_rise_time_s, t)
    }

    /// The external wrench schedule (3) in P as written (before the onset scale).
    pub fn wrench_schedule_at(&self, t: f64) -> Vector6<f64> {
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
}
