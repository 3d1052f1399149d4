//! The per-run summary ([`Summary`]) and the paper job ([`paper_job`]): the paper scenario for the
//! three laws, with `friction_enforced` false and true, a table, CSVs and the
//! Fig. 6 / Fig. 7 style SVGs.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use grasp_law::{LawKind, fmu_value};
use grasp_master::record::{ColumnKind, Recording, RowSink};
use grasp_master::{Result, RunnerError};
use grasp_replay::{ReplayOptions, apply_controller_settings, write_job_page};

use crate::pair::{RunSpec, run_pair_partial};
use crate::slip::{
    ContactSlip, ControllerFriction, SlipBuilder, SlipReport, array_columns, csv_opt,
};
use crate::svg::{COLORS, Figure, Panel, Series};

/// The paper's μ (Table I), used for the β plots when neither `--mu` nor a plant
/// that ran (its published `contact_mu`) says otherwise.
pub const PAPER_MU: f64 = 0.9;

/// The paper job's page of one run: `<out_dir>/replay/<csv name>.html`, with the
/// run's law, ε, μ and contact model on the page.
pub fn write_paper_page(
    out_dir: &Path,
    csv_name: &str,
    spec: &RunSpec,
    mu: f64,
    rec: &Recording,
) -> Result<PathBuf> {
    let mut o = ReplayOptions {
        scenario: spec.scenario.clone().unwrap_or_else(|| "paper-sim".into()),
        law: spec.law,
        mu: Some(mu),
        ..ReplayOptions::default()
    };
    apply_controller_settings(&mut o, &spec.controller_overrides);
    let law = spec.law.unwrap_or(LawKind::Proposed);
    o.subtitle = vec![
        format!("law {} {}", fmu_value(law), grasp_law::name(law)),
        match (law, o.epsilon) {
            (LawKind::Proposed, Some(e)) => format!("\u{3b5} = {e} N (margin study)"),
            (LawKind::Proposed, None) => "\u{3b5} = 0.3 N (Table I)".to_owned(),
            _ => "\u{3b5} = 0".to_owned(),
        },
        match spec.friction_enforced {
            Some(true) => "friction enforced (compliant contacts, real slip)".to_owned(),
            _ => "bonded contacts (the paper's method)".to_owned(),
        },
    ];
    write_job_page(out_dir, csv_name, o, rec)
}

/// Per-contact friction figures of one run (the slip metric, [`crate::slip`]).
pub type ContactSummary = ContactSlip;

/// What the table shows for one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub mu: f64,
    pub contacts: Vec<ContactSummary>,
    /// ‖task_error[0..3]‖ at the last tick [m].
    pub final_position_error: f64,
    /// ‖task_error[3..6]‖ at the last tick [rad].
    pub final_orientation_error: f64,
    /// ‖object_position(t_end) − object_position(0)‖ [m].
    pub final_object_displacement: f64,
    /// Ticks with a nonzero `solver_status`.
    pub solver_nonzero_ticks: usize,
    /// The time from which a contact stayed lost to the end, if one did: the
    /// object was dropped (the task error is then the controller's last valid
    /// one, not the object's, so the table says "dropped" instead of a number).
    pub dropped_at: Option<f64>,
    /// The slip metric, stability (apart from the run's completion) and Theorem 2.
    pub slip: SlipReport,
}

impl Summary {
    /// Whether a contact was lost for good.
    pub fn dropped(&self) -> bool {
        self.dropped_at.is_some()
    }
}

fn norm(xs: impl Iterator<Item = f64>) -> f64 {
    xs.map(|x| x * x).sum::<f64>().sqrt()
}

