//! The pair of FMUs as one run: [`RunSpec`] (both FMUs, the law, the scenario,
//! the overrides, the coupling, a tactile table), [`LoadedPair`] and [`run_pair`]
//! over the master loop (the arrays coupling) or the bus loop (`grasp_fmi::bus`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use grasp_fmi::{
    CONTROLLER_FMU, ControllerConfig, ControllerFmu, Coupling, PLANT_FMU, PlantConfig, PlantFmuHand,
};
use grasp_law::LawKind;
use grasp_master::closed_loop::{Checkpoint, NoCheckpoint, RunOptions, run_segment_tactile_into};
use grasp_master::record::{Recording, RowSink};
use grasp_master::tactile::TactileTable;
use grasp_master::{Result, RunnerError};

/// One co-simulation of the controller FMU with the plant FMU.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub controller_fmu: PathBuf,
    pub plant_fmu: PathBuf,
    pub law: Option<LawKind>,
    pub scenario: Option<String>,
    pub friction_enforced: Option<bool>,
    pub t_end: f64,
    pub controller_overrides: Vec<(String, String)>,
    pub plant_overrides: Vec<(String, String)>,
    /// How the FMUs are coupled: the arrays interface (default) or their CAN bus
    /// terminals (`grasp_fmi::bus`).
    pub coupling: Coupling,
    /// The bus coupling's `bus_joint_map` text, set on both FMUs (`None`: the
    /// FMUs' default, the paper-sim map).
    pub joint_map: Option<String>,
    /// A tactile measurement perturbation of the controller's p_fc
    /// (`grasp_master::tactile`; the arrays coupling only, a run from t0 that saves
    /// no states, the table covering every tick).
    pub tactile: Option<TactileTable>,
}

impl RunSpec {
    pub fn new(fmu_dir: &Path) -> Self {
        Self {
            controller_fmu: fmu_dir.join(CONTROLLER_FMU),
            plant_fmu: fmu_dir.join(PLANT_FMU),
            law: None,
            scenario: None,
            friction_enforced: None,
            t_end: 15.0,
            controller_overrides: Vec::new(),
            plant_overrides: Vec::new(),
            coupling: Coupling::Arrays,
            joint_map: None,
            tactile: None,
        }
    }
}

/// The result of [`run_pair`].
#[derive(Debug)]
pub struct RunOutput {
    /// Every tick recorded (up to the failure, if there was one).
    pub recording: Recording,
    /// Why the run stopped before `t_end`, if it did.
    pub failure: Option<RunnerError>,
    /// The plant's contact μ as its FMU publishes it (`contact_mu`; `None` if the
    /// run stopped before the plant was initialised).
    pub plant_mu: Option<f64>,
    pub wall_seconds: f64,
}

