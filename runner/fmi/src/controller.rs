//! [`ControllerFmu`]: the `BlindGraspController` FMU (clocked Co-Simulation) behind
//! the master's [`SampledController`] trait.

use std::path::Path;

use grasp_master::record::ColumnKind;
use grasp_master::{HandDims, Result, RunnerError, SampledController, SensorSample};

use crate::coupling::CouplingVars;
use crate::fmu3::{
    F64Group, Fmu3Cs, LoadOptions, OutputReader, Var, VarCausality, VarType, column_kinds,
    wanted_vars,
};
use crate::plant::column_names;

/// Settings of the controller FMU, applied before initialisation.
#[derive(Debug, Clone, Default)]
pub struct ControllerConfig {
    /// `law`: 0 conventional-centroid, 1 conventional-gfo, 2 proposed; `None` = default.
    pub law: Option<i64>,
    /// Further parameter overrides by name, as text (see [`Fmu3Cs::set_from_str`]).
    pub overrides: Vec<(String, String)>,
}

/// The `BlindGraspController` FMU (clocked Co-Simulation) as a [`SampledController`].
pub struct ControllerFmu {
    fmu: Fmu3Cs,
    dims: HandDims,
    joints_clock: Var,
    contacts_clock: Var,
    contact_valid: Var,
    tau: Var,
    /// `q`, `n_g`, `p_fc` in one `fmi3SetFloat64` (a tick with a tactile sample),
    /// and `q`, `n_g` (one without).
    inputs_all: F64Group,
    inputs_joints: F64Group,
    /// The values of `inputs_all`, concatenated.
    input_buf: Vec<f64>,
    sample_period: Var,
    /// The clocked `tau` of the last tick (recorded as `controller.tau[i]`).
    tau_last: Vec<f64>,
    /// Every output that is not clocked (readable in Step Mode), by value
    /// reference: those recorded, all of them unless the sinks want fewer
    /// ([`SampledController::select_record`]).
    outputs: Vec<Var>,
    reader: OutputReader,
    in_event_mode: bool,
    /// The `contact_valid` the FMU holds (set at an earlier tick, nothing else
    /// set it since): a tick with the same flags does not set them again (a
    /// variable keeps its value until it is set, FMI 3.0 2.2.6; the tick
    /// computes with the same inputs). `None`: unknown, set at the next tick.
    valid_held: Option<Vec<bool>>,
    /// `length_scale`, `mass_scale`, read in Initialization Mode.
    scales: Option<(f64, f64)>,
    /// `reference` = x(0) + Δr, latched at the first tick that computes x.
    relative: Option<RelativeReference>,
}

/// A reference relative to the first tick's task state (the HIL runner's
/// `--reference-delta`): on a real hand the object's pose x(0) is known only once the
/// controller has seen the grasp, so the experiments job's probe run (one co-simulation
/// tick) has no counterpart there.
#[derive(Debug, Clone)]
struct RelativeReference {
    delta: [f64; 6],
    reference: Var,
    task_state: Var,
    solver_status: Var,
    /// (x(0), x(0) + Δr) once latched.
    latched: Option<([f64; 6], [f64; 6])>,
}

impl RelativeReference {
    /// Inside the tick's Event Mode, inputs set and the clocks active: reads the
    /// pending tick's task state and, if the law accepted the inputs (`solver_status`
    /// not an input rejection 20..=30) and x is finite, sets `reference` = x + Δr. The
    /// FMU recomputes the pending tick from its committed state when an input changes
    /// within the Event Mode (INTERFACE.md, tick semantics), so the torque read after
    /// this is the law's answer to the new reference: the first tick never acts on
    /// the placeholder reference.
    fn latch(&mut self, f: &mut Fmu3Cs) -> Result<()> {
        if self.latched.is_some() {
            return Ok(());
        }
        let mut status = [0i32];
        f.get_i32(self.solver_status, &mut status)?;
        let mut x = [0.0; 6];
        f.get_f64(self.task_state, &mut x)?;
        if (20..=30).contains(&status[0]) || !x.iter().all(|v| v.is_finite()) {
            return Ok(());
        }
        let mut r = [0.0; 6];
        for ((o, xi), d) in r.iter_mut().zip(x).zip(self.delta) {
            *o = xi + d;
        }
        f.set_f64(self.reference, &r)?;
        self.latched = Some((x, r));
        Ok(())
    }
}

impl std::fmt::Debug for ControllerFmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ControllerFmu")
            .field("dims", &self.dims)
            .finish()
    }
}

impl ControllerFmu {
    pub fn load(path: &Path, cfg: &ControllerConfig) -> Result<Self> {
        let fmu = Fmu3Cs::load(
            path,
            "controller",
            &LoadOptions {
                logging_on: false,
                event_mode_used: Some(true),
            },
        )?;
        Self::from_fmu(fmu, cfg)
    }

