//! [`OutputReader`]: the recorders' outputs read each tick in as few calls as
//! their types allow.

use fmi::fmi3::GetSet;
use grasp_master::Result;

use super::{Fmu3Cs, Var, VarType};

/// Output variables read together each tick (the recorders): a run of consecutive
/// Float64 variables is one `fmi3GetFloat64` call with all their value references,
/// any other variable its own call; the values keep the variables' order.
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
    Other(Var),
}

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
                OutputGroup::Other(v) => fmu.get_as_f64(*v, out)?,
            }
        }
        Ok(())
    }
}
