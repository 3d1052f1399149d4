//! The controller model behind the FMU, [`BlindGraspController`]: the law built
//! from the parameters, the tick logic (a pending tick computed from the
//! committed state, committed once per tick, contacts latched) and its
//! [`FmuModel`] implementation, which reads the inputs from and writes the
//! outputs to the variables.

use blind_grasp::{Controller, ControllerState, InputError, TickOutput};
use fmi_layer::{
    Context, DiscreteStatesUpdate, FmuDescription, FmuModel, InstantiateContext, ModelError,
    StepResult, Values,
};
use hand_model::HandSensors;
use nalgebra::{DVector, Vector3, Vector6};

use allegro_can::joint_map::HAND_JOINTS;
use allegro_can::session::StopReason;

use crate::bus::{self, BusCounters, BusNote, BusSetup, BusState, Received};
use crate::params::{M, N, RawParams, arr, param_error};
use crate::state::{
    BusPending, ControllerFmuState, Outputs, Pending, R_NG, R_PFC, R_Q, R_REF, R_VALID, REC,
    TickInputs,
};
use crate::{docs, status, table, vr};

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// One tick of the law on a record, advancing the law state `st`.
fn apply<'a>(
    ctl: &'a mut Controller,
    st: &mut ControllerState,
    sensors: &mut HandSensors,
    hold_initial_pose: bool,
    rec: &[f64],
) -> &'a TickOutput {
    sensors.q.as_mut_slice().copy_from_slice(&rec[R_Q..R_Q + M]);
    sensors.n_g_P = Vector3::new(rec[R_NG], rec[R_NG + 1], rec[R_NG + 2]);
    for i in 0..N {
        let k = R_PFC + 3 * i;
        sensors.p_fc_F[i] = Vector3::new(rec[k], rec[k + 1], rec[k + 2]);
        sensors.contact_valid[i] = rec[R_VALID + i] != 0.0;
    }
    if !hold_initial_pose {
        let r = Vector6::from_column_slice(&rec[R_REF..R_REF + 6]);
        if st.set_reference(r).is_err() {
            return ctl.reject_with(st, InputError::NonFinite("reference"));
        }
    }
    ctl.tick_with(st, sensors)
}

/// What the adapter wants logged after a commit.
#[derive(Debug, Clone, PartialEq)]
pub enum Note {
    /// A bad-status episode starts (a warning).
    Warning(String),
    /// The status is back to solved (an event message).
    Event(String),
}

/// The controller model behind the FMU. Its methods without `Context` are the
/// adapter's logic, usable without the FMI layer (tests).
pub struct BlindGraspController {
    st: ControllerFmuState,
    /// The law built from `st.raw` (constant) with its scratch.
    ctl: Option<Controller>,
    sensors: HandSensors,
    /// A pending-tick buffer kept across ticks (no allocation per tick).
    spare: Option<Box<Pending>>,
    /// The CAN bus terminal's set-up (`coupling = bus`), built from `st.raw`.
    bus: Option<BusSetup>,
    /// A pending bus buffer kept across ticks.
    bus_spare: Option<BusPending>,
    /// What [`Self::write_outputs`] last wrote into the values, if they still
    /// hold it: the `tick_count` written and whether `tau` was. Cleared
    /// whenever the outputs it stands for may change (a new pending tick, a
    /// restored or new configuration), so that each output is written once.
    written: Option<(u64, bool)>,
    /// `coupling = arrays`: the `bus_counters.rx_values` last written with the
    /// (otherwise constant) bus outputs, if the values still hold them.
    bus_written: Option<u64>,
}

impl std::fmt::Debug for BlindGraspController {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BlindGraspController")
            .field("tick_count", &self.st.tick_count)
            .field("held", &self.st.held)
            .finish_non_exhaustive()
    }
}

impl Default for BlindGraspController {
    fn default() -> Self {
        Self::new()
    }
}

impl BlindGraspController {
    /// A model before `fmi3ExitInitializationMode` (no controller yet).
    pub fn new() -> Self {
        BlindGraspController {
            st: ControllerFmuState::default(),
            ctl: None,
            sensors: HandSensors {
                q: DVector::zeros(M),
                qd: DVector::zeros(M),
                p_fc_F: vec![Vector3::zeros(); N],
                contact_valid: vec![false; N],
                n_g_P: Vector3::zeros(),
            },
            spare: None,
            bus: None,
            bus_spare: None,
            written: None,
            bus_written: None,
        }
    }

