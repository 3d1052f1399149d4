//! Allegro Hand v4 CAN protocol (and the project's tactile frames): pure
//! encode/decode, no I/O.
//!
//! Frame id = `(message_id << 2) | device_id`, 11-bit, little-endian fields.
//!
//! # CONFIG (0x68) is deliberately not encodable
//!
//! Message 0x68 (`CONFIG`, CAN id 0x1A0 on device 0) writes the hand's
//! permanent memory (device id, hand side, calibration). A wrong or
//! interrupted write can leave a hand that no longer answers on the expected
//! id or reports wrong angles, and nothing in a control loop ever needs it.
//! [`Message`] has no CONFIG variant, so no code built on this crate can send
//! it by accident; [`Codec::decode`] recognises the id and reports
//! [`DecodeError::ConfigSeen`] so a sniffer or an emulator can flag a host that
//! does.

use crate::frame::{CanFrame, FrameError};

/// Message ids (before the `<< 2 | device` shift).
pub mod msg {
    /// STATUS, hand→host, DLC 1.
    pub const STATUS: u32 = 0x10;
    /// POSITION finger 1 (index); fingers 2–4 follow.
    pub const POSITION: u32 = 0x20;
    /// IMU quaternion, hand→host, DLC 8.
    pub const IMU: u32 = 0x30;
    /// TEMPERATURE finger 1; fingers 2–4 follow. DLC 4.
    pub const TEMPERATURE: u32 = 0x38;
    /// SERVO_ON, host→hand, DLC 0.
    pub const SERVO_ON: u32 = 0x40;
    /// SERVO_OFF, host→hand, DLC 0.
    pub const SERVO_OFF: u32 = 0x41;
    /// SET_TORQUE finger 1; fingers 2–4 follow. DLC 8.
    pub const SET_TORQUE: u32 = 0x60;
    /// CONFIG: writes permanent memory. Never sent by this crate.
    pub const CONFIG: u32 = 0x68;
    /// INFORMATION: RTR request from the host, 7-byte reply from the hand.
    pub const INFORMATION: u32 = 0x80;
    /// SET_PERIOD, host→hand, DLC 8.
    pub const SET_PERIOD: u32 = 0x81;
    /// SERIAL: RTR request from the host, 8-byte ASCII reply.
    pub const SERIAL: u32 = 0x88;
    /// Project-defined TACTILE finger 1 (see [`super::tactile`]); fingers 2–4 follow.
    pub const TACTILE: u32 = 0x150;
}

/// Allegro device id, 0..=3 (stored in the hand; 0 by default).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(try_from = "u8", into = "u8")]
pub struct DeviceId(u8);

impl DeviceId {
    /// Device id 0, the factory default.
    pub const DEFAULT: DeviceId = DeviceId(0);

    /// A device id; only the low two bits exist on the bus.
    pub fn new(id: u8) -> Result<Self, ProtocolError> {
        if id <= 3 {
            Ok(Self(id))
        } else {
            Err(ProtocolError::BadDeviceId(id))
        }
    }

    /// The raw value.
    pub fn get(self) -> u8 {
        self.0
    }
}

impl TryFrom<u8> for DeviceId {
    type Error = ProtocolError;
    fn try_from(id: u8) -> Result<Self, ProtocolError> {
        Self::new(id)
    }
}

impl From<DeviceId> for u8 {
    fn from(d: DeviceId) -> u8 {
        d.0
    }
}

/// The CAN id of message `msg_id` for `device`.
pub fn can_id(msg_id: u32, device: DeviceId) -> u32 {
    (msg_id << 2) | u32::from(device.0)
}

/// Split a CAN id into `(message id, device id)`.
pub fn split_id(id: u32) -> (u32, DeviceId) {
    (id >> 2, DeviceId((id & 3) as u8))
}

