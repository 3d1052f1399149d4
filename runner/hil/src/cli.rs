//! `grasp-runner hil`: the command line of the HIL runner ([`crate`]).
#![deny(clippy::unwrap_used)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

use allegro_can::protocol::{Codec, DeviceId};
use allegro_can::startup::InfoCheck;
use allegro_can::transport::Transport;
use allegro_can::transport::socketcan::SocketCanBus;
use allegro_can::transport::udp::{UdpConfig, UdpMulticastBus};
use serde_json::{Value, json};

use grasp_fmi::{ControllerConfig, ControllerFmu, Fmu3Cs, LoadOptions};
use grasp_master::{HandDims, Result, RunnerError, SampledController};

use crate::map::{JointMap, JointMapFile, MAX_KD_NMS_PER_RAD, MAX_KP_NM_PER_RAD};
use crate::scenario::ScenarioCheck;
use crate::{
    HilControllerFmu, HilOptions, HilReport, HilStop, HoldController, LatencyStats,
    SolverStatusCheck, run_hil,
};

/// Checks `--bus` without opening it (before anything else runs).
pub fn check_bus_spec(spec: &str) -> Result<()> {
    let err = |e: &str| RunnerError::Config(format!("--bus {spec}: {e}"));
    if spec == "udp" {
        return Ok(());
    }
    if let Some(port) = spec.strip_prefix("udp:") {
        return match port.parse::<u16>() {
            Ok(p) if p != 0 => Ok(()),
            _ => Err(err("the port must be 1..=65535")),
        };
    }
    if let Some(iface) = spec.strip_prefix("socketcan:") {
        if iface.is_empty() {
            return Err(err("socketcan needs an interface, e.g. socketcan:can0"));
        }
        // off Linux: refused here, before any file is read
        #[cfg(not(target_os = "linux"))]
        return Err(err(allegro_can::transport::socketcan::LINUX_ONLY));
        #[cfg(target_os = "linux")]
        return Ok(());
    }
    Err(err("expected udp, udp:PORT or socketcan:IFACE"))
}

