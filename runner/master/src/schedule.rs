//! Integer tick counting: t_k = t0 + k·T_s, never accumulated.
//!
//! Accumulating `t += T_s` drifts (0.003·3 = 0.009000000000000001) and a
//! communication step that oversteps a clock tick is an error for a clocked FMU.
//! Every time is computed from its integer tick, and each communication step is
//! `t_{k+1} − t_k` of two such times, so master and FMUs agree on every
//! communication point bit for bit.

use crate::error::{Result, RunnerError};

/// The tick grid of a periodic clock over [t0, t_end].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickGrid {
    t0: f64,
    period: f64,
    n_steps: u64,
}

impl TickGrid {
    /// Relative tolerance when deciding whether t_end falls on a tick.
    pub const TOLERANCE: f64 = 1e-9;

    /// Ticks k = 0..=n_steps with n_steps = ⌊(t_end − t0)/T_s⌋ (t_end within
    /// [`Self::TOLERANCE`]·T_s of a tick counts as that tick).
    pub fn new(t0: f64, period: f64, t_end: f64) -> Result<Self> {
        if !(period.is_finite() && period > 0.0) {
            return Err(RunnerError::Config(format!(
                "sample period must be finite and > 0, got {period}"
            )));
        }
        if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
            return Err(RunnerError::Config(format!(
                "need finite t0 <= t_end, got t0 = {t0}, t_end = {t_end}"
            )));
        }
        let n = ((t_end - t0) / period + Self::TOLERANCE).floor();
        if n > 1e12 {
            return Err(RunnerError::Config(format!("{n} ticks is too many")));
        }
        Ok(Self {
            t0,
            period,
            n_steps: n as u64,
        })
    }

    /// Time of tick k.
    #[inline]
    pub fn time(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.period
    }

    /// Communication step from tick k to tick k+1.
    #[inline]
    pub fn step(&self, k: u64) -> f64 {
        self.time(k + 1) - self.time(k)
    }

    /// Number of communication steps (ticks are 0..=n_steps).
    pub fn n_steps(&self) -> u64 {
        self.n_steps
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    pub fn t0(&self) -> f64 {
        self.t0
    }

    /// Time of the last tick.
    pub fn t_last(&self) -> f64 {
        self.time(self.n_steps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_grid_has_5000_steps_and_exact_end() {
        let g = TickGrid::new(0.0, 0.003, 15.0).expect("grid");
        assert_eq!(g.n_steps(), 5000);
        assert!((g.t_last() - 15.0).abs() < 1e-12);
        // no accumulation: tick 3 is 3·T_s, not 0.003 + 0.003 + 0.003
        assert_eq!(g.time(3), 3.0 * 0.003);
    }

    #[test]
    fn rejects_bad_periods() {
        assert!(TickGrid::new(0.0, 0.0, 1.0).is_err());
        assert!(TickGrid::new(0.0, f64::NAN, 1.0).is_err());
        assert!(TickGrid::new(1.0, 0.1, 0.0).is_err());
    }
}
