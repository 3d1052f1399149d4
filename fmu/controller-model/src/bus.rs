//! The controller FMU's CAN bus terminal (FMI-LS-BUS 1.0, `coupling = bus`):
//! the controller speaks the Allegro Hand v4 protocol over the terminal's
//! Binary variables, as the HIL runner does over a transport.
//!
//! Per `CAN.Rx_Clock` tick the received bus operations
//! ([`allegro_can::lsbus`]) go, as CAN frames stamped with the FMU's time,
//! through the same cycle assembler and watchdog as the HIL loop
//! ([`allegro_can::session`]); a complete position set is answered by one
//! control tick of the law (q of the m joints, the contacts when the tactile
//! sample is new, through the joint map of the `bus_joint_map` parameter,
//! [`allegro_can::cycle_map`]) and four SET_TORQUE frames (the first answer
//! preceded by SET_PERIOD and SERVO_ON) on `CAN.Tx_Data`, `CAN.Tx_Clock`
//! ticking in the same Event Mode. Any fault the HIL loop stops on (the
//! watchdog on the FMU's time, an error frame or an LS-BUS Bus Error / bus-off
//! Status, hand STATUS fault bits, CONFIG seen, feedback faster than the
//! period, a torque that cannot be mapped) sends the safe stop frames once
//! and then nothing: `bus_state` and `bus_stop_reason` say why.
//!
//! This module is the logic without the FMI variables (no I/O, no
//! allocation on a tick except the Tx buffer's first growth): the model
//! (`model.rs`) reads `CAN.Rx_Data`, calls [`BusState::receive`], runs the
//! tick and writes what [`BusState::answer`] encodes.

use std::time::Duration;

use allegro_can::CanFrame;
use allegro_can::cycle_map::CycleMemory;
use allegro_can::frame::BusErrorKind;
use allegro_can::joint_map::{HAND_JOINTS, JointMap};
use allegro_can::lsbus::{self, CanTransmit, Operation, StatusKind};
use allegro_can::protocol::{Codec, DeviceId, Message, Periods};
use allegro_can::scaling::DutyCommand;
use allegro_can::session::{
    Cycle, Event, HandSession, SessionConfig, StopReason, Watchdog, safe_stop_frames,
};
use fmi_layer::{ModelError, Values};
use serde::{Deserialize, Serialize};

use crate::vr;

/// `coupling`'s values (the enumeration `Coupling`).
pub use crate::types::coupling::{ARRAYS as COUPLING_ARRAYS, BUS as COUPLING_BUS};

/// The joint map `bus_joint_map = ""` (its start value) stands for: the
/// emulated 10× paper hand's (`examples/hil/paper_sim_joint_map.toml`). The
/// start value is empty rather than this text because an XML attribute cannot
/// carry line breaks (a parser turns them into spaces, and TOML needs them).
pub const DEFAULT_JOINT_MAP: &str = include_str!("../../../examples/hil/paper_sim_joint_map.toml");

/// `bus_watchdog_periods` accepted.
pub const WATCHDOG_PERIODS_RANGE: (i32, i32) = (1, 1000);

/// `bus_state` values.
pub mod state_code {
    /// `coupling = arrays`: the terminal is not used.
    pub const INACTIVE: i32 = 0;
    /// Waiting for the first complete position set.
    pub const WAITING: i32 = 1;
    /// Answering position sets.
    pub const RUNNING: i32 = 2;
    /// Stopped: the safe stop was sent (see `bus_stop_reason`).
    pub const STOPPED: i32 = 3;
}

/// `bus_stop_reason` code of a [`StopReason`] (0 = not stopped).
pub fn stop_code(r: Option<&StopReason>) -> i32 {
    match r {
        None => 0,
        Some(StopReason::FeedbackTimeout { .. }) => 1,
        Some(StopReason::BusError(_)) => 2,
        Some(StopReason::StatusFault(_)) => 3,
        Some(StopReason::ConfigSeen) => 4,
        Some(StopReason::ControllerFailure) => 5,
        Some(StopReason::FeedbackTooFast { .. }) => 6,
        Some(StopReason::WriteFailure) => 7,
        Some(StopReason::Requested) => 8,
    }
}

