//! `BlindGraspController` as an FMI 2.0 Co-Simulation FMU (`libBlindGraspController_fmi2.so`, packaged
//! as `binaries/linux64/BlindGraspController.so`): every function of `fmi2Functions.h` over the
//! model library `blind-grasp-controller-model`, the same model type and variable table as the
//! FMI 3.0 build (`fmi_layer::fmi2` documents the mapping). The model library
//! renders its FMI 2.0 modelDescription (`model_description_xml_fmi2`).
#![allow(non_snake_case)] // the lib name is the FMI model identifier + `_fmi2`

pub use blind_grasp_controller_model as model;

fmi_layer::export_fmi2_functions!(blind_grasp_controller_model::BlindGraspController);