    /// Validates the parameters and builds the controller
    /// (`fmi3ExitInitializationMode`); errors name the parameter.
    pub fn configure(&mut self, raw: &RawParams) -> Result<(), ModelError> {
        self.configure_at(raw, 0.0)
    }

    /// [`BlindGraspController::configure`] at FMU time `t0` (the bus
    /// terminal's watchdog counts from it).
    pub fn configure_at(&mut self, raw: &RawParams, t0: f64) -> Result<(), ModelError> {
        let (params, hand) = raw.to_setup()?;
        let bus = raw.bus.setup(raw.sample_period, M, N)?;
        let ctl = Controller::new(hand, params).map_err(param_error)?;
        self.st.law = Some(ctl.initial_state());
        self.st.raw = Some(raw.clone());
        self.st.pending = None;
        self.st.bus = bus.as_ref().map(|b| BusState::new(b, t0));
        self.st.bus_pending = None;
        self.bus = bus;
        self.ctl = Some(ctl);
        self.written = None;
        self.bus_written = None;
        Ok(())
    }

    /// The bus terminal's committed state (`coupling = bus`).
    pub fn bus_state(&self) -> Option<&BusState> {
        self.st.bus.as_ref()
    }

    /// The committed (held) outputs.
    pub fn held(&self) -> &Outputs {
        &self.st.held
    }

    /// Committed control ticks.
    pub fn tick_count(&self) -> u64 {
        self.st.tick_count
    }

    /// The model state (what the FMU state holds besides the variables).
    pub fn state(&self) -> &ControllerFmuState {
        &self.st
    }

    /// Restores a model state: checks everything it says first (the parameters
    /// as `fmi3ExitInitializationMode` would, the law states against the law,
    /// outputs finite with a known status, counters in order, finite times),
    /// then rebuilds the controller if the state's parameters differ from the
    /// current ones. A refused state changes nothing; the error names the field.
    pub fn restore(&mut self, s: &ControllerFmuState) -> Result<(), ModelError> {
        s.check()?;
        self.written = None;
        self.bus_written = None;
        match &s.raw {
            Some(raw) => {
                if self.ctl.is_none() || self.st.raw.as_ref() != Some(raw) {
                    let (params, hand) = raw.to_setup()?;
                    let bus = raw.bus.setup(raw.sample_period, M, N)?;
                    let ctl = Controller::new(hand, params).map_err(param_error)?;
                    self.ctl = Some(ctl);
                    self.bus = bus;
                }
            }
            None => {
                self.ctl = None;
                self.bus = None;
            }
        }
        self.st.clone_from(s);
        Ok(())
    }

    /// The pending (computed, not yet committed) tick's outputs.
    pub fn pending(&self) -> Option<&Outputs> {
        self.st.pending.as_ref().map(|p| &p.out)
    }

    fn record_of(&self, inp: &TickInputs, rec: &mut [f64; REC]) {
        rec[R_Q..R_Q + M].copy_from_slice(&inp.q);
        rec[R_NG..R_NG + 3].copy_from_slice(&inp.n_g);
        let (p, valid) = inp
            .contacts
            .unwrap_or((self.st.latched_p_fc, self.st.latched_valid));
        rec[R_PFC..R_PFC + 3 * N].copy_from_slice(&p);
        for i in 0..N {
            rec[R_VALID + i] = if valid[i] { 1.0 } else { 0.0 };
        }
        rec[R_REF..R_REF + 6].copy_from_slice(&inp.reference);
    }

