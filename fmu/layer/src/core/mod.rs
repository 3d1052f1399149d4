//! The version-neutral core of the layer: what an FMU instance is without a
//! mode or an FMI version.
//!
//! [`Core`] holds the time, every variable's value ([`values`], laid out by the
//! table of [`table`], checked by [`validate`]), the clocks' run-time state
//! ([`clock`]), the model and its state, and knows how to tick the model's clocks
//! (`Core::tick`), step it (`Core::step`), and save and restore all of it
//! ([`snapshot`], serialised with [`codec`]). It knows neither the FMI 3.0 modes
//! nor the FMI 2.0 states: the front ends ([`crate::fmi3`], [`crate::fmi2`])
//! check those, then call the core; a failure the core reports carries its
//! [`crate::error::Effect`], which the front end applies to its state machine.

pub mod clock;
pub mod codec;
mod instance;
pub mod scalar;
pub mod snapshot;
pub mod table;
pub mod validate;
pub mod values;

pub use instance::Core;
