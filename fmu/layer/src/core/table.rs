//! The variable table: the one source of truth of an FMU's variables.
//!
//! An FMU crate declares its variables once, as a [`FmuDescription`] with a list of
//! [`Variable`]s. The layer checks it ([`crate::core::validate`]) and keeps it as a
//! [`ModelInfo`] with lookups by value reference, from which
//! - the front ends render their model descriptions (FMI 3.0:
//!   [`crate::fmi3::description`], with the `instantiationToken` that
//!   [`ModelInfo`] carries; FMI 2.0: [`crate::fmi2::table`]),
//! - the core dispatches `fmi3Get*`/`fmi3Set*` and checks types, sizes, causality,
//!   variability and clock activity (spec 2.2.6, 2.3).
//!
//! Value references are explicit and grouped by role, never derived from
//! declaration order: `0` the independent variable `time` (added by the layer),
//! `1xxx` clocks, `2xxx` inputs, `3xxx` outputs, `4xxx` parameters
//! (parameter, calculatedParameter, structuralParameter), `5xxx` locals.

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
    /// Number of start values.
    pub(crate) fn len(&self) -> usize {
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
    /// Whether the start values are of the variable type `ty`.
    pub(crate) fn fits(&self, ty: &VarType) -> bool {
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
    /// An FMI 3.0-only variable (such as an FMI-LS-BUS terminal's parameters):
    /// the FMI 2.0 view leaves it out, like Binary variables and clocks; the
    /// model sees its start value there.
    pub fmi3_only: bool,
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
            fmi3_only: false,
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
    /// Leaves the variable out of the FMI 2.0 view ([`Variable::fmi3_only`]).
    pub fn fmi3_only(mut self) -> Self {
        self.fmi3_only = true;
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
    /// FMI-LS-BUS network terminals (FMI 3.0 only): rendered into
    /// `terminalsAndIcons/terminalsAndIcons.xml`, with the layered standard's
    /// manifest, when not empty.
    pub bus_terminals: Vec<BusTerminal>,
}

/// The MIME type of the `Rx_Data`/`Tx_Data` members of a CAN bus terminal
/// (FMI-LS-BUS 1.0 §4.3.4, table `table-mime-types`); equal to
/// `allegro_can::lsbus::MIME_TYPE` (checked in the fixture's tests).
pub const CAN_MIME_TYPE: &str = "application/org.fmi-standard.fmi-ls-bus.can; version=\"1.0.0\"";

/// The member name of the configuration terminal's bus notification
/// parameter (FMI-LS-BUS 1.0.0, CAN "Bus Notification Parameter":
/// `memberName = "BusNotifications"`).
pub const BUS_NOTIFICATION_MEMBER: &str = "BusNotifications";

/// One FMI-LS-BUS 1.0 network terminal (`terminalKind =
/// "org.fmi-ls-bus.network-terminal"`, `matchingRule =
/// "org.fmi-ls-bus.transceiver"`): the names of its four member variables and
/// of the optional configuration terminal's bus notification parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct BusTerminal {
    /// The network's name (the terminal's `name`), e.g. `CAN`.
    pub name: String,
    pub description: Option<String>,
    /// Binary input clocked by `rx_clock`.
    pub rx_data: String,
    /// Triggered input clock.
    pub rx_clock: String,
    /// Binary output clocked by `tx_clock`.
    pub tx_data: String,
    /// The clock of `tx_data`.
    pub tx_clock: String,
    /// Boolean fixed parameter, member `BusNotifications` of the nested configuration
    /// terminal.
    pub bus_notification: Option<String>,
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
            bus_terminals: Vec::new(),
        }
    }

    /// The log categories of a model description (spec 2.4.6, the same element
    /// in FMI 3.0 and 2.0): the layer's ([`LAYER_LOG_CATEGORIES`]), then the
    /// model's.
    pub(crate) fn log_category_list(&self) -> Vec<md::Category> {
        let mut cats: Vec<md::Category> = LAYER_LOG_CATEGORIES
            .iter()
            .map(|(n, desc)| md::Category {
                name: n.to_string(),
                description: Some(desc.to_string()),
            })
            .collect();
        cats.extend(self.log_categories.iter().map(|(n, desc)| md::Category {
            name: n.clone(),
            description: Some(desc.clone()),
        }));
        cats
    }

    /// The `DefaultExperiment` element of a model description (the same in FMI
    /// 3.0 and 2.0): start, stop and step size, no tolerance.
    pub(crate) fn default_experiment_element(&self) -> Option<md::DefaultExperiment> {
        self.default_experiment
            .map(|(t0, t1, h)| md::DefaultExperiment {
                start_time: Some(md::Double(t0)),
                stop_time: Some(md::Double(t1)),
                tolerance: None,
                step_size: Some(md::Double(h)),
            })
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

/// A validated table with lookups, the model description and its token.
///
/// Built by [`crate::core::validate::validated`] (checked, indexed, `xml` and
/// `instantiation_token` empty) or, for an FMU, by `ModelInfo::build` of the FMI
/// 3.0 front end ([`crate::fmi3::description`]), which also renders the FMI 3.0
/// `modelDescription.xml` and its token into it.
#[derive(Debug)]
pub struct ModelInfo {
    pub description: FmuDescription,
    /// Variables, `time` first, in declaration order.
    pub variables: Vec<Variable>,
    /// `vr_index[vr]` = index into variables + 1 (0: no such reference): a lookup
    /// without a search for the gets and sets of every tick. Dense because
    /// validation keeps every value reference in its group's range (below 6000,
    /// `validate::group_of`): at most 24 KB per FMU type.
    vr_index: Vec<u32>,
    /// The `instantiationToken` of the FMI 3.0 model description (also the
    /// identity of a serialised FMU state of either front end).
    pub instantiation_token: String,
    /// The FMI 3.0 `modelDescription.xml`.
    pub xml: String,
    /// All log category names (layer + model).
    pub log_categories: Vec<String>,
    /// Indices of clock variables.
    pub clock_indices: Vec<usize>,
    /// Indices of the periodic (`constant` or `fixed` interval) input clocks,
    /// the ones the importer must tick (`Core::tick_inside` looks at these
    /// at every `fmi3DoStep`).
    pub periodic_input_clocks: Vec<usize>,
    /// The model uses clocks: `hasEventMode = true`.
    pub needs_event_mode: bool,
    /// An input clock is time-based (the importer must tick it in Event
    /// Mode): `eventModeUsed` must be true. An FMU whose clocks are all
    /// triggered (a bus terminal) also runs without Event Mode, its clocked
    /// variables unused.
    pub requires_event_mode: bool,
    /// Index of the independent variable (`time`).
    pub time_index: usize,
}

/// The rows of a table: `time` first (added unless the table declares an
/// independent variable; unit `s` if the table declares it), then the declared
/// variables in their order.
pub(crate) fn rows_with_time(description: &FmuDescription) -> Vec<Variable> {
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
    variables
}

impl ModelInfo {
    /// The lookups of a validated table (`variables` from [`rows_with_time`],
    /// checked by [`crate::core::validate::validated`]); no model description yet.
    pub(crate) fn indexed(description: FmuDescription, variables: Vec<Variable>) -> ModelInfo {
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
        let periodic_input_clocks: Vec<usize> = clock_indices
            .iter()
            .copied()
            .filter(|&i| {
                let v = &variables[i];
                v.causality == Causality::Input && v.clock_spec().is_some_and(|c| c.is_periodic())
            })
            .collect();
        ModelInfo {
            time_index,
            needs_event_mode: !clock_indices.is_empty(),
            requires_event_mode: !periodic_input_clocks.is_empty(),
            periodic_input_clocks,
            description,
            variables,
            vr_index,
            instantiation_token: String::new(),
            xml: String::new(),
            log_categories,
            clock_indices,
        }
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
        let rows = rows_with_time(&d);
        let info = ModelInfo::indexed(d, rows);
        assert_eq!(info.vr_index.len(), 4001);
        for (i, v) in info.variables.iter().enumerate() {
            assert_eq!(info.index_of(v.value_reference), Some(i), "{}", v.name);
        }
        for vr in [1, 2000, 2002, 3998, 4001, 5000, 65_535, 1 << 20, u32::MAX] {
            assert_eq!(info.index_of(vr), None, "{vr}");
        }
    }
}
