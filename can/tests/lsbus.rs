//! FMI-LS-BUS 1.0.0 CAN codec (`allegro_can::lsbus`): golden bytes written by
//! hand from the standard's tables, malformed input, conversions to the
//! crate's `CanFrame`, properties, and a cross-check against the independent
//! `fmi-ls-bus` crate (rust-fmi).
//!
//! Section references are to FMI-LS-BUS 1.0.0 (tag v1.0.0 of
//! modelica/fmi-ls-bus): §4.2 "Layered Standard Bus Protocol", §4.5.1 "CAN,
//! CAN FD, CAN XL" with its table `table-operation-content-can` and the
//! detailed tables of §4.5.1.2 "Operations".

use allegro_can::CanFrame;
use allegro_can::lsbus::{
    self, ArbitrationLostBehavior, CanFdTransmit, CanTransmit, CanXlTransmit, Configuration,
    DecodeError, ErrorCode, ErrorFlag, FrameConversionError, InvalidOperation, Operation,
    StatusKind, op_code,
};
use allegro_can::protocol::{Codec, DeviceId, Finger, Message};
use proptest::prelude::*;

/// Bytes from hex text; spaces and `|` (field separators) are ignored.
fn hex(s: &str) -> Vec<u8> {
    let digits: Vec<u8> = s.bytes().filter(u8::is_ascii_hexdigit).collect();
    assert!(
        digits.len().is_multiple_of(2),
        "odd hex digit count in {s:?}"
    );
    digits
        .chunks(2)
        .map(|p| u8::from_str_radix(std::str::from_utf8(p).expect("ascii"), 16).expect("hex"))
        .collect()
}

fn enc(op: &Operation<'_>) -> Vec<u8> {
    let mut out = Vec::new();
    let n = lsbus::encode(op, &mut out).expect("valid op");
    assert_eq!(n, out.len());
    assert_eq!(n, op.encoded_len());
    out
}

fn dec_one(value: &[u8]) -> Result<Operation<'_>, DecodeError> {
    let mut d = lsbus::decode(value);
    let first = d.next().expect("one item");
    if first.is_ok() {
        assert!(
            d.next().is_none(),
            "more than one operation in {value:02X?}"
        );
    }
    first
}

const FD12: [u8; 12] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11];
/// The 8 bytes of an operation with the (unknown) OP code 0x77.
const UNKNOWN_OP: [u8; 8] = [0x77, 0, 0, 0, 8, 0, 0, 0];

/// Every CAN operation of LS-BUS 1.0.0 with its bytes, written from the tables.
fn golden() -> Vec<(&'static str, Operation<'static>, Vec<u8>)> {
    vec![
        (
            // table-can-transmit-operation: Length = 16 + DL
            "CAN Transmit",
            Operation::CanTransmit(CanTransmit {
                id: 0x123,
                ide: false,
                rtr: false,
                data: &[0xDE, 0xAD, 0xBE],
            }),
            hex("10000000 | 13000000 | 23010000 | 00 | 00 | 0300 | DEADBE"),
        ),
        (
            "CAN Transmit, remote, extended",
            Operation::CanTransmit(CanTransmit {
                id: 0x1ABC_DEF0,
                ide: true,
                rtr: true,
                data: &[],
            }),
            hex("10000000 | 10000000 | F0DEBC1A | 01 | 01 | 0000"),
        ),
        (
            // table-can-fd-transmit-operation: Length = 17 + DL
            "CAN FD Transmit",
            Operation::CanFdTransmit(CanFdTransmit {
                id: 0x001A_BCDE,
                ide: true,
                brs: true,
                esi: false,
                data: &FD12,
            }),
            hex("11000000 | 1D000000 | DEBC1A00 | 01 | 01 | 00 | 0C00 | 000102030405060708090A0B"),
        ),
        (
            // table-can-xl-transmit-operation: Length = 22 + DL
            "CAN XL Transmit",
            Operation::CanXlTransmit(CanXlTransmit {
                id: 0x7FF,
                ide: false,
                sec: true,
                sdt: 0x03,
                vcid: 0x2A,
                af: 0x1122_3344,
                data: &[0x55, 0x66],
            }),
            hex("12000000 | 18000000 | FF070000 | 00 | 01 | 03 | 2A | 44332211 | 0200 | 5566"),
        ),
        (
            // table-can-confirm-operation: Length = 12
            "Confirm",
            Operation::Confirm { id: 0x080 },
            hex("20000000 | 0C000000 | 80000000"),
        ),
        (
            // table-can-arbitration-lost-error-operation: Length = 12
            "Arbitration Lost",
            Operation::ArbitrationLost { id: 0x1FFF_FFFF },
            hex("30000000 | 0C000000 | FFFFFF1F"),
        ),
        (
            // table-can-bus-error-operation: Length = 15; CRC_ERROR 0x04,
            // SECONDARY_ERROR_FLAG 0x02, TRUE 0x01
            "Bus Error",
            Operation::BusError {
                id: 0x100,
                error_code: ErrorCode::CrcError,
                error_flag: ErrorFlag::Secondary,
                is_sender: true,
            },
            hex("31000000 | 0F000000 | 00010000 | 04 | 02 | 01"),
        ),
        (
            // table-can-configuration-operation: Length = 9 + 4; CAN_BAUDRATE 0x01,
            // 500000 bit/s = 0x0007A120
            "Configuration CAN_BAUDRATE",
            Operation::Configuration(Configuration::CanBaudRate { bit_per_s: 500_000 }),
            hex("40000000 | 0D000000 | 01 | 20A10700"),
        ),
        (
            // CAN_FD_BAUDRATE 0x02, 2 Mbit/s = 0x001E8480
            "Configuration CAN_FD_BAUDRATE",
            Operation::Configuration(Configuration::CanFdBaudRate {
                bit_per_s: 2_000_000,
            }),
            hex("40000000 | 0D000000 | 02 | 80841E00"),
        ),
        (
            // CAN_XL_BAUDRATE 0x03, 10 Mbit/s = 0x00989680
            "Configuration CAN_XL_BAUDRATE",
            Operation::Configuration(Configuration::CanXlBaudRate {
                bit_per_s: 10_000_000,
            }),
            hex("40000000 | 0D000000 | 03 | 80969800"),
        ),
        (
            // Length = 9 + 1; ARBITRATION_LOST_BEHAVIOR 0x04, DISCARD_AND_NOTIFY 0x02
            "Configuration ARBITRATION_LOST_BEHAVIOR",
            Operation::Configuration(Configuration::ArbitrationLostBehavior(
                ArbitrationLostBehavior::DiscardAndNotify,
            )),
            hex("40000000 | 0A000000 | 04 | 02"),
        ),
        (
            // table-can-status-operation: Length = 9; BUS_OFF 0x03
            "Status",
            Operation::Status(StatusKind::BusOff),
            hex("41000000 | 09000000 | 03"),
        ),
        (
            // table-can-wakeup-operation: Length = 8
            "Wakeup",
            Operation::Wakeup,
            hex("42000000 | 08000000"),
        ),
        (
            // §4.2.1 table-format-error-operation: Length = 10 + DL
            "Format Error",
            Operation::FormatError { data: &UNKNOWN_OP },
            hex("01000000 | 12000000 | 0800 | 7700000008000000"),
        ),
    ]
}

