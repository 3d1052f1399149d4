//! The root element `<fmiModelDescription>` (spec 2.4.1) with its Co-Simulation
//! interface, the log categories (2.4.6) and the default experiment (2.4.2).
use serde::{Deserialize, Serialize};

use crate::literal::is_false;
use crate::{Double, ModelStructure, ModelVariables, TypeDefinitions, UnitDefinitions};

/// `<fmiModelDescription>` (spec 2.4.1, "Definition of an FMU").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// Always `"3.0"` for this crate.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// Checked by `fmi3Instantiate*` (spec 2.4.1, 2.3.1).
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(
        rename = "@copyright",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub copyright: Option<String>,
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    #[serde(
        rename = "@generationDateAndTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_date_and_time: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<VariableNamingConvention>,
    /// Co-Simulation interface (spec 2.4.3 and 4.3). Model Exchange and Scheduled
    /// Execution are not modelled: reading them is an error.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
    #[serde(
        rename = "UnitDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(
        rename = "TypeDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(
        rename = "LogCategories",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub log_categories: Option<LogCategories>,
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `variableNamingConvention` (spec 2.4.1, 2.4.7.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum VariableNamingConvention {
    Flat,
    Structured,
}

/// `<CoSimulation>` capability flags (spec 2.4.3 common, 4.3.1 Co-Simulation).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "is_false"
    )]
    pub needs_execution_tool: bool,
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(
        rename = "@canGetAndSetFMUState",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_get_and_set_fmu_state: bool,
    #[serde(
        rename = "@canSerializeFMUState",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_serialize_fmu_state: bool,
    #[serde(
        rename = "@providesDirectionalDerivatives",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_directional_derivatives: bool,
    #[serde(
        rename = "@providesAdjointDerivatives",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_adjoint_derivatives: bool,
    #[serde(
        rename = "@providesPerElementDependencies",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_per_element_dependencies: bool,
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(
        rename = "@fixedInternalStepSize",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub fixed_internal_step_size: Option<Double>,
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<u32>,
    #[serde(
        rename = "@recommendedIntermediateInputSmoothness",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub recommended_intermediate_input_smoothness: Option<i32>,
    #[serde(
        rename = "@providesIntermediateUpdate",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_intermediate_update: bool,
    #[serde(
        rename = "@mightReturnEarlyFromDoStep",
        default,
        skip_serializing_if = "is_false"
    )]
    pub might_return_early_from_do_step: bool,
    #[serde(
        rename = "@canReturnEarlyAfterIntermediateUpdate",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode", default, skip_serializing_if = "is_false")]
    pub has_event_mode: bool,
    #[serde(
        rename = "@providesEvaluateDiscreteStates",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_evaluate_discrete_states: bool,
}

/// `<LogCategories>` (spec 2.4.6).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<Category>` (spec 2.4.6).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>` (spec 2.4.2).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DefaultExperiment {
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<Double>,
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<Double>,
    #[serde(
        rename = "@tolerance",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<Double>,
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<Double>,
}
