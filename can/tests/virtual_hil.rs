//! Deterministic HIL-style scenarios on the in-memory bus with the simulated
//! hand: handshake, cycles, watchdog, faults and the safe stop.

use std::time::Duration;

use allegro_can::frame::{CanFrame, error_class};
use allegro_can::protocol::{Codec, Message, Periods};
use allegro_can::scaling::TorqueMap;
use allegro_can::session::{
    Event, HandSession, SessionConfig, StopReason, Watchdog, is_safe_stop_sequence, safe_stop,
};
use allegro_can::sim::SimHand;
use allegro_can::startup::{self, HandshakeConfig, InfoCheck, StartupError};
use allegro_can::transport::Transport;
use allegro_can::transport::memory::{VirtualBus, VirtualNode};

fn ms(x: u64) -> Duration {
    Duration::from_millis(x)
}

struct Outcome {
    reason: StopReason,
    cycles: u64,
    session: HandSession,
    wd: Watchdog,
}

/// The loop a HIL runner runs, with a PD hold instead of the controller.
fn run(bus: &mut VirtualNode, max_cycles: u64, wd_periods: u32) -> Outcome {
    let codec = Codec::default();
    let hs = HandshakeConfig::default();
    let (_, started) = startup::handshake(bus, &hs).unwrap();
    let mut wd = Watchdog::new(ms(3), wd_periods, started);
    let mut session = HandSession::new(SessionConfig::default());
    let torque = TorqueMap::default();
    let reason = loop {
        if let Err(r) = wd.check(bus.now()) {
            break r;
        }
        let Some(f) = bus
            .recv_until(wd.deadline() + Duration::from_micros(1))
            .unwrap()
        else {
            continue;
        };
        match session.on_frame(&f) {
            Some(Event::Fault(r)) => break r,
            Some(Event::Cycle(c)) => {
                wd.feed(c.completed_at);
                let tau: [f64; 16] = std::array::from_fn(|j| -0.5 * c.q_rad[j] + 0.05);
                let cmd = torque.to_duty(&tau).unwrap();
                for m in cmd.messages() {
                    if bus.send(&codec.encode(&m)).is_err() {
                        wd.trip(StopReason::WriteFailure);
                    }
                }
                if let Some(r) = wd.tripped() {
                    break r;
                }
                if c.index + 1 >= max_cycles {
                    break StopReason::Requested;
                }
            }
            None => {}
        }
    };
    let report = safe_stop(bus, &codec);
    assert!(report.complete());
    Outcome {
        reason,
        cycles: session.counters().cycles,
        session,
        wd,
    }
}

fn setup(hand: SimHand) -> (VirtualBus, VirtualNode, usize) {
    let bus = VirtualBus::new(Duration::from_micros(200));
    let node = bus.node();
    let h = bus.attach(hand);
    (bus, node, h)
}

fn hand_frames(bus: &VirtualBus, h: usize) -> Vec<CanFrame> {
    bus.with_device::<SimHand, _>(h, |s| s.received_frames())
        .unwrap()
}

#[test]
fn startup_sequence_cycles_and_safe_stop() {
    let mut hand = SimHand::new(Codec::default());
    hand.gain = 0.05;
    let (bus, mut node, h) = setup(hand);
    let out = run(&mut node, 100, 5);
    assert_eq!(out.reason, StopReason::Requested);
    assert_eq!(out.cycles, 100);
    assert_eq!(out.wd.missed_cycles(), 0);
    let codec = Codec::default();
    let msgs: Vec<Message> = hand_frames(&bus, h)
        .iter()
        .map(|f| codec.decode(f).unwrap())
        .collect();
    // The v4 startup order.
    assert_eq!(msgs[0], Message::ServoOff);
    assert_eq!(msgs[1], Message::InformationRequest);
    assert_eq!(msgs[2], Message::SerialRequest);
    assert_eq!(msgs[3], Message::SetPeriod(Periods::position_only(3)));
    assert_eq!(msgs[4], Message::ServoOn);
    // 4 torque frames per cycle, then the safe stop.
    let torques = msgs
        .iter()
        .filter(|m| matches!(m, Message::SetTorque { .. }))
        .count();
    assert_eq!(torques, 100 * 4 + 4);
    assert!(is_safe_stop_sequence(&codec, &hand_frames(&bus, h)));
    let (servo, periods, duty) = bus
        .with_device::<SimHand, _>(h, |s| (s.servo_on(), s.periods(), s.duty()))
        .unwrap();
    assert!(!servo);
    assert_eq!(periods, Periods::OFF);
    assert_eq!(duty, [[0; 4]; 4]);
    // 100 cycles of 3 ms in virtual time, whatever the machine's load.
    let t = bus.now();
    assert!(t >= ms(300) && t < ms(310), "{t:?}");
}

