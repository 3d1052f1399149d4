//! `cargo xtask <task>`: build tasks of the workspace.
//!
//! - `cargo xtask fmu [--check-reproducible]`: release-builds every FMU crate
//!   listed in `fmus.rs` and writes `<target dir>/fmu/<modelIdentifier>.fmu`
//!   (FMI 3.0), `<target dir>/fmu/fmi2/<modelIdentifier>.fmu` (FMI 2.0) and the
//!   SSP 1.0 package `<target dir>/fmu/BlindGraspPaper.ssp` (`ssp.rs`). The
//!   release build remaps the build machine's directories (cargo home,
//!   toolchain, checkout, target directory; `package.rs`), so checkouts at
//!   different paths build byte-identical FMUs. `--check-reproducible` then
//!   checks that no `.so` contains such a path, zips again, clean-rebuilds the
//!   FMU crates and the workspace crates they depend on, and compares.

mod docs;
mod fmus;
mod fmuzip;
mod package;
mod ssp;

use std::process::ExitCode;

/// Error type of the xtask: any error, with a message.
pub type Result<T, E = Box<dyn std::error::Error>> = std::result::Result<T, E>;

const USAGE: &str = "\
usage: cargo xtask <task>

tasks:
  fmu [--check-reproducible]   release-build the FMU crates and write
                               <target dir>/fmu/<modelIdentifier>.fmu,
                               <target dir>/fmu/fmi2/<modelIdentifier>.fmu
                               and <target dir>/fmu/BlindGraspPaper.ssp
                               (build-machine paths remapped, so another
                               checkout path builds the same bytes)
                               --check-reproducible: then fail if a .so
                               contains a build-machine path, zip again,
                               clean-rebuild the FMU crates and the workspace
                               crates they depend on, package again and fail
                               unless every .so and .fmu is byte-identical
  help                         this text";

fn run(args: &[String]) -> Result<()> {
    match args.first().map(String::as_str) {
        Some("fmu") => {
            let mut opts = package::Options::default();
            for a in &args[1..] {
                match a.as_str() {
                    "--check-reproducible" => opts.check_reproducible = true,
                    other => return Err(format!("unknown option `{other}`\n{USAGE}").into()),
                }
            }
            let written = package::run(fmus::FMUS, opts)?;
            eprintln!("xtask: wrote {} FMU(s)", written.len());
            Ok(())
        }
        Some("help" | "-h" | "--help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown task `{other}`\n{USAGE}").into()),
        None => Err(USAGE.into()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}
