//! An opt-in cache of extracted FMUs: `GRASP_RUNNER_FMU_CACHE=DIR`.
//!
//! The `fmi` crate imports an FMU by inflating the whole archive into a new temporary
//! directory, about 5 MB and 20 ms for this project's two FMUs, in every run. For a
//! campaign that starts one runner process per run, that is a large share of a short
//! run. With the cache, each archive is extracted once into `DIR/<key>/fmu/`. An FMU
//! without a `resources/` directory (this project's two) is then imported where the
//! entry holds it: nothing is made or removed per run ([`crate::import`]; a
//! `resources/` directory that appears in such an entry later, made by an FMU at the
//! resource path it was told, makes the entry damaged). One with
//! resources gets an import directory of its own inside `DIR` ([`link_import`]: the
//! FMU is told that directory and may write in it), removed with the import.
//!
//! The key is the archive's length and its central directory, which holds each
//! entry's name, CRC-32 and sizes, hashed: a rebuilt FMU with any changed byte in any
//! file gets a new key. The directory is found from the end record in two reads of
//! the file; an archive where that does not work (ZIP64, data before the archive) is
//! keyed by the names, CRC-32s and sizes the `zip` crate reads. An entry is used only once it is complete and intact. When it is
//! extracted, every file's modification time is set to [`STAMP`], and its manifest
//! lists every file with its size, inode number and modification time as the file
//! system then reports them; all three are checked at each use, which reads no file's
//! content. A write to a cached file (a tampered `.so` of the same size, a truncated
//! one) gives it the time of the write, a file replaced by another (a rename over it,
//! a new copy) has another inode, so either makes the entry damaged, and a damaged
//! entry is extracted again, never used. (What this does not see: someone who writes
//! a file and then sets its time back to [`STAMP`] on purpose; they could as well
//! rewrite the manifest, so no check kept inside the cache stops them. Checking a
//! content hash of the ~5 MB at each use, as before, cost about 4 M instructions and
//! a millisecond and a half per run.) It is published by an atomic rename, so
//! concurrent runners never see a half-written entry. At most [`MAX_ENTRIES`] entries
//! are kept (the least recently used are removed). Any failure of the cache falls back
//! to the plain import, with a warning in the log.

use std::fs;
use std::hash::{Hash, Hasher};
use std::io;
use std::path::{Path, PathBuf};

use crate::import::Import;

/// The environment variable naming the cache directory (unset or empty: no cache).
pub const ENV: &str = "GRASP_RUNNER_FMU_CACHE";

/// Entries kept in the cache directory.
pub const MAX_ENTRIES: usize = 16;

const MANIFEST: &str = "manifest";

/// The first line of a manifest in this format (an older manifest is not complete:
/// its entry is extracted again). The second says whether the archive had a
/// `resources/` directory (`resources 1`) or not (`resources 0`).
const MANIFEST_HEADER: &str = "grasp-runner fmu cache 3";

/// The modification time every extracted file is given (2000-01-01T00:00:00Z), so
/// that any later write to it shows in its time, whatever the clock's resolution.
pub const STAMP: std::time::Duration = std::time::Duration::from_secs(946_684_800);

/// The cache directory from [`ENV`], if set.
pub fn dir_from_env() -> Option<PathBuf> {
    std::env::var_os(ENV)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
}

/// The cache key of an archive: its length and its central directory (which holds
/// each entry's name, CRC-32 and sizes), hashed (16 hex digits). Two reads of the
/// file; an archive whose directory is not found that way (ZIP64, a prefix before
/// the archive) is keyed by each entry's name, CRC-32 and size as the `zip` crate
/// reads them.
pub fn key(path: &Path) -> io::Result<String> {
    let mut file = fs::File::open(path)?;
    let len = file.metadata()?.len();
    let mut h = std::collections::hash_map::DefaultHasher::new();
    len.hash(&mut h);
    match central_directory(&mut file, len)? {
        Some(cd) => cd.hash(&mut h),
        None => {
            let mut archive =
                zip::ZipArchive::new(io::BufReader::new(file)).map_err(io::Error::other)?;
            archive.len().hash(&mut h);
            for i in 0..archive.len() {
                let f = archive.by_index_raw(i).map_err(io::Error::other)?;
                f.name().hash(&mut h);
                f.crc32().hash(&mut h);
                f.size().hash(&mut h);
            }
        }
    }
    Ok(format!("{:016x}", h.finish()))
}

