//! The platforms the FMUs are built for, how each is built, and whether this
//! machine can build it.
//!
//! | FMI 3.0 tuple    | FMI 2.0 folder | Rust target                | built by                                  |
//! |------------------|----------------|----------------------------|-------------------------------------------|
//! | `x86_64-linux`   | `linux64`      | `x86_64-unknown-linux-gnu` | cargo-zigbuild, against glibc 2.17        |
//! | `aarch64-linux`  | —              | `aarch64-unknown-linux-gnu`| cargo-zigbuild, against glibc 2.17        |
//! | `x86_64-windows` | `win64`        | `x86_64-pc-windows-gnu`    | cargo with Debian's mingw-w64 as linker   |
//! | `aarch64-darwin` | —              | `aarch64-apple-darwin`     | cargo-zigbuild (zig's macOS libSystem)    |
//! | `x86_64-darwin`  | `darwin64`     | `x86_64-apple-darwin`      | cargo-zigbuild                            |
//!
//! FMI 2.0 names only 64-bit x86 for Linux and macOS (`linux64`, `darwin64`),
//! so the FMI 2.0 FMUs carry no aarch64 binary (INTERFACE.md says what that
//! means for an importer on aarch64).
//!
//! The glibc floor: a Linux binary linked on this machine (glibc 2.36) takes
//! the newest version of each libc symbol (`hypot@GLIBC_2.35`), and does not
//! load on an older glibc. cargo-zigbuild links against zig's stub libraries
//! of the glibc version given in the target (`x86_64-unknown-linux-gnu.2.17`),
//! so the binary asks for the oldest versions (2.17 is also Rust's own floor
//! for these targets). The code is the same; at run time the system's libc
//! and libm are used as before.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The glibc version the Linux binaries are linked against.
pub const GLIBC_FLOOR: &str = "2.17";

/// How a platform's binaries are linked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linker {
    /// `cargo zigbuild` (zig as the linker; glibc-versioned or macOS targets).
    Zig,
    /// `cargo build` with a C cross compiler as the linker (its program name).
    Gcc(&'static str),
}

/// One platform of the FMUs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// FMI 3.0 platform tuple (`binaries/<tuple>/`).
    pub tuple: &'static str,
    /// FMI 2.0 platform folder, where FMI 2.0 has a name for it.
    pub fmi2: Option<&'static str>,
    /// Rust target triple.
    pub triple: &'static str,
    /// Extension of a shared library on the platform.
    pub ext: &'static str,
    pub linker: Linker,
    /// Debian packages that provide the linker (the set-up script installs them).
    pub packages: &'static [&'static str],
}

impl Platform {
    /// The `--target` given to cargo: the triple, with the glibc version for
    /// the Linux targets built by zig.
    pub fn cargo_target(&self) -> String {
        if self.is_linux() && self.linker == Linker::Zig {
            format!("{}.{GLIBC_FLOOR}", self.triple)
        } else {
            self.triple.to_string()
        }
    }

    pub fn is_linux(&self) -> bool {
        self.tuple.ends_with("-linux")
    }

    /// How it is built, in words (the command's report and the README table).
    pub fn built_by(&self) -> String {
        match self.linker {
            Linker::Zig if self.is_linux() => {
                format!("cargo-zigbuild, glibc {GLIBC_FLOOR}")
            }
            Linker::Zig => "cargo-zigbuild".into(),
            Linker::Gcc(cc) => format!("cargo, {cc}"),
        }
    }
}

/// Every platform the FMUs are built for, in packaging order.
pub const PLATFORMS: &[Platform] = &[
    Platform {
        tuple: "x86_64-linux",
        fmi2: Some("linux64"),
        triple: "x86_64-unknown-linux-gnu",
        ext: "so",
        linker: Linker::Zig,
        packages: &[],
    },
    Platform {
        tuple: "aarch64-linux",
        fmi2: None,
        triple: "aarch64-unknown-linux-gnu",
        ext: "so",
        linker: Linker::Zig,
        packages: &[],
    },
    Platform {
        tuple: "x86_64-windows",
        fmi2: Some("win64"),
        triple: "x86_64-pc-windows-gnu",
        ext: "dll",
        linker: Linker::Gcc("x86_64-w64-mingw32-gcc"),
        packages: &["gcc-mingw-w64-x86-64"],
    },
    Platform {
        tuple: "aarch64-darwin",
        fmi2: None,
        triple: "aarch64-apple-darwin",
        ext: "dylib",
        linker: Linker::Zig,
        packages: &[],
    },
    Platform {
        tuple: "x86_64-darwin",
        fmi2: Some("darwin64"),
        triple: "x86_64-apple-darwin",
        ext: "dylib",
        linker: Linker::Zig,
        packages: &[],
    },
];

