//! The opt-in cache of extracted FMUs (`GRASP_RUNNER_FMU_CACHE`): keys, complete
//! entries only, repair of a damaged entry, pruning, and a run through the cache that
//! writes the same CSV as one without it. The tests that need the packaged FMUs skip
//! while they are missing (REQUIRE_FMUS=1: fail instead).
#![allow(clippy::unwrap_used)]

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use grasp_fmi::fmi3_raw::RawCs;
use grasp_fmi::fmu_cache;
use grasp_fmi::import::Import;

/// An instance of `import` (the plant FMU) can be made and freed.
fn instantiates(import: &Import) -> bool {
    RawCs::instantiate(import, "plant", false, false).is_ok()
}

/// The names in `dir`.
fn names_in(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    n.sort();
    n
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("grasp-fmu-cache-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `binaries/<platform>/HandObjectPlant.<so|dll|dylib>`: the plant FMU's binary of
/// this build's platform (the FMI 3.0 tuple `<arch>-<sys>`).
fn plant_binary() -> String {
    let arch = match std::env::consts::ARCH {
        "arm" => "aarch32",
        a => a,
    };
    let sys = match std::env::consts::OS {
        "macos" => "darwin",
        o => o,
    };
    format!(
        "binaries/{arch}-{sys}/HandObjectPlant{}",
        std::env::consts::DLL_SUFFIX
    )
}

/// `fmu` copied entry by entry into `to`, with what `add` writes after them.
fn fmu_with(fmu: &Path, to: &Path, add: impl FnOnce(&mut zip::ZipWriter<std::fs::File>)) {
    let mut src = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut z = zip::ZipWriter::new(std::fs::File::create(to).unwrap());
    for i in 0..src.len() {
        z.raw_copy_file(src.by_index(i).unwrap()).unwrap();
    }
    add(&mut z);
    z.finish().unwrap();
}

fn write_zip(path: &Path, files: &[(&str, &[u8])]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, data) in files {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

#[test]
fn the_key_follows_every_file_of_the_archive() {
    let d = scratch("key");
    let (a, b, c) = (d.join("a.fmu"), d.join("b.fmu"), d.join("c.fmu"));
    write_zip(
        &a,
        &[("modelDescription.xml", b"<x/>"), ("binaries/m.so", b"abc")],
    );
    write_zip(
        &b,
        &[("modelDescription.xml", b"<x/>"), ("binaries/m.so", b"abc")],
    );
    // one byte of the binary changed, same length
    write_zip(
        &c,
        &[("modelDescription.xml", b"<x/>"), ("binaries/m.so", b"abd")],
    );
    let ka = fmu_cache::key(&a).unwrap();
    assert_eq!(ka.len(), 16);
    assert_eq!(ka, fmu_cache::key(&b).unwrap());
    assert_ne!(ka, fmu_cache::key(&c).unwrap());
    assert!(fmu_cache::key(&d.join("missing.fmu")).is_err());
    std::fs::write(d.join("junk.fmu"), b"not a zip").unwrap();
    assert!(fmu_cache::key(&d.join("junk.fmu")).is_err());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn imports_through_the_cache_repair_a_damaged_entry_and_prune_old_ones() {
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("import");
    // stale entries from other builds, oldest first
    for i in 0..fmu_cache::MAX_ENTRIES + 3 {
        let e = root.join(format!("{i:016x}"));
        std::fs::create_dir_all(e.join("fmu")).unwrap();
        std::fs::write(e.join("manifest"), "1 x\n").unwrap();
    }
    let key = fmu_cache::key(&fmu).unwrap();
    let so = root.join(&key).join("fmu").join(plant_binary());
    let first = fmu_cache::import(&fmu, &root).unwrap();
    assert!(so.is_file());
    // an FMU without resources is read where the entry holds it
    assert_eq!(first.archive_path(), root.join(&key).join("fmu"));
    let entries = std::fs::read_dir(&root)
        .unwrap()
        .filter(|e| {
            let n = e.as_ref().unwrap().file_name();
            n.len() == 16 && !n.to_string_lossy().starts_with('.')
        })
        .count();
    assert!(entries <= fmu_cache::MAX_ENTRIES, "{entries} entries kept");
    assert!(root.join(&key).is_dir(), "the entry in use was pruned");
    // an instance of the cached import works
    assert!(instantiates(&first));
    drop(first);
    assert!(so.is_file(), "dropping an import removed the cached file");
    assert!(
        names_in(&root).iter().all(|n| n.len() == 16),
        "an import left a directory: {:?}",
        names_in(&root)
    );
    // a damaged entry (a truncated binary) is not used but extracted again
    std::fs::write(&so, b"truncated").unwrap();
    let second = fmu_cache::import(&fmu, &root).unwrap();
    assert!(std::fs::metadata(&so).unwrap().len() > 1_000_000);
    assert!(instantiates(&second));
    drop(second);
    let _ = std::fs::remove_dir_all(&root);
}

/// Issue 24: the manifest compared sizes only, so a tampered binary of the same
/// size was used. The write shows in the file's modification time, which the manifest
/// records: a damaged entry, extracted again.
#[test]
fn a_tampered_binary_of_the_same_size_is_never_used() {
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("tamper");
    let key = fmu_cache::key(&fmu).unwrap();
    let so = root.join(&key).join("fmu").join(plant_binary());
    drop(fmu_cache::import(&fmu, &root).unwrap());
    let original = std::fs::read(&so).unwrap();
    let mut tampered = original.clone();
    let mid = tampered.len() / 2;
    tampered[mid] ^= 0xff;
    std::fs::write(&so, &tampered).unwrap();
    assert_eq!(std::fs::metadata(&so).unwrap().len(), original.len() as u64);
    let again = fmu_cache::import(&fmu, &root).unwrap();
    let used = std::fs::read(again.archive_path().join(plant_binary())).unwrap();
    assert!(used == original, "the tampered binary was used");
    assert!(
        std::fs::read(&so).unwrap() == original,
        "the entry was not repaired"
    );
    drop(again);
    let _ = std::fs::remove_dir_all(&root);
}

/// A cached file replaced by another of the same size and modification time (a
/// rename over it) has another inode: a damaged entry, extracted again.
#[cfg(unix)]
#[test]
fn a_binary_replaced_with_its_time_kept_is_never_used() {
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("replaced");
    let key = fmu_cache::key(&fmu).unwrap();
    let so = root.join(&key).join("fmu").join(plant_binary());
    drop(fmu_cache::import(&fmu, &root).unwrap());
    let original = std::fs::read(&so).unwrap();
    let before = std::fs::metadata(&so).unwrap().modified().unwrap();
    assert_eq!(before, std::time::UNIX_EPOCH + fmu_cache::STAMP);
    let mut tampered = original.clone();
    let mid = tampered.len() / 2;
    tampered[mid] ^= 0xff;
    let side = root.join("side.so");
    std::fs::write(&side, &tampered).unwrap();
    std::fs::File::options()
        .write(true)
        .open(&side)
        .unwrap()
        .set_modified(before)
        .unwrap();
    std::fs::rename(&side, &so).unwrap();
    assert_eq!(std::fs::metadata(&so).unwrap().modified().unwrap(), before);
    let again = fmu_cache::import(&fmu, &root).unwrap();
    let used = std::fs::read(again.archive_path().join(plant_binary())).unwrap();
    assert!(used == original, "the replaced binary was used");
    drop(again);
    let _ = std::fs::remove_dir_all(&root);
}

/// An FMU with resources gets an import directory of its own, which holds what the
/// importer and the FMU read (the model description, the binaries, the resources),
/// the entry's own files, and nothing else: no documentation, no `extra/`.
/// `binaries/` is a link to the entry's, the resources a directory of the import's
/// own (an FMU may write there). It is removed with the import.
#[cfg(unix)]
#[test]
fn an_import_links_the_description_the_binaries_and_the_resources() {
    use std::os::unix::fs::MetadataExt;
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("layout");
    // the plant FMU with resources added
    let with = root.join("with-resources.fmu");
    fmu_with(&fmu, &with, |z| {
        z.start_file(
            "resources/tables/gains.txt",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        z.write_all(b"1 2 3").unwrap();
    });
    let import = fmu_cache::import(&with, &root).unwrap();
    let dir = import.archive_path().to_path_buf();
    assert_eq!(
        names_in(&dir),
        ["binaries", "modelDescription.xml", "resources"]
    );
    let entry = root.join(fmu_cache::key(&with).unwrap()).join("fmu");
    assert_ne!(dir, entry);
    assert!(
        std::fs::symlink_metadata(dir.join("binaries"))
            .unwrap()
            .is_symlink()
    );
    assert_eq!(
        std::fs::canonicalize(dir.join("binaries")).unwrap(),
        std::fs::canonicalize(entry.join("binaries")).unwrap()
    );
    assert!(dir.join(plant_binary()).is_file());
    assert!(
        !std::fs::symlink_metadata(dir.join("resources"))
            .unwrap()
            .is_symlink()
    );
    assert_eq!(
        std::fs::read(dir.join("resources/tables/gains.txt")).unwrap(),
        b"1 2 3"
    );
    // the cached files themselves, not copies
    for f in ["modelDescription.xml", "resources/tables/gains.txt"] {
        assert_eq!(
            std::fs::metadata(dir.join(f)).unwrap().ino(),
            std::fs::metadata(entry.join(f)).unwrap().ino(),
            "{f}"
        );
    }
    assert!(instantiates(&import));
    drop(import);
    assert!(!dir.exists(), "the import directory outlived its import");
    assert!(
        entry.join(plant_binary()).is_file(),
        "the removal followed the link"
    );
    assert!(entry.join("resources/tables/gains.txt").is_file());
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_run_through_the_cache_writes_the_same_csv() {
    let Some((c, p)) = common::pair() else {
        return;
    };
    let d = scratch("run");
    let run = |cache: Option<&Path>, out: &Path| {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_grasp-runner"));
        cmd.args([
            "run",
            "--law",
            "2",
            "--t-end",
            "0.3",
            "--friction-enforced",
            "false",
        ])
        .arg("--controller")
        .arg(&c)
        .arg("--plant")
        .arg(&p)
        .arg("--out")
        .arg(out)
        .env_remove(fmu_cache::ENV);
        if let Some(dir) = cache {
            cmd.env(fmu_cache::ENV, dir);
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out).unwrap()
    };
    let plain = run(None, &d.join("plain.csv"));
    let cache = d.join("cache");
    let first = run(Some(&cache), &d.join("first.csv"));
    let second = run(Some(&cache), &d.join("second.csv"));
    assert!(!plain.is_empty());
    assert_eq!(plain, first);
    assert_eq!(plain, second);
    // both FMUs are in the cache, and no import directory is left behind
    let names: Vec<String> = std::fs::read_dir(&cache)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    assert!(names.iter().all(|n| n.len() == 16), "{names:?}");
    let _ = std::fs::remove_dir_all(&d);
}

/// An FMU without resources is imported in place, told a resource path inside the
/// entry that does not exist. One that made that directory (and wrote there) has
/// changed the entry: the next import extracts it again, without the directory.
#[test]
fn a_resources_directory_made_in_an_entry_in_place_is_damage() {
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("made-resources");
    let import = fmu_cache::import(&fmu, &root).unwrap();
    let entry = root.join(fmu_cache::key(&fmu).unwrap()).join("fmu");
    assert_eq!(import.archive_path(), entry);
    assert!(!entry.join("resources").exists());
    // what an FMU writing at its resource path would leave
    std::fs::create_dir_all(entry.join("resources")).unwrap();
    std::fs::write(entry.join("resources/state.txt"), b"left by a run").unwrap();
    drop(import);
    let again = fmu_cache::import(&fmu, &root).unwrap();
    assert_eq!(again.archive_path(), entry);
    assert!(
        !entry.join("resources").exists(),
        "the entry with a made resources directory was used"
    );
    assert!(instantiates(&again));
    drop(again);
    let _ = std::fs::remove_dir_all(&root);
}

/// An archive with an empty `resources/` directory: its entry is complete (the
/// manifest records that the archive had the directory), so a second import uses
/// it as it is instead of extracting it again; each import has a directory of its
/// own (the FMU may write in its resources).
#[cfg(unix)]
#[test]
fn an_empty_resources_directory_is_part_of_the_entry() {
    use std::os::unix::fs::MetadataExt;
    let Some(fmu) = common::fmu("HandObjectPlant") else {
        return;
    };
    let root = scratch("empty-resources");
    let with = root.join("empty-resources.fmu");
    fmu_with(&fmu, &with, |z| {
        z.add_directory("resources/", zip::write::SimpleFileOptions::default())
            .unwrap();
    });
    let entry = root.join(fmu_cache::key(&with).unwrap()).join("fmu");
    let first = fmu_cache::import(&with, &root).unwrap();
    assert!(entry.join("resources").is_dir());
    assert_ne!(first.archive_path(), entry);
    let ino = std::fs::metadata(entry.join(plant_binary())).unwrap().ino();
    drop(first);
    let second = fmu_cache::import(&with, &root).unwrap();
    assert_eq!(
        std::fs::metadata(entry.join(plant_binary())).unwrap().ino(),
        ino,
        "the entry was extracted again"
    );
    assert!(instantiates(&second));
    drop(second);
    let _ = std::fs::remove_dir_all(&root);
}
