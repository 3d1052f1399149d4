//! Issue 24, the runner's inputs: every scenario path through the plant's checked
//! reader (FIFO, `/dev/zero`, a directory, a file over the limit and invalid UTF-8
//! refused, none of them opened for reading), the replay page's inputs (named
//! errors, bounded reads, escaped and cut values, the controller's ranges), `run`
//! interrupted by SIGINT/SIGTERM (a partial file that says so), a closed stdout, and
//! an FMI 2.0 FMU given to `run`.
//!
//! Every child runs under a timeout that turns a hang into a failure (a hang, not a
//! slow run: the timeouts are tens of seconds for commands that take milliseconds).
#![allow(clippy::unwrap_used)]

mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const HANG: Duration = Duration::from_secs(60);

fn runner() -> Command {
    Command::new(env!("CARGO_BIN_EXE_grasp-runner"))
}

use common::Out;

/// [`common::wait_bounded`] with this file's [`HANG`].
fn wait(child: Child, what: &str, dir: &Path) -> Out {
    common::wait_bounded(child, what, dir, HANG)
}

/// Runs `grasp-runner args` in `dir` under the timeout, output to files there.
fn run_in(dir: &Path, args: &[&str]) -> Out {
    common::run_bounded(
        runner().args(args).current_dir(dir),
        dir,
        &format!("grasp-runner {args:?}"),
        HANG,
    )
}

fn mkfifo(p: &Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo {}", p.display());
}

/// The five kinds of input the checked reader refuses, with a word of the reason.
fn bad_inputs(d: &Path) -> Vec<(&'static str, PathBuf, &'static str)> {
    let fifo = d.join("fifo.toml");
    mkfifo(&fifo);
    let dir = d.join("a-directory.toml");
    std::fs::create_dir_all(&dir).unwrap();
    let big = d.join("big.toml");
    std::fs::write(&big, vec![b'#'; (1 << 20) + 10]).unwrap();
    let bin = d.join("binary.toml");
    std::fs::write(&bin, b"name = \"x\"\n\xff\xfe\n").unwrap();
    vec![
        ("FIFO", fifo, "not a regular file"),
        (
            "/dev/zero",
            PathBuf::from("/dev/zero"),
            "not a regular file",
        ),
        ("directory", dir, "not a regular file"),
        ("over the limit", big, "limit"),
        ("invalid UTF-8", bin, "UTF-8"),
    ]
}

#[test]
fn run_refuses_scenario_paths_that_are_not_bounded_regular_text_files() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let d = tempfile::tempdir().unwrap();
    for (kind, path, why) in bad_inputs(d.path()) {
        let o = run_in(
            d.path(),
            &[
                "run",
                "--controller",
                c.to_str().unwrap(),
                "--plant",
                p.to_str().unwrap(),
                "--scenario",
                path.to_str().unwrap(),
                "--t-end",
                "0.01",
                "--out",
                "none",
            ],
        );
        assert_ne!(o.code, Some(0), "{kind}: accepted");
        assert!(
            o.stderr.contains(path.to_str().unwrap()) && o.stderr.contains(why),
            "{kind}: the error does not name the path and why: {}",
            o.stderr
        );
    }
}

#[test]
fn replay_refuses_inputs_that_are_not_bounded_regular_files() {
    let d = tempfile::tempdir().unwrap();
    let csv = d.path().join("rec.csv");
    std::fs::write(&csv, "time,tick\n0,0\n").unwrap();
    for (kind, path, why) in bad_inputs(d.path()) {
        let p = path.to_str().unwrap();
        // a recording may be larger than a scenario: over its own limit (sparse)
        let big_csv = d.path().join("big.csv");
        let f = std::fs::File::create(&big_csv).unwrap();
        f.set_len(grasp_master::input::MAX_RECORDING_BYTES + 1)
            .unwrap();
        let csv_path = if why == "limit" {
            big_csv.to_str().unwrap()
        } else {
            p
        };
        for args in [
            vec!["replay", csv_path, "-o", "page.html"],
            vec!["replay", "rec.csv", "--scenario", p, "-o", "page.html"],
            vec!["replay", "rec.csv", "--joint-map", p, "-o", "page.html"],
        ] {
            let o = run_in(d.path(), &args);
            assert_ne!(o.code, Some(0), "{kind} {args:?}: accepted");
            let p = if args[1] == csv_path { csv_path } else { p };
            assert!(
                o.stderr.contains(p) && o.stderr.contains(why),
                "{kind} {args:?}: the error does not name the path and why: {}",
                o.stderr
            );
            assert!(!d.path().join("page.html").exists());
        }
    }
}