/// Builds a [`Summary`] row by row (a [`RowSink`]): memory bounded by two seconds
/// of rows, so a run of any length can be summarised while it streams to disk.
#[derive(Debug, Clone)]
pub struct SummaryBuilder {
    mu: f64,
    slip: SlipBuilder,
    err: Vec<usize>,
    pos: Vec<usize>,
    status: Option<usize>,
    last_err: Vec<f64>,
    pos_first: Vec<f64>,
    pos_last: Vec<f64>,
    solver_nonzero_ticks: usize,
    /// (status code, ticks), in the order the codes first came (a handful of
    /// codes: found by a scan, the last one first).
    status_hist: Vec<(i64, usize)>,
}

impl SummaryBuilder {
    /// A summary against the true μ, with no controller settings (no Theorem 2
    /// figures).
    pub fn new(mu: f64) -> Self {
        Self::with_friction(mu, None)
    }

    /// A summary against the true μ with the controller's friction settings
    /// (Theorem 2's ε₀ and its check).
    pub fn with_friction(mu: f64, friction: Option<ControllerFriction>) -> Self {
        Self {
            mu,
            slip: SlipBuilder::new(mu, friction),
            err: Vec::new(),
            pos: Vec::new(),
            status: None,
            last_err: Vec::new(),
            pos_first: Vec::new(),
            pos_last: Vec::new(),
            solver_nonzero_ticks: 0,
            status_hist: Vec::new(),
        }
    }

    /// The controller's `solver_status` histogram of the rows seen so far
    /// (status code, ticks), in code order.
    pub fn status_histogram(&self) -> Vec<(i64, usize)> {
        let mut h = self.status_hist.clone();
        h.sort_unstable_by_key(|&(c, _)| c);
        h
    }

    /// Rows seen so far.
    pub fn rows(&self) -> usize {
        self.slip.rows()
    }

    /// The summary of the rows seen so far.
    pub fn summary(&self) -> Result<Summary> {
        let slip = self.slip.report()?;
        let (fp, fo) = if self.last_err.len() >= 6 {
            (
                norm(self.last_err[0..3].iter().copied()),
                norm(self.last_err[3..6].iter().copied()),
            )
        } else {
            (f64::NAN, f64::NAN)
        };
        let disp = if self.pos.len() == 3 {
            norm(
                self.pos_last
                    .iter()
                    .zip(&self.pos_first)
                    .map(|(a, b)| a - b),
            )
        } else {
            f64::NAN
        };
        let dropped_at = slip
            .contacts
            .iter()
            .filter_map(|c| c.lost_since)
            .fold(None, |a: Option<f64>, t| Some(a.map_or(t, |a| a.min(t))));
        Ok(Summary {
            mu: self.mu,
            contacts: slip.contacts.clone(),
            final_position_error: fp,
            final_orientation_error: fo,
            final_object_displacement: disp,
            solver_nonzero_ticks: self.solver_nonzero_ticks,
            dropped_at,
            slip,
        })
    }
}

impl RowSink for SummaryBuilder {
    /// The columns of the slip metric (every real column, and the integer
    /// columns it and the summary read: `controller.solver_status`, ...).
    fn wants(&self, name: &str, kind: ColumnKind) -> bool {
        self.slip.wants(name, kind)
    }

    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.slip.begin(columns)?;
        self.err = array_columns(columns, "controller.task_error");
        self.pos = array_columns(columns, "plant.object_position");
        self.status = columns.iter().position(|c| c == "controller.solver_status");
        self.last_err = vec![f64::NAN; self.err.len()];
        self.pos_first = vec![f64::NAN; self.pos.len()];
        self.pos_last = vec![f64::NAN; self.pos.len()];
        Ok(())
    }

    fn push(&mut self, row: &[f64]) -> Result<()> {
        let first = self.slip.rows() == 0;
        self.slip.push(row)?;
        if first {
            for (f, &j) in self.pos_first.iter_mut().zip(&self.pos) {
                *f = row[j];
            }
        }
        if let Some(si) = self.status {
            let code = row[si];
            if code.is_finite() {
                let code = code as i64;
                match self.status_hist.iter_mut().rev().find(|(c, _)| *c == code) {
                    Some((_, n)) => *n += 1,
                    None => self.status_hist.push((code, 1)),
                }
            }
        }
        for (e, &j) in self.last_err.iter_mut().zip(&self.err) {
            *e = row[j];
        }
        for (p, &j) in self.pos_last.iter_mut().zip(&self.pos) {
            *p = row[j];
        }
        if let Some(j) = self.status
            && row[j] != 0.0
        {
            self.solver_nonzero_ticks += 1;
        }
        Ok(())
    }
}

