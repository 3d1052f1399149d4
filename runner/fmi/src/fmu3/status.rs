//! One FMI call's result: a failing status becomes a [`RunnerError::Status`] naming
//! the call, the variable and the FMU's logged reason ([`super::fmu_log`]).

use fmi::fmi3::{Fmi3Error, Fmi3Res};
use grasp_master::{FmiStatus, Result, RunnerError};

use super::{Fmu3Cs, Var, fmu_log};

/// The master's name of a failing FMI 3.0 status.
pub fn fmi_status(e: Fmi3Error) -> FmiStatus {
    match e {
        Fmi3Error::Discard => FmiStatus::Discard,
        Fmi3Error::Error => FmiStatus::Error,
        Fmi3Error::Fatal => FmiStatus::Fatal,
    }
}

impl Fmu3Cs {
    pub(super) fn status(
        &self,
        call: &'static str,
        v: Option<Var>,
        status: Fmi3Error,
    ) -> RunnerError {
        let detail = match v {
            Some(v) => format!(" ({}, vr {})", self.vars[v.index].name, v.vr),
            None => String::new(),
        };
        RunnerError::Status {
            fmu: self.label.clone(),
            call,
            detail,
            status: fmi_status(status),
            reason: fmu_log::take_reason(),
        }
    }

    /// The result of one FMI call. A call that succeeded forgets the messages
    /// logged so far on this thread (warnings of calls that went on), so that a
    /// failing call's reason is what was logged since the last successful call: its
    /// own messages, not the run's.
    pub(super) fn st(
        &self,
        call: &'static str,
        v: Option<Var>,
        r: Result<Fmi3Res, Fmi3Error>,
    ) -> Result<()> {
        match r {
            Ok(_) => {
                fmu_log::clear();
                Ok(())
            }
            Err(e) => Err(self.status(call, v, e)),
        }
    }
}
