//! A config file for `grasp-runner run`: TOML (the `toml` crate) into a typed
//! table that refuses unknown keys, duplicate keys and sections, unterminated
//! strings and nesting other than the two parameter sections.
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
//!
//! `-` may be written for `_` in the top-level keys (`t-end`); giving a key both
//! ways is a duplicate. `controller = "PATH"` (the FMU) and a `[controller]`
//! section cannot both be given (TOML: one key); use `controller_fmu` with the
//! section.

use std::collections::BTreeMap;

use serde::Deserialize;

use grasp_master::{Result, RunnerError};

/// One `key = value` line with its section ("" for the top level).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub section: String,
    pub key: String,
    /// The value as text: strings verbatim, numbers and booleans as written by
    /// TOML, arrays as `[a, b, c]`.
    pub value: String,
}

/// The file as written (every key optional; anything else refused).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(alias = "fmu-dir")]
    fmu_dir: Option<String>,
    /// The controller FMU's path, or its parameter section.
    controller: Option<toml::Value>,
    #[serde(alias = "controller-fmu")]
    controller_fmu: Option<String>,
    /// The plant FMU's path, or its parameter section.
    plant: Option<toml::Value>,
    #[serde(alias = "plant-fmu")]
    plant_fmu: Option<String>,
    law: Option<toml::Value>,
    scenario: Option<String>,
    #[serde(alias = "friction-enforced")]
    friction_enforced: Option<bool>,
    #[serde(alias = "t-end")]
    t_end: Option<toml::Value>,
    out: Option<String>,
    mu: Option<toml::Value>,
}

/// A scalar as the option/parameter text; arrays of scalars as `[a, b, c]`.
fn value_text(what: &str, v: &toml::Value) -> Result<String> {
    use toml::Value as V;
    let bad = |why: &str| RunnerError::Config(format!("`{what}`: {why}"));
    Ok(match v {
        V::String(s) => s.clone(),
        V::Integer(i) => i.to_string(),
        V::Float(x) => x.to_string(),
        V::Boolean(b) => b.to_string(),
        V::Array(a) => {
            let items = a
                .iter()
                .map(|x| match x {
                    V::Array(_) | V::Table(_) => Err(bad("an array of numbers, not nested")),
                    x => value_text(what, x),
                })
                .collect::<Result<Vec<_>>>()?;
            format!("[{}]", items.join(", "))
        }
        V::Datetime(_) => return Err(bad("a date is not a value here")),
        V::Table(_) => return Err(bad("a table is not a value here (odd nesting)")),
    })
}

fn number_text(what: &str, v: &toml::Value) -> Result<String> {
    match v {
        toml::Value::Integer(_) | toml::Value::Float(_) => value_text(what, v),
        _ => Err(RunnerError::Config(format!("`{what}`: a number, got {v}"))),
    }
}

/// The FMU path (a string) or the parameter section (a table of scalars/arrays).
fn fmu_or_section(
    name: &str,
    v: Option<toml::Value>,
    top: &mut Vec<Entry>,
    params: &mut Vec<Entry>,
) -> Result<()> {
    match v {
        None => {}
        Some(toml::Value::String(s)) => top.push(Entry {
            section: String::new(),
            key: name.to_owned(),
            value: s,
        }),
        Some(toml::Value::Table(t)) => {
            let t: BTreeMap<String, toml::Value> = t.into_iter().collect();
            for (k, v) in t {
                let value = value_text(&format!("[{name}] {k}"), &v)?;
                params.push(Entry {
                    section: name.to_owned(),
                    key: k,
                    value,
                });
            }
        }
        Some(v) => {
            return Err(RunnerError::Config(format!(
                "`{name}`: the FMU path (a string) or a [{name}] section, got {v}"
            )));
        }
    }
    Ok(())
}

