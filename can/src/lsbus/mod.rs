//! FMI-LS-BUS 1.0.0 CAN bus operations: encode and decode, no I/O.
//!
//! The FMI Layered Standard for Network Communication (FMI-LS-BUS) 1.0.0
//! carries bus operations in the `fmi3Binary` `Tx_Data`/`Rx_Data` variables
//! of a bus terminal. This module is the codec of the CAN operations only:
//! the terminal, its clocks and variables are not here.
//!
//! Section names below are those of the FMI-LS-BUS 1.0.0 text:
//!
//! * §4.2 "Layered Standard Bus Protocol" (`low-cut-layered-standard-bus-protocol`):
//!   every operation is a 4-byte OP code, a 4-byte total length (OP code +
//!   length + arguments), then the arguments; numbers are little-endian;
//! * §4.3.3 "Tx/Rx Data Variables" (`low-cut-tx-rx-data-variables`): one
//!   Binary value holds zero, one or several operations, one after another;
//!   an empty value is legal and holds none;
//! * §4.5.1 "CAN, CAN FD, CAN XL" (`low-cut-can`), table
//!   `table-operation-content-can` and the detailed tables of
//!   §4.5.1.2 "Operations" (`low-cut-can-operations`): the operations below;
//! * §4.2.3 "Basic Type Definitions": booleans are one byte, FALSE 0x00, TRUE 0x01.
//!
//! (Numbers as the 1.0.0 document numbers them: chapter 4 "Network
//! Abstraction (Low-Cut)", §4.5 "Bus-Specific Details"; the anchors in
//! backquotes are the document's own ids.)
//!
//! | op | code | length | arguments after the 8-byte header |
//! |---|---|---|---|
//! | Format Error | 0x01 | 10 + DL | DL u16, Data |
//! | CAN Transmit | 0x10 | 16 + DL | ID u32, Ide u8, Rtr u8, DL u16, Data |
//! | CAN FD Transmit | 0x11 | 17 + DL | ID u32, Ide u8, Brs u8, Esi u8, DL u16, Data |
//! | CAN XL Transmit | 0x12 | 22 + DL | ID u32, Ide u8, Sec u8, SDT u8, VCID u8, AF u32, DL u16, Data |
//! | Confirm | 0x20 | 12 | ID u32 |
//! | Arbitration Lost | 0x30 | 12 | ID u32 |
//! | Bus Error | 0x31 | 15 | ID u32, Error Code u8, Error Flag u8, Is Sender u8 |
//! | Configuration | 0x40 | 9 + parameter | Parameter Type u8, parameter (Baud Rate u32 or Arbitration Lost Behavior u8) |
//! | Status | 0x41 | 9 | Status u8 |
//! | Wakeup | 0x42 | 8 | — |
//!
//! [`encode`] appends one operation to a buffer; [`decode`] walks a Binary
//! value and yields its operations one after another. Decoding borrows the
//! data bytes from the value and never allocates or panics; every malformed
//! input is a [`DecodeError`].
//!
//! Malformed operations (§4.2.1 "Format Error", `low-cut-format-error-operation`):
//! the standard calls an operation with an unknown OP code or an invalid
//! length *corrupt* and has the receiver answer with a Format Error carrying
//! the corrupt operation's bytes. It does not say to ignore unknown codes
//! silently, so an unknown OP code is an error here
//! ([`DecodeError::UnknownOpCode`]); but since its length field is sound the
//! decoder steps over it and goes on with the next operation (the Length field
//! exists "to allow the implementation of a generic parser"). The same holds
//! for every error inside a well-framed operation. Only a framing error (a
//! truncated header, a length below 8 or past the end of the value) stops the
//! decoder: nothing after it can be found. [`DecodeError::is_framing`] tells
//! which; [`DecodeError::op_range`] gives the bytes for the Format Error reply.

use std::fmt;
use std::ops::Range;

use crate::frame::{CanFrame, MAX_STANDARD_ID};

