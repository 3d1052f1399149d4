//! The experiments job (`grasp-runner experiments`): Section IV-B of the paper in
//! simulation, through the two FMUs, on the real-size (scale 1) Allegro hand.
//!
//! - objects: the 51 g spherical thermos lid (`experiment-sphere`) and the 129 g flat
//!   glasses case (`experiment-box`), friction enforced (real slip);
//! - laws: conventional-centroid (11)+(12)+(13) and the proposed law (19)+(20)+(12);
//! - Table II's gains: K_p, K_i, K_d diagonals, μ̃ = 2.5 (α = 0), ε = 1.25, K_f = 80,
//!   with the integral stop of (12) at v_p = 0.005 m, v_o = 0.07 rad;
//! - tasks: r = x(0) + Δr with Δr = (r_x, 0, 0, 0, 0, r_ψ): rotation r_ψ = 0.1 rad,
//!   translation r_x = 0.01 m (the paper gives no r_x; see [`R_X_M`]).
//!
//! x(0) is the task state the controller FMU computes at its first tick: a probe run
//! of one tick with `hold_initial_pose = true` reads `task_state`, and the run itself
//! sets `reference` = x(0) + Δr with `hold_initial_pose = false` (the plant is
//! deterministic, so the probe's first tick is the run's).
//!
//! It prints a table (held or dropped, max β, time above μ, final errors against v_p
//! and v_o, object displacement), writes one CSV per run, `summary.txt`, and the
//! Fig. 9 style plots (proposed law, r_ψ = 0.1: position and orientation errors with
//! the bounds drawn) to `OUT_DIR/experiments`. A range of true μ is run for the
//! glasses case (the paper gives no μ for its objects).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use grasp_law::{LawKind, fmu_value};
use grasp_master::record::Recording;
use grasp_master::{Result, RunnerError};
use grasp_replay::{ReplayOptions, apply_controller_settings, write_job_page};

use crate::pair::{RunSpec, run_pair_partial};
use crate::slip::{ContactSlip, ControllerFriction, SlipReport};
use crate::svg::{COLORS, Figure, Panel, Series};

/// v_p of (12)'s integral stop (Table II experiments) [m].
pub const V_P_M: f64 = 0.005;
/// v_o of (12)'s integral stop [rad].
pub const V_O_RAD: f64 = 0.07;
/// Rotation task r_ψ [rad] (Fig. 9).
pub const R_PSI_RAD: f64 = 0.1;
/// Translation task r_x [m]: not given by the paper. 0.01 m is twice v_p (the task
/// starts outside the bound) and well inside the fingers' reach around the grasp.
pub const R_X_M: f64 = 0.01;
/// An object further than this from its start counts as dropped from then on [m].
pub const DROP_DISPLACEMENT_M: f64 = 0.05;
/// Whether the experiments run with the plant's support plane (the plant FMU's
/// Boolean parameter `support_plane`, Float64 `support_depth` [m] below the object's
/// lowest point at t = 0 along gravity, `support_mu`): a dropped object then lands on
/// it instead of falling without bound, so the fall height is at most about
/// [`SUPPORT_DEPTH_M`].
pub const SUPPORT_PLANE: bool = true;
/// The support plane's gap below the object at t = 0 [m] (the plant's default at
/// scale 1, 0.02 m × the hand's length scale, given explicitly).
pub const SUPPORT_DEPTH_M: f64 = 0.02;
/// The support plane's friction coefficient (the plant's default).
pub const SUPPORT_MU: f64 = 0.5;
/// The controller FMU's default `joint_limit_tolerance` [rad] (`fmu/INTERFACE.md`;
/// Table II's settings leave it): a joint beyond its range by more than this is
/// rejected with `solver_status` 21.
pub const JOINT_LIMIT_TOLERANCE_RAD: f64 = 0.05;
/// The r_x values of the translation sweep on the glasses case [m] (proposed law,
/// Table II unchanged): where the translation task stops working, and why.
pub const RX_SWEEP_M: [f64; 9] = [0.002, 0.004, 0.006, 0.008, 0.01, 0.012, 0.015, 0.02, 0.03];
/// The true μ of Assumption 9's first set (μ̂ = 2.5 of Table II ≤ μ).
pub const A9_TRUE_MU: f64 = 2.5;
/// The controller μ̂ of Assumption 9's second set, with the true μ = 1.0.
pub const A9_MU_HAT: f64 = 1.0;
/// The objects of Section IV-B (scenario names).
pub const OBJECTS: [&str; 2] = ["experiment-sphere", "experiment-box"];
/// The true μ range run on the glasses case (the scenarios use μ = 1.0, which the
/// job's rotate task already runs: the μ study adds the others).
pub const MU_RANGE: [f64; 3] = [0.6, 1.0, 1.5];

/// Table II as controller parameter settings (names of the controller FMU), with the
/// hand model at scale 1 (the real hand).
pub fn table_ii_overrides() -> Vec<(String, String)> {
    [
        ("Kp", "200,200,200,1.15,1.15,1.15"),
        ("Ki", "30,30,30,0.4,0.4,0.4"),
        ("Kd", "0.005,0.005,0.005,0.05,0.05,0.05"),
        ("Kf", "80"),
        ("mu_hat", "2.5"),
        ("rolling_angle", "0"),
        ("epsilon", "1.25"),
        ("error_bound_position", "0.005"),
        ("error_bound_orientation", "0.07"),
        ("length_scale", "1"),
        ("mass_scale", "1"),
    ]
    .iter()
    .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
    .collect()
}

/// A manipulation task.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Task {
    Rotate,
    Translate,
}

impl Task {
    pub fn name(self) -> &'static str {
        match self {
            Self::Rotate => "rotate",
            Self::Translate => "translate",
        }
    }
    pub fn parse(s: &str) -> Result<Self> {
        match s.trim() {
            "rotate" | "rotation" => Ok(Self::Rotate),
            "translate" | "translation" => Ok(Self::Translate),
            o => Err(RunnerError::Config(format!(
                "unknown task `{o}` (rotate or translate)"
            ))),
        }
    }
    /// Δr = (r_x, 0, 0, 0, 0, r_ψ).
    pub fn delta_r(self) -> [f64; 6] {
        self.delta_r_with(R_X_M)
    }
    /// Δr with a given translation r_x [m] (the r_x sweep).
    pub fn delta_r_with(self, r_x: f64) -> [f64; 6] {
        match self {
            Self::Rotate => [0.0, 0.0, 0.0, 0.0, 0.0, R_PSI_RAD],
            Self::Translate => [r_x, 0.0, 0.0, 0.0, 0.0, 0.0],
        }
    }
}

