//! Deterministic tests of the HIL loop on allegro-can's in-memory bus with
//! virtual time and its simulated hand.
#![allow(clippy::unwrap_used)]

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use allegro_can::frame::{CanFrame, error_class};
use allegro_can::protocol::{Codec, Finger, Message, Periods, Status, TactileSample};
use allegro_can::session::is_safe_stop_sequence;
use allegro_can::sim::SimHand;
use allegro_can::transport::memory::{Device, Sender, VirtualBus, VirtualNode};

use super::*;
use crate::map::JointMap;

const PAPER_MAP: &str = include_str!("../../../examples/hil/paper_sim_joint_map.toml");

fn ms(x: u64) -> Duration {
    Duration::from_millis(x)
}

/// SimHand plus a tactile sensor that sends its 4 frames (one sequence
/// number) just before every position set.
struct TactileHand {
    hand: SimHand,
    seq: u8,
    p_fc: [i16; 3],
}

impl Device for TactileHand {
    fn on_frame(&mut self, frame: &CanFrame, now: Duration) -> Vec<CanFrame> {
        self.hand.on_frame(frame, now)
    }
    fn next_wakeup(&self) -> Option<Duration> {
        self.hand.next_wakeup()
    }
    fn on_wakeup(&mut self, now: Duration) -> Vec<CanFrame> {
        let pos = self.hand.on_wakeup(now);
        if pos.is_empty() {
            return pos;
        }
        self.seq = self.seq.wrapping_add(1);
        let mut out: Vec<CanFrame> = Finger::ALL
            .iter()
            .map(|&finger| {
                self.hand.codec.encode(&Message::Tactile(TactileSample {
                    finger,
                    p_fc: self.p_fc,
                    valid: finger != Finger::Ring,
                    seq: self.seq,
                }))
            })
            .collect();
        out.extend(pos);
        out
    }
}

type Hook = Box<dyn FnMut(u64)>;

/// A controller with scripted behaviour.
struct Mock {
    dims: HandDims,
    period: f64,
    tau: f64,
    panic_at: Option<u64>,
    nan_at: Option<u64>,
    err_at: Option<u64>,
    hook: Option<Hook>,
    ticks: u64,
    fresh: u64,
    last_p_fc: Vec<f64>,
    last_valid: Vec<bool>,
    last_n_g: [f64; 3],
    started: bool,
    stopped: bool,
}

impl Mock {
    fn new(tau: f64) -> Self {
        Self {
            dims: HandDims {
                n_joints: 9,
                n_contacts: 3,
            },
            period: 0.003,
            tau,
            panic_at: None,
            nan_at: None,
            err_at: None,
            hook: None,
            ticks: 0,
            fresh: 0,
            last_p_fc: Vec::new(),
            last_valid: Vec::new(),
            last_n_g: [0.0; 3],
            started: false,
            stopped: false,
        }
    }
}

impl SampledController for Mock {
    fn dims(&self) -> HandDims {
        self.dims
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<f64> {
        self.started = true;
        Ok(self.period)
    }
    fn tick(&mut self, k: u64, t: f64, s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        assert_eq!(k, self.ticks);
        assert!((t - k as f64 * 0.003).abs() < 1e-12);
        if let Some(h) = self.hook.as_mut() {
            h(k);
        }
        if self.panic_at == Some(k) {
            panic!("mock controller panics at tick {k}");
        }
        if self.err_at == Some(k) {
            return Err(RunnerError::Protocol {
                fmu: "mock".into(),
                what: "fmi3UpdateDiscreteStates returned Error".into(),
            });
        }
        self.ticks += 1;
        if s.contacts_fresh {
            self.fresh += 1;
        }
        self.last_p_fc = s.p_fc.clone();
        self.last_valid = s.contact_valid.clone();
        self.last_n_g = s.n_g;
        for (j, t) in tau.iter_mut().enumerate() {
            *t = self.tau * (j as f64 + 1.0);
        }
        if self.nan_at == Some(k) {
            tau[4] = f64::NAN;
        }
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        vec!["controller.x".into()]
    }
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.push(self.ticks as f64);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        self.stopped = true;
        Ok(())
    }
}

struct Rig {
    bus: VirtualBus,
    /// The runner's node, made first so it is node 0 and hears injected frames.
    node: Option<VirtualNode>,
    map: JointMap,
    opts: HilOptions,
    stop: Arc<AtomicBool>,
}