impl Summary {
    /// Compute from a recording with the runner's column names (the same
    /// figures as a [`SummaryBuilder`] fed while the run streams).
    pub fn from_recording(rec: &Recording, mu: f64) -> Result<Self> {
        Self::from_recording_with(rec, mu, None)
    }

    /// As [`Summary::from_recording`] with the controller's friction settings.
    pub fn from_recording_with(
        rec: &Recording,
        mu: f64,
        friction: Option<ControllerFriction>,
    ) -> Result<Self> {
        let mut b = SummaryBuilder::with_friction(mu, friction);
        b.begin(rec.columns())?;
        for i in 0..rec.n_rows() {
            b.push(rec.row(i))?;
        }
        b.summary()
    }
}

/// Options of the paper job.
#[derive(Debug, Clone)]
pub struct PaperOptions {
    pub fmu_dir: PathBuf,
    pub out_dir: PathBuf,
    pub t_end: f64,
    pub scenario: Option<String>,
    /// μ for the β plots and the table; `None` = the plant's `mu`, else 0.9.
    pub mu: Option<f64>,
    pub laws: Vec<LawKind>,
    /// Which `friction_enforced` settings to run.
    pub friction: Vec<bool>,
    pub controller_overrides: Vec<(String, String)>,
    pub plant_overrides: Vec<(String, String)>,
    /// Extra runs of the proposed law (when law 2 is run) with these friction margins
    /// ε (Theorem 2: the margin that covers what happens between samples).
    pub margin_study: Vec<f64>,
}

impl PaperOptions {
    pub fn new(fmu_dir: PathBuf, out_dir: PathBuf) -> Self {
        Self {
            fmu_dir,
            out_dir,
            t_end: 15.0,
            scenario: Some("paper-sim".into()),
            mu: None,
            laws: grasp_law::LAWS.to_vec(),
            friction: vec![false, true],
            controller_overrides: paper_controller_overrides(),
            plant_overrides: Vec::new(),
            margin_study: vec![1.5],
        }
    }
}

/// Controller settings of the paper job on top of the FMU's defaults (Table I, hand
/// at length and mass scale 10): the joint-range check is off, as the paper's model
/// has no joint limits (the plant has no joint stops; during the transient the middle
/// finger passes its Allegro range by up to 0.8 rad while rolling on the box).
pub fn paper_controller_overrides() -> Vec<(String, String)> {
    vec![("joint_limit_tolerance".to_owned(), "-1".to_owned())]
}

fn friction_tag(fe: bool) -> &'static str {
    if fe { "friction-enforced" } else { "no-slip" }
}

/// CSV file name of one paper-job run (`epsilon`: a margin-study run of law 2).
pub fn run_csv_name(law: LawKind, epsilon: Option<f64>, friction_enforced: bool) -> String {
    format!(
        "law{}-{}{}-{}.csv",
        fmu_value(law),
        grasp_law::name(law),
        epsilon.map_or(String::new(), |e| format!("-eps{e}")),
        friction_tag(friction_enforced)
    )
}

/// "2 proposed" or, for a margin-study run, "2 proposed eps=1.5".
pub fn run_label(law: LawKind, epsilon: Option<f64>) -> String {
    let (v, name) = (fmu_value(law), grasp_law::name(law));
    match epsilon {
        None => format!("{v} {name}"),
        Some(e) => format!("{v} {name} eps={e}"),
    }
}

