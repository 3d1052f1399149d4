//! FMI 3.0 `modelDescription.xml` schema as serde types over quick-xml.
//!
//! The types follow the XML schema of FMI 3.0.2 (`fmi3ModelDescription.xsd`,
//! `fmi3Variable.xsd`, `fmi3Type.xsd`, `fmi3Unit.xsd`, `fmi3InterfaceType.xsd`,
//! `fmi3VariableDependency.xsd`); section numbers in the doc comments are those of
//! the FMI 3.0.2 specification (chapter 2.4, "FMU Description Schema").
//!
//! Writing: [`render`]. Reading: [`parse`], which is strict: every struct carries
//! `#[serde(deny_unknown_fields)]`, so an attribute or element the schema does not
//! know is an error, and so is a malformed value (a number that does not parse, an
//! enumeration literal outside the schema's list).
//!
//! The FMI 2.0 schema (scalar variables, index-based ModelStructure) is in
//! [`fmi2`], with its own strict [`fmi2::parse`] and [`fmi2::render`].
//!
//! Only the parts of the schema this project uses are modelled; `Annotations`,
//! `Alias`, `Terminals` and the like are not, and reading them is an error (strict by
//! design: nothing is silently dropped).

pub mod fmi2;

use std::fmt;
use std::str::FromStr;

use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

/// Errors of rendering or parsing a model description.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// quick-xml could not serialise the types (should not happen for valid data).
    #[error("rendering modelDescription.xml failed: {0}")]
    Render(#[from] quick_xml::SeError),
    /// The XML is not a valid FMI 3.0 model description for these types.
    #[error("parsing modelDescription.xml failed: {0}")]
    Parse(#[from] quick_xml::DeError),
    /// The document parsed but breaks a rule of the schema or the spec.
    #[error("invalid modelDescription.xml: {0}")]
    Invalid(String),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, Error>;

fn is_false(b: &bool) -> bool {
    !*b
}

// ---------------------------------------------------------------------------
// Lists of values in one attribute (xs:list), e.g. `start="1 2 3"`.
// ---------------------------------------------------------------------------

/// A value that can appear in a space-separated attribute list.
pub trait ListItem: Sized {
    /// Writes the XML literal.
    fn write_literal(&self, out: &mut String);
    /// Reads one XML literal.
    fn read_literal(s: &str) -> std::result::Result<Self, String>;
}

macro_rules! int_list_item {
    ($($t:ty),*) => {$(
        impl ListItem for $t {
            fn write_literal(&self, out: &mut String) {
                out.push_str(&self.to_string());
            }
            fn read_literal(s: &str) -> std::result::Result<Self, String> {
                <$t>::from_str(s).map_err(|e| format!("{s:?}: {e}"))
            }
        }
    )*};
}
int_list_item!(i8, u8, i16, u16, i32, u32, i64, u64);

/// Formats an `f64` as an `xs:double` literal (`INF`, `-INF`, `NaN`; shortest
/// round-trip decimal otherwise).
pub fn format_f64(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v == f64::INFINITY {
        "INF".into()
    } else if v == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{v:?}")
            .trim_end_matches(".0")
            .to_string()
            .replace("e", "E")
    }
}

fn parse_f64(s: &str) -> std::result::Result<f64, String> {
    match s {
        "INF" | "+INF" => Ok(f64::INFINITY),
        "-INF" => Ok(f64::NEG_INFINITY),
        "NaN" => Ok(f64::NAN),
        _ => f64::from_str(s).map_err(|e| format!("{s:?}: {e}")),
    }
}

impl ListItem for f64 {
    fn write_literal(&self, out: &mut String) {
        out.push_str(&format_f64(*self));
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        parse_f64(s)
    }
}

impl ListItem for f32 {
    fn write_literal(&self, out: &mut String) {
        out.push_str(&format_f64(f64::from(*self)));
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        #[allow(clippy::cast_possible_truncation)]
        parse_f64(s).map(|v| v as f32)
    }
}

impl ListItem for bool {
    fn write_literal(&self, out: &mut String) {
        out.push_str(if *self { "true" } else { "false" });
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        match s {
            "true" | "1" => Ok(true),
            "false" | "0" => Ok(false),
            _ => Err(format!("{s:?} is not an xs:boolean")),
        }
    }
}

/// A space-separated list attribute (`xs:list`), used for `start` values of
/// arrays (spec 2.4.7.5), `clocks` (2.4.7.4) and `dependencies` (2.4.8).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct List<T>(pub Vec<T>);

impl<T: ListItem> Serialize for List<T> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut out = String::new();
        for (i, v) in self.0.iter().enumerate() {
            if i > 0 {
                out.push(' ');
            }
            v.write_literal(&mut out);
        }
        s.serialize_str(&out)
    }
}