impl Rig {
    fn new() -> Self {
        Self::with_hand(|_| {})
    }

    fn with_hand(f: impl FnOnce(&mut SimHand)) -> Self {
        let bus = VirtualBus::new(Duration::from_micros(50));
        let node = Some(bus.node());
        let mut hand = SimHand::new(Codec::default());
        hand.counts = [[100, 200, 300, 400]; 4];
        f(&mut hand);
        bus.attach(TactileHand {
            hand,
            seq: 0,
            p_fc: [1000, -2000, 3000],
        });
        Self {
            bus,
            node,
            map: JointMap::from_toml(PAPER_MAP).unwrap(),
            opts: HilOptions {
                max_cycles: Some(100),
                watchdog_periods: 5,
                n_g: [0.0, 0.6, -0.8],
                record: true,
                ..HilOptions::default()
            },
            stop: Arc::new(AtomicBool::new(false)),
        }
    }

    fn run(&mut self, c: &mut dyn SampledController) -> Result<HilReport> {
        let node = self.node.take().unwrap();
        assert_eq!(node.index(), 0);
        run_hil(node, c, &self.map, &self.opts, &self.stop)
    }

    /// Messages the host (node 0) sent, in order.
    fn host_frames(&self) -> Vec<CanFrame> {
        self.bus
            .log()
            .into_iter()
            .filter(|(_, s, _)| *s == Sender::Node(0))
            .map(|(_, _, f)| f)
            .collect()
    }

    fn host_messages(&self) -> Vec<Message> {
        let c = Codec::default();
        self.host_frames()
            .iter()
            .map(|f| c.decode(f).unwrap())
            .collect()
    }

    fn torque_sets(&self) -> Vec<[[i16; 4]; 4]> {
        let mut out = Vec::new();
        let mut cur = [[0i16; 4]; 4];
        for m in self.host_messages() {
            if let Message::SetTorque { finger, duty } = m {
                cur[finger.index()] = duty;
                if finger == Finger::Thumb {
                    out.push(cur);
                }
            }
        }
        out
    }

    fn assert_safe_stop_last(&self) {
        let f = self.host_frames();
        assert!(f.len() >= 6);
        assert!(
            is_safe_stop_sequence(&Codec::default(), &f[f.len() - 6..]),
            "{:?}",
            &self.host_messages()[f.len().saturating_sub(8)..]
        );
    }
}

#[test]
fn handshake_mapping_tactile_and_safe_stop() {
    let mut rig = Rig::new();
    let mut c = Mock::new(0.1);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Completed, "{:?} {:?}", r.stop, r.detail);
    assert_eq!(r.cycles, 100);
    assert!(c.stopped && c.started);
    assert!(r.safe_stop_complete);
    assert_eq!(r.hand.unwrap().serial_string().as_deref(), Some("SAH040X1"));
    let msgs = rig.host_messages();
    assert_eq!(
        &msgs[..5],
        &[
            Message::ServoOff,
            Message::InformationRequest,
            Message::SerialRequest,
            Message::SetPeriod(Periods::position_only(3)),
            Message::ServoOn
        ]
    );
    rig.assert_safe_stop_last();
    // 100 torque sets + the safe stop's zero set
    let sets = rig.torque_sets();
    assert_eq!(sets.len(), 101);
    let first = sets[0];
    // FMU joint k (tau = 0.1 (k+1) N m on the 10x model) -> bus tau / torque_scale -> duty
    for (k, &j) in rig.map.fmu_joints.iter().enumerate() {
        let want = (0.1 * (k as f64 + 1.0) / rig.map.torque_scale * 1200.0).round() as i16;
        assert_eq!(first[j / 4][j % 4], want, "fmu joint {k} -> hand joint {j}");
    }
    // locked joints: PD towards their angle from counts (100, 200, 300, 400)
    for l in &rig.map.locked {
        let q = allegro_can::scaling::counts_to_rad([100, 200, 300, 400][l.joint % 4]);
        let want = (l.kp * (l.angle_rad - q) * 1200.0).round() as i16;
        assert_eq!(
            first[l.joint / 4][l.joint % 4],
            want,
            "locked joint {}",
            l.joint
        );
    }
    assert!(
        sets[..100].iter().all(|s| *s == first),
        "steady hand, steady torque"
    );
    assert_eq!(sets[100], [[0; 4]; 4]);
    // tactile: a fresh sample every cycle, p_fc scaled by 10, ring not mapped
    assert_eq!(c.fresh, 100);
    let want = [0.01 * 10.0, -0.02 * 10.0, 0.03 * 10.0];
    for i in 0..3 {
        for (k, w) in want.iter().enumerate() {
            assert!((c.last_p_fc[3 * i + k] - w).abs() < 1e-12);
        }
    }
    assert_eq!(c.last_valid, vec![true, true, true]);
    assert_eq!(c.last_n_g, [0.0, 0.6, -0.8]);
    assert_eq!(r.missed_cycles, 0);
    assert_eq!(r.latency.n, 100);
    let rec = r.recording.unwrap();
    assert_eq!(rec.n_rows(), 100);
    assert_eq!(rec.column("controller.x").unwrap()[99], 100.0);
}