#[test]
fn mime_type_is_the_1_0_0_one() {
    // §4.3.4 table-mime-types
    assert_eq!(
        lsbus::MIME_TYPE,
        r#"application/org.fmi-standard.fmi-ls-bus.can; version="1.0.0""#
    );
}

#[test]
fn op_codes_match_the_table() {
    // table-operation-content-can
    let codes = [
        (op_code::FORMAT_ERROR, 0x01),
        (op_code::CAN_TRANSMIT, 0x10),
        (op_code::CAN_FD_TRANSMIT, 0x11),
        (op_code::CAN_XL_TRANSMIT, 0x12),
        (op_code::CONFIRM, 0x20),
        (op_code::ARBITRATION_LOST, 0x30),
        (op_code::BUS_ERROR, 0x31),
        (op_code::CONFIGURATION, 0x40),
        (op_code::STATUS, 0x41),
        (op_code::WAKEUP, 0x42),
    ];
    for (ours, table) in codes {
        assert_eq!(ours, table);
    }
    // enumeration tables
    let v: Vec<u8> = ErrorCode::ALL.iter().map(|e| e.to_u8()).collect();
    assert_eq!(v, [1, 2, 3, 4, 5, 6]);
    assert_eq!(ErrorFlag::Primary.to_u8(), 1);
    assert_eq!(ErrorFlag::Secondary.to_u8(), 2);
    assert_eq!(StatusKind::ErrorActive.to_u8(), 1);
    assert_eq!(StatusKind::ErrorPassive.to_u8(), 2);
    assert_eq!(StatusKind::BusOff.to_u8(), 3);
    assert_eq!(ArbitrationLostBehavior::BufferAndRetransmit.to_u8(), 1);
    assert_eq!(ArbitrationLostBehavior::DiscardAndNotify.to_u8(), 2);
}

#[test]
fn golden_bytes_encode_and_decode() {
    for (name, op, bytes) in golden() {
        assert_eq!(enc(&op), bytes, "encode {name}");
        assert_eq!(dec_one(&bytes), Ok(op), "decode {name}");
        assert_eq!(op.op_code(), u32::from(bytes[0]), "{name}");
    }
}

#[test]
fn several_operations_in_one_value_and_the_empty_value() {
    let g = golden();
    let mut value = Vec::new();
    for (_, _, bytes) in &g {
        value.extend_from_slice(bytes);
    }
    let ops: Vec<Operation<'static>> = g.iter().map(|(_, op, _)| *op).collect();
    assert_eq!(lsbus::decode_all(&value), Ok(ops.clone()));
    let mut again = vec![0xEE]; // encode_all appends
    let n = lsbus::encode_all(&ops, &mut again).expect("valid");
    assert_eq!(n, value.len());
    assert_eq!(&again[1..], &value[..]);
    // the decoder reports each operation's start
    let mut d = lsbus::decode(&value);
    let mut at = 0;
    for (_, _, bytes) in &g {
        assert_eq!(d.offset(), at);
        assert!(d.next().expect("item").is_ok());
        at += bytes.len();
    }
    assert!(d.next().is_none());
    // §4.3.3: an empty Tx_Data holds no operation
    assert_eq!(lsbus::decode(&[]).count(), 0);
    let mut empty = Vec::new();
    assert_eq!(lsbus::encode_all(&[], &mut empty), Ok(0));
    assert!(empty.is_empty());
}

#[test]
fn truncated_header() {
    let wake = hex("42000000 08000000");
    for n in 1..8 {
        assert_eq!(
            dec_one(&wake[..n]),
            Err(DecodeError::TruncatedHeader {
                offset: 0,
                available: n
            })
        );
    }
    // after a good operation, at its offset; and the decoder stops
    let mut v = wake.clone();
    v.extend_from_slice(&wake[..5]);
    let items: Vec<_> = lsbus::decode(&v).collect();
    assert_eq!(
        items,
        vec![
            Ok(Operation::Wakeup),
            Err(DecodeError::TruncatedHeader {
                offset: 8,
                available: 5
            })
        ]
    );
}

#[test]
fn length_below_header_is_framing_and_stops() {
    for len in 0..8u8 {
        let mut v = hex("42000000");
        v.extend_from_slice(&[len, 0, 0, 0]);
        v.extend_from_slice(&hex("42000000 08000000"));
        let items: Vec<_> = lsbus::decode(&v).collect();
        let e = DecodeError::LengthBelowHeader {
            offset: 0,
            op_code: 0x42,
            length: u32::from(len),
        };
        assert_eq!(items, vec![Err(e)]);
        assert!(e.is_framing());
    }
}

