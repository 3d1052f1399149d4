//! The variable table: the one source of truth of an FMU's variables.
//!
//! An FMU crate declares its variables once, as a [`FmuDescription`] with a list of
//! [`Variable`]s. From it the layer
//! - renders `modelDescription.xml` (spec 2.4) with `ModelVariables` and a derived
//!   `ModelStructure` (spec 2.4.8: Outputs, ClockedStates, InitialUnknowns),
//! - derives the `instantiationToken` (spec 2.4.1) as a hash of the XML rendered
//!   without it, so the binary and the packaged XML always agree,
//! - dispatches `fmi3Get*`/`fmi3Set*` and checks types, sizes, causality,
//!   variability and clock activity (spec 2.2.6, 2.3).
//!
//! Value references are explicit and grouped by role, never derived from
//! declaration order: `0` the independent variable `time` (added by the layer),
//! `1xxx` clocks, `2xxx` inputs, `3xxx` outputs, `4xxx` parameters
//! (parameter, calculatedParameter, structuralParameter), `5xxx` locals.

use std::collections::{HashMap, HashSet};

use model_description as md;
pub use model_description::{Causality, Initial, IntervalVariability, Variability};

/// Value reference of the independent variable `time` that the layer adds.
pub const TIME_VR: u32 = 0;

/// The data type of a variable (spec 2.4.7.5). Float32, Int8..UInt32 are not
/// offered: their get/set functions exist but always answer "no such variable".
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Float64,
    Int32,
    /// Int64; also the C type of Enumerations in FMI 3 (spec 2.4.7.5).
    Int64,
    UInt64,
    Boolean,
    String,
    Binary {
        mime_type: Option<String>,
        max_size: Option<usize>,
    },
    /// An enumeration of the named `EnumerationType` (accessed as Int64).
    Enumeration(String),
    Clock(ClockSpec),
}

impl VarType {
    /// The element name in the XML.
    pub fn name(&self) -> &'static str {
        match self {
            VarType::Float64 => "Float64",
            VarType::Int32 => "Int32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary { .. } => "Binary",
            VarType::Enumeration(_) => "Enumeration",
            VarType::Clock(_) => "Clock",
        }
    }
}

/// Clock attributes (spec 2.4.7.4 clock attributes, 2.2.8 clock types).
///
/// Supported: input clocks with `constant`, `fixed` or `triggered` interval
/// variability, output clocks with `triggered`.
#[derive(Clone, Debug, PartialEq)]
pub struct ClockSpec {
    pub interval_variability: IntervalVariability,
    /// `intervalDecimal` in the XML (required for `constant`).
    pub interval_decimal: Option<f64>,
    /// For a `fixed` clock without `intervalDecimal`: the value reference of a
    /// Float64 fixed parameter whose value (seconds) is the interval; answered by
    /// `fmi3GetIntervalDecimal` in Initialization Mode (spec 2.2.8.3).
    pub interval_parameter: Option<u32>,
    /// `shiftDecimal` (default 0).
    pub shift_decimal: f64,
    /// `supportsFraction` with its `resolution` (ticks per second).
    pub resolution: Option<u64>,
    pub can_be_deactivated: bool,
    pub priority: Option<u32>,
}

impl ClockSpec {
    /// A triggered clock (spec 2.2.8.4): the importer (input) or the FMU (output)
    /// decides when it ticks.
    pub fn triggered() -> Self {
        ClockSpec {
            interval_variability: IntervalVariability::Triggered,
            interval_decimal: None,
            interval_parameter: None,
            shift_decimal: 0.0,
            resolution: None,
            can_be_deactivated: false,
            priority: None,
        }
    }
    /// A `constant` periodic clock with the interval in the XML.
    pub fn constant(interval_s: f64) -> Self {
        ClockSpec {
            interval_variability: IntervalVariability::Constant,
            interval_decimal: Some(interval_s),
            ..Self::triggered()
        }
    }
    /// A `fixed` periodic clock whose interval is the value of a fixed Float64
    /// parameter (no `intervalDecimal` in the XML, spec 2.2.8.3).
    pub fn fixed_from_parameter(parameter_vr: u32) -> Self {
        ClockSpec {
            interval_variability: IntervalVariability::Fixed,
            interval_parameter: Some(parameter_vr),
            ..Self::triggered()
        }
    }
    /// Declares `supportsFraction="true"` with the given resolution.
    pub fn with_resolution(mut self, ticks_per_second: u64) -> Self {
        self.resolution = Some(ticks_per_second);
        self
    }
    /// Sets `shiftDecimal`.
    pub fn with_shift(mut self, shift_s: f64) -> Self {
        self.shift_decimal = shift_s;
        self
    }
    /// Whether the clock is time-based (the importer plans its ticks).
    pub fn is_periodic(&self) -> bool {
        matches!(
            self.interval_variability,
            IntervalVariability::Constant | IntervalVariability::Fixed
        )
    }
}

