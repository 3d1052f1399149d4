//! [`OutputReader`]: the recorders' outputs read each tick in as few calls as
//! their types allow.

use fmi::fmi3::GetSet;
use grasp_master::Result;

use super::{Fmu3Cs, Var, VarType};

/// Output variables read together each tick (the recorders): every Float64
/// variable in one `fmi3GetFloat64` call with all their value references, every
/// Int32 (UInt64, Boolean) variable in one `fmi3GetInt32` (`fmi3GetUInt64`,
/// `fmi3GetBoolean`) call, any other variable its own call; the values are
/// placed in the variables' order, whatever the order of the calls (a get has
/// no effect on the values of another, FMI 3.0 2.2.6.2).
#[derive(Debug, Clone, Default)]
pub struct OutputReader {
    f64s: Option<TypeGroup>,
    i32s: Option<TypeGroup>,
    u64s: Option<TypeGroup>,
    bools: Option<TypeGroup>,
    /// Variables of the other types, each with its first element in the values.
    others: Vec<(Var, usize)>,
    /// Each variable's value reference and its first element in the values read.
    offsets: Vec<(u32, usize)>,
    /// The number of values one [`Self::read`] appends.
    len: usize,
}

/// The variables of one type, read in one call.
#[derive(Debug, Clone)]
struct TypeGroup {
    vrs: Vec<u32>,
    /// Runs of the call's values that are consecutive in the values read: (first
    /// element in the call's values, first element in the values read, length).
    runs: Vec<(usize, usize, usize)>,
    len: usize,
    first: Var,
}

impl TypeGroup {
    fn push(group: &mut Option<TypeGroup>, v: Var, offset: usize) {
        let g = group.get_or_insert_with(|| TypeGroup {
            vrs: Vec::new(),
            runs: Vec::new(),
            len: 0,
            first: v,
        });
        g.vrs.push(v.vr);
        match g.runs.last_mut() {
            Some((src, dst, n)) if *src + *n == g.len && *dst + *n == offset => *n += v.size,
            _ => g.runs.push((g.len, offset, v.size)),
        }
        g.len += v.size;
    }

    /// Places the call's values `got` (as f64) into `dst` (the values read).
    fn scatter<T: Copy>(&self, got: &[T], dst: &mut [f64], to_f64: impl Fn(T) -> f64) {
        for &(s, d, n) in &self.runs {
            for (o, &x) in dst[d..d + n].iter_mut().zip(&got[s..s + n]) {
                *o = to_f64(x);
            }
        }
    }
}

/// Values read through a stack buffer up to this many elements (an integer or
/// Boolean group).
const SMALL: usize = 64;

impl OutputReader {
    pub fn new(vars: &[Var]) -> Self {
        let mut r = Self::default();
        r.offsets.reserve(vars.len());
        for &v in vars {
            let offset = r.len;
            r.offsets.push((v.vr, offset));
            r.len += v.size;
            match v.ty {
                VarType::Float64 => TypeGroup::push(&mut r.f64s, v, offset),
                VarType::Int32 => TypeGroup::push(&mut r.i32s, v, offset),
                VarType::UInt64 => TypeGroup::push(&mut r.u64s, v, offset),
                VarType::Boolean => TypeGroup::push(&mut r.bools, v, offset),
                _ => r.others.push((v, offset)),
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
    pub fn read(&self, fmu: &mut Fmu3Cs, out: &mut Vec<f64>) -> Result<()> {
        let start = out.len();
        // the Float64 values are read behind the row, then placed (unless they
        // are the row already: one run at its start)
        let direct = self
            .f64s
            .as_ref()
            .is_some_and(|g| g.runs.len() == 1 && g.runs[0].1 == 0);
        let extra = match &self.f64s {
            Some(g) if !direct => g.len,
            _ => 0,
        };
        out.resize(start + self.len + extra, 0.0);
        let (row, tail) = out[start..].split_at_mut(self.len);
        if let Some(g) = &self.f64s {
            let buf = if direct {
                &mut row[..g.len]
            } else {
                &mut tail[..]
            };
            let r = fmu.inst.get_float64(&g.vrs, buf);
            fmu.st("fmi3GetFloat64", Some(g.first), r)?;
            if !direct {
                for &(s, d, n) in &g.runs {
                    row[d..d + n].copy_from_slice(&tail[s..s + n]);
                }
            }
        }
        if let Some(g) = &self.i32s {
            read_into::<i32>(g, row, f64::from, |buf| {
                let r = fmu.inst.get_int32(&g.vrs, buf);
                fmu.st("fmi3GetInt32", Some(g.first), r)
            })?;
        }
        if let Some(g) = &self.u64s {
            read_into::<u64>(
                g,
                row,
                |x| x as f64,
                |buf| {
                    let r = fmu.inst.get_uint64(&g.vrs, buf);
                    fmu.st("fmi3GetUInt64", Some(g.first), r)
                },
            )?;
        }
        if let Some(g) = &self.bools {
            read_into::<bool>(
                g,
                row,
                |b| f64::from(u8::from(b)),
                |buf| {
                    let r = fmu.inst.get_boolean(&g.vrs, buf);
                    fmu.st("fmi3GetBoolean", Some(g.first), r)
                },
            )?;
        }
        out.truncate(start + self.len);
        if !self.others.is_empty() {
            let mut vals = Vec::new();
            for &(v, offset) in &self.others {
                vals.clear();
                fmu.get_as_f64(v, &mut vals)?;
                out[start + offset..start + offset + vals.len()].copy_from_slice(&vals);
            }
        }
        Ok(())
    }
}

/// Reads the group's values through `get` into a stack buffer (a heap one above
/// `SMALL`) and places them into `row` as f64.
fn read_into<T: Copy + Default>(
    g: &TypeGroup,
    row: &mut [f64],
    to_f64: impl Fn(T) -> f64,
    get: impl FnOnce(&mut [T]) -> Result<()>,
) -> Result<()> {
    let mut small = [T::default(); SMALL];
    let mut big = Vec::new();
    let buf = if g.len <= SMALL {
        &mut small[..g.len]
    } else {
        big.resize(g.len, T::default());
        &mut big[..]
    };
    get(buf)?;
    g.scatter(buf, row, to_f64);
    Ok(())
}