#[test]
fn length_beyond_value_is_framing() {
    let t = hex("10000000 | 13000000 | 23010000 | 00 | 00 | 0300 | DEADBE");
    let e = DecodeError::LengthBeyondValue {
        offset: 0,
        op_code: 0x10,
        length: 19,
        available: 18,
    };
    assert_eq!(dec_one(&t[..18]), Err(e));
    assert!(e.is_framing());
    assert_eq!(e.op_range(&t[..18]), 0..18);
    // a huge length does not overflow anything
    let huge = hex("10000000 FFFFFFFF 00000000");
    assert!(matches!(
        dec_one(&huge),
        Err(DecodeError::LengthBeyondValue {
            length: u32::MAX,
            ..
        })
    ));
}

#[test]
fn length_below_fixed_part() {
    // CAN Transmit with Length 15: the fixed part needs 16
    let v = hex("10000000 | 0F000000 | 23010000 | 00 | 00 | 00");
    assert_eq!(
        dec_one(&v),
        Err(DecodeError::LengthTooShort {
            offset: 0,
            op_code: 0x10,
            length: 15,
            min: 16
        })
    );
    // CAN FD 16 < 17, CAN XL 21 < 22
    let fd = hex("11000000 | 10000000 | 00000000 | 00 00 00 00");
    assert!(matches!(
        dec_one(&fd),
        Err(DecodeError::LengthTooShort { min: 17, .. })
    ));
    let xl = hex("12000000 | 15000000 | 00000000 | 00 00 00 00 | 00000000 | 00");
    assert!(matches!(
        dec_one(&xl),
        Err(DecodeError::LengthTooShort { min: 22, .. })
    ));
    // Format Error 9 < 10
    assert!(matches!(
        dec_one(&hex("01000000 09000000 00")),
        Err(DecodeError::LengthTooShort { min: 10, .. })
    ));
    // Confirm 11 < 12, Bus Error 14 < 15, Status 8 < 9, Configuration 8 < 9
    for (v, min) in [
        (hex("20000000 0B000000 800000"), 12),
        (hex("30000000 0B000000 800000"), 12),
        (hex("31000000 0E000000 00010000 04 02"), 15),
        (hex("41000000 08000000"), 9),
        (hex("40000000 08000000"), 9),
    ] {
        assert!(
            matches!(dec_one(&v), Err(DecodeError::LengthTooShort { min: m, .. }) if m == min),
            "{v:02X?}: {:?}",
            dec_one(&v)
        );
    }
    // Configuration CAN_BAUDRATE with a 2-byte rate: 11 < 13
    assert_eq!(
        dec_one(&hex("40000000 0B000000 01 20A1")),
        Err(DecodeError::LengthTooShort {
            offset: 0,
            op_code: 0x40,
            length: 11,
            min: 13
        })
    );
}

#[test]
fn length_above_a_fixed_length() {
    for (v, expected) in [
        (hex("20000000 0D000000 80000000 00"), 12),
        (hex("31000000 10000000 00010000 04 02 01 00"), 15),
        (hex("41000000 0A000000 03 00"), 9),
        (hex("42000000 09000000 00"), 8),
        // ARBITRATION_LOST_BEHAVIOR padded to the C struct's 13 bytes
        (hex("40000000 0D000000 04 02 000000"), 10),
        (hex("40000000 0E000000 01 20A10700 00"), 13),
    ] {
        assert!(
            matches!(dec_one(&v), Err(DecodeError::LengthMismatch { expected: e, .. }) if e == expected),
            "{v:02X?}: {:?}",
            dec_one(&v)
        );
    }
}

#[test]
fn data_length_inconsistent_with_length() {
    // Length 19 = 16 + 3, but DL says 2
    let v = hex("10000000 | 13000000 | 23010000 | 00 | 00 | 0200 | DEADBE");
    assert_eq!(
        dec_one(&v),
        Err(DecodeError::DataLengthMismatch {
            offset: 0,
            op_code: 0x10,
            length: 19,
            data_length: 2,
            fixed: 16
        })
    );
    // DL bigger than what Length leaves
    let v = hex("11000000 | 12000000 | 01000000 | 00 00 00 | 0800 | AA");
    assert!(matches!(
        dec_one(&v),
        Err(DecodeError::DataLengthMismatch {
            data_length: 8,
            fixed: 17,
            ..
        })
    ));
    let v = hex("01000000 | 0B000000 | 0000 | AA");
    assert!(matches!(
        dec_one(&v),
        Err(DecodeError::DataLengthMismatch {
            data_length: 0,
            fixed: 10,
            ..
        })
    ));
}

/// A CAN/FD/XL Transmit of `dl` zero bytes, bytes made by hand.
fn transmit_bytes(code: u8, dl: usize) -> Vec<u8> {
    let fixed = match code {
        0x10 => 16,
        0x11 => 17,
        _ => 22,
    };
    let mut v = vec![code, 0, 0, 0];
    v.extend_from_slice(&((fixed + dl) as u32).to_le_bytes());
    v.extend_from_slice(&[0x01, 0, 0, 0]); // id 1
    v.resize(fixed - 2, 0); // flags, SDT, VCID, AF all zero
    v.extend_from_slice(&(dl as u16).to_le_bytes());
    v.resize(fixed + dl, 0);
    v
}

#[test]
fn data_over_the_bus_maximum() {
    for (code, ok, too_long, max) in [
        (0x10, 8, 9, 8),
        (0x11, 64, 72, 64),
        (0x12, 2048, 2049, 2048),
    ] {
        assert!(dec_one(&transmit_bytes(code, ok)).is_ok(), "{code:#x} {ok}");
        assert_eq!(
            dec_one(&transmit_bytes(code, too_long)),
            Err(DecodeError::Invalid {
                offset: 0,
                op_code: u32::from(code),
                error: InvalidOperation::DataTooLong { len: too_long, max }
            })
        );
    }
    // CAN FD: only DLC-encodable lengths (padding included), CAN XL: 1..=2048
    assert!(matches!(
        dec_one(&transmit_bytes(0x11, 9)),
        Err(DecodeError::Invalid {
            error: InvalidOperation::NotAnFdDataLength(9),
            ..
        })
    ));
    assert!(dec_one(&transmit_bytes(0x11, 48)).is_ok());
    assert!(matches!(
        dec_one(&transmit_bytes(0x12, 0)),
        Err(DecodeError::Invalid {
            error: InvalidOperation::EmptyXlData,
            ..
        })
    ));
    // encode refuses the same
    let nine = [0u8; 9];
    let fd = Operation::CanFdTransmit(CanFdTransmit {
        id: 1,
        ide: false,
        brs: false,
        esi: false,
        data: &nine,
    });
    assert_eq!(
        lsbus::encode(&fd, &mut Vec::new()),
        Err(InvalidOperation::NotAnFdDataLength(9))
    );
    let big = vec![0u8; 65536];
    assert_eq!(
        lsbus::encode(&Operation::FormatError { data: &big }, &mut Vec::new()),
        Err(InvalidOperation::DataTooLong {
            len: 65536,
            max: 65535
        })
    );
}

