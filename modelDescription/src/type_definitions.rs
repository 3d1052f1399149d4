//! Type definitions (spec 2.4.5): Float64 types, enumeration types and clock types.
use serde::{Deserialize, Serialize};

use crate::{Double, IntervalVariability};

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