/// Open `--bus`.
pub fn open_bus(spec: &str) -> Result<Box<dyn Transport>> {
    let err = |e: String| RunnerError::Config(format!("--bus {spec}: {e}"));
    if spec == "udp" {
        let b = UdpMulticastBus::open(UdpConfig::default()).map_err(|e| err(e.to_string()))?;
        return Ok(Box::new(b));
    }
    if let Some(port) = spec.strip_prefix("udp:") {
        let port: u16 = port
            .parse()
            .ok()
            .filter(|p| *p != 0)
            .ok_or_else(|| err("the port must be 1..=65535".into()))?;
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

pub const HIL_LONG_ABOUT: &str = "\
Hardware in the loop: the controller FMU drives an Allegro Hand v4 over CAN
(docs/hil.md). Everything (joint map, scenario, FMU parameters, the --out path)
is checked before the first frame; then flush, SERVO_OFF, INFORMATION (checked),
SERIAL, SET_PERIOD, SERVO_ON, one controller tick per complete position set, and
the safe stop (zero torque, period 0, servo off) on every exit: end of --duration
(hand time), Ctrl-C/SIGTERM (a second signal kills), watchdog (no position set for
--periods-timeout periods, or position frames that are replayed, duplicated or
arrive faster than the hand's period allows), CAN error frames, STATUS faults,
controller failure (fmi3 error, non-finite tau, solver_status not in --solver-ok),
write failure, panic. Prints one JSON report line (stop reason, cycles, missed
cycles, latency last position frame -> last torque frame p50/p99/max).

Exit status: 0 completed, 1 configuration error (nothing was sent), 2 usage
error (bad or missing argument, nothing was sent), 3 fault stop, 4 safe stop
incomplete, 5 handshake refused, 6 the run ended but the --out recording could
not be written, 130 / 143 stopped by SIGINT / SIGTERM (safe stop sent).

--realtime: SCHED_FIFO at --rt-priority (80) and mlockall; --cpu N pins the loop
to CPU N. Each is refused (exit 1, nothing sent) when the process lacks the right.

builtin:hold (as --controller) holds the first pose: --set kp=.. --set kd=..
(finite, >= 0, FMU units; 0 by default; at most 20 N m/rad and 1 N m s/rad on
the bus, i.e. times scale.torque).";

/// Exit statuses of `grasp-runner hil` (docs/hil.md).
pub mod exit {
    /// `--cycles` / `--duration` reached.
    pub const COMPLETED: u8 = 0;
    /// A configuration error before the first frame (nothing was sent).
    pub const CONFIG: u8 = 1;
    /// A usage error found by the argument parser (clap's own status).
    pub const USAGE: u8 = 2;
    /// A fault stop (watchdog, bus, STATUS, controller, write failure, panic).
    pub const FAULT: u8 = 3;
    /// The safe stop could not be sent completely.
    pub const SAFE_STOP_INCOMPLETE: u8 = 4;
    /// The hand did not answer the handshake, or its answer was refused.
    pub const HANDSHAKE: u8 = 5;
    /// The run ended (safe stop sent) but the `--out` recording was not written.
    pub const RECORDING: u8 = 6;
    /// Stopped by a signal: 128 + the signal number (130 SIGINT, 143 SIGTERM).
    pub const SIGNAL_BASE: u8 = 128;
}

/// `grasp-runner hil` options.
#[derive(Debug, clap::Args)]
#[command(long_about = HIL_LONG_ABOUT)]
pub struct HilArgs {
    /// The bus: udp (python-can udp_multicast on 127.0.0.1:43113), udp:PORT
    /// (1..=65535) or socketcan:IFACE
    #[arg(long, value_name = "BUS", default_value = "udp")]
    pub bus: String,
    /// The controller FMU, or builtin:hold [default: BlindGraspController.fmu in
    /// the default FMU directory, see `grasp-runner --help`]
    #[arg(long, value_name = "FMU|builtin:hold")]
    pub controller: Option<String>,
    /// The joint map [default: examples/hil/allegro_joint_map.toml, from the current
    /// directory or else the source tree]
    #[arg(long, value_name = "FILE")]
    pub joint_map: Option<PathBuf>,
    /// Scenario (name or file) whose gravity and object are checked against the map
    #[arg(long, value_name = "NAME|FILE")]
    pub scenario: Option<String>,
    /// The hand's CAN device id
    #[arg(long, value_name = "0..3", default_value_t = 0)]
    pub device_id: u8,
    /// The tactile sensor's device id
    #[arg(long, value_name = "0..3", default_value_t = 0)]
    pub tactile_id: u8,
    /// Position report period [ms]
    #[arg(long, value_name = "MS", default_value_t = 3, value_parser = clap::value_parser!(u16).range(1..))]
    pub period_ms: u16,
    /// Watchdog: periods without a complete position set before the safe stop
    #[arg(long, value_name = "N", default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..))]
    pub periods_timeout: u32,
    /// Run this long in hand time [s]
    #[arg(long, value_name = "S", conflicts_with = "cycles", value_parser = positive_seconds)]
    pub duration: Option<f64>,
    /// Run this many cycles
    #[arg(long, value_name = "N")]
    pub cycles: Option<u64>,
    /// The controller's law (0/1/2 or a name)
    #[arg(long, value_name = "N|NAME", value_parser = law_arg)]
    pub law: Option<grasp_law::LawKind>,
    /// A controller parameter (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = assignment_arg)]
    pub sets: Vec<(String, String)>,
    /// Track r = x(0) + Δr, x(0) the controller's task state at its first tick with
    /// valid contacts (set before that tick's torque is read; the report gives x(0) and
    /// r). Sets hold_initial_pose=false; not with --set reference / hold_initial_pose
    #[arg(long, value_name = "DX,DY,DZ,DPHI,DTHETA,DPSI", value_parser = delta_arg, allow_hyphen_values = true)]
    pub reference_delta: Option<[f64; 6]>,
    /// Expected hand side
    #[arg(long, value_name = "right|left", value_parser = hand_arg)]
    pub hand: Option<u8>,
    /// Lowest accepted firmware version (decimal or 0x hex)
    #[arg(long, value_name = "0xVVVV", value_parser = fw_arg)]
    pub min_fw: Option<u16>,
    /// Timeout of the INFORMATION / SERIAL replies [ms]
    #[arg(long, value_name = "MS", default_value_t = 200)]
    pub reply_timeout_ms: u64,
    /// solver_status codes that let the loop go on, or `any`
    #[arg(long, value_name = "0,1,2|any", default_value = "0,1,2", value_parser = solver_ok_arg)]
    pub solver_ok: SolverOk,
    /// Recording CSV (created before SERVO_ON: a bad path sends nothing)
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Print latency percentiles to stderr
    #[arg(long)]
    pub report_latency: bool,
    /// Spin on the bus instead of sleeping between frames (udp only): lower
    /// latency (warm caches at every tick), one core at 100 %
    #[arg(long)]
    pub busy_poll: bool,
    /// Real-time scheduling for the loop: SCHED_FIFO at --rt-priority and
    /// mlockall(MCL_CURRENT | MCL_FUTURE); refused (nothing sent) without the right
    /// (CAP_SYS_NICE or an rtprio limit, CAP_IPC_LOCK or a memlock limit)
    #[arg(long)]
    pub realtime: bool,
    /// SCHED_FIFO priority with --realtime
    #[arg(long, value_name = "1..99", default_value_t = 80, requires = "realtime",
          value_parser = clap::value_parser!(u8).range(1..=99))]
    pub rt_priority: u8,
    /// Pin the loop to this CPU (sched_setaffinity); refused if the CPU is not
    /// available to the process
    #[arg(long, value_name = "N")]
    pub cpu: Option<usize>,
}

/// What `--realtime` / `--cpu` set (for the report).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RealtimeApplied {
    pub fifo_priority: Option<u8>,
    pub mlockall: bool,
    pub cpu: Option<usize>,
}