#[test]
fn identifiers_out_of_range() {
    // standard id 0x800, extended id 0x2000_0000
    let std = hex("10000000 | 10000000 | 00080000 | 00 | 00 | 0000");
    assert_eq!(
        dec_one(&std),
        Err(DecodeError::Invalid {
            offset: 0,
            op_code: 0x10,
            error: InvalidOperation::IdOutOfRange {
                id: 0x800,
                extended: false
            }
        })
    );
    let ext = hex("10000000 | 10000000 | 00000020 | 01 | 00 | 0000");
    assert!(matches!(
        dec_one(&ext),
        Err(DecodeError::Invalid {
            error: InvalidOperation::IdOutOfRange {
                id: 0x2000_0000,
                extended: true
            },
            ..
        })
    ));
    assert!(matches!(
        dec_one(&hex("20000000 0C000000 00000020")),
        Err(DecodeError::Invalid { .. })
    ));
}

#[test]
fn booleans_out_of_range() {
    for (v, field) in [
        (
            hex("10000000 | 10000000 | 01000000 | 02 | 00 | 0000"),
            "Ide",
        ),
        (
            hex("10000000 | 10000000 | 01000000 | 00 | FF | 0000"),
            "Rtr",
        ),
        (
            hex("11000000 | 11000000 | 01000000 | 00 | 02 | 00 | 0000"),
            "Brs",
        ),
        (
            hex("11000000 | 11000000 | 01000000 | 00 | 00 | 80 | 0000"),
            "Esi",
        ),
        (
            hex("12000000 | 17000000 | 01000000 | 00 | 05 | 00 | 00 | 00000000 | 0100 | 00"),
            "Sec",
        ),
        (hex("31000000 0F000000 00010000 01 01 02"), "Is Sender"),
    ] {
        assert!(
            matches!(dec_one(&v), Err(DecodeError::InvalidBoolean { field: f, .. }) if f == field),
            "{field}: {:?}",
            dec_one(&v)
        );
    }
}

#[test]
fn enumerations_out_of_range() {
    for (v, field, value) in [
        (hex("31000000 0F000000 00010000 00 01 00"), "Error Code", 0),
        (hex("31000000 0F000000 00010000 07 01 00"), "Error Code", 7),
        (hex("31000000 0F000000 00010000 01 00 00"), "Error Flag", 0),
        (hex("31000000 0F000000 00010000 01 03 00"), "Error Flag", 3),
        (hex("41000000 09000000 00"), "Status", 0),
        (hex("41000000 09000000 04"), "Status", 4),
        (hex("40000000 0A000000 00 01"), "Parameter Type", 0),
        (hex("40000000 0A000000 05 01"), "Parameter Type", 5),
        (
            hex("40000000 0A000000 04 00"),
            "Arbitration Lost Behavior",
            0,
        ),
        (
            hex("40000000 0A000000 04 03"),
            "Arbitration Lost Behavior",
            3,
        ),
    ] {
        assert_eq!(
            dec_one(&v),
            Err(DecodeError::InvalidEnum {
                offset: 0,
                op_code: u32::from(v[0]),
                field,
                value
            }),
            "{field} {value}"
        );
    }
}

#[test]
fn unknown_op_code_is_an_error_and_is_skipped() {
    // §4.2.1: an unknown OP code makes a corrupt operation (answered with a
    // Format Error); its Length still frames it, so decoding goes on.
    let mut v = hex("13000000 0A000000 AABB"); // 0x13: no CAN op of 1.0.0
    v.extend_from_slice(&hex("20000000 0C000000 80000000"));
    v.extend_from_slice(&UNKNOWN_OP);
    let items: Vec<_> = lsbus::decode(&v).collect();
    assert_eq!(
        items,
        vec![
            Err(DecodeError::UnknownOpCode {
                offset: 0,
                op_code: 0x13,
                length: 10
            }),
            Ok(Operation::Confirm { id: 0x80 }),
            Err(DecodeError::UnknownOpCode {
                offset: 22,
                op_code: 0x77,
                length: 8
            }),
        ]
    );
    // the reply to the first: a Format Error with its complete bytes
    let Err(e) = items[0] else { panic!() };
    assert!(!e.is_framing());
    let range = e.op_range(&v);
    let reply = enc(&Operation::FormatError { data: &v[range] });
    assert_eq!(
        reply,
        hex("01000000 | 14000000 | 0A00 | 13000000 0A000000 AABB")
    );
    // an invalid field is skipped the same way, and op_range covers its Length
    let mut v = hex("41000000 09000000 09");
    v.extend_from_slice(&hex("42000000 08000000"));
    let items: Vec<_> = lsbus::decode(&v).collect();
    assert_eq!(items.len(), 2);
    assert_eq!(items[1], Ok(Operation::Wakeup));
    let Err(e) = items[0] else { panic!() };
    assert_eq!(e.op_range(&v), 0..9);
    // decode_all stops at the first error
    assert!(lsbus::decode_all(&v).is_err());
}

