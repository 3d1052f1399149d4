//! The variables both FMUs of the pair couple through (`tau`, `q`, `n_g`, `p_fc`,
//! `contact_valid`), looked up by name and type, and the hand's sizes they give.

use grasp_master::{HandDims, Result, RunnerError};

use crate::fmu3::{Fmu3Cs, Var, VarType};

/// The coupling variables of one FMU and the sizes they agree on.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CouplingVars {
    pub tau: Var,
    pub q: Var,
    pub n_g: Var,
    pub p_fc: Var,
    pub contact_valid: Var,
    pub dims: HandDims,
}

impl CouplingVars {
    /// Looks the five variables up in `fmu` and checks their sizes against each
    /// other: `tau` and `q` of m entries, `p_fc` of 3n, `contact_valid` of n, `n_g` of 3.
    pub(crate) fn of(fmu: &Fmu3Cs) -> Result<Self> {
        let tau = fmu.var_typed("tau", VarType::Float64)?;
        let q = fmu.var_typed("q", VarType::Float64)?;
        let n_g = fmu.var_typed("n_g", VarType::Float64)?;
        let p_fc = fmu.var_typed("p_fc", VarType::Float64)?;
        let contact_valid = fmu.var_typed("contact_valid", VarType::Boolean)?;
        let dims = HandDims {
            n_joints: q.size,
            n_contacts: contact_valid.size,
        };
        if tau.size != dims.n_joints || p_fc.size != 3 * dims.n_contacts || n_g.size != 3 {
            return Err(RunnerError::Protocol {
                fmu: fmu.label().to_owned(),
                what: format!(
                    "inconsistent sizes: tau {}, q {}, p_fc {}, contact_valid {}, n_g {}",
                    tau.size, q.size, p_fc.size, contact_valid.size, n_g.size
                ),
            });
        }
        Ok(Self {
            tau,
            q,
            n_g,
            p_fc,
            contact_valid,
            dims,
        })
    }
}