/// Options of the experiments job.
#[derive(Debug, Clone)]
pub struct ExperimentOptions {
    pub fmu_dir: PathBuf,
    pub out_dir: PathBuf,
    pub t_end: f64,
    pub objects: Vec<String>,
    pub laws: Vec<LawKind>,
    pub tasks: Vec<Task>,
    /// True μ values run on the glasses case with both laws, rotation task (empty:
    /// none).
    pub mu_range: Vec<f64>,
    /// The r_x values of the translation sweep (glasses case, proposed law; empty:
    /// none) [m].
    pub rx_sweep: Vec<f64>,
    /// Run Assumption 9's sets (μ̂ ≤ μ) beside Table II's setting.
    pub assumption9: bool,
    /// Run with the plant's support plane ([`SUPPORT_PLANE`]).
    pub support_plane: bool,
}

impl ExperimentOptions {
    pub fn new(fmu_dir: PathBuf, out_dir: PathBuf) -> Self {
        Self {
            fmu_dir,
            out_dir,
            t_end: 10.0,
            objects: OBJECTS.iter().map(|s| (*s).to_owned()).collect(),
            laws: vec![LawKind::ConventionalCentroid, LawKind::Proposed],
            tasks: vec![Task::Rotate, Task::Translate],
            mu_range: MU_RANGE.to_vec(),
            rx_sweep: RX_SWEEP_M.to_vec(),
            assumption9: true,
            support_plane: SUPPORT_PLANE,
        }
    }
}

/// The figures of one experiment run.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentSummary {
    pub held: bool,
    /// Why it counts as dropped (or the run failure).
    pub why: String,
    /// max β over the contacts and the run (+∞: a contact in tension).
    pub max_beta: f64,
    /// Longest time above μ of any contact [s] (with [`crate::slip::SLIP_TOLERANCE`];
    /// tension not counted, see `tension_time`).
    pub time_above_mu: f64,
    /// Longest time in tension of any contact [s].
    pub tension_time: f64,
    /// Longest time slipping of any contact [s].
    pub time_slipping: f64,
    /// ‖(e_1, e_2, e_3)‖_∞ [m] and ‖(e_4, e_5, e_6)‖_∞ [rad] at the last tick.
    pub final_e_p_inf: f64,
    pub final_e_o_inf: f64,
    /// e_ψ at the last tick [rad].
    pub final_e_psi: f64,
    /// e_x at the last tick [m] (the translation task's own component).
    pub final_e_x: f64,
    /// ‖p_o(t_end) − p_o(0)‖ [m].
    pub displacement_m: f64,
    /// The first time the object counts as dropped: displaced more than
    /// [`DROP_DISPLACEMENT_M`] from its start, or no contact valid.
    pub dropped_at: Option<f64>,
    /// The height fallen at the end: (p_o(t_end) − p_o(0)) · n_g(0) [m] (n_g the
    /// plant's unit gravity direction; negative: lifted).
    pub fall_m: f64,
    /// Ticks whose `solver_status` was not a law output (not 0–2).
    pub rejected_ticks: usize,
    pub ticks: usize,
    /// The first rejected tick: (t, solver_status).
    pub first_rejection: Option<(f64, i64)>,
    /// At that tick, when its status is 21 (a joint out of range): the joints beyond
    /// their limits by more than the tolerance, as (index, name, q, lower, upper).
    pub out_of_range: Vec<(usize, String, f64, f64, f64)>,
    /// The slip metric, stability and Theorem 2 ([`crate::slip`]).
    pub slip: SlipReport,
    /// [`SlipReport::stable`] with the run's completion.
    pub stable: bool,
}

fn inf_norm(xs: impl Iterator<Item = f64>) -> f64 {
    xs.fold(
        0.0f64,
        |a, x| if x.is_nan() { f64::NAN } else { a.max(x.abs()) },
    )
}

/// A hand's joint limits [rad] (lower, upper) in q order and the joints' names.
pub type JointLimits = (Vec<(f64, f64)>, Vec<String>);

/// The joint limits of a scenario's hand (as the controller checks them) with the
/// joints' names.
pub fn joint_limits(object: &str) -> Result<JointLimits> {
    let cfg = grasp_replay::scenario::load_scenario(object)?.hand_config();
    let m = hand_model::HandModel::allegro(&cfg)
        .map_err(|e| RunnerError::Config(format!("hand model of {object}: {e}")))?;
    Ok((m.joint_limits().to_vec(), m.joint_names().to_vec()))
}

