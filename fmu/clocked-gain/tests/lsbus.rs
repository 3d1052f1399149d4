//! The fixture's FMI-LS-BUS CAN terminal: its rendered terminalsAndIcons.xml
//! and manifest against the golden copies and an independent parse (the `fmi`
//! crate's fmi-schema, which resolves every member against the model
//! description), and the echo through the C ABI, with the bus operations
//! encoded and decoded by `allegro_can::lsbus` (an implementation independent
//! of the fixture's own few-line parser).
//!
//! To accept an intended change of the files:
//! `UPDATE_GOLDEN=1 cargo test -p clocked-gain-fmu --test lsbus`.

use std::ptr::null;

use allegro_can::lsbus::{self, CanTransmit, Operation};
use clocked_gain_model::vr;
use fmi_layer::abi::*;
use fmi_layer::fmi3::terminals::{LS_BUS_MANIFEST_PATH, TERMINALS_AND_ICONS_PATH};

/// The test kit's driver over the exported C ABI (only a few of its helpers
/// are used here).
#[allow(dead_code)]
mod raw {
    fmu_testkit::raw_driver!(ClockedGain);
}
use raw::Raw;

#[test]
fn bus_files_match_the_golden_copies() {
    let files = ClockedGain::fmi3_bus_files();
    let paths: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(paths, [TERMINALS_AND_ICONS_PATH, LS_BUS_MANIFEST_PATH]);
    fmu_testkit::assert_fmi3_files_match_golden("ClockedGain", &files);
}

#[test]
fn the_mime_type_is_the_codecs() {
    assert_eq!(clocked_gain_model::CAN_MIME_TYPE, lsbus::MIME_TYPE);
    let xml = ClockedGain::model_description_xml();
    let md = model_description::parse(&xml).expect("strict parse");
    let mimes: Vec<(String, Option<String>)> = md
        .model_variables
        .variables
        .iter()
        .filter_map(|v| match v {
            model_description::ModelVariable::Binary(b) if b.name.starts_with("CAN.") => {
                Some((b.name.clone(), b.mime_type.clone()))
            }
            _ => None,
        })
        .collect();
    let want = Some(lsbus::MIME_TYPE.to_string());
    assert_eq!(
        mimes,
        [
            ("CAN.Rx_Data".to_string(), want.clone()),
            ("CAN.Tx_Data".to_string(), want)
        ]
    );
}

#[test]
fn the_terminals_file_parses_with_the_fmi_crate_and_resolves_every_member() {
    use fmi::fmi3::schema::{Fmi3ModelDescription, Fmi3TerminalsAndIcons, resolve_terminals};
    let files = ClockedGain::fmi3_bus_files();
    let t: Fmi3TerminalsAndIcons =
        fmi::schema::deserialize(&files[0].1).expect("fmi-schema parses terminalsAndIcons.xml");
    let md: Fmi3ModelDescription =
        fmi::schema::deserialize(&ClockedGain::model_description_xml()).expect("fmi-schema parse");
    let resolved = resolve_terminals(&t, &md).expect("every member is a variable");
    assert_eq!(t.fmi_version, "3.0");
    assert_eq!(resolved.terminals.len(), 1);
    let can = &resolved.terminals[0];
    assert_eq!(can.terminal.name, "CAN");
    assert_eq!(
        can.terminal.terminal_kind.as_deref(),
        Some("org.fmi-ls-bus.network-terminal")
    );
    assert_eq!(can.terminal.matching_rule, "org.fmi-ls-bus.transceiver");
    let members: Vec<(Option<&str>, &str, &str)> = can
        .members
        .iter()
        .map(|m| {
            (
                m.member.member_name.as_deref(),
                m.member.variable_name.as_str(),
                m.member.variable_kind.as_str(),
            )
        })
        .collect();
    assert_eq!(
        members,
        [
            (Some("Rx_Clock"), "CAN.Rx_Clock", "signal"),
            (Some("Rx_Data"), "CAN.Rx_Data", "signal"),
            (Some("Tx_Clock"), "CAN.Tx_Clock", "signal"),
            (Some("Tx_Data"), "CAN.Tx_Data", "signal"),
        ]
    );
    assert_eq!(can.terminals.len(), 1);
    let config = &can.terminals[0];
    assert_eq!(config.terminal.name, "Configuration");
    assert_eq!(config.terminal.matching_rule, "bus");
    assert_eq!(
        config.terminal.terminal_kind.as_deref(),
        Some("org.fmi-ls-bus.network-terminal.configuration")
    );
    assert_eq!(config.members.len(), 1);
    assert_eq!(
        config.members[0].member.variable_name,
        "CAN.BusNotification"
    );
    // FMI-LS-BUS 1.0.0, CAN "Bus Notification Parameter": memberName = "BusNotifications"
    assert_eq!(
        config.members[0].member.member_name.as_deref(),
        Some("BusNotifications")
    );
    let manifest = &files[1].1;
    for attr in [
        "xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\"",
        "fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-bus\"",
        "fmi-ls:fmi-ls-version=\"1.0.0\"",
        "isBusSimulationFMU=\"false\"",
    ] {
        assert!(manifest.contains(attr), "{attr} in {manifest}");
    }
}

