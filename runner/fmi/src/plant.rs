//! [`PlantFmuHand`]: the simulated hand over the `HandObjectPlant` FMU, behind the
//! master's [`Hand`] trait.

use std::path::Path;

use grasp_master::record::ColumnKind;
use grasp_master::{Hand, HandDims, Result, RunnerError, SensorSample};

use crate::coupling::CouplingVars;
use crate::fmu3::{
    F64Group, Fmu3Cs, LoadOptions, OutputReader, Var, VarCausality, VarType, column_kinds,
    wanted_vars,
};

/// The plant FMU's calculated parameters of the hand's scales (value references
/// 4101, 4102; `fmu/INTERFACE.md`).
pub const PUBLISHED_SCALES: [&str; 2] = ["length_scale", "mass_scale"];

/// Settings of the plant FMU, applied before initialisation.
#[derive(Debug, Clone, Default)]
pub struct PlantConfig {
    /// `scenario` (a built-in name or a file path); `None` = the FMU's default.
    pub scenario: Option<String>,
    /// `friction_enforced` (false = the paper's method, bonded contacts); `None` = default.
    pub friction_enforced: Option<bool>,
    /// Further parameter overrides by name, as text (see [`Fmu3Cs::set_from_str`]).
    pub overrides: Vec<(String, String)>,
}

/// Column names for one variable (`prefix.name` or `prefix.name[i]`).
pub(crate) fn column_names(fmu: &Fmu3Cs, v: Var, prefix: &str, out: &mut Vec<String>) {
    let info = fmu.info(v);
    if info.is_array {
        out.extend((0..info.size).map(|i| format!("{prefix}.{}[{i}]", info.name)));
    } else {
        out.push(format!("{prefix}.{}", info.name));
    }
}

/// The first element of each sensor variable in the values of the plant's outputs.
#[derive(Debug, Clone, Copy)]
struct SensorOffsets {
    q: usize,
    n_g: usize,
    p_fc: usize,
    contact_valid: usize,
}

impl SensorOffsets {
    /// Where `q`, `n_g`, `p_fc`, `contact_valid` (in that order) are in what
    /// `reader` reads (`None`: not all of them are read).
    fn of(reader: &OutputReader, sensors: &[Var; 4]) -> Option<Self> {
        let [q, n_g, p_fc, contact_valid] = sensors.map(|v| reader.offset_of(v.vr));
        Some(Self {
            q: q?,
            n_g: n_g?,
            p_fc: p_fc?,
            contact_valid: contact_valid?,
        })
    }
}

/// The `HandObjectPlant` FMU as a [`Hand`] (Co-Simulation, no clocks, any step).
pub struct PlantFmuHand {
    fmu: Fmu3Cs,
    dims: HandDims,
    tau: Var,
    n_g: Var,
    contact_valid: Var,
    /// Every numeric output, by value reference (recorded each tick): all of
    /// them unless the sinks want fewer ([`Hand::select_diagnostics`]).
    outputs: Vec<Var>,
    /// `q`, `n_g`, `p_fc`, `contact_valid`: always among `outputs` when they are
    /// outputs (the sensors are taken from the outputs' values).
    sensors: [Var; 4],
    reader: OutputReader,
    /// Where the sensors are in the outputs' values (`None`: not all of them are
    /// outputs; then they are read on their own).
    sensor_offsets: Option<SensorOffsets>,
    /// `q`, `n_g`, `p_fc` in one `fmi3GetFloat64` (when `sensor_offsets` is `None`).
    sensor_group: F64Group,
    sensor_buf: Vec<f64>,
    /// The outputs' values as the last [`Hand::read_sensors`] read them, and
    /// whether they are still those of now (no call on the FMU since): then
    /// [`Hand::read_diagnostics`] records them without reading them again.
    outputs_now: Vec<f64>,
    outputs_fresh: bool,
    /// The published `contact_mu`, read after initialisation.
    mu: Option<f64>,
    /// The hand's `length_scale` and `mass_scale` as the plant FMU publishes them
    /// (calculated parameters, read after initialisation).
    scales: Option<(f64, f64)>,
    /// The `scenario` parameter (for the messages).
    scenario: String,
}

impl std::fmt::Debug for PlantFmuHand {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlantFmuHand")
            .field("dims", &self.dims)
            .finish()
    }
}

impl PlantFmuHand {
    /// Load the plant FMU and apply `cfg` (still in the Instantiated state).
    pub fn load(path: &Path, cfg: &PlantConfig) -> Result<Self> {
        let fmu = Fmu3Cs::load(path, "plant", &LoadOptions::default())?;
        Self::from_fmu(fmu, cfg)
    }

