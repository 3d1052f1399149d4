//! One FMU instance and the Co-Simulation state machine (spec 2.3 "Common states"
//! and 4.2 "Co-Simulation API", figure "Calling sequence of Co-Simulation").
//!
//! Every operation first checks the mode; a call in the wrong mode, or with bad
//! arguments, returns `fmi3Error` with a log message and changes nothing. Errors of
//! model code (and panics, see [`crate::ffi`]) put the instance into
//! [`Mode::Error`], from which only `fmi3Reset`, `fmi3SetFMUState`, getters,
//! `fmi3Terminate` and `fmi3FreeInstance` lead on.

use std::ffi::CString;

use crate::abi::*;
use crate::error::{LayerError, Res};
use crate::logger::Logger;
use crate::table::{ModelInfo, VarType, Variable};
use crate::values::{Slot, Values};
use crate::{Context, Exported, ModelError};
use model_description::{Causality, IntervalVariability, Variability};

/// Magic number at the start of every instance, checked on each call.
pub(crate) const MAGIC: u64 = 0x464d_4933_4c41_5952; // "FMI3LAYR"

/// The modes of an instance (spec 2.3, CS state machine).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    EventMode,
    StepMode,
    Terminated,
    /// After `fmi3Error` from model code or a panic.
    Error,
    /// Unrecoverable (e.g. `fmi3Reset` could not re-create the model).
    Fatal,
}

impl Mode {
    pub(crate) fn to_u8(self) -> u8 {
        self as u8
    }
    pub(crate) fn from_u8(x: u8) -> Option<Mode> {
        use Mode::*;
        [
            Instantiated,
            InitializationMode,
            EventMode,
            StepMode,
            Terminated,
            Error,
            Fatal,
        ]
        .get(x as usize)
        .copied()
    }
}

/// The functions whose mode the layer checks on entry, grouped as the rows of
/// the spec's tables of allowed function calls (2.3 "Common states" and 4.2.6
/// "State machine for Co-Simulation"); [`Func::allowed_modes`] is that table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// `fmi3Get{Float32..Binary}`.
    GetVariables,
    /// `fmi3Set{Float32..Binary}`.
    SetVariables,
    /// `fmi3GetClock`.
    GetClock,
    /// `fmi3SetClock`.
    SetClock,
    /// `fmi3GetInterval{Decimal,Fraction}`, `fmi3GetShift{Decimal,Fraction}`.
    GetIntervalOrShift,
    /// `fmi3SetInterval{Decimal,Fraction}`, `fmi3SetShift{Decimal,Fraction}`.
    SetIntervalOrShift,
    /// `fmi3EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi3ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi3EnterEventMode`.
    EnterEventMode,
    /// `fmi3UpdateDiscreteStates`.
    UpdateDiscreteStates,
    /// `fmi3EnterStepMode`.
    EnterStepMode,
    /// `fmi3DoStep`.
    DoStep,
    /// `fmi3Terminate`.
    Terminate,
    /// `fmi3Reset`.
    Reset,
    /// `fmi3GetFMUState`, `fmi3SetFMUState`.
    GetSetFmuState,
}

impl Func {
    /// The modes in which the function may be called: the spec's state-machine
    /// tables, written once. Every other mode refuses the call with `fmi3Error`
    /// (`fmi3Fatal` in [`Mode::Fatal`]) and changes nothing.
    pub const fn allowed_modes(self) -> &'static [Mode] {
        use Mode::*;
        match self {
            Func::GetVariables => &[InitializationMode, EventMode, StepMode, Terminated, Error],
            Func::SetVariables => &[Instantiated, InitializationMode, EventMode, StepMode],
            Func::GetClock | Func::SetClock | Func::UpdateDiscreteStates | Func::EnterStepMode => {
                &[EventMode]
            }
            Func::GetIntervalOrShift => &[InitializationMode, EventMode],
            Func::SetIntervalOrShift | Func::ExitInitializationMode => &[InitializationMode],
            Func::EnterInitializationMode => &[Instantiated],
            Func::EnterEventMode | Func::DoStep => &[StepMode],
            Func::Terminate => &[EventMode, StepMode, Terminated, Error],
            Func::Reset | Func::GetSetFmuState => &[
                Instantiated,
                InitializationMode,
                EventMode,
                StepMode,
                Terminated,
                Error,
            ],
        }
    }
}

/// Run-time state of a clock beyond its active flag (spec 2.2.8.3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ClockRuntime {
    /// Interval set by `fmi3SetInterval*`.
    pub interval: Option<f64>,
    /// Shift set by `fmi3SetShift*`.
    pub shift: Option<f64>,
    /// Last interval returned by `fmi3GetInterval*` (for the qualifier).
    pub reported: Option<f64>,
}

