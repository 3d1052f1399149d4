//! Clock run-time state and the comparison of times: what both front ends
//! need to place clock ticks and communication points.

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