/// Start values, one per array element (row-major).
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Float64(Vec<f64>),
    Int32(Vec<i32>),
    Int64(Vec<i64>),
    UInt64(Vec<u64>),
    Boolean(Vec<bool>),
    String(Vec<String>),
    Binary(Vec<Vec<u8>>),
}

impl Start {
    fn len(&self) -> usize {
        match self {
            Start::Float64(v) => v.len(),
            Start::Int32(v) => v.len(),
            Start::Int64(v) => v.len(),
            Start::UInt64(v) => v.len(),
            Start::Boolean(v) => v.len(),
            Start::String(v) => v.len(),
            Start::Binary(v) => v.len(),
        }
    }
    fn fits(&self, ty: &VarType) -> bool {
        matches!(
            (self, ty),
            (Start::Float64(_), VarType::Float64)
                | (Start::Int32(_), VarType::Int32)
                | (Start::Int64(_), VarType::Int64 | VarType::Enumeration(_))
                | (Start::UInt64(_), VarType::UInt64)
                | (Start::Boolean(_), VarType::Boolean)
                | (Start::String(_), VarType::String)
                | (Start::Binary(_), VarType::Binary { .. })
        )
    }
}

/// One row of the variable table (spec 2.4.7).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `initial`; `None` means the spec's default for causality and variability.
    pub initial: Option<Initial>,
    pub description: Option<String>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Value references of the clocks this variable is clocked by.
    pub clocks: Vec<u32>,
    /// Fixed array dimensions; empty for a scalar.
    pub dimensions: Vec<usize>,
    pub start: Option<Start>,
    /// `previous` (spec 2.4.7.4): marks a clocked state (listed as ClockedState).
    pub previous: Option<u32>,
    /// Float64 only: the layer passes NaN and ±∞ through to the model instead of
    /// rejecting the `fmi3SetFloat64` call. For inputs whose non-finite values the
    /// model handles itself (a sensor fault gives a status and a safe output).
    pub accepts_non_finite: bool,
    /// Outputs: the value references of the inputs this output depends on
    /// directly (ModelStructure `dependencies`, spec 2.4.8); `Some(vec![])` = no
    /// direct feedthrough; `None` = depends on every input (no attribute).
    pub dependencies: Option<Vec<u32>>,
    /// Float64 arrays whose elements have different units (a task-space vector
    /// of metres and radians): one unit per element. FMI 3.0 has one unit per
    /// variable and renders none for these; the FMI 2.0 scalars carry them.
    pub element_units: Option<Vec<String>>,
}

