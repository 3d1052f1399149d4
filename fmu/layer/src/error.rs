//! The layer's one error type: a refused or failed call.
//!
//! Created where the failure is found (`Core::fail`, a mode check, the
//! model's [`crate::ModelError`], a bad argument at the C boundary), propagated
//! with `?`, and turned into the returned status and its log line in one place,
//! [`LayerError::report`], at the entry point of the FMI 3.0 or FMI 2.0 call.

use crate::abi::{fmi3Error, fmi3Fatal, fmi3Status};
use crate::logger::Logger;

/// A refused or failed call: the status to return (`fmi3Error` or `fmi3Fatal`),
/// the message to log (`"<function>: <why>"`) and what it does to the instance
/// ([`Effect`]: a refused call changes nothing, a failed model call leaves the
/// instance in its front end's error state).
#[derive(Debug, Clone, PartialEq, Eq)]
#[must_use]
pub struct LayerError {
    status: fmi3Status,
    message: String,
    effect: Effect,
}

/// What a failure does to the instance's state (the front end's mode or state
/// machine): the version-neutral core reports it, the front end applies it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// A refused call: nothing changed.
    None,
    /// Model code failed (or a state was rejected): the error state.
    Error,
    /// The instance cannot go on (no model): the fatal state.
    Fatal,
}

/// An error of model code; becomes `fmi3Error` at the C boundary, with the
/// message logged, and puts the instance into the error state (spec 2.3).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ModelError(pub String);

impl ModelError {
    /// A new error with a message.
    pub fn new(msg: impl Into<String>) -> Self {
        ModelError(msg.into())
    }
}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        ModelError(s.to_string())
    }
}

/// The result of an operation of the layer.
pub type Res<T = ()> = Result<T, LayerError>;

impl LayerError {
    /// `fmi3Error` of `func`: a bad call (nothing changed) or a model error.
    pub fn error(func: &str, why: impl std::fmt::Display) -> Self {
        LayerError {
            status: fmi3Error,
            message: format!("{func}: {why}"),
            effect: Effect::None,
        }
    }

    /// The same error, leaving the instance in the state `effect` says.
    pub fn leaving(mut self, effect: Effect) -> Self {
        self.effect = effect;
        self
    }

    /// What the failure does to the instance.
    pub fn effect(&self) -> Effect {
        self.effect
    }

    /// `fmi3Fatal`, with the whole message.
    pub fn fatal(message: impl Into<String>) -> Self {
        LayerError {
            status: fmi3Fatal,
            message: message.into(),
            effect: Effect::Fatal,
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
