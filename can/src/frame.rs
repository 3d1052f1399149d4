//! The transport-independent CAN 2.0 frame used throughout the crate.

use std::fmt;
use std::time::Duration;

/// Largest standard (11-bit) identifier.
pub const MAX_STANDARD_ID: u32 = 0x7FF;
/// Mask of the error-class bits carried in the identifier of an error frame
/// (Linux `CAN_ERR_MASK`).
pub const ERROR_CLASS_MASK: u32 = 0x1FFF_FFFF;

/// Error-class bits of an error frame (the Linux SocketCAN `CAN_ERR_*` layout;
/// the UDP backend carries them in `arbitration_id`).
pub mod error_class {
    /// TX timeout (by netdevice driver).
    pub const TX_TIMEOUT: u32 = 0x0001;
    /// Lost arbitration.
    pub const LOST_ARBITRATION: u32 = 0x0002;
    /// Controller problems, details in `data[1]`.
    pub const CONTROLLER: u32 = 0x0004;
    /// Protocol violations, details in `data[2..4]`.
    pub const PROTOCOL: u32 = 0x0008;
    /// Transceiver status.
    pub const TRANSCEIVER: u32 = 0x0010;
    /// No ACK received on transmission (no other node on the bus).
    pub const NO_ACK: u32 = 0x0020;
    /// Bus off.
    pub const BUS_OFF: u32 = 0x0040;
    /// Bus error.
    pub const BUS_ERROR: u32 = 0x0080;
    /// Controller restarted.
    pub const RESTARTED: u32 = 0x0100;
    /// `data[1]` bits of [`CONTROLLER`]: RX/TX warning level reached.
    pub const CTRL_WARNING: u8 = 0x04 | 0x08;
    /// `data[1]` bits of [`CONTROLLER`]: RX/TX error passive.
    pub const CTRL_PASSIVE: u8 = 0x10 | 0x20;
}

/// How serious an error frame is, for the watchdog.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum BusErrorKind {
    /// The controller went bus-off: nothing can be sent any more.
    BusOff,
    /// The controller is error-passive.
    ErrorPassive,
    /// Only a warning level was reached, or the controller restarted.
    Warning,
    /// Any other error class (ACK missing, protocol violation, TX timeout, ...).
    Other(u32),
}

/// Why a frame could not be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    /// The identifier does not fit in 11 bits.
    #[error("CAN id {0:#x} is not an 11-bit standard id")]
    BadId(u32),
    /// More than 8 data bytes, or a DLC above 8.
    #[error("DLC {0} exceeds 8")]
    BadDlc(usize),
}

/// One classic CAN 2.0A frame (11-bit id), data, remote or error frame.
///
/// * data frame: `rtr == false && err == false`, `data[..dlc]` is the payload;
/// * remote frame: `rtr == true`, `dlc` is the requested length, `data` is zero;
/// * error frame: `err == true`, `id` holds the error class bits
///   ([`error_class`]), `data` the details as in Linux SocketCAN.
///
/// `timestamp` is the receive time on the clock of the transport that
/// delivered it (see [`crate::transport::Transport::now`]); zero on frames
/// that were built locally.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct CanFrame {
    /// 11-bit identifier (or error class for error frames).
    pub id: u32,
    /// Remote transmission request.
    pub rtr: bool,
    /// Error frame.
    pub err: bool,
    /// Data length code, 0..=8.
    pub dlc: u8,
    /// Payload; bytes past `dlc` are zero.
    pub data: [u8; 8],
    /// Receive time on the transport's clock.
    pub timestamp: Duration,
}

impl CanFrame {
    /// A data frame.
    pub fn new(id: u32, payload: &[u8]) -> Result<Self, FrameError> {
        if id > MAX_STANDARD_ID {
            return Err(FrameError::BadId(id));
        }
        if payload.len() > 8 {
            return Err(FrameError::BadDlc(payload.len()));
        }
        let mut data = [0u8; 8];
        data[..payload.len()].copy_from_slice(payload);
        Ok(Self {
            id,
            rtr: false,
            err: false,
            dlc: payload.len() as u8,
            data,
            timestamp: Duration::ZERO,
        })
    }

