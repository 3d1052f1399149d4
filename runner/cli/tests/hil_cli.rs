//! `grasp-runner hil` hardening (issue 24): input files that are FIFOs, outputs
//! that cannot be written, distinct exit statuses, `--realtime` / `--cpu` and
//! their refusals. No hand is needed: every case ends before the handshake, or
//! (the exit-status cases) at a handshake nobody answers. Each child runs under
//! a timeout that only turns a hang into a failure.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const HANG: Duration = Duration::from_secs(60);

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn real_map() -> String {
    repo()
        .join("examples/hil/allegro_joint_map.toml")
        .display()
        .to_string()
}

fn paper_map() -> String {
    repo()
        .join("examples/hil/paper_sim_joint_map.toml")
        .display()
        .to_string()
}

/// A UDP port of this test process's own (nobody answers on it).
fn silent_port(k: u32) -> String {
    format!("udp:{}", 40000 + (std::process::id() % 3000) * 8 + k)
}

use common::Out;

/// Runs the runner; kills it and fails if it does not end within [`HANG`]
/// (its output to files in a directory of its own, [`common::run_bounded`]).
fn run_cmd(mut cmd: Command) -> Out {
    let d = tempfile::tempdir().unwrap();
    common::run_bounded(&mut cmd, d.path(), "grasp-runner", HANG)
}

fn hil(args: &[&str]) -> Out {
    let mut c = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
    c.arg("hil").args(args).current_dir(repo());
    run_cmd(c)
}

fn mkfifo(p: &Path) {
    let c = std::ffi::CString::new(p.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "mkfifo");
}

/// `--joint-map`, `--scenario` and `--out` as a FIFO blocked for ever in `open`
/// (and the first SIGTERM was swallowed there); a device or a directory as input
/// is refused as well. All before anything is sent.
#[test]
fn fifo_and_device_paths_are_refused_before_anything_is_opened() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("x.fifo");
    mkfifo(&fifo);
    let f = fifo.display().to_string();
    let d = dir.path().display().to_string();
    let bus = silent_port(0);
    let hold = ["--bus", &bus, "--controller", "builtin:hold"];
    let pm = paper_map();
    let paper = [&hold[..], &["--joint-map", &pm]].concat();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        ([&hold[..], &["--joint-map", &f]].concat(), "joint map"),
        (
            [&hold[..], &["--joint-map", "/dev/zero"]].concat(),
            "joint map",
        ),
        ([&hold[..], &["--joint-map", &d]].concat(), "joint map"),
        ([&paper[..], &["--scenario", &f]].concat(), "scenario"),
        (
            [&paper[..], &["--scenario", "/dev/zero"]].concat(),
            "scenario",
        ),
        ([&paper[..], &["--scenario", &d]].concat(), "scenario"),
        ([&hold[..], &["--out", &f]].concat(), "--out"),
    ];
    for (args, what) in cases {
        let o = hil(&args);
        assert_eq!(o.code, Some(1), "{args:?}: {}", o.stderr);
        assert!(
            o.stderr.contains("not a regular file") && o.stderr.contains(what),
            "{args:?}: {}",
            o.stderr
        );
        assert!(o.stdout.is_empty(), "{args:?}: a run started: {}", o.stdout);
    }
}

/// `--out /dev/full` was accepted (the run went on and its recording was lost);
/// now refused before the bus is opened, naming the file.
#[test]
fn an_output_that_cannot_be_written_is_refused_before_the_run() {
    let bus = silent_port(1);
    let o = hil(&[
        "--bus",
        &bus,
        "--controller",
        "builtin:hold",
        "--joint-map",
        &real_map(),
        "--out",
        "/dev/full",
    ]);
    assert_eq!(o.code, Some(1), "{}{}", o.stdout, o.stderr);
    assert!(
        o.stderr.contains("--out /dev/full")
            && (o.stderr.contains("cannot write") || o.stderr.contains("not a regular file")),
        "{}",
        o.stderr
    );
    assert!(o.stdout.is_empty(), "a run started: {}", o.stdout);
}

/// Exit status 2 meant both "handshake refused" and "bad argument"; the
/// handshake now has its own status (5), 2 stays clap's usage error.
#[test]
fn handshake_refusal_and_usage_errors_have_distinct_statuses() {
    let bus = silent_port(2);
    let o = hil(&[
        "--bus",
        &bus,
        "--controller",
        "builtin:hold",
        "--joint-map",
        &real_map(),
        "--reply-timeout-ms",
        "50",
    ]);
    assert_eq!(o.code, Some(5), "{}{}", o.stdout, o.stderr);
    assert!(
        o.stdout.contains("\"stop_reason\":\"handshake\""),
        "{}",
        o.stdout
    );
    for args in [
        &["--period-ms", "0"][..],
        &["--no-such-option"],
        &["--rt-priority", "50"], // needs --realtime
        &["--realtime", "--rt-priority", "0"],
        &["--realtime", "--rt-priority", "100"],
    ] {
        let o = hil(args);
        assert_eq!(o.code, Some(2), "{args:?}: {}", o.stderr);
        assert!(o.stderr.contains("error:"), "{args:?}: {}", o.stderr);
    }
}