#[test]
fn feedback_stop_trips_within_the_deadline() {
    let mut rig = Rig::with_hand(|h| h.faults.stop_feedback_at = Some(ms(300)));
    rig.opts.max_cycles = None;
    let mut c = Mock::new(0.01);
    let r = rig.run(&mut c).unwrap();
    assert!(
        matches!(r.stop, HilStop::Hand(StopReason::FeedbackTimeout { .. })),
        "{:?} {:?}",
        r.stop,
        r.detail
    );
    let timeout = ms(15);
    assert_eq!(r.watchdog_timeout, timeout);
    let after = r.tripped_after.unwrap();
    assert!(after >= timeout && after <= timeout + ms(1), "{after:?}");
    assert!((95..=100).contains(&r.cycles), "{}", r.cycles);
    rig.assert_safe_stop_last();
    assert!(r.safe_stop_complete);
}

#[test]
fn truncated_frames_are_counted_and_ignored() {
    let mut rig = Rig::with_hand(|h| {
        h.faults.truncate_from_cycle = Some(20);
        // 3 sets lost in a row: below the 5-period watchdog
        h.faults.truncate_count = 3;
    });
    rig.opts.max_cycles = Some(80);
    let mut c = Mock::new(0.01);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Completed, "{:?} {:?}", r.stop, r.detail);
    assert_eq!(r.session.corrupt, 3);
    assert_eq!(r.cycles, 80);
    assert_eq!(r.missed_cycles, 3);
    let sets = rig.torque_sets();
    assert!(sets[..80].iter().all(|s| *s == sets[0]), "no torque jump");
}

#[test]
fn garbage_angles_are_gated_without_a_torque_jump() {
    let mut rig = Rig::new();
    rig.opts.max_cycles = Some(100);
    // a well-formed POSITION frame of the index finger with wild counts
    for (k, at) in [101u64, 151, 202].iter().enumerate() {
        let f = Codec::default().encode(&Message::Position {
            finger: Finger::Index,
            counts: [20_000 - 9000 * k as i16, -15_000, 7_000, 30_000],
        });
        rig.bus.inject(ms(*at), f);
    }
    let mut c = HoldController::new(
        HandDims {
            n_joints: 9,
            n_contacts: 3,
        },
        0.003,
        5.0,
        0.0,
    );
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Completed, "{:?} {:?}", r.stop, r.detail);
    assert!(r.session.implausible >= 3, "{:?}", r.session);
    let sets = rig.torque_sets();
    for s in &sets[..100] {
        for &j in &rig.map.fmu_joints {
            assert_eq!(s[j / 4][j % 4], 0, "hold of a still hand stays at zero");
        }
    }
    assert_eq!(c.contacts_seen, 100);
}

#[test]
fn status_fault_and_error_frame_stop_with_safe_stop() {
    for (frame, kind) in [
        (
            Codec::default().encode(&Message::Status(Status(Status::SERVO_ON | 0x08))),
            "status_fault",
        ),
        (CanFrame::error(error_class::BUS_OFF, [0; 8]), "bus_error"),
    ] {
        let mut rig = Rig::new();
        rig.opts.max_cycles = None;
        rig.bus.inject(ms(200), frame);
        let mut c = Mock::new(0.01);
        let r = rig.run(&mut c).unwrap();
        assert_eq!(r.stop.kind(), kind, "{:?} {:?}", r.stop, r.detail);
        assert!((60..=67).contains(&r.cycles), "{}", r.cycles);
        rig.assert_safe_stop_last();
    }
}

