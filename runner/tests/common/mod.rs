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
    dirs.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"));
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
