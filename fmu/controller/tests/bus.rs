//! The CAN bus terminal (`coupling = bus`, FMI-LS-BUS 1.0) through the C ABI:
//! the same torques as the arrays interface on the same (bus-quantised)
//! inputs, the startup and SET_TORQUE frames, the watchdog's safe stop at the
//! end of a step, faults, malformed operations, floods, the FMU state.

mod common;

use allegro_can::frame::CanFrame;
use allegro_can::joint_map::JointMap;
use allegro_can::lsbus::{self, CanTransmit, Operation, StatusKind};
use allegro_can::protocol::{Codec, Finger, Message, Periods, TactileSample, tactile};
use allegro_can::scaling::{counts_to_rad, rad_to_counts};
use allegro_can::session::is_safe_stop_sequence;
use blind_grasp_controller_model::bus::{COUPLING_BUS, DEFAULT_JOINT_MAP};
use blind_grasp_controller_model::vr;
use common::raw::Raw;
use fmu_testkit::fmi_layer::abi::{fmi3Error, fmi3OK};

const TS: f64 = 0.003;

/// The hand's frames of one instant, as the plant FMU's bus node (and the
/// emulator) quantise them: 4 TACTILE (p_fc / length scale, 10 µm) then 4
/// POSITION (counts), from the controller's m joints and n contacts.
struct HandFrames {
    map: JointMap,
    codec: Codec,
    seq: u8,
}

impl HandFrames {
    fn new() -> Self {
        HandFrames {
            map: JointMap::from_toml(DEFAULT_JOINT_MAP).expect("map"),
            codec: Codec::default(),
            seq: 0,
        }
    }

    /// The 16 bus angles' counts of the controller's q.
    fn counts(&self, q: &[f64]) -> [[i16; 4]; 4] {
        let mut q16 = [0.0; 16];
        for l in &self.map.locked {
            q16[l.joint] = l.angle_rad;
        }
        for (k, &j) in self.map.fmu_joints.iter().enumerate() {
            q16[j] = q[k];
        }
        let mut c = [[0i16; 4]; 4];
        for j in 0..16 {
            c[j / 4][j % 4] = rad_to_counts(q16[j]);
        }
        c
    }

    fn frames(&mut self, q: &[f64], p: &[f64], valid: &[bool]) -> Vec<CanFrame> {
        let mut out = Vec::new();
        for finger in 0..4 {
            let (pm, v) = match self.map.fmu_contacts.iter().position(|&f| f == finger) {
                Some(i) => (
                    [0, 1, 2].map(|a| p[3 * i + a] / self.map.length_scale),
                    valid[i],
                ),
                None => ([0.0; 3], false),
            };
            let f = Finger::from_index(finger).expect("finger");
            let s = TactileSample::from_metres(f, pm, v, self.seq).expect("tactile");
            out.push(self.codec.encode(&Message::Tactile(s)));
        }
        self.seq = self.seq.wrapping_add(1);
        let c = self.counts(q);
        for (finger, counts) in c.into_iter().enumerate() {
            let f = Finger::from_index(finger).expect("finger");
            out.push(self.codec.encode(&Message::Position { finger: f, counts }));
        }
        out
    }

    /// What the controller sees of (q, p, valid) after the bus: q from the
    /// counts, p_fc from the 10 µm tactile values times the length scale.
    fn seen(&self, q: &[f64], p: &[f64], valid: &[bool]) -> (Vec<f64>, Vec<f64>, Vec<bool>) {
        let c = self.counts(q);
        let qs = self
            .map
            .fmu_joints
            .iter()
            .map(|&j| counts_to_rad(c[j / 4][j % 4]))
            .collect();
        let mut ps = Vec::new();
        for (i, _) in self.map.fmu_contacts.iter().enumerate() {
            for a in 0..3 {
                let lsb = (p[3 * i + a] / self.map.length_scale / tactile::LSB_M).round();
                ps.push(lsb * tactile::LSB_M * self.map.length_scale);
            }
        }
        (qs, ps, valid.to_vec())
    }
}

