//! Reproducible zip writer for FMUs.
//!
//! The archive depends only on the entries' paths and bytes: entries are
//! sorted by path, parent directories get their own entries, every timestamp
//! is 1980-01-01 00:00:00 (the zip epoch), permissions are fixed (0755 for
//! directories and shared libraries, 0644 otherwise), every file is deflated
//! at a fixed level and no extra fields (extended timestamps, uid/gid) are
//! written.

use std::collections::BTreeMap;
use std::io::{Cursor, Write};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::Result;

/// Deflate level: fixed so the bytes never depend on a library default.
/// (Levels above 9 would switch the zip crate to zopfli.)
pub const DEFLATE_LEVEL: i64 = 9;
/// Mode bits of regular files.
pub const FILE_MODE: u32 = 0o644;
/// Mode bits of directories and of the shared libraries under `binaries/`.
pub const EXEC_MODE: u32 = 0o755;

/// The files of one archive: path inside the archive (with `/`) to bytes.
/// A `BTreeMap` keeps them sorted and rejects duplicates by construction.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Entries(BTreeMap<String, Vec<u8>>);

impl Entries {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file; an invalid or duplicate path is an error.
    pub fn add(&mut self, path: impl Into<String>, data: impl Into<Vec<u8>>) -> Result<()> {
        let path = path.into();
        validate_path(&path)?;
        if self.0.contains_key(&path) {
            return Err(format!("duplicate archive entry `{path}`").into());
        }
        self.0.insert(path, data.into());
        Ok(())
    }

    /// The paths of the files, sorted.
    #[cfg(test)]
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.0.keys().map(String::as_str)
    }

    /// All directories that contain a file, sorted, each ending in `/`.
    fn directories(&self) -> Vec<String> {
        let mut dirs = std::collections::BTreeSet::new();
        for path in self.0.keys() {
            let mut end = 0;
            while let Some(i) = path[end..].find('/') {
                end += i + 1;
                dirs.insert(path[..end].to_string());
            }
        }
        dirs.into_iter().collect()
    }
}

fn validate_path(path: &str) -> Result<()> {
    let bad = path.is_empty()
        || path.starts_with('/')
        || path.ends_with('/')
        || path.contains('\\')
        || path
            .split('/')
            .any(|c| c.is_empty() || c == "." || c == "..");
    if bad {
        return Err(format!("invalid archive path `{path}`").into());
    }
    Ok(())
}

fn mode_for(path: &str) -> u32 {
    let library = [".so", ".dll", ".dylib"].iter().any(|x| path.ends_with(x));
    if path.starts_with("binaries/") && library {
        EXEC_MODE
    } else {
        FILE_MODE
    }
}

/// Writes the archive into memory. Same entries, same bytes.
pub fn write_zip(entries: &Entries) -> Result<Vec<u8>> {
    let base = SimpleFileOptions::default()
        .last_modified_time(DateTime::default())
        .large_file(false);
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    // Directory entries and files, merged in one sorted order.
    let mut items: Vec<(String, Option<&Vec<u8>>)> = entries
        .directories()
        .into_iter()
        .map(|d| (d, None))
        .chain(entries.0.iter().map(|(p, d)| (p.clone(), Some(d))))
        .collect();
    items.sort_by(|a, b| a.0.cmp(&b.0));
    for (path, data) in items {
        match data {
            None => {
                let opts = base
                    .compression_method(CompressionMethod::Stored)
                    .unix_permissions(EXEC_MODE);
                zip.add_directory(path, opts)?;
            }
            Some(data) => {
                let opts = base
                    .compression_method(CompressionMethod::Deflated)
                    .compression_level(Some(DEFLATE_LEVEL))
                    .unix_permissions(mode_for(&path));
                zip.start_file(path, opts)?;
                zip.write_all(data)?;
            }
        }
    }
    Ok(zip.finish()?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;
    use zip::ZipArchive;

    fn sample(reversed: bool) -> Entries {
        let mut files = vec![
            ("modelDescription.xml", b"<fmiModelDescription/>".to_vec()),
            (
                "binaries/x86_64-linux/M.so",
                vec![0x7f, b'E', b'L', b'F', 0, 1, 2, 3],
            ),
            ("documentation/index.html", b"<html></html>".repeat(50)),
        ];
        if reversed {
            files.reverse();
        }
        let mut e = Entries::new();
        for (p, d) in files {
            e.add(p, d).expect("valid entry");
        }
        e
    }

    #[test]
    fn same_entries_same_bytes_whatever_the_insertion_order() {
        let a = write_zip(&sample(false)).expect("zip");
        let b = write_zip(&sample(true)).expect("zip");
        let c = write_zip(&sample(false)).expect("zip");
        assert_eq!(a, b);
        assert_eq!(a, c);
    }

    #[test]
    fn different_content_different_bytes() {
        let a = write_zip(&sample(false)).expect("zip");
        let mut e = sample(false);
        e.0.insert("modelDescription.xml".into(), b"<other/>".to_vec());
        assert_ne!(a, write_zip(&e).expect("zip"));
    }

    #[test]
    fn layout_times_modes_and_compression() {
        let bytes = write_zip(&sample(true)).expect("zip");
        let mut ar = ZipArchive::new(Cursor::new(bytes)).expect("readable zip");
        let names: Vec<String> = (0..ar.len())
            .map(|i| ar.by_index(i).expect("entry").name().to_string())
            .collect();
        assert_eq!(
            names,
            [
                "binaries/",
                "binaries/x86_64-linux/",
                "binaries/x86_64-linux/M.so",
                "documentation/",
                "documentation/index.html",
                "modelDescription.xml",
            ]
        );
        for i in 0..ar.len() {
            let mut f = ar.by_index(i).expect("entry");
            let t = f.last_modified().expect("timestamp");
            assert_eq!(
                (
                    t.year(),
                    t.month(),
                    t.day(),
                    t.hour(),
                    t.minute(),
                    t.second()
                ),
                (1980, 1, 1, 0, 0, 0),
                "{}",
                f.name()
            );
            let mode = f.unix_mode().expect("unix mode") & 0o777;
            if f.is_dir() {
                assert_eq!(mode, EXEC_MODE);
                assert_eq!(f.compression(), CompressionMethod::Stored);
            } else {
                let want = if f.name().ends_with(".so") {
                    EXEC_MODE
                } else {
                    FILE_MODE
                };
                assert_eq!(mode, want, "{}", f.name());
                assert_eq!(f.compression(), CompressionMethod::Deflated);
                assert!(f.extra_data().is_none_or(|d| d.is_empty()), "{}", f.name());
                let mut content = Vec::new();
                f.read_to_end(&mut content).expect("inflate");
                assert!(!content.is_empty());
            }
        }
        let mut html = String::new();
        ar.by_name("documentation/index.html")
            .expect("doc entry")
            .read_to_string(&mut html)
            .expect("utf-8");
        assert_eq!(html, "<html></html>".repeat(50));
    }

    #[test]
    fn rejects_bad_and_duplicate_paths() {
        let mut e = Entries::new();
        for bad in ["", "/abs", "dir/", "a\\b", "a/../b", "./a", "a//b"] {
            assert!(e.add(bad, b"x".to_vec()).is_err(), "{bad:?}");
        }
        e.add("a/b", b"x".to_vec()).expect("valid");
        assert!(e.add("a/b", b"y".to_vec()).is_err());
    }
}