    pub fn from_fmu(mut fmu: Fmu3Cs, cfg: &ControllerConfig) -> Result<Self> {
        let joints_clock = fmu.var_typed("joints_clock", VarType::Clock)?;
        let contacts_clock = fmu.var_typed("contacts_clock", VarType::Clock)?;
        let CouplingVars {
            tau,
            q,
            n_g,
            p_fc,
            contact_valid,
            dims,
        } = CouplingVars::of(&fmu)?;
        let sample_period = fmu.var_typed("sample_period", VarType::Float64)?;
        let names: Vec<String> = fmu
            .variables()
            .iter()
            .filter(|v| {
                v.causality == VarCausality::Output && v.clocks.is_empty() && v.ty.is_numeric()
            })
            .map(|v| v.name.clone())
            .collect();
        let outputs = names
            .iter()
            .map(|n| fmu.var(n))
            .collect::<Result<Vec<_>>>()?;
        // Recorded in value-reference order (the same columns as the Python master).
        let mut outputs = outputs;
        outputs.sort_by_key(|v| v.vr);
        if let Some(law) = cfg.law {
            let v = fmu.var_typed("law", VarType::Int64)?;
            fmu.set_i64(v, &[law])?;
        }
        for (k, val) in &cfg.overrides {
            fmu.set_override(k, val, &["q", "n_g", "p_fc", "contact_valid"])?;
        }
        let inputs_all = fmu.f64_group(&[q, n_g, p_fc])?;
        let inputs_joints = fmu.f64_group(&[q, n_g])?;
        Ok(Self {
            input_buf: vec![0.0; inputs_all.len()],
            inputs_all,
            inputs_joints,
            fmu,
            dims,
            joints_clock,
            contacts_clock,
            contact_valid,
            tau,
            sample_period,
            tau_last: vec![0.0; dims.n_joints],
            reader: OutputReader::new(&outputs),
            outputs,
            in_event_mode: false,
            valid_held: None,
            scales: None,
            relative: None,
        })
    }

    /// Track `reference` = x(0) + `delta` instead of a fixed reference: sets
    /// `hold_initial_pose = false` (call before [`SampledController::start`], instead
    /// of setting `reference` or `hold_initial_pose`), and at the first tick whose
    /// inputs the law accepts sets `reference` to that tick's `task_state` + `delta`,
    /// before the tick's torque is read. Until then (no valid contacts yet) the ticks
    /// are the FMU's input rejections with the safe output, as with
    /// `hold_initial_pose = true`.
    pub fn set_relative_reference(&mut self, delta: [f64; 6]) -> Result<()> {
        if let Some(i) = delta.iter().position(|d| !d.is_finite()) {
            return Err(RunnerError::Config(format!(
                "reference delta [{i}] = {} is not finite",
                delta[i]
            )));
        }
        let reference = self.fmu.var_typed("reference", VarType::Float64)?;
        let task_state = self.fmu.var_typed("task_state", VarType::Float64)?;
        let solver_status = self.fmu.var_typed("solver_status", VarType::Int32)?;
        if reference.size != 6 || task_state.size != 6 {
            return Err(RunnerError::Protocol {
                fmu: self.fmu.label().to_owned(),
                what: format!(
                    "reference ({}) and task_state ({}) must have 6 elements",
                    reference.size, task_state.size
                ),
            });
        }
        self.fmu.set_override("hold_initial_pose", "false", &[])?;
        self.relative = Some(RelativeReference {
            delta,
            reference,
            task_state,
            solver_status,
            latched: None,
        });
        Ok(())
    }

    pub fn fmu_mut(&mut self) -> &mut Fmu3Cs {
        self.valid_held = None;
        &mut self.fmu
    }

    /// The values recorded as `controller.tau[i]` (the bus coupling records
    /// `tau_hold` there: the clocked `tau` is not readable outside its clock).
    pub(crate) fn recorded_tau_mut(&mut self) -> &mut [f64] {
        &mut self.tau_last
    }

    /// The FMU's serialised state between two ticks (after a step, in Step Mode):
    /// what [`Self::restore_state`] continues from (`grasp_jobs::resume`).
    pub fn save_state(&mut self) -> Result<Vec<u8>> {
        self.fmu.serialize_state()
    }

    /// Restore a state saved by [`Self::save_state`] into this started instance:
    /// the FMU is then in Step Mode, the next tick enters Event Mode.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.valid_held = None;
        self.fmu.restore_state(bytes)?;
        self.in_event_mode = false;
        Ok(())
    }
}

impl SampledController for ControllerFmu {
    fn dims(&self) -> HandDims {
        self.dims
    }

