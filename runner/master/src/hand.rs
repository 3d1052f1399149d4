//! [`Hand`]: what the controller sees of "a hand".
//!
//! The master loop ([`crate::closed_loop::run_closed_loop`]) couples a
//! [`crate::controller::SampledController`] to any `Hand`: the plant FMU
//! (`grasp_fmi::PlantFmuHand`) or the plant linked as a library
//! (`examples/paper_linked.rs`).

use crate::error::Result;
use crate::record::ColumnKind;

/// Sizes shared by controller and hand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HandDims {
    /// m, the number of actuated joints (length of q and tau).
    pub n_joints: usize,
    /// n, the number of contacts (p_fc has 3n entries).
    pub n_contacts: usize,
}

/// One sensor sample of a hand, as the controller FMU's clocked inputs want it.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorSample {
    /// Joint angles q [rad], m entries (`joints_clock`).
    pub q: Vec<f64>,
    /// Unit gravity direction in the palm frame P (`joints_clock`).
    pub n_g: [f64; 3],
    /// Contact points in the fingertip base frames F_i [m], 3n entries (`contacts_clock`).
    pub p_fc: Vec<f64>,
    /// Per-contact valid flags, n entries (`contacts_clock`).
    pub contact_valid: Vec<bool>,
    /// A new tactile sample arrived since the last read (ticks `contacts_clock`).
    pub contacts_fresh: bool,
}

impl SensorSample {
    pub fn zeros(d: HandDims) -> Self {
        Self {
            q: vec![0.0; d.n_joints],
            n_g: [0.0, 0.0, -1.0],
            p_fc: vec![0.0; 3 * d.n_contacts],
            contact_valid: vec![false; d.n_contacts],
            contacts_fresh: false,
        }
    }
}

/// A hand the controller can close the loop over.
///
/// Call order per tick k (time t_k): `read_sensors`, (controller update),
/// `apply_torque(tau_k)`, `advance(t_k, h)`; `read_diagnostics` may be called any
/// time between `start` and `stop`.
pub trait Hand {
    fn dims(&self) -> HandDims;
    /// Bring the hand to t0 (initialise the plant; home and enable a real hand).
    fn start(&mut self, t0: f64, t_end: f64) -> Result<()>;
    /// Sensors at the current time.
    fn read_sensors(&mut self, out: &mut SensorSample) -> Result<()>;
    /// Joint torques [N.m] to hold over the next interval (zero-order hold).
    fn apply_torque(&mut self, tau: &[f64]) -> Result<()>;
    /// Advance from `t` by `h` seconds.
    fn advance(&mut self, t: f64, h: f64) -> Result<()>;
    /// Names of the extra signals recorded each tick (`plant.object_position[0]`, ...).
    fn diagnostic_names(&self) -> Vec<String> {
        Vec::new()
    }
    /// The kind of each column of [`Hand::diagnostic_names`], in order (default:
    /// every one [`ColumnKind::Real`]).
    fn diagnostic_kinds(&self) -> Vec<ColumnKind> {
        vec![ColumnKind::Real; self.diagnostic_names().len()]
    }
    /// From now on record only (at least) the columns of
    /// [`Hand::diagnostic_names`] whose `wanted` is true; returns the names of the
    /// columns [`Hand::read_diagnostics`] appends from then on (as
    /// [`SampledController::select_record`](crate::SampledController::select_record)).
    /// Default: every column.
    fn select_diagnostics(&mut self, _wanted: &[bool]) -> Result<Vec<String>> {
        Ok(self.diagnostic_names())
    }
    /// Append the diagnostic values, in [`Hand::diagnostic_names`] order.
    fn read_diagnostics(&mut self, _out: &mut Vec<f64>) -> Result<()> {
        Ok(())
    }
    /// End the run (terminate the FMU; disable torques on a real hand).
    fn stop(&mut self) -> Result<()>;
    /// Where the hand's (length_scale, mass_scale) come from (e.g. "scenario
    /// experiment-box") and their values, if known: the controller's hand model must
    /// match them (checked before the first tick).
    fn hand_model_scales(&self) -> Option<(String, f64, f64)> {
        None
    }
}
