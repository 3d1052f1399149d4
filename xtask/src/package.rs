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
use crate::platform::{self, Linker, Platform, Toolchains};

/// `documentation/licenses/LICENSE.txt` of every FMU (the workspace licence).
pub const LICENSE_TXT: &str = include_str!("../../LICENSE.txt");

#[derive(Debug, Default, Clone)]
pub struct Options {
    /// The platforms asked for (`--platforms`); `None`: every platform this
    /// machine can build (the others are named with the reason).
    pub platforms: Option<Vec<&'static Platform>>,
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
    /// Directories of the linkers' own (zig's installation and caches) that
    /// rustc does not see, and that no binary may contain either.
    extra: Vec<PathBuf>,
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
        let mut extra = Vec::new();
        if let Some(home) = std::env::var_os("HOME").map(PathBuf::from) {
            extra.push(home.join(".cache/cargo-zigbuild"));
            extra.push(home.join(".cache/zig"));
        }
        if let Some(d) = zig_lib_dir() {
            extra.push(d);
        }
        BuildPaths { remaps, extra }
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
            .chain(&self.extra)
            .find(|from| {
                let needle = from.as_os_str().as_encoded_bytes();
                !needle.is_empty() && bytes.windows(needle.len()).any(|w| w == needle)
            })
            .cloned()
    }
}

/// Where a `zig` on `PATH` is installed (the venv's `ziglang`, which
/// cargo-zigbuild runs through `python3 -m ziglang`, lies in the checkout and
/// is covered by its remapping).
fn zig_lib_dir() -> Option<PathBuf> {
    let tools = Toolchains::find(&workspace_root());
    let zig = std::env::split_paths(&tools.path)
        .map(|d| d.join("zig"))
        .find(|f| f.is_file())?;
    let zig = zig.canonicalize().unwrap_or(zig);
    zig.parent().map(Path::to_path_buf)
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

/// What one platform's build uses: the platform, and whether it is linked
/// as [`Platform::linker`] says or, for this machine's own platform when
/// cargo-zigbuild is missing, with the system linker (no glibc floor).
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    pub platform: &'static Platform,
    pub system_linker: bool,
}

impl Plan {
    /// How the binaries were built, in words.
    pub fn built_by(&self) -> String {
        if self.system_linker {
            "cargo, the system linker (glibc floor: this machine's)".into()
        } else {
            self.platform.built_by()
        }
    }
}

/// The platforms to build: those asked for (each must be buildable here), or
/// by default every platform this machine can build. Prints each skipped
/// platform with the reason; fails if nothing is left.
pub fn plan(asked: Option<&[&'static Platform]>, tools: &Toolchains) -> Result<Vec<Plan>> {
    let host = platform::host_tuple();
    let candidates: Vec<&'static Platform> = match asked {
        Some(list) => list.to_vec(),
        None => platform::PLATFORMS.iter().collect(),
    };
    let mut plans = Vec::new();
    let mut refused = Vec::new();
    for p in candidates {
        match tools.can_build(p) {
            Ok(()) => plans.push(Plan {
                platform: p,
                system_linker: false,
            }),
            // By default, this machine's own platform still builds with the
            // system linker, without the glibc floor (said so below); a
            // platform asked for by name must build as documented.
            Err(why) if asked.is_none() && p.tuple == host && p.linker == Linker::Zig => {
                eprintln!(
                    "xtask: warning: {}: {why}; building it with the system linker: \
                     the binary needs this machine's glibc, not {}",
                    p.tuple,
                    platform::GLIBC_FLOOR
                );
                plans.push(Plan {
                    platform: p,
                    system_linker: true,
                });
            }
            Err(why) => refused.push(format!("{}: {why}", p.tuple)),
        }
    }
    if asked.is_some() && !refused.is_empty() {
        return Err(format!(
            "cannot build the platforms asked for:\n  {}",
            refused.join("\n  ")
        )
        .into());
    }
    for r in &refused {
        eprintln!("xtask: not built: {r}");
    }
    if plans.is_empty() {
        return Err("no platform can be built on this machine".into());
    }
    Ok(plans)
}

