//! FMI 2.0 `modelDescription.xml` schema as serde types over quick-xml.
//!
//! The types follow `fmi2ModelDescription.xsd`, `fmi2ScalarVariable.xsd`,
//! `fmi2Type.xsd`, `fmi2Unit.xsd`, `fmi2VariableDependency.xsd` and
//! `fmi2AttributeGroups.xsd` of FMI 2.0.x; section numbers in the doc comments are
//! those of the FMI 2.0 specification (chapter 2.2, "FMI Description Schema").
//!
//! As the FMI 3 types of the crate root: [`render`] writes, [`parse`] reads
//! strictly (`deny_unknown_fields` everywhere, malformed values are errors), and
//! [`check`] enforces rules the types alone cannot (unique names and value
//! references, ModelStructure indices). Units, log categories and the default
//! experiment have the same attributes in FMI 2.0 and 3.0 and reuse the FMI 3
//! types ([`crate::Unit`], [`crate::Category`], [`crate::DefaultExperiment`]).
//!
//! Only what this project writes is modelled: Co-Simulation (no Model Exchange
//! element), no `VendorAnnotations`, no `Annotations` and no `SourceFiles`.

use serde::{Deserialize, Serialize};

use crate::{Category, DefaultExperiment, Double, Error, List, ListItem, Result, Unit};

fn is_false(b: &bool) -> bool {
    !*b
}

/// `<fmiModelDescription>` of FMI 2.0 (spec 2.2.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// Always `"2.0"`.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// Checked by `fmi2Instantiate` (spec 2.1.5).
    #[serde(rename = "@guid")]
    pub guid: String,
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
    /// `flat` or `structured` (spec 2.2.9).
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<crate::VariableNamingConvention>,
    #[serde(
        rename = "@numberOfEventIndicators",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub number_of_event_indicators: Option<u32>,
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

/// `<CoSimulation>` capability flags (spec 4.3.1).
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
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(
        rename = "@canInterpolateInputs",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_interpolate_inputs: bool,
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<u32>,
    /// (sic, the schema's spelling)
    #[serde(
        rename = "@canRunAsynchronuously",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_run_asynchronuously: bool,
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_not_use_memory_management_functions: bool,
    #[serde(
        rename = "@canGetAndSetFMUstate",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_get_and_set_fmu_state: bool,
    #[serde(
        rename = "@canSerializeFMUstate",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_serialize_fmu_state: bool,
    #[serde(
        rename = "@providesDirectionalDerivative",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_directional_derivative: bool,
}

/// `<UnitDefinitions>` (spec 2.2.2); the `Unit` element is the FMI 3 one.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// `<LogCategories>` (spec 2.2.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<TypeDefinitions>` (spec 2.2.3).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub types: Vec<SimpleType>,
}

/// `<SimpleType>` (spec 2.2.3) with its one type element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "$value")]
    pub kind: SimpleTypeKind,
}

/// The type element of a `SimpleType`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum SimpleTypeKind {
    Real(RealType),
    Enumeration(EnumerationType),
}

/// `<Real>` of a `SimpleType`.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RealType {
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
}

/// `<Enumeration>` of a `SimpleType` with its items.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnumerationType {
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

/// `<Item>` of an enumeration (values are `xs:int` in FMI 2.0).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Item {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `causality` of FMI 2.0 (spec 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `initial` (spec 2.2.7); the literals are those of FMI 3.
pub use crate::Initial;
/// `variability` (spec 2.2.7); the literals are those of FMI 3.
pub use crate::Variability;

/// `<ModelVariables>` (spec 2.2.7).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>` (spec 2.2.7) with its one type element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub causality: Option<Causality>,
    #[serde(
        rename = "@variability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variability: Option<Variability>,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "$value")]
    pub kind: ScalarKind,
}

impl ScalarVariable {
    /// `causality` with the schema's default `local`.
    pub fn causality(&self) -> Causality {
        self.causality.unwrap_or(Causality::Local)
    }
}

/// The type element of a `ScalarVariable`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ScalarKind {
    Real(Real),
    Integer(Integer),
    Boolean(Boolean),
    String(StringVar),
    Enumeration(Enumeration),
}

/// `<Real>` of a scalar variable.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Real {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Double>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Double>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Double>,
}

/// `<Integer>` of a scalar variable.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Integer {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// `<Boolean>` of a scalar variable.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Boolean {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// `<String>` of a scalar variable.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StringVar {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `<Enumeration>` of a scalar variable (`declaredType` is required).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Enumeration {
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// `dependenciesKind` literals of FMI 2.0 (spec 2.2.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

impl ListItem for DependencyKind {
    fn write_literal(&self, out: &mut String) {
        out.push_str(match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Tunable => "tunable",
            DependencyKind::Discrete => "discrete",
        });
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        Ok(match s {
            "dependent" => DependencyKind::Dependent,
            "constant" => DependencyKind::Constant,
            "fixed" => DependencyKind::Fixed,
            "tunable" => DependencyKind::Tunable,
            "discrete" => DependencyKind::Discrete,
            _ => return Err(format!("{s:?} is not an FMI 2.0 dependenciesKind")),
        })
    }
}

