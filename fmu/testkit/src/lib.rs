//! Test support shared by the FMU crates' tests (a dev-dependency only): locating
//! the built cdylib next to the test executable, the packaged FMU or one assembled
//! from the cdylib and the rendered modelDescription.xml, and [`raw_driver!`], a
//! thin driver over the exported C ABI for what the `fmi` crate's importer lacks
//! (FMU state, interval queries), and [`fmi2_misuse_suite!`], the FMI 2.0 misuse
//! matrix of both FMI 2.0 builds.
#![allow(clippy::missing_safety_doc)]

pub mod alloc_count;
mod fmi2_misuse;
pub mod load_cycles;

use std::io::Write;
use std::path::{Path, PathBuf};

#[doc(hidden)]
pub use fmi_layer;

/// The resident set size of this process [bytes], from `/proc/self/statm` (pages ×
/// 4096): the memory figure of the instantiate/free tests.
///
/// # Panics
/// If `/proc/self/statm` cannot be read (not Linux).
pub fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").expect("statm");
    let pages: u64 = s
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .expect("rss");
    pages * 4096
}

/// Load–use–unload cycles of `so` through the dynamic loader (see
/// [`load_cycles`]): 100 warm-up cycles (`LOAD_WARMUP` overrides), then `cycles`
/// measured; prints the figure
/// and asserts that the resident set grew by less than 2 MB.
///
/// # Panics
/// If a cycle fails or the memory grew by 2 MB or more.
pub fn assert_no_leak_per_load(so: &Path, api: load_cycles::Api, token: &str, cycles: usize) {
    let t = std::time::Instant::now();
    let warmup = std::env::var("LOAD_WARMUP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let g = load_cycles::load_unload_growth(so, api, token, warmup, cycles)
        .unwrap_or_else(|e| panic!("{}: {e}", so.display()));
    println!(
        "{}: {} load/instantiate/free/unload cycles ({api:?}): RSS {} -> {} KiB, growth {} KiB ({:.1} s)",
        so.display(),
        g.cycles,
        g.rss_before / 1024,
        g.rss_after / 1024,
        g.bytes() / 1024,
        t.elapsed().as_secs_f64()
    );
    assert!(
        g.bytes() < 2 << 20,
        "{}: RSS grew by {} KiB over {} load/unload cycles (limit 2048 KiB)",
        so.display(),
        g.bytes() / 1024,
        g.cycles
    );
}

/// Expands to the test `load_unload_cycles_keep_memory_flat` of an FMU crate: its
/// built library loaded with `dlopen`, one instance instantiated, initialised,
/// terminated and freed, the library unloaded with `dlclose`, 10 000 times
/// (`LOAD_CYCLES` overrides): the resident set grows by less than 2 MB (see
/// [`assert_no_leak_per_load`]). Run with `--nocapture` for the figure.
///
/// `load_unload_test!(id: "ModelIdentifier", package: "cargo-package", api: Fmi3,
/// token: expr, xml: path)`: `token` the instantiation token (FMI 3.0) or GUID
/// (FMI 2.0), `xml` the crate's `fn() -> String` rendering its modelDescription.
#[macro_export]
macro_rules! load_unload_test {
    (id: $id:literal, package: $pkg:literal, api: $api:ident, token: $token:expr, xml: $xml:path $(,)?) => {
        #[test]
        fn load_unload_cycles_keep_memory_flat() {
            let so = $crate::cdylib_path(&$crate::Built {
                model_identifier: $id,
                package: $pkg,
                model_description_xml: $xml,
            });
            let cycles = ::std::env::var("LOAD_CYCLES")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(10_000);
            $crate::assert_no_leak_per_load(&so, $crate::load_cycles::Api::$api, &$token, cycles);
        }
    };
}

/// The `guid` attribute of an FMI 2.0 modelDescription.xml.
///
/// # Panics
/// If the XML has none.
pub fn fmi2_guid(xml: &str) -> String {
    xml.split("guid=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .expect("guid in the XML")
        .to_string()
}

/// One FMU crate under test.
#[derive(Debug, Clone, Copy)]
pub struct Built {
    /// The model identifier (also the cdylib's lib name).
    pub model_identifier: &'static str,
    /// The cargo package (for the hint in error messages).
    pub package: &'static str,
    /// The crate's rendered modelDescription.xml.
    pub model_description_xml: fn() -> String,
}

/// The FMI 3.0 platform tuple of this build, `<arch>-<sys>`: the folder
/// `binaries/<tuple>/` of an FMU that holds this platform's binary
/// (`x86_64-linux`, `aarch64-linux`, `x86_64-windows`, `aarch64-darwin`, ...).
///
/// # Panics
/// On an architecture or operating system the FMI 3.0 standard names no tuple for.
pub fn fmi3_platform() -> String {
    let arch = match std::env::consts::ARCH {
        "x86" => "x86",
        "x86_64" => "x86_64",
        "arm" => "aarch32",
        "aarch64" => "aarch64",
        other => panic!("no FMI 3.0 platform tuple for the architecture {other}"),
    };
    let sys = match std::env::consts::OS {
        "linux" => "linux",
        "windows" => "windows",
        "macos" => "darwin",
        other => panic!("no FMI 3.0 platform tuple for the operating system {other}"),
    };
    format!("{arch}-{sys}")
}

/// `binaries/<platform>/<id>.<so|dll|dylib>`: where an FMI 3.0 FMU holds the
/// binary of this build's platform ([`fmi3_platform`]).
pub fn fmi3_binary_entry(model_identifier: &str) -> String {
    format!(
        "binaries/{}/{model_identifier}{}",
        fmi3_platform(),
        std::env::consts::DLL_SUFFIX
    )
}

/// `target/[<triple>/]<profile>/lib<id>.so` (`<id>.dll` on Windows, `lib<id>.dylib`
/// on macOS), next to the test executable's `deps/`; refuses a cdylib older than
/// the crate's rlib (`cargo test` rebuilds the rlib, not the cdylib).
pub fn cdylib_path(b: &Built) -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>");
    let so = profile_dir.join(format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        b.model_identifier,
        std::env::consts::DLL_SUFFIX
    ));
    let hint = format!(
        "run `cargo build -p {0}` before `cargo test -p {0}`",
        b.package
    );
    assert!(so.is_file(), "{} not found: {hint}", so.display());
    let mtime = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let prefix = format!("lib{}-", b.model_identifier);
    let newest_rlib = std::fs::read_dir(profile_dir.join("deps"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&prefix) && n.ends_with(".rlib"))
        })
        .filter_map(|p| mtime(&p))
        .max();
    if let (Some(so_t), Some(rlib_t)) = (mtime(&so), newest_rlib) {
        assert!(
            so_t + std::time::Duration::from_secs(5) >= rlib_t,
            "{} is older than the crate's rlib: {hint}",
            so.display()
        );
    }
    so
}