/// One finished run of the paper job.
#[derive(Debug)]
pub struct PaperRun {
    pub law: LawKind,
    /// The ε of a margin-study run (`None`: the FMU's ε, Table I's 0.3 for law 2).
    pub epsilon: Option<f64>,
    pub friction_enforced: bool,
    /// Why the run stopped early (its recording ends there), if it did.
    pub failure: Option<String>,
    pub recording: Recording,
    pub summary: Summary,
    pub wall_seconds: f64,
}

/// Run the paper job: every (friction setting, law), CSVs, table, figures.
/// Returns the finished runs and the text of the table; a failing run is
/// reported in the table and as the error after all others have run.
pub fn paper_job(opts: &PaperOptions) -> Result<(Vec<PaperRun>, String)> {
    std::fs::create_dir_all(&opts.out_dir)?;
    let mut runs = Vec::new();
    let mut failures = Vec::new();
    let mut mu_used = opts.mu;
    let mut mu_source = if opts.mu.is_some() { "--mu" } else { "" };
    let mut cases: Vec<(LawKind, Option<f64>)> = opts.laws.iter().map(|&l| (l, None)).collect();
    if opts.laws.contains(&LawKind::Proposed) {
        cases.extend(
            opts.margin_study
                .iter()
                .map(|&e| (LawKind::Proposed, Some(e))),
        );
    }
    for &fe in &opts.friction {
        for &(law, eps) in &cases {
            let mut spec = RunSpec::new(&opts.fmu_dir);
            spec.law = Some(law);
            spec.scenario = opts.scenario.clone();
            spec.friction_enforced = Some(fe);
            spec.t_end = opts.t_end;
            spec.controller_overrides = opts.controller_overrides.clone();
            if let Some(e) = eps {
                spec.controller_overrides
                    .push(("epsilon".to_owned(), e.to_string()));
            }
            spec.plant_overrides = opts.plant_overrides.clone();
            let name = run_label(law, eps);
            match run_pair_partial(&spec) {
                Ok(out) if out.recording.n_rows() > 0 => {
                    if mu_used.is_none() {
                        mu_used = out.plant_mu;
                        mu_source = "the plant's contact_mu";
                    }
                    let mu = mu_used.unwrap_or(PAPER_MU);
                    out.recording
                        .write_csv(&opts.out_dir.join(run_csv_name(law, eps, fe)))?;
                    write_paper_page(
                        &opts.out_dir,
                        &run_csv_name(law, eps, fe),
                        &spec,
                        mu,
                        &out.recording,
                    )?;
                    let friction =
                        ControllerFriction::from_settings(law, &spec.controller_overrides)?;
                    let summary = Summary::from_recording_with(&out.recording, mu, Some(friction))?;
                    eprintln!(
                        "ran law {name}, friction_enforced = {fe}: {:.2} s wall",
                        out.wall_seconds
                    );
                    let failure = out.failure.as_ref().map(|e| {
                        let t_last = out.recording.column("time").and_then(|c| c.last().copied());
                        let msg =
                            format!("stopped after t = {:.3} s: {e}", t_last.unwrap_or(f64::NAN));
                        eprintln!("law {name}, friction_enforced = {fe}: FAILED: {msg}");
                        failures.push(format!("law {name}, friction_enforced = {fe}: {msg}"));
                        msg
                    });
                    runs.push(PaperRun {
                        law,
                        epsilon: eps,
                        friction_enforced: fe,
                        failure,
                        recording: out.recording,
                        summary,
                        wall_seconds: out.wall_seconds,
                    });
                }
                Ok(out) => {
                    let e = out
                        .failure
                        .map_or("no tick recorded".to_owned(), |e| e.to_string());
                    eprintln!("law {name}, friction_enforced = {fe}: FAILED: {e}");
                    failures.push(format!("law {name}, friction_enforced = {fe}: {e}"));
                }
                Err(e) => {
                    eprintln!("law {name}, friction_enforced = {fe}: FAILED: {e}");
                    failures.push(format!("law {name}, friction_enforced = {fe}: {e}"));
                }
            }
        }
    }
    let mu = mu_used.unwrap_or(PAPER_MU);
    if mu_source.is_empty() {
        mu_source = "the paper's Table I (no plant run said its contact_mu)";
    }
    let table = format_table(&runs, mu, mu_source, &failures);
    std::fs::write(opts.out_dir.join("summary.txt"), &table)?;
    write_summary_csv(&runs, &opts.out_dir.join("summary.csv"))?;
    for &fe in &opts.friction {
        write_figures(&runs, fe, mu, &opts.out_dir)?;
    }
    if failures.is_empty() {
        Ok((runs, table))
    } else {
        print!("{table}");
        Err(RunnerError::Protocol {
            fmu: "paper job".into(),
            what: format!("{} run(s) failed: {}", failures.len(), failures.join("; ")),
        })
    }
}

