//! The data of the controller FMU between ticks: one tick's [`Outputs`] and
//! clocked [`TickInputs`], the input record, a computed but not yet committed
//! [`Pending`] tick, and the model state [`ControllerFmuState`] (plain data of
//! constant size, with the checks a restored state passes).

use blind_grasp::{ControllerState, ParamError, TickOutput};
use fmi_layer::ModelError;
use serde::{Deserialize, Serialize};

use crate::params::{M, N, RawParams};
use crate::status;

/// Length of one tick's input record: q, n_g, p_fc, contact_valid, reference.
pub(crate) const REC: usize = M + 3 + 3 * N + N + 6;
pub(crate) const R_Q: usize = 0;
pub(crate) const R_NG: usize = M;
pub(crate) const R_PFC: usize = M + 3;
pub(crate) const R_VALID: usize = M + 3 + 3 * N;
pub(crate) const R_REF: usize = M + 3 + 4 * N;

/// The outputs of one control tick (what `tau`, `tau_hold` and the diagnostics
/// show).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub tau: [f64; M],
    pub task_state: [f64; 6],
    pub task_error: [f64; 6],
    pub planned_contact_forces: [f64; 3 * N],
    pub solver_status: i32,
    pub contact_sample_age: f64,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            tau: [0.0; M],
            task_state: [0.0; 6],
            task_error: [0.0; 6],
            planned_contact_forces: [0.0; 3 * N],
            solver_status: status::NO_TICK,
            contact_sample_age: -1.0,
        }
    }
}

impl Outputs {
    /// From a tick's output, written in place (the pending tick's buffer; every
    /// field is set); any non-finite value makes tau and the diagnostics zero
    /// with status [`status::NON_FINITE_OUTPUT`]. A tick that rejected its inputs
    /// computes no task frame: `task_state` and `task_error` keep the committed
    /// outputs `held` (part of the FMU state), not the law's scratch of whatever tick
    /// it last computed (which an FMU-state restore does not carry).
    pub(crate) fn set_of(&mut self, out: &TickOutput, age: f64, held: &Outputs) {
        let o = self;
        o.solver_status = status::code_of(&out.status);
        o.contact_sample_age = age;
        let rejected = matches!(out.status, blind_grasp::TickStatus::InvalidInput(_));
        let (x, e) = if rejected {
            (held.task_state, held.task_error)
        } else {
            let mut x = [0.0; 6];
            let mut e = [0.0; 6];
            x.copy_from_slice(out.x.as_slice());
            e.copy_from_slice(out.e.as_slice());
            (x, e)
        };
        let finite = out.u.len() == M
            && out.z.len() == 3 * N
            && out
                .u
                .iter()
                .chain(x.iter())
                .chain(e.iter())
                .chain(out.z.iter())
                .all(|v| v.is_finite());
        if finite {
            o.tau.copy_from_slice(out.u.as_slice());
            o.task_state = x;
            o.task_error = e;
            o.planned_contact_forces.copy_from_slice(out.z.as_slice());
        } else {
            o.tau = [0.0; M];
            o.task_state = [0.0; 6];
            o.task_error = [0.0; 6];
            o.planned_contact_forces = [0.0; 3 * N];
            o.solver_status = status::NON_FINITE_OUTPUT;
        }
    }
}

/// The clocked inputs of one control tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickInputs {
    pub q: [f64; M],
    pub n_g: [f64; 3],
    /// The contact sample of a `contacts_clock` tick at the same instant; `None` =
    /// use the latched sample.
    pub contacts: Option<([f64; 3 * N], [bool; N])>,
    /// The `reference` input (used when `hold_initial_pose` is false).
    pub reference: [f64; 6],
}

/// A computed, not yet committed control tick.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pending {
    /// The tick's time [s].
    pub time: f64,
    /// Its inputs: q, n_g, p_fc, contact_valid, reference.
    pub record: [f64; REC],
    /// Its outputs.
    pub out: Outputs,
    /// The law state after the tick (becomes the committed state).
    pub law: ControllerState,
}

/// The controller FMU's model state (the [`fmi_layer::FmuModel::State`]): plain data, constant
/// size, no history (see the crate docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerFmuState {
    /// The parameters the controller was built from (`None` before
    /// `fmi3ExitInitializationMode`).
    pub raw: Option<RawParams>,
    /// The committed law state (`Some` iff `raw` is).
    pub law: Option<ControllerState>,
    pub latched_p_fc: [f64; 3 * N],
    pub latched_valid: [bool; N],
    /// Time of the latched contact sample [s].
    pub latch_time: Option<f64>,
    /// The committed outputs.
    pub held: Outputs,
    pub tick_count: u64,
    /// Boxed, so that computing and committing a tick move a pointer, not the
    /// tick (the serialised state is that of the tick itself).
    pub pending: Option<Box<Pending>>,
    /// Status of the current logged episode (SOLVED when none).
    pub episode: i32,
    pub episode_start: u64,
    /// The CAN bus terminal's committed state (`Some` iff configured with
    /// `coupling = bus`).
    pub bus: Option<crate::bus::BusState>,
    /// A processed `CAN.Rx_Data` value of the current Event Mode.
    pub bus_pending: Option<BusPending>,
    /// `CAN.Rx_Data` values received with `coupling = arrays` (ignored).
    pub arrays_rx_ignored: u64,
}