fn ops(frames: &[CanFrame]) -> Vec<u8> {
    let mut v = Vec::new();
    for f in frames {
        let t = CanTransmit::from_frame(f).expect("frame");
        lsbus::encode(&Operation::CanTransmit(t), &mut v).expect("encode");
    }
    v
}

fn frames_of(value: &[u8]) -> Vec<CanFrame> {
    lsbus::decode_all(value)
        .expect("decode")
        .into_iter()
        .map(|op| match op {
            Operation::CanTransmit(t) => t.to_frame().expect("frame"),
            other => panic!("unexpected operation {other:?}"),
        })
        .collect()
}

fn bus_controller() -> Raw {
    let r = Raw::new(true);
    assert_eq!(r.set_i64(vr::COUPLING, COUPLING_BUS), fmi3OK);
    assert_eq!(r.set_bool(vr::HOLD_INITIAL_POSE, &[true]), fmi3OK);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    r
}

/// One Rx value in Event Mode: returns CAN.Tx_Data if CAN.Tx_Clock ticked.
fn deliver(r: &Raw, value: &[u8]) -> Option<Vec<u8>> {
    assert_eq!(r.set_clock(vr::RX_CLOCK, true), fmi3OK);
    assert_eq!(
        r.set_binary(vr::RX_DATA, value),
        fmi3OK,
        "{:?}",
        r.messages()
    );
    let (s, on) = r.get_clock(vr::TX_CLOCK);
    assert_eq!(s, fmi3OK, "{:?}", r.messages());
    let tx = on.then(|| {
        let (s, v) = r.get_binary(vr::TX_DATA);
        assert_eq!(s, fmi3OK);
        v
    });
    assert_eq!(r.update(), fmi3OK, "{:?}", r.messages());
    tx
}

fn step(r: &Raw, t: f64) -> bool {
    assert_eq!(r.enter_step(), fmi3OK);
    let (s, ev) = r.do_step_event(t, TS);
    assert_eq!(s, fmi3OK, "{:?}", r.messages());
    assert_eq!(r.enter_event(), fmi3OK);
    ev
}

