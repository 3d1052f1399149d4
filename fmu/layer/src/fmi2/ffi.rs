//! The generic bodies of the exported `fmi2*` functions and the FMI 2.0
//! instance (see the [module docs](super)).
//!
//! # Safety
//! All functions are `unsafe`: the caller (the importer) passes C pointers that
//! must be valid for the lengths it states, as the FMI standard requires. NULL
//! arrays with a non-zero length, NULL instances and instances of another FMU
//! are detected and answered with `fmi2Error`.

use std::ffi::{CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::Exported2;
use super::abi::*;
use super::table::{Info2, Kind, Scalar2};
use crate::InstantiateContext;
use crate::abi::{fmi3Error, fmi3InstanceEnvironment, fmi3OK, fmi3Status, fmi3String};
use crate::codec::{Reader, Writer};
use crate::error::LayerError;
// the C-boundary helpers of the FMI 3 front end: the same checks for FMI 2
use crate::ffi::{c_str, input, output, panic_message};
use crate::instance::{Instance, Mode, Scalar, time_tolerance};
use crate::logger::Logger;
use crate::snapshot::Snapshot;
use crate::table::VarType;
use crate::values::{Slot, Values};
use model_description::{Causality, Initial, Variability};

const MAGIC2: u64 = 0x464d_4932_4c41_5952; // "FMI2LAYR"
const STATE_MAGIC: &[u8; 8] = b"FMI2STv1";

/// The most clock ticks one `fmi2DoStep` runs: a longer step (say 1e5 s, or
/// 1e300 s, at a sample period of 3 ms) is refused at once with `fmi2Error`
/// and a log line, the instance unchanged, instead of running for hours. With
/// the smallest `sample_period` of the controller (1e-5 s) that is a step of
/// 1 s; at the default 3 ms, 300 s.
pub const MAX_TICKS_PER_STEP: u64 = 100_000;

/// The states of an FMI 2.0 Co-Simulation slave (spec 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// slaveInitialized / stepComplete.
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// The functions whose state the FMI 2.0 front end checks on entry, grouped as
/// the rows of the spec's table of allowed function calls (4.2.4);
/// [`Func2::allowed_states`] is that table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func2 {
    /// `fmi2Get{Real,Integer,Boolean,String}`.
    GetVariables,
    /// `fmi2Set{Real,Integer,Boolean,String}`.
    SetVariables,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`.
    GetSetFmuState,
}

impl Func2 {
    /// The states in which the function may be called: the spec's table,
    /// written once. Every other state refuses the call with `fmi2Error`
    /// (`fmi2Fatal` in [`State::Fatal`]).
    pub const fn allowed_states(self) -> &'static [State] {
        use State::*;
        match self {
            Func2::GetVariables => &[InitializationMode, StepComplete, Terminated, Error],
            Func2::SetVariables => &[Instantiated, InitializationMode, StepComplete],
            Func2::SetupExperiment | Func2::EnterInitializationMode => &[Instantiated],
            Func2::ExitInitializationMode => &[InitializationMode],
            Func2::DoStep => &[StepComplete],
            Func2::Terminate => &[StepComplete, Error],
            Func2::Reset | Func2::GetSetFmuState => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                Terminated,
                Error,
            ],
        }
    }
}

impl State {
    fn to_u8(self) -> u8 {
        self as u8
    }
    fn from_u8(x: u8) -> Option<State> {
        use State::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            Terminated,
            Error,
            Fatal,
        ]
        .get(x as usize)
        .copied()
    }
}

/// The importer's logger and the data it needs; the inner FMI 3 logger calls
/// [`trampoline`] with a pointer to this as its environment.
#[derive(Debug)]
struct LogEnv {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
}

unsafe extern "C" fn trampoline(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogEnv box owned by the live FMI 2 instance (or the
    // stack value of fmi2Instantiate) that created this logger.
    let e = unsafe { &*env.cast::<LogEnv>() };
    if let Some(cb) = e.logger {
        #[allow(clippy::cast_possible_wrap)]
        let st = status as fmi2Status;
        // SAFETY: the importer's C-variadic logger; the message goes through "%s",
        // so a '%' in it is never read as a format directive.
        unsafe {
            cb(
                e.env,
                e.name.as_ptr(),
                st,
                category,
                c"%s".as_ptr(),
                message,
            );
        }
    }
}

/// A periodic input clock, sampled inside `fmi2DoStep`.
#[derive(Debug, Clone)]
struct Periodic {
    vr: u32,
    /// The shift of the clock (its first tick is at the start time + shift).
    shift: f64,
    t0: f64,
    period: f64,
    /// Index of the next tick.
    next: u64,
}

impl Periodic {
    #[allow(clippy::cast_precision_loss)]
    fn tick(&self) -> f64 {
        self.t0 + self.next as f64 * self.period
    }

    /// The time of tick `k`.
    #[allow(clippy::cast_precision_loss)]
    fn tick_at(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.period
    }
}

/// The sampling plan of the periodic input clocks (and the triggered input
/// clocks) for a run started at `start_time`, from the parameter values
/// `value` (the instance's, or a saved state's).
fn sampling_plan(
    info: &crate::table::ModelInfo,
    start_time: f64,
    value: impl Fn(u32) -> Option<f64>,
) -> Result<(Vec<Periodic>, Vec<u32>), String> {
    let mut periodic = Vec::new();
    let mut triggered = Vec::new();
    for &i in &info.clock_indices {
        let v = &info.variables[i];
        let VarType::Clock(spec) = &v.ty else {
            continue;
        };
        if v.causality != Causality::Input {
            continue;
        }
        if !spec.is_periodic() {
            triggered.push(v.value_reference);
            continue;
        }
        let period = match (spec.interval_decimal, spec.interval_parameter) {
            (Some(x), _) => x,
            (None, Some(p)) => value(p).unwrap_or(f64::NAN),
            (None, None) => f64::NAN,
        };
        if !(period.is_finite() && period > 0.0) {
            return Err(format!("clock {:?}: interval {period} is not > 0", v.name));
        }
        periodic.push(Periodic {
            vr: v.value_reference,
            shift: spec.shift_decimal,
            t0: start_time + spec.shift_decimal,
            period,
            next: 0,
        });
    }
    Ok((periodic, triggered))
}

/// One FMI 2.0 instance. `#[repr(C)]` so the magic is the first field.
#[repr(C)]
pub struct Instance2<M: Exported2> {
    magic: u64,
    info2: &'static Info2,
    state: State,
    inner: Instance<M>,
    log_env: Box<LogEnv>,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
    experiment_set: bool,
    periodic: Vec<Periodic>,
    triggered: Vec<u32>,
    terminated_by_model: bool,
    states: Vec<*mut Saved<M::State>>,
}

impl<M: Exported2> std::fmt::Debug for Instance2<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance2")
            .field("state", &self.state)
            .field("inner", &self.inner)
            .finish_non_exhaustive()
    }
}

