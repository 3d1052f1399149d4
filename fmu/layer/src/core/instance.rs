//! [`Core`]: one instance's time, values, clocks and model, without a mode.

use std::ffi::CString;
use std::path::PathBuf;

use model_description::IntervalVariability;

use crate::core::clock::{ClockRuntime, MAX_ROUNDING_FRACTION, resolvable, time_tolerance};
use crate::core::snapshot::Snapshot;
use crate::core::table::{ClockSpec, ModelInfo, VarType, Variable};
use crate::core::values::{Slot, Values};
use crate::error::{Effect, LayerError, ModelError, Res};
use crate::logger::Logger;
use crate::model::{Context, DiscreteStatesUpdate, Exported, InstantiateContext, StepResult};

/// The version-neutral part of an FMU instance: time, variable values, clocks,
/// the model and its state. Every method is a plain operation on these; which
/// calls are allowed when is the front end's business.
pub struct Core<M: Exported> {
    pub(crate) info: &'static ModelInfo,
    pub(crate) logger: Logger,
    pub(crate) instance_name: CString,
    pub(crate) resource_path: Option<PathBuf>,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) values: Values,
    /// Intervals and shifts set by the importer, indexed like the variables.
    pub(crate) clocks: Vec<ClockRuntime>,
    /// Outputs must be re-evaluated before the next get.
    pub(crate) dirty: bool,
    /// `None` only after a reset that could not re-create the model (fatal).
    pub(crate) model: Option<M>,
    /// The communication point and size of the last discarded step: the same
    /// step (or a longer one) discarded again at that point ends the run
    /// (`terminateSimulation`); a shorter retry does not.
    pub(crate) last_discard: Option<(f64, f64)>,
}

impl<M: Exported> std::fmt::Debug for Core<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Core")
            .field("name", &self.instance_name)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}

impl<M: Exported> Core<M> {
    /// A core at time 0 with the start values and a freshly instantiated model.
    pub(crate) fn new(
        info: &'static ModelInfo,
        logger: Logger,
        instance_name: CString,
        resource_path: Option<PathBuf>,
        model: M,
        values: Values,
    ) -> Self {
        Core {
            info,
            logger,
            instance_name,
            resource_path,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values,
            clocks: vec![ClockRuntime::default(); info.variables.len()],
            dirty: true,
            model: Some(model),
            last_discard: None,
        }
    }

    /// A core with a new model (spec 4.2.1 of FMI 3.0, 2.1.5 of FMI 2.0): the
    /// resources checked if the FMU needs them (`what` names the argument), the
    /// start values, the model's `instantiate`. The error says why.
    pub(crate) fn instantiate(
        info: &'static ModelInfo,
        logger: Logger,
        name: &str,
        resources: Option<PathBuf>,
        what: &str,
    ) -> Result<Self, String> {
        if info.description.needs_resources {
            match &resources {
                None => return Err(format!("{what} is NULL but the FMU needs its resources")),
                Some(p) if !p.is_dir() => {
                    return Err(format!("{what} {p:?} is not an existing directory"));
                }
                Some(_) => {}
            }
        }
        let values = Values::new(info);
        let cx = InstantiateContext {
            instance_name: name,
            resource_path: resources.as_deref(),
            values: &values,
        };
        let model =
            M::instantiate(&cx).map_err(|e| format!("the model could not be created: {e}"))?;
        let cname = CString::new(name.replace('\0', "")).unwrap_or_default();
        Ok(Core::new(info, logger, cname, resources, model, values))
    }

    /// The instance's current time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The error of `func` (logged where it is reported, [`LayerError::report`]).
    pub(crate) fn fail(&self, func: &str, msg: impl std::fmt::Display) -> LayerError {
        LayerError::error(func, msg)
    }

    /// The status of a result, its error logged.
    pub(crate) fn status(&self, r: Res) -> crate::abi::fmi3Status {
        match r {
            Ok(()) => crate::abi::fmi3OK,
            Err(e) => e.report(&self.logger),
        }
    }