/// `cargo build --release --target <triple> -p ...` (or `cargo zigbuild`) for
/// all FMU crates at once, with the build-machine paths remapped (see
/// [`encoded_rustflags`]); returns the cdylib built for each manifest path
/// (from cargo's artifact messages, so the lib name, profile directory and
/// target directory are cargo's own).
fn build(
    root: &Path,
    target_dir: &Path,
    paths: &BuildPaths,
    packages: &[&str],
    plan: &Plan,
    tools: &Toolchains,
) -> Result<BTreeMap<PathBuf, PathBuf>> {
    let p = plan.platform;
    let mut cmd = Command::new(cargo());
    let target = if plan.system_linker {
        p.triple.to_string()
    } else {
        p.cargo_target()
    };
    let verb = if p.linker == Linker::Zig && !plan.system_linker {
        "zigbuild"
    } else {
        "build"
    };
    cmd.current_dir(root)
        .env("PATH", &tools.path)
        .env("CARGO_ENCODED_RUSTFLAGS", encoded_rustflags(paths))
        .env_remove("RUSTFLAGS")
        .args([
            verb,
            "--release",
            "--message-format=json-render-diagnostics",
        ])
        .args(["--target", &target, "--target-dir"])
        .arg(target_dir);
    if let Linker::Gcc(cc) = p.linker {
        let var = format!(
            "CARGO_TARGET_{}_LINKER",
            p.triple.to_uppercase().replace('-', "_")
        );
        cmd.env(var, cc);
    }
    for pkg in packages {
        cmd.args(["-p", pkg]);
    }
    eprintln!(
        "xtask: {}: cargo {verb} --release --target {target} -p {}",
        p.tuple,
        packages.join(" -p ")
    );
    let stdout = run_checked(&mut cmd)?;
    let suffix = format!(".{}", p.ext);
    let mut libs = BTreeMap::new();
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
        if let Some(lib) = files
            .iter()
            .filter_map(Value::as_str)
            .find(|f| f.ends_with(&suffix))
        {
            libs.insert(PathBuf::from(manifest), PathBuf::from(lib));
        }
    }
    Ok(libs)
}

/// One platform's binary of an FMU: the platform and the library's bytes.
pub type Binary<'a> = (&'static Platform, &'a [u8]);

/// The `binaries/` folder of a platform in an FMU of this FMI version, if
/// the version has a name for it.
pub fn binary_folder(fmu: &Fmu, p: &Platform) -> Option<&'static str> {
    if fmu.fmi2 { p.fmi2 } else { Some(p.tuple) }
}