/// The names of `bus_counters`' elements, in order.
pub const COUNTER_NAMES: [&str; 14] = [
    "rx_values",
    "rx_operations",
    "can_frames",
    "format_errors",
    "unusable_frames",
    "notifications",
    "cycles",
    "superseded_cycles",
    "ignored_after_stop",
    "tx_values",
    "tx_frames",
    "clamped_cycles",
    "corrupt_frames",
    "foreign_frames",
];

/// The bus parameters as set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusParams {
    pub coupling: i64,
    pub joint_map: String,
    pub device_id: i32,
    pub tactile_id: i32,
    pub watchdog_periods: i32,
    pub gravity_direction: [f64; 3],
    pub bus_notification: bool,
}

impl Default for BusParams {
    fn default() -> Self {
        BusParams {
            coupling: COUPLING_ARRAYS,
            joint_map: String::new(),
            device_id: 0,
            tactile_id: 0,
            watchdog_periods: 5,
            gravity_direction: [0.0, 0.0, -1.0],
            bus_notification: false,
        }
    }
}

/// The validated set-up of `coupling = bus`.
#[derive(Debug, Clone, PartialEq)]
pub struct BusSetup {
    pub map: JointMap,
    pub codec: Codec,
    /// The hand's period = `sample_period`.
    pub period: Duration,
    pub period_s: f64,
    /// SET_PERIOD's value [ms].
    pub period_ms: u16,
    pub watchdog_periods: u32,
    /// Unit gravity direction in the palm frame, every tick's `n_g`.
    pub n_g: [f64; 3],
}

fn bad(name: &str, why: impl std::fmt::Display) -> ModelError {
    ModelError::new(format!("invalid parameter `{name}`: {why}"))
}

fn device(name: &str, id: i32) -> Result<DeviceId, ModelError> {
    u8::try_from(id)
        .ok()
        .and_then(|b| DeviceId::new(b).ok())
        .ok_or_else(|| bad(name, format!("{id} is not an Allegro device id (0..=3)")))
}

impl BusParams {
    /// Reads the bus parameters.
    pub fn from_values(v: &Values) -> Result<BusParams, ModelError> {
        let g = v.f64s(vr::BUS_GRAVITY_DIRECTION)?;
        Ok(BusParams {
            coupling: v.i64(vr::COUPLING)?,
            joint_map: v.string(vr::BUS_JOINT_MAP, 0)?.to_owned(),
            device_id: v.i32(vr::BUS_DEVICE_ID)?,
            tactile_id: v.i32(vr::BUS_TACTILE_ID)?,
            watchdog_periods: v.i32(vr::BUS_WATCHDOG_PERIODS)?,
            gravity_direction: g.try_into().map_err(|_| {
                ModelError::new(format!(
                    "bus_gravity_direction: expected 3 values, got {}",
                    g.len()
                ))
            })?,
            bus_notification: v.bool(vr::BUS_NOTIFICATION)?,
        })
    }

    /// Whether the bus terminal feeds the ticks.
    pub fn is_bus(&self) -> bool {
        self.coupling == COUPLING_BUS
    }

