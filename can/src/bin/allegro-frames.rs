//! Golden frames, a frame decoder and bus tools for the Python tests.
//!
//! ```text
//! allegro-frames golden                      JSON lines: golden frames + DBC signals
//! allegro-frames decode                      stdin JSON frames → decoded JSON lines
//! allegro-frames udp-echo  [--port P] [--count N] [--timeout-s S]
//! allegro-frames host      [--port P] [--cycles N] [--period-ms 3]
//!                          [--watchdog-periods N] [--hold-gain K] [--max-step-rad R]
//!                          [--max-seconds S]
//! ```
//!
//! `udp-echo` joins the python-can UDP bus, prints `{"ready":true}`, then
//! for every frame it receives prints it and answers: a data frame with id X
//! is echoed on id X ^ 0x400 with the payload reversed; a remote frame with
//! id X is answered with a data frame on X carrying bytes 0..dlc; an error
//! frame is echoed with the same class and its 8 data bytes reversed.
//!
//! `host` is a minimal HIL host without a controller: handshake, then on
//! every complete position set sends a joint-space PD hold of the first
//! pose (`--hold-gain` duty per rad, 0 by default: zero torque), with the
//! watchdog; on any stop (cycles done, fault, SIGTERM/SIGINT, time limit)
//! sends the safe stop and prints a JSON summary.

use std::collections::BTreeMap;
use std::io::{BufRead, Write};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use allegro_can::dbc;
use allegro_can::frame::CanFrame;
use allegro_can::protocol::{Codec, Finger, Information, Message, Periods, Status, TactileSample};
use allegro_can::scaling::TorqueMap;
use allegro_can::session::{Event, HandSession, SessionConfig, StopReason, Watchdog, safe_stop};
use allegro_can::startup::{self, HandshakeConfig};
use allegro_can::transport::Transport;
use allegro_can::transport::udp::{UdpConfig, UdpMulticastBus};
use serde_json::{Value, json};

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

fn unhex(s: &str) -> Option<Vec<u8>> {
    if s.len() & 1 == 1 {
        return None;
    }
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(s.get(i..i + 2)?, 16).ok())
        .collect()
}

fn frame_json(f: &CanFrame) -> Value {
    json!({
        "id": f.id, "rtr": f.rtr, "err": f.err, "dlc": f.dlc,
        "data": hex(if f.err { &f.data[..usize::from(f.dlc.min(8))] } else { f.payload() }),
        "t": f.timestamp.as_secs_f64(),
    })
}

fn message_json(m: &Message) -> Value {
    let sig: serde_json::Map<String, Value> = dbc::signals(m)
        .into_iter()
        .map(|(k, v)| (k, json!(v)))
        .collect();
    json!({ "message": dbc::message_name(m), "signals": sig, "debug": format!("{m:?}") })
}

fn golden_messages() -> Vec<Message> {
    let mut v = vec![
        Message::ServoOn,
        Message::ServoOff,
        Message::SetPeriod(Periods::position_only(3)),
        Message::SetPeriod(Periods::OFF),
        Message::SetPeriod(Periods {
            position_ms: 3,
            imu_ms: 10,
            temperature_ms: 1000,
            status_ms: 500,
        }),
        Message::InformationRequest,
        Message::SerialRequest,
        Message::Information(Information {
            hw_version: 0x0400,
            fw_version: 0x0402,
            hand: 0,
            palm_temp_c: 31,
            status: Status(0x01),
        }),
        Message::Information(Information {
            hw_version: 0xFFFF,
            fw_version: 1,
            hand: 1,
            palm_temp_c: -20,
            status: Status(0x1E),
        }),
        Message::Serial(*b"SAH040C1"),
        Message::Imu([16384, -16384, 1, -32768]),
        Message::Status(Status(0x00)),
        Message::Status(Status(0x1F)),
        Message::Status(Status(0x09)),
    ];
    let torque = TorqueMap::default();
    let mut tau = [0.0; 16];
    for (j, t) in tau.iter_mut().enumerate() {
        *t = (j as f64 - 7.5) * 0.09;
    }
    if let Ok(cmd) = torque.to_duty(&tau) {
        v.extend(cmd.messages());
    }
    for (k, f) in Finger::ALL.iter().enumerate() {
        let k = k as i16;
        v.push(Message::SetTorque {
            finger: *f,
            duty: [-1200 + k, 1200 - k, 0, -1],
        });
        v.push(Message::Position {
            finger: *f,
            counts: [i16::MIN, -1000 * k - 1, 4321 * k, i16::MAX],
        });
        v.push(Message::Temperature {
            finger: *f,
            celsius: [-128, 0, 25 + k as i8, 127],
        });
        v.push(Message::Tactile(TactileSample {
            finger: *f,
            p_fc: [i16::MIN, 1234 * k - 2000, i16::MAX],
            valid: k % 2 == 0,
            seq: 250 + k as u8,
        }));
    }
    v
}