    pub fn from_fmu(mut fmu: Fmu3Cs, cfg: &PlantConfig) -> Result<Self> {
        let CouplingVars {
            tau,
            q,
            n_g,
            p_fc,
            contact_valid,
            dims,
        } = CouplingVars::of(&fmu)?;
        let outputs = fmu
            .variables()
            .iter()
            .filter(|v| v.causality == VarCausality::Output && v.ty.is_numeric())
            .map(|v| v.name.clone())
            .collect::<Vec<_>>()
            .iter()
            .map(|n| fmu.var(n))
            .collect::<Result<Vec<_>>>()?;
        // Recorded in value-reference order (the same columns as the Python master).
        let mut outputs = outputs;
        outputs.sort_by_key(|v| v.vr);
        if let Some(s) = &cfg.scenario {
            let v = fmu.var_typed("scenario", VarType::String)?;
            fmu.set_string(v, s)?;
        }
        if let Some(fe) = cfg.friction_enforced {
            let v = fmu.var_typed("friction_enforced", VarType::Boolean)?;
            fmu.set_bool(v, &[fe])?;
        }
        for (k, val) in &cfg.overrides {
            fmu.set_override(k, val, &["tau"])?;
        }
        let reader = OutputReader::new(&outputs);
        let sensors = [q, n_g, p_fc, contact_valid];
        let sensor_offsets = SensorOffsets::of(&reader, &sensors);
        let sensor_group = fmu.f64_group(&[q, n_g, p_fc])?;
        Ok(Self {
            fmu,
            dims,
            tau,
            n_g,
            contact_valid,
            outputs_now: Vec::with_capacity(reader.len()),
            outputs_fresh: false,
            sensor_offsets,
            sensor_buf: vec![0.0; sensor_group.len()],
            sensor_group,
            reader,
            outputs,
            sensors,
            mu: None,
            scales: None,
            // the FMU's default scenario is paper-sim (INTERFACE.md)
            scenario: cfg
                .scenario
                .clone()
                .unwrap_or_else(|| "paper-sim".to_owned()),
        })
    }

    /// The friction coefficient μ of the plant's contacts as the plant FMU publishes
    /// it (`contact_mu`, 4103: the `mu` override if one is set, else the scenario's).
    /// Read once after initialisation ([`Hand::start`]); `None` before.
    pub fn contact_mu(&self) -> Option<f64> {
        self.mu
    }

    /// A calculated parameter the plant FMU publishes (`length_scale`, `mass_scale`,
    /// `contact_mu`, `sample_period`, `gravity`; `fmu/INTERFACE.md`), read after
    /// initialisation. A plant FMU that does not publish it is an error: what needs
    /// the value (a check of the controller against the plant) cannot run.
    pub fn published(&mut self, name: &str) -> Result<f64> {
        self.outputs_fresh = false;
        if !self.fmu.has(name) {
            return Err(RunnerError::Protocol {
                fmu: self.fmu.label().to_owned(),
                what: format!(
                    "the plant FMU publishes no `{name}` (a calculated parameter): the \
                     check of controller vs plant that needs it cannot run; build the FMUs \
                     of this source tree (`cargo xtask fmu`)"
                ),
            });
        }
        let v = self.fmu.var_typed(name, VarType::Float64)?;
        let mut x = [0.0];
        self.fmu.get_f64(v, &mut x)?;
        Ok(x[0])
    }

    pub fn fmu_mut(&mut self) -> &mut Fmu3Cs {
        self.outputs_fresh = false;
        &mut self.fmu
    }

    /// Initialization Mode from `t0`, then the published scales and μ: the FMU is
    /// then in Event Mode if it was instantiated with `eventModeUsed`, else in Step
    /// Mode ([`Hand::start`]; the bus coupling, [`crate::bus`], stays in Event Mode).
    pub(crate) fn initialise(&mut self, t0: f64, t_end: f64) -> Result<()> {
        self.outputs_fresh = false;
        self.fmu.enter_initialization_mode(t0, Some(t_end))?;
        self.fmu.exit_initialization_mode()?;
        let [length, mass] = PUBLISHED_SCALES;
        self.scales = Some((self.published(length)?, self.published(mass)?));
        self.mu = Some(self.published("contact_mu")?);
        Ok(())
    }

    /// The sensors' gravity direction `n_g` (unit, palm frame P) now.
    pub(crate) fn gravity_direction(&mut self) -> Result<[f64; 3]> {
        self.outputs_fresh = false;
        let mut n_g = [0.0; 3];
        self.fmu.get_f64(self.n_g, &mut n_g)?;
        Ok(n_g)
    }
}

impl Hand for PlantFmuHand {
    fn dims(&self) -> HandDims {
        self.dims
    }

    fn hand_model_scales(&self) -> Option<(String, f64, f64)> {
        self.scales
            .map(|(l, m)| (format!("scenario {}", self.scenario), l, m))
    }