/// The bytes of a zip archive's central directory, found from its end-of-central-
/// directory record (`None` where that needs ZIP64 or does not add up; the caller
/// then reads the archive with the `zip` crate).
fn central_directory(file: &mut fs::File, len: u64) -> io::Result<Option<Vec<u8>>> {
    use std::io::{Read, Seek, SeekFrom};
    const EOCD: [u8; 4] = *b"PK\x05\x06";
    const EOCD_LEN: usize = 22;
    const CENTRAL: [u8; 4] = *b"PK\x01\x02";
    let tail_len = len.min((EOCD_LEN + u16::MAX as usize) as u64);
    let tail_at = len - tail_len;
    let mut tail = vec![0u8; tail_len as usize];
    file.seek(SeekFrom::Start(tail_at))?;
    file.read_exact(&mut tail)?;
    let u16_at = |b: &[u8], i: usize| u16::from_le_bytes([b[i], b[i + 1]]);
    let u32_at = |b: &[u8], i: usize| u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    // the last record whose comment runs exactly to the end of the file
    let Some(at) = (0..tail.len().saturating_sub(EOCD_LEN - 1))
        .rev()
        .find(|&i| {
            tail[i..i + 4] == EOCD
                && i + EOCD_LEN + usize::from(u16_at(&tail, i + 20)) == tail.len()
        })
    else {
        return Ok(None);
    };
    let entries = u16_at(&tail, at + 10);
    let (size, offset) = (u32_at(&tail, at + 12), u32_at(&tail, at + 16));
    let eocd_pos = tail_at + at as u64;
    if entries == u16::MAX || size == u32::MAX || offset == u32::MAX {
        return Ok(None); // ZIP64
    }
    let (size, offset) = (u64::from(size), u64::from(offset));
    if offset + size != eocd_pos {
        return Ok(None); // a prefix or a gap before the record
    }
    let cd = if offset >= tail_at {
        let from = (offset - tail_at) as usize;
        tail[from..from + size as usize].to_vec()
    } else {
        let mut cd = vec![0u8; size as usize];
        file.seek(SeekFrom::Start(offset))?;
        file.read_exact(&mut cd)?;
        cd
    };
    if entries > 0 && cd.get(..4) != Some(&CENTRAL[..]) {
        return Ok(None);
    }
    Ok(Some(cd))
}

/// The extracted `modelDescription.xml` of `path`, opened, when the cache is on
/// ([`ENV`]) and holds a complete entry for the archive (`None` otherwise: the caller
/// reads the archive). Nothing is extracted or changed.
pub fn cached_model_description(path: &Path) -> Option<fs::File> {
    let root = dir_from_env()?;
    let entry = root.join(key(path).ok()?);
    if !complete(&entry) {
        return None;
    }
    fs::File::open(entry.join("fmu").join("modelDescription.xml")).ok()
}

/// Why [`import`] failed.
#[derive(Debug)]
pub enum Error {
    /// The cache itself (the caller imports without it).
    Cache(String),
    /// The FMU, extracted, was refused by the `fmi` crate (as a plain import would be).
    Import(fmi::Error),
}

/// Imports `path` through the cache in `root` (created if missing): an FMU without a
/// `resources/` directory is read where the entry holds it (no directory is made or
/// removed per run); one with resources gets an import directory of its own
/// ([`link_import`]), since the FMU is told that directory and may write in it.
pub fn import(path: &Path, root: &Path) -> Result<Import, Error> {
    let io_err = |what: &str, e: io::Error| Error::Cache(format!("{what}: {e}"));
    fs::create_dir_all(root).map_err(|e| io_err("creating the cache directory", e))?;
    let key = key(path).map_err(|e| io_err("reading the archive", e))?;
    let entry = root.join(&key);
    if !complete(&entry) {
        populate(path, root, &entry).map_err(|e| io_err("extracting into the cache", e))?;
        prune(root, &key);
    } else {
        // the entry's last use, for pruning
        let _ = fs::File::options()
            .append(true)
            .open(entry.join(MANIFEST))
            .and_then(|f| f.set_modified(std::time::SystemTime::now()));
    }
    let fmu = entry.join("fmu");
    let xml = fs::read_to_string(fmu.join("modelDescription.xml"))
        .map_err(|e| io_err("reading modelDescription.xml", e))?;
    if !fmu.join("resources").exists() {
        return Import::kept(fmu, xml).map_err(Error::Import);
    }
    let tmp = tempfile::Builder::new()
        .prefix("fmi-rs")
        .tempdir_in(root)
        .map_err(|e| io_err("creating the import directory", e))?;
    link_import(&fmu, &key, tmp.path()).map_err(|e| io_err("linking the FMU", e))?;
    Import::temp(tmp, xml).map_err(Error::Import)
}