fn arrays_tick(
    r: &Raw,
    q: &[f64],
    ng: &[f64],
    p: &[f64],
    valid: &[bool],
    contacts: bool,
) -> Vec<f64> {
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    if contacts {
        assert_eq!(r.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
        assert_eq!(r.set_f64(vr::P_FC, p), fmi3OK);
        assert_eq!(r.set_bool(vr::CONTACT_VALID, valid), fmi3OK);
    }
    assert_eq!(r.set_f64(vr::Q, q), fmi3OK);
    assert_eq!(r.set_f64(vr::N_G, ng), fmi3OK);
    let tau = r.f64s(vr::TAU, 9);
    assert_eq!(r.update(), fmi3OK);
    tau
}

fn set_torque_duties(frames: &[CanFrame]) -> Vec<[i16; 4]> {
    let codec = Codec::default();
    frames
        .iter()
        .filter_map(|f| match codec.decode(f) {
            Ok(Message::SetTorque { duty, .. }) => Some(duty),
            _ => None,
        })
        .collect()
}

#[test]
fn bus_ticks_give_the_arrays_torques_on_the_same_inputs() {
    let (q, _ng, p, valid) = common::initial_sensors();
    let ng = [0.0, 0.0, -1.0];
    let bus = bus_controller();
    let arrays = Raw::new(true);
    assert_eq!(arrays.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(arrays.exit_init(), fmi3OK);
    let mut hand = HandFrames::new();
    let (_, ps, vs) = hand.seen(&q, &p, &valid);
    for k in 0..5 {
        let t = k as f64 * TS;
        // a slightly moving hand
        let qk: Vec<f64> = q.iter().map(|x| x + 1e-3 * k as f64).collect();
        let (qs_k, _, _) = hand.seen(&qk, &p, &valid);
        let tx = deliver(&bus, &ops(&hand.frames(&qk, &p, &valid))).expect("an answer");
        let tau = arrays_tick(&arrays, &qs_k, &ng, &ps, &vs, true);
        assert_eq!(bus.f64s(vr::TAU_HOLD, 9), tau, "tick {k}: tau_hold differs");
        let frames = frames_of(&tx);
        let codec = Codec::default();
        if k == 0 {
            assert_eq!(
                codec.decode(&frames[0]).expect("msg"),
                Message::SetPeriod(Periods::position_only(3))
            );
            assert_eq!(codec.decode(&frames[1]).expect("msg"), Message::ServoOn);
            assert_eq!(frames.len(), 6);
        } else {
            assert_eq!(frames.len(), 4);
        }
        // the duty the HIL runner computes from the same torques
        let map = JointMap::from_toml(DEFAULT_JOINT_MAP).expect("map");
        let mut tau16 = [0.0; 16];
        let mut q16 = [0.0; 16];
        for (k2, &j) in map.fmu_joints.iter().enumerate() {
            q16[j] = qs_k[k2];
        }
        for l in &map.locked {
            q16[l.joint] = counts_to_rad(rad_to_counts(l.angle_rad));
        }
        map.hand_torques(&tau, &q16, &[0.0; 16], &mut tau16);
        let want = map.torque.to_duty(&tau16).expect("duty");
        let got = set_torque_duties(&frames);
        assert_eq!(got, want.duty.to_vec(), "tick {k}");
        let bd = bus.i32s(vr::BUS_DUTY, 16);
        let flat: Vec<i32> = want.duty.iter().flatten().map(|&d| i32::from(d)).collect();
        assert_eq!(bd, flat);
        assert_eq!(bus.i32(vr::BUS_STATE), 2);
        assert!(!step(&bus, t), "no event without a fault");
        assert!(!step(&arrays, t));
    }
    let c = bus.u64s(vr::BUS_COUNTERS, 14);
    assert_eq!(c[6], 5, "cycles: {c:?}");
    assert_eq!(c[10], 6 + 4 * 4, "tx frames: {c:?}");
}

#[test]
fn the_watchdog_sends_the_safe_stop_at_the_end_of_a_step_and_then_nothing() {
    let (q, _, p, valid) = common::initial_sensors();
    let r = bus_controller();
    let mut hand = HandFrames::new();
    assert!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))).is_some());
    let mut t = 0.0;
    let mut tripped_at = None;
    for k in 0..10 {
        if step(&r, t) {
            tripped_at = Some(k);
            break;
        }
        t += TS;
        // no frames: nothing ticks
        assert_eq!(r.update(), fmi3OK);
    }
    // 5 periods after the last complete set: the step that ends past 5 T_s
    assert_eq!(tripped_at, Some(5), "{:?}", r.messages());
    let (s, on) = r.get_clock(vr::TX_CLOCK);
    assert_eq!((s, on), (fmi3OK, true));
    let (_, tx) = r.get_binary(vr::TX_DATA);
    assert!(is_safe_stop_sequence(&Codec::default(), &frames_of(&tx)));
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.i32(vr::BUS_STATE), 3);
    assert_eq!(r.i32(vr::BUS_STOP_REASON), 1);
    assert!(
        r.messages()
            .iter()
            .any(|(_, m)| m.contains("safe stop sent") && m.contains("watchdog")),
        "{:?}",
        r.messages()
    );
    // frames after the stop: counted, never answered
    assert_eq!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))), None);
    assert_eq!(r.u64s(vr::BUS_COUNTERS, 14)[8], 1);
    assert!(!step(&r, t + TS), "the stop is sent once");
}