impl<'de, T: ListItem> Deserialize<'de> for List<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_ascii_whitespace()
            .map(T::read_literal)
            .collect::<std::result::Result<Vec<_>, _>>()
            .map(List)
            .map_err(de::Error::custom)
    }
}

impl<T> From<Vec<T>> for List<T> {
    fn from(v: Vec<T>) -> Self {
        List(v)
    }
}

/// An `xs:double` attribute that renders `INF`/`NaN` the XML way.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Double(pub f64);

impl Serialize for Double {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(&format_f64(self.0))
    }
}

impl<'de> Deserialize<'de> for Double {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        parse_f64(s.trim()).map(Double).map_err(de::Error::custom)
    }
}

impl From<f64> for Double {
    fn from(v: f64) -> Self {
        Double(v)
    }
}

// ---------------------------------------------------------------------------
// Root element (spec 2.4.1)
// ---------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------
// Units (spec 2.4.4)
// ---------------------------------------------------------------------------

/// `<UnitDefinitions>` (spec 2.4.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// `<Unit>` (spec 2.4.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: exponents of the SI base units, `factor` and `offset` (spec 2.4.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    pub kg: Option<i32>,
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<i32>,
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    pub a: Option<i32>,
    #[serde(rename = "@K", default, skip_serializing_if = "Option::is_none")]
    pub k: Option<i32>,
    #[serde(rename = "@mol", default, skip_serializing_if = "Option::is_none")]
    pub mol: Option<i32>,
    #[serde(rename = "@cd", default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<i32>,
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    pub rad: Option<i32>,
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Double>,
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Double>,
}

/// `<DisplayUnit>` (spec 2.4.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Double>,
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Double>,
    #[serde(rename = "@inverse", default, skip_serializing_if = "is_false")]
    pub inverse: bool,
}

// ---------------------------------------------------------------------------
// Type definitions (spec 2.4.5)
// ---------------------------------------------------------------------------

/// `<TypeDefinitions>` (spec 2.4.5).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeDefinitions {
    #[serde(rename = "$value", default)]
    pub types: Vec<TypeDefinition>,
}

/// One type definition (spec 2.4.5). Variants are the element names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TypeDefinition {
    Float64Type(Float64Type),
    EnumerationType(EnumerationType),
    ClockType(ClockType),
}

/// `<Float64Type>` (spec 2.4.5).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Float64Type {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Double>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Double>,
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<Double>,
}

/// `<EnumerationType>` with its `<Item>`s (spec 2.4.5).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnumerationType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

/// `<Item>` of an enumeration type (spec 2.4.5).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnumerationItem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i64,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<ClockType>` (spec 2.4.5, attributes as in 2.4.7.4 for clocks).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClockType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@canBeDeactivated",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_deactivated: Option<bool>,
    #[serde(rename = "@priority", default, skip_serializing_if = "Option::is_none")]
    pub priority: Option<u32>,
    #[serde(rename = "@intervalVariability")]
    pub interval_variability: Option<IntervalVariability>,
    #[serde(
        rename = "@intervalDecimal",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_decimal: Option<Double>,
    #[serde(
        rename = "@shiftDecimal",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_decimal: Option<Double>,
    #[serde(
        rename = "@supportsFraction",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub supports_fraction: Option<bool>,
    #[serde(
        rename = "@resolution",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub resolution: Option<u64>,
    #[serde(
        rename = "@intervalCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_counter: Option<u64>,
    #[serde(
        rename = "@shiftCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_counter: Option<u64>,
}

// ---------------------------------------------------------------------------
// Log categories and default experiment (spec 2.4.6, 2.4.2)
// ---------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------
// Model variables (spec 2.4.7)
// ---------------------------------------------------------------------------

