//! The hand's node on the FMI-LS-BUS CAN terminal (`coupling = bus`): pure logic
//! over `allegro-can`, no FMI.
//!
//! The plant FMU plays the Allegro Hand v4 (and its tactile sensors) the way the
//! HIL emulator does with the plant FMU behind it (`tests/hil/emulator.py`
//! with `tests/hil/plant_fmu_model.py`):
//!
//! * Rx: the CAN Transmit operations of an `Rx_Data` value are the host's frames.
//!   SERVO_ON / SERVO_OFF switch the servo (it starts OFF; OFF zeroes every
//!   duty), SET_TORQUE stores the duty of one finger, SET_PERIOD(0) stops the
//!   reports and SET_PERIOD(p > 0) resumes them (the reports run at the plant's
//!   sample period T_s whatever p says; a p that differs is a warning), RTR
//!   INFORMATION / SERIAL are answered with the next report (the emulator's
//!   replies). CONFIG is never acted on; frames of another device id, malformed
//!   operations and malformed Allegro frames are counted and logged, never a
//!   panic, never a torque that no SET_TORQUE carried.
//! * Torques ([`BusNode::torques`]): `tau_fmu[k] = (duty[j] / duty_per_nm) *
//!   torque_scale` for the hand joint `j = fmu_joints[k]`, while the servo is on,
//!   else 0: the emulator's `duty / duty_per_nm` and `plant_fmu_model.py`'s
//!   `* scale.torque`, in that order.
//! * Tx ([`BusNode::encode_report`]): one report per sample: 4 TACTILE frames
//!   (bus fingers 0..3; finger `fmu_contacts[i]` carries `p_fc[i] /
//!   length_scale` clamped to ±0.32767 m with `contact_valid[i]`, unmapped
//!   fingers no contact; one sequence number per sample, +1 mod 256, the first
//!   report carries 1), then 4 POSITION frames (the 16 angles: FMU joint `k` at
//!   hand joint `fmu_joints[k]`, locked joints at their locked angle), then the
//!   pending RTR replies.
//!
//! Quantisation: exactly the emulator's (cantools 45 over `can/dbc/*.dbc`):
//! degrees `q · (180/π)` clamped to [-166.65, 166.6449], counts
//! `round_half_even(deg / (333.3/65536))`; tactile `round_half_even(p /
//! 1e-5)` after the clamp, where the clamps compare like Python's `min`/`max`
//! (a NaN becomes the upper bound). `allegro_can::scaling::rad_to_counts`
//! (`round_half_away(rad / RAD_PER_COUNT)`) gives the same counts except at an
//! exact half count or within a rounding error of one (never met by a
//! simulated angle in practice; `rad_to_counts_agrees_off_ties` checks it).
//!
//! Where the node differs from the emulator (by design): the reports start on
//! their own at t = 0 (the emulator waits for SET_PERIOD); the plant's time is
//! the master's, so it keeps stepping with zero torques while the reports are
//! stopped (the emulator's model stands still); no STATUS, IMU or TEMPERATURE
//! reports; the tactile frames use `bus_tactile_id` (the emulator uses the
//! hand's device id for them); `duty_per_nm` comes from the joint map (the
//! emulator's `--duty-per-nm`, default 1200 = the paper map's value); a
//! SET_PERIOD of DLC 6 is accepted (allegro-can's decoder; cantools refuses it).

use allegro_can::joint_map::{HAND_JOINTS, JointMap, TACTILE_FINGERS};
use allegro_can::lsbus::{self, CanTransmit, Operation};
use allegro_can::protocol::{self, Information, Status};
use allegro_can::{CanFrame, Codec, DeviceId, Finger, Message};
use serde::{Deserialize, Serialize};

/// Number of `bus_counters`.
pub const N_COUNTERS: usize = 15;

/// Indices into [`BusNode::counters`] (the `bus_counters` output, in this order).
pub mod counter {
    /// Rx_Data values received in `coupling = bus` (Rx_Clock ticks).
    pub const RX_VALUES: usize = 0;
    /// Rx_Data values received in `coupling = arrays`: ignored.
    pub const RX_IGNORED: usize = 1;
    /// Well-formed bus operations decoded.
    pub const OPERATIONS: usize = 2;
    /// Malformed bus operations (allegro_can::lsbus DecodeError).
    pub const FORMAT_ERRORS: usize = 3;
    /// Well-formed operations other than CAN Transmit (CAN FD/XL, Confirm, ...): ignored.
    pub const OPS_IGNORED: usize = 4;
    /// CAN Transmit operations (CAN frames) received.
    pub const CAN_FRAMES: usize = 5;
    /// Frames that are not a valid Allegro/tactile message (wrong DLC, RTR
    /// mismatch, 29-bit id, reserved bits): ignored.
    pub const BAD_FRAMES: usize = 6;
    /// Frames of another device id or of no Allegro message: ignored.
    pub const FOREIGN_FRAMES: usize = 7;
    /// CONFIG frames: never acted on.
    pub const CONFIG_FRAMES: usize = 8;
    /// SET_TORQUE frames applied.
    pub const SET_TORQUE: usize = 9;
    /// SERVO_ON, SERVO_OFF and SET_PERIOD frames applied.
    pub const COMMANDS: usize = 10;
    /// RTR INFORMATION / SERIAL requests (answered with the next report).
    pub const RTR_REQUESTS: usize = 11;
    /// Frames the hand itself sends (POSITION, STATUS, TACTILE, ...) seen on Rx: ignored.
    pub const HAND_FRAMES: usize = 12;
    /// Tx_Data values sent (Tx_Clock ticks).
    pub const TX_VALUES: usize = 13;
    /// CAN frames sent.
    pub const TX_FRAMES: usize = 14;
}