/// The files of one FMU archive: every binary whose platform has a folder in
/// the FMU's FMI version, as `binaries/<folder>/<id>.<ext>`, and, for an FMI
/// 3.0 FMU with bus terminals, `terminalsAndIcons/terminalsAndIcons.xml` and
/// `extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml` (the model
/// crate's `fmi3_bus_files()`; zipped like every other entry).
pub fn entries(fmu: &Fmu, binaries: &[Binary<'_>]) -> Result<Entries> {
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
    let files: Vec<(String, &[u8])> = binaries
        .iter()
        .filter_map(|(p, bytes)| {
            binary_folder(fmu, p).map(|dir| (format!("binaries/{dir}/{id}.{}", p.ext), *bytes))
        })
        .collect();
    if files.is_empty() {
        return Err(format!("{}: no binary for any platform of the FMU", fmu.package).into());
    }
    let html = match fmu.documentation {
        Some(f) => f().map_err(|e| format!("{}: documentation_html() failed: {e}", fmu.package))?,
        None => {
            let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
            summary.to_html(id, &names)
        }
    };
    let extra = (fmu.extra_files)()
        .map_err(|e| format!("{}: fmi3_bus_files() failed: {e}", fmu.package))?;
    if fmu.fmi2 && !extra.is_empty() {
        return Err(format!(
            "{}: an FMI 2.0 FMU carries no FMI 3.0 layered-standard files",
            fmu.package
        )
        .into());
    }
    let mut e = Entries::new();
    e.add("modelDescription.xml", xml)?;
    for (name, text) in extra {
        e.add(name, text)?;
    }
    for (name, bytes) in files {
        e.add(name, bytes)?;
    }
    e.add("documentation/index.html", html)?;
    e.add("documentation/licenses/LICENSE.txt", LICENSE_TXT)?;
    Ok(e)
}

/// The binaries of one build of every FMU crate: per platform, the library
/// of each manifest path, read into memory.
struct Built {
    plan: Plan,
    libs: BTreeMap<PathBuf, (PathBuf, Vec<u8>)>,
}

/// Builds every planned platform (each in turn: one cargo run per platform)
/// and reads the libraries. A platform that fails does not stop the others;
/// then the error names every failed platform, and nothing is packaged.
/// (`build_one` is [`build`] with everything but the plan given.)
fn build_all(
    packages: &[&str],
    manifests: &[PathBuf],
    plans: &[Plan],
    mut build_one: impl FnMut(&Plan) -> Result<BTreeMap<PathBuf, PathBuf>>,
) -> Result<Vec<Built>> {
    let mut out = Vec::new();
    let mut failed = Vec::new();
    for plan in plans {
        let tuple = plan.platform.tuple;
        let libs = match build_one(plan) {
            Ok(l) => l,
            Err(e) => {
                eprintln!("xtask: {tuple}: build failed: {e}");
                failed.push(format!("{tuple}: {e}"));
                continue;
            }
        };
        let mut read = BTreeMap::new();
        for (pkg, manifest) in packages.iter().zip(manifests) {
            let Some(path) = libs.get(manifest) else {
                failed.push(format!(
                    "{tuple}: {pkg}: cargo built no cdylib \
                     (is crate-type = [\"cdylib\", \"rlib\"] set?)"
                ));
                continue;
            };
            match fs::read(path) {
                Ok(bytes) => {
                    read.insert(manifest.clone(), (path.clone(), bytes));
                }
                Err(e) => failed.push(format!("{tuple}: {}: {e}", path.display())),
            }
        }
        out.push(Built {
            plan: *plan,
            libs: read,
        });
    }
    if !failed.is_empty() {
        return Err(format!(
            "{} of {} platform(s) failed; no FMU was written:\n  {}",
            plans.len()
                - out
                    .iter()
                    .filter(|b| b.libs.len() == packages.len())
                    .count(),
            plans.len(),
            failed.join("\n  ")
        )
        .into());
    }
    Ok(out)
}

/// The binaries of one FMU from every platform's build.
fn binaries_of<'a>(built: &'a [Built], manifest: &Path) -> Result<Vec<Binary<'a>>> {
    built
        .iter()
        .map(|b| {
            b.libs
                .get(manifest)
                .map(|(_, bytes)| (b.plan.platform, bytes.as_slice()))
                .ok_or_else(|| {
                    format!(
                        "{}: no library for {}",
                        b.plan.platform.tuple,
                        manifest.display()
                    )
                    .into()
                })
        })
        .collect()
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
    let tools = Toolchains::find(&root);
    let plans = plan(opts.platforms.as_deref(), &tools)?;
    // The remapped release build has a target directory of its own: its
    // RUSTFLAGS differ from a plain `cargo build --release`, and in one directory
    // the two would rebuild (overwrite) each other's artifacts every time.
    let build_dir = meta.target_directory.join("fmu-build");
    let remap = BuildPaths::new(&root, &build_dir);
    let build_one = |plan: &Plan| build(&root, &build_dir, &remap, &packages, plan, &tools);
    let built = build_all(&packages, &manifests, &plans, build_one)?;
    if opts.check_reproducible {
        for b in &built {
            for (path, bytes) in b.libs.values() {
                if let Some(dir) = remap.leaked_in(bytes) {
                    return Err(format!(
                        "{}: {} contains the build-machine path {}",
                        b.plan.platform.tuple,
                        path.display(),
                        dir.display()
                    )
                    .into());
                }
            }
        }
    }

    let out_dir = meta.target_directory.join("fmu");
    let out_dir2 = out_dir.join("fmi2");
    fs::create_dir_all(&out_dir2).map_err(|e| format!("{}: {e}", out_dir2.display()))?;
    let fmi2_platforms: Vec<&str> = plans.iter().filter_map(|p| p.platform.fmi2).collect();
    let mut written = Vec::new();
    for (fmu, manifest) in fmus.iter().zip(&manifests) {
        if fmu.fmi2 && fmi2_platforms.is_empty() {
            eprintln!(
                "xtask: {}: not written: FMI 2.0 has no folder for any platform built \
                 (it names x86_64 only: linux64, win64, darwin64)",
                fmu.package
            );
            continue;
        }
        let bins = binaries_of(&built, manifest)?;
        let bytes = write_zip(&entries(fmu, &bins)?)?;
        let dir = if fmu.fmi2 { &out_dir2 } else { &out_dir };
        let path = dir.join(format!("{}.fmu", fmu.model_identifier));
        write_atomically(&path, &bytes)?;
        if opts.check_reproducible {
            // Same inputs rendered and zipped again, and the file read back.
            let again = write_zip(&entries(fmu, &bins)?)?;
            if again != bytes || fs::read(&path)? != bytes {
                return Err(format!("{}: zipping twice differs", path.display()).into());
            }
        }
        println!("{}", path.display());
        written.push((fmu, manifest, path, bytes));
    }
    let paths: Vec<PathBuf> = written.iter().map(|w| w.2.clone()).collect();
    remove_stale(&out_dir, &paths)?;
    remove_stale(&out_dir2, &paths)?;
    if fmi2_platforms.is_empty() {
        remove_stale_ssp(&out_dir)?;
    } else {
        let ssp = crate::ssp::write(&out_dir, &out_dir2)?;
        println!("{}", ssp.display());
    }
    report(&built, fmus, &manifests);

    if opts.check_reproducible {
        let rebuilt = meta.with_workspace_dependencies(&packages);
        eprintln!(
            "xtask: --check-reproducible: no build-machine path in any binary ({} checked: {}); \
             clean rebuild of {} for {}",
            remap.remaps.len() + remap.extra.len(),
            remap
                .remaps
                .iter()
                .map(|(from, to)| format!("{} -> {to}", from.display()))
                .chain(
                    remap
                        .extra
                        .iter()
                        .map(|d| format!("{} (not in any)", d.display()))
                )
                .collect::<Vec<_>>()
                .join(", "),
            rebuilt.join(" "),
            plans
                .iter()
                .map(|p| p.platform.tuple)
                .collect::<Vec<_>>()
                .join(" ")
        );
        for plan in &plans {
            let mut clean = Command::new(cargo());
            clean
                .current_dir(&root)
                .args(["clean", "--release", "--target", plan.platform.triple])
                .arg("--target-dir")
                .arg(&build_dir);
            for p in &rebuilt {
                clean.args(["-p", p]);
            }
            run_checked(&mut clean)?;
        }
        let again = build_all(&packages, &manifests, &plans, build_one)?;
        for (first, second) in built.iter().zip(&again) {
            for (manifest, (path, bytes)) in &first.libs {
                let same = second.libs.get(manifest).is_some_and(|(_, b)| b == bytes);
                if !same {
                    return Err(format!(
                        "{}: the rebuilt {} differs from the first build",
                        first.plan.platform.tuple,
                        path.display()
                    )
                    .into());
                }
            }
        }
        for (fmu, manifest, path, bytes) in &written {
            if &write_zip(&entries(fmu, &binaries_of(&again, manifest)?)?)? != bytes {
                return Err(format!("{}: repackaging differs", path.display()).into());
            }
            eprintln!(
                "xtask: {} is reproducible ({} bytes; no build-machine path in its binaries; \
                 zipped twice, rebuilt and zipped again)",
                path.display(),
                bytes.len()
            );
        }
    }
    Ok(paths)
}