/// An FMU instance. `#[repr(C)]` so the magic is the first field.
#[repr(C)]
pub struct Instance<M: Exported> {
    pub(crate) magic: u64,
    pub(crate) info: &'static ModelInfo,
    pub(crate) logger: Logger,
    pub(crate) instance_name: CString,
    pub(crate) mode: Mode,
    pub(crate) event_mode_used: bool,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) values: Values,
    pub(crate) clocks: Vec<ClockRuntime>,
    /// Outputs must be re-evaluated before the next get.
    pub(crate) dirty: bool,
    pub(crate) model: Option<M>,
    pub(crate) resource_path: Option<std::path::PathBuf>,
    /// FMU states handed out and not yet freed.
    pub(crate) states: Vec<*mut crate::snapshot::Snapshot<M::State>>,
    /// The communication point and size of the last discarded step: the same
    /// step (or a longer one) discarded again at that point ends the run
    /// (`terminateSimulation`); a shorter retry does not.
    pub(crate) last_discard: Option<(f64, f64)>,
}

impl<M: Exported> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.instance_name)
            .field("mode", &self.mode)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}

/// Tolerance for comparing a time `t` of a run that started at `t0` with a
/// communication point or a clock tick: relative to the elapsed time `t - t0`
/// (1e-9, at least 1 ns), plus the rounding of `t` itself (one `f64::EPSILON`
/// of its magnitude, which covers an importer's `t0 + k h` and the FMU's own
/// `t0 + k T`). At a Unix-epoch start time (1.7e9 s) this is 0.4 us, not the
/// 1.7 s of a tolerance relative to `t`.
pub(crate) fn time_tolerance(t0: f64, t: f64) -> f64 {
    1e-9 * (t - t0).abs().max(1.0) + f64::EPSILON * t.abs().max(t0.abs())
}

/// The largest fraction of a step size or clock interval that the rounding of
/// the times may take: a step `h` (an interval `T`) at time `t` is refused when
/// `f64::EPSILON * |t| > h * MAX_ROUNDING_FRACTION`, because the times of
/// consecutive steps (ticks) could then no longer be told apart reliably.
pub const MAX_ROUNDING_FRACTION: f64 = 0.25;

/// Whether a step (or clock interval) `h` is resolved at time `t` (see
/// [`MAX_ROUNDING_FRACTION`]).
pub(crate) fn resolvable(t: f64, h: f64) -> bool {
    f64::EPSILON * t.abs() <= h * MAX_ROUNDING_FRACTION
}