#[test]
fn controller_failures_stop_before_a_bad_torque_is_sent() {
    // non-finite tau
    let mut rig = Rig::new();
    let mut c = Mock::new(0.01);
    c.nan_at = Some(30);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Hand(StopReason::ControllerFailure));
    assert!(
        r.detail.as_deref().unwrap().contains("tau[4]"),
        "{:?} {:?}",
        r.stop,
        r.detail
    );
    assert_eq!(r.cycles, 30);
    assert_eq!(rig.torque_sets().len(), 31);
    rig.assert_safe_stop_last();
    // an fmi3 error status
    let mut rig = Rig::new();
    let mut c = Mock::new(0.01);
    c.err_at = Some(10);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop.kind(), "controller_failure");
    assert!(r.detail.as_deref().unwrap().contains("returned Error"));
    assert_eq!(r.cycles, 10);
    rig.assert_safe_stop_last();
}

#[test]
fn panic_in_the_loop_still_sends_the_safe_stop() {
    let mut rig = Rig::new();
    let mut c = Mock::new(0.01);
    c.panic_at = Some(25);
    let r = rig.run(&mut c).unwrap();
    match &r.stop {
        HilStop::Panic(m) => assert!(m.contains("tick 25"), "{m}"),
        s => panic!("{s:?}"),
    }
    assert_eq!(r.cycles, 25);
    assert!(r.safe_stop_complete);
    rig.assert_safe_stop_last();
}

#[test]
fn write_failure_stops_and_safe_stop_is_retried() {
    let mut rig = Rig::new();
    let bus = rig.bus.clone();
    let mut c = Mock::new(0.01);
    // node 0 is the runner's; the first torque frame of tick 40 fails
    c.hook = Some(Box::new(move |k| {
        if k == 40 {
            bus.fail_sends(0, 1);
        }
    }));
    let r = rig.run(&mut c).unwrap();
    assert_eq!(
        r.stop,
        HilStop::Hand(StopReason::WriteFailure),
        "{:?} {:?}",
        r.stop,
        r.detail
    );
    assert!(r.safe_stop_complete);
    rig.assert_safe_stop_last();
}

#[test]
fn stop_flag_is_a_clean_stop_with_safe_stop() {
    let mut rig = Rig::new();
    let flag = Arc::clone(&rig.stop);
    let mut c = Mock::new(0.01);
    c.hook = Some(Box::new(move |k| {
        if k == 40 {
            flag.store(true, Ordering::SeqCst);
        }
    }));
    rig.opts.max_cycles = None;
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Signal);
    assert!(r.stop.is_clean());
    assert_eq!(r.cycles, 41);
    rig.assert_safe_stop_last();
}

/// Issue 24: a SIGINT/SIGTERM that arrived before the handshake was reported as
/// "handshake failed" (exit status 2, the usage-error status); it is a signal stop.
#[test]
fn stop_flag_before_the_handshake_is_a_signal_stop() {
    let mut rig = Rig::new();
    rig.stop.store(true, Ordering::SeqCst);
    let mut c = Mock::new(0.01);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop, HilStop::Signal, "{:?}", r.detail);
    assert_eq!(r.cycles, 0);
    assert!(!rig.host_messages().contains(&Message::ServoOn));
    assert!(r.safe_stop_complete);
    assert!(c.stopped);
}

#[test]
fn configuration_errors_send_nothing() {
    // the controller has 12 joints, the file maps 9
    let mut rig = Rig::new();
    let mut c = Mock::new(0.01);
    c.dims = HandDims {
        n_joints: 12,
        n_contacts: 4,
    };
    let e = rig.run(&mut c).unwrap_err();
    assert!(e.to_string().contains("m = 12"), "{e}");
    assert!(rig.bus.log().is_empty());
    assert!(!c.started);
    // the controller's sample period is not the hand's
    let mut rig = Rig::new();
    let mut c = Mock::new(0.01);
    c.period = 0.004;
    let e = rig.run(&mut c).unwrap_err();
    assert!(e.to_string().contains("sample period"), "{e}");
    assert!(rig.bus.log().is_empty());
    assert!(c.stopped);
}

