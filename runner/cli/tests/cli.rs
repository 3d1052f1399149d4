//! The `grasp-runner` command line (hardening items 4, 9, 10): help on every
//! subcommand, bad values refused before anything runs, output paths checked
//! before a run or SERVO_ON, `--bus udp:0` a configuration error, and a long run
//! with `--out none` that streams in constant memory.
#![allow(clippy::unwrap_used)]

mod common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn runner() -> Command {
    Command::new(env!("CARGO_BIN_EXE_grasp-runner"))
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = runner().args(args).output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn every_subcommand_prints_help() {
    for sub in ["paper", "run", "hil"] {
        let (code, out, err) = run(&[sub, "--help"]);
        assert_eq!(code, 0, "{sub}: {err}");
        assert!(out.contains("Usage: grasp-runner"), "{sub}: {out}");
    }
    let (_, out, _) = run(&["run", "--help"]);
    assert!(out.contains("CONFIG FILE"), "{out}");
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    for sub in ["paper", "run", "hil"] {
        assert!(out.contains(sub));
    }
}

#[test]
fn bad_values_are_configuration_errors() {
    for args in [
        &["paper", "--mu", "nan"][..],
        &["run", "--mu", "nan", "--out", "none"],
        &["run", "--t-end", "-1", "--out", "none"],
        &["run", "--law", "7", "--out", "none"],
        &["hil", "--bus", "udp:0"],
        &["hil", "--periods-timeout", "0"],
        &["run", "--config", "/dev/zero"],
        &["run", "--config", "/nonexistent/x.toml"],
    ] {
        let t = Instant::now();
        let (code, _, err) = run(args);
        assert_ne!(code, 0, "{args:?} must fail");
        assert!(!err.is_empty(), "{args:?}: no message");
        assert!(t.elapsed() < Duration::from_secs(30), "{args:?} took long");
    }
    let (code, _, err) = run(&["hil", "--bus", "udp:0"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("port"), "{err}");
    let (_, _, err) = run(&["run", "--config", "/dev/zero"]);
    assert!(err.contains("not a regular file"), "{err}");
    // hil --reference-delta: six finite numbers, the FMU's law, not with --set reference
    for (args, needle) in [
        (&["hil", "--reference-delta", "0,0,0,0,0.1"][..], "6 values"),
        (
            &["hil", "--reference-delta", "0,0,0,0,0,nan"],
            "not a finite number",
        ),
        (
            &[
                "hil",
                "--controller",
                "builtin:hold",
                "--reference-delta",
                "0,0,0,0,0,0.1",
            ],
            "needs the controller FMU",
        ),
        (
            &[
                "hil",
                "--controller",
                "/nonexistent.fmu",
                "--reference-delta",
                "-0.01,0,0,0,0,0",
                "--set",
                "reference=0",
            ],
            "drop --set reference",
        ),
    ] {
        let (code, out, err) = run(args);
        assert_ne!(code, 0, "{args:?} must fail");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(out.is_empty(), "nothing may run: {out}");
    }
}

#[test]
fn a_directory_as_out_is_refused_before_the_run() {
    let d = std::env::temp_dir().join(format!("grasp-runner-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let ds = d.display().to_string();
    // run: refused before the FMUs are even loaded (no FMU directory needed)
    let (code, _, err) = run(&["run", "--fmu-dir", "/nonexistent", "--out", &ds]);
    assert_ne!(code, 0);
    assert!(err.contains("is a directory"), "{err}");
    // hil: refused before the bus is opened (so nothing, SERVO_ON included, is sent)
    let (code, out, err) = run(&["hil", "--controller", "builtin:hold", "--out", &ds]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("is a directory"), "{err}");
    assert!(out.is_empty(), "nothing may run: {out}");
    // builtin:hold refuses a NaN gain
    let (code, _, err) = run(&["hil", "--controller", "builtin:hold", "--set", "kp=nan"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("kp"), "{err}");
}

fn rss_kib(pid: u32) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    s.lines()
        .find(|l| l.starts_with("VmRSS:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

#[test]
fn a_very_long_run_streams_in_constant_memory() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let mut child = runner()
        .args([
            "run",
            "--controller",
            c.to_str().unwrap(),
            "--plant",
            p.to_str().unwrap(),
            "--law",
            "0",
            "--friction-enforced",
            "true",
            "--t-end",
            "1e5",
            "--out",
            "none",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The old runner preallocated rows × columns (26 GB for 1e5 s) and aborted at
    // once; now memory stays flat while ticks go by.
    std::thread::sleep(Duration::from_secs(3));
    let a = rss_kib(child.id());
    std::thread::sleep(Duration::from_secs(4));
    let b = rss_kib(child.id());
    let still_running = child.try_wait().unwrap().is_none();
    let _ = child.kill();
    let out = child.wait_with_output().unwrap();
    assert!(
        still_running,
        "the run ended early: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (a, b) = (a.unwrap(), b.unwrap());
    assert!(b < 400 * 1024, "RSS {b} KiB");
    assert!(b <= a + 16 * 1024, "RSS grew from {a} to {b} KiB");
}

/// The summary of `run` judges slip against the plant's μ: its `mu` parameter when
/// `--plant-set mu=...` gives one (>= 0), else the scenario's; `--mu` overrides both.
/// (The summary used the scenario's μ whatever the plant was given.)
#[test]
fn the_summary_judges_against_the_plants_mu() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let (c, p) = (c.to_string_lossy(), p.to_string_lossy());
    let mu_of = |extra: &[&str]| {
        let mut args = vec![
            "run",
            "--controller",
            &*c,
            "--plant",
            &*p,
            "--t-end",
            "0.01",
            "--out",
            "none",
        ];
        args.extend_from_slice(extra);
        let (code, out, err) = run(&args);
        assert_eq!(code, 0, "{extra:?}: {err}");
        let line = out.lines().find(|l| l.starts_with("contact 1:")).unwrap();
        let at = line.find("(mu ").unwrap() + 4;
        line[at..line[at..].find(')').unwrap() + at].to_owned()
    };
    assert_eq!(mu_of(&[]), "0.9");
    assert_eq!(mu_of(&["--plant-set", "mu=0.5"]), "0.5");
    assert_eq!(mu_of(&["--plant-set", "mu=-1"]), "0.9");
    assert_eq!(mu_of(&["--plant-set", "mu=0.5", "--mu", "0.8"]), "0.8");
}

/// An Enumeration parameter is set by an item's name as by its value; a name of
/// no item is refused, listing the items. (`--set tangent_reference=task_normal`
/// was refused as "not a list of i64".)
#[test]
fn an_enumeration_is_set_by_its_items_name() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let (c, p) = (c.to_string_lossy(), p.to_string_lossy());
    let dir = tempfile::tempdir().unwrap();
    let csv_of = |value: &str| {
        let out = dir.path().join(format!("{value}.csv"));
        let set = format!("tangent_reference={value}");
        let out_s = out.to_string_lossy();
        let (code, _, err) = run(&[
            "run",
            "--controller",
            &c,
            "--plant",
            &p,
            "--t-end",
            "0.006",
            "--set",
            &set,
            "--out",
            &out_s,
        ]);
        (code, err, std::fs::read(&out).unwrap_or_default())
    };
    let (code, err, by_name) = csv_of("task_normal");
    assert_eq!(code, 0, "{err}");
    let (code, err, by_value) = csv_of("1");
    assert_eq!(code, 0, "{err}");
    assert_eq!(by_name, by_value, "task_normal and 1 run differently");
    let (code, err, palm) = csv_of("palm");
    assert_eq!(code, 0, "{err}");
    assert_ne!(
        palm, by_value,
        "the setting changed nothing the run records"
    );
    let (code, err, _) = csv_of("grasp");
    assert_ne!(code, 0);
    assert!(
        err.contains("`grasp` is neither an integer nor an item of TangentReference")
            && err.contains("palm = 0, task_normal = 1"),
        "{err}"
    );
}
