//! Checked reads of input files: every file the runner reads by a path given to it
//! (scenarios, recordings, joint maps, config files) goes through
//! [`read_bytes_checked`] / [`read_text_checked`], so a FIFO, a device such as
//! `/dev/zero`, a directory or a huge file is refused by `stat` before anything is
//! opened for reading, and the read is bounded whatever the path turns out to be.
//!
//! Scenarios go through the plant's own reader (`grasp_replay::scenario`, over the
//! one the plant FMU uses): the runner and the FMU accept and refuse the same files.

use std::io::Read;
use std::path::Path;

use crate::error::{Result, RunnerError};

/// Largest recording CSV read (`replay`) [bytes].
pub const MAX_RECORDING_BYTES: u64 = 1 << 30;
/// Largest small input file (joint map, config) [bytes].
pub const MAX_SMALL_INPUT_BYTES: u64 = 1 << 20;

/// Reads at most `limit` bytes of the regular file `path`; `kind` names the input
/// in errors (`"joint map"`, `"recording"`): `<kind> <path>: <why>`.
///
/// Refused before the file is opened: a path that is not a regular file (a FIFO,
/// a device, a directory, a socket) and a file larger than `limit`. The opened file
/// is checked again (`fstat`) and read through a `limit + 1` cap, so a file swapped
/// or grown after the check cannot make the read unbounded.
pub fn read_bytes_checked(path: &Path, kind: &str, limit: u64) -> Result<Vec<u8>> {
    let err = |why: String| RunnerError::Config(format!("{kind} {}: {why}", path.display()));
    let io = |e: std::io::Error| err(format!("cannot read: {e}"));
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(err(format!("not a regular file ({})", file_kind(&meta))));
    }
    if meta.len() > limit {
        return Err(err(format!(
            "{} bytes: larger than the {limit}-byte limit of a {kind} file",
            meta.len()
        )));
    }
    let f = std::fs::File::open(path).map_err(io)?;
    match f.metadata() {
        Ok(m) if m.is_file() => {}
        Ok(m) => return Err(err(format!("not a regular file ({})", file_kind(&m)))),
        Err(e) => return Err(io(e)),
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    f.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(err(format!(
            "larger than the {limit}-byte limit of a {kind} file"
        )));
    }
    Ok(bytes)
}

/// [`read_bytes_checked`], then UTF-8: invalid UTF-8 is refused naming the line.
pub fn read_text_checked(path: &Path, kind: &str, limit: u64) -> Result<String> {
    let bytes = read_bytes_checked(path, kind, limit)?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count();
        RunnerError::Config(format!(
            "{kind} {}:{line}: not UTF-8 text (invalid byte at offset {at})",
            path.display()
        ))
    })
}

pub fn file_kind(m: &std::fs::Metadata) -> &'static str {
    let t = m.file_type();
    if t.is_dir() {
        return "a directory";
    }
    file_kind_special(t)
}

#[cfg(unix)]
fn file_kind_special(t: std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a file"
    }
}

/// Windows has no FIFOs or device nodes in the file system the std API sees.
#[cfg(not(unix))]
fn file_kind_special(_t: std::fs::FileType) -> &'static str {
    "not a file"
}

/// Control characters escaped (`\u{1b}` for ESC) and the text cut at `max` chars
/// (with the full length stated): a value from an input file, safe to echo in an
/// error message on a terminal.
pub fn quote_for_message(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (n, c) in s.chars().enumerate() {
        if n == max {
            out.push_str(&format!("... ({} bytes in all)", s.len()));
            break;
        }
        if c.is_control() || matches!(c, '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}') {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// `name=value` from the command line.
pub fn parse_assignment(s: &str) -> Result<(String, String)> {
    let (k, v) = s
        .split_once('=')
        .ok_or_else(|| RunnerError::Config(format!("expected name=value, got `{s}`")))?;
    Ok((k.trim().to_owned(), v.trim().to_owned()))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_a_bounded_regular_file() {
        let d = tempfile::tempdir().unwrap();
        let e = read_text_checked(d.path(), "joint map", 10).unwrap_err();
        assert!(e.to_string().contains("a directory"), "{e}");
        let e = read_text_checked(Path::new("/dev/zero"), "joint map", 10).unwrap_err();
        assert!(e.to_string().contains("character device"), "{e}");
        let big = d.path().join("big");
        std::fs::write(&big, [b'a'; 11]).unwrap();
        let e = read_text_checked(&big, "joint map", 10).unwrap_err();
        assert!(e.to_string().contains("limit"), "{e}");
        let bin = d.path().join("bin");
        std::fs::write(&bin, b"ok\n\xff\n").unwrap();
        let e = read_text_checked(&bin, "joint map", 10).unwrap_err();
        assert!(e.to_string().contains(":2: not UTF-8"), "{e}");
        let ok = d.path().join("ok");
        std::fs::write(&ok, b"hello").unwrap();
        assert_eq!(read_text_checked(&ok, "joint map", 10).unwrap(), "hello");
    }

    #[test]
    fn messages_escape_control_characters_and_cut_long_values() {
        assert_eq!(quote_for_message("a\u{1b}[31mb", 100), "a\\u{1b}[31mb");
        let long = "x".repeat(5_000_000);
        let q = quote_for_message(&long, 40);
        assert!(q.len() < 80 && q.contains("5000000 bytes"), "{q}");
    }
}