    /// A remote (RTR) frame asking for `dlc` bytes.
    pub fn remote(id: u32, dlc: u8) -> Result<Self, FrameError> {
        if id > MAX_STANDARD_ID {
            return Err(FrameError::BadId(id));
        }
        if dlc > 8 {
            return Err(FrameError::BadDlc(dlc as usize));
        }
        Ok(Self {
            id,
            rtr: true,
            err: false,
            dlc,
            data: [0; 8],
            timestamp: Duration::ZERO,
        })
    }

    /// An error frame with the given class bits and details.
    pub fn error(class: u32, details: [u8; 8]) -> Self {
        Self {
            id: class & ERROR_CLASS_MASK,
            rtr: false,
            err: true,
            dlc: 8,
            data: details,
            timestamp: Duration::ZERO,
        }
    }

    /// The same frame with `timestamp` set.
    pub fn at(mut self, timestamp: Duration) -> Self {
        self.timestamp = timestamp;
        self
    }

    /// The payload: `data[..dlc]` of a data frame, empty for remote frames.
    pub fn payload(&self) -> &[u8] {
        if self.rtr {
            &[]
        } else {
            &self.data[..usize::from(self.dlc.min(8))]
        }
    }

    /// Classify an error frame; `None` for data and remote frames.
    pub fn bus_error(&self) -> Option<BusErrorKind> {
        use error_class::*;
        if !self.err {
            return None;
        }
        let class = self.id & ERROR_CLASS_MASK;
        Some(if class & BUS_OFF != 0 {
            BusErrorKind::BusOff
        } else if class & CONTROLLER != 0 && self.data[1] & CTRL_PASSIVE != 0 {
            BusErrorKind::ErrorPassive
        } else if class & !(CONTROLLER | RESTARTED) == 0 {
            BusErrorKind::Warning
        } else {
            BusErrorKind::Other(class)
        })
    }

    /// Same id, flags and payload (the timestamp is ignored).
    pub fn same_content(&self, other: &CanFrame) -> bool {
        CanFrame {
            timestamp: Duration::ZERO,
            ..*self
        } == CanFrame {
            timestamp: Duration::ZERO,
            ..*other
        }
    }
}

impl fmt::Debug for CanFrame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self}")
    }
}

impl fmt::Display for CanFrame {
    /// candump-like: `080#0102030405060708`, `200#R7`, `ERR 040#...`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.err {
            write!(f, "ERR {:08X}#", self.id)?;
        } else {
            write!(f, "{:03X}#", self.id)?;
        }
        if self.rtr {
            return write!(f, "R{}", self.dlc);
        }
        for b in self.payload() {
            write!(f, "{b:02X}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builds_and_validates() {
        let f = CanFrame::new(0x080, &[1, 2, 3]).unwrap();
        assert_eq!(f.dlc, 3);
        assert_eq!(f.payload(), &[1, 2, 3]);
        assert_eq!(f.to_string(), "080#010203");
        assert_eq!(CanFrame::new(0x800, &[]), Err(FrameError::BadId(0x800)));
        assert_eq!(CanFrame::new(1, &[0; 9]), Err(FrameError::BadDlc(9)));
        let r = CanFrame::remote(0x200, 7).unwrap();
        assert!(r.payload().is_empty());
        assert_eq!(r.to_string(), "200#R7");
        assert!(CanFrame::remote(0x200, 9).is_err());
    }

    #[test]
    fn classifies_error_frames() {
        use error_class::*;
        assert_eq!(
            CanFrame::error(BUS_OFF, [0; 8]).bus_error(),
            Some(BusErrorKind::BusOff)
        );
        let mut d = [0; 8];
        d[1] = 0x20;
        assert_eq!(
            CanFrame::error(CONTROLLER, d).bus_error(),
            Some(BusErrorKind::ErrorPassive)
        );
        d[1] = 0x08;
        assert_eq!(
            CanFrame::error(CONTROLLER, d).bus_error(),
            Some(BusErrorKind::Warning)
        );
        assert_eq!(
            CanFrame::error(NO_ACK, [0; 8]).bus_error(),
            Some(BusErrorKind::Other(NO_ACK))
        );
        assert_eq!(CanFrame::new(1, &[]).unwrap().bus_error(), None);
    }
}