/// A unique temporary directory `<tmp>/<prefix>-<tag>-<pid>-<ns>` (removed by the
/// caller).
pub fn temp_dir(prefix: &str, tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "{prefix}-{tag}-{}-{:?}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    ));
    std::fs::create_dir_all(&d).expect("create temp dir");
    d
}

/// The packaged FMU from `$FMU_DIR` (default `<repo>/target/fmu`) if it exists,
/// matches this build and holds this platform's binary; otherwise one assembled
/// in `dir` from the built cdylib and the rendered modelDescription.xml.
pub fn fmu_file(b: &Built, dir: &Path) -> PathBuf {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let fmu_dir = std::env::var_os("FMU_DIR").map_or(repo.join("target/fmu"), PathBuf::from);
    let name = format!("{}.fmu", b.model_identifier);
    let xml = (b.model_description_xml)();
    let packaged = fmu_dir.join(&name);
    if packaged.is_file() && packaged_matches(&packaged, &xml, b.model_identifier) {
        return packaged;
    }
    let path = dir.join(&name);
    let file = std::fs::File::create(&path).expect("create fmu");
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("modelDescription.xml", opts).expect("zip");
    z.write_all(xml.as_bytes()).expect("zip");
    z.start_file(fmi3_binary_entry(b.model_identifier), opts)
        .expect("zip");
    z.write_all(&std::fs::read(cdylib_path(b)).expect("read cdylib"))
        .expect("zip");
    z.finish().expect("zip");
    path
}

