//! The FMU state of an instance, serialised and restored (the calls the `fmi`
//! crate does not wrap, in [`crate::fmi3_raw`]).

use grasp_master::{Result, RunnerError};

use super::{Fmu3Cs, fmu_log};

impl Fmu3Cs {
    /// The instance's FMU state, serialised (`fmi3GetFMUState`,
    /// `fmi3SerializeFMUState`); an FMU without `canGetAndSetFMUState` and
    /// `canSerializeFMUState` is refused by name.
    pub fn serialize_state(&mut self) -> Result<Vec<u8>> {
        self.require_state_support()?;
        let r = self.inst.serialize_state();
        match r {
            Ok(b) => {
                fmu_log::clear();
                Ok(b)
            }
            Err((call, e)) => Err(self.status(call, None, e)),
        }
    }

    /// Restore a serialised FMU state (`fmi3DeserializeFMUState`,
    /// `fmi3SetFMUState`). Bytes the FMU refuses (damaged, another FMU, another
    /// version) are an error carrying the FMU's reason.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.require_state_support()?;
        let r = self.inst.restore_state(bytes);
        match r {
            Ok(()) => {
                fmu_log::clear();
                Ok(())
            }
            Err((call, e)) => Err(self.status(call, None, e)),
        }
    }

    fn require_state_support(&self) -> Result<()> {
        let cs = self.import.model_description().co_simulation.as_ref();
        let ok = cs.is_some_and(|c| {
            c.can_get_and_set_fmu_state.unwrap_or(false)
                && c.can_serialize_fmu_state.unwrap_or(false)
        });
        if ok {
            Ok(())
        } else {
            Err(RunnerError::Protocol {
                fmu: self.label.clone(),
                what: format!(
                    "{} does not declare canGetAndSetFMUState and canSerializeFMUState",
                    self.model_identifier
                ),
            })
        }
    }
}
