//! Checked reads of input files: every file the runner reads by a path given to it
//! (scenarios, recordings, joint maps, config files) goes through
//! [`read_bytes_checked`] / [`read_text_checked`], so a FIFO, a device such as
//! `/dev/zero`, a directory or a huge file is refused by `stat` before anything is
//! opened for reading, and the read is bounded whatever the path turns out to be.
//!
//! Scenarios go through the plant's own reader
//! ([`hand_object_plant::scenario::read_scenario_text`], the one the plant FMU uses)
//! via [`scenario_text`]: the runner and the FMU accept and refuse the same files.

use std::io::Read;
use std::path::Path;

use hand_object_plant::ScenarioFile;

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

fn file_kind(m: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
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

/// A scenario's TOML text and its label, as the plant FMU resolves the `scenario`
/// parameter: a built-in name (`paper-sim`, `experiment-box`, ...) is the embedded
/// file, anything else a path read by the plant's checked reader
/// ([`hand_object_plant::scenario::read_scenario_text`]).
pub fn scenario_text(name_or_path: &str) -> Result<(String, String)> {
    if let Some(t) = ScenarioFile::embedded(name_or_path) {
        return Ok((t.to_owned(), format!("{name_or_path}.toml")));
    }
    let text =
        hand_object_plant::scenario::read_scenario_text(Path::new(name_or_path)).map_err(|e| {
            RunnerError::Config(format!(
                "{e} (not a built-in scenario: {})",
                hand_object_plant::scenario::EMBEDDED
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?;
    Ok((text, name_or_path.to_owned()))
}

/// A parsed and validated scenario ([`scenario_text`], then the plant's parser).
pub fn load_scenario(name_or_path: &str) -> Result<ScenarioFile> {
    let (text, label) = scenario_text(name_or_path)?;
    ScenarioFile::parse(&text, &label).map_err(|e| RunnerError::Config(e.to_string()))
}

/// Largest `modelDescription.xml` read to check an FMU's FMI version [bytes].
const MAX_MODEL_DESCRIPTION_BYTES: u64 = 16 << 20;

/// The `fmiVersion` an FMU archive declares, if it can be read (a path that is
/// not a regular file is refused by name; an unreadable archive is `Ok(None)`, for
/// the importer to report).
pub fn fmi_version(fmu: &Path, option: &str) -> Result<Option<String>> {
    let meta = std::fs::metadata(fmu)
        .map_err(|e| RunnerError::Config(format!("{option} {}: {e}", fmu.display())))?;
    if !meta.is_file() {
        return Err(RunnerError::Config(format!(
            "{option} {}: not a regular file ({}); an FMU is a .fmu archive",
            fmu.display(),
            file_kind(&meta)
        )));
    }
    let Ok(f) = std::fs::File::open(fmu) else {
        return Ok(None);
    };
    let Ok(mut z) = zip::ZipArchive::new(f) else {
        return Ok(None);
    };
    let Ok(md) = z.by_name("modelDescription.xml") else {
        return Ok(None);
    };
    let mut xml = Vec::new();
    if md
        .take(MAX_MODEL_DESCRIPTION_BYTES)
        .read_to_end(&mut xml)
        .is_err()
    {
        return Ok(None);
    }
    let xml = String::from_utf8_lossy(&xml);
    let Some(i) = xml.find("fmiVersion") else {
        return Ok(None);
    };
    let rest = xml[i + "fmiVersion".len()..].trim_start();
    let Some(rest) = rest.strip_prefix('=') else {
        return Ok(None);
    };
    let rest = rest.trim_start();
    let Some(q) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') else {
        return Ok(None);
    };
    Ok(rest[1..].split(q).next().map(|v| quote_for_message(v, 20)))
}

/// Refuses an FMU that is not an FMI 3.0 one (`run`, `paper` and `experiments`
/// import FMI 3.0 only), saying which build to give.
pub fn require_fmi3(fmu: &Path, option: &str) -> Result<()> {
    match fmi_version(fmu, option)? {
        Some(v) if !v.starts_with('3') => Err(RunnerError::Config(format!(
            "{option} {}: an FMI {v} FMU; this command imports FMI 3.0 only: give the FMI \
             3.0 build (target/fmu/*.fmu, made by `cargo xtask fmu`), not the FMI 2.0 one \
             (target/fmu/fmi2/)",
            fmu.display()
        ))),
        _ => Ok(()),
    }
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
