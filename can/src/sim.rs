//! A simulated Allegro v4 hand for the in-memory bus ([`crate::transport::memory`]):
//! deterministic tests of handshakes, cycle assembly, watchdogs and safe
//! stops without any process or socket. (The Python emulator in
//! `tests/hil/` is the independent one.)

use std::time::Duration;

use crate::frame::CanFrame;
use crate::protocol::{Codec, Information, Message, Periods, Status};
use crate::transport::memory::Device;

/// Faults the simulated hand can be told to produce.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SimFaults {
    /// Stop sending POSITION frames from this time on.
    pub stop_feedback_at: Option<Duration>,
    /// Send the thumb's POSITION frame with DLC 6 in every cycle from this
    /// cycle index on, for `truncate_count` cycles.
    pub truncate_from_cycle: Option<u64>,
    /// See `truncate_from_cycle`.
    pub truncate_count: u64,
    /// STATUS bits to report (sent with every position set when non-zero).
    pub status_bits: u8,
    /// Do not answer RTR INFORMATION.
    pub mute_information: bool,
}

/// A hand with a trivial joint model: each joint's counts move by
/// `duty × gain` per period.
#[derive(Clone, Debug)]
pub struct SimHand {
    /// Device ids.
    pub codec: Codec,
    /// Reported INFORMATION.
    pub info: Information,
    /// Reported SERIAL.
    pub serial: [u8; 8],
    /// Current counts.
    pub counts: [[i16; 4]; 4],
    /// Counts per duty per period.
    pub gain: f64,
    /// Faults.
    pub faults: SimFaults,
    /// Every frame the hand received, with the time.
    pub received: Vec<(Duration, CanFrame)>,
    periods: Periods,
    servo_on: bool,
    duty: [[i16; 4]; 4],
    next_report: Option<Duration>,
    cycle: u64,
}

impl SimHand {
    /// A right hand, firmware 0x0402, all joints at 0.
    pub fn new(codec: Codec) -> Self {
        Self {
            codec,
            info: Information {
                hw_version: 0x0400,
                fw_version: 0x0402,
                hand: 0,
                palm_temp_c: 31,
                status: Status(0),
            },
            serial: *b"SAH040X1",
            counts: [[0; 4]; 4],
            gain: 0.0,
            faults: SimFaults::default(),
            received: Vec::new(),
            periods: Periods::OFF,
            servo_on: false,
            duty: [[0; 4]; 4],
            next_report: None,
            cycle: 0,
        }
    }

    /// Servo state.
    pub fn servo_on(&self) -> bool {
        self.servo_on
    }

    /// Current period settings.
    pub fn periods(&self) -> Periods {
        self.periods
    }

    /// Last duty per finger.
    pub fn duty(&self) -> [[i16; 4]; 4] {
        self.duty
    }

    /// The received frames only.
    pub fn received_frames(&self) -> Vec<CanFrame> {
        self.received.iter().map(|(_, f)| *f).collect()
    }
}

impl Device for SimHand {
    fn on_frame(&mut self, frame: &CanFrame, now: Duration) -> Vec<CanFrame> {
        let Ok(m) = self.codec.decode(frame) else {
            return Vec::new();
        };
        if matches!(
            m,
            Message::ServoOn
                | Message::ServoOff
                | Message::SetPeriod(_)
                | Message::SetTorque { .. }
                | Message::InformationRequest
                | Message::SerialRequest
        ) {
            self.received.push((now, *frame));
        }
        match m {
            Message::InformationRequest if !self.faults.mute_information => {
                let mut info = self.info;
                info.status = Status(
                    self.faults.status_bits | if self.servo_on { Status::SERVO_ON } else { 0 },
                );
                vec![self.codec.encode(&Message::Information(info))]
            }
            Message::SerialRequest => vec![self.codec.encode(&Message::Serial(self.serial))],
            Message::SetPeriod(p) => {
                self.periods = p;
                self.next_report = (p.position_ms > 0)
                    .then(|| now + Duration::from_millis(u64::from(p.position_ms)));
                Vec::new()
            }
            Message::ServoOn => {
                self.servo_on = true;
                Vec::new()
            }
            Message::ServoOff => {
                self.servo_on = false;
                self.duty = [[0; 4]; 4];
                Vec::new()
            }
            Message::SetTorque { finger, duty } => {
                if self.servo_on {
                    self.duty[finger.index()] = duty;
                }
                Vec::new()
            }
            _ => Vec::new(),
        }
    }

    fn next_wakeup(&self) -> Option<Duration> {
        self.next_report
    }

    fn on_wakeup(&mut self, now: Duration) -> Vec<CanFrame> {
        let period = Duration::from_millis(u64::from(self.periods.position_ms));
        self.next_report = (!period.is_zero()).then(|| now + period);
        if self.faults.stop_feedback_at.is_some_and(|t| now >= t) {
            return Vec::new();
        }
        for (f, d) in self.counts.iter_mut().zip(self.duty) {
            for (c, u) in f.iter_mut().zip(d) {
                let v = f64::from(*c) + f64::from(u) * self.gain;
                *c = v.clamp(f64::from(i16::MIN), f64::from(i16::MAX)) as i16;
            }
        }
        let mut out: Vec<CanFrame> = crate::protocol::Finger::ALL
            .iter()
            .map(|&finger| {
                self.codec.encode(&Message::Position {
                    finger,
                    counts: self.counts[finger.index()],
                })
            })
            .collect();
        if let Some(from) = self.faults.truncate_from_cycle
            && self.cycle >= from
            && self.cycle < from + self.faults.truncate_count
            && let Some(thumb) = out.get_mut(3)
        {
            thumb.dlc = 6;
        }
        if self.faults.status_bits != 0 {
            let bits = self.faults.status_bits | if self.servo_on { Status::SERVO_ON } else { 0 };
            out.push(self.codec.encode(&Message::Status(Status(bits))));
        }
        self.cycle += 1;
        out
    }
}
