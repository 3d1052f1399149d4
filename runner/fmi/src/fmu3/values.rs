//! Typed get/set of one (array) variable, each FMI 3.0 type its own pair of calls
//! (`get_f64`/`set_f64`, ..., `get_string`/`set_string`), and any numeric or
//! Boolean variable read as f64 ([`Fmu3Cs::get_as_f64`]).

use std::ffi::CString;

use fmi::fmi3::{Fmi3Res, GetSet};
use grasp_master::{Result, RunnerError};

use super::{Fmu3Cs, Var, VarType};

macro_rules! typed_access {
    ($get:ident, $set:ident, $rt:ty, $vt:expr, $fget:ident, $fset:ident, $cget:literal, $cset:literal) => {
        impl Fmu3Cs {
            #[doc = concat!("`", $cget, "` of one (array) variable into `out` (length = its size).")]
            pub fn $get(&mut self, v: Var, out: &mut [$rt]) -> Result<()> {
                self.check(v, $vt, out.len())?;
                let r = self.inst.$fget(&[v.vr], out);
                self.st($cget, Some(v), r)
            }
            #[doc = concat!("`", $cset, "` of one (array) variable (length = its size).")]
            pub fn $set(&mut self, v: Var, values: &[$rt]) -> Result<()> {
                self.check(v, $vt, values.len())?;
                let r = self.inst.$fset(&[v.vr], values);
                self.st($cset, Some(v), r)
            }
        }
    };
}

typed_access!(
    get_f64,
    set_f64,
    f64,
    VarType::Float64,
    get_float64,
    set_float64,
    "fmi3GetFloat64",
    "fmi3SetFloat64"
);
typed_access!(
    get_f32,
    set_f32,
    f32,
    VarType::Float32,
    get_float32,
    set_float32,
    "fmi3GetFloat32",
    "fmi3SetFloat32"
);
typed_access!(
    get_bool,
    set_bool,
    bool,
    VarType::Boolean,
    get_boolean,
    set_boolean,
    "fmi3GetBoolean",
    "fmi3SetBoolean"
);
typed_access!(
    get_i8,
    set_i8,
    i8,
    VarType::Int8,
    get_int8,
    set_int8,
    "fmi3GetInt8",
    "fmi3SetInt8"
);
typed_access!(
    get_u8,
    set_u8,
    u8,
    VarType::UInt8,
    get_uint8,
    set_uint8,
    "fmi3GetUInt8",
    "fmi3SetUInt8"
);
typed_access!(
    get_i16,
    set_i16,
    i16,
    VarType::Int16,
    get_int16,
    set_int16,
    "fmi3GetInt16",
    "fmi3SetInt16"
);
typed_access!(
    get_u16,
    set_u16,
    u16,
    VarType::UInt16,
    get_uint16,
    set_uint16,
    "fmi3GetUInt16",
    "fmi3SetUInt16"
);
typed_access!(
    get_i32,
    set_i32,
    i32,
    VarType::Int32,
    get_int32,
    set_int32,
    "fmi3GetInt32",
    "fmi3SetInt32"
);
typed_access!(
    get_u32,
    set_u32,
    u32,
    VarType::UInt32,
    get_uint32,
    set_uint32,
    "fmi3GetUInt32",
    "fmi3SetUInt32"
);
typed_access!(
    get_i64,
    set_i64,
    i64,
    VarType::Int64,
    get_int64,
    set_int64,
    "fmi3GetInt64",
    "fmi3SetInt64"
);
typed_access!(
    get_u64,
    set_u64,
    u64,
    VarType::UInt64,
    get_uint64,
    set_uint64,
    "fmi3GetUInt64",
    "fmi3SetUInt64"
);
impl Fmu3Cs {
    /// `fmi3SetString` of a scalar String variable.
    pub fn set_string(&mut self, v: Var, value: &str) -> Result<()> {
        self.check(v, VarType::String, 1)?;
        let c = CString::new(value)
            .map_err(|_| RunnerError::Config(format!("string with a NUL byte: {value:?}")))?;
        let r = self.inst.set_string(&[v.vr], &[c]);
        self.st("fmi3SetString", Some(v), r.map(|()| Fmi3Res::OK))
    }

    /// `fmi3GetString` of a scalar String variable.
    pub fn get_string(&mut self, v: Var) -> Result<String> {
        self.check(v, VarType::String, 1)?;
        let mut out = [CString::default()];
        let r = self.inst.get_string(&[v.vr], &mut out);
        self.st("fmi3GetString", Some(v), r.map(|()| Fmi3Res::OK))?;
        let [s] = out;
        Ok(s.to_string_lossy().into_owned())
    }

    /// `fmi3GetBinary` of a scalar Binary variable, its bytes appended to `out`.
    pub fn get_binary(&mut self, v: Var, out: &mut Vec<u8>) -> Result<()> {
        self.check(v, VarType::Binary, 1)?;
        let r = self.inst.get_binary_into(v.vr, out);
        self.st("fmi3GetBinary", Some(v), r)
    }