/// `<Unknown>` (spec 2.2.8): `index` is the 1-based position of the
/// `ScalarVariable` in `ModelVariables`; so are the `dependencies`. Without
/// `dependencies` the unknown depends on all knowns; `dependencies=""` on none.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: u32,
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

/// A list of unknowns (`<Outputs>`, `<Derivatives>`, `<InitialUnknowns>`).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// `<ModelStructure>` (spec 2.2.8), in the schema's element order.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    #[serde(
        rename = "Derivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub derivatives: Option<Unknowns>,
    #[serde(
        rename = "InitialUnknowns",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub initial_unknowns: Option<Unknowns>,
}

/// Renders an FMI 2.0 model description (indented UTF-8 with an XML declaration)
/// after [`check`].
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

/// Parses an FMI 2.0 model description strictly and runs [`check`].
pub fn parse(xml: &str) -> Result<ModelDescription> {
    let md: ModelDescription = quick_xml::de::from_str(xml.trim_start())?;
    check(&md)?;
    Ok(md)
}

/// Rules of the FMI 2.0 spec the types do not enforce: `fmiVersion="2.0"`,
/// unique names and value references per base type (2.2.7), a `start` on
/// inputs and parameters and none on `initial="calculated"` variables (2.2.7),
/// every output listed once in `<Outputs>` in the order of `ModelVariables`,
/// ModelStructure indices and dependencies inside `ModelVariables`, and
/// dependencies of outputs only on inputs (2.2.8, Co-Simulation without states).
pub fn check(md: &ModelDescription) -> Result<()> {
    use std::collections::HashSet;
    if md.fmi_version != "2.0" {
        return Err(Error::Invalid(format!(
            "fmiVersion {:?} is not 2.0",
            md.fmi_version
        )));
    }
    let vars = &md.model_variables.variables;
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in vars {
        if !names.insert(v.name.as_str()) {
            return Err(Error::Invalid(format!(
                "variable name {:?} is not unique",
                v.name
            )));
        }
        let base = std::mem::discriminant(&v.kind);
        if !vrs.insert((v.value_reference, base)) {
            return Err(Error::Invalid(format!(
                "value reference {} is used twice for the same type (at {:?})",
                v.value_reference, v.name
            )));
        }
        let has_start = match &v.kind {
            ScalarKind::Real(r) => r.start.is_some(),
            ScalarKind::Integer(i) => i.start.is_some(),
            ScalarKind::Boolean(b) => b.start.is_some(),
            ScalarKind::String(s) => s.start.is_some(),
            ScalarKind::Enumeration(e) => e.start.is_some(),
        };
        let needs_start = matches!(v.causality(), Causality::Input | Causality::Parameter)
            || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
        if needs_start && !has_start {
            return Err(Error::Invalid(format!(
                "variable {:?} needs a start",
                v.name
            )));
        }
        if v.initial == Some(Initial::Calculated) && has_start {
            return Err(Error::Invalid(format!(
                "variable {:?} is initial=\"calculated\" and must not have a start",
                v.name
            )));
        }
    }
    let n = vars.len();
    let in_range = |i: u32| i >= 1 && (i as usize) <= n;
    let ms = &md.model_structure;
    for u in ms
        .outputs
        .iter()
        .chain(&ms.derivatives)
        .chain(&ms.initial_unknowns)
        .flat_map(|l| &l.unknowns)
    {
        if !in_range(u.index) {
            return Err(Error::Invalid(format!(
                "ModelStructure index {} is outside 1..={n}",
                u.index
            )));
        }
        if let Some(d) = &u.dependencies
            && let Some(bad) = d.0.iter().find(|i| !in_range(**i))
        {
            return Err(Error::Invalid(format!(
                "ModelStructure entry {}: dependency {bad} is outside 1..={n}",
                u.index
            )));
        }
        if let (Some(d), Some(k)) = (&u.dependencies, &u.dependencies_kind)
            && d.0.len() != k.0.len()
        {
            return Err(Error::Invalid(format!(
                "ModelStructure entry {}: dependencies and dependenciesKind differ in length",
                u.index
            )));
        }
    }
    let expected: Vec<u32> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .map(|(i, _)| (i + 1) as u32)
        .collect();
    let listed: Vec<u32> = ms
        .outputs
        .iter()
        .flat_map(|l| &l.unknowns)
        .map(|u| u.index)
        .collect();
    if listed != expected {
        return Err(Error::Invalid(format!(
            "ModelStructure/Outputs must list every output once, in order: expected {expected:?}, found {listed:?}"
        )));
    }
    for u in ms.outputs.iter().flat_map(|l| &l.unknowns) {
        for d in u.dependencies.iter().flat_map(|d| &d.0) {
            let v = &vars[*d as usize - 1];
            if v.causality() != Causality::Input {
                return Err(Error::Invalid(format!(
                    "output at index {} depends on {:?}, which is not an input",
                    u.index, v.name
                )));
            }
        }
    }
    Ok(())
}
