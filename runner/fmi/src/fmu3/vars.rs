//! Variables by name: the variable table's row ([`VarInfo`]), the FMI types and
//! causalities a master tells apart, and the resolved handle ([`Var`]) that the
//! per-tick calls check by type tag and length only.

use grasp_master::record::ColumnKind;
use grasp_master::{Result, RunnerError};

use super::Fmu3Cs;

/// FMI 3 variable types (Enumeration is accessed as Int64).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Clock,
    Enumeration,
}

impl VarType {
    fn name(self) -> &'static str {
        match self {
            VarType::Float32 => "Float32",
            VarType::Float64 => "Float64",
            VarType::Int8 => "Int8",
            VarType::UInt8 => "UInt8",
            VarType::Int16 => "Int16",
            VarType::UInt16 => "UInt16",
            VarType::Int32 => "Int32",
            VarType::UInt32 => "UInt32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary => "Binary",
            VarType::Clock => "Clock",
            VarType::Enumeration => "Enumeration",
        }
    }

    /// Whether [`Fmu3Cs::get_as_f64`] can read it (numbers and booleans).
    pub fn is_numeric(self) -> bool {
        !matches!(self, VarType::String | VarType::Binary | VarType::Clock)
    }

    /// The kind of a recorded column of this type: Float32 and Float64 are
    /// [`ColumnKind::Real`], every other numeric or Boolean type
    /// [`ColumnKind::Integer`] (finite as f64 by construction).
    pub fn column_kind(self) -> ColumnKind {
        match self {
            VarType::Float32 | VarType::Float64 => ColumnKind::Real,
            _ => ColumnKind::Integer,
        }
    }
}

impl std::fmt::Display for VarType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Causality, reduced to what a master needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarCausality {
    Parameter,
    CalculatedParameter,
    StructuralParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// One row of the variable table.
#[derive(Debug, Clone)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: VarCausality,
    /// `true` for `variability="fixed"`/`"constant"`/`"tunable"` parameters.
    pub is_parameter_like: bool,
    /// Flattened number of elements (1 for scalars).
    pub size: usize,
    /// Declared with `<Dimension>` (so recorded as `name[i]` even if size 1).
    pub is_array: bool,
    /// Value references of the clocks this variable is clocked by.
    pub clocks: Vec<u32>,
}

/// A resolved variable handle: cheap to copy, used on the per-tick path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Var {
    pub vr: u32,
    pub ty: VarType,
    pub size: usize,
    pub(super) index: usize,
}

impl Fmu3Cs {
    /// Resolve a variable by name.
    pub fn var(&self, name: &str) -> Result<Var> {
        let index = *self
            .by_name
            .get(name)
            .ok_or_else(|| RunnerError::UnknownVariable {
                fmu: self.label.clone(),
                name: name.to_owned(),
            })?;
        let v = &self.vars[index];
        Ok(Var {
            vr: v.vr,
            ty: v.ty,
            size: v.size,
            index,
        })
    }

    /// Whether a variable of that name exists.
    pub fn has(&self, name: &str) -> bool {
        self.by_name.contains_key(name)
    }

    pub fn info(&self, var: Var) -> &VarInfo {
        &self.vars[var.index]
    }

    /// Resolve a variable by name and check its type (Enumeration passes for Int64).
    pub fn var_typed(&self, name: &str, ty: VarType) -> Result<Var> {
        let v = self.var(name)?;
        self.check(v, ty, v.size)?;
        Ok(v)
    }

    #[inline]
    pub(super) fn check(&self, v: Var, ty: VarType, len: usize) -> Result<()> {
        let ok = v.ty == ty || (ty == VarType::Int64 && v.ty == VarType::Enumeration);
        if ok && len == v.size {
            return Ok(());
        }
        Err(self.check_error(v, ty, len))
    }

    /// Why [`Self::check`] refuses (built out of line: the calls of every tick
    /// pass).
    #[cold]
    #[inline(never)]
    fn check_error(&self, v: Var, ty: VarType, len: usize) -> RunnerError {
        let ok = v.ty == ty || (ty == VarType::Int64 && v.ty == VarType::Enumeration);
        if !ok {
            return RunnerError::TypeMismatch {
                fmu: self.label.clone(),
                name: self.vars[v.index].name.clone(),
                actual: v.ty.to_string(),
                expected: ty.name(),
            };
        }
        RunnerError::SizeMismatch {
            fmu: self.label.clone(),
            name: self.vars[v.index].name.clone(),
            expected: v.size,
            got: len,
        }
    }
}