fn opt3(x: Option<f64>) -> String {
    x.map_or("-".to_owned(), |t| format!("{t:.3}"))
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "NO" }
}

/// The run's Theorem 2 line: ε beside ε₀, where ε₀ was, the smallest planned
/// margin, Assumption 9 and the verdict.
pub fn theorem2_line(slip: &SlipReport) -> String {
    let t = &slip.theorem2;
    let eps = t
        .friction
        .and_then(|f| f.epsilon)
        .map_or("- (no QP margin)".to_owned(), |e| format!("{e} N"));
    let a9 = match (t.assumption9, t.friction) {
        (Some(a), Some(f)) => format!(
            "A9 (mu_hat {} <= mu {}): {}",
            f.mu_hat,
            slip.mu,
            if a { "yes" } else { "NO, violated" }
        ),
        _ => "A9: -".to_owned(),
    };
    format!(
        "eps = {eps}, eps0 = {} N at t = {} s ({} pairs), min planned margin {} N, {a9}, Theorem 2 counterexample: {}",
        t.eps0.map_or("NaN".to_owned(), |e| format!("{e:.4}")),
        opt3(t.eps0_t),
        t.pairs,
        t.min_planned_margin
            .map_or("NaN".to_owned(), |e| format!("{e:.4}")),
        slip.theorem2_verdict()
    )
}