/// Parse a config file's text (format: the module doc). Top-level keys come back
/// with `_` spelling, then the `[controller]` and `[plant]` parameters.
pub fn parse(text: &str) -> Result<Vec<Entry>> {
    let f: File = toml::from_str(text)
        .map_err(|e| RunnerError::Config(e.to_string().trim_end().replace('\n', "\n    ")))?;
    let mut top = Vec::new();
    let mut params = Vec::new();
    let mut push = |key: &str, value: Option<String>| {
        if let Some(value) = value {
            top.push(Entry {
                section: String::new(),
                key: key.to_owned(),
                value,
            });
        }
    };
    push("fmu_dir", f.fmu_dir);
    push("controller_fmu", f.controller_fmu);
    push("plant_fmu", f.plant_fmu);
    push(
        "law",
        f.law.as_ref().map(|v| value_text("law", v)).transpose()?,
    );
    push("scenario", f.scenario);
    push(
        "friction_enforced",
        f.friction_enforced.map(|b| b.to_string()),
    );
    push(
        "t_end",
        f.t_end
            .as_ref()
            .map(|v| number_text("t_end", v))
            .transpose()?,
    );
    push("out", f.out);
    push(
        "mu",
        f.mu.as_ref().map(|v| number_text("mu", v)).transpose()?,
    );
    fmu_or_section("controller", f.controller, &mut top, &mut params)?;
    fmu_or_section("plant", f.plant, &mut top, &mut params)?;
    top.extend(params);
    Ok(top)
}

/// Largest config file read [bytes].
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;

/// Reads a config file through the checked reader (`grasp_master::input`): a regular
/// file (not a FIFO, device or directory) of at most [`MAX_CONFIG_BYTES`], UTF-8;
/// errors name the path.
pub fn read_config_file(path: &std::path::Path) -> Result<String> {
    grasp_master::input::read_text_checked(path, "--config", MAX_CONFIG_BYTES)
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
        assert_eq!((e[1].key.as_str(), e[1].value.as_str()), ("t_end", "1.5"));
        assert_eq!(e[2].section, "controller");
        assert_eq!(e[2].value, "[1, 2, 3]");
        assert_eq!(e[3].value, "a#b");
        assert!(parse("nonsense").is_err());
        assert_eq!(
            grasp_master::input::parse_assignment("mu=0.5").expect("kv"),
            ("mu".into(), "0.5".into())
        );
        let e = parse("t-end = 2\ncontroller = \"c.fmu\"\n").expect("dash, path");
        assert_eq!((e[0].key.as_str(), e[0].value.as_str()), ("t_end", "2"));
        assert_eq!(
            (e[1].key.as_str(), e[1].value.as_str()),
            ("controller", "c.fmu")
        );
    }

    /// The hand-written subset took all of these (the last duplicate winning).
    #[test]
    fn refuses_what_the_subset_parser_took() {
        for (text, why) in [
            ("scenario = \"paper-sim\n", "unterminated string"),
            ("t_end = 1\nt_end = 2\n", "duplicate key"),
            ("t_end = 1\nt-end = 2\n", "duplicate key, two spellings"),
            (
                "[controller]\nKf = 1\n[controller]\nKf = 2\n",
                "duplicate section",
            ),
            ("[controller.deep]\nKf = 1\n", "odd nesting"),
            ("[controller]\nKp = [[1, 2], [3]]\n", "nested array"),
            ("[plant]\n[plant.x]\ny = 1\n", "odd nesting"),
            ("[other]\nk = 1\n", "unknown section"),
            ("tend = 1\n", "unknown key"),
            ("t_end = \"soon\"\n", "not a number"),
            ("friction_enforced = \"maybe\"\n", "not a boolean"),
            ("key = value = 2\n", "not TOML"),
        ] {
            assert!(parse(text).is_err(), "{why}: {text:?} was accepted");
        }
    }

    /// The refusals name the key (the caller adds the file's name).
    #[test]
    fn refusals_name_the_key_and_the_line() {
        for (text, names) in [
            ("scenario = \"paper-sim\n", ["line 1", "string"]),
            ("t_end = 1\nt_end = 2\n", ["t_end", "line 2"]),
            ("tend = 1\n", ["tend", "t_end"]),
            ("t_end = \"soon\"\n", ["t_end", "a number"]),
            ("friction_enforced = 3\n", ["friction_enforced", "line 1"]),
        ] {
            let e = parse(text).expect_err(text).to_string();
            for n in names {
                assert!(e.contains(n), "{text:?}: `{e}` does not name {n}");
            }
        }
    }
}
