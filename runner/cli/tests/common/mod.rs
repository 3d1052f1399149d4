//! Finding the packaged FMUs for the runner's tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// Directories searched, in order: `$FMU_DIR`, `$CARGO_TARGET_DIR/fmu`,
/// `<workspace>/target/fmu`.
pub fn fmu_dirs() -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(d) = std::env::var_os("FMU_DIR") {
        dirs.push(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR") {
        dirs.push(PathBuf::from(d).join("fmu"));
    }
    dirs.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"));
    dirs
}

/// The path of `<id>.fmu`, or `None` (the test then skips, saying why) unless
/// `REQUIRE_FMUS=1`, which makes a missing FMU a failure.
pub fn fmu(id: &str) -> Option<PathBuf> {
    let found = fmu_dirs()
        .into_iter()
        .map(|d| d.join(format!("{id}.fmu")))
        .find(|p| p.is_file());
    if found.is_none() {
        let msg = format!(
            "{id}.fmu not found in {:?} (run `cargo xtask fmu`)",
            fmu_dirs()
        );
        if std::env::var("REQUIRE_FMUS").is_ok_and(|v| v == "1") {
            panic!("{msg}");
        }
        eprintln!("SKIPPED: {msg}");
    }
    found
}

/// What a child process of a test left: its exit code or signal and its output.
pub struct Out {
    pub code: Option<i32>,
    pub signal: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

/// Waits for `child`, whose stdout and stderr go to `dir/.stdout` and
/// `dir/.stderr`, at most `hang`; a child still running then is killed and the
/// test fails naming `what` (a timeout that turns a hang into a failure, not a
/// timed assertion: `hang` is far longer than the command takes).
pub fn wait_bounded(
    mut child: std::process::Child,
    what: &str,
    dir: &std::path::Path,
    hang: std::time::Duration,
) -> Out {
    use std::os::unix::process::ExitStatusExt;
    let t = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("try_wait") {
            break s;
        }
        if t.elapsed() > hang {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after {hang:?} (a hang)");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let read = |n: &str| {
        String::from_utf8_lossy(&std::fs::read(dir.join(n)).unwrap_or_default()).into_owned()
    };
    Out {
        code: status.code(),
        signal: status.signal(),
        stdout: read(".stdout"),
        stderr: read(".stderr"),
    }
}

/// Runs `cmd` with stdin closed and its output to files in `dir` (files, not
/// pipes: a child that writes much cannot block on a full pipe), bounded by
/// [`wait_bounded`].
pub fn run_bounded(
    cmd: &mut std::process::Command,
    dir: &std::path::Path,
    what: &str,
    hang: std::time::Duration,
) -> Out {
    let file = |n: &str| std::fs::File::create(dir.join(n)).expect("output file");
    let child = cmd
        .stdin(std::process::Stdio::null())
        .stdout(file(".stdout"))
        .stderr(file(".stderr"))
        .spawn()
        .expect("spawn");
    wait_bounded(child, what, dir, hang)
}

/// The controller and plant FMUs, or `None` as [`fmu`] says (a skip, or a
/// failure under `REQUIRE_FMUS=1`).
pub fn pair() -> Option<(PathBuf, PathBuf)> {
    Some((fmu("BlindGraspController")?, fmu("HandObjectPlant")?))
}
