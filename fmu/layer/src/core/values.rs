//! Storage of every variable's current value, laid out by the table.
//!
//! The layer owns the values of all variables in the table (inputs, outputs,
//! parameters, locals, clocks); the model reads and writes them through typed
//! accessors by value reference. That keeps get/set dispatch, size checks and the
//! FMU state (spec 2.2.7.1 and 2.2.7.2) generic.

use std::ffi::CString;

use crate::core::table::{ModelInfo, Start, VarType};
use crate::error::ModelError;

/// The value storage of one variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Slot {
    Float64(Vec<f64>),
    Int32(Vec<i32>),
    Int64(Vec<i64>),
    UInt64(Vec<u64>),
    Boolean(Vec<bool>),
    String(Vec<CString>),
    Binary(Vec<Vec<u8>>),
    /// A clock: `active`, and `ticked` (activated in the current Event Mode).
    Clock {
        active: bool,
        ticked: bool,
    },
}

impl Slot {
    pub(crate) fn initial(v: &crate::core::table::Variable) -> Slot {
        let n = v.element_count();
        match (&v.ty, &v.start) {
            (VarType::Clock(_), _) => Slot::Clock {
                active: false,
                ticked: false,
            },
            (VarType::Float64, Some(Start::Float64(s))) => Slot::Float64(s.clone()),
            (VarType::Float64, _) => Slot::Float64(vec![0.0; n]),
            (VarType::Int32, Some(Start::Int32(s))) => Slot::Int32(s.clone()),
            (VarType::Int32, _) => Slot::Int32(vec![0; n]),
            (VarType::Int64 | VarType::Enumeration(_), Some(Start::Int64(s))) => {
                Slot::Int64(s.clone())
            }
            (VarType::Int64, _) => Slot::Int64(vec![0; n]),
            (VarType::Enumeration(_), _) => Slot::Int64(vec![1; n]),
            (VarType::UInt64, Some(Start::UInt64(s))) => Slot::UInt64(s.clone()),
            (VarType::UInt64, _) => Slot::UInt64(vec![0; n]),
            (VarType::Boolean, Some(Start::Boolean(s))) => Slot::Boolean(s.clone()),
            (VarType::Boolean, _) => Slot::Boolean(vec![false; n]),
            (VarType::String, Some(Start::String(s))) => Slot::String(
                s.iter()
                    .map(|x| CString::new(x.replace('\0', "")).unwrap_or_default())
                    .collect(),
            ),
            (VarType::String, _) => Slot::String(vec![CString::default(); n]),
            (VarType::Binary { .. }, Some(Start::Binary(s))) => Slot::Binary(s.clone()),
            (VarType::Binary { .. }, _) => Slot::Binary(vec![Vec::new(); n]),
        }
    }
}

#[cold]
#[inline(never)]
fn type_error(info: &ModelInfo, vr: u32, wanted: &str) -> ModelError {
    let ty = info.variable(vr).map_or("?", |v| v.ty.name());
    ModelError::new(format!("value reference {vr} is {ty}, not {wanted}"))
}

#[cold]
#[inline(never)]
fn unknown(vr: u32) -> ModelError {
    ModelError::new(format!("unknown value reference {vr}"))
}

#[cold]
#[inline(never)]
fn length_error(vr: u32, got: usize, elements: usize) -> ModelError {
    ModelError::new(format!(
        "value reference {vr}: {got} values for {elements} elements"
    ))
}

/// All values of an instance, indexed like [`ModelInfo::variables`].
#[derive(Clone, Debug)]
pub struct Values {
    pub(crate) info: &'static ModelInfo,
    pub(crate) slots: Vec<Slot>,
}

macro_rules! numeric_accessors {
    ($get:ident, $get_mut:ident, $set:ident, $scalar:ident, $t:ty, $variant:ident) => {
        /// The elements of a variable of this type.
        #[inline(always)]
        pub fn $get(&self, vr: u32) -> Result<&[$t], ModelError> {
            match self.slot(vr)? {
                Slot::$variant(v) => Ok(v),
                _ => Err(type_error(self.info, vr, stringify!($variant))),
            }
        }
        /// The elements of a variable of this type, mutable.
        #[inline(always)]
        pub fn $get_mut(&mut self, vr: u32) -> Result<&mut [$t], ModelError> {
            let i = self.index(vr)?;
            match &mut self.slots[i] {
                Slot::$variant(v) => Ok(v),
                _ => Err(type_error(self.info, vr, stringify!($variant))),
            }
        }
        /// Overwrites all elements (the slice length must match).
        #[inline(always)]
        pub fn $set(&mut self, vr: u32, values: &[$t]) -> Result<(), ModelError> {
            let dst = self.$get_mut(vr)?;
            if dst.len() != values.len() {
                return Err(length_error(vr, values.len(), dst.len()));
            }
            copy_values(dst, values);
            Ok(())
        }
        /// The first (or only) element.
        #[inline]
        pub fn $scalar(&self, vr: u32) -> Result<$t, ModelError> {
            self.$get(vr)?
                .first()
                .copied()
                .ok_or_else(|| ModelError::new(format!("value reference {vr} is empty")))
        }
    };
}

impl Values {
    /// Start values of every variable.
    pub fn new(info: &'static ModelInfo) -> Values {
        Values {
            info,
            slots: info.variables.iter().map(Slot::initial).collect(),
        }
    }