impl ExperimentSummary {
    /// `friction`: the controller's friction settings; `limits`: the hand's joint
    /// limits and names (the reason of a status 21 rejection).
    pub fn from_recording(
        rec: &Recording,
        mu: f64,
        failure: Option<&str>,
        friction: Option<ControllerFriction>,
        limits: Option<&JointLimits>,
    ) -> Result<Self> {
        let missing = |c: &str| RunnerError::Config(format!("recording has no column {c}"));
        let time = rec.column("time").ok_or_else(|| missing("time"))?;
        let n = time.len();
        if n == 0 {
            return Err(RunnerError::Config("empty recording".into()));
        }
        let slip = SlipReport::from_recording(rec, mu, friction)?;
        let ts = slip.sample_period;
        let valid = rec.array("plant.contact_valid");
        let err = rec.array("controller.task_error");
        let pos = rec.array("plant.object_position");
        let n_g = rec.array("plant.n_g");
        let q = rec.array("plant.q");
        let status = rec
            .column("controller.solver_status")
            .ok_or_else(|| missing("controller.solver_status"))?;
        let max_beta = slip
            .contacts
            .iter()
            .map(|c| c.max_beta)
            .fold(0.0f64, |a, x| if x.is_nan() { a } else { a.max(x) });
        let longest = |f: fn(&ContactSlip) -> f64| slip.contacts.iter().map(f).fold(0.0, f64::max);
        let time_above_mu = longest(|c| c.time_above_mu);
        let tension_time = longest(|c| c.tension_time);
        let time_slipping = slip
            .contacts
            .iter()
            .map(|c| c.slipping_ticks as f64 * ts)
            .fold(0.0, f64::max);
        let last = |c: &Vec<f64>| c.last().copied().unwrap_or(f64::NAN);
        if err.len() < 6 || pos.len() != 3 {
            return Err(missing("controller.task_error / plant.object_position"));
        }
        let final_e_p_inf = inf_norm(err[0..3].iter().map(last));
        let final_e_o_inf = inf_norm(err[3..6].iter().map(last));
        let disp_at = |k: usize| {
            pos.iter()
                .map(|c| c[k] - c[0])
                .map(|d| d * d)
                .sum::<f64>()
                .sqrt()
        };
        let displacement_m = disp_at(n - 1);
        let dropped_at = (0..n)
            .find(|&k| {
                let d = disp_at(k);
                let none_valid = !valid.is_empty() && valid.iter().all(|v| v[k] == 0.0);
                d.is_nan() || d > DROP_DISPLACEMENT_M || none_valid
            })
            .map(|k| time[k]);
        let fall_m = if n_g.len() == 3 {
            (0..3)
                .map(|j| (pos[j][n - 1] - pos[j][0]) * n_g[j][0])
                .sum()
        } else {
            f64::NAN
        };
        let rejected = |s: f64| !(0.0..=2.0).contains(&s);
        let rejected_ticks = status.iter().filter(|s| rejected(**s)).count();
        let first_k = status.iter().position(|s| rejected(*s));
        let first_rejection = first_k.map(|k| (time[k], status[k] as i64));
        let mut out_of_range = Vec::new();
        if let (Some(k), Some((lim, names))) = (first_k, limits)
            && status[k] == 21.0
        {
            for (j, (qj, &(lo, hi))) in q.iter().zip(lim).enumerate() {
                let v = qj[k];
                if v < lo - JOINT_LIMIT_TOLERANCE_RAD || v > hi + JOINT_LIMIT_TOLERANCE_RAD {
                    let name = names.get(j).cloned().unwrap_or_default();
                    out_of_range.push((j, name, v, lo, hi));
                }
            }
        }
        let lost: Vec<usize> = valid
            .iter()
            .enumerate()
            .filter(|(_, v)| last(v) == 0.0)
            .map(|(i, _)| i + 1)
            .collect();
        let mut why = Vec::new();
        if let Some(f) = failure {
            why.push(format!("run failed: {f}"));
        }
        if !lost.is_empty() {
            why.push(format!("contact(s) {lost:?} lost at the end"));
        }
        if let Some(t) = dropped_at {
            why.push(format!(
                "dropped at t = {t:.3} s (moved > {DROP_DISPLACEMENT_M} m or no contact valid), fell {fall_m:.3} m along gravity by the end"
            ));
        }
        let stable = slip.stable(failure.is_none());
        Ok(Self {
            held: why.is_empty(),
            why: why.join("; "),
            max_beta,
            time_above_mu,
            tension_time,
            time_slipping,
            final_e_p_inf,
            final_e_o_inf,
            final_e_psi: last(&err[5]),
            final_e_x: last(&err[0]),
            displacement_m,
            dropped_at,
            fall_m,
            rejected_ticks,
            ticks: n,
            first_rejection,
            out_of_range,
            slip,
            stable,
        })
    }

    /// Whether the task was done: held, and the final position and orientation
    /// errors within v_p and v_o.
    pub fn task_done(&self) -> bool {
        self.held && self.final_e_p_inf <= V_P_M && self.final_e_o_inf <= V_O_RAD
    }

    /// Why the controller stopped producing the law's output, if it did: the first
    /// rejected tick's code and, for code 21, the joints out of range.
    pub fn rejection_reason(&self) -> Option<String> {
        let (t, code) = self.first_rejection?;
        let mut s = format!(
            "first rejected tick t = {t:.3} s, solver_status {code} ({})",
            status_meaning(code)
        );
        for (j, name, q, lo, hi) in &self.out_of_range {
            let _ = write!(
                s,
                "; joint {j} ({name}) q = {q:.3} rad outside [{lo:.3}, {hi:.3}] by {:.3} rad",
                if q > hi { q - hi } else { lo - q }
            );
        }
        Some(s)
    }
}

/// The meaning of a `solver_status` code (`fmu/INTERFACE.md`).
pub fn status_meaning(code: i64) -> &'static str {
    match code {
        -1 => "no control tick yet",
        0 => "solved",
        1 => "fallback QP, object wrench relaxed",
        2 => "fallback QP, margin reduced",
        10 => "QP unsolvable: torque box",
        11 => "QP unsolvable: solver stopped",
        12 => "QP unsolvable: constraint check failed",
        13 => "QP not run: size mismatch",
        20 => "input rejected: q not finite",
        21 => "input rejected: a joint angle outside its limits",
        22 => "input rejected: a contact not valid",
        23 => "input rejected: p_fc not finite",
        24 => "input rejected: a contact point not on the fingertip hemisphere",
        25 => "input rejected: fingertips collinear",
        26 => "input rejected: orientation singularity of (7)",
        27 => "input rejected: n_g zero or not finite",
        28 => "input rejected: reference not finite or out of range",
        29 => "input rejected: sizes, Jacobian or hand model",
        30 => "non-finite law output",
        _ => "unknown code",
    }
}

/// Which set of the job a run belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseSet {
    /// Table II's setting (μ̂ = 2.5 against the scenarios' μ = 1.0: Assumption 9
    /// violated).
    TableII,
    /// The μ range on the glasses case.
    MuRange,
    /// Assumption 9 (i): the true μ raised to Table II's μ̂ ([`A9_TRUE_MU`]).
    A9TrueMu,
    /// Assumption 9 (ii): μ̂ lowered to the true μ ([`A9_MU_HAT`], μ = 1.0).
    A9MuHat,
    /// The r_x sweep of the translation (glasses case, proposed law).
    RxSweep,
}

