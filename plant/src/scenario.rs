//! Scenario files (TOML, `examples/scenarios/`): the plant, the initial grasp and the
//! holding-controller gains. Embedded by name (`paper-sim`, `experiment-sphere`,
//! `experiment-box`) or read from a path; unknown fields are refused and every error
//! names the file and the field.

use std::path::Path;

use hand_model::{FingerSelection, HandConfig, HandModel};
use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::grasp::{GraspReport, GraspSpec, PaperFrame, rot_xyz, solve_grasp};
use crate::{
    ContactParams, HandKind, HoldingController, Integrator, ObjectParams, PlantConfig, PlantError,
    PlantModel, PlantState, Shape, SupportPlane, TactileNoise, WrenchEvent,
};

/// The embedded scenario files, by name.
pub const EMBEDDED: [(&str, &str); 3] = [
    (
        "paper-sim",
        include_str!("../../examples/scenarios/paper-sim.toml"),
    ),
    (
        "experiment-sphere",
        include_str!("../../examples/scenarios/experiment-sphere.toml"),
    ),
    (
        "experiment-box",
        include_str!("../../examples/scenarios/experiment-box.toml"),
    ),
];

/// Largest scenario file read from a path [bytes] (the shipped ones are ~3 kB).
pub const MAX_SCENARIO_FILE_BYTES: u64 = 1 << 20;

/// Reads a scenario file's text: the path must name a regular file (not a FIFO, a
/// device such as `/dev/zero`, or a directory) of at most
/// [`MAX_SCENARIO_FILE_BYTES`], in UTF-8. Bounded work whatever the path.
pub fn read_scenario_text(path: &Path) -> Result<String, PlantError> {
    use std::io::Read;
    let label = path.display().to_string();
    let err = |msg: String| PlantError::Scenario {
        file: label.clone(),
        msg,
    };
    let meta = std::fs::metadata(path).map_err(|e| err(e.to_string()))?;
    if !meta.is_file() {
        return Err(err("not a regular file".into()));
    }
    if meta.len() > MAX_SCENARIO_FILE_BYTES {
        return Err(err(format!(
            "{} bytes: larger than the {MAX_SCENARIO_FILE_BYTES}-byte limit of a scenario file",
            meta.len()
        )));
    }
    let f = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    // `metadata` and `open` may see different files: read no more than the cap anyway.
    let mut bytes = Vec::new();
    f.take(MAX_SCENARIO_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| err(e.to_string()))?;
    if bytes.len() as u64 > MAX_SCENARIO_FILE_BYTES {
        return Err(err(format!(
            "larger than the {MAX_SCENARIO_FILE_BYTES}-byte limit of a scenario file"
        )));
    }
    String::from_utf8(bytes).map_err(|_| err("not UTF-8 text".into()))
}

/// Accepted range of `sample_period_s` [s].
pub const SAMPLE_PERIOD_RANGE_S: (f64, f64) = (1e-5, 1.0);
/// Largest `duration_s` [s] (about 11.6 days of simulated time).
pub const MAX_DURATION_S: f64 = 1e6;
/// Largest RK4 `substeps` / `bonded_substeps` per sample period.
pub const MAX_SUBSTEPS_PER_PERIOD: usize = 10_000;

/// A scenario file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Simulated time [s].
    pub duration_s: f64,
    /// Controller sampling period T_s [s] (one plant step).
    pub sample_period_s: f64,
    pub hand: HandSection,
    pub object: ObjectSection,
    pub contact: ContactSection,
    pub gravity: GravitySection,
    #[serde(default)]
    pub wrench: Vec<WrenchSection>,
    pub integrator: IntegratorSection,
    #[serde(default)]
    pub sensors: SensorSection,
    /// Where the paper's P frame sits in the palm frame. The grasp targets, the gravity
    /// direction and the wrench schedule of the file are in the paper's frame.
    #[serde(default)]
    pub paper_frame: PaperFrameSection,
    pub grasp: GraspSection,
    pub hold: HoldSection,
    /// The optional support plane under the object (absent: none, as in every
    /// shipped scenario).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support: Option<SupportSection>,
    /// Rise time T_r [s] of the disturbances: w_e, τ_e and the object's weight are
    /// scaled by s(t/T_r) = 3u² − 2u³ (0, the default: the step at t = 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub disturbance_rise_time_s: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// The support plane (`[support]`, [`crate::SupportPlane`]): fixed in the world, normal
