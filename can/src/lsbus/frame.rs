//! A CAN Transmit operation and the crate's [`CanFrame`], both ways.

use super::*;

/// Why a [`CanTransmit`] and a [`CanFrame`] do not convert.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FrameConversionError {
    /// [`CanFrame`] is CAN 2.0A: 11-bit identifiers only.
    #[error("extended (29-bit) id {0:#x}: CanFrame carries 11-bit ids only")]
    ExtendedId(u32),
    /// An 11-bit id above 0x7FF.
    #[error("CAN id {0:#x} is not an 11-bit id")]
    BadId(u32),
    /// An error frame is no transmission (LS-BUS reports bus errors with Bus Error).
    #[error("an error frame has no CAN Transmit form")]
    ErrorFrame,
    /// More than 8 data bytes.
    #[error("{0} data bytes, a CAN frame carries at most 8")]
    DataTooLong(usize),
    /// A remote frame with data: LS-BUS 1.0.0 has no DLC field, so a remote
    /// frame is sent with empty Data.
    #[error("a remote (Rtr) CAN Transmit with {0} data bytes")]
    RemoteWithData(usize),
}

impl CanTransmit<'_> {
    /// The frame for the crate's transports and the cycle assembler.
    ///
    /// Remote frames come back as `CanFrame::remote(id, 0)`: LS-BUS 1.0.0
    /// carries the actual data length, not a DLC, and a remote frame has no
    /// data. The timestamp is zero.
    pub fn to_frame(&self) -> Result<CanFrame, FrameConversionError> {
        if self.ide {
            return Err(FrameConversionError::ExtendedId(self.id));
        }
        if self.rtr {
            if !self.data.is_empty() {
                return Err(FrameConversionError::RemoteWithData(self.data.len()));
            }
            return CanFrame::remote(self.id, 0).map_err(|_| FrameConversionError::BadId(self.id));
        }
        if self.data.len() > MAX_CAN_DATA {
            return Err(FrameConversionError::DataTooLong(self.data.len()));
        }
        CanFrame::new(self.id, self.data).map_err(|_| FrameConversionError::BadId(self.id))
    }
}

impl<'a> CanTransmit<'a> {
    /// The CAN Transmit of a data or remote frame; the data borrow from the
    /// frame. A remote frame's requested DLC has no field in LS-BUS 1.0.0 and
    /// is dropped (Data is empty); error frames do not convert.
    pub fn from_frame(frame: &'a CanFrame) -> Result<Self, FrameConversionError> {
        if frame.err {
            return Err(FrameConversionError::ErrorFrame);
        }
        if frame.id > MAX_STANDARD_ID {
            return Err(FrameConversionError::BadId(frame.id));
        }
        Ok(CanTransmit {
            id: frame.id,
            ide: false,
            rtr: frame.rtr,
            data: frame.payload(),
        })
    }
}

impl TryFrom<&CanTransmit<'_>> for CanFrame {
    type Error = FrameConversionError;

    fn try_from(t: &CanTransmit<'_>) -> Result<Self, Self::Error> {
        t.to_frame()
    }
}

impl<'a> TryFrom<&'a CanFrame> for CanTransmit<'a> {
    type Error = FrameConversionError;

    fn try_from(frame: &'a CanFrame) -> Result<Self, Self::Error> {
        CanTransmit::from_frame(frame)
    }
}