/// Asserts that the crate's rendered modelDescription.xml equals the committed
/// golden copy `modelDescription/golden/<id>.xml`, naming the first line that
/// drifted. With `UPDATE_GOLDEN` set it first writes the rendered XML there (to
/// accept an intended change).
pub fn assert_matches_golden(b: &Built) {
    assert_xml_matches_golden(
        &(b.model_description_xml)(),
        &format!("{}.xml", b.model_identifier),
    );
}

/// Asserts that `xml` equals the committed golden copy
/// `modelDescription/golden/<relative>` (for example `fmi2/HandObjectPlant.xml`),
/// naming the first line that drifted; with `UPDATE_GOLDEN` set it first writes
/// `xml` there.
pub fn assert_xml_matches_golden(xml: &str, relative: &str) {
    assert_text_matches_golden(xml, &golden_dir().join(relative), "modelDescription.xml");
}

/// `modelDescription/golden/` of the repository.
fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/golden")
}

/// Asserts that `text` equals the file `path`, naming the first line that
/// drifted (`what` names the rendered file); with `UPDATE_GOLDEN` set it first
/// writes `text` there.
fn assert_text_matches_golden(text: &str, path: &Path, what: &str) {
    if let Err(e) = text_matches_golden(text, path, what, update_golden()) {
        panic!("{e}");
    }
}

fn update_golden() -> bool {
    std::env::var_os("UPDATE_GOLDEN").is_some()
}

