//! The HIL runner: a [`SampledController`] (the controller FMU) driving an
//! Allegro Hand v4 over any `allegro_can` [`Transport`].
//!
//! **Why a separate loop and not a `Hand` implementation.** The
//! [`grasp_master::Hand`] trait is driven by the master's tick grid
//! (`advance(t, h)` integrates a plant over [t, t + h]). A real hand is its own
//! clock: it sends a position set every period whether or not the host is
//! ready, frames can be missing, late, corrupt or interleaved with error
//! frames, and the host must block on the bus with a watchdog deadline, react
//! to faults frame by frame and time the path from the last position frame to
//! the last torque frame. So this module has its own event-driven loop
//! ([`run_hil`]) that reuses the controller side of the master
//! ([`SampledController`], i.e. [`grasp_fmi::ControllerFmu`]: the same clock-tick
//! call sequence) and the [`Recording`]. The controller's time is the cycle
//! count: tick k at t_k = k T_s, whatever the wall clock did (missed cycles
//! are counted, the watchdog bounds them).
//!
//! Per complete position set (`allegro_can::session::HandSession`):
//! q (m joints, [`JointMap::fmu_q`]) and the latest tactile sample (ticks
//! `contacts_clock` only when it is new) → `controller.tick` (joints_clock) →
//! `tau` → [`JointMap::hand_torques`] (FMU joints ÷ torque scale, locked
//! joints by PD) → `TorqueMap::to_duty` (clamps in N m and duty; non-finite
//! rejects) → 4 SET_TORQUE frames. The latency is "last position frame
//! received → last torque frame sent" on the transport's clock. After the
//! frames are out: `controller.advance(t_k, T_s)` (fmi3DoStep) and the
//! recording, off the latency path.
//!
//! Stops: duration / cycle count reached, the stop flag (SIGINT, SIGTERM),
//! the watchdog (no complete set within N periods), CAN error frames, STATUS
//! fault bits, CONFIG seen, controller failure (fmi3 error, non-finite tau,
//! or a `solver_status` flagged as failure by [`SolverStatusCheck`]), a write
//! or receive failure, and a panic (caught). Every exit path after the first
//! frame sent ends in `allegro_can::session::safe_stop` (zero torque, period
//! 0, servo off): explicitly, and through [`SafeStopGuard`]'s `Drop` if
//! anything unwinds past it.
#![deny(clippy::unwrap_used)]

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use allegro_can::cycle_map::CycleMemory;
use allegro_can::protocol::{Codec, Periods};
use allegro_can::session::{
    Event, HandSession, SafeStopReport, SessionConfig, SessionCounters, StopReason, Watchdog,
    safe_stop,
};
use allegro_can::startup::{self, HandInfo, HandshakeConfig, InfoCheck};
use allegro_can::transport::{Transport, TransportStats};

use grasp_fmi::fmu3::{Var, VarType};
use grasp_fmi::{ControllerFmu, Fmu3Cs};
use grasp_master::record::Recording;
use grasp_master::{HandDims, Result, RunnerError, SampledController, SensorSample};

use crate::map::{HAND_JOINTS, JointMap, JointMapFile};

pub mod cli;
pub mod map;
pub mod scenario;

/// Settings of one HIL run.
#[derive(Debug, Clone)]
pub struct HilOptions {
    /// Device ids (hand and tactile sensor).
    pub codec: Codec,
    /// POSITION period the hand is asked for [ms] (3 on the v4).
    pub period_ms: u16,
    /// The watchdog trips after this many periods without a complete set.
    pub watchdog_periods: u32,
    /// Stop after this many complete cycles (hand time = cycles × period).
    pub max_cycles: Option<u64>,
    /// Per-reply timeout of the handshake.
    pub reply_timeout: Duration,
    /// What INFORMATION must say.
    pub info_check: InfoCheck,
    /// Unit gravity direction in the palm frame, fed as `n_g` every tick.
    pub n_g: [f64; 3],
    /// Record one row per cycle (controller outputs, hand angles, duty).
    pub record: bool,
    /// Longest single blocking read, so the stop flag is seen promptly.
    pub poll_slice: Duration,
}

impl Default for HilOptions {
    fn default() -> Self {
        Self {
            codec: Codec::default(),
            period_ms: 3,
            watchdog_periods: 5,
            max_cycles: None,
            reply_timeout: Duration::from_millis(200),
            info_check: InfoCheck::default(),
            n_g: [0.0, 0.0, -1.0],
            record: false,
            poll_slice: Duration::from_millis(20),
        }
    }
}

