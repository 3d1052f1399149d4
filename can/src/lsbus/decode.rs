//! Decoding a Binary value into its operations (§4.2, §4.5.1.2): framing,
//! the fixed fields of each operation, and what makes one malformed.

use super::*;

/// Why an operation of a Binary value could not be decoded. `offset` is
/// where the operation starts in the value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// Fewer than 8 bytes left: no header (framing error).
    #[error("at byte {offset}: {available} bytes left, an operation header needs 8")]
    TruncatedHeader {
        /// Start of the partial header.
        offset: usize,
        /// Bytes left in the value.
        available: usize,
    },
    /// The Length field is below the header's 8 bytes (framing error).
    #[error("at byte {offset}: op {op_code:#x} has length {length}, below the 8-byte header")]
    LengthBelowHeader {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
    },
    /// The Length field reaches past the end of the value (framing error).
    #[error("at byte {offset}: op {op_code:#x} has length {length}, only {available} bytes left")]
    LengthBeyondValue {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
        /// Bytes left in the value from `offset`.
        available: usize,
    },
    /// An OP code LS-BUS 1.0.0 does not define for CAN (skipped by its length).
    #[error("at byte {offset}: unknown op code {op_code:#x} (length {length})")]
    UnknownOpCode {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
    },
    /// The Length field is shorter than the operation's fixed arguments.
    #[error("at byte {offset}: op {op_code:#x} has length {length}, its fixed part needs {min}")]
    LengthTooShort {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
        /// Fixed part, header included.
        min: usize,
    },
    /// The Length field differs from the one the operation defines
    /// (fixed-size operations, Configuration by its parameter type).
    #[error(
        "at byte {offset}: op {op_code:#x} has length {length}, the standard defines {expected}"
    )]
    LengthMismatch {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
        /// Length the standard defines.
        expected: usize,
    },
    /// Data Length and Length disagree (Length = fixed part + Data Length).
    #[error(
        "at byte {offset}: op {op_code:#x} has length {length} but data length {data_length} (fixed part {fixed})"
    )]
    DataLengthMismatch {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Length field.
        length: u32,
        /// Data Length field.
        data_length: u16,
        /// Fixed part, header included.
        fixed: usize,
    },
    /// A boolean argument neither 0x00 nor 0x01 (table `table-boolean-value-kinds`).
    #[error("at byte {offset}: op {op_code:#x}: {field} is {value:#04x}, not a boolean")]
    InvalidBoolean {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Argument name as in the standard.
        field: &'static str,
        /// The byte.
        value: u8,
    },
    /// An enumeration argument outside the standard's table.
    #[error("at byte {offset}: op {op_code:#x}: {field} {value:#04x} is not defined")]
    InvalidEnum {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// Argument name as in the standard.
        field: &'static str,
        /// The byte.
        value: u8,
    },
    /// Well-framed, but not a valid operation (id range, data length).
    #[error("at byte {offset}: op {op_code:#x}: {error}")]
    Invalid {
        /// Start of the operation.
        offset: usize,
        /// OP code.
        op_code: u32,
        /// What is wrong.
        error: InvalidOperation,
    },
}

impl DecodeError {
    /// A framing error: the operation's extent is unknown, so the decoder
    /// stops. Every other error spans one operation, which the decoder skips.
    pub fn is_framing(&self) -> bool {
        matches!(
            self,
            DecodeError::TruncatedHeader { .. }
                | DecodeError::LengthBelowHeader { .. }
                | DecodeError::LengthBeyondValue { .. }
        )
    }

    /// Where the offending operation starts in the value.
    pub fn offset(&self) -> usize {
        match *self {
            DecodeError::TruncatedHeader { offset, .. }
            | DecodeError::LengthBelowHeader { offset, .. }
            | DecodeError::LengthBeyondValue { offset, .. }
            | DecodeError::UnknownOpCode { offset, .. }
            | DecodeError::LengthTooShort { offset, .. }
            | DecodeError::LengthMismatch { offset, .. }
            | DecodeError::DataLengthMismatch { offset, .. }
            | DecodeError::InvalidBoolean { offset, .. }
            | DecodeError::InvalidEnum { offset, .. }
            | DecodeError::Invalid { offset, .. } => offset,
        }
    }

    /// The bytes of the offending operation within `value` (the value this
    /// error came from), for the Format Error reply (§4.2.1: "the complete
    /// binary data of the operation"): from its start to its Length, or to
    /// the end of the value on a framing error.
    pub fn op_range(&self, value: &[u8]) -> Range<usize> {
        let start = self.offset().min(value.len());
        if self.is_framing() {
            return start..value.len();
        }
        let length = value
            .get(start..)
            .and_then(|rest| read_u32(rest, 4))
            .map_or(0, |l| l as usize);
        start..start.saturating_add(length).min(value.len())
    }
}