mod decode;
mod frame;

pub use decode::{DecodeError, Decoder, decode, decode_all};
pub use frame::FrameConversionError;

/// The MIME type of the `Tx_Data`/`Rx_Data` variables of a CAN bus terminal
/// (§4.3.4 "MIME Types", table `table-mime-types`).
pub const MIME_TYPE: &str = "application/org.fmi-standard.fmi-ls-bus.can; version=\"1.0.0\"";

/// Size of the operation header: OP code (4 bytes) and total length (4 bytes), §4.2.
pub const HEADER_LEN: usize = 8;

/// Largest 29-bit (extended) CAN identifier.
pub const MAX_EXTENDED_ID: u32 = 0x1FFF_FFFF;
/// Largest Data of a CAN Transmit (classic CAN, ISO 11898-1).
pub const MAX_CAN_DATA: usize = 8;
/// Largest Data of a CAN FD Transmit.
pub const MAX_CAN_FD_DATA: usize = 64;
/// Largest Data of a CAN XL Transmit.
pub const MAX_CAN_XL_DATA: usize = 2048;
/// Data lengths a CAN FD frame can carry (its DLC values 0..=15); the
/// standard's Data "includes padding bytes if these are required by the CAN
/// format", so a CAN FD Transmit has one of these lengths.
pub const CAN_FD_DATA_LENGTHS: [usize; 16] =
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64];

/// OP codes (table `table-operation-content-can`; Format Error: §4.2.1).
pub mod op_code {
    /// Format Error, common to all bus types (§4.2.1; listed for CAN in §4.5.1.2.3).
    pub const FORMAT_ERROR: u32 = 0x01;
    /// CAN Transmit (§4.5.1.2.1, table `table-can-transmit-operation`).
    pub const CAN_TRANSMIT: u32 = 0x10;
    /// CAN FD Transmit (§4.5.1.2.1, table `table-can-fd-transmit-operation`).
    pub const CAN_FD_TRANSMIT: u32 = 0x11;
    /// CAN XL Transmit (§4.5.1.2.1, table `table-can-xl-transmit-operation`).
    pub const CAN_XL_TRANSMIT: u32 = 0x12;
    /// Confirm (§4.5.1.2.2, table `table-can-confirm-operation`).
    pub const CONFIRM: u32 = 0x20;
    /// Arbitration Lost (§4.5.1.2.4, table `table-can-arbitration-lost-error-operation`).
    pub const ARBITRATION_LOST: u32 = 0x30;
    /// Bus Error (§4.5.1.2.5, table `table-can-bus-error-operation`).
    pub const BUS_ERROR: u32 = 0x31;
    /// Configuration (§4.5.1.2.6, table `table-can-configuration-operation`).
    pub const CONFIGURATION: u32 = 0x40;
    /// Status (§4.5.1.2.7, table `table-can-status-operation`).
    pub const STATUS: u32 = 0x41;
    /// Wakeup (§4.5.1.2.8, table `table-can-wakeup-operation`).
    pub const WAKEUP: u32 = 0x42;
}

/// Fixed part of each operation, header included (the `Length` formulas of
/// the detailed tables without their variable part).
mod fixed_len {
    pub const FORMAT_ERROR: usize = 10;
    pub const CAN_TRANSMIT: usize = 16;
    pub const CAN_FD_TRANSMIT: usize = 17;
    pub const CAN_XL_TRANSMIT: usize = 22;
    pub const CONFIRM: usize = 12;
    pub const ARBITRATION_LOST: usize = 12;
    pub const BUS_ERROR: usize = 15;
    /// Header and Parameter Type; the parameter follows.
    pub const CONFIGURATION: usize = 9;
    pub const STATUS: usize = 9;
    pub const WAKEUP: usize = 8;
}

