//! A run split across processes: `grasp-runner run --save-state DIR --at T` saves
//! the FMU states of both FMUs at tick T and ends; `--resume DIR` restores them in
//! a new process and continues. The rows the resumed run records (from T on) are
//! bit for bit the rows of the uninterrupted run from T on
//! (`runner/cli/tests/resume.rs`).
//!
//! DIR holds `controller.fmustate` and `plant.fmustate` (each FMU's own
//! `fmi3SerializeFMUState` bytes) and `manifest.json` ([`Manifest`]): the format
//! version, the tick and its time, the recording position (rows before T), each
//! FMU's identity (model identifier, instantiationToken, size and FNV-1a 64
//! hash of the `.fmu` file, size and hash of its state file) and the run's
//! options (law, scenario and the scenario file's hash, contact model, t_end,
//! every controller and plant parameter set). The files are written under
//! temporary names and renamed, the manifest last, so a DIR with a manifest is
//! complete.
//!
//! `--resume` refuses, naming what differs and before any FMU is stepped: a
//! manifest of another format or version, a state file whose size or hash is not
//! the manifest's (damaged), an FMU of another model or another version (its file
//! hash or instantiationToken), other options or parameters. State bytes that pass
//! those checks and that the FMU still refuses are refused with the FMU's reason.
//! The hashes detect accidents (a rebuilt FMU, an edited file), not forgery.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use grasp_fmi::{ControllerFmu, Fmu3Cs, PlantFmuHand};
use grasp_master::closed_loop::Checkpoint;
use grasp_master::schedule::TickGrid;
use grasp_master::{Result, RunnerError};

use crate::pair::RunSpec;

/// The manifest's file name in a state directory.
pub const MANIFEST: &str = "manifest.json";
/// The controller FMU's serialised state.
pub const CONTROLLER_STATE: &str = "controller.fmustate";
/// The plant FMU's serialised state.
pub const PLANT_STATE: &str = "plant.fmustate";
/// `format` of a manifest.
pub const FORMAT: &str = "grasp-runner-fmu-states";
/// `version` of the manifest format this runner writes and reads.
pub const VERSION: u32 = 1;
/// Largest manifest read [bytes].
const MAX_MANIFEST_BYTES: u64 = 1 << 20;
/// Largest state file read [bytes] (the FMUs' are a few KB).
const MAX_STATE_BYTES: u64 = 64 << 20;
/// Largest FMU or scenario file hashed [bytes].
const MAX_HASHED_BYTES: u64 = 1 << 30;

/// FNV-1a 64 of `bytes`, as 16 hex digits.
pub fn fnv1a64_hex(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn cfg(what: String) -> RunnerError {
    RunnerError::Config(what)
}

/// One FMU of a saved run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuIdentity {
    pub model_identifier: String,
    pub instantiation_token: String,
    /// The `.fmu` file the state was saved from (for messages only).
    pub fmu_path: String,
    pub fmu_size: u64,
    /// FNV-1a 64 of the `.fmu` file.
    pub fmu_hash: String,
    /// The state file in the directory.
    pub state_file: String,
    pub state_size: u64,
    /// FNV-1a 64 of the state file.
    pub state_hash: String,
}

/// The options of a run that its rows depend on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunIdentity {
    /// The controller FMU's `law` value (the manifest's number).
    pub law: Option<i64>,
    pub scenario: Option<String>,
    /// FNV-1a 64 of the scenario file when `scenario` names a file.
    pub scenario_hash: Option<String>,
    pub friction_enforced: Option<bool>,
    pub t0: f64,
    pub t_end: f64,
    /// Controller parameters set (`--set`, `[controller]`), in order.
    pub controller_parameters: Vec<(String, String)>,
    /// Plant parameters set (`--plant-set`, `[plant]`), in order.
    pub plant_parameters: Vec<(String, String)>,
}