impl HilOptions {
    pub fn period(&self) -> Duration {
        Duration::from_millis(u64::from(self.period_ms))
    }
}

/// Why a HIL run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum HilStop {
    /// `max_cycles` reached.
    Completed,
    /// The stop flag was raised (SIGINT / SIGTERM).
    Signal,
    /// A safety condition from the bus, the watchdog or the controller.
    Hand(StopReason),
    /// Receiving from the transport failed.
    Transport(String),
    /// The loop panicked (caught).
    Panic(String),
    /// The handshake failed (no or bad INFORMATION / SERIAL).
    Handshake(String),
}

impl HilStop {
    /// A short machine-readable name.
    pub fn kind(&self) -> &'static str {
        match self {
            HilStop::Completed => "completed",
            HilStop::Signal => "signal",
            HilStop::Transport(_) => "transport_error",
            HilStop::Panic(_) => "panic",
            HilStop::Handshake(_) => "handshake",
            HilStop::Hand(r) => match r {
                StopReason::FeedbackTimeout { .. } => "feedback_timeout",
                StopReason::BusError(_) => "bus_error",
                StopReason::StatusFault(_) => "status_fault",
                StopReason::ConfigSeen => "config_seen",
                StopReason::ControllerFailure => "controller_failure",
                StopReason::WriteFailure => "write_failure",
                StopReason::FeedbackTooFast { .. } => "feedback_too_fast",
                StopReason::Requested => "requested",
            },
        }
    }

    /// Did the run end without a fault?
    pub fn is_clean(&self) -> bool {
        matches!(self, HilStop::Completed | HilStop::Signal)
    }
}

impl std::fmt::Display for HilStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HilStop::Completed => f.write_str("requested number of cycles done"),
            HilStop::Signal => f.write_str("stop signal (SIGINT/SIGTERM)"),
            HilStop::Hand(r) => write!(f, "{r}"),
            HilStop::Transport(e) => write!(f, "CAN receive failed: {e}"),
            HilStop::Panic(m) => write!(f, "panic in the HIL loop: {m}"),
            HilStop::Handshake(e) => write!(f, "handshake failed: {e}"),
        }
    }
}

/// Latency statistics [µs].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LatencyStats {
    pub n: usize,
    pub p50_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
    pub mean_us: f64,
}

impl LatencyStats {
    /// From samples in µs (sorted in place).
    pub fn from_samples(samples: &mut [f64]) -> Self {
        if samples.is_empty() {
            return Self::default();
        }
        samples.sort_by(f64::total_cmp);
        let pct = |p: f64| {
            let i = ((samples.len() - 1) as f64 * p).round() as usize;
            samples[i.min(samples.len() - 1)]
        };
        Self {
            n: samples.len(),
            p50_us: pct(0.5),
            p99_us: pct(0.99),
            max_us: samples[samples.len() - 1],
            mean_us: samples.iter().sum::<f64>() / samples.len() as f64,
        }
    }
}

/// Latency samples in constant memory, so an hour-long run does not grow by
/// 16 bytes per cycle: 0.1 µs bins below 1 ms, 10 µs bins from 1 ms to 1 s, and
/// one bin above (reported as the exact maximum). Percentiles are the middle of
/// the bin holding the sample of rank round((n − 1) p), clipped to the exact
/// minimum and maximum: within 0.05 µs of [`LatencyStats::from_samples`] below
/// 1 ms, within 5 µs up to 1 s.
#[derive(Debug, Clone)]
pub struct LatencyHistogram {
    bins: Vec<u32>,
    n: usize,
    sum: f64,
    min: f64,
    max: f64,
}

const FINE_BINS: usize = 10_000; // 0.1 µs up to 1 ms
const COARSE_BINS: usize = 99_900; // 10 µs from 1 ms to 1 s

impl Default for LatencyHistogram {
    fn default() -> Self {
        Self::new()
    }
}

impl LatencyHistogram {
    pub fn new() -> Self {
        Self {
            bins: vec![0; FINE_BINS + COARSE_BINS + 1],
            n: 0,
            sum: 0.0,
            min: f64::INFINITY,
            max: 0.0,
        }
    }

