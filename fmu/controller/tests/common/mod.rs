//! Shared helpers of the BlindGraspController tests: locating the built cdylib and
//! assembling (or finding the packaged) FMU.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

/// `target/<profile>/libBlindGraspController.so`, next to the test executable's `deps/`.
pub fn cdylib_path() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>");
    let so = profile_dir.join("libBlindGraspController.so");
    assert!(
        so.is_file(),
        "{} not found: run `cargo build -p blind-grasp-controller-fmu` before `cargo test -p blind-grasp-controller-fmu`",
        so.display()
    );
    // `cargo test` rebuilds the rlib but not the cdylib: refuse a stale binary
    let mtime = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let newest_rlib = std::fs::read_dir(profile_dir.join("deps"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("libBlindGraspController-") && n.ends_with(".rlib"))
        })
        .filter_map(|p| mtime(&p))
        .max();
    if let (Some(so_t), Some(rlib_t)) = (mtime(&so), newest_rlib) {
        assert!(
            so_t + std::time::Duration::from_secs(5) >= rlib_t,
            "{} is older than the crate's rlib: run `cargo build -p blind-grasp-controller-fmu` before `cargo test -p blind-grasp-controller-fmu`",
            so.display()
        );
    }
    so
}

/// A unique temporary directory (removed by the caller).
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "controller-fmu-{tag}-{}-{:?}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    ));
    std::fs::create_dir_all(&d).expect("create temp dir");
    d
}

/// The packaged FMU from `$FMU_DIR` (default `<repo>/target/fmu`) if it exists
/// and matches this build; otherwise one assembled in `dir` from the built
/// cdylib and the rendered modelDescription.xml.
pub fn fmu_file(dir: &Path) -> PathBuf {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let fmu_dir = std::env::var_os("FMU_DIR").map_or(repo.join("target/fmu"), PathBuf::from);
    let packaged = fmu_dir.join("BlindGraspController.fmu");
    if packaged.is_file() && packaged_matches(&packaged) {
        return packaged;
    }
    let path = dir.join("BlindGraspController.fmu");
    let file = std::fs::File::create(&path).expect("create fmu");
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("modelDescription.xml", opts).expect("zip");
    z.write_all(BlindGraspController::model_description_xml().as_bytes())
        .expect("zip");
    z.start_file("binaries/x86_64-linux/BlindGraspController.so", opts)
        .expect("zip");
    z.write_all(&std::fs::read(cdylib_path()).expect("read cdylib"))
        .expect("zip");
    z.finish().expect("zip");
    path
}

fn packaged_matches(fmu: &Path) -> bool {
    let Ok(f) = std::fs::File::open(fmu) else {
        return false;
    };
    let Ok(mut z) = zip::ZipArchive::new(f) else {
        return false;
    };
    let Ok(mut md) = z.by_name("modelDescription.xml") else {
        return false;
    };
    let mut s = String::new();
    std::io::Read::read_to_string(&mut md, &mut s).is_ok()
        && s == BlindGraspController::model_description_xml()
}
pub mod raw;

/// q, n_g, p_fc, contact_valid of paper-sim's initial state (the plant crate).
pub fn initial_sensors() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>) {
    let sc = hand_object_plant::Scenario::by_name("paper-sim").expect("paper-sim");
    let mut st = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut st, &mut s);
    let p: Vec<f64> = s.p_fc_F.iter().flat_map(|v| v.iter().copied()).collect();
    (
        s.q.as_slice().to_vec(),
        s.n_g_P.as_slice().to_vec(),
        p,
        s.contact_valid.clone(),
    )
}