/// The counters' names, in `bus_counters` order (documentation, log lines).
pub const COUNTER_NAMES: [&str; N_COUNTERS] = [
    "rx_values",
    "rx_ignored",
    "operations",
    "format_errors",
    "ops_ignored",
    "can_frames",
    "bad_frames",
    "foreign_frames",
    "config_frames",
    "set_torque",
    "commands",
    "rtr_requests",
    "hand_frames",
    "tx_values",
    "tx_frames",
];

/// Log lines per Rx value about what it held that was not applied; the rest
/// are counted and summed up in one more line.
pub const LOG_LINES_PER_VALUE: usize = 8;

/// The tactile frame's range in metres (int16 counts of 10 µm).
pub const TACTILE_LIMIT_M: f64 = 0.32767;
/// The emulator's angle clamp in degrees (the DBC's signal range).
pub const ANGLE_LIMITS_DEG: (f64, f64) = (-166.65, 166.6449);
/// Degrees per position count: the DBC's factor 0.00508575439453125.
pub const DEG_PER_COUNT: f64 = allegro_can::scaling::DEG_PER_COUNT;

/// The emulator's INFORMATION reply (hw 0x0400, fw 0x0402, right hand, 31 °C).
pub const INFORMATION: Information = Information {
    hw_version: 0x0400,
    fw_version: 0x0402,
    hand: 0,
    palm_temp_c: 31,
    status: Status(0),
};
/// The emulator's SERIAL reply.
pub const SERIAL: [u8; 8] = *b"SAH040E1";

const REPLY_INFORMATION: u8 = 1;
const REPLY_SERIAL: u8 = 2;

/// What the node is built from: the joint map, the ids and the plant's T_s.
#[derive(Debug, Clone, PartialEq)]
pub struct BusConfig {
    /// The hand's device id and the tactile sensors' id.
    pub codec: Codec,
    /// Hand joint of each FMU joint.
    pub fmu_joints: Vec<usize>,
    /// Bus finger of each FMU contact.
    pub fmu_contacts: Vec<usize>,
    /// Locked hand joints' angles (rad), `None` for driven joints.
    pub locked_rad: [Option<f64>; HAND_JOINTS],
    /// Duty counts per bus N·m (`torque.duty_per_nm`).
    pub duty_per_nm: f64,
    /// FMU torque / bus torque (`scale.torque`).
    pub torque_scale: f64,
    /// FMU length / bus length (`scale.length`), for the tactile frames.
    pub length_scale: f64,
    /// The plant's sample period T_s.
    pub sample_period_s: f64,
}

impl BusConfig {
    /// The configuration of a checked joint map.
    pub fn new(map: &JointMap, codec: Codec, sample_period_s: f64) -> BusConfig {
        let mut locked_rad = [None; HAND_JOINTS];
        for l in &map.locked {
            if let Some(slot) = locked_rad.get_mut(l.joint) {
                *slot = Some(l.angle_rad);
            }
        }
        BusConfig {
            codec,
            fmu_joints: map.fmu_joints.clone(),
            fmu_contacts: map.fmu_contacts.clone(),
            locked_rad,
            duty_per_nm: map.torque.duty_per_nm,
            torque_scale: map.torque_scale,
            length_scale: map.length_scale,
            sample_period_s,
        }
    }
}

/// The node's state (plain data, part of the FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusNode {
    /// The servo is on (starts off).
    pub servo_on: bool,
    /// The position/tactile reports run (SET_PERIOD(0) stops them).
    pub reporting: bool,
    /// The last SET_TORQUE duty of each hand joint (finger · 4 + joint).
    pub duty: [i16; HAND_JOINTS],
    /// The last report's tactile sequence number.
    pub seq: u8,
    /// Pending RTR replies (bit 0 INFORMATION, bit 1 SERIAL).
    pub replies: u8,
    /// The `bus_counters` ([`counter`]).
    pub counters: [u64; N_COUNTERS],
}

impl Default for BusNode {
    fn default() -> Self {
        BusNode {
            servo_on: false,
            reporting: true,
            duty: [0; HAND_JOINTS],
            seq: 0,
            replies: 0,
            counters: [0; N_COUNTERS],
        }
    }
}

