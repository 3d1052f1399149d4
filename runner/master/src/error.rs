//! The runner's one error type (shared by the master, the importer, the HIL runner,
//! the replay page and the jobs).

use std::path::PathBuf;

/// The failing statuses of an FMI call (`fmi3Discard`, `fmi3Error`, `fmi3Fatal`), as
/// the importer (`grasp_fmi`) reports them: the master knows no FMI library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiStatus {
    Discard,
    Error,
    Fatal,
}

/// Everything that can go wrong while importing or mastering FMUs.
#[derive(Debug, thiserror::Error)]
pub enum RunnerError {
    /// The importer could not load, parse or instantiate the FMU (`source`: the
    /// `fmi` crate's error).
    #[error("loading FMU {path}: {source}")]
    Load {
        path: PathBuf,
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// An `fmi3*` call returned Discard, Error or Fatal. `reason` is what the FMU
    /// logged through `fmi3LogMessageCallback` during the call (empty if nothing).
    #[error("{fmu}: {call}{detail} returned {status:?}{}", reason_suffix(reason))]
    Status {
        fmu: String,
        call: &'static str,
        /// e.g. ` (q, vr 2001)`
        detail: String,
        status: FmiStatus,
        /// The FMU's own message(s), e.g. `object.mass_kg: must be finite and > 0`.
        reason: String,
    },
    /// A variable name that is not in the model description.
    #[error("{fmu}: no variable named `{name}` in modelDescription.xml")]
    UnknownVariable { fmu: String, name: String },
    /// A get/set with the wrong FMI type for the variable.
    #[error("{fmu}: variable `{name}` is {actual}, not {expected}")]
    TypeMismatch {
        fmu: String,
        name: String,
        actual: String,
        expected: &'static str,
    },
    /// A get/set with a buffer whose length is not the variable's size.
    #[error("{fmu}: variable `{name}` has {expected} element(s), the buffer has {got}")]
    SizeMismatch {
        fmu: String,
        name: String,
        expected: usize,
        got: usize,
    },
    /// The FMU asked for something this master does not do (early return,
    /// terminate, an endless event iteration, ...).
    #[error("{fmu}: {what}")]
    Protocol { fmu: String, what: String },
    /// Bad command line, config file or parameter value.
    #[error("configuration: {0}")]
    Config(String),
    /// SIGINT or SIGTERM during a run: what was written and where.
    #[error("{what}")]
    Interrupted { signal: i32, what: String },
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

fn reason_suffix(reason: &str) -> String {
    if reason.is_empty() {
        String::new()
    } else {
        format!(": {reason}")
    }
}

/// Shorthand used throughout the crate.
pub type Result<T, E = RunnerError> = std::result::Result<T, E>;