/// [`assert_text_matches_golden`] as a result; `update` writes `text` first.
fn text_matches_golden(text: &str, path: &Path, what: &str, update: bool) -> Result<(), String> {
    if update {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let golden = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: {e} (run with UPDATE_GOLDEN=1 once)", path.display()))?;
    if golden != text {
        let line = golden
            .lines()
            .zip(text.lines())
            .position(|(a, b)| a != b)
            .map_or(golden.lines().count().min(text.lines().count()), |i| i);
        return Err(format!(
            "{what} drifted from {} at line {}:\n golden:   {:?}\n rendered: {:?}\n(run with UPDATE_GOLDEN=1 if intended)",
            path.display(),
            line + 1,
            golden.lines().nth(line),
            text.lines().nth(line)
        ));
    }
    Ok(())
}

/// Every file under `dir` (recursively), as paths relative to it with `/`,
/// sorted; empty if `dir` does not exist.
fn files_under(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else if let Ok(rel) = p.strip_prefix(root) {
                let parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                out.push(parts.join("/"));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// Asserts that the files an FMI 3.0 FMU packages beside its
/// modelDescription.xml (`files`: `(archive path, text)`, the model crate's
/// `fmi3_bus_files()`: the FMI-LS-BUS `terminalsAndIcons.xml` and manifest)
/// equal the committed golden copies `modelDescription/golden/<id>/<archive
/// path>`, naming the first line that drifted, and that no other file lies in
/// that folder (a golden copy of a file the FMU no longer carries). With
/// `UPDATE_GOLDEN` set it first writes them there and removes the others.
pub fn assert_fmi3_files_match_golden(model_identifier: &str, files: &[(String, String)]) {
    let dir = golden_dir().join(model_identifier);
    if let Err(e) = files_match_golden(&dir, files, update_golden()) {
        panic!("{model_identifier}: {e}");
    }
}

/// [`assert_fmi3_files_match_golden`] for the golden folder `dir`, as a result.
fn files_match_golden(dir: &Path, files: &[(String, String)], update: bool) -> Result<(), String> {
    let rendered: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
    if update {
        for stale in files_under(dir) {
            if !rendered.contains(&stale.as_str()) {
                std::fs::remove_file(dir.join(&stale))
                    .map_err(|e| format!("removing the stale {stale}: {e}"))?;
            }
        }
    }
    for (path, text) in files {
        text_matches_golden(text, &dir.join(path), path, update)?;
    }
    let extra: Vec<String> = files_under(dir)
        .into_iter()
        .filter(|f| !rendered.contains(&f.as_str()))
        .collect();
    if !extra.is_empty() {
        return Err(format!(
            "{}: golden copies of files that are not rendered: {extra:?} \
             (run with UPDATE_GOLDEN=1 if intended)",
            dir.display()
        ));
    }
    Ok(())
}

fn packaged_matches(fmu: &Path, xml: &str, model_identifier: &str) -> bool {
    let Ok(f) = std::fs::File::open(fmu) else {
        return false;
    };
    let Ok(mut z) = zip::ZipArchive::new(f) else {
        return false;
    };
    if z.by_name(&fmi3_binary_entry(model_identifier)).is_err() {
        return false;
    }
    let Ok(mut md) = z.by_name("modelDescription.xml") else {
        return false;
    };
    let mut s = String::new();
    std::io::Read::read_to_string(&mut md, &mut s).is_ok() && s == xml
}

/// Expands to a thin driver over the `fmi3*` functions of an FMU's cdylib crate (its
/// rlib, the same code as the cdylib): `Raw` (one instance, freed on drop) and its
/// helpers. Invoke inside a test module: `pub mod raw { fmu_testkit::raw_driver!(MyFmu); }`.
#[macro_export]
macro_rules! raw_driver {
    ($fmu:ident) => {
        use std::ffi::{CStr, CString, c_void};
        use std::ptr::{null, null_mut};
        use std::sync::Mutex;
        use $crate::fmi_layer::abi::*;
        #[allow(unused_imports)]
        use $fmu as fmu;

        pub type Log = Mutex<Vec<(fmi3Status, String)>>;

        unsafe extern "C" fn log_cb(
            env: *mut c_void,
            status: fmi3Status,
            _cat: fmi3String,
            msg: fmi3String,
        ) {
            // SAFETY: env is the Box<Log> given at instantiation; msg is NUL-terminated.
            unsafe {
                let log = &*(env as *const Log);
                let m = CStr::from_ptr(msg).to_string_lossy().into_owned();
                log.lock().expect("log").push((status, m));
            }
        }

        /// One instance, freed on drop.
        pub struct Raw {
            pub inst: fmi3Instance,
            pub log: Box<Log>,
        }

        impl Raw {
            pub fn new(event_mode: bool) -> Raw {
                let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
                let tok = CString::new(fmu::instantiation_token()).expect("token");
                // SAFETY: valid strings, callback and environment (the boxed log outlives the instance).
                let inst = unsafe {
                    fmu::fmi3InstantiateCoSimulation(
                        c"raw".as_ptr(),
                        tok.as_ptr(),
                        null(),
                        false,
                        true,
                        event_mode,
                        false,
                        null(),
                        0,
                        &*log as *const Log as *mut c_void,
                        Some(log_cb),
                        None,
                    )
                };
                assert!(
                    !inst.is_null(),
                    "instantiate: {:?}",
                    log.lock().expect("log")
                );
                Raw { inst, log }
            }

            pub fn messages(&self) -> Vec<(fmi3Status, String)> {
                self.log.lock().expect("log").clone()
            }

            pub fn set_f64(&self, vr: u32, v: &[f64]) -> fmi3Status {
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetFloat64(self.inst, &vr, 1, v.as_ptr(), v.len()) }
            }
            pub fn get_f64(&self, vr: u32, n: usize) -> (fmi3Status, Vec<f64>) {
                let mut v = vec![0.0; n];
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetFloat64(self.inst, &vr, 1, v.as_mut_ptr(), n) };
                (s, v)
            }
            pub fn f64s(&self, vr: u32, n: usize) -> Vec<f64> {
                let (s, v) = self.get_f64(vr, n);
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            pub fn set_bool(&self, vr: u32, v: &[bool]) -> fmi3Status {
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetBoolean(self.inst, &vr, 1, v.as_ptr(), v.len()) }
            }
            pub fn bools(&self, vr: u32, n: usize) -> Vec<bool> {
                let mut v = vec![false; n];
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetBoolean(self.inst, &vr, 1, v.as_mut_ptr(), n) };
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            pub fn set_i32(&self, vr: u32, v: i32) -> fmi3Status {
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetInt32(self.inst, &vr, 1, &v, 1) }
            }
            pub fn set_i64(&self, vr: u32, v: i64) -> fmi3Status {
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetInt64(self.inst, &vr, 1, &v, 1) }
            }
            pub fn i32(&self, vr: u32) -> i32 {
                let mut v = 0;
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetInt32(self.inst, &vr, 1, &mut v, 1) };
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            pub fn u64(&self, vr: u32) -> u64 {
                let mut v = 0;
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetUInt64(self.inst, &vr, 1, &mut v, 1) };
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            pub fn set_string(&self, vr: u32, v: &str) -> fmi3Status {
                let c = CString::new(v).expect("string");
                let p = c.as_ptr();
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetString(self.inst, &vr, 1, &p, 1) }
            }
            pub fn set_clock(&self, vr: u32, on: bool) -> fmi3Status {
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetClock(self.inst, &vr, 1, &on) }
            }
            pub fn interval(&self, vr: u32) -> (fmi3Status, f64) {
                let mut x = 0.0;
                let mut q: fmi3IntervalQualifier = 0;
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetIntervalDecimal(self.inst, &vr, 1, &mut x, &mut q) };
                (s, x)
            }
            pub fn enter_init(&self, t0: f64, t1: f64) -> fmi3Status {
                // SAFETY: live instance.
                unsafe { fmu::fmi3EnterInitializationMode(self.inst, false, 0.0, t0, true, t1) }
            }
            pub fn exit_init(&self) -> fmi3Status {
                // SAFETY: live instance.
                unsafe { fmu::fmi3ExitInitializationMode(self.inst) }
            }
            pub fn enter_event(&self) -> fmi3Status {
                // SAFETY: live instance.
                unsafe { fmu::fmi3EnterEventMode(self.inst) }
            }
            pub fn enter_step(&self) -> fmi3Status {
                // SAFETY: live instance.
                unsafe { fmu::fmi3EnterStepMode(self.inst) }
            }
            pub fn update(&self) -> fmi3Status {
                let (mut a, mut b, mut c, mut d, mut e, mut t) =
                    (false, false, false, false, false, 0.0);
                // SAFETY: live instance, valid out-pointers.
                unsafe {
                    fmu::fmi3UpdateDiscreteStates(
                        self.inst, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t,
                    )
                }
            }
            pub fn do_step(&self, t: f64, h: f64) -> fmi3Status {
                let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                // SAFETY: live instance, valid out-pointers.
                unsafe {
                    fmu::fmi3DoStep(
                        self.inst, t, h, true, &mut ev, &mut term, &mut early, &mut last,
                    )
                }
            }
            /// `fmi3DoStep`; returns the status and `eventHandlingNeeded`.
            pub fn do_step_event(&self, t: f64, h: f64) -> (fmi3Status, bool) {
                let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                // SAFETY: live instance, valid out-pointers.
                let s = unsafe {
                    fmu::fmi3DoStep(
                        self.inst, t, h, true, &mut ev, &mut term, &mut early, &mut last,
                    )
                };
                (s, ev)
            }
            /// `fmi3GetClock` of one clock.
            pub fn get_clock(&self, vr: u32) -> (fmi3Status, bool) {
                let mut on = false;
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetClock(self.inst, &vr, 1, &mut on) };
                (s, on)
            }
            /// `fmi3SetBinary` of one scalar Binary variable.
            pub fn set_binary(&self, vr: u32, v: &[u8]) -> fmi3Status {
                let p = v.as_ptr();
                let n = v.len();
                // SAFETY: live instance, valid buffers.
                unsafe { fmu::fmi3SetBinary(self.inst, &vr, 1, &n, &p, 1) }
            }
            /// `fmi3GetBinary` of one scalar Binary variable (copied).
            pub fn get_binary(&self, vr: u32) -> (fmi3Status, Vec<u8>) {
                let mut n = 0usize;
                let mut p: fmi3Binary = null();
                // SAFETY: live instance, valid out-pointers.
                let s = unsafe { fmu::fmi3GetBinary(self.inst, &vr, 1, &mut n, &mut p, 1) };
                let v = if p.is_null() || n == 0 {
                    Vec::new()
                } else {
                    // SAFETY: the FMU's buffer of n bytes, valid until the next call.
                    unsafe { std::slice::from_raw_parts(p, n) }.to_vec()
                };
                (s, v)
            }
            /// The elements of a UInt64 variable.
            pub fn u64s(&self, vr: u32, k: usize) -> Vec<u64> {
                let mut v = vec![0u64; k];
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetUInt64(self.inst, &vr, 1, v.as_mut_ptr(), k) };
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            /// The elements of an Int32 variable.
            pub fn i32s(&self, vr: u32, k: usize) -> Vec<i32> {
                let mut v = vec![0i32; k];
                // SAFETY: live instance, valid buffers.
                let s = unsafe { fmu::fmi3GetInt32(self.inst, &vr, 1, v.as_mut_ptr(), k) };
                assert_eq!(s, fmi3OK, "get {vr}: {:?}", self.messages());
                v
            }
            pub fn get_state(&self) -> fmi3FMUState {
                let mut s: fmi3FMUState = null_mut();
                // SAFETY: live instance, valid out-pointer.
                assert_eq!(unsafe { fmu::fmi3GetFMUState(self.inst, &mut s) }, fmi3OK);
                s
            }
            pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
                // SAFETY: live instance, a state of it.
                unsafe { fmu::fmi3SetFMUState(self.inst, s) }
            }
            pub fn free_state(&self, mut s: fmi3FMUState) {
                // SAFETY: live instance, a state of it.
                assert_eq!(unsafe { fmu::fmi3FreeFMUState(self.inst, &mut s) }, fmi3OK);
            }
            pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
                let mut n = 0usize;
                // SAFETY: live instance, a state of it, buffers of the reported size.
                unsafe {
                    assert_eq!(
                        fmu::fmi3SerializedFMUStateSize(self.inst, s, &mut n),
                        fmi3OK
                    );
                    let mut b = vec![0u8; n];
                    assert_eq!(
                        fmu::fmi3SerializeFMUState(self.inst, s, b.as_mut_ptr(), n),
                        fmi3OK
                    );
                    b
                }
            }
            pub fn deserialize(&self, b: &[u8]) -> (fmi3Status, fmi3FMUState) {
                let mut s: fmi3FMUState = null_mut();
                // SAFETY: live instance, valid buffers.
                let st =
                    unsafe { fmu::fmi3DeserializeFMUState(self.inst, b.as_ptr(), b.len(), &mut s) };
                (st, s)
            }
            /// The current FMU state, serialised (the state is freed).
            pub fn serialized_state(&self) -> Vec<u8> {
                let st = self.get_state();
                let b = self.serialize(st);
                self.free_state(st);
                b
            }
            /// Deserialising `b` must fail with fmi3Error, hand out no state and log
            /// an error about the state.
            pub fn assert_state_refused(&self, b: &[u8], what: &str) {
                let before = self.messages().len();
                let (code, st) = self.deserialize(b);
                assert_eq!(code, fmi3Error, "{what}: accepted");
                assert!(st.is_null(), "{what}: a state was handed out");
                let msgs = self.messages();
                assert!(
                    msgs[before..]
                        .iter()
                        .any(|(s, m)| *s == fmi3Error && m.contains("state")),
                    "{what}: no log line: {:?}",
                    &msgs[before..]
                );
            }
            /// `good` (this instance's serialised state) is accepted and gives back
            /// the same bytes; every [`$crate::damaged_states`] form of it (≥ 1000
            /// bit flips) is refused, by fresh instances made with `event_mode`,
            /// and the other version is named in the log.
            pub fn assert_only_intact_state_accepted(&self, good: &[u8], event_mode: bool) {
                let (code, st) = self.deserialize(good);
                assert_eq!(code, fmi3OK, "{:?}", self.messages());
                assert_eq!(self.serialize(st), good);
                self.free_state(st);
                let damaged = $crate::damaged_states(good);
                let flips = damaged
                    .iter()
                    .filter(|(w, _)| w.contains("flipped"))
                    .count();
                assert!(flips >= 1000, "{flips} flips");
                let mut probe = Raw::new(event_mode);
                for (k, (what, bytes)) in damaged.iter().enumerate() {
                    if k % 500 == 499 {
                        probe = Raw::new(event_mode); // bound the message log
                    }
                    probe.assert_state_refused(bytes, what);
                }
                let msgs = probe.messages();
                assert!(
                    msgs.iter().any(|(_, m)| m.contains("format version")),
                    "{msgs:?}"
                );
            }
        }

        impl Drop for Raw {
            fn drop(&mut self) {
                // SAFETY: the instance is live and freed once.
                unsafe { fmu::fmi3FreeInstance(self.inst) }
            }
        }
    };
}