impl Variable {
    fn new(name: &str, vr: u32, ty: VarType) -> Self {
        let is_float = matches!(ty, VarType::Float64);
        let is_clock = matches!(ty, VarType::Clock(_));
        Variable {
            name: name.to_string(),
            value_reference: vr,
            ty,
            causality: if is_clock {
                Causality::Input
            } else {
                Causality::Local
            },
            variability: if is_float && !is_clock {
                Variability::Continuous
            } else {
                Variability::Discrete
            },
            initial: None,
            description: None,
            unit: None,
            min: None,
            max: None,
            clocks: Vec::new(),
            dimensions: Vec::new(),
            start: None,
            previous: None,
            accepts_non_finite: false,
            dependencies: None,
            element_units: None,
        }
    }
    /// A Float64 variable.
    pub fn float64(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Float64)
    }
    /// An Int32 variable.
    pub fn int32(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Int32)
    }
    /// An Int64 variable.
    pub fn int64(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Int64)
    }
    /// A UInt64 variable.
    pub fn uint64(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::UInt64)
    }
    /// A Boolean variable.
    pub fn boolean(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Boolean)
    }
    /// A String variable.
    pub fn string(name: &str, vr: u32) -> Self {
        Self::new(name, vr, VarType::String)
    }
    /// A Binary variable.
    pub fn binary(name: &str, vr: u32, mime_type: Option<&str>, max_size: Option<usize>) -> Self {
        Self::new(
            name,
            vr,
            VarType::Binary {
                mime_type: mime_type.map(str::to_string),
                max_size,
            },
        )
    }
    /// An Enumeration variable of the named `EnumerationType`.
    pub fn enumeration(name: &str, vr: u32, declared_type: &str) -> Self {
        Self::new(name, vr, VarType::Enumeration(declared_type.to_string()))
    }
    /// A Clock variable (input by default; see [`Variable::output`]).
    pub fn clock(name: &str, vr: u32, spec: ClockSpec) -> Self {
        Self::new(name, vr, VarType::Clock(spec))
    }
    /// `causality="input"`.
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }
    /// `causality="output"`.
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self
    }
    /// `causality="parameter"`, `variability="fixed"`.
    pub fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }
    /// `causality="parameter"`, `variability="tunable"`.
    pub fn tunable_parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self
    }
    /// `causality="calculatedParameter"`, `variability="fixed"`.
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }
    /// `causality="local"`.
    pub fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self
    }
    /// `variability="discrete"`.
    pub fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    /// `variability="continuous"`.
    pub fn continuous(mut self) -> Self {
        self.variability = Variability::Continuous;
        self
    }
    /// Explicit `initial`.
    pub fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    /// `description`.
    pub fn description(mut self, d: &str) -> Self {
        self.description = Some(d.to_string());
        self
    }
    /// `unit` (must be declared in the description's units).
    pub fn unit(mut self, u: &str) -> Self {
        self.unit = Some(u.to_string());
        self
    }
    /// `min`/`max` of a numeric variable; checked by `fmi3Set*`.
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    /// `min` alone of a numeric variable (no `max`); checked by `fmi3Set*`.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// `clocks="..."`: the variable is clocked (spec 2.2.8).
    pub fn clocked_by(mut self, clocks: &[u32]) -> Self {
        self.clocks = clocks.to_vec();
        self
    }
    /// Fixed array dimensions (`<Dimension start=".."/>`, spec 2.4.7.3).
    pub fn dims(mut self, dims: &[usize]) -> Self {
        self.dimensions = dims.to_vec();
        self
    }
    /// Lets NaN and ±∞ through `fmi3SetFloat64` to the model (see
    /// [`Variable::accepts_non_finite`]); by default they are rejected.
    pub fn accept_non_finite(mut self) -> Self {
        self.accepts_non_finite = true;
        self
    }
    /// The inputs an output depends on directly (`dependencies` in
    /// ModelStructure, spec 2.4.8); `&[]` declares no direct feedthrough.
    pub fn depends_on(mut self, inputs: &[u32]) -> Self {
        self.dependencies = Some(inputs.to_vec());
        self
    }
    /// One unit per element (see [`Variable::element_units`]).
    pub fn element_units(mut self, units: &[&str]) -> Self {
        self.element_units = Some(units.iter().map(|u| u.to_string()).collect());
        self
    }
    /// `previous` value reference (a clocked state, spec 2.4.8 ClockedState).
    pub fn previous(mut self, vr: u32) -> Self {
        self.previous = Some(vr);
        self
    }
    /// Start values.
    pub fn start(mut self, s: Start) -> Self {
        self.start = Some(s);
        self
    }
    /// Float64 start values.
    pub fn start_f64(self, v: &[f64]) -> Self {
        self.start(Start::Float64(v.to_vec()))
    }
    /// Number of scalar elements (product of dimensions; 1 for a scalar).
    pub fn element_count(&self) -> usize {
        self.dimensions.iter().product()
    }
    /// Effective `initial` (explicit or the default of spec 2.4.7.5, table of
    /// defaults by causality and variability).
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() || matches!(self.ty, VarType::Clock(_)) {
            return self.initial;
        }
        use Causality as C;
        use Variability as V;
        match (self.variability, self.causality) {
            (V::Constant, C::Output | C::Local) => Some(Initial::Exact),
            (V::Fixed | V::Tunable, C::Parameter | C::StructuralParameter) => Some(Initial::Exact),
            (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => Some(Initial::Calculated),
            (V::Discrete | V::Continuous, C::Input) => Some(Initial::Exact),
            (V::Discrete | V::Continuous, C::Output | C::Local) => Some(Initial::Calculated),
            _ => None,
        }
    }
    /// The clock spec if this is a clock.
    pub fn clock_spec(&self) -> Option<&ClockSpec> {
        match &self.ty {
            VarType::Clock(c) => Some(c),
            _ => None,
        }
    }
}

/// Description-level metadata plus the table (spec 2.4.1, 2.4.2, 4.3.1).
#[derive(Clone, Debug)]
pub struct FmuDescription {
    pub model_identifier: String,
    pub model_name: String,
    pub description: Option<String>,
    pub version: Option<String>,
    pub author: Option<String>,
    /// `DefaultExperiment`: start, stop, step size.
    pub default_experiment: Option<(f64, f64, f64)>,
    pub units: Vec<md::Unit>,
    /// `EnumerationType`s etc. referenced by `declaredType`.
    pub type_definitions: Vec<md::TypeDefinition>,
    /// Extra log categories of the model (the layer adds its own).
    pub log_categories: Vec<(String, String)>,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_communication_step_size: bool,
    /// The model needs its `resources/` folder: instantiation fails without a
    /// valid `resourcePath`.
    pub needs_resources: bool,
    pub variables: Vec<Variable>,
}

impl FmuDescription {
    /// A description with defaults: variable step size handled, no resources.
    pub fn new(model_identifier: &str, model_name: &str) -> Self {
        FmuDescription {
            model_identifier: model_identifier.to_string(),
            model_name: model_name.to_string(),
            description: None,
            version: None,
            author: None,
            default_experiment: None,
            units: Vec::new(),
            type_definitions: Vec::new(),
            log_categories: Vec::new(),
            can_handle_variable_communication_step_size: true,
            needs_resources: false,
            variables: Vec::new(),
        }
    }
}

