//! Property-based fuzzing of every input surface (proptest, stable Rust).
//!
//! Targets ([`TARGETS`]):
//!
//! - `scenario`: mutated scenario files (`examples/scenarios/paper-sim.toml`: a
//!   value replaced by NaN, ±∞, 1e±300, huge integers, strings, arrays of any
//!   length and type; lines dropped, duplicated, garbage inserted) through
//!   `ScenarioFile::parse` and `plant_config` (the validation);
//! - `joint-map`: the same mutations of `examples/hil/allegro_joint_map.toml`
//!   through `JointMap::from_toml`;
//! - `can`: random CAN frames (any id, flags, DLC 0..=15, payload) in sequences
//!   through `Codec::decode` and `HandSession::on_frame`, and random bytes
//!   through the UDP datagram decoder;
//! - `fmu-state`: serialized states of the controller FMU, mutated (bit flips,
//!   truncation, extension, random bytes, length fields set huge) through
//!   `fmi3DeserializeFMUState`, then `fmi3SetFMUState` and a tick when accepted;
//! - `fmi-calls`: random sequences of FMI calls (modes, get/set of any value
//!   reference with any length and value, clocks, steps of any size, reset,
//!   FMU state) on a fresh controller instance.
//!
//! A case fails on a panic in the harness's own code (the library under test
//! panicked), an FMI status outside 0..=4, or an FMU log message reporting a
//! caught panic. A watchdog aborts the process if one case runs longer than
//! [`HANG_LIMIT`]: that is a hang.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestError, TestRunner};

// The driver's helpers take the raw FMI pointers they forward (the same driver
// the FMU crates' tests use); in a library crate clippy asks for `unsafe fn`.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub mod raw {
    fmu_testkit::raw_driver!(BlindGraspController);
}

/// The targets, in the order the harness runs them.
pub const TARGETS: [&str; 5] = ["scenario", "joint-map", "can", "fmu-state", "fmi-calls"];

/// Default number of cases per target for the full run: 1 020 000 in all.
pub fn default_cases(target: &str) -> u32 {
    match target {
        "scenario" => 300_000,
        "joint-map" => 250_000,
        "can" => 350_000,
        "fmu-state" => 100_000,
        "fmi-calls" => 20_000,
        _ => 0,
    }
}

/// One case running longer than this is reported as a hang (the process aborts).
pub const HANG_LIMIT: Duration = Duration::from_secs(60);

/// What one target did.
#[derive(Debug, Clone)]
pub struct Report {
    pub target: &'static str,
    pub cases: u32,
    pub seconds: f64,
    /// The failing input and why, if a case failed (after shrinking).
    pub failure: Option<String>,
}

static CASE_STARTED_MS: AtomicU64 = AtomicU64::new(0);
static WATCHDOG: std::sync::Once = std::sync::Once::new();

fn now_ms() -> u64 {
    static T0: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
    T0.get_or_init(Instant::now).elapsed().as_millis() as u64 + 1
}

fn case_begins() {
    CASE_STARTED_MS.store(now_ms(), Ordering::Relaxed);
}

fn case_ends() {
    CASE_STARTED_MS.store(0, Ordering::Relaxed);
}

fn start_watchdog() {
    WATCHDOG.call_once(|| {
        std::thread::spawn(|| {
            loop {
                std::thread::sleep(Duration::from_secs(1));
                let s = CASE_STARTED_MS.load(Ordering::Relaxed);
                if s != 0 && now_ms().saturating_sub(s) > HANG_LIMIT.as_millis() as u64 {
                    eprintln!("grasp-fuzz: HANG: one case ran for more than {HANG_LIMIT:?}");
                    std::process::abort();
                }
            }
        });
    });
}

/// Run `cases` cases of `target` with a deterministic seed.
pub fn run_target(target: &str, cases: u32, seed: u64) -> Report {
    start_watchdog();
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    seed_bytes[8..16].copy_from_slice(&(target.len() as u64).to_le_bytes());
    let cfg = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        cfg,
        proptest::test_runner::TestRng::from_seed(
            proptest::test_runner::RngAlgorithm::ChaCha,
            &seed_bytes,
        ),
    );
    let t = Instant::now();
    let (name, result): (&'static str, Result<(), String>) = match target {
        "scenario" => ("scenario", scenario(&mut runner)),
        "joint-map" => ("joint-map", joint_map(&mut runner)),
        "can" => ("can", can(&mut runner)),
        "fmu-state" => ("fmu-state", fmu_state(&mut runner)),
        "fmi-calls" => ("fmi-calls", fmi_calls(&mut runner)),
        other => panic!("unknown target {other} (one of {TARGETS:?})"),
    };
    case_ends();
    Report {
        target: name,
        cases,
        seconds: t.elapsed().as_secs_f64(),
        failure: result.err(),
    }
}

