//! `HandObjectPlant` as an FMI 2.0 Co-Simulation FMU (`libHandObjectPlant_fmi2.so`, packaged
//! as `binaries/linux64/HandObjectPlant.so`): every function of `fmi2Functions.h` over the
//! model library `hand-object-plant-model`, the same model type and variable table as the
//! FMI 3.0 build (`fmi_layer::fmi2` documents the mapping). The model library
//! renders its FMI 2.0 modelDescription (`model_description_xml_fmi2`).
#![allow(non_snake_case)] // the lib name is the FMI model identifier + `_fmi2`

pub use hand_object_plant_model as model;

fmi_layer::export_fmi2_functions!(hand_object_plant_model::HandObjectPlant);