/// Declares a `u8` enumeration with its wire values.
macro_rules! wire_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident = $x:literal,)+ }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u8)]
        pub enum $name {
            $($(#[$vm])* $v = $x,)+
        }

        impl $name {
            /// Every value, in wire order.
            pub const ALL: &'static [$name] = &[$($name::$v,)+];

            /// The wire value.
            pub fn to_u8(self) -> u8 {
                self as u8
            }

            /// From the wire value; `None` if the standard defines no such value.
            pub fn from_u8(value: u8) -> Option<Self> {
                match value {
                    $($x => Some($name::$v),)+
                    _ => None,
                }
            }
        }
    };
}

wire_enum!(
    /// Bus Error "Error Code" (table `table-can-error-codes`).
    ErrorCode {
        /// BIT_ERROR
        BitError = 0x01,
        /// BIT_STUFFING_ERROR
        BitStuffingError = 0x02,
        /// FORM_ERROR
        FormError = 0x03,
        /// CRC_ERROR
        CrcError = 0x04,
        /// ACK_ERROR
        AckError = 0x05,
        /// BROKEN_ERROR_FRAME
        BrokenErrorFrame = 0x06,
    }
);

wire_enum!(
    /// Bus Error "Error Flag" (table `table-can-bus-error-error-flag-kinds`).
    ErrorFlag {
        /// PRIMARY_ERROR_FLAG: this Network FMU detected the error first.
        Primary = 0x01,
        /// SECONDARY_ERROR_FLAG: this Network FMU reacts to the error.
        Secondary = 0x02,
    }
);

wire_enum!(
    /// Status "Status" (table `table-can-status-values`).
    StatusKind {
        /// ERROR_ACTIVE
        ErrorActive = 0x01,
        /// ERROR_PASSIVE
        ErrorPassive = 0x02,
        /// BUS_OFF
        BusOff = 0x03,
    }
);

wire_enum!(
    /// Configuration "Arbitration Lost Behavior"
    /// (table `table-can-configuration-arbitration-lost-behavior-kinds`).
    ArbitrationLostBehavior {
        /// BUFFER_AND_RETRANSMIT
        BufferAndRetransmit = 0x01,
        /// DISCARD_AND_NOTIFY
        DiscardAndNotify = 0x02,
    }
);

wire_enum!(
    /// Configuration "Parameter Type" (table `table-can-configuration-kinds`).
    ConfigKind {
        /// CAN_BAUDRATE, a 4-byte Baud Rate in bit/s follows.
        CanBaudRate = 0x01,
        /// CAN_FD_BAUDRATE, a 4-byte Baud Rate in bit/s follows.
        CanFdBaudRate = 0x02,
        /// CAN_XL_BAUDRATE, a 4-byte Baud Rate in bit/s follows.
        CanXlBaudRate = 0x03,
        /// ARBITRATION_LOST_BEHAVIOR, a 1-byte [`ArbitrationLostBehavior`] follows.
        ArbitrationLostBehavior = 0x04,
    }
);

/// One configuration parameter (table `table-can-configuration-operation`:
/// "only one parameter can be set per Configuration operation").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Configuration {
    /// CAN_BAUDRATE, bit/s.
    CanBaudRate {
        /// Baud rate in bit/s.
        bit_per_s: u32,
    },
    /// CAN_FD_BAUDRATE, bit/s.
    CanFdBaudRate {
        /// Baud rate in bit/s.
        bit_per_s: u32,
    },
    /// CAN_XL_BAUDRATE, bit/s.
    CanXlBaudRate {
        /// Baud rate in bit/s.
        bit_per_s: u32,
    },
    /// ARBITRATION_LOST_BEHAVIOR.
    ArbitrationLostBehavior(ArbitrationLostBehavior),
}

impl Configuration {
    /// The Parameter Type byte.
    pub fn kind(&self) -> ConfigKind {
        match self {
            Configuration::CanBaudRate { .. } => ConfigKind::CanBaudRate,
            Configuration::CanFdBaudRate { .. } => ConfigKind::CanFdBaudRate,
            Configuration::CanXlBaudRate { .. } => ConfigKind::CanXlBaudRate,
            Configuration::ArbitrationLostBehavior(_) => ConfigKind::ArbitrationLostBehavior,
        }
    }
}