fn outcome<T: std::fmt::Debug>(r: Result<(), TestError<T>>) -> Result<(), String> {
    match r {
        Ok(()) => Ok(()),
        Err(TestError::Fail(why, input)) => Err(format!("{why}; minimal input: {input:?}")),
        Err(TestError::Abort(why)) => Err(format!("aborted: {why}")),
    }
}

// ---------------------------------------------------------------- text mutations

/// A TOML value, often a hostile one.
fn toml_value() -> impl Strategy<Value = String> {
    let num = prop_oneof![
        Just("nan".to_owned()),
        Just("inf".to_owned()),
        Just("-inf".to_owned()),
        Just("0".to_owned()),
        Just("-0.0".to_owned()),
        Just("1e300".to_owned()),
        Just("-1e300".to_owned()),
        Just("1e-300".to_owned()),
        Just("9223372036854775807".to_owned()),
        Just("-9223372036854775808".to_owned()),
        Just("4294967296".to_owned()),
        any::<i64>().prop_map(|i| i.to_string()),
        any::<f64>().prop_map(|x| {
            if x.is_nan() {
                "nan".to_owned()
            } else if x.is_infinite() {
                if x > 0.0 { "inf" } else { "-inf" }.to_owned()
            } else {
                format!("{x:e}")
            }
        }),
        (-1e3f64..1e3).prop_map(|x| format!("{x:?}")),
    ];
    let scalar = prop_oneof![
        4 => num,
        1 => Just("true".to_owned()),
        1 => "[a-z_/.]{0,12}".prop_map(|s| format!("\"{s}\"")),
        1 => Just("\"/dev/zero\"".to_owned()),
    ];
    prop_oneof![
        3 => scalar.clone(),
        2 => prop::collection::vec(scalar, 0..8).prop_map(|v| format!("[{}]", v.join(", "))),
        1 => Just("{}".to_owned()),
    ]
}

#[derive(Debug, Clone)]
enum Mutation {
    Replace(usize, String),
    Drop(usize),
    Duplicate(usize),
    Garbage(usize, Vec<u8>),
    Truncate(usize),
}

fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    let m = prop_oneof![
        6 => (any::<usize>(), toml_value()).prop_map(|(i, v)| Mutation::Replace(i, v)),
        1 => any::<usize>().prop_map(Mutation::Drop),
        1 => any::<usize>().prop_map(Mutation::Duplicate),
        1 => (any::<usize>(), prop::collection::vec(any::<u8>(), 0..16))
            .prop_map(|(i, b)| Mutation::Garbage(i, b)),
        1 => any::<usize>().prop_map(Mutation::Truncate),
    ];
    prop::collection::vec(m, 1..4)
}

fn mutate(text: &str, ms: &[Mutation]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for m in ms {
        if lines.is_empty() {
            break;
        }
        let n = lines.len();
        match m {
            Mutation::Replace(i, v) => {
                // the i-th `key = value` line (cycling through them)
                let kv: Vec<usize> = (0..n)
                    .filter(|&j| lines[j].contains('=') && !lines[j].trim_start().starts_with('#'))
                    .collect();
                if let Some(&j) = kv.get(i % kv.len().max(1)) {
                    let key = lines[j].split('=').next().unwrap_or("").to_owned();
                    lines[j] = format!("{key}= {v}");
                }
            }
            Mutation::Drop(i) => {
                lines.remove(i % n);
            }
            Mutation::Duplicate(i) => {
                let l = lines[i % n].clone();
                lines.insert(i % n, l);
            }
            Mutation::Garbage(i, b) => {
                lines.insert(i % (n + 1), String::from_utf8_lossy(b).into_owned());
            }
            Mutation::Truncate(i) => {
                let j = i % n;
                let l = &lines[j];
                let cut = (i / n) % (l.len() + 1);
                let cut = (0..=cut)
                    .rev()
                    .find(|&c| l.is_char_boundary(c))
                    .unwrap_or(0);
                lines[j] = l[..cut].to_owned();
            }
        }
    }
    lines.join("\n")
}

fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, TestCaseError> {
    case_begins();
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    case_ends();
    r.map_err(|p| {
        let msg = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| (*s).to_owned()))
            .unwrap_or_default();
        TestCaseError::fail(format!("panic: {msg}"))
    })
}

