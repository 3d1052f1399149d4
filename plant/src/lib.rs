//! Hand-object plant: dynamics, contact, sensors, integrators, scenarios.
//!
//! The plant the blind-grasping controller (Shaw-Cortez et al., RA-L 2018) is tested
//! against. It integrates the hand (2) `M_h q̈ + C_h q̇ + g = u − J_hᵀ f_c − b q̇` with
//! the `hand-model` crate as truth, and the object (3) `M_o ẍ_o + C_o ẋ_o = G f_c + w_e`
//! as a Newton–Euler rigid body with a unit quaternion. Fingertip contacts are
//! compliant (Hunt–Crossley normal) with a stick-anchor tangential spring and a Coulomb
//! cap, so that an object inside the friction cones (1) stays put and one outside them
//! slips. See [`contact`] for the model and `plant/README.md` for the choices made.
//!
//! - [`PlantModel`] is constant (`&self`), [`PlantState`] mutable (`&mut`) plain data
//!   (serde), [`PlantWorkspace`] the step's buffers, kept by the caller beside the
//!   state: `model.step(&mut state, &mut ws, &input, dt)`.
//! - [`PlantModel::step`] advances by any dt with fixed-step RK4 substeps
//!   (deterministic, allocation-free), the linearly implicit ROS2 for stiff compliant
//!   contacts ([`rosenbrock`], opt-in, as deterministic), its adaptive trapezoidal
//!   variant that keeps the contact modes and the restitution ([`trapezoidal`], the
//!   shipped scenarios' default for compliant contacts) or the adaptive
//!   Dormand–Prince 5(4) reference.
//! - [`scenario::Scenario`] loads the TOML scenario files (`examples/scenarios/`),
//!   embedded by name or read from a path, and builds the model and an initial grasp
//!   from an inverse-kinematics solve.
//! - [`hold::HoldingController`]: a joint-space PD + gravity + squeeze helper.
//!
//! No FMI here. SI units inside; units are in names at the boundaries.

#![allow(non_snake_case)]
// Index loops mirror the equations (state component j, stage l).
#![allow(clippy::needless_range_loop)]

pub mod bond;
pub mod contact;
mod contact_lin;
pub mod export;
pub mod frames;
pub mod grasp;
pub mod hand;
pub mod hold;
pub mod model;
pub mod object;
pub mod rosenbrock;
pub mod trapezoidal;
/// The seeded generator of the sensor noise (SplitMix64, shared with
/// `hand-model`).
pub use hand_model::rng;
pub mod scenario;

pub use contact::{ContactParams, ContactReport, Mode};
pub use hand::{HandKind, PointFingers};
pub use hold::HoldingController;
pub use model::{
    ContactState, DIVERGENCE_REFINEMENTS, Integrator, PlantConfig, PlantInput, PlantModel,
    PlantState, PlantWorkspace, SUPPORT_DAMPING_RATIO, StepInfo, SupportContactState, SupportPlane,
    TactileNoise, WrenchEvent, rise_scale, smooth_step,
};
pub use object::{ObjectParams, ObjectState, Shape};
pub use scenario::{Scenario, ScenarioFile};

/// Errors of the plant.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// A configuration value is invalid; the string names the field and why.
    #[error("invalid plant configuration: {0}")]
    Config(String),
    /// A scenario file could not be read or parsed; names the file and the field.
    #[error("scenario {file}: {msg}")]
    Scenario { file: String, msg: String },
    /// A per-step input or state vector has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// A per-step input or state value is NaN or infinite.
    #[error("{0} is not finite")]
    NonFinite(String),
    /// The integration failed (state left unchanged).
    #[error("integration failed: {0}")]
    Diverged(&'static str),
    /// The initial grasp could not be constructed.
    #[error("initial grasp: {0}")]
    Grasp(String),
    /// An error of the hand model.
    #[error(transparent)]
    Hand(#[from] hand_model::HandError),
}
