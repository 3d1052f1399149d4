//! The FMI 3.0 model description of a variable table (spec 2.4):
//! `ModelInfo::build` validates the table, renders `modelDescription.xml` with
//! its `ModelVariables`, `TypeDefinitions` (one `Float64Type` per unit) and a
//! derived `ModelStructure` (spec 2.4.8: Outputs, ClockedStates,
//! InitialUnknowns), and derives the `instantiationToken` (spec 2.4.1) as a
//! hash of the XML rendered without it, so the binary and the packaged XML
//! always agree.

use model_description as md;

use crate::core::table::{Causality, FmuDescription, Initial, ModelInfo, Start, VarType, Variable};
use crate::core::validate::{TableError, validated};
use crate::fnv::token_of;

impl ModelInfo {
    /// Validates the table ([`validated`]) and renders its FMI 3.0 model
    /// description and `instantiationToken` into it: the [`ModelInfo`] of an
    /// FMU (`describe_fmu!`), which both front ends use.
    pub fn build(description: FmuDescription) -> Result<ModelInfo, TableError> {
        let mut info = validated(description)?;
        let placeholder = info.model_description("");
        let unsigned = md::render(&placeholder).map_err(|e| TableError::Render(e.to_string()))?;
        info.instantiation_token = token_of(&unsigned);
        info.xml = signed(&unsigned, &info.instantiation_token)?;
        Ok(info)
    }

    /// Builds the schema types of the model description (spec 2.4).
    pub fn model_description(&self, token: &str) -> md::ModelDescription {
        let d = &self.description;
        let cats = d.log_category_list();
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
            default_experiment: d.default_experiment_element(),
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

/// The model description rendered without a token (`unsigned`, whose hash
/// the token is) with `token` put into its `instantiationToken` attribute:
/// the bytes a second rendering with the token would give (the attribute
/// is the root element's third, its empty value the first
/// `instantiationToken=""` in the text: an attribute value before it holds
/// no `"` unescaped; the token itself needs no escaping), without rendering
/// the description again at every load of the library.
fn signed(unsigned: &str, token: &str) -> Result<String, TableError> {
    const EMPTY: &str = "instantiationToken=\"\"";
    if token.contains(['"', '&', '<']) {
        return Err(TableError::Render(format!(
            "instantiationToken {token:?} needs escaping"
        )));
    }
    let Some(at) = unsigned.find(EMPTY) else {
        return Err(TableError::Render(
            "the unsigned model description has no empty instantiationToken".into(),
        ));
    };
    let attr = at + EMPTY.len() - 1;
    let mut xml = String::with_capacity(unsigned.len() + token.len());
    xml.push_str(&unsigned[..attr]);
    xml.push_str(token);
    xml.push_str(&unsigned[attr..]);
    Ok(xml)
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
    use crate::{FmuDescription, Variable};

    /// `ModelInfo::build` signs the unsigned rendering in place: the bytes
    /// equal a rendering of the description with the token, also when the
    /// model's texts spell the empty attribute or need escaping.
    #[test]
    fn the_signed_xml_is_the_rendering_with_the_token() {
        let mut d = FmuDescription::new("Signed", "Signed instantiationToken=\"\" & <co>");
        d.description = Some("instantiationToken=\"\" in a description".into());
        d.variables = vec![
            Variable::float64("u", 2001)
                .input()
                .start_f64(&[0.0])
                .description("instantiationToken=\"\""),
            Variable::float64("y", 3001).output(),
        ];
        let info = ModelInfo::build(d).expect("valid");
        let rendered = md::render(&info.model_description(&info.instantiation_token)).expect("xml");
        assert_eq!(info.xml, rendered);
        assert_eq!(
            info.xml.matches(info.instantiation_token.as_str()).count(),
            1,
            "{}",
            info.xml
        );
        let unsigned = md::render(&info.model_description("")).expect("xml");
        assert_eq!(info.instantiation_token, token_of(&unsigned));
        assert_ne!(info.xml, unsigned);
    }

    #[test]
    fn a_token_that_would_need_escaping_is_refused() {
        let unsigned = "<a instantiationToken=\"\"/>";
        assert_eq!(
            signed(unsigned, "{1}").expect("signed"),
            "<a instantiationToken=\"{1}\"/>"
        );
        assert!(signed(unsigned, "a\"b").is_err());
        assert!(signed("<a/>", "{1}").is_err());
    }
}
