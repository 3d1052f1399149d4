//! Angle and torque scaling, duty clamps.
//!
//! Joint index `j` in 0..16 is finger `j / 4` (index, middle, ring, thumb),
//! joint `j % 4` of that finger, as on the bus.

use crate::protocol::{Finger, Message};

/// Degrees per position count: 333.3 / 65536 (±166.6°).
pub const DEG_PER_COUNT: f64 = 333.3 / 65536.0;
/// Radians per position count.
pub const RAD_PER_COUNT: f64 = DEG_PER_COUNT * std::f64::consts::PI / 180.0;

/// Position counts → radians.
pub fn counts_to_rad(c: i16) -> f64 {
    f64::from(c) * RAD_PER_COUNT
}

/// Position counts → degrees.
pub fn counts_to_deg(c: i16) -> f64 {
    f64::from(c) * DEG_PER_COUNT
}

/// Radians → counts, rounded and saturated to the int16 range (NaN → 0).
pub fn rad_to_counts(rad: f64) -> i16 {
    let c = (rad / RAD_PER_COUNT).round();
    if c.is_nan() {
        0
    } else {
        c.clamp(f64::from(i16::MIN), f64::from(i16::MAX)) as i16
    }
}

/// Four POSITION count arrays (bus order) → 16 joint angles in radians.
pub fn positions_to_rad(counts: &[[i16; 4]; 4]) -> [f64; 16] {
    let mut q = [0.0; 16];
    for (j, qj) in q.iter_mut().enumerate() {
        *qj = counts_to_rad(counts[j / 4][j % 4]);
    }
    q
}

/// Duty per N m on a v4 hand with the standard supply.
pub const DUTY_PER_NM_V4: f64 = 1200.0;
/// Duty per N m used by the v4 driver for 8 V supplies.
pub const DUTY_PER_NM_8V: f64 = 800.0;
/// The absolute duty cap.
pub const DUTY_CAP: i16 = 1200;
/// Spec maximum joint torque, N m.
pub const MAX_TORQUE_NM: f64 = 0.7;
/// The v4 driver's duty clamps per joint: fingers 375/675/450/285, thumb
/// 525/405/270/270.
pub const DRIVER_DUTY_LIMITS: [i16; 16] = [
    375, 675, 450, 285, //
    375, 675, 450, 285, //
    375, 675, 450, 285, //
    525, 405, 270, 270,
];

/// A torque command that must not be sent.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TorqueError {
    /// NaN or infinite torque.
    #[error("joint {joint}: non-finite torque {value}")]
    NonFinite {
        /// Joint index 0..16.
        joint: usize,
        /// The value.
        value: f64,
    },
    /// Invalid configuration.
    #[error("invalid torque map: {0}")]
    BadConfig(&'static str),
}

/// The result of mapping torques to duty.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DutyCommand {
    /// Duty per finger, per joint (bus order).
    pub duty: [[i16; 4]; 4],
    /// Bit `j` set: joint `j` was clamped (in N m or in duty).
    pub clamped: u16,
}

impl DutyCommand {
    /// All zero: what the safe stop sends.
    pub const ZERO: DutyCommand = DutyCommand {
        duty: [[0; 4]; 4],
        clamped: 0,
    };

    /// The four SET_TORQUE messages, finger 1..4.
    pub fn messages(&self) -> [Message; 4] {
        Finger::ALL.map(|finger| Message::SetTorque {
            finger,
            duty: self.duty[finger.index()],
        })
    }
}

/// Torque (N m) → duty with clamps in N m and in duty.
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueMap {
    /// Duty per N m (1200, or 800 for 8 V supplies).
    pub duty_per_nm: f64,
    /// |τ| limit per joint in N m (0.7 by default).
    pub max_torque_nm: [f64; 16],
    /// |duty| limit per joint (the driver's table by default), at most 1200.
    pub duty_limit: [i16; 16],
}

impl Default for TorqueMap {
    fn default() -> Self {
        Self {
            duty_per_nm: DUTY_PER_NM_V4,
            max_torque_nm: [MAX_TORQUE_NM; 16],
            duty_limit: DRIVER_DUTY_LIMITS,
        }
    }
}

impl TorqueMap {
    /// The map for an 8 V supply (800 duty per N m).
    pub fn for_8v() -> Self {
        Self {
            duty_per_nm: DUTY_PER_NM_8V,
            ..Self::default()
        }
    }