    /// Computes the control tick at `time` into the pending output (once per tick;
    /// again, from the committed state, if the inputs differ from the pending
    /// tick's). Never changes the committed state.
    pub fn control_tick(&mut self, time: f64, inp: &TickInputs) -> Result<&Outputs, ModelError> {
        if self.ctl.is_none() {
            return Err(ModelError::new(
                "control tick before fmi3ExitInitializationMode",
            ));
        }
        let mut rec = [0.0; REC];
        self.record_of(inp, &mut rec);
        let age = if inp.contacts.is_some() {
            0.0
        } else {
            self.st.latch_time.map_or(-1.0, |t| time - t)
        };
        match &self.st.pending {
            Some(p) if p.time.to_bits() == time.to_bits() && same_bits(&p.record, &rec) => {}
            Some(p) => {
                if p.time.to_bits() == time.to_bits() {
                    // inputs changed within the tick: recompute from the committed state
                    self.spare = self.st.pending.take();
                } else {
                    // a pending tick of an earlier instant was never committed
                    return Err(ModelError::new(format!(
                        "the control tick at t = {} was not committed before the tick at t = {time}",
                        p.time
                    )));
                }
                self.compute(time, &rec, age)?;
            }
            None => self.compute(time, &rec, age)?,
        }
        match &self.st.pending {
            Some(p) => Ok(&p.out),
            None => Err(ModelError::new("no pending tick")),
        }
    }

    fn compute(&mut self, time: f64, rec: &[f64; REC], age: f64) -> Result<(), ModelError> {
        let hold = self.st.raw.as_ref().is_none_or(|r| r.hold_initial_pose);
        let (Some(ctl), Some(committed)) = (self.ctl.as_mut(), self.st.law.as_ref()) else {
            return Err(ModelError::new("the controller is not configured"));
        };
        // the tick is computed in the spare buffer, in place
        let mut p = match self.spare.take() {
            Some(mut p) => {
                p.law.clone_from(committed);
                p
            }
            None => Box::new(Pending {
                time,
                record: *rec,
                out: Outputs::default(),
                law: committed.clone(),
            }),
        };
        p.time = time;
        p.record = *rec;
        self.written = None;
        let Pending { law, out, .. } = &mut *p;
        let tick = apply(ctl, law, &mut self.sensors, hold, rec);
        out.set_of(tick, age, &self.st.held);
        self.st.pending = Some(p);
        Ok(())
    }

    /// Commits the pending tick (if any) and latches a contact sample (if given):
    /// `fmi3UpdateDiscreteStates`. Returns what to log (once per episode).
    pub fn commit(
        &mut self,
        time: f64,
        contacts: Option<([f64; 3 * N], [bool; N])>,
    ) -> Option<Note> {
        let mut note = None;
        if let Some(mut p) = self.st.pending.take() {
            if let Some(law) = self.st.law.as_mut() {
                // the spare's law is overwritten by the next compute (clone_from)
                std::mem::swap(law, &mut p.law);
            }
            self.st.held = p.out;
            let k = self.st.tick_count;
            self.st.tick_count += 1;
            let code = p.out.solver_status;
            if code != status::SOLVED && code != self.st.episode {
                note = Some(Note::Warning(format!(
                    "tick {k} at t = {}: solver_status {code} ({}); tau = {}; not logged again until the status changes",
                    p.time,
                    status::text(code),
                    if status::is_law_output(code) {
                        "the law's (fallback) output"
                    } else {
                        "the safe output (last law torque, clamped; zero before the first; gravity compensation after 0.1 s)"
                    }
                )));
                self.st.episode = code;
                self.st.episode_start = k;
            } else if code == status::SOLVED && self.st.episode != status::SOLVED {
                note = Some(Note::Event(format!(
                    "tick {k} at t = {}: solved again after {} ticks with solver_status {}",
                    p.time,
                    k - self.st.episode_start,
                    self.st.episode
                )));
                self.st.episode = status::SOLVED;
            }
            self.spare = Some(p);
        }
        if let Some((p, v)) = contacts {
            self.st.latched_p_fc = p;
            self.st.latched_valid = v;
            self.st.latch_time = Some(time);
        }
        note
    }

