//! The rules of the spec that the schema types alone do not enforce, checked after
//! every parse and before every render.
use std::collections::{HashMap, HashSet};

use crate::{Causality, Error, ModelDescription, ModelVariable, Result};

/// Checks rules of the spec that the types alone do not enforce: `fmiVersion`
/// starts with `3.` (2.4.1), unique names and value references (2.4.7), one
/// `independent` variable, `clocks` and `ModelStructure` references resolve to
/// variables (2.4.7.4, 2.4.8), every output listed in `<Output>` (2.4.8).
pub fn check(md: &ModelDescription) -> Result<()> {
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