/// Python's `min(a, b)`: `a` unless `b < a` (so `min(a, NaN)` is `a`).
fn py_min(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// Python's `max(a, b)`: `a` unless `b > a`.
fn py_max(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

/// cantools' raw value of a scaled signal: `round(value / factor)`, halves to even.
fn counts(value: f64, factor: f64) -> i16 {
    let c = (value / factor).round_ties_even();
    // the callers clamp to the signal's range, so c fits; NaN cannot reach here
    c.clamp(f64::from(i16::MIN), f64::from(i16::MAX)) as i16
}

/// The emulator's POSITION counts of an angle (rad).
pub fn position_counts(q_rad: f64) -> i16 {
    let deg = q_rad * (180.0 / std::f64::consts::PI);
    let (lo, hi) = ANGLE_LIMITS_DEG;
    counts(py_max(lo, py_min(hi, deg)), DEG_PER_COUNT)
}

/// The emulator's TACTILE counts of a contact coordinate in FMU metres.
pub fn tactile_counts(p_m: f64, length_scale: f64) -> i16 {
    let p = py_max(
        -TACTILE_LIMIT_M,
        py_min(TACTILE_LIMIT_M, p_m / length_scale),
    );
    counts(p, protocol::tactile::LSB_M)
}

/// Collects the log lines of one Rx value: the first [`LOG_LINES_PER_VALUE`]
/// go out, the rest are counted.
struct Issues<'a> {
    log: &'a mut dyn FnMut(&str),
    n: usize,
}

impl Issues<'_> {
    fn report(&mut self, what: std::fmt::Arguments<'_>) {
        if self.n < LOG_LINES_PER_VALUE {
            (self.log)(&format!("CAN.Rx_Data: {what}"));
        }
        self.n += 1;
    }
}

impl BusNode {
    /// One Rx_Data value (zero or more bus operations), in `coupling = bus`.
    /// Every problem is counted; the first few of a value are logged through
    /// `log` and the rest summed up in one line.
    pub fn receive(&mut self, cfg: &BusConfig, value: &[u8], log: &mut dyn FnMut(&str)) {
        use counter::*;
        self.counters[RX_VALUES] += 1;
        let mut issues = Issues { log, n: 0 };
        for op in lsbus::decode(value) {
            match op {
                Err(e) => {
                    self.counters[FORMAT_ERRORS] += 1;
                    issues.report(format_args!("malformed bus operation ignored: {e}"));
                }
                Ok(Operation::CanTransmit(t)) => {
                    self.counters[OPERATIONS] += 1;
                    self.counters[CAN_FRAMES] += 1;
                    self.transmit(cfg, &t, &mut issues);
                }
                Ok(other) => {
                    self.counters[OPERATIONS] += 1;
                    self.counters[OPS_IGNORED] += 1;
                    issues.report(format_args!(
                        "bus operation {:#x} ignored (the hand is a classic CAN node: only CAN Transmit)",
                        other.op_code()
                    ));
                }
            }
        }
        if issues.n > LOG_LINES_PER_VALUE {
            let n = issues.n - LOG_LINES_PER_VALUE;
            (issues.log)(&format!(
                "CAN.Rx_Data: {n} more operations or frames of this value not applied (bus_counters: {})",
                self.counters_text()
            ));
        }
    }