/// Whether `entry` holds every file of its manifest with its size, inode number and
/// modification time (a manifest of an older format is not complete), and, if the
/// archive had no `resources/` directory, still none (an FMU imported in place that
/// made one, at the resource path it was told, damaged the entry).
fn complete(entry: &Path) -> bool {
    let Ok(text) = fs::read_to_string(entry.join(MANIFEST)) else {
        return false;
    };
    let mut lines = text.lines();
    if lines.next() != Some(MANIFEST_HEADER) {
        return false;
    }
    let fmu = entry.join("fmu");
    match lines.next() {
        Some("resources 1") => {}
        Some("resources 0") if fs::symlink_metadata(fmu.join("resources")).is_err() => {}
        _ => return false,
    }
    let mut n = 0;
    for line in lines {
        let mut parts = line.splitn(4, ' ');
        let (Some(size), Some(ino), Some(mtime), Some(rel)) =
            (parts.next(), parts.next(), parts.next(), parts.next())
        else {
            return false;
        };
        let (Ok(size), Ok(ino), Ok(mtime)) = (
            size.parse::<u64>(),
            ino.parse::<u64>(),
            mtime.parse::<i128>(),
        ) else {
            return false;
        };
        let ok = fs::symlink_metadata(fmu.join(rel))
            .is_ok_and(|m| m.is_file() && stamp_of(&m) == (size, ino, mtime));
        if !ok {
            return false;
        }
        n += 1;
    }
    n > 0
}

/// A file's size, inode number (0 where there is none) and modification time [ns
/// since the epoch; -1 before it], as the manifest records them.
fn stamp_of(m: &fs::Metadata) -> (u64, u64, i128) {
    #[cfg(unix)]
    let ino = std::os::unix::fs::MetadataExt::ino(m);
    #[cfg(not(unix))]
    let ino = 0;
    let mtime = m
        .modified()
        .ok()
        .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
        .map_or(-1, |d| d.as_nanos() as i128);
    (m.len(), ino, mtime)
}

/// Extracts `path` into a staging directory in `root`, writes its manifest, and
/// renames it to `entry` (another runner may have published it first: then its copy
/// is used and this one removed).
fn populate(path: &Path, root: &Path, entry: &Path) -> io::Result<()> {
    let stage = tempfile::Builder::new()
        .prefix(".stage-")
        .tempdir_in(root)?;
    let fmu = stage.path().join("fmu");
    let mut archive = zip::ZipArchive::new(fs::File::open(path)?).map_err(io::Error::other)?;
    archive.extract(&fmu).map_err(io::Error::other)?;
    let resources = u8::from(fmu.join("resources").is_dir());
    let mut manifest = format!("{MANIFEST_HEADER}\nresources {resources}\n");
    list_files(&fmu, &fmu, &mut manifest)?;
    fs::write(stage.path().join(MANIFEST), manifest)?;
    if complete(entry) {
        return Ok(());
    }
    // an incomplete entry (an interrupted extraction of an older version) is replaced
    if entry.exists() {
        fs::remove_dir_all(entry)?;
    }
    match fs::rename(stage.path(), entry) {
        Ok(()) => {
            // renamed away: nothing left for the guard to remove
            let _ = stage.keep();
            Ok(())
        }
        Err(_) if complete(entry) => Ok(()),
        Err(e) => Err(e),
    }
}

