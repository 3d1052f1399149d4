//! Logging through `fmi3LogMessageCallback` (spec 2.3.1, 2.4.6 log categories).
//!
//! Messages with status `fmi3Warning` or worse are always passed to the callback
//! (so the importer learns why a call failed, even with `loggingOn = false`);
//! debug messages (status `fmi3OK`) only when debug logging is on and their
//! category is enabled by `fmi3SetDebugLogging`.

use std::ffi::CString;

use crate::abi::*;

/// The logger of one instance: the importer's callback and its
/// `instanceEnvironment`, plus the enabled categories.
#[derive(Debug)]
pub struct Logger {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    categories: &'static [String],
    debug_on: bool,
    enabled: Vec<bool>,
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

impl Logger {
    /// A logger for the given callback; with `logging_on` all categories start
    /// enabled (spec 2.3.1, `loggingOn`).
    pub fn new(
        callback: fmi3LogMessageCallback,
        environment: fmi3InstanceEnvironment,
        categories: &'static [String],
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            categories,
            debug_on: logging_on,
            enabled: vec![true; categories.len()],
        }
    }

    /// Sends a message. `fmi3OK` messages are debug messages, filtered by
    /// category; anything worse is always sent.
    pub fn log(&self, status: fmi3Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        if status == fmi3OK {
            if !self.debug_on {
                return;
            }
            if !self.enabled_category(category) {
                return;
            }
        }
        let cat = cstring(category);
        let msg = cstring(message);
        // SAFETY: the callback was provided by the importer for this purpose; the
        // strings live until the call returns.
        unsafe { cb(self.environment, status, cat.as_ptr(), msg.as_ptr()) };
    }

    /// Logs an error (category `logStatusError`).
    pub fn error(&self, message: &str) {
        self.log(fmi3Error, "logStatusError", message);
    }

    /// Logs a warning (category `logStatusWarning`).
    pub fn warning(&self, message: &str) {
        self.log(fmi3Warning, "logStatusWarning", message);
    }

    /// Logs a debug message of category `logEvents`.
    pub fn event(&self, message: &str) {
        self.log(fmi3OK, "logEvents", message);
    }

    /// [`Logger::event`] with the message built only if it is delivered (debug
    /// logging on and `logEvents` enabled): per-tick events cost nothing otherwise.
    pub fn event_with(&self, message: impl FnOnce() -> String) {
        if self.callback.is_some() && self.debug_on && self.enabled_category("logEvents") {
            self.log(fmi3OK, "logEvents", &message());
        }
    }

    fn enabled_category(&self, category: &str) -> bool {
        matches!(self.categories.iter().position(|c| c == category), Some(i) if self.enabled[i])
    }

    /// `fmi3SetDebugLogging` (spec 2.3.1): `n == 0` switches all categories;
    /// otherwise only the listed ones. An unknown category is an error and changes
    /// nothing.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.debug_on = on;
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut idx = Vec::with_capacity(names.len());
        for n in names {
            match self.categories.iter().position(|c| c == n) {
                Some(i) => idx.push(i),
                None => return Err(format!("unknown log category {n:?}")),
            }
        }
        if on {
            self.debug_on = true;
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }
}