/// CAN Transmit, 0x10 (table `table-can-transmit-operation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CanTransmit<'a> {
    /// The identifier as a plain number: 11 bits if `!ide`, 29 bits if `ide`.
    pub id: u32,
    /// Ide: extended (29-bit) identifier.
    pub ide: bool,
    /// Rtr: remote transmission request.
    pub rtr: bool,
    /// Data, 0..=8 bytes (its length is the Data Length field, not a DLC).
    pub data: &'a [u8],
}

/// CAN FD Transmit, 0x11 (table `table-can-fd-transmit-operation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CanFdTransmit<'a> {
    /// The identifier as a plain number: 11 bits if `!ide`, 29 bits if `ide`.
    pub id: u32,
    /// Ide: extended (29-bit) identifier.
    pub ide: bool,
    /// Brs: bit rate switch.
    pub brs: bool,
    /// Esi: error state indicator.
    pub esi: bool,
    /// Data, one of [`CAN_FD_DATA_LENGTHS`] bytes, padding included.
    pub data: &'a [u8],
}

/// CAN XL Transmit, 0x12 (table `table-can-xl-transmit-operation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CanXlTransmit<'a> {
    /// The identifier as a plain number: 11 bits if `!ide`, 29 bits if `ide`.
    pub id: u32,
    /// Ide: extended (29-bit) identifier.
    pub ide: bool,
    /// Sec: simple extended content.
    pub sec: bool,
    /// SDT: SDU type.
    pub sdt: u8,
    /// VCID: virtual CAN network id.
    pub vcid: u8,
    /// AF: acceptance field.
    pub af: u32,
    /// Data, 1..=2048 bytes.
    pub data: &'a [u8],
}