/// The four fingers in Allegro bus order (finger 1..4).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum Finger {
    /// Finger 1: index, joints 0–3.
    Index = 0,
    /// Finger 2: middle, joints 4–7.
    Middle = 1,
    /// Finger 3: ring, joints 8–11.
    Ring = 2,
    /// Finger 4: thumb, joints 12–15.
    Thumb = 3,
}

impl Finger {
    /// All fingers in bus order.
    pub const ALL: [Finger; 4] = [Finger::Index, Finger::Middle, Finger::Ring, Finger::Thumb];

    /// From a zero-based index 0..=3.
    pub fn from_index(i: usize) -> Option<Finger> {
        Finger::ALL.get(i).copied()
    }

    /// Zero-based index.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// SET_PERIOD payload: report periods in ms; 0 stops that report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Periods {
    /// POSITION period (3 ms in the v4 driver).
    pub position_ms: u16,
    /// IMU period.
    pub imu_ms: u16,
    /// TEMPERATURE period.
    pub temperature_ms: u16,
    /// STATUS period.
    pub status_ms: u16,
}

impl Periods {
    /// All reports stopped (used by the safe stop).
    pub const OFF: Periods = Periods {
        position_ms: 0,
        imu_ms: 0,
        temperature_ms: 0,
        status_ms: 0,
    };

    /// Position reports only, every `ms`.
    pub fn position_only(ms: u16) -> Self {
        Periods {
            position_ms: ms,
            ..Periods::OFF
        }
    }
}

/// STATUS byte (also the last byte of INFORMATION).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct Status(pub u8);

impl Status {
    /// bit 0: servo on.
    pub const SERVO_ON: u8 = 0x01;
    /// bit 1: joint over-temperature.
    pub const JOINT_OVER_TEMP: u8 = 0x02;
    /// bit 2: throttling.
    pub const THROTTLING: u8 = 0x04;
    /// bit 3: joint communication timeout.
    pub const JOINT_COMM_TIMEOUT: u8 = 0x08;
    /// bit 4: palm over-temperature.
    pub const PALM_OVER_TEMP: u8 = 0x10;
    /// The bits treated as faults by default (all but servo-on).
    pub const FAULT_MASK: u8 =
        Self::JOINT_OVER_TEMP | Self::THROTTLING | Self::JOINT_COMM_TIMEOUT | Self::PALM_OVER_TEMP;

    /// Servo is on.
    pub fn servo_on(self) -> bool {
        self.0 & Self::SERVO_ON != 0
    }

    /// Fault bits set, under `mask`.
    pub fn faults(self, mask: u8) -> u8 {
        self.0 & mask
    }

    /// Names of the bits set.
    pub fn describe(self) -> Vec<&'static str> {
        let names = [
            (Self::SERVO_ON, "servo on"),
            (Self::JOINT_OVER_TEMP, "joint over-temperature"),
            (Self::THROTTLING, "throttling"),
            (Self::JOINT_COMM_TIMEOUT, "joint communication timeout"),
            (Self::PALM_OVER_TEMP, "palm over-temperature"),
        ];
        names
            .iter()
            .filter(|(b, _)| self.0 & b != 0)
            .map(|(_, n)| *n)
            .collect()
    }
}

/// INFORMATION reply (7 bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Information {
    /// Hardware version.
    pub hw_version: u16,
    /// Firmware version.
    pub fw_version: u16,
    /// Hand type: 0 = right, 1 = left.
    pub hand: u8,
    /// Palm temperature, °C.
    pub palm_temp_c: i8,
    /// Status byte.
    pub status: Status,
}

impl Information {
    /// Right hand (`hand == 0`).
    pub fn is_right(&self) -> bool {
        self.hand == 0
    }
}

/// One tactile sample of one finger (project-defined frame, see [`tactile`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct TactileSample {
    /// Finger.
    pub finger: Finger,
    /// Contact location `p_fc` in the fingertip frame, units of
    /// [`tactile::LSB_M`] (10 µm).
    pub p_fc: [i16; 3],
    /// Contact present (bit 0 of the flags byte).
    pub valid: bool,
    /// Sample sequence counter, the same on the 4 frames of one sample, wraps.
    pub seq: u8,
}