const PAPER_SIM: &str = include_str!("../../examples/scenarios/paper-sim.toml");
const JOINT_MAP: &str = include_str!("../../examples/hil/allegro_joint_map.toml");

fn scenario(runner: &mut TestRunner) -> Result<(), String> {
    outcome(runner.run(&mutations(), |ms| {
        let text = mutate(PAPER_SIM, &ms);
        guarded(|| {
            if let Ok(f) = hand_object_plant::scenario::ScenarioFile::parse(&text, "fuzz") {
                let _ = f.plant_config("fuzz");
            }
        })
    }))
}

fn joint_map(runner: &mut TestRunner) -> Result<(), String> {
    outcome(runner.run(&mutations(), |ms| {
        let text = mutate(JOINT_MAP, &ms);
        guarded(|| {
            let _ = grasp_hil::map::JointMap::from_toml(&text);
        })
    }))
}

// ---------------------------------------------------------------- CAN

fn frame() -> impl Strategy<Value = allegro_can::CanFrame> {
    (
        prop_oneof![0u32..0x800, any::<u32>(), (0u32..0x80).prop_map(|m| m << 2)],
        any::<bool>(),
        prop::bool::weighted(0.05),
        prop_oneof![0u8..=8, 0u8..=15, Just(8u8)],
        any::<[u8; 8]>(),
        any::<u32>(),
    )
        .prop_map(|(id, rtr, err, dlc, data, us)| allegro_can::CanFrame {
            id,
            rtr,
            err,
            dlc,
            data,
            timestamp: Duration::from_micros(u64::from(us)),
        })
}

fn can(runner: &mut TestRunner) -> Result<(), String> {
    use allegro_can::session::{HandSession, SessionConfig, Watchdog};
    use allegro_can::transport::udp::decode_datagram;
    let strat = (
        prop::collection::vec(frame(), 1..48),
        prop::collection::vec(any::<u8>(), 0..96),
        any::<bool>(),
    );
    outcome(runner.run(&strat, |(frames, bytes, gate)| {
        guarded(|| {
            let codec = allegro_can::Codec::default();
            let mut s = HandSession::new(SessionConfig {
                max_step_rad: gate.then_some(0.2),
                max_spread: gate.then_some(Duration::from_millis(2)),
                require_tactile: gate,
                ..SessionConfig::default()
            });
            let mut w = Watchdog::new(Duration::from_millis(3), 5, Duration::ZERO);
            for f in &frames {
                let _ = codec.decode(f);
                if let Some(allegro_can::session::Event::Cycle(c)) = s.on_frame(f) {
                    w.feed(c.completed_at);
                    assert!(c.q_rad.iter().all(|q| q.is_finite()));
                }
                let _ = w.check(f.timestamp);
            }
            let _ = decode_datagram(&bytes);
            // a valid frame encoded then truncated / extended
            if let Some(f) = frames.first()
                && let Ok(d) = allegro_can::transport::udp::encode_datagram(f, 0.0)
            {
                for cut in [0, d.len() / 2, d.len().saturating_sub(1)] {
                    let _ = decode_datagram(&d[..cut]);
                }
                let mut e = d.clone();
                e.extend_from_slice(&bytes);
                let _ = decode_datagram(&e);
            }
        })
    }))
}

// ---------------------------------------------------------------- FMU state, FMI calls

use fmi_layer::abi::{fmi3FMUState, fmi3Status};

fn bad_status(s: fmi3Status) -> bool {
    !(0..=4).contains(&(s as i64))
}

fn panicked(r: &raw::Raw) -> Option<String> {
    r.messages()
        .into_iter()
        .map(|(_, m)| m)
        .find(|m| m.contains("panic"))
}

/// A controller instance after a few ticks on the paper grasp (one set of
/// plausible sensors), and its serialized state.
fn ticked_controller() -> (raw::Raw, Vec<u8>) {
    use BlindGraspController::vr;
    let r = raw::Raw::new(true);
    r.set_f64(vr::JOINT_LIMIT_TOLERANCE, &[-1.0]);
    assert_eq!(r.enter_init(0.0, 15.0), 0);
    assert_eq!(r.exit_init(), 0, "{:?}", r.messages());
    let sc = hand_object_plant::Scenario::by_name("paper-sim").expect("paper-sim");
    let mut st = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut st, &mut s);
    let p: Vec<f64> = s.p_fc_F.iter().flat_map(|v| v.iter().copied()).collect();
    for k in 0..4 {
        if k > 0 {
            r.enter_event();
        }
        r.set_clock(vr::JOINTS_CLOCK, true);
        r.set_clock(vr::CONTACTS_CLOCK, true);
        r.set_f64(vr::Q, s.q.as_slice());
        r.set_f64(vr::N_G, s.n_g_P.as_slice());
        r.set_f64(vr::P_FC, &p);
        r.set_bool(vr::CONTACT_VALID, &s.contact_valid);
        let _ = r.get_f64(vr::TAU, BlindGraspController::M);
        r.update();
        r.enter_step();
        r.do_step(k as f64 * 0.003, 0.003);
    }
    let st = r.get_state();
    let bytes = r.serialize(st);
    r.free_state(st);
    (r, bytes)
}

