//! One FMI 2.0 instance: the version-neutral [`Core`] plus the FMI 2.0 state
//! machine (spec 4.2.4) and the sampler of the clocks (see the [module
//! docs](super)).

use std::ffi::CString;

use model_description::{Causality, Initial, Variability};

use super::abi::*;
use super::sampler::Sampler;
use super::table::{Exported2, Info2, Kind, Scalar2};
use crate::boundary::Registry;
use crate::core::Core;
use crate::core::clock::time_tolerance;
use crate::core::codec::{Reader, Writer};
use crate::core::scalar::Scalar;
use crate::core::snapshot::{self, EncodedCache, Snapshot};
use crate::core::table::VarType;
use crate::core::values::Slot;
use crate::error::{Effect, LayerError, Res};
use crate::fnv::{FNV_OFFSET, fnv1a64};

pub(crate) const MAGIC2: u64 = 0x464d_4932_4c41_5952; // "FMI2LAYR"
const STATE_MAGIC: &[u8; 8] = b"FMI2STv1";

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

impl State {
    fn from_u8(x: u8) -> Option<State> {
        use State::*;
        Some(match x {
            0 => Instantiated,
            1 => InitializationMode,
            2 => StepComplete,
            3 => Terminated,
            4 => Error,
            5 => Fatal,
            _ => return None,
        })
    }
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

/// The importer's logger and the data it needs; the layer's logger calls
/// [`super::ffi::trampoline`] with a pointer to this as its environment.
#[derive(Debug)]
pub(crate) struct LogEnv {
    pub(crate) logger: fmi2CallbackLogger,
    pub(crate) env: fmi2ComponentEnvironment,
    pub(crate) name: CString,
}

/// One FMI 2.0 instance. `#[repr(C)]` so the magic is the first field.
#[repr(C)]
pub struct Instance2<M: Exported2> {
    pub(crate) magic: u64,
    pub(crate) info2: &'static Info2,
    pub(crate) core: Core<M>,
    pub(crate) state: State,
    /// Owned here, pointed to by the core's logger.
    pub(crate) log_env: Box<LogEnv>,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
    experiment_set: bool,
    sampler: Sampler,
    pub(crate) terminated_by_model: bool,
    pub(crate) states: Registry<Saved<M::State>>,
}

impl<M: Exported2> std::fmt::Debug for Instance2<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance2")
            .field("state", &self.state)
            .field("core", &self.core)
            .finish_non_exhaustive()
    }
}

/// A saved FMU state: the core's snapshot (the FMI 2.0 state as its state
/// code) and the sampler's next tick indices.
#[derive(Debug, Clone)]
pub struct Saved<S> {
    state: State,
    next_ticks: Vec<u64>,
    start_time: f64,
    core: Snapshot<S>,
    encoded: EncodedCache,
}

impl<M: Exported2> Instance2<M> {
    pub(crate) fn new(info2: &'static Info2, core: Core<M>, log_env: Box<LogEnv>) -> Self {
        Instance2 {
            magic: MAGIC2,
            info2,
            core,
            state: State::Instantiated,
            log_env,
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
            experiment_set: false,
            sampler: Sampler::default(),
            terminated_by_model: false,
            states: Registry::default(),
        }
    }

    /// The error of `func` (logged where it is reported).
    pub(crate) fn fail(&self, func: &str, msg: impl std::fmt::Display) -> LayerError {
        LayerError::error(func, msg)
    }

    /// Applies what a failure of the core does to the state ([`Effect`]).
    fn absorb<T>(&mut self, r: Res<T>) -> Res<T> {
        if let Err(e) = &r {
            match e.effect() {
                Effect::None => {}
                Effect::Error => self.state = State::Error,
                Effect::Fatal => self.state = State::Fatal,
            }
        }
        r
    }

