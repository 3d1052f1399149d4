//! Issue 24, item 3: every option of every subcommand either takes effect or is
//! refused with a message. The cases are `tests/common/option_cases.rs` (the
//! binary's unit test checks, through clap's introspection, that every option has
//! one); this test runs each and checks what it must show. Each child runs under a
//! timeout that turns a hang into a failure.
#![allow(clippy::unwrap_used)]

mod common;

#[path = "common/option_cases.rs"]
mod option_cases;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use option_cases::{CASES, Expect};

const HANG: Duration = Duration::from_secs(120);

fn run(d: &Path, argv: &[String]) -> (Option<i32>, String, String) {
    let mut c = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
    c.args(argv).current_dir(d);
    let o = common::run_bounded(&mut c, d, &format!("{argv:?}"), HANG);
    (o.code, o.stdout, o.stderr)
}

#[test]
fn every_option_takes_effect_or_is_refused_with_a_message() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    assert!(
        Command::new("mkfifo")
            .arg(d.join("fifo"))
            .status()
            .unwrap()
            .success()
    );
    std::fs::write(d.join("cfg.toml"), "t_end = 0.02\nout = \"cfg.csv\"\n").unwrap();
    let fill = |s: &str| {
        s.replace("{D}", d.to_str().unwrap())
            .replace("{C}", c.to_str().unwrap())
            .replace("{P}", p.to_str().unwrap())
            .replace("{FMU_DIR}", c.parent().unwrap().to_str().unwrap())
    };
    let rec: Vec<String> = [
        "run",
        "--controller",
        "{C}",
        "--plant",
        "{P}",
        "--t-end",
        "0.05",
        "--out",
        "rec.csv",
    ]
    .iter()
    .map(|a| fill(a))
    .collect();
    let (code, _, err) = run(d, &rec);
    assert_eq!(code, Some(0), "the recording: {err}");
    let mut failures = Vec::new();
    for (sub, opt, argv, expect) in CASES {
        let argv: Vec<String> = argv.iter().map(|a| fill(a)).collect();
        let (code, out, err) = run(d, &argv);
        let what = format!("{sub} {opt} ({argv:?})");
        let problem = match expect {
            Expect::Refused(text) => {
                let text = fill(text);
                if code == Some(0) {
                    Some(format!("accepted: {out}"))
                } else if !err.contains(&text) {
                    Some(format!("refused without naming {text:?}: {err}"))
                } else {
                    None
                }
            }
            Expect::Effect(file, text) => {
                let body = if *file == "-" {
                    Some(out.clone())
                } else {
                    std::fs::read(d.join(file))
                        .ok()
                        .map(|b| String::from_utf8_lossy(&b).into_owned())
                };
                match (code, body) {
                    (Some(0), Some(b)) if b.contains(text) => None,
                    (Some(0), Some(_)) => Some(format!("{file} lacks {text:?}")),
                    (Some(0), None) => Some(format!("no {file}")),
                    _ => Some(format!("failed: {err}")),
                }
            }
            Expect::LastTimeBelow(file, bound) => {
                let last = std::fs::read_to_string(d.join(file)).ok().and_then(|t| {
                    t.lines()
                        .last()
                        .and_then(|l| l.split(',').next())
                        .and_then(|x| x.parse::<f64>().ok())
                });
                match (code, last) {
                    (Some(0), Some(t)) if t < *bound && t > 0.0 => None,
                    (Some(0), t) => Some(format!("{file}: last time {t:?}, not in (0, {bound})")),
                    _ => Some(format!("failed: {err}")),
                }
            }
        };
        if let Some(p) = problem {
            failures.push(format!("{what}: {p}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