#[test]
fn silent_hand_is_refused_before_servo_on() {
    // no device on the bus: nobody answers INFORMATION
    let bus = VirtualBus::new(Duration::from_micros(50));
    let mut rig = Rig {
        node: Some(bus.node()),
        bus,
        ..Rig::new()
    };
    let mut c = Mock::new(0.01);
    let r = rig.run(&mut c).unwrap();
    assert_eq!(r.stop.kind(), "handshake", "{:?} {:?}", r.stop, r.detail);
    let msgs = rig.host_messages();
    assert!(!msgs.contains(&Message::ServoOn));
    assert!(
        !msgs
            .iter()
            .any(|m| matches!(m, Message::SetPeriod(p) if p.position_ms > 0))
    );
    assert_eq!(r.safe_stop_sent, 6);
    rig.assert_safe_stop_last();
}

#[test]
fn no_tactile_sample_no_torque() {
    let bus = VirtualBus::new(Duration::from_micros(50));
    bus.attach(SimHand::new(Codec::default()));
    let map = JointMap::from_toml(PAPER_MAP).unwrap();
    let opts = HilOptions {
        max_cycles: Some(50),
        ..HilOptions::default()
    };
    let mut c = Mock::new(0.01);
    let r = run_hil(
        bus.node(),
        &mut c,
        &map,
        &opts,
        &Arc::new(AtomicBool::new(false)),
    )
    .unwrap();
    assert_eq!(r.stop.kind(), "feedback_timeout");
    assert_eq!(r.cycles, 0);
    assert!(r.session.waiting_tactile >= 4);
    let c = Codec::default();
    let nonzero = bus.log().iter().any(|(_, s, f)| {
        *s == Sender::Node(0)
            && matches!(c.decode(f), Ok(Message::SetTorque { duty, .. }) if duty != [[0; 4]; 4][0])
    });
    assert!(!nonzero);
}

#[test]
fn guard_sends_safe_stop_on_drop() {
    let bus = VirtualBus::new(Duration::from_micros(50));
    {
        let _g = SafeStopGuard::new(bus.node(), Codec::default());
    }
    let frames: Vec<CanFrame> = bus.log().into_iter().map(|(_, _, f)| f).collect();
    assert!(is_safe_stop_sequence(&Codec::default(), &frames));
    assert_eq!(frames.len(), 6);
    // after an explicit safe stop, Drop does not send it again
    let bus = VirtualBus::new(Duration::from_micros(50));
    {
        let mut g = SafeStopGuard::new(bus.node(), Codec::default());
        assert!(g.safe_stop().complete());
    }
    assert_eq!(bus.log().len(), 6);
}

#[test]
fn latency_stats() {
    let mut v: Vec<f64> = (1..=100).map(f64::from).collect();
    v.reverse();
    let s = LatencyStats::from_samples(&mut v);
    assert_eq!(
        (s.n, s.p50_us, s.p99_us, s.max_us),
        (100, 51.0, 99.0, 100.0)
    );
    assert_eq!(LatencyStats::from_samples(&mut []).n, 0);
}

/// The loop's latencies in constant memory agree with the sorted samples.
#[test]
fn latency_histogram_matches_the_sorted_samples() {
    let mut h = LatencyHistogram::new();
    assert_eq!(h.stats().n, 0);
    // a spread like a run's: tens of µs, a tail, two outliers above 1 ms and 1 s
    let mut v: Vec<f64> = (0..20_000)
        .map(|i| 20.0 + f64::from((i * 7919) % 1000) * 0.137)
        .collect();
    v.extend([1500.25, 2_000_000.0, 0.0]);
    for &x in &v {
        h.push(x);
    }
    let hs = h.stats();
    let s = LatencyStats::from_samples(&mut v);
    assert_eq!(hs.n, s.n);
    assert!((hs.p50_us - s.p50_us).abs() <= 0.05, "{hs:?} {s:?}");
    assert!((hs.p99_us - s.p99_us).abs() <= 0.05, "{hs:?} {s:?}");
    assert_eq!(hs.max_us, s.max_us);
    assert!((hs.mean_us - s.mean_us).abs() < 1e-6 * s.mean_us);
    // one sample: every percentile is that sample
    let mut one = LatencyHistogram::new();
    one.push(37.42);
    let o = one.stats();
    assert_eq!((o.p50_us, o.p99_us, o.max_us), (37.42, 37.42, 37.42));
}

#[test]
fn solver_status_check() {
    let d = SolverStatusCheck::default();
    assert!(d.accepts(0) && d.accepts(1) && d.accepts(2));
    assert!(!d.accepts(22) && !d.accepts(-1) && !d.accepts(11));
    assert!(SolverStatusCheck { ok: None }.accepts(22));
}