/// `causality` (spec 2.4.7.4, table "causality").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    StructuralParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` (spec 2.4.7.4, table "variability").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` (spec 2.4.7.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// `intervalVariability` of a clock (spec 2.4.7.4, table of clock types; 2.2.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum IntervalVariability {
    Constant,
    Fixed,
    Tunable,
    Changing,
    Countdown,
    Triggered,
}

/// `<Dimension>` of an array variable (spec 2.4.7.3): fixed `start` size or the
/// value reference of a structural parameter.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dimension {
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<u64>,
    #[serde(
        rename = "@valueReference",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub value_reference: Option<u32>,
}

/// `<Start value=".."/>` child of String and Binary variables (spec 2.4.7.5).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartValue {
    #[serde(rename = "@value")]
    pub value: String,
}

/// The attributes common to every variable (spec 2.4.7.1 and 2.4.7.4):
/// generated into each variable struct by a macro, because quick-xml's `flatten`
/// does not combine with `deny_unknown_fields`.
macro_rules! variable_struct {
    (
        $(#[$m:meta])*
        pub struct $name:ident $(<$g:ident: $bound:path>)? {
            $($(#[$fm:meta])* pub $f:ident : $t:ty,)*
        }
    ) => {
        $(#[$m])*
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name $(<$g: $bound>)? {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@valueReference")]
            pub value_reference: u32,
            #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
            pub description: Option<String>,
            #[serde(rename = "@causality", default, skip_serializing_if = "Option::is_none")]
            pub causality: Option<Causality>,
            #[serde(rename = "@variability", default, skip_serializing_if = "Option::is_none")]
            pub variability: Option<Variability>,
            #[serde(
                rename = "@canHandleMultipleSetPerTimeInstant",
                default,
                skip_serializing_if = "Option::is_none"
            )]
            pub can_handle_multiple_set_per_time_instant: Option<bool>,
            /// Value references of the clocks this variable is clocked by (2.4.7.4).
            #[serde(rename = "@clocks", default, skip_serializing_if = "Option::is_none")]
            pub clocks: Option<List<u32>>,
            #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
            pub declared_type: Option<String>,
            $($(#[$fm])* pub $f: $t,)*
        }
    };
}

variable_struct! {
    /// `<Float64>` / `<Float32>` variable (spec 2.4.7.5).
    pub struct FloatVariable<T: ListItem> {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
        pub quantity: Option<String>,
        #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
        pub unit: Option<String>,
        #[serde(rename = "@displayUnit", default, skip_serializing_if = "Option::is_none")]
        pub display_unit: Option<String>,
        #[serde(rename = "@relativeQuantity", default, skip_serializing_if = "Option::is_none")]
        pub relative_quantity: Option<bool>,
        #[serde(rename = "@unbounded", default, skip_serializing_if = "Option::is_none")]
        pub unbounded: Option<bool>,
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        pub min: Option<Double>,
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        pub max: Option<Double>,
        #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
        pub nominal: Option<Double>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        pub start: Option<List<T>>,
        #[serde(rename = "@derivative", default, skip_serializing_if = "Option::is_none")]
        pub derivative: Option<u32>,
        #[serde(rename = "@reinit", default, skip_serializing_if = "Option::is_none")]
        pub reinit: Option<bool>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
    }
}

variable_struct! {
    /// `<Int8>`..`<UInt64>` variable (spec 2.4.7.5).
    pub struct IntegerVariable<T: ListItem> {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
        pub quantity: Option<String>,
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        pub min: Option<List<T>>,
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        pub max: Option<List<T>>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        pub start: Option<List<T>>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
    }
}

variable_struct! {
    /// `<Boolean>` variable (spec 2.4.7.5).
    pub struct BooleanVariable {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        pub start: Option<List<bool>>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
    }
}

variable_struct! {
    /// `<String>` variable; start values are `<Start value=".."/>` children
    /// (spec 2.4.7.5).
    pub struct StringVariable {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
        #[serde(rename = "Start", default, skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<StartValue>,
    }
}

variable_struct! {
    /// `<Binary>` variable; start values are hex `<Start value=".."/>` children
    /// (spec 2.4.7.5).
    pub struct BinaryVariable {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "@mimeType", default, skip_serializing_if = "Option::is_none")]
        pub mime_type: Option<String>,
        #[serde(rename = "@maxSize", default, skip_serializing_if = "Option::is_none")]
        pub max_size: Option<u64>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
        #[serde(rename = "Start", default, skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<StartValue>,
    }
}

variable_struct! {
    /// `<Enumeration>` variable; `declaredType` is required (spec 2.4.7.5).
    pub struct EnumerationVariable {
        #[serde(rename = "@intermediateUpdate", default, skip_serializing_if = "Option::is_none")]
        pub intermediate_update: Option<bool>,
        #[serde(rename = "@previous", default, skip_serializing_if = "Option::is_none")]
        pub previous: Option<u32>,
        #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
        pub initial: Option<Initial>,
        #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
        pub quantity: Option<String>,
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        pub min: Option<i64>,
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        pub max: Option<i64>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        pub start: Option<List<i64>>,
        #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
        pub dimensions: Vec<Dimension>,
    }
}

variable_struct! {
    /// `<Clock>` variable (spec 2.4.7.4 clock attributes; clocks in 2.2.8).
    pub struct ClockVariable {
        #[serde(rename = "@canBeDeactivated", default, skip_serializing_if = "Option::is_none")]
        pub can_be_deactivated: Option<bool>,
        #[serde(rename = "@priority", default, skip_serializing_if = "Option::is_none")]
        pub priority: Option<u32>,
        #[serde(rename = "@intervalVariability")]
        pub interval_variability: IntervalVariability,
        /// `xs:float` in the schema.
        #[serde(rename = "@intervalDecimal", default, skip_serializing_if = "Option::is_none")]
        pub interval_decimal: Option<Double>,
        #[serde(rename = "@shiftDecimal", default, skip_serializing_if = "Option::is_none")]
        pub shift_decimal: Option<Double>,
        #[serde(rename = "@supportsFraction", default, skip_serializing_if = "Option::is_none")]
        pub supports_fraction: Option<bool>,
        #[serde(rename = "@resolution", default, skip_serializing_if = "Option::is_none")]
        pub resolution: Option<u64>,
        #[serde(rename = "@intervalCounter", default, skip_serializing_if = "Option::is_none")]
        pub interval_counter: Option<u64>,
        #[serde(rename = "@shiftCounter", default, skip_serializing_if = "Option::is_none")]
        pub shift_counter: Option<u64>,
    }
}

/// One entry of `<ModelVariables>` (spec 2.4.7); the variant name is the element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ModelVariable {
    Float32(FloatVariable<f32>),
    Float64(FloatVariable<f64>),
    Int8(IntegerVariable<i8>),
    UInt8(IntegerVariable<u8>),
    Int16(IntegerVariable<i16>),
    UInt16(IntegerVariable<u16>),
    Int32(IntegerVariable<i32>),
    UInt32(IntegerVariable<u32>),
    Int64(IntegerVariable<i64>),
    UInt64(IntegerVariable<u64>),
    Boolean(BooleanVariable),
    String(StringVariable),
    Binary(BinaryVariable),
    Enumeration(EnumerationVariable),
    Clock(ClockVariable),
}

macro_rules! each_variant {
    ($self:expr, $v:ident => $e:expr) => {
        match $self {
            ModelVariable::Float32($v) => $e,
            ModelVariable::Float64($v) => $e,
            ModelVariable::Int8($v) => $e,
            ModelVariable::UInt8($v) => $e,
            ModelVariable::Int16($v) => $e,
            ModelVariable::UInt16($v) => $e,
            ModelVariable::Int32($v) => $e,
            ModelVariable::UInt32($v) => $e,
            ModelVariable::Int64($v) => $e,
            ModelVariable::UInt64($v) => $e,
            ModelVariable::Boolean($v) => $e,
            ModelVariable::String($v) => $e,
            ModelVariable::Binary($v) => $e,
            ModelVariable::Enumeration($v) => $e,
            ModelVariable::Clock($v) => $e,
        }
    };
}

impl ModelVariable {
    /// The variable's `name`.
    pub fn name(&self) -> &str {
        each_variant!(self, v => &v.name)
    }
    /// The variable's `valueReference`.
    pub fn value_reference(&self) -> u32 {
        each_variant!(self, v => v.value_reference)
    }
    /// The variable's `causality` (default `local`, spec 2.4.7.4).
    pub fn causality(&self) -> Causality {
        each_variant!(self, v => v.causality.unwrap_or(Causality::Local))
    }
    /// The `clocks` attribute as a slice (empty when absent).
    pub fn clocks(&self) -> &[u32] {
        each_variant!(self, v => v.clocks.as_ref().map_or(&[][..], |c| &c.0[..]))
    }
    /// The element name (`"Float64"`, `"Clock"`, ...).
    pub fn type_name(&self) -> &'static str {
        match self {
            ModelVariable::Float32(_) => "Float32",
            ModelVariable::Float64(_) => "Float64",
            ModelVariable::Int8(_) => "Int8",
            ModelVariable::UInt8(_) => "UInt8",
            ModelVariable::Int16(_) => "Int16",
            ModelVariable::UInt16(_) => "UInt16",
            ModelVariable::Int32(_) => "Int32",
            ModelVariable::UInt32(_) => "UInt32",
            ModelVariable::Int64(_) => "Int64",
            ModelVariable::UInt64(_) => "UInt64",
            ModelVariable::Boolean(_) => "Boolean",
            ModelVariable::String(_) => "String",
            ModelVariable::Binary(_) => "Binary",
            ModelVariable::Enumeration(_) => "Enumeration",
            ModelVariable::Clock(_) => "Clock",
        }
    }
}

