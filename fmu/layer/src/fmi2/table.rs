//! The FMI 2.0 view of a variable table: every element of every (array)
//! variable becomes one `ScalarVariable`, rendered from the same
//! [`ModelInfo`] as the FMI 3.0 model description (no second list).
//!
//! - Names: structured, 1-based (`q[1]` … `q[9]`; `a[1,2]` for a matrix, row-major),
//!   FMI 2.0 spec 2.2.9 and the Modelica convention.
//! - Value references: `1000 · (FMI 3 value reference) + (0-based element index)`,
//!   so `q[1]` is 2001000 and the scalar `solver_status` 3006000.
//! - Types: Float64 → Real (with `unit`, `min`, `max`), Int32 → Integer,
//!   Int64 and UInt64 → Integer (values outside the `fmi2Integer` range are
//!   refused on set and saturated on get), Boolean → Boolean, String → String,
//!   Enumeration → Enumeration of a `SimpleType`. Clocks and Binary variables have
//!   no FMI 2.0 counterpart and are left out; so are the independent variable and
//!   the variables marked FMI 3.0-only (`Variable::fmi3_only`, e.g. a bus
//!   terminal's parameters).
//! - Integer forms: every Enumeration *parameter* is also an Integer scalar
//!   `<name>_code` (`law_code` beside `law`), listed after all other scalars,
//!   for importers that do not support FMI 2.0 enumerations (libcosim ignores
//!   them). Its value reference is `1000 · vr + 500 + k` (FMI 2.0 forbids an
//!   Integer alias of an Enumeration, so it is a scalar of its own), `min`/`max`
//!   are the smallest and largest item values, its description lists the items.
//!   Both scalars read and write the *same* value of the table: a write through
//!   either is checked as an enumeration item and becomes the parameter's value
//!   (the last write wins), a read of either returns it. See [`Scalar2::integer_form`].
//! - ModelStructure: every output in `<Outputs>` with `dependencies` mapped to
//!   scalar indices (see [`Info2::build`] for FMUs with clocks),
//!   `<InitialUnknowns>` for outputs with `initial` approx/calculated and
//!   calculated parameters.

use model_description as md;
use model_description::fmi2 as md2;
use model_description::{Causality, Initial};

use crate::fnv::token_of;
use crate::table::{ModelInfo, VarType, Variable};
use crate::values::Slot;

/// The FMI 2.0 base type of a scalar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Kind {
    /// The name used in messages (`fmi2GetReal` reads `Real`).
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
            Kind::Enumeration => "Enumeration",
        }
    }
}

/// One FMI 2.0 scalar variable: element `element` of variable `var` of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Scalar2 {
    pub name: String,
    pub value_reference: u32,
    /// Index into [`ModelInfo::variables`].
    pub var: usize,
    /// Row-major element index.
    pub element: usize,
    pub kind: Kind,
    /// The Integer form `<name>_code` of an Enumeration parameter: the same
    /// value as the Enumeration scalar of (`var`, `element`), under its own value
    /// reference (`1000 · vr + INTEGER_FORM_OFFSET + k`) and kind Integer. One value,
    /// two names: no second storage, so nothing to reconcile, nothing new in
    /// the FMU state; of two writes the last one is the value.
    pub integer_form: bool,
}

/// Offset of the Integer forms' value references in their variable's block:
/// `law` is 4001000, `law_code` 4001500.
pub const INTEGER_FORM_OFFSET: u32 = 500;

/// Suffix of the Integer form's name: `law` → `law_code`.
pub const INTEGER_FORM_SUFFIX: &str = "_code";

/// The validated FMI 2.0 view of an FMU, built once per FMU type.
#[derive(Debug)]
pub struct Info2 {
    pub info: &'static ModelInfo,
    /// In `ModelVariables` order.
    pub scalars: Vec<Scalar2>,
    /// `(value reference, index into scalars)`, sorted.
    by_vr: Vec<(u32, usize)>,
    pub guid: String,
    pub xml: String,
}

/// The FMI 2.0 value reference of element `k` of the FMI 3 variable `vr`.
pub fn value_reference(vr3: u32, k: usize) -> u32 {
    vr3 * 1000 + k as u32
}

fn kind_of(v: &Variable) -> Option<Kind> {
    match v.ty {
        VarType::Float64 => Some(Kind::Real),
        VarType::Int32 | VarType::Int64 | VarType::UInt64 => Some(Kind::Integer),
        VarType::Boolean => Some(Kind::Boolean),
        VarType::String => Some(Kind::String),
        VarType::Enumeration(_) => Some(Kind::Enumeration),
        VarType::Binary { .. } | VarType::Clock(_) => None,
    }
}