impl RunIdentity {
    /// The identity of `spec` (t0 = 0, as every `run` starts).
    pub fn of(spec: &RunSpec) -> Result<Self> {
        let scenario_hash = match &spec.scenario {
            Some(s) if Path::new(s).is_file() => {
                Some(fnv1a64_hex(&grasp_master::input::read_bytes_checked(
                    Path::new(s),
                    "scenario",
                    MAX_HASHED_BYTES,
                )?))
            }
            _ => None,
        };
        Ok(Self {
            law: spec.law.map(grasp_law::fmu_value),
            scenario: spec.scenario.clone(),
            scenario_hash,
            friction_enforced: spec.friction_enforced,
            t0: 0.0,
            t_end: spec.t_end,
            controller_parameters: spec.controller_overrides.clone(),
            plant_parameters: spec.plant_overrides.clone(),
        })
    }

    /// What differs between a saved run (`self`) and this one, one phrase each.
    fn differences(&self, now: &Self) -> Vec<String> {
        let mut d = Vec::new();
        let mut field = |name: &str, saved: String, here: String| {
            if saved != here {
                d.push(format!("{name}: saved {saved}, this run {here}"));
            }
        };
        let opt = |o: &dyn std::fmt::Debug| format!("{o:?}");
        field("law", opt(&self.law), opt(&now.law));
        field("scenario", opt(&self.scenario), opt(&now.scenario));
        field(
            "scenario file content (hash)",
            opt(&self.scenario_hash),
            opt(&now.scenario_hash),
        );
        field(
            "friction_enforced",
            opt(&self.friction_enforced),
            opt(&now.friction_enforced),
        );
        field("t0", self.t0.to_string(), now.t0.to_string());
        field("t_end", self.t_end.to_string(), now.t_end.to_string());
        field(
            "controller parameters (--set)",
            opt(&self.controller_parameters),
            opt(&now.controller_parameters),
        );
        field(
            "plant parameters (--plant-set)",
            opt(&self.plant_parameters),
            opt(&now.plant_parameters),
        );
        d
    }
}

/// `manifest.json` of a state directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub format: String,
    pub version: u32,
    /// The runner that wrote it (`grasp-runner --version`).
    pub runner_version: String,
    /// The tick k at which the states were saved (before its sensors were read).
    pub tick: u64,
    /// t_k = t0 + k·T_s.
    pub time: f64,
    pub sample_period: f64,
    /// Rows recorded before the save (ticks 0..k): the resumed recording's first
    /// row is row `rows_recorded` of the whole run.
    pub rows_recorded: u64,
    pub run: RunIdentity,
    pub controller: FmuIdentity,
    pub plant: FmuIdentity,
}

/// Size and hash of an FMU file.
fn fmu_file_identity(path: &Path) -> Result<(u64, String)> {
    let bytes = grasp_master::input::read_bytes_checked(path, "FMU", MAX_HASHED_BYTES)?;
    Ok((bytes.len() as u64, fnv1a64_hex(&bytes)))
}

fn identity(
    fmu: &Fmu3Cs,
    fmu_path: &Path,
    file: (u64, String),
    state_file: &str,
    state: &[u8],
) -> FmuIdentity {
    FmuIdentity {
        model_identifier: fmu.model_identifier().to_owned(),
        instantiation_token: fmu.model_description().instantiation_token.clone(),
        fmu_path: fmu_path.display().to_string(),
        fmu_size: file.0,
        fmu_hash: file.1,
        state_file: state_file.to_owned(),
        state_size: state.len() as u64,
        state_hash: fnv1a64_hex(state),
    }
}

/// A state directory read back and checked against its manifest.
#[derive(Debug)]
pub struct SavedStates {
    pub dir: PathBuf,
    pub manifest: Manifest,
    pub controller_state: Vec<u8>,
    pub plant_state: Vec<u8>,
}