#[cfg(target_os = "linux")]
fn errno_text(e: &std::io::Error) -> String {
    match e.raw_os_error() {
        Some(libc::EPERM) => format!("{e} (EPERM)"),
        Some(libc::EINVAL) => format!("{e} (EINVAL)"),
        Some(libc::ENOMEM) => format!("{e} (ENOMEM)"),
        _ => e.to_string(),
    }
}

/// CPUs this process may run on (sched_getaffinity).
#[cfg(target_os = "linux")]
fn allowed_cpus() -> Vec<usize> {
    // SAFETY: a zeroed cpu_set_t is a valid empty set; the size is its own.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut set) != 0 {
            return Vec::new();
        }
        (0..libc::CPU_SETSIZE as usize)
            .filter(|&c| libc::CPU_ISSET(c, &set))
            .collect()
    }
}

/// Apply `--cpu` and `--realtime` to the calling thread (the loop's). Each part
/// the user asked for and the process may not have is an error naming the right
/// it needs: the user asked for it explicitly, so running without it would give
/// figures that are not what was asked for.
#[cfg(target_os = "linux")]
pub fn apply_realtime(realtime: bool, priority: u8, cpu: Option<usize>) -> Result<RealtimeApplied> {
    let mut done = RealtimeApplied::default();
    if let Some(c) = cpu {
        let allowed = allowed_cpus();
        if c >= libc::CPU_SETSIZE as usize || !allowed.contains(&c) {
            return Err(RunnerError::Config(format!(
                "--cpu {c}: not a CPU this process may run on (allowed: {allowed:?})"
            )));
        }
        // SAFETY: a zeroed cpu_set_t is a valid empty set; c < CPU_SETSIZE.
        let rc = unsafe {
            let mut set: libc::cpu_set_t = std::mem::zeroed();
            libc::CPU_SET(c, &mut set);
            libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set)
        };
        if rc != 0 {
            let e = std::io::Error::last_os_error();
            return Err(RunnerError::Config(format!(
                "--cpu {c}: sched_setaffinity refused: {}",
                errno_text(&e)
            )));
        }
        done.cpu = Some(c);
    }
    if realtime {
        // SAFETY: mlockall takes flags only.
        if unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) } != 0 {
            let e = std::io::Error::last_os_error();
            return Err(RunnerError::Config(format!(
                "--realtime: mlockall(MCL_CURRENT | MCL_FUTURE) refused: {}: needs \
                 CAP_IPC_LOCK or a memlock limit above the process size (ulimit -l, \
                 memlock in /etc/security/limits.conf)",
                errno_text(&e)
            )));
        }
        done.mlockall = true;
        let param = libc::sched_param {
            sched_priority: i32::from(priority),
        };
        // SAFETY: a valid sched_param; pid 0 = the calling thread.
        if unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } != 0 {
            let e = std::io::Error::last_os_error();
            // SAFETY: undo the lock taken above (flags only).
            unsafe { libc::munlockall() };
            return Err(RunnerError::Config(format!(
                "--realtime: SCHED_FIFO priority {priority} refused: {}: needs \
                 CAP_SYS_NICE or an rtprio limit >= {priority} (ulimit -r, rtprio in \
                 /etc/security/limits.conf); lower it with --rt-priority",
                errno_text(&e)
            )));
        }
        done.fifo_priority = Some(priority);
    }
    Ok(done)
}

