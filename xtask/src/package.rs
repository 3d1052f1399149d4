//! `cargo xtask fmu`: release build of the FMU crates and `.fmu` archives.

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::fs;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

use crate::Result;
use crate::docs::Summary;
use crate::fmus::Fmu;
use crate::fmuzip::{Entries, write_zip};

/// FMI 3.0 platform tuple of the binaries this task packages.
pub const PLATFORM: &str = "x86_64-linux";
/// FMI 2.0 platform folder of the same binaries.
pub const PLATFORM_FMI2: &str = "linux64";

/// `documentation/licenses/LICENSE.txt` of every FMU (the workspace licence).
pub const LICENSE_TXT: &str = include_str!("../../LICENSE.txt");

#[derive(Debug, Default, Clone, Copy)]
pub struct Options {
    /// After packaging: check that no `.so` contains a path of this machine
    /// (see [`BuildPaths`]), zip every FMU again from freshly rendered inputs,
    /// then `cargo clean --release -p` the FMU crates and every workspace
    /// crate they depend on, rebuild them, package again, and fail unless
    /// every archive (and so every `.so`) is byte-identical to the one written
    /// first.
    pub check_reproducible: bool,
}

/// The directories of this machine that rustc would otherwise embed in the
/// binaries (panic locations of the dependencies, `OUT_DIR` includes), and
/// what the release build maps each to (`--remap-path-prefix`), so that
/// checkouts at different paths, with different cargo homes, toolchain
/// locations and target directories, build byte-identical FMUs.
#[derive(Debug, Clone)]
struct BuildPaths {
    /// `(directory, placeholder)`, in the order given to rustc (the last
    /// matching prefix wins, so the more specific ones come last).
    remaps: Vec<(PathBuf, &'static str)>,
}

impl BuildPaths {
    fn new(root: &Path, target_dir: &Path) -> BuildPaths {
        let mut remaps = Vec::new();
        let mut add = |dir: PathBuf, to: &'static str| {
            // Both the path as cargo/rustc may spell it and its canonical form.
            if let Ok(canon) = dir.canonicalize()
                && canon != dir
            {
                remaps.push((canon, to));
            }
            remaps.push((dir, to));
        };
        // Cargo home: the registry sources and git checkouts of dependencies.
        let cargo_home = std::env::var_os("CARGO_HOME")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
        if let Some(h) = cargo_home {
            add(h, "[cargo-home]");
        }
        // The toolchain (rustup's toolchain directory; the standard library's
        // own paths are already `/rustc/<commit>` in the shipped rlibs).
        if let Some(sysroot) = rustc_sysroot() {
            add(sysroot, "[rust-sysroot]");
        }
        add(root.to_path_buf(), ".");
        add(target_dir.to_path_buf(), "./target");
        BuildPaths { remaps }
    }

    /// The `--remap-path-prefix` flags.
    fn rustflags(&self) -> Vec<String> {
        self.remaps
            .iter()
            .map(|(from, to)| format!("--remap-path-prefix={}={to}", from.display()))
            .collect()
    }

    /// The first build-machine directory found in a binary, if any.
    fn leaked_in(&self, bytes: &[u8]) -> Option<PathBuf> {
        self.remaps
            .iter()
            .map(|(from, _)| from)
            .find(|from| {
                let needle = from.as_os_str().as_encoded_bytes();
                !needle.is_empty() && bytes.windows(needle.len()).any(|w| w == needle)
            })
            .cloned()
    }
}

fn rustc_sysroot() -> Option<PathBuf> {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let out = Command::new(rustc)
        .args(["--print", "sysroot"])
        .stderr(Stdio::null())
        .output()
        .ok()?;
    let s = String::from_utf8(out.stdout).ok()?;
    let s = s.trim();
    (out.status.success() && !s.is_empty()).then(|| PathBuf::from(s))
}