/// A saved FMU state: the FMI 3 snapshot plus the FMI 2 front end's own state.
#[derive(Debug, Clone)]
pub struct Saved<S> {
    state: State,
    next_ticks: Vec<u64>,
    start_time: f64,
    inner: Snapshot<S>,
}

/// The layer's one result type (the FMI 3 and FMI 2 statuses agree
/// numerically; an error becomes an `fmi2Status` in [`status`]).
type Res<T = ()> = crate::error::Res<T>;

impl<M: Exported2> Instance2<M> {
    fn logger(&self) -> &Logger {
        &self.inner.logger
    }

    /// The `fmi2Error` of `func` (logged where it is reported, [`status`]).
    fn fail(&self, func: &str, msg: impl std::fmt::Display) -> LayerError {
        LayerError::error(func, msg)
    }

    /// Refuses a call at the C boundary: logs the error of `func` and returns
    /// `fmi2Error`.
    fn refuse(&self, func: &str, msg: impl std::fmt::Display) -> fmi2Status {
        report(self.fail(func, msg), self.logger())
    }

    /// Checks on entry that `func` (of the group `f`) is allowed in the current
    /// state ([`Func2::allowed_states`]).
    fn require(&self, func: &str, f: Func2) -> Res {
        let allowed = f.allowed_states();
        if allowed.contains(&self.state) {
            return Ok(());
        }
        if self.state == State::Fatal {
            return Err(LayerError::fatal(format!(
                "{func}: the instance is in the fatal state; only fmi2FreeInstance is allowed"
            )));
        }
        Err(self.fail(
            func,
            format!(
                "not allowed in state {:?} (allowed in {allowed:?})",
                self.state
            ),
        ))
    }

    /// Carries an error of the inner FMI 3 instance over to the FMI 2 state.
    fn inner_failed(&mut self, e: LayerError) -> LayerError {
        match self.inner.mode {
            Mode::Fatal => self.state = State::Fatal,
            Mode::Error => self.state = State::Error,
            _ => {}
        }
        e
    }

