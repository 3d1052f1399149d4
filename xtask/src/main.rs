//! `cargo xtask <task>`: build tasks of the workspace.
//!
//! - `cargo xtask fmu [--platforms LIST] [--check-reproducible]`:
//!   release-builds every FMU crate listed in `fmus.rs` for every platform
//!   (`platform.rs`: Linux x86_64 and aarch64 against glibc 2.17, Windows
//!   x86_64, macOS aarch64 and x86_64; by default those this machine can
//!   build, each other one named with the reason), and writes `<target dir>/fmu/<modelIdentifier>.fmu`
//!   (FMI 3.0), `<target dir>/fmu/fmi2/<modelIdentifier>.fmu` (FMI 2.0) and the
//!   SSP 1.0 packages `<target dir>/fmu/BlindGraspPaper.ssp` (every parameter
//!   set, `paper` first) and `BlindGraspPaper-<set>.ssp` (one set each)
//!   (`ssp.rs`). The
//!   release build remaps the build machine's directories (cargo home,
//!   toolchain, checkout, target directory; `package.rs`), so checkouts at
//!   different paths build byte-identical FMUs. Each FMU carries every
//!   platform's binary (FMI 2.0: those it has a folder name for).
//!   `--check-reproducible` then checks that no binary contains such a path,
//!   zips again, clean-rebuilds the FMU crates and the workspace crates they
//!   depend on for every platform, and compares.

mod docs;
mod fmus;
mod fmuzip;
mod package;
mod platform;
mod ssp;

use std::process::ExitCode;

/// Error type of the xtask: any error, with a message.
pub type Result<T, E = Box<dyn std::error::Error>> = std::result::Result<T, E>;

const USAGE: &str = "\
usage: cargo xtask <task>

tasks:
  fmu [--platforms LIST] [--check-reproducible]
                               release-build the FMU crates and write
                               <target dir>/fmu/<modelIdentifier>.fmu,
                               <target dir>/fmu/fmi2/<modelIdentifier>.fmu
                               and <target dir>/fmu/BlindGraspPaper.ssp
                               (+ BlindGraspPaper-<set>.ssp, one set each)
                               (build-machine paths remapped, so another
                               checkout path builds the same bytes), each
                               FMU with a binary for every platform built
                               --platforms LIST: comma-separated among
                               x86_64-linux, aarch64-linux, x86_64-windows,
                               aarch64-darwin, x86_64-darwin, or `all`;
                               each must be buildable here (default: every
                               platform this machine can build)
                               --check-reproducible: then fail if a binary
                               contains a build-machine path, zip again,
                               clean-rebuild the FMU crates and the workspace
                               crates they depend on, package again and fail
                               unless every .so and .fmu is byte-identical
  help                         this text";

fn run(args: &[String]) -> Result<()> {
    match args.first().map(String::as_str) {
        Some("fmu") => {
            let mut opts = package::Options::default();
            let mut rest = args[1..].iter();
            while let Some(a) = rest.next() {
                match a.as_str() {
                    "--check-reproducible" => opts.check_reproducible = true,
                    "--platforms" => {
                        let list = rest
                            .next()
                            .ok_or_else(|| format!("--platforms needs a list\n{USAGE}"))?;
                        opts.platforms = Some(platform::parse_list(list)?);
                    }
                    other => match other.strip_prefix("--platforms=") {
                        Some(list) => opts.platforms = Some(platform::parse_list(list)?),
                        None => return Err(format!("unknown option `{other}`\n{USAGE}").into()),
                    },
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
