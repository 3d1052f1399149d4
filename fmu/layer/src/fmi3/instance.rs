//! One FMU instance and the Co-Simulation state machine (spec 2.3 "Common states"
//! and 4.2 "Co-Simulation API", figure "Calling sequence of Co-Simulation").
//!
//! An [`Instance`] is the version-neutral [`Core`] (time, values, clocks, the
//! model) plus the FMI 3.0 mode. Every operation first checks the mode against
//! the one table of allowed modes per function ([`Func::allowed_modes`]), then
//! runs on the core; a call in the wrong mode, or with bad arguments, returns
//! `fmi3Error` with a log message and changes nothing. Errors of model code
//! (and panics, see `crate::boundary`) put the instance into
//! [`Mode::Error`], from which only `fmi3Reset`, `fmi3SetFMUState`, getters,
//! `fmi3Terminate` and `fmi3FreeInstance` lead on.

use std::ffi::CString;

use crate::abi::*;
use crate::boundary::Registry;
use crate::core::Core;
use crate::core::scalar::Scalar;
use crate::core::snapshot::Snapshot;
use crate::core::table::{ModelInfo, VarType, Variable};
use crate::core::values::{Slot, copy_values};
use crate::error::{Effect, LayerError, Res};
use crate::model::{DiscreteStatesUpdate, Exported, StepResult};
use model_description::{Causality, Variability};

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
    /// Every function group, in declaration order (`Func::ALL[i] as usize == i`).
    pub const ALL: [Func; 15] = [
        Func::GetVariables,
        Func::SetVariables,
        Func::GetClock,
        Func::SetClock,
        Func::GetIntervalOrShift,
        Func::SetIntervalOrShift,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::EnterEventMode,
        Func::UpdateDiscreteStates,
        Func::EnterStepMode,
        Func::DoStep,
        Func::Terminate,
        Func::Reset,
        Func::GetSetFmuState,
    ];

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

    /// [`Func::allowed_modes`] as a bit set (bit `Mode::to_u8` per mode),
    /// computed at compile time.
    #[inline(always)]
    pub const fn allowed_mask(self) -> u8 {
        const fn mask(f: Func) -> u8 {
            let modes = f.allowed_modes();
            let mut m = 0u8;
            let mut i = 0;
            while i < modes.len() {
                m |= 1 << modes[i] as u8;
                i += 1;
            }
            m
        }
        const MASKS: [u8; Func::ALL.len()] = {
            let mut masks = [0u8; Func::ALL.len()];
            let mut i = 0;
            while i < Func::ALL.len() {
                masks[Func::ALL[i] as usize] = mask(Func::ALL[i]);
                i += 1;
            }
            masks
        };
        MASKS[self as usize]
    }
}

/// An FMU instance: the core and the FMI 3.0 mode. `#[repr(C)]` so the magic
/// is the first field.
#[repr(C)]
pub struct Instance<M: Exported> {
    pub(crate) magic: u64,
    pub(crate) core: Core<M>,
    pub(crate) mode: Mode,
    pub(crate) event_mode_used: bool,
    /// The warning that an output clock ticked without Event Mode was logged.
    lost_clock_warned: bool,
    /// FMU states handed out and not yet freed.
    pub(crate) states: Registry<Snapshot<M::State>>,
}

impl<M: Exported> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("core", &self.core)
            .field("mode", &self.mode)
            .finish_non_exhaustive()
    }
}

