//! `hil --scenario`: what the HIL runner takes from the plant's scenario, read by the
//! plant itself. The plant FMU is instantiated with the scenario and initialised; its
//! calculated parameters `length_scale`, `mass_scale`, `sample_period` (T_s) and
//! `gravity` (|g|) and its output `n_g` (the unit gravity direction in the palm frame,
//! R_xyz(paper_frame.rpy) · direction, computed by the plant) are read, then the
//! instance is terminated. Before that the file goes through the plant's checked
//! reader and parser (`hand_object_plant::ScenarioFile`: a FIFO or a device is refused
//! before it is opened, and the scenario's name is taken for the messages), so the
//! runner has no scenario reader of its own.

use std::path::{Path, PathBuf};

use grasp_fmi::{PlantConfig, PlantFmuHand};
use grasp_master::{Hand, Result, RunnerError, SensorSample};
use hand_object_plant::ScenarioFile;

use crate::map::JointMap;

/// What the runner takes from a scenario (the plant validates the rest).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioCheck {
    pub name: String,
    pub sample_period_s: f64,
    /// `length_scale` as the plant FMU publishes it.
    pub length_scale: f64,
    /// `mass_scale` as the plant FMU publishes it.
    pub mass_scale: f64,
    pub gravity_m_per_s2: f64,
    /// The plant FMU's `n_g` at t = 0: R_xyz(paper_frame.rpy) · direction.
    pub n_g_palm: [f64; 3],
}

impl ScenarioCheck {
    /// A scenario by path, or by name from `examples/scenarios/<name>.toml`
    /// (relative to the working directory, then to the workspace).
    pub fn resolve(name_or_path: &str) -> PathBuf {
        let p = PathBuf::from(name_or_path);
        if p.extension().is_some() || p.components().count() > 1 {
            return p;
        }
        let rel = PathBuf::from("examples/scenarios").join(format!("{name_or_path}.toml"));
        if rel.is_file() {
            return rel;
        }
        // this crate is runner/hil/ of the source tree
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(rel)
    }

    /// The scenario `name_or_path` read through the plant's checked reader and
    /// parser, then the plant FMU `plant_fmu` instantiated with it for the published
    /// values. A plant FMU that cannot be loaded, or that does not publish the
    /// scales, is an error naming it: the check never runs on guesses.
    pub fn load(name_or_path: &str, plant_fmu: &Path) -> Result<Self> {
        let path = Self::resolve(name_or_path);
        // the plant's checked reader: regular file, size limit, UTF-8 (a FIFO or a
        // device is refused before it is opened)
        let text = hand_object_plant::scenario::read_scenario_text(&path).map_err(|e| match e {
            hand_object_plant::PlantError::Scenario { file, msg } => {
                RunnerError::Config(format!("scenario {file}: cannot read: {msg}"))
            }
            e => RunnerError::Config(format!("scenario {}: cannot read: {e}", path.display())),
        })?;
        let label = path.display().to_string();
        let file = ScenarioFile::parse(&text, &label)
            .map_err(|e| RunnerError::Config(format!("scenario {label}: {e}")))?;
        // the FMU resolves a built-in name itself, anything else by the path read
        let param = if ScenarioFile::embedded(name_or_path).is_some() {
            name_or_path.to_owned()
        } else {
            label.clone()
        };
        let in_plant = |e: RunnerError| {
            RunnerError::Config(format!(
                "scenario {label}: the scenario check instantiates the plant FMU {} with it: {e}",
                plant_fmu.display()
            ))
        };
        let mut plant = PlantFmuHand::load(
            plant_fmu,
            &PlantConfig {
                scenario: Some(param),
                ..PlantConfig::default()
            },
        )
        .map_err(in_plant)?;
        plant.start(0.0, file.sample_period_s).map_err(in_plant)?;
        let mut s = SensorSample::zeros(plant.dims());
        let read = plant.read_sensors(&mut s);
        let published = read.and_then(|()| {
            Ok((
                plant.published("sample_period")?,
                plant.published("gravity")?,
            ))
        });
        let stopped = plant.stop();
        let (sample_period_s, gravity_m_per_s2) = published
            .and_then(|p| stopped.map(|()| p))
            .map_err(in_plant)?;
        let (_, length_scale, mass_scale) = plant.hand_model_scales().ok_or_else(|| {
            in_plant(RunnerError::Config(
                "the plant did not say its length_scale and mass_scale".into(),
            ))
        })?;
        Ok(Self {
            name: file.name.clone(),
            sample_period_s,
            length_scale,
            mass_scale,
            gravity_m_per_s2,
            n_g_palm: s.n_g,
        })
    }

    /// The scenario must agree with the hand period and the mapping file.
    pub fn check(&self, period_s: f64, map: &JointMap) -> Result<()> {
        if (self.sample_period_s - period_s).abs() > 1e-9 {
            return Err(RunnerError::Config(format!(
                "scenario {}: sample_period_s {} s differs from the hand period {period_s} s",
                self.name, self.sample_period_s
            )));
        }
        if (self.length_scale - map.length_scale).abs() > 1e-9 * self.length_scale {
            return Err(RunnerError::Config(format!(
                "scenario {}: hand.length_scale {} differs from the joint map's scale.length {}",
                self.name, self.length_scale, map.length_scale
            )));
        }
        if (self.mass_scale - map.mass_scale).abs() > 1e-9 * self.mass_scale {
            return Err(RunnerError::Config(format!(
                "scenario {}: hand.mass_scale {} differs from the joint map's scale.mass {}",
                self.name, self.mass_scale, map.mass_scale
            )));
        }
        Ok(())
    }
}
