//! The FMI 3.0 Co-Simulation front end: the model description of a table
//! ([`description`]), the mode state machine over the core ([`instance`]), the
//! bodies of the `fmi3*` entry points ([`ffi`]) and the macro that exports them
//! from a cdylib ([`crate::export_fmi3_functions!`]), and the FMI-LS-BUS
//! terminal and manifest files of an FMU with bus terminals ([`terminals`]).

pub mod description;
mod exports;
pub mod ffi;
pub mod instance;
pub mod terminals;

pub use instance::{Func, Instance, Mode};