#[derive(Debug, Clone)]
enum StateMutation {
    Flip(usize, u8),
    Truncate(usize),
    Extend(Vec<u8>),
    Random(Vec<u8>),
    HugeWord(usize),
}

fn state_mutations() -> impl Strategy<Value = Vec<StateMutation>> {
    let m = prop_oneof![
        5 => (any::<usize>(), 1u8..=255).prop_map(|(i, x)| StateMutation::Flip(i, x)),
        2 => any::<usize>().prop_map(StateMutation::Truncate),
        1 => prop::collection::vec(any::<u8>(), 1..64).prop_map(StateMutation::Extend),
        1 => prop::collection::vec(any::<u8>(), 0..512).prop_map(StateMutation::Random),
        2 => any::<usize>().prop_map(StateMutation::HugeWord),
    ];
    prop::collection::vec(m, 1..5)
}

fn fmu_state(runner: &mut TestRunner) -> Result<(), String> {
    use BlindGraspController::vr;
    let (r, good) = ticked_controller();
    outcome(runner.run(&state_mutations(), |ms| {
        let mut b = good.clone();
        for m in &ms {
            match m {
                StateMutation::Flip(i, x) if !b.is_empty() => {
                    let n = b.len();
                    b[i % n] ^= x;
                }
                StateMutation::Flip(..) => {}
                StateMutation::Truncate(i) => b.truncate(i % (b.len() + 1)),
                StateMutation::Extend(e) => b.extend_from_slice(e),
                StateMutation::Random(x) => b = x.clone(),
                StateMutation::HugeWord(i) if b.len() >= 8 => {
                    let j = (i % (b.len() / 8)) * 8;
                    b[j..j + 8].copy_from_slice(&u64::MAX.to_le_bytes());
                }
                StateMutation::HugeWord(_) => {}
            }
        }
        let res = guarded(|| {
            let (st, s) = r.deserialize(&b);
            let mut out = vec![st];
            if st == 0 && !s.is_null() {
                out.push(r.set_state(s));
                // one tick from the restored state
                r.enter_event();
                r.set_clock(vr::JOINTS_CLOCK, true);
                out.push(r.get_f64(vr::TAU, BlindGraspController::M).0);
                out.push(r.update());
                out.push(r.enter_step());
                let mut s2: fmi3FMUState = s;
                // SAFETY: live instance, a state of it, freed once.
                out.push(unsafe { BlindGraspController::fmi3FreeFMUState(r.inst, &mut s2) });
            }
            out
        })?;
        if let Some(s) = res.iter().find(|s| bad_status(**s)) {
            return Err(TestCaseError::fail(format!("status {s} out of range")));
        }
        if let Some(m) = panicked(&r) {
            return Err(TestCaseError::fail(format!("FMU caught a panic: {m}")));
        }
        r.log.lock().expect("log").clear();
        Ok(())
    }))
}

#[derive(Debug, Clone)]
enum Call {
    EnterInit(f64, f64),
    ExitInit,
    EnterEvent,
    EnterStep,
    Update,
    DoStep(f64, f64),
    SetF64(u32, Vec<f64>),
    GetF64(u32, usize),
    SetBool(u32, Vec<bool>),
    SetI64(u32, i64),
    SetClock(u32, bool),
    SetString(u32, String),
    StateRoundTrip,
    Reset,
    Terminate,
}

fn hostile_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -2.0f64..2.0,
        1 => any::<f64>(),
        1 => prop::sample::select(vec![
            f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e300, -1e300, 1e-300,
            f64::MIN_POSITIVE, f64::MAX, 0.003,
        ]),
    ]
}