    /// Check the configuration: positive finite gain, limits within the caps.
    pub fn validate(&self) -> Result<(), TorqueError> {
        if !(self.duty_per_nm.is_finite() && self.duty_per_nm > 0.0) {
            return Err(TorqueError::BadConfig("duty_per_nm must be positive"));
        }
        if self
            .max_torque_nm
            .iter()
            .any(|t| !(t.is_finite() && *t >= 0.0 && *t <= MAX_TORQUE_NM))
        {
            return Err(TorqueError::BadConfig(
                "max_torque_nm must be in [0, 0.7] N m",
            ));
        }
        if self.duty_limit.iter().any(|d| !(0..=DUTY_CAP).contains(d)) {
            return Err(TorqueError::BadConfig("duty_limit must be in [0, 1200]"));
        }
        Ok(())
    }

    /// 16 torques (bus order) → duty, clamped in N m and then in duty.
    /// Any non-finite torque rejects the whole command.
    pub fn to_duty(&self, tau: &[f64; 16]) -> Result<DutyCommand, TorqueError> {
        self.validate()?;
        if let Some((joint, &value)) = tau.iter().enumerate().find(|(_, t)| !t.is_finite()) {
            return Err(TorqueError::NonFinite { joint, value });
        }
        let mut out = DutyCommand::ZERO;
        for (j, &t) in tau.iter().enumerate() {
            let lim_nm = self.max_torque_nm[j];
            let t_c = t.clamp(-lim_nm, lim_nm);
            let lim_duty = f64::from(self.duty_limit[j].min(DUTY_CAP));
            let d = (t_c * self.duty_per_nm).round();
            let d_c = d.clamp(-lim_duty, lim_duty);
            if t_c != t || d_c != d {
                out.clamped |= 1 << j;
            }
            out.duty[j / 4][j % 4] = d_c as i16;
        }
        Ok(out)
    }

    /// Duty → N m (for logs and emulators).
    pub fn duty_to_nm(&self, duty: i16) -> f64 {
        f64::from(duty) / self.duty_per_nm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles() {
        assert!((counts_to_deg(i16::MAX) - 166.6449).abs() < 1e-3);
        assert!((counts_to_deg(-32768) + 166.65).abs() < 1e-9);
        let r = 0.5;
        assert!((counts_to_rad(rad_to_counts(r)) - r).abs() <= RAD_PER_COUNT / 2.0);
        assert_eq!(rad_to_counts(100.0), i16::MAX);
        assert_eq!(rad_to_counts(f64::NAN), 0);
        let mut c = [[0i16; 4]; 4];
        c[3][2] = 1000;
        assert!((positions_to_rad(&c)[14] - 1000.0 * RAD_PER_COUNT).abs() < 1e-15);
    }

    #[test]
    fn duty_scaling_and_clamps() {
        let m = TorqueMap::default();
        let mut tau = [0.0; 16];
        tau[0] = 0.1; // 120 duty, below 375
        tau[1] = 0.6; // 720 → clamped to 675
        tau[12] = -0.5; // -600 → -525 (thumb)
        tau[15] = 2.0; // 0.7 N m → 840 → 270
        tau[5] = 0.0004; // 0.48 → 0
        let d = m.to_duty(&tau).unwrap();
        assert_eq!(d.duty[0], [120, 675, 0, 0]);
        assert_eq!(d.duty[1], [0, 0, 0, 0]);
        assert_eq!(d.duty[3], [-525, 0, 0, 270]);
        assert_eq!(d.clamped, (1 << 1) | (1 << 12) | (1 << 15));
        let v8 = TorqueMap::for_8v().to_duty(&tau).unwrap();
        assert_eq!(v8.duty[0][0], 80);
    }

    #[test]
    fn nm_clamp_applies_before_duty() {
        let m = TorqueMap {
            max_torque_nm: [0.2; 16],
            duty_limit: [1200; 16],
            ..TorqueMap::default()
        };
        let mut tau = [0.0; 16];
        tau[3] = -0.69;
        assert_eq!(m.to_duty(&tau).unwrap().duty[0][3], -240);
    }

    #[test]
    fn rejects_non_finite_and_bad_config() {
        let mut tau = [0.0; 16];
        tau[7] = f64::NAN;
        assert!(matches!(
            TorqueMap::default().to_duty(&tau),
            Err(TorqueError::NonFinite { joint: 7, .. })
        ));
        tau[7] = f64::NEG_INFINITY;
        assert!(TorqueMap::default().to_duty(&tau).is_err());
        let bad = TorqueMap {
            duty_limit: [1500; 16],
            ..TorqueMap::default()
        };
        assert!(bad.to_duty(&[0.0; 16]).is_err());
        let bad = TorqueMap {
            max_torque_nm: [1.0; 16],
            ..TorqueMap::default()
        };
        assert!(bad.validate().is_err());
    }

    #[test]
    fn zero_command_messages() {
        let msgs = DutyCommand::ZERO.messages();
        assert_eq!(msgs.len(), 4);
        assert!(msgs.iter().all(|m| matches!(
            m,
            Message::SetTorque {
                duty: [0, 0, 0, 0],
                ..
            }
        )));
    }
}