/// against gravity, `depth_m` below the object's lowest point at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSection {
    /// Gap along gravity between the object's lowest point at t = 0 and the plane
    /// [m] (default [`SUPPORT_DEPTH_PER_LENGTH_SCALE_M`] × `hand.length_scale`).
    #[serde(default)]
    pub depth_m: Option<f64>,
    /// Object–plane friction coefficient (default [`SUPPORT_MU_DEFAULT`]).
    #[serde(default = "support_mu_default")]
    pub mu: f64,
}

/// Default support-plane gap per unit of the hand's length scale [m]: 0.02 m for the
/// real hand, 0.2 m for the paper's 10× one.
pub const SUPPORT_DEPTH_PER_LENGTH_SCALE_M: f64 = 0.02;
/// Default object–plane friction coefficient.
pub const SUPPORT_MU_DEFAULT: f64 = 0.5;

fn support_mu_default() -> f64 {
    SUPPORT_MU_DEFAULT
}

/// Fixed-size arrays read exactly: serde's `[f64; N]` takes the first N elements
/// of a longer TOML array and drops the rest (a 4-entry `rpy_rad`, a string after
/// the third `tactile_bias_m` entry); these refuse any length but N, and any
/// element that is not a number.
mod exact {
    use serde::de::{Deserialize, Deserializer, Error};

    fn array<'de, D: Deserializer<'de>, const N: usize>(v: Vec<f64>) -> Result<[f64; N], D::Error> {
        let n = v.len();
        v.try_into()
            .map_err(|_| D::Error::custom(format!("expected exactly {N} numbers, got {n}")))
    }

    pub fn de<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        array::<D, N>(v)
    }

    pub fn opt<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<Option<[f64; N]>, D::Error> {
        match Option::<Vec<f64>>::deserialize(d)? {
            None => Ok(None),
            Some(v) => array::<D, N>(v).map(Some),
        }
    }
}

/// p_palm = R_xyz(rpy_rad) p_paper + origin_in_palm_m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PaperFrameSection {
    #[serde(default, deserialize_with = "exact::de")]
    pub rpy_rad: [f64; 3],
    #[serde(default, deserialize_with = "exact::de")]
    pub origin_in_palm_m: [f64; 3],
}

