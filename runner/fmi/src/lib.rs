//! `grasp-fmi`: the FMI 3.0 importer over the `fmi` crate (the project's second
//! FMI importer, next to fmpy), and the two FMUs behind the master's traits.
//!
//! - [`fmu3::Fmu3Cs`]: one FMI 3.0 Co-Simulation instance, variables by name,
//!   arrays, clocks, the spec's clock-tick call sequence ([`fmu3::Fmu3Cs::clock_tick`]);
//!   [`fmi3_raw`]: the FMU-state calls the crate does not wrap.
//! - [`import::Import`]: an imported FMU (its directory and its parsed model
//!   description); [`fmu_cache`]: the opt-in cache of extracted FMUs;
//!   [`import_cache`]: the in-process cache of imported FMUs of a long-lived runner.
//! - [`controller::ControllerFmu`]: the `BlindGraspController` FMU as a
//!   [`grasp_master::SampledController`].
//! - [`plant::PlantFmuHand`]: the `HandObjectPlant` FMU as a [`grasp_master::Hand`]
//!   (its hand scales read from the FMU's calculated parameters for the scale check).
//! - [`bus`]: the pair coupled through their CAN bus terminals (`coupling = bus`,
//!   FMI-LS-BUS 1.0): [`bus::run_bus_into`].
//! - [`archive`]: the FMI version an archive declares (an FMI 2.0 build refused by
//!   name).
#![deny(clippy::unwrap_used)]

pub mod archive;
pub mod bus;
pub mod controller;
mod coupling;
pub mod fmi3_raw;
pub mod fmu3;
pub mod fmu_cache;
pub mod import;
pub mod import_cache;
pub mod plant;

pub use bus::Coupling;
pub use controller::{ControllerConfig, ControllerFmu};
pub use fmu3::{Fmu3Cs, LoadOptions, Var, VarType};
pub use plant::{PlantConfig, PlantFmuHand};

/// File names of the two FMUs in an FMU directory (`cargo xtask fmu` output).
pub const CONTROLLER_FMU: &str = "BlindGraspController.fmu";
pub const PLANT_FMU: &str = "HandObjectPlant.fmu";