/// `<ModelVariables>` (spec 2.4.7), in document order.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<ModelVariable>,
}

// ---------------------------------------------------------------------------
// Model structure (spec 2.4.8)
// ---------------------------------------------------------------------------

/// `dependenciesKind` literals (spec 2.4.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum DependencyKind {
    Independent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Dependent,
}

impl ListItem for DependencyKind {
    fn write_literal(&self, out: &mut String) {
        out.push_str(match self {
            DependencyKind::Independent => "independent",
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Tunable => "tunable",
            DependencyKind::Discrete => "discrete",
            DependencyKind::Dependent => "dependent",
        });
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        Ok(match s {
            "independent" => DependencyKind::Independent,
            "constant" => DependencyKind::Constant,
            "fixed" => DependencyKind::Fixed,
            "tunable" => DependencyKind::Tunable,
            "discrete" => DependencyKind::Discrete,
            "dependent" => DependencyKind::Dependent,
            _ => return Err(format!("{s:?} is not a dependenciesKind")),
        })
    }
}

/// An unknown of the model structure (`fmi3Unknown`, spec 2.4.8). Without
/// `dependencies` the unknown depends on all knowns.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<List<u32>>,
    #[serde(
        rename = "@dependenciesKind",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies_kind: Option<List<DependencyKind>>,
}

