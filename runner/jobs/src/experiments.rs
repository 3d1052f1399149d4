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
/// An object further than this from its start at the end counts as dropped [m].
pub const DROP_DISPLACEMENT_M: f64 = 0.05;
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
        match self {
            Self::Rotate => [0.0, 0.0, 0.0, 0.0, 0.0, R_PSI_RAD],
            Self::Translate => [R_X_M, 0.0, 0.0, 0.0, 0.0, 0.0],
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
    /// Longest time above μ of any contact [s] (β = ∞ counts as above).
    pub time_above_mu: f64,
    /// Longest time slipping of any contact [s].
    pub time_slipping: f64,
    /// ‖(e_1, e_2, e_3)‖_∞ [m] and ‖(e_4, e_5, e_6)‖_∞ [rad] at the last tick.
    pub final_e_p_inf: f64,
    pub final_e_o_inf: f64,
    /// e_ψ at the last tick [rad].
    pub final_e_psi: f64,
    /// ‖p_o(t_end) − p_o(0)‖ [m].
    pub displacement_m: f64,
    /// Ticks whose `solver_status` was not a law output (not 0–2).
    pub rejected_ticks: usize,
    pub ticks: usize,
}

fn inf_norm(xs: impl Iterator<Item = f64>) -> f64 {
    xs.fold(
        0.0f64,
        |a, x| if x.is_nan() { f64::NAN } else { a.max(x.abs()) },
    )
}

impl ExperimentSummary {
    pub fn from_recording(rec: &Recording, mu: f64, failure: Option<&str>) -> Result<Self> {
        let missing = |c: &str| RunnerError::Config(format!("recording has no column {c}"));
        let time = rec.column("time").ok_or_else(|| missing("time"))?;
        let n = time.len();
        if n == 0 {
            return Err(RunnerError::Config("empty recording".into()));
        }
        let ts = if n > 1 {
            (time[n - 1] - time[0]) / (n - 1) as f64
        } else {
            0.0
        };
        let beta = rec.array("plant.required_friction");
        let slip = rec.array("plant.slipping");
        let valid = rec.array("plant.contact_valid");
        let err = rec.array("controller.task_error");
        let pos = rec.array("plant.object_position");
        let status = rec
            .column("controller.solver_status")
            .ok_or_else(|| missing("controller.solver_status"))?;
        let max_beta = beta
            .iter()
            .flat_map(|b| b.iter().copied())
            .fold(0.0f64, |a, x| if x.is_nan() { a } else { a.max(x) });
        let time_above_mu = beta
            .iter()
            .map(|b| b.iter().filter(|x| **x > mu).count() as f64 * ts)
            .fold(0.0, f64::max);
        let time_slipping = slip
            .iter()
            .map(|s| s.iter().filter(|x| **x != 0.0).count() as f64 * ts)
            .fold(0.0, f64::max);
        let last = |c: &Vec<f64>| c.last().copied().unwrap_or(f64::NAN);
        if err.len() < 6 || pos.len() != 3 {
            return Err(missing("controller.task_error / plant.object_position"));
        }
        let final_e_p_inf = inf_norm(err[0..3].iter().map(last));
        let final_e_o_inf = inf_norm(err[3..6].iter().map(last));
        let displacement_m = pos
            .iter()
            .map(|c| last(c) - c.first().copied().unwrap_or(f64::NAN))
            .map(|d| d * d)
            .sum::<f64>()
            .sqrt();
        let rejected_ticks = status.iter().filter(|s| !(0.0..=2.0).contains(*s)).count();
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
        if displacement_m.is_nan() || displacement_m >= DROP_DISPLACEMENT_M {
            why.push(format!(
                "object moved {displacement_m:.3} m (>= {DROP_DISPLACEMENT_M} m)"
            ));
        }
        Ok(Self {
            held: why.is_empty(),
            why: why.join("; "),
            max_beta,
            time_above_mu,
            time_slipping,
            final_e_p_inf,
            final_e_o_inf,
            final_e_psi: last(&err[5]),
            displacement_m,
            rejected_ticks,
            ticks: n,
        })
    }
}

