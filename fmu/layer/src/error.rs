//! The layer's one error type: a refused or failed call.
//!
//! Created where the failure is found (`Instance::fail`, a mode check, the
//! model's [`crate::ModelError`], a bad argument at the C boundary), propagated
//! with `?`, and turned into the returned status and its log line in one place,
//! [`LayerError::report`], at the entry point of the FMI 3.0 or FMI 2.0 call.

use crate::abi::{fmi3Error, fmi3Fatal, fmi3Status};
use crate::logger::Logger;

/// A refused or failed call: the status to return (`fmi3Error` or `fmi3Fatal`)
/// and the message to log (`"<function>: <why>"`).
#[derive(Debug, Clone, PartialEq, Eq)]
#[must_use]
pub struct LayerError {
    status: fmi3Status,
    message: String,
}

/// The result of an operation of the layer.
pub type Res<T = ()> = Result<T, LayerError>;

impl LayerError {
    /// `fmi3Error` of `func`: a bad call (nothing changed) or a model error.
    pub fn error(func: &str, why: impl std::fmt::Display) -> Self {
        LayerError {
            status: fmi3Error,
            message: format!("{func}: {why}"),
        }
    }

    /// `fmi3Fatal`, with the whole message.
    pub fn fatal(message: impl Into<String>) -> Self {
        LayerError {
            status: fmi3Fatal,
            message: message.into(),
        }
    }

    /// The status the call returns.
    pub fn status(&self) -> fmi3Status {
        self.status
    }

    /// The logged message.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// Logs the message (category `logStatusError`, or `logStatusFatal`) and
    /// returns the status: the one place a layer error becomes what the
    /// importer sees.
    pub fn report(self, logger: &Logger) -> fmi3Status {
        if self.status == fmi3Fatal {
            logger.log(fmi3Fatal, "logStatusFatal", &self.message);
        } else {
            logger.error(&self.message);
        }
        self.status
    }
}

impl std::fmt::Display for LayerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for LayerError {}
