//! `grasp-runner hil`: the command line of the HIL runner ([`crate::hil`]).
#![deny(clippy::unwrap_used)]

use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use allegro_can::protocol::{Codec, DeviceId};
use allegro_can::startup::InfoCheck;
use allegro_can::transport::Transport;
use allegro_can::transport::socketcan::SocketCanBus;
use allegro_can::transport::udp::{UdpConfig, UdpMulticastBus};
use serde_json::{Value, json};

use crate::config;
use crate::controller::{ControllerConfig, ControllerFmu, SampledController};
use crate::error::{Result, RunnerError};
use crate::fmu3::{Fmu3Cs, LoadOptions};
use crate::hand::HandDims;
use crate::hil::{
    HilControllerFmu, HilOptions, HilReport, HilStop, HoldController, LatencyStats,
    SolverStatusCheck, run_hil,
};
use crate::hil_map::{JointMap, ScenarioCheck};
use crate::paper;

pub const USAGE: &str = "  grasp-runner hil [--bus udp|udp:PORT|socketcan:IFACE]
                   [--controller FMU|builtin:hold] [--joint-map FILE] [--scenario NAME|FILE]
                   [--device-id 0..3] [--tactile-id 0..3] [--period-ms 3] [--periods-timeout N]
                   [--duration S | --cycles N] [--law N|NAME] [--set NAME=VALUE]...
                   [--hand right|left] [--min-fw 0xVVVV] [--reply-timeout-ms 200]
                   [--solver-ok 0,1,2|any] [--out FILE.csv] [--report-latency]
      Hardware in the loop: the controller FMU drives an Allegro Hand v4 over CAN
      (docs/hil.md). Everything (joint map, scenario, FMU parameters) is checked
      before the first frame; then flush, SERVO_OFF, INFORMATION (checked), SERIAL,
      SET_PERIOD, SERVO_ON, one controller tick per complete position set, and the
      safe stop (zero torque, period 0, servo off) on every exit: end of --duration
      (hand time), Ctrl-C/SIGTERM (a second signal kills), watchdog (no position set
      for --periods-timeout periods), CAN error frames, STATUS faults, controller
      failure (fmi3 error, non-finite tau, solver_status not in --solver-ok), write
      failure, panic. Prints one JSON report line (stop reason, cycles, missed cycles,
      latency last position frame -> last torque frame p50/p99/max). Exit status:
      0 clean stop, 2 handshake refused, 3 fault stop, 4 safe stop incomplete.
      Defaults: --bus udp (python-can udp_multicast on 127.0.0.1:43113),
      --controller target/fmu/BlindGraspController.fmu,
      --joint-map examples/hil/allegro_joint_map.toml, --periods-timeout 5.
      builtin:hold holds the first pose (--set kp=.. --set kd=.., FMU units; 0 by default).
";

/// Open `--bus`.
pub fn open_bus(spec: &str) -> Result<Box<dyn Transport>> {
    let err = |e: String| RunnerError::Config(format!("--bus {spec}: {e}"));
    if spec == "udp" {
        let b = UdpMulticastBus::open(UdpConfig::default()).map_err(|e| err(e.to_string()))?;
        return Ok(Box::new(b));
    }
    if let Some(port) = spec.strip_prefix("udp:") {
        let port: u16 = port.parse().map_err(|_| err("bad port".into()))?;
        let b = UdpMulticastBus::open(UdpConfig::loopback(port)).map_err(|e| err(e.to_string()))?;
        return Ok(Box::new(b));
    }
    if let Some(iface) = spec.strip_prefix("socketcan:") {
        if iface.is_empty() {
            return Err(err(
                "socketcan needs an interface, e.g. socketcan:can0".into()
            ));
        }
        let b = SocketCanBus::open(iface).map_err(|e| err(e.to_string()))?;
        return Ok(Box::new(b));
    }
    Err(err("expected udp, udp:PORT or socketcan:IFACE".into()))
}

#[derive(Debug)]
struct Cli {
    bus: String,
    controller: String,
    joint_map: PathBuf,
    scenario: Option<String>,
    device_id: u8,
    tactile_id: u8,
    period_ms: u16,
    periods_timeout: u32,
    duration: Option<f64>,
    cycles: Option<u64>,
    law: Option<i64>,
    sets: Vec<(String, String)>,
    hand: Option<u8>,
    min_fw: Option<u16>,
    reply_timeout_ms: u64,
    solver_ok: Option<Vec<i32>>,
    out: Option<PathBuf>,
    report_latency: bool,
}

fn parse_int<T: std::str::FromStr>(flag: &str, s: &str) -> Result<T> {
    s.parse()
        .map_err(|_| RunnerError::Config(format!("{flag}: bad value {s}")))
}