/// The joint map's values outside their physical bounds (docs/hil.md), and a
/// builtin:hold gain beyond them, were accepted.
#[test]
fn out_of_range_values_are_refused_before_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(paper_map()).unwrap();
    let bus = silent_port(3);
    for (from, to, needle) in [
        (
            "duty_per_nm = 1200.0",
            "duty_per_nm = 1e300",
            "torque.duty_per_nm",
        ),
        ("torque = 100.0", "torque = 1e-300", "scale.torque"),
        (
            "kp_nm_per_rad = 0.6",
            "kp_nm_per_rad = 1e308",
            "kp_nm_per_rad",
        ),
    ] {
        assert!(text.contains(from));
        let p = dir.path().join("map.toml");
        std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
        let ps = p.display().to_string();
        let o = hil(&[
            "--bus",
            &bus,
            "--controller",
            "builtin:hold",
            "--joint-map",
            &ps,
        ]);
        assert_eq!(o.code, Some(1), "{to}: {}{}", o.stdout, o.stderr);
        assert!(o.stderr.contains(needle), "{to}: {}", o.stderr);
        assert!(o.stdout.is_empty(), "{to}: a run started");
    }
    let o = hil(&[
        "--bus",
        &bus,
        "--controller",
        "builtin:hold",
        "--joint-map",
        &real_map(),
        "--set",
        "kp=1e308",
    ]);
    assert_eq!(o.code, Some(1), "{}{}", o.stdout, o.stderr);
    assert!(o.stderr.contains("--set kp"), "{}", o.stderr);
}

/// `--cpu` naming a CPU the process may not use is refused, naming it.
#[test]
fn cpu_affinity_outside_the_allowed_set_is_refused() {
    let bus = silent_port(4);
    let o = hil(&[
        "--bus",
        &bus,
        "--controller",
        "builtin:hold",
        "--joint-map",
        &real_map(),
        "--cpu",
        "100000",
    ]);
    assert_eq!(o.code, Some(1), "{}{}", o.stdout, o.stderr);
    assert!(
        o.stderr.contains("--cpu 100000") && o.stderr.contains("allowed"),
        "{}",
        o.stderr
    );
    assert!(o.stdout.is_empty());
}

/// `--realtime` without the rights: the child drops CAP_SYS_NICE (or
/// CAP_IPC_LOCK) from its bounding set and its rtprio (memlock) limit before
/// exec, so even root lacks the right; the refusal is fatal (exit 1, nothing
/// sent) and says what is needed.
#[test]
fn realtime_without_the_right_is_refused_with_what_it_needs() {
    const CAP_IPC_LOCK: libc::c_ulong = 14;
    const CAP_SYS_NICE: libc::c_ulong = 23;
    for (cap, res, limit, needle) in [
        (CAP_SYS_NICE, libc::RLIMIT_RTPRIO, 0, "CAP_SYS_NICE"),
        (CAP_IPC_LOCK, libc::RLIMIT_MEMLOCK, 4096, "CAP_IPC_LOCK"),
    ] {
        let bus = silent_port(5);
        let mut c = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
        c.args([
            "hil",
            "--bus",
            &bus,
            "--controller",
            "builtin:hold",
            "--joint-map",
            &real_map(),
            "--realtime",
        ])
        .current_dir(repo());
        // SAFETY: only async-signal-safe calls between fork and exec.
        unsafe {
            c.pre_exec(move || {
                // EPERM/EINVAL here (not root, no such cap) leave the cap absent anyway
                libc::prctl(libc::PR_CAPBSET_DROP, cap, 0, 0, 0);
                let r = libc::rlimit {
                    rlim_cur: limit,
                    rlim_max: limit,
                };
                if libc::setrlimit(res, &r) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
        let o = run_cmd(c);
        assert_eq!(o.code, Some(1), "{needle}: {}{}", o.stdout, o.stderr);
        assert!(
            o.stderr.contains("--realtime") && o.stderr.contains(needle),
            "{}",
            o.stderr
        );
        assert!(o.stdout.is_empty(), "a run started: {}", o.stdout);
    }
}

/// A SIGTERM while the handshake waits for a hand that never answers: the wait
/// went on for every reply timeout (3 x `--reply-timeout-ms`, here an hour);
/// now the run stops at once with the signal's status and says so.
#[test]
fn sigterm_during_the_handshake_stops_at_once() {
    let bus = silent_port(6);
    let mut child = Command::new(env!("CARGO_BIN_EXE_grasp-runner"))
        .args([
            "hil",
            "--bus",
            &bus,
            "--controller",
            "builtin:hold",
            "--joint-map",
            &real_map(),
            "--reply-timeout-ms",
            "3600000",
        ])
        .current_dir(repo())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // give it time to reach the handshake (a delay, not an assertion)
    std::thread::sleep(Duration::from_millis(500));
    // SAFETY: signalling our own child.
    assert_eq!(unsafe { libc::kill(child.id() as i32, libc::SIGTERM) }, 0);
    let t = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t.elapsed() > HANG {
            let _ = child.kill();
            panic!("SIGTERM during the handshake did not end the run within {HANG:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{err}");
    assert!(err.contains("stopped by SIGTERM"), "{err}");
    // (on a slow machine the signal may come before the bus is opened)
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("\"stop_reason\":\"signal\"") || err.contains("before the first frame"),
        "{out}"
    );
}