/// The table: per law and contact, max β against μ (with [`crate::slip::SLIP_TOLERANCE`]),
/// the graded times, tension apart, final errors; per run stability and Theorem 2's
/// ε₀ beside ε; beside each bonded run, the slip the friction-enforced model shows on
/// the same run.
pub fn format_table(runs: &[PaperRun], mu: f64, mu_source: &str, failures: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "mu = {mu} (from {mu_source})");
    let _ = writeln!(
        s,
        "above mu: beta finite and beta > mu (1 + {}); tension (valid contact, beta = inf) counted apart; \
         t>1% / t>5%: beta > 1.01 mu / 1.05 mu; raw: beta > mu, no tolerance; exc: max (beta - mu)",
        crate::slip::SLIP_TOLERANCE
    );
    for fe in [false, true] {
        let these: Vec<&PaperRun> = runs.iter().filter(|r| r.friction_enforced == fe).collect();
        if these.is_empty() {
            continue;
        }
        let _ = writeln!(
            s,
            "\nfriction_enforced = {fe} ({})",
            if fe {
                "Coulomb cap: slip is real"
            } else {
                "the paper's method: bonded contacts, no slip"
            }
        );
        let _ = writeln!(
            s,
            "{:<22} {:>1} {:>9} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>10} {:>10} {:>10} {:>6}",
            "law",
            "c",
            "max beta",
            "<=mu",
            "t>mu[s]",
            "t>1%",
            "t>5%",
            "raw",
            "tens[s]",
            "exc",
            "first>mu",
            "|e_p| [m]",
            "|e_o|[rad]",
            "|dp_o| [m]",
            "wall"
        );
        for r in these {
            for (i, c) in r.summary.contacts.iter().enumerate() {
                let (ep, eo, dp, wall) = if i == 0 {
                    let err = |x: f64| {
                        if r.summary.dropped() {
                            "dropped".to_owned()
                        } else {
                            format!("{x:.3e}")
                        }
                    };
                    (
                        err(r.summary.final_position_error),
                        err(r.summary.final_orientation_error),
                        format!("{:.3e}", r.summary.final_object_displacement),
                        format!("{:.2}", r.wall_seconds),
                    )
                } else {
                    Default::default()
                };
                let verdict = if c.lost_at_end {
                    "lost"
                } else if c.tension_ticks > 0 {
                    "tension"
                } else if c.above_ticks == 0 {
                    "yes"
                } else {
                    "NO"
                };
                let _ = writeln!(
                    s,
                    "{:<22} {:>1} {:>9.4} {:>7} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>8} {:>8} {:>10} {:>10} {:>10} {:>6}",
                    if i == 0 {
                        run_label(r.law, r.epsilon)
                    } else {
                        String::new()
                    },
                    i + 1,
                    c.max_beta,
                    verdict,
                    c.time_above_mu,
                    c.time_above_graded[1],
                    c.time_above_graded[2],
                    c.time_above_mu_raw,
                    c.tension_time,
                    c.max_excess
                        .map_or("NaN".to_owned(), |x| format!("{x:+.4}")),
                    opt3(c.first_above_mu),
                    ep,
                    eo,
                    dp,
                    wall
                );
            }
            for (i, c) in r.summary.contacts.iter().enumerate() {
                if let Some(t) = c.first_tension {
                    let _ = writeln!(
                        s,
                        "{:<22}   contact {}: tension (beta = inf) at {} tick(s) from t = {t:.3} s",
                        "",
                        i + 1,
                        c.tension_ticks
                    );
                }
                if c.nan_ticks > 0 {
                    let _ = writeln!(
                        s,
                        "{:<22}   contact {}: beta NaN at {} tick(s)",
                        "",
                        i + 1,
                        c.nan_ticks
                    );
                }
            }
            let slip = &r.summary.slip;
            let stable = slip.stable(r.failure.is_none());
            let _ = writeln!(
                s,
                "{:<22}   slipped (above mu or tension): {};{} stable: {}{}",
                "",
                if slip.slipped() { "yes" } else { "no" },
                if fe {
                    format!(" plant.slipping (real slip) {:.3} s;", slip.slipping_time)
                } else {
                    String::new()
                },
                yes_no(stable),
                if stable {
                    String::new()
                } else if r.failure.is_some() {
                    " (the run did not complete)".to_owned()
                } else {
                    format!(" ({})", slip.unbounded_why)
                }
            );
            let _ = writeln!(s, "{:<22}   {}", "", theorem2_line(slip));
            if !fe {
                match same_run_friction_enforced(runs, r) {
                    Some(o) => {
                        let _ = writeln!(
                            s,
                            "{:<22}   friction-enforced model, same run: slipping {:.3} s, |dp_o| {:.3e} m{}",
                            "",
                            o.summary.slip.slipping_time,
                            o.summary.final_object_displacement,
                            o.summary
                                .dropped_at
                                .map_or(String::new(), |t| format!(", dropped at {t:.3} s"))
                        );
                    }
                    None => {
                        let _ =
                            writeln!(s, "{:<22}   friction-enforced model, same run: not run", "");
                    }
                }
            }
            if let Some(t) = r.summary.dropped_at {
                let _ = writeln!(
                    s,
                    "{:<22}   DROPPED: a contact lost from t = {t:.3} s to the end (errors not reported)",
                    ""
                );
            }
            if let Some(f) = &r.failure {
                let _ = writeln!(s, "{:<22}   run {f} (figures are at that time)", "");
            }
            if r.summary.solver_nonzero_ticks > 0 {
                let _ = writeln!(
                    s,
                    "{:<22}   solver_status != 0 at {} tick(s)",
                    "", r.summary.solver_nonzero_ticks
                );
            }
        }
    }
    for f in failures {
        let _ = writeln!(s, "FAILED: {f}");
    }
    s
}