/// One FMI-LS-BUS 1.0.0 CAN bus operation. Data bytes borrow from the
/// decoded value (or from the caller, for encoding).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Operation<'a> {
    /// Format Error, 0x01 (§4.2.1): `data` is the complete corrupt operation.
    FormatError {
        /// The bytes of the operation that caused the error (at most 65535).
        data: &'a [u8],
    },
    /// CAN Transmit, 0x10.
    CanTransmit(CanTransmit<'a>),
    /// CAN FD Transmit, 0x11.
    CanFdTransmit(CanFdTransmit<'a>),
    /// CAN XL Transmit, 0x12.
    CanXlTransmit(CanXlTransmit<'a>),
    /// Confirm, 0x20: the frame with this id was received by at least one node.
    Confirm {
        /// Id of the confirmed frame.
        id: u32,
    },
    /// Arbitration Lost, 0x30: the frame with this id was discarded.
    ArbitrationLost {
        /// Id of the frame that lost arbitration.
        id: u32,
    },
    /// Bus Error, 0x31 (table `table-can-bus-error-operation`).
    BusError {
        /// Id of the frame on the bus when the error happened.
        id: u32,
        /// Error Code.
        error_code: ErrorCode,
        /// Error Flag.
        error_flag: ErrorFlag,
        /// Is Sender: the error answers a Transmit of this Network FMU.
        is_sender: bool,
    },
    /// Configuration, 0x40.
    Configuration(Configuration),
    /// Status, 0x41: the CAN node state of the Network FMU.
    Status(StatusKind),
    /// Wakeup, 0x42.
    Wakeup,
}

impl Operation<'_> {
    /// The OP code.
    pub fn op_code(&self) -> u32 {
        match self {
            Operation::FormatError { .. } => op_code::FORMAT_ERROR,
            Operation::CanTransmit(_) => op_code::CAN_TRANSMIT,
            Operation::CanFdTransmit(_) => op_code::CAN_FD_TRANSMIT,
            Operation::CanXlTransmit(_) => op_code::CAN_XL_TRANSMIT,
            Operation::Confirm { .. } => op_code::CONFIRM,
            Operation::ArbitrationLost { .. } => op_code::ARBITRATION_LOST,
            Operation::BusError { .. } => op_code::BUS_ERROR,
            Operation::Configuration(_) => op_code::CONFIGURATION,
            Operation::Status(_) => op_code::STATUS,
            Operation::Wakeup => op_code::WAKEUP,
        }
    }

    /// The total length the operation has on the wire (its Length field).
    pub fn encoded_len(&self) -> usize {
        match self {
            Operation::FormatError { data } => fixed_len::FORMAT_ERROR + data.len(),
            Operation::CanTransmit(t) => fixed_len::CAN_TRANSMIT + t.data.len(),
            Operation::CanFdTransmit(t) => fixed_len::CAN_FD_TRANSMIT + t.data.len(),
            Operation::CanXlTransmit(t) => fixed_len::CAN_XL_TRANSMIT + t.data.len(),
            Operation::Confirm { .. } => fixed_len::CONFIRM,
            Operation::ArbitrationLost { .. } => fixed_len::ARBITRATION_LOST,
            Operation::BusError { .. } => fixed_len::BUS_ERROR,
            Operation::Configuration(c) => fixed_len::CONFIGURATION + config_param_len(c.kind()),
            Operation::Status(_) => fixed_len::STATUS,
            Operation::Wakeup => fixed_len::WAKEUP,
        }
    }

    /// Check what the wire format cannot express or the standard forbids:
    /// identifier range, data lengths. [`encode`] refuses what this refuses,
    /// and [`decode`] reports it, so that every encoded operation decodes.
    pub fn validate(&self) -> Result<(), InvalidOperation> {
        match self {
            Operation::FormatError { data } => check_max(data.len(), usize::from(u16::MAX)),
            Operation::CanTransmit(t) => {
                check_id(t.id, t.ide)?;
                check_max(t.data.len(), MAX_CAN_DATA)
            }
            Operation::CanFdTransmit(t) => {
                check_id(t.id, t.ide)?;
                check_max(t.data.len(), MAX_CAN_FD_DATA)?;
                if CAN_FD_DATA_LENGTHS.contains(&t.data.len()) {
                    Ok(())
                } else {
                    Err(InvalidOperation::NotAnFdDataLength(t.data.len()))
                }
            }
            Operation::CanXlTransmit(t) => {
                check_id(t.id, t.ide)?;
                check_max(t.data.len(), MAX_CAN_XL_DATA)?;
                if t.data.is_empty() {
                    Err(InvalidOperation::EmptyXlData)
                } else {
                    Ok(())
                }
            }
            Operation::Confirm { id }
            | Operation::ArbitrationLost { id }
            | Operation::BusError { id, .. } => check_id(*id, true),
            Operation::Configuration(_) | Operation::Status(_) | Operation::Wakeup => Ok(()),
        }
    }
}

fn config_param_len(kind: ConfigKind) -> usize {
    match kind {
        ConfigKind::CanBaudRate | ConfigKind::CanFdBaudRate | ConfigKind::CanXlBaudRate => 4,
        ConfigKind::ArbitrationLostBehavior => 1,
    }
}

fn check_id(id: u32, extended: bool) -> Result<(), InvalidOperation> {
    let max = if extended {
        MAX_EXTENDED_ID
    } else {
        MAX_STANDARD_ID
    };
    if id > max {
        Err(InvalidOperation::IdOutOfRange { id, extended })
    } else {
        Ok(())
    }
}

fn check_max(len: usize, max: usize) -> Result<(), InvalidOperation> {
    if len > max {
        Err(InvalidOperation::DataTooLong { len, max })
    } else {
        Ok(())
    }
}

/// An operation that is well-framed but not valid (see [`Operation::validate`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum InvalidOperation {
    /// More data than the operation's bus type carries (8 CAN, 64 CAN FD,
    /// 2048 CAN XL, 65535 Format Error).
    #[error("{len} data bytes, at most {max} allowed")]
    DataTooLong {
        /// Data length.
        len: usize,
        /// Largest allowed.
        max: usize,
    },
    /// A CAN FD data length no DLC encodes (padding missing).
    #[error("{0} data bytes is no CAN FD data length (0..=8, 12, 16, 20, 24, 32, 48, 64)")]
    NotAnFdDataLength(usize),
    /// A CAN XL frame carries 1..=2048 bytes.
    #[error("a CAN XL frame carries at least one data byte")]
    EmptyXlData,
    /// Identifier above 11 bits (standard) or 29 bits (extended, and the ids
    /// of Confirm, Arbitration Lost and Bus Error).
    #[error("CAN id {id:#x} does not fit {}", if *extended { "29 bits" } else { "11 bits" })]
    IdOutOfRange {
        /// The identifier.
        id: u32,
        /// Whether it was checked against 29 bits.
        extended: bool,
    },
}