impl TactileSample {
    /// From metres, rounding and saturating to the int16 range
    /// (saturation is reported as an error; NaN too).
    pub fn from_metres(
        finger: Finger,
        p_fc_m: [f64; 3],
        valid: bool,
        seq: u8,
    ) -> Result<Self, ProtocolError> {
        let mut p = [0i16; 3];
        for (out, v) in p.iter_mut().zip(p_fc_m) {
            let c = (v / tactile::LSB_M).round();
            if !c.is_finite() || c < f64::from(i16::MIN) || c > f64::from(i16::MAX) {
                return Err(ProtocolError::TactileOutOfRange(v));
            }
            *out = c as i16;
        }
        Ok(Self {
            finger,
            p_fc: p,
            valid,
            seq,
        })
    }

    /// `p_fc` in metres.
    pub fn p_fc_m(&self) -> [f64; 3] {
        self.p_fc.map(|c| f64::from(c) * tactile::LSB_M)
    }
}

/// The tactile frame layout (project-defined; the v4 bus has no tactile data).
///
/// One frame per finger, CAN id `((0x150 + finger) << 2) | sensor_id`, i.e.
/// 0x540, 0x544, 0x548, 0x54C for sensor id 0 (0x540..=0x54F for all sensor
/// ids). The Allegro ids for every device id lie in 0x040..=0x223, so they
/// never collide, and the tactile ids rank below POSITION/SET_TORQUE in
/// arbitration. DLC 8:
///
/// | bytes | field | type | unit |
/// |---|---|---|---|
/// | 0–1 | p_fc x | int16 LE | 10 µm (1e-5 m) |
/// | 2–3 | p_fc y | int16 LE | 10 µm |
/// | 4–5 | p_fc z | int16 LE | 10 µm |
/// | 6 | flags: bit 0 valid (contact), bits 1–7 reserved, 0 | u8 | |
/// | 7 | sequence counter, same on the 4 frames of one sample | u8 | |
pub mod tactile {
    /// Metres per count of `p_fc`.
    pub const LSB_M: f64 = 1e-5;
    /// Flags bit: contact valid.
    pub const FLAG_VALID: u8 = 0x01;
    /// DLC of a tactile frame.
    pub const DLC: u8 = 8;
}

/// Every message the crate can encode or decode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Message {
    /// Host→hand SERVO_ON.
    ServoOn,
    /// Host→hand SERVO_OFF.
    ServoOff,
    /// Host→hand SET_PERIOD.
    SetPeriod(Periods),
    /// Host→hand SET_TORQUE for one finger: duty of joints 1..4.
    SetTorque {
        /// Finger.
        finger: Finger,
        /// Duty per joint.
        duty: [i16; 4],
    },
    /// Host→hand RTR asking for INFORMATION.
    InformationRequest,
    /// Host→hand RTR asking for SERIAL.
    SerialRequest,
    /// Hand→host INFORMATION reply.
    Information(Information),
    /// Hand→host SERIAL reply (ASCII).
    Serial([u8; 8]),
    /// Hand→host POSITION of one finger, raw counts.
    Position {
        /// Finger.
        finger: Finger,
        /// Counts per joint (× 333.3/65536 °).
        counts: [i16; 4],
    },
    /// Hand→host IMU quaternion W, X, Y, Z (raw int16).
    Imu([i16; 4]),
    /// Hand→host TEMPERATURE of one finger, °C per joint.
    Temperature {
        /// Finger.
        finger: Finger,
        /// °C per joint.
        celsius: [i8; 4],
    },
    /// Hand→host STATUS.
    Status(Status),
    /// Tactile sensor→host contact location (project-defined).
    Tactile(TactileSample),
}