    #[inline(always)]
    pub(crate) fn index(&self, vr: u32) -> Result<usize, ModelError> {
        match self.info.index_of(vr) {
            Some(i) => Ok(i),
            None => Err(unknown(vr)),
        }
    }

    #[inline(always)]
    fn slot(&self, vr: u32) -> Result<&Slot, ModelError> {
        Ok(&self.slots[self.index(vr)?])
    }

    numeric_accessors!(f64s, f64s_mut, set_f64s, f64, f64, Float64);
    numeric_accessors!(i32s, i32s_mut, set_i32s, i32, i32, Int32);
    numeric_accessors!(i64s, i64s_mut, set_i64s, i64, i64, Int64);
    numeric_accessors!(u64s, u64s_mut, set_u64s, u64, u64, UInt64);
    numeric_accessors!(bools, bools_mut, set_bools, bool, bool, Boolean);

    /// Element `k` of a String variable.
    pub fn string(&self, vr: u32, k: usize) -> Result<&str, ModelError> {
        match self.slot(vr)? {
            Slot::String(v) => v
                .get(k)
                .ok_or_else(|| ModelError::new(format!("value reference {vr}: no element {k}")))?
                .to_str()
                .map_err(|e| ModelError::new(e.to_string())),
            _ => Err(type_error(self.info, vr, "String")),
        }
    }

    /// Sets element `k` of a String variable (a NUL inside is an error).
    pub fn set_string(&mut self, vr: u32, k: usize, s: &str) -> Result<(), ModelError> {
        let i = self.index(vr)?;
        let c = CString::new(s).map_err(|e| ModelError::new(e.to_string()))?;
        match &mut self.slots[i] {
            Slot::String(v) if k < v.len() => {
                v[k] = c;
                Ok(())
            }
            _ => Err(type_error(self.info, vr, "String")),
        }
    }

    /// Element `k` of a Binary variable.
    pub fn binary(&self, vr: u32, k: usize) -> Result<&[u8], ModelError> {
        match self.slot(vr)? {
            Slot::Binary(v) => v
                .get(k)
                .map(Vec::as_slice)
                .ok_or_else(|| ModelError::new(format!("value reference {vr}: no element {k}"))),
            _ => Err(type_error(self.info, vr, "Binary")),
        }
    }

    /// Sets element `k` of a Binary variable (reusing its buffer).
    pub fn set_binary(&mut self, vr: u32, k: usize, b: &[u8]) -> Result<(), ModelError> {
        let i = self.index(vr)?;
        match &mut self.slots[i] {
            Slot::Binary(v) if k < v.len() => {
                v[k].clear();
                v[k].extend_from_slice(b);
                Ok(())
            }
            _ => Err(type_error(self.info, vr, "Binary")),
        }
    }

    /// Whether a clock is active.
    #[inline(always)]
    pub fn clock_active(&self, vr: u32) -> Result<bool, ModelError> {
        match self.slot(vr)? {
            Slot::Clock { active, .. } => Ok(*active),
            _ => Err(type_error(self.info, vr, "Clock")),
        }
    }

    /// Activates an output clock (spec 2.2.8: the FMU ticks output clocks; the
    /// importer learns it with `fmi3GetClock`). Input clocks are the importer's.
    pub fn activate_output_clock(&mut self, vr: u32) -> Result<(), ModelError> {
        let i = self.index(vr)?;
        let is_output = self.info.variables[i].causality == model_description::Causality::Output;
        match &mut self.slots[i] {
            Slot::Clock { active, ticked } if is_output => {
                *active = true;
                *ticked = true;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "value reference {vr} is not an output clock"
            ))),
        }
    }

    /// Sets an output clock active or inactive (e.g. re-evaluated after inputs
    /// changed within the same Event Mode).
    pub fn set_output_clock(&mut self, vr: u32, on: bool) -> Result<(), ModelError> {
        if on {
            return self.activate_output_clock(vr);
        }
        let i = self.index(vr)?;
        let is_output = self.info.variables[i].causality == model_description::Causality::Output;
        match &mut self.slots[i] {
            Slot::Clock { active, .. } if is_output => {
                *active = false;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "value reference {vr} is not an output clock"
            ))),
        }
    }

    /// Whether any clock is active.
    pub fn any_clock_active(&self) -> bool {
        self.info
            .clock_indices
            .iter()
            .any(|&i| matches!(self.slots[i], Slot::Clock { active: true, .. }))
    }

    pub(crate) fn set_time(&mut self, t: f64) {
        if let Some(Slot::Float64(v)) = self.slots.get_mut(self.info.time_index)
            && let Some(x) = v.first_mut()
        {
            *x = t;
        }
    }
}

/// `dst.copy_from_slice(src)` (equal lengths) without a call into the C
/// library's `memcpy` for the short variables of every tick (up to 16
/// elements: a copy of constant size, inlined).
#[inline(always)]
pub(crate) fn copy_values<T: Copy>(dst: &mut [T], src: &[T]) {
    macro_rules! fixed {
        ($($n:literal)*) => {
            match src.len() {
                $($n if dst.len() == $n => dst[..$n].copy_from_slice(&src[..$n]),)*
                _ => dst.copy_from_slice(src),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
}