impl<M: Exported> Instance<M> {
    pub(crate) fn new(
        info: &'static ModelInfo,
        logger: Logger,
        instance_name: CString,
        event_mode_used: bool,
        resource_path: Option<std::path::PathBuf>,
        model: M,
        values: Values,
    ) -> Self {
        Instance {
            magic: MAGIC,
            info,
            logger,
            instance_name,
            mode: Mode::Instantiated,
            event_mode_used,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values,
            clocks: vec![ClockRuntime::default(); info.variables.len()],
            dirty: true,
            model: Some(model),
            resource_path,
            states: Vec::new(),
            last_discard: None,
        }
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The `fmi3Error` of `func` (logged where it is reported, see
    /// [`LayerError::report`]).
    pub(crate) fn fail(&self, func: &str, msg: impl std::fmt::Display) -> LayerError {
        LayerError::error(func, msg)
    }

    /// Refuses a call at the C boundary: logs the error of `func` and returns
    /// `fmi3Error`.
    pub(crate) fn refuse(&self, func: &str, msg: impl std::fmt::Display) -> fmi3Status {
        self.fail(func, msg).report(&self.logger)
    }

    /// The status of a result, its error logged.
    pub(crate) fn status(&self, r: Res) -> fmi3Status {
        match r {
            Ok(()) => fmi3OK,
            Err(e) => e.report(&self.logger),
        }
    }

    /// Checks on entry that `func` (of the group `f`) is allowed in the current
    /// mode ([`Func::allowed_modes`]).
    pub(crate) fn require(&self, func: &str, f: Func) -> Res {
        let allowed = f.allowed_modes();
        if allowed.contains(&self.mode) {
            Ok(())
        } else if self.mode == Mode::Fatal {
            Err(LayerError::fatal(format!(
                "{func}: the instance is in the fatal state; only fmi3FreeInstance is allowed"
            )))
        } else {
            Err(self.fail(
                func,
                format!("not allowed in {:?} (allowed in {:?})", self.mode, allowed),
            ))
        }
    }

    /// Runs model code; an error puts the instance into the error state.
    fn call_model<T>(
        &mut self,
        func: &str,
        f: impl FnOnce(&mut M, &mut Context<'_>) -> Result<T, ModelError>,
    ) -> Res<T> {
        let Some(model) = self.model.as_mut() else {
            self.mode = Mode::Fatal;
            return Err(self.fail(func, "no model (fatal state)"));
        };
        let mut cx = Context {
            values: &mut self.values,
            time: self.time,
            logger: &self.logger,
        };
        match f(model, &mut cx) {
            Ok(v) => Ok(v),
            Err(e) => {
                self.mode = Mode::Error;
                Err(self.fail(func, format!("model error: {e}")))
            }
        }
    }

    pub(crate) fn evaluate_if_dirty(&mut self, func: &str) -> Res {
        if self.dirty
            && matches!(
                self.mode,
                Mode::InitializationMode | Mode::EventMode | Mode::StepMode
            )
        {
            self.call_model(func, |m, cx| m.evaluate(cx))?;
            self.dirty = false;
        }
        Ok(())
    }

    fn lookup(&self, func: &str, vr: u32) -> Res<usize> {
        self.info
            .index_of(vr)
            .ok_or_else(|| self.fail(func, format!("unknown value reference {vr}")))
    }

    fn clocked_active(&self, v: &Variable) -> bool {
        v.clocks.iter().any(|c| {
            self.info
                .index_of(*c)
                .is_some_and(|i| matches!(self.values.slots[i], Slot::Clock { active: true, .. }))
        })
    }

    /// May variable `v` be read now? (spec 2.2.8: clocked variables only while a
    /// clock of theirs is active in Event Mode, never in Step Mode).
    fn check_gettable(&self, func: &str, v: &Variable) -> Res {
        if v.clocks.is_empty() {
            return Ok(());
        }
        match self.mode {
            Mode::EventMode if !self.clocked_active(v) => Err(self.fail(
                func,
                format!(
                    "{:?} is clocked by {:?}, none of which is active",
                    v.name, v.clocks
                ),
            )),
            Mode::StepMode => Err(self.fail(
                func,
                format!("{:?} is clocked and cannot be read in Step Mode", v.name),
            )),
            _ => Ok(()),
        }
    }

    /// May variable `v` be written now? (spec 2.2.6 and the tables of allowed
    /// function calls in 2.3 and 4.2: causality, variability and mode).
    fn check_settable(&self, func: &str, v: &Variable) -> Res {
        let m = self.mode;
        let deny = |why: &str| Err(self.fail(func, format!("cannot set {:?}: {why}", v.name)));
        if v.variability == Variability::Constant {
            return deny("it is constant");
        }
        match v.causality {
            Causality::Input => match m {
                Mode::Instantiated | Mode::InitializationMode => Ok(()),
                Mode::EventMode => {
                    if !v.clocks.is_empty() && !self.clocked_active(v) {
                        deny("its clock is not active")
                    } else {
                        Ok(())
                    }
                }
                Mode::StepMode => {
                    if v.clocks.is_empty() {
                        Ok(())
                    } else {
                        deny(
                            "clocked inputs can only be set in Event Mode while their clock is active",
                        )
                    }
                }
                _ => deny("not in this mode"),
            },
            Causality::Parameter | Causality::StructuralParameter => match (v.variability, m) {
                (_, Mode::Instantiated | Mode::InitializationMode) => Ok(()),
                (Variability::Tunable, Mode::EventMode) => Ok(()),
                (Variability::Tunable, Mode::StepMode) if !self.event_mode_used => Ok(()),
                (Variability::Fixed, _) => {
                    deny("fixed parameters can only be set before fmi3ExitInitializationMode")
                }
                _ => deny("tunable parameters can only be set in Event Mode"),
            },
            Causality::Output => deny("it is an output"),
            Causality::Local => deny("it is a local variable"),
            Causality::CalculatedParameter => deny("it is a calculated parameter"),
            Causality::Independent => deny("it is the independent variable"),
        }
    }

    /// Validates the references of a get or set and returns the total number of
    /// elements (spec 2.2.6.2: `nValues` is the sum of the sizes).
    fn check_refs(
        &self,
        func: &str,
        vrs: &[u32],
        fits: impl Fn(&Slot) -> bool,
        type_name: &str,
        set: bool,
    ) -> Res<usize> {
        let mut total = 0usize;
        for &vr in vrs {
            let i = self.lookup(func, vr)?;
            let v = &self.info.variables[i];
            if !fits(&self.values.slots[i]) {
                return Err(self.fail(
                    func,
                    format!(
                        "value reference {vr} ({:?}) is {}, not {type_name}",
                        v.name,
                        v.ty.name()
                    ),
                ));
            }
            if set {
                self.check_settable(func, v)?;
            } else {
                self.check_gettable(func, v)?;
            }
            total += v.element_count();
        }
        Ok(total)
    }

    /// Indices of references that [`Instance::check_refs`] accepted (no allocation:
    /// the numeric gets and sets run every tick). Borrows only the static table, so
    /// the loop over them may write the instance's values.
    fn indices<'a>(&self, vrs: &'a [u32]) -> impl Iterator<Item = usize> + 'a {
        let info = self.info;
        vrs.iter().filter_map(move |&vr| info.index_of(vr))
    }

    /// `fmi3Get{Float64,...}` (spec 2.2.6.2).
    pub fn get_numeric<T: Scalar>(&mut self, func: &str, vrs: &[u32], out: &mut [T]) -> Res {
        self.require(func, Func::GetVariables)?;
        let total = self.check_refs(func, vrs, |s| T::slice(s).is_some(), T::NAME, false)?;
        if total != out.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    out.len()
                ),
            ));
        }
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Some(src) = T::slice(&self.values.slots[i]) {
                out[k..k + src.len()].copy_from_slice(src);
                k += src.len();
            }
        }
        Ok(())
    }

    /// `fmi3Set{Float64,...}` (spec 2.2.6.2): all values are checked (finite,
    /// within min/max, enumeration items) before any is written.
    pub fn set_numeric<T: Scalar>(&mut self, func: &str, vrs: &[u32], vals: &[T]) -> Res {
        self.require(func, Func::SetVariables)?;
        let total = self.check_refs(func, vrs, |s| T::slice(s).is_some(), T::NAME, true)?;
        if total != vals.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    vals.len()
                ),
            ));
        }
        let mut k = 0;
        for i in self.indices(vrs) {
            let v = &self.info.variables[i];
            let n = v.element_count();
            for x in &vals[k..k + n] {
                if let Err(why) = x.check(v, self.info) {
                    return Err(self.fail(func, format!("{:?}: {why}", v.name)));
                }
            }
            k += n;
        }
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Some(dst) = T::slice_mut(&mut self.values.slots[i]) {
                let n = dst.len();
                dst.copy_from_slice(&vals[k..k + n]);
                k += n;
            }
        }
        self.dirty = true;
        Ok(())
    }

    /// `fmi3GetString`: the pointers stay valid until the value changes or the
    /// instance is freed.
    pub fn get_string(&mut self, func: &str, vrs: &[u32], out: &mut [fmi3String]) -> Res {
        self.require(func, Func::GetVariables)?;
        let total =
            self.check_refs(func, vrs, |s| matches!(s, Slot::String(_)), "String", false)?;
        if total != out.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    out.len()
                ),
            ));
        }
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Slot::String(v) = &self.values.slots[i] {
                for s in v {
                    out[k] = s.as_ptr();
                    k += 1;
                }
            }
        }
        Ok(())
    }

    /// `fmi3SetString` with the strings already copied.
    pub fn set_string(&mut self, func: &str, vrs: &[u32], vals: Vec<CString>) -> Res {
        self.require(func, Func::SetVariables)?;
        let total = self.check_refs(func, vrs, |s| matches!(s, Slot::String(_)), "String", true)?;
        if total != vals.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    vals.len()
                ),
            ));
        }
        let mut it = vals.into_iter();
        for i in self.indices(vrs) {
            if let Slot::String(v) = &mut self.values.slots[i] {
                for dst in v.iter_mut() {
                    if let Some(s) = it.next() {
                        *dst = s;
                    }
                }
            }
        }
        self.dirty = true;
        Ok(())
    }

    /// `fmi3GetBinary`.
    pub fn get_binary(
        &mut self,
        func: &str,
        vrs: &[u32],
        sizes: &mut [usize],
        out: &mut [fmi3Binary],
    ) -> Res {
        self.require(func, Func::GetVariables)?;
        let total =
            self.check_refs(func, vrs, |s| matches!(s, Slot::Binary(_)), "Binary", false)?;
        if total != out.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    out.len()
                ),
            ));
        }
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Slot::Binary(v) = &self.values.slots[i] {
                for b in v {
                    sizes[k] = b.len();
                    out[k] = b.as_ptr();
                    k += 1;
                }
            }
        }
        Ok(())
    }

    /// `fmi3SetBinary` with the bytes already copied.
    pub fn set_binary(&mut self, func: &str, vrs: &[u32], vals: Vec<Vec<u8>>) -> Res {
        self.require(func, Func::SetVariables)?;
        let total = self.check_refs(func, vrs, |s| matches!(s, Slot::Binary(_)), "Binary", true)?;
        if total != vals.len() {
            return Err(self.fail(
                func,
                format!(
                    "nValues = {} but the variables have {total} elements",
                    vals.len()
                ),
            ));
        }
        let mut k = 0;
        for i in self.indices(vrs) {
            let v = &self.info.variables[i];
            if let VarType::Binary {
                max_size: Some(m), ..
            } = v.ty
            {
                for b in &vals[k..k + v.element_count()] {
                    if b.len() > m {
                        return Err(self.fail(
                            func,
                            format!("{:?}: {} bytes exceed maxSize {m}", v.name, b.len()),
                        ));
                    }
                }
            }
            k += v.element_count();
        }
        let mut it = vals.into_iter();
        for i in self.indices(vrs) {
            if let Slot::Binary(v) = &mut self.values.slots[i] {
                for dst in v.iter_mut() {
                    if let Some(b) = it.next() {
                        *dst = b;
                    }
                }
            }
        }
        self.dirty = true;
        Ok(())
    }

    fn clock_index(&self, func: &str, vr: u32) -> Res<(usize, &'static crate::table::ClockSpec)> {
        let i = self.lookup(func, vr)?;
        let info: &'static ModelInfo = self.info;
        match &info.variables[i].ty {
            VarType::Clock(c) => Ok((i, c)),
            other => Err(self.fail(
                func,
                format!("value reference {vr} is {}, not a Clock", other.name()),
            )),
        }
    }

    /// `fmi3GetClock` (spec 2.2.8.5): Event Mode; output clocks report whether the
    /// FMU ticked them, input clocks their current state.
    pub fn get_clock(&mut self, func: &str, vrs: &[u32], out: &mut [fmi3Clock]) -> Res {
        self.require(func, Func::GetClock)?;
        for &vr in vrs {
            self.clock_index(func, vr)?;
        }
        self.evaluate_if_dirty(func)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = self.clock_index(func, vr)?;
            out[k] = matches!(self.values.slots[i], Slot::Clock { active: true, .. });
        }
        Ok(())
    }

    /// `fmi3SetClock` (spec 2.2.8.5): Event Mode, input clocks only; a periodic
    /// clock ticks at most once per Event Mode.
    pub fn set_clock(&mut self, func: &str, vrs: &[u32], vals: &[fmi3Clock]) -> Res {
        self.require(func, Func::SetClock)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, spec) = self.clock_index(func, vr)?;
            let v = &self.info.variables[i];
            if v.causality != Causality::Input {
                return Err(self.fail(func, format!("{:?} is not an input clock", v.name)));
            }
            if let Slot::Clock {
                ticked: true,
                active: false,
            } = self.values.slots[i]
                && vals[k]
                && spec.is_periodic()
            {
                return Err(self.fail(
                    func,
                    format!(
                        "periodic clock {:?} already ticked in this Event Mode",
                        v.name
                    ),
                ));
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = self.clock_index(func, vr)?;
            if let Slot::Clock { active, ticked } = &mut self.values.slots[i] {
                *active = vals[k];
                *ticked |= vals[k];
            }
            if vals[k] {
                let (name, time) = (&self.info.variables[i].name, self.time);
                self.logger
                    .event_with(|| format!("clock {name:?} ticks at t = {time}"));
            }
        }
        self.dirty = true;
        Ok(())
    }

    /// The current interval of a periodic clock (spec 2.2.8.3): the value set by
    /// `fmi3SetInterval*`, else `intervalDecimal`, else the interval parameter.
    fn interval_of(&self, func: &str, i: usize, spec: &crate::table::ClockSpec) -> Res<f64> {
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

    /// `fmi3GetIntervalDecimal` (spec 2.2.9.4).
    pub fn get_interval_decimal(
        &mut self,
        func: &str,
        vrs: &[u32],
        out: &mut [f64],
        qualifiers: &mut [fmi3IntervalQualifier],
    ) -> Res {
        self.require(func, Func::GetIntervalOrShift)?;
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let (i, spec) = self.clock_index(func, vr)?;
            vals.push((i, self.interval_of(func, i, spec)?));
        }
        for (k, (i, x)) in vals.into_iter().enumerate() {
            out[k] = x;
            qualifiers[k] = if self.clocks[i].reported == Some(x) {
                fmi3IntervalUnchanged
            } else {
                fmi3IntervalChanged
            };
            self.clocks[i].reported = Some(x);
        }
        Ok(())
    }

    /// `fmi3GetIntervalFraction` (spec 2.2.9.4): only for clocks with
    /// `supportsFraction` (a `resolution`).
    pub fn get_interval_fraction(
        &mut self,
        func: &str,
        vrs: &[u32],
        counters: &mut [u64],
        resolutions: &mut [u64],
        qualifiers: &mut [fmi3IntervalQualifier],
    ) -> Res {
        self.require(func, Func::GetIntervalOrShift)?;
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let (i, spec) = self.clock_index(func, vr)?;
            let Some(r) = spec.resolution else {
                return Err(self.fail(
                    func,
                    format!(
                        "clock {:?} does not support fractions",
                        self.info.variables[i].name
                    ),
                ));
            };
            let x = self.interval_of(func, i, spec)?;
            vals.push((i, x, r));
        }
        for (k, (i, x, r)) in vals.into_iter().enumerate() {
            counters[k] = to_counter(x, r);
            resolutions[k] = r;
            qualifiers[k] = if self.clocks[i].reported == Some(x) {
                fmi3IntervalUnchanged
            } else {
                fmi3IntervalChanged
            };
            self.clocks[i].reported = Some(x);
        }
        Ok(())
    }

    fn shift_of(&self, func: &str, i: usize, spec: &crate::table::ClockSpec) -> Res<f64> {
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

    /// `fmi3GetShiftDecimal` (spec 2.2.9.4).
    pub fn get_shift_decimal(&mut self, func: &str, vrs: &[u32], out: &mut [f64]) -> Res {
        self.require(func, Func::GetIntervalOrShift)?;
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let (i, spec) = self.clock_index(func, vr)?;
            vals.push(self.shift_of(func, i, spec)?);
        }
        out.copy_from_slice(&vals);
        Ok(())
    }

    /// `fmi3GetShiftFraction` (spec 2.2.9.4).
    pub fn get_shift_fraction(
        &mut self,
        func: &str,
        vrs: &[u32],
        counters: &mut [u64],
        resolutions: &mut [u64],
    ) -> Res {
        self.require(func, Func::GetIntervalOrShift)?;
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let (i, spec) = self.clock_index(func, vr)?;
            let Some(r) = spec.resolution else {
                return Err(self.fail(
                    func,
                    format!(
                        "clock {:?} does not support fractions",
                        self.info.variables[i].name
                    ),
                ));
            };
            vals.push((to_counter(self.shift_of(func, i, spec)?, r), r));
        }
        for (k, (c, r)) in vals.into_iter().enumerate() {
            counters[k] = c;
            resolutions[k] = r;
        }
        Ok(())
    }

    /// `fmi3SetIntervalDecimal` / `Fraction` (spec 2.2.9.4): Initialization Mode,
    /// `fixed` input clocks only (a `constant` interval cannot change).
    pub fn set_intervals(&mut self, func: &str, vrs: &[u32], intervals: &[f64]) -> Res {
        self.require(func, Func::SetIntervalOrShift)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, spec) = self.clock_index(func, vr)?;
            let name = &self.info.variables[i].name;
            if spec.interval_variability != IntervalVariability::Fixed {
                return Err(self.fail(
                    func,
                    format!(
                        "the interval of {:?} clock {name:?} cannot be set",
                        spec.interval_variability
                    ),
                ));
            }
            let x = intervals[k];
            if !(x.is_finite() && x > 0.0) {
                return Err(self.fail(func, format!("clock {name:?}: interval {x} is not > 0")));
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = self.clock_index(func, vr)?;
            self.clocks[i].interval = Some(intervals[k]);
        }
        Ok(())
    }

    /// `fmi3SetShiftDecimal` / `Fraction` (spec 2.2.9.4).
    pub fn set_shifts(&mut self, func: &str, vrs: &[u32], shifts: &[f64]) -> Res {
        self.require(func, Func::SetIntervalOrShift)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, spec) = self.clock_index(func, vr)?;
            let name = &self.info.variables[i].name;
            if spec.interval_variability != IntervalVariability::Fixed {
                return Err(self.fail(
                    func,
                    format!(
                        "the shift of {:?} clock {name:?} cannot be set",
                        spec.interval_variability
                    ),
                ));
            }
            let x = shifts[k];
            if !(x.is_finite() && x >= 0.0) {
                return Err(self.fail(func, format!("clock {name:?}: shift {x} is not >= 0")));
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = self.clock_index(func, vr)?;
            self.clocks[i].shift = Some(shifts[k]);
        }
        Ok(())
    }

    /// `fmi3EnterInitializationMode` (spec 2.3.2).
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Res {
        const F: &str = "fmi3EnterInitializationMode";
        self.require(F, Func::EnterInitializationMode)?;
        if !start_time.is_finite() {
            return Err(self.fail(F, format!("startTime {start_time} is not finite")));
        }
        if let Some(t) = tolerance
            && !(t.is_finite() && t > 0.0)
        {
            return Err(self.fail(F, format!("tolerance {t} is not > 0")));
        }
        if let Some(t1) = stop_time
            && !(t1.is_finite() && t1 >= start_time)
        {
            return Err(self.fail(F, format!("stopTime {t1} is before startTime {start_time}")));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.values.set_time(start_time);
        self.mode = Mode::InitializationMode;
        self.dirty = true;
        self.logger.event("entered Initialization Mode");
        Ok(())
    }

    /// `fmi3ExitInitializationMode` (spec 2.3.3): to Event Mode when
    /// `eventModeUsed`, else to Step Mode (spec 4.2).
    pub fn exit_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi3ExitInitializationMode";
        self.require(F, Func::ExitInitializationMode)?;
        // periodic clocks need a valid interval now
        for &i in &self.info.clock_indices {
            if let VarType::Clock(spec) = &self.info.variables[i].ty
                && spec.is_periodic()
            {
                let interval = self.interval_of(F, i, spec)?;
                let t = self
                    .start_time
                    .abs()
                    .max(self.stop_time.map_or(0.0, f64::abs));
                if !resolvable(t, interval) {
                    return Err(self.fail(
                        F,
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
        self.evaluate_if_dirty(F)?;
        self.call_model(F, |m, cx| m.exit_initialization_mode(cx))?;
        self.reset_ticks();
        self.dirty = true;
        self.mode = if self.event_mode_used {
            Mode::EventMode
        } else {
            Mode::StepMode
        };
        self.logger
            .event(&format!("exited Initialization Mode into {:?}", self.mode));
        Ok(())
    }

    fn reset_ticks(&mut self) {
        for &i in &self.info.clock_indices {
            if let Slot::Clock { active, ticked } = &mut self.values.slots[i] {
                *ticked = *active;
            }
        }
    }

    /// `fmi3EnterEventMode` (spec 4.2.5): Step Mode to Event Mode, only with
    /// `eventModeUsed`.
    pub fn enter_event_mode(&mut self) -> Res {
        const F: &str = "fmi3EnterEventMode";
        self.require(F, Func::EnterEventMode)?;
        if !self.event_mode_used {
            return Err(self.fail(F, "the instance was created with eventModeUsed = false"));
        }
        self.reset_ticks();
        self.mode = Mode::EventMode;
        self.dirty = true;
        let t = self.time;
        self.logger
            .event_with(|| format!("entered Event Mode at t = {t}"));
        Ok(())
    }

    /// `fmi3UpdateDiscreteStates` (spec 2.3.5): commits clocked states, then
    /// deactivates all clocks.
    pub fn update_discrete_states(&mut self) -> Res<crate::DiscreteStatesUpdate> {
        const F: &str = "fmi3UpdateDiscreteStates";
        self.require(F, Func::UpdateDiscreteStates)?;
        self.evaluate_if_dirty(F)?;
        let r = self.call_model(F, |m, cx| m.update_discrete_states(cx))?;
        for &i in &self.info.clock_indices {
            if let Slot::Clock { active, .. } = &mut self.values.slots[i] {
                *active = false;
            }
        }
        self.dirty = true;
        Ok(r)
    }

    /// `fmi3EnterStepMode` (spec 4.2.5).
    pub fn enter_step_mode(&mut self) -> Res {
        const F: &str = "fmi3EnterStepMode";
        self.require(F, Func::EnterStepMode)?;
        for &i in &self.info.clock_indices {
            if let Slot::Clock { active, .. } = &mut self.values.slots[i] {
                *active = false;
            }
        }
        self.mode = Mode::StepMode;
        self.dirty = true;
        self.logger
            .event(&format!("entered Step Mode at t = {}", self.time));
        Ok(())
    }

    /// The next tick of a periodic input clock strictly after `t`, if it lies
    /// before `t_end`.
    fn tick_inside(&self, t: f64, t_end: f64) -> Option<(String, f64)> {
        for &i in &self.info.clock_indices {
            let v = &self.info.variables[i];
            let VarType::Clock(spec) = &v.ty else {
                continue;
            };
            if !spec.is_periodic() || v.causality != Causality::Input {
                continue;
            }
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
                return Some((v.name.clone(), tick));
            }
        }
        None
    }

    /// `fmi3DoStep` (spec 4.2.4).
    pub fn do_step(&mut self, current: f64, h: f64) -> Res<(crate::StepResult, fmi3Status)> {
        const F: &str = "fmi3DoStep";
        self.require(F, Func::DoStep)?;
        if !(current.is_finite() && h.is_finite() && h > 0.0) {
            return Err(self.fail(
                F,
                format!("currentCommunicationPoint {current} and communicationStepSize {h} must be finite, step > 0"),
            ));
        }
        if (current - self.time).abs() > time_tolerance(self.start_time, self.time) {
            return Err(self.fail(
                F,
                format!(
                    "currentCommunicationPoint {current} differs from the instance time {}",
                    self.time
                ),
            ));
        }
        let resolution = time_tolerance(self.start_time, current + h);
        if h <= resolution {
            return Err(self.fail(
                F,
                format!(
                    "communicationStepSize {h} cannot be represented at t = {current}: it is below the time resolution {resolution:e} s there"
                ),
            ));
        }
        let mut status = fmi3OK;
        if let Some((name, tick)) = self.tick_inside(current, current + h) {
            self.logger.warning(&format!(
                "fmi3DoStep from {current} by {h} steps over tick t = {tick} of periodic clock {name:?}"
            ));
            status = fmi3Warning;
        }
        // a variable set since the last discard makes a retry a new step
        let inputs_changed = self.dirty;
        self.evaluate_if_dirty(F)?;
        self.time = current;
        let mut r = self.call_model(F, |m, cx| m.do_step(cx, h))?;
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
                    "fmi3DoStep: the step from t = {current} was discarded again; the simulation cannot go on from here: terminateSimulation (lastSuccessfulTime = {current})"
                ));
            }
            self.last_discard = Some((current, h));
            let r = crate::StepResult {
                discard: true,
                terminate_simulation: again,
                ..crate::StepResult::default()
            };
            return Ok((r, crate::abi::fmi3Discard));
        }
        self.last_discard = None;
        self.time = current + h;
        self.values.set_time(self.time);
        if self.values.any_clock_active() {
            r.event_handling_needed = true;
        }
        if !self.event_mode_used {
            r.event_handling_needed = false;
        }
        self.dirty = true;
        Ok((r, status))
    }

    /// `fmi3Terminate` (spec 2.3.6).
    pub fn terminate(&mut self) -> Res {
        const F: &str = "fmi3Terminate";
        self.require(F, Func::Terminate)?;
        self.mode = Mode::Terminated;
        self.logger.event("terminated");
        Ok(())
    }

    /// `fmi3Reset` (spec 2.3.7): back to Instantiated with start values.
    pub fn reset(&mut self) -> Res {
        const F: &str = "fmi3Reset";
        self.require(F, Func::Reset)?;
        let values = Values::new(self.info);
        let name = self.instance_name.to_string_lossy().into_owned();
        let cx = crate::InstantiateContext {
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
                self.mode = Mode::Instantiated;
                self.logger.event("reset");
                Ok(())
            }
            Err(e) => {
                self.model = None;
                self.mode = Mode::Fatal;
                Err(LayerError::fatal(format!(
                    "fmi3Reset: re-creating the model failed: {e}"
                )))
            }
        }
    }
}