    /// Checks the parameters; `None` for `coupling = arrays`. `sample_period`
    /// must be a whole number of milliseconds (SET_PERIOD's unit), the joint
    /// map must map `m` joints and `n` contacts. Errors name the parameter.
    pub fn setup(
        &self,
        sample_period: f64,
        m: usize,
        n: usize,
    ) -> Result<Option<BusSetup>, ModelError> {
        match self.coupling {
            COUPLING_ARRAYS => return Ok(None),
            COUPLING_BUS => {}
            x => return Err(bad("coupling", format!("{x}: 1 arrays or 2 bus"))),
        }
        if self.bus_notification {
            return Err(bad(
                "CAN.BusNotifications",
                "true asks for bus notifications (Confirm, Bus Error for each transmit); this FMU \
                 neither needs nor produces them: leave it false",
            ));
        }
        let text = if self.joint_map.trim().is_empty() {
            DEFAULT_JOINT_MAP
        } else {
            &self.joint_map
        };
        let map = JointMap::from_toml(text).map_err(|e| bad("bus_joint_map", e))?;
        map.check_sizes(m, n).map_err(|e| bad("bus_joint_map", e))?;
        let ms = sample_period * 1e3;
        let period_ms = ms.round();
        if !(period_ms >= 1.0 && period_ms <= f64::from(u16::MAX) && (ms - period_ms).abs() < 1e-9)
        {
            return Err(bad(
                "sample_period",
                format!(
                    "{sample_period} s with coupling = bus: the hand's period is a whole number of \
                     milliseconds (SET_PERIOD), 1..=65535"
                ),
            ));
        }
        let (lo, hi) = WATCHDOG_PERIODS_RANGE;
        if !(lo..=hi).contains(&self.watchdog_periods) {
            return Err(bad(
                "bus_watchdog_periods",
                format!("{} outside {lo}..={hi}", self.watchdog_periods),
            ));
        }
        let g = self.gravity_direction;
        let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
        if !(g.iter().all(|x| x.is_finite()) && (norm - 1.0).abs() < 1e-6) {
            return Err(bad(
                "bus_gravity_direction",
                format!("{g:?} is not a unit vector"),
            ));
        }
        let codec = Codec {
            device: device("bus_device_id", self.device_id)?,
            tactile_device: device("bus_tactile_id", self.tactile_id)?,
        };
        Ok(Some(BusSetup {
            map,
            codec,
            period: Duration::from_secs_f64(sample_period),
            period_s: sample_period,
            period_ms: period_ms as u16,
            watchdog_periods: self.watchdog_periods as u32,
            n_g: g,
        }))
    }
}

/// Counters of the terminal (`bus_counters`, in [`COUNTER_NAMES`] order).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BusCounters {
    /// `CAN.Rx_Data` values received (also with `coupling = arrays`, ignored).
    pub rx_values: u64,
    /// Bus operations decoded.
    pub rx_operations: u64,
    /// CAN Transmit operations given to the cycle assembler.
    pub can_frames: u64,
    /// Values whose operations could not be decoded (the rest of the value is
    /// dropped at the first framing error).
    pub format_errors: u64,
    /// CAN Transmit operations that are no Allegro frame (extended id, remote
    /// frame with data), CAN FD and CAN XL Transmit.
    pub unusable_frames: u64,
    /// Confirm, Arbitration Lost, Bus Error, Configuration, Status, Wakeup,
    /// Format Error operations.
    pub notifications: u64,
    /// Complete position sets answered.
    pub cycles: u64,
    /// Complete position sets in one value before its last one (not answered).
    pub superseded_cycles: u64,
    /// Values received after the safe stop.
    pub ignored_after_stop: u64,
    /// `CAN.Tx_Data` values sent.
    pub tx_values: u64,
    /// CAN frames sent.
    pub tx_frames: u64,
    /// Answers with a clamped joint (N m or duty).
    pub clamped_cycles: u64,
    /// Allegro frames with a wrong DLC, RTR flag or reserved bits (ignored).
    pub corrupt_frames: u64,
    /// Frames of other ids or device ids (ignored).
    pub foreign_frames: u64,
}

impl BusCounters {
    /// In [`COUNTER_NAMES`] order.
    pub fn to_array(&self) -> [u64; 14] {
        [
            self.rx_values,
            self.rx_operations,
            self.can_frames,
            self.format_errors,
            self.unusable_frames,
            self.notifications,
            self.cycles,
            self.superseded_cycles,
            self.ignored_after_stop,
            self.tx_values,
            self.tx_frames,
            self.clamped_cycles,
            self.corrupt_frames,
            self.foreign_frames,
        ]
    }
}

/// The terminal's state between ticks (plain data, part of the FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusState {
    pub session: HandSession,
    pub watchdog: Watchdog,
    pub memory: CycleMemory,
    /// SET_PERIOD and SERVO_ON were sent.
    pub started: bool,
    /// Why the safe stop was sent (nothing is sent after it).
    pub stop: Option<StopReason>,
    /// The duty of the last SET_TORQUE set (bus order).
    pub duty: [[i16; 4]; 4],
    pub counters: BusCounters,
    /// The FMU time the watchdog's clock counts from [s].
    pub t0: f64,
}