impl Default for ControllerFmuState {
    fn default() -> Self {
        ControllerFmuState {
            raw: None,
            law: None,
            latched_p_fc: [0.0; 3 * N],
            latched_valid: [false; N],
            latch_time: None,
            held: Outputs::default(),
            tick_count: 0,
            pending: None,
            episode: status::SOLVED,
            episode_start: 0,
            bus: None,
            bus_pending: None,
            arrays_rx_ignored: 0,
        }
    }
}

impl ControllerFmuState {
    /// The content checks of [`crate::BlindGraspController::restore`] (no side
    /// effect): the parameters as `fmi3ExitInitializationMode` would check them,
    /// the law states against the law, outputs finite with a known status,
    /// counters in order, finite times. The error names the field.
    pub(crate) fn check(&self) -> Result<(), ModelError> {
        let bad =
            |field: &str, why: String| Err(ModelError::new(format!("FMU state: `{field}` {why}")));
        match &self.raw {
            Some(raw) => {
                raw.to_setup()?;
                let law_bad = |e: ParamError| ModelError::new(format!("FMU state: {e}"));
                let Some(law) = &self.law else {
                    return Err(ModelError::new(
                        "FMU state: parameters without a controller state",
                    ));
                };
                law.validate(M).map_err(law_bad)?;
                if let Some(p) = &self.pending {
                    p.law.validate(M).map_err(law_bad)?;
                }
            }
            None => {
                if self.law.is_some() || self.pending.is_some() {
                    return Err(ModelError::new(
                        "FMU state: a controller state without parameters",
                    ));
                }
            }
        }
        let check_out = |field: &str, o: &Outputs| -> Result<(), ModelError> {
            let finite = o
                .tau
                .iter()
                .chain(&o.task_state)
                .chain(&o.task_error)
                .chain(&o.planned_contact_forces)
                .all(|x| x.is_finite());
            if !finite {
                return bad(field, "holds a non-finite output".into());
            }
            if !status::CODES.iter().any(|(c, _)| *c == o.solver_status) {
                return bad(
                    field,
                    format!("has an unknown solver_status {}", o.solver_status),
                );
            }
            let age = o.contact_sample_age;
            if !(age.is_finite() && age >= -1.0) {
                return bad(
                    field,
                    format!("has a contact_sample_age {age} (finite, >= -1)"),
                );
            }
            Ok(())
        };
        check_out("held", &self.held)?;
        if let Some(p) = &self.pending {
            check_out("pending.out", &p.out)?;
            if !p.time.is_finite() {
                return bad("pending.time", format!("= {} is not finite", p.time));
            }
        }
        if !status::CODES.iter().any(|(c, _)| *c == self.episode) {
            return bad(
                "episode",
                format!("= {} is not a solver_status code", self.episode),
            );
        }
        if self.episode_start > self.tick_count {
            return bad(
                "episode_start",
                format!(
                    "= {} is after tick_count {}",
                    self.episode_start, self.tick_count
                ),
            );
        }
        if let Some(t) = self.latch_time
            && !t.is_finite()
        {
            return bad("latch_time", format!("= {t} is not finite"));
        }
        let bus_mode = self.raw.as_ref().is_some_and(|r| r.bus.is_bus());
        if self.bus.is_some() != bus_mode || (self.bus_pending.is_some() && self.bus.is_none()) {
            return bad(
                "bus",
                "does not match the `coupling` parameter of the state".into(),
            );
        }
        if self.raw.is_none() && self.tick_count != 0 {
            return bad(
                "tick_count",
                format!("= {} before the controller was configured", self.tick_count),
            );
        }
        Ok(())
    }
}

/// A processed `CAN.Rx_Data` value not yet committed (`fmi3UpdateDiscreteStates`
/// commits it): the terminal's next state, the contacts its tick latches and
/// the bytes of `CAN.Tx_Data`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusPending {
    pub state: crate::bus::BusState,
    /// A fresh tactile sample (p_fc in m, valid flags) to latch.
    pub contacts: Option<([f64; 3 * N], [bool; N])>,
    /// `CAN.Tx_Data`.
    pub tx: Vec<u8>,
    /// The first problem worth a log line (logged at the commit).
    #[serde(skip)]
    pub note: Option<crate::bus::BusNote>,
}
