//! The checks of a variable table (spec 2.4.7, the FMI 3.0 rules the layer
//! supports): value references in their groups, unique names and references,
//! legal causality/variability/initial combinations, units and enumerations
//! declared, start values that fit, clocks the layer can run. [`validated`] is
//! the one way from an [`FmuDescription`] to a [`ModelInfo`].

use std::collections::{HashMap, HashSet};

use model_description as md;

use crate::core::table::{
    Causality, ClockSpec, FmuDescription, Initial, IntervalVariability, ModelInfo, Start, VarType,
    Variability, Variable, rows_with_time,
};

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

/// Checks the table and builds its lookups: a [`ModelInfo`] without a model
/// description (`xml` and `instantiation_token` empty; the FMI 3.0 front end's
/// `ModelInfo::build` renders them).
pub fn validated(description: FmuDescription) -> Result<ModelInfo, TableError> {
    let variables = rows_with_time(&description);
    validate(&description, &variables)?;
    Ok(ModelInfo::indexed(description, variables))
}

/// The value-reference group of a variable: its name and range.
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

/// Every check of the table `vars` (`time` included) of `d`.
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

/// The clock attributes the layer supports (spec 2.4.7.4, 2.2.8).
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