/// 1-based structured name of element `k` of an array with `dims`.
fn element_name(name: &str, dims: &[usize], k: usize) -> String {
    if dims.is_empty() {
        return name.to_string();
    }
    let mut idx = vec![0usize; dims.len()];
    let mut rest = k;
    for (d, n) in dims.iter().enumerate().rev() {
        idx[d] = rest % n + 1;
        rest /= n;
    }
    let parts: Vec<String> = idx.iter().map(ToString::to_string).collect();
    format!("{name}[{}]", parts.join(","))
}

fn to_i32(x: i64) -> Option<i32> {
    i32::try_from(x).ok()
}

fn causality2(c: Causality) -> md2::Causality {
    match c {
        Causality::Parameter | Causality::StructuralParameter => md2::Causality::Parameter,
        Causality::CalculatedParameter => md2::Causality::CalculatedParameter,
        Causality::Input => md2::Causality::Input,
        Causality::Output => md2::Causality::Output,
        Causality::Local => md2::Causality::Local,
        Causality::Independent => md2::Causality::Independent,
    }
}

impl Info2 {
    /// Builds the scalar view and renders the FMI 2.0 model description.
    ///
    /// Dependencies: a variable's `dependencies` (FMI 3 value references) become
    /// the indices of all scalars of those variables. In an FMU with periodic
    /// input clocks the FMI 2.0 build samples internally (the ticks run inside
    /// `fmi2DoStep`), so no input reaches an output at a communication point:
    /// its outputs are rendered with `dependencies=""`.
    pub fn build(info: &'static ModelInfo) -> Result<Info2, String> {
        let mut scalars = Vec::new();
        for (i, v) in info.variables.iter().enumerate() {
            if v.causality == Causality::Independent || v.fmi3_only {
                continue;
            }
            let Some(kind) = kind_of(v) else { continue };
            for k in 0..v.element_count() {
                scalars.push(Scalar2 {
                    name: element_name(&v.name, &v.dimensions, k),
                    value_reference: value_reference(v.value_reference, k),
                    var: i,
                    element: k,
                    kind,
                    integer_form: false,
                });
            }
        }
        // the Integer forms of the Enumeration parameters, after every other scalar
        // (the indices of the others stay what they were without them)
        for (i, v) in info.variables.iter().enumerate() {
            let enum_parameter = !v.fmi3_only
                && matches!(v.ty, VarType::Enumeration(_))
                && matches!(
                    v.causality,
                    Causality::Parameter | Causality::StructuralParameter
                );
            if !enum_parameter {
                continue;
            }
            if v.element_count() > INTEGER_FORM_OFFSET as usize {
                return Err(format!(
                    "{}: an Enumeration array of more than {INTEGER_FORM_OFFSET} elements has no Integer form",
                    v.name
                ));
            }
            let name = format!("{}{INTEGER_FORM_SUFFIX}", v.name);
            for k in 0..v.element_count() {
                scalars.push(Scalar2 {
                    name: element_name(&name, &v.dimensions, k),
                    value_reference: value_reference(v.value_reference, k) + INTEGER_FORM_OFFSET,
                    var: i,
                    element: k,
                    kind: Kind::Integer,
                    integer_form: true,
                });
            }
        }
        let mut names: Vec<&str> = scalars.iter().map(|s| s.name.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!(
                "two FMI 2 scalars are named {:?} (a variable named like an Integer form `<enumeration>{INTEGER_FORM_SUFFIX}`?)",
                w[0]
            ));
        }
        let mut by_vr: Vec<(u32, usize)> = scalars
            .iter()
            .enumerate()
            .map(|(i, s)| (s.value_reference, i))
            .collect();
        by_vr.sort_unstable();
        if by_vr.windows(2).any(|w| w[0].0 == w[1].0) {
            return Err(
                "two scalars share an FMI 2 value reference (an array of more than 1000 elements?)"
                    .into(),
            );
        }
        let mut out = Info2 {
            info,
            scalars,
            by_vr,
            guid: String::new(),
            xml: String::new(),
        };
        for s in &out.scalars {
            out.scalar_variable(s)?;
        }
        let unsigned = md2::render(&out.model_description("")).map_err(|e| e.to_string())?;
        out.guid = token_of(&unsigned);
        out.xml = md2::render(&out.model_description(&out.guid)).map_err(|e| e.to_string())?;
        Ok(out)
    }

    /// The scalar with an FMI 2.0 value reference.
    pub fn scalar(&self, vr: u32) -> Option<&Scalar2> {
        self.by_vr
            .binary_search_by_key(&vr, |&(v, _)| v)
            .ok()
            .map(|i| &self.scalars[self.by_vr[i].1])
    }

    /// Whether the FMU samples internally in FMI 2.0 (it has periodic input clocks).
    pub fn samples_internally(&self) -> bool {
        self.info.variables.iter().any(|v| {
            v.causality == Causality::Input && v.clock_spec().is_some_and(|c| c.is_periodic())
        })
    }

    fn scalar_variable(&self, s: &Scalar2) -> Result<md2::ScalarVariable, String> {
        let v = &self.info.variables[s.var];
        let init = v.effective_initial();
        let with_start = matches!(init, Some(Initial::Exact | Initial::Approx))
            || matches!(v.causality, Causality::Input | Causality::Parameter);
        let slot = Slot::initial(v);
        let k = s.element;
        let bad = |what: &str| format!("{}: start value {what}", s.name);
        let kind = match (&slot, s.kind) {
            (Slot::Float64(x), Kind::Real) => md2::ScalarKind::Real(md2::Real {
                declared_type: None,
                unit: v
                    .element_units
                    .as_ref()
                    .and_then(|u| u.get(k).cloned())
                    .or_else(|| v.unit.clone()),
                min: v.min.map(md::Double),
                max: v.max.map(md::Double),
                start: with_start.then(|| md::Double(x[k])),
            }),
            (Slot::Int32(x), Kind::Integer) => md2::ScalarKind::Integer(md2::Integer {
                start: with_start.then_some(x[k]),
                ..Default::default()
            }),
            (Slot::Int64(x), Kind::Integer) if s.integer_form => {
                let items = self
                    .items_of(v)
                    .ok_or_else(|| bad("of an unknown enumeration"))?;
                md2::ScalarKind::Integer(md2::Integer {
                    declared_type: None,
                    min: items.iter().map(|i| i.value).min().and_then(to_i32),
                    max: items.iter().map(|i| i.value).max().and_then(to_i32),
                    start: if with_start {
                        Some(to_i32(x[k]).ok_or_else(|| bad("outside fmi2Integer"))?)
                    } else {
                        None
                    },
                })
            }
            (Slot::Int64(x), Kind::Integer) => md2::ScalarKind::Integer(md2::Integer {
                start: if with_start {
                    Some(to_i32(x[k]).ok_or_else(|| bad("outside fmi2Integer"))?)
                } else {
                    None
                },
                ..Default::default()
            }),
            (Slot::UInt64(x), Kind::Integer) => md2::ScalarKind::Integer(md2::Integer {
                start: if with_start {
                    Some(i32::try_from(x[k]).map_err(|_| bad("outside fmi2Integer"))?)
                } else {
                    None
                },
                ..Default::default()
            }),
            (Slot::Boolean(x), Kind::Boolean) => md2::ScalarKind::Boolean(md2::Boolean {
                declared_type: None,
                start: with_start.then_some(x[k]),
            }),
            (Slot::String(x), Kind::String) => md2::ScalarKind::String(md2::StringVar {
                declared_type: None,
                start: with_start.then(|| x[k].to_string_lossy().into_owned()),
            }),
            (Slot::Int64(x), Kind::Enumeration) => {
                let VarType::Enumeration(t) = &v.ty else {
                    return Err(format!("{}: not an enumeration", s.name));
                };
                md2::ScalarKind::Enumeration(md2::Enumeration {
                    declared_type: t.clone(),
                    min: None,
                    max: None,
                    start: if with_start {
                        Some(to_i32(x[k]).ok_or_else(|| bad("outside fmi2Integer"))?)
                    } else {
                        None
                    },
                })
            }
            _ => return Err(format!("{}: storage and FMI 2 type differ", s.name)),
        };
        let description = if s.integer_form {
            Some(self.integer_form_description(s, v)?)
        } else {
            v.description.clone()
        };
        Ok(md2::ScalarVariable {
            name: s.name.clone(),
            value_reference: s.value_reference,
            description,
            causality: Some(causality2(v.causality)),
            variability: Some(v.variability),
            initial: v.initial,
            kind,
        })
    }

    /// The items of an Enumeration variable's `EnumerationType`.
    fn items_of(&self, v: &Variable) -> Option<&[md::EnumerationItem]> {
        let VarType::Enumeration(t) = &v.ty else {
            return None;
        };
        self.info
            .description
            .type_definitions
            .iter()
            .find_map(|d| match d {
                md::TypeDefinition::EnumerationType(e) if &e.name == t => Some(e.items.as_slice()),
                _ => None,
            })
    }

    /// `"<description> (Integer form of the Enumeration law: 0 = a, 1 = b; the same
    /// parameter as law, the last write of either is its value)"`.
    fn integer_form_description(&self, s: &Scalar2, v: &Variable) -> Result<String, String> {
        let items = self
            .items_of(v)
            .ok_or_else(|| format!("{}: not an enumeration", s.name))?;
        let list: Vec<String> = items
            .iter()
            .map(|i| format!("{} = {}", i.value, i.name))
            .collect();
        let of = element_name(&v.name, &v.dimensions, s.element);
        let head = v
            .description
            .as_ref()
            .map(|d| format!("{d} "))
            .unwrap_or_default();
        Ok(format!(
            "{head}(Integer form of the Enumeration {of}: {}; the same parameter as {of}, the last write of either is its value)",
            list.join(", ")
        ))
    }

    fn type_definitions(&self) -> Vec<md2::SimpleType> {
        // a type that only FMI 3.0-only variables use is left out with them
        let fmi3_only_type = |name: &str| {
            let mut users = self
                .info
                .variables
                .iter()
                .filter(|v| matches!(&v.ty, VarType::Enumeration(t) if t == name))
                .peekable();
            users.peek().is_some() && users.all(|v| v.fmi3_only)
        };
        self.info
            .description
            .type_definitions
            .iter()
            .filter_map(|t| match t {
                md::TypeDefinition::EnumerationType(e) if fmi3_only_type(&e.name) => None,
                md::TypeDefinition::EnumerationType(e) => Some(md2::SimpleType {
                    name: e.name.clone(),
                    description: e.description.clone(),
                    kind: md2::SimpleTypeKind::Enumeration(md2::EnumerationType {
                        quantity: e.quantity.clone(),
                        items: e
                            .items
                            .iter()
                            .filter_map(|i| {
                                Some(md2::Item {
                                    name: i.name.clone(),
                                    value: to_i32(i.value)?,
                                    description: i.description.clone(),
                                })
                            })
                            .collect(),
                    }),
                }),
                _ => None,
            })
            .collect()
    }

    fn model_structure(&self) -> md2::ModelStructure {
        let index_of_var = |vr3: u32| -> Vec<u32> {
            self.scalars
                .iter()
                .enumerate()
                .filter(|(_, s)| {
                    !s.integer_form && self.info.variables[s.var].value_reference == vr3
                })
                .map(|(i, _)| (i + 1) as u32)
                .collect()
        };
        let sampled = self.samples_internally();
        let mut outputs = Vec::new();
        let mut initial = Vec::new();
        for (i, s) in self.scalars.iter().enumerate() {
            let v = &self.info.variables[s.var];
            let index = (i + 1) as u32;
            if v.causality == Causality::Output {
                let dependencies = if sampled {
                    Some(md::List(Vec::new()))
                } else {
                    v.dependencies.as_ref().map(|d| {
                        let mut idx: Vec<u32> = d.iter().flat_map(|vr| index_of_var(*vr)).collect();
                        idx.sort_unstable();
                        md::List(idx)
                    })
                };
                outputs.push(md2::Unknown {
                    index,
                    dependencies,
                    dependencies_kind: None,
                });
            }
            let init_unknown = (v.causality == Causality::Output
                && matches!(
                    v.effective_initial(),
                    Some(Initial::Approx | Initial::Calculated)
                ))
                || v.causality == Causality::CalculatedParameter;
            if init_unknown {
                initial.push(md2::Unknown {
                    index,
                    dependencies: None,
                    dependencies_kind: None,
                });
            }
        }
        md2::ModelStructure {
            outputs: (!outputs.is_empty()).then_some(md2::Unknowns { unknowns: outputs }),
            derivatives: None,
            initial_unknowns: (!initial.is_empty()).then_some(md2::Unknowns { unknowns: initial }),
        }
    }

    /// The FMI 2.0 schema types of the model description with `guid`.
    pub fn model_description(&self, guid: &str) -> md2::ModelDescription {
        let d = &self.info.description;
        let scalars: Vec<md2::ScalarVariable> = self
            .scalars
            .iter()
            .filter_map(|s| self.scalar_variable(s).ok())
            .collect();
        let cats = d.log_category_list();
        let types = self.type_definitions();
        md2::ModelDescription {
            fmi_version: "2.0".into(),
            model_name: d.model_name.clone(),
            guid: guid.to_string(),
            description: d.description.clone(),
            author: d.author.clone(),
            version: d.version.clone(),
            copyright: None,
            license: None,
            generation_tool: Some(format!(
                "fmi-layer {} (FMI 2.0 front end)",
                env!("CARGO_PKG_VERSION")
            )),
            generation_date_and_time: None,
            variable_naming_convention: Some(md::VariableNamingConvention::Structured),
            number_of_event_indicators: Some(0),
            co_simulation: Some(md2::CoSimulation {
                model_identifier: d.model_identifier.clone(),
                can_handle_variable_communication_step_size: d
                    .can_handle_variable_communication_step_size,
                can_not_use_memory_management_functions: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                ..Default::default()
            }),
            unit_definitions: (!d.units.is_empty()).then(|| md2::UnitDefinitions {
                units: d.units.clone(),
            }),
            type_definitions: (!types.is_empty()).then_some(md2::TypeDefinitions { types }),
            log_categories: Some(md2::LogCategories { categories: cats }),
            default_experiment: d.default_experiment_element(),
            model_variables: md2::ModelVariables { variables: scalars },
            model_structure: self.model_structure(),
        }
    }
}

