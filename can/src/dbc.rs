//! The names and physical signal values under which the shipped DBC files
//! (`can/dbc/allegro_v4.dbc`, `can/dbc/tactile.dbc`) describe each message.
//! The golden-frame tests compare these with what cantools decodes.

use crate::protocol::Message;
use crate::scaling::DEG_PER_COUNT;

/// DBC message name of `m`. RTR requests have no DBC message of their own
/// (a DBC cannot express RTR); they share the reply's name.
pub fn message_name(m: &Message) -> &'static str {
    const F: [[&str; 4]; 4] = [
        [
            "SET_TORQUE_F1",
            "SET_TORQUE_F2",
            "SET_TORQUE_F3",
            "SET_TORQUE_F4",
        ],
        ["POSITION_F1", "POSITION_F2", "POSITION_F3", "POSITION_F4"],
        [
            "TEMPERATURE_F1",
            "TEMPERATURE_F2",
            "TEMPERATURE_F3",
            "TEMPERATURE_F4",
        ],
        ["TACTILE_F1", "TACTILE_F2", "TACTILE_F3", "TACTILE_F4"],
    ];
    match m {
        Message::ServoOn => "SERVO_ON",
        Message::ServoOff => "SERVO_OFF",
        Message::SetPeriod(_) => "SET_PERIOD",
        Message::SetTorque { finger, .. } => F[0][finger.index()],
        Message::InformationRequest | Message::Information(_) => "INFORMATION",
        Message::SerialRequest | Message::Serial(_) => "SERIAL",
        Message::Position { finger, .. } => F[1][finger.index()],
        Message::Imu(_) => "IMU",
        Message::Temperature { finger, .. } => F[2][finger.index()],
        Message::Status(_) => "STATUS",
        Message::Tactile(t) => F[3][t.finger.index()],
    }
}

/// The DBC signals of `m` in physical units (empty for RTR requests and
/// SERVO_ON/OFF).
pub fn signals(m: &Message) -> Vec<(String, f64)> {
    let n = |p: &str, i: usize| format!("{p}{}", i + 1);
    let mut v: Vec<(String, f64)> = Vec::new();
    match m {
        Message::ServoOn
        | Message::ServoOff
        | Message::InformationRequest
        | Message::SerialRequest => {}
        Message::SetPeriod(p) => {
            v.push(("PositionPeriod".into(), f64::from(p.position_ms)));
            v.push(("ImuPeriod".into(), f64::from(p.imu_ms)));
            v.push(("TemperaturePeriod".into(), f64::from(p.temperature_ms)));
            v.push(("StatusPeriod".into(), f64::from(p.status_ms)));
        }
        Message::SetTorque { duty, .. } => {
            for (i, d) in duty.iter().enumerate() {
                v.push((n("Duty", i), f64::from(*d)));
            }
        }
        Message::Information(i) => {
            v.push(("HwVersion".into(), f64::from(i.hw_version)));
            v.push(("FwVersion".into(), f64::from(i.fw_version)));
            v.push(("HandType".into(), f64::from(i.hand)));
            v.push(("PalmTemperature".into(), f64::from(i.palm_temp_c)));
            v.push(("Status".into(), f64::from(i.status.0)));
        }
        Message::Serial(s) => {
            for (i, c) in s.iter().enumerate() {
                v.push((format!("Serial{i}"), f64::from(*c)));
            }
        }
        Message::Position { counts, .. } => {
            for (i, c) in counts.iter().enumerate() {
                v.push((n("Joint", i), f64::from(*c) * DEG_PER_COUNT));
            }
        }
        Message::Imu(q) => {
            for (name, x) in ["QuatW", "QuatX", "QuatY", "QuatZ"].iter().zip(q) {
                v.push(((*name).into(), f64::from(*x)));
            }
        }
        Message::Temperature { celsius, .. } => {
            for (i, c) in celsius.iter().enumerate() {
                v.push((n("Temp", i), f64::from(*c)));
            }
        }
        Message::Status(s) => {
            for (k, name) in [
                "ServoOn",
                "JointOverTemp",
                "Throttling",
                "JointCommTimeout",
                "PalmOverTemp",
            ]
            .iter()
            .enumerate()
            {
                v.push(((*name).into(), f64::from((s.0 >> k) & 1)));
            }
        }
        Message::Tactile(t) => {
            let p = t.p_fc_m();
            v.push(("PfcX".into(), p[0]));
            v.push(("PfcY".into(), p[1]));
            v.push(("PfcZ".into(), p[2]));
            v.push(("Valid".into(), f64::from(u8::from(t.valid))));
            v.push(("Seq".into(), f64::from(t.seq)));
        }
    }
    v
}
