//! The instance's modes (initialization, event, step), its clocks, the spec's
//! clock-tick call sequence ([`Fmu3Cs::clock_tick`]) and the step
//! ([`Fmu3Cs::do_step`], [`StepResult`]).

use fmi::EventFlags;
use fmi::fmi3::{CoSimulation, Common, GetSet};
use grasp_master::{Result, RunnerError};

use super::{Fmu3Cs, Var, VarType};

/// What `fmi3DoStep` reported.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepResult {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Fmu3Cs {
    /// `fmi3SetClock` with every clock in `clocks` active (Event Mode only).
    pub fn activate_clocks(&mut self, clocks: &[Var]) -> Result<()> {
        let mut vrs = [0u32; 8];
        let n = clocks.len();
        if n > vrs.len() {
            return Err(RunnerError::Protocol {
                fmu: self.label.clone(),
                what: format!(
                    "at most {} clocks per fmi3SetClock call, got {n}",
                    vrs.len()
                ),
            });
        }
        for (slot, c) in vrs.iter_mut().zip(clocks) {
            self.check(*c, VarType::Clock, 1)?;
            *slot = c.vr;
        }
        let on = [true; 8];
        let r = self.inst.set_clock(&vrs[..n], &on[..n]);
        self.st("fmi3SetClock", clocks.first().copied(), r)
    }

    /// `fmi3GetClock` of one clock.
    pub fn get_clock(&mut self, clock: Var) -> Result<bool> {
        self.check(clock, VarType::Clock, 1)?;
        let mut v = [false];
        let r = self.inst.get_clock(&[clock.vr], &mut v);
        self.st("fmi3GetClock", Some(clock), r)?;
        Ok(v[0])
    }

    // ---- modes -------------------------------------------------------------

    pub fn enter_initialization_mode(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        let r = Common::enter_initialization_mode(&mut self.inst, None, start_time, stop_time);
        self.st("fmi3EnterInitializationMode", None, r)
    }

    /// `fmi3ExitInitializationMode`: a CS FMU with `eventModeUsed` is then in
    /// Event Mode, otherwise in Step Mode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let r = Common::exit_initialization_mode(&mut self.inst);
        self.st("fmi3ExitInitializationMode", None, r)
    }

    pub fn enter_event_mode(&mut self) -> Result<()> {
        let r = Common::enter_event_mode(&mut self.inst);
        self.st("fmi3EnterEventMode", None, r)
    }

    /// One `fmi3UpdateDiscreteStates`.
    pub fn update_discrete_states(&mut self) -> Result<EventFlags> {
        let mut flags = EventFlags::default();
        let r = Common::update_discrete_states(&mut self.inst, &mut flags);
        self.st("fmi3UpdateDiscreteStates", None, r)?;
        Ok(flags)
    }

    /// `fmi3UpdateDiscreteStates` until `discreteStatesNeedUpdate` is false (at
    /// most `max_iterations` calls). Returns the last flags (the caller checks
    /// `terminate_simulation`).
    pub fn update_discrete_states_until_settled(
        &mut self,
        max_iterations: usize,
    ) -> Result<EventFlags> {
        for _ in 0..max_iterations {
            let flags = self.update_discrete_states()?;
            if !flags.discrete_states_need_update || flags.terminate_simulation {
                return Ok(flags);
            }
        }
        Err(RunnerError::Protocol {
            fmu: self.label.clone(),
            what: format!(
                "event iteration did not settle in {max_iterations} fmi3UpdateDiscreteStates calls"
            ),
        })
    }

    /// The spec's call sequence at a clock tick (FMI 3.0 standard, section 4.2, "Co-Simulation with clocks"):
    /// `fmi3EnterEventMode` (skipped when `in_event_mode`, i.e. at t0 right after
    /// `fmi3ExitInitializationMode`), `fmi3SetClock` for `clocks`, then `io` (set the
    /// clocked inputs, get the clocked outputs while the clocks are active), then
    /// `fmi3UpdateDiscreteStates` until `discreteStatesNeedUpdate` is false, then
    /// `fmi3EnterStepMode`. Returns the last event flags.
    pub fn clock_tick<F>(
        &mut self,
        in_event_mode: bool,
        clocks: &[Var],
        io: F,
    ) -> Result<EventFlags>
    where
        F: FnOnce(&mut Self) -> Result<()>,
    {
        if !in_event_mode {
            self.enter_event_mode()?;
        }
        if !clocks.is_empty() {
            self.activate_clocks(clocks)?;
        }
        io(self)?;
        let flags = self.update_discrete_states_until_settled(Self::MAX_EVENT_ITERATIONS)?;
        self.enter_step_mode()?;
        Ok(flags)
    }

    /// Bound on `fmi3UpdateDiscreteStates` calls per event.
    pub const MAX_EVENT_ITERATIONS: usize = 100;

    pub fn enter_step_mode(&mut self) -> Result<()> {
        let r = CoSimulation::enter_step_mode(&mut self.inst);
        self.st("fmi3EnterStepMode", None, r)
    }

    /// `fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepResult> {
        let mut s = StepResult::default();
        let r = CoSimulation::do_step(
            &mut self.inst,
            t,
            h,
            true,
            &mut s.event_handling_needed,
            &mut s.terminate_simulation,
            &mut s.early_return,
            &mut s.last_successful_time,
        );
        self.st("fmi3DoStep", None, r)?;
        Ok(s)
    }

    pub fn terminate(&mut self) -> Result<()> {
        let r = Common::terminate(&mut self.inst);
        self.st("fmi3Terminate", None, r)
    }

    pub fn reset(&mut self) -> Result<()> {
        let r = Common::reset(&mut self.inst);
        self.st("fmi3Reset", None, r)
    }
}