/// Walk the operations of one Binary value (an empty value has none).
pub fn decode(value: &[u8]) -> Decoder<'_> {
    Decoder::new(value)
}

/// Decode a whole value; the first error ends it.
pub fn decode_all(value: &[u8]) -> Result<Vec<Operation<'_>>, DecodeError> {
    decode(value).collect()
}

/// Iterator over the operations of a Binary value: yields each operation or
/// the error of each malformed one, in order. After a framing error
/// ([`DecodeError::is_framing`]) it yields nothing more; after any other
/// error it goes on with the next operation.
#[derive(Clone, Debug)]
pub struct Decoder<'a> {
    value: &'a [u8],
    pos: usize,
    done: bool,
}

impl<'a> Decoder<'a> {
    /// A decoder at the start of `value`.
    pub fn new(value: &'a [u8]) -> Self {
        Self {
            value,
            pos: 0,
            done: false,
        }
    }

    /// Offset of the next operation in the value.
    pub fn offset(&self) -> usize {
        self.pos
    }
}

impl<'a> Iterator for Decoder<'a> {
    type Item = Result<Operation<'a>, DecodeError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let rest = self.value.get(self.pos..).unwrap_or_default();
        if rest.is_empty() {
            self.done = true;
            return None;
        }
        match frame_op(rest, self.pos) {
            Err(e) => {
                self.done = true;
                Some(Err(e))
            }
            Ok((op_code, body)) => {
                let offset = self.pos;
                self.pos += HEADER_LEN + body.len();
                Some(parse_op(op_code, body, offset))
            }
        }
    }
}

impl std::iter::FusedIterator for Decoder<'_> {}

/// Split off the header of the operation at the start of `rest`; returns the
/// OP code and the arguments (`Length - 8` bytes).
fn frame_op(rest: &[u8], offset: usize) -> Result<(u32, &[u8]), DecodeError> {
    let (Some(code), Some(length)) = (read_u32(rest, 0), read_u32(rest, 4)) else {
        return Err(DecodeError::TruncatedHeader {
            offset,
            available: rest.len(),
        });
    };
    if (length as usize) < HEADER_LEN {
        return Err(DecodeError::LengthBelowHeader {
            offset,
            op_code: code,
            length,
        });
    }
    match rest.get(HEADER_LEN..length as usize) {
        Some(body) => Ok((code, body)),
        None => Err(DecodeError::LengthBeyondValue {
            offset,
            op_code: code,
            length,
            available: rest.len(),
        }),
    }
}

fn read_u32(b: &[u8], at: usize) -> Option<u32> {
    let bytes: [u8; 4] = b.get(at..at.checked_add(4)?)?.try_into().ok()?;
    Some(u32::from_le_bytes(bytes))
}

fn read_u16(b: &[u8], at: usize) -> Option<u16> {
    let bytes: [u8; 2] = b.get(at..at.checked_add(2)?)?.try_into().ok()?;
    Some(u16::from_le_bytes(bytes))
}

/// Reads the arguments of one framed operation. `body` is the operation
/// without its header, so argument `k` bytes after the header is `body[k]`.
struct Args<'a> {
    body: &'a [u8],
    op_code: u32,
    offset: usize,
}

impl<'a> Args<'a> {
    fn length(&self) -> u32 {
        // frame_op took `body` as `Length - 8` bytes of a u32 Length.
        (self.body.len() + HEADER_LEN) as u32
    }

    /// Length must be `expected` exactly.
    fn exact(&self, expected: usize) -> Result<(), DecodeError> {
        let total = self.body.len() + HEADER_LEN;
        if total < expected {
            Err(DecodeError::LengthTooShort {
                offset: self.offset,
                op_code: self.op_code,
                length: self.length(),
                min: expected,
            })
        } else if total > expected {
            Err(DecodeError::LengthMismatch {
                offset: self.offset,
                op_code: self.op_code,
                length: self.length(),
                expected,
            })
        } else {
            Ok(())
        }
    }

    /// Length is `fixed + Data Length`, Data Length being the u16 just
    /// before the data at the end of the fixed part; returns the data.
    fn data(&self, fixed: usize) -> Result<&'a [u8], DecodeError> {
        let dl_at = fixed - HEADER_LEN - 2;
        let Some(data_length) = read_u16(self.body, dl_at) else {
            return Err(DecodeError::LengthTooShort {
                offset: self.offset,
                op_code: self.op_code,
                length: self.length(),
                min: fixed,
            });
        };
        let data = self.body.get(fixed - HEADER_LEN..).unwrap_or_default();
        if data.len() != usize::from(data_length) {
            return Err(DecodeError::DataLengthMismatch {
                offset: self.offset,
                op_code: self.op_code,
                length: self.length(),
                data_length,
                fixed,
            });
        }
        Ok(data)
    }

    fn u8(&self, at: usize) -> u8 {
        // Only called after `exact`/`data` checked the fixed part.
        self.body.get(at).copied().unwrap_or_default()
    }

    fn u32(&self, at: usize) -> u32 {
        read_u32(self.body, at).unwrap_or_default()
    }

    fn boolean(&self, at: usize, field: &'static str) -> Result<bool, DecodeError> {
        match self.u8(at) {
            0x00 => Ok(false),
            0x01 => Ok(true),
            value => Err(DecodeError::InvalidBoolean {
                offset: self.offset,
                op_code: self.op_code,
                field,
                value,
            }),
        }
    }

    fn enumeration<T>(
        &self,
        at: usize,
        field: &'static str,
        from: fn(u8) -> Option<T>,
    ) -> Result<T, DecodeError> {
        let value = self.u8(at);
        from(value).ok_or(DecodeError::InvalidEnum {
            offset: self.offset,
            op_code: self.op_code,
            field,
            value,
        })
    }
}

