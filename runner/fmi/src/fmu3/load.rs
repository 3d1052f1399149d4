//! [`Fmu3Cs::load`]: the FMU imported, instantiated for Co-Simulation, and its
//! variable table built from the model description (array sizes resolved, the
//! enumerations the schema crate skips added).

use std::path::Path;

use fmi::fmi3::GetSet;
use fmi::fmi3::schema::{
    AbstractVariableTrait, ArrayableVariableTrait, Causality, Dimension, Fmi3ModelDescription,
    Variability, Variable,
};
use grasp_master::{Result, RunnerError};

use super::enumerations::scan_enumerations;
use super::tolerant_import::{import_tolerant, load_error};
use super::{Fmu3Cs, VarCausality, VarInfo, VarType, fmi_status, fmu_log};
use crate::fmi3_raw::RawCs;

/// Options for [`Fmu3Cs::load`].
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// `loggingOn` of `fmi3InstantiateCoSimulation` (messages go to the `log` crate).
    pub logging_on: bool,
    /// `eventModeUsed`; `None` = the FMU's `hasEventMode`.
    pub event_mode_used: Option<bool>,
}

impl Fmu3Cs {
    /// Load `path` (a `.fmu`), instantiate it for Co-Simulation as `instance_name`
    /// and build the variable table.
    pub fn load(path: &Path, instance_name: &str, opts: &LoadOptions) -> Result<Self> {
        fmu_log::install();
        let (import, schema_workarounds) = crate::import_cache::import_with(path, import_tolerant)?;
        let md = import.model_description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| RunnerError::Protocol {
                fmu: instance_name.to_owned(),
                what: format!("{} has no CoSimulation interface", path.display()),
            })?;
        let model_identifier = cs.model_identifier.clone();
        let has_event_mode = cs.has_event_mode.unwrap_or(false);
        let can_get_and_set_fmu_state = cs.can_get_and_set_fmu_state.unwrap_or(false);
        let event_mode_used = opts.event_mode_used.unwrap_or(has_event_mode);

        let mut inst = RawCs::instantiate(&import, instance_name, opts.logging_on, event_mode_used)
            .map_err(load_error(path))?;
        let mut vars = variable_table(md, &mut inst, instance_name)?;
        if let Ok(xml) = import.model_description_xml() {
            add_enumerations(&mut vars, &xml);
        }
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(Self {
            inst,
            vars,
            by_name,
            label: instance_name.to_owned(),
            model_identifier,
            event_mode_used,
            can_get_and_set_fmu_state,
            schema_workarounds,
            import,
        })
    }
}

/// The variable table in XML order, one row per variable the schema crate parsed;
/// a dimension given by a structural parameter is read from the instance.
fn variable_table(
    md: &Fmi3ModelDescription,
    inst: &mut RawCs,
    label: &str,
) -> Result<Vec<VarInfo>> {
    let mut resolve = |vr: u32| -> Result<usize> {
        let mut v = [0u64];
        inst.get_uint64(&[vr], &mut v)
            .map_err(|status| RunnerError::Status {
                fmu: label.to_owned(),
                call: "fmi3GetUInt64",
                detail: format!(" (dimension, vr {vr})"),
                status: fmi_status(status),
                reason: fmu_log::take_reason(),
            })?;
        Ok(v[0] as usize)
    };
    md.model_variables
        .variables
        .iter()
        .map(|v| var_row(v, &mut resolve))
        .collect()
}

/// One variable's row of the table.
fn var_row(v: &Variable, resolve: &mut dyn FnMut(u32) -> Result<usize>) -> Result<VarInfo> {
    macro_rules! row {
        ($x:expr, $ty:expr, arr) => {{
            let dims = ArrayableVariableTrait::dimensions($x);
            (
                $x as &dyn AbstractVariableTrait,
                $ty,
                flat_size(dims, resolve)?,
                !dims.is_empty(),
            )
        }};
    }
    let (a, ty, size, is_array) = match v {
        Variable::Float32(x) => row!(x, VarType::Float32, arr),
        Variable::Float64(x) => row!(x, VarType::Float64, arr),
        Variable::Int8(x) => row!(x, VarType::Int8, arr),
        Variable::UInt8(x) => row!(x, VarType::UInt8, arr),
        Variable::Int16(x) => row!(x, VarType::Int16, arr),
        Variable::UInt16(x) => row!(x, VarType::UInt16, arr),
        Variable::Int32(x) => row!(x, VarType::Int32, arr),
        Variable::UInt32(x) => row!(x, VarType::UInt32, arr),
        Variable::Int64(x) => row!(x, VarType::Int64, arr),
        Variable::UInt64(x) => row!(x, VarType::UInt64, arr),
        Variable::Boolean(x) => row!(x, VarType::Boolean, arr),
        Variable::String(x) => row!(x, VarType::String, arr),
        Variable::Binary(x) => row!(x, VarType::Binary, arr),
        Variable::Clock(x) => (x as &dyn AbstractVariableTrait, VarType::Clock, 1, false),
    };
    Ok(VarInfo {
        name: a.name().to_owned(),
        vr: a.value_reference(),
        ty,
        causality: causality_of(a.causality()),
        is_parameter_like: is_param_variability(a.variability()),
        size,
        is_array,
        clocks: a.clocks().map(<[u32]>::to_vec).unwrap_or_default(),
    })
}

/// Enumerations: invisible to fmi-schema 0.8.0, recovered from the XML (those of
/// a name not in the table yet).
fn add_enumerations(vars: &mut Vec<VarInfo>, xml: &str) {
    for e in scan_enumerations(xml) {
        if !vars.iter().any(|v| v.name == e.name) {
            vars.push(e);
        }
    }
}

fn causality_of(c: Causality) -> VarCausality {
    match c {
        Causality::Parameter => VarCausality::Parameter,
        Causality::CalculatedParameter => VarCausality::CalculatedParameter,
        Causality::StructuralParameter => VarCausality::StructuralParameter,
        Causality::Input => VarCausality::Input,
        Causality::Output => VarCausality::Output,
        Causality::Independent => VarCausality::Independent,
        Causality::Local | Causality::Dependent => VarCausality::Local,
    }
}

fn is_param_variability(v: Variability) -> bool {
    matches!(
        v,
        Variability::Constant | Variability::Fixed | Variability::Tunable
    )
}

/// Flattened size of a `<Dimension>` list; `Variable` dimensions are resolved by
/// `resolve` (a UInt64 structural parameter read from the instance).
fn flat_size(dims: &[Dimension], resolve: &mut dyn FnMut(u32) -> Result<usize>) -> Result<usize> {
    let mut n = 1usize;
    for d in dims {
        n *= match d {
            Dimension::Fixed(s) => *s as usize,
            Dimension::Variable(vr) => resolve(*vr)?,
        };
    }
    Ok(n)
}
