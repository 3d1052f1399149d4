//! Allegro Hand kinematic and dynamic model: frames, Jacobians, M_h, Coriolis, gravity.
//!
//! Frames (monogram notation in names):
//! - `P`: the palm / inertial frame (the URDF `palm_link`). Fingers point along +z,
//!   flexion curls the tips toward +x, the index finger is on +y.
//! - `F_i`: the fingertip base frame of finger i: the frame of the distal link that
//!   carries the hemispherical tip (URDF `link_3.0`, `link_7.0`, `link_11.0`,
//!   `link_15.0`, after the locked joint(s)). `p_ft` is the fixed vector F_i → tip
//!   centre, `(0, 0, 0.0267)` (fingers) or `(0, 0, 0.0423)` (thumb) times the length
//!   scale.
//!
//! Equation (2) of the paper: `M_h(q) q̈ + C_h(q, q̇) q̇ + g(q) = u − J_hᵀ f_c + τ_e`,
//! with `g(q) = ∂V/∂q` the generalised gravity force (so gravity *compensation* adds
//! `+g` to the command, as the paper's `+ĝ` in (11) and (19)).
//!
//! Joint conventions: q holds the actuated joints finger by finger, in the order of
//! [`HandConfig::fingers`], three per finger in increasing joint order: finger i owns
//! `q[3i..3i+3]`. Angles and signs are the URDF's (`joint_0.0` … `joint_15.0`):
//! finger j0 about +z of its base (ab/adduction), j1–j3 about +y (positive flexion
//! curls toward +x, the palm side); thumb j12 about −x, j13 about +z, j14 and j15
//! about +y. Locked joints sit at [`FingerSelection::locked_angles_rad`] and their links
//! are merged into the composite rigid body of the preceding actuated joint.
//!
//! Parameter sources: see the `params` module (kinematics from the URDF, masses and
//! inertias from Drake's SPD set, centres of mass from MuJoCo menagerie). Lengths are
//! multiplied by `length_scale`, masses by `mass_scale`, inertias by
//! `mass_scale · length_scale²`.
//!
//! The crate root holds the public API that the control law and the plant are written
//! against (re-exported from the files below). Everything is SI inside (m, kg, rad, N,
//! N m). Per-tick calls (`forward_kinematics`, Jacobians, `mass_matrix`, `coriolis`,
//! `gravity_torques`, `forward_dynamics`) allocate nothing and never panic.
//!
//! Files: `config.rs` (fingers, joint selection, scales, perturbation: the
//! configuration as data), `model.rs` ([`HandModel`] built from the parameters, its
//! sizes and limits, [`HandWorkspace`]), `kinematics.rs` (forward kinematics, J_h,
//! point Jacobians), `dynamics.rs` (M_h, C_h q̇, g(q), forward and inverse dynamics),
//! `chain.rs` (one finger's chain of composite bodies), `chol3.rs` ([`Chol3`]), `ik.rs`,
//! `params.rs` (the parameter file), `rng.rs`, `sensors.rs` ([`HandSensors`]).

#![allow(non_snake_case)]
// Index loops mirror the equations (joint j, body b); iterator forms obscure them.
#![allow(clippy::needless_range_loop)]

mod chain;
mod chol3;
mod config;
mod dynamics;
mod ik;
mod kinematics;
mod model;
mod params;
pub mod rng;
mod sensors;

pub use chain::FingerFrames;
pub use chol3::Chol3;
pub use config::{FingerName, FingerSelection, HandConfig, Perturbation};
pub use ik::{IkOptions, IkSolution};
pub use model::{BodyExport, ChainExport, HandModel, HandWorkspace, pose_arrays};
pub use sensors::HandSensors;

use chain::{Chain, FingerState};
use model::{check_finite, check_len};

/// The parameter file shipped with the crate (`hand/data/allegro_params.json`,
/// the Allegro link lengths, masses and inertias), embedded at compile time.
pub const ALLEGRO_PARAMS_JSON: &str = include_str!("../data/allegro_params.json");

/// Fingertip hemisphere radius of the real Allegro Hand [m] (Allegro data sheet).
pub const FINGERTIP_RADIUS_M: f64 = 0.012;

/// Home pose of index/middle/ring [deg] (j0, j1, j2, j3) (plant/README.md).
pub const HOME_FINGER_DEG: [f64; 4] = [0.0, -10.0, 45.0, 45.0];
/// Home pose of the thumb [deg] (j12, j13, j14, j15) (plant/README.md).
pub const HOME_THUMB_DEG: [f64; 4] = [60.0, 25.0, 15.0, 45.0];

/// Errors of the hand model. Construction validates everything; per-tick calls only
/// fail on bad input (wrong length, non-finite values).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandError {
    /// A configuration field is invalid; the string names the field and why.
    #[error("invalid hand configuration: {0}")]
    Config(String),
    /// The parameter file could not be read or parsed.
    #[error("hand parameter data: {0}")]
    Params(String),
    /// A per-tick input has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// A per-tick input is NaN or infinite.
    #[error("{0} is not finite")]
    NonFinite(&'static str),
}
