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
//!
//! # Files
//!
//! - [`vr`]: value references; [`types`]: units and enumerations (items in
//!   [`law`], [`friction_cone`], [`cost`], [`tangent_reference`]);
//! - `params`: the sizes [`N`], [`M`], the parameters as set ([`RawParams`])
//!   and their checks;
//! - `state`: a tick's [`Outputs`] and [`TickInputs`], the [`Pending`] tick and
//!   the model state [`ControllerFmuState`];
//! - `model`: [`BlindGraspController`], its tick logic and its `FmuModel`
//!   implementation;
//! - `table`: the variable table; `docs`: the documentation page;
//!   [`status`]: the `solver_status` codes.

pub mod bus;
mod docs;
mod model;
mod params;
mod state;
pub mod status;
mod table;
pub mod types;
pub mod vr;

pub use model::{BlindGraspController, Note};
pub use params::{M, MIN_SAMPLE_PERIOD, N, NO_LIMIT, RawParams};
pub use state::{ControllerFmuState, Outputs, Pending, TickInputs};
pub use types::{cost, friction_cone, law, tangent_reference};

fmi_layer::describe_fmu!(BlindGraspController, "BlindGraspController");
fmi_layer::impl_fmi2!(BlindGraspController);
