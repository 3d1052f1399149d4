//! `libHandObjectPlant.so`, the FMI 3.0 Co-Simulation binary of `HandObjectPlant`: every
//! `fmi3*` function of `fmi3Functions.h` over the model library `hand-object-plant-model`,
//! which it re-exports (so tests and examples reach the model's value
//! references and packaging functions through this crate too).
#![allow(non_snake_case)] // the lib name is the FMI model identifier

pub use hand_object_plant_model::*;

fmi_layer::export_fmi3_functions!(hand_object_plant_model::HandObjectPlant);
