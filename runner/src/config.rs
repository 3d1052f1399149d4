//! A config file for `grasp-runner run`: a TOML subset, no dependency.
//!
//! ```toml
//! law = 2                      # or "proposed"
//! scenario = "paper-sim"
//! friction_enforced = false
//! t_end = 15.0
//! out = "out/run.csv"
//! controller_fmu = "target/fmu/BlindGraspController.fmu"
//! plant_fmu = "target/fmu/HandObjectPlant.fmu"
//!
//! [controller]                 # controller FMU parameters by name
//! Kf = 10.0
//! Kp = [10.02, 10.02, 10.02, 10.02, 10.02, 10.02]
//!
//! [plant]                      # plant FMU parameters by name
//! mu = 0.9
//! ```

use crate::error::{Result, RunnerError};

/// One `key = value` line with its section ("" for the top level).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub section: String,
    pub key: String,
    /// The value text, quotes removed from strings, brackets kept for arrays.
    pub value: String,
}

/// Parse the TOML subset above (comments with `#`, `[section]`, `key = value`).
pub fn parse(text: &str) -> Result<Vec<Entry>> {
    let mut section = String::new();
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = name.trim().to_owned();
            continue;
        }
        let (k, v) = line.split_once('=').ok_or_else(|| {
            RunnerError::Config(format!("line {}: expected `key = value`: {raw}", i + 1))
        })?;
        let v = v.trim();
        let value = v
            .strip_prefix('"')
            .and_then(|s| s.strip_suffix('"'))
            .unwrap_or(v)
            .to_owned();
        out.push(Entry {
            section: section.clone(),
            key: k.trim().trim_matches('"').to_owned(),
            value,
        });
    }
    Ok(out)
}

fn strip_comment(line: &str) -> &str {
    let mut in_str = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => in_str = !in_str,
            '#' if !in_str => return &line[..i],
            _ => {}
        }
    }
    line
}

/// Largest config file read [bytes].
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;

/// Reads a config file: a regular file (not a FIFO, device or directory) of at
/// most [`MAX_CONFIG_BYTES`]; errors name the path.
pub fn read_config_file(path: &std::path::Path) -> Result<String> {
    let bad = |what: String| RunnerError::Config(format!("--config {}: {what}", path.display()));
    let meta = std::fs::metadata(path).map_err(|e| bad(e.to_string()))?;
    if !meta.is_file() {
        return Err(bad("not a regular file".into()));
    }
    if meta.len() > MAX_CONFIG_BYTES {
        return Err(bad(format!(
            "{} bytes, more than the {MAX_CONFIG_BYTES} a config file may have",
            meta.len()
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
    String::from_utf8(bytes).map_err(|_| bad("not UTF-8 text".into()))
}

/// `name=value` from the command line.
pub fn parse_assignment(s: &str) -> Result<(String, String)> {
    let (k, v) = s
        .split_once('=')
        .ok_or_else(|| RunnerError::Config(format!("expected name=value, got `{s}`")))?;
    Ok((k.trim().to_owned(), v.trim().to_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_sections_strings_arrays_and_comments() {
        let e = parse(
            "law = \"proposed\" # the law\nt_end=1.5\n[controller]\nKp = [1, 2, 3]\n[plant]\nscenario = \"a#b\"\n",
        )
        .expect("parse");
        assert_eq!(e.len(), 4);
        assert_eq!(
            (
                e[0].section.as_str(),
                e[0].key.as_str(),
                e[0].value.as_str()
            ),
            ("", "law", "proposed")
        );
        assert_eq!(e[2].section, "controller");
        assert_eq!(e[2].value, "[1, 2, 3]");
        assert_eq!(e[3].value, "a#b");
        assert!(parse("nonsense").is_err());
        assert_eq!(
            parse_assignment("mu=0.5").expect("kv"),
            ("mu".into(), "0.5".into())
        );
    }
}