    fn lookup(&self, func: &str, vr: u32, kind: Kind) -> Res<&'static Scalar2> {
        let info2: &'static Info2 = self.info2;
        let Some(s) = info2.scalar(vr) else {
            return Err(self.fail(func, format!("unknown value reference {vr}")));
        };
        let ok = s.kind == kind || (kind == Kind::Integer && s.kind == Kind::Enumeration);
        if !ok {
            return Err(self.fail(
                func,
                format!(
                    "value reference {vr} ({:?}) is {}, not {}",
                    s.name,
                    s.kind.name(),
                    kind.name()
                ),
            ));
        }
        Ok(s)
    }

    /// The FMI 2.0 rules for setting a variable (spec 2.2.7, table of allowed
    /// calls in 4.2.4).
    fn check_settable(&self, func: &str, s: &Scalar2) -> Res {
        let v = &self.info2.info.variables[s.var];
        let deny = |why: &str| Err(self.fail(func, format!("cannot set {:?}: {why}", s.name)));
        if v.variability == Variability::Constant {
            return deny("it is constant");
        }
        let exact_or_approx = matches!(
            v.effective_initial(),
            Some(Initial::Exact | Initial::Approx)
        );
        match self.state {
            State::Instantiated if exact_or_approx => Ok(()),
            State::InitializationMode if exact_or_approx || v.causality == Causality::Input => {
                Ok(())
            }
            State::StepComplete => match (v.causality, v.variability) {
                (Causality::Input, _) => Ok(()),
                (Causality::Parameter, Variability::Tunable) => Ok(()),
                (Causality::Parameter, _) => {
                    deny("fixed parameters can only be set before fmi2ExitInitializationMode")
                }
                _ => deny("only inputs and tunable parameters can be set after initialization"),
            },
            _ => deny(&format!(
                "causality {:?}, initial {:?}: not settable in state {:?}",
                v.causality,
                v.effective_initial(),
                self.state
            )),
        }
    }

    fn evaluate(&mut self, func: &str) -> Res {
        if matches!(self.state, State::InitializationMode | State::StepComplete) {
            self.inner
                .evaluate_if_dirty(func)
                .map_err(|s| self.inner_failed(s))?;
        }
        Ok(())
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Res {
        const F: &str = "fmi2GetReal";
        self.require(F, Func2::GetVariables)?;
        let mut sc = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            sc.push(self.lookup(F, vr, Kind::Real)?);
        }
        self.evaluate(F)?;
        for (k, s) in sc.iter().enumerate() {
            match &self.inner.values.slots[s.var] {
                Slot::Float64(x) => out[k] = x[s.element],
                _ => return Err(self.fail(F, format!("{:?}: storage is not Float64", s.name))),
            }
        }
        Ok(())
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Res {
        const F: &str = "fmi2GetInteger";
        self.require(F, Func2::GetVariables)?;
        let mut sc = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            sc.push(self.lookup(F, vr, Kind::Integer)?);
        }
        self.evaluate(F)?;
        for (k, s) in sc.iter().enumerate() {
            out[k] = match &self.inner.values.slots[s.var] {
                Slot::Int32(x) => x[s.element],
                Slot::Int64(x) => {
                    let y = x[s.element];
                    i32::try_from(y).unwrap_or(if y < 0 { i32::MIN } else { i32::MAX })
                }
                Slot::UInt64(x) => i32::try_from(x[s.element]).unwrap_or(i32::MAX),
                _ => return Err(self.fail(F, format!("{:?}: storage is not an integer", s.name))),
            };
        }
        Ok(())
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> Res {
        const F: &str = "fmi2GetBoolean";
        self.require(F, Func2::GetVariables)?;
        let mut sc = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            sc.push(self.lookup(F, vr, Kind::Boolean)?);
        }
        self.evaluate(F)?;
        for (k, s) in sc.iter().enumerate() {
            match &self.inner.values.slots[s.var] {
                Slot::Boolean(x) => out[k] = if x[s.element] { fmi2True } else { fmi2False },
                _ => return Err(self.fail(F, format!("{:?}: storage is not Boolean", s.name))),
            }
        }
        Ok(())
    }

    fn get_string(&mut self, vrs: &[u32], out: &mut [fmi2String]) -> Res {
        const F: &str = "fmi2GetString";
        self.require(F, Func2::GetVariables)?;
        let mut sc = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            sc.push(self.lookup(F, vr, Kind::String)?);
        }
        self.evaluate(F)?;
        for (k, s) in sc.iter().enumerate() {
            match &self.inner.values.slots[s.var] {
                Slot::String(x) => out[k] = x[s.element].as_ptr(),
                _ => return Err(self.fail(F, format!("{:?}: storage is not String", s.name))),
            }
        }
        Ok(())
    }

    /// Resolves and checks the scalars of a set call.
    fn resolve_set(&self, func: &str, vrs: &[u32], kind: Kind) -> Res<Vec<&'static Scalar2>> {
        self.require(func, Func2::SetVariables)?;
        let mut sc = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let s = self.lookup(func, vr, kind)?;
            self.check_settable(func, s)?;
            sc.push(s);
        }
        Ok(sc)
    }

    fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Res {
        const F: &str = "fmi2SetReal";
        let sc = self.resolve_set(F, vrs, Kind::Real)?;
        for (s, x) in sc.iter().zip(vals) {
            let v = &self.info2.info.variables[s.var];
            if let Err(why) = x.check(v, self.info2.info) {
                return Err(self.fail(F, format!("{:?}: {why}", s.name)));
            }
        }
        for (s, x) in sc.iter().zip(vals) {
            if let Slot::Float64(d) = &mut self.inner.values.slots[s.var] {
                d[s.element] = *x;
            }
        }
        self.inner.dirty = true;
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Res {
        const F: &str = "fmi2SetInteger";
        let sc = self.resolve_set(F, vrs, Kind::Integer)?;
        let info = self.info2.info;
        for (s, x) in sc.iter().zip(vals) {
            let v = &info.variables[s.var];
            let r = match &self.inner.values.slots[s.var] {
                Slot::Int32(_) => x.check(v, info),
                Slot::Int64(_) => i64::from(*x).check(v, info),
                Slot::UInt64(_) => match u64::try_from(*x) {
                    Ok(u) => u.check(v, info),
                    Err(_) => Err(format!("{x} is negative for an unsigned variable")),
                },
                _ => Err("storage is not an integer".into()),
            };
            if let Err(why) = r {
                return Err(self.fail(F, format!("{:?}: {why}", s.name)));
            }
        }
        for (s, x) in sc.iter().zip(vals) {
            match &mut self.inner.values.slots[s.var] {
                Slot::Int32(d) => d[s.element] = *x,
                Slot::Int64(d) => d[s.element] = i64::from(*x),
                Slot::UInt64(d) => d[s.element] = u64::try_from(*x).unwrap_or(0),
                _ => {}
            }
        }
        self.inner.dirty = true;
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], vals: &[fmi2Boolean]) -> Res {
        const F: &str = "fmi2SetBoolean";
        let sc = self.resolve_set(F, vrs, Kind::Boolean)?;
        for (s, x) in sc.iter().zip(vals) {
            if *x != fmi2True && *x != fmi2False {
                return Err(self.fail(F, format!("{:?}: {x} is not fmi2True or fmi2False", s.name)));
            }
        }
        for (s, x) in sc.iter().zip(vals) {
            if let Slot::Boolean(d) = &mut self.inner.values.slots[s.var] {
                d[s.element] = *x == fmi2True;
            }
        }
        self.inner.dirty = true;
        Ok(())
    }

    fn set_string(&mut self, vrs: &[u32], vals: Vec<CString>) -> Res {
        const F: &str = "fmi2SetString";
        let sc = self.resolve_set(F, vrs, Kind::String)?;
        for (s, x) in sc.iter().zip(vals) {
            if let Slot::String(d) = &mut self.inner.values.slots[s.var] {
                d[s.element] = x;
            }
        }
        self.inner.dirty = true;
        Ok(())
    }

    fn setup_experiment(&mut self, tol: Option<f64>, t0: f64, t1: Option<f64>) -> Res {
        const F: &str = "fmi2SetupExperiment";
        self.require(F, Func2::SetupExperiment)?;
        if !t0.is_finite() {
            return Err(self.fail(F, format!("startTime {t0} is not finite")));
        }
        if let Some(t) = tol
            && !(t.is_finite() && t > 0.0)
        {
            return Err(self.fail(F, format!("tolerance {t} is not > 0")));
        }
        if let Some(t) = t1
            && !(t.is_finite() && t >= t0)
        {
            return Err(self.fail(F, format!("stopTime {t} is before startTime {t0}")));
        }
        self.tolerance = tol;
        self.start_time = t0;
        self.stop_time = t1;
        self.experiment_set = true;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi2EnterInitializationMode";
        self.require(F, Func2::EnterInitializationMode)?;
        if !self.experiment_set {
            self.logger()
                .event("fmi2EnterInitializationMode without fmi2SetupExperiment: start time 0");
        }
        self.inner
            .enter_initialization_mode(self.tolerance, self.start_time, self.stop_time)
            .map_err(|s| self.inner_failed(s))?;
        self.state = State::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi2ExitInitializationMode";
        self.require(F, Func2::ExitInitializationMode)?;
        self.inner
            .exit_initialization_mode()
            .map_err(|s| self.inner_failed(s))?;
        if self.inner.mode == Mode::EventMode {
            self.inner
                .enter_step_mode()
                .map_err(|s| self.inner_failed(s))?;
        }
        // the sampling plan of the periodic input clocks
        let values = &self.inner.values;
        let plan = sampling_plan(self.info2.info, self.start_time, |p| values.f64(p).ok());
        let (periodic, triggered) = match plan {
            Ok(x) => x,
            Err(e) => {
                self.state = State::Error;
                return Err(self.fail(F, e));
            }
        };
        self.periodic = periodic;
        self.triggered = triggered;
        let previewed = self.preview_first_tick(F)?;
        self.state = State::StepComplete;
        self.logger().event(&format!(
            "fmi2ExitInitializationMode: {} periodic clock(s) sampled inside fmi2DoStep{}",
            self.periodic.len(),
            if previewed {
                "; the outputs preview the tick at the start time (from the inputs set during initialization)"
            } else {
                ""
            }
        ));
        Ok(())
    }

    /// The outputs of the tick at the start time, computed from the inputs as set
    /// during Initialization Mode and then taken back: the model's state and every
    /// other value are restored, only the (non-clock) outputs keep the tick's
    /// values until an input is set or the first `fmi2DoStep`. A master that reads
    /// the outputs before its first `fmi2DoStep` (Jacobi coupling, where every
    /// component steps from the outputs of the last communication point) so gets
    /// that tick's outputs instead of the start values. `fmi2DoStep(t_0)` runs the
    /// tick again from the inputs set before it and commits it, so a master that
    /// sets the inputs before each step (Gauss–Seidel) sees no difference. Returns
    /// whether a tick was previewed; a tick that fails leaves the start values and
    /// is logged as a warning. The preview's own log lines (a warning for a status
    /// other than 0, say) come again with the committed tick.
    fn preview_first_tick(&mut self, func: &str) -> Res<bool> {
        let t0 = self.inner.time;
        let due: Vec<u32> = self
            .periodic
            .iter()
            .filter(|p| (p.tick() - t0).abs() <= time_tolerance(t0, t0))
            .map(|p| p.vr)
            .collect();
        if due.is_empty() {
            return Ok(false);
        }
        // outputs up to date before the snapshot, so that the restored instance
        // is clean and a get does not recompute (and overwrite) the preview
        self.inner
            .evaluate_if_dirty(func)
            .map_err(|e| self.inner_failed(e))?;
        let Some(saved) = self.inner.snapshot() else {
            return Ok(false);
        };
        let ticked = self.tick(&due);
        let info = self.info2.info;
        let outputs: Vec<(usize, Slot)> = if ticked.is_ok() {
            info.variables
                .iter()
                .enumerate()
                .filter(|(_, v)| {
                    v.causality == Causality::Output && !matches!(v.ty, VarType::Clock(_))
                })
                .map(|(i, _)| (i, self.inner.values.slots[i].clone()))
                .collect()
        } else {
            Vec::new()
        };
        self.inner
            .restore(func, &saved)
            .map_err(|e| self.inner_failed(e))?;
        if let Err(e) = ticked {
            self.logger().warning(&format!(
                "{func}: the tick at the start time failed on the inputs set during initialization ({}); the outputs keep their start values until fmi2DoStep",
                e.message()
            ));
            return Ok(false);
        }
        for (i, slot) in outputs {
            self.inner.values.slots[i] = slot;
        }
        Ok(true)
    }

    /// One control tick at the inner instance's current time: Event Mode, the
    /// due clocks (and the triggered input clocks), update, Step Mode.
    fn tick(&mut self, due: &[u32]) -> Res {
        let mut vrs: Vec<u32> = due.to_vec();
        vrs.extend_from_slice(&self.triggered);
        let on = vec![true; vrs.len()];
        let r = tick_inner(&mut self.inner, &vrs, &on);
        r.map_err(|s| self.inner_failed(s))
    }

    /// Steps the inner instance to `t`; its `StepResult` (`discard`: the model
    /// stayed at the inner time, which is then the last successful time).
    fn inner_step_to(&mut self, t: f64) -> Res<crate::StepResult> {
        let now = self.inner.time;
        if t - now <= time_tolerance(self.inner.start_time, t) {
            return Ok(crate::StepResult::default());
        }
        let (r, _) = self
            .inner
            .do_step(now, t - now)
            .map_err(|s| self.inner_failed(s))?;
        Ok(r)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Res<fmi2Status> {
        const F: &str = "fmi2DoStep";
        self.require(F, Func2::DoStep)?;
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(self.fail(
                F,
                format!("currentCommunicationPoint {t} and communicationStepSize {h} must be finite, step > 0"),
            ));
        }
        let t_start = self.inner.start_time;
        if (t - self.inner.time).abs() > time_tolerance(t_start, self.inner.time) {
            return Err(self.fail(
                F,
                format!(
                    "currentCommunicationPoint {t} differs from the slave's time {}",
                    self.inner.time
                ),
            ));
        }
        let t_end = t + h;
        let resolution = time_tolerance(t_start, t_end);
        if h <= resolution {
            // the wrapped instance would take the step for no step at all
            return Err(self.fail(
                F,
                format!(
                    "communicationStepSize {h} cannot be represented at t = {t}: it is below the time resolution {resolution:e} s there"
                ),
            ));
        }
        // the ticks this step would run, bounded before any of them runs
        for p in &self.periodic {
            let ticks = ((t_end - p.tick()) / p.period).ceil();
            #[allow(clippy::cast_precision_loss)]
            if ticks > MAX_TICKS_PER_STEP as f64 {
                return Err(self.fail(
                    F,
                    format!(
                        "a step of {h} s from t = {t} holds about {ticks:e} ticks of the clock with interval {} s, more than the {MAX_TICKS_PER_STEP} ticks one fmi2DoStep runs: use shorter communication steps",
                        p.period
                    ),
                ));
            }
        }
        let mut terminate = false;
        loop {
            let next = self
                .periodic
                .iter()
                .map(Periodic::tick)
                .fold(f64::INFINITY, f64::min);
            if next >= t_end - time_tolerance(t_start, t_end) {
                break;
            }
            let r = self.inner_step_to(next)?;
            if r.discard {
                return Ok(self.discarded(r.terminate_simulation));
            }
            terminate |= r.terminate_simulation;
            let tol = time_tolerance(t_start, next);
            let due: Vec<u32> = self
                .periodic
                .iter()
                .filter(|p| (p.tick() - next).abs() <= tol)
                .map(|p| p.vr)
                .collect();
            self.tick(&due)?;
            for p in &mut self.periodic {
                if (p.tick() - next).abs() <= tol {
                    p.next += 1;
                }
            }
        }
        let r = self.inner_step_to(t_end)?;
        if r.discard {
            return Ok(self.discarded(r.terminate_simulation));
        }
        terminate |= r.terminate_simulation;
        // the communication point exactly as the master counts it
        self.inner.time = t_end;
        self.inner.values.set_time(t_end);
        if terminate {
            self.terminated_by_model = true;
            self.logger()
                .warning("fmi2DoStep: the model requests the end of the simulation");
            return Ok(fmi2Discard);
        }
        Ok(fmi2OK)
    }

    /// The status of a discarded step: `fmi2Discard`; when the wrapped instance
    /// ends the run (the same step discarded again), `fmi2GetBooleanStatus(
    /// fmi2Terminated)` answers true from now on, so that an importer that
    /// retries a discarded step (fmpy) stops instead of retrying for ever.
    fn discarded(&mut self, terminate: bool) -> fmi2Status {
        if terminate {
            self.terminated_by_model = true;
        }
        fmi2Discard
    }

    fn terminate(&mut self) -> Res {
        const F: &str = "fmi2Terminate";
        self.require(F, Func2::Terminate)?;
        self.inner.terminate().map_err(|s| self.inner_failed(s))?;
        self.state = State::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> Res {
        const F: &str = "fmi2Reset";
        self.require(F, Func2::Reset)?;
        self.inner.reset().map_err(|s| self.inner_failed(s))?;
        self.state = State::Instantiated;
        self.tolerance = None;
        self.start_time = 0.0;
        self.stop_time = None;
        self.experiment_set = false;
        self.periodic.clear();
        self.triggered.clear();
        self.terminated_by_model = false;
        Ok(())
    }

    /// The instance as a saved state (`None` without a model: fatal state); the
    /// FMI 3 part is the layer's generic snapshot of the wrapped instance.
    fn snapshot(&self) -> Option<Saved<M::State>> {
        Some(Saved {
            state: self.state,
            next_ticks: self.periodic.iter().map(|p| p.next).collect(),
            start_time: self.start_time,
            inner: self.inner.snapshot()?,
        })
    }

    fn restore(&mut self, func: &str, s: &Saved<M::State>) -> Res {
        // the sampling plan of the state (its start time, its parameters), its
        // tick indices checked against its time, before anything changes
        let plan = self
            .plan_of(s)
            .map_err(|e| self.fail(func, format!("FMU state: {e}")))?;
        if let Err(e) = self.inner.restore(func, &s.inner) {
            e.report(self.logger());
            self.state = State::Error;
            return Err(self.fail(func, "the wrapped instance rejected the state"));
        }
        self.state = s.state;
        self.start_time = s.start_time;
        (self.periodic, self.triggered) = plan;
        // a restored state starts a new attempt (as in the wrapped instance)
        self.terminated_by_model = false;
        Ok(())
    }

    /// Checks a saved state's own fields and returns its sampling plan (empty
    /// before initialization ended), the next tick of each periodic clock taken
    /// from the state. Refuses, naming the field: a state the FMU cannot be
    /// restored into (fatal), a start time other than the wrapped instance's, a
    /// next-tick index inconsistent with the state's time (a tick skipped, or one
    /// that would run again).
    fn plan_of(&self, s: &Saved<M::State>) -> Result<(Vec<Periodic>, Vec<u32>), String> {
        if !Func2::GetSetFmuState.allowed_states().contains(&s.state) {
            return Err(format!(
                "state {:?} cannot be restored (allowed: {:?})",
                s.state,
                Func2::GetSetFmuState.allowed_states()
            ));
        }
        let inner_start = s.inner.start_time;
        if s.start_time.to_bits() != inner_start.to_bits() {
            return Err(format!(
                "start time {} differs from the wrapped instance's start time {inner_start}",
                s.start_time
            ));
        }
        let before_init = matches!(s.state, State::Instantiated | State::InitializationMode)
            || (s.state == State::Error && s.next_ticks.is_empty());
        if before_init {
            if !s.next_ticks.is_empty() {
                return Err(format!(
                    "next tick indices {:?} in a state of before the end of initialization",
                    s.next_ticks
                ));
            }
            return Ok((Vec::new(), Vec::new()));
        }
        let info = self.info2.info;
        let slots = &s.inner.slots;
        let (mut periodic, triggered) = sampling_plan(info, s.start_time, |p| {
            match info.index_of(p).and_then(|i| slots.get(i)) {
                Some(Slot::Float64(v)) => v.first().copied(),
                _ => None,
            }
        })?;
        if periodic.len() != s.next_ticks.len() {
            return Err(format!(
                "{} next tick indices for {} periodic clocks",
                s.next_ticks.len(),
                periodic.len()
            ));
        }
        let time = s.inner.time;
        let tol = time_tolerance(s.start_time, time);
        for (p, &n) in periodic.iter_mut().zip(&s.next_ticks) {
            // every tick before `n` ran (it lies before the time), tick `n` did not
            let ran = n == 0 || p.tick_at(n - 1) < time - tol;
            let due = p.tick_at(n) >= time - tol;
            if !(ran && due) {
                return Err(format!(
                    "next tick index {n} of the clock with interval {} s (start time {}, shift {}) is inconsistent with the state's time {time}",
                    p.period, s.start_time, p.shift
                ));
            }
            p.next = n;
        }
        Ok((periodic, triggered))
    }

    fn registered(&self, p: fmi2FMUstate) -> Option<*mut Saved<M::State>> {
        let p = p.cast::<Saved<M::State>>();
        self.states.iter().copied().find(|s| std::ptr::eq(*s, p))
    }

    /// Serialised form: magic, the FMI 2 front end's fields, the wrapped
    /// instance's versioned and checksummed state (`snapshot::encode`), then an
    /// FNV-1a 64 checksum over every byte before it.
    fn serialize(&self, s: &Saved<M::State>) -> Result<Vec<u8>, String> {
        let mut buf = Vec::with_capacity(4096);
        let mut w = Writer(&mut buf);
        w.0.extend_from_slice(STATE_MAGIC);
        w.u8(s.state.to_u8());
        w.f64(s.start_time);
        w.u64(s.next_ticks.len() as u64);
        for n in &s.next_ticks {
            w.u64(*n);
        }
        let inner = crate::snapshot::encode(self.info2.info, &s.inner)?;
        w.bytes(&inner);
        let sum = crate::hash::fnv1a64(&buf, crate::hash::FNV_OFFSET);
        buf.extend_from_slice(&sum.to_le_bytes());
        Ok(buf)
    }

    fn deserialize(&self, bytes: &[u8]) -> Result<Saved<M::State>, String> {
        if bytes.len() < STATE_MAGIC.len() + 8 {
            return Err(format!(
                "{} bytes: too short for an FMI 2 FMU state",
                bytes.len()
            ));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if body[..STATE_MAGIC.len()] != STATE_MAGIC[..] {
            return Err("not a serialized FMI 2 FMU state of this layer".into());
        }
        let mut want = [0u8; 8];
        want.copy_from_slice(sum);
        if crate::hash::fnv1a64(body, crate::hash::FNV_OFFSET) != u64::from_le_bytes(want) {
            return Err("serialized FMI 2 FMU state corrupted: checksum mismatch".into());
        }
        let mut r = Reader(body);
        r.take(8)?;
        let state = State::from_u8(r.u8()?).ok_or("bad state")?;
        let start_time = r.f64()?;
        let n = r.count()?;
        let mut next_ticks = Vec::with_capacity(n.min(16));
        for _ in 0..n {
            next_ticks.push(r.u64()?);
        }
        let inner = crate::snapshot::decode(self.info2.info, r.bytes()?)?;
        r.finish()?;
        let saved = Saved {
            state,
            next_ticks,
            start_time,
            inner,
        };
        self.plan_of(&saved)?;
        Ok(saved)
    }
}

/// One Event Mode of the wrapped FMI 3 instance: activate `vrs`, commit, back
/// to Step Mode.
fn tick_inner<M: Exported2>(inner: &mut Instance<M>, vrs: &[u32], on: &[bool]) -> Res {
    inner.enter_event_mode()?;
    inner.set_clock("fmi2DoStep", vrs, on)?;
    inner.update_discrete_states()?;
    inner.enter_step_mode()
}

// ---------------------------------------------------------------------------
// C-boundary helpers
// ---------------------------------------------------------------------------

/// The instance behind a handle, if it is one of this FMU type.
///
/// # Safety
/// `p` must be null or a pointer returned by `fmi2Instantiate` of this FMU and
/// not yet freed.
unsafe fn check_instance<M: Exported2>(p: fmi2Component) -> Option<*mut Instance2<M>> {
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Instance2<M>>()) {
        return None;
    }
    let info2 = M::info2().ok()?;
    let i = p.cast::<Instance2<M>>();
    // SAFETY: per the contract p points to a live Instance2<M>; magic and table
    // pointer guard against handles of other FMUs.
    unsafe {
        if (*i).magic != MAGIC2 || !std::ptr::eq((*i).info2, info2) {
            return None;
        }
    }
    Some(i)
}

