//! [`Fmu3Cs`]: one FMI 3.0 Co-Simulation instance imported with the `fmi` crate,
//! addressed by variable *name*.
//!
//! Names are resolved once, at load time, to value references from the model
//! description (parsed by `fmi-schema`, a second and independent parse of the XML
//! next to fmpy's). The resolved [`Var`] handle carries the value reference, the FMI
//! type and the flattened array size, so the per-tick get/set calls only check a type
//! tag and a length.
//!
//! `fmi-schema` 0.8.0 has no `<Enumeration>` variable type: it skips those
//! elements. They are recovered by a small scan of the same `modelDescription.xml`
//! ([`scan_enumerations`]) and accessed as Int64, as the standard says.
//!
//! The `fmi` crate 0.8.0 has no FMU-state and no interval API: the instance is a
//! [`crate::fmi3_raw::RawCs`] over the crate's bindings, which adds the FMU-state
//! calls ([`Fmu3Cs::serialize_state`], [`Fmu3Cs::restore_state`]); a periodic
//! clock's interval is read from the parameter that defines it.
//!
//! The instance is split by idea, one file each: [`load`](Fmu3Cs::load) and the
//! variable table (`load.rs`), the FMI-schema workarounds (`tolerant_import.rs`,
//! `enumerations.rs`), variables by name (`vars.rs`), typed get/set (`values.rs`),
//! a user's settings from text (`overrides.rs`), the recorders' reads
//! (`outputs.rs`), modes, clocks and the step (`modes.rs`), the FMU state
//! (`state.rs`), a call's status as an error (`status.rs`) and the FMUs' log
//! messages ([`fmu_log`]).

mod enumerations;
pub mod fmu_log;
mod load;
mod modes;
mod outputs;
mod overrides;
mod state;
mod status;
mod tolerant_import;
mod values;
mod vars;

use std::collections::HashMap;

use crate::fmi3_raw::RawCs;
use crate::import::Import;

pub use enumerations::scan_enumerations;
pub use load::LoadOptions;
pub use modes::StepResult;
pub use outputs::{OutputReader, column_kinds, wanted_vars};
pub use overrides::parse_bool_text;
pub use status::fmi_status;
pub use tolerant_import::strip_attribute;
pub use values::F64Group;
pub use vars::{Var, VarCausality, VarInfo, VarType};

/// One FMI 3.0 Co-Simulation instance with a name → value-reference table.
pub struct Fmu3Cs {
    // Field order matters: the instance is freed (fmi3FreeInstance) before the
    // import's temporary directory (with the shared library) is removed.
    inst: RawCs,
    vars: Vec<VarInfo>,
    by_name: HashMap<String, usize>,
    label: String,
    model_identifier: String,
    event_mode_used: bool,
    can_get_and_set_fmu_state: bool,
    schema_workarounds: Vec<String>,
    /// Shared with [`crate::import_cache`] when that is installed.
    import: std::sync::Arc<Import>,
}

impl std::fmt::Debug for Fmu3Cs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu3Cs")
            .field("label", &self.label)
            .field("model_identifier", &self.model_identifier)
            .field("variables", &self.vars.len())
            .finish()
    }
}

impl Fmu3Cs {
    /// The instance name (used in error messages).
    pub fn label(&self) -> &str {
        &self.label
    }

    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    pub fn event_mode_used(&self) -> bool {
        self.event_mode_used
    }

    /// `canGetAndSetFMUState` ([`Self::serialize_state`], [`Self::restore_state`]).
    pub fn can_get_and_set_fmu_state(&self) -> bool {
        self.can_get_and_set_fmu_state
    }

    /// Attributes removed from modelDescription.xml so that fmi-schema 0.8.0
    /// (strict about unknown attributes) could parse it, e.g.
    /// `Float64/@unit (12 elements)`. Empty when the XML parsed as shipped.
    pub fn schema_workarounds(&self) -> &[String] {
        &self.schema_workarounds
    }

    /// The parsed model description (fmi-schema types).
    pub fn model_description(&self) -> &fmi::fmi3::schema::Fmi3ModelDescription {
        self.import.model_description()
    }

    /// The variable table, in XML order.
    pub fn variables(&self) -> &[VarInfo] {
        &self.vars
    }

    /// The raw `fmi` crate instance, for calls this wrapper does not cover.
    pub fn instance_mut(&mut self) -> &mut RawCs {
        &mut self.inst
    }
}