    /// `name = value` of every counter.
    pub fn counters_text(&self) -> String {
        COUNTER_NAMES
            .iter()
            .zip(self.counters)
            .map(|(n, c)| format!("{n} = {c}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn transmit(&mut self, cfg: &BusConfig, t: &CanTransmit<'_>, issues: &mut Issues<'_>) {
        use counter::*;
        let frame = match t.to_frame() {
            Ok(f) => f,
            Err(e) => {
                self.counters[BAD_FRAMES] += 1;
                issues.report(format_args!("CAN frame {:#x} ignored: {e}", t.id));
                return;
            }
        };
        let m = match cfg.codec.decode(&frame) {
            Ok(m) => m,
            Err(protocol::DecodeError::ConfigSeen(id)) => {
                self.counters[CONFIG_FRAMES] += 1;
                issues.report(format_args!(
                    "CONFIG frame {id:#05x} never acted on (it writes the hand's permanent memory)"
                ));
                return;
            }
            Err(protocol::DecodeError::UnknownId(id)) => {
                self.counters[FOREIGN_FRAMES] += 1;
                issues.report(format_args!(
                    "frame {id:#05x} ignored: not an Allegro message of device {} (tactile {})",
                    cfg.codec.device.get(),
                    cfg.codec.tactile_device.get()
                ));
                return;
            }
            Err(e) => {
                self.counters[BAD_FRAMES] += 1;
                issues.report(format_args!("frame {frame} ignored: {e}"));
                return;
            }
        };
        match m {
            Message::ServoOn => {
                self.counters[COMMANDS] += 1;
                self.servo_on = true;
            }
            Message::ServoOff => {
                self.counters[COMMANDS] += 1;
                self.servo_on = false;
                self.duty = [0; HAND_JOINTS];
            }
            Message::SetPeriod(p) => {
                self.counters[COMMANDS] += 1;
                self.reporting = p.position_ms > 0;
                let ts_ms = cfg.sample_period_s * 1e3;
                if self.reporting && (f64::from(p.position_ms) - ts_ms).abs() > 1e-9 * ts_ms {
                    issues.report(format_args!(
                        "SET_PERIOD asks for position reports every {} ms; the plant reports at its sample period T_s = {ts_ms} ms",
                        p.position_ms
                    ));
                }
            }
            Message::SetTorque { finger, duty } => {
                self.counters[SET_TORQUE] += 1;
                let f = finger.index();
                self.duty[4 * f..4 * f + 4].copy_from_slice(&duty);
            }
            Message::InformationRequest => {
                self.counters[RTR_REQUESTS] += 1;
                self.replies |= REPLY_INFORMATION;
            }
            Message::SerialRequest => {
                self.counters[RTR_REQUESTS] += 1;
                self.replies |= REPLY_SERIAL;
            }
            Message::Information(_)
            | Message::Serial(_)
            | Message::Position { .. }
            | Message::Imu(_)
            | Message::Temperature { .. }
            | Message::Status(_)
            | Message::Tactile(_) => {
                self.counters[HAND_FRAMES] += 1;
                issues.report(format_args!(
                    "frame {frame} ignored: a message the hand sends, not one it receives"
                ));
            }
        }
    }

    /// The FMU torques of the current duty (`out.len()` = number of FMU joints).
    pub fn torques(&self, cfg: &BusConfig, out: &mut [f64]) {
        for (o, &j) in out.iter_mut().zip(&cfg.fmu_joints) {
            *o = if self.servo_on {
                (f64::from(self.duty[j]) / cfg.duty_per_nm) * cfg.torque_scale
            } else {
                0.0
            };
        }
    }

    /// Whether a report is due at a sample instant (reports on, or replies pending).
    pub fn has_report(&self) -> bool {
        self.reporting || self.replies != 0
    }

    /// Appends one sample's frames to `out` as CAN Transmit operations: 4
    /// TACTILE and 4 POSITION frames while the reports run, then the pending RTR
    /// replies. `q` are the FMU joint angles, `p_fc` the contact points (3 per
    /// contact), `valid` the contact flags. Returns the number of frames.
    pub fn encode_report(
        &mut self,
        cfg: &BusConfig,
        q: &[f64],
        p_fc: &[f64],
        valid: &[bool],
        out: &mut Vec<u8>,
    ) -> usize {
        let mut n = 0;
        let mut push = |f: &CanFrame, out: &mut Vec<u8>| {
            // every frame here is an 11-bit data or remote frame of at most 8
            // bytes: conversion and encoding cannot fail
            if let Ok(t) = CanTransmit::from_frame(f)
                && lsbus::encode(&Operation::CanTransmit(t), out).is_ok()
            {
                n += 1;
            }
        };
        if self.reporting {
            self.seq = self.seq.wrapping_add(1);
            let mut contacts = [([0i16; 3], false); TACTILE_FINGERS];
            for (i, &finger) in cfg.fmu_contacts.iter().enumerate() {
                let (Some(p), Some(&v)) = (p_fc.get(3 * i..3 * i + 3), valid.get(i)) else {
                    continue;
                };
                if let Some(c) = contacts.get_mut(finger) {
                    *c = ([0, 1, 2].map(|a| tactile_counts(p[a], cfg.length_scale)), v);
                }
            }
            for (finger, (p_fc, valid)) in Finger::ALL.into_iter().zip(contacts) {
                let m = Message::Tactile(protocol::TactileSample {
                    finger,
                    p_fc,
                    valid,
                    seq: self.seq,
                });
                push(&cfg.codec.encode(&m), out);
            }
            let mut q16 = [0.0; HAND_JOINTS];
            for (j, l) in cfg.locked_rad.iter().enumerate() {
                if let Some(a) = l {
                    q16[j] = *a;
                }
            }
            for (&qk, &j) in q.iter().zip(&cfg.fmu_joints) {
                if let Some(s) = q16.get_mut(j) {
                    *s = qk;
                }
            }
            for finger in Finger::ALL {
                let f = finger.index();
                let counts = [0, 1, 2, 3].map(|k| position_counts(q16[4 * f + k]));
                push(
                    &cfg.codec.encode(&Message::Position { finger, counts }),
                    out,
                );
            }
        }
        if self.replies & REPLY_INFORMATION != 0 {
            let status = Status(if self.servo_on { Status::SERVO_ON } else { 0 });
            let info = Information {
                status,
                ..INFORMATION
            };
            push(&cfg.codec.encode(&Message::Information(info)), out);
        }
        if self.replies & REPLY_SERIAL != 0 {
            push(&cfg.codec.encode(&Message::Serial(SERIAL)), out);
        }
        self.replies = 0;
        self.counters[counter::TX_VALUES] += 1;
        self.counters[counter::TX_FRAMES] += n as u64;
        n
    }
}

/// The hand's device id from an Int32 parameter (0..=3).
pub fn device_id(name: &str, v: i32) -> Result<DeviceId, String> {
    u8::try_from(v)
        .ok()
        .and_then(|b| DeviceId::new(b).ok())
        .ok_or_else(|| format!("parameter `{name}` = {v}: a device id is 0..=3"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use allegro_can::protocol::Periods;
    use allegro_can::scaling::rad_to_counts;

    const PAPER_MAP: &str = include_str!("../../../examples/hil/paper_sim_joint_map.toml");
    const T_S: f64 = 0.003;

    fn cfg() -> BusConfig {
        let map = JointMap::from_toml(PAPER_MAP).expect("paper map");
        BusConfig::new(&map, Codec::default(), T_S)
    }

    fn ops(frames: &[CanFrame]) -> Vec<u8> {
        let mut v = Vec::new();
        for f in frames {
            let t = CanTransmit::from_frame(f).expect("frame");
            lsbus::encode(&Operation::CanTransmit(t), &mut v).expect("op");
        }
        v
    }

    fn msgs(c: &Codec, m: &[Message]) -> Vec<u8> {
        ops(&m.iter().map(|m| c.encode(m)).collect::<Vec<_>>())
    }

    fn rx(node: &mut BusNode, cfg: &BusConfig, value: &[u8]) -> Vec<String> {
        let mut lines = Vec::new();
        node.receive(cfg, value, &mut |l| lines.push(l.to_string()));
        lines
    }

    fn set_torque(duty: [[i16; 4]; 4]) -> Vec<Message> {
        Finger::ALL
            .map(|finger| Message::SetTorque {
                finger,
                duty: duty[finger.index()],
            })
            .to_vec()
    }

    fn torques(node: &BusNode, cfg: &BusConfig) -> Vec<f64> {
        let mut t = vec![f64::NAN; cfg.fmu_joints.len()];
        node.torques(cfg, &mut t);
        t
    }

    /// One report of a known state, byte for byte (the frames' data as cantools
    /// 45.1.0 encodes them for the emulator; LS-BUS §4.5.1.2.1 CAN
    /// Transmit: op 0x10, length 24, id, ide 0, rtr 0, data length 8, data).
    #[test]
    fn golden_bytes_of_one_report() {
        let cfg = cfg();
        let mut node = BusNode::default();
        // q: FMU joints (hand 0, 1, 2, 4, 5, 6, 12, 13, 14)
        let q = [0.1, -0.2, 0.5, 0.0, 1.0, -1.0, 0.3, 0.6, 0.9];
        // p_fc in FMU metres (length scale 10): fingers 0, 1, 3
        let p = [
            0.01, -0.02, 0.123, // index
            0.0, 0.0, 0.0, // middle
            4.0, -4.0, 0.000_05, // thumb: clamped to +-0.32767 m on the bus
        ];
        let valid = [true, false, true];
        let mut out = Vec::new();
        assert_eq!(node.encode_report(&cfg, &q, &p, &valid, &mut out), 8);
        let mut want = Vec::new();
        let mut op = |id: u32, d: [u8; 8]| {
            want.extend_from_slice(&[0x10, 0, 0, 0, 24, 0, 0, 0]);
            want.extend_from_slice(&id.to_le_bytes());
            want.extend_from_slice(&[0, 0, 8, 0]);
            want.extend_from_slice(&d);
        };
        // TACTILE: counts of 10 um after / 10; flags; seq 1
        // index: 0.001 m = 100, -0.002 = -200, 0.0123 = 1230
        op(0x540, [100, 0, 0x38, 0xFF, 0xCE, 0x04, 1, 1]);
        op(0x544, [0, 0, 0, 0, 0, 0, 0, 1]);
        op(0x548, [0, 0, 0, 0, 0, 0, 0, 1]);
        // thumb: 32767, -32767, round_half_even(0.5) = 0
        op(0x54C, [0xFF, 0x7F, 0x01, 0x80, 0, 0, 1, 1]);
        // POSITION: round_half_even(deg / 0.00508575439453125)
        // 0.1 rad = 1126.6 -> 1127 (0x0467); -0.2 -> -2253 (0xF733); 0.5 -> 5633 (0x1601);
        // joint 3 locked at 45 deg -> 8848 (0x2290)
        op(0x080, [0x67, 0x04, 0x33, 0xF7, 0x01, 0x16, 0x90, 0x22]);
        // 0.0, 1.0 -> 11266 (0x2C02), -1.0 -> -11266 (0xD3FE), joint 7 at 45 deg
        op(0x084, [0, 0, 0x02, 0x2C, 0xFE, 0xD3, 0x90, 0x22]);
        // ring locked: 0, -10 deg -> -1966 (0xF852), 45, 45
        op(0x088, [0, 0, 0x52, 0xF8, 0x90, 0x22, 0x90, 0x22]);
        // 0.3 -> 3380 (0x0D34), 0.6 -> 6760 (0x1A68), 0.9 -> 10139 (0x279B), joint 15 at 45
        op(0x08C, [0x34, 0x0D, 0x68, 0x1A, 0x9B, 0x27, 0x90, 0x22]);
        assert_eq!(out, want, "\n{out:02x?}\n{want:02x?}");
        // the next report carries the next sequence number
        let mut out2 = Vec::new();
        node.encode_report(&cfg, &q, &p, &valid, &mut out2);
        assert_eq!(out2[16 + 7], 2);
        assert_eq!(node.counters[counter::TX_VALUES], 2);
        assert_eq!(node.counters[counter::TX_FRAMES], 16);
    }

    /// The counts as cantools gives them (the emulator's encoding): computed
    /// with cantools 45.1.0 over can/dbc/allegro_v4.dbc and tactile.dbc.
    #[test]
    fn counts_are_the_emulators() {
        for (q, want) in [
            (0.1, 1127),
            (-0.2, -2253),
            (0.5, 5633),
            (1.0, 11266),
            (std::f64::consts::FRAC_PI_4, 8848),
            (3.0, 32767),
            (-3.0, -32768),
            (f64::NAN, 32767),
        ] {
            assert_eq!(position_counts(q), want, "{q}");
        }
        // an exact half count rounds to even, as Python's round does
        assert_eq!(counts(2.5, 1.0), 2);
        assert_eq!(counts(3.5, 1.0), 4);
        assert_eq!(counts(-2.5, 1.0), -2);
        assert_eq!(tactile_counts(0.000_05, 10.0), 0); // 0.5 count -> 0
        // 1.5e-5 m is just below 1.5 counts in floating point: 1, as cantools gives
        assert_eq!(tactile_counts(0.000_15, 10.0), 1);
        assert_eq!(tactile_counts(-4.0, 10.0), -32767);
        assert_eq!(tactile_counts(f64::NAN, 10.0), 32767);
    }

    /// allegro-can's rad_to_counts gives the same counts away from half counts.
    #[test]
    fn rad_to_counts_agrees_off_ties() {
        let mut differ = 0;
        for k in -29_000..29_000 {
            let q = f64::from(k) * 1e-4;
            if position_counts(q) != rad_to_counts(q) {
                differ += 1;
            }
        }
        assert_eq!(differ, 0);
    }

    /// SET_TORQUE → tau exactly as plant_fmu_model.py computes it:
    /// `(duty / duty_per_nm) * torque_scale` at the FMU joint's hand joint.
    #[test]
    fn set_torque_gives_the_emulators_torques() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        let duty = [
            [100, -200, 300, 7],
            [-1200, 1200, 1, -1],
            [5, 5, 5, 5],
            [-33, 77, 999, 11],
        ];
        // servo off: the duty is kept, the torques are zero
        rx(&mut node, &cfg, &msgs(&c, &set_torque(duty)));
        assert_eq!(torques(&node, &cfg), vec![0.0; 9]);
        rx(&mut node, &cfg, &msgs(&c, &[Message::ServoOn]));
        let t = torques(&node, &cfg);
        for (k, &j) in cfg.fmu_joints.iter().enumerate() {
            let want = (f64::from(duty[j / 4][j % 4]) / 1200.0) * 100.0;
            assert_eq!(t[k].to_bits(), want.to_bits(), "joint {j}");
        }
        assert_eq!(t[0], 100.0 / 1200.0 * 100.0);
        assert_eq!(node.counters[counter::SET_TORQUE], 4);
        // SERVO_OFF zeroes the duty: SERVO_ON again gives zero torques
        rx(
            &mut node,
            &cfg,
            &msgs(&c, &[Message::ServoOff, Message::ServoOn]),
        );
        assert_eq!(torques(&node, &cfg), vec![0.0; 9]);
        assert_eq!(node.duty, [0; 16]);
    }

    #[test]
    fn set_period_stops_and_resumes_the_reports() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        assert!(node.reporting);
        rx(
            &mut node,
            &cfg,
            &msgs(&c, &[Message::SetPeriod(Periods::OFF)]),
        );
        assert!(!node.reporting && !node.has_report());
        let mut out = Vec::new();
        assert_eq!(
            node.encode_report(&cfg, &[0.0; 9], &[0.0; 9], &[false; 3], &mut out),
            0
        );
        assert!(out.is_empty());
        let l = rx(
            &mut node,
            &cfg,
            &msgs(&c, &[Message::SetPeriod(Periods::position_only(3))]),
        );
        assert!(node.reporting && l.is_empty(), "{l:?}");
        let l = rx(
            &mut node,
            &cfg,
            &msgs(&c, &[Message::SetPeriod(Periods::position_only(5))]),
        );
        assert!(node.reporting);
        assert!(
            l[0].contains("every 5 ms") && l[0].contains("T_s = 3 ms"),
            "{l:?}"
        );
    }

    #[test]
    fn rtr_requests_are_answered_with_the_next_report() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        rx(
            &mut node,
            &cfg,
            &msgs(
                &c,
                &[
                    Message::InformationRequest,
                    Message::SerialRequest,
                    Message::SetPeriod(Periods::OFF),
                ],
            ),
        );
        assert!(node.has_report());
        let mut out = Vec::new();
        assert_eq!(
            node.encode_report(&cfg, &[0.0; 9], &[0.0; 9], &[false; 3], &mut out),
            2
        );
        let frames: Vec<Message> = lsbus::decode(&out)
            .map(|op| match op.expect("op") {
                Operation::CanTransmit(t) => c.decode(&t.to_frame().expect("frame")).expect("msg"),
                o => panic!("{o:?}"),
            })
            .collect();
        assert_eq!(
            frames,
            [Message::Information(INFORMATION), Message::Serial(SERIAL)]
        );
        assert!(!node.has_report());
    }

    /// Every kind of bad input is counted (one counter each), logged a bounded
    /// number of times, and changes no torque.
    #[test]
    fn bad_input_is_counted_and_never_applied() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        rx(
            &mut node,
            &cfg,
            &msgs(
                &c,
                &[
                    Message::ServoOn,
                    Message::SetTorque {
                        finger: Finger::Index,
                        duty: [10, 20, 30, 40],
                    },
                ],
            ),
        );
        let before = torques(&node, &cfg);
        let base = node.counters;
        let mut value = Vec::new();
        // unknown op code 0x99, well framed (skipped by its length)
        value.extend_from_slice(&[0x99, 0, 0, 0, 12, 0, 0, 0, 1, 2, 3, 4]);
        // CAN Transmit whose data length disagrees with its length
        value.extend_from_slice(&[0x10, 0, 0, 0, 17, 0, 0, 0, 0x80, 1, 0, 0, 0, 0, 5, 0, 0]);
        // a CAN FD Transmit (well-formed, ignored)
        lsbus::encode(
            &Operation::CanFdTransmit(lsbus::CanFdTransmit {
                id: 0x180,
                ide: false,
                brs: false,
                esi: false,
                data: &[1; 8],
            }),
            &mut value,
        )
        .expect("fd");
        // a 29-bit SET_TORQUE id
        lsbus::encode(
            &Operation::CanTransmit(CanTransmit {
                id: 0x180,
                ide: true,
                rtr: false,
                data: &[9; 8],
            }),
            &mut value,
        )
        .expect("ext");
        let frames = [
            // SET_TORQUE with the wrong DLC (truncated)
            CanFrame::new(0x180, &[1, 2, 3, 4, 5]).expect("f"),
            // SET_TORQUE of device 1
            CanFrame::new(0x181, &[9; 8]).expect("f"),
            // CONFIG
            CanFrame::new(0x1A0, &[0; 6]).expect("f"),
            // a POSITION frame (the hand's own kind)
            CanFrame::new(0x080, &[0; 8]).expect("f"),
            // an id of nothing
            CanFrame::new(0x7FF, &[]).expect("f"),
        ];
        value.extend_from_slice(&ops(&frames));
        // and last a truncated header: the decoder stops there
        value.extend_from_slice(&[0x10, 0, 0]);
        let lines = rx(&mut node, &cfg, &value);
        let d: Vec<u64> = node.counters.iter().zip(base).map(|(a, b)| a - b).collect();
        use counter::*;
        assert_eq!(d[RX_VALUES], 1);
        assert_eq!(d[FORMAT_ERRORS], 3, "{lines:?}"); // unknown op, data length, truncated
        assert_eq!(d[OPS_IGNORED], 1);
        assert_eq!(d[CAN_FRAMES], 6);
        assert_eq!(d[OPERATIONS], 7);
        assert_eq!(d[BAD_FRAMES], 2); // extended id, wrong DLC
        assert_eq!(d[FOREIGN_FRAMES], 2); // device 1, 0x7FF
        assert_eq!(d[CONFIG_FRAMES], 1);
        assert_eq!(d[HAND_FRAMES], 1);
        assert_eq!(d[SET_TORQUE] + d[COMMANDS] + d[RTR_REQUESTS], 0);
        assert_eq!(torques(&node, &cfg), before);
        // 10 issues: 8 lines and a summary
        assert_eq!(lines.len(), LOG_LINES_PER_VALUE + 1, "{lines:#?}");
        assert!(lines.iter().any(|l| l.contains("CONFIG")), "{lines:#?}");
        assert!(lines[LOG_LINES_PER_VALUE].contains("2 more"), "{lines:?}");
        // an empty value holds no operation
        assert!(rx(&mut node, &cfg, &[]).is_empty());
        assert_eq!(node.counters[RX_VALUES], base[RX_VALUES] + 2);
    }