impl Unknown {
    /// An unknown that depends on all knowns.
    pub fn new(value_reference: u32) -> Self {
        Unknown {
            value_reference,
            ..Default::default()
        }
    }
}

/// `<ModelStructure>` (spec 2.4.8), in the schema's element order.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelStructure {
    #[serde(rename = "Output", default, skip_serializing_if = "Vec::is_empty")]
    pub outputs: Vec<Unknown>,
    #[serde(
        rename = "ContinuousStateDerivative",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(
        rename = "ClockedState",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub clocked_states: Vec<Unknown>,
    #[serde(
        rename = "InitialUnknown",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub initial_unknowns: Vec<Unknown>,
    #[serde(
        rename = "EventIndicator",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub event_indicators: Vec<Unknown>,
}

// ---------------------------------------------------------------------------
// Render / parse / check
// ---------------------------------------------------------------------------

/// Renders the model description as an indented UTF-8 XML document with an XML
/// declaration.
pub fn render(md: &ModelDescription) -> Result<String> {
    check(md)?;
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))?;
    ser.indent(' ', 2);
    md.serialize(ser)?;
    let mut out = String::with_capacity(body.len() + 64);
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&body);
    out.push('\n');
    Ok(out)
}

/// Parses a model description strictly (unknown attributes and elements are
/// errors) and then runs [`check`].
pub fn parse(xml: &str) -> Result<ModelDescription> {
    let trimmed = xml.trim_start();
    let root_ok = {
        let mut reader = quick_xml::Reader::from_str(trimmed);
        let mut root = None;
        loop {
            match reader.read_event() {
                Ok(quick_xml::events::Event::Start(e)) | Ok(quick_xml::events::Event::Empty(e)) => {
                    root = Some(String::from_utf8_lossy(e.name().as_ref()).into_owned());
                    break;
                }
                Ok(quick_xml::events::Event::Eof) | Err(_) => break,
                _ => {}
            }
        }
        root
    };
    if root_ok.as_deref() != Some("fmiModelDescription") {
        return Err(Error::Invalid(format!(
            "root element must be <fmiModelDescription>, found {root_ok:?}"
        )));
    }
    let md: ModelDescription = quick_xml::de::from_str(trimmed)?;
    check(&md)?;
    Ok(md)
}