#[test]
fn config_error_frames_and_bus_off_stop_with_the_safe_stop() {
    let (q, _, p, valid) = common::initial_sensors();
    let cases: Vec<(Vec<u8>, i32)> = vec![
        (
            ops(&[CanFrame::new(0x68 << 2, &[1, 2, 3, 4]).expect("config")]),
            4,
        ),
        (
            {
                let mut v = Vec::new();
                lsbus::encode(&Operation::Status(StatusKind::BusOff), &mut v).expect("enc");
                v
            },
            2,
        ),
    ];
    // (LS-BUS carries no CAN error frames: errors come as Bus Error and Status
    // operations; Bus Error is counted, bus-off and error-passive stop)
    for (i, (value, code)) in cases.into_iter().enumerate() {
        let r = bus_controller();
        let mut hand = HandFrames::new();
        assert!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))).is_some());
        let tx = deliver(&r, &value).expect("the safe stop");
        assert!(
            is_safe_stop_sequence(&Codec::default(), &frames_of(&tx)),
            "case {i}"
        );
        assert_eq!(r.i32(vr::BUS_STOP_REASON), code, "case {i}");
        assert_eq!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))), None);
    }
}

#[test]
fn malformed_operations_foreign_ids_and_floods_never_make_a_torque() {
    let (q, _, p, valid) = common::initial_sensors();
    let r = bus_controller();
    let mut hand = HandFrames::new();
    let good = ops(&hand.frames(&q, &p, &valid));
    // truncated, unknown op code, wrong length, garbage: no answer
    let mut unknown = vec![0x99, 0, 0, 0, 8, 0, 0, 0];
    unknown.extend_from_slice(&good);
    let mut wrong_len = good.clone();
    wrong_len[4] = 200; // the first operation claims more than the value has
    let bad_values: Vec<Vec<u8>> = vec![
        good[..good.len() - 3].to_vec(),
        unknown,
        wrong_len,
        vec![0xff; 7],
        vec![],
    ];
    for (i, v) in bad_values.iter().enumerate() {
        // a value cut short loses its last position frame: no set completes,
        // so any answer would be a torque no tick asked for
        if let Some(tx) = deliver(&r, v) {
            panic!("case {i} answered with {} frames", frames_of(&tx).len());
        }
    }
    let c = r.u64s(vr::BUS_COUNTERS, 14);
    assert!(c[3] >= 3, "format errors counted: {c:?}");
    assert!(
        r.messages().iter().any(|(_, m)| m.contains("CAN.Rx_Data")),
        "a log line: {:?}",
        r.messages()
    );
    // frames for another hand (device id 1): foreign, no answer
    let other = Codec {
        device: allegro_can::protocol::DeviceId::new(1).expect("id"),
        tactile_device: allegro_can::protocol::DeviceId::new(1).expect("id"),
    };
    let mut h1 = HandFrames::new();
    h1.codec = other;
    assert_eq!(deliver(&r, &ops(&h1.frames(&q, &p, &valid))), None);
    assert!(r.u64s(vr::BUS_COUNTERS, 14)[13] >= 8);
    // a good set is answered
    let tx = deliver(&r, &ops(&hand.frames(&q, &p, &valid))).expect("answer");
    assert_eq!(set_torque_duties(&frames_of(&tx)).len(), 4);
    assert!(!step(&r, 0.0));
    // a flood: 300 complete sets in one value (57.6 kB, under the declared
    // maxSize) → faster than the period allows, safe stop; never a second answer
    let mut flood = Vec::new();
    for _ in 0..300 {
        flood.extend(hand.frames(&q, &p, &valid));
    }
    let tx = deliver(&r, &ops(&flood)).expect("the safe stop");
    let frames = frames_of(&tx);
    assert!(
        is_safe_stop_sequence(&Codec::default(), &frames),
        "{frames:?}"
    );
    assert_eq!(r.i32(vr::BUS_STOP_REASON), 6);
    let c = r.u64s(vr::BUS_COUNTERS, 14);
    assert_eq!(c[6], 1, "one answered cycle only: {c:?}");
    // a value over maxSize is refused by the layer with a clear error
    let r2 = bus_controller();
    assert_eq!(r2.set_clock(vr::RX_CLOCK, true), fmi3OK);
    assert_eq!(r2.set_binary(vr::RX_DATA, &vec![0u8; 200_000]), fmi3Error);
    assert!(
        r2.messages().iter().any(|(_, m)| m.contains("maxSize")),
        "{:?}",
        r2.messages()
    );
}

