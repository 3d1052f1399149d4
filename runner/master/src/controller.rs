//! [`SampledController`]: a controller updated once per sample period (the
//! controller FMU: `grasp_fmi::ControllerFmu`).
//!
//! The same trait is the hook for the performance baseline "linked directly as
//! libraries": `examples/paper_linked.rs` implements `SampledController` over the
//! control-law crate and [`crate::hand::Hand`] over the plant crate, and passes both
//! to [`crate::closed_loop::run_closed_loop`]. The loop, the recorder and the tick
//! grid are then the same code as for the FMUs, so a timing difference is the FMI
//! overhead.

use crate::error::Result;
use crate::hand::{HandDims, SensorSample};
use crate::record::ColumnKind;

/// A discrete-time controller closed over a [`crate::hand::Hand`].
pub trait SampledController {
    fn dims(&self) -> HandDims;
    /// Initialise for [t0, t_end]; returns the sample period T_s [s].
    fn start(&mut self, t0: f64, t_end: f64) -> Result<f64>;
    /// The control update at tick k (t = t_k): sensors in, torques out.
    fn tick(&mut self, k: u64, t: f64, sensors: &SensorSample, tau: &mut [f64]) -> Result<()>;
    /// Let the controller's time run from `t` by `h` (FMU: `fmi3DoStep`).
    fn advance(&mut self, t: f64, h: f64) -> Result<()>;
    /// Names of the signals recorded each tick (`controller.tau[0]`, ...).
    fn record_names(&self) -> Vec<String>;
    /// The kind of each column of [`Self::record_names`], in order (default:
    /// every one [`ColumnKind::Real`]).
    fn record_kinds(&self) -> Vec<ColumnKind> {
        vec![ColumnKind::Real; self.record_names().len()]
    }
    /// From now on record only (at least) the columns of [`Self::record_names`]
    /// whose `wanted` is true (a controller may keep more: a variable is read
    /// whole); returns the names of the columns [`Self::record`] appends from
    /// then on, which [`Self::record_names`] then also says. Default: every
    /// column, as before.
    fn select_record(&mut self, _wanted: &[bool]) -> Result<Vec<String>> {
        Ok(self.record_names())
    }
    /// (length_scale, mass_scale) of the controller's hand model, if known (after
    /// `start`): checked against the hand's before the first tick.
    fn hand_model_scales(&self) -> Option<(f64, f64)> {
        None
    }
    /// With a relative reference (`grasp_fmi::ControllerFmu::set_relative_reference`): the
    /// task state x(0) of the tick that latched it and the reference x(0) + Δr.
    fn latched_reference(&self) -> Option<([f64; 6], [f64; 6])> {
        None
    }
    /// Append the recorded values (read after the tick, in Step Mode for an FMU).
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()>;
    fn stop(&mut self) -> Result<()>;
}
