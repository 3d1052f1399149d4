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