    fn bin(us: f64) -> usize {
        if us < 1000.0 {
            ((us * 10.0) as usize).min(FINE_BINS - 1)
        } else {
            (FINE_BINS + ((us - 1000.0) / 10.0) as usize).min(FINE_BINS + COARSE_BINS)
        }
    }

    fn mid(&self, b: usize) -> f64 {
        if b < FINE_BINS {
            (b as f64 + 0.5) / 10.0
        } else if b < FINE_BINS + COARSE_BINS {
            1000.0 + ((b - FINE_BINS) as f64 + 0.5) * 10.0
        } else {
            self.max
        }
    }

    /// One sample [µs] (negative and NaN count as 0).
    pub fn push(&mut self, us: f64) {
        let us = if us.is_nan() { 0.0 } else { us.max(0.0) };
        let b = Self::bin(us);
        self.bins[b] = self.bins[b].saturating_add(1);
        self.n += 1;
        self.sum += us;
        self.min = self.min.min(us);
        self.max = self.max.max(us);
    }

    pub fn stats(&self) -> LatencyStats {
        if self.n == 0 {
            return LatencyStats::default();
        }
        let pct = |p: f64| {
            let rank = ((self.n - 1) as f64 * p).round() as u64;
            let mut seen = 0u64;
            for (b, &c) in self.bins.iter().enumerate() {
                seen += u64::from(c);
                if seen > rank {
                    return self.mid(b).clamp(self.min, self.max);
                }
            }
            self.max
        };
        LatencyStats {
            n: self.n,
            p50_us: pct(0.5),
            p99_us: pct(0.99),
            max_us: self.max,
            mean_us: self.sum / self.n as f64,
        }
    }
}

/// What a HIL run did.
#[derive(Debug, Clone)]
pub struct HilReport {
    pub stop: HilStop,
    /// The controller error behind a `controller_failure`, if any.
    pub detail: Option<String>,
    pub hand: Option<HandInfo>,
    /// Controller ticks done (= complete cycles answered with torques).
    pub cycles: u64,
    /// Cycles the watchdog estimates were missed (gaps between sets).
    pub missed_cycles: u64,
    /// Cycles in which some joint was clamped (N m or duty).
    pub clamped_cycles: u64,
    pub max_abs_duty: i16,
    /// Last position frame received → last torque frame sent.
    pub latency: LatencyStats,
    /// The FMU tick alone (inside the latency).
    pub tick_latency: LatencyStats,
    pub session: SessionCounters,
    pub transport: TransportStats,
    pub watchdog_timeout: Duration,
    /// For a feedback timeout: silence when it tripped.
    pub tripped_after: Option<Duration>,
    pub safe_stop_sent: usize,
    pub safe_stop_complete: bool,
    /// Hand time covered: cycles × period.
    pub hand_time_s: f64,
    pub recording: Option<Recording>,
}

/// Owns the transport once the first frame went out and sends the safe stop
/// when dropped unless [`SafeStopGuard::safe_stop`] already did.
pub struct SafeStopGuard<T: Transport> {
    bus: T,
    codec: Codec,
    report: Option<SafeStopReport>,
}

impl<T: Transport> SafeStopGuard<T> {
    pub fn new(bus: T, codec: Codec) -> Self {
        Self {
            bus,
            codec,
            report: None,
        }
    }

    pub fn bus(&mut self) -> &mut T {
        &mut self.bus
    }

    /// Send the safe stop (once); later calls return the first report.
    pub fn safe_stop(&mut self) -> &SafeStopReport {
        let (bus, codec) = (&mut self.bus, &self.codec);
        self.report.get_or_insert_with(|| safe_stop(bus, codec))
    }
}

impl<T: Transport> Drop for SafeStopGuard<T> {
    fn drop(&mut self) {
        if self.report.is_none() {
            let _ = self.safe_stop();
        }
    }
}

/// Which `solver_status` values of the controller FMU are failures.
///
/// The controller FMU reports the control law's tick status
/// (`blind_grasp::TickStatus`): solved, wrench relaxed and margin relaxed
/// are law outputs; solver failed and invalid input replace `tau` by the safe
/// output (codes in `fmu/controller-model/src/status.rs`: 10–13 QP failures, 20–29
/// rejected inputs such as 22 = contact not valid, 30 non-finite output).
/// Default: 0, 1, 2 are fine, anything else trips the watchdog; `None`
/// accepts every code (diagnostics only: `--solver-ok any`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SolverStatusCheck {
    pub ok: Option<Vec<i32>>,
}

