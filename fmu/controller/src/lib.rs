//! `libBlindGraspController.so`, the FMI 3.0 Co-Simulation binary of `BlindGraspController`: every
//! `fmi3*` function of `fmi3Functions.h` over the model library `blind-grasp-controller-model`,
//! which it re-exports (so tests and examples reach the model's value
//! references and packaging functions through this crate too).
#![allow(non_snake_case)] // the lib name is the FMI model identifier

pub use blind_grasp_controller_model::*;

fmi_layer::export_fmi3_functions!(blind_grasp_controller_model::BlindGraspController);