/// One manifest line (`<size> <inode> <modification time, ns> <relative path>`) per
/// regular file under `dir`, after setting the file's modification time to [`STAMP`].
fn list_files(base: &Path, dir: &Path, out: &mut String) -> io::Result<()> {
    for e in fs::read_dir(dir)? {
        let e = e?;
        let t = e.file_type()?;
        let p = e.path();
        if t.is_dir() {
            list_files(base, &p, out)?;
        } else if t.is_file() {
            let rel = p.strip_prefix(base).map_err(io::Error::other)?;
            let rel = rel
                .to_str()
                .ok_or_else(|| io::Error::other("a file name that is not UTF-8"))?;
            if rel.contains('\n') {
                return Err(io::Error::other("a file name with a line break"));
            }
            fs::File::options()
                .write(true)
                .open(&p)?
                .set_modified(std::time::UNIX_EPOCH + STAMP)?;
            let (size, ino, mtime) = stamp_of(&fs::symlink_metadata(&p)?);
            out.push_str(&format!("{size} {ino} {mtime} {rel}\n"));
        }
    }
    Ok(())
}

/// Makes the import directory `to` (in the cache's root, beside the entry `key`) of
/// what the importer and the FMU read from the extracted FMU `fmu`:
/// `modelDescription.xml` hard-linked, `binaries/` a relative symbolic link to the
/// entry's (on Unix; elsewhere this platform's `binaries/<platform>/` linked file by
/// file), and `resources/`, the one directory an FMU is told of and may write in,
/// made anew with its files hard-linked. Documentation, sources, `extra/` and icons
/// are left out: each directory made here is made and removed again in every run
/// (on this project's ext4 machine, 0.1–0.3 ms each with its removal), and a
/// five-platform FMU had a dozen.
fn link_import(fmu: &Path, key: &str, to: &Path) -> io::Result<()> {
    link_file(
        &fmu.join("modelDescription.xml"),
        &to.join("modelDescription.xml"),
    )?;
    if fmu.join("binaries").is_dir() {
        link_binaries(fmu, key, to)?;
    }
    let resources = fmu.join("resources");
    if resources.is_dir() {
        fs::create_dir(to.join("resources"))?;
        link_tree(&resources, &to.join("resources"))?;
    }
    Ok(())
}

#[cfg(unix)]
fn link_binaries(_fmu: &Path, key: &str, to: &Path) -> io::Result<()> {
    let target = Path::new("..").join(key).join("fmu").join("binaries");
    std::os::unix::fs::symlink(target, to.join("binaries"))
}

#[cfg(not(unix))]
fn link_binaries(fmu: &Path, _key: &str, to: &Path) -> io::Result<()> {
    match fmi::fmi3::platform_folder(std::env::consts::OS, std::env::consts::ARCH) {
        Ok(platform) => {
            let sub = Path::new("binaries").join(platform);
            if fmu.join(&sub).is_dir() {
                fs::create_dir_all(to.join(&sub))?;
                link_tree(&fmu.join(&sub), &to.join(&sub))?;
            }
            Ok(())
        }
        Err(_) => {
            fs::create_dir(to.join("binaries"))?;
            link_tree(&fmu.join("binaries"), &to.join("binaries"))
        }
    }
}

/// Hard-links `src` as `dst` (a copy where the file system refuses the link).
fn link_file(src: &Path, dst: &Path) -> io::Result<()> {
    if fs::hard_link(src, dst).is_err() {
        fs::copy(src, dst)?;
    }
    Ok(())
}

/// Recreates the tree `from` under `to`: directories made, files hard-linked (copied
/// where the file system refuses the link).
fn link_tree(from: &Path, to: &Path) -> io::Result<()> {
    for e in fs::read_dir(from)? {
        let e = e?;
        let t = e.file_type()?;
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if t.is_dir() {
            fs::create_dir_all(&dst)?;
            link_tree(&src, &dst)?;
        } else if t.is_file() {
            link_file(&src, &dst)?;
        }
    }
    Ok(())
}