/// `round(x * r)` as a counter of `1/r` ticks.
fn to_counter(x: f64, r: u64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let c = (x * r as f64).round() as u64;
    c
}

/// The C value types of the numeric get/set functions.
pub trait Scalar: Copy + 'static {
    const NAME: &'static str;
    fn slice(s: &Slot) -> Option<&[Self]>;
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]>;
    /// Checks a value to be set into variable `v`.
    fn check(&self, _v: &Variable, _info: &ModelInfo) -> Result<(), String> {
        Ok(())
    }
}

macro_rules! unsupported_scalar {
    ($($t:ty => $n:literal),*) => {$(
        impl Scalar for $t {
            const NAME: &'static str = $n;
            fn slice(_: &Slot) -> Option<&[Self]> { None }
            fn slice_mut(_: &mut Slot) -> Option<&mut [Self]> { None }
        }
    )*};
}
unsupported_scalar!(f32 => "Float32", i8 => "Int8", u8 => "UInt8", i16 => "Int16", u16 => "UInt16", u32 => "UInt32");

fn check_range(x: f64, v: &Variable) -> Result<(), String> {
    if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
        return Err(format!(
            "value {x} outside [{}, {}]",
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(())
}

impl Scalar for f64 {
    const NAME: &'static str = "Float64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Float64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Float64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        if !self.is_finite() {
            if v.accepts_non_finite {
                return Ok(());
            }
            return Err(format!("non-finite value {self}"));
        }
        check_range(*self, v)
    }
}

