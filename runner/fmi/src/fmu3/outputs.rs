//! [`OutputReader`]: the recorders' outputs read each tick in as few calls as
//! their types allow.

use fmi::fmi3::GetSet;
use grasp_master::Result;

use super::{Fmu3Cs, Var, VarType};

/// Output variables read together each tick (the recorders): a run of consecutive
/// Float64 variables is one `fmi3GetFloat64` call with all their value references,
/// a run of consecutive Int32 (UInt64) variables one `fmi3GetInt32`
/// (`fmi3GetUInt64`) call, any other variable its own call; the values keep the
/// variables' order.
#[derive(Debug, Clone, Default)]
pub struct OutputReader {
    groups: Vec<OutputGroup>,
    /// Each variable's value reference and its first element in the values read.
    offsets: Vec<(u32, usize)>,
    /// The number of values one [`Self::read`] appends.
    len: usize,
}

#[derive(Debug, Clone)]
enum OutputGroup {
    Float64 {
        vrs: Vec<u32>,
        len: usize,
        first: Var,
    },
    /// Int32 (`u64: false`) or UInt64 (`u64: true`) variables in one call.
    Ints {
        u64: bool,
        vrs: Vec<u32>,
        len: usize,
        first: Var,
    },
    Other(Var),
}

/// Values read through a stack buffer up to this many elements (an integer group).
const SMALL: usize = 64;

impl OutputReader {
    pub fn new(vars: &[Var]) -> Self {
        let mut groups: Vec<OutputGroup> = Vec::new();
        let mut offsets = Vec::with_capacity(vars.len());
        let mut len = 0;
        for &v in vars {
            offsets.push((v.vr, len));
            len += v.size;
            match (v.ty, groups.last_mut()) {
                (VarType::Float64, Some(OutputGroup::Float64 { vrs, len, .. })) => {
                    vrs.push(v.vr);
                    *len += v.size;
                }
                (VarType::Float64, _) => groups.push(OutputGroup::Float64 {
                    vrs: vec![v.vr],
                    len: v.size,
                    first: v,
                }),
                (
                    VarType::Int32 | VarType::UInt64,
                    Some(OutputGroup::Ints { u64, vrs, len, .. }),
                ) if *u64 == (v.ty == VarType::UInt64) => {
                    vrs.push(v.vr);
                    *len += v.size;
                }
                (VarType::Int32 | VarType::UInt64, _) => groups.push(OutputGroup::Ints {
                    u64: v.ty == VarType::UInt64,
                    vrs: vec![v.vr],
                    len: v.size,
                    first: v,
                }),
                _ => groups.push(OutputGroup::Other(v)),
            }
        }
        Self {
            groups,
            offsets,
            len,
        }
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
    pub fn read(&self, fmu: &mut Fmu3Cs, out: &mut Vec<f64>) -> Result<()> {
        for g in &self.groups {
            match g {
                OutputGroup::Float64 { vrs, len, first } => {
                    let start = out.len();
                    out.resize(start + len, 0.0);
                    let r = fmu.inst.get_float64(vrs, &mut out[start..]);
                    fmu.st("fmi3GetFloat64", Some(*first), r)?;
                }
                OutputGroup::Ints {
                    u64: false,
                    vrs,
                    len,
                    first,
                } => read_ints::<i32>(*len, out, f64::from, |buf| {
                    let r = fmu.inst.get_int32(vrs, buf);
                    fmu.st("fmi3GetInt32", Some(*first), r)
                })?,
                OutputGroup::Ints {
                    u64: true,
                    vrs,
                    len,
                    first,
                } => read_ints::<u64>(
                    *len,
                    out,
                    |x| x as f64,
                    |buf| {
                        let r = fmu.inst.get_uint64(vrs, buf);
                        fmu.st("fmi3GetUInt64", Some(*first), r)
                    },
                )?,
                OutputGroup::Other(v) => fmu.get_as_f64(*v, out)?,
            }
        }
        Ok(())
    }
}

/// Reads `len` integers through `get` into a stack buffer (a heap one above `SMALL`)
/// and appends them to `out` as f64.
fn read_ints<T: Copy + Default>(
    len: usize,
    out: &mut Vec<f64>,
    to_f64: impl Fn(T) -> f64,
    get: impl FnOnce(&mut [T]) -> Result<()>,
) -> Result<()> {
    let mut small = [T::default(); SMALL];
    let mut big = Vec::new();
    let buf = if len <= SMALL {
        &mut small[..len]
    } else {
        big.resize(len, T::default());
        &mut big[..]
    };
    get(buf)?;
    out.extend(buf.iter().map(|&x| to_f64(x)));
    Ok(())
}