#[test]
fn can_transmit_and_can_frame_convert() {
    let f = CanFrame::new(0x123, &[1, 2, 3]).expect("frame");
    let t = CanTransmit::from_frame(&f).expect("data frame");
    assert_eq!(
        t,
        CanTransmit {
            id: 0x123,
            ide: false,
            rtr: false,
            data: &[1, 2, 3]
        }
    );
    let bytes = enc(&Operation::CanTransmit(t));
    assert_eq!(bytes, hex("10000000 13000000 23010000 00 00 0300 010203"));
    let Ok(Operation::CanTransmit(back)) = dec_one(&bytes) else {
        panic!("not a CAN Transmit")
    };
    assert_eq!(back.to_frame(), Ok(f));
    assert_eq!(CanFrame::try_from(&back), Ok(f));
    assert_eq!(CanTransmit::try_from(&f), Ok(t));

    // remote frame: LS-BUS 1.0.0 carries no DLC, so the requested 7 is dropped
    let r = CanFrame::remote(0x200, 7).expect("remote");
    let tr = CanTransmit::from_frame(&r).expect("remote frame");
    assert!(tr.rtr && tr.data.is_empty());
    assert_eq!(
        tr.to_frame(),
        Ok(CanFrame::remote(0x200, 0).expect("remote"))
    );
    let rtr_with_data = CanTransmit {
        rtr: true,
        data: &[1],
        ..tr
    };
    assert_eq!(
        rtr_with_data.to_frame(),
        Err(FrameConversionError::RemoteWithData(1))
    );
    // error frames and extended ids do not convert
    let e = CanFrame::error(allegro_can::frame::error_class::BUS_OFF, [0; 8]);
    assert_eq!(
        CanTransmit::from_frame(&e),
        Err(FrameConversionError::ErrorFrame)
    );
    let x = CanTransmit {
        id: 0x1234,
        ide: true,
        rtr: false,
        data: &[],
    };
    assert_eq!(x.to_frame(), Err(FrameConversionError::ExtendedId(0x1234)));
}

#[test]
fn allegro_messages_survive_the_lsbus_round_trip() {
    // what the later terminal does: Codec frame -> CAN Transmit -> bytes ->
    // CAN Transmit -> frame -> Codec message
    let codec = Codec::new(DeviceId::new(0).expect("device 0"));
    let msgs = [
        Message::ServoOn,
        Message::ServoOff,
        Message::InformationRequest,
        Message::SerialRequest,
        Message::SetTorque {
            finger: Finger::Ring,
            duty: [100, -200, 300, -32768],
        },
        Message::Position {
            finger: Finger::Thumb,
            counts: [1, -1, 32767, -32768],
        },
        Message::Imu([16384, -1, 2, -32768]),
        Message::Serial(*b"SAH040C0"),
    ];
    let frames: Vec<CanFrame> = msgs.iter().map(|m| codec.encode(m)).collect();
    let ops: Vec<Operation<'_>> = frames
        .iter()
        .map(|f| Operation::CanTransmit(CanTransmit::from_frame(f).expect("convertible")))
        .collect();
    let mut value = Vec::new();
    lsbus::encode_all(&ops, &mut value).expect("valid");
    let decoded = lsbus::decode_all(&value).expect("decodes");
    assert_eq!(decoded.len(), msgs.len());
    for (op, m) in decoded.iter().zip(&msgs) {
        let Operation::CanTransmit(t) = op else {
            panic!("not a CAN Transmit: {op}")
        };
        let f = t.to_frame().expect("frame");
        assert_eq!(codec.decode(&f).as_ref(), Ok(m), "{m:?}");
    }
}

#[test]
fn every_single_byte_change_of_the_golden_ops_is_handled() {
    // exhaustive: each byte of each golden op set to each value; the decoder
    // must not panic, and what it accepts must re-encode to the same bytes
    let (mut accepted, mut rejected) = (0usize, 0usize);
    for (name, _, bytes) in golden() {
        for i in 0..bytes.len() {
            for b in 0..=255u8 {
                let mut v = bytes.clone();
                v[i] = b;
                for item in lsbus::decode(&v) {
                    match item {
                        Ok(op) => {
                            accepted += 1;
                            let mut out = Vec::new();
                            lsbus::encode(&op, &mut out).expect("decoded op is valid");
                            assert_eq!(out, v, "{name}: byte {i} = {b:#04x}");
                        }
                        Err(_) => rejected += 1,
                    }
                }
            }
        }
    }
    // both outcomes happen (ids and data bytes are free, lengths are not)
    assert!(accepted > 1000 && rejected > 1000, "{accepted} {rejected}");
}

// ---- properties ---------------------------------------------------------

fn arb_bool() -> impl Strategy<Value = bool> {
    any::<bool>()
}

fn arb_id_ide() -> impl Strategy<Value = (u32, bool)> {
    prop_oneof![
        (0..=0x7FFu32).prop_map(|id| (id, false)),
        (0..=0x1FFF_FFFFu32).prop_map(|id| (id, true)),
    ]
}

/// An owned description of a valid operation (the op borrows its data).
#[derive(Clone, Debug)]
enum Spec {
    Format(Vec<u8>),
    Can(u32, bool, bool, Vec<u8>),
    Fd(u32, bool, bool, bool, Vec<u8>),
    Xl(u32, bool, bool, u8, u8, u32, Vec<u8>),
    Other(Operation<'static>),
}

impl Spec {
    fn op(&self) -> Operation<'_> {
        match self {
            Spec::Format(d) => Operation::FormatError { data: d },
            Spec::Can(id, ide, rtr, d) => Operation::CanTransmit(CanTransmit {
                id: *id,
                ide: *ide,
                rtr: *rtr,
                data: d,
            }),
            Spec::Fd(id, ide, brs, esi, d) => Operation::CanFdTransmit(CanFdTransmit {
                id: *id,
                ide: *ide,
                brs: *brs,
                esi: *esi,
                data: d,
            }),
            Spec::Xl(id, ide, sec, sdt, vcid, af, d) => Operation::CanXlTransmit(CanXlTransmit {
                id: *id,
                ide: *ide,
                sec: *sec,
                sdt: *sdt,
                vcid: *vcid,
                af: *af,
                data: d,
            }),
            Spec::Other(op) => *op,
        }
    }
}