fn set_binary(r: &Raw, vr: u32, value: &[u8]) -> fmi3Status {
    let size = value.len();
    let ptr = value.as_ptr();
    // SAFETY: live instance; one reference, one value of `size` bytes.
    unsafe { ClockedGain::fmi3SetBinary(r.inst, &vr, 1, &size, &ptr, 1) }
}

fn get_binary(r: &Raw, vr: u32) -> (fmi3Status, Vec<u8>) {
    let mut size = 0usize;
    let mut ptr: *const u8 = null();
    // SAFETY: live instance; one reference, one out slot.
    let s = unsafe { ClockedGain::fmi3GetBinary(r.inst, &vr, 1, &mut size, &mut ptr, 1) };
    if s != fmi3OK || ptr.is_null() {
        return (s, Vec::new());
    }
    // SAFETY: the FMU's buffer of `size` bytes, valid until the next call.
    (s, unsafe { std::slice::from_raw_parts(ptr, size) }.to_vec())
}

fn get_clock(r: &Raw, vr: u32) -> bool {
    let mut on = false;
    // SAFETY: live instance; one reference, one out slot.
    let s = unsafe { ClockedGain::fmi3GetClock(r.inst, &vr, 1, &mut on) };
    assert_eq!(s, fmi3OK, "fmi3GetClock({vr}): {:?}", r.messages());
    on
}

/// An instance in Event Mode at t = 0 (after fmi3ExitInitializationMode).
fn in_event_mode() -> Raw {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    r
}

/// One bus instant: Rx_Clock ticked with `rx`; the echo if Tx_Clock ticked.
fn exchange(r: &Raw, rx: &[u8]) -> Option<Vec<u8>> {
    assert_eq!(r.set_clock(vr::CAN_RX_CLOCK, true), fmi3OK);
    assert_eq!(
        set_binary(r, vr::CAN_RX_DATA, rx),
        fmi3OK,
        "{:?}",
        r.messages()
    );
    let tx = get_clock(r, vr::CAN_TX_CLOCK).then(|| {
        let (s, tx) = get_binary(r, vr::CAN_TX_DATA);
        assert_eq!(s, fmi3OK, "{:?}", r.messages());
        tx
    });
    assert_eq!(r.update(), fmi3OK, "{:?}", r.messages());
    assert!(!get_clock(r, vr::CAN_TX_CLOCK), "Tx_Clock deactivated");
    tx
}

fn transmit(id: u32, ide: bool, rtr: bool, data: &[u8]) -> Operation<'_> {
    Operation::CanTransmit(CanTransmit { id, ide, rtr, data })
}

#[test]
fn every_can_transmit_comes_back_at_once_with_the_identifier_plus_one() {
    let r = in_event_mode();
    let data = [1u8, 2, 3, 4, 5, 6, 7, 8];
    let rx = [
        transmit(0x100, false, false, &data[..3]),
        Operation::Confirm { id: 0x42 },
        transmit(0x7FF, false, true, &[]),
        transmit(0x1FFF_FFFE, true, false, &data),
        transmit(0x1FFF_FFFF, true, false, &data[..1]),
        Operation::Wakeup,
    ];
    let mut value = Vec::new();
    lsbus::encode_all(&rx, &mut value).expect("encode");
    let tx = exchange(&r, &value).expect("Tx_Clock ticks in the same Event Mode");
    let got = lsbus::decode_all(&tx).expect("the echo decodes");
    assert_eq!(
        got,
        [
            transmit(0x101, false, false, &data[..3]),
            // identifiers wrap within their 11 or 29 bits
            transmit(0, false, true, &[]),
            transmit(0x1FFF_FFFF, true, false, &data),
            transmit(0, true, false, &data[..1]),
        ]
    );
    // the next instant, after a step: the same again
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.do_step(0.0, 0.01), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.enter_event(), fmi3OK);
    let mut one = Vec::new();
    lsbus::encode(&transmit(0x10, false, false, &[9]), &mut one).expect("encode");
    let tx = exchange(&r, &one).expect("echo");
    assert_eq!(
        lsbus::decode_all(&tx).expect("decodes"),
        [transmit(0x11, false, false, &[9])]
    );
}