    /// Checks on entry that `func` (of the group `f`) is allowed in the current
    /// state ([`Func2::allowed_states`]).
    pub(crate) fn require(&self, func: &str, f: Func2) -> Res {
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

    fn lookup(&self, func: &str, vr: u32, kind: Kind) -> Res<&'static Scalar2> {
        let info2: &'static Info2 = self.info2;
        let Some(s) = info2.scalar(vr) else {
            return Err(self.fail(func, format!("unknown value reference {vr}")));
        };
        if s.kind == kind || (kind == Kind::Integer && s.kind == Kind::Enumeration) {
            return Ok(s);
        }
        Err(self.fail(
            func,
            format!(
                "value reference {vr} ({:?}) is {}, not {}",
                s.name,
                s.kind.name(),
                kind.name()
            ),
        ))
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
                (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Ok(()),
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

    /// A set of `vrs` (of `kind`) is allowed now: the state, then each
    /// reference resolved and settable.
    fn require_settable(&self, func: &str, vrs: &[u32], kind: Kind) -> Res {
        self.require(func, Func2::SetVariables)?;
        for &vr in vrs {
            self.check_settable(func, self.lookup(func, vr, kind)?)?;
        }
        Ok(())
    }

    /// `fmi2Get*` of `kind`: every reference checked, the outputs evaluated,
    /// then each element read by `read`. No allocation.
    pub(crate) fn get<T>(
        &mut self,
        func: &str,
        vrs: &[u32],
        out: &mut [T],
        kind: Kind,
        read: impl Fn(&Slot, usize) -> Option<T>,
    ) -> Res {
        self.require(func, Func2::GetVariables)?;
        for &vr in vrs {
            self.lookup(func, vr, kind)?;
        }
        if matches!(self.state, State::InitializationMode | State::StepComplete) {
            let r = self.core.evaluate(func);
            self.absorb(r)?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let s = self.lookup(func, vr, kind)?;
            *o = read(&self.core.values.slots[s.var], s.element).ok_or_else(|| {
                self.fail(
                    func,
                    format!("{:?}: storage is not {}", s.name, kind.name()),
                )
            })?;
        }
        Ok(())
    }

    /// `fmi2Set*` of `kind`: every reference resolved and settable, every value
    /// checked by `check`, before `write` writes any. No allocation.
    pub(crate) fn set<T: Copy>(
        &mut self,
        func: &str,
        vrs: &[u32],
        vals: &[T],
        kind: Kind,
        check: impl Fn(&Self, &Scalar2, T) -> Result<(), String>,
        write: impl Fn(&mut Slot, usize, T),
    ) -> Res {
        self.require_settable(func, vrs, kind)?;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let s = self.lookup(func, vr, kind)?;
            check(self, s, x).map_err(|why| self.fail(func, format!("{:?}: {why}", s.name)))?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            let s = self.lookup(func, vr, kind)?;
            write(&mut self.core.values.slots[s.var], s.element, x);
        }
        self.core.dirty = true;
        Ok(())
    }

    /// The check of `fmi2SetReal` and `fmi2SetInteger` (through the same checks
    /// as FMI 3.0: finite, min/max, enumeration items).
    pub(crate) fn check_number(&self, s: &Scalar2, x: f64, int: Option<i32>) -> Result<(), String> {
        let info = self.info2.info;
        let v = &info.variables[s.var];
        match (&self.core.values.slots[s.var], int) {
            (Slot::Float64(_), None) => x.check(v, info),
            (Slot::Int32(_), Some(i)) => i.check(v, info),
            (Slot::Int64(_), Some(i)) => i64::from(i).check(v, info),
            (Slot::UInt64(_), Some(i)) => match u64::try_from(i) {
                Ok(u) => u.check(v, info),
                Err(_) => Err(format!("{i} is negative for an unsigned variable")),
            },
            _ => Err(format!("storage is not {}", s.kind.name())),
        }
    }

    /// `fmi2SetString`, the strings already copied.
    pub(crate) fn set_string(&mut self, func: &str, vrs: &[u32], vals: Vec<CString>) -> Res {
        self.require_settable(func, vrs, Kind::String)?;
        for (&vr, x) in vrs.iter().zip(vals) {
            let s = self.lookup(func, vr, Kind::String)?;
            if let Slot::String(d) = &mut self.core.values.slots[s.var] {
                d[s.element] = x;
            }
        }
        self.core.dirty = true;
        Ok(())
    }

    /// `fmi2SetupExperiment`.
    pub(crate) fn setup_experiment(&mut self, tol: Option<f64>, t0: f64, t1: Option<f64>) -> Res {
        const F: &str = "fmi2SetupExperiment";
        self.require(F, Func2::SetupExperiment)?;
        Core::<M>::check_experiment(F, tol, t0, t1)?;
        (self.tolerance, self.start_time, self.stop_time) = (tol, t0, t1);
        self.experiment_set = true;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub(crate) fn enter_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi2EnterInitializationMode";
        self.require(F, Func2::EnterInitializationMode)?;
        if !self.experiment_set {
            self.core
                .logger
                .event("fmi2EnterInitializationMode without fmi2SetupExperiment: start time 0");
        }
        self.core.start(self.start_time, self.stop_time);
        self.core.logger.event("entered Initialization Mode");
        self.state = State::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the sampling plan, the preview of the
    /// tick at the start time, then slaveInitialized.
    pub(crate) fn exit_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi2ExitInitializationMode";
        self.require(F, Func2::ExitInitializationMode)?;
        let r = self.core.exit_initialization(F);
        self.absorb(r)?;
        self.core.deactivate_clocks();
        let values = &self.core.values;
        match Sampler::plan(self.info2.info, self.start_time, |p| values.f64(p).ok()) {
            Ok(s) => self.sampler = s,
            Err(e) => {
                self.state = State::Error;
                return Err(self.fail(F, e));
            }
        }
        let previewed = self.preview_first_tick(F)?;
        self.state = State::StepComplete;
        self.core.logger.event(&format!(
            "fmi2ExitInitializationMode: {} periodic clock(s) sampled inside fmi2DoStep{}",
            self.sampler.len(),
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
    /// is logged as a warning.
    fn preview_first_tick(&mut self, func: &str) -> Res<bool> {
        let t0 = self.core.time;
        if self.sampler.due_at(t0, time_tolerance(t0, t0)).is_empty() {
            return Ok(false);
        }
        // outputs up to date before the snapshot, so that the restored instance
        // is clean and a get does not recompute (and overwrite) the preview
        let r = self.core.evaluate(func);
        self.absorb(r)?;
        let Some(saved) = self.core.snapshot(0) else {
            return Ok(false);
        };
        let ticked = self
            .core
            .tick(func, self.sampler.due_at(t0, time_tolerance(t0, t0)));
        let info = self.info2.info;
        let outputs: Vec<(usize, Slot)> = if ticked.is_ok() {
            (info.variables.iter().enumerate())
                .filter(|(_, v)| {
                    v.causality == Causality::Output && !matches!(v.ty, VarType::Clock(_))
                })
                .map(|(i, _)| (i, self.core.values.slots[i].clone()))
                .collect()
        } else {
            Vec::new()
        };
        let r = self.core.restore(func, &saved);
        self.absorb(r)?;
        if let Err(e) = ticked {
            self.core.logger.warning(&format!(
                "{func}: the tick at the start time failed on the inputs set during initialization ({}); the outputs keep their start values until fmi2DoStep",
                e.message()
            ));
            return Ok(false);
        }
        for (i, slot) in outputs {
            self.core.values.slots[i] = slot;
        }
        Ok(true)
    }

    /// Steps the core to `t`: its `StepResult` (`discard`: the model stayed at
    /// the core's time, which is then the last successful time).
    fn step_to(&mut self, func: &str, t: f64) -> Res<crate::StepResult> {
        let now = self.core.time;
        if t - now <= time_tolerance(self.core.start_time, t) {
            return Ok(crate::StepResult::default());
        }
        let r = self.core.step(func, now, t - now);
        self.absorb(r)
    }

    /// `fmi2DoStep`: every tick in `[t, t + h)` (see the module docs), the
    /// model stepped between them; `fmi2Discard` for a discarded step or a
    /// model that asks to terminate. No allocation.
    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Res<fmi2Status> {
        const F: &str = "fmi2DoStep";
        self.require(F, Func2::DoStep)?;
        self.core.check_step(F, t, h, "the slave's time")?;
        self.sampler
            .check_ticks(t, h)
            .map_err(|e| self.fail(F, e))?;
        let (t_start, t_end) = (self.core.start_time, t + h);
        let mut terminate = false;
        loop {
            let next = self.sampler.next_tick();
            if next >= t_end - time_tolerance(t_start, t_end) {
                break;
            }
            let r = self.step_to(F, next)?;
            if r.discard {
                return Ok(self.discarded(r.terminate_simulation));
            }
            terminate |= r.terminate_simulation;
            let tol = time_tolerance(t_start, next);
            let r = self.core.tick(F, self.sampler.due_at(next, tol));
            self.absorb(r)?;
            self.sampler.advance(next, tol);
        }
        let r = self.step_to(F, t_end)?;
        if r.discard {
            return Ok(self.discarded(r.terminate_simulation));
        }
        // the communication point exactly as the master counts it
        self.core.set_time(t_end);
        if terminate || r.terminate_simulation {
            self.terminated_by_model = true;
            self.core
                .logger
                .warning("fmi2DoStep: the model requests the end of the simulation");
            return Ok(fmi2Discard);
        }
        Ok(fmi2OK)
    }

    /// The status of a discarded step: `fmi2Discard`; when the core ends the
    /// run (the same step discarded again), `fmi2GetBooleanStatus(
    /// fmi2Terminated)` answers true from now on, so that an importer that
    /// retries a discarded step (fmpy) stops instead of retrying for ever.
    fn discarded(&mut self, terminate: bool) -> fmi2Status {
        self.terminated_by_model |= terminate;
        fmi2Discard
    }

    /// `fmi2Terminate`.
    pub(crate) fn terminate(&mut self) -> Res {
        self.require("fmi2Terminate", Func2::Terminate)?;
        self.state = State::Terminated;
        self.core.logger.event("terminated");
        Ok(())
    }

    /// `fmi2Reset`: back to instantiated with the start values.
    pub(crate) fn reset(&mut self) -> Res {
        const F: &str = "fmi2Reset";
        self.require(F, Func2::Reset)?;
        let r = self.core.reset(F);
        self.absorb(r)?;
        self.state = State::Instantiated;
        (self.tolerance, self.start_time, self.stop_time) = (None, 0.0, None);
        self.experiment_set = false;
        self.sampler = Sampler::default();
        self.terminated_by_model = false;
        Ok(())
    }

    /// The instance as a saved state.
    pub(crate) fn save(&self, func: &str) -> Res<Saved<M::State>> {
        self.require(func, Func2::GetSetFmuState)?;
        let core = (self.core.snapshot(self.state as u8))
            .ok_or_else(|| self.fail(func, "no model (fatal state)"))?;
        Ok(Saved {
            state: self.state,
            next_ticks: self.sampler.next_ticks(),
            start_time: self.start_time,
            core,
            encoded: EncodedCache::default(),
        })
    }

    /// Restores a saved state, its own fields checked first.
    pub(crate) fn restore(&mut self, func: &str, s: &Saved<M::State>) -> Res {
        self.require(func, Func2::GetSetFmuState)?;
        let sampler = (self.plan_of(s)).map_err(|e| self.fail(func, format!("FMU state: {e}")))?;
        if let Err(e) = self.core.restore(func, &s.core) {
            e.report(&self.core.logger);
            self.state = State::Error;
            return Err(self.fail(func, "the model rejected the state"));
        }
        self.state = s.state;
        self.start_time = s.start_time;
        self.sampler = sampler;
        // a restored state starts a new attempt (as in the core)
        self.terminated_by_model = false;
        Ok(())
    }

    /// Checks a saved state's own fields and returns its sampling plan (empty
    /// before initialization ended). Refuses, naming the field: a state the FMU
    /// cannot be restored into (fatal), a state code of the core's part other
    /// than the state, a start time other than the core's, a
    /// next-tick index inconsistent with the state's time (a tick skipped, or
    /// one that would run again).
    fn plan_of(&self, s: &Saved<M::State>) -> Result<Sampler, String> {
        let allowed = Func2::GetSetFmuState.allowed_states();
        if !allowed.contains(&s.state) {
            return Err(format!(
                "state {:?} cannot be restored (allowed: {allowed:?})",
                s.state
            ));
        }
        match State::from_u8(s.core.phase()) {
            None => return Err(format!("bad mode {} of the core's part", s.core.phase())),
            Some(m) if m != s.state => {
                return Err(format!(
                    "mode {m:?} of the core's part differs from the state {:?}",
                    s.state
                ));
            }
            Some(_) => {}
        }
        let info = self.info2.info;
        let core_start = s.core.start_time();
        if s.start_time.to_bits() != core_start.to_bits() {
            return Err(format!(
                "start time {} differs from the core's start time {core_start}",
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
            return Ok(Sampler::default());
        }
        Sampler::plan(info, s.start_time, |p| s.core.f64_of(info, p))?.with_next_ticks(
            &s.next_ticks,
            s.start_time,
            s.core.time(),
        )
    }

    /// Serialised form: magic, the state, the start time, the next tick
    /// indices, the core's versioned and checksummed snapshot
    /// ([`snapshot::encode`]), then an FNV-1a 64 checksum over every byte
    /// before it. Encoded once per saved state.
    pub(crate) fn encoded<'a>(&self, s: &'a Saved<M::State>) -> Result<&'a [u8], String> {
        s.encoded.get_or_try_init(|| {
            let mut buf = Vec::with_capacity(4096);
            let mut w = Writer(&mut buf);
            w.0.extend_from_slice(STATE_MAGIC);
            w.u8(s.state as u8);
            w.f64(s.start_time);
            w.u64(s.next_ticks.len() as u64);
            s.next_ticks.iter().for_each(|n| w.u64(*n));
            w.bytes(&snapshot::encode(self.info2.info, &s.core)?);
            let sum = fnv1a64(&buf, FNV_OFFSET);
            buf.extend_from_slice(&sum.to_le_bytes());
            Ok(buf)
        })
    }

    /// A saved state from its serialised form, checked as [`Instance2::restore`]
    /// would.
    pub(crate) fn decode(&self, bytes: &[u8]) -> Result<Saved<M::State>, String> {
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
        if fnv1a64(body, FNV_OFFSET) != u64::from_le_bytes(want) {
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
        let core = snapshot::decode(self.info2.info, r.bytes()?)?;
        r.finish()?;
        let saved = Saved {
            state,
            next_ticks,
            start_time,
            core,
            encoded: EncodedCache::default(),
        };
        if let Some(v) = saved.core.active_clock(self.info2.info) {
            return Err(format!(
                "clock {:?} is active (FMI 2.0 has no Event Mode)",
                v.name
            ));
        }
        self.plan_of(&saved)?;
        Ok(saved)
    }
}