    /// Writes the outputs: the pending tick's (`tau` too) while `joints_clock`
    /// ticks, else the held ones. Skipped if the values already hold them: a
    /// pending tick written with `tick_count + 1` and then committed is the held
    /// output with the new `tick_count` (the same values).
    fn write_outputs(&mut self, v: &mut Values, joints_active: bool) -> Result<(), ModelError> {
        let (o, count) = match (&self.st.pending, joints_active) {
            (Some(p), true) => (&p.out, self.st.tick_count + 1),
            _ => (&self.st.held, self.st.tick_count),
        };
        if let Some((c, tau)) = self.written
            && c == count
            && (tau || !joints_active)
        {
            return Ok(());
        }
        self.written = None;
        if joints_active {
            v.set_f64s(vr::TAU, &o.tau)?;
        }
        v.set_f64s(vr::TAU_HOLD, &o.tau)?;
        v.set_f64s(vr::TASK_STATE, &o.task_state)?;
        v.set_f64s(vr::TASK_ERROR, &o.task_error)?;
        v.set_f64s(vr::PLANNED_CONTACT_FORCES, &o.planned_contact_forces)?;
        v.set_i32s(vr::SOLVER_STATUS, &[o.solver_status])?;
        v.set_u64s(vr::TICK_COUNT, &[count])?;
        v.set_f64s(vr::CONTACT_SAMPLE_AGE, &[o.contact_sample_age])?;
        self.written = Some((count, joints_active));
        Ok(())
    }

    /// `coupling = bus`, `CAN.Rx_Clock` active: processes `CAN.Rx_Data` into a
    /// pending terminal state (from the committed one, so that an evaluation
    /// repeated in the same Event Mode gives the same answer), runs the control
    /// tick a complete position set asks for, writes `CAN.Tx_Data` and ticks
    /// `CAN.Tx_Clock` when there is something to send.
    fn bus_evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let Some(setup) = self.bus.take() else {
            return Err(ModelError::new("the CAN bus terminal is not configured"));
        };
        let r = self.bus_evaluate_with(&setup, cx);
        self.bus = Some(setup);
        r
    }

    fn bus_evaluate_with(
        &mut self,
        setup: &BusSetup,
        cx: &mut Context<'_>,
    ) -> Result<(), ModelError> {
        let Some(committed) = self.st.bus.as_ref() else {
            return Err(ModelError::new("the CAN bus terminal has no state"));
        };
        let mut p = match self.bus_spare.take() {
            Some(mut p) => {
                p.state.clone_from(committed);
                p.contacts = None;
                p.tx.clear();
                p.note = None;
                p
            }
            None => BusPending {
                state: committed.clone(),
                contacts: None,
                tx: Vec::new(),
                note: None,
            },
        };
        let time = cx.time;
        let received = p
            .state
            .receive(cx.values.binary(vr::RX_DATA, 0)?, time, &mut p.note);
        match received {
            Received::Nothing => {}
            Received::Fault(r) => p.state.stop_with(setup, r, &mut p.tx)?,
            Received::Cycle(c) => {
                let mut q = [0.0; M];
                let (mut pf, mut valid) = (self.st.latched_p_fc, self.st.latched_valid);
                let fresh = p.state.memory.inputs(
                    &setup.map,
                    setup.period_s,
                    &c,
                    &mut q,
                    &mut pf,
                    &mut valid,
                );
                let inp = TickInputs {
                    q,
                    n_g: setup.n_g,
                    contacts: fresh.then_some((pf, valid)),
                    reference: arr(cx.values.f64s(vr::REFERENCE)?)?,
                };
                let tau = self.control_tick(time, &inp)?.tau;
                let mut tau16 = [0.0; HAND_JOINTS];
                match p.state.memory.duty(&setup.map, &tau, &c, &mut tau16) {
                    Ok(cmd) => p.state.answer(setup, &cmd, &mut p.tx)?,
                    Err(e) => {
                        p.note.get_or_insert_with(|| {
                            BusNote(format!("the torques of the tick at t = {time}: {e}"))
                        });
                        p.state
                            .stop_with(setup, StopReason::ControllerFailure, &mut p.tx)?;
                    }
                }
                p.contacts = inp.contacts;
            }
        }
        cx.values.set_binary(vr::TX_DATA, 0, &p.tx)?;
        cx.values.set_output_clock(vr::TX_CLOCK, !p.tx.is_empty())?;
        if let Some(old) = self.st.bus_pending.replace(p) {
            self.bus_spare = Some(old);
        }
        Ok(())
    }

    /// Commits the pending bus state (`fmi3UpdateDiscreteStates`), logging what
    /// it noted.
    fn bus_commit(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        if let Some(mut p) = self.st.bus_pending.take() {
            if let Some(n) = p.note.take() {
                cx.warn(&n.0);
            }
            if let Some(b) = self.st.bus.as_mut() {
                if let (Some(r), None) = (&p.state.stop, &b.stop) {
                    cx.warn(&format!(
                        "CAN bus terminal: safe stop sent at t = {}: {r}",
                        cx.time
                    ));
                }
                std::mem::swap(b, &mut p.state);
            }
            self.bus_spare = Some(p);
        }
        if self.bus.is_some() {
            cx.values.set_binary(vr::TX_DATA, 0, &[])?;
        }
        Ok(())
    }

    fn write_bus_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let st = self
            .st
            .bus_pending
            .as_ref()
            .map(|p| &p.state)
            .or(self.st.bus.as_ref());
        match st {
            Some(b) => {
                self.bus_written = None;
                v.set_i32s(vr::BUS_DUTY, &b.duty16())?;
                v.set_u64s(vr::BUS_COUNTERS, &b.counters.to_array())?;
                v.set_i32s(vr::BUS_STATE, &[b.state_code()])?;
                v.set_i32s(vr::BUS_STOP_REASON, &[bus::stop_code(b.stop.as_ref())])?;
            }
            None if self.bus_written == Some(self.st.arrays_rx_ignored) => {}
            None => {
                self.bus_written = None;
                let c = BusCounters {
                    rx_values: self.st.arrays_rx_ignored,
                    ..BusCounters::default()
                };
                v.set_i32s(vr::BUS_DUTY, &[0; HAND_JOINTS])?;
                v.set_u64s(vr::BUS_COUNTERS, &c.to_array())?;
                v.set_i32s(vr::BUS_STATE, &[bus::state_code::INACTIVE])?;
                v.set_i32s(vr::BUS_STOP_REASON, &[0])?;
                self.bus_written = Some(self.st.arrays_rx_ignored);
            }
        }
        Ok(())
    }

    fn contacts_of(v: &Values) -> Result<([f64; 3 * N], [bool; N]), ModelError> {
        let p = arr(v.f64s(vr::P_FC)?)?;
        let b = v.bools(vr::CONTACT_VALID)?;
        let valid: [bool; N] = b
            .try_into()
            .map_err(|_| ModelError::new("contact_valid: wrong size"))?;
        Ok((p, valid))
    }

    fn note(cx: &Context<'_>, n: Option<Note>) {
        match n {
            Some(Note::Warning(m)) => cx.warn(&m),
            Some(Note::Event(m)) => cx.log_event(&m),
            None => {}
        }
    }
}