/// Every damaged form of a serialised FMU state that must be refused, each with
/// what was done to it: every truncation, one byte appended, every single-bit
/// flip, and the next format version with a valid checksum (the layer's header:
/// the version at byte 8, the FNV-1a checksum in the last 8 bytes).
pub fn damaged_states(good: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = (0..good.len())
        .map(|len| (format!("truncated to {len}"), good[..len].to_vec()))
        .collect();
    let mut longer = good.to_vec();
    longer.push(0);
    out.push(("one byte appended".into(), longer));
    for byte in 0..good.len() {
        for bit in 0..8 {
            let mut b = good.to_vec();
            b[byte] ^= 1 << bit;
            out.push((format!("bit {bit} of byte {byte} flipped"), b));
        }
    }
    if good.len() > 16 {
        let mut v = good.to_vec();
        v[8] = v[8].wrapping_add(1);
        let n = v.len() - 8;
        let sum = fmi_layer::fnv::fnv1a64(&v[..n], fmi_layer::fnv::FNV_OFFSET);
        v[n..].copy_from_slice(&sum.to_le_bytes());
        out.push(("format version + 1".into(), v));
    }
    out
}

#[cfg(test)]
mod golden_tests {
    use super::*;

    #[test]
    fn golden_files_drift_missing_and_stale_copies_are_refused() {
        let dir = temp_dir("testkit", "golden");
        let files = vec![
            ("a/one.xml".to_string(), "<one/>\n".to_string()),
            ("two.xml".to_string(), "<two>\n  x\n</two>\n".to_string()),
        ];
        let e = files_match_golden(&dir, &files, false).expect_err("no golden copy yet");
        assert!(e.contains("run with UPDATE_GOLDEN=1 once"), "{e}");
        files_match_golden(&dir, &files, true).expect("written");
        files_match_golden(&dir, &files, false).expect("matches");
        let mut drifted = files.clone();
        drifted[1].1 = "<two>\n  y\n</two>\n".into();
        let e = files_match_golden(&dir, &drifted, false).expect_err("drift");
        assert!(
            e.contains("two.xml drifted from") && e.contains("at line 2"),
            "{e}"
        );
        // a file no longer rendered leaves a stale golden copy
        let e = files_match_golden(&dir, &files[1..], false).expect_err("stale");
        assert!(e.contains("not rendered: [\"a/one.xml\"]"), "{e}");
        files_match_golden(&dir, &files[1..], true).expect("stale copy removed");
        assert_eq!(files_under(&dir), ["two.xml"]);
        std::fs::remove_dir_all(&dir).ok();
    }
}