/// The rustflags of the FMU build: the caller's (`CARGO_ENCODED_RUSTFLAGS`,
/// else `RUSTFLAGS`) plus the path remapping, as `CARGO_ENCODED_RUSTFLAGS`
/// (0x1f-separated, so paths with spaces survive).
///
/// Why only here, for the child `cargo build --release` of this task, and not
/// in `.cargo/config.toml` or the environment of every build: the remapping
/// needs this machine's absolute paths (a config file cannot compute them,
/// and `-Z trim-paths` is not stable), and changed rustflags invalidate
/// cargo's cache, so putting them into `RUSTFLAGS` of the debug builds and
/// tests would rebuild everything each time they differ. Cargo leaves
/// `--remap-path-prefix` out of its metadata hash, so the symbol names do not
/// depend on the paths either. Only the release artifacts of this task carry
/// the flags; a plain `cargo build --release` rebuilds them without.
fn encoded_rustflags(paths: &BuildPaths) -> String {
    let mut flags: Vec<String> = match std::env::var("CARGO_ENCODED_RUSTFLAGS") {
        Ok(s) if !s.is_empty() => s.split('\x1f').map(str::to_string).collect(),
        _ => std::env::var("RUSTFLAGS")
            .map(|s| s.split_whitespace().map(str::to_string).collect())
            .unwrap_or_default(),
    };
    flags.extend(paths.rustflags());
    flags.join("\x1f")
}

fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

fn cargo() -> OsString {
    std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into())
}

fn run_checked(cmd: &mut Command) -> Result<Vec<u8>> {
    let out = cmd
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!("{cmd:?} failed: {}", out.status).into());
    }
    Ok(out.stdout)
}

struct Metadata {
    target_directory: PathBuf,
    /// Package name to manifest path.
    manifests: BTreeMap<String, PathBuf>,
    /// Package name to the names of its normal dependencies.
    dependencies: BTreeMap<String, Vec<String>>,
}

impl Metadata {
    /// The packages and every workspace package they depend on (normal
    /// dependencies, transitively): what a clean rebuild of them recompiles.
    fn with_workspace_dependencies(&self, packages: &[&str]) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        let mut todo: Vec<String> = packages.iter().map(|p| p.to_string()).collect();
        while let Some(p) = todo.pop() {
            if out.contains(&p) || !self.manifests.contains_key(&p) {
                continue;
            }
            if let Some(deps) = self.dependencies.get(&p) {
                todo.extend(deps.iter().cloned());
            }
            out.push(p);
        }
        out.sort();
        out
    }
}

fn metadata(root: &Path) -> Result<Metadata> {
    let stdout = run_checked(Command::new(cargo()).current_dir(root).args([
        "metadata",
        "--format-version",
        "1",
        "--no-deps",
    ]))?;
    let v: Value = serde_json::from_slice(&stdout)?;
    let target_directory = v["target_directory"]
        .as_str()
        .ok_or("cargo metadata: no target_directory")?
        .into();
    let mut manifests = BTreeMap::new();
    let mut dependencies = BTreeMap::new();
    for p in v["packages"]
        .as_array()
        .ok_or("cargo metadata: no packages")?
    {
        if let (Some(name), Some(manifest)) = (p["name"].as_str(), p["manifest_path"].as_str()) {
            manifests.insert(name.to_string(), PathBuf::from(manifest));
            let deps = p["dependencies"]
                .as_array()
                .into_iter()
                .flatten()
                .filter(|d| d["kind"].is_null())
                .filter_map(|d| d["name"].as_str().map(str::to_string))
                .collect();
            dependencies.insert(name.to_string(), deps);
        }
    }
    Ok(Metadata {
        target_directory,
        manifests,
        dependencies,
    })
}