#[test]
fn watchdog_trips_within_its_deadline_when_feedback_stops() {
    let mut hand = SimHand::new(Codec::default());
    hand.faults.stop_feedback_at = Some(ms(150));
    let (bus, mut node, h) = setup(hand);
    let out = run(&mut node, 10_000, 4);
    let StopReason::FeedbackTimeout {
        last_complete,
        noticed_at,
    } = out.reason
    else {
        panic!("{:?}", out.reason);
    };
    assert!(last_complete < ms(150));
    let silence = noticed_at - last_complete;
    assert!(
        silence > ms(12) && silence <= ms(12) + Duration::from_micros(10),
        "{silence:?}"
    );
    assert!(is_safe_stop_sequence(
        &Codec::default(),
        &hand_frames(&bus, h)
    ));
}

#[test]
fn truncated_frames_are_counted_and_ignored() {
    let mut hand = SimHand::new(Codec::default());
    hand.faults.truncate_from_cycle = Some(20);
    hand.faults.truncate_count = 2;
    let (_bus, mut node, _h) = setup(hand);
    let out = run(&mut node, 60, 5);
    assert_eq!(out.reason, StopReason::Requested);
    assert_eq!(out.session.counters().corrupt, 2);
    assert_eq!(out.session.counters().incomplete, 2);
    assert_eq!(out.wd.missed_cycles(), 2);
    // Bad frames never entered a cycle: with the clean model all cycles'
    // thumbs come from 8-byte frames.
    assert_eq!(out.cycles, 60);
}

#[test]
fn too_many_truncated_frames_trip_the_watchdog() {
    let mut hand = SimHand::new(Codec::default());
    hand.faults.truncate_from_cycle = Some(10);
    hand.faults.truncate_count = 100;
    let (_bus, mut node, _h) = setup(hand);
    let out = run(&mut node, 1000, 3);
    assert!(matches!(out.reason, StopReason::FeedbackTimeout { .. }));
    assert_eq!(out.cycles, 10);
}

#[test]
fn status_fault_and_error_frames_stop_the_loop() {
    let mut hand = SimHand::new(Codec::default());
    hand.faults.status_bits = allegro_can::protocol::Status::THROTTLING;
    let (bus, mut node, h) = setup(hand);
    // The handshake's INFORMATION check rejects a hand that reports faults.
    let err = startup::handshake(&mut node, &HandshakeConfig::default()).unwrap_err();
    assert!(matches!(err, StartupError::Rejected(_)), "{err}");
    // With the check relaxed, the STATUS frame stops the loop.
    let hs = HandshakeConfig {
        check: InfoCheck {
            status_fault_mask: 0,
            ..InfoCheck::default()
        },
        ..HandshakeConfig::default()
    };
    startup::handshake(&mut node, &hs).unwrap();
    let mut session = HandSession::new(SessionConfig::default());
    let reason = loop {
        let f = node.recv_timeout(ms(100)).unwrap().unwrap();
        if let Some(Event::Fault(r)) = session.on_frame(&f) {
            break r;
        }
    };
    assert!(matches!(reason, StopReason::StatusFault(_)));
    safe_stop(&mut node, &Codec::default());
    assert!(is_safe_stop_sequence(
        &Codec::default(),
        &hand_frames(&bus, h)
    ));

    // Bus-off error frame.
    let bus = VirtualBus::default();
    let mut node = bus.node();
    bus.inject(ms(1), CanFrame::error(error_class::BUS_OFF, [0; 8]));
    let f = node.recv_timeout(ms(10)).unwrap().unwrap();
    let mut session = HandSession::new(SessionConfig::default());
    assert!(matches!(
        session.on_frame(&f),
        Some(Event::Fault(StopReason::BusError(_)))
    ));
}