    fn start(&mut self, t0: f64, t_end: f64) -> Result<f64> {
        self.valid_held = None;
        self.fmu.enter_initialization_mode(t0, Some(t_end))?;
        // The fmi crate has no fmi3GetIntervalDecimal: the interval of the `fixed`
        // periodic joints_clock is the parameter sample_period (INTERFACE.md).
        let mut ts = [0.0];
        self.fmu.get_f64(self.sample_period, &mut ts)?;
        if self.fmu.has("length_scale") && self.fmu.has("mass_scale") {
            let (ls, ms) = (
                self.fmu.var_typed("length_scale", VarType::Float64)?,
                self.fmu.var_typed("mass_scale", VarType::Float64)?,
            );
            let (mut l, mut m) = ([0.0], [0.0]);
            self.fmu.get_f64(ls, &mut l)?;
            self.fmu.get_f64(ms, &mut m)?;
            self.scales = Some((l[0], m[0]));
        }
        self.fmu.exit_initialization_mode()?;
        // eventModeUsed: the FMU is now in Event Mode at t0.
        self.in_event_mode = true;
        Ok(ts[0])
    }

    fn tick(&mut self, _k: u64, _t: f64, s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        let (joints, contacts) = (self.joints_clock, self.contacts_clock);
        let clocks_both = [joints, contacts];
        let clocks: &[Var] = if s.contacts_fresh {
            &clocks_both
        } else {
            &clocks_both[..1]
        };
        // the clocked inputs concatenated for one fmi3SetFloat64 (q, n_g[, p_fc])
        let g = if s.contacts_fresh {
            &self.inputs_all
        } else {
            &self.inputs_joints
        };
        let buf = &mut self.input_buf[..g.len()];
        let m = s.q.len();
        let got = m + 3 + if s.contacts_fresh { s.p_fc.len() } else { 0 };
        if got != buf.len() {
            return Err(RunnerError::SizeMismatch {
                fmu: self.fmu.label().to_owned(),
                name: "q, n_g, p_fc".into(),
                expected: buf.len(),
                got,
            });
        }
        buf[..m].copy_from_slice(&s.q);
        buf[m..m + 3].copy_from_slice(&s.n_g);
        if s.contacts_fresh {
            buf[m + 3..].copy_from_slice(&s.p_fc);
        }
        let (valid, tau_v) = (self.contact_valid, self.tau);
        let relative = &mut self.relative;
        // the flags are set only when they differ from those the FMU holds
        let set_valid =
            s.contacts_fresh && self.valid_held.as_deref() != Some(&s.contact_valid[..]);
        if set_valid {
            self.valid_held = None;
        }
        let flags = self.fmu.clock_tick(self.in_event_mode, clocks, |f| {
            f.set_f64_group(g, buf)?;
            if set_valid {
                f.set_bool(valid, &s.contact_valid)?;
            }
            if let Some(r) = relative.as_mut() {
                r.latch(f)?;
            }
            f.get_f64(tau_v, tau)
        })?;
        if set_valid {
            self.valid_held = Some(s.contact_valid.clone());
        }
        self.in_event_mode = false;
        self.tau_last.copy_from_slice(tau);
        if flags.terminate_simulation {
            return Err(RunnerError::Protocol {
                fmu: self.fmu.label().to_owned(),
                what: "fmi3UpdateDiscreteStates asked to terminate the simulation".into(),
            });
        }
        Ok(())
    }

    fn advance(&mut self, t: f64, h: f64) -> Result<()> {
        let s = self.fmu.do_step(t, h)?;
        if s.terminate_simulation || s.early_return {
            return Err(RunnerError::Protocol {
                fmu: self.fmu.label().to_owned(),
                what: format!("doStep at t = {t} asked to terminate or returned early"),
            });
        }
        Ok(())
    }

    fn record_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        column_names(&self.fmu, self.tau, "controller", &mut names);
        for v in &self.outputs {
            column_names(&self.fmu, *v, "controller", &mut names);
        }
        names
    }

    fn record_kinds(&self) -> Vec<ColumnKind> {
        let mut kinds = vec![ColumnKind::Real; self.tau.size];
        kinds.extend(column_kinds(&self.outputs));
        kinds
    }

    /// Keeps the outputs with a wanted column (read whole: an FMI get reads a
    /// variable's every element) and reads only those from now on; `tau` (the
    /// tick's value, no FMI call) is always recorded.
    fn select_record(&mut self, wanted: &[bool]) -> Result<Vec<String>> {
        let kept = wanted_vars(&self.outputs, wanted, self.tau.size, |_| false);
        self.reader = OutputReader::new(&kept);
        self.outputs = kept;
        Ok(self.record_names())
    }

    fn hand_model_scales(&self) -> Option<(f64, f64)> {
        self.scales
    }

    fn latched_reference(&self) -> Option<([f64; 6], [f64; 6])> {
        self.relative.as_ref().and_then(|r| r.latched)
    }

    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.extend_from_slice(&self.tau_last);
        self.reader.read(&mut self.fmu, out)
    }

    fn stop(&mut self) -> Result<()> {
        self.fmu.terminate()
    }
}