/// `cargo build --release -p ...` for all FMU crates at once, with the
/// build-machine paths remapped (see [`encoded_rustflags`]); returns the
/// `.so` built for each manifest path (from cargo's artifact messages, so
/// the lib name, profile directory and target directory are cargo's own).
fn build(
    root: &Path,
    target_dir: &Path,
    paths: &BuildPaths,
    packages: &[&str],
) -> Result<BTreeMap<PathBuf, PathBuf>> {
    let mut cmd = Command::new(cargo());
    cmd.current_dir(root)
        .env("CARGO_ENCODED_RUSTFLAGS", encoded_rustflags(paths))
        .env_remove("RUSTFLAGS")
        .args([
            "build",
            "--release",
            "--message-format=json-render-diagnostics",
            "--target-dir",
        ])
        .arg(target_dir);
    for p in packages {
        cmd.args(["-p", p]);
    }
    eprintln!("xtask: cargo build --release -p {}", packages.join(" -p "));
    let stdout = run_checked(&mut cmd)?;
    let mut sos = BTreeMap::new();
    for line in stdout.lines() {
        let line = line?;
        let Ok(msg) = serde_json::from_str::<Value>(&line) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" {
            continue;
        }
        let is_cdylib = msg["target"]["kind"]
            .as_array()
            .is_some_and(|k| k.iter().any(|k| k == "cdylib"));
        let (Some(manifest), Some(files)) =
            (msg["manifest_path"].as_str(), msg["filenames"].as_array())
        else {
            continue;
        };
        if !is_cdylib {
            continue;
        }
        if let Some(so) = files
            .iter()
            .filter_map(Value::as_str)
            .find(|f| f.ends_with(".so"))
        {
            sos.insert(PathBuf::from(manifest), PathBuf::from(so));
        }
    }
    Ok(sos)
}

/// The files of one FMU archive.
pub fn entries(fmu: &Fmu, so: &[u8]) -> Result<Entries> {
    let id = fmu.model_identifier;
    let xml = (fmu.model_description)()
        .map_err(|e| format!("{}: model_description_xml() failed: {e}", fmu.package))?;
    let summary =
        Summary::parse(&xml).map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.package))?;
    match summary.co_simulation_identifier() {
        Some(x) if x == id => {}
        other => {
            return Err(format!(
                "{}: <CoSimulation modelIdentifier> is {other:?}, MODEL_IDENTIFIER is {id:?}",
                fmu.package
            )
            .into());
        }
    }
    let html = match fmu.documentation {
        Some(f) => f().map_err(|e| format!("{}: documentation_html() failed: {e}", fmu.package))?,
        None => summary.to_html(id),
    };
    let mut e = Entries::new();
    e.add("modelDescription.xml", xml)?;
    let platform = if fmu.fmi2 { PLATFORM_FMI2 } else { PLATFORM };
    e.add(format!("binaries/{platform}/{id}.so"), so)?;
    e.add("documentation/index.html", html)?;
    e.add("documentation/licenses/LICENSE.txt", LICENSE_TXT)?;
    Ok(e)
}