impl SavedStates {
    /// Reads `dir`: the manifest (format, version) and both state files (size and
    /// hash as the manifest says). Every error names the directory and the file.
    pub fn read(dir: &Path) -> Result<Self> {
        let at = |what: String| cfg(format!("--resume {}: {what}", dir.display()));
        if !dir.is_dir() {
            return Err(at("not a directory of saved states".into()));
        }
        let text = grasp_master::input::read_bytes_checked(
            &dir.join(MANIFEST),
            "manifest",
            MAX_MANIFEST_BYTES,
        )
        .map_err(|e| at(e.to_string()))?;
        let value: serde_json::Value = serde_json::from_slice(&text)
            .map_err(|e| at(format!("{MANIFEST} is not JSON: {e}")))?;
        let format = value.get("format").and_then(|v| v.as_str());
        if format != Some(FORMAT) {
            return Err(at(format!(
                "{MANIFEST}: format {format:?}, expected \"{FORMAT}\""
            )));
        }
        let version = value.get("version").and_then(|v| v.as_u64());
        if version != Some(u64::from(VERSION)) {
            return Err(at(format!(
                "{MANIFEST}: version {version:?} (written by another version of grasp-runner), \
                 this runner reads version {VERSION}"
            )));
        }
        let manifest: Manifest =
            serde_json::from_value(value).map_err(|e| at(format!("{MANIFEST}: {e}")))?;
        let state = |id: &FmuIdentity, which: &str| -> Result<Vec<u8>> {
            if id.state_file.contains('/') || id.state_file.contains("..") {
                return Err(at(format!(
                    "{MANIFEST}: {which} state_file {:?} is not a file name",
                    id.state_file
                )));
            }
            let p = dir.join(&id.state_file);
            let b = grasp_master::input::read_bytes_checked(
                &p,
                &format!("{which} state"),
                MAX_STATE_BYTES,
            )
            .map_err(|e| at(e.to_string()))?;
            if b.len() as u64 != id.state_size || fnv1a64_hex(&b) != id.state_hash {
                return Err(at(format!(
                    "{which} state {}: {} bytes with hash {}, the manifest says {} bytes with \
                     hash {}: the file is damaged",
                    id.state_file,
                    b.len(),
                    fnv1a64_hex(&b),
                    id.state_size,
                    id.state_hash
                )));
            }
            Ok(b)
        };
        let controller_state = state(&manifest.controller, "controller")?;
        let plant_state = state(&manifest.plant, "plant")?;
        Ok(Self {
            dir: dir.to_path_buf(),
            manifest,
            controller_state,
            plant_state,
        })
    }

    /// Refuses a run whose options or FMU files are not the saved run's, naming
    /// each difference (before anything is loaded).
    pub fn check_run(&self, spec: &RunSpec) -> Result<()> {
        let at = |what: String| cfg(format!("--resume {}: {what}", self.dir.display()));
        let diffs = self.manifest.run.differences(&RunIdentity::of(spec)?);
        if !diffs.is_empty() {
            return Err(at(format!(
                "the states were saved by a run with other options: {}",
                diffs.join("; ")
            )));
        }
        for (which, id, path) in [
            (
                "controller",
                &self.manifest.controller,
                &spec.controller_fmu,
            ),
            ("plant", &self.manifest.plant, &spec.plant_fmu),
        ] {
            let (size, hash) = fmu_file_identity(path)?;
            if size != id.fmu_size || hash != id.fmu_hash {
                return Err(at(format!(
                    "the {which} state was saved from another FMU file or version: {} \
                     ({} bytes, hash {}), this run's {which} FMU is {} ({size} bytes, hash {hash})",
                    id.fmu_path,
                    id.fmu_size,
                    id.fmu_hash,
                    path.display()
                )));
            }
        }
        Ok(())
    }
}

/// The [`Checkpoint`] of `run --save-state DIR --at T` and `run --resume DIR`.
#[derive(Debug)]
pub struct RunCheckpoint {
    resume: Option<SavedStates>,
    save: Option<(PathBuf, f64)>,
    save_tick: Option<u64>,
    grid: Option<TickGrid>,
    run: RunIdentity,
    fmu_paths: (PathBuf, PathBuf),
    /// Set after a save: the manifest written.
    pub saved: Option<Manifest>,
}

impl RunCheckpoint {
    /// Checks what can be checked before the FMUs load: the saved states and
    /// their run against `spec`, and the save directory (created, writable).
    pub fn new(spec: &RunSpec, resume: Option<&Path>, save: Option<(&Path, f64)>) -> Result<Self> {
        let resume = match resume {
            Some(d) => {
                let s = SavedStates::read(d)?;
                s.check_run(spec)?;
                Some(s)
            }
            None => None,
        };
        if let Some((dir, t)) = save {
            if !t.is_finite() {
                return Err(cfg(format!("--at {t}: not a finite time")));
            }
            prepare_dir(dir)?;
        }
        Ok(Self {
            resume,
            save: save.map(|(d, t)| (d.to_path_buf(), t)),
            save_tick: None,
            grid: None,
            run: RunIdentity::of(spec)?,
            fmu_paths: (spec.controller_fmu.clone(), spec.plant_fmu.clone()),
            saved: None,
        })
    }