impl Default for SolverStatusCheck {
    fn default() -> Self {
        Self {
            ok: Some(vec![0, 1, 2]),
        }
    }
}

impl SolverStatusCheck {
    pub fn accepts(&self, status: i32) -> bool {
        self.ok.as_ref().is_none_or(|ok| ok.contains(&status))
    }
}

/// The controller FMU for HIL: [`ControllerFmu`] plus a check of
/// `solver_status` after every tick (a flagged status is a tick error).
pub struct HilControllerFmu {
    inner: ControllerFmu,
    solver_status: Option<Var>,
    check: SolverStatusCheck,
    last_status: i32,
}

impl std::fmt::Debug for HilControllerFmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HilControllerFmu")
            .field("last_status", &self.last_status)
            .finish()
    }
}

impl HilControllerFmu {
    pub fn new(mut inner: ControllerFmu, check: SolverStatusCheck) -> Result<Self> {
        let fmu: &mut Fmu3Cs = inner.fmu_mut();
        let solver_status = if fmu.has("solver_status") {
            Some(fmu.var_typed("solver_status", VarType::Int32)?)
        } else {
            None
        };
        Ok(Self {
            inner,
            solver_status,
            check,
            last_status: 0,
        })
    }

    pub fn fmu_mut(&mut self) -> &mut Fmu3Cs {
        self.inner.fmu_mut()
    }
}

impl SampledController for HilControllerFmu {
    fn dims(&self) -> HandDims {
        self.inner.dims()
    }
    fn start(&mut self, t0: f64, t_end: f64) -> Result<f64> {
        self.inner.start(t0, t_end)
    }
    fn tick(&mut self, k: u64, t: f64, s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        self.inner.tick(k, t, s, tau)?;
        if let Some(v) = self.solver_status {
            let mut st = [0i32];
            self.inner.fmu_mut().get_i32(v, &mut st)?;
            self.last_status = st[0];
            if !self.check.accepts(st[0]) {
                return Err(RunnerError::Protocol {
                    fmu: self.inner.fmu_mut().label().to_owned(),
                    what: format!(
                        "solver_status {} at tick {k} is flagged as a failure",
                        st[0]
                    ),
                });
            }
        }
        Ok(())
    }
    fn advance(&mut self, t: f64, h: f64) -> Result<()> {
        self.inner.advance(t, h)
    }
    fn record_names(&self) -> Vec<String> {
        self.inner.record_names()
    }
    fn latched_reference(&self) -> Option<([f64; 6], [f64; 6])> {
        self.inner.latched_reference()
    }
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        self.inner.record(out)
    }
    fn stop(&mut self) -> Result<()> {
        self.inner.stop()
    }
}

/// A joint-space hold of the first pose (`builtin:hold`): no FMU, for rig
/// bring-up and for tests of the bus path. tau = kp (q0 − q) − kd q̇ in the
/// FMU's units.
#[derive(Debug, Clone)]
pub struct HoldController {
    dims: HandDims,
    period: f64,
    pub kp: f64,
    pub kd: f64,
    q0: Vec<f64>,
    q_prev: Vec<f64>,
    tau: Vec<f64>,
    started: bool,
    /// Ticks with a fresh tactile sample.
    pub contacts_seen: u64,
}

impl HoldController {
    /// As [`HoldController::new`], refusing gains that are not finite and ≥ 0
    /// (a NaN gain would command NaN torque) and a period that is not finite and > 0.
    pub fn try_new(dims: HandDims, period: f64, kp: f64, kd: f64) -> Result<Self> {
        for (name, v) in [("kp", kp), ("kd", kd)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(RunnerError::Config(format!(
                    "builtin:hold --set {name}: must be finite and >= 0, got {v}"
                )));
            }
        }
        if !(period.is_finite() && period > 0.0) {
            return Err(RunnerError::Config(format!(
                "builtin:hold: period must be finite and > 0, got {period}"
            )));
        }
        Ok(Self::new(dims, period, kp, kd))
    }

    pub fn new(dims: HandDims, period: f64, kp: f64, kd: f64) -> Self {
        Self {
            dims,
            period,
            kp,
            kd,
            q0: vec![0.0; dims.n_joints],
            q_prev: vec![0.0; dims.n_joints],
            tau: vec![0.0; dims.n_joints],
            started: false,
            contacts_seen: 0,
        }
    }
}

