//! Host-side helpers for a HIL loop: the cycle assembler ([`HandSession`]),
//! the feedback [`Watchdog`], the reasons a loop stops ([`StopReason`]) and
//! the [`safe_stop`] sequence.
//!
//! None of this does I/O except [`safe_stop`]; a runner feeds every received
//! frame to [`HandSession::on_frame`], and acts on the [`Event`]s.

use std::time::Duration;

use crate::frame::{BusErrorKind, CanFrame};
use crate::protocol::{Codec, DecodeError, Finger, Message, Periods, Status, TactileSample};
use crate::scaling::{DutyCommand, RAD_PER_COUNT, positions_to_rad};
use crate::transport::{Transport, TransportError};

/// One complete tactile sample: the 4 fingers' frames with the same sequence
/// number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct TactileSet {
    /// The sequence number.
    pub seq: u8,
    /// Per finger, bus order.
    pub fingers: [TactileSample; 4],
    /// When the last of the 4 frames arrived.
    pub at: Duration,
}

impl TactileSet {
    /// `p_fc` of every finger in metres, and its valid flag.
    pub fn p_fc_m(&self) -> [([f64; 3], bool); 4] {
        self.fingers.map(|s| (s.p_fc_m(), s.valid))
    }
}

/// A complete position set: one POSITION frame of every finger.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// Counter of complete cycles, from 0.
    pub index: u64,
    /// Raw counts per finger (bus order).
    pub counts: [[i16; 4]; 4],
    /// The 16 joint angles, rad (bus order).
    pub q_rad: [f64; 16],
    /// When the first frame of the set arrived.
    pub first_at: Duration,
    /// When the set completed (the last position frame's timestamp).
    pub completed_at: Duration,
    /// The latest complete tactile sample, if any.
    pub tactile: Option<TactileSet>,
}

/// Something a runner has to act on.
// The cycle is returned by value once per period: no allocation on the hot
// path, so the size difference is deliberate.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// A complete position set: compute and send torques.
    Cycle(Cycle),
    /// A safety condition: stop.
    Fault(StopReason),
}

/// Why a HIL loop stopped (or must stop).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum StopReason {
    /// No complete position set within the watchdog's deadline.
    FeedbackTimeout {
        /// Time of the last complete set (or of the watchdog's start).
        last_complete: Duration,
        /// When the watchdog noticed.
        noticed_at: Duration,
    },
    /// A CAN error frame.
    BusError(BusErrorKind),
    /// STATUS (or INFORMATION) reported fault bits.
    StatusFault(Status),
    /// Someone sent CONFIG on the bus.
    ConfigSeen,
    /// The controller produced a non-finite output or failed.
    ControllerFailure,
    /// Writing a frame failed.
    WriteFailure,
    /// Complete position sets arrive faster than the hand's period allows
    /// (replayed or duplicated frames, or a second hand on the same device id):
    /// more than [`Watchdog::MAX_BURST_CYCLES`] ahead of 1.25 × the elapsed time's
    /// worth of periods.
    FeedbackTooFast {
        /// Complete sets counted since the first one.
        cycles: u64,
        /// Receive time since the first complete set.
        elapsed: Duration,
    },
    /// Operator request (Ctrl-C, SIGTERM) or end of the run.
    Requested,
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StopReason::FeedbackTimeout {
                last_complete,
                noticed_at,
            } => write!(
                f,
                "watchdog: no complete position set for {:.1} ms",
                (*noticed_at - *last_complete).as_secs_f64() * 1e3
            ),
            StopReason::BusError(k) => write!(f, "CAN error frame: {k:?}"),
            StopReason::StatusFault(s) => {
                write!(f, "hand status fault: {}", s.describe().join(", "))
            }
            StopReason::ConfigSeen => f.write_str("CONFIG frame seen on the bus"),
            StopReason::ControllerFailure => f.write_str("controller output non-finite or failed"),
            StopReason::WriteFailure => f.write_str("CAN write failed"),
            StopReason::FeedbackTooFast { cycles, elapsed } => write!(
                f,
                "watchdog: {cycles} complete position sets in {:.1} ms, faster than the hand's \
                 period allows (replayed or duplicated frames, or two hands on one device id)",
                elapsed.as_secs_f64() * 1e3
            ),
            StopReason::Requested => f.write_str("stop requested"),
        }
    }
}