    /// The tick the resumed run starts at (0 without `--resume`).
    pub fn resumed_from(&self) -> Option<&Manifest> {
        self.resume.as_ref().map(|s| &s.manifest)
    }
}

/// Creates `dir` and checks it takes files (a probe file, removed).
fn prepare_dir(dir: &Path) -> Result<()> {
    let at = |what: String| cfg(format!("--save-state {}: {what}", dir.display()));
    if dir.exists() && !dir.is_dir() {
        return Err(at("exists and is not a directory".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| at(e.to_string()))?;
    let probe = dir.join(".grasp-runner-probe");
    std::fs::write(&probe, b"").map_err(|e| at(format!("not writable: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// Writes `bytes` to `dir/name` through a temporary file and a rename.
fn write_atomic(dir: &Path, name: &str, bytes: &[u8]) -> Result<()> {
    let at = |e: std::io::Error| {
        cfg(format!(
            "--save-state {}: writing {name}: {e}",
            dir.display()
        ))
    };
    let tmp = dir.join(format!(".{name}.tmp"));
    {
        use std::io::Write;
        let mut f = std::fs::File::create(&tmp).map_err(at)?;
        f.write_all(bytes).map_err(at)?;
        f.sync_all().map_err(at)?;
    }
    std::fs::rename(&tmp, dir.join(name)).map_err(at)
}

/// The tick of `t` on `grid`, refused (naming `t`) off the grid, at t0 or
/// beyond the last tick.
pub fn tick_of(grid: &TickGrid, t: f64) -> Result<u64> {
    let x = (t - grid.t0()) / grid.period();
    if x.is_finite() && x > grid.n_steps() as f64 + 0.5 {
        return Err(cfg(format!(
            "--at {t}: beyond t_end (the last tick is t = {})",
            grid.t_last()
        )));
    }
    let k = x.round();
    if !(x.is_finite() && (x - k).abs() <= TickGrid::TOLERANCE * k.abs().max(1.0)) {
        let lo = x.floor().max(0.0);
        return Err(cfg(format!(
            "--at {t}: not on the tick grid t_k = {} + k·{} s (nearest ticks {} and {})",
            grid.t0(),
            grid.period(),
            grid.time(lo as u64),
            grid.time(lo as u64 + 1)
        )));
    }
    if k <= 0.0 {
        return Err(cfg(format!(
            "--at {t}: the first tick (t0 = {}): nothing to save before it; choose a later tick",
            grid.t0()
        )));
    }
    if k > grid.n_steps() as f64 {
        return Err(cfg(format!(
            "--at {t}: beyond t_end (the last tick is t = {})",
            grid.t_last()
        )));
    }
    Ok(k as u64)
}

impl Checkpoint<ControllerFmu, PlantFmuHand> for RunCheckpoint {
    fn first_tick(&self) -> u64 {
        self.resume.as_ref().map_or(0, |s| s.manifest.tick)
    }

    fn save_tick(&self) -> Option<u64> {
        self.save_tick
    }

    fn check_grid(&mut self, grid: &TickGrid) -> Result<()> {
        self.grid = Some(*grid);
        if let Some(s) = &self.resume {
            let m = &s.manifest;
            let at = |what: String| cfg(format!("--resume {}: {what}", s.dir.display()));
            if m.sample_period.to_bits() != grid.period().to_bits() {
                return Err(at(format!(
                    "saved with sample period {} s, this run's is {} s",
                    m.sample_period,
                    grid.period()
                )));
            }
            if m.tick > grid.n_steps() || m.time.to_bits() != grid.time(m.tick).to_bits() {
                return Err(at(format!(
                    "tick {} at t = {} is not a tick of this run (0..={})",
                    m.tick,
                    m.time,
                    grid.n_steps()
                )));
            }
            if m.rows_recorded != m.tick {
                return Err(at(format!(
                    "rows_recorded {} is not the tick {}",
                    m.rows_recorded, m.tick
                )));
            }
        }
        if let Some((_, t)) = &self.save {
            let k = tick_of(grid, *t)?;
            let first = self.first_tick();
            if k <= first {
                return Err(cfg(format!(
                    "--at {t}: not after the resumed tick t = {} (tick {first})",
                    grid.time(first)
                )));
            }
            self.save_tick = Some(k);
        }
        Ok(())
    }

    fn restore(&mut self, controller: &mut ControllerFmu, hand: &mut PlantFmuHand) -> Result<()> {
        let Some(s) = &self.resume else {
            return Ok(());
        };
        let at = |what: String| cfg(format!("--resume {}: {what}", s.dir.display()));
        for (which, id, fmu) in [
            ("controller", &s.manifest.controller, &*controller.fmu_mut()),
            ("plant", &s.manifest.plant, &*hand.fmu_mut()),
        ] {
            if id.model_identifier != fmu.model_identifier() {
                return Err(at(format!(
                    "the {which} state is of FMU {}, this run's {which} is {}",
                    id.model_identifier,
                    fmu.model_identifier()
                )));
            }
            let token = &fmu.model_description().instantiation_token;
            if &id.instantiation_token != token {
                return Err(at(format!(
                    "the {which} state is of another version of {} (instantiationToken {}, \
                     this FMU's is {token})",
                    id.model_identifier, id.instantiation_token
                )));
            }
        }
        controller
            .restore_state(&s.controller_state)
            .map_err(|e| at(format!("controller state {CONTROLLER_STATE}: {e}")))?;
        hand.fmu_mut()
            .restore_state(&s.plant_state)
            .map_err(|e| at(format!("plant state {PLANT_STATE}: {e}")))?;
        Ok(())
    }

    fn save(
        &mut self,
        controller: &mut ControllerFmu,
        hand: &mut PlantFmuHand,
        k: u64,
        rows: u64,
    ) -> Result<()> {
        let Some((dir, _)) = &self.save else {
            return Ok(());
        };
        let c = controller.save_state()?;
        let p = hand.fmu_mut().serialize_state()?;
        let grid = self
            .grid
            .ok_or_else(|| cfg("--save-state: no tick grid (internal)".into()))?;
        let manifest = Manifest {
            format: FORMAT.to_owned(),
            version: VERSION,
            runner_version: env!("CARGO_PKG_VERSION").to_owned(),
            tick: k,
            time: grid.time(k),
            sample_period: grid.period(),
            rows_recorded: rows,
            run: self.run.clone(),
            controller: identity(
                controller.fmu_mut(),
                &self.fmu_paths.0,
                fmu_file_identity(&self.fmu_paths.0)?,
                CONTROLLER_STATE,
                &c,
            ),
            plant: identity(
                hand.fmu_mut(),
                &self.fmu_paths.1,
                fmu_file_identity(&self.fmu_paths.1)?,
                PLANT_STATE,
                &p,
            ),
        };
        let text = serde_json::to_vec_pretty(&manifest)
            .map_err(|e| cfg(format!("--save-state: manifest: {e}")))?;
        // a manifest left from an earlier save goes first: DIR is complete only
        // once the new one is in place
        let _ = std::fs::remove_file(dir.join(MANIFEST));
        write_atomic(dir, CONTROLLER_STATE, &c)?;
        write_atomic(dir, PLANT_STATE, &p)?;
        write_atomic(dir, MANIFEST, &text)?;
        self.saved = Some(manifest);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_on_the_grid_only() {
        let g = TickGrid::new(0.0, 0.003, 15.0).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(tick_of(&g, 1.5).ok(), Some(500));
        assert_eq!(tick_of(&g, 15.0).ok(), Some(5000));
        for (t, what) in [
            (0.0015, "not on the tick grid"),
            (0.0, "the first tick"),
            (15.003, "beyond t_end"),
            (f64::NAN, "not on the tick grid"),
        ] {
            let e = tick_of(&g, t)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(e.contains(what), "{t}: {e}");
        }
    }

    #[test]
    fn fnv_is_the_reference_function() {
        assert_eq!(fnv1a64_hex(b""), "cbf29ce484222325");
        assert_eq!(fnv1a64_hex(b"a"), "af63dc4c8601ec8c");
    }
}
