//! An opt-in cache of extracted FMUs: `GRASP_RUNNER_FMU_CACHE=DIR`.
//!
//! The `fmi` crate imports an FMU by inflating the whole archive into a new temporary
//! directory, about 5 MB and 20 ms for this project's two FMUs, in every run. For a
//! campaign that starts one runner process per run, that is a large share of a short
//! run. With the cache, each archive is extracted once into `DIR/<key>/fmu/`, and every
//! import hard-links those files into a fresh temporary directory inside `DIR` (the
//! same file system; a copy where linking fails), which the `fmi` crate then owns and
//! removes as before.
//!
//! The key is the archive's length and, for each entry of its central directory, the
//! name, CRC-32 and uncompressed size: a rebuilt FMU with any changed byte in any file
//! gets a new key. An entry is used only once it is complete and intact: its manifest
//! lists every file with its size and a 64-bit FNV-1a-style hash of its content, both
//! checked at each use, so a file changed in the cache (a tampered `.so` of the same
//! size) makes the entry damaged, and a damaged entry is extracted again, never used.
//! It is published by an atomic rename, so
//! concurrent runners never see a half-written entry. At most [`MAX_ENTRIES`] entries
//! are kept (the least recently used are removed). Any failure of the cache falls back
//! to the plain import, with a warning in the log.

use std::fs;
use std::hash::{Hash, Hasher};
use std::io;
use std::path::{Path, PathBuf};

use fmi::fmi3::import::Fmi3Import;
use fmi::traits::FmiImport;

/// The environment variable naming the cache directory (unset or empty: no cache).
pub const ENV: &str = "GRASP_RUNNER_FMU_CACHE";

/// Entries kept in the cache directory.
pub const MAX_ENTRIES: usize = 16;

const MANIFEST: &str = "manifest";

/// The cache directory from [`ENV`], if set.
pub fn dir_from_env() -> Option<PathBuf> {
    std::env::var_os(ENV)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
}

/// The cache key of an archive: its length and each central-directory entry's name,
/// CRC-32 and size, hashed (16 hex digits).
pub fn key(path: &Path) -> io::Result<String> {
    let file = fs::File::open(path)?;
    let len = file.metadata()?.len();
    let mut archive = zip::ZipArchive::new(file).map_err(io::Error::other)?;
    let mut h = std::collections::hash_map::DefaultHasher::new();
    len.hash(&mut h);
    archive.len().hash(&mut h);
    for i in 0..archive.len() {
        let f = archive.by_index_raw(i).map_err(io::Error::other)?;
        f.name().hash(&mut h);
        f.crc32().hash(&mut h);
        f.size().hash(&mut h);
    }
    Ok(format!("{:016x}", h.finish()))
}

/// Why [`import`] failed.
#[derive(Debug)]
pub enum Error {
    /// The cache itself (the caller imports without it).
    Cache(String),
    /// The FMU, extracted, was refused by the `fmi` crate (as a plain import would be).
    Import(fmi::Error),
}

/// Imports `path` through the cache in `root` (created if missing).
pub fn import(path: &Path, root: &Path) -> Result<Fmi3Import, Error> {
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
    let tmp = tempfile::Builder::new()
        .prefix("fmi-rs")
        .tempdir_in(root)
        .map_err(|e| io_err("creating the import directory", e))?;
    link_tree(&entry.join("fmu"), tmp.path()).map_err(|e| io_err("linking the FMU", e))?;
    let xml = fs::read_to_string(tmp.path().join("modelDescription.xml"))
        .map_err(|e| io_err("reading modelDescription.xml", e))?;
    Fmi3Import::new(tmp, &xml).map_err(Error::Import)
}

/// Whether `entry` holds every file of its manifest with its size and content hash
/// (a manifest of an older format, without hashes, is not complete).
fn complete(entry: &Path) -> bool {
    let Ok(text) = fs::read_to_string(entry.join(MANIFEST)) else {
        return false;
    };
    let fmu = entry.join("fmu");
    let mut n = 0;
    for line in text.lines() {
        let mut parts = line.splitn(3, ' ');
        let (Some(size), Some(hash), Some(rel)) = (parts.next(), parts.next(), parts.next()) else {
            return false;
        };
        let (Ok(size), Ok(hash)) = (size.parse::<u64>(), u64::from_str_radix(hash, 16)) else {
            return false;
        };
        let path = fmu.join(rel);
        let ok = fs::symlink_metadata(&path).is_ok_and(|m| m.is_file() && m.len() == size)
            && content_hash(&path).is_ok_and(|h| h == hash);
        if !ok {
            return false;
        }
        n += 1;
    }
    n > 0
}

/// A 64-bit FNV-1a-style hash of a file's content (the manifest's check of damage:
/// a changed byte changes it; not a defence against someone who can also rewrite
/// the manifest). Eight bytes per step (little-endian words, then the tail bytes
/// and the length), so checking the two FMUs' ~5 MB at each use costs about a
/// millisecond.
pub fn content_hash(path: &Path) -> io::Result<u64> {
    use std::io::Read;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    let mut f = fs::File::open(path)?;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut buf = vec![0u8; 1 << 16];
    let mut len: u64 = 0;
    loop {
        // fill the buffer (words never straddle two reads)
        let mut n = 0;
        while n < buf.len() {
            match f.read(&mut buf[n..]) {
                Ok(0) => break,
                Ok(k) => n += k,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                Err(e) => return Err(e),
            }
        }
        len += n as u64;
        let mut words = buf[..n].chunks_exact(8);
        for w in &mut words {
            let mut b = [0u8; 8];
            b.copy_from_slice(w);
            h ^= u64::from_le_bytes(b);
            h = h.wrapping_mul(PRIME);
        }
        for &b in words.remainder() {
            h ^= u64::from(b);
            h = h.wrapping_mul(PRIME);
        }
        if n < buf.len() {
            h ^= len;
            return Ok(h.wrapping_mul(PRIME));
        }
    }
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
    let mut manifest = String::new();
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

/// One manifest line (`<size> <content hash, hex> <relative path>`) per regular file under
/// `dir`.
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
            let hash = content_hash(&p)?;
            out.push_str(&format!("{} {hash:016x} {rel}\n", e.metadata()?.len()));
        }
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
        } else if t.is_file() && fs::hard_link(&src, &dst).is_err() {
            fs::copy(&src, &dst)?;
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