/// Errors building a message.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ProtocolError {
    /// Device id above 3.
    #[error("device id {0} is not in 0..=3")]
    BadDeviceId(u8),
    /// A tactile coordinate does not fit the int16 range, or is not finite.
    #[error("tactile coordinate {0} m does not fit the frame (±0.327 m)")]
    TactileOutOfRange(f64),
    /// Frame construction failed (cannot happen for valid device ids).
    #[error(transparent)]
    Frame(#[from] FrameError),
}

/// Why a received frame was not understood.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// An error frame: not a message.
    #[error("error frame")]
    ErrorFrame,
    /// An id that is not part of the protocol (or of another device).
    #[error("unknown CAN id {0:#05x}")]
    UnknownId(u32),
    /// Known message with the wrong DLC (truncated or padded).
    #[error("{name} ({id:#05x}) with DLC {got}, expected {expected}")]
    WrongDlc {
        /// Message name.
        name: &'static str,
        /// CAN id.
        id: u32,
        /// DLC seen.
        got: u8,
        /// DLC required.
        expected: &'static str,
    },
    /// A remote frame where a data frame was expected, or the reverse.
    #[error("{name} ({id:#05x}): unexpected {}", if *rtr { "remote frame" } else { "data frame" })]
    UnexpectedRtr {
        /// Message name.
        name: &'static str,
        /// CAN id.
        id: u32,
        /// The frame's rtr flag.
        rtr: bool,
    },
    /// Reserved bits set in a tactile frame.
    #[error("tactile frame {0:#05x} with reserved flag bits set")]
    ReservedBits(u32),
    /// Somebody sent CONFIG (0x68), which writes the hand's permanent memory.
    #[error("CONFIG frame ({0:#05x}) seen on the bus: it writes permanent memory")]
    ConfigSeen(u32),
}

fn i16s<const N: usize>(d: &[u8]) -> [i16; N] {
    let mut out = [0i16; N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = i16::from_le_bytes([d[2 * i], d[2 * i + 1]]);
    }
    out
}

fn put_i16s(v: &[i16]) -> [u8; 8] {
    let mut d = [0u8; 8];
    for (i, x) in v.iter().enumerate() {
        d[2 * i..2 * i + 2].copy_from_slice(&x.to_le_bytes());
    }
    d
}

/// Encoder/decoder for one hand (device id) and one tactile sensor (sensor id).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct Codec {
    /// Allegro device id.
    pub device: DeviceId,
    /// Tactile sensor id (the low 2 bits of the tactile ids).
    pub tactile_device: DeviceId,
}

impl Codec {
    /// A codec for `device`, tactile sensor id 0.
    pub fn new(device: DeviceId) -> Self {
        Self {
            device,
            tactile_device: DeviceId::DEFAULT,
        }
    }

    /// The CAN id of `msg_id` on this hand.
    pub fn id(&self, msg_id: u32) -> u32 {
        can_id(msg_id, self.device)
    }

    /// The CAN id of the tactile frame of `finger`.
    pub fn tactile_id(&self, finger: Finger) -> u32 {
        can_id(msg::TACTILE + finger as u32, self.tactile_device)
    }