    /// `fmi3SetBinary` of a scalar Binary variable.
    pub fn set_binary(&mut self, v: Var, value: &[u8]) -> Result<()> {
        self.check(v, VarType::Binary, 1)?;
        let r = self.inst.set_binary_one(v.vr, value);
        self.st("fmi3SetBinary", Some(v), r)
    }

    /// Read any numeric or Boolean variable and append its elements as f64 to `out`
    /// (Boolean → 0/1). Used by the recorders.
    pub fn get_as_f64(&mut self, v: Var, out: &mut Vec<f64>) -> Result<()> {
        // small variables (flags, statuses: every tick) through a stack buffer
        const SMALL: usize = 16;
        macro_rules! via {
            ($get:ident, $t:ty, $to_f64:expr) => {{
                let mut small = [<$t>::default(); SMALL];
                let mut big = Vec::new();
                let buf = if v.size <= SMALL {
                    &mut small[..v.size]
                } else {
                    big.resize(v.size, <$t>::default());
                    &mut big[..]
                };
                self.$get(v, buf)?;
                out.extend(buf.iter().map($to_f64));
            }};
            ($get:ident, $t:ty) => {
                via!($get, $t, |x: &$t| *x as f64)
            };
        }
        match v.ty {
            VarType::Float64 => {
                let start = out.len();
                out.resize(start + v.size, 0.0);
                self.get_f64(v, &mut out[start..])?;
            }
            VarType::Float32 => via!(get_f32, f32),
            VarType::Int8 => via!(get_i8, i8),
            VarType::UInt8 => via!(get_u8, u8),
            VarType::Int16 => via!(get_i16, i16),
            VarType::UInt16 => via!(get_u16, u16),
            VarType::Int32 => via!(get_i32, i32),
            VarType::UInt32 => via!(get_u32, u32),
            VarType::Int64 | VarType::Enumeration => via!(get_i64, i64),
            VarType::UInt64 => via!(get_u64, u64),
            VarType::Boolean => via!(get_bool, bool, |b: &bool| f64::from(u8::from(*b))),
            VarType::String | VarType::Binary | VarType::Clock => {
                return Err(RunnerError::TypeMismatch {
                    fmu: self.label.clone(),
                    name: self.vars[v.index].name.clone(),
                    actual: v.ty.to_string(),
                    expected: "a numeric or Boolean type",
                });
            }
        }
        Ok(())
    }
}

/// Several Float64 variables read or written in one `fmi3GetFloat64` /
/// `fmi3SetFloat64` call (their value references in the given order, their
/// elements concatenated): the per-tick coupling variables, one FMI call per set
/// of them instead of one per variable. Checked once, when made
/// ([`Fmu3Cs::f64_group`]).
#[derive(Debug, Clone)]
pub struct F64Group {
    vrs: Vec<u32>,
    /// Each variable's first element in the concatenated values, and its size.
    spans: Vec<(usize, usize)>,
    len: usize,
    first: Var,
}

impl F64Group {
    /// The number of elements of all the variables together.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the group has no elements.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The elements of the group's `i`th variable within the concatenated values.
    pub fn span(&self, i: usize) -> std::ops::Range<usize> {
        let (start, n) = self.spans[i];
        start..start + n
    }
}

impl Fmu3Cs {
    /// A [`F64Group`] of `vars` (each must be Float64; at least one).
    pub fn f64_group(&self, vars: &[Var]) -> Result<F64Group> {
        let Some(&first) = vars.first() else {
            return Err(RunnerError::Config("an empty group of variables".into()));
        };
        let mut spans = Vec::with_capacity(vars.len());
        let mut len = 0;
        for &v in vars {
            self.check(v, VarType::Float64, v.size)?;
            spans.push((len, v.size));
            len += v.size;
        }
        Ok(F64Group {
            vrs: vars.iter().map(|v| v.vr).collect(),
            spans,
            len,
            first,
        })
    }

    /// One `fmi3GetFloat64` of every variable of `g` into `out` (length = `g.len()`).
    pub fn get_f64_group(&mut self, g: &F64Group, out: &mut [f64]) -> Result<()> {
        self.check_group(g, out.len())?;
        let r = self.inst.get_float64(&g.vrs, out);
        self.st("fmi3GetFloat64", Some(g.first), r)
    }

    /// One `fmi3SetFloat64` of every variable of `g` (length = `g.len()`).
    pub fn set_f64_group(&mut self, g: &F64Group, values: &[f64]) -> Result<()> {
        self.check_group(g, values.len())?;
        let r = self.inst.set_float64(&g.vrs, values);
        self.st("fmi3SetFloat64", Some(g.first), r)
    }

    fn check_group(&self, g: &F64Group, len: usize) -> Result<()> {
        if len == g.len {
            return Ok(());
        }
        Err(RunnerError::SizeMismatch {
            fmu: self.label.clone(),
            name: format!(
                "{} and the rest of its group",
                self.vars[g.first.index].name
            ),
            expected: g.len,
            got: len,
        })
    }
}