impl CaseSet {
    pub fn title(self) -> &'static str {
        match self {
            Self::TableII => {
                "Table II's setting (mu^ = 2.5 in the controller; the scenarios' true mu = 1.0: Assumption 9 mu^ <= mu VIOLATED)"
            }
            Self::MuRange => {
                "true mu range on the glasses case (rotate task, Table II's mu^ = 2.5)"
            }
            Self::A9TrueMu => {
                "Assumption 9 (i): mu^ = 2.5 (Table II) with the true mu raised to 2.5"
            }
            Self::A9MuHat => {
                "Assumption 9 (ii): mu^ = 1.0 in the controller with the true mu = 1.0"
            }
            Self::RxSweep => {
                "r_x sweep: glasses case, proposed law, translate task, Table II unchanged"
            }
        }
    }
}

/// One run of the job.
#[derive(Debug, Clone, PartialEq)]
pub struct JobCase {
    /// The object (scenario name).
    pub object: String,
    pub law: LawKind,
    pub task: Task,
    /// The plant's true μ override (`None`: the scenario's).
    pub mu: Option<f64>,
    /// The controller's `mu_hat` override on top of Table II.
    pub mu_hat: Option<f64>,
    /// The translation r_x [m] (`None`: [`R_X_M`]).
    pub r_x: Option<f64>,
    pub set: CaseSet,
}

impl JobCase {
    fn new(object: &str, law: LawKind, task: Task, set: CaseSet) -> Self {
        Self {
            object: object.to_owned(),
            law,
            task,
            mu: None,
            mu_hat: None,
            r_x: None,
            set,
        }
    }

    /// The controller settings of the case: Table II, then its μ̂.
    pub fn controller_overrides(&self) -> Vec<(String, String)> {
        let mut o = table_ii_overrides();
        if let Some(m) = self.mu_hat {
            o.push(("mu_hat".into(), m.to_string()));
        }
        o
    }

    /// A short label: "box proposed rotate mu=2.5".
    pub fn label(&self) -> String {
        let mut s = format!(
            "{} {} {}",
            short_object(&self.object),
            grasp_law::name(self.law),
            self.task.name()
        );
        if let Some(m) = self.mu_hat {
            let _ = write!(s, " mu_hat={m}");
        }
        if let Some(m) = self.mu {
            let _ = write!(s, " mu={m}");
        }
        if let Some(r) = self.r_x {
            let _ = write!(s, " r_x={r}");
        }
        s
    }
}

/// One finished experiment run.
#[derive(Debug)]
pub struct ExperimentRun {
    pub object: String,
    pub law: LawKind,
    pub task: Task,
    pub mu: f64,
    /// The plant's μ was overridden (a μ-range or Assumption 9 run).
    pub mu_study: bool,
    pub case: JobCase,
    /// The controller's friction settings (Table II, the case's μ̂).
    pub friction: ControllerFriction,
    pub summary: ExperimentSummary,
    pub recording: Recording,
    pub wall_seconds: f64,
}

/// The scenario's contact μ, read by the plant's own parser
/// (`grasp_replay::scenario::load_scenario`, the one the plant FMU uses).
pub fn scenario_mu(name: &str) -> Result<f64> {
    Ok(grasp_replay::scenario::load_scenario(name)?.contact.mu)
}

/// x(0): the controller's task state at its first tick for this set-up.
fn initial_task_state(spec: &RunSpec) -> Result<[f64; 6]> {
    let mut probe = spec.clone();
    probe
        .controller_overrides
        .push(("hold_initial_pose".into(), "true".into()));
    // the first tick only (the grid needs one step)
    probe.t_end = 0.003;
    let out = run_pair_partial(&probe)?;
    if let Some(e) = out.failure {
        return Err(e);
    }
    let x = out.recording.array("controller.task_state");
    let status = out
        .recording
        .column("controller.solver_status")
        .and_then(|c| c.first().copied());
    if x.len() != 6 || status.is_none_or(|s| !(0.0..=2.0).contains(&s)) {
        return Err(RunnerError::Config(format!(
            "experiment probe: the controller's first tick gave no law output (solver_status {status:?})"
        )));
    }
    let mut x0 = [0.0; 6];
    for (o, c) in x0.iter_mut().zip(&x) {
        *o = c.first().copied().unwrap_or(f64::NAN);
    }
    Ok(x0)
}

/// The plant settings of the support plane ([`SUPPORT_PLANE`]).
pub fn support_plane_overrides() -> Vec<(String, String)> {
    vec![
        ("support_plane".into(), "true".into()),
        ("support_depth".into(), SUPPORT_DEPTH_M.to_string()),
        ("support_mu".into(), SUPPORT_MU.to_string()),
    ]
}

/// One experiment: object (scenario), law, task, optional μ override.
pub fn run_experiment(
    opts: &ExperimentOptions,
    object: &str,
    law: LawKind,
    task: Task,
    mu_override: Option<f64>,
) -> Result<ExperimentRun> {
    let mut c = JobCase::new(object, law, task, CaseSet::TableII);
    c.mu = mu_override;
    run_case(opts, &c)
}