/// Load both FMUs, apply the spec and run the closed loop from 0 to `t_end`; a
/// run that fails on the way is an error.
pub fn run_pair(spec: &RunSpec) -> Result<RunOutput> {
    let mut out = run_pair_partial(spec)?;
    match out.failure.take() {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

/// Both FMUs of a [`RunSpec`], loaded and configured, not yet started.
pub struct LoadedPair {
    controller: ControllerFmu,
    hand: PlantFmuHand,
    t_end: f64,
    coupling: Coupling,
    tactile: Option<TactileTable>,
    /// The μ the run's summary uses, to be the plant's ([`Self::expect_plant_mu`]).
    expected_mu: Option<f64>,
}

impl LoadedPair {
    /// Load both FMUs and apply the spec (bad parameters fail here or at the start).
    pub fn load(spec: &RunSpec) -> Result<Self> {
        let (controller, hand) = load_both(spec)?;
        Ok(Self {
            controller,
            hand,
            t_end: spec.t_end,
            coupling: spec.coupling,
            tactile: spec.tactile.clone(),
            expected_mu: None,
        })
    }

    /// The run's summary uses `mu` as the plant's contact μ: once the plant is
    /// initialised, the μ its FMU publishes (`contact_mu`) must be that (relative
    /// 1e-12), else the run's failure names both (a summary against another μ than
    /// the plant's is never reported as the run's).
    pub fn expect_plant_mu(&mut self, mu: f64) {
        self.expected_mu = Some(mu);
    }

    /// The failure of [`Self::expect_plant_mu`], if the plant published another μ.
    fn plant_mu_mismatch(&self) -> Option<RunnerError> {
        let (want, got) = (self.expected_mu?, self.hand.contact_mu()?);
        let same = (want - got).abs() <= 1e-12 * want.abs().max(got.abs());
        (!same).then(|| {
            RunnerError::Config(format!(
                "the summary's mu = {want} is not the plant's contact mu = {got} (its \
                 `contact_mu`); give the summary's with --mu"
            ))
        })
    }

    /// The hand's number of contacts (what a tactile table must be made for).
    pub fn n_contacts(&self) -> usize {
        grasp_master::Hand::dims(&self.hand).n_contacts
    }

    /// Sets the run's tactile table (as [`RunSpec::tactile`]; a table read from a
    /// file once the hand's contacts are known, [`Self::n_contacts`]).
    pub fn set_tactile(&mut self, table: TactileTable) -> Result<()> {
        if self.coupling == Coupling::Bus {
            return Err(RunnerError::Config(TACTILE_NOT_BUS.into()));
        }
        self.tactile = Some(table);
        Ok(())
    }

    /// Run from 0 to `t_end`, each row into `sink` as it comes (memory does not
    /// grow with the run when the sink streams). Returns the failure after the
    /// start, if any, and the wall time.
    pub fn run_into(mut self, sink: &mut dyn RowSink) -> Result<(Option<RunnerError>, f64)> {
        let t = Instant::now();
        let opts = RunOptions {
            t0: 0.0,
            t_end: self.t_end,
        };
        let failure = match self.coupling {
            Coupling::Arrays => run_segment_tactile_into(
                &mut self.controller,
                &mut self.hand,
                &opts,
                sink,
                &mut NoCheckpoint,
                self.tactile.as_ref(),
            )?,
            Coupling::Bus => {
                grasp_fmi::bus::run_bus_into(&mut self.controller, &mut self.hand, &opts, sink)?
            }
        };
        let failure = failure.or_else(|| self.plant_mu_mismatch());
        Ok((failure, t.elapsed().as_secs_f64()))
    }

    /// As [`Self::run_into`], over the segment of the run that `cp` says (a run
    /// resumed from saved FMU states and/or saving them, [`crate::resume`]).
    pub fn run_segment_into(
        mut self,
        sink: &mut dyn RowSink,
        cp: &mut dyn Checkpoint<ControllerFmu, PlantFmuHand>,
    ) -> Result<(Option<RunnerError>, f64)> {
        if self.coupling == Coupling::Bus {
            if cp.first_tick() > 0 || cp.save_tick().is_some() {
                return Err(RunnerError::Config(
                    "--coupling bus: --save-state and --resume are not supported (the \
                     bus loop has no checkpoint)"
                        .into(),
                ));
            }
            return self.run_into(sink);
        }
        let t = Instant::now();
        let failure = run_segment_tactile_into(
            &mut self.controller,
            &mut self.hand,
            &RunOptions {
                t0: 0.0,
                t_end: self.t_end,
            },
            sink,
            cp,
            self.tactile.as_ref(),
        )?;
        let failure = failure.or_else(|| self.plant_mu_mismatch());
        Ok((failure, t.elapsed().as_secs_f64()))
    }
}

/// As [`run_pair`], but a failure after the start keeps the rows recorded up to
/// it (in [`RunOutput::failure`]).
pub fn run_pair_partial(spec: &RunSpec) -> Result<RunOutput> {
    let (mut controller, mut hand) = load_both(spec)?;
    let t = Instant::now();
    let opts = RunOptions {
        t0: 0.0,
        t_end: spec.t_end,
    };
    let mut recording = Recording::default();
    let failure = match spec.coupling {
        Coupling::Arrays => run_segment_tactile_into(
            &mut controller,
            &mut hand,
            &opts,
            &mut recording,
            &mut NoCheckpoint,
            spec.tactile.as_ref(),
        )?,
        Coupling::Bus => {
            grasp_fmi::bus::run_bus_into(&mut controller, &mut hand, &opts, &mut recording)?
        }
    };
    Ok(RunOutput {
        recording,
        failure,
        plant_mu: hand.contact_mu(),
        wall_seconds: t.elapsed().as_secs_f64(),
    })
}

const TACTILE_NOT_BUS: &str =
    "tactile table: not with --coupling bus (the tactile values go as CAN frames)";

/// Both FMUs of `spec`, loaded and configured for its coupling.
fn load_both(spec: &RunSpec) -> Result<(ControllerFmu, PlantFmuHand)> {
    if spec.tactile.is_some() && spec.coupling == Coupling::Bus {
        return Err(RunnerError::Config(TACTILE_NOT_BUS.into()));
    }
    let ccfg = ControllerConfig {
        law: spec.law.map(grasp_law::fmu_value),
        overrides: spec.controller_overrides.clone(),
    };
    let pcfg = PlantConfig {
        scenario: spec.scenario.clone(),
        friction_enforced: spec.friction_enforced,
        overrides: spec.plant_overrides.clone(),
    };
    match spec.coupling {
        Coupling::Arrays => Ok((
            ControllerFmu::load(&spec.controller_fmu, &ccfg)?,
            PlantFmuHand::load(&spec.plant_fmu, &pcfg)?,
        )),
        Coupling::Bus => grasp_fmi::bus::load_bus_pair(
            &spec.controller_fmu,
            &ccfg,
            &spec.plant_fmu,
            &pcfg,
            spec.joint_map.as_deref(),
        ),
    }
}