impl SampledController for HoldController {
    fn dims(&self) -> HandDims {
        self.dims
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<f64> {
        Ok(self.period)
    }
    fn tick(&mut self, _k: u64, _t: f64, s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        if !self.started {
            self.q0.copy_from_slice(&s.q);
            self.q_prev.copy_from_slice(&s.q);
            self.started = true;
        }
        if s.contacts_fresh {
            self.contacts_seen += 1;
        }
        for (j, t) in tau.iter_mut().enumerate().take(self.dims.n_joints) {
            let qd = (s.q[j] - self.q_prev[j]) / self.period;
            *t = self.kp * (self.q0[j] - s.q[j]) - self.kd * qd;
        }
        self.q_prev.copy_from_slice(&s.q);
        self.tau.copy_from_slice(tau);
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        (0..self.dims.n_joints)
            .map(|i| format!("controller.tau[{i}]"))
            .collect()
    }
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.extend_from_slice(&self.tau);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        Ok(())
    }
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "non-string panic payload".into())
}

/// State the loop builds up, kept outside `catch_unwind` so a panic still
/// leaves the counters for the report.
struct LoopState {
    session: HandSession,
    watchdog: Watchdog,
    cycles: u64,
    clamped_cycles: u64,
    max_abs_duty: i16,
    latencies: LatencyHistogram,
    tick_latencies: LatencyHistogram,
    detail: Option<String>,
    recording: Option<Recording>,
}