fn cmd_golden(codec: &Codec) -> ExitCode {
    let mut out = std::io::stdout().lock();
    for m in golden_messages() {
        let f = codec.encode(&m);
        let mut j = message_json(&m);
        if let (Value::Object(o), Value::Object(fj)) = (&mut j, frame_json(&f)) {
            o.extend(fj);
        }
        if writeln!(out, "{j}").is_err() {
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

fn frame_from_json(v: &Value) -> Result<CanFrame, String> {
    let id = v["id"].as_u64().ok_or("missing id")? as u32;
    let rtr = v["rtr"].as_bool().unwrap_or(false);
    let data = unhex(v["data"].as_str().unwrap_or("")).ok_or("bad hex")?;
    let mut f = if rtr {
        let dlc = v["dlc"].as_u64().unwrap_or(0) as u8;
        CanFrame::remote(id, dlc).map_err(|e| e.to_string())?
    } else {
        CanFrame::new(id, &data).map_err(|e| e.to_string())?
    };
    // An explicit DLC that disagrees with the data length (a truncated or
    // padded frame) is kept as given, within 0..=8.
    if let Some(d) = v["dlc"].as_u64()
        && !rtr
    {
        f.dlc = (d as u8).min(8);
    }
    Ok(f)
}

fn cmd_decode(codec: &Codec) -> ExitCode {
    let stdin = std::io::stdin();
    let mut out = std::io::stdout().lock();
    for line in stdin.lock().lines() {
        let Ok(line) = line else { break };
        if line.trim().is_empty() {
            continue;
        }
        let res = serde_json::from_str::<Value>(&line)
            .map_err(|e| e.to_string())
            .and_then(|v| frame_from_json(&v));
        let j = match res {
            Err(e) => json!({"ok": false, "error": e}),
            Ok(f) => match codec.decode(&f) {
                Ok(m) => {
                    let mut j = message_json(&m);
                    if let Value::Object(o) = &mut j {
                        o.insert("ok".into(), json!(true));
                    }
                    j
                }
                Err(e) => json!({"ok": false, "error": e.to_string()}),
            },
        };
        if writeln!(out, "{j}").is_err() {
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

type Args = BTreeMap<String, String>;

fn parse_args(rest: &[String]) -> Result<Args, String> {
    let mut m = Args::new();
    let mut it = rest.iter();
    while let Some(k) = it.next() {
        let key = k
            .strip_prefix("--")
            .ok_or_else(|| format!("unexpected argument {k}"))?;
        let v = it.next().ok_or_else(|| format!("{k} needs a value"))?;
        m.insert(key.to_owned(), v.clone());
    }
    Ok(m)
}

fn arg<T: std::str::FromStr>(a: &Args, k: &str, default: T) -> Result<T, String> {
    match a.get(k) {
        None => Ok(default),
        Some(v) => v.parse().map_err(|_| format!("bad --{k} {v}")),
    }
}

fn udp_config(a: &Args) -> Result<UdpConfig, String> {
    let mut cfg = UdpConfig::default();
    cfg.port = arg(a, "port", cfg.port)?;
    cfg.group = arg(a, "group", cfg.group)?;
    Ok(cfg)
}

fn println_json(v: Value) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{v}");
    let _ = out.flush();
}

fn cmd_udp_echo(a: &Args) -> Result<(), String> {
    let mut bus = UdpMulticastBus::open(udp_config(a)?).map_err(|e| e.to_string())?;
    let count: u64 = arg(a, "count", 8)?;
    let timeout = Duration::from_secs_f64(arg(a, "timeout-s", 10.0)?);
    println_json(json!({"ready": true, "own": bus.own_address().to_string()}));
    let deadline = bus.now() + timeout;
    let mut n = 0;
    while n < count {
        let Some(f) = bus.recv_until(deadline).map_err(|e| e.to_string())? else {
            return Err(format!("timeout after {n} frames"));
        };
        n += 1;
        println_json(json!({"rx": frame_json(&f)}));
        let reply = if f.err {
            let mut d = f.data;
            d.reverse();
            CanFrame::error(f.id, d)
        } else if f.rtr {
            let bytes: Vec<u8> = (0..f.dlc).collect();
            CanFrame::new(f.id, &bytes).map_err(|e| e.to_string())?
        } else {
            let mut p = f.payload().to_vec();
            p.reverse();
            CanFrame::new(f.id ^ 0x400, &p).map_err(|e| e.to_string())?
        };
        bus.send(&reply).map_err(|e| e.to_string())?;
    }
    let s = bus.stats();
    println_json(json!({"done": n, "own_dropped": s.own_dropped, "malformed": s.malformed}));
    Ok(())
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

fn cmd_host(a: &Args) -> Result<ExitCode, String> {
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
        signal_hook::flag::register(sig, Arc::clone(&stop)).map_err(|e| e.to_string())?;
    }
    let codec = Codec::default();
    let mut bus = UdpMulticastBus::open(udp_config(a)?).map_err(|e| e.to_string())?;
    let cycles: u64 = arg(a, "cycles", 200)?;
    let period_ms: u16 = arg(a, "period-ms", 3)?;
    let wd_periods: u32 = arg(a, "watchdog-periods", 10)?;
    let hold_gain: f64 = arg(a, "hold-gain", 0.0)?;
    let max_s: f64 = arg(a, "max-seconds", 30.0)?;
    let max_step: f64 = arg(a, "max-step-rad", 0.0)?;
    let hs = HandshakeConfig {
        codec,
        reply_timeout: Duration::from_millis(arg(a, "reply-timeout-ms", 500)?),
        periods: Periods::position_only(period_ms),
        ..HandshakeConfig::default()
    };
    let info = match startup::identify(&mut bus, &hs) {
        Ok(i) => i,
        Err(e) => {
            let r = safe_stop(&mut bus, &codec);
            println_json(json!({"stop_reason": "handshake", "error": e.to_string(),
                "safe_stop_sent": r.sent}));
            return Ok(ExitCode::from(2));
        }
    };
    println_json(json!({"hand": {
        "hw": info.info.hw_version, "fw": info.info.fw_version, "hand": info.info.hand,
        "serial": info.serial_string()}}));
    let started = startup::start(&mut bus, &hs).map_err(|e| e.to_string())?;
    let period = Duration::from_millis(u64::from(period_ms));
    let mut wd = Watchdog::new(period, wd_periods, started);
    let mut session = HandSession::new(SessionConfig {
        codec,
        max_step_rad: (max_step > 0.0).then_some(max_step),
        ..SessionConfig::default()
    });
    let torque = TorqueMap::default();
    let mut target: Option<[f64; 16]> = None;
    let mut latencies = Vec::new();
    let mut max_duty = 0i16;
    let end = started + Duration::from_secs_f64(max_s);
    let reason: StopReason = loop {
        if stop.load(Ordering::Relaxed) || bus.now() > end {
            break StopReason::Requested;
        }
        if let Err(r) = wd.check(bus.now()) {
            break r;
        }
        let deadline = wd.deadline().min(bus.now() + Duration::from_millis(50));
        let f = match bus.recv_until(deadline) {
            Ok(Some(f)) => f,
            Ok(None) => continue,
            Err(_) => break StopReason::WriteFailure,
        };
        match session.on_frame(&f) {
            Some(Event::Fault(r)) => break r,
            Some(Event::Cycle(c)) => {
                wd.feed(c.completed_at);
                let q0 = *target.get_or_insert(c.q_rad);
                let tau: [f64; 16] = std::array::from_fn(|j| hold_gain * (q0[j] - c.q_rad[j]));
                let cmd = match torque.to_duty(&tau) {
                    Ok(c) => c,
                    Err(_) => break StopReason::ControllerFailure,
                };
                max_duty = max_duty.max(
                    cmd.duty
                        .iter()
                        .flatten()
                        .map(|d| d.abs())
                        .max()
                        .unwrap_or(0),
                );
                let mut failed = false;
                for m in cmd.messages() {
                    if bus.send(&codec.encode(&m)).is_err() {
                        failed = true;
                    }
                }
                if failed {
                    break StopReason::WriteFailure;
                }
                latencies.push((bus.now() - c.completed_at).as_secs_f64() * 1e6);
                if session.counters().cycles >= cycles {
                    break StopReason::Requested;
                }
            }
            None => {}
        }
    };
    let report = safe_stop(&mut bus, &codec);
    latencies.sort_by(f64::total_cmp);
    let c = session.counters();
    let kind = match reason {
        StopReason::FeedbackTimeout { .. } => "feedback_timeout",
        StopReason::FeedbackTooFast { .. } => "feedback_too_fast",
        StopReason::BusError(_) => "bus_error",
        StopReason::StatusFault(_) => "status_fault",
        StopReason::ConfigSeen => "config_seen",
        StopReason::ControllerFailure => "controller_failure",
        StopReason::WriteFailure => "write_failure",
        StopReason::Requested => {
            if stop.load(Ordering::Relaxed) {
                "signal"
            } else {
                "requested"
            }
        }
    };
    let tripped_after_ms = match reason {
        StopReason::FeedbackTimeout {
            last_complete,
            noticed_at,
        } => json!((noticed_at - last_complete).as_secs_f64() * 1e3),
        _ => Value::Null,
    };
    println_json(json!({
        "stop_reason": kind,
        "detail": reason.to_string(),
        "watchdog_timeout_ms": wd.timeout().as_secs_f64() * 1e3,
        "tripped_after_ms": tripped_after_ms,
        "cycles": c.cycles, "corrupt": c.corrupt, "implausible": c.implausible,
        "incomplete": c.incomplete, "error_frames": c.error_frames, "foreign": c.foreign,
        "missed_cycles": wd.missed_cycles(),
        "max_duty": max_duty,
        "latency_us": {"p50": percentile(&latencies, 0.5), "p99": percentile(&latencies, 0.99),
                        "max": latencies.last().copied().unwrap_or(0.0)},
        "safe_stop_complete": report.complete(),
    }));
    Ok(if report.complete() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(3)
    })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let codec = Codec::default();
    let rest = args.get(2..).unwrap_or(&[]);
    let res = match args.get(1).map(String::as_str) {
        Some("golden") => return cmd_golden(&codec),
        Some("decode") => return cmd_decode(&codec),
        Some("udp-echo") => parse_args(rest).and_then(|a| cmd_udp_echo(&a).map(|_| ExitCode::SUCCESS)),
        Some("host") => parse_args(rest).and_then(|a| cmd_host(&a)),
        _ => Err("usage: allegro-frames golden | decode | udp-echo [--port P] [--count N] | host [--port P] [--cycles N] ...".into()),
    };
    match res {
        Ok(c) => c,
        Err(e) => {
            eprintln!("allegro-frames: {e}");
            ExitCode::FAILURE
        }
    }
}
