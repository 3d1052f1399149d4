//! The FMI version an FMU archive declares, read before the importer loads it (an
//! FMI 2.0 build given to an FMI 3.0 command is refused by name).

use std::io::Read;
use std::path::Path;

use grasp_master::input::{file_kind, quote_for_message};
use grasp_master::{Result, RunnerError};

/// Largest `modelDescription.xml` read to check an FMU's FMI version [bytes].
const MAX_MODEL_DESCRIPTION_BYTES: u64 = 16 << 20;

/// The `fmiVersion` an FMU archive declares, if it can be read (a path that is
/// not a regular file is refused by name; an unreadable archive is `Ok(None)`, for
/// the importer to report). With the FMU cache on and a complete entry for the
/// archive, its extracted `modelDescription.xml` is read instead of the archive.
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
    if let Some(md) = crate::fmu_cache::cached_model_description(fmu) {
        return Ok(version_in(md));
    }
    let Ok(f) = std::fs::File::open(fmu) else {
        return Ok(None);
    };
    // buffered: the central directory is read in a few calls, not one per field
    let Ok(mut z) = zip::ZipArchive::new(std::io::BufReader::new(f)) else {
        return Ok(None);
    };
    let Ok(md) = z.by_name("modelDescription.xml") else {
        return Ok(None);
    };
    Ok(version_in(md))
}

/// The `fmiVersion` attribute in the model description `md` reads, if there is one.
/// The attribute is on the root element, near the start: `md` is read only up to a
/// little past its name (to its end only when the name is not in it).
fn version_in(md: impl Read) -> Option<String> {
    const KEY: &[u8] = b"fmiVersion";
    let mut md = md.take(MAX_MODEL_DESCRIPTION_BYTES);
    let mut xml = Vec::new();
    let mut chunk = [0u8; 4096];
    let mut at: Option<usize> = None;
    loop {
        let n = match md.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(_) => return None,
        };
        let from = xml.len().saturating_sub(KEY.len() - 1);
        xml.extend_from_slice(&chunk[..n]);
        if at.is_none() {
            at = xml[from..]
                .windows(KEY.len())
                .position(|w| w == KEY)
                .map(|i| from + i);
        }
        if at.is_some_and(|i| xml.len() >= i + KEY.len() + 256) {
            break;
        }
    }
    let xml = String::from_utf8_lossy(&xml);
    let i = xml.find("fmiVersion")?;
    let rest = xml[i + "fmiVersion".len()..].trim_start();
    let rest = rest.strip_prefix('=')?;
    let rest = rest.trim_start();
    let q = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    rest[1..].split(q).next().map(|v| quote_for_message(v, 20))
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    type Res<T> = std::result::Result<T, Box<dyn std::error::Error>>;

    fn version(xml: &str) -> Res<Option<String>> {
        let dir = tempfile::tempdir()?;
        let path = dir.path().join("a.fmu");
        let mut z = zip::ZipWriter::new(std::fs::File::create(&path)?);
        z.start_file(
            "modelDescription.xml",
            zip::write::SimpleFileOptions::default(),
        )?;
        z.write_all(xml.as_bytes())?;
        z.finish()?;
        Ok(fmi_version(&path, "--plant")?)
    }

    #[test]
    fn the_version_is_read_wherever_the_attribute_is() -> Res<()> {
        let tail = "<ModelVariables/>".repeat(4000);
        let xml = format!("<fmiModelDescription fmiVersion=\"3.0\">{tail}");
        assert_eq!(version(&xml)?.as_deref(), Some("3.0"));
        // past the first chunks, and split across a chunk boundary for some length
        for pad in [4090, 4095, 4100, 20_000] {
            let pad_s = "x".repeat(pad);
            let xml = format!("<!--{pad_s}--><fmiModelDescription fmiVersion = '2.0'>{tail}");
            assert_eq!(version(&xml)?.as_deref(), Some("2.0"), "pad {pad}");
        }
        assert_eq!(version(&format!("<fmiModelDescription>{tail}"))?, None);
        assert_eq!(version("<fmiModelDescription fmiVersion>")?, None);
        // an unterminated value is quoted as it stands, cut for the message
        assert!(version("<a fmiVersion=\"3.0")?.is_some_and(|v| v.contains("3.0")));
        Ok(())
    }
}