fn arb_fixed_op() -> impl Strategy<Value = Operation<'static>> {
    let id = 0..=0x1FFF_FFFFu32;
    prop_oneof![
        id.clone().prop_map(|id| Operation::Confirm { id }),
        id.clone().prop_map(|id| Operation::ArbitrationLost { id }),
        (
            id,
            proptest::sample::select(ErrorCode::ALL),
            proptest::sample::select(ErrorFlag::ALL),
            arb_bool()
        )
            .prop_map(
                |(id, error_code, error_flag, is_sender)| Operation::BusError {
                    id,
                    error_code,
                    error_flag,
                    is_sender
                }
            ),
        any::<u32>()
            .prop_map(|b| Operation::Configuration(Configuration::CanBaudRate { bit_per_s: b })),
        any::<u32>()
            .prop_map(|b| Operation::Configuration(Configuration::CanFdBaudRate { bit_per_s: b })),
        any::<u32>()
            .prop_map(|b| Operation::Configuration(Configuration::CanXlBaudRate { bit_per_s: b })),
        proptest::sample::select(ArbitrationLostBehavior::ALL)
            .prop_map(|b| Operation::Configuration(Configuration::ArbitrationLostBehavior(b))),
        proptest::sample::select(StatusKind::ALL).prop_map(Operation::Status),
        Just(Operation::Wakeup),
    ]
}

fn arb_spec() -> impl Strategy<Value = Spec> {
    let fd_data = proptest::sample::select(lsbus::CAN_FD_DATA_LENGTHS.to_vec())
        .prop_flat_map(|n| proptest::collection::vec(any::<u8>(), n));
    prop_oneof![
        proptest::collection::vec(any::<u8>(), 0..64).prop_map(Spec::Format),
        (
            arb_id_ide(),
            arb_bool(),
            proptest::collection::vec(any::<u8>(), 0..=8)
        )
            .prop_map(|((id, ide), rtr, d)| Spec::Can(id, ide, rtr, d)),
        (arb_id_ide(), arb_bool(), arb_bool(), fd_data)
            .prop_map(|((id, ide), brs, esi, d)| Spec::Fd(id, ide, brs, esi, d)),
        (
            arb_id_ide(),
            arb_bool(),
            any::<u8>(),
            any::<u8>(),
            any::<u32>(),
            proptest::collection::vec(any::<u8>(), 1..=2048)
        )
            .prop_map(|((id, ide), sec, sdt, vcid, af, d)| Spec::Xl(
                id, ide, sec, sdt, vcid, af, d
            )),
        arb_fixed_op().prop_map(Spec::Other),
    ]
}