#[test]
fn the_array_clocks_are_refused_with_coupling_bus() {
    let (q, ng, _, _) = common::initial_sensors();
    let r = bus_controller();
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    assert_eq!(r.set_f64(vr::Q, &q), fmi3OK);
    assert_eq!(r.set_f64(vr::N_G, &ng), fmi3OK);
    let (s, _) = r.get_f64(vr::TAU, 9);
    assert_eq!(s, fmi3Error);
    assert!(
        r.messages()
            .iter()
            .any(|(_, m)| m.contains("coupling = bus")),
        "{:?}",
        r.messages()
    );
}

#[test]
fn bad_bus_parameters_are_refused_naming_the_parameter() {
    type Setter<'a> = &'a dyn Fn(&Raw);
    let cases: Vec<(Setter, &str)> = vec![
        (
            &|r: &Raw| {
                r.set_string(vr::BUS_JOINT_MAP, "fmu_joints = [0, 0]");
            },
            "bus_joint_map",
        ),
        (
            &|r: &Raw| {
                r.set_f64(vr::SAMPLE_PERIOD, &[0.0025]);
            },
            "sample_period",
        ),
        (
            &|r: &Raw| {
                r.set_f64(vr::BUS_GRAVITY_DIRECTION, &[0.0, 0.0, 2.0]);
            },
            "bus_gravity_direction",
        ),
        (
            &|r: &Raw| {
                r.set_bool(vr::BUS_NOTIFICATION, &[true]);
            },
            "CAN.BusNotifications",
        ),
    ];
    for (set, name) in cases {
        let r = Raw::new(true);
        assert_eq!(r.set_i64(vr::COUPLING, COUPLING_BUS), fmi3OK);
        set(&r);
        assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
        assert_eq!(r.exit_init(), fmi3Error, "{name}");
        assert!(
            r.messages().iter().any(|(_, m)| m.contains(name)),
            "{name}: {:?}",
            r.messages()
        );
    }
}

#[test]
fn rx_with_coupling_arrays_is_ignored_and_counted() {
    let (q, _, p, valid) = common::initial_sensors();
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK);
    let mut hand = HandFrames::new();
    assert_eq!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))), None);
    assert_eq!(r.u64s(vr::BUS_COUNTERS, 14)[0], 1);
    assert_eq!(r.i32(vr::BUS_STATE), 0);
}

#[test]
fn the_fmu_state_carries_the_terminal() {
    let (q, _, p, valid) = common::initial_sensors();
    let r = bus_controller();
    let mut hand = HandFrames::new();
    assert!(deliver(&r, &ops(&hand.frames(&q, &p, &valid))).is_some());
    assert!(!step(&r, 0.0));
    let saved = r.serialized_state();
    let next = ops(&hand.frames(&q, &p, &valid));
    let a = deliver(&r, &next).expect("answer");
    let (s, st) = r.deserialize(&saved);
    assert_eq!(s, fmi3OK);
    assert_eq!(r.set_state(st), fmi3OK);
    r.free_state(st);
    let b = deliver(&r, &next).expect("answer");
    assert_eq!(a, b, "the same answer from the restored state");
    assert_eq!(r.u64s(vr::BUS_COUNTERS, 14)[6], 2);
}