/// Runs `f` on the instance, catching panics.
unsafe fn with_instance<M: Exported2>(
    c: fmi2Component,
    func: &'static str,
    f: impl FnOnce(&mut Instance2<M>) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { check_instance::<M>(c) }) else {
        return fmi2Error;
    };
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: checked above; no concurrent calls on one instance (spec 2.1.5).
        let inst = unsafe { &mut *p };
        f(inst)
    }));
    match r {
        Ok(s) => s,
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panicking closure no longer borrows it.
                let inst = unsafe { &mut *p };
                inst.state = State::Error;
                inst.inner.mode = Mode::Error;
                inst.logger()
                    .error(&format!("{func}: panic inside the FMU: {msg}"));
            }));
            fmi2Error
        }
    }
}

/// A layer error as the FMI 2 status, logged ([`LayerError::report`]).
fn report(e: LayerError, logger: &Logger) -> fmi2Status {
    #[allow(clippy::cast_possible_wrap)]
    let s = e.report(logger) as fmi2Status;
    s
}

/// The status of a result of `i`, its error logged.
fn status<M: Exported2>(r: Res, i: &Instance2<M>) -> fmi2Status {
    match r {
        Ok(()) => fmi2OK,
        Err(e) => report(e, i.logger()),
    }
}

/// `file:` URI of `fmuResourceLocation` to a path (spec 2.1.5): `file:///p`,
/// `file:/p`, `file://localhost/p`, percent-decoded.
fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").map(|r| format!("/{r}")))
        .ok_or_else(|| format!("{uri:?} is not a file: URI"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let h = std::str::from_utf8(&bytes[i + 1..i + 3]).map_err(|e| e.to_string())?;
            out.push(u8::from_str_radix(h, 16).map_err(|_| format!("bad escape %{h} in {uri:?}"))?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out)
        .map(PathBuf::from)
        .map_err(|e| format!("{uri:?}: {e}"))
}

// ---------------------------------------------------------------------------
// The functions of fmi2Functions.h
// ---------------------------------------------------------------------------

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

/// Logs through the importer's callback without an instance.
fn log_without_instance(functions: *const fmi2CallbackFunctions, name: &str, msg: &str) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return;
        }
        // SAFETY: non-null; the importer passes a valid struct (spec 2.1.5).
        let f = unsafe { *functions };
        let env = LogEnv {
            logger: f.logger,
            env: f.componentEnvironment,
            name: CString::new(name.replace('\0', "")).unwrap_or_default(),
        };
        static NONE: [String; 0] = [];
        let env_ptr: *const LogEnv = &env;
        Logger::new(
            Some(trampoline),
            env_ptr.cast_mut().cast::<c_void>(),
            &NONE,
            true,
        )
        .error(msg);
    }));
}

