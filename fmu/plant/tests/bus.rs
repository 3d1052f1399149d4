//! The plant's CAN bus terminal (`coupling = bus`) through the C ABI: the report
//! of t = 0 after fmi3ExitInitializationMode, SET_TORQUE frames driving the
//! plant exactly as `tau` does, the report at each sample instant with
//! eventHandlingNeeded, servo off, SET_PERIOD(0), bad input, the FMU state, the
//! refused parameters, and the inert terminal of `coupling = arrays`.

mod common;

use HandObjectPlant::bus::{self, counter};
use HandObjectPlant::{M, N, coupling, vr};
use allegro_can::lsbus::{self, CanTransmit, Operation};
use allegro_can::protocol::{Message, Periods};
use allegro_can::{CanFrame, Codec, Finger};
use common::raw::Raw;
use fmi_layer::abi::*;

const T_S: f64 = 0.003;
/// The paper map: duty_per_nm 1200, scale.torque 100, fmu_joints.
const DUTY_PER_NM: f64 = 1200.0;
const TORQUE_SCALE: f64 = 100.0;
const FMU_JOINTS: [usize; M] = [0, 1, 2, 4, 5, 6, 12, 13, 14];

trait Bus {
    fn set_rx(&self, value: &[u8]) -> fmi3Status;
    fn tx(&self) -> Option<Vec<u8>>;
    fn clock(&self, vr: u32) -> bool;
    fn step(&self, t: f64, h: f64) -> (fmi3Status, bool);
    fn counters(&self) -> Vec<u64>;
}

impl Bus for Raw {
    /// Rx_Clock and Rx_Data (in Event Mode).
    fn set_rx(&self, value: &[u8]) -> fmi3Status {
        let s = self.set_clock(vr::CAN_RX_CLOCK, true);
        if s != fmi3OK {
            return s;
        }
        let (size, p) = (value.len(), value.as_ptr());
        // SAFETY: live instance, one value of `size` bytes.
        unsafe { HandObjectPlant::fmi3SetBinary(self.inst, &vr::CAN_RX_DATA, 1, &size, &p, 1) }
    }

    /// Tx_Data if Tx_Clock is active.
    fn tx(&self) -> Option<Vec<u8>> {
        if !self.clock(vr::CAN_TX_CLOCK) {
            return None;
        }
        let (mut size, mut p): (usize, fmi3Binary) = (0, std::ptr::null());
        // SAFETY: live instance, one value; the bytes are valid until the next call.
        let s = unsafe {
            HandObjectPlant::fmi3GetBinary(self.inst, &vr::CAN_TX_DATA, 1, &mut size, &mut p, 1)
        };
        assert_eq!(s, fmi3OK, "{:?}", self.messages());
        // SAFETY: the FMU's buffer of `size` bytes.
        Some(unsafe { std::slice::from_raw_parts(p, size) }.to_vec())
    }

    fn clock(&self, vr: u32) -> bool {
        let mut on = false;
        // SAFETY: live instance, one value.
        let s = unsafe { HandObjectPlant::fmi3GetClock(self.inst, &vr, 1, &mut on) };
        assert_eq!(s, fmi3OK, "{:?}", self.messages());
        on
    }