/// The friction-enforced run of the same law and ε as the bonded run `r`, if run.
pub fn same_run_friction_enforced<'a>(runs: &'a [PaperRun], r: &PaperRun) -> Option<&'a PaperRun> {
    runs.iter().find(|o| {
        o.friction_enforced
            && o.law == r.law
            && o.epsilon.map(f64::to_bits) == r.epsilon.map(f64::to_bits)
    })
}

/// The columns of `summary.csv`, one row per run and contact.
pub const SUMMARY_CSV_COLUMNS: &str = "law,law_name,epsilon_override,friction_enforced,contact,mu,max_beta,time_above_mu,first_above_mu,tension_ticks,first_tension,invalid_ticks,lost_at_end,dropped_at,final_position_error,final_orientation_error,final_object_displacement,wall_seconds,\
last_above_mu,tension_time,time_above_mu_0p1pct,time_above_mu_1pct,time_above_mu_5pct,time_above_mu_raw,max_excess,\
time_above_mu_any,slipped,slipping_time,stable,mu_hat,rolling_angle,mu_tilde,epsilon,eps0,eps0_t,min_planned_margin,assumption9,theorem2_counterexample,failed_assumptions,\
fe_slipping_time,fe_final_object_displacement";

fn write_summary_csv(runs: &[PaperRun], path: &Path) -> Result<()> {
    let mut s = format!("{SUMMARY_CSV_COLUMNS}\n");
    let opt = |x: Option<f64>| x.map_or(String::new(), |t| t.to_string());
    for r in runs {
        let slip = &r.summary.slip;
        let t2 = &slip.theorem2;
        let f = t2.friction;
        let fe_same = if r.friction_enforced {
            None
        } else {
            same_run_friction_enforced(runs, r)
        };
        for (i, c) in r.summary.contacts.iter().enumerate() {
            let _ = write!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                fmu_value(r.law),
                grasp_law::name(r.law),
                r.epsilon.map_or(String::new(), |e| e.to_string()),
                r.friction_enforced,
                i + 1,
                r.summary.mu,
                c.max_beta,
                c.time_above_mu,
                opt(c.first_above_mu),
                c.tension_ticks,
                opt(c.first_tension),
                c.invalid_ticks,
                c.lost_at_end,
                opt(r.summary.dropped_at),
                r.summary.final_position_error,
                r.summary.final_orientation_error,
                r.summary.final_object_displacement,
                r.wall_seconds
            );
            let _ = write!(
                s,
                ",{},{},{},{},{},{},{}",
                opt(c.last_above_mu),
                c.tension_time,
                c.time_above_graded[0],
                c.time_above_graded[1],
                c.time_above_graded[2],
                c.time_above_mu_raw,
                csv_opt(c.max_excess)
            );
            let _ = writeln!(
                s,
                ",{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\",{},{}",
                slip.time_above_mu_any,
                slip.slipped(),
                slip.slipping_time,
                slip.stable(r.failure.is_none()),
                csv_opt(f.map(|f| f.mu_hat)),
                csv_opt(f.map(|f| f.rolling_angle)),
                csv_opt(t2.mu_tilde),
                csv_opt(f.and_then(|f| f.epsilon)),
                csv_opt(t2.eps0),
                csv_opt(t2.eps0_t),
                csv_opt(t2.min_planned_margin),
                t2.assumption9.map_or(String::new(), |a| a.to_string()),
                slip.theorem2_counterexample()
                    .map_or(String::new(), |a| a.to_string()),
                slip.failed_assumptions()
                    .join("; ")
                    .replace(['"', ','], " "),
                fe_same.map_or(String::new(), |o| o.summary.slip.slipping_time.to_string()),
                fe_same.map_or(String::new(), |o| o
                    .summary
                    .final_object_displacement
                    .to_string())
            );
        }
    }
    std::fs::write(path, s)?;
    Ok(())
}