impl FmuModel for BlindGraspController {
    fn description() -> FmuDescription {
        table::description()
    }

    fn instantiate(_cx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(BlindGraspController::new())
    }

    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let joints = cx.values.clock_active(vr::JOINTS_CLOCK)? && self.ctl.is_some();
        if self.bus.is_some() {
            if joints || cx.values.clock_active(vr::CONTACTS_CLOCK)? {
                return Err(ModelError::new(
                    "joints_clock or contacts_clock ticked with coupling = bus: the ticks come from \
                     the CAN bus terminal (CAN.Rx_Clock, CAN.Rx_Data); set coupling = arrays to \
                     drive the controller through the arrays",
                ));
            }
            if cx.values.clock_active(vr::RX_CLOCK)? {
                self.bus_evaluate(cx)?;
            }
        }
        if joints {
            let v = &*cx.values;
            let contacts = if v.clock_active(vr::CONTACTS_CLOCK)? {
                Some(Self::contacts_of(v)?)
            } else {
                None
            };
            let inp = TickInputs {
                q: arr(v.f64s(vr::Q)?)?,
                n_g: arr(v.f64s(vr::N_G)?)?,
                contacts,
                reference: arr(v.f64s(vr::REFERENCE)?)?,
            };
            self.control_tick(cx.time, &inp)?;
        }
        self.write_bus_outputs(cx.values)?;
        self.write_outputs(cx.values, joints)
    }

    fn update_discrete_states(
        &mut self,
        cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        let joints = cx.values.clock_active(vr::JOINTS_CLOCK)? && self.ctl.is_some();
        if joints && self.st.pending.is_none() {
            // computes the tick if no evaluation did: the layer evaluates the
            // outputs before this call whenever an input or clock changed
            // (`Core::update_discrete_states`), so a pending tick is that of
            // the current inputs, and evaluating again would only compare them
            self.evaluate(cx)?;
        }
        let rx = cx.values.clock_active(vr::RX_CLOCK)?;
        let contacts = if self.bus.is_some() {
            if rx {
                // processes the value if no evaluation did (the same answer otherwise)
                self.bus_evaluate(cx)?;
            }
            self.st.bus_pending.as_ref().and_then(|p| p.contacts)
        } else {
            if rx {
                self.st.arrays_rx_ignored += 1;
                if self.st.arrays_rx_ignored == 1 {
                    cx.warn("CAN.Rx_Clock ticked with coupling = arrays: CAN.Rx_Data is ignored (counted in bus_counters); set coupling = bus to use the CAN terminal");
                }
            }
            if cx.values.clock_active(vr::CONTACTS_CLOCK)? {
                Some(Self::contacts_of(cx.values)?)
            } else {
                None
            }
        };
        let note = self.commit(cx.time, contacts);
        Self::note(cx, note);
        self.bus_commit(cx)?;
        self.write_bus_outputs(cx.values)?;
        self.write_outputs(cx.values, false)?;
        Ok(DiscreteStatesUpdate::default())
    }

    fn exit_initialization_mode(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let raw = RawParams::from_values(cx.values)?;
        self.configure_at(&raw, cx.time)?;
        cx.log_event(&format!(
            "controller configured: law {}, T_s = {} s, length scale {}, mass scale {}",
            raw.law, raw.sample_period, raw.length_scale, raw.mass_scale
        ));
        if let Some(b) = &self.bus {
            cx.log_event(&format!(
                "coupling = bus: the CAN terminal answers position sets of device {} (tactile {}), period {} ms, safe stop after {} periods without one",
                b.codec.device.get(),
                b.codec.tactile_device.get(),
                b.period_ms,
                b.watchdog_periods
            ));
        }
        self.write_bus_outputs(cx.values)?;
        self.write_outputs(cx.values, false)
    }

    fn do_step(&mut self, cx: &mut Context<'_>, step_size: f64) -> Result<StepResult, ModelError> {
        if self.st.pending.is_some() || self.st.bus_pending.is_some() {
            cx.warn("fmi3UpdateDiscreteStates was not called after the control tick: committed at fmi3DoStep");
            let contacts = self.st.bus_pending.as_ref().and_then(|p| p.contacts);
            let note = self.commit(cx.time, contacts);
            Self::note(cx, note);
            self.bus_commit(cx)?;
            self.write_outputs(cx.values, false)?;
        }
        // the bus terminal's watchdog on the FMU's time: the safe stop goes out
        // at the end of this step (a triggered CAN.Tx_Clock, eventHandlingNeeded)
        let end = cx.time + step_size;
        if let (Some(setup), Some(b)) = (self.bus.as_ref(), self.st.bus.as_mut())
            && let Some(r) = b.check_watchdog(end)
        {
            let mut tx = Vec::new();
            b.stop_with(setup, r, &mut tx)?;
            cx.values.set_binary(vr::TX_DATA, 0, &tx)?;
            cx.activate_output_clock(vr::TX_CLOCK)?;
            cx.warn(&format!(
                "CAN bus terminal: safe stop sent at t = {end}: {r}"
            ));
            self.write_bus_outputs(cx.values)?;
            return Ok(StepResult {
                event_handling_needed: true,
                ..StepResult::default()
            });
        }
        Ok(StepResult::default())
    }

    type State = ControllerFmuState;

    fn get_state(&self) -> ControllerFmuState {
        self.st.clone()
    }

    fn set_state(&mut self, state: &ControllerFmuState) -> Result<(), ModelError> {
        self.restore(state)
    }

    fn documentation_html() -> Option<String> {
        Some(docs::page(<Self as fmi_layer::Exported>::info()))
    }
}