/// Bytes that look like operations: a header with a plausible OP code and
/// length, then random bytes; or plain random bytes.
fn arb_value() -> impl Strategy<Value = Vec<u8>> {
    let chunk = prop_oneof![
        (
            prop_oneof![0..0x50u32, any::<u32>()],
            0..40u32,
            proptest::collection::vec(any::<u8>(), 0..40)
        )
            .prop_map(|(code, len, body)| {
                let mut v = code.to_le_bytes().to_vec();
                v.extend_from_slice(&len.to_le_bytes());
                v.extend_from_slice(&body);
                v
            }),
        proptest::collection::vec(any::<u8>(), 0..24),
        // a valid operation with one byte replaced (or none, if `at` is past it)
        (arb_spec(), any::<usize>(), 0..0x60usize, any::<u8>()).prop_map(|(spec, at, past, b)| {
            let mut v = enc(&spec.op());
            let i = at % (v.len() + past);
            if let Some(x) = v.get_mut(i) {
                *x = b;
            }
            v
        }),
    ];
    proptest::collection::vec(chunk, 0..6).prop_map(|c| c.concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn decoding_random_bytes_never_panics(value in arb_value()) {
        let mut d = lsbus::decode(&value);
        let mut steps = 0;
        loop {
            let at = d.offset();
            let Some(item) = d.next() else { break };
            steps += 1;
            prop_assert!(steps <= value.len() / 8 + 1, "the decoder must advance");
            match item {
                // what decodes re-encodes to exactly its bytes
                Ok(op) => {
                    let mut out = Vec::new();
                    lsbus::encode(&op, &mut out).expect("a decoded op is valid");
                    prop_assert_eq!(&out[..], &value[at..d.offset()]);
                }
                Err(e) => {
                    prop_assert_eq!(e.offset(), at);
                    let r = e.op_range(&value);
                    prop_assert!(r.start <= r.end && r.end <= value.len());
                    let _ = e.to_string();
                }
            }
        }
    }

    #[test]
    fn encode_then_decode_is_identity(specs in proptest::collection::vec(arb_spec(), 0..8)) {
        let ops: Vec<Operation<'_>> = specs.iter().map(Spec::op).collect();
        let mut value = Vec::new();
        let n = lsbus::encode_all(&ops, &mut value).expect("valid ops encode");
        prop_assert_eq!(n, ops.iter().map(Operation::encoded_len).sum::<usize>());
        prop_assert_eq!(lsbus::decode_all(&value), Ok(ops));
    }

    #[test]
    fn can_frames_round_trip(id in 0..=0x7FFu32, data in proptest::collection::vec(any::<u8>(), 0..=8)) {
        let f = CanFrame::new(id, &data).expect("frame");
        let op = Operation::CanTransmit(CanTransmit::from_frame(&f).expect("data frame"));
        let bytes = enc(&op);
        let Ok(Operation::CanTransmit(t)) = dec_one(&bytes) else {
            return Err(TestCaseError::fail("not a CAN Transmit"));
        };
        prop_assert_eq!(t.to_frame(), Ok(f));
    }

    #[test]
    fn cross_check_random_transmits(spec in arb_spec()) {
        cross::check(&spec.op());
    }
}

// ---- cross-check against the fmi-ls-bus crate (rust-fmi 0.3) -------------

mod cross {
    //! `fmi-ls-bus` 0.3.0 encodes by copying the `#pragma pack(1)` C structs
    //! of the LS-BUS 1.0.0 headers (bundled in fmi-sys 0.6.0, identical to
    //! tag v1.0.0). Where it differs from the standard, the standard wins:
    //!
    //! * its `CAN_MIME_TYPE` says `version="1.0.0-beta.1"`;
    //! * Configuration ARBITRATION_LOST_BEHAVIOR: it writes
    //!   `sizeof(fmi3LsBusCanOperationConfiguration)` = 13 bytes (the union
    //!   of the 4-byte baud rate and the 1-byte behaviour, padded), where the
    //!   standard says `Length = 9 + 1` = 10 (as does the standard's own
    //!   `FMI3_LS_BUS_CAN_CREATE_OP_CONFIGURATION_ARBITRATION_LOST_BEHAVIOR`);
    //! * Configuration CAN_FD_BAUDRATE / CAN_XL_BAUDRATE: it cannot encode
    //!   them (`todo!()`) and rejects them on decode;
    //! * Format Error: not implemented.
    //!
    //! Seen in its source, not exercised here (a test would only pin its
    //! bugs): its reader indexes `buffer[pos..pos + Length]` and so panics on
    //! a Length past the end of the value, and on an unknown OP code it
    //! returns an error without advancing, so a reader loop cannot go on.
    //! It accepts any non-zero boolean byte; ours rejects all but 0x00/0x01.
    use super::*;
    use fmi_ls_bus::can::{
        LsBusCanArbitrationLostBehavior as TheirAlb, LsBusCanErrorCode as TheirCode,
        LsBusCanErrorFlag as TheirFlag, LsBusCanOp, LsBusCanStatusKind as TheirStatus,
    };
    use fmi_ls_bus::{FmiLsBus, FmiLsBusError};
    use std::borrow::Cow;

    fn their_code(c: ErrorCode) -> TheirCode {
        match c {
            ErrorCode::BitError => TheirCode::BitError,
            ErrorCode::BitStuffingError => TheirCode::BitStuffingError,
            ErrorCode::FormError => TheirCode::FormError,
            ErrorCode::CrcError => TheirCode::CrcError,
            ErrorCode::AckError => TheirCode::AckError,
            ErrorCode::BrokenErrorFrame => TheirCode::BrokenErrorFrame,
        }
    }

    fn their_flag(f: ErrorFlag) -> TheirFlag {
        match f {
            ErrorFlag::Primary => TheirFlag::Primary,
            ErrorFlag::Secondary => TheirFlag::Secondary,
        }
    }

    fn their_status(s: StatusKind) -> TheirStatus {
        match s {
            StatusKind::ErrorActive => TheirStatus::ErrorActive,
            StatusKind::ErrorPassive => TheirStatus::ErrorPassive,
            StatusKind::BusOff => TheirStatus::BusOff,
        }
    }

    /// Their form of our op, where they implement it and agree on the bytes.
    pub fn theirs<'a>(op: &Operation<'a>) -> Option<LsBusCanOp<'a>> {
        Some(match *op {
            Operation::CanTransmit(t) => LsBusCanOp::Transmit {
                id: t.id,
                ide: u8::from(t.ide),
                rtr: u8::from(t.rtr),
                data: Cow::Borrowed(t.data),
            },
            Operation::CanFdTransmit(t) => LsBusCanOp::FdTransmit {
                id: t.id,
                ide: u8::from(t.ide),
                brs: u8::from(t.brs),
                esi: u8::from(t.esi),
                data: Cow::Borrowed(t.data),
            },
            Operation::CanXlTransmit(t) => LsBusCanOp::XlTransmit {
                id: t.id,
                ide: u8::from(t.ide),
                sec: u8::from(t.sec),
                sdt: t.sdt,
                vcid: t.vcid,
                af: t.af,
                data: Cow::Borrowed(t.data),
            },
            Operation::Confirm { id } => LsBusCanOp::Confirm(id),
            Operation::ArbitrationLost { id } => LsBusCanOp::ArbitrationLost { id },
            Operation::BusError {
                id,
                error_code,
                error_flag,
                is_sender,
            } => LsBusCanOp::BusError {
                id,
                error_code: their_code(error_code),
                error_flags: their_flag(error_flag),
                is_sender,
            },
            Operation::Configuration(Configuration::CanBaudRate { bit_per_s }) => {
                LsBusCanOp::ConfigBaudrate(bit_per_s)
            }
            Operation::Status(s) => LsBusCanOp::Status(their_status(s)),
            Operation::Wakeup => LsBusCanOp::Wakeup,
            // not implemented by them, or (arbitration lost behaviour) encoded
            // differently: see the module doc and `divergences`
            Operation::FormatError { .. }
            | Operation::Configuration(
                Configuration::CanFdBaudRate { .. }
                | Configuration::CanXlBaudRate { .. }
                | Configuration::ArbitrationLostBehavior(_),
            ) => return None,
        })
    }

    pub fn their_encode(op: LsBusCanOp<'_>) -> Vec<u8> {
        let mut bus = FmiLsBus::new();
        let mut buf = vec![0u8; 4096];
        bus.write_operation(op, &mut buf).expect("their encode");
        buf.truncate(bus.write_pos);
        buf
    }

    pub fn their_decode(value: &[u8]) -> Result<Option<LsBusCanOp<'_>>, FmiLsBusError> {
        let mut bus = FmiLsBus::new();
        bus.read_next_operation(value)
    }

    /// Their op decoded back into ours, field by field.
    fn ours_of(op: &LsBusCanOp<'_>) -> Operation<'static> {
        // only the fixed-size ops (transmits are compared on bytes and fields)
        match op {
            LsBusCanOp::Confirm(id) => Operation::Confirm { id: *id },
            LsBusCanOp::ArbitrationLost { id } => Operation::ArbitrationLost { id: *id },
            LsBusCanOp::ConfigBaudrate(b) => {
                Operation::Configuration(Configuration::CanBaudRate { bit_per_s: *b })
            }
            LsBusCanOp::Status(s) => Operation::Status(match s {
                TheirStatus::ErrorActive => StatusKind::ErrorActive,
                TheirStatus::ErrorPassive => StatusKind::ErrorPassive,
                TheirStatus::BusOff => StatusKind::BusOff,
            }),
            LsBusCanOp::Wakeup => Operation::Wakeup,
            LsBusCanOp::BusError {
                id,
                error_code,
                error_flags,
                is_sender,
            } => Operation::BusError {
                id: *id,
                error_code: ErrorCode::from_u8(match error_code {
                    TheirCode::BitError => 1,
                    TheirCode::BitStuffingError => 2,
                    TheirCode::FormError => 3,
                    TheirCode::CrcError => 4,
                    TheirCode::AckError => 5,
                    TheirCode::BrokenErrorFrame => 6,
                })
                .expect("code"),
                error_flag: match error_flags {
                    TheirFlag::Primary => ErrorFlag::Primary,
                    TheirFlag::Secondary => ErrorFlag::Secondary,
                },
                is_sender: *is_sender,
            },
            other => panic!("not a fixed-size op: {other:?}"),
        }
    }

    /// Encode with theirs and ours, compare bytes; decode each side's bytes
    /// with the other side and compare fields.
    pub fn check(op: &Operation<'_>) {
        let Some(their_op) = theirs(op) else { return };
        let ours = enc(op);
        let their_bytes = their_encode(their_op);
        assert_eq!(their_bytes, ours, "bytes of {op}");
        // theirs -> ours
        assert_eq!(
            dec_one(&their_bytes).as_ref(),
            Ok(op),
            "ours decoding theirs"
        );
        // ours -> theirs
        let back = their_decode(&ours).expect("their decode").expect("one op");
        match (op, &back) {
            (Operation::CanTransmit(t), LsBusCanOp::Transmit { id, ide, rtr, data }) => {
                assert_eq!(
                    (*id, *ide, *rtr, &data[..]),
                    (t.id, u8::from(t.ide), u8::from(t.rtr), t.data)
                );
            }
            (
                Operation::CanFdTransmit(t),
                LsBusCanOp::FdTransmit {
                    id,
                    ide,
                    brs,
                    esi,
                    data,
                },
            ) => {
                assert_eq!(
                    (*id, *ide, *brs, *esi, &data[..]),
                    (
                        t.id,
                        u8::from(t.ide),
                        u8::from(t.brs),
                        u8::from(t.esi),
                        t.data
                    )
                );
            }
            (
                Operation::CanXlTransmit(t),
                LsBusCanOp::XlTransmit {
                    id,
                    ide,
                    sec,
                    sdt,
                    vcid,
                    af,
                    data,
                },
            ) => {
                assert_eq!(
                    (*id, *ide, *sec, *sdt, *vcid, *af, &data[..]),
                    (
                        t.id,
                        u8::from(t.ide),
                        u8::from(t.sec),
                        t.sdt,
                        t.vcid,
                        t.af,
                        t.data
                    )
                );
            }
            (
                Operation::CanTransmit(_)
                | Operation::CanFdTransmit(_)
                | Operation::CanXlTransmit(_),
                other,
            ) => {
                panic!("{op} came back as {other:?}")
            }
            (_, other) => assert_eq!(&ours_of(other), op, "theirs decoding ours"),
        }
    }

    #[test]
    fn every_common_golden_op_agrees() {
        let mut compared = 0;
        for (name, op, bytes) in golden() {
            if let Some(t) = theirs(&op) {
                assert_eq!(their_encode(t), bytes, "their bytes of {name}");
                check(&op);
                compared += 1;
            }
        }
        // 2 CAN, FD, XL, Confirm, Arbitration Lost, Bus Error, CAN_BAUDRATE,
        // Status, Wakeup
        assert_eq!(compared, 10);
        // every enumeration value of the common ops
        for c in ErrorCode::ALL {
            for f in ErrorFlag::ALL {
                for s in [false, true] {
                    check(&Operation::BusError {
                        id: 0x1FFF_FFFF,
                        error_code: *c,
                        error_flag: *f,
                        is_sender: s,
                    });
                }
            }
        }
        for s in StatusKind::ALL {
            check(&Operation::Status(*s));
        }
        // several ops in one value, read with their reader
        let ops = [
            Operation::Confirm { id: 1 },
            Operation::Wakeup,
            Operation::Status(StatusKind::ErrorPassive),
        ];
        let mut value = Vec::new();
        lsbus::encode_all(&ops, &mut value).expect("valid");
        let mut bus = FmiLsBus::new();
        let mut n = 0;
        while let Some(op) = bus
            .read_next_operation::<LsBusCanOp<'_>>(&value)
            .expect("theirs")
        {
            assert_eq!(ours_of(&op), ops[n]);
            n += 1;
        }
        assert_eq!(n, 3);
        assert_eq!(bus.read_pos, value.len());
    }

    #[test]
    fn divergences_from_the_standard() {
        // MIME type: theirs is the beta one
        assert_eq!(
            fmi_ls_bus::can::CAN_MIME_TYPE,
            r#"application/org.fmi-standard.fmi-ls-bus.can; version="1.0.0-beta.1""#
        );
        assert_ne!(fmi_ls_bus::can::CAN_MIME_TYPE, lsbus::MIME_TYPE);

        // ARBITRATION_LOST_BEHAVIOR: 13 bytes from them, 10 per the standard
        let theirs = their_encode(LsBusCanOp::ConfigArbitrationLost(
            TheirAlb::DiscardAndNotify,
        ));
        assert_eq!(theirs.len(), 13);
        assert_eq!(&theirs[..10], &hex("40000000 | 0D000000 | 04 | 02")[..]);
        let ours = enc(&Operation::Configuration(
            Configuration::ArbitrationLostBehavior(ArbitrationLostBehavior::DiscardAndNotify),
        ));
        assert_eq!(ours, hex("40000000 | 0A000000 | 04 | 02"));
        // ours rejects their 13 bytes, they reject our 10 (too short for their struct)
        assert!(matches!(
            dec_one(&theirs),
            Err(DecodeError::LengthMismatch {
                length: 13,
                expected: 10,
                ..
            })
        ));
        assert!(matches!(
            their_decode(&ours),
            Err(FmiLsBusError::InvalidOperation(0x40))
        ));

        // CAN_FD_BAUDRATE: they reject the standard's bytes on decode
        let fd_baud = enc(&Operation::Configuration(Configuration::CanFdBaudRate {
            bit_per_s: 2_000_000,
        }));
        assert!(matches!(
            their_decode(&fd_baud),
            Err(FmiLsBusError::InvalidOperation(0x02))
        ));
    }
}