/// What one `CAN.Rx_Data` value asks for.
// returned by value once per value: no allocation on the tick path, so the
// size difference is deliberate (as `allegro_can::session::Event`)
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Received {
    /// Nothing to answer.
    Nothing,
    /// The last complete position set of the value: answer it with a tick.
    Cycle(Cycle),
    /// A fault: send the safe stop.
    Fault(StopReason),
}

/// One thing worth a log line, produced while a value is processed and logged
/// when the Event Mode commits it (an evaluation may run more than once).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BusNote(pub String);

impl BusState {
    /// Armed at FMU time `t0` (`fmi3ExitInitializationMode`): the watchdog
    /// expects the first complete position set within `bus_watchdog_periods`.
    pub fn new(setup: &BusSetup, t0: f64) -> Self {
        BusState {
            session: HandSession::new(SessionConfig {
                codec: setup.codec,
                max_step_rad: setup.map.max_step_rad,
                require_tactile: setup.map.require_tactile,
                ..SessionConfig::default()
            }),
            watchdog: Watchdog::new(setup.period, setup.watchdog_periods, Duration::ZERO),
            memory: CycleMemory::default(),
            started: false,
            stop: None,
            duty: [[0; 4]; 4],
            counters: BusCounters::default(),
            t0,
        }
    }

    /// The watchdog's time of FMU time `t`.
    pub fn clock(&self, t: f64) -> Duration {
        Duration::try_from_secs_f64((t - self.t0).max(0.0)).unwrap_or(Duration::MAX)
    }

    /// `bus_state`.
    pub fn state_code(&self) -> i32 {
        match (&self.stop, self.counters.cycles) {
            (Some(_), _) => state_code::STOPPED,
            (None, 0) => state_code::WAITING,
            (None, _) => state_code::RUNNING,
        }
    }

    /// Feeds one `CAN.Rx_Data` value received at FMU time `t` through the
    /// cycle assembler; says whether to answer a position set or to stop.
    /// `note` receives the first problem worth a log line.
    pub fn receive(&mut self, value: &[u8], t: f64, note: &mut Option<BusNote>) -> Received {
        self.counters.rx_values += 1;
        if self.stop.is_some() {
            self.counters.ignored_after_stop += 1;
            return Received::Nothing;
        }
        let before = self.session.counters();
        let r = self.scan(value, t, note);
        let after = self.session.counters();
        self.counters.corrupt_frames += after.corrupt - before.corrupt;
        self.counters.foreign_frames += after.foreign - before.foreign;
        if after.corrupt > before.corrupt
            && let Some(e) = self.session.last_corrupt()
        {
            note.get_or_insert_with(|| {
                BusNote(format!(
                    "CAN.Rx_Data at t = {t}: corrupt Allegro frame ignored: {e}"
                ))
            });
        }
        r
    }