    /// Several operations in one value are applied in order (the last
    /// SET_TORQUE of a finger wins).
    #[test]
    fn several_operations_in_one_value() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        let mut m = vec![Message::ServoOn];
        m.extend(set_torque([[1; 4]; 4]));
        m.extend(set_torque([[2; 4]; 4]));
        rx(&mut node, &cfg, &msgs(&c, &m));
        assert_eq!(node.duty, [2; 16]);
        assert_eq!(node.counters[counter::SET_TORQUE], 8);
        assert_eq!(node.counters[counter::OPERATIONS], 9);
    }

    /// A flood of 10 000 frames in one value, good and bad mixed: no panic,
    /// every frame counted, at most a few log lines, and only what SET_TORQUE
    /// carried reaches the torques.
    #[test]
    fn a_flood_of_frames_in_one_value() {
        let cfg = cfg();
        let c = cfg.codec;
        let mut node = BusNode::default();
        let mut frames = Vec::new();
        for k in 0..10_000u32 {
            frames.push(match k % 4 {
                0 => CanFrame::new(0x1A0, &[0; 6]).expect("f"),
                1 => CanFrame::new(0x181, &[0x55; 8]).expect("f"),
                2 => CanFrame::new(0x184, &[0x55; 3]).expect("f"),
                _ => c.encode(&Message::SetTorque {
                    finger: Finger::Thumb,
                    duty: [(k % 1000) as i16, 0, 0, 0],
                }),
            });
        }
        frames.push(c.encode(&Message::ServoOn));
        let value = ops(&frames);
        let lines = rx(&mut node, &cfg, &value);
        assert!(lines.len() <= LOG_LINES_PER_VALUE + 1, "{}", lines.len());
        use counter::*;
        assert_eq!(node.counters[CAN_FRAMES], 10_001);
        assert_eq!(node.counters[CONFIG_FRAMES], 2500);
        assert_eq!(node.counters[FOREIGN_FRAMES], 2500);
        assert_eq!(node.counters[BAD_FRAMES], 2500);
        assert_eq!(node.counters[SET_TORQUE], 2500);
        // the last SET_TORQUE: k = 9999 -> duty 999 on hand joint 12 (thumb 1)
        assert_eq!(node.duty[12], 999);
        assert_eq!(node.duty.iter().filter(|&&d| d != 0).count(), 1);
        let t = torques(&node, &cfg);
        assert_eq!(t[6], 999.0 / 1200.0 * 100.0);
        assert_eq!(t.iter().filter(|&&x| x != 0.0).count(), 1);
    }

    /// Random bytes never panic the node nor start the servo.
    #[test]
    fn random_values_never_panic() {
        let cfg = cfg();
        let mut node = BusNode::default();
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for len in 0..400usize {
            let v: Vec<u8> = (0..len)
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    x as u8
                })
                .collect();
            rx(&mut node, &cfg, &v);
        }
        assert!(!node.servo_on);
        assert_eq!(torques(&node, &cfg), vec![0.0; 9]);
        assert_eq!(node.counters[counter::RX_VALUES], 400);
    }

    #[test]
    fn device_ids() {
        assert_eq!(device_id("bus_device_id", 3).map(DeviceId::get), Ok(3));
        for bad in [-1, 4, 300] {
            let e = device_id("bus_device_id", bad).expect_err("bad id");
            assert!(e.contains("bus_device_id") && e.contains("0..=3"), "{e}");
        }
    }

    #[test]
    fn other_device_ids_address_their_own_frames() {
        let map = JointMap::from_toml(PAPER_MAP).expect("paper map");
        let codec = Codec {
            device: DeviceId::new(2).expect("id"),
            tactile_device: DeviceId::new(1).expect("id"),
        };
        let cfg = BusConfig::new(&map, codec, T_S);
        let mut node = BusNode::default();
        // device 0's SERVO_ON is foreign; device 2's is applied
        rx(
            &mut node,
            &cfg,
            &msgs(&Codec::default(), &[Message::ServoOn]),
        );
        assert!(!node.servo_on);
        assert_eq!(node.counters[counter::FOREIGN_FRAMES], 1);
        rx(&mut node, &cfg, &msgs(&codec, &[Message::ServoOn]));
        assert!(node.servo_on);
        let mut out = Vec::new();
        node.encode_report(&cfg, &[0.0; 9], &[0.0; 9], &[false; 3], &mut out);
        let ids: Vec<u32> = lsbus::decode(&out)
            .map(|op| match op.expect("op") {
                Operation::CanTransmit(t) => t.id,
                o => panic!("{o:?}"),
            })
            .collect();
        assert_eq!(
            ids,
            [0x541, 0x545, 0x549, 0x54D, 0x082, 0x086, 0x08A, 0x08E]
        );
    }
}
