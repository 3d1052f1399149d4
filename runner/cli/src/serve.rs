//! `grasp-runner serve`: runs for a long-lived client (the campaign's rust engine),
//! one request per line on stdin, each answered on stdout, without a file written.
//!
//! A request is one line of JSON, `{"args": [...]}`, where `args` are exactly the
//! arguments `grasp-runner run` takes (parsed by the same code, [`crate::run_plan`]);
//! `--out`, `--save-state` and `--resume` are refused (nothing is written or read back
//! besides the FMUs, the scenario, a config file and a joint map). The answer is one
//! JSON line, then for a good run its recording as raw bytes:
//!
//! - `{"ok": true, "columns": [...], "rows": N, "wall_s": x, "load_s": y}` then exactly
//!   `N × len(columns)` little-endian f64 values, row-major: the rows `run` writes to
//!   its CSV, the same values bit for bit (a CSV number reads back as the same f64; a
//!   NaN is written as the quiet NaN that `NaN` reads back as). `wall_s` is the
//!   co-simulation's own time (`run`'s "ticks in ... s wall"), `load_s` the FMUs'
//!   load and the run's set-up before it.
//!   A run that completed but that `run` fails afterwards because the controller
//!   rejected or failed most ticks is answered the same way, with its recording, and
//!   `"verdict": "..."` (`run`'s message) in the header: a campaign records such a run
//!   as the fmpy master does (its metrics count those ticks), `run` refuses it.
//! - `{"ok": false, "error": "..."}` (one line) where `run` fails otherwise with a
//!   non-zero exit: a bad option, an FMU that does not load, a run that stops early
//!   (`run` leaves only `<out>.partial` then, so no recording is returned either), a
//!   summary that cannot be made. A request line that is not JSON of that shape, or longer than
//!   [`MAX_REQUEST_BYTES`], is answered the same way; the server goes on serving.
//!
//! End of input: exit 0. The FMUs stay imported between requests
//! ([`grasp_fmi::import_cache`]: extracted, parsed and loaded once per server). On
//! Unix the protocol goes to a copy of the original stdout and file descriptor 1 is
//! pointed at stderr, so that nothing else (an FMU's print) can reach the client's
//! byte stream; log lines go to stderr.

use std::io::{BufRead, Write};
use std::time::Instant;

use clap::Parser;
use grasp_master::record::{Recording, Tee};
use grasp_master::{Result, RunnerError};

use crate::{RunArgs, cfg_err, run_plan};

/// The longest request line read (longer lines are refused, and skipped).
pub const MAX_REQUEST_BYTES: usize = 1 << 20;

/// One request's arguments, parsed as `grasp-runner run`'s.
#[derive(Debug, Parser)]
#[command(name = "grasp-runner run", no_binary_name = true)]
struct RequestArgs {
    #[command(flatten)]
    run: RunArgs,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    args: Vec<String>,
}

/// A good run: its recording and times.
struct Answer {
    recording: Recording,
    wall_s: f64,
    load_s: f64,
    /// `run`'s verdict on a completed run it would fail (the status histogram)
    verdict: Option<String>,
}

/// Serves requests from stdin until its end.
pub fn cmd_serve() -> Result<()> {
    let _cache = grasp_fmi::import_cache::install();
    let mut out = protocol_output()?;
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let mut served = 0usize;
    loop {
        let line = match read_line_capped(&mut input, MAX_REQUEST_BYTES) {
            Ok(Line::Eof) => break,
            Ok(Line::TooLong(n)) => Err(cfg_err(format!(
                "request line of {n} bytes or more: at most {MAX_REQUEST_BYTES}"
            ))),
            Ok(Line::Text(l)) => Ok(l),
            Err(e) => return Err(cfg_err(format!("serve: reading stdin: {e}"))),
        };
        if matches!(&line, Ok(l) if l.iter().all(u8::is_ascii_whitespace)) {
            continue;
        }
        let answer = line.and_then(|l| serve_one(&l));
        write_answer(&mut out, answer)
            .map_err(|e| cfg_err(format!("serve: writing stdout: {e}")))?;
        served += 1;
    }
    eprintln!("grasp-runner serve: end of input after {served} request(s)");
    Ok(())
}