impl PaperFrameSection {
    pub fn frame(&self) -> PaperFrame {
        PaperFrame {
            R_palm_paper: rot_xyz(&Vector3::from(self.rpy_rad)),
            origin_in_palm_m: Vector3::from(self.origin_in_palm_m),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandSection {
    /// 10 for the paper's simulation, 1 for the real hand.
    pub length_scale: f64,
    #[serde(default = "one")]
    pub mass_scale: f64,
    /// Viscous joint friction b of τ_e = −b q̇ [N m s/rad].
    pub joint_damping_Nms_per_rad: f64,
    /// Joint armature [kg m²] of the (scaled) hand: the drives' reflected rotor inertia,
    /// added to the diagonal of M_h (plant/README.md). Default 0 (links only).
    #[serde(default)]
    pub joint_armature_kgm2: f64,
    /// Finger selection (default: the paper's index, middle, thumb).
    #[serde(default)]
    pub fingers: Option<Vec<FingerSelection>>,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObjectSection {
    Box {
        #[serde(deserialize_with = "exact::de")]
        size_m: [f64; 3],
        mass_kg: f64,
        #[serde(default, deserialize_with = "exact::opt")]
        inertia_kgm2: Option<[f64; 3]>,
    },
    Sphere {
        radius_m: f64,
        mass_kg: f64,
        #[serde(default, deserialize_with = "exact::opt")]
        inertia_kgm2: Option<[f64; 3]>,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSection {
    pub mu: f64,
    pub friction_enforced: bool,
    pub k_n_N_per_m: f64,
    #[serde(default = "one")]
    pub exponent: f64,
    pub c_r_s_per_m: f64,
    pub k_t_N_per_m: f64,
    pub d_t_Ns_per_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravitySection {
    pub acceleration_m_per_s2: f64,
    /// Direction n_g in the paper's frame (normalised on load).
    #[serde(deserialize_with = "exact::de")]
    pub direction: [f64; 3],
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WrenchSection {
    /// (f_x, f_y, f_z, τ_x, τ_y, τ_z) [N, N m] in the paper's frame, at the centre of
    /// mass, from t_s on.
    Step {
        t_s: f64,
        #[serde(deserialize_with = "exact::de")]
        w_N_Nm: [f64; 6],
    },
    Ramp {
        t0_s: f64,
        t1_s: f64,
        #[serde(deserialize_with = "exact::de")]
        w_N_Nm: [f64; 6],
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum IntegratorSection {
    /// Exactly one of `substeps` (per sample period) and `max_substep_s`; at most
    /// one of `bonded_substeps` (per sample period) and `bonded_max_substep_s`, which
    /// replaces them when the contacts are bonded (`friction_enforced = false`: no
    /// contact stiffness, far fewer needed).
    ///
    /// `compliant = "ros2"` integrates the compliant contacts (`friction_enforced =
    /// true`) with the linearly implicit ROS2 method instead (`crate::rosenbrock`),
    /// with `max_substep_s`, or T_s / `substeps`, as its maximum substep; bonded
    /// contacts stay on RK4. `compliant = "trapezoidal"` integrates them with the
    /// trapezoidal Rosenbrock-W method (`crate::trapezoidal`), adaptive, with substeps
    /// of at most `trapezoidal_max_substep_s` (default T_s / 2) and the position
    /// tolerances `tol_m` ([`DEFAULT_TRAPEZOIDAL_TOL_M`]) and `tol_rad` (default `tol_m`
    /// over the hand's length, 0.1 m × `hand.length_scale`); `substeps` or
    /// `max_substep_s` are then RK4's, used where the trapezoidal method is not: with
    /// the support plane, whose contacts it does not linearise.
    Rk4 {
        #[serde(default)]
        substeps: Option<usize>,
        #[serde(default)]
        max_substep_s: Option<f64>,
        #[serde(default)]
        bonded_substeps: Option<usize>,
        #[serde(default)]
        bonded_max_substep_s: Option<f64>,
        #[serde(default, skip_serializing_if = "CompliantIntegrator::is_rk4")]
        compliant: CompliantIntegrator,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tol_m: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tol_rad: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        trapezoidal_max_substep_s: Option<f64>,
    },
    Dp45 {
        rtol: f64,
        atol: f64,
        h_max_s: f64,
        h_min_s: f64,
    },
}

/// The integrator of compliant (friction-enforced) contacts under `kind = "rk4"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CompliantIntegrator {
    /// Explicit RK4, as bonded contacts.
    #[default]
    Rk4,
    /// The linearly implicit Rosenbrock-W method ROS2: the contact springs and
    /// dampers implicit, substeps sized for the motion rather than the contact modes.
    Ros2,
    /// ROS2's stages with γ = 1/2 (the trapezoidal rule's stability: no numerical
    /// damping) and substeps chosen by the trapezoidal rule's local error
    /// (`crate::trapezoidal`): the contact modes are resolved where they ring.
    Trapezoidal,
}

/// Default position tolerance of the trapezoidal integrator [m]: 10⁻⁹ m, 1 mN of
/// contact force at k_n = 10⁶ N/m.
pub const DEFAULT_TRAPEZOIDAL_TOL_M: f64 = 1e-9;

impl CompliantIntegrator {
    fn is_rk4(&self) -> bool {
        *self == Self::Rk4
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSection {
    #[serde(default)]
    pub tactile_noise_std_m: f64,
    #[serde(default, deserialize_with = "exact::de")]
    pub tactile_bias_m: [f64; 3],
    #[serde(default = "seed1")]
    pub seed: u64,
}

fn seed1() -> u64 {
    1
}

impl Default for SensorSection {
    fn default() -> Self {
        Self {
            tactile_noise_std_m: 0.0,
            tactile_bias_m: [0.0; 3],
            seed: 1,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspSection {
    /// Target p_a in the paper's frame [m].
    #[serde(deserialize_with = "exact::de")]
    pub task_centroid_m: [f64; 3],
    /// Target γ_a [rad].
    #[serde(deserialize_with = "exact::de")]
    pub task_orientation_rad: [f64; 3],
    /// Paper's p_o (paper frame), matched where the contact geometry leaves it free.
    #[serde(default, deserialize_with = "exact::opt")]
    pub object_position_m: Option<[f64; 3]>,
    pub finger_spacing_m: f64,
    #[serde(default)]
    pub thumb_offset_m: f64,
    /// Initial normal force at index and middle [N] (thumb: the balancing force).
    pub normal_force_N: f64,
    #[serde(default)]
    pub q_seed_rad: Option<Vec<f64>>,
}

/// Gains of the joint-space holding controller (tests, benchmarks).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoldSection {
    pub kp_Nm_per_rad: f64,
    pub kd_Nms_per_rad: f64,
    #[serde(default = "one")]
    pub squeeze_scale: f64,
}

impl ScenarioFile {
    /// Parses TOML; `label` names the file in errors.
    pub fn parse(text: &str, label: &str) -> Result<Self, PlantError> {
        toml::from_str(text).map_err(|e| PlantError::Scenario {
            file: label.to_string(),
            msg: e.to_string().trim_end().to_string(),
        })
    }

    /// The embedded file text of a scenario name.
    pub fn embedded(name: &str) -> Option<&'static str> {
        EMBEDDED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
    }

    fn err(&self, label: &str, field: &str, why: &str) -> PlantError {
        PlantError::Scenario {
            file: label.into(),
            msg: format!("{field}: {why}"),
        }
    }

    /// Builds the hand configuration.
    pub fn hand_config(&self) -> HandConfig {
        let mut c = HandConfig::paper_default(self.hand.length_scale);
        c.mass_scale = self.hand.mass_scale;
        if let Some(f) = &self.hand.fingers {
            c.fingers = f.clone();
        }
        c
    }

    /// Validates values and builds the plant configuration (errors name the field).
    pub fn plant_config(&self, label: &str) -> Result<PlantConfig, PlantError> {
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !(pos(self.duration_s) && self.duration_s <= MAX_DURATION_S) {
            return Err(self.err(
                label,
                "duration_s",
                &format!("must be finite, > 0 and <= {MAX_DURATION_S}"),
            ));
        }
        let (ts_lo, ts_hi) = SAMPLE_PERIOD_RANGE_S;
        if !(self.sample_period_s >= ts_lo && self.sample_period_s <= ts_hi) {
            return Err(self.err(
                label,
                "sample_period_s",
                &format!("must lie in [{ts_lo}, {ts_hi}] s"),
            ));
        }
        if let IntegratorSection::Rk4 {
            substeps,
            max_substep_s,
            bonded_substeps,
            bonded_max_substep_s,
            ..
        } = &self.integrator
        {
            if bonded_substeps.is_some() && bonded_max_substep_s.is_some() {
                return Err(self.err(
                    label,
                    "integrator",
                    "rk4 takes at most one of `bonded_substeps` and `bonded_max_substep_s`",
                ));
            }
            for (name, v) in [("substeps", substeps), ("bonded_substeps", bonded_substeps)] {
                if let Some(n) = *v
                    && !(1..=MAX_SUBSTEPS_PER_PERIOD).contains(&n)
                {
                    return Err(self.err(
                        label,
                        &format!("integrator.{name}"),
                        &format!("must lie in 1..={MAX_SUBSTEPS_PER_PERIOD}"),
                    ));
                }
            }
            for (name, v) in [
                ("max_substep_s", max_substep_s),
                ("bonded_max_substep_s", bonded_max_substep_s),
            ] {
                if let Some(h) = *v
                    && !(h.is_finite()
                        && h > 0.0
                        && self.sample_period_s / h <= MAX_SUBSTEPS_PER_PERIOD as f64)
                {
                    return Err(self.err(
                        label,
                        &format!("integrator.{name}"),
                        &format!("must be > 0 and >= sample_period_s / {MAX_SUBSTEPS_PER_PERIOD}"),
                    ));
                }
            }
        }
        let (shape, mass, inertia) = match &self.object {
            ObjectSection::Box {
                size_m,
                mass_kg,
                inertia_kgm2,
            } => (
                Shape::Box {
                    size_m: Vector3::from(*size_m),
                },
                *mass_kg,
                *inertia_kgm2,
            ),
            ObjectSection::Sphere {
                radius_m,
                mass_kg,
                inertia_kgm2,
            } => (
                Shape::Sphere {
                    radius_m: *radius_m,
                },
                *mass_kg,
                *inertia_kgm2,
            ),
        };
        let wrap = |e: PlantError| match e {
            PlantError::Config(m) => PlantError::Scenario {
                file: label.into(),
                msg: m,
            },
            o => o,
        };
        let object =
            ObjectParams::new(shape, mass, inertia.map(Vector3::from), false).map_err(wrap)?;
        let c = &self.contact;
        let contact = ContactParams {
            mu: c.mu,
            friction_enforced: c.friction_enforced,
            k_n: c.k_n_N_per_m,
            exponent: c.exponent,
            c_r: c.c_r_s_per_m,
            k_t: c.k_t_N_per_m,
            d_t: c.d_t_Ns_per_m,
        };
        contact.validate().map_err(wrap)?;
        let g = &self.gravity;
        let dir = Vector3::from(g.direction);
        if !(g.acceleration_m_per_s2.is_finite() && g.acceleration_m_per_s2 >= 0.0) {
            return Err(self.err(
                label,
                "gravity.acceleration_m_per_s2",
                "must be finite and >= 0",
            ));
        }
        // Scaled by its largest entry before the norm: [1e300, 1e300, 1e300] has
        // an infinite norm and would normalise to zero.
        let amax = dir.amax();
        if !(dir.iter().all(|v| v.is_finite()) && amax > 0.0) {
            return Err(self.err(
                label,
                "gravity.direction",
                "must be a finite non-zero vector",
            ));
        }
        let dir = dir / amax;
        let Rp = self.paper_frame.frame().R_palm_paper;
        let rot6 = |w: &[f64; 6]| {
            let f = Rp * Vector3::new(w[0], w[1], w[2]);
            let t = Rp * Vector3::new(w[3], w[4], w[5]);
            Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z)
        };
        let wrench = self
            .wrench
            .iter()
            .map(|w| match *w {
                WrenchSection::Step { t_s, w_N_Nm } => WrenchEvent::Step {
                    t_s,
                    w: rot6(&w_N_Nm),
                },
                WrenchSection::Ramp { t0_s, t1_s, w_N_Nm } => WrenchEvent::Ramp {
                    t0_s,
                    t1_s,
                    w: rot6(&w_N_Nm),
                },
            })
            .collect();
        // The bonded contacts' coarse substeps only without the support plane, whose
        // compliant contacts need the compliant ones (`substeps` / `max_substep_s`).
        let bonded_integrator = !self.contact.friction_enforced && self.support.is_none();
        if let IntegratorSection::Rk4 {
            compliant,
            tol_m,
            tol_rad,
            trapezoidal_max_substep_s,
            ..
        } = &self.integrator
            && *compliant != CompliantIntegrator::Trapezoidal
            && (tol_m.is_some() || tol_rad.is_some() || trapezoidal_max_substep_s.is_some())
        {
            return Err(self.err(
                label,
                "integrator",
                "tol_m, tol_rad and trapezoidal_max_substep_s belong to compliant = \"trapezoidal\"",
            ));
        }
        let integrator = match self.integrator {
            IntegratorSection::Rk4 {
                bonded_substeps: Some(n),
                ..
            } if bonded_integrator => Integrator::Rk4Substeps(n),
            IntegratorSection::Rk4 {
                bonded_max_substep_s: Some(h),
                ..
            } if bonded_integrator => Integrator::Rk4MaxSubstep(h),
            IntegratorSection::Rk4 {
                compliant: CompliantIntegrator::Trapezoidal,
                substeps,
                max_substep_s,
                tol_m,
                tol_rad,
                trapezoidal_max_substep_s,
                ..
            } if self.contact.friction_enforced && self.support.is_none() => {
                // RK4's keys stay valid for the runs that use them (the support plane)
                match (substeps, max_substep_s) {
                    (Some(n), None) => Integrator::Rk4Substeps(n),
                    (None, Some(h)) => Integrator::Rk4MaxSubstep(h),
                    _ => {
                        return Err(self.err(
                            label,
                            "integrator",
                            "rk4 needs exactly one of `substeps` and `max_substep_s`",
                        ));
                    }
                }
                .validate()?;
                let tol_m = tol_m.unwrap_or(DEFAULT_TRAPEZOIDAL_TOL_M);
                Integrator::Trapezoidal {
                    tol_m,
                    tol_rad: tol_rad.unwrap_or(tol_m / (0.1 * self.hand.length_scale)),
                    h_max_s: trapezoidal_max_substep_s.unwrap_or(0.5 * self.sample_period_s),
                }
            }
            IntegratorSection::Rk4 {
                substeps: Some(n),
                max_substep_s: None,
                compliant: CompliantIntegrator::Ros2,
                ..
            } if n >= 1 && self.contact.friction_enforced => {
                Integrator::Ros2MaxSubstep(self.sample_period_s / n as f64)
            }
            IntegratorSection::Rk4 {
                substeps: None,
                max_substep_s: Some(h),
                compliant: CompliantIntegrator::Ros2,
                ..
            } if self.contact.friction_enforced => Integrator::Ros2MaxSubstep(h),
            IntegratorSection::Rk4 {
                substeps: Some(n),
                max_substep_s: None,
                ..
            } => Integrator::Rk4Substeps(n),
            IntegratorSection::Rk4 {
                substeps: None,
                max_substep_s: Some(h),
                ..
            } => Integrator::Rk4MaxSubstep(h),
            IntegratorSection::Rk4 { .. } => {
                return Err(self.err(
                    label,
                    "integrator",
                    "rk4 needs exactly one of `substeps` and `max_substep_s`",
                ));
            }
            IntegratorSection::Dp45 {
                rtol,
                atol,
                h_max_s,
                h_min_s,
            } => Integrator::Dp45 {
                rtol,
                atol,
                h_max_s,
                h_min_s,
            },
        };
        if matches!(integrator, Integrator::Rk4Substeps(0)) {
            return Err(self.err(
                label,
                if !bonded_integrator {
                    "integrator.substeps"
                } else {
                    "integrator.bonded_substeps (or substeps)"
                },
                "must be >= 1",
            ));
        }
        let s = &self.sensors;
        let cfg = PlantConfig {
            object,
            contact,
            gravity_P_m_per_s2: Rp * dir.normalize() * g.acceleration_m_per_s2,
            joint_damping_Nms_per_rad: self.hand.joint_damping_Nms_per_rad,
            joint_armature_kgm2: self.hand.joint_armature_kgm2,
            wrench,
            integrator,
            tactile: TactileNoise {
                std_m: s.tactile_noise_std_m,
                bias_F_m: Vector3::from(s.tactile_bias_m),
                seed: s.seed,
            },
            disturbance_rise_time_s: self.disturbance_rise_time_s,
            // placed under the initial object by `Scenario::build`
            support: None,
        };
        let tr = self.disturbance_rise_time_s;
        if !(tr.is_finite() && tr >= 0.0) {
            return Err(self.err(label, "disturbance_rise_time_s", "must be finite and >= 0"));
        }
        if let Some(sup) = &self.support {
            if !(sup.mu.is_finite() && sup.mu >= 0.0) {
                return Err(self.err(label, "support.mu", "must be finite and >= 0"));
            }
            if let Some(d) = sup.depth_m
                && !d.is_finite()
            {
                return Err(self.err(label, "support.depth_m", "must be finite"));
            }
            if cfg.gravity_P_m_per_s2 == Vector3::zeros() {
                return Err(self.err(
                    label,
                    "support",
                    "the support plane is normal to gravity: it needs gravity.acceleration_m_per_s2 > 0",
                ));
            }
            if integrator.linearises_contacts() {
                return Err(self.err(
                    label,
                    "support",
                    "the support plane's contacts are not in ROS2's linearisation: integrate with integrator.compliant = \"rk4\" (the plant FMU: implicit_contacts = false)",
                ));
            }
        }
        Ok(cfg)
    }

    fn grasp_spec(&self) -> GraspSpec {
        let g = &self.grasp;
        GraspSpec {
            paper_frame: self.paper_frame.frame(),
            task_centroid_m: Vector3::from(g.task_centroid_m),
            task_orientation_rad: Vector3::from(g.task_orientation_rad),
            object_position_m: g.object_position_m.map(Vector3::from),
            finger_spacing_m: g.finger_spacing_m,
            thumb_offset_m: g.thumb_offset_m,
            normal_force_N: g.normal_force_N,
            q_seed_rad: g.q_seed_rad.clone(),
        }
    }
}

/// A built scenario: the model, the initial state and what the grasp matched.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub file: ScenarioFile,
    pub model: PlantModel,
    pub initial: PlantState,
    pub grasp: GraspReport,
}

impl Scenario {
    /// Names of the embedded scenarios.
    pub fn names() -> impl Iterator<Item = &'static str> {
        EMBEDDED.iter().map(|(n, _)| *n)
    }

    /// Builds an embedded scenario by name.
    pub fn by_name(name: &str) -> Result<Self, PlantError> {
        let text = ScenarioFile::embedded(name).ok_or_else(|| PlantError::Scenario {
            file: name.into(),
            msg: format!(
                "no embedded scenario of that name (known: {})",
                Self::names().collect::<Vec<_>>().join(", ")
            ),
        })?;
        Self::from_toml(text, &format!("{name}.toml"))
    }

    /// Loads and builds a scenario file ([`read_scenario_text`]).
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, PlantError> {
        let p = path.as_ref();
        let label = p.display().to_string();
        let text = read_scenario_text(p)?;
        Self::from_toml(&text, &label)
    }

    /// Parses and builds from TOML text (`label` names it in errors).
    pub fn from_toml(text: &str, label: &str) -> Result<Self, PlantError> {
        Self::build(ScenarioFile::parse(text, label)?, label)
    }

    /// The same scenario with the other contact model (the plant FMU's
    /// `friction_enforced`): rebuilt from its file, so the integrator follows the
    /// contact model (`integrator.bonded_substeps`).
    pub fn with_friction_enforced(&self, on: bool) -> Result<Self, PlantError> {
        let mut file = self.file.clone();
        file.contact.friction_enforced = on;
        let label = file.name.clone();
        Self::build(file, &label)
    }

    /// Builds from a parsed file: hand model, plant model, IK initial grasp.
    pub fn build(file: ScenarioFile, label: &str) -> Result<Self, PlantError> {
        let mut cfg = file.plant_config(label)?;
        let hand = HandModel::allegro(&file.hand_config()).map_err(|e| PlantError::Scenario {
            file: label.into(),
            msg: format!("hand: {e}"),
        })?;
        let grasp = solve_grasp(&hand, &cfg.object.shape, &cfg.contact, &file.grasp_spec())
            .map_err(|e| PlantError::Scenario {
                file: label.into(),
                msg: match e {
                    PlantError::Config(m) => m,
                    o => o.to_string(),
                },
            })?;
        if let Some(sup) = &file.support {
            let depth = sup
                .depth_m
                .unwrap_or(SUPPORT_DEPTH_PER_LENGTH_SCALE_M * file.hand.length_scale);
            let o = &grasp.object;
            let plane = SupportPlane::below(
                &cfg.object.shape,
                &o.p_P_m,
                o.q_PO.to_rotation_matrix().matrix(),
                &(-cfg.gravity_P_m_per_s2),
                depth,
                sup.mu,
            )
            .map_err(|e| PlantError::Scenario {
                file: label.into(),
                msg: e.to_string(),
            })?;
            cfg.support = Some(plane);
        }
        let model = PlantModel::new(cfg, HandKind::Allegro(Box::new(hand))).map_err(|e| {
            PlantError::Scenario {
                file: label.into(),
                msg: e.to_string(),
            }
        })?;
        let nj = model.n_joints();
        // The initial grasp is the compliant equilibrium the IK solved for, built and
        // reported (t = 0, before any input) with compliant contacts whatever the
        // contact mode: bonded contacts take over from the first step.
        let compliant = model.with_friction_enforced(true);
        let initial = compliant.initial_state(&grasp.q, &vec![0.0; nj], grasp.object)?;
        let mut report = grasp.report;
        report.penetration_m = initial.reports.iter().map(|r| r.penetration_m).collect();
        report.normal_force_N = initial.reports.iter().map(|r| r.f_C_N.z).collect();
        if let Some(i) = initial.reports.iter().position(|r| !r.active) {
            return Err(PlantError::Scenario {
                file: label.into(),
                msg: format!("grasp: contact {i} is not touching the object in the initial grasp"),
            });
        }
        Ok(Self {
            file,
            model,
            initial,
            grasp: report,
        })
    }

    /// The holding controller of the file's `[hold]` gains, for the initial state.
    pub fn holding_controller(&self) -> Result<HoldingController, PlantError> {
        HoldingController::hold_state(
            &self.model,
            &self.initial,
            self.file.hold.kp_Nm_per_rad,
            self.file.hold.kd_Nms_per_rad,
            self.file.hold.squeeze_scale,
        )
    }

    /// Number of sample periods in the scenario's duration.
    pub fn n_periods(&self) -> usize {
        (self.file.duration_s / self.file.sample_period_s).round() as usize
    }
}