/// Validate, hand-shake, run, safe-stop. Configuration errors (the mapping
/// does not fit the controller, the controller's sample period differs from
/// the hand period, the controller fails to start) are returned as `Err`
/// **before any frame is sent**. From the first frame on, every outcome is an
/// `Ok(HilReport)` and the safe stop has been sent.
pub fn run_hil<T: Transport>(
    bus: T,
    controller: &mut dyn SampledController,
    map: &JointMap,
    opts: &HilOptions,
    stop: &Arc<AtomicBool>,
) -> Result<HilReport> {
    let dims = controller.dims();
    map.check_dims(dims)?;
    if opts.period_ms == 0 {
        return Err(RunnerError::Config("hil: period must be > 0 ms".into()));
    }
    let period = opts.period();
    let ts = period.as_secs_f64();
    if !opts.n_g.iter().all(|x| x.is_finite()) {
        return Err(RunnerError::Config("hil: n_g is not finite".into()));
    }
    let t_end = opts.max_cycles.map_or(1e6, |n| n as f64 * ts);
    let ts_fmu = controller.start(0.0, t_end)?;
    if (ts_fmu - ts).abs() > 1e-9 {
        let _ = controller.stop();
        return Err(RunnerError::Config(format!(
            "hil: the controller's sample period {ts_fmu} s differs from the hand period {ts} s \
             (set the FMU's sample_period or --period-ms)"
        )));
    }
    let mut guard = SafeStopGuard::new(bus, opts.codec);
    let hs = HandshakeConfig {
        codec: opts.codec,
        reply_timeout: opts.reply_timeout,
        check: opts.info_check.clone(),
        periods: Periods::position_only(opts.period_ms),
        // a signal ends the waits for INFORMATION / SERIAL at once
        stop: startup::StopFlag(Some(Arc::clone(stop))),
        ..HandshakeConfig::default()
    };
    let mut report = HilReport {
        stop: HilStop::Completed,
        detail: None,
        hand: None,
        cycles: 0,
        missed_cycles: 0,
        clamped_cycles: 0,
        max_abs_duty: 0,
        latency: LatencyStats::default(),
        tick_latency: LatencyStats::default(),
        session: SessionCounters::default(),
        transport: TransportStats::default(),
        watchdog_timeout: period * opts.watchdog_periods.max(1),
        tripped_after: None,
        safe_stop_sent: 0,
        safe_stop_complete: false,
        hand_time_s: 0.0,
        recording: None,
    };
    let finish = |mut guard: SafeStopGuard<T>, mut report: HilReport| {
        let ss = guard.safe_stop();
        report.safe_stop_sent = ss.sent;
        report.safe_stop_complete = ss.complete();
        report.transport = guard.bus().stats();
        report
    };
    // flush, SERVO_OFF, RTR INFORMATION (checked), RTR SERIAL
    if stop.load(Ordering::SeqCst) {
        report.stop = HilStop::Signal;
        let _ = controller.stop();
        return Ok(finish(guard, report));
    }
    let info = match startup::identify(guard.bus(), &hs) {
        Ok(i) => i,
        Err(startup::StartupError::Stopped(_)) => {
            report.stop = HilStop::Signal;
            let _ = controller.stop();
            return Ok(finish(guard, report));
        }
        Err(e) => {
            report.stop = HilStop::Handshake(e.to_string());
            let _ = controller.stop();
            return Ok(finish(guard, report));
        }
    };
    report.hand = Some(info);
    if stop.load(Ordering::SeqCst) {
        report.stop = HilStop::Signal;
        let _ = controller.stop();
        return Ok(finish(guard, report));
    }
    // SET_PERIOD, SERVO_ON
    let started = match startup::start(guard.bus(), &hs) {
        Ok(t) => t,
        Err(e) => {
            report.stop = HilStop::Handshake(e.to_string());
            let _ = controller.stop();
            return Ok(finish(guard, report));
        }
    };
    let cap = opts.max_cycles.unwrap_or(200_000).min(2_000_000) as usize;
    let recording = if opts.record {
        let mut cols: Vec<String> = ["time", "tick", "hand_time", "latency_us", "tick_us"]
            .iter()
            .map(|s| (*s).to_owned())
            .collect();
        cols.extend((0..HAND_JOINTS).map(|j| format!("hand.q[{j}]")));
        cols.extend((0..HAND_JOINTS).map(|j| format!("hand.duty[{j}]")));
        cols.extend(controller.record_names());
        // rows beyond the hint grow the buffer (after the frames are sent)
        Some(Recording::new(cols, cap.min(50_000)))
    } else {
        None
    };
    let mut st = LoopState {
        session: HandSession::new(SessionConfig {
            codec: opts.codec,
            max_step_rad: map.max_step_rad,
            require_tactile: map.require_tactile,
            ..SessionConfig::default()
        }),
        watchdog: Watchdog::new(period, opts.watchdog_periods, started),
        cycles: 0,
        clamped_cycles: 0,
        max_abs_duty: 0,
        latencies: LatencyHistogram::new(),
        tick_latencies: LatencyHistogram::new(),
        detail: None,
        recording,
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        cycle_loop(guard.bus(), controller, map, opts, stop, &mut st)
    }));
    report.stop = match outcome {
        Ok(s) => s,
        Err(p) => HilStop::Panic(panic_message(p.as_ref())),
    };
    // Safe stop first, then the controller.
    let mut report = finish(guard, report);
    if let Err(e) = catch_unwind(AssertUnwindSafe(|| controller.stop()))
        .unwrap_or_else(|p| Err(RunnerError::Config(panic_message(p.as_ref()))))
        && st.detail.is_none()
    {
        st.detail = Some(format!("controller stop: {e}"));
    }
    report.detail = st.detail;
    report.cycles = st.cycles;
    report.hand_time_s = st.cycles as f64 * ts;
    report.missed_cycles = st.watchdog.missed_cycles();
    report.clamped_cycles = st.clamped_cycles;
    report.max_abs_duty = st.max_abs_duty;
    report.latency = st.latencies.stats();
    report.tick_latency = st.tick_latencies.stats();
    report.session = st.session.counters();
    if let HilStop::Hand(StopReason::FeedbackTimeout {
        last_complete,
        noticed_at,
    }) = report.stop
    {
        report.tripped_after = Some(noticed_at.saturating_sub(last_complete));
    }
    report.recording = st.recording;
    Ok(report)
}