    fn scan(&mut self, value: &[u8], t: f64, note: &mut Option<BusNote>) -> Received {
        let now = self.clock(t);
        let mut last: Option<Cycle> = None;
        for op in lsbus::decode(value) {
            let op = match op {
                Ok(op) => op,
                Err(e) => {
                    self.counters.format_errors += 1;
                    note.get_or_insert_with(|| {
                        BusNote(format!(
                            "CAN.Rx_Data at t = {t}: {e}; the rest of the value ({} bytes from offset {}) is dropped",
                            value.len().saturating_sub(e.offset()),
                            e.offset()
                        ))
                    });
                    break;
                }
            };
            self.counters.rx_operations += 1;
            let frame = match op {
                Operation::CanTransmit(tx) => tx.to_frame(),
                Operation::Status(StatusKind::BusOff) => {
                    return self.fault(StopReason::BusError(BusErrorKind::BusOff));
                }
                Operation::Status(StatusKind::ErrorPassive) => {
                    return self.fault(StopReason::BusError(BusErrorKind::ErrorPassive));
                }
                Operation::CanFdTransmit(_) | Operation::CanXlTransmit(_) => {
                    self.counters.unusable_frames += 1;
                    continue;
                }
                _ => {
                    self.counters.notifications += 1;
                    continue;
                }
            };
            let mut frame: CanFrame = match frame {
                Ok(f) => f,
                Err(e) => {
                    self.counters.unusable_frames += 1;
                    note.get_or_insert_with(|| {
                        BusNote(format!(
                            "CAN.Rx_Data at t = {t}: a CAN Transmit that is no Allegro frame: {e}"
                        ))
                    });
                    continue;
                }
            };
            frame.timestamp = now;
            self.counters.can_frames += 1;
            match self.session.on_frame(&frame) {
                None => {}
                Some(Event::Fault(r)) => return self.fault(r),
                Some(Event::Cycle(c)) => {
                    if last.replace(c).is_some() {
                        self.counters.superseded_cycles += 1;
                    }
                    // every complete set feeds the watchdog, whose burst check
                    // stops a flood of sets
                    if let Err(r) = self.watchdog.check(c.completed_at) {
                        return self.fault(r);
                    }
                    self.watchdog.feed(c.completed_at);
                    if let Some(r) = self.watchdog.tripped() {
                        return self.fault(r);
                    }
                }
            }
        }
        match last {
            Some(c) => Received::Cycle(c),
            None => Received::Nothing,
        }
    }

    fn fault(&mut self, r: StopReason) -> Received {
        self.watchdog.trip(r);
        Received::Fault(r)
    }

    /// The watchdog at the end of a step (FMU time `t`): `Some` when it trips
    /// now (the safe stop is due).
    pub fn check_watchdog(&mut self, t: f64) -> Option<StopReason> {
        if self.stop.is_some() {
            return None;
        }
        let now = self.clock(t);
        self.watchdog.check(now).err()
    }

    /// Encodes the answer of a tick into `tx` (cleared first): SET_PERIOD and
    /// SERVO_ON before the first, then the four SET_TORQUE frames of `cmd`.
    pub fn answer(
        &mut self,
        setup: &BusSetup,
        cmd: &DutyCommand,
        tx: &mut Vec<u8>,
    ) -> Result<(), ModelError> {
        tx.clear();
        let codec = setup.codec;
        if !self.started {
            let start = [
                Message::SetPeriod(Periods::position_only(setup.period_ms)),
                Message::ServoOn,
            ];
            for m in start {
                self.push(&codec.encode(&m), tx)?;
            }
            self.started = true;
        }
        for m in cmd.messages() {
            self.push(&codec.encode(&m), tx)?;
        }
        self.duty = cmd.duty;
        self.counters.cycles += 1;
        if cmd.clamped != 0 {
            self.counters.clamped_cycles += 1;
        }
        self.counters.tx_values += 1;
        Ok(())
    }

    /// Encodes the safe stop (zero torque, SET_PERIOD(0), SERVO_OFF) into `tx`
    /// and marks the terminal stopped for `reason`.
    pub fn stop_with(
        &mut self,
        setup: &BusSetup,
        reason: StopReason,
        tx: &mut Vec<u8>,
    ) -> Result<(), ModelError> {
        tx.clear();
        for f in safe_stop_frames(&setup.codec) {
            self.push(&f, tx)?;
        }
        self.stop = Some(reason);
        self.duty = [[0; 4]; 4];
        self.counters.tx_values += 1;
        Ok(())
    }

    fn push(&mut self, f: &CanFrame, tx: &mut Vec<u8>) -> Result<(), ModelError> {
        let op =
            CanTransmit::from_frame(f).map_err(|e| ModelError::new(format!("CAN.Tx_Data: {e}")))?;
        lsbus::encode(&Operation::CanTransmit(op), tx)
            .map_err(|e| ModelError::new(format!("CAN.Tx_Data: {e}")))?;
        self.counters.tx_frames += 1;
        Ok(())
    }

    /// `bus_duty`: the 16 duties, bus order.
    pub fn duty16(&self) -> [i32; HAND_JOINTS] {
        let mut out = [0; HAND_JOINTS];
        for (o, d) in out.iter_mut().zip(self.duty.iter().flatten()) {
            *o = i32::from(*d);
        }
        out
    }
}