/// A short recording of `run` (the replay tests' input), or `None` without FMUs.
fn recording(d: &Path) -> Option<String> {
    let (c, p) = common::pair()?;
    let o = run_in(
        d,
        &[
            "run",
            "--controller",
            c.to_str().unwrap(),
            "--plant",
            p.to_str().unwrap(),
            "--t-end",
            "0.03",
            "--out",
            "rec.csv",
        ],
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    Some(std::fs::read_to_string(d.join("rec.csv")).unwrap())
}

#[test]
fn replay_errors_name_the_input_and_line_and_echo_nothing_raw() {
    let d = tempfile::tempdir().unwrap();
    let Some(text) = recording(d.path()) else {
        return;
    };
    let d = d.path();
    let lines: Vec<&str> = text.lines().collect();
    let write = |name: &str, body: &[u8]| {
        std::fs::write(d.join(name), body).unwrap();
        name.to_owned()
    };
    // a byte-order mark (a spreadsheet's export) is not part of the first column
    let bom = write(
        "bom.csv",
        &[b"\xef\xbb\xbf".as_slice(), text.as_bytes()].concat(),
    );
    let o = run_in(d, &["replay", &bom, "-o", "bom.html"]);
    assert_eq!(o.code, Some(0), "BOM: {}", o.stderr);

    let mut cases: Vec<(String, String)> = Vec::new();
    let mut bad = |name: &str, body: Vec<u8>, expect: &str| {
        cases.push((write(name, &body), expect.to_owned()));
    };
    let mut utf = text.as_bytes().to_vec();
    let third = lines[0].len() + lines[1].len() + 2;
    utf[third + 1] = 0xff;
    bad("utf.csv", utf, "utf.csv:3: not UTF-8");
    let ragged = format!("{}\n{}\n1,2,3\n", lines[0], lines[1]);
    bad("ragged.csv", ragged.into_bytes(), "ragged.csv:3: 3 values");
    let first = lines[0].split(',').next().unwrap();
    let dup = format!("{},{first}\n{},0\n", lines[0], lines[1]);
    bad("dup.csv", dup.into_bytes(), "appears twice");
    let esc = format!("{}\n\u{1b}[2J\u{1b}]0;owned\u{7},{}\n", lines[0], lines[1]);
    bad("esc.csv", esc.into_bytes(), "esc.csv:2");
    let huge = format!("{}\n{}{}\n", lines[0], "9".repeat(5 << 20), "x");
    bad("huge.csv", huge.into_bytes(), "huge.csv:2");
    for (name, expect) in cases {
        let o = run_in(d, &["replay", &name, "-o", "x.html"]);
        assert_ne!(o.code, Some(0), "{name}: accepted");
        assert!(
            o.stderr.contains(&expect),
            "{name}: wanted {expect:?} in {}",
            o.stderr
        );
        assert!(
            !o.stderr.contains('\u{1b}') && !o.stderr.contains('\u{7}'),
            "{name}: control characters echoed: {:?}",
            o.stderr
        );
        assert!(
            o.stderr.len() < 4096,
            "{name}: {} bytes of error",
            o.stderr.len()
        );
    }
    // outputs: a full device and a directory are errors naming the page
    std::fs::create_dir_all(d.join("pages")).unwrap();
    for (out, expect) in [("/dev/full", "/dev/full"), ("pages", "pages")] {
        let o = run_in(d, &["replay", "rec.csv", "-o", out]);
        assert_ne!(o.code, Some(0), "-o {out}: accepted");
        assert!(o.stderr.contains(expect), "-o {out}: {}", o.stderr);
    }
    // the controller's ranges; an epsilon in the file name like --epsilon's
    std::fs::copy(d.join("rec.csv"), d.join("law2-proposed-eps1e999-x.csv")).unwrap();
    for args in [
        vec!["replay", "law2-proposed-eps1e999-x.csv"],
        vec!["replay", "rec.csv", "--epsilon", "inf"],
        vec!["replay", "rec.csv", "--epsilon", "-1"],
        vec!["replay", "rec.csv", "--law", "7"],
        vec!["replay", "rec.csv", "--mu-hat", "0"],
        vec!["replay", "rec.csv", "--alpha", "100"],
        vec!["replay", "rec.csv", "--alpha", "-0.1"],
        vec!["replay", "rec.csv", "--mu", "0"],
        vec!["replay", "rec.csv", "--tangent-rotation", "4"],
    ] {
        let o = run_in(d, &args);
        assert_ne!(o.code, Some(0), "{args:?}: accepted");
        let flag = args.get(2).copied().unwrap_or("eps1e999");
        assert!(o.stderr.contains(flag), "{args:?}: {}", o.stderr);
    }
    let o = run_in(
        d,
        &[
            "replay", "rec.csv", "--alpha", "0.1", "--mu-hat", "0.9", "-o", "ok.html",
        ],
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(d.join("ok.html").is_file() && o.stdout.contains("ok.html"));
}

fn wait_for_rows(p: &Path, child: &mut Child) {
    let t = Instant::now();
    while std::fs::metadata(p).map_or(0, |m| m.len()) < 200_000 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before the signal"
        );
        assert!(t.elapsed() < HANG, "no rows in {}", p.display());
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn sigint_and_sigterm_finish_the_row_and_leave_a_file_marked_partial() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let d = tempfile::tempdir().unwrap();
    let d = d.path();
    for (sig, code) in [("INT", 130), ("TERM", 143)] {
        let out = d.join(format!("{sig}.csv"));
        let partial = d.join(format!("{sig}.csv.partial"));
        let mut child = runner()
            .args(["run", "--t-end", "100000", "--controller"])
            .arg(&c)
            .arg("--plant")
            .arg(&p)
            .arg("--out")
            .arg(&out)
            .stdout(std::fs::File::create(d.join(".stdout")).unwrap())
            .stderr(std::fs::File::create(d.join(".stderr")).unwrap())
            .spawn()
            .unwrap();
        wait_for_rows(&partial, &mut child);
        let ok = Command::new("kill")
            .args([format!("-{sig}"), child.id().to_string()])
            .status()
            .unwrap()
            .success();
        assert!(ok);
        let o = wait(child, &format!("SIG{sig}"), d);
        assert_eq!(o.code, Some(code), "SIG{sig}: {:?} {}", o.signal, o.stderr);
        assert!(
            o.stderr.contains(&format!("interrupted by SIG{sig}"))
                && o.stderr.contains(partial.to_str().unwrap()),
            "{}",
            o.stderr
        );
        assert!(!out.exists(), "an interrupted run wrote {}", out.display());
        let text = std::fs::read_to_string(&partial).unwrap();
        assert!(text.ends_with('\n'), "the last row is cut");
        let n = text.lines().next().unwrap().split(',').count();
        assert!(
            text.lines().all(|l| l.split(',').count() == n),
            "a row is cut"
        );
        assert!(text.lines().count() > 100);
    }
    // a complete run: the file under its name, no partial left
    let out = d.join("done.csv");
    let o = run_in(
        d,
        &[
            "run",
            "--controller",
            c.to_str().unwrap(),
            "--plant",
            p.to_str().unwrap(),
            "--t-end",
            "0.03",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    assert!(out.is_file() && !d.join("done.csv.partial").exists());
}

#[test]
fn a_closed_stdout_ends_the_run_quietly_not_with_a_panic() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let d = tempfile::tempdir().unwrap();
    let mut child = runner()
        .args(["run", "--t-end", "0.03", "--out", "none", "--controller"])
        .arg(&c)
        .arg("--plant")
        .arg(&p)
        .stdout(Stdio::piped())
        .stderr(std::fs::File::create(d.path().join(".stderr")).unwrap())
        .spawn()
        .unwrap();
    // `| head -0`: the reader is gone before the first line
    drop(child.stdout.take());
    let o = wait(child, "run with a closed stdout", d.path());
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    assert_ne!(o.code, Some(101), "{}", o.stderr);
    assert!(
        o.signal == Some(13) || o.code == Some(0),
        "{:?} {:?}",
        o.code,
        o.signal
    );
}

#[test]
fn an_fmi2_fmu_given_to_run_is_named_as_such() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let fmi2 = c.parent().unwrap().join("fmi2");
    let (c2, p2) = (
        fmi2.join("BlindGraspController.fmu"),
        fmi2.join("HandObjectPlant.fmu"),
    );
    if !c2.is_file() || !p2.is_file() {
        eprintln!("SKIPPED: no FMI 2.0 build in {}", fmi2.display());
        return;
    }
    let d = tempfile::tempdir().unwrap();
    // through the FMU cache too, with the FMI 2.0 archives already extracted in it
    // (the version is then read from the entry, not the archive)
    let cache = d.path().join("cache");
    for f in [&c2, &p2] {
        assert!(grasp_fmi::fmu_cache::import(f, &cache).is_err());
        assert!(grasp_fmi::fmu_cache::key(f).is_ok_and(|k| cache.join(k).is_dir()));
    }
    for through_cache in [false, true] {
        for (flag, args) in [
            ("--controller", [c2.to_str().unwrap(), p.to_str().unwrap()]),
            ("--plant", [c.to_str().unwrap(), p2.to_str().unwrap()]),
        ] {
            let mut cmd = runner();
            cmd.args([
                "run",
                "--controller",
                args[0],
                "--plant",
                args[1],
                "--out",
                "none",
            ])
            .current_dir(d.path())
            .env_remove(grasp_fmi::fmu_cache::ENV);
            if through_cache {
                cmd.env(grasp_fmi::fmu_cache::ENV, &cache);
            }
            let o = common::run_bounded(&mut cmd, d.path(), "grasp-runner run (FMI 2.0)", HANG);
            assert_ne!(o.code, Some(0));
            assert!(
                o.stderr.contains(flag)
                    && o.stderr.contains("FMI 2.0")
                    && o.stderr.contains("FMI 3.0"),
                "{flag}, through the cache {through_cache}: {}",
                o.stderr
            );
            assert!(!o.stderr.contains("SimpleType"), "{}", o.stderr);
        }
    }
}

/// A run that fails before its first row (here a parameter the controller
/// refuses at initialisation) leaves neither the output nor an empty
/// `<out>.partial` behind.
#[test]
fn a_run_failing_before_its_first_row_leaves_no_partial_file() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let d = tempfile::tempdir().unwrap();
    let o = run_in(
        d.path(),
        &[
            "run",
            "--controller",
            c.to_str().unwrap(),
            "--plant",
            p.to_str().unwrap(),
            "--set",
            "epsilon=-1",
            "--out",
            "x.csv",
        ],
    );
    assert_ne!(o.code, Some(0), "{}", o.stderr);
    assert!(o.stderr.contains("epsilon"), "{}", o.stderr);
    assert!(!d.path().join("x.csv").exists());
    assert!(
        !d.path().join("x.csv.partial").exists(),
        "an empty x.csv.partial was left behind"
    );
}