/// Off Linux there is no SCHED_FIFO, mlockall or sched_setaffinity: `--cpu` and
/// `--realtime` are refused (nothing sent), naming what they need.
#[cfg(not(target_os = "linux"))]
pub fn apply_realtime(realtime: bool, priority: u8, cpu: Option<usize>) -> Result<RealtimeApplied> {
    let _ = priority;
    if let Some(c) = cpu {
        return Err(RunnerError::Config(format!(
            "--cpu {c}: sched_setaffinity is Linux-only; run without --cpu"
        )));
    }
    if realtime {
        return Err(RunnerError::Config(
            "--realtime: SCHED_FIFO and mlockall are Linux-only; run without --realtime".into(),
        ));
    }
    Ok(RealtimeApplied::default())
}

/// Opens `--out` for the recording, before anything is sent: an existing path that
/// is not a regular file (a FIFO would block in `open`, a device such as
/// `/dev/full` fails only when written) is refused, and one byte is written and
/// truncated away so a full or read-only file system fails here, naming the file.
pub fn open_hil_output(path: &std::path::Path) -> Result<std::fs::File> {
    let bad = |what: String| RunnerError::Config(format!("--out {}: {what}", path.display()));
    if let Ok(meta) = std::fs::metadata(path)
        && !meta.is_file()
        && !meta.is_dir()
    {
        return Err(bad(
            "not a regular file (a FIFO or a device is refused)".into()
        ));
    }
    let mut f = grasp_master::record::create_output_file(path)?;
    f.write_all(b"#")
        .and_then(|_| f.flush())
        .and_then(|_| f.set_len(0))
        .map_err(|e| bad(format!("cannot write: {e}")))?;
    Ok(f)
}

/// `--solver-ok`: the accepted codes, or None for any.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SolverOk(pub Option<Vec<i32>>);

fn solver_ok_arg(v: &str) -> std::result::Result<SolverOk, String> {
    if v == "any" {
        return Ok(SolverOk(None));
    }
    v.split(',')
        .map(|s| s.trim().parse::<i32>().map_err(|_| format!("bad code {s}")))
        .collect::<std::result::Result<Vec<_>, _>>()
        .map(|c| SolverOk(Some(c)))
}

fn positive_seconds(v: &str) -> std::result::Result<f64, String> {
    let d: f64 = v.parse().map_err(|_| format!("not a number: {v}"))?;
    if d.is_finite() && d > 0.0 {
        Ok(d)
    } else {
        Err(format!("must be > 0 s, got {v}"))
    }
}

fn law_arg(v: &str) -> std::result::Result<grasp_law::LawKind, String> {
    grasp_law::parse(v).map_err(|e| e.to_string())
}