/// One request line: parsed, run, recorded in memory.
fn serve_one(line: &[u8]) -> Result<Answer> {
    let t0 = Instant::now();
    let req: Request = serde_json::from_slice(line).map_err(|e| {
        cfg_err(format!(
            "bad request (expected one line of JSON {{\"args\": [...]}}): {e}"
        ))
    })?;
    let args = RequestArgs::try_parse_from(&req.args)
        .map_err(|e| cfg_err(format!("bad arguments: {e}")))?;
    for (given, opt) in [
        (args.run.out.is_some(), "--out"),
        (args.run.save_state.is_some(), "--save-state"),
        (args.run.resume.is_some(), "--resume"),
    ] {
        if given {
            return Err(cfg_err(format!(
                "{opt} is not taken by serve (the recording is the answer)"
            )));
        }
    }
    let plan = run_plan(args.run)?;
    if plan.out.is_some() {
        return Err(cfg_err(
            "out (config file) is not taken by serve (the recording is the answer)",
        ));
    }
    let mut checkpoint = plan.checkpoint()?;
    let (pair, mut summary, _mu) = plan.load()?;
    let load_s = t0.elapsed().as_secs_f64();
    let mut recording = Recording::default();
    let (failure, wall_s) =
        pair.run_segment_into(&mut Tee(&mut recording, &mut summary), &mut checkpoint)?;
    if let Some(e) = failure {
        return Err(e);
    }
    summary.summary()?;
    let verdict = grasp_jobs::experiments::check_histogram(&summary.status_histogram())
        .err()
        .map(|e| one_line(&e));
    Ok(Answer {
        recording,
        wall_s,
        load_s,
        verdict,
    })
}

fn write_answer(out: &mut dyn Write, answer: Result<Answer>) -> std::io::Result<()> {
    match answer {
        Ok(a) => {
            let rec = &a.recording;
            let mut header = serde_json::json!({
                "ok": true,
                "columns": rec.columns(),
                "rows": rec.n_rows(),
                "wall_s": a.wall_s,
                "load_s": a.load_s,
            });
            if let (Some(v), Some(h)) = (&a.verdict, header.as_object_mut()) {
                h.insert("verdict".to_owned(), serde_json::Value::String(v.clone()));
            }
            let mut bytes = header.to_string().into_bytes();
            bytes.push(b'\n');
            bytes.reserve(8 * rec.n_rows() * rec.columns().len());
            for i in 0..rec.n_rows() {
                for &x in rec.row(i) {
                    // what a CSV's `NaN` reads back as
                    let x = if x.is_nan() { f64::NAN } else { x };
                    bytes.extend_from_slice(&x.to_le_bytes());
                }
            }
            out.write_all(&bytes)?;
        }
        Err(e) => {
            let header = serde_json::json!({"ok": false, "error": one_line(&e)});
            writeln!(out, "{header}")?;
        }
    }
    out.flush()
}

/// An error's text on one line (a clap message has several).
fn one_line(e: &RunnerError) -> String {
    let text = e.to_string();
    let mut s = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ");
    if s.len() > 4000 {
        let mut end = 4000;
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        s.truncate(end);
        s.push_str(" ...");
    }
    s
}

enum Line {
    Eof,
    Text(Vec<u8>),
    /// A line longer than the cap (skipped up to its newline); at least this long.
    TooLong(usize),
}

