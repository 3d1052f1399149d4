//! The hand's configuration as data: the four Allegro fingers, which joints of each
//! are actuated and where the others are locked, the length and mass scales, and the
//! parameter perturbation of an estimate model.

use crate::{HOME_FINGER_DEG, HOME_THUMB_DEG, HandError, params};

/// The four Allegro fingers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FingerName {
    Index,
    Middle,
    Ring,
    Thumb,
}

impl FingerName {
    /// All four, in Allegro joint-number order.
    pub const ALL: [FingerName; 4] = [
        FingerName::Index,
        FingerName::Middle,
        FingerName::Ring,
        FingerName::Thumb,
    ];

    /// Allegro number of the finger's first joint (index 0, middle 4, ring 8, thumb 12).
    pub fn first_joint(self) -> usize {
        4 * params::finger_slot(self)
    }

    /// Home pose of this finger's four joints [rad] (plant/README.md).
    pub fn home_angles_rad(self) -> [f64; 4] {
        let d = if self == FingerName::Thumb {
            HOME_THUMB_DEG
        } else {
            HOME_FINGER_DEG
        };
        d.map(f64::to_radians)
    }
}

/// Which joints of one finger are actuated (exactly three, so that m = 3n holds and
/// J_h is square) and the angles at which the others are locked.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingerSelection {
    pub finger: FingerName,
    /// Indices 0..4 of the finger's own joints (index: j0..j3; thumb: j12..j15 → 0..3)
    /// that are actuated, in increasing order.
    pub actuated: [usize; 3],
    /// Angle [rad] of each of the finger's four joints used when that joint is locked
    /// (entries of actuated joints are ignored).
    pub locked_angles_rad: [f64; 4],
}

impl FingerSelection {
    /// The paper-default selection of one finger: joints {0, 1, 2} actuated (j0–j2,
    /// or j12–j14 on the thumb), the fourth locked; `locked_angles_rad` holds the whole
    /// home pose (so [`HandConfig::nominal_q`] is the home pose).
    pub fn paper_default(finger: FingerName) -> Self {
        Self {
            finger,
            actuated: [0, 1, 2],
            locked_angles_rad: finger.home_angles_rad(),
        }
    }
}

/// Hand configuration: which fingers, the length scale and the mass scale.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandConfig {
    /// Length scale factor (1 = real Allegro, 10 = the paper's simulation).
    pub length_scale: f64,
    /// Mass scale factor of the links (1 = the real hand's masses; the shipped
    /// paper-sim scenario uses 10, see plant/README.md).
    pub mass_scale: f64,
    /// The fingers in contact order (contact i belongs to `fingers[i]`).
    pub fingers: Vec<FingerSelection>,
}

impl HandConfig {
    /// The paper's default: index, middle, thumb; {j0, j1, j2} on index and middle
    /// (j3 locked), {j12, j13, j14} on the thumb (j15 locked). Locked joints at the
    /// home pose (j3 = 45°, j15 = 45°), masses kept (`mass_scale` 1).
    pub fn paper_default(length_scale: f64) -> Self {
        Self {
            length_scale,
            mass_scale: 1.0,
            fingers: [FingerName::Index, FingerName::Middle, FingerName::Thumb]
                .into_iter()
                .map(FingerSelection::paper_default)
                .collect(),
        }
    }

    /// Four fingers: index, middle, ring, thumb (n = 4, m = 12), paper-style selection.
    pub fn four_finger(length_scale: f64) -> Self {
        Self {
            length_scale,
            mass_scale: 1.0,
            fingers: [
                FingerName::Index,
                FingerName::Middle,
                FingerName::Ring,
                FingerName::Thumb,
            ]
            .into_iter()
            .map(FingerSelection::paper_default)
            .collect(),
        }
    }

    /// Parses a configuration from JSON (unknown fields rejected) and validates it.
    pub fn from_json(s: &str) -> Result<Self, HandError> {
        let c: Self = serde_json::from_str(s).map_err(|e| HandError::Config(e.to_string()))?;
        c.validate()?;
        Ok(c)
    }

    /// Checks the configuration; errors name the offending field. (Joint-limit checks of
    /// the locked angles need the parameters and happen in [`crate::HandModel::allegro`].)
    pub fn validate(&self) -> Result<(), HandError> {
        let cfg = |s: String| Err(HandError::Config(s));
        if !(self.length_scale.is_finite() && self.length_scale > 0.0) {
            return cfg(format!(
                "length_scale must be finite and > 0, got {}",
                self.length_scale
            ));
        }
        if !(self.mass_scale.is_finite() && self.mass_scale > 0.0) {
            return cfg(format!(
                "mass_scale must be finite and > 0, got {}",
                self.mass_scale
            ));
        }
        if self.fingers.is_empty() {
            return cfg("fingers must not be empty".into());
        }
        for (i, f) in self.fingers.iter().enumerate() {
            if let Some(k) = self.fingers[..i].iter().position(|g| g.finger == f.finger) {
                return cfg(format!(
                    "fingers[{i}].finger: duplicate finger {:?} (also fingers[{k}])",
                    f.finger
                ));
            }
            let a = f.actuated;
            if !(a[0] < a[1] && a[1] < a[2] && a[2] < 4) {
                return cfg(format!(
                    "fingers[{i}].actuated must be strictly increasing joint indices in 0..4, got {a:?}"
                ));
            }
            for (k, x) in f.locked_angles_rad.iter().enumerate() {
                if !x.is_finite() {
                    return cfg(format!(
                        "fingers[{i}].locked_angles_rad[{k}] is not finite ({x})"
                    ));
                }
            }
        }
        Ok(())
    }

    /// The angles stored in `locked_angles_rad` at the actuated joints, in q order (for
    /// the default configurations: the home pose in plant/README.md).
    pub fn nominal_q(&self) -> Vec<f64> {
        self.fingers
            .iter()
            .flat_map(|f| f.actuated.map(|a| f.locked_angles_rad[a]))
            .collect()
    }
}

/// Parameter perturbation for an estimate model (the controller's Ĵ_h, ĝ): every
/// length (joint offsets, CoMs, p_ft) is multiplied by `1 + length_rel·u` and every
/// mass (with its inertia) by `1 + mass_rel·u`, with independent u uniform in [−1, 1]
/// drawn deterministically from `seed`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Perturbation {
    /// Relative length error bound, in [0, 1).
    pub length_rel: f64,
    /// Relative mass error bound, in [0, 1).
    pub mass_rel: f64,
    /// Seed of the deterministic generator.
    pub seed: u64,
}