/// Frame counters of a [`HandSession`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SessionCounters {
    /// Every frame given to the session.
    pub frames: u64,
    /// Complete position sets.
    pub cycles: u64,
    /// Our messages with a wrong DLC, wrong RTR flag or reserved bits: ignored.
    pub corrupt: u64,
    /// Position frames rejected by the plausibility gate: ignored.
    pub implausible: u64,
    /// Partial position sets abandoned (a finger repeated before the set
    /// completed, or the set spread over too long).
    pub incomplete: u64,
    /// Complete position sets held back because no tactile sample exists yet
    /// (only with [`SessionConfig::require_tactile`]).
    pub waiting_tactile: u64,
    /// Frames with ids of other devices or other protocols: ignored.
    pub foreign: u64,
    /// Host→hand frames seen (another host on the bus, or a sniffer's view).
    pub host_frames: u64,
    /// Error frames.
    pub error_frames: u64,
    /// Complete tactile samples.
    pub tactile_sets: u64,
    /// Tactile frames abandoned because a newer sequence number started.
    pub tactile_incomplete: u64,
}

/// How the session judges frames.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SessionConfig {
    /// Device ids.
    pub codec: Codec,
    /// STATUS bits that stop the loop ([`Status::FAULT_MASK`] by default).
    pub status_fault_mask: u8,
    /// Error frames of these kinds are ignored (counted) instead of stopping
    /// the loop; by default only warnings.
    pub tolerate_warnings: bool,
    /// A partial set whose first frame is older than this is abandoned.
    pub max_spread: Option<Duration>,
    /// A position frame whose joint moved more than this (rad) since the
    /// last complete set is treated as corrupt and ignored.
    pub max_step_rad: Option<f64>,
    /// Hold back cycles until a complete tactile sample has been seen.
    pub require_tactile: bool,
}

impl Default for SessionConfig {
    fn default() -> Self {
        Self {
            codec: Codec::default(),
            status_fault_mask: Status::FAULT_MASK,
            tolerate_warnings: true,
            max_spread: None,
            max_step_rad: None,
            require_tactile: false,
        }
    }
}

/// Collects the 4 POSITION frames of a cycle (and tactile samples), ignores
/// and counts corrupt frames, and reports faults.
/// Plain data (serde): a controller FMU keeps it in its FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HandSession {
    cfg: SessionConfig,
    partial: [Option<[i16; 4]>; 4],
    partial_first: Duration,
    last: Option<[[i16; 4]; 4]>,
    tactile_partial: [Option<TactileSample>; 4],
    tactile_seq: Option<u8>,
    tactile: Option<TactileSet>,
    status: Option<Status>,
    counters: SessionCounters,
    /// Diagnostic only; not kept in a serialised state.
    #[serde(skip)]
    last_corrupt: Option<DecodeError>,
}