/// Implemented by [`crate::impl_fmi2!`]: the FMI 2.0 view of the model's
/// table, built on first use in each load of the library.
pub trait Exported2: crate::model::Exported {
    /// The FMI 2.0 scalar table, or why it cannot be built.
    fn info2() -> Result<&'static Info2, &'static String>;

    /// Frees the scalar view and the FMI 3 table under it (the library's
    /// unload, [`crate::unload`]).
    ///
    /// # Safety
    /// No reference returned by `info2()` or `info()` may be used after.
    unsafe fn free_info2();
}

/// Builds the FMI 2.0 view (used by [`crate::impl_fmi2!`]).
pub fn build_info2<M: crate::model::Exported>() -> Result<Info2, String> {
    let info = M::info().map_err(|e| format!("invalid variable table: {e}"))?;
    Info2::build(info)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{FmuDescription, Start, rows_with_time};

    /// A table with the enumeration `Mode` (items 1 `a`, 5 `c`), leaked for the
    /// `'static` the view borrows.
    fn info(variables: Vec<Variable>) -> &'static ModelInfo {
        let item = |name: &str, value| md::EnumerationItem {
            name: name.into(),
            value,
            description: None,
        };
        let mut d = FmuDescription::new("Forms", "Forms");
        d.type_definitions = vec![md::TypeDefinition::EnumerationType(md::EnumerationType {
            name: "Mode".into(),
            description: None,
            quantity: None,
            items: vec![item("a", 1), item("c", 5)],
        })];
        d.variables = variables;
        let rows = rows_with_time(&d);
        Box::leak(Box::new(ModelInfo::indexed(d, rows)))
    }

    fn mode() -> Variable {
        Variable::enumeration("mode", 4001, "Mode")
            .parameter()
            .start(Start::Int64(vec![5]))
            .description("Mode")
    }

    #[test]
    fn an_enumeration_parameter_has_an_integer_form_after_every_other_scalar() {
        let i2 = Info2::build(info(vec![
            mode(),
            Variable::enumeration("state", 3001, "Mode").output(),
            Variable::float64("k", 4002).parameter().start_f64(&[1.0]),
        ]))
        .expect("builds");
        let names: Vec<&str> = i2.scalars.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["mode", "state", "k", "mode_code"]);
        let form = i2.scalar(4_001_500).expect("mode_code by value reference");
        let e = i2.scalar(4_001_000).expect("mode");
        assert_eq!(
            (form.name.as_str(), form.kind),
            ("mode_code", Kind::Integer)
        );
        assert!(form.integer_form && !e.integer_form);
        assert_eq!((form.var, form.element), (e.var, e.element), "one value");
        let line = i2
            .xml
            .lines()
            .skip_while(|l| !l.contains("name=\"mode_code\""))
            .take(2)
            .collect::<Vec<_>>()
            .join("\n");
        assert!(line.contains("valueReference=\"4001500\""), "{line}");
        assert!(line.contains("1 = a, 5 = c"), "{line}");
        assert!(line.contains("causality=\"parameter\""), "{line}");
        assert!(
            line.contains("<Integer min=\"1\" max=\"5\" start=\"5\"/>"),
            "{line}"
        );
        assert!(
            !i2.xml.contains("state_code"),
            "outputs have no Integer form"
        );
    }

    #[test]
    fn a_variable_named_like_an_integer_form_is_refused() {
        let e = Info2::build(info(vec![
            mode(),
            Variable::int32("mode_code", 4002)
                .parameter()
                .start(Start::Int32(vec![0])),
        ]))
        .expect_err("two scalars named mode_code");
        assert!(e.contains("\"mode_code\""), "{e}");
    }
}