/// The FMI 3.0 tuple of the machine this task runs on (`x86_64-linux`).
pub fn host_tuple() -> String {
    let os = match std::env::consts::OS {
        "macos" => "darwin",
        os => os,
    };
    format!("{}-{os}", std::env::consts::ARCH)
}

/// The platform of a tuple, or an error naming the known ones.
pub fn by_tuple(tuple: &str) -> Result<&'static Platform, String> {
    PLATFORMS.iter().find(|p| p.tuple == tuple).ok_or_else(|| {
        format!(
            "unknown platform `{tuple}` (known: {})",
            PLATFORMS
                .iter()
                .map(|p| p.tuple)
                .collect::<Vec<_>>()
                .join(", ")
        )
    })
}

/// Parses `--platforms LIST`: comma-separated tuples, `all` for every
/// platform (in the order of [`PLATFORMS`], duplicates removed).
pub fn parse_list(list: &str) -> Result<Vec<&'static Platform>, String> {
    let mut out: Vec<&'static Platform> = Vec::new();
    for name in list.split(',').map(str::trim) {
        if name.is_empty() {
            return Err(format!("--platforms `{list}`: an empty name"));
        }
        if name == "all" {
            out.extend(PLATFORMS.iter());
            continue;
        }
        out.push(by_tuple(name)?);
    }
    let mut seen = Vec::new();
    out.retain(|p| {
        let new = !seen.contains(&p.tuple);
        seen.push(p.tuple);
        new
    });
    out.sort_by_key(|p| PLATFORMS.iter().position(|q| q == *p));
    Ok(out)
}

/// What the build of the platforms needs from this machine: where
/// `cargo-zigbuild` is and the `PATH` the child cargo gets (with the
/// project's venv, whose `ziglang` package is the zig that cargo-zigbuild
/// runs as `python3 -m ziglang`).
#[derive(Debug, Clone)]
pub struct Toolchains {
    /// `cargo-zigbuild`, if found (on `PATH` or in `<root>/.venv/bin`).
    pub zigbuild: Option<PathBuf>,
    /// `PATH` for the child processes: the venv's `bin` first, if it exists.
    pub path: OsString,
}

impl Toolchains {
    pub fn find(root: &Path) -> Toolchains {
        let venv_bin = std::env::var_os("XTASK_VENV")
            .map_or_else(|| root.join(".venv"), PathBuf::from)
            .join("bin");
        let mut dirs: Vec<PathBuf> = Vec::new();
        if venv_bin.is_dir() {
            dirs.push(venv_bin);
        }
        dirs.extend(std::env::split_paths(
            &std::env::var_os("PATH").unwrap_or_default(),
        ));
        let path = std::env::join_paths(&dirs).unwrap_or_default();
        let zigbuild = which("cargo-zigbuild", &path);
        Toolchains { zigbuild, path }
    }