impl HandSession {
    /// A session with `cfg`.
    pub fn new(cfg: SessionConfig) -> Self {
        Self {
            cfg,
            partial: [None; 4],
            partial_first: Duration::ZERO,
            last: None,
            tactile_partial: [None; 4],
            tactile_seq: None,
            tactile: None,
            status: None,
            counters: SessionCounters::default(),
            last_corrupt: None,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &SessionConfig {
        &self.cfg
    }

    /// Counters so far.
    pub fn counters(&self) -> SessionCounters {
        self.counters
    }

    /// The last decode error counted as corrupt.
    pub fn last_corrupt(&self) -> Option<&DecodeError> {
        self.last_corrupt.as_ref()
    }

    /// The last STATUS seen.
    pub fn status(&self) -> Option<Status> {
        self.status
    }

    /// The latest complete tactile sample.
    pub fn tactile(&self) -> Option<&TactileSet> {
        self.tactile.as_ref()
    }

    /// The last complete set of counts.
    pub fn last_counts(&self) -> Option<[[i16; 4]; 4]> {
        self.last
    }

    /// Forget a partial position set (e.g. after a pause).
    pub fn reset_partial(&mut self) {
        if self.partial.iter().any(Option::is_some) {
            self.counters.incomplete += 1;
        }
        self.partial = [None; 4];
    }

    /// Feed one received frame.
    pub fn on_frame(&mut self, f: &CanFrame) -> Option<Event> {
        self.counters.frames += 1;
        if f.err {
            self.counters.error_frames += 1;
            let kind = f.bus_error().unwrap_or(BusErrorKind::Other(f.id));
            if kind == BusErrorKind::Warning && self.cfg.tolerate_warnings {
                return None;
            }
            return Some(Event::Fault(StopReason::BusError(kind)));
        }
        let msg = match self.cfg.codec.decode(f) {
            Ok(m) => m,
            Err(DecodeError::UnknownId(_)) => {
                self.counters.foreign += 1;
                return None;
            }
            Err(DecodeError::ConfigSeen(_)) => return Some(Event::Fault(StopReason::ConfigSeen)),
            Err(e) => {
                self.counters.corrupt += 1;
                self.last_corrupt = Some(e);
                return None;
            }
        };
        match msg {
            Message::Position { finger, counts } => self.on_position(finger, counts, f.timestamp),
            Message::Tactile(s) => {
                self.on_tactile(s, f.timestamp);
                None
            }
            Message::Status(s) => self.on_status(s),
            Message::Information(i) => self.on_status(Status(i.status.0)),
            Message::ServoOn
            | Message::ServoOff
            | Message::SetPeriod(_)
            | Message::SetTorque { .. }
            | Message::InformationRequest
            | Message::SerialRequest => {
                self.counters.host_frames += 1;
                None
            }
            Message::Serial(_) | Message::Imu(_) | Message::Temperature { .. } => None,
        }
    }

    fn on_status(&mut self, s: Status) -> Option<Event> {
        self.status = Some(s);
        if s.faults(self.cfg.status_fault_mask) != 0 {
            Some(Event::Fault(StopReason::StatusFault(s)))
        } else {
            None
        }
    }

    fn on_position(&mut self, finger: Finger, counts: [i16; 4], at: Duration) -> Option<Event> {
        let i = finger.index();
        if let (Some(max), Some(last)) = (self.cfg.max_step_rad, self.last) {
            let jump = counts
                .iter()
                .zip(last[i])
                .map(|(&c, l)| (f64::from(c) - f64::from(l)).abs() * RAD_PER_COUNT)
                .fold(0.0, f64::max);
            if jump > max {
                self.counters.implausible += 1;
                return None;
            }
        }
        let spread_exceeded = self
            .cfg
            .max_spread
            .is_some_and(|m| at.saturating_sub(self.partial_first) > m);
        let started = self.partial.iter().any(Option::is_some);
        if started && (self.partial[i].is_some() || spread_exceeded) {
            self.counters.incomplete += 1;
            self.partial = [None; 4];
        }
        if self.partial.iter().all(Option::is_none) {
            self.partial_first = at;
        }
        self.partial[i] = Some(counts);
        let [Some(a), Some(b), Some(c), Some(d)] = self.partial else {
            return None;
        };
        self.partial = [None; 4];
        let set = [a, b, c, d];
        self.last = Some(set);
        if self.cfg.require_tactile && self.tactile.is_none() {
            self.counters.waiting_tactile += 1;
            return None;
        }
        let cycle = Cycle {
            index: self.counters.cycles,
            counts: set,
            q_rad: positions_to_rad(&set),
            first_at: self.partial_first,
            completed_at: at,
            tactile: self.tactile,
        };
        self.counters.cycles += 1;
        Some(Event::Cycle(cycle))
    }

    fn on_tactile(&mut self, s: TactileSample, at: Duration) {
        if self.tactile_seq != Some(s.seq) {
            if self.tactile_partial.iter().any(Option::is_some) {
                self.counters.tactile_incomplete += 1;
            }
            self.tactile_partial = [None; 4];
            self.tactile_seq = Some(s.seq);
        }
        self.tactile_partial[s.finger.index()] = Some(s);
        if let [Some(a), Some(b), Some(c), Some(d)] = self.tactile_partial {
            self.tactile = Some(TactileSet {
                seq: s.seq,
                fingers: [a, b, c, d],
                at,
            });
            self.counters.tactile_sets += 1;
            self.tactile_partial = [None; 4];
            // A repeat of the same seq starts a new (duplicate) sample.
            self.tactile_seq = None;
        }
    }
}

/// Trips when no complete position set arrived for `max_missed` periods.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Watchdog {
    period: Duration,
    max_missed: u32,
    last_ok: Duration,
    missed: u64,
    tripped: Option<StopReason>,
    /// Receive time of the first complete set, and complete sets since.
    first_fed: Option<Duration>,
    fed: u64,
}

impl Watchdog {
    /// Armed at `start` (e.g. when SERVO_ON was sent).
    pub fn new(period: Duration, max_missed: u32, start: Duration) -> Self {
        Self {
            period,
            max_missed: max_missed.max(1),
            last_ok: start,
            missed: 0,
            tripped: None,
            first_fed: None,
            fed: 0,
        }
    }