#[test]
fn silent_or_wrong_hand_is_rejected_before_servo_on() {
    let mut hand = SimHand::new(Codec::default());
    hand.faults.mute_information = true;
    let (bus, mut node, h) = setup(hand);
    let err = startup::handshake(&mut node, &HandshakeConfig::default()).unwrap_err();
    assert!(
        matches!(err, StartupError::NoReply("INFORMATION", 3)),
        "{err}"
    );
    let codec = Codec::default();
    let msgs: Vec<Message> = hand_frames(&bus, h)
        .iter()
        .map(|f| codec.decode(f).unwrap())
        .collect();
    assert!(!msgs.contains(&Message::ServoOn));
    assert_eq!(
        msgs.iter()
            .filter(|m| **m == Message::InformationRequest)
            .count(),
        3
    );
    let (bus, mut node, h) = setup(SimHand::new(Codec::default()));
    let hs = HandshakeConfig {
        check: InfoCheck {
            hand: Some(1),
            ..InfoCheck::default()
        },
        ..HandshakeConfig::default()
    };
    assert!(matches!(
        startup::handshake(&mut node, &hs),
        Err(StartupError::Rejected(_))
    ));
    assert!(!hand_frames(&bus, h).contains(&Codec::default().encode(&Message::ServoOn)));
}

#[test]
fn write_failure_stops_with_safe_stop() {
    let (bus, mut node, h) = setup(SimHand::new(Codec::default()));
    bus.fail_sends(node.index(), 0);
    // Fail the 4th torque frame of some cycle: handshake sends 5 frames.
    let idx = node.index();
    let codec = Codec::default();
    let (_, started) = startup::handshake(&mut node, &HandshakeConfig::default()).unwrap();
    let mut wd = Watchdog::new(ms(3), 5, started);
    let mut session = HandSession::new(SessionConfig::default());
    let mut sent_cycles = 0;
    let reason = loop {
        let f = node.recv_until(wd.deadline()).unwrap();
        let Some(f) = f else {
            break wd.check(node.now()).unwrap_err();
        };
        if let Some(Event::Cycle(c)) = session.on_frame(&f) {
            wd.feed(c.completed_at);
            if sent_cycles == 5 {
                bus.fail_sends(idx, 1);
            }
            let mut failed = false;
            for m in allegro_can::scaling::DutyCommand::ZERO.messages() {
                failed |= node.send(&codec.encode(&m)).is_err();
            }
            if failed {
                break StopReason::WriteFailure;
            }
            sent_cycles += 1;
        }
    };
    assert_eq!(reason, StopReason::WriteFailure);
    assert!(safe_stop(&mut node, &codec).complete());
    assert!(is_safe_stop_sequence(&codec, &hand_frames(&bus, h)));
}

/// Issue 24: a stop flag (SIGINT / SIGTERM) raised while the handshake waits for
/// a hand that never answers ended nothing until every reply timeout had run
/// out (3 attempts x --reply-timeout-ms). Now each wait checks the flag every
/// `STOP_POLL` of bus time.
#[test]
fn a_raised_stop_flag_ends_the_handshake_wait() {
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
    let mut hand = SimHand::new(Codec::default());
    hand.faults.mute_information = true;
    let (_bus, mut node, _h) = setup(hand);
    let flag = Arc::new(AtomicBool::new(true));
    let hs = HandshakeConfig {
        reply_timeout: Duration::from_secs(3600),
        stop: startup::StopFlag(Some(Arc::clone(&flag))),
        ..HandshakeConfig::default()
    };
    let t0 = node.now();
    let err = startup::identify(&mut node, &hs).unwrap_err();
    assert!(matches!(err, StartupError::Stopped("INFORMATION")), "{err}");
    assert!(
        node.now() - t0 < Duration::from_secs(1),
        "waited {:?}",
        node.now() - t0
    );
    // without the flag the same silent hand costs the full timeouts (bus time)
    let mut hand = SimHand::new(Codec::default());
    hand.faults.mute_information = true;
    let (_bus, mut node, _h) = setup(hand);
    let hs = HandshakeConfig {
        reply_timeout: Duration::from_secs(10),
        stop: startup::StopFlag(Some(Arc::new(AtomicBool::new(false)))),
        ..HandshakeConfig::default()
    };
    let t0 = node.now();
    let err = startup::identify(&mut node, &hs).unwrap_err();
    assert!(
        matches!(err, StartupError::NoReply("INFORMATION", 3)),
        "{err}"
    );
    assert!(node.now() - t0 >= Duration::from_secs(30));
}