/// `fmi2Instantiate` (spec 2.1.5): NULL, always with a log message saying why,
/// for Model Exchange, a wrong GUID, NULL callbacks, a bad resource location or a
/// failing model.
///
/// # Safety
/// Strings null or NUL-terminated; `functions` null or valid.
pub unsafe fn instantiate<M: Exported2>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    // SAFETY: per the contract.
    let name = unsafe { c_str(instance_name) }.unwrap_or("").to_string();
    let r = catch_unwind(AssertUnwindSafe(|| -> Result<fmi2Component, String> {
        // counted from here: the library's tables stay while it lives
        let live = crate::unload::LiveGuard::new();
        let info2 = M::info2().map_err(|e| format!("the FMU's variable table is invalid: {e}"))?;
        let info = info2.info;
        if functions.is_null() {
            return Err("functions (fmi2CallbackFunctions) is NULL".into());
        }
        if name.is_empty() {
            return Err("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmuType {fmu_type}: this FMU implements only Co-Simulation (fmi2CoSimulation = 1)"
            ));
        }
        // SAFETY: per the contract.
        match unsafe { c_str(guid) } {
            Ok(g) if g == info2.guid => {}
            Ok(g) => {
                return Err(format!(
                    "fmuGUID {g:?} does not match this binary's {:?} (modelDescription.xml of another build?)",
                    info2.guid
                ));
            }
            Err(e) => return Err(format!("fmuGUID: {e}")),
        }
        let resources = if resource_location.is_null() {
            None
        } else {
            // SAFETY: per the contract.
            match unsafe { c_str(resource_location) } {
                Ok("") => None,
                Ok(s) => Some(resource_path(s)?),
                Err(e) => return Err(format!("fmuResourceLocation: {e}")),
            }
        };
        if info.description.needs_resources {
            match &resources {
                None => {
                    return Err(
                        "fmuResourceLocation is NULL but the FMU needs its resources".into(),
                    );
                }
                Some(p) if !p.is_dir() => {
                    return Err(format!(
                        "fmuResourceLocation {p:?} is not an existing directory"
                    ));
                }
                Some(_) => {}
            }
        }
        // SAFETY: checked non-null above.
        let f = unsafe { *functions };
        let log_env = Box::new(LogEnv {
            logger: f.logger,
            env: f.componentEnvironment,
            name: CString::new(name.replace('\0', "")).unwrap_or_default(),
        });
        let env_ptr: *const LogEnv = &*log_env;
        let logger = Logger::new(
            Some(trampoline),
            env_ptr.cast_mut().cast::<c_void>(),
            &info.log_categories,
            logging_on != fmi2False,
        );
        let values = Values::new(info);
        let cx = InstantiateContext {
            instance_name: &name,
            resource_path: resources.as_deref(),
            values: &values,
        };
        let model =
            M::instantiate(&cx).map_err(|e| format!("the model could not be created: {e}"))?;
        let inner = Instance::new(
            info,
            logger,
            CString::new(name.replace('\0', "")).unwrap_or_default(),
            info.needs_event_mode,
            resources,
            model,
            values,
        );
        let inst = Box::new(Instance2::<M> {
            magic: MAGIC2,
            info2,
            state: State::Instantiated,
            inner,
            log_env,
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
            experiment_set: false,
            periodic: Vec::new(),
            triggered: Vec::new(),
            terminated_by_model: false,
            states: Vec::new(),
        });
        inst.logger().event(&format!("fmi2Instantiate: {name:?}"));
        live.keep();
        Ok(Box::into_raw(inst).cast())
    }));
    match r {
        Ok(Ok(p)) => p,
        Ok(Err(msg)) => {
            log_without_instance(functions, &name, &format!("{F}: {msg}; returning NULL"));
            std::ptr::null_mut()
        }
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            log_without_instance(
                functions,
                &name,
                &format!("{F}: panic inside the FMU: {msg}; returning NULL"),
            );
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance and all FMU states it handed out.
///
/// # Safety
/// See the module.
pub unsafe fn free_instance<M: Exported2>(c: fmi2Component) {
    // SAFETY: forwarded.
    let Some(p) = (unsafe { check_instance::<M>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: p came from Box::into_raw in instantiate and is live.
        let mut b = unsafe { Box::from_raw(p) };
        b.magic = 0;
        b.logger().event("fmi2FreeInstance");
        for s in b.states.drain(..) {
            // SAFETY: every registered state came from Box::into_raw.
            drop(unsafe { Box::from_raw(s) });
        }
        drop(b);
    }));
    crate::unload::release_instance();
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module.
pub unsafe fn set_debug_logging<M: Exported2>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            if i.state == State::Fatal {
                return fmi2Error;
            }
            let names = match input(categories, n, "categories") {
                Ok(c) => c,
                Err(e) => return i.refuse(F, e),
            };
            let mut owned = Vec::with_capacity(n);
            for &c in names {
                match c_str(c) {
                    Ok(s) => owned.push(s.to_string()),
                    Err(e) => return i.refuse(F, format!("category: {e}")),
                }
            }
            match i.inner.logger.set_debug_logging(on != fmi2False, &owned) {
                Ok(()) => fmi2OK,
                Err(e) => i.refuse(F, e),
            }
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module.
pub unsafe fn setup_experiment<M: Exported2>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |i| {
            status(
                i.setup_experiment(
                    (tolerance_defined != fmi2False).then_some(tolerance),
                    start_time,
                    (stop_time_defined != fmi2False).then_some(stop_time),
                ),
                i,
            )
        })
    }
}