fn parse_op(op_code: u32, body: &[u8], offset: usize) -> Result<Operation<'_>, DecodeError> {
    let a = Args {
        body,
        op_code,
        offset,
    };
    let op = match op_code {
        op_code::FORMAT_ERROR => Operation::FormatError {
            data: a.data(fixed_len::FORMAT_ERROR)?,
        },
        op_code::CAN_TRANSMIT => {
            let data = a.data(fixed_len::CAN_TRANSMIT)?;
            Operation::CanTransmit(CanTransmit {
                id: a.u32(0),
                ide: a.boolean(4, "Ide")?,
                rtr: a.boolean(5, "Rtr")?,
                data,
            })
        }
        op_code::CAN_FD_TRANSMIT => {
            let data = a.data(fixed_len::CAN_FD_TRANSMIT)?;
            Operation::CanFdTransmit(CanFdTransmit {
                id: a.u32(0),
                ide: a.boolean(4, "Ide")?,
                brs: a.boolean(5, "Brs")?,
                esi: a.boolean(6, "Esi")?,
                data,
            })
        }
        op_code::CAN_XL_TRANSMIT => {
            let data = a.data(fixed_len::CAN_XL_TRANSMIT)?;
            Operation::CanXlTransmit(CanXlTransmit {
                id: a.u32(0),
                ide: a.boolean(4, "Ide")?,
                sec: a.boolean(5, "Sec")?,
                sdt: a.u8(6),
                vcid: a.u8(7),
                af: a.u32(8),
                data,
            })
        }
        op_code::CONFIRM => {
            a.exact(fixed_len::CONFIRM)?;
            Operation::Confirm { id: a.u32(0) }
        }
        op_code::ARBITRATION_LOST => {
            a.exact(fixed_len::ARBITRATION_LOST)?;
            Operation::ArbitrationLost { id: a.u32(0) }
        }
        op_code::BUS_ERROR => {
            a.exact(fixed_len::BUS_ERROR)?;
            Operation::BusError {
                id: a.u32(0),
                error_code: a.enumeration(4, "Error Code", ErrorCode::from_u8)?,
                error_flag: a.enumeration(5, "Error Flag", ErrorFlag::from_u8)?,
                is_sender: a.boolean(6, "Is Sender")?,
            }
        }
        op_code::CONFIGURATION => {
            if body.is_empty() {
                return Err(DecodeError::LengthTooShort {
                    offset,
                    op_code,
                    length: a.length(),
                    min: fixed_len::CONFIGURATION,
                });
            }
            let kind = a.enumeration(0, "Parameter Type", ConfigKind::from_u8)?;
            a.exact(fixed_len::CONFIGURATION + config_param_len(kind))?;
            Operation::Configuration(match kind {
                ConfigKind::CanBaudRate => Configuration::CanBaudRate {
                    bit_per_s: a.u32(1),
                },
                ConfigKind::CanFdBaudRate => Configuration::CanFdBaudRate {
                    bit_per_s: a.u32(1),
                },
                ConfigKind::CanXlBaudRate => Configuration::CanXlBaudRate {
                    bit_per_s: a.u32(1),
                },
                ConfigKind::ArbitrationLostBehavior => {
                    Configuration::ArbitrationLostBehavior(a.enumeration(
                        1,
                        "Arbitration Lost Behavior",
                        ArbitrationLostBehavior::from_u8,
                    )?)
                }
            })
        }
        op_code::STATUS => {
            a.exact(fixed_len::STATUS)?;
            Operation::Status(a.enumeration(0, "Status", StatusKind::from_u8)?)
        }
        op_code::WAKEUP => {
            a.exact(fixed_len::WAKEUP)?;
            Operation::Wakeup
        }
        _ => {
            return Err(DecodeError::UnknownOpCode {
                offset,
                op_code,
                length: a.length(),
            });
        }
    };
    op.validate().map_err(|error| DecodeError::Invalid {
        offset,
        op_code,
        error,
    })?;
    Ok(op)
}
