//! Stand-in for FMU crates that do not expose the packaging contract yet.
//! Remove a module here as soon as its crate has `MODEL_IDENTIFIER` and
//! `model_description_xml()`, and point `fmus.rs` at the crate.

pub mod clocked_gain {
    pub const MODEL_IDENTIFIER: &str = "ClockedGain";

    pub fn model_description_xml() -> String {
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ClockedGain" instantiationToken="{00000000-0000-0000-0000-000000000000}" description="mock model description (xtask stand-in)" generationTool="xtask mock">
  <CoSimulation modelIdentifier="ClockedGain" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="k" valueReference="4001" causality="parameter" variability="fixed" start="2"/>
    <Float64 name="y" valueReference="3001" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3001"/>
    <InitialUnknown valueReference="3001"/>
  </ModelStructure>
</fmiModelDescription>
"#
        .to_string()
    }
}