/// Append one operation to `out`; returns the number of bytes appended.
/// On error `out` is unchanged.
pub fn encode(op: &Operation<'_>, out: &mut Vec<u8>) -> Result<usize, InvalidOperation> {
    op.validate()?;
    let len = op.encoded_len();
    out.reserve(len);
    out.extend_from_slice(&op.op_code().to_le_bytes());
    // `validate` bounds every length far below u32::MAX (65535 + 10 at most).
    out.extend_from_slice(&(len as u32).to_le_bytes());
    let data_len = |d: &[u8]| (d.len() as u16).to_le_bytes();
    match op {
        Operation::FormatError { data } => {
            out.extend_from_slice(&data_len(data));
            out.extend_from_slice(data);
        }
        Operation::CanTransmit(t) => {
            out.extend_from_slice(&t.id.to_le_bytes());
            out.extend_from_slice(&[u8::from(t.ide), u8::from(t.rtr)]);
            out.extend_from_slice(&data_len(t.data));
            out.extend_from_slice(t.data);
        }
        Operation::CanFdTransmit(t) => {
            out.extend_from_slice(&t.id.to_le_bytes());
            out.extend_from_slice(&[u8::from(t.ide), u8::from(t.brs), u8::from(t.esi)]);
            out.extend_from_slice(&data_len(t.data));
            out.extend_from_slice(t.data);
        }
        Operation::CanXlTransmit(t) => {
            out.extend_from_slice(&t.id.to_le_bytes());
            out.extend_from_slice(&[u8::from(t.ide), u8::from(t.sec), t.sdt, t.vcid]);
            out.extend_from_slice(&t.af.to_le_bytes());
            out.extend_from_slice(&data_len(t.data));
            out.extend_from_slice(t.data);
        }
        Operation::Confirm { id } | Operation::ArbitrationLost { id } => {
            out.extend_from_slice(&id.to_le_bytes());
        }
        Operation::BusError {
            id,
            error_code,
            error_flag,
            is_sender,
        } => {
            out.extend_from_slice(&id.to_le_bytes());
            out.extend_from_slice(&[error_code.to_u8(), error_flag.to_u8(), u8::from(*is_sender)]);
        }
        Operation::Configuration(c) => {
            out.push(c.kind().to_u8());
            match c {
                Configuration::CanBaudRate { bit_per_s }
                | Configuration::CanFdBaudRate { bit_per_s }
                | Configuration::CanXlBaudRate { bit_per_s } => {
                    out.extend_from_slice(&bit_per_s.to_le_bytes());
                }
                Configuration::ArbitrationLostBehavior(b) => out.push(b.to_u8()),
            }
        }
        Operation::Status(s) => out.push(s.to_u8()),
        Operation::Wakeup => {}
    }
    Ok(len)
}