fn parse_cli(argv: &[String]) -> Result<Cli> {
    let mut c = Cli {
        bus: "udp".into(),
        controller: "target/fmu/BlindGraspController.fmu".into(),
        joint_map: "examples/hil/allegro_joint_map.toml".into(),
        scenario: None,
        device_id: 0,
        tactile_id: 0,
        period_ms: 3,
        periods_timeout: 5,
        duration: None,
        cycles: None,
        law: None,
        sets: Vec::new(),
        hand: None,
        min_fw: None,
        reply_timeout_ms: 200,
        solver_ok: SolverStatusCheck::default().ok,
        out: None,
        report_latency: false,
    };
    let mut it = argv.iter();
    while let Some(flag) = it.next() {
        let f = flag.as_str();
        if f == "--report-latency" {
            c.report_latency = true;
            continue;
        }
        let v = it
            .next()
            .ok_or_else(|| RunnerError::Config(format!("{f} needs a value")))?
            .as_str();
        match f {
            "--bus" => c.bus = v.into(),
            "--controller" => c.controller = v.into(),
            "--joint-map" => c.joint_map = v.into(),
            "--scenario" => c.scenario = Some(v.into()),
            "--device-id" => c.device_id = parse_int(f, v)?,
            "--tactile-id" => c.tactile_id = parse_int(f, v)?,
            "--period-ms" => c.period_ms = parse_int(f, v)?,
            "--periods-timeout" => c.periods_timeout = parse_int(f, v)?,
            "--duration" => {
                let d: f64 = parse_int(f, v)?;
                if !(d.is_finite() && d > 0.0) {
                    return Err(RunnerError::Config(format!("{f} must be > 0 s")));
                }
                c.duration = Some(d);
            }
            "--cycles" => c.cycles = Some(parse_int(f, v)?),
            "--law" => c.law = Some(paper::parse_law(v)?),
            "--set" => c.sets.push(config::parse_assignment(v)?),
            "--hand" => {
                c.hand = Some(match v {
                    "right" | "0" => 0,
                    "left" | "1" => 1,
                    _ => return Err(RunnerError::Config(format!("{f} right|left, got {v}"))),
                })
            }
            "--min-fw" => {
                let t = v.trim_start_matches("0x");
                c.min_fw = Some(
                    u16::from_str_radix(t, if v.starts_with("0x") { 16 } else { 10 })
                        .map_err(|_| RunnerError::Config(format!("{f}: bad version {v}")))?,
                );
            }
            "--reply-timeout-ms" => c.reply_timeout_ms = parse_int(f, v)?,
            "--solver-ok" => {
                c.solver_ok = if v == "any" {
                    None
                } else {
                    Some(
                        v.split(',')
                            .map(|s| parse_int(f, s.trim()))
                            .collect::<Result<_>>()?,
                    )
                }
            }
            "--out" => c.out = Some(v.into()),
            other => {
                return Err(RunnerError::Config(format!(
                    "hil: unknown option {other}\n\nUSAGE:\n{USAGE}"
                )));
            }
        }
    }
    if c.periods_timeout == 0 {
        return Err(RunnerError::Config("--periods-timeout must be >= 1".into()));
    }
    Ok(c)
}

fn stats_json(s: &LatencyStats) -> Value {
    json!({"n": s.n, "p50": s.p50_us, "p99": s.p99_us, "max": s.max_us, "mean": s.mean_us})
}

/// The JSON report line.
pub fn report_json(r: &HilReport) -> Value {
    let c = r.session;
    let t = r.transport;
    json!({
        "stop_reason": r.stop.kind(),
        "detail": r.detail.clone().unwrap_or_else(|| r.stop.to_string()),
        "hand": r.hand.map(|h| json!({
            "hw": h.info.hw_version, "fw": h.info.fw_version, "hand": h.info.hand,
            "serial": h.serial_string(), "flushed": h.flushed})),
        "cycles": r.cycles,
        "hand_time_s": r.hand_time_s,
        "missed_cycles": r.missed_cycles,
        "clamped_cycles": r.clamped_cycles,
        "max_abs_duty": r.max_abs_duty,
        "watchdog_timeout_ms": r.watchdog_timeout.as_secs_f64() * 1e3,
        "tripped_after_ms": r.tripped_after.map(|d| d.as_secs_f64() * 1e3),
        "latency_us": stats_json(&r.latency),
        "tick_us": stats_json(&r.tick_latency),
        "frames": {
            "total": c.frames, "corrupt": c.corrupt, "implausible": c.implausible,
            "incomplete": c.incomplete, "waiting_tactile": c.waiting_tactile,
            "foreign": c.foreign, "host_frames": c.host_frames,
            "error_frames": c.error_frames, "tactile_sets": c.tactile_sets,
            "tactile_incomplete": c.tactile_incomplete,
        },
        "transport": {"sent": t.sent, "received": t.received, "own_dropped": t.own_dropped,
                      "foreign_dropped": t.foreign_dropped, "malformed": t.malformed},
        "safe_stop_sent": r.safe_stop_sent,
        "safe_stop_complete": r.safe_stop_complete,
    })
}

fn println_json(v: &Value) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{v}");
    let _ = out.flush();
}