    /// Complete sets a burst may run ahead of the hand's clock (software-bus
    /// jitter and a queue drained at once stay below it).
    pub const MAX_BURST_CYCLES: u64 = 8;

    /// The allowed silence: `max_missed × period`.
    pub fn timeout(&self) -> Duration {
        self.period * self.max_missed
    }

    /// The time at which it trips unless fed.
    pub fn deadline(&self) -> Duration {
        self.last_ok + self.timeout()
    }

    /// A complete set arrived at `now` (its receive time). Trips with
    /// [`StopReason::FeedbackTooFast`] when the sets come faster than the period
    /// allows: the hand is the clock, so n sets need about (n − 1) periods; more
    /// than 1.25 × elapsed / period + [`Self::MAX_BURST_CYCLES`] sets are replayed
    /// or duplicated frames, or a second hand on the same id.
    pub fn feed(&mut self, now: Duration) {
        if self.tripped.is_some() {
            return;
        }
        let first = *self.first_fed.get_or_insert(now);
        self.fed += 1;
        if !self.period.is_zero() {
            let elapsed = now.saturating_sub(first);
            let allowed = 1.25 * elapsed.as_secs_f64() / self.period.as_secs_f64()
                + Self::MAX_BURST_CYCLES as f64;
            if self.fed as f64 > allowed + 1.0 {
                self.tripped = Some(StopReason::FeedbackTooFast {
                    cycles: self.fed,
                    elapsed,
                });
                return;
            }
        }
        let gap = now.saturating_sub(self.last_ok);
        if !self.period.is_zero() {
            // Periods elapsed beyond the one expected, rounded to nearest.
            let periods = (gap.as_secs_f64() / self.period.as_secs_f64()).round() as u64;
            self.missed += periods.saturating_sub(1);
        }
        self.last_ok = self.last_ok.max(now);
    }

    /// Check at `now`; trips (once, sticky) past the deadline.
    pub fn check(&mut self, now: Duration) -> Result<(), StopReason> {
        if let Some(r) = self.tripped {
            return Err(r);
        }
        if now > self.deadline() {
            let r = StopReason::FeedbackTimeout {
                last_complete: self.last_ok,
                noticed_at: now,
            };
            self.tripped = Some(r);
            return Err(r);
        }
        Ok(())
    }

    /// Trip for another reason (error frame, status, controller, write).
    pub fn trip(&mut self, reason: StopReason) {
        self.tripped.get_or_insert(reason);
    }

    /// Why it tripped, if it did.
    pub fn tripped(&self) -> Option<StopReason> {
        self.tripped
    }