fn assignment_arg(v: &str) -> std::result::Result<(String, String), String> {
    grasp_master::input::parse_assignment(v).map_err(|e| e.to_string())
}

fn delta_arg(v: &str) -> std::result::Result<[f64; 6], String> {
    let xs = v
        .split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("not a finite number: {s}"))
        })
        .collect::<std::result::Result<Vec<_>, _>>()?;
    <[f64; 6]>::try_from(xs.as_slice())
        .map_err(|_| format!("6 values (m, m, m, rad, rad, rad), got {}", xs.len()))
}

fn hand_arg(v: &str) -> std::result::Result<u8, String> {
    match v {
        "right" | "0" => Ok(0),
        "left" | "1" => Ok(1),
        _ => Err(format!("right|left, got {v}")),
    }
}

fn fw_arg(v: &str) -> std::result::Result<u16, String> {
    let (t, radix) = match v.strip_prefix("0x") {
        Some(t) => (t, 16),
        None => (v, 10),
    };
    u16::from_str_radix(t, radix).map_err(|_| format!("bad version {v}"))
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

/// Run `grasp-runner hil`; returns the process exit status.
pub fn cmd_hil(cli: HilArgs) -> Result<u8> {
    // Signals first: from here on Ctrl-C / SIGTERM raise the flag (a second
    // one terminates the process at once).
    let stop = Arc::new(AtomicBool::new(false));
    let which = Arc::new(AtomicUsize::new(0));
    #[cfg(not(windows))]
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&stop))?;
        signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize)?;
        signal_hook::flag::register(sig, Arc::clone(&stop))?;
    }
    // Windows: Ctrl-C / Ctrl-Break as SIGINT (grasp_master::ctrl_c: signal-hook's
    // SIGINT does not work under wine); a second one ends the process with 130
    #[cfg(windows)]
    let _ctrl_c = {
        let (stop, which) = (Arc::clone(&stop), Arc::clone(&which));
        grasp_master::ctrl_c::on_ctrl_c(move || {
            which.store(grasp_master::ctrl_c::SIGINT as usize, Ordering::SeqCst);
            stop.store(true, Ordering::SeqCst);
        })?
    };
    let signal_status = || {
        let n = which.load(Ordering::SeqCst);
        exit::SIGNAL_BASE.saturating_add(u8::try_from(n).unwrap_or(0))
    };
    let signal_name = || match which.load(Ordering::SeqCst) as i32 {
        signal_hook::consts::SIGINT => "SIGINT",
        _ => "SIGTERM",
    };
    // 0. the bus spec (a configuration error, not a failed session)
    check_bus_spec(&cli.bus)?;
    // 1. the files, before anything else (the output too: a bad --out costs no run)
    let joint_map = cli
        .joint_map
        .clone()
        .unwrap_or_else(|| grasp_master::project_path("examples/hil/allegro_joint_map.toml"));
    let controller_path = cli.controller.clone().unwrap_or_else(|| {
        grasp_master::default_fmu_dir()
            .join(grasp_fmi::CONTROLLER_FMU)
            .display()
            .to_string()
    });
    let out_file = match &cli.out {
        Some(p) => Some(open_hil_output(p)?),
        None => None,
    };
    let map = JointMap::load(&joint_map)?;
    let period_s = f64::from(cli.period_ms) / 1e3;
    let scenario = match &cli.scenario {
        Some(s) => {
            // the plant FMU beside the controller FMU (else in the default FMU
            // directory) reads the scenario for the check
            let plant_fmu = if controller_path == "builtin:hold" {
                grasp_master::default_fmu_dir().join(grasp_fmi::PLANT_FMU)
            } else {
                Path::new(&controller_path).with_file_name(grasp_fmi::PLANT_FMU)
            };
            let sc = ScenarioCheck::load(s, &plant_fmu)?;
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
    if cli.reference_delta.is_some() {
        if controller_path == "builtin:hold" {
            return Err(RunnerError::Config(
                "--reference-delta needs the controller FMU, not builtin:hold".into(),
            ));
        }
        if let Some((k, _)) = cli
            .sets
            .iter()
            .find(|(k, _)| k == "reference" || k == "hold_initial_pose")
        {
            return Err(RunnerError::Config(format!(
                "--reference-delta sets the reference itself: drop --set {k}"
            )));
        }
    }
    let mut controller: Box<dyn SampledController> = if controller_path == "builtin:hold" {
        let (mut kp, mut kd) = (0.0, 0.0);
        for (k, v) in &cli.sets {
            let x: f64 = v
                .parse()
                .map_err(|_| RunnerError::Config(format!("--set {k}: not a number: {v}")))?;
            let ts = map.torque_scale;
            let (max, unit) = match k.as_str() {
                "kp" => (MAX_KP_NM_PER_RAD * ts, "N m/rad"),
                "kd" => (MAX_KD_NMS_PER_RAD * ts, "N m s/rad"),
                _ => (f64::INFINITY, ""),
            };
            if x.abs() > max {
                return Err(RunnerError::Config(format!(
                    "builtin:hold --set {k}: at most {max} {unit} in FMU units \
                     ({} on the bus x scale.torque {ts}), got {x:e}",
                    max / ts
                )));
            }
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
        Box::new(HoldController::try_new(dims, period_s, kp, kd)?)
    } else {
        let path = PathBuf::from(&controller_path);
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
            law: cli.law.map(grasp_law::fmu_value),
            overrides,
        };
        let mut inner = ControllerFmu::from_fmu(fmu, &cfg)?;
        if let Some(delta) = cli.reference_delta {
            inner.set_relative_reference(delta)?;
        }
        Box::new(HilControllerFmu::new(
            inner,
            SolverStatusCheck {
                ok: cli.solver_ok.0.clone(),
            },
        )?)
    };
    // 3. real-time scheduling of this thread (the loop's), then the bus
    let rt = apply_realtime(cli.realtime, cli.rt_priority, cli.cpu)?;
    if stop.load(Ordering::SeqCst) {
        eprintln!(
            "grasp-runner hil: stopped by {} before the first frame (nothing sent)",
            signal_name()
        );
        return Ok(signal_status());
    }
    let mut bus = open_bus(&cli.bus)?;
    if cli.busy_poll {
        bus.set_busy_poll(true)
            .map_err(|e| RunnerError::Config(format!("--busy-poll on --bus {}: {e}", cli.bus)))?;
    }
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
    // the report first: a failed write of the recording must not lose it
    let mut line = report_json(&report);
    if cli.realtime || cli.cpu.is_some() {
        line["realtime"] = json!({"sched_fifo_priority": rt.fifo_priority,
                                  "mlockall": rt.mlockall, "cpu": rt.cpu});
    }
    if cli.reference_delta.is_some() {
        line["reference"] = match controller.latched_reference() {
            Some((x0, r)) => json!({"x0": x0, "r": r}),
            None => Value::Null,
        };
    }
    println_json(&line);
    let mut recording_failed = false;
    if let (Some(path), Some(rec), Some(f)) = (&cli.out, &report.recording, out_file) {
        drop(f);
        if let Err(e) = rec.write_csv(path) {
            eprintln!(
                "grasp-runner hil: the recording {} was not written: {e} (the safe stop was sent)",
                path.display()
            );
            recording_failed = true;
        }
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
    if report.stop == HilStop::Signal {
        eprintln!(
            "grasp-runner hil: stopped by {} after {} cycles; safe stop {}",
            signal_name(),
            report.cycles,
            if report.safe_stop_complete {
                "sent"
            } else {
                "INCOMPLETE"
            }
        );
    }
    Ok(if !report.safe_stop_complete {
        exit::SAFE_STOP_INCOMPLETE
    } else {
        match report.stop {
            HilStop::Completed if recording_failed => exit::RECORDING,
            HilStop::Completed => exit::COMPLETED,
            HilStop::Signal => signal_status(),
            HilStop::Handshake(_) => exit::HANDSHAKE,
            _ => exit::FAULT,
        }
    })
}
