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
    /// After packaging: zip every FMU again from freshly rendered inputs,
    /// then `cargo clean --release -p` the FMU crates, rebuild them, package
    /// again, and fail unless every archive (and so every `.so`) is
    /// byte-identical to the one written first.
    pub check_reproducible: bool,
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
    for p in v["packages"]
        .as_array()
        .ok_or("cargo metadata: no packages")?
    {
        if let (Some(name), Some(manifest)) = (p["name"].as_str(), p["manifest_path"].as_str()) {
            manifests.insert(name.to_string(), PathBuf::from(manifest));
        }
    }
    Ok(Metadata {
        target_directory,
        manifests,
    })
}

/// `cargo build --release -p ...` for all FMU crates at once; returns the
/// `.so` built for each manifest path (from cargo's artifact messages, so
/// the lib name, profile directory and target directory are cargo's own).
fn build(root: &Path, packages: &[&str]) -> Result<BTreeMap<PathBuf, PathBuf>> {
    let mut cmd = Command::new(cargo());
    cmd.current_dir(root).args([
        "build",
        "--release",
        "--message-format=json-render-diagnostics",
    ]);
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
    let sos = build(&root, &packages)?;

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
        eprintln!("xtask: --check-reproducible: clean rebuild of the FMU crates");
        let mut clean = Command::new(cargo());
        clean.current_dir(&root).args(["clean", "--release"]);
        for p in &packages {
            clean.args(["-p", p]);
        }
        run_checked(&mut clean)?;
        let sos = build(&root, &packages)?;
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
                "xtask: {} is reproducible ({} bytes; zipped twice, rebuilt and zipped again)",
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