/// Prints which platforms were built, how, and each binary's size.
fn report(built: &[Built], fmus: &[Fmu], manifests: &[PathBuf]) {
    eprintln!("xtask: built {} platform(s):", built.len());
    for b in built {
        let sizes: Vec<String> = fmus
            .iter()
            .zip(manifests)
            .filter(|(f, _)| binary_folder(f, b.plan.platform).is_some())
            .filter_map(|(f, m)| {
                b.libs.get(m).map(|(_, bytes)| {
                    let v = if f.fmi2 { " (FMI 2.0)" } else { "" };
                    format!("{}{v} {} KiB", f.model_identifier, bytes.len() / 1024)
                })
            })
            .collect();
        eprintln!(
            "xtask:   {:<15} {} : {}",
            b.plan.platform.tuple,
            b.plan.built_by(),
            sizes.join(", ")
        );
    }
}

/// Removes `BlindGraspPaper*.ssp` when no FMI 2.0 FMU was written this time.
fn remove_stale_ssp(out_dir: &Path) -> Result<()> {
    for entry in fs::read_dir(out_dir)? {
        let path = entry?.path();
        if path.extension().is_some_and(|x| x == "ssp") {
            fs::remove_file(&path)?;
            eprintln!("xtask: removed stale {}", path.display());
        }
    }
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    fn plans(tuples: &[&str]) -> Vec<Plan> {
        tuples
            .iter()
            .map(|t| Plan {
                platform: platform::by_tuple(t).expect("known"),
                system_linker: false,
            })
            .collect()
    }

    #[test]
    fn one_failing_platform_fails_the_set_and_names_it() {
        let dir = std::env::temp_dir().join(format!("xtask-build-all-{}", std::process::id()));
        fs::create_dir_all(&dir).expect("dir");
        let lib = dir.join("libM.so");
        fs::write(&lib, b"so").expect("write");
        let manifests = vec![PathBuf::from("/m/Cargo.toml")];
        let plans = plans(&["x86_64-linux", "x86_64-windows", "aarch64-linux"]);
        let mut tried = Vec::new();
        let e = build_all(&["m"], &manifests, &plans, |p| {
            tried.push(p.platform.tuple);
            if p.platform.tuple == "x86_64-windows" {
                Err("linker `x86_64-w64-mingw32-gcc` failed".into())
            } else {
                Ok(BTreeMap::from([(manifests[0].clone(), lib.clone())]))
            }
        })
        .err()
        .expect("a failed platform is an error")
        .to_string();
        // Every platform is tried, so the message names all that failed.
        assert_eq!(tried, ["x86_64-linux", "x86_64-windows", "aarch64-linux"]);
        assert!(
            e.contains("1 of 3 platform(s) failed; no FMU was written"),
            "{e}"
        );
        assert!(e.contains("x86_64-windows: linker"), "{e}");
        assert!(!e.contains("aarch64-linux:"), "{e}");

        // A build that succeeds but yields no library for a package fails too.
        let e = build_all(&["m"], &manifests, &plans[..1], |_| Ok(BTreeMap::new()))
            .err()
            .expect("missing cdylib")
            .to_string();
        assert!(e.contains("x86_64-linux: m: cargo built no cdylib"), "{e}");

        let ok = build_all(&["m"], &manifests, &plans, |_| {
            Ok(BTreeMap::from([(manifests[0].clone(), lib.clone())]))
        })
        .expect("all built");
        assert_eq!(ok.len(), 3);
        let bins = binaries_of(&ok, &manifests[0]).expect("binaries");
        assert_eq!(bins.len(), 3);
        fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn without_zig_only_the_default_run_falls_back_to_the_system_linker() {
        let no_zig = Toolchains {
            zigbuild: None,
            path: std::env::var_os("PATH").unwrap_or_default(),
        };
        let host = platform::by_tuple(&platform::host_tuple()).expect("a known host");
        let plans = plan(None, &no_zig).expect("the host still builds");
        let own = plans
            .iter()
            .find(|p| p.platform == host)
            .expect("the host platform is planned");
        assert!(own.system_linker, "{own:?}");
        assert!(own.built_by().contains("system linker"));
        for p in &plans {
            // No zig: every other zig platform is left out.
            assert!(
                p.platform == host || p.platform.linker != Linker::Zig,
                "{p:?}"
            );
        }
        let e = plan(Some(&[host]), &no_zig)
            .expect_err("asked by name: refused")
            .to_string();
        assert!(e.contains("cannot build the platforms asked for"), "{e}");
        assert!(e.contains("cargo-zigbuild not found"), "{e}");
    }

    #[test]
    fn fmi2_archives_carry_only_the_platforms_fmi2_names() {
        let fmu = crate::fmus::FMUS
            .iter()
            .find(|f| f.fmi2)
            .expect("an FMI 2.0 FMU");
        let fmu3 = crate::fmus::FMUS
            .iter()
            .find(|f| !f.fmi2)
            .expect("an FMI 3.0 FMU");
        let all: Vec<Binary<'_>> = platform::PLATFORMS.iter().map(|p| (p, &b"x"[..])).collect();
        let names = |f: &Fmu| -> Vec<String> {
            entries(f, &all)
                .expect("entries")
                .names()
                .filter(|n| n.starts_with("binaries/"))
                .map(str::to_string)
                .collect()
        };
        let id = fmu.model_identifier;
        assert_eq!(
            names(fmu),
            [
                format!("binaries/darwin64/{id}.dylib"),
                format!("binaries/linux64/{id}.so"),
                format!("binaries/win64/{id}.dll"),
            ]
        );
        let id3 = fmu3.model_identifier;
        assert_eq!(
            names(fmu3),
            [
                format!("binaries/aarch64-darwin/{id3}.dylib"),
                format!("binaries/aarch64-linux/{id3}.so"),
                format!("binaries/x86_64-darwin/{id3}.dylib"),
                format!("binaries/x86_64-linux/{id3}.so"),
                format!("binaries/x86_64-windows/{id3}.dll"),
            ]
        );
        // An FMI 2.0 FMU with no platform it can name is refused.
        let arm = [(
            platform::by_tuple("aarch64-linux").expect("known"),
            &b"x"[..],
        )];
        let e = entries(fmu, &arm).expect_err("refused").to_string();
        assert!(e.contains("no binary for any platform"), "{e}");
    }

    #[test]
    fn fmi3_fmus_with_bus_terminals_carry_the_ls_bus_files_zipped_like_the_rest() {
        use std::io::Read;
        const LS: [&str; 2] = [
            "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml",
            "terminalsAndIcons/terminalsAndIcons.xml",
        ];
        let all: Vec<Binary<'_>> = platform::PLATFORMS.iter().map(|p| (p, &b"x"[..])).collect();
        let mut fixture = None;
        for f in crate::fmus::FMUS {
            let files = (f.extra_files)().expect("files");
            let e = entries(f, &all).expect("entries");
            let has: Vec<bool> = LS.iter().map(|n| e.names().any(|x| x == *n)).collect();
            if f.fmi2 {
                assert!(files.is_empty(), "{}", f.package);
                assert_eq!(has, [false, false], "{}", f.package);
                continue;
            }
            assert_eq!(has, [!files.is_empty(); 2], "{}", f.package);
            if f.model_identifier == "ClockedGain" {
                fixture = Some((files, e));
            }
        }
        let (files, e) = fixture.expect("the ClockedGain fixture is listed");
        assert_eq!(files.len(), 2, "the fixture has a bus terminal");
        let bytes = write_zip(&e).expect("zip");
        assert_eq!(
            write_zip(&e).expect("zip"),
            bytes,
            "same entries, same bytes"
        );
        let mut ar = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
        for (path, text) in &files {
            let mut z = ar.by_name(path).expect("entry");
            let t = z.last_modified().expect("time");
            assert_eq!(
                (
                    t.year(),
                    t.month(),
                    t.day(),
                    t.hour(),
                    t.minute(),
                    t.second()
                ),
                (1980, 1, 1, 0, 0, 0)
            );
            assert_eq!(z.unix_mode().map(|m| m & 0o777), Some(0o644), "{path}");
            let mut s = String::new();
            z.read_to_string(&mut s).expect("utf-8");
            assert_eq!(&s, text);
        }
        // an FMI 2.0 FMU with such files is refused
        let fmu2 = crate::fmus::FMUS
            .iter()
            .find(|f| f.fmi2)
            .expect("an FMI 2.0 FMU");
        let bad = Fmu {
            extra_files: || Ok(vec![("terminalsAndIcons/x.xml".into(), "<x/>".into())]),
            ..*fmu2
        };
        let err = entries(&bad, &all).expect_err("refused").to_string();
        assert!(err.contains("an FMI 2.0 FMU carries no FMI 3.0"), "{err}");
    }
}