    /// `Ok` if this machine can build the platform, else why not (and what
    /// to install).
    pub fn can_build(&self, p: &Platform) -> Result<(), String> {
        if !rust_target_installed(p.triple) {
            return Err(format!(
                "the Rust standard library for {} is not installed \
                 (`rustup target add {}`)",
                p.triple, p.triple
            ));
        }
        match p.linker {
            Linker::Zig => {
                if self.zigbuild.is_none() {
                    return Err("cargo-zigbuild not found on PATH or in .venv/bin \
                         (`.venv/bin/pip install -r requirements.txt` installs \
                         cargo-zigbuild and ziglang; scripts/venv.sh does it)"
                        .into());
                }
                let ok = Command::new(self.zigbuild.as_deref().unwrap_or(Path::new("false")))
                    .args(["zig", "cc", "--", "--version"])
                    .env("PATH", &self.path)
                    .stdout(Stdio::null())
                    .stderr(Stdio::null())
                    .status()
                    .is_ok_and(|s| s.success());
                if !ok {
                    return Err("cargo-zigbuild finds no zig (`pip install ziglang` into \
                         the venv, or put zig on PATH)"
                        .into());
                }
            }
            Linker::Gcc(cc) => {
                if which(cc, &self.path).is_none() {
                    return Err(format!(
                        "linker {cc} not found (Debian: apt-get install {})",
                        p.packages.join(" ")
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The first `name` in the directories of `path` that is a file.
fn which(name: &str, path: &OsString) -> Option<PathBuf> {
    std::env::split_paths(path)
        .map(|d| d.join(name))
        .find(|f| f.is_file())
}

/// Whether the standard library of `triple` is installed for the rustc in use.
fn rust_target_installed(triple: &str) -> bool {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let Ok(out) = Command::new(rustc)
        .args(["--print", "target-libdir", "--target", triple])
        .stderr(Stdio::null())
        .output()
    else {
        return false;
    };
    let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    out.status.success()
        && std::fs::read_dir(&dir).is_ok_and(|mut d| {
            d.any(|e| {
                e.is_ok_and(|e| {
                    let n = e.file_name();
                    let n = n.to_string_lossy();
                    n.starts_with("libstd-") && n.ends_with(".rlib")
                })
            })
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tuples_and_folders_are_the_standards_names() {
        for p in PLATFORMS {
            let (arch, sys) = p.tuple.split_once('-').expect("arch-sys");
            assert!(["x86_64", "aarch64"].contains(&arch), "{}", p.tuple);
            assert!(["linux", "windows", "darwin"].contains(&sys), "{}", p.tuple);
            assert!(p.triple.starts_with(arch), "{}", p.triple);
            if let Some(f) = p.fmi2 {
                assert_eq!(arch, "x86_64", "FMI 2.0 names 64-bit x86 only");
                assert!(["linux64", "win64", "darwin64"].contains(&f));
            }
        }
    }

    #[test]
    fn list_parsing() {
        let all = parse_list("all").expect("all");
        assert_eq!(all.len(), PLATFORMS.len());
        let two = parse_list("x86_64-windows, x86_64-linux,x86_64-linux").expect("two");
        assert_eq!(
            two.iter().map(|p| p.tuple).collect::<Vec<_>>(),
            ["x86_64-linux", "x86_64-windows"]
        );
        let e = parse_list("x86_64-linux,arm64-linux").expect_err("unknown");
        assert!(e.contains("unknown platform `arm64-linux`"), "{e}");
        assert!(e.contains("aarch64-linux"), "{e}");
        assert!(parse_list("x86_64-linux,").is_err());
    }

    #[test]
    fn cargo_targets() {
        let linux = by_tuple("x86_64-linux").expect("known");
        assert_eq!(linux.cargo_target(), "x86_64-unknown-linux-gnu.2.17");
        let win = by_tuple("x86_64-windows").expect("known");
        assert_eq!(win.cargo_target(), "x86_64-pc-windows-gnu");
        let mac = by_tuple("aarch64-darwin").expect("known");
        assert_eq!(mac.cargo_target(), "aarch64-apple-darwin");
    }

    #[test]
    fn a_missing_target_is_reported_with_the_fix() {
        let fake = Platform {
            tuple: "x86_64-linux",
            fmi2: None,
            triple: "x86_64-unknown-no-such-os",
            ext: "so",
            linker: Linker::Gcc("no-such-cc-for-xtask"),
            packages: &["gcc-none"],
        };
        let t = Toolchains::find(Path::new("/nonexistent"));
        let e = t.can_build(&fake).expect_err("missing");
        assert!(
            e.contains("rustup target add x86_64-unknown-no-such-os"),
            "{e}"
        );
        let fake_cc = Platform {
            triple: "x86_64-unknown-linux-gnu",
            ..fake
        };
        let e = t.can_build(&fake_cc).expect_err("missing cc");
        assert!(
            e.contains("no-such-cc-for-xtask") && e.contains("gcc-none"),
            "{e}"
        );
    }
}
