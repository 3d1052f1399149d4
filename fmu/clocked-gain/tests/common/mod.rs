//! Shared helpers of the ClockedGain tests: locating the built cdylib and
//! assembling (or finding the packaged) FMU.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

/// `target/<profile>/libClockedGain.so`, next to the test executable's `deps/`.
pub fn cdylib_path() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>");
    let so = profile_dir.join("libClockedGain.so");
    assert!(
        so.is_file(),
        "{} not found: build with `cargo test -p clocked-gain-fmu`",
        so.display()
    );
    so
}

/// A unique temporary directory (removed by the caller).
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "clocked-gain-{tag}-{}-{:?}",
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
    let packaged = fmu_dir.join("ClockedGain.fmu");
    if packaged.is_file() && packaged_matches(&packaged) {
        return packaged;
    }
    let path = dir.join("ClockedGain.fmu");
    let file = std::fs::File::create(&path).expect("create fmu");
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("modelDescription.xml", opts).expect("zip");
    z.write_all(ClockedGain::model_description_xml().as_bytes())
        .expect("zip");
    z.start_file(fmu_testkit::fmi3_binary_entry("ClockedGain"), opts)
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
    if z.by_name(&fmu_testkit::fmi3_binary_entry("ClockedGain"))
        .is_err()
    {
        return false;
    }
    let Ok(mut md) = z.by_name("modelDescription.xml") else {
        return false;
    };
    let mut s = String::new();
    std::io::Read::read_to_string(&mut md, &mut s).is_ok()
        && s == ClockedGain::model_description_xml()
}
