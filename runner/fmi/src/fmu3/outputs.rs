//! [`OutputReader`]: the recorders' outputs read each tick in as few calls as
//! their types allow.

use fmi::fmi3::GetSet;
use grasp_master::Result;
use grasp_master::record::ColumnKind;

use super::{Fmu3Cs, Var, VarType};

/// Output variables read together each tick (the recorders): every Float64
/// variable in one `fmi3GetFloat64` call with all their value references, every
/// Int32 (UInt64, Boolean) variable in one `fmi3GetInt32` (`fmi3GetUInt64`,
/// `fmi3GetBoolean`) call, any other variable its own call; the values are
/// appended in the variables' order, whatever the order of the calls (a get has
/// no effect on the values of another, FMI 3.0 2.2.6.2).
#[derive(Debug, Clone, Default)]
pub struct OutputReader {
    f64s: TypeGroup<f64>,
    i32s: TypeGroup<i32>,
    u64s: TypeGroup<u64>,
    bools: TypeGroup<bool>,
    /// Variables of the other types, read by [`Fmu3Cs::get_as_f64`].
    others: Vec<Var>,
    /// The values in the variables' order: runs of consecutive values of one
    /// group's call.
    plan: Vec<Run>,
    /// Each variable's value reference and its first element in the values read.
    offsets: Vec<(u32, usize)>,
    /// The number of values one [`Self::read`] appends.
    len: usize,
}

/// The variables of one type, read in one call into `buf` (kept: no allocation
/// and no zeroing per read).
#[derive(Debug, Clone)]
struct TypeGroup<T> {
    vrs: Vec<u32>,
    buf: Vec<T>,
    first: Option<Var>,
}

impl<T> Default for TypeGroup<T> {
    fn default() -> Self {
        Self {
            vrs: Vec::new(),
            buf: Vec::new(),
            first: None,
        }
    }
}

impl<T: Copy + Default> TypeGroup<T> {
    /// Adds a variable; the run of the values it appends.
    fn push(&mut self, v: Var) -> (usize, usize) {
        self.first.get_or_insert(v);
        self.vrs.push(v.vr);
        let start = self.buf.len();
        self.buf.resize(start + v.size, T::default());
        (start, v.size)
    }
}

/// Which group's values a run of the row takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    F64,
    I32,
    U64,
    Bool,
    /// The `k`th of `others`.
    Other(usize),
}

/// `len` values of a group's call, from its element `start`.
#[derive(Debug, Clone, Copy)]
struct Run {
    source: Source,
    start: usize,
    len: usize,
}

impl OutputReader {
    pub fn new(vars: &[Var]) -> Self {
        let mut r = Self::default();
        r.offsets.reserve(vars.len());
        for &v in vars {
            r.offsets.push((v.vr, r.len));
            r.len += v.size;
            let (source, (start, len)) = match v.ty {
                VarType::Float64 => (Source::F64, r.f64s.push(v)),
                VarType::Int32 => (Source::I32, r.i32s.push(v)),
                VarType::UInt64 => (Source::U64, r.u64s.push(v)),
                VarType::Boolean => (Source::Bool, r.bools.push(v)),
                _ => {
                    r.others.push(v);
                    (Source::Other(r.others.len() - 1), (0, v.size))
                }
            };
            match r.plan.last_mut() {
                Some(last)
                    if last.source == source
                        && !matches!(source, Source::Other(_))
                        && last.start + last.len == start =>
                {
                    last.len += len;
                }
                _ => r.plan.push(Run { source, start, len }),
            }
        }
        r
    }

    /// Where the values of the variable with value reference `vr` start in what
    /// [`Self::read`] appends (`None`: not one of the variables read).
    pub fn offset_of(&self, vr: u32) -> Option<usize> {
        self.offsets.iter().find(|(r, _)| *r == vr).map(|&(_, o)| o)
    }

    /// The number of values [`Self::read`] appends.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether [`Self::read`] appends nothing.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Appends the values of every variable, in order, to `out`.
    pub fn read(&mut self, fmu: &mut Fmu3Cs, out: &mut Vec<f64>) -> Result<()> {
        if let Some(first) = self.f64s.first {
            let r = fmu.inst.get_float64(&self.f64s.vrs, &mut self.f64s.buf);
            fmu.st("fmi3GetFloat64", Some(first), r)?;
        }
        if let Some(first) = self.i32s.first {
            let r = fmu.inst.get_int32(&self.i32s.vrs, &mut self.i32s.buf);
            fmu.st("fmi3GetInt32", Some(first), r)?;
        }
        if let Some(first) = self.u64s.first {
            let r = fmu.inst.get_uint64(&self.u64s.vrs, &mut self.u64s.buf);
            fmu.st("fmi3GetUInt64", Some(first), r)?;
        }
        if let Some(first) = self.bools.first {
            let r = fmu.inst.get_boolean(&self.bools.vrs, &mut self.bools.buf);
            fmu.st("fmi3GetBoolean", Some(first), r)?;
        }
        out.reserve(self.len);
        for run in &self.plan {
            let span = run.start..run.start + run.len;
            match run.source {
                Source::F64 => out.extend_from_slice(&self.f64s.buf[span]),
                Source::I32 => out.extend(self.i32s.buf[span].iter().map(|&x| f64::from(x))),
                Source::U64 => out.extend(self.u64s.buf[span].iter().map(|&x| x as f64)),
                // a Boolean output is recorded as 0 or 1
                Source::Bool => {
                    out.extend(self.bools.buf[span].iter().map(|&b| f64::from(u8::from(b))))
                }
                Source::Other(k) => fmu.get_as_f64(self.others[k], out)?,
            }
        }
        Ok(())
    }
}

/// The kind of each recorded column of `vars`, element by element.
pub fn column_kinds(vars: &[Var]) -> impl Iterator<Item = ColumnKind> + '_ {
    vars.iter()
        .flat_map(|v| std::iter::repeat_n(v.ty.column_kind(), v.size))
}

/// The variables of `vars` to read for a sink that wants the columns `wanted`
/// (the columns of `vars` starting at `wanted[first]`): those with a wanted column,
/// or for which `keep` holds, each whole (an FMI get reads every element of a
/// variable); a column past the end of `wanted` counts as wanted.
pub fn wanted_vars(
    vars: &[Var],
    wanted: &[bool],
    first: usize,
    keep: impl Fn(&Var) -> bool,
) -> Vec<Var> {
    let mut at = first;
    let mut kept = Vec::with_capacity(vars.len());
    for v in vars {
        let cols = at..at + v.size;
        at += v.size;
        if keep(v) || wanted.get(cols).is_none_or(|w| w.iter().any(|&x| x)) {
            kept.push(*v);
        }
    }
    kept
}