/// One run of the job.
pub fn run_case(opts: &ExperimentOptions, case: &JobCase) -> Result<ExperimentRun> {
    let object = case.object.as_str();
    let mut spec = RunSpec::new(&opts.fmu_dir);
    spec.law = Some(case.law);
    spec.scenario = Some(object.to_owned());
    spec.friction_enforced = Some(true);
    spec.t_end = opts.t_end;
    spec.controller_overrides = case.controller_overrides();
    if let Some(mu) = case.mu {
        spec.plant_overrides.push(("mu".into(), mu.to_string()));
    }
    if opts.support_plane {
        spec.plant_overrides.extend(support_plane_overrides());
    }
    let friction = ControllerFriction::from_settings(case.law, &spec.controller_overrides)?;
    let x0 = initial_task_state(&spec)?;
    let dr = case.task.delta_r_with(case.r_x.unwrap_or(R_X_M));
    let r: Vec<String> = x0
        .iter()
        .zip(dr)
        .map(|(x, d)| format!("{:e}", x + d))
        .collect();
    spec.controller_overrides
        .push(("hold_initial_pose".into(), "false".into()));
    spec.controller_overrides
        .push(("reference".into(), r.join(",")));
    let out = run_pair_partial(&spec)?;
    let mu = match case.mu {
        Some(m) => m,
        None => out.plant_mu.map_or_else(|| scenario_mu(object), Ok)?,
    };
    let failure = out.failure.as_ref().map(|e| {
        let t_last = out.recording.column("time").and_then(|c| c.last().copied());
        format!("stopped after t = {:.3} s: {e}", t_last.unwrap_or(f64::NAN))
    });
    if out.recording.n_rows() == 0 {
        return Err(out
            .failure
            .unwrap_or_else(|| RunnerError::Config("no tick recorded".into())));
    }
    let limits = joint_limits(object)?;
    let summary = ExperimentSummary::from_recording(
        &out.recording,
        mu,
        failure.as_deref(),
        Some(friction),
        Some(&limits),
    )?;
    Ok(ExperimentRun {
        object: object.to_owned(),
        law: case.law,
        task: case.task,
        mu,
        mu_study: case.mu.is_some(),
        case: case.clone(),
        friction,
        summary,
        recording: out.recording,
        wall_seconds: out.wall_seconds,
    })
}

fn short_object(o: &str) -> &str {
    o.strip_prefix("experiment-").unwrap_or(o)
}

/// CSV file name of one run.
pub fn run_csv_name(r: &ExperimentRun) -> String {
    let c = &r.case;
    format!(
        "{}-{}-{}{}{}{}.csv",
        short_object(&r.object),
        grasp_law::name(r.law),
        r.task.name(),
        c.mu_hat.map_or(String::new(), |m| format!("-muhat{m}")),
        if r.mu_study {
            format!("-mu{}", r.mu)
        } else {
            String::new()
        },
        c.r_x.map_or(String::new(), |x| format!("-rx{x}"))
    )
}

/// The runs of the job: every object × law × task with Table II, the μ study on the
/// glasses case (rotate task, without the scenario's own μ when the rotate task
/// already runs it), Assumption 9's two sets (every object × law × task) and the
/// r_x sweep.
pub fn job_cases(opts: &ExperimentOptions) -> Result<Vec<JobCase>> {
    let mut cases: Vec<JobCase> = Vec::new();
    let grid = |set: CaseSet, mu: Option<f64>, mu_hat: Option<f64>, cases: &mut Vec<JobCase>| {
        for o in &opts.objects {
            for &law in &opts.laws {
                for &task in &opts.tasks {
                    let mut c = JobCase::new(o, law, task, set);
                    c.mu = mu;
                    c.mu_hat = mu_hat;
                    cases.push(c);
                }
            }
        }
    };
    grid(CaseSet::TableII, None, None, &mut cases);
    if opts.objects.iter().any(|o| o == "experiment-box") {
        // the scenario's own μ is already run by the rotate task above: not twice
        let own_mu = scenario_mu("experiment-box")?;
        let base_rotates = opts.tasks.contains(&Task::Rotate);
        for &mu in &opts.mu_range {
            if base_rotates && mu == own_mu {
                continue;
            }
            for &law in &opts.laws {
                let mut c = JobCase::new("experiment-box", law, Task::Rotate, CaseSet::MuRange);
                c.mu = Some(mu);
                cases.push(c);
            }
        }
    }
    if opts.assumption9 {
        grid(CaseSet::A9TrueMu, Some(A9_TRUE_MU), None, &mut cases);
        grid(CaseSet::A9MuHat, Some(1.0), Some(A9_MU_HAT), &mut cases);
    }
    for &r_x in &opts.rx_sweep {
        let mut c = JobCase::new(
            "experiment-box",
            LawKind::Proposed,
            Task::Translate,
            CaseSet::RxSweep,
        );
        c.r_x = Some(r_x);
        cases.push(c);
    }
    Ok(cases)
}

/// Runs the job; returns the runs and the table text. Failed runs are listed in
/// the table and make the result an error after every run has been tried.
pub fn experiments_job(opts: &ExperimentOptions) -> Result<(Vec<ExperimentRun>, String)> {
    std::fs::create_dir_all(&opts.out_dir)?;
    let cases = job_cases(opts)?;
    let mut runs = Vec::new();
    let mut failures = Vec::new();
    let t0 = std::time::Instant::now();
    for case in cases {
        let label = case.label();
        match run_case(opts, &case) {
            Ok(r) => {
                eprintln!("ran {label}: {:.2} s wall", r.wall_seconds);
                let csv = run_csv_name(&r);
                r.recording.write_csv(&opts.out_dir.join(&csv))?;
                write_experiment_page(&opts.out_dir, &csv, &r)?;
                runs.push(r);
            }
            Err(e) => {
                eprintln!("{label}: FAILED: {e}");
                failures.push(format!("{label}: {e}"));
            }
        }
    }
    let mut table = format_table_with(&runs, &failures, opts.support_plane);
    let _ = writeln!(
        table,
        "\njob: {} run(s) in {:.1} s wall",
        runs.len(),
        t0.elapsed().as_secs_f64()
    );
    std::fs::write(opts.out_dir.join("summary.txt"), &table)?;
    write_figures(&runs, &opts.out_dir)?;
    if failures.is_empty() {
        Ok((runs, table))
    } else {
        print!("{table}");
        Err(RunnerError::Protocol {
            fmu: "experiments job".into(),
            what: format!("{} run(s) failed: {}", failures.len(), failures.join("; ")),
        })
    }
}

fn fmt_beta(b: f64) -> String {
    if b.is_infinite() {
        "tension".into()
    } else {
        format!("{b:.3}")
    }
}

