//! `grasp-runner`: the co-simulation master over the `fmi` crate (the project's
//! second FMI importer, next to fmpy), and later the HIL runner.
//!
//! - [`fmu3::Fmu3Cs`]: one FMI 3.0 Co-Simulation instance, variables by name,
//!   arrays, clocks, the spec's clock-tick call sequence ([`fmu3::Fmu3Cs::clock_tick`]).
//! - [`hand::Hand`]: what the controller sees of a hand; [`hand::PlantFmuHand`] over
//!   the `HandObjectPlant` FMU (a CAN hand implements it for HIL).
//! - [`controller::SampledController`]: a controller updated once per tick;
//!   [`controller::ControllerFmu`] over the `BlindGraspController` FMU.
//! - [`master::run_closed_loop`]: the master loop (integer ticks, Gauss–Seidel),
//!   recording every output each tick ([`record::Recording`], CSV).
//! - [`hil`]: the HIL runner, the controller driving an Allegro hand over CAN
//!   (`allegro_can` transports), its mapping file ([`hil_map`]) and CLI ([`hil_cli`]).
//! - [`replay`]: the 3D replay page (self-contained HTML, three.js) of a recording.
//! - [`paper`]: one run of the FMU pair and the paper job (table, CSVs, figures
//!   via the dependency-free [`svg`] module).
//!
//! **Hook for "linked directly as libraries"** (the performance baseline): implement
//! [`controller::SampledController`] over the control-law crate and [`hand::Hand`]
//! over the plant crate, then call [`master::run_closed_loop`] with the same
//! [`master::RunOptions`]: the loop, recorder and tick grid are shared, so the
//! timing difference to [`paper::run_pair`] is the FMI overhead. The master loop
//! does not use the math crates (only [`replay`]'s geometry does), so that glue
//! lives with its user (a benchmark or an example).
#![deny(clippy::unwrap_used)]

pub mod config;
pub mod controller;
pub mod error;
pub mod experiments;
pub mod fmi3_raw;
pub mod fmu3;
pub mod fmu_cache;
pub mod hand;
pub mod hil;
pub mod hil_cli;
pub mod hil_map;
pub mod input;
pub mod master;
pub mod paper;
pub mod record;
pub mod replay;
pub mod resume;
pub mod schedule;
pub mod svg;

/// The default FMU directory: `$FMU_DIR` if set; else `target/fmu` in the
/// current directory if it exists; else `target/fmu` of the source tree this
/// binary was built from (so the commands work from any directory).
pub fn default_fmu_dir() -> std::path::PathBuf {
    if let Some(d) = std::env::var_os("FMU_DIR").filter(|d| !d.is_empty()) {
        return d.into();
    }
    project_path("target/fmu")
}

/// `rel` in the current directory if it exists there, else in the source tree
/// this binary was built from (the defaults of paths that ship with the project).
pub fn project_path(rel: &str) -> std::path::PathBuf {
    let here = std::path::PathBuf::from(rel);
    if here.exists() {
        return here;
    }
    let tree = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(rel);
    if tree.exists() { tree } else { here }
}

pub use controller::{ControllerConfig, ControllerFmu, SampledController};
pub use error::{Result, RunnerError};
pub use fmu3::{Fmu3Cs, LoadOptions, Var, VarType};
pub use hand::{Hand, HandDims, PlantConfig, PlantFmuHand, SensorSample};
pub use master::{RunOptions, run_closed_loop};
pub use record::Recording;
pub use schedule::TickGrid;
