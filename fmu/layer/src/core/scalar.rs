//! The value types of the numeric get/set functions and the checks of a value
//! to be set (finite, within min/max, an enumeration item): the same for
//! FMI 3.0 and FMI 2.0, and for a restored FMU state.

use crate::core::table::{ModelInfo, VarType, Variable};
use crate::core::values::Slot;

/// The C value types of the numeric get/set functions.
pub trait Scalar: Copy + 'static {
    const NAME: &'static str;
    fn slice(s: &Slot) -> Option<&[Self]>;
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]>;
    /// Checks a value to be set into variable `v`.
    fn check(&self, _v: &Variable, _info: &ModelInfo) -> Result<(), String> {
        Ok(())
    }
    /// Checks the values to be set into variable `v`: the first refusal of
    /// [`Scalar::check`]. The types override it with a pass that only tests
    /// what `v` constrains (the gets and sets of every tick).
    fn check_all(vals: &[Self], v: &Variable, info: &ModelInfo) -> Result<(), String> {
        vals.iter().try_for_each(|x| x.check(v, info))
    }
}

macro_rules! unsupported_scalar {
    ($($t:ty => $n:literal),*) => {$(
        impl Scalar for $t {
            const NAME: &'static str = $n;
            fn slice(_: &Slot) -> Option<&[Self]> { None }
            fn slice_mut(_: &mut Slot) -> Option<&mut [Self]> { None }
        }
    )*};
}
unsupported_scalar!(f32 => "Float32", i8 => "Int8", u8 => "UInt8", i16 => "Int16", u16 => "UInt16", u32 => "UInt32");

fn check_range(x: f64, v: &Variable) -> Result<(), String> {
    if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
        return Err(format!(
            "value {x} outside [{}, {}]",
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(())
}

impl Scalar for f64 {
    const NAME: &'static str = "Float64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Float64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Float64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        if !self.is_finite() {
            if v.accepts_non_finite {
                return Ok(());
            }
            return Err(format!("non-finite value {self}"));
        }
        check_range(*self, v)
    }
    #[inline]
    fn check_all(vals: &[Self], v: &Variable, info: &ModelInfo) -> Result<(), String> {
        // without bounds only non-finite values can be refused
        if v.min.is_none()
            && v.max.is_none()
            && (v.accepts_non_finite || vals.iter().all(|x| x.is_finite()))
        {
            return Ok(());
        }
        vals.iter().try_for_each(|x| x.check(v, info))
    }
}

impl Scalar for i32 {
    const NAME: &'static str = "Int32";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Int32(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Int32(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        check_range(f64::from(*self), v)
    }
    #[inline]
    fn check_all(vals: &[Self], v: &Variable, info: &ModelInfo) -> Result<(), String> {
        if v.min.is_none() && v.max.is_none() {
            return Ok(());
        }
        vals.iter().try_for_each(|x| x.check(v, info))
    }
}

impl Scalar for i64 {
    const NAME: &'static str = "Int64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Int64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Int64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, info: &ModelInfo) -> Result<(), String> {
        if let VarType::Enumeration(t) = &v.ty {
            let ok = info.description.type_definitions.iter().any(|d| match d {
                model_description::TypeDefinition::EnumerationType(e) => {
                    &e.name == t && e.items.iter().any(|i| i.value == *self)
                }
                _ => false,
            });
            if !ok {
                return Err(format!("{self} is not an item of enumeration {t:?}"));
            }
            return Ok(());
        }
        #[allow(clippy::cast_precision_loss)]
        check_range(*self as f64, v)
    }
}

impl Scalar for u64 {
    const NAME: &'static str = "UInt64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::UInt64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::UInt64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        #[allow(clippy::cast_precision_loss)]
        check_range(*self as f64, v)
    }
    #[inline]
    fn check_all(vals: &[Self], v: &Variable, info: &ModelInfo) -> Result<(), String> {
        if v.min.is_none() && v.max.is_none() {
            return Ok(());
        }
        vals.iter().try_for_each(|x| x.check(v, info))
    }
}

impl Scalar for bool {
    const NAME: &'static str = "Boolean";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Boolean(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Boolean(v) => Some(v),
            _ => None,
        }
    }
}