/// Errors found when validating a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error("duplicate value reference {vr}: {first:?} and {second:?}")]
    DuplicateValueReference {
        vr: u32,
        first: String,
        second: String,
    },
    #[error("duplicate variable name {0:?}")]
    DuplicateName(String),
    #[error(
        "variable {name:?}: value reference {vr} outside its group {group} (1xxx clocks, 2xxx inputs, 3xxx outputs, 4xxx parameters, 5xxx locals)"
    )]
    WrongGroup {
        name: String,
        vr: u32,
        group: &'static str,
    },
    #[error("variable {name:?}: {reason}")]
    Invalid { name: String, reason: String },
    #[error("rendering the model description failed: {0}")]
    Render(String),
}

fn invalid(v: &Variable, reason: impl Into<String>) -> TableError {
    TableError::Invalid {
        name: v.name.clone(),
        reason: reason.into(),
    }
}

/// Log categories every FMU built on the layer offers (spec 2.4.6).
pub const LAYER_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Mode changes, clock ticks and other events"),
    ("logStatusWarning", "Messages with status fmi3Warning"),
    ("logStatusDiscard", "Messages with status fmi3Discard"),
    ("logStatusError", "Messages with status fmi3Error"),
    ("logStatusFatal", "Messages with status fmi3Fatal"),
];

/// A validated table with lookups, the rendered XML and the token.
#[derive(Debug)]
pub struct ModelInfo {
    pub description: FmuDescription,
    /// Variables, `time` first, in declaration order.
    pub variables: Vec<Variable>,
    /// `vr_index[vr]` = index into variables + 1 (0: no such reference): a lookup
    /// without a search for the gets and sets of every tick. Dense because
    /// validation keeps every value reference in its group's range (below 6000,
    /// [`group_of`]): at most 24 KB per FMU type.
    vr_index: Vec<u32>,
    pub instantiation_token: String,
    pub xml: String,
    /// All log category names (layer + model).
    pub log_categories: Vec<String>,
    /// Indices of clock variables.
    pub clock_indices: Vec<usize>,
    /// The model uses clocks: `eventModeUsed` must be true.
    pub needs_event_mode: bool,
    /// Index of the independent variable (`time`).
    pub time_index: usize,
}

