//! The paper's discrete-time blind-grasping control law (eqs. 6–20), Shaw-Cortez et al.,
//! "Tactile-based Blind Grasping", IEEE RA-L 2018.
//!
//! Layers:
//! - pure math on nalgebra types, one module per equation group: [`geometry`] (6), (7),
//!   S(γ), P(x), Ĝ (10), contact frames; [`friction`] (μ̃, Λ(μ̃′), SOC margin);
//!   [`pid`] (12); [`qp`] (20) with (14), (17), (18) and its fallback, solved by the
//!   certified active-set method of [`active_set`] (clarabel as fallback); [`law`] laws A
//!   (11)+(13) and B/C (19) on a [`GraspSample`];
//! - [`Controller`]: the thin layer that turns [`hand_model::HandSensors`] into a
//!   [`GraspSample`] with the hand model.
//!
//! Allocation: every buffer is allocated at construction; `step`/`tick` allocate nothing
//! themselves. A tick answered by the active-set solver allocates nothing at all;
//! clarabel 0.11.1's `solve` (exact cone, fallback) does a few small internal
//! allocations of its own (its timer map); the test `tests/alloc.rs` measures both.

#![allow(non_snake_case)]

pub mod active_set;
pub mod controller;
pub mod demo;
pub mod error;
pub mod friction;
pub mod geometry;
pub mod law;
pub mod params;
pub mod pid;
pub mod qp;

pub use controller::Controller;
pub use error::{InputError, ParamError};
pub use friction::FrictionModel;
pub use law::{
    ControlCore, ControlLaw, ControllerState, Diagnostics, GraspSample, QpWarmStart, TickOutput,
    TickStatus,
};
pub use params::{ControllerParams, LawKind, SafeOutput, TorqueLimits};
pub use pid::{IntegralStop, PidState};
pub use qp::{CostKind, QpFailure, QpMethod, QpReport, QpSettings, QpStatus};