/// Fig. 6 (errors of the proposed law, all six components) and Fig. 7 (β per
/// contact with the dashed μ line, one panel per law) for one friction setting.
pub fn write_figures(runs: &[PaperRun], fe: bool, mu: f64, out: &Path) -> Result<()> {
    let suffix = if fe { "_friction_enforced" } else { "" };
    let these: Vec<&PaperRun> = runs.iter().filter(|r| r.friction_enforced == fe).collect();
    if let Some(r) = these
        .iter()
        .find(|r| r.law == LawKind::Proposed && r.epsilon.is_none())
    {
        let t = r.recording.column("time").unwrap_or_default();
        let e = r.recording.array("controller.task_error");
        if e.len() >= 6 {
            let mut f = Figure::new(format!(
                "Fig. 6 style: task-frame errors, proposed law ({})",
                friction_tag(fe)
            ));
            let pos = ["x", "y", "z"];
            let ori = ["\u{3c6} (roll)", "\u{3b8} (pitch)", "\u{3c8} (yaw)"];
            f.panels.push(Panel {
                title: "position error".into(),
                x_label: "time [s]".into(),
                y_label: "e_p [m]".into(),
                series: (0..3)
                    .map(|i| {
                        Series::new(format!("e_{}", pos[i]), t.clone(), e[i].clone(), COLORS[i])
                    })
                    .collect(),
                y_range: None,
            });
            f.panels.push(Panel {
                title: "orientation error".into(),
                x_label: "time [s]".into(),
                y_label: "e_o [rad]".into(),
                series: (0..3)
                    .map(|i| {
                        Series::new(
                            format!("e_{}", ori[i]),
                            t.clone(),
                            e[3 + i].clone(),
                            COLORS[i],
                        )
                    })
                    .collect(),
                y_range: None,
            });
            f.write(&out.join(format!("fig6_errors{suffix}.svg")))?;
        }
    }
    let mut f = Figure::new(format!(
        "Fig. 7 style: required friction \u{3b2} per contact ({})",
        friction_tag(fe)
    ));
    for r in &these {
        let t = r.recording.column("time").unwrap_or_default();
        let beta = r.recording.array("plant.required_friction");
        let (t0, t1) = (
            t.first().copied().unwrap_or(0.0),
            t.last().copied().unwrap_or(1.0),
        );
        let mut series: Vec<Series> = beta
            .iter()
            .enumerate()
            .map(|(i, b)| {
                Series::new(
                    format!("contact {}", i + 1),
                    t.clone(),
                    b.clone(),
                    COLORS[i % COLORS.len()],
                )
            })
            .collect();
        series.push(Series::hline(
            format!("\u{3bc} = {mu}"),
            mu,
            t0,
            t1,
            "black",
        ));
        // Each panel scaled to its own data (finite peaks all in view; the μ line
        // too); β = +∞ (tension) cannot be drawn, so the title says when it occurs.
        let ymax = beta
            .iter()
            .flat_map(|b| b.iter().copied())
            .filter(|x| x.is_finite())
            .fold(mu, f64::max);
        let tension: usize = r.summary.contacts.iter().map(|c| c.tension_ticks).sum();
        f.panels.push(Panel {
            title: format!(
                "({}) law {}{}",
                (b'a' + f.panels.len() as u8) as char,
                run_label(r.law, r.epsilon),
                if tension > 0 {
                    format!(" [tension, beta = inf, at {tension} tick(s): not drawn]")
                } else {
                    String::new()
                }
            ),
            x_label: "time [s]".into(),
            y_label: "\u{3b2} = |f_t| / f_n".into(),
            series,
            y_range: Some((0.0, 1.05 * ymax)),
        });
    }
    if !f.panels.is_empty() {
        f.write(&out.join(format!("fig7_beta{suffix}.svg")))?;
    }
    Ok(())
}