impl ModelInfo {
    /// Validates the table and renders the model description.
    pub fn build(description: FmuDescription) -> Result<ModelInfo, TableError> {
        let mut variables = Vec::with_capacity(description.variables.len() + 1);
        if !description
            .variables
            .iter()
            .any(|v| v.causality == Causality::Independent)
        {
            variables.push(Variable {
                causality: Causality::Independent,
                variability: Variability::Continuous,
                description: Some("Simulation time".into()),
                unit: if description.units.iter().any(|u| u.name == "s") {
                    Some("s".into())
                } else {
                    None
                },
                ..Variable::float64("time", TIME_VR)
            });
        }
        variables.extend(description.variables.iter().cloned());
        validate(&description, &variables)?;
        let max_vr = variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap_or(0);
        let mut vr_index = vec![0u32; max_vr as usize + 1];
        for (i, v) in variables.iter().enumerate() {
            vr_index[v.value_reference as usize] = i as u32 + 1;
        }
        let clock_indices: Vec<usize> = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| matches!(v.ty, VarType::Clock(_)))
            .map(|(i, _)| i)
            .collect();
        let mut log_categories: Vec<String> = LAYER_LOG_CATEGORIES
            .iter()
            .map(|(n, _)| n.to_string())
            .collect();
        log_categories.extend(description.log_categories.iter().map(|(n, _)| n.clone()));
        let time_index = variables
            .iter()
            .position(|v| v.causality == Causality::Independent)
            .unwrap_or(0);
        let mut info = ModelInfo {
            time_index,
            needs_event_mode: !clock_indices.is_empty(),
            description,
            variables,
            vr_index,
            instantiation_token: String::new(),
            xml: String::new(),
            log_categories,
            clock_indices,
        };
        let placeholder = info.model_description("");
        let unsigned = md::render(&placeholder).map_err(|e| TableError::Render(e.to_string()))?;
        info.instantiation_token = token_of(&unsigned);
        let full = info.model_description(&info.instantiation_token);
        info.xml = md::render(&full).map_err(|e| TableError::Render(e.to_string()))?;
        Ok(info)
    }

    /// Index of a variable by value reference.
    #[inline]
    pub fn index_of(&self, vr: u32) -> Option<usize> {
        match self.vr_index.get(vr as usize) {
            Some(&i) if i > 0 => Some(i as usize - 1),
            _ => None,
        }
    }

    /// The variable with a value reference.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.index_of(vr).map(|i| &self.variables[i])
    }

    /// Builds the schema types of the model description (spec 2.4).
    pub fn model_description(&self, token: &str) -> md::ModelDescription {
        let d = &self.description;
        let mut cats: Vec<md::Category> = LAYER_LOG_CATEGORIES
            .iter()
            .map(|(n, desc)| md::Category {
                name: n.to_string(),
                description: Some(desc.to_string()),
            })
            .collect();
        cats.extend(d.log_categories.iter().map(|(n, desc)| md::Category {
            name: n.clone(),
            description: Some(desc.clone()),
        }));
        md::ModelDescription {
            fmi_version: "3.0".into(),
            model_name: d.model_name.clone(),
            instantiation_token: token.to_string(),
            description: d.description.clone(),
            author: d.author.clone(),
            version: d.version.clone(),
            copyright: None,
            license: None,
            generation_tool: Some(format!("fmi-layer {}", env!("CARGO_PKG_VERSION"))),
            generation_date_and_time: None,
            variable_naming_convention: Some(md::VariableNamingConvention::Structured),
            co_simulation: Some(md::CoSimulation {
                model_identifier: d.model_identifier.clone(),
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                can_handle_variable_communication_step_size: d
                    .can_handle_variable_communication_step_size,
                has_event_mode: self.needs_event_mode,
                ..Default::default()
            }),
            unit_definitions: (!d.units.is_empty()).then(|| md::UnitDefinitions {
                units: d.units.clone(),
            }),
            type_definitions: {
                let types = self.type_definitions();
                (!types.is_empty()).then_some(md::TypeDefinitions { types })
            },
            log_categories: Some(md::LogCategories { categories: cats }),
            default_experiment: d
                .default_experiment
                .map(|(t0, t1, h)| md::DefaultExperiment {
                    start_time: Some(md::Double(t0)),
                    stop_time: Some(md::Double(t1)),
                    tolerance: None,
                    step_size: Some(md::Double(h)),
                }),
            model_variables: md::ModelVariables {
                variables: self.variables.iter().map(render_variable).collect(),
            },
            model_structure: self.model_structure(),
        }
    }

    /// The model's type definitions plus one `Float64Type` per unit used by a
    /// variable (spec 2.4.5). Units are carried by these declared types rather
    /// than by a `unit` attribute on the variable, which the `fmi` crate's strict
    /// schema (fmi-schema 0.8) does not accept on `<Float64>`.
    fn type_definitions(&self) -> Vec<md::TypeDefinition> {
        let mut types = self.description.type_definitions.clone();
        for v in &self.variables {
            if let Some(u) = &v.unit {
                let name = unit_type_name(u);
                let exists = types.iter().any(|t| match t {
                    md::TypeDefinition::Float64Type(f) => f.name == name,
                    _ => false,
                });
                if !exists {
                    types.push(md::TypeDefinition::Float64Type(md::Float64Type {
                        name,
                        unit: Some(u.clone()),
                        ..Default::default()
                    }));
                }
            }
        }
        types
    }

    /// ModelStructure derived from the table (spec 2.4.8): every output in
    /// `<Output>`; clocked states (variables with `previous`) in `<ClockedState>`;
    /// `<InitialUnknown>` for outputs with `initial` approx/calculated that are not
    /// clocked (output clocks included) and for calculated parameters.
    fn model_structure(&self) -> md::ModelStructure {
        let mut ms = md::ModelStructure::default();
        for v in &self.variables {
            let vr = v.value_reference;
            if v.causality == Causality::Output {
                ms.outputs.push(md::Unknown {
                    dependencies: v.dependencies.clone().map(md::List),
                    ..md::Unknown::new(vr)
                });
            }
            if v.previous.is_some() {
                ms.clocked_states.push(md::Unknown::new(vr));
            }
            let is_clock = matches!(v.ty, VarType::Clock(_));
            let output_unknown = v.causality == Causality::Output
                && v.clocks.is_empty()
                && (is_clock
                    || matches!(
                        v.effective_initial(),
                        Some(Initial::Approx | Initial::Calculated)
                    ));
            if output_unknown || v.causality == Causality::CalculatedParameter {
                ms.initial_unknowns.push(md::Unknown::new(vr));
            }
        }
        ms
    }
}