/// One finished experiment run.
#[derive(Debug)]
pub struct ExperimentRun {
    pub object: String,
    pub law: LawKind,
    pub task: Task,
    pub mu: f64,
    /// The plant's μ was overridden (a μ-range run).
    pub mu_study: bool,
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

/// One experiment: object (scenario), law, task, optional μ override.
pub fn run_experiment(
    opts: &ExperimentOptions,
    object: &str,
    law: LawKind,
    task: Task,
    mu_override: Option<f64>,
) -> Result<ExperimentRun> {
    let mut spec = RunSpec::new(&opts.fmu_dir);
    spec.law = Some(law);
    spec.scenario = Some(object.to_owned());
    spec.friction_enforced = Some(true);
    spec.t_end = opts.t_end;
    spec.controller_overrides = table_ii_overrides();
    if let Some(mu) = mu_override {
        spec.plant_overrides.push(("mu".into(), mu.to_string()));
    }
    let x0 = initial_task_state(&spec)?;
    let dr = task.delta_r();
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
    let mu = match mu_override {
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
    let summary = ExperimentSummary::from_recording(&out.recording, mu, failure.as_deref())?;
    Ok(ExperimentRun {
        object: object.to_owned(),
        law,
        task,
        mu,
        mu_study: mu_override.is_some(),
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
    format!(
        "{}-{}-{}{}.csv",
        short_object(&r.object),
        grasp_law::name(r.law),
        r.task.name(),
        if r.mu_study {
            format!("-mu{}", r.mu)
        } else {
            String::new()
        }
    )
}

/// One run of the job: (object scenario, law, task, μ override).
pub type JobCase = (String, LawKind, Task, Option<f64>);

/// The runs of the job: (object, law, task, μ override). Every object × law × task,
/// then the μ study on the glasses case (rotate task), without the scenario's own μ
/// when the rotate task already runs it.
pub fn job_cases(opts: &ExperimentOptions) -> Result<Vec<JobCase>> {
    let mut cases: Vec<JobCase> = Vec::new();
    for o in &opts.objects {
        for &law in &opts.laws {
            for &task in &opts.tasks {
                cases.push((o.clone(), law, task, None));
            }
        }
    }
    if opts.objects.iter().any(|o| o == "experiment-box") {
        // the scenario's own μ is already run by the rotate task above: not twice
        let own_mu = scenario_mu("experiment-box")?;
        let base_rotates = opts.tasks.contains(&Task::Rotate);
        for &mu in &opts.mu_range {
            if base_rotates && mu == own_mu {
                continue;
            }
            for &law in &opts.laws {
                cases.push(("experiment-box".into(), law, Task::Rotate, Some(mu)));
            }
        }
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
    for (o, law, task, mu) in cases {
        let label = format!(
            "{} {} {}{}",
            short_object(&o),
            grasp_law::name(law),
            task.name(),
            mu.map_or(String::new(), |m| format!(" mu={m}"))
        );
        match run_experiment(opts, &o, law, task, mu) {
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
    let table = format_table(&runs, &failures);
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

/// The table of the job.
pub fn format_table(runs: &[ExperimentRun], failures: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Section IV-B experiments, real-size Allegro (scale 1), friction enforced (real slip).\n\
         Table II: Kp diag(200,200,200,1.15,1.15,1.15), Ki diag(30,30,30,0.4,0.4,0.4), \
         Kd diag(0.005,0.005,0.005,0.05,0.05,0.05), mu~ = 2.5, eps = 1.25, Kf = 80; \
         integral stop v_p = {V_P_M} m, v_o = {V_O_RAD} rad.\n\
         Tasks: rotate r_psi = {R_PSI_RAD} rad, translate r_x = {R_X_M} m (chosen). \
         Dropped = a contact lost at the end or the object moved >= {DROP_DISPLACEMENT_M} m."
    );
    let _ = writeln!(
        s,
        "\n{:<8} {:<22} {:<10} {:>4} {:>8} {:>9} {:>9} {:>9} {:>11} {:>5} {:>11} {:>5} {:>10} {:>9} {:>7}",
        "object",
        "law",
        "task",
        "mu",
        "result",
        "max beta",
        "t>mu [s]",
        "slip [s]",
        "|e_p|inf[m]",
        "<=v_p",
        "|e_o|inf[r]",
        "<=v_o",
        "|dp_o| [m]",
        "rejected",
        "wall[s]"
    );
    for r in runs {
        let m = &r.summary;
        let _ = writeln!(
            s,
            "{:<8} {:<22} {:<10} {:>4} {:>8} {:>9} {:>9.3} {:>9.3} {:>11.3e} {:>5} {:>11.3e} {:>5} {:>10.3e} {:>9} {:>7.2}",
            short_object(&r.object),
            grasp_law::name(r.law),
            r.task.name(),
            r.mu,
            if m.held { "held" } else { "DROPPED" },
            fmt_beta(m.max_beta),
            m.time_above_mu,
            m.time_slipping,
            m.final_e_p_inf,
            if m.final_e_p_inf <= V_P_M {
                "yes"
            } else {
                "no"
            },
            m.final_e_o_inf,
            if m.final_e_o_inf <= V_O_RAD {
                "yes"
            } else {
                "no"
            },
            m.displacement_m,
            format!("{}/{}", m.rejected_ticks, m.ticks),
            r.wall_seconds
        );
        if !m.held {
            let _ = writeln!(s, "{:<8}   dropped: {}", "", m.why);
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
    for r in runs
        .iter()
        .filter(|r| r.law == LawKind::Proposed && r.task == Task::Rotate && !r.mu_study)
    {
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
    apply_controller_settings(&mut o, &table_ii_overrides());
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
                format!("\u{3b5} = {e} N, \u{3bc}\u{302} = {} (Table II)", o.mu_hat)
            }
            (LawKind::ConventionalGfo, _) => {
                format!("\u{3b5} = 0, \u{3bc}\u{302} = {} (Table II)", o.mu_hat)
            }
            _ => "no planned forces (centroid law)".to_owned(),
        },
        format!(
            "true \u{3bc} = {}{}; friction enforced (compliant contacts, real slip)",
            run.mu,
            if run.mu_study { " (\u{3bc} range)" } else { "" }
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
        let cases = job_cases(&o).unwrap();
        // 2 objects x 2 laws x 2 tasks, then mu 0.6 and 1.5 (not 1.0) x 2 laws
        assert_eq!(cases.len(), 8 + 4);
        let mus: Vec<f64> = cases.iter().filter_map(|c| c.3).collect();
        assert_eq!(mus, vec![0.6, 0.6, 1.5, 1.5]);
        let mut seen = std::collections::HashSet::new();
        for (obj, law, task, mu) in &cases {
            let key = format!("{obj} {law:?} {} {:?}", task.name(), mu.map(f64::to_bits));
            assert!(seen.insert(key), "a case twice");
        }
        // without the rotate task the scenario's mu is part of the study
        o.tasks = vec![Task::Translate];
        let mus: Vec<f64> = job_cases(&o).unwrap().iter().filter_map(|c| c.3).collect();
        assert_eq!(mus, vec![0.6, 0.6, 1.0, 1.0, 1.5, 1.5]);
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
    }
}
