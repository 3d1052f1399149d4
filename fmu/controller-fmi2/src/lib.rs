//! `BlindGraspController` as an FMI 2.0 Co-Simulation FMU: every function of
//! `fmi2Functions.h`, from the same model type and variable table as the FMI 3.0
//! build (`fmi_layer::fmi2` documents the mapping).

#![allow(non_snake_case)]

/// The model identifier (the packaged binary is `binaries/linux64/BlindGraspController.so`).
pub const MODEL_IDENTIFIER: &str = "BlindGraspController";

/// The FMI 2.0 `modelDescription.xml` of this binary.
pub fn model_description_xml() -> String {
    BlindGraspController::model_description_xml_fmi2()
}

/// `documentation/index.html` (shared with the FMI 3.0 build).
pub fn documentation_html() -> String {
    BlindGraspController::documentation_html()
}

type Model = BlindGraspController::BlindGraspController;
fmi_layer::export_fmi2_functions!(Model);