/// The table of the job (without the support plane's note).
pub fn format_table(runs: &[ExperimentRun], failures: &[String]) -> String {
    format_table_with(runs, failures, false)
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

/// The fraction of r_x the object covered: (r_x − e_x(t_end)) / r_x.
pub fn covered(r: &ExperimentRun) -> f64 {
    let rx = r.case.r_x.unwrap_or(R_X_M);
    (rx - r.summary.final_e_x) / rx
}

/// The r_x sweep's verdict: the largest r_x that works (held, final errors within
/// v_p and v_o, as every smaller one), the first that fails and why.
pub fn rx_sweep_verdict(runs: &[ExperimentRun]) -> Option<String> {
    let mut sweep: Vec<&ExperimentRun> = runs
        .iter()
        .filter(|r| r.case.set == CaseSet::RxSweep)
        .collect();
    if sweep.is_empty() {
        return None;
    }
    sweep.sort_by(|a, b| {
        a.case
            .r_x
            .partial_cmp(&b.case.r_x)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let first_fail = sweep.iter().position(|r| !r.summary.task_done());
    let mut s = String::new();
    match first_fail {
        None => {
            let _ = write!(
                s,
                "every r_x of the sweep translates (largest {} m)",
                sweep[sweep.len() - 1].case.r_x.unwrap_or(f64::NAN)
            );
        }
        Some(k) => {
            let f = sweep[k];
            if k > 0 {
                let ok = sweep[k - 1];
                let rx = ok.case.r_x.unwrap_or(f64::NAN);
                let _ = write!(s, "largest r_x that translates: {rx} m");
                if rx <= V_P_M {
                    let _ = write!(
                        s,
                        " (r_x <= v_p = {V_P_M} m: within v_p from t = 0 already; it covered {:.0} % of r_x)",
                        100.0 * covered(ok)
                    );
                }
                s.push_str("; ");
            } else {
                s.push_str("no r_x of the sweep translates; ");
            }
            let _ = write!(
                s,
                "first that fails: {} m ({})",
                f.case.r_x.unwrap_or(f64::NAN),
                if f.summary.held {
                    "held, final error outside v_p / v_o".to_owned()
                } else {
                    f.summary.why.clone()
                }
            );
            if let Some(w) = f.summary.rejection_reason() {
                let _ = write!(s, "; {w}");
            }
            let later_ok: Vec<String> = sweep[k + 1..]
                .iter()
                .filter(|r| r.summary.task_done())
                .map(|r| r.case.r_x.unwrap_or(f64::NAN).to_string())
                .collect();
            if !later_ok.is_empty() {
                let _ = write!(
                    s,
                    "; larger r_x that translate again: {}",
                    later_ok.join(", ")
                );
            }
        }
    }
    Some(s)
}

/// The table of the job, per set of runs.
pub fn format_table_with(
    runs: &[ExperimentRun],
    failures: &[String],
    support_plane: bool,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Section IV-B experiments, real-size Allegro (scale 1), friction enforced (real slip).\n\
         Table II: Kp diag(200,200,200,1.15,1.15,1.15), Ki diag(30,30,30,0.4,0.4,0.4), \
         Kd diag(0.005,0.005,0.005,0.05,0.05,0.05), mu~ = 2.5, eps = 1.25, Kf = 80; \
         integral stop v_p = {V_P_M} m, v_o = {V_O_RAD} rad.\n\
         Tasks: rotate r_psi = {R_PSI_RAD} rad, translate r_x = {R_X_M} m (chosen). \
         Dropped = from the first time the object moved > {DROP_DISPLACEMENT_M} m or no contact \
         was valid (dropped [s]); fall = height fallen along gravity at the end.\n\
         above mu: beta > mu (1 + {}), tension (beta = inf) apart; slip = plant.slipping (real slip; \
         the compliant contacts cap beta at mu, so above-mu counts stay 0); A9 = Assumption 9, mu^ <= mu; \
         stable: see grasp_jobs::slip; eps0: Theorem 2's (23)-(24); T2cx: eps >= eps0 and slipped.\n\
         Support plane: {}.",
        crate::slip::SLIP_TOLERANCE,
        if support_plane {
            format!(
                "on (plant support_plane = true, support_depth = {SUPPORT_DEPTH_M} m below the object, support_mu = {SUPPORT_MU})"
            )
        } else {
            "off (a dropped object falls without bound)".to_owned()
        }
    );
    for set in [
        CaseSet::TableII,
        CaseSet::MuRange,
        CaseSet::A9TrueMu,
        CaseSet::A9MuHat,
        CaseSet::RxSweep,
    ] {
        let these: Vec<&ExperimentRun> = runs.iter().filter(|r| r.case.set == set).collect();
        if these.is_empty() {
            continue;
        }
        let _ = writeln!(s, "\n{}", set.title());
        let _ = writeln!(
            s,
            "{:<7} {:<22} {:<10} {:>5} {:>4} {:>4} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>10} {:>5} {:>10} {:>5} {:>8} {:>9} {:>6} {:>8} {:>4} {:>9} {:>6}",
            "object",
            "law",
            "task",
            "r_x",
            "mu^",
            "mu",
            "A9",
            "result",
            "maxbeta",
            "t>mu[s]",
            "tens[s]",
            "slip[s]",
            "|e_p|inf",
            "<=v_p",
            "|e_o|inf",
            "<=v_o",
            "dropped",
            "fall [m]",
            "stable",
            "eps0",
            "T2cx",
            "rejected",
            "wall"
        );
        for r in these {
            let m = &r.summary;
            let t2 = &m.slip.theorem2;
            let a9 = t2.assumption9.unwrap_or(false);
            let _ = writeln!(
                s,
                "{:<7} {:<22} {:<10} {:>5} {:>4} {:>4} {:>7} {:>8} {:>8} {:>8.3} {:>8.3} {:>8.3} {:>10.3e} {:>5} {:>10.3e} {:>5} {:>8} {:>9.3e} {:>6} {:>8} {:>4} {:>9} {:>6.2}",
                short_object(&r.object),
                grasp_law::name(r.law),
                r.task.name(),
                if r.task == Task::Translate {
                    r.case.r_x.unwrap_or(R_X_M).to_string()
                } else {
                    "-".to_owned()
                },
                r.friction.mu_hat,
                r.mu,
                if a9 { "yes" } else { "NO (!)" },
                if m.held { "held" } else { "DROPPED" },
                fmt_beta(m.max_beta),
                m.time_above_mu,
                m.tension_time,
                m.time_slipping,
                m.final_e_p_inf,
                yes_no(m.final_e_p_inf <= V_P_M),
                m.final_e_o_inf,
                yes_no(m.final_e_o_inf <= V_O_RAD),
                m.dropped_at.map_or("-".to_owned(), |t| format!("{t:.3}")),
                m.fall_m,
                yes_no(m.stable),
                t2.eps0.map_or("NaN".to_owned(), |e| format!("{e:.3}")),
                match m.slip.theorem2_counterexample() {
                    None => "-",
                    Some(true) => "YES",
                    Some(false) => "no",
                },
                format!("{}/{}", m.rejected_ticks, m.ticks),
                r.wall_seconds
            );
            if !m.held {
                let _ = writeln!(s, "{:<7}   dropped: {}", "", m.why);
            }
            if let Some(w) = m.rejection_reason() {
                let _ = writeln!(s, "{:<7}   {w}", "");
            }
            if r.case.set == CaseSet::RxSweep {
                let _ = writeln!(
                    s,
                    "{:<7}   translates (held, |e_p|inf <= v_p): {}; covered {:.0} % of r_x (e_x = {:.3e} m at the end)",
                    "",
                    yes_no(m.task_done()),
                    100.0 * covered(r),
                    m.final_e_x
                );
            }
            if m.held && !m.stable {
                let _ = writeln!(s, "{:<7}   not stable: {}", "", m.slip.unbounded_why);
            }
            if m.slip.theorem2_counterexample() == Some(true) {
                let _ = writeln!(s, "{:<7}   Theorem 2: {}", "", m.slip.theorem2_verdict());
            }
        }
        if set == CaseSet::RxSweep
            && let Some(v) = rx_sweep_verdict(runs)
        {
            let _ = writeln!(s, "r_x range: {v}");
        }
    }
    for f in failures {
        let _ = writeln!(s, "FAILED: {f}");
    }
    s
}

/// Fig. 9 style: the proposed law, r_ψ = 0.1, per object: position errors with ±v_p
/// and orientation errors with ±v_o drawn.
pub fn write_figures(runs: &[ExperimentRun], out: &Path) -> Result<()> {
    for r in runs.iter().filter(|r| {
        r.law == LawKind::Proposed && r.task == Task::Rotate && r.case.set == CaseSet::TableII
    }) {
        let t = r.recording.column("time").unwrap_or_default();
        let e = r.recording.array("controller.task_error");
        if e.len() < 6 || t.is_empty() {
            continue;
        }
        let (t0, t1) = (t[0], t[t.len() - 1]);
        let mut f = Figure::new(format!(
            "Fig. 9 style: proposed law, {} (mu = {}), r_\u{3c8} = {R_PSI_RAD} rad{}",
            short_object(&r.object),
            r.mu,
            if r.summary.held { "" } else { " (DROPPED)" }
        ));
        let pos = ["e_x", "e_y", "e_z"];
        let ori = ["e_\u{3c6}", "e_\u{3b8}", "e_\u{3c8}"];
        let mut sp: Vec<Series> = (0..3)
            .map(|i| Series::new(pos[i], t.clone(), e[i].clone(), COLORS[i]))
            .collect();
        sp.push(Series::hline(
            format!("\u{b1}v_p = {V_P_M} m"),
            V_P_M,
            t0,
            t1,
            "black",
        ));
        sp.push(Series::hline("", -V_P_M, t0, t1, "black"));
        f.panels.push(Panel {
            title: "(a) position error".into(),
            x_label: "time [s]".into(),
            y_label: "e_p [m]".into(),
            series: sp,
            y_range: None,
        });
        let mut so: Vec<Series> = (0..3)
            .map(|i| Series::new(ori[i], t.clone(), e[3 + i].clone(), COLORS[i]))
            .collect();
        so.push(Series::hline(
            format!("\u{b1}v_o = {V_O_RAD} rad"),
            V_O_RAD,
            t0,
            t1,
            "black",
        ));
        so.push(Series::hline("", -V_O_RAD, t0, t1, "black"));
        f.panels.push(Panel {
            title: "(b) orientation error".into(),
            x_label: "time [s]".into(),
            y_label: "e_o [rad]".into(),
            series: so,
            y_range: None,
        });
        f.write(&out.join(format!("fig9_errors_{}.svg", short_object(&r.object))))?;
    }
    Ok(())
}

/// Codes of `solver_status` (INTERFACE.md) as a histogram "code: ticks", ascending.
pub fn status_histogram(rec: &Recording) -> Vec<(i64, usize)> {
    let mut h: std::collections::BTreeMap<i64, usize> = std::collections::BTreeMap::new();
    if let Some(c) = rec.column("controller.solver_status") {
        for s in c {
            *h.entry(s as i64).or_default() += 1;
        }
    }
    h.into_iter().collect()
}

/// A run in which the controller did not produce the law's output (status 0–2) at
/// most ticks is not a good run: an error carrying the status histogram.
pub fn check_rejections(rec: &Recording) -> Result<()> {
    check_histogram(&status_histogram(rec))
}

/// [`check_rejections`] on a histogram already counted (status code, ticks).
pub fn check_histogram(h: &[(i64, usize)]) -> Result<()> {
    let total: usize = h.iter().map(|(_, n)| n).sum();
    let bad: usize = h
        .iter()
        .filter(|(c, _)| !(0..=2).contains(c))
        .map(|(_, n)| n)
        .sum();
    if total > 0 && 2 * bad > total {
        let hist: Vec<String> = h
            .iter()
            .map(|(c, n)| format!("status {c}: {n} tick(s)"))
            .collect();
        return Err(RunnerError::Protocol {
            fmu: "controller".into(),
            what: format!(
                "rejected or failed {bad} of {total} ticks (solver_status not 0-2; codes in fmu/INTERFACE.md): {}",
                hist.join(", ")
            ),
        });
    }
    Ok(())
}

/// The experiments job's page of one run (Section IV-B at scale 1):
/// `<out_dir>/replay/<csv name>.html`, with the object, law, task, Table II's
/// ε and μ̂ and the true μ on the page.
pub fn write_experiment_page(
    out_dir: &Path,
    csv_name: &str,
    run: &ExperimentRun,
) -> Result<PathBuf> {
    let mut o = ReplayOptions {
        scenario: run.object.clone(),
        law: Some(run.law),
        mu: Some(run.mu),
        ..ReplayOptions::default()
    };
    apply_controller_settings(&mut o, &run.case.controller_overrides());
    if run.law != LawKind::Proposed {
        // (11)+(13) plan no forces; the gfo law is (20) with ε = 0.
        o.epsilon = None;
    }
    o.subtitle = vec![
        format!("law {} {}", fmu_value(run.law), grasp_law::name(run.law)),
        format!(
            "{} task, {} (Section IV-B, Table II gains, scale 1)",
            run.task.name(),
            run.object
        ),
        match (run.law, o.epsilon) {
            (LawKind::Proposed, Some(e)) => {
                format!("\u{3b5} = {e} N, \u{3bc}\u{302} = {}", o.mu_hat)
            }
            (LawKind::ConventionalGfo, _) => {
                format!("\u{3b5} = 0, \u{3bc}\u{302} = {}", o.mu_hat)
            }
            _ => "no planned forces (centroid law)".to_owned(),
        },
        format!(
            "true \u{3bc} = {}{}; friction enforced (compliant contacts, real slip)",
            run.mu,
            match run.case.set {
                CaseSet::MuRange => " (\u{3bc} range)",
                CaseSet::A9TrueMu | CaseSet::A9MuHat => " (Assumption 9 set)",
                CaseSet::RxSweep => " (r_x sweep)",
                CaseSet::TableII => "",
            }
        ),
    ];
    write_job_page(out_dir, csv_name, o, &run.recording)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn rec(statuses: &[f64]) -> Recording {
        let mut r = Recording::new(
            vec!["time".into(), "controller.solver_status".into()],
            statuses.len(),
        );
        for (k, s) in statuses.iter().enumerate() {
            r.push_row(&[k as f64 * 0.003, *s]).unwrap();
        }
        r
    }

    #[test]
    fn the_mu_study_does_not_run_the_scenarios_own_mu_twice() {
        let mut o = ExperimentOptions::new(PathBuf::from("."), PathBuf::from("."));
        o.assumption9 = false;
        o.rx_sweep.clear();
        let cases = job_cases(&o).unwrap();
        // 2 objects x 2 laws x 2 tasks, then mu 0.6 and 1.5 (not 1.0) x 2 laws
        assert_eq!(cases.len(), 8 + 4);
        let mus: Vec<f64> = cases.iter().filter_map(|c| c.mu).collect();
        assert_eq!(mus, vec![0.6, 0.6, 1.5, 1.5]);
        let mut seen = std::collections::HashSet::new();
        for c in &cases {
            assert!(seen.insert(c.label()), "a case twice");
        }
        // without the rotate task the scenario's mu is part of the study
        o.tasks = vec![Task::Translate];
        let mus: Vec<f64> = job_cases(&o).unwrap().iter().filter_map(|c| c.mu).collect();
        assert_eq!(mus, vec![0.6, 0.6, 1.0, 1.0, 1.5, 1.5]);
    }

    #[test]
    fn the_assumption9_sets_and_the_rx_sweep_are_run_with_distinct_names() {
        let o = ExperimentOptions::new(PathBuf::from("."), PathBuf::from("."));
        let cases = job_cases(&o).unwrap();
        let a9i: Vec<&JobCase> = cases
            .iter()
            .filter(|c| c.set == CaseSet::A9TrueMu)
            .collect();
        let a9ii: Vec<&JobCase> = cases.iter().filter(|c| c.set == CaseSet::A9MuHat).collect();
        assert_eq!((a9i.len(), a9ii.len()), (8, 8));
        assert!(a9i.iter().all(|c| c.mu == Some(2.5) && c.mu_hat.is_none()));
        assert!(
            a9ii.iter()
                .all(|c| c.mu == Some(1.0) && c.mu_hat == Some(1.0))
        );
        // the controller runs the case's mu_hat (the last setting wins)
        let f =
            ControllerFriction::from_settings(LawKind::Proposed, &a9ii[0].controller_overrides())
                .unwrap();
        assert_eq!((f.mu_hat, f.epsilon), (1.0, Some(1.25)));
        let f =
            ControllerFriction::from_settings(LawKind::Proposed, &a9i[0].controller_overrides())
                .unwrap();
        assert_eq!(f.mu_hat, 2.5);
        let rx: Vec<f64> = cases
            .iter()
            .filter(|c| c.set == CaseSet::RxSweep)
            .map(|c| c.r_x.unwrap())
            .collect();
        assert_eq!(rx, RX_SWEEP_M.to_vec());
        let mut seen = std::collections::HashSet::new();
        for c in &cases {
            assert!(seen.insert(c.label()), "a case twice: {}", c.label());
        }
    }

    #[test]
    fn mostly_rejected_ticks_are_an_error_with_the_status_histogram() {
        let bad = rec(&[0.0, 21.0, 21.0, 24.0, 0.0]);
        let e = check_rejections(&bad).unwrap_err().to_string();
        assert!(e.contains("3 of 5 ticks"), "{e}");
        assert!(
            e.contains("status 0: 2 tick(s)")
                && e.contains("status 21: 2 tick(s)")
                && e.contains("status 24: 1 tick(s)"),
            "{e}"
        );
        // half or fewer rejected, or fallbacks 1-2: a normal run
        check_rejections(&rec(&[0.0, 1.0, 2.0, 21.0])).unwrap();
        check_rejections(&rec(&[0.0, 21.0])).unwrap();
    }

    #[test]
    fn table_ii_and_the_tasks() {
        let o = table_ii_overrides();
        let get = |k: &str| o.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str());
        assert_eq!(get("Kp"), Some("200,200,200,1.15,1.15,1.15"));
        assert_eq!(get("epsilon"), Some("1.25"));
        assert_eq!(get("mu_hat"), Some("2.5"));
        assert_eq!(get("length_scale"), Some("1"));
        assert_eq!(Task::Rotate.delta_r(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.1]);
        assert_eq!(Task::Translate.delta_r()[0], R_X_M);
        assert_eq!(Task::Translate.delta_r_with(0.004)[0], 0.004);
        assert_eq!(Task::Rotate.delta_r_with(0.004)[0], 0.0);
    }
}