impl Scalar for i32 {
    const NAME: &'static str = "Int32";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Int32(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Int32(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        check_range(f64::from(*self), v)
    }
}

impl Scalar for i64 {
    const NAME: &'static str = "Int64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Int64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Int64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, info: &ModelInfo) -> Result<(), String> {
        if let VarType::Enumeration(t) = &v.ty {
            let ok = info.description.type_definitions.iter().any(|d| match d {
                model_description::TypeDefinition::EnumerationType(e) => {
                    &e.name == t && e.items.iter().any(|i| i.value == *self)
                }
                _ => false,
            });
            if !ok {
                return Err(format!("{self} is not an item of enumeration {t:?}"));
            }
            return Ok(());
        }
        #[allow(clippy::cast_precision_loss)]
        check_range(*self as f64, v)
    }
}

impl Scalar for u64 {
    const NAME: &'static str = "UInt64";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::UInt64(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::UInt64(v) => Some(v),
            _ => None,
        }
    }
    fn check(&self, v: &Variable, _: &ModelInfo) -> Result<(), String> {
        #[allow(clippy::cast_precision_loss)]
        check_range(*self as f64, v)
    }
}

impl Scalar for bool {
    const NAME: &'static str = "Boolean";
    fn slice(s: &Slot) -> Option<&[Self]> {
        match s {
            Slot::Boolean(v) => Some(v),
            _ => None,
        }
    }
    fn slice_mut(s: &mut Slot) -> Option<&mut [Self]> {
        match s {
            Slot::Boolean(v) => Some(v),
            _ => None,
        }
    }
}
