//! The FMI 2.0 sampler: the periodic input clocks (and the triggered input
//! clocks) of a model ticked inside `fmi2DoStep`, with buffers allocated when
//! the plan is made, so that a step with ticks allocates nothing.

use model_description::Causality;

use crate::core::clock::time_tolerance;
use crate::core::table::{ModelInfo, VarType};

/// The most clock ticks one `fmi2DoStep` runs: a longer step (say 1e5 s, or
/// 1e300 s, at a sample period of 3 ms) is refused at once with `fmi2Error`
/// and a log line, the instance unchanged, instead of running for hours. With
/// the smallest `sample_period` of the controller (1e-5 s) that is a step of
/// 1 s; at the default 3 ms, 300 s.
pub const MAX_TICKS_PER_STEP: u64 = 100_000;

/// A periodic input clock, sampled inside `fmi2DoStep`.
#[derive(Debug, Clone)]
pub(crate) struct Periodic {
    vr: u32,
    /// The shift of the clock (its first tick is at the start time + shift).
    shift: f64,
    t0: f64,
    period: f64,
    /// Index of the next tick.
    pub(crate) next: u64,
}

impl Periodic {
    /// The time of the next tick.
    pub(crate) fn tick(&self) -> f64 {
        self.tick_at(self.next)
    }

    /// The time of tick `k`.
    #[allow(clippy::cast_precision_loss)]
    fn tick_at(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.period
    }
}

/// The sampling plan of a run and the buffer of the clocks due at a tick.
#[derive(Debug, Clone, Default)]
pub(crate) struct Sampler {
    pub(crate) periodic: Vec<Periodic>,
    triggered: Vec<u32>,
    /// The clocks of the current tick (capacity: every input clock).
    due: Vec<u32>,
}

impl Sampler {
    /// The plan for a run started at `start_time`, from the parameter values
    /// `value` (the instance's, or a saved state's); every tick index 0.
    pub(crate) fn plan(
        info: &ModelInfo,
        start_time: f64,
        value: impl Fn(u32) -> Option<f64>,
    ) -> Result<Sampler, String> {
        let mut s = Sampler::default();
        for &i in &info.clock_indices {
            let v = &info.variables[i];
            let VarType::Clock(spec) = &v.ty else {
                continue;
            };
            if v.causality != Causality::Input {
                continue;
            }
            if !spec.is_periodic() {
                s.triggered.push(v.value_reference);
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
            s.periodic.push(Periodic {
                vr: v.value_reference,
                shift: spec.shift_decimal,
                t0: start_time + spec.shift_decimal,
                period,
                next: 0,
            });
        }
        s.due = Vec::with_capacity(s.periodic.len() + s.triggered.len());
        Ok(s)
    }

    /// The plan with the next tick indices of a saved state, each checked
    /// against the state's time: every tick before it ran (it lies before the
    /// time), it did not.
    pub(crate) fn with_next_ticks(
        mut self,
        next: &[u64],
        start_time: f64,
        time: f64,
    ) -> Result<Sampler, String> {
        if self.periodic.len() != next.len() {
            return Err(format!(
                "{} next tick indices for {} periodic clocks",
                next.len(),
                self.periodic.len()
            ));
        }
        let tol = time_tolerance(start_time, time);
        for (p, &n) in self.periodic.iter_mut().zip(next) {
            let ran = n == 0 || p.tick_at(n - 1) < time - tol;
            let due = p.tick_at(n) >= time - tol;
            if !(ran && due) {
                return Err(format!(
                    "next tick index {n} of the clock with interval {} s (start time {start_time}, shift {}) is inconsistent with the state's time {time}",
                    p.period, p.shift
                ));
            }
            p.next = n;
        }
        Ok(self)
    }

    /// The next tick indices (for a saved state).
    pub(crate) fn next_ticks(&self) -> Vec<u64> {
        self.periodic.iter().map(|p| p.next).collect()
    }

    /// The earliest next tick of the periodic clocks (infinite without one).
    pub(crate) fn next_tick(&self) -> f64 {
        self.periodic
            .iter()
            .map(Periodic::tick)
            .fold(f64::INFINITY, f64::min)
    }

    /// Refuses a step to `t_end` that would run more than
    /// [`MAX_TICKS_PER_STEP`] ticks of a clock.
    pub(crate) fn check_ticks(&self, t: f64, h: f64) -> Result<(), String> {
        for p in &self.periodic {
            let ticks = ((t + h - p.tick()) / p.period).ceil();
            #[allow(clippy::cast_precision_loss)]
            if ticks > MAX_TICKS_PER_STEP as f64 {
                return Err(format!(
                    "a step of {h} s from t = {t} holds about {ticks:e} ticks of the clock with interval {} s, more than the {MAX_TICKS_PER_STEP} ticks one fmi2DoStep runs: use shorter communication steps",
                    p.period
                ));
            }
        }
        Ok(())
    }

    /// The input clocks of a tick at `at` (the periodic clocks due then, every
    /// triggered input clock), in the preallocated buffer; empty if no
    /// periodic clock is due.
    pub(crate) fn due_at(&mut self, at: f64, tol: f64) -> &[u32] {
        self.due.clear();
        for p in &self.periodic {
            if (p.tick() - at).abs() <= tol {
                self.due.push(p.vr);
            }
        }
        if !self.due.is_empty() {
            self.due.extend_from_slice(&self.triggered);
        }
        &self.due
    }

    /// Counts the tick at `at` as run: the clocks due then move on.
    pub(crate) fn advance(&mut self, at: f64, tol: f64) {
        for p in &mut self.periodic {
            if (p.tick() - at).abs() <= tol {
                p.next += 1;
            }
        }
    }

    /// The number of periodic clocks.
    pub(crate) fn len(&self) -> usize {
        self.periodic.len()
    }
}
