//! Scenario files as the plant FMU reads them (the runner and the FMU accept and
//! refuse the same files).

use std::path::Path;

use grasp_master::{Result, RunnerError};
use hand_object_plant::ScenarioFile;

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