    /// Encode a message into a frame.
    pub fn encode(&self, m: &Message) -> CanFrame {
        // All ids are at most (0x153 << 2) | 3 = 0x54F and every payload is at
        // most 8 bytes, so frame construction cannot fail.
        let data = |id: u32, p: &[u8]| CanFrame {
            id,
            dlc: p.len() as u8,
            data: {
                let mut d = [0u8; 8];
                d[..p.len()].copy_from_slice(p);
                d
            },
            ..CanFrame::default()
        };
        match *m {
            Message::ServoOn => data(self.id(msg::SERVO_ON), &[]),
            Message::ServoOff => data(self.id(msg::SERVO_OFF), &[]),
            Message::SetPeriod(p) => data(
                self.id(msg::SET_PERIOD),
                &put_i16s(&[
                    p.position_ms as i16,
                    p.imu_ms as i16,
                    p.temperature_ms as i16,
                    p.status_ms as i16,
                ]),
            ),
            Message::SetTorque { finger, duty } => {
                data(self.id(msg::SET_TORQUE + finger as u32), &put_i16s(&duty))
            }
            Message::InformationRequest => CanFrame {
                id: self.id(msg::INFORMATION),
                rtr: true,
                dlc: 7,
                ..CanFrame::default()
            },
            Message::SerialRequest => CanFrame {
                id: self.id(msg::SERIAL),
                rtr: true,
                dlc: 8,
                ..CanFrame::default()
            },
            Message::Information(i) => {
                let hw = i.hw_version.to_le_bytes();
                let fw = i.fw_version.to_le_bytes();
                data(
                    self.id(msg::INFORMATION),
                    &[
                        hw[0],
                        hw[1],
                        fw[0],
                        fw[1],
                        i.hand,
                        i.palm_temp_c as u8,
                        i.status.0,
                    ],
                )
            }
            Message::Serial(s) => data(self.id(msg::SERIAL), &s),
            Message::Position { finger, counts } => {
                data(self.id(msg::POSITION + finger as u32), &put_i16s(&counts))
            }
            Message::Imu(q) => data(self.id(msg::IMU), &put_i16s(&q)),
            Message::Temperature { finger, celsius } => data(
                self.id(msg::TEMPERATURE + finger as u32),
                &celsius.map(|c| c as u8),
            ),
            Message::Status(s) => data(self.id(msg::STATUS), &[s.0]),
            Message::Tactile(t) => {
                let mut d = put_i16s(&t.p_fc);
                d[6] = if t.valid { tactile::FLAG_VALID } else { 0 };
                d[7] = t.seq;
                data(self.tactile_id(t.finger), &d)
            }
        }
    }