/// Run `grasp-runner hil ARGS`; returns the process exit status.
pub fn cmd_hil(argv: &[String]) -> Result<u8> {
    // Signals first: from here on Ctrl-C / SIGTERM raise the flag (a second
    // one terminates the process at once).
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&stop))?;
        signal_hook::flag::register(sig, Arc::clone(&stop))?;
    }
    let cli = parse_cli(argv)?;
    // 1. the files, before anything else
    let map = JointMap::load(&cli.joint_map)?;
    let period_s = f64::from(cli.period_ms) / 1e3;
    let scenario = match &cli.scenario {
        Some(s) => {
            let sc = ScenarioCheck::load(s)?;
            sc.check(period_s, &map)?;
            Some(sc)
        }
        None => None,
    };
    let n_g = scenario
        .as_ref()
        .map(|s| s.n_g_palm)
        .or(map.n_g)
        .ok_or_else(|| {
            RunnerError::Config(
                "n_g unknown: give [gravity] n_g_palm in the joint map or --scenario".into(),
            )
        })?;
    let max_cycles = match (cli.cycles, cli.duration) {
        (Some(n), _) => Some(n),
        (None, Some(d)) => Some((d / period_s).ceil() as u64),
        (None, None) => None,
    };
    let codec = Codec {
        device: DeviceId::new(cli.device_id)
            .map_err(|e| RunnerError::Config(format!("--device-id: {e}")))?,
        tactile_device: DeviceId::new(cli.tactile_id)
            .map_err(|e| RunnerError::Config(format!("--tactile-id: {e}")))?,
    };
    // 2. the controller, parameters applied (unknown names and bad values fail here)
    let mut controller: Box<dyn SampledController> = if cli.controller == "builtin:hold" {
        let (mut kp, mut kd) = (0.0, 0.0);
        for (k, v) in &cli.sets {
            let x: f64 = parse_int(k, v)?;
            match k.as_str() {
                "kp" => kp = x,
                "kd" => kd = x,
                _ => {
                    return Err(RunnerError::Config(format!(
                        "builtin:hold has kp, kd; not {k}"
                    )));
                }
            }
        }
        let dims = HandDims {
            n_joints: map.fmu_joints.len(),
            n_contacts: map.fmu_contacts.len(),
        };
        Box::new(HoldController::new(dims, period_s, kp, kd))
    } else {
        let path = PathBuf::from(&cli.controller);
        let fmu = Fmu3Cs::load(
            &path,
            "controller",
            &LoadOptions {
                logging_on: false,
                event_mode_used: Some(true),
            },
        )?;
        let mut overrides = Vec::new();
        let user_sets = |name: &str| cli.sets.iter().any(|(k, _)| k == name);
        if fmu.has("length_scale") && !user_sets("length_scale") {
            overrides.push(("length_scale".to_owned(), map.length_scale.to_string()));
        }
        if fmu.has("mass_scale") && !user_sets("mass_scale") {
            overrides.push(("mass_scale".to_owned(), map.mass_scale.to_string()));
        }
        if let Some(sc) = &scenario
            && fmu.has("gravity")
            && !user_sets("gravity")
        {
            overrides.push(("gravity".to_owned(), sc.gravity_m_per_s2.to_string()));
        }
        overrides.extend(cli.sets.iter().cloned());
        let cfg = ControllerConfig {
            law: cli.law,
            overrides,
        };
        let inner = ControllerFmu::from_fmu(fmu, &cfg)?;
        Box::new(HilControllerFmu::new(
            inner,
            SolverStatusCheck {
                ok: cli.solver_ok.clone(),
            },
        )?)
    };
    // 3. the bus
    let bus = open_bus(&cli.bus)?;
    let opts = HilOptions {
        codec,
        period_ms: cli.period_ms,
        watchdog_periods: cli.periods_timeout,
        max_cycles,
        reply_timeout: Duration::from_millis(cli.reply_timeout_ms),
        info_check: InfoCheck {
            hand: cli.hand,
            min_fw_version: cli.min_fw,
            ..InfoCheck::default()
        },
        n_g,
        record: cli.out.is_some(),
        ..HilOptions::default()
    };
    let report = run_hil(bus, controller.as_mut(), &map, &opts, &stop)?;
    if let (Some(path), Some(rec)) = (&cli.out, &report.recording) {
        rec.write_csv(path)?;
    }
    if cli.report_latency {
        let l = &report.latency;
        eprintln!(
            "latency (last position frame received -> last torque frame sent) over {} cycles: \
             p50 {:.1} us, p99 {:.1} us, max {:.1} us; controller tick p50 {:.1} us, p99 {:.1} us",
            l.n,
            l.p50_us,
            l.p99_us,
            l.max_us,
            report.tick_latency.p50_us,
            report.tick_latency.p99_us
        );
    }
    println_json(&report_json(&report));
    Ok(if !report.safe_stop_complete {
        4
    } else {
        match report.stop {
            HilStop::Completed | HilStop::Signal => 0,
            HilStop::Handshake(_) => 2,
            _ => 3,
        }
    })
}