macro_rules! simple {
    ($(#[$m:meta])* $fn:ident, $name:literal, $method:ident) => {
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe { with_instance::<M>(c, $name, |i| status(i.$method(), i)) }
        }
    };
}

simple!(
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode,
    "fmi2EnterInitializationMode",
    enter_initialization_mode
);
simple!(
    /// `fmi2ExitInitializationMode`: the FMU is then slaveInitialized (Step Mode).
    exit_initialization_mode,
    "fmi2ExitInitializationMode",
    exit_initialization_mode
);
simple!(
    /// `fmi2Terminate`.
    terminate,
    "fmi2Terminate",
    terminate
);
simple!(
    /// `fmi2Reset`: back to instantiated with the start values.
    reset,
    "fmi2Reset",
    reset
);

macro_rules! getter {
    ($(#[$m:meta])* $fn:ident, $name:literal, $t:ty, $method:ident) => {
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe {
                with_instance::<M>(c, $name, |i| {
                    let vrs = match input(vr, nvr, "vr") {
                        Ok(v) => v,
                        Err(e) => return i.refuse($name, e),
                    };
                    let out = match output(value, nvr, "value") {
                        Ok(v) => v,
                        Err(e) => return i.refuse($name, e),
                    };
                    status(i.$method(vrs, out), i)
                })
            }
        }
    };
}