    /// Decode a frame addressed to (or sent by) this hand or its tactile sensor.
    pub fn decode(&self, f: &CanFrame) -> Result<Message, DecodeError> {
        if f.err {
            return Err(DecodeError::ErrorFrame);
        }
        let (m, dev) = split_id(f.id);
        let (finger_of, name): (Option<Finger>, &'static str) = if dev == self.device {
            match m {
                msg::STATUS => (None, "STATUS"),
                0x20..=0x23 => (Finger::from_index((m - msg::POSITION) as usize), "POSITION"),
                msg::IMU => (None, "IMU"),
                0x38..=0x3B => (
                    Finger::from_index((m - msg::TEMPERATURE) as usize),
                    "TEMPERATURE",
                ),
                msg::SERVO_ON => (None, "SERVO_ON"),
                msg::SERVO_OFF => (None, "SERVO_OFF"),
                0x60..=0x63 => (
                    Finger::from_index((m - msg::SET_TORQUE) as usize),
                    "SET_TORQUE",
                ),
                msg::CONFIG => return Err(DecodeError::ConfigSeen(f.id)),
                msg::INFORMATION => (None, "INFORMATION"),
                msg::SET_PERIOD => (None, "SET_PERIOD"),
                msg::SERIAL => (None, "SERIAL"),
                _ => (None, ""),
            }
        } else {
            (None, "")
        };
        let (finger_of, name) = if name.is_empty() && dev == self.tactile_device {
            match m {
                0x150..=0x153 => (Finger::from_index((m - msg::TACTILE) as usize), "TACTILE"),
                _ => return Err(DecodeError::UnknownId(f.id)),
            }
        } else if name.is_empty() {
            return Err(DecodeError::UnknownId(f.id));
        } else {
            (finger_of, name)
        };
        let id = f.id;
        let want_rtr = |rtr: bool| {
            if f.rtr == rtr {
                Ok(())
            } else {
                Err(DecodeError::UnexpectedRtr {
                    name,
                    id,
                    rtr: f.rtr,
                })
            }
        };
        let dlc = |ok: &[u8], expected: &'static str| {
            if ok.contains(&f.dlc) {
                Ok(())
            } else {
                Err(DecodeError::WrongDlc {
                    name,
                    id,
                    got: f.dlc,
                    expected,
                })
            }
        };
        let d = &f.data;
        // `finger_of` is Some for every per-finger message by construction.
        let finger = finger_of.unwrap_or(Finger::Index);
        Ok(match name {
            "STATUS" => {
                want_rtr(false)?;
                dlc(&[1], "1")?;
                Message::Status(Status(d[0]))
            }
            "POSITION" => {
                want_rtr(false)?;
                dlc(&[8], "8")?;
                Message::Position {
                    finger,
                    counts: i16s(d),
                }
            }
            "IMU" => {
                want_rtr(false)?;
                dlc(&[8], "8")?;
                Message::Imu(i16s(d))
            }
            "TEMPERATURE" => {
                want_rtr(false)?;
                dlc(&[4], "4")?;
                Message::Temperature {
                    finger,
                    celsius: [d[0] as i8, d[1] as i8, d[2] as i8, d[3] as i8],
                }
            }
            "SERVO_ON" => {
                want_rtr(false)?;
                dlc(&[0], "0")?;
                Message::ServoOn
            }
            "SERVO_OFF" => {
                want_rtr(false)?;
                dlc(&[0], "0")?;
                Message::ServoOff
            }
            "SET_TORQUE" => {
                want_rtr(false)?;
                dlc(&[8], "8")?;
                Message::SetTorque {
                    finger,
                    duty: i16s(d),
                }
            }
            "INFORMATION" if f.rtr => Message::InformationRequest,
            "INFORMATION" => {
                dlc(&[7, 8], "7")?;
                Message::Information(Information {
                    hw_version: u16::from_le_bytes([d[0], d[1]]),
                    fw_version: u16::from_le_bytes([d[2], d[3]]),
                    hand: d[4],
                    palm_temp_c: d[5] as i8,
                    status: Status(d[6]),
                })
            }
            "SET_PERIOD" => {
                want_rtr(false)?;
                // One public driver sends 6 bytes (no status period).
                dlc(&[6, 8], "8 (or 6)")?;
                let p: [i16; 4] = i16s(d);
                Message::SetPeriod(Periods {
                    position_ms: p[0] as u16,
                    imu_ms: p[1] as u16,
                    temperature_ms: p[2] as u16,
                    status_ms: if f.dlc == 8 { p[3] as u16 } else { 0 },
                })
            }
            "SERIAL" if f.rtr => Message::SerialRequest,
            "SERIAL" => {
                dlc(&[8], "8")?;
                Message::Serial(*d)
            }
            _ => {
                // TACTILE
                want_rtr(false)?;
                dlc(&[8], "8")?;
                if d[6] & !tactile::FLAG_VALID != 0 {
                    return Err(DecodeError::ReservedBits(id));
                }
                Message::Tactile(TactileSample {
                    finger,
                    p_fc: [
                        i16::from_le_bytes([d[0], d[1]]),
                        i16::from_le_bytes([d[2], d[3]]),
                        i16::from_le_bytes([d[4], d[5]]),
                    ],
                    valid: d[6] & tactile::FLAG_VALID != 0,
                    seq: d[7],
                })
            }
        })
    }
}

