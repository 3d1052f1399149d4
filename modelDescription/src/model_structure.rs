//! The model structure (spec 2.4.8): outputs, derivatives, clocked states, initial
//! unknowns and event indicators with their dependencies.
use serde::{Deserialize, Serialize};

use crate::{List, ListItem};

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