getter!(
    /// `fmi2GetReal`.
    get_real,
    "fmi2GetReal",
    fmi2Real,
    get_real
);
getter!(
    /// `fmi2GetInteger` (Integer and Enumeration scalars).
    get_integer,
    "fmi2GetInteger",
    fmi2Integer,
    get_integer
);
getter!(
    /// `fmi2GetBoolean`.
    get_boolean,
    "fmi2GetBoolean",
    fmi2Boolean,
    get_boolean
);
getter!(
    /// `fmi2GetString`: the pointers stay valid until the value changes or the
    /// instance is freed.
    get_string,
    "fmi2GetString",
    fmi2String,
    get_string
);

macro_rules! setter {
    ($(#[$m:meta])* $fn:ident, $name:literal, $t:ty, $method:ident) => {
        $(#[$m])*
        ///
        /// # Safety
        /// See the module.
        pub unsafe fn $fn<M: Exported2>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe {
                with_instance::<M>(c, $name, |i| {
                    let vrs = match input(vr, nvr, "vr") {
                        Ok(v) => v,
                        Err(e) => return i.refuse($name, e),
                    };
                    let vals = match input(value, nvr, "value") {
                        Ok(v) => v,
                        Err(e) => return i.refuse($name, e),
                    };
                    status(i.$method(vrs, vals), i)
                })
            }
        }
    };
}

setter!(
    /// `fmi2SetReal`: all values are checked (finite unless the variable accepts
    /// non-finite sensor values, min/max) before any is written.
    set_real,
    "fmi2SetReal",
    fmi2Real,
    set_real
);
setter!(
    /// `fmi2SetInteger` (Integer and Enumeration scalars; enumeration values must
    /// be items).
    set_integer,
    "fmi2SetInteger",
    fmi2Integer,
    set_integer
);
setter!(
    /// `fmi2SetBoolean`: only `fmi2True` (1) and `fmi2False` (0).
    set_boolean,
    "fmi2SetBoolean",
    fmi2Boolean,
    set_boolean
);

/// `fmi2SetString`: every pointer must be non-NULL UTF-8.
///
/// # Safety
/// See the module.
pub unsafe fn set_string<M: Exported2>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            let vrs = match input(vr, nvr, "vr") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let ptrs = match input(value, nvr, "value") {
                Ok(v) => v,
                Err(e) => return i.refuse(F, e),
            };
            let mut owned = Vec::with_capacity(nvr);
            for (k, &p) in ptrs.iter().enumerate() {
                match c_str(p) {
                    Ok(s) => owned.push(CString::new(s).unwrap_or_default()),
                    Err(e) => return i.refuse(F, format!("value[{k}]: {e}")),
                }
            }
            status(i.set_string(vrs, owned), i)
        })
    }
}