impl<M: Exported> Instance<M> {
    pub(crate) fn new(core: Core<M>, event_mode_used: bool) -> Self {
        Instance {
            magic: MAGIC,
            core,
            mode: Mode::Instantiated,
            event_mode_used,
            lost_clock_warned: false,
            states: Registry::default(),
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

    /// `nValues` must equal the number of elements of the variables named.
    fn check_count(&self, func: &str, total: usize, n_values: usize) -> Res {
        if total == n_values {
            return Ok(());
        }
        Err(self.fail(
            func,
            format!("nValues = {n_values} but the variables have {total} elements"),
        ))
    }

    /// Refuses a call at the C boundary: logs the error of `func` and returns
    /// `fmi3Error`.
    pub(crate) fn refuse(&self, func: &str, msg: impl std::fmt::Display) -> fmi3Status {
        self.fail(func, msg).report(&self.core.logger)
    }

    /// Checks on entry that `func` (of the group `f`) is allowed in the current
    /// mode ([`Func::allowed_modes`], as a bit set: a test, not a search, on
    /// every call).
    #[inline(always)]
    pub(crate) fn require(&self, func: &str, f: Func) -> Res {
        if f.allowed_mask() & (1 << self.mode.to_u8()) != 0 {
            return Ok(());
        }
        self.refuse_mode(func, f)
    }

    /// The refusal of [`Instance::require`].
    #[cold]
    #[inline(never)]
    fn refuse_mode(&self, func: &str, f: Func) -> Res {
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

    /// Applies what a failure of the core does to the mode ([`Effect`]).
    pub(crate) fn absorb<T>(&mut self, r: Res<T>) -> Res<T> {
        if let Err(e) = &r {
            match e.effect() {
                Effect::None => {}
                Effect::Error => self.mode = Mode::Error,
                Effect::Fatal => self.mode = Mode::Fatal,
            }
        }
        r
    }

    /// Re-evaluates the outputs if they are out of date and the mode has
    /// outputs (Initialization, Event and Step Mode).
    pub(crate) fn evaluate_if_dirty(&mut self, func: &str) -> Res {
        if matches!(
            self.mode,
            Mode::InitializationMode | Mode::EventMode | Mode::StepMode
        ) {
            let r = self.core.evaluate(func);
            self.absorb(r)?;
        }
        Ok(())
    }

    /// May variable `v` be read now? (spec 2.2.8: clocked variables only while a
    /// clock of theirs is active in Event Mode, never in Step Mode).
    fn check_gettable(&self, func: &str, v: &Variable) -> Res {
        if v.clocks.is_empty() {
            return Ok(());
        }
        match self.mode {
            Mode::EventMode if !self.core.clocked_active(v) => Err(self.fail(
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
    #[inline(always)]
    fn check_settable(&self, func: &str, v: &Variable) -> Res {
        let m = self.mode;
        let deny = |why: &str| Err(self.cannot_set(func, v, why));
        if v.variability == Variability::Constant {
            return deny("it is constant");
        }
        match v.causality {
            Causality::Input => match m {
                Mode::Instantiated | Mode::InitializationMode => Ok(()),
                Mode::EventMode => {
                    if !v.clocks.is_empty() && !self.core.clocked_active(v) {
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

    /// The refusal of [`Instance::check_settable`].
    #[cold]
    #[inline(never)]
    fn cannot_set(&self, func: &str, v: &Variable, why: &str) -> LayerError {
        self.fail(func, format!("cannot set {:?}: {why}", v.name))
    }

    /// Validates the references of a get or set and returns the total number of
    /// elements (spec 2.2.6.2: `nValues` is the sum of the sizes). `len` is the
    /// number of elements of a slot of the wanted type (`None`: another type);
    /// a slot holds exactly its variable's elements (the table's start values,
    /// the fixed-length writes of the model and the checked shapes of a
    /// restored state keep it so), so its length is the variable's size.
    fn check_refs(
        &self,
        func: &str,
        vrs: &[u32],
        len: impl Fn(&Slot) -> Option<usize>,
        type_name: &str,
        set: bool,
    ) -> Res<usize> {
        let info = self.core.info;
        let mut total = 0usize;
        for &vr in vrs {
            let Some(i) = info.index_of(vr) else {
                return Err(self.core.unknown(func, vr));
            };
            let v = &info.variables[i];
            let Some(n) = len(&self.core.values.slots[i]) else {
                return Err(self.fail(
                    func,
                    format!(
                        "value reference {vr} ({:?}) is {}, not {type_name}",
                        v.name,
                        v.ty.name()
                    ),
                ));
            };
            if set {
                self.check_settable(func, v)?;
            } else if !v.clocks.is_empty() {
                self.check_gettable(func, v)?;
            }
            total += n;
        }
        Ok(total)
    }

    /// Indices of references that [`Instance::check_refs`] accepted (no allocation:
    /// the numeric gets and sets run every tick). Borrows only the static table, so
    /// the loop over them may write the instance's values.
    fn indices<'a>(&self, vrs: &'a [u32]) -> impl Iterator<Item = usize> + 'a {
        let info = self.core.info;
        vrs.iter().filter_map(move |&vr| info.index_of(vr))
    }

    /// `fmi3Get{Float64,...}` (spec 2.2.6.2).
    pub fn get_numeric<T: Scalar>(&mut self, func: &str, vrs: &[u32], out: &mut [T]) -> Res {
        self.require(func, Func::GetVariables)?;
        if !self.needs_evaluation() && self.copy_up_to_date(vrs, out) {
            return Ok(());
        }
        let total = self.check_refs(func, vrs, |s| T::slice(s).map(<[T]>::len), T::NAME, false)?;
        self.check_count(func, total, out.len())?;
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Some(src) = T::slice(&self.core.values.slots[i]) {
                copy_values(&mut out[k..k + src.len()], src);
                k += src.len();
            }
        }
        Ok(())
    }

    /// Whether a get would evaluate the outputs first ([`Instance::evaluate_if_dirty`]).
    fn needs_evaluation(&self) -> bool {
        self.core.dirty
            && matches!(
                self.mode,
                Mode::InitializationMode | Mode::EventMode | Mode::StepMode
            )
    }

    /// A get of outputs that are up to date in one pass, checking while it
    /// copies: `false` (the values in `out` then undefined) at the first
    /// reference the checked path would look at more closely (unknown, of
    /// another type, clocked) or if the sizes do not add up to `out`; that path
    /// then answers the call (its refusal, or the values of a clocked
    /// variable that may be read now).
    fn copy_up_to_date<T: Scalar>(&self, vrs: &[u32], out: &mut [T]) -> bool {
        let info = self.core.info;
        let mut k = 0;
        for &vr in vrs {
            let Some(i) = info.index_of(vr) else {
                return false;
            };
            if !info.variables[i].clocks.is_empty() {
                return false;
            }
            let Some(src) = T::slice(&self.core.values.slots[i]) else {
                return false;
            };
            let Some(dst) = out.get_mut(k..k + src.len()) else {
                return false;
            };
            copy_values(dst, src);
            k += src.len();
        }
        k == out.len()
    }

    /// `fmi3Set{Float64,...}` (spec 2.2.6.2): all values are checked (finite,
    /// within min/max, enumeration items) before any is written.
    pub fn set_numeric<T: Scalar>(&mut self, func: &str, vrs: &[u32], vals: &[T]) -> Res {
        self.require(func, Func::SetVariables)?;
        let total = self.check_refs(func, vrs, |s| T::slice(s).map(<[T]>::len), T::NAME, true)?;
        self.check_count(func, total, vals.len())?;
        let info = self.core.info;
        let mut k = 0;
        for i in self.indices(vrs) {
            let v = &info.variables[i];
            let n = T::slice(&self.core.values.slots[i]).map_or(0, <[T]>::len);
            if let Err(why) = T::check_all(&vals[k..k + n], v, info) {
                return Err(self.fail(func, format!("{:?}: {why}", v.name)));
            }
            k += n;
        }
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Some(dst) = T::slice_mut(&mut self.core.values.slots[i]) {
                let n = dst.len();
                copy_values(dst, &vals[k..k + n]);
                k += n;
            }
        }
        self.core.dirty = true;
        Ok(())
    }

    /// `fmi3GetString`: the pointers stay valid until the value changes or the
    /// instance is freed.
    pub fn get_string(&mut self, func: &str, vrs: &[u32], out: &mut [fmi3String]) -> Res {
        self.require(func, Func::GetVariables)?;
        let total = self.check_refs(func, vrs, string_len, "String", false)?;
        self.check_count(func, total, out.len())?;
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Slot::String(v) = &self.core.values.slots[i] {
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
        let total = self.check_refs(func, vrs, string_len, "String", true)?;
        self.check_count(func, total, vals.len())?;
        let mut it = vals.into_iter();
        for i in self.indices(vrs) {
            if let Slot::String(v) = &mut self.core.values.slots[i] {
                for dst in v.iter_mut() {
                    if let Some(s) = it.next() {
                        *dst = s;
                    }
                }
            }
        }
        self.core.dirty = true;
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
        let total = self.check_refs(func, vrs, binary_len, "Binary", false)?;
        self.check_count(func, total, out.len())?;
        self.evaluate_if_dirty(func)?;
        let mut k = 0;
        for i in self.indices(vrs) {
            if let Slot::Binary(v) = &self.core.values.slots[i] {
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
        let total = self.check_refs(func, vrs, binary_len, "Binary", true)?;
        self.check_count(func, total, vals.len())?;
        let mut k = 0;
        for i in self.indices(vrs) {
            let v = &self.core.info.variables[i];
            let n = match &self.core.values.slots[i] {
                Slot::Binary(b) => b.len(),
                _ => 0,
            };
            if let VarType::Binary {
                max_size: Some(m), ..
            } = v.ty
            {
                for b in &vals[k..k + n] {
                    if b.len() > m {
                        return Err(self.fail(
                            func,
                            format!("{:?}: {} bytes exceed maxSize {m}", v.name, b.len()),
                        ));
                    }
                }
            }
            k += n;
        }
        let mut it = vals.into_iter();
        for i in self.indices(vrs) {
            if let Slot::Binary(v) = &mut self.core.values.slots[i] {
                for dst in v.iter_mut() {
                    if let Some(b) = it.next() {
                        *dst = b;
                    }
                }
            }
        }
        self.core.dirty = true;
        Ok(())
    }

    /// `fmi3GetClock` (spec 2.2.8.5): Event Mode; output clocks report whether the
    /// FMU ticked them, input clocks their current state.
    pub fn get_clock(&mut self, func: &str, vrs: &[u32], out: &mut [fmi3Clock]) -> Res {
        self.require(func, Func::GetClock)?;
        for &vr in vrs {
            self.core.clock_index(func, vr)?;
        }
        self.evaluate_if_dirty(func)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = self.core.clock_index(func, vr)?;
            out[k] = matches!(self.core.values.slots[i], Slot::Clock { active: true, .. });
        }
        Ok(())
    }

    /// `fmi3SetClock` (spec 2.2.8.5): Event Mode, input clocks only; a periodic
    /// clock ticks at most once per Event Mode.
    pub fn set_clock(&mut self, func: &str, vrs: &[u32], vals: &[fmi3Clock]) -> Res {
        self.require(func, Func::SetClock)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, spec) = self.core.clock_index(func, vr)?;
            let v = &self.core.info.variables[i];
            if v.causality != Causality::Input {
                return Err(self.fail(func, format!("{:?} is not an input clock", v.name)));
            }
            if let Slot::Clock {
                ticked: true,
                active: false,
            } = self.core.values.slots[i]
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
        for (&vr, &on) in vrs.iter().zip(vals) {
            let (i, _) = self.core.clock_index(func, vr)?;
            self.core.set_clock_at(i, on);
        }
        self.core.dirty = true;
        Ok(())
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
            let (i, spec) = self.core.clock_index(func, vr)?;
            vals.push((i, self.core.interval_of(func, i, spec)?));
        }
        for (k, (i, x)) in vals.into_iter().enumerate() {
            out[k] = x;
            qualifiers[k] = if self.core.clocks[i].reported == Some(x) {
                fmi3IntervalUnchanged
            } else {
                fmi3IntervalChanged
            };
            self.core.clocks[i].reported = Some(x);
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
            let (i, spec) = self.core.clock_index(func, vr)?;
            let Some(r) = spec.resolution else {
                return Err(self.fail(
                    func,
                    format!(
                        "clock {:?} does not support fractions",
                        self.core.info.variables[i].name
                    ),
                ));
            };
            let x = self.core.interval_of(func, i, spec)?;
            vals.push((i, x, r));
        }
        for (k, (i, x, r)) in vals.into_iter().enumerate() {
            counters[k] = to_counter(x, r);
            resolutions[k] = r;
            qualifiers[k] = if self.core.clocks[i].reported == Some(x) {
                fmi3IntervalUnchanged
            } else {
                fmi3IntervalChanged
            };
            self.core.clocks[i].reported = Some(x);
        }
        Ok(())
    }

    /// `fmi3GetShiftDecimal` (spec 2.2.9.4).
    pub fn get_shift_decimal(&mut self, func: &str, vrs: &[u32], out: &mut [f64]) -> Res {
        self.require(func, Func::GetIntervalOrShift)?;
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let (i, spec) = self.core.clock_index(func, vr)?;
            vals.push(self.core.shift_of(func, i, spec)?);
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
            let (i, spec) = self.core.clock_index(func, vr)?;
            let Some(r) = spec.resolution else {
                return Err(self.fail(
                    func,
                    format!(
                        "clock {:?} does not support fractions",
                        self.core.info.variables[i].name
                    ),
                ));
            };
            vals.push((to_counter(self.core.shift_of(func, i, spec)?, r), r));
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
        self.set_clock_settings(func, vrs, intervals, "interval")
    }

    /// `fmi3SetShiftDecimal` / `Fraction` (spec 2.2.9.4).
    pub fn set_shifts(&mut self, func: &str, vrs: &[u32], shifts: &[f64]) -> Res {
        self.set_clock_settings(func, vrs, shifts, "shift")
    }

    /// Sets the intervals or shifts (`what`) of `fixed` clocks, all checked
    /// before any is written.
    fn set_clock_settings(&mut self, func: &str, vrs: &[u32], xs: &[f64], what: &str) -> Res {
        self.require(func, Func::SetIntervalOrShift)?;
        for (&vr, &x) in vrs.iter().zip(xs) {
            let (i, _) = self.core.clock_index(func, vr)?;
            self.core.check_clock_setting(func, i, what, x)?;
        }
        for (&vr, &x) in vrs.iter().zip(xs) {
            let (i, _) = self.core.clock_index(func, vr)?;
            let c = &mut self.core.clocks[i];
            if what == "shift" {
                c.shift = Some(x);
            } else {
                c.interval = Some(x);
            }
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
        Core::<M>::check_experiment(F, tolerance, start_time, stop_time)?;
        self.core.start(start_time, stop_time);
        self.mode = Mode::InitializationMode;
        self.core.logger.event("entered Initialization Mode");
        Ok(())
    }

    /// `fmi3ExitInitializationMode` (spec 2.3.3): to Event Mode when
    /// `eventModeUsed`, else to Step Mode (spec 4.2).
    pub fn exit_initialization_mode(&mut self) -> Res {
        const F: &str = "fmi3ExitInitializationMode";
        self.require(F, Func::ExitInitializationMode)?;
        let r = self.core.exit_initialization(F);
        self.absorb(r)?;
        self.mode = if self.event_mode_used {
            Mode::EventMode
        } else {
            Mode::StepMode
        };
        self.core
            .logger
            .event(&format!("exited Initialization Mode into {:?}", self.mode));
        Ok(())
    }

    /// `fmi3EnterEventMode` (spec 4.2.5): Step Mode to Event Mode, only with
    /// `eventModeUsed`.
    pub fn enter_event_mode(&mut self) -> Res {
        const F: &str = "fmi3EnterEventMode";
        self.require(F, Func::EnterEventMode)?;
        if !self.event_mode_used {
            return Err(self.fail(F, "the instance was created with eventModeUsed = false"));
        }
        self.core.reset_ticks();
        self.mode = Mode::EventMode;
        self.core.dirty = true;
        let t = self.core.time;
        self.core
            .logger
            .event_with(|| format!("entered Event Mode at t = {t}"));
        Ok(())
    }

    /// `fmi3UpdateDiscreteStates` (spec 2.3.5): commits clocked states, then
    /// deactivates all clocks.
    pub fn update_discrete_states(&mut self) -> Res<DiscreteStatesUpdate> {
        const F: &str = "fmi3UpdateDiscreteStates";
        self.require(F, Func::UpdateDiscreteStates)?;
        let r = self.core.update_discrete_states(F);
        self.absorb(r)
    }

    /// `fmi3EnterStepMode` (spec 4.2.5).
    pub fn enter_step_mode(&mut self) -> Res {
        const F: &str = "fmi3EnterStepMode";
        self.require(F, Func::EnterStepMode)?;
        self.core.deactivate_clocks();
        self.mode = Mode::StepMode;
        let t = self.core.time;
        self.core
            .logger
            .event_with(|| format!("entered Step Mode at t = {t}"));
        Ok(())
    }

    /// `fmi3DoStep` (spec 4.2.4): a step over a tick of a periodic input clock
    /// is taken with a warning.
    pub fn do_step(&mut self, current: f64, h: f64) -> Res<(StepResult, fmi3Status)> {
        const F: &str = "fmi3DoStep";
        self.require(F, Func::DoStep)?;
        self.core.check_step(F, current, h, "the instance time")?;
        let mut status = fmi3OK;
        if let Some((name, tick)) = self.core.tick_inside(current, current + h) {
            self.core.logger.warning(&format!(
                "fmi3DoStep from {current} by {h} steps over tick t = {tick} of periodic clock {name:?}"
            ));
            status = fmi3Warning;
        }
        let r = self.core.step(F, current, h);
        let mut r = self.absorb(r)?;
        if r.discard {
            return Ok((r, fmi3Discard));
        }
        if !self.event_mode_used {
            if r.event_handling_needed && self.core.values.any_clock_active() {
                // an output clock (a bus terminal's Tx) ticked, but this instance
                // never enters Event Mode: what it clocks cannot be read
                if !self.lost_clock_warned {
                    self.lost_clock_warned = true;
                    self.core.logger.warning(
                        "an output clock ticked in fmi3DoStep, but the instance was created with \
                         eventModeUsed = false, so its clocked outputs cannot be read (not logged again); \
                         instantiate with eventModeUsed = fmi3True to use them",
                    );
                }
                self.core.deactivate_clocks();
            }
            r.event_handling_needed = false;
        }
        Ok((r, status))
    }

    /// `fmi3Terminate` (spec 2.3.6).
    pub fn terminate(&mut self) -> Res {
        const F: &str = "fmi3Terminate";
        self.require(F, Func::Terminate)?;
        self.mode = Mode::Terminated;
        self.core.logger.event("terminated");
        Ok(())
    }

    /// `fmi3Reset` (spec 2.3.7): back to Instantiated with start values.
    pub fn reset(&mut self) -> Res {
        const F: &str = "fmi3Reset";
        self.require(F, Func::Reset)?;
        let r = self.core.reset(F);
        self.absorb(r)?;
        self.mode = Mode::Instantiated;
        Ok(())
    }

    /// The instance as a snapshot (`None` without a model: fatal state): the
    /// core's, with the mode as its state code.
    pub fn snapshot(&self) -> Option<Snapshot<M::State>> {
        self.core.snapshot(self.mode.to_u8())
    }

    /// Checks what a saved state says about the mode: one an instance can be
    /// restored into (never the fatal state), clocks active only in Event Mode.
    pub(crate) fn check_phase(info: &ModelInfo, s: &Snapshot<M::State>) -> Result<Mode, String> {
        let mode = Mode::from_u8(s.phase).ok_or("bad mode")?;
        let allowed = Func::GetSetFmuState.allowed_modes();
        if !allowed.contains(&mode) {
            return Err(format!(
                "mode {mode:?} cannot be restored (allowed: {allowed:?})"
            ));
        }
        if mode != Mode::EventMode
            && let Some(v) = s.active_clock(info)
        {
            return Err(format!(
                "clock {:?} is active outside Event Mode ({mode:?})",
                v.name
            ));
        }
        Ok(mode)
    }

    /// Restores a snapshot (one of this instance's, or a decoded one, checked
    /// by [`Instance::check_phase`]); a state the model refuses puts the
    /// instance into the error state.
    pub fn restore(&mut self, func: &str, s: &Snapshot<M::State>) -> Res {
        let mode = Mode::from_u8(s.phase)
            .ok_or_else(|| self.fail(func, format!("FMU state: bad mode {}", s.phase)))?;
        let r = self.core.restore(func, s);
        self.absorb(r)?;
        self.mode = mode;
        Ok(())
    }
}

/// `round(x * r)` as a counter of `1/r` ticks.
fn to_counter(x: f64, r: u64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let c = (x * r as f64).round() as u64;
    c
}

/// The number of strings a String slot holds (`None`: another type).
fn string_len(s: &Slot) -> Option<usize> {
    match s {
        Slot::String(v) => Some(v.len()),
        _ => None,
    }
}

/// The number of values a Binary slot holds (`None`: another type).
fn binary_len(s: &Slot) -> Option<usize> {
    match s {
        Slot::Binary(v) => Some(v.len()),
        _ => None,
    }
}

#[cfg(test)]
mod tests;