fn cycle_loop<T: Transport>(
    bus: &mut T,
    controller: &mut dyn SampledController,
    map: &JointMap,
    opts: &HilOptions,
    stop: &Arc<AtomicBool>,
    st: &mut LoopState,
) -> HilStop {
    let dims = controller.dims();
    let period = opts.period();
    let ts = period.as_secs_f64();
    let mut sensors = SensorSample::zeros(dims);
    sensors.n_g = opts.n_g;
    let mut tau = vec![0.0; dims.n_joints];
    let mut tau16 = [0.0; HAND_JOINTS];
    let mut memory = CycleMemory::default();
    let mut row: Vec<f64> = Vec::new();
    loop {
        if stop.load(Ordering::SeqCst) {
            return HilStop::Signal;
        }
        if opts.max_cycles.is_some_and(|n| st.cycles >= n) {
            return HilStop::Completed;
        }
        let now = bus.now();
        if let Err(r) = st.watchdog.check(now) {
            return HilStop::Hand(r);
        }
        // Just past the watchdog's deadline (so a virtual clock moves on and
        // the next check trips), at most one poll slice ahead.
        let deadline =
            (st.watchdog.deadline() + Duration::from_micros(1)).min(now + opts.poll_slice);
        let frame = match bus.recv_until(deadline) {
            Ok(Some(f)) => f,
            Ok(None) => continue,
            Err(e) => return HilStop::Transport(e.to_string()),
        };
        let c = match st.session.on_frame(&frame) {
            None => continue,
            Some(Event::Fault(r)) => {
                st.watchdog.trip(r);
                return HilStop::Hand(r);
            }
            Some(Event::Cycle(c)) => c,
        };
        // A set that completes after the deadline is too late.
        if let Err(r) = st.watchdog.check(c.completed_at) {
            return HilStop::Hand(r);
        }
        st.watchdog.feed(c.completed_at);
        if let Some(r) = st.watchdog.tripped() {
            return HilStop::Hand(r);
        }
        // sensors (and q̇ for the locked joints' PD)
        sensors.contacts_fresh = memory.inputs(
            map,
            ts,
            &c,
            &mut sensors.q,
            &mut sensors.p_fc,
            &mut sensors.contact_valid,
        );
        // controller tick (joints_clock, contacts_clock when fresh)
        let k = st.cycles;
        let t = k as f64 * ts;
        let t_tick = bus.now();
        if let Err(e) = controller.tick(k, t, &sensors, &mut tau) {
            st.detail = Some(e.to_string());
            st.watchdog.trip(StopReason::ControllerFailure);
            return HilStop::Hand(StopReason::ControllerFailure);
        }
        let tick_us = bus.now().saturating_sub(t_tick).as_secs_f64() * 1e6;
        if let Some(j) = tau.iter().position(|x| !x.is_finite()) {
            st.detail = Some(format!("tau[{j}] = {} at tick {k}", tau[j]));
            st.watchdog.trip(StopReason::ControllerFailure);
            return HilStop::Hand(StopReason::ControllerFailure);
        }
        let cmd = match memory.duty(map, &tau, &c, &mut tau16) {
            Ok(cmd) => cmd,
            Err(e) => {
                st.detail = Some(format!("torque map at tick {k}: {e}"));
                st.watchdog.trip(StopReason::ControllerFailure);
                return HilStop::Hand(StopReason::ControllerFailure);
            }
        };
        for m in cmd.messages() {
            if let Err(e) = bus.send(&opts.codec.encode(&m)) {
                st.detail = Some(e.to_string());
                st.watchdog.trip(StopReason::WriteFailure);
                return HilStop::Hand(StopReason::WriteFailure);
            }
        }
        let latency_us = bus.now().saturating_sub(c.completed_at).as_secs_f64() * 1e6;
        st.latencies.push(latency_us);
        st.tick_latencies.push(tick_us);
        st.cycles += 1;
        if cmd.clamped != 0 {
            st.clamped_cycles += 1;
        }
        let max_duty = cmd
            .duty
            .iter()
            .flatten()
            .map(|d| d.saturating_abs())
            .max()
            .unwrap_or(0);
        st.max_abs_duty = st.max_abs_duty.max(max_duty);
        // off the latency path: recording, then the controller's time step
        if let Some(rec) = st.recording.as_mut() {
            row.clear();
            row.extend_from_slice(&[
                t,
                k as f64,
                c.completed_at.as_secs_f64(),
                latency_us,
                tick_us,
            ]);
            row.extend_from_slice(&c.q_rad);
            row.extend(cmd.duty.iter().flatten().map(|d| f64::from(*d)));
            if let Err(e) = controller.record(&mut row).and_then(|_| rec.push_row(&row)) {
                st.detail = Some(format!("recording: {e}"));
                st.watchdog.trip(StopReason::ControllerFailure);
                return HilStop::Hand(StopReason::ControllerFailure);
            }
        }
        if let Err(e) = controller.advance(t, ts) {
            st.detail = Some(e.to_string());
            st.watchdog.trip(StopReason::ControllerFailure);
            return HilStop::Hand(StopReason::ControllerFailure);
        }
    }
}

#[cfg(test)]
mod tests;