/// Removes the least recently used entries beyond [`MAX_ENTRIES`] (never `keep`).
fn prune(root: &Path, keep: &str) {
    let Ok(dir) = fs::read_dir(root) else {
        return;
    };
    let mut entries: Vec<(std::time::SystemTime, PathBuf)> = dir
        .filter_map(|e| e.ok())
        .filter(|e| {
            let name = e.file_name();
            let name = name.to_string_lossy();
            name.len() == 16 && name.chars().all(|c| c.is_ascii_hexdigit()) && name != keep
        })
        .map(|e| {
            let t = fs::metadata(e.path().join(MANIFEST))
                .and_then(|m| m.modified())
                .unwrap_or(std::time::UNIX_EPOCH);
            (t, e.path())
        })
        .collect();
    if entries.len() < MAX_ENTRIES {
        return;
    }
    entries.sort();
    let excess = entries.len() + 1 - MAX_ENTRIES;
    for (_, p) in entries.into_iter().take(excess) {
        let _ = fs::remove_dir_all(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    type Res<T> = std::result::Result<T, Box<dyn std::error::Error>>;

    fn zip_bytes(comment: &str) -> Res<Vec<u8>> {
        zip_with(comment, b"abc")
    }

    /// A stored (uncompressed) archive of two files, the second holding `so`.
    fn zip_with(comment: &str, so: &[u8]) -> Res<Vec<u8>> {
        let mut z = zip::ZipWriter::new(io::Cursor::new(Vec::new()));
        for (name, data) in [("modelDescription.xml", &b"<x/>"[..]), ("b/m.so", so)] {
            let stored = zip::write::SimpleFileOptions::default()
                .compression_method(zip::CompressionMethod::Stored);
            z.start_file(name, stored)?;
            z.write_all(data)?;
        }
        z.set_comment(comment);
        Ok(z.finish()?.into_inner())
    }

    fn cd_of(bytes: &[u8]) -> Res<Option<Vec<u8>>> {
        let dir = tempfile::tempdir()?;
        let path = dir.path().join("a.fmu");
        fs::write(&path, bytes)?;
        let mut f = fs::File::open(&path)?;
        Ok(central_directory(&mut f, bytes.len() as u64)?)
    }

    #[test]
    fn the_central_directory_is_found_from_the_end_or_not_at_all() -> Res<()> {
        let plain = zip_bytes("")?;
        let cd = cd_of(&plain)?.ok_or("no directory found")?;
        assert_eq!(&cd[..4], b"PK\x01\x02");
        // both names are in it, and it ends where the end record starts
        let text = String::from_utf8_lossy(&cd);
        assert!(text.contains("modelDescription.xml") && text.contains("b/m.so"));
        let eocd = plain.len() - 22;
        assert_eq!(&plain[eocd - cd.len()..eocd], &cd[..]);
        // an archive comment, even one holding the record's signature, is skipped
        let commented = zip_bytes("a comment with PK\u{5}\u{6} in it")?;
        assert_eq!(cd_of(&commented)?.as_deref(), Some(&cd[..]));
        // data before the archive: the offsets do not add up, the zip crate reads it
        let mut prefixed = b"#!/bin/sh\n".to_vec();
        prefixed.extend_from_slice(&plain);
        assert_eq!(cd_of(&prefixed)?, None);
        // not an archive; nothing at all
        assert_eq!(cd_of(b"not a zip, not at all")?, None);
        assert_eq!(cd_of(b"")?, None);
        Ok(())
    }

    #[test]
    fn a_prefixed_archive_is_keyed_through_the_zip_crate() -> Res<()> {
        let dir = tempfile::tempdir()?;
        let (a, b) = (dir.path().join("a.fmu"), dir.path().join("b.fmu"));
        let prefixed = |so: &[u8]| -> Res<Vec<u8>> {
            let mut p = b"#!/bin/sh\n".to_vec();
            p.extend_from_slice(&zip_with("", so)?);
            Ok(p)
        };
        // one byte of a file changed, the same length
        let (pa, pb) = (prefixed(b"abc")?, prefixed(b"abd")?);
        assert_eq!(pa.len(), pb.len());
        fs::write(&a, &pa)?;
        fs::write(&b, &pb)?;
        assert_eq!(cd_of(&pa)?, None, "not the fast path");
        let (ka, kb) = (key(&a)?, key(&b)?);
        assert_eq!(ka.len(), 16);
        assert_ne!(ka, kb);
        assert_eq!(ka, key(&a)?);
        Ok(())
    }
}