/// Encode several operations into one Binary value.
pub fn encode_all<'a>(
    ops: impl IntoIterator<Item = &'a Operation<'a>>,
    out: &mut Vec<u8>,
) -> Result<usize, InvalidOperation> {
    let start = out.len();
    for op in ops {
        if let Err(e) = encode(op, out) {
            out.truncate(start);
            return Err(e);
        }
    }
    Ok(out.len() - start)
}
impl fmt::Display for Operation<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Operation::FormatError { data } => write!(f, "FormatError({} bytes)", data.len()),
            Operation::CanTransmit(t) => {
                write!(f, "CanTransmit {:#x}{}", t.id, if t.ide { "x" } else { "" })?;
                if t.rtr {
                    write!(f, " R")
                } else {
                    write!(f, " {:02X?}", t.data)
                }
            }
            Operation::CanFdTransmit(t) => {
                write!(f, "CanFdTransmit {:#x} {} bytes", t.id, t.data.len())
            }
            Operation::CanXlTransmit(t) => {
                write!(f, "CanXlTransmit {:#x} {} bytes", t.id, t.data.len())
            }
            other => write!(f, "{other:?}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(value: &[u8]) -> Result<Operation<'_>, DecodeError> {
        decode(value).next().expect("one item")
    }

    #[test]
    fn empty_value_has_no_operations() {
        assert_eq!(decode(&[]).count(), 0);
        assert_eq!(decode_all(&[]), Ok(vec![]));
    }

    #[test]
    fn wakeup_is_just_a_header() {
        let mut out = Vec::new();
        assert_eq!(encode(&Operation::Wakeup, &mut out), Ok(8));
        assert_eq!(out, [0x42, 0, 0, 0, 8, 0, 0, 0]);
        assert_eq!(one(&out), Ok(Operation::Wakeup));
    }

    #[test]
    fn encode_leaves_buffer_unchanged_on_error() {
        let mut out = vec![0xAA];
        let big = [0u8; 9];
        let op = Operation::CanTransmit(CanTransmit {
            id: 1,
            ide: false,
            rtr: false,
            data: &big,
        });
        assert_eq!(
            encode(&op, &mut out),
            Err(InvalidOperation::DataTooLong { len: 9, max: 8 })
        );
        assert_eq!(out, [0xAA]);
    }

    #[test]
    fn framing_error_stops_other_errors_skip() {
        // unknown op 0x99 of length 9, then a Wakeup, then a truncated header
        let mut v = vec![0x99, 0, 0, 0, 9, 0, 0, 0, 0xEE];
        v.extend_from_slice(&[0x42, 0, 0, 0, 8, 0, 0, 0]);
        v.extend_from_slice(&[0x42, 0, 0]);
        let items: Vec<_> = decode(&v).collect();
        let unknown = DecodeError::UnknownOpCode {
            offset: 0,
            op_code: 0x99,
            length: 9,
        };
        assert_eq!(
            items,
            vec![
                Err(unknown),
                Ok(Operation::Wakeup),
                Err(DecodeError::TruncatedHeader {
                    offset: 17,
                    available: 3
                })
            ]
        );
        assert!(!unknown.is_framing());
        assert_eq!(unknown.op_range(&v), 0..9);
        let t = DecodeError::TruncatedHeader {
            offset: 17,
            available: 3,
        };
        assert!(t.is_framing());
        assert_eq!(t.op_range(&v), 17..20);
    }

    #[test]
    fn wire_enums_round_trip() {
        for e in ErrorCode::ALL {
            assert_eq!(ErrorCode::from_u8(e.to_u8()), Some(*e));
        }
        assert_eq!(ErrorCode::from_u8(0), None);
        assert_eq!(ErrorCode::from_u8(7), None);
        assert_eq!(ConfigKind::from_u8(5), None);
        assert_eq!(StatusKind::from_u8(4), None);
        assert_eq!(ErrorFlag::from_u8(3), None);
        assert_eq!(ArbitrationLostBehavior::from_u8(3), None);
    }
}