/// Every Allegro CAN id (all messages, CONFIG included) for `device`.
pub fn allegro_ids(device: DeviceId) -> Vec<u32> {
    let mut v = vec![
        msg::STATUS,
        msg::IMU,
        msg::SERVO_ON,
        msg::SERVO_OFF,
        msg::CONFIG,
        msg::INFORMATION,
        msg::SET_PERIOD,
        msg::SERIAL,
    ];
    for f in 0..4 {
        v.extend([msg::POSITION + f, msg::TEMPERATURE + f, msg::SET_TORQUE + f]);
    }
    v.into_iter().map(|m| can_id(m, device)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all_messages() -> Vec<Message> {
        let mut v = vec![
            Message::ServoOn,
            Message::ServoOff,
            Message::SetPeriod(Periods {
                position_ms: 3,
                imu_ms: 10,
                temperature_ms: 1000,
                status_ms: 65535,
            }),
            Message::InformationRequest,
            Message::SerialRequest,
            Message::Information(Information {
                hw_version: 0x0401,
                fw_version: 0x0203,
                hand: 1,
                palm_temp_c: -5,
                status: Status(0x11),
            }),
            Message::Serial(*b"SAH040C0"),
            Message::Imu([16384, -1, 2, -32768]),
            Message::Status(Status(0x1F)),
        ];
        for f in Finger::ALL {
            v.push(Message::SetTorque {
                finger: f,
                duty: [-1200, 1, 675, -32768],
            });
            v.push(Message::Position {
                finger: f,
                counts: [i16::MIN, -1, 0, i16::MAX],
            });
            v.push(Message::Temperature {
                finger: f,
                celsius: [-128, 0, 45, 127],
            });
            v.push(Message::Tactile(TactileSample {
                finger: f,
                p_fc: [-32768, 12, 32767],
                valid: f != Finger::Ring,
                seq: 200,
            }));
        }
        v
    }

    #[test]
    fn ids_match_the_protocol_table() {
        let c = Codec::default();
        assert_eq!(c.encode(&Message::ServoOn).id, 0x100);
        assert_eq!(c.encode(&Message::ServoOff).id, 0x104);
        assert_eq!(c.encode(&Message::SetPeriod(Periods::OFF)).id, 0x204);
        assert_eq!(c.encode(&Message::InformationRequest).id, 0x200);
        assert_eq!(c.encode(&Message::SerialRequest).id, 0x220);
        assert_eq!(c.encode(&Message::Status(Status(0))).id, 0x040);
        assert_eq!(c.encode(&Message::Imu([0; 4])).id, 0x0C0);
        let ids: Vec<u32> = Finger::ALL
            .iter()
            .map(|&f| {
                c.encode(&Message::SetTorque {
                    finger: f,
                    duty: [0; 4],
                })
                .id
            })
            .collect();
        assert_eq!(ids, [0x180, 0x184, 0x188, 0x18C]);
        let ids: Vec<u32> = Finger::ALL
            .iter()
            .map(|&f| {
                c.encode(&Message::Position {
                    finger: f,
                    counts: [0; 4],
                })
                .id
            })
            .collect();
        assert_eq!(ids, [0x080, 0x084, 0x088, 0x08C]);
        let t = c.encode(&Message::Temperature {
            finger: Finger::Thumb,
            celsius: [0; 4],
        });
        assert_eq!((t.id, t.dlc), (0x0EC, 4));
        assert_eq!(can_id(msg::CONFIG, DeviceId::DEFAULT), 0x1A0);
        let dev3 = Codec::new(DeviceId::new(3).unwrap());
        assert_eq!(dev3.encode(&Message::ServoOn).id, 0x103);
        assert!(DeviceId::new(4).is_err());
    }

    #[test]
    fn payload_layout_is_little_endian() {
        let c = Codec::default();
        let f = c.encode(&Message::SetTorque {
            finger: Finger::Middle,
            duty: [0x0102, -2, 0, 0x7FFF],
        });
        assert_eq!(f.payload(), &[0x02, 0x01, 0xFE, 0xFF, 0, 0, 0xFF, 0x7F]);
        let f = c.encode(&Message::SetPeriod(Periods::position_only(3)));
        assert_eq!(f.payload(), &[3, 0, 0, 0, 0, 0, 0, 0]);
        let f = c.encode(&Message::InformationRequest);
        assert!(f.rtr && f.dlc == 7 && f.payload().is_empty());
    }

    #[test]
    fn every_message_round_trips_for_every_device() {
        for dev in 0..4 {
            let c = Codec {
                device: DeviceId::new(dev).unwrap(),
                tactile_device: DeviceId::new(3 - dev).unwrap(),
            };
            for m in all_messages() {
                let f = c.encode(&m);
                assert!(f.id <= 0x7FF);
                assert_eq!(c.decode(&f), Ok(m), "{m:?} as {f}");
                // Another device id does not accept it.
                let other = Codec {
                    device: DeviceId::new((dev + 1) % 4).unwrap(),
                    tactile_device: DeviceId::new((4 - dev) % 4).unwrap(),
                };
                assert!(matches!(other.decode(&f), Err(DecodeError::UnknownId(_))));
            }
        }
    }

    #[test]
    fn tactile_ids_never_collide_with_allegro_ids() {
        let mut allegro = Vec::new();
        for d in 0..4 {
            allegro.extend(allegro_ids(DeviceId::new(d).unwrap()));
        }
        for d in 0..4 {
            let c = Codec {
                device: DeviceId::DEFAULT,
                tactile_device: DeviceId::new(d).unwrap(),
            };
            for f in Finger::ALL {
                let id = c.tactile_id(f);
                assert!((0x540..=0x54F).contains(&id));
                assert!(!allegro.contains(&id), "{id:#x}");
            }
        }
        assert_eq!(allegro.iter().max(), Some(&0x223));
    }

    #[test]
    fn wrong_dlc_and_rtr_are_rejected() {
        let c = Codec::default();
        let mut f = c.encode(&Message::Position {
            finger: Finger::Ring,
            counts: [1; 4],
        });
        f.dlc = 6;
        assert!(matches!(
            c.decode(&f),
            Err(DecodeError::WrongDlc {
                name: "POSITION",
                got: 6,
                ..
            })
        ));
        f.dlc = 8;
        f.rtr = true;
        assert!(matches!(
            c.decode(&f),
            Err(DecodeError::UnexpectedRtr { .. })
        ));
        let s = CanFrame::new(0x040, &[1, 2]).unwrap();
        assert!(matches!(c.decode(&s), Err(DecodeError::WrongDlc { .. })));
        let mut t = c.encode(&Message::Tactile(TactileSample {
            finger: Finger::Index,
            p_fc: [0; 3],
            valid: true,
            seq: 0,
        }));
        t.data[6] = 0x81;
        assert_eq!(c.decode(&t), Err(DecodeError::ReservedBits(0x540)));
        let six = CanFrame::new(0x204, &[3, 0, 1, 0, 2, 0]).unwrap();
        assert_eq!(
            c.decode(&six),
            Ok(Message::SetPeriod(Periods {
                position_ms: 3,
                imu_ms: 1,
                temperature_ms: 2,
                status_ms: 0
            }))
        );
        assert_eq!(
            c.decode(&CanFrame::new(0x1A0, &[0; 6]).unwrap()),
            Err(DecodeError::ConfigSeen(0x1A0))
        );
        assert_eq!(
            c.decode(&CanFrame::new(0x7FF, &[]).unwrap()),
            Err(DecodeError::UnknownId(0x7FF))
        );
        assert_eq!(
            c.decode(&CanFrame::error(0x40, [0; 8])),
            Err(DecodeError::ErrorFrame)
        );
    }

    #[test]
    fn tactile_metres() {
        let s =
            TactileSample::from_metres(Finger::Thumb, [0.0123, -0.00001, 0.3], true, 7).unwrap();
        assert_eq!(s.p_fc, [1230, -1, 30000]);
        let back = s.p_fc_m();
        assert!((back[0] - 0.0123).abs() < 1e-9);
        assert!(TactileSample::from_metres(Finger::Thumb, [0.4, 0.0, 0.0], true, 0).is_err());
        assert!(TactileSample::from_metres(Finger::Thumb, [f64::NAN, 0.0, 0.0], true, 0).is_err());
    }

    #[test]
    fn status_bits() {
        let s = Status(0x0B);
        assert!(s.servo_on());
        assert_eq!(s.faults(Status::FAULT_MASK), 0x0A);
        assert_eq!(
            s.describe(),
            [
                "servo on",
                "joint over-temperature",
                "joint communication timeout"
            ]
        );
    }
}