    fn start(&mut self, t0: f64, t_end: f64) -> Result<()> {
        self.outputs_fresh = false;
        self.initialise(t0, t_end)?;
        if self.fmu.event_mode_used() {
            // A plant with event mode: settle the initial event, then step.
            self.fmu.update_discrete_states_until_settled(100)?;
            self.fmu.enter_step_mode()?;
        }
        Ok(())
    }

    /// Reads every output (what [`Hand::read_diagnostics`] records next, the
    /// sensors among them) in the recorder's calls and takes the sensors from
    /// those values: the plant's outputs are read once per period, not twice.
    fn read_sensors(&mut self, out: &mut SensorSample) -> Result<()> {
        self.outputs_fresh = false;
        // The simulated tactile sensors deliver a sample every control period.
        out.contacts_fresh = true;
        let (m, n) = (self.dims.n_joints, self.dims.n_contacts);
        for (name, got, expected) in [
            ("q", out.q.len(), m),
            ("p_fc", out.p_fc.len(), 3 * n),
            ("contact_valid", out.contact_valid.len(), n),
        ] {
            if got != expected {
                return Err(RunnerError::SizeMismatch {
                    fmu: self.fmu.label().to_owned(),
                    name: name.to_owned(),
                    expected,
                    got,
                });
            }
        }
        let Some(o) = self.sensor_offsets else {
            let vals = &mut self.sensor_buf;
            self.fmu.get_f64_group(&self.sensor_group, vals)?;
            let g = &self.sensor_group;
            out.q.copy_from_slice(&vals[g.span(0)]);
            out.n_g.copy_from_slice(&vals[g.span(1)]);
            out.p_fc.copy_from_slice(&vals[g.span(2)]);
            return self
                .fmu
                .get_bool(self.contact_valid, &mut out.contact_valid);
        };
        self.outputs_now.clear();
        self.reader.read(&mut self.fmu, &mut self.outputs_now)?;
        let v = &self.outputs_now;
        out.q.copy_from_slice(&v[o.q..o.q + m]);
        out.n_g.copy_from_slice(&v[o.n_g..o.n_g + 3]);
        out.p_fc.copy_from_slice(&v[o.p_fc..o.p_fc + 3 * n]);
        // a Boolean output is recorded as 0 or 1 (`Fmu3Cs::get_as_f64`)
        for (b, x) in out
            .contact_valid
            .iter_mut()
            .zip(&v[o.contact_valid..o.contact_valid + n])
        {
            *b = *x != 0.0;
        }
        self.outputs_fresh = true;
        Ok(())
    }

    fn apply_torque(&mut self, tau: &[f64]) -> Result<()> {
        self.outputs_fresh = false;
        self.fmu.set_f64(self.tau, tau)
    }

    fn advance(&mut self, t: f64, h: f64) -> Result<()> {
        self.outputs_fresh = false;
        let s = self.fmu.do_step(t, h)?;
        if s.terminate_simulation || s.early_return {
            return Err(RunnerError::Protocol {
                fmu: self.fmu.label().to_owned(),
                what: format!(
                    "doStep at t = {t} asked to terminate ({}) or returned early ({}) at {}",
                    s.terminate_simulation, s.early_return, s.last_successful_time
                ),
            });
        }
        Ok(())
    }

    fn diagnostic_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for v in &self.outputs {
            column_names(&self.fmu, *v, "plant", &mut names);
        }
        names
    }

    fn diagnostic_kinds(&self) -> Vec<ColumnKind> {
        column_kinds(&self.outputs).collect()
    }

    /// Keeps the outputs with a wanted column (read whole) and the sensors (read
    /// with them each period), and reads only those from now on.
    fn select_diagnostics(&mut self, wanted: &[bool]) -> Result<Vec<String>> {
        self.outputs_fresh = false;
        let sensors = self.sensors;
        let kept = wanted_vars(&self.outputs, wanted, 0, |v| {
            sensors.iter().any(|s| s.vr == v.vr)
        });
        self.reader = OutputReader::new(&kept);
        self.sensor_offsets = SensorOffsets::of(&self.reader, &self.sensors);
        self.outputs_now = Vec::with_capacity(self.reader.len());
        self.outputs = kept;
        Ok(self.diagnostic_names())
    }

    fn read_diagnostics(&mut self, out: &mut Vec<f64>) -> Result<()> {
        if std::mem::take(&mut self.outputs_fresh) {
            // read by read_sensors, nothing called on the FMU since
            out.extend_from_slice(&self.outputs_now);
            return Ok(());
        }
        self.reader.read(&mut self.fmu, out)
    }

    fn stop(&mut self) -> Result<()> {
        self.outputs_fresh = false;
        self.fmu.terminate()
    }
}