    /// fmi3DoStep and its eventHandlingNeeded.
    fn step(&self, t: f64, h: f64) -> (fmi3Status, bool) {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: live instance, valid out-pointers.
        let s = unsafe {
            HandObjectPlant::fmi3DoStep(
                self.inst, t, h, true, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        (s, ev)
    }

    fn counters(&self) -> Vec<u64> {
        let mut v = vec![0u64; bus::N_COUNTERS];
        // SAFETY: live instance, valid buffer.
        let s = unsafe {
            HandObjectPlant::fmi3GetUInt64(self.inst, &vr::BUS_COUNTERS, 1, v.as_mut_ptr(), v.len())
        };
        assert_eq!(s, fmi3OK, "{:?}", self.messages());
        v
    }
}

/// A plant in `coupling` after fmi3ExitInitializationMode (Event Mode at t = 0).
fn plant(coupling: i64) -> Raw {
    let r = Raw::new(true);
    assert_eq!(r.set_i64(vr::COUPLING, coupling), fmi3OK);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    r
}

fn ops(frames: &[CanFrame]) -> Vec<u8> {
    let mut v = Vec::new();
    for f in frames {
        let t = CanTransmit::from_frame(f).expect("frame");
        lsbus::encode(&Operation::CanTransmit(t), &mut v).expect("op");
    }
    v
}

fn msgs(m: &[Message]) -> Vec<u8> {
    let c = Codec::default();
    ops(&m.iter().map(|m| c.encode(m)).collect::<Vec<_>>())
}

fn set_torque(duty: &[[i16; 4]; 4]) -> Vec<Message> {
    Finger::ALL
        .map(|finger| Message::SetTorque {
            finger,
            duty: duty[finger.index()],
        })
        .to_vec()
}

/// The hand's messages in a Tx value.
fn decoded(value: &[u8]) -> Vec<Message> {
    let c = Codec::default();
    lsbus::decode(value)
        .map(|op| match op.expect("op") {
            Operation::CanTransmit(t) => c.decode(&t.to_frame().expect("frame")).expect("message"),
            o => panic!("not a CAN Transmit: {o:?}"),
        })
        .collect()
}

/// The report of the plant's outputs now: tactile seq, positions as the emulator
/// encodes them.
fn check_report(r: &Raw, value: &[u8], seq: u8) {
    let m = decoded(value);
    assert_eq!(m.len(), 8, "{m:?}");
    let q = r.f64s(vr::Q, M);
    let p = r.f64s(vr::P_FC, 3 * N);
    let valid = r.bools(vr::CONTACT_VALID, N);
    let contacts = [0usize, 1, 3];
    for (f, msg) in m[..4].iter().enumerate() {
        let Message::Tactile(t) = msg else {
            panic!("{msg:?}")
        };
        assert_eq!((t.finger.index(), t.seq), (f, seq));
        match contacts.iter().position(|&c| c == f) {
            Some(i) => {
                assert_eq!(t.valid, valid[i]);
                for a in 0..3 {
                    assert_eq!(t.p_fc[a], bus::tactile_counts(p[3 * i + a], 10.0));
                }
            }
            None => assert!(!t.valid && t.p_fc == [0; 3], "{t:?}"),
        }
    }
    for (f, msg) in m[4..].iter().enumerate() {
        let Message::Position { finger, counts } = msg else {
            panic!("{msg:?}")
        };
        assert_eq!(finger.index(), f);
        for (k, &c) in counts.iter().enumerate() {
            let j = 4 * f + k;
            if let Some(i) = FMU_JOINTS.iter().position(|&h| h == j) {
                assert_eq!(c, bus::position_counts(q[i]), "joint {j}");
            }
        }
    }
}

/// One sample of the contract's master loop on the plant alone: in Event Mode
/// at t_k, read Tx (if it ticked), give it `rx` (if any), update, step.
/// Returns the Tx value and the step's eventHandlingNeeded.
fn sample(r: &Raw, k: usize, rx: Option<&[u8]>) -> (Option<Vec<u8>>, bool) {
    let tx = r.tx();
    if let Some(v) = rx {
        assert_eq!(r.set_rx(v), fmi3OK, "{:?}", r.messages());
    }
    assert_eq!(r.update(), fmi3OK, "{:?}", r.messages());
    assert!(
        !r.clock(vr::CAN_TX_CLOCK),
        "Tx ticks again after the update"
    );
    assert_eq!(r.enter_step(), fmi3OK);
    let (s, ev) = r.step(k as f64 * T_S, T_S);
    assert_eq!(s, fmi3OK, "{:?}", r.messages());
    assert_eq!(r.enter_event(), fmi3OK);
    (tx, ev)
}

/// An arrays plant stepped with `tau` (Event Mode at t = 0 → Step Mode).
fn arrays_run(tau: &[f64], steps: usize) -> Vec<f64> {
    let r = plant(coupling::ARRAYS);
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.set_f64(vr::TAU, tau), fmi3OK);
    for k in 0..steps {
        let (s, ev) = r.step(k as f64 * T_S, T_S);
        assert_eq!(s, fmi3OK, "{:?}", r.messages());
        assert!(!ev, "arrays: Tx never ticks");
    }
    r.f64s(vr::Q, M)
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

const DUTY: [[i16; 4]; 4] = [[3, -2, 1, 0], [-1, 2, -3, 0], [0, 0, 0, 0], [2, 1, -1, 0]];
const STEPS: usize = 30;

fn tau_of(duty: &[[i16; 4]; 4]) -> Vec<f64> {
    FMU_JOINTS
        .iter()
        .map(|&j| (f64::from(duty[j / 4][j % 4]) / DUTY_PER_NM) * TORQUE_SCALE)
        .collect()
}

#[test]
fn reports_at_t0_and_at_every_sample_instant() {
    let r = plant(coupling::BUS);
    // Event Mode at t = 0: the report of the initial state
    let tx0 = r.tx().expect("Tx_Clock ticks at t = 0");
    check_report(&r, &tx0, 1);
    for k in 0..5 {
        let (tx, ev) = sample(&r, k, None);
        assert!(tx.is_some(), "sample {k}");
        assert!(ev, "eventHandlingNeeded at the end of step {k}");
        let tx = r.tx().expect("Tx ticked at the end of the step");
        check_report(&r, &tx, k as u8 + 2);
    }
    let c = r.counters();
    assert_eq!(c[counter::TX_VALUES], 6);
    assert_eq!(c[counter::TX_FRAMES], 48);
    // half steps: a report only at the end of the step that reaches k T_s
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.enter_step(), fmi3OK);
    let t = 5.0 * T_S;
    assert_eq!(r.step(t, T_S / 2.0), (fmi3OK, false));
    assert_eq!(r.step(t + T_S / 2.0, T_S / 2.0), (fmi3OK, true));
}

#[test]
fn set_torque_drives_the_plant_as_tau_does() {
    let r = plant(coupling::BUS);
    let mut rx = vec![Message::ServoOn];
    rx.extend(set_torque(&DUTY));
    // the controller's answer at t = 0 (and the same torques every sample after)
    for k in 0..STEPS {
        let v = if k == 0 {
            msgs(&rx)
        } else {
            msgs(&set_torque(&DUTY))
        };
        sample(&r, k, Some(&v));
    }
    let q_bus = r.f64s(vr::Q, M);
    let c = r.counters();
    assert_eq!(c[counter::SET_TORQUE], 4 * STEPS as u64);
    assert_eq!(c[counter::RX_VALUES], STEPS as u64);
    let tau = tau_of(&DUTY);
    assert!(tau.iter().any(|t| *t != 0.0));
    let q_arrays = arrays_run(&tau, STEPS);
    assert_eq!(bits(&q_bus), bits(&q_arrays), "{q_bus:?}\n{q_arrays:?}");
    // and differs from zero torque
    assert_ne!(bits(&q_bus), bits(&arrays_run(&[0.0; M], STEPS)));
}

#[test]
fn tau_is_ignored_in_bus_coupling() {
    let r = plant(coupling::BUS);
    assert_eq!(r.set_f64(vr::TAU, &[5.0; M]), fmi3OK);
    for k in 0..STEPS {
        sample(&r, k, None);
    }
    // the servo is off: zero torques whatever tau says
    assert_eq!(bits(&r.f64s(vr::Q, M)), bits(&arrays_run(&[0.0; M], STEPS)));
}

#[test]
fn servo_off_gives_zero_torques() {
    // SET_TORQUE without SERVO_ON, then SERVO_ON + SERVO_OFF (which zeroes the duty)
    let r = plant(coupling::BUS);
    for k in 0..STEPS {
        let mut m = set_torque(&DUTY);
        if k == 10 {
            m = vec![Message::ServoOn, Message::ServoOff];
        }
        if k > 10 {
            m = vec![Message::ServoOn];
        }
        sample(&r, k, Some(&msgs(&m)));
    }
    assert_eq!(bits(&r.f64s(vr::Q, M)), bits(&arrays_run(&[0.0; M], STEPS)));
}

#[test]
fn set_period_zero_stops_the_reports() {
    let r = plant(coupling::BUS);
    let (tx, ev) = sample(&r, 0, Some(&msgs(&[Message::SetPeriod(Periods::OFF)])));
    assert!(tx.is_some());
    assert!(!ev, "no report after SET_PERIOD(0)");
    for k in 1..4 {
        let (tx, ev) = sample(&r, k, None);
        assert!(tx.is_none() && !ev, "sample {k}");
    }
    // SET_PERIOD(3 ms) resumes them
    let (_, ev) = sample(
        &r,
        4,
        Some(&msgs(&[Message::SetPeriod(Periods::position_only(3))])),
    );
    assert!(ev);
    // another period than T_s: a warning, the reports stay at T_s
    let (tx, ev) = sample(
        &r,
        5,
        Some(&msgs(&[Message::SetPeriod(Periods::position_only(10))])),
    );
    assert!(tx.is_some() && ev);
    assert!(
        r.messages()
            .iter()
            .any(|(s, m)| *s == fmi3Warning && m.contains("every 10 ms")),
        "{:?}",
        r.messages()
    );
    // t = 0, the ends of steps 4 and 5
    assert_eq!(r.counters()[counter::TX_VALUES], 3);
}

#[test]
fn bad_input_is_counted_logged_and_never_applied() {
    let r = plant(coupling::BUS);
    let mut value = Vec::new();
    // unknown op code, a CAN Transmit with an inconsistent data length
    value.extend_from_slice(&[0x77, 0, 0, 0, 12, 0, 0, 0, 1, 2, 3, 4]);
    value.extend_from_slice(&[0x10, 0, 0, 0, 17, 0, 0, 0, 0x80, 1, 0, 0, 0, 0, 5, 0, 0]);
    value.extend_from_slice(&ops(&[
        CanFrame::new(0x1A0, &[0; 6]).expect("CONFIG"),
        CanFrame::new(0x181, &[0x7F; 8]).expect("SET_TORQUE of device 1"),
        CanFrame::new(0x180, &[0x7F; 5]).expect("truncated SET_TORQUE"),
        CanFrame::new(0x100, &[1]).expect("SERVO_ON with data"),
    ]));
    // a flood: 10 000 SET_TORQUE frames of another device id
    let flood: Vec<CanFrame> = (0..10_000)
        .map(|_| CanFrame::new(0x182, &[0x7F; 8]).expect("f"))
        .collect();
    value.extend_from_slice(&ops(&flood));
    // and a truncated header at the end
    value.extend_from_slice(&[0x10, 0, 0, 0, 30]);
    sample(&r, 0, Some(&value));
    for k in 1..STEPS {
        sample(&r, k, Some(&value[..value.len() / 3]));
    }
    let c = r.counters();
    // every value holds the CONFIG frame (the shorter ones end in a cut operation)
    assert_eq!(c[counter::CONFIG_FRAMES], STEPS as u64);
    assert_eq!(
        c[counter::FORMAT_ERRORS],
        3 + 3 * (STEPS as u64 - 1),
        "{c:?}"
    );
    assert!(c[counter::FOREIGN_FRAMES] >= 10_001, "{c:?}");
    assert!(c[counter::BAD_FRAMES] >= 2, "{c:?}");
    assert!(c[counter::FORMAT_ERRORS] >= 3, "{c:?}");
    assert_eq!(c[counter::SET_TORQUE] + c[counter::COMMANDS], 0, "{c:?}");
    // logged, boundedly: at most 9 lines per value
    let warnings = r
        .messages()
        .iter()
        .filter(|(s, m)| *s == fmi3Warning && m.contains("CAN.Rx_Data"))
        .count();
    assert!(
        (1..=(bus::LOG_LINES_PER_VALUE + 1) * STEPS).contains(&warnings),
        "{warnings}"
    );
    assert!(
        r.messages().iter().any(|(_, m)| m.contains("CONFIG")),
        "{:?}",
        &r.messages()[..5]
    );
    // no torque reached the plant
    assert_eq!(bits(&r.f64s(vr::Q, M)), bits(&arrays_run(&[0.0; M], STEPS)));
}

#[test]
fn fmu_state_round_trip_in_bus_coupling() {
    let r = plant(coupling::BUS);
    let mut rx = vec![Message::ServoOn];
    rx.extend(set_torque(&DUTY));
    sample(&r, 0, Some(&msgs(&rx)));
    for k in 1..10 {
        sample(&r, k, None);
    }
    // in Event Mode at t_10, Tx active: save
    let saved = r.serialized_state();
    let run = |r: &Raw| {
        let mut out = Vec::new();
        for k in 10..20 {
            let d = [[k as i16 % 3, 0, 0, 0], [0; 4], [0; 4], [0; 4]];
            let (tx, _) = sample(r, k, Some(&msgs(&set_torque(&d))));
            out.push(tx.expect("report"));
        }
        out.push(r.tx().expect("report"));
        (out, bits(&r.f64s(vr::Q, M)), r.counters())
    };
    let a = run(&r);
    // a fresh instance (arrays by its parameters) takes the whole state, the
    // coupling included
    let r2 = Raw::new(true);
    let (s, st) = r2.deserialize(&saved);
    assert_eq!(s, fmi3OK, "{:?}", r2.messages());
    assert_eq!(r2.set_state(st), fmi3OK, "{:?}", r2.messages());
    r2.free_state(st);
    let b = run(&r2);
    assert_eq!(a, b);
    // and the first instance again, from the saved state
    let (s, st) = r.deserialize(&saved);
    assert_eq!(s, fmi3OK);
    assert_eq!(r.set_state(st), fmi3OK, "{:?}", r.messages());
    r.free_state(st);
    assert_eq!(run(&r), a);
    println!(
        "serialized bus-coupled plant FMU state: {} bytes",
        saved.len()
    );
}

#[test]
fn refused_bus_parameters_name_themselves() {
    type Setter<'a> = &'a dyn Fn(&Raw) -> fmi3Status;
    let cases: [(Setter<'_>, &str); 3] = [
        (
            &|r: &Raw| r.set_bool(vr::CAN_BUS_NOTIFICATION, &[true]),
            "CAN.BusNotifications",
        ),
        (
            &|r: &Raw| r.set_string(vr::BUS_JOINT_MAP, "fmu_joints = [0, 1]"),
            "bus_joint_map",
        ),
        (
            &|r: &Raw| {
                r.set_string(
                    vr::BUS_JOINT_MAP,
                    &HandObjectPlant::DEFAULT_BUS_JOINT_MAP
                        .replace("fmu_contacts = [0, 1, 3]", "fmu_contacts = [0, 1]"),
                )
            },
            "bus_joint_map",
        ),
    ];
    for (set, name) in cases {
        let r = Raw::new(true);
        assert_eq!(r.set_i64(vr::COUPLING, coupling::BUS), fmi3OK);
        assert_eq!(set(&r), fmi3OK);
        assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
        assert_eq!(r.exit_init(), fmi3Error, "{name}");
        let msgs = r.messages();
        assert!(
            msgs.iter()
                .any(|(s, m)| *s == fmi3Error && m.contains(&format!("`{name}`"))),
            "{name}: {msgs:?}"
        );
    }
    // device ids out of 0..=3: refused when set
    let r = Raw::new(true);
    assert_eq!(r.set_i32(vr::BUS_DEVICE_ID, 4), fmi3Error);
    assert_eq!(r.set_i32(vr::BUS_TACTILE_ID, -1), fmi3Error);
}

#[test]
fn arrays_coupling_keeps_the_terminal_inert() {
    let r = plant(coupling::ARRAYS);
    assert!(r.tx().is_none(), "no report at t = 0");
    let v = msgs(&[Message::ServoOn]);
    for k in 0..3 {
        let (tx, ev) = sample(&r, k, Some(&v));
        assert!(tx.is_none() && !ev);
    }
    let c = r.counters();
    assert_eq!(c[counter::RX_IGNORED], 3);
    assert_eq!(c[counter::RX_VALUES] + c[counter::OPERATIONS], 0);
    let n = r
        .messages()
        .iter()
        .filter(|(_, m)| m.contains("coupling = arrays"))
        .count();
    assert_eq!(n, 1, "logged once");
    // a bus plant with other ids: its own frames only
    let r = Raw::new(true);
    assert_eq!(r.set_i64(vr::COUPLING, coupling::BUS), fmi3OK);
    assert_eq!(r.set_i32(vr::BUS_DEVICE_ID, 1), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    let ids: Vec<u32> = lsbus::decode(&r.tx().expect("t0"))
        .map(|op| match op.expect("op") {
            Operation::CanTransmit(t) => t.id,
            o => panic!("{o:?}"),
        })
        .collect();
    assert_eq!(ids[4..], [0x081, 0x085, 0x089, 0x08D]);
}