/// `fmi2GetFMUstate`: a new state, or overwrites `*FMUstate` if it is one of this
/// instance's.
///
/// # Safety
/// See the module.
pub unsafe fn get_fmu_state<M: Exported2>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            if let Err(e) = i.require(F, Func2::GetSetFmuState) {
                return report(e, i.logger());
            }
            if s.is_null() {
                return i.refuse(F, "FMUstate is NULL");
            }
            let Some(snap) = i.snapshot() else {
                return i.refuse(F, "no model (fatal state)");
            };
            let cur = *s;
            if !cur.is_null() {
                return match i.registered(cur) {
                    Some(p) => {
                        *p = snap;
                        fmi2OK
                    }
                    None => i.refuse(F, "*FMUstate is not NULL and not a state of this instance"),
                };
            }
            let p = Box::into_raw(Box::new(snap));
            i.states.push(p);
            *s = p.cast();
            fmi2OK
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See the module.
pub unsafe fn set_fmu_state<M: Exported2>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            if let Err(e) = i.require(F, Func2::GetSetFmuState) {
                return report(e, i.logger());
            }
            let Some(p) = i.registered(s) else {
                return i.refuse(F, "FMUstate is NULL or not a state of this instance");
            };
            let saved = (*p).clone();
            status(i.restore(F, &saved), i)
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL; NULL is ignored.
///
/// # Safety
/// See the module.
pub unsafe fn free_fmu_state<M: Exported2>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            if s.is_null() {
                return i.refuse(F, "FMUstate is NULL");
            }
            let cur = *s;
            if cur.is_null() {
                return fmi2OK;
            }
            let Some(p) = i.registered(cur) else {
                return i.refuse(F, "*FMUstate is not a state of this instance");
            };
            i.states.retain(|x| !std::ptr::eq(*x, p));
            drop(Box::from_raw(p));
            *s = std::ptr::null_mut();
            fmi2OK
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module.
pub unsafe fn serialized_fmu_state_size<M: Exported2>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            let Some(p) = i.registered(s) else {
                return i.refuse(F, "FMUstate is not a state of this instance");
            };
            if size.is_null() {
                return i.refuse(F, "size is NULL");
            }
            match i.serialize(&*p) {
                Ok(d) => {
                    *size = d.len();
                    fmi2OK
                }
                Err(e) => i.refuse(F, e),
            }
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be the size reported.
///
/// # Safety
/// See the module.
pub unsafe fn serialize_fmu_state<M: Exported2>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            let Some(p) = i.registered(s) else {
                return i.refuse(F, "FMUstate is not a state of this instance");
            };
            let data = match i.serialize(&*p) {
                Ok(d) => d,
                Err(e) => return i.refuse(F, e),
            };
            if data.len() != size {
                return i.refuse(
                    F,
                    format!(
                        "size {size} differs from fmi2SerializedFMUstateSize {}",
                        data.len()
                    ),
                );
            }
            let out = match output(bytes.cast::<u8>(), size, "serializedState") {
                Ok(o) => o,
                Err(e) => return i.refuse(F, e),
            };
            out.copy_from_slice(&data);
            fmi2OK
        })
    }
}

/// `fmi2DeSerializeFMUstate`: a new state from bytes of this FMU.
///
/// # Safety
/// See the module.
pub unsafe fn deserialize_fmu_state<M: Exported2>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            if s.is_null() {
                return i.refuse(F, "FMUstate is NULL");
            }
            let data = match input(bytes.cast::<u8>(), size, "serializedState") {
                Ok(d) => d,
                Err(e) => return i.refuse(F, e),
            };
            let saved = match i.deserialize(data) {
                Ok(x) => x,
                Err(e) => return i.refuse(F, format!("invalid serialized state: {e}")),
            };
            let p = Box::into_raw(Box::new(saved));
            i.states.push(p);
            *s = p.cast();
            fmi2OK
        })
    }
}

/// `fmi2DoStep`: runs the ticks inside the step (see the module docs). Never
/// returns `fmi2Pending` (no asynchronous steps).
///
/// # Safety
/// See the module.
pub unsafe fn do_step<M: Exported2>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", |i| match i.do_step(t, h) {
            Ok(s) => s,
            Err(e) => report(e, i.logger()),
        })
    }
}

/// `fmi2CancelStep`: there is never a step in progress.
///
/// # Safety
/// See the module.
pub unsafe fn cancel_step<M: Exported2>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    // SAFETY: forwarded.
    unsafe {
        with_instance::<M>(c, F, |i| {
            i.refuse(F, "fmi2DoStep never returns fmi2Pending: no step to cancel")
        })
    }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is answered with the last step's status
/// (`fmi2OK`, steps are synchronous); `fmi2PendingStatus` gives `fmi2Discard`.
///
/// # Safety
/// See the module.
pub unsafe fn get_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        status_query::<M, _>(
            c,
            "fmi2GetStatus",
            kind,
            (fmi2DoStepStatus, "available (no asynchronous steps)"),
            value,
            |_| fmi2OK,
        )
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// See the module.
pub unsafe fn get_real_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        status_query::<M, _>(
            c,
            "fmi2GetRealStatus",
            kind,
            (fmi2LastSuccessfulTime, "a Real status"),
            value,
            |i| i.inner.time,
        )
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` (the model asked to stop).
///
/// # Safety
/// See the module.
pub unsafe fn get_boolean_status<M: Exported2>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        status_query::<M, _>(
            c,
            "fmi2GetBooleanStatus",
            kind,
            (fmi2Terminated, "a Boolean status"),
            value,
            |i| {
                if i.terminated_by_model {
                    fmi2True
                } else {
                    fmi2False
                }
            },
        )
    }
}

/// One `fmi2Get*Status` query: the value of the one kind this function answers
/// (`supported.0`, read by `read`) into `*value`, or `fmi2Discard` with a log line
/// saying that the kind is not `supported.1`.
///
/// # Safety
/// `value` null or valid for one write; see the module.
unsafe fn status_query<M: Exported2, T>(
    c: fmi2Component,
    func: &'static str,
    kind: fmi2StatusKind,
    supported: (fmi2StatusKind, &str),
    value: *mut T,
    read: impl FnOnce(&Instance2<M>) -> T,
) -> fmi2Status {
    // SAFETY: forwarded; `value` is checked for NULL before the write.
    unsafe {
        with_instance::<M>(c, func, |i| {
            if value.is_null() {
                return i.refuse(func, "value is NULL");
            }
            if kind == supported.0 {
                *value = read(i);
                return fmi2OK;
            }
            i.logger().log(
                crate::abi::fmi3Discard,
                "logStatusDiscard",
                &format!("{func}: status kind {kind} is not {}", supported.1),
            );
            fmi2Discard
        })
    }
}

/// A function this FMU does not provide: `fmi2Error` with a log message saying
/// why (Model Exchange, derivatives, asynchronous status).
///
/// # Safety
/// See the module.
pub unsafe fn unsupported<M: Exported2>(
    c: fmi2Component,
    func: &'static str,
    why: &str,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { with_instance::<M>(c, func, |i| i.refuse(func, why)) }
}

/// The FMU state kinds as C values, for tests: `fmi3OK` and `fmi2OK` agree.
pub const _STATUS_CODES_AGREE: () =
    assert!(fmi3OK as i32 == fmi2OK && fmi3Error as i32 == fmi2Error);