pub fn run(fmus: &[Fmu], opts: Options) -> Result<Vec<PathBuf>> {
    let root = workspace_root();
    let meta = metadata(&root)?;
    let mut manifests = Vec::new();
    for f in fmus {
        let m = meta
            .manifests
            .get(f.package)
            .ok_or_else(|| format!("package `{}` is not in the workspace", f.package))?;
        manifests.push(m.clone());
    }
    let packages: Vec<&str> = fmus.iter().map(|f| f.package).collect();
    // The remapped release build has a target directory of its own: its
    // RUSTFLAGS differ from a plain `cargo build --release`, and in one directory
    // the two would rebuild (overwrite) each other's artifacts every time.
    let build_dir = meta.target_directory.join("fmu-build");
    let remap = BuildPaths::new(&root, &build_dir);
    let sos = build(&root, &build_dir, &remap, &packages)?;

    let out_dir = meta.target_directory.join("fmu");
    let out_dir2 = out_dir.join("fmi2");
    fs::create_dir_all(&out_dir2).map_err(|e| format!("{}: {e}", out_dir2.display()))?;
    let mut written = Vec::new();
    for (fmu, manifest) in fmus.iter().zip(&manifests) {
        let so_path = sos.get(manifest).ok_or_else(|| {
            format!(
                "{}: cargo built no cdylib (is crate-type = [\"cdylib\", \"rlib\"] set?)",
                fmu.package
            )
        })?;
        let so = fs::read(so_path).map_err(|e| format!("{}: {e}", so_path.display()))?;
        if opts.check_reproducible
            && let Some(dir) = remap.leaked_in(&so)
        {
            return Err(format!(
                "{}: {} contains the build-machine path {}",
                fmu.package,
                so_path.display(),
                dir.display()
            )
            .into());
        }
        let bytes = write_zip(&entries(fmu, &so)?)?;
        let dir = if fmu.fmi2 { &out_dir2 } else { &out_dir };
        let path = dir.join(format!("{}.fmu", fmu.model_identifier));
        write_atomically(&path, &bytes)?;
        if opts.check_reproducible {
            // Same inputs rendered and zipped again, and the file read back.
            let again = write_zip(&entries(fmu, &so)?)?;
            if again != bytes || fs::read(&path)? != bytes {
                return Err(format!("{}: zipping twice differs", path.display()).into());
            }
        }
        println!("{}", path.display());
        written.push((fmu, manifest, path, so, bytes));
    }
    let paths: Vec<PathBuf> = written.iter().map(|w| w.2.clone()).collect();
    remove_stale(&out_dir, &paths)?;
    remove_stale(&out_dir2, &paths)?;
    let ssp = crate::ssp::write(&out_dir, &out_dir2)?;
    println!("{}", ssp.display());

    if opts.check_reproducible {
        let rebuilt = meta.with_workspace_dependencies(&packages);
        eprintln!(
            "xtask: --check-reproducible: no build-machine path in any .so ({} remapped: {}); \
             clean rebuild of {}",
            remap.remaps.len(),
            remap
                .remaps
                .iter()
                .map(|(from, to)| format!("{} -> {to}", from.display()))
                .collect::<Vec<_>>()
                .join(", "),
            rebuilt.join(" ")
        );
        let mut clean = Command::new(cargo());
        clean
            .current_dir(&root)
            .args(["clean", "--release", "--target-dir"])
            .arg(&build_dir);
        for p in &rebuilt {
            clean.args(["-p", p]);
        }
        run_checked(&mut clean)?;
        let sos = build(&root, &build_dir, &remap, &packages)?;
        for (fmu, manifest, path, so, bytes) in &written {
            let so_path = sos
                .get(*manifest)
                .ok_or_else(|| format!("{}: no cdylib on rebuild", fmu.package))?;
            let so2 = fs::read(so_path).map_err(|e| format!("{}: {e}", so_path.display()))?;
            if &so2 != so {
                return Err(format!(
                    "{}: the rebuilt {} differs from the first build",
                    fmu.package,
                    so_path.display()
                )
                .into());
            }
            if &write_zip(&entries(fmu, &so2)?)? != bytes {
                return Err(format!("{}: repackaging differs", path.display()).into());
            }
            eprintln!(
                "xtask: {} is reproducible ({} bytes; no build-machine path; zipped twice, \
                 rebuilt and zipped again)",
                path.display(),
                bytes.len()
            );
        }
    }
    Ok(paths)
}

fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("fmu.tmp");
    fs::write(&tmp, bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// Removes `.fmu` files in the output directory that this run did not
/// write (renamed or removed FMUs), so tests see only current archives.
fn remove_stale(out_dir: &Path, written: &[PathBuf]) -> Result<()> {
    for entry in fs::read_dir(out_dir)? {
        let path = entry?.path();
        if path.extension().is_some_and(|x| x == "fmu") && !written.contains(&path) {
            fs::remove_file(&path)?;
            eprintln!("xtask: removed stale {}", path.display());
        }
    }
    Ok(())
}