/// FNV-1a over the bytes with two offsets, printed as a GUID-like token.
pub(crate) fn token_of(xml: &str) -> String {
    use crate::fnv::{FNV_OFFSET, fnv1a64 as fnv};
    let a = fnv(xml.as_bytes(), FNV_OFFSET);
    let b = fnv(xml.as_bytes(), 0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn group_of(v: &Variable) -> (&'static str, std::ops::RangeInclusive<u32>) {
    if matches!(v.ty, VarType::Clock(_)) {
        return ("clocks 1xxx", 1000..=1999);
    }
    match v.causality {
        Causality::Independent => ("independent 0", 0..=0),
        Causality::Input => ("inputs 2xxx", 2000..=2999),
        Causality::Output => ("outputs 3xxx", 3000..=3999),
        Causality::Parameter | Causality::CalculatedParameter | Causality::StructuralParameter => {
            ("parameters 4xxx", 4000..=4999)
        }
        Causality::Local => ("locals 5xxx", 5000..=5999),
    }
}

fn validate(d: &FmuDescription, vars: &[Variable]) -> Result<(), TableError> {
    if d.model_identifier.is_empty()
        || !d
            .model_identifier
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        return Err(TableError::Invalid {
            name: d.model_identifier.clone(),
            reason: "modelIdentifier must be a non-empty C identifier".into(),
        });
    }
    let mut by_vr: HashMap<u32, &Variable> = HashMap::new();
    let mut names = HashSet::new();
    for v in vars {
        if let Some(first) = by_vr.insert(v.value_reference, v) {
            return Err(TableError::DuplicateValueReference {
                vr: v.value_reference,
                first: first.name.clone(),
                second: v.name.clone(),
            });
        }
        if v.name.is_empty() || !names.insert(v.name.as_str()) {
            return Err(TableError::DuplicateName(v.name.clone()));
        }
    }
    let units: HashSet<&str> = d.units.iter().map(|u| u.name.as_str()).collect();
    let enums: HashMap<&str, &md::EnumerationType> = d
        .type_definitions
        .iter()
        .filter_map(|t| match t {
            md::TypeDefinition::EnumerationType(e) => Some((e.name.as_str(), e)),
            _ => None,
        })
        .collect();
    let independents = vars
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .count();
    if independents != 1 {
        return Err(TableError::Invalid {
            name: "time".into(),
            reason: format!("exactly one independent variable required, found {independents}"),
        });
    }
    for v in vars {
        let (group, range) = group_of(v);
        if !range.contains(&v.value_reference) {
            return Err(TableError::WrongGroup {
                name: v.name.clone(),
                vr: v.value_reference,
                group,
            });
        }
        legal_combination(v)?;
        if let Some(eu) = &v.element_units {
            if eu.len() != v.element_count()
                || !matches!(v.ty, VarType::Float64)
                || v.unit.is_some()
            {
                return Err(invalid(
                    v,
                    "element_units needs a Float64 array without unit, one unit per element",
                ));
            }
            if let Some(u) = eu.iter().find(|u| !units.contains(u.as_str())) {
                return Err(invalid(v, format!("unit {u:?} is not in UnitDefinitions")));
            }
        }
        if let Some(deps) = &v.dependencies {
            if v.causality != Causality::Output {
                return Err(invalid(v, "only outputs declare dependencies"));
            }
            if let Some(d) = deps.iter().find(|d| {
                !by_vr
                    .get(d)
                    .is_some_and(|x| x.causality == Causality::Input && x.clock_spec().is_none())
            }) {
                return Err(invalid(
                    v,
                    format!("dependencies refer to {d}, which is not an input variable"),
                ));
            }
        }
        if let Some(u) = &v.unit {
            if !units.contains(u.as_str()) {
                return Err(invalid(v, format!("unit {u:?} is not in UnitDefinitions")));
            }
            if !matches!(v.ty, VarType::Float64) {
                return Err(invalid(v, "only Float64 variables carry a unit"));
            }
        }
        if v.dimensions.contains(&0) {
            return Err(invalid(v, "array dimensions must be at least 1"));
        }
        if let VarType::Enumeration(t) = &v.ty {
            let Some(e) = enums.get(t.as_str()) else {
                return Err(invalid(
                    v,
                    format!("declaredType {t:?} is not an EnumerationType"),
                ));
            };
            if let Some(Start::Int64(s)) = &v.start
                && let Some(bad) = s.iter().find(|x| !e.items.iter().any(|i| i.value == **x))
            {
                return Err(invalid(v, format!("start {bad} is not an item of {t:?}")));
            }
        }
        for c in &v.clocks {
            match by_vr.get(c) {
                Some(cv) if matches!(cv.ty, VarType::Clock(_)) => {}
                _ => {
                    return Err(invalid(
                        v,
                        format!("clocks= refers to {c}, which is not a Clock"),
                    ));
                }
            }
        }
        if !v.clocks.is_empty() && !matches!(v.variability, Variability::Discrete) {
            return Err(invalid(v, "clocked variables must be discrete"));
        }
        if let Some(p) = v.previous
            && (v.clocks.is_empty() || !by_vr.contains_key(&p))
        {
            return Err(invalid(
                v,
                "previous= needs a clocked variable and an existing value reference",
            ));
        }
        if let Some(c) = v.clock_spec() {
            if !v.dimensions.is_empty() || v.start.is_some() || !v.clocks.is_empty() {
                return Err(invalid(v, "a Clock is a scalar without start or clocks"));
            }
            check_clock(v, c, &by_vr)?;
            continue;
        }
        let needs_start = v.causality == Causality::Input
            || matches!(
                v.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            );
        match &v.start {
            Some(s) => {
                if !s.fits(&v.ty) {
                    return Err(invalid(
                        v,
                        format!("start values do not fit type {}", v.ty.name()),
                    ));
                }
                if s.len() != v.element_count() {
                    return Err(invalid(
                        v,
                        format!(
                            "{} start values for {} elements",
                            s.len(),
                            v.element_count()
                        ),
                    ));
                }
                if v.effective_initial() == Some(Initial::Calculated) {
                    return Err(invalid(v, "initial=calculated must not have a start value"));
                }
                if let Start::Float64(x) = s
                    && let Some(bad) = x.iter().find(|x| {
                        !x.is_finite()
                            || v.min.is_some_and(|m| **x < m)
                            || v.max.is_some_and(|m| **x > m)
                    })
                {
                    return Err(invalid(
                        v,
                        format!("start {bad} is not finite or out of range"),
                    ));
                }
                if let (
                    Start::Binary(b),
                    VarType::Binary {
                        max_size: Some(m), ..
                    },
                ) = (s, &v.ty)
                    && b.iter().any(|x| x.len() > *m)
                {
                    return Err(invalid(v, "binary start longer than maxSize"));
                }
            }
            None if needs_start => return Err(invalid(v, "a start value is required")),
            None => {}
        }
    }
    Ok(())
}

fn check_clock(
    v: &Variable,
    c: &ClockSpec,
    by_vr: &HashMap<u32, &Variable>,
) -> Result<(), TableError> {
    use IntervalVariability as I;
    match (v.causality, c.interval_variability) {
        (Causality::Input, I::Constant) => {
            if !c.interval_decimal.is_some_and(|x| x.is_finite() && x > 0.0) {
                return Err(invalid(v, "a constant clock needs intervalDecimal > 0"));
            }
        }
        (Causality::Input, I::Fixed) => match (c.interval_decimal, c.interval_parameter) {
            (Some(x), None) if x.is_finite() && x > 0.0 => {}
            (None, Some(p)) => match by_vr.get(&p) {
                Some(pv)
                    if pv.ty == VarType::Float64
                        && pv.causality == Causality::Parameter
                        && pv.variability == Variability::Fixed
                        && pv.dimensions.is_empty() => {}
                _ => {
                    return Err(invalid(
                        v,
                        format!("interval parameter {p} must be a scalar fixed Float64 parameter"),
                    ));
                }
            },
            _ => {
                return Err(invalid(
                    v,
                    "a fixed clock needs either intervalDecimal > 0 or an interval parameter",
                ));
            }
        },
        (Causality::Input | Causality::Output, I::Triggered) => {
            if c.interval_decimal.is_some() || c.interval_parameter.is_some() {
                return Err(invalid(v, "a triggered clock has no interval"));
            }
        }
        (cz, iv) => {
            return Err(invalid(
                v,
                format!(
                    "clocks with causality {cz} and intervalVariability {iv:?} are not supported"
                ),
            ));
        }
    }
    if v.variability != Variability::Discrete {
        return Err(invalid(v, "clocks have variability discrete"));
    }
    if !(c.shift_decimal.is_finite() && c.shift_decimal >= 0.0) {
        return Err(invalid(v, "shiftDecimal must be finite and >= 0"));
    }
    if c.resolution == Some(0) {
        return Err(invalid(v, "resolution must be > 0"));
    }
    Ok(())
}

/// Legal causality/variability/initial combinations (spec 2.4.7.4-5, the table of
/// combinations; as checked by fmpy's validation).
fn legal_combination(v: &Variable) -> Result<(), TableError> {
    use Causality as C;
    use Variability as V;
    if matches!(v.ty, VarType::Clock(_)) {
        return Ok(());
    }
    let i = v.effective_initial();
    let ok = match (v.causality, v.variability, i) {
        (C::Parameter | C::StructuralParameter, V::Fixed | V::Tunable, Some(Initial::Exact)) => {
            true
        }
        (
            C::CalculatedParameter,
            V::Fixed | V::Tunable,
            Some(Initial::Calculated | Initial::Approx),
        ) => true,
        (C::Input, V::Discrete | V::Continuous, Some(Initial::Exact)) => true,
        (C::Output, V::Constant, Some(Initial::Exact)) => true,
        (C::Output, V::Discrete | V::Continuous, Some(_)) => true,
        (C::Local, V::Constant, Some(Initial::Exact)) => true,
        (C::Local, V::Fixed | V::Tunable, Some(Initial::Calculated | Initial::Approx)) => true,
        (C::Local, V::Discrete | V::Continuous, Some(_)) => true,
        (C::Independent, V::Continuous, None) => v.ty == VarType::Float64,
        _ => false,
    };
    if !ok {
        return Err(invalid(
            v,
            format!(
                "illegal combination causality={} variability={:?} initial={i:?}",
                v.causality, v.variability
            ),
        ));
    }
    if v.variability == V::Continuous && v.ty != VarType::Float64 {
        return Err(invalid(v, "only Float64 variables can be continuous"));
    }
    Ok(())
}

/// Name of the generated `Float64Type` that carries a unit.
pub fn unit_type_name(unit: &str) -> String {
    format!("Float64.{unit}")
}

fn opt_list<T: Clone>(s: &[T]) -> Option<md::List<T>> {
    Some(md::List(s.to_vec()))
}

fn render_variable(v: &Variable) -> md::ModelVariable {
    let clocks = (!v.clocks.is_empty()).then(|| md::List(v.clocks.clone()));
    let dims: Vec<md::Dimension> = v
        .dimensions
        .iter()
        .map(|&n| md::Dimension {
            start: Some(n as u64),
            value_reference: None,
        })
        .collect();
    let causality = Some(v.causality);
    let variability = Some(v.variability);
    let description = v.description.clone();
    let name = v.name.clone();
    let value_reference = v.value_reference;
    macro_rules! int_var {
        ($variant:ident, $start:ident) => {{
            let start = match &v.start {
                Some(Start::$start(s)) => opt_list(s),
                _ => None,
            };
            md::ModelVariable::$variant(md::IntegerVariable {
                name,
                value_reference,
                description,
                causality,
                variability,
                can_handle_multiple_set_per_time_instant: None,
                clocks,
                declared_type: None,
                intermediate_update: None,
                previous: v.previous,
                initial: v.initial,
                quantity: None,
                min: None,
                max: None,
                start,
                dimensions: dims,
            })
        }};
    }
    match &v.ty {
        VarType::Float64 => md::ModelVariable::Float64(md::FloatVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks,
            declared_type: v.unit.as_deref().map(unit_type_name),
            intermediate_update: None,
            previous: v.previous,
            initial: v.initial,
            quantity: None,
            unit: None,
            display_unit: None,
            relative_quantity: None,
            unbounded: None,
            min: v.min.map(md::Double),
            max: v.max.map(md::Double),
            nominal: None,
            start: match &v.start {
                Some(Start::Float64(s)) => opt_list(s),
                _ => None,
            },
            derivative: None,
            reinit: None,
            dimensions: dims,
        }),
        VarType::Int32 => int_var!(Int32, Int32),
        VarType::Int64 => int_var!(Int64, Int64),
        VarType::UInt64 => int_var!(UInt64, UInt64),
        VarType::Boolean => md::ModelVariable::Boolean(md::BooleanVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks,
            declared_type: None,
            intermediate_update: None,
            previous: v.previous,
            initial: v.initial,
            start: match &v.start {
                Some(Start::Boolean(s)) => opt_list(s),
                _ => None,
            },
            dimensions: dims,
        }),
        VarType::String => md::ModelVariable::String(md::StringVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks,
            declared_type: None,
            intermediate_update: None,
            previous: v.previous,
            initial: v.initial,
            dimensions: dims,
            start: match &v.start {
                Some(Start::String(s)) => s
                    .iter()
                    .map(|x| md::StartValue { value: x.clone() })
                    .collect(),
                _ => Vec::new(),
            },
        }),
        VarType::Binary {
            mime_type,
            max_size,
        } => md::ModelVariable::Binary(md::BinaryVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks,
            declared_type: None,
            intermediate_update: None,
            previous: v.previous,
            initial: v.initial,
            mime_type: mime_type.clone(),
            max_size: max_size.map(|m| m as u64),
            dimensions: dims,
            start: match &v.start {
                Some(Start::Binary(s)) => s
                    .iter()
                    .map(|x| md::StartValue {
                        value: md::to_hex(x),
                    })
                    .collect(),
                _ => Vec::new(),
            },
        }),
        VarType::Enumeration(t) => md::ModelVariable::Enumeration(md::EnumerationVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks,
            declared_type: Some(t.clone()),
            intermediate_update: None,
            previous: v.previous,
            initial: v.initial,
            quantity: None,
            min: None,
            max: None,
            start: match &v.start {
                Some(Start::Int64(s)) => opt_list(s),
                _ => None,
            },
            dimensions: dims,
        }),
        VarType::Clock(c) => md::ModelVariable::Clock(md::ClockVariable {
            name,
            value_reference,
            description,
            causality,
            variability,
            can_handle_multiple_set_per_time_instant: None,
            clocks: None,
            declared_type: None,
            can_be_deactivated: c.can_be_deactivated.then_some(true),
            priority: c.priority,
            interval_variability: c.interval_variability,
            interval_decimal: c.interval_decimal.map(md::Double),
            shift_decimal: (c.shift_decimal != 0.0).then_some(md::Double(c.shift_decimal)),
            supports_fraction: c.resolution.map(|_| true),
            resolution: c.resolution,
            interval_counter: None,
            shift_counter: None,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_found_by_the_index() {
        let mut d = FmuDescription::new("Lookup", "Lookup");
        d.variables = vec![
            Variable::float64("u", 2001).input().start_f64(&[0.0]),
            Variable::float64("y", 3999).output(),
            Variable::float64("k", 4000).parameter().start_f64(&[1.0]),
        ];
        let info = ModelInfo::build(d).expect("valid table");
        assert_eq!(info.vr_index.len(), 4001);
        for (i, v) in info.variables.iter().enumerate() {
            assert_eq!(info.index_of(v.value_reference), Some(i), "{}", v.name);
        }
        for vr in [1, 2000, 2002, 3998, 4001, 5000, 65_535, 1 << 20, u32::MAX] {
            assert_eq!(info.index_of(vr), None, "{vr}");
        }
    }
}