    /// Runs model code; its error leaves the instance in the error state, a
    /// missing model in the fatal state.
    fn call_model<T>(
        &mut self,
        func: &str,
        f: impl FnOnce(&mut M, &mut Context<'_>) -> Result<T, ModelError>,
    ) -> Res<T> {
        let Some(model) = self.model.as_mut() else {
            return Err(LayerError::error(func, "no model (fatal state)").leaving(Effect::Fatal));
        };
        let mut cx = Context {
            values: &mut self.values,
            time: self.time,
            logger: &self.logger,
        };
        f(model, &mut cx).map_err(|e| {
            LayerError::error(func, format!("model error: {e}")).leaving(Effect::Error)
        })
    }

    /// Re-evaluates the outputs if an input changed since the last evaluation
    /// (the test inlined: most calls find them up to date).
    #[inline(always)]
    pub(crate) fn evaluate(&mut self, func: &str) -> Res {
        if self.dirty {
            return self.evaluate_now(func);
        }
        Ok(())
    }

    /// The evaluation of [`Core::evaluate`].
    #[inline(never)]
    fn evaluate_now(&mut self, func: &str) -> Res {
        self.call_model(func, |m, cx| m.evaluate(cx))?;
        self.dirty = false;
        Ok(())
    }

    /// The refusal of an unknown value reference.
    #[cold]
    pub(crate) fn unknown(&self, func: &str, vr: u32) -> LayerError {
        self.fail(func, format!("unknown value reference {vr}"))
    }

    /// Whether a clock of the clocked variable `v` is active.
    pub(crate) fn clocked_active(&self, v: &Variable) -> bool {
        v.clocks.iter().any(|c| {
            self.info
                .index_of(*c)
                .is_some_and(|i| matches!(self.values.slots[i], Slot::Clock { active: true, .. }))
        })
    }

    /// The index and specification of clock `vr`.
    #[inline(always)]
    pub(crate) fn clock_index(&self, func: &str, vr: u32) -> Res<(usize, &'static ClockSpec)> {
        let info: &'static ModelInfo = self.info;
        if let Some(i) = info.index_of(vr)
            && let VarType::Clock(c) = &info.variables[i].ty
        {
            return Ok((i, c));
        }
        Err(self.not_a_clock(func, vr))
    }

    /// The refusal of [`Core::clock_index`]: an unknown reference, or one of
    /// another type.
    #[cold]
    #[inline(never)]
    fn not_a_clock(&self, func: &str, vr: u32) -> LayerError {
        match self.info.variable(vr) {
            None => self.unknown(func, vr),
            Some(v) => self.fail(
                func,
                format!("value reference {vr} is {}, not a Clock", v.ty.name()),
            ),
        }
    }

    /// Checks the experiment's times (spec 2.3.2 of FMI 3.0, 4.2.1 of FMI 2.0).
    pub(crate) fn check_experiment(
        func: &str,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Res {
        if !start_time.is_finite() {
            return Err(LayerError::error(
                func,
                format!("startTime {start_time} is not finite"),
            ));
        }
        if let Some(t) = tolerance
            && !(t.is_finite() && t > 0.0)
        {
            return Err(LayerError::error(func, format!("tolerance {t} is not > 0")));
        }
        if let Some(t1) = stop_time
            && !(t1.is_finite() && t1 >= start_time)
        {
            return Err(LayerError::error(
                func,
                format!("stopTime {t1} is before startTime {start_time}"),
            ));
        }
        Ok(())
    }

    /// Starts the experiment at `start_time` (checked by [`Core::check_experiment`]).
    pub(crate) fn start(&mut self, start_time: f64, stop_time: Option<f64>) {
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.values.set_time(start_time);
        self.dirty = true;
    }

    /// The end of initialization: every periodic clock needs an interval that
    /// the times of the run resolve; the outputs are evaluated and the model's
    /// `exit_initialization_mode` runs.
    pub(crate) fn exit_initialization(&mut self, func: &str) -> Res {
        for &i in &self.info.clock_indices {
            if let VarType::Clock(spec) = &self.info.variables[i].ty
                && spec.is_periodic()
            {
                let interval = self.interval_of(func, i, spec)?;
                let t = self
                    .start_time
                    .abs()
                    .max(self.stop_time.map_or(0.0, f64::abs));
                if !resolvable(t, interval) {
                    return Err(self.fail(
                        func,
                        format!(
                            "startTime {} (stopTime {:?}): times of this magnitude are resolved to {:e} s, too coarse for the interval {interval} s of clock {:?} (|t| * {:e} must not exceed {MAX_ROUNDING_FRACTION} of the interval): start nearer to 0",
                            self.start_time,
                            self.stop_time,
                            f64::EPSILON * t,
                            self.info.variables[i].name,
                            f64::EPSILON
                        ),
                    ));
                }
            }
        }
        self.dirty = true;
        self.evaluate(func)?;
        self.call_model(func, |m, cx| m.exit_initialization_mode(cx))?;
        self.reset_ticks();
        self.dirty = true;
        Ok(())
    }

    /// A new super-dense instant: a clock counts as ticked in it only if it is
    /// active now.
    pub(crate) fn reset_ticks(&mut self) {
        for &i in &self.info.clock_indices {
            if let Slot::Clock { active, ticked } = &mut self.values.slots[i] {
                *ticked = *active;
            }
        }
    }

    /// Deactivates every clock.
    pub(crate) fn deactivate_clocks(&mut self) {
        for &i in &self.info.clock_indices {
            if let Slot::Clock { active, .. } = &mut self.values.slots[i] {
                *active = false;
            }
        }
        self.dirty = true;
    }

    /// Activates (or deactivates) the clock at index `i`, checked by the caller.
    pub(crate) fn set_clock_at(&mut self, i: usize, on: bool) {
        if let Slot::Clock { active, ticked } = &mut self.values.slots[i] {
            *active = on;
            *ticked |= on;
        }
        if on {
            let (name, time) = (&self.info.variables[i].name, self.time);
            self.logger
                .event_with(|| format!("clock {name:?} ticks at t = {time}"));
        }
        self.dirty = true;
    }

    /// Commits the clocked states of the active clocks (the model's
    /// `update_discrete_states` on up-to-date outputs), then deactivates all
    /// clocks.
    pub(crate) fn update_discrete_states(&mut self, func: &str) -> Res<DiscreteStatesUpdate> {
        self.evaluate(func)?;
        let r = self.call_model(func, |m, cx| m.update_discrete_states(cx))?;
        self.deactivate_clocks();
        Ok(r)
    }

    /// One tick of the input clocks `clocks` (value references of input clocks)
    /// at the current time: they are activated, the outputs evaluated from the
    /// current inputs, the tick committed and every clock deactivated. No
    /// allocation (the FMI 2.0 sampler runs it inside `fmi2DoStep`).
    pub(crate) fn tick(&mut self, func: &str, clocks: &[u32]) -> Res {
        self.reset_ticks();
        for &vr in clocks {
            let (i, _) = self.clock_index(func, vr)?;
            self.set_clock_at(i, true);
        }
        self.update_discrete_states(func).map(|_| ())
    }

    /// The current interval of a periodic clock (spec 2.2.8.3): the value set by
    /// `fmi3SetInterval*`, else `intervalDecimal`, else the interval parameter.
    pub(crate) fn interval_of(&self, func: &str, i: usize, spec: &ClockSpec) -> Res<f64> {
        let name = &self.info.variables[i].name;
        if !spec.is_periodic() {
            return Err(self.fail(
                func,
                format!(
                    "clock {name:?} is {:?}: it has no interval",
                    spec.interval_variability
                ),
            ));
        }
        let x = if let Some(x) = self.clocks[i].interval {
            x
        } else if let Some(x) = spec.interval_decimal {
            x
        } else if let Some(p) = spec.interval_parameter {
            self.values.f64(p).map_err(|e| self.fail(func, e))?
        } else {
            return Err(self.fail(func, format!("clock {name:?} has no interval")));
        };
        if !(x.is_finite() && x > 0.0) {
            return Err(self.fail(func, format!("clock {name:?}: interval {x} is not > 0")));
        }
        Ok(x)
    }

    /// The shift of a periodic clock.
    pub(crate) fn shift_of(&self, func: &str, i: usize, spec: &ClockSpec) -> Res<f64> {
        if !spec.is_periodic() {
            return Err(self.fail(
                func,
                format!(
                    "clock {:?} is triggered: it has no shift",
                    self.info.variables[i].name
                ),
            ));
        }
        Ok(self.clocks[i].shift.unwrap_or(spec.shift_decimal))
    }

    /// Checks that clock `i` has a settable (`fixed`) interval or shift
    /// (`what`), and the value `x` (`> 0`, or `>= 0` for a shift).
    pub(crate) fn check_clock_setting(&self, func: &str, i: usize, what: &str, x: f64) -> Res {
        let name = &self.info.variables[i].name;
        if let VarType::Clock(spec) = &self.info.variables[i].ty
            && spec.interval_variability != IntervalVariability::Fixed
        {
            return Err(self.fail(
                func,
                format!(
                    "the {what} of {:?} clock {name:?} cannot be set",
                    spec.interval_variability
                ),
            ));
        }
        let ok = if what == "shift" { x >= 0.0 } else { x > 0.0 };
        if !(x.is_finite() && ok) {
            let bound = if what == "shift" { ">= 0" } else { "> 0" };
            return Err(self.fail(func, format!("clock {name:?}: {what} {x} is not {bound}")));
        }
        Ok(())
    }

    /// The next tick of a periodic input clock strictly after `t`, if it lies
    /// before `t_end`: its name and time.
    pub(crate) fn tick_inside(&self, t: f64, t_end: f64) -> Option<(&'static str, f64)> {
        let info: &'static ModelInfo = self.info;
        for &i in &info.periodic_input_clocks {
            let v = &info.variables[i];
            let VarType::Clock(spec) = &v.ty else {
                continue;
            };
            let Some(period) = self.clocks[i]
                .interval
                .or(spec.interval_decimal)
                .or_else(|| {
                    spec.interval_parameter
                        .and_then(|p| self.values.f64(p).ok())
                })
            else {
                continue;
            };
            let t0 = self.start_time + self.clocks[i].shift.unwrap_or(spec.shift_decimal);
            let k = ((t - t0) / period + 1e-6).floor() + 1.0;
            let tick = t0 + k * period;
            let t_start = self.start_time;
            if tick < t_end - time_tolerance(t_start, t_end)
                && tick > t + time_tolerance(t_start, t)
            {
                return Some((&v.name, tick));
            }
        }
        None
    }

    /// Checks a communication step from `current` by `h`: finite, `h > 0`,
    /// `current` the instance's time, `h` above the time resolution there
    /// (`what_time` names the instance's time in the message).
    pub(crate) fn check_step(&self, func: &str, current: f64, h: f64, what_time: &str) -> Res {
        if !(current.is_finite() && h.is_finite() && h > 0.0) {
            return Err(self.fail(
                func,
                format!("currentCommunicationPoint {current} and communicationStepSize {h} must be finite, step > 0"),
            ));
        }
        if (current - self.time).abs() > time_tolerance(self.start_time, self.time) {
            return Err(self.fail(
                func,
                format!(
                    "currentCommunicationPoint {current} differs from {what_time} {}",
                    self.time
                ),
            ));
        }
        let resolution = time_tolerance(self.start_time, current + h);
        if h <= resolution {
            return Err(self.fail(
                func,
                format!(
                    "communicationStepSize {h} cannot be represented at t = {current}: it is below the time resolution {resolution:e} s there"
                ),
            ));
        }
        Ok(())
    }

    /// Steps the model from `current` (the instance's time, checked) by `h`
    /// (spec 4.2.4 of FMI 3.0). A discarded step leaves the time at `current`;
    /// the same step discarded again (same point, inputs unchanged, not
    /// shorter) also asks to terminate the simulation.
    pub(crate) fn step(&mut self, func: &str, current: f64, h: f64) -> Res<StepResult> {
        // a variable set since the last discard makes a retry a new step
        let inputs_changed = self.dirty;
        self.evaluate(func)?;
        self.time = current;
        let mut r = self.call_model(func, |m, cx| m.do_step(cx, h))?;
        if r.discard {
            // the model's state is that of `current`: so are the instance's time and
            // outputs (lastSuccessfulTime = current)
            self.values.set_time(current);
            // the model already retried with finer substeps; the same step
            // (same point, same inputs, not shorter) discarded again will not
            // succeed by retrying either: the run ends there (an importer that
            // retries for ever is stopped)
            let again = !inputs_changed
                && self
                    .last_discard
                    .is_some_and(|(t, h0)| t.to_bits() == current.to_bits() && h >= h0);
            if again {
                self.logger.warning(&format!(
                    "{func}: the step from t = {current} was discarded again; the simulation cannot go on from here: terminateSimulation (lastSuccessfulTime = {current})"
                ));
            }
            self.last_discard = Some((current, h));
            return Ok(StepResult {
                discard: true,
                terminate_simulation: again,
                ..StepResult::default()
            });
        }
        self.last_discard = None;
        self.set_time(current + h);
        if self.values.any_clock_active() {
            r.event_handling_needed = true;
        }
        self.dirty = true;
        Ok(r)
    }

    /// Sets the instance's time (and the `time` variable).
    pub(crate) fn set_time(&mut self, t: f64) {
        self.time = t;
        self.values.set_time(t);
    }

    /// Back to the start values with a re-created model, time 0 (spec 2.3.7
    /// of FMI 3.0); a model that cannot be re-created leaves no model (fatal).
    pub(crate) fn reset(&mut self, func: &str) -> Res {
        let values = Values::new(self.info);
        let name = self.instance_name.to_string_lossy().into_owned();
        let cx = InstantiateContext {
            instance_name: &name,
            resource_path: self.resource_path.as_deref(),
            values: &values,
        };
        match M::instantiate(&cx) {
            Ok(m) => {
                self.model = Some(m);
                self.values = values;
                self.clocks = vec![ClockRuntime::default(); self.info.variables.len()];
                self.time = 0.0;
                self.start_time = 0.0;
                self.stop_time = None;
                self.last_discard = None;
                self.dirty = true;
                self.logger.event("reset");
                Ok(())
            }
            Err(e) => {
                self.model = None;
                Err(LayerError::fatal(format!(
                    "{func}: re-creating the model failed: {e}"
                )))
            }
        }
    }

    /// The core as a snapshot, with the front end's state code `phase` (`None`
    /// without a model: fatal state).
    pub fn snapshot(&self, phase: u8) -> Option<Snapshot<M::State>> {
        let model = self.model.as_ref()?.get_state();
        Some(Snapshot {
            phase,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            dirty: self.dirty,
            slots: self.values.slots.clone(),
            clocks: self.clocks.clone(),
            model,
            encoded: Default::default(),
        })
    }

    /// Restores a snapshot; a state the model refuses leaves the instance in the
    /// error state.
    pub(crate) fn restore(&mut self, func: &str, s: &Snapshot<M::State>) -> Res {
        let Some(m) = self.model.as_mut() else {
            return Err(self.fail(func, "no model (fatal state)"));
        };
        if let Err(e) = m.set_state(&s.model) {
            return Err(self
                .fail(func, format!("the model rejected the state: {e}"))
                .leaving(Effect::Error));
        }
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.dirty = s.dirty;
        self.values.slots.clone_from(&s.slots);
        self.clocks.clone_from(&s.clocks);
        // a restored state starts a new attempt: a discard before it does not count
        self.last_discard = None;
        Ok(())
    }
}