#[test]
fn nothing_to_echo_no_tick_and_malformed_operations_are_skipped_with_a_warning() {
    let r = in_event_mode();
    // an empty value and one without CAN Transmit: Tx_Clock does not tick
    assert_eq!(exchange(&r, &[]), None);
    let mut value = Vec::new();
    lsbus::encode_all(
        &[Operation::Confirm { id: 1 }, Operation::Wakeup],
        &mut value,
    )
    .expect("encode");
    assert_eq!(exchange(&r, &value), None);
    assert!(
        r.messages().iter().all(|(s, _)| *s == fmi3OK),
        "{:?}",
        r.messages()
    );
    // a CAN Transmit whose Data Length disagrees with its Length, then a good
    // one, then a truncated header
    let mut bad = Vec::new();
    lsbus::encode(&transmit(0x20, false, false, &[1, 2]), &mut bad).expect("encode");
    bad[14] = 3; // Data Length 3, Length 18
    lsbus::encode(&transmit(0x30, false, false, &[7]), &mut bad).expect("encode");
    bad.extend_from_slice(&[0x10, 0, 0]);
    let tx = exchange(&r, &bad).expect("the good one comes back");
    assert_eq!(
        lsbus::decode_all(&tx).expect("decodes"),
        [transmit(0x31, false, false, &[7])]
    );
    let warnings: Vec<String> = r
        .messages()
        .into_iter()
        .filter(|(s, _)| *s == fmi3Warning)
        .map(|(_, m)| m)
        .collect();
    assert!(
        warnings
            .iter()
            .any(|m| m.contains("CAN.Rx_Data: 2 malformed bus operation(s) skipped (1 echoed")),
        "{warnings:?}"
    );
    // the instance goes on
    let mut one = Vec::new();
    lsbus::encode(&transmit(0x1, false, false, &[]), &mut one).expect("encode");
    assert!(exchange(&r, &one).is_some());
}

#[test]
fn rx_data_cannot_be_set_without_its_clock_and_tx_data_not_read_without_its_tick() {
    let r = in_event_mode();
    assert_ne!(set_binary(&r, vr::CAN_RX_DATA, &[]), fmi3OK);
    let r = in_event_mode();
    assert_ne!(get_binary(&r, vr::CAN_TX_DATA).0, fmi3OK);
}

#[test]
fn bus_notification_true_is_refused_at_exit_initialization_mode() {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.set_bool(vr::CAN_BUS_NOTIFICATION, &[true]), fmi3OK);
    assert_eq!(r.exit_init(), fmi3Error);
    let msgs = r.messages();
    assert!(
        msgs.iter()
            .any(|(s, m)| *s == fmi3Error
                && m.contains("CAN.BusNotification = true is not supported")),
        "{msgs:?}"
    );
}

#[test]
fn the_echo_parser_agrees_with_the_codec_on_every_id_width_and_length() {
    let data = [0xA5u8; 8];
    for ide in [false, true] {
        let max = if ide { lsbus::MAX_EXTENDED_ID } else { 0x7FF };
        for id in [0, 1, max / 2, max - 1, max] {
            for len in 0..=8 {
                for rtr in [false, true] {
                    let op = transmit(id, ide, rtr, &data[..len]);
                    let mut rx = Vec::new();
                    lsbus::encode(&op, &mut rx).expect("encode");
                    let mut tx = Vec::new();
                    let n = clocked_gain_model::echo_can_transmits(&rx, &mut tx);
                    assert_eq!((n.echoed, n.ignored, n.malformed), (1, 0, 0));
                    let want = transmit(if id == max { 0 } else { id + 1 }, ide, rtr, &data[..len]);
                    assert_eq!(lsbus::decode_all(&tx).expect("decodes"), [want]);
                }
            }
        }
    }
    // an 11-bit frame with an identifier beyond 11 bits is malformed, as the codec says
    let mut rx = Vec::new();
    lsbus::encode(&transmit(0x800, true, false, &[]), &mut rx).expect("encode");
    rx[12] = 0; // Ide cleared: 0x800 does not fit 11 bits
    assert!(lsbus::decode_all(&rx).is_err());
    let mut tx = Vec::new();
    let n = clocked_gain_model::echo_can_transmits(&rx, &mut tx);
    assert_eq!((n.echoed, n.malformed, tx.len()), (0, 1, 0));
}
