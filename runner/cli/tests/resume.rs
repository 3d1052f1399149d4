//! `grasp-runner run --save-state DIR --at T` and `--resume DIR` in separate
//! processes: the rows of a split run are bytes of the uninterrupted run's, and a
//! state of another FMU, FMU version, option set, or a damaged one is refused
//! naming which. Skips while the packaged FMUs are missing (REQUIRE_FMUS=1: fail).
#![allow(clippy::unwrap_used)]

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A scratch directory holding copies of both FMUs (their hashes stay fixed
/// while `target/fmu` is rebuilt).
fn scratch(name: &str) -> Option<PathBuf> {
    let c = common::fmu("BlindGraspController")?;
    let p = common::fmu("HandObjectPlant")?;
    let d = std::env::temp_dir().join(format!("grasp-resume-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::copy(c, d.join("BlindGraspController.fmu")).unwrap();
    std::fs::copy(p, d.join("HandObjectPlant.fmu")).unwrap();
    Some(d)
}

/// `run` in `d` with the options of the test run (the proposed law on the paper
/// hold, 500 ticks; `extra` may give another `--fmu-dir`, `--t-end` or `--law`)
/// and `extra`.
fn run(d: &Path, extra: &[&str]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
    c.current_dir(d).env_remove("GRASP_RUNNER_FMU_CACHE").args([
        "run",
        "--set",
        "joint_limit_tolerance=-1",
    ]);
    for (flag, value) in [("--fmu-dir", "."), ("--t-end", "1.5"), ("--law", "2")] {
        if !extra.contains(&flag) {
            c.args([flag, value]);
        }
    }
    c.args(extra).output().unwrap()
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "stdout: {}\nstderr: {}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The error of a run that must fail, with the words it must contain.
fn refused(o: &Output, words: &[&str]) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "accepted; stderr: {err}");
    for w in words {
        assert!(err.contains(w), "`{w}` not in: {err}");
    }
}

/// The header and the rows of a CSV, as bytes per line.
fn lines(p: &Path) -> (String, Vec<String>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut it = text.lines().map(str::to_owned);
    let header = it.next().unwrap();
    (header, it.collect())
}

#[test]
fn a_run_split_across_processes_records_the_same_bytes() {
    let Some(d) = scratch("split") else { return };
    ok(&run(&d, &["--out", "full.csv"]));
    // process 1: ticks 0..250, states saved at tick 250 (t = 0.75)
    let o = run(
        &d,
        &["--out", "a.csv", "--save-state", "st1", "--at", "0.75"],
    );
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("saved the FMU states at tick 250"));
    // process 2: resumed at 250, saves again at 400 (a chain)
    ok(&run(
        &d,
        &[
            "--out",
            "b.csv",
            "--resume",
            "st1",
            "--save-state",
            "st2",
            "--at",
            "1.2",
        ],
    ));
    // process 3: from 400 to the end
    let o = run(&d, &["--out", "c.csv", "--resume", "st2"]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("resumed at tick 400"));

    let (h, full) = lines(&d.join("full.csv"));
    assert_eq!(full.len(), 501);
    let (ha, a) = lines(&d.join("a.csv"));
    let (hb, b) = lines(&d.join("b.csv"));
    let (hc, c) = lines(&d.join("c.csv"));
    assert_eq!((&ha, &hb, &hc), (&h, &h, &h));
    assert_eq!((a.len(), b.len(), c.len()), (250, 150, 101));
    assert!(c[0].starts_with("1.2,400,"), "{}", &c[0][..20]);
    assert!(a == full[..250], "rows before the save differ");
    assert!(
        b == full[250..400],
        "rows of the first resumed segment differ"
    );
    assert!(c == full[400..], "rows of the last segment differ");
    // the manifest says where the states are
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("st1/manifest.json")).unwrap()).unwrap();
    assert_eq!(m["tick"], 250);
    assert_eq!(m["rows_recorded"], 250);
    assert_eq!(m["controller"]["model_identifier"], "BlindGraspController");
    assert_eq!(m["plant"]["model_identifier"], "HandObjectPlant");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn save_times_off_the_grid_or_beyond_t_end_are_refused() {
    let Some(d) = scratch("at") else { return };
    for (at, words) in [
        ("0.7501", &["--at 0.7501", "not on the tick grid"][..]),
        ("2", &["--at 2", "beyond t_end"][..]),
        ("0", &["--at 0", "first tick"][..]),
        ("nan", &["--at"][..]),
    ] {
        let o = run(&d, &["--out", "none", "--save-state", "st", "--at", at]);
        refused(&o, words);
        assert!(!d.join("st/manifest.json").exists(), "{at}: saved anyway");
    }
    // each needs the other
    refused(
        &run(&d, &["--out", "none", "--at", "0.75"]),
        &["--save-state"],
    );
    refused(
        &run(&d, &["--out", "none", "--save-state", "st"]),
        &["--at"],
    );
    // a save directory that is a file
    std::fs::write(d.join("file"), b"x").unwrap();
    refused(
        &run(
            &d,
            &["--out", "none", "--save-state", "file", "--at", "0.75"],
        ),
        &["--save-state file", "not a directory"],
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// Saves at 0.75 into `d/st` and returns the manifest's path.
fn saved(d: &Path) -> PathBuf {
    ok(&run(
        d,
        &["--out", "none", "--save-state", "st", "--at", "0.75"],
    ));
    d.join("st/manifest.json")
}

/// `--resume st` killed after `seconds` (a hang becomes a failure).
fn resume_within(d: &Path, seconds: u64) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
    c.current_dir(d)
        .env_remove("GRASP_RUNNER_FMU_CACHE")
        .args(["run", "--set", "joint_limit_tolerance=-1", "--fmu-dir", "."])
        .args([
            "--t-end", "1.5", "--law", "2", "--out", "none", "--resume", "st",
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped());
    let mut child = c.spawn().unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed().as_secs() > seconds {
            let _ = child.kill();
            panic!("--resume hung on a FIFO");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

fn edit_manifest(path: &Path, f: impl FnOnce(&mut serde_json::Value)) {
    let mut m: serde_json::Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    f(&mut m);
    std::fs::write(path, serde_json::to_vec_pretty(&m).unwrap()).unwrap();
}

fn fnv(bytes: &[u8]) -> String {
    grasp_jobs::resume::fnv1a64_hex(bytes)
}

#[test]
fn other_options_and_other_fmu_files_are_refused_naming_which() {
    let Some(d) = scratch("options") else { return };
    saved(&d);
    let resume = |extra: &[&str]| {
        let mut a = vec!["--out", "r.csv", "--resume", "st"];
        a.extend_from_slice(extra);
        run(&d, &a)
    };
    refused(
        &resume(&["--set", "Kf=11"]),
        &[
            "--resume st",
            "other options",
            "controller parameters (--set)",
        ],
    );
    refused(
        &resume(&["--plant-set", "mu=0.5"]),
        &["plant parameters (--plant-set)"],
    );
    refused(
        &resume(&["--t-end", "2"]),
        &["t_end: saved 1.5, this run 2"],
    );
    refused(
        &resume(&["--law", "1"]),
        &["law: saved Some(2), this run Some(1)"],
    );
    refused(
        &resume(&["--friction-enforced", "true"]),
        &["friction_enforced"],
    );
    refused(&resume(&["--scenario", "paper-sim"]), &["scenario"]);
    // another version of the plant FMU: same name, other bytes
    let other = d.join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::copy(
        d.join("BlindGraspController.fmu"),
        other.join("BlindGraspController.fmu"),
    )
    .unwrap();
    let mut plant = std::fs::read(d.join("HandObjectPlant.fmu")).unwrap();
    plant.extend_from_slice(b"\0");
    std::fs::write(other.join("HandObjectPlant.fmu"), plant).unwrap();
    refused(
        &resume(&["--fmu-dir", "other"]),
        &["the plant state was saved from another FMU file or version"],
    );
    // no CSV rows were written by any refused run
    assert!(!d.join("r.csv").exists() || lines(&d.join("r.csv")).1.is_empty());
    // and the same options resume
    ok(&resume(&[]));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn damaged_foreign_and_other_version_states_are_refused() {
    let Some(d) = scratch("damaged") else { return };
    let m = saved(&d);
    let pristine = std::fs::read(&m).unwrap();
    let state = d.join("st/controller.fmustate");
    let good = std::fs::read(&state).unwrap();
    let resume = || run(&d, &["--out", "none", "--resume", "st"]);

    // one byte flipped: the manifest's hash catches it, naming the file
    let mut bad = good.clone();
    bad[good.len() / 2] ^= 0x40;
    std::fs::write(&state, &bad).unwrap();
    refused(
        &resume(),
        &["controller state controller.fmustate", "damaged"],
    );

    // the same bytes with a manifest that agrees: the FMU refuses them and its
    // reason reaches the user
    edit_manifest(&m, |v| v["controller"]["state_hash"] = fnv(&bad).into());
    refused(
        &resume(),
        &[
            "controller state controller.fmustate",
            "fmi3DeserializeFMUState",
            "returned Error:",
        ],
    );
    std::fs::write(&state, &good).unwrap();
    std::fs::write(&m, &pristine).unwrap();

    // the plant's state given as the controller's: refused by the FMU
    let plant = std::fs::read(d.join("st/plant.fmustate")).unwrap();
    std::fs::write(&state, &plant).unwrap();
    edit_manifest(&m, |v| {
        v["controller"]["state_hash"] = fnv(&plant).into();
        v["controller"]["state_size"] = plant.len().into();
    });
    refused(
        &resume(),
        &[
            "controller state controller.fmustate",
            "fmi3DeserializeFMUState",
        ],
    );
    std::fs::write(&state, &good).unwrap();
    std::fs::write(&m, &pristine).unwrap();

    // a state of another FMU, another FMU version, another manifest version
    edit_manifest(&m, |v| {
        v["controller"]["model_identifier"] = "HandObjectPlant".into()
    });
    refused(
        &resume(),
        &["the controller state is of FMU HandObjectPlant"],
    );
    std::fs::write(&m, &pristine).unwrap();
    edit_manifest(&m, |v| v["plant"]["instantiation_token"] = "{0}".into());
    refused(
        &resume(),
        &["the plant state is of another version of HandObjectPlant"],
    );
    std::fs::write(&m, &pristine).unwrap();
    edit_manifest(&m, |v| v["version"] = 2.into());
    refused(&resume(), &["manifest.json: version Some(2)"]);
    std::fs::write(&m, b"{\"format\": ").unwrap();
    refused(&resume(), &["manifest.json is not JSON"]);
    std::fs::remove_file(&m).unwrap();
    refused(&resume(), &["--resume st", "manifest"]);
    // a FIFO as the manifest or a state file is refused, not opened (no hang)
    std::fs::write(&m, &pristine).unwrap();
    for fifo in [&m, &state] {
        std::fs::remove_file(fifo).unwrap();
        assert!(Command::new("mkfifo").arg(fifo).status().unwrap().success());
        refused(&resume_within(&d, 60), &["not a regular file"]);
        std::fs::remove_file(fifo).unwrap();
        std::fs::write(&m, &pristine).unwrap();
        std::fs::write(&state, &good).unwrap();
    }
    refused(
        &run(&d, &["--out", "none", "--resume", "missing"]),
        &["--resume missing", "not a directory"],
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// Ticks that reject their inputs (a joint beyond its limits: status 21, here
/// from t = 1.5 s on with the default `joint_limit_tolerance`) compute no task
/// frame: `task_state`/`task_error` keep the committed outputs, which the FMU
/// state carries, so a run resumed among them records the same bytes (they showed
/// the law's scratch, 0 after a restore, before).
#[test]
fn a_run_resumed_among_rejected_ticks_records_the_same_bytes() {
    let Some(d) = scratch("rejected") else { return };
    let go = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_grasp-runner"))
            .current_dir(&d)
            .env_remove("GRASP_RUNNER_FMU_CACHE")
            .args(["run", "--fmu-dir", ".", "--t-end", "1.8", "--law", "2"])
            .args(extra)
            .output()
            .unwrap()
    };
    ok(&go(&["--out", "full.csv"]));
    ok(&go(&[
        "--out",
        "a.csv",
        "--save-state",
        "st",
        "--at",
        "1.56",
    ]));
    // (the resumed segment alone is mostly rejected ticks, which the runner reports
    // as an error after writing its recording)
    let _ = go(&["--out", "b.csv", "--resume", "st"]);
    let (h, full) = lines(&d.join("full.csv"));
    let col = h
        .split(',')
        .position(|c| c == "controller.solver_status")
        .unwrap();
    let rejected_after_save = full[520..]
        .iter()
        .filter(|r| r.split(',').nth(col) == Some("21"))
        .count();
    assert!(
        rejected_after_save > 0,
        "the scenario no longer rejects ticks after t = 1.56 s: the test needs another case"
    );
    let (_, a) = lines(&d.join("a.csv"));
    let (_, b) = lines(&d.join("b.csv"));
    assert!(a == full[..520], "rows before the save differ");
    for (k, (x, y)) in b.iter().zip(&full[520..]).enumerate() {
        assert_eq!(x, y, "row of tick {} differs after the resume", 520 + k);
    }
    assert_eq!(b.len(), full.len() - 520);
    let _ = std::fs::remove_dir_all(&d);
}