/// Checks rules of the spec that the types alone do not enforce: `fmiVersion`
/// starts with `3.` (2.4.1), unique names and value references (2.4.7), one
/// `independent` variable, `clocks` and `ModelStructure` references resolve to
/// variables (2.4.7.4, 2.4.8), every output listed in `<Output>` (2.4.8).
pub fn check(md: &ModelDescription) -> Result<()> {
    use std::collections::{HashMap, HashSet};
    if !md.fmi_version.starts_with("3.") {
        return Err(Error::Invalid(format!(
            "fmiVersion {:?} is not 3.x",
            md.fmi_version
        )));
    }
    let vars = &md.model_variables.variables;
    let mut by_vr: HashMap<u32, &ModelVariable> = HashMap::new();
    let mut names = HashSet::new();
    for v in vars {
        if !names.insert(v.name()) {
            return Err(Error::Invalid(format!(
                "variable name {:?} is not unique",
                v.name()
            )));
        }
        if let Some(other) = by_vr.insert(v.value_reference(), v) {
            return Err(Error::Invalid(format!(
                "value reference {} used by {:?} and {:?}",
                v.value_reference(),
                other.name(),
                v.name()
            )));
        }
    }
    let independents = vars
        .iter()
        .filter(|v| v.causality() == Causality::Independent)
        .count();
    if independents != 1 {
        return Err(Error::Invalid(format!(
            "exactly one independent variable required, found {independents}"
        )));
    }
    for v in vars {
        for c in v.clocks() {
            match by_vr.get(c) {
                Some(ModelVariable::Clock(_)) => {}
                _ => {
                    return Err(Error::Invalid(format!(
                        "variable {:?}: clocks= refers to {c}, which is not a Clock",
                        v.name()
                    )));
                }
            }
        }
    }
    let ms = &md.model_structure;
    for u in ms
        .outputs
        .iter()
        .chain(&ms.continuous_state_derivatives)
        .chain(&ms.clocked_states)
        .chain(&ms.initial_unknowns)
        .chain(&ms.event_indicators)
    {
        if !by_vr.contains_key(&u.value_reference) {
            return Err(Error::Invalid(format!(
                "ModelStructure refers to unknown value reference {}",
                u.value_reference
            )));
        }
        if let (Some(d), Some(k)) = (&u.dependencies, &u.dependencies_kind)
            && d.0.len() != k.0.len()
        {
            return Err(Error::Invalid(format!(
                "ModelStructure entry {}: dependencies and dependenciesKind differ in length",
                u.value_reference
            )));
        }
    }
    let listed: HashSet<u32> = ms.outputs.iter().map(|u| u.value_reference).collect();
    for v in vars {
        if v.causality() == Causality::Output && !listed.contains(&v.value_reference()) {
            return Err(Error::Invalid(format!(
                "output {:?} is missing from ModelStructure/Output",
                v.name()
            )));
        }
    }
    if listed.len() != ms.outputs.len() {
        return Err(Error::Invalid(
            "duplicate ModelStructure/Output entry".into(),
        ));
    }
    Ok(())
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// Hex encoding of binary start values (`xs:hexBinary`, spec 2.4.7.5).
pub fn to_hex(bytes: &[u8]) -> String {
    use fmt::Write;
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        let _ = write!(s, "{b:02X}");
    }
    s
}

/// Decodes `xs:hexBinary`.
pub fn from_hex(s: &str) -> Result<Vec<u8>> {
    let s = s.trim();
    if !s.len().is_multiple_of(2) || !s.bytes().all(|c| c.is_ascii_hexdigit()) {
        return Err(Error::Invalid(format!("{s:?} is not xs:hexBinary")));
    }
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).map_err(|e| Error::Invalid(e.to_string())))
        .collect()
}