    /// Cycles missed so far (estimated from gaps between complete sets).
    pub fn missed_cycles(&self) -> u64 {
        self.missed
    }
}

/// The safe-stop sequence: zero torque on all 4 fingers, SET_PERIOD(0),
/// SERVO_OFF.
pub fn safe_stop_messages() -> [Message; 6] {
    let [a, b, c, d] = DutyCommand::ZERO.messages();
    [
        a,
        b,
        c,
        d,
        Message::SetPeriod(Periods::OFF),
        Message::ServoOff,
    ]
}

/// The safe-stop frames for `codec`'s device.
pub fn safe_stop_frames(codec: &Codec) -> [CanFrame; 6] {
    safe_stop_messages().map(|m| codec.encode(&m))
}

/// What [`safe_stop`] managed to send.
#[derive(Debug, Default)]
pub struct SafeStopReport {
    /// Frames sent successfully.
    pub sent: usize,
    /// Failed sends (the sequence continues past a failure).
    pub errors: Vec<TransportError>,
}

impl SafeStopReport {
    /// Every frame went out.
    pub fn complete(&self) -> bool {
        self.errors.is_empty() && self.sent == 6
    }
}

/// Send the safe-stop sequence, trying every frame even if one fails (each
/// failed frame is retried once).
pub fn safe_stop<T: Transport + ?Sized>(t: &mut T, codec: &Codec) -> SafeStopReport {
    let mut report = SafeStopReport::default();
    for f in safe_stop_frames(codec) {
        match t.send(&f).or_else(|_| t.send(&f)) {
            Ok(()) => report.sent += 1,
            Err(e) => report.errors.push(e),
        }
    }
    report
}

/// Is `frames` (in order, other frames interleaved allowed) a complete safe
/// stop for `codec`: all 4 zero-torque frames, then SET_PERIOD(0), then
/// SERVO_OFF, with no non-zero torque after the first zero-torque frame?
pub fn is_safe_stop_sequence(codec: &Codec, frames: &[CanFrame]) -> bool {
    let msgs: Vec<Message> = frames.iter().filter_map(|f| codec.decode(f).ok()).collect();
    let first_zero = msgs.iter().position(|m| {
        matches!(
            m,
            Message::SetTorque {
                duty: [0, 0, 0, 0],
                ..
            }
        )
    });
    let Some(start) = first_zero else {
        return false;
    };
    let tail = &msgs[start..];
    let mut zeroed = [false; 4];
    let mut period_off_at = None;
    for (k, m) in tail.iter().enumerate() {
        match m {
            Message::SetTorque { finger, duty } => {
                if *duty != [0; 4] || period_off_at.is_some() {
                    return false;
                }
                zeroed[finger.index()] = true;
            }
            Message::SetPeriod(p) if *p == Periods::OFF && zeroed.iter().all(|z| *z) => {
                period_off_at = Some(k);
            }
            Message::ServoOff if period_off_at.is_some() => return true,
            Message::ServoOn => return false,
            _ => {}
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{DeviceId, Information};

    fn ms(x: u64) -> Duration {
        Duration::from_millis(x)
    }

    fn pos(c: &Codec, f: Finger, v: i16, at: Duration) -> CanFrame {
        c.encode(&Message::Position {
            finger: f,
            counts: [v, v + 1, v + 2, v + 3],
        })
        .at(at)
    }

    #[test]
    fn assembles_cycles_and_ignores_corrupt_frames() {
        let c = Codec::default();
        let mut s = HandSession::new(SessionConfig::default());
        for (k, f) in Finger::ALL.iter().take(3).enumerate() {
            assert_eq!(s.on_frame(&pos(&c, *f, 10, ms(k as u64))), None);
        }
        // A truncated thumb frame is counted and ignored.
        let mut bad = pos(&c, Finger::Thumb, 10, ms(3));
        bad.dlc = 5;
        assert_eq!(s.on_frame(&bad), None);
        assert_eq!(s.counters().corrupt, 1);
        assert!(matches!(
            s.last_corrupt(),
            Some(DecodeError::WrongDlc { got: 5, .. })
        ));
        let Some(Event::Cycle(cy)) = s.on_frame(&pos(&c, Finger::Thumb, 20, ms(4))) else {
            panic!("no cycle");
        };
        assert_eq!(cy.index, 0);
        assert_eq!(cy.counts[0], [10, 11, 12, 13]);
        assert_eq!(cy.counts[3], [20, 21, 22, 23]);
        assert_eq!((cy.first_at, cy.completed_at), (ms(0), ms(4)));
        assert!((cy.q_rad[15] - 23.0 * RAD_PER_COUNT).abs() < 1e-12);
        // Frames of another device id are foreign.
        let other = Codec::new(DeviceId::new(1).unwrap());
        assert_eq!(s.on_frame(&pos(&other, Finger::Index, 0, ms(5))), None);
        assert_eq!(s.counters().foreign, 1);
        assert_eq!(s.counters().cycles, 1);
    }

    #[test]
    fn a_repeated_finger_abandons_the_partial_set() {
        let c = Codec::default();
        let mut s = HandSession::new(SessionConfig::default());
        s.on_frame(&pos(&c, Finger::Index, 1, ms(0)));
        s.on_frame(&pos(&c, Finger::Middle, 1, ms(0)));
        // Ring and thumb of this cycle were lost; the next cycle begins.
        s.on_frame(&pos(&c, Finger::Index, 2, ms(3)));
        assert_eq!(s.counters().incomplete, 1);
        s.on_frame(&pos(&c, Finger::Middle, 2, ms(3)));
        s.on_frame(&pos(&c, Finger::Ring, 2, ms(3)));
        let Some(Event::Cycle(cy)) = s.on_frame(&pos(&c, Finger::Thumb, 2, ms(3))) else {
            panic!()
        };
        assert!(cy.counts.iter().all(|f| f[0] == 2), "no mixing of cycles");
    }

    #[test]
    fn spread_limit_and_plausibility_gate() {
        let c = Codec::default();
        let mut s = HandSession::new(SessionConfig {
            max_spread: Some(ms(2)),
            max_step_rad: Some(0.05),
            ..SessionConfig::default()
        });
        s.on_frame(&pos(&c, Finger::Index, 0, ms(0)));
        for f in &Finger::ALL[1..] {
            s.on_frame(&pos(&c, *f, 0, ms(5)));
        }
        assert_eq!(s.counters().incomplete, 1);
        assert_eq!(s.counters().cycles, 0);
        assert!(matches!(
            s.on_frame(&pos(&c, Finger::Index, 0, ms(5))),
            Some(Event::Cycle(_))
        ));
        // 0.05 rad is ~563 counts: a 5000-count jump is rejected.
        assert_eq!(s.on_frame(&pos(&c, Finger::Index, 5000, ms(8))), None);
        assert_eq!(s.counters().implausible, 1);
        for f in Finger::ALL {
            s.on_frame(&pos(&c, f, 100, ms(8)));
        }
        assert_eq!(s.counters().cycles, 2);
    }

    #[test]
    fn tactile_sets_are_attached_to_cycles() {
        let c = Codec::default();
        let mut s = HandSession::new(SessionConfig {
            require_tactile: true,
            ..SessionConfig::default()
        });
        for f in Finger::ALL {
            s.on_frame(&pos(&c, f, 0, ms(0)));
        }
        assert_eq!(s.counters().waiting_tactile, 1);
        let tac = |f: Finger, seq: u8| {
            c.encode(&Message::Tactile(TactileSample {
                finger: f,
                p_fc: [f as i16, 2, 3],
                valid: true,
                seq,
            }))
        };
        // seq 1 incomplete (thumb missing), then seq 2 complete.
        for f in &Finger::ALL[..3] {
            s.on_frame(&tac(*f, 1));
        }
        for f in Finger::ALL {
            s.on_frame(&tac(f, 2));
        }
        assert_eq!(s.counters().tactile_incomplete, 1);
        assert_eq!(s.counters().tactile_sets, 1);
        let mut last = None;
        for f in Finger::ALL {
            last = s.on_frame(&pos(&c, f, 0, ms(3)));
        }
        let Some(Event::Cycle(cy)) = last else {
            panic!()
        };
        let t = cy.tactile.unwrap();
        assert_eq!(t.seq, 2);
        assert_eq!(t.fingers[3].p_fc, [3, 2, 3]);
        let mut bad = tac(Finger::Ring, 3);
        bad.data[6] = 0x02;
        s.on_frame(&bad);
        assert_eq!(s.counters().corrupt, 1);
    }

    #[test]
    fn faults_from_status_error_frames_and_config() {
        let c = Codec::default();
        let mut s = HandSession::new(SessionConfig::default());
        let st = |b: u8| c.encode(&Message::Status(Status(b)));
        assert_eq!(s.on_frame(&st(Status::SERVO_ON)), None);
        assert_eq!(
            s.on_frame(&st(Status::SERVO_ON | Status::JOINT_COMM_TIMEOUT)),
            Some(Event::Fault(StopReason::StatusFault(Status(0x09))))
        );
        let info = c.encode(&Message::Information(Information {
            hw_version: 4,
            fw_version: 1,
            hand: 0,
            palm_temp_c: 30,
            status: Status(Status::PALM_OVER_TEMP),
        }));
        assert!(matches!(
            s.on_frame(&info),
            Some(Event::Fault(StopReason::StatusFault(_)))
        ));
        let mut warn = [0u8; 8];
        warn[1] = 0x04;
        assert_eq!(
            s.on_frame(&CanFrame::error(
                crate::frame::error_class::CONTROLLER,
                warn
            )),
            None
        );
        assert_eq!(
            s.on_frame(&CanFrame::error(crate::frame::error_class::BUS_OFF, [0; 8])),
            Some(Event::Fault(StopReason::BusError(BusErrorKind::BusOff)))
        );
        assert_eq!(s.counters().error_frames, 2);
        assert_eq!(
            s.on_frame(&CanFrame::new(0x1A0, &[0; 6]).unwrap()),
            Some(Event::Fault(StopReason::ConfigSeen))
        );
        // Host frames are counted, not faults.
        assert_eq!(s.on_frame(&c.encode(&Message::ServoOn)), None);
        assert_eq!(s.counters().host_frames, 1);
    }

    #[test]
    fn watchdog_trips_after_n_periods() {
        let mut w = Watchdog::new(ms(3), 4, ms(100));
        assert_eq!(w.deadline(), ms(112));
        w.feed(ms(103));
        w.feed(ms(106));
        w.feed(ms(112)); // one cycle missed
        assert_eq!(w.missed_cycles(), 1);
        assert!(w.check(ms(124)).is_ok());
        let e = w.check(ms(125)).unwrap_err();
        assert_eq!(
            e,
            StopReason::FeedbackTimeout {
                last_complete: ms(112),
                noticed_at: ms(125)
            }
        );
        // Sticky: feeding does not re-arm it.
        w.feed(ms(126));
        assert!(w.check(ms(126)).is_err());
        let mut w = Watchdog::new(ms(3), 3, ms(0));
        w.trip(StopReason::WriteFailure);
        w.trip(StopReason::Requested);
        assert_eq!(w.tripped(), Some(StopReason::WriteFailure));
    }

    #[test]
    fn safe_stop_sequence() {
        use crate::transport::memory::VirtualBus;
        let c = Codec::default();
        let fr = safe_stop_frames(&c);
        let ids: Vec<u32> = fr.iter().map(|f| f.id).collect();
        assert_eq!(ids, [0x180, 0x184, 0x188, 0x18C, 0x204, 0x104]);
        assert!(fr[..4].iter().all(|f| f.dlc == 8 && f.data == [0; 8]));
        assert_eq!(fr[4].payload(), &[0; 8]);
        assert_eq!(fr[5].dlc, 0);
        assert!(is_safe_stop_sequence(&c, &fr));
        assert!(!is_safe_stop_sequence(&c, &fr[1..]));
        let mut wrong = fr;
        wrong.swap(4, 5);
        assert!(!is_safe_stop_sequence(&c, &wrong));

        let bus = VirtualBus::default();
        let mut host = bus.node();
        let mut sniffer = bus.node();
        bus.fail_sends(host.index(), 1);
        let report = safe_stop(&mut host, &c);
        assert!(report.complete(), "{report:?}");
        let mut seen = Vec::new();
        while let Some(f) = sniffer.recv_timeout(ms(10)).unwrap() {
            seen.push(f);
        }
        assert!(is_safe_stop_sequence(&c, &seen));
        // Two failures on one frame: reported, the rest still sent.
        bus.fail_sends(host.index(), 2);
        let report = safe_stop(&mut host, &c);
        assert_eq!((report.sent, report.errors.len()), (5, 1));
    }

    #[test]
    fn watchdog_trips_when_sets_come_faster_than_the_period() {
        let p = Duration::from_millis(3);
        // on time, with jitter: never trips
        let mut w = Watchdog::new(p, 5, Duration::ZERO);
        for k in 0..10_000u64 {
            let jitter = Duration::from_micros((k * 7919) % 2000);
            w.feed(p * (k as u32) + jitter);
            assert_eq!(w.tripped(), None, "cycle {k}");
        }
        // a burst of queued sets at once is tolerated up to MAX_BURST_CYCLES
        let mut w = Watchdog::new(p, 5, Duration::ZERO);
        for _ in 0..Watchdog::MAX_BURST_CYCLES {
            w.feed(Duration::from_millis(1));
        }
        assert_eq!(w.tripped(), None);
        // replayed frames: 10 000 sets in 0.45 s
        let mut w = Watchdog::new(p, 5, Duration::ZERO);
        let mut tripped_at = None;
        for k in 0..10_000u32 {
            w.feed(Duration::from_micros(45) * k);
            if w.tripped().is_some() {
                tripped_at = Some(k);
                break;
            }
        }
        let k = tripped_at.expect("replay must trip");
        assert!(k < 20, "tripped after {k} sets");
        assert!(matches!(
            w.check(Duration::from_secs(1)),
            Err(StopReason::FeedbackTooFast { .. })
        ));
        // two hands on one id: twice the rate trips within a few dozen periods
        let mut w = Watchdog::new(p, 5, Duration::ZERO);
        let mut n = 0;
        for k in 0..1000u32 {
            w.feed(p * k);
            w.feed(p * k + Duration::from_micros(1500));
            n = k;
            if w.tripped().is_some() {
                break;
            }
        }
        assert!(w.tripped().is_some() && n < 40, "two hands: {n}");
    }
}
