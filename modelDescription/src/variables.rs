//! Model variables (spec 2.4.7): causality, variability, initial, the variable kinds
//! (Float, Integer, Boolean, String, Binary, Enumeration, Clock) and their dimensions
//! and start values.
use std::fmt;

use serde::{Deserialize, Serialize};

use crate::{Double, List, ListItem};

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

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}
