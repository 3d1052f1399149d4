//! `grasp-master`: the co-simulation master loop and its traits, without any FMI
//! library (the importer `grasp-fmi` implements the traits over the FMUs, the
//! linked baseline `examples/paper_linked.rs` over the math crates).
//!
//! - [`hand::Hand`]: what the controller sees of a hand (the plant FMU, the plant
//!   linked as a library).
//! - [`controller::SampledController`]: a controller updated once per tick (the
//!   controller FMU, the control law linked as a library).
//! - [`closed_loop::run_closed_loop`]: the master loop (integer ticks,
//!   Gauss–Seidel), recording every output each tick ([`record::Recording`], CSV;
//!   a sink that reads fewer columns, the run's summary, has only those read:
//!   [`record::RowSink::wants`]),
//!   with a [`closed_loop::Checkpoint`] for a run split across processes.
//! - [`schedule::TickGrid`]: t_k = t0 + k·T_s, never accumulated.
//! - [`tactile::TactileTable`]: a precomputed tactile measurement perturbation
//!   (noise, bias, stale samples) between the hand's p_fc and the controller.
//! - [`input`]: checked reads of every input file; [`error::RunnerError`]: the one
//!   error type of the runner's crates.
#![deny(clippy::unwrap_used)]

pub mod closed_loop;
pub mod controller;
#[cfg(windows)]
pub mod ctrl_c;
pub mod error;
pub mod hand;
pub mod input;
pub mod record;
pub mod schedule;
pub mod tactile;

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
    // this crate is runner/master/ of the source tree
    let tree = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel);
    if tree.exists() { tree } else { here }
}

pub use closed_loop::{RunOptions, run_closed_loop};
pub use controller::SampledController;
pub use error::{FmiStatus, Result, RunnerError};
pub use hand::{Hand, HandDims, SensorSample};
pub use record::Recording;
pub use schedule::TickGrid;