fn value_ref() -> impl Strategy<Value = u32> {
    use BlindGraspController::vr;
    prop_oneof![
        6 => prop::sample::select(vec![
            vr::JOINTS_CLOCK, vr::CONTACTS_CLOCK, vr::Q, vr::N_G, vr::P_FC, vr::CONTACT_VALID,
            vr::REFERENCE, vr::TAU, vr::TAU_HOLD, vr::TASK_STATE, vr::TASK_ERROR,
            vr::SOLVER_STATUS, vr::TICK_COUNT, vr::LAW, vr::SAMPLE_PERIOD, vr::KP, vr::KF,
            vr::EPSILON, vr::TAU_MIN, vr::TAU_MAX, vr::GRAVITY, vr::LENGTH_SCALE,
            vr::JOINT_LIMIT_TOLERANCE, vr::HOLD_INITIAL_POSE,
        ]),
        1 => any::<u32>(),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    // more than 10 weighted arms: proptest needs them boxed (one type)
    prop_oneof![
        2 => (hostile_f64(), hostile_f64()).prop_map(|(a, b)| Call::EnterInit(a, b)).boxed(),
        2 => Just(Call::ExitInit).boxed(),
        2 => Just(Call::EnterEvent).boxed(),
        2 => Just(Call::EnterStep).boxed(),
        2 => Just(Call::Update).boxed(),
        2 => (hostile_f64(), hostile_f64()).prop_map(|(t, h)| Call::DoStep(t, h)).boxed(),
        4 => (value_ref(), prop::collection::vec(hostile_f64(), 0..40))
            .prop_map(|(v, x)| Call::SetF64(v, x))
            .boxed(),
        2 => (value_ref(), 0usize..40).prop_map(|(v, n)| Call::GetF64(v, n)).boxed(),
        1 => (value_ref(), prop::collection::vec(any::<bool>(), 0..8))
            .prop_map(|(v, x)| Call::SetBool(v, x))
            .boxed(),
        1 => (value_ref(), any::<i64>()).prop_map(|(v, x)| Call::SetI64(v, x)).boxed(),
        2 => (value_ref(), any::<bool>()).prop_map(|(v, x)| Call::SetClock(v, x)).boxed(),
        1 => (value_ref(), ".{0,24}").prop_map(|(v, s)| Call::SetString(v, s)).boxed(),
        1 => Just(Call::StateRoundTrip).boxed(),
        1 => Just(Call::Reset).boxed(),
        1 => Just(Call::Terminate).boxed(),
    ]
}

fn fmi_calls(runner: &mut TestRunner) -> Result<(), String> {
    // (eventModeUsed = false is refused at instantiation, as the FMU has clocks:
    // every sequence starts from a valid instance)
    let strat = prop::collection::vec(call(), 1..40);
    outcome(runner.run(&strat, |calls| {
        let r = raw::Raw::new(true);
        let statuses = guarded(|| {
            let mut out = Vec::with_capacity(calls.len());
            for c in &calls {
                let s = match c {
                    Call::EnterInit(a, b) => r.enter_init(*a, *b),
                    Call::ExitInit => r.exit_init(),
                    Call::EnterEvent => r.enter_event(),
                    Call::EnterStep => r.enter_step(),
                    Call::Update => r.update(),
                    Call::DoStep(t, h) => r.do_step(*t, *h),
                    Call::SetF64(v, x) => r.set_f64(*v, x),
                    Call::GetF64(v, n) => r.get_f64(*v, *n).0,
                    Call::SetBool(v, x) => r.set_bool(*v, x),
                    Call::SetI64(v, x) => r.set_i64(*v, *x),
                    Call::SetClock(v, on) => r.set_clock(*v, *on),
                    Call::SetString(v, s) => r.set_string(*v, &s.replace('\0', "")),
                    Call::StateRoundTrip => {
                        let mut s: fmi3FMUState = std::ptr::null_mut();
                        // SAFETY: live instance, valid out-pointer.
                        let st = unsafe { BlindGraspController::fmi3GetFMUState(r.inst, &mut s) };
                        if st == 0 && !s.is_null() {
                            let st2 = r.set_state(s);
                            // SAFETY: a state of this instance, freed once.
                            unsafe { BlindGraspController::fmi3FreeFMUState(r.inst, &mut s) };
                            st2
                        } else {
                            st
                        }
                    }
                    // SAFETY: live instance.
                    Call::Reset => unsafe { BlindGraspController::fmi3Reset(r.inst) },
                    // SAFETY: live instance.
                    Call::Terminate => unsafe { BlindGraspController::fmi3Terminate(r.inst) },
                };
                out.push(s);
            }
            out
        })?;
        if let Some(s) = statuses.iter().find(|s| bad_status(**s)) {
            return Err(TestCaseError::fail(format!("status {s} out of range")));
        }
        if let Some(m) = panicked(&r) {
            return Err(TestCaseError::fail(format!("FMU caught a panic: {m}")));
        }
        Ok(())
    }))
}