/// The next line (without its newline) of at most `cap` bytes; a longer one is read
/// to its end and dropped without being kept in memory.
fn read_line_capped(r: &mut dyn BufRead, cap: usize) -> std::io::Result<Line> {
    let mut line = Vec::new();
    let mut seen = 0usize;
    let mut any = false;
    loop {
        let buf = match r.fill_buf() {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if buf.is_empty() {
            return Ok(match (any, seen > cap) {
                (false, _) => Line::Eof,
                (true, true) => Line::TooLong(seen),
                (true, false) => Line::Text(line),
            });
        }
        any = true;
        let (chunk, newline) = match buf.iter().position(|&b| b == b'\n') {
            Some(i) => (&buf[..i], Some(i)),
            None => (buf, None),
        };
        seen += chunk.len();
        if seen <= cap {
            line.extend_from_slice(chunk);
        } else {
            line = Vec::new();
        }
        let used = newline.map_or(buf.len(), |i| i + 1);
        r.consume(used);
        if newline.is_some() {
            return Ok(if seen > cap {
                Line::TooLong(seen)
            } else {
                Line::Text(line)
            });
        }
    }
}

/// Where the answers go: on Unix a duplicate of stdout, with descriptor 1 itself
/// pointed at stderr (nothing but the protocol reaches the client); elsewhere stdout.
fn protocol_output() -> Result<Box<dyn Write>> {
    #[cfg(unix)]
    {
        use std::os::fd::FromRawFd;
        std::io::stdout()
            .flush()
            .map_err(|e| cfg_err(format!("serve: stdout: {e}")))?;
        // SAFETY: plain descriptor calls on the process's own descriptors 1 and 2;
        // the duplicate is owned by the File from here on.
        let fd = unsafe { libc::dup(1) };
        if fd < 0 {
            return Err(cfg_err(format!(
                "serve: duplicating stdout: {}",
                std::io::Error::last_os_error()
            )));
        }
        // SAFETY: as above.
        if unsafe { libc::dup2(2, 1) } < 0 {
            return Err(cfg_err(format!(
                "serve: pointing stdout at stderr: {}",
                std::io::Error::last_os_error()
            )));
        }
        // SAFETY: `fd` is a fresh descriptor that nothing else owns.
        let file = unsafe { std::fs::File::from_raw_fd(fd) };
        Ok(Box::new(std::io::BufWriter::with_capacity(1 << 16, file)))
    }
    #[cfg(not(unix))]
    {
        Ok(Box::new(std::io::BufWriter::with_capacity(
            1 << 16,
            std::io::stdout(),
        )))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn lines(input: &[u8], cap: usize) -> Vec<String> {
        let mut r = std::io::BufReader::with_capacity(4, input);
        let mut out = Vec::new();
        loop {
            match read_line_capped(&mut r, cap).unwrap() {
                Line::Eof => return out,
                Line::Text(l) => out.push(String::from_utf8(l).unwrap()),
                Line::TooLong(n) => out.push(format!("too long {n}")),
            }
        }
    }

    #[test]
    fn lines_are_capped_and_a_long_one_is_skipped_to_its_end() {
        assert_eq!(
            lines(b"ab\ncdefgh\n\nxyz", 5),
            ["ab", "too long 6", "", "xyz"]
        );
        assert_eq!(lines(b"abcdefgh", 5), ["too long 8"]);
        assert_eq!(lines(b"abcde\n", 5), ["abcde"]);
        assert!(lines(b"", 5).is_empty());
    }

    #[test]
    fn a_request_is_parsed_as_runs_arguments_and_out_is_refused() {
        let a = RequestArgs::try_parse_from(["--t-end", "0.5", "--set", "Kf=2"]).unwrap();
        assert_eq!(a.run.t_end.as_deref(), Some("0.5"));
        assert_eq!(a.run.sets, [("Kf".to_owned(), "2".to_owned())]);
        for bad in [
            br#"{"args": ["--out", "x.csv"]}"#.as_slice(),
            br#"{"args": ["--no-such-option"]}"#,
            br#"{"argz": []}"#,
            b"not json",
        ] {
            let e = serve_one(bad).err().unwrap();
            let text = one_line(&e);
            assert!(!text.contains('\n'), "{text}");
        }
        let e = one_line(&serve_one(br#"{"args": ["--out", "x.csv"]}"#).err().unwrap());
        assert!(e.contains("--out"), "{e}");
    }
}
