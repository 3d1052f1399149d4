//! The slip metric of a run (issue #28's definitions, one implementation for the
//! paper job, the experiments job and `grasp-runner run`'s summary):
//!
//! - per contact, "above μ" with the tolerance [`SLIP_TOLERANCE`] (β finite and
//!   β > μ(1 + δ)), tension (a valid contact with β = +∞) counted apart, the graded
//!   times above 1.001 μ, 1.01 μ, 1.05 μ ([`GRADES`]), the time above μ with no
//!   tolerance, the largest excess β − μ and the first/last time above μ;
//! - the run [`SlipReport::slipped`]: some valid contact above μ or in tension;
//! - [`SlipReport::stable`]: the run completed, every recorded signal but β finite,
//!   every contact valid at the end, the task error bounded (its largest value over
//!   the last quarter of the run at most 5 % above its peak over the three quarters
//!   before, or a floor of 1 mm / 0.01 rad); β = +∞ in tension is not instability;
//! - Theorem 2's ε₀ ((23)–(24)): the largest drop of the cone margin
//!   m(f) = (μ̃ f_n − ‖f_t‖)/√2 from the plan of row k
//!   (`controller.planned_contact_forces`) to the force that acted over that period
//!   (`plant.contact_force` of row k + 1), with the check ε ≥ ε₀ ⇒ no slip.
//!
//! Only the recorded instants are seen: an excursion between two samples is not.
//! Everything is computed row by row ([`SlipBuilder`] is a [`RowSink`]); of each row
//! only the time and the two task-error norms are kept (16 bytes per row).

use grasp_law::LawKind;
use grasp_master::Result;
use grasp_master::RunnerError;
use grasp_master::record::{ColumnKind, Recording, RowSink};

/// δ, the relative slip tolerance: a contact is above μ when β > μ(1 + δ). 1000×
/// the round-off of β (~1e-6) and below any physically meaningful difference
/// (friction coefficients are not known to 0.1 %); a settled bonded grasp on the
/// pyramid's edge sits within 1e-3 of μ by construction when μ̂ = μ, α = 0.
pub const SLIP_TOLERANCE: f64 = 1e-3;

/// The graded levels reported beside the verdict: time with β > (1 + g) μ for each g
/// (the CSV columns `time_above_mu_0p1pct`, `time_above_mu_1pct`, `time_above_mu_5pct`).
pub const GRADES: [f64; 3] = [1e-3, 1e-2, 5e-2];

/// Suffixes of the graded CSV columns, in [`GRADES`] order.
pub const GRADE_NAMES: [&str; 3] = ["0p1pct", "1pct", "5pct"];

/// The controller FMU's default `mu_hat` (Table I; `fmu/INTERFACE.md`, checked against
/// the FMU's modelDescription by the jobs' FMU tests).
pub const DEFAULT_MU_HAT: f64 = 0.9;
/// The controller FMU's default `rolling_angle` α [rad] (Table I).
pub const DEFAULT_ROLLING_ANGLE_RAD: f64 = 0.0;
/// The controller FMU's default `epsilon` ε [N] (Table I).
pub const DEFAULT_EPSILON_N: f64 = 0.3;

/// The task-error floor of [`SlipReport::stable`] for the position [m] ...
pub const STABLE_POSITION_FLOOR_M: f64 = 1e-3;
/// ... and for the orientation [rad].
pub const STABLE_ORIENTATION_FLOOR_RAD: f64 = 1e-2;

/// The friction settings the controller ran with: μ̂, α and the margin ε of (17).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerFriction {
    pub mu_hat: f64,
    /// α [rad].
    pub rolling_angle: f64,
    /// The friction margin of the law's QP [N]: the `epsilon` setting for the
    /// proposed law, 0 for conventional-gfo ((20) with ε = 0), `None` for
    /// conventional-centroid (no QP, no margin).
    pub epsilon: Option<f64>,
}

impl ControllerFriction {
    /// From a run's law and controller settings (`name=value`, the last one of a
    /// name counts, as when they are set on the FMU in order); settings not given
    /// are the controller FMU's defaults ([`DEFAULT_MU_HAT`] ...).
    pub fn from_settings(law: LawKind, overrides: &[(String, String)]) -> Result<Self> {
        let setting = |k: &str| -> Result<Option<f64>> {
            match overrides.iter().rev().find(|(n, _)| n == k) {
                None => Ok(None),
                Some((_, v)) => v.trim().parse::<f64>().map(Some).map_err(|_| {
                    RunnerError::Config(format!("controller setting {k}={v}: not a number"))
                }),
            }
        };
        let mu_hat = setting("mu_hat")?.unwrap_or(DEFAULT_MU_HAT);
        let rolling_angle = setting("rolling_angle")?.unwrap_or(DEFAULT_ROLLING_ANGLE_RAD);
        let epsilon = match law {
            LawKind::Proposed => Some(setting("epsilon")?.unwrap_or(DEFAULT_EPSILON_N)),
            LawKind::ConventionalGfo => Some(0.0),
            LawKind::ConventionalCentroid => None,
        };
        Ok(Self {
            mu_hat,
            rolling_angle,
            epsilon,
        })
    }

    /// μ̃ = tan(atan μ̂ − α) (`blind_grasp::friction::effective_friction`); NaN when
    /// the settings give no cone.
    pub fn mu_tilde(&self) -> f64 {
        blind_grasp::friction::effective_friction(self.mu_hat, self.rolling_angle)
            .unwrap_or(f64::NAN)
    }
}

/// The cone margin m(f) = (μ̃ f_n − ‖(f_x, f_y)‖)/√2 of a contact force
/// f = (f_x, f_y, f_n) in its contact frame (independent of the tangent axes).
/// m(f) ≥ 0 ⇔ f inside the μ̃ cone (β ≤ μ̃); the pyramid (17) Λ z ≥ ε gives m(z) ≥ ε.
pub fn cone_margin(f: [f64; 3], mu_tilde: f64) -> f64 {
    (mu_tilde * f[2] - f[0].hypot(f[1])) * std::f64::consts::FRAC_1_SQRT_2
}

/// "Above μ" at a tick: β finite and β > μ(1 + [`SLIP_TOLERANCE`]).
pub fn above_mu(beta: f64, mu: f64) -> bool {
    beta.is_finite() && beta > mu * (1.0 + SLIP_TOLERANCE)
}

/// The slip figures of one contact.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSlip {
    /// max β over the run, +∞ included (tension); NaN samples left out; NaN if none.
    pub max_beta: f64,
    /// Ticks above μ (β finite, β > μ(1 + δ)) and their time [s].
    pub above_ticks: usize,
    pub time_above_mu: f64,
    pub first_above_mu: Option<f64>,
    pub last_above_mu: Option<f64>,
    /// Ticks of tension (valid contact, β = +∞) and their time [s]; never in the
    /// counts above.
    pub tension_ticks: usize,
    pub tension_time: f64,
    pub first_tension: Option<f64>,
    /// Time with β > (1 + g) μ for each g of [`GRADES`] [s] (finite β only).
    pub time_above_graded: [f64; 3],
    /// Time with β > μ, no tolerance [s] (finite β only; earlier versions' count).
    pub time_above_mu_raw: f64,
    /// max over finite β of β − μ (may be negative); `None` if no finite β.
    pub max_excess: Option<f64>,
    /// Ticks with β NaN.
    pub nan_ticks: usize,
    /// Ticks where `contact_valid` was false.
    pub invalid_ticks: usize,
    /// `contact_valid` false at the last tick.
    pub lost_at_end: bool,
    /// The time from which the contact stayed invalid to the end, if it did.
    pub lost_since: Option<f64>,
    /// Ticks with `plant.slipping` true (the friction-enforced model's real slip).
    pub slipping_ticks: usize,
}

impl ContactSlip {
    fn new() -> Self {
        Self {
            max_beta: f64::NAN,
            above_ticks: 0,
            time_above_mu: 0.0,
            first_above_mu: None,
            last_above_mu: None,
            tension_ticks: 0,
            tension_time: 0.0,
            first_tension: None,
            time_above_graded: [0.0; 3],
            time_above_mu_raw: 0.0,
            max_excess: None,
            nan_ticks: 0,
            invalid_ticks: 0,
            lost_at_end: false,
            lost_since: None,
            slipping_ticks: 0,
        }
    }

    /// Never above μ and never in tension.
    pub fn no_slip(&self) -> bool {
        self.above_ticks == 0 && self.tension_ticks == 0
    }
}

/// Theorem 2's figures of a run ((23)–(24)).
#[derive(Debug, Clone, PartialEq)]
pub struct Theorem2 {
    /// The friction settings the controller ran with, if known.
    pub friction: Option<ControllerFriction>,
    /// μ̃ = tan(atan μ̂ − α).
    pub mu_tilde: Option<f64>,
    /// ε₀ = max over (k, i) of m(z_k,i) − m(f_k+1,i); `None` if no pair.
    pub eps0: Option<f64>,
    /// t_k of that maximum [s].
    pub eps0_t: Option<f64>,
    /// Pairs (k, i) counted.
    pub pairs: usize,
    /// min over (k, i) of m(z_k,i) on ticks with solver status 0.
    pub min_planned_margin: Option<f64>,
    /// Ticks whose plan (a valid contact with a non-zero planned force) had a margin
    /// below ε (up to round-off, 1e-9 N).
    pub low_margin_ticks: usize,
    /// Ticks with solver status ≠ 0 (the QP relaxed (14)/(17), or no law output).
    pub relaxed_ticks: usize,
    /// Ticks with some contact invalid.
    pub invalid_ticks: usize,
    /// Rows with a valid contact above μ or in tension that no plan was paired with
    /// (the first row, or no non-zero plan of that contact at the row before).
    pub unpaired_slip_ticks: usize,
    /// μ̂ ≤ μ (Assumption 9).
    pub assumption9: Option<bool>,
}

impl Theorem2 {
    /// ε ≥ ε₀ (the theorem's hypothesis), if both are known.
    pub fn margin_covers(&self) -> Option<bool> {
        let eps = self.friction?.epsilon?;
        Some(eps >= self.eps0?)
    }
}

/// The slip metric, stability and Theorem 2 of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipReport {
    pub mu: f64,
    /// T_s from the rows' times [s].
    pub sample_period: f64,
    pub rows: usize,
    pub contacts: Vec<ContactSlip>,
    /// Time with some valid contact above μ or in tension [s].
    pub time_above_mu_any: f64,
    pub first_above_mu_any: Option<f64>,
    pub last_above_mu_any: Option<f64>,
    /// Time with some contact really slipping (`plant.slipping`) [s].
    pub slipping_time: f64,
    /// Every signal but β finite at every row, every contact valid at the end, the
    /// task error bounded (see [`SlipReport::stable`]); the run's completion is not
    /// part of it.
    pub bounded: bool,
    /// Why `bounded` is false ("" when it holds).
    pub unbounded_why: String,
    pub theorem2: Theorem2,
}

impl SlipReport {
    /// Some valid contact above μ or in tension at some tick (the no-slip criterion
    /// fails).
    pub fn slipped(&self) -> bool {
        self.time_above_mu_any > 0.0 || self.first_above_mu_any.is_some()
    }

    /// Stable (apart from β): the run completed and [`SlipReport::bounded`].
    pub fn stable(&self, completed: bool) -> bool {
        completed && self.bounded
    }

    /// ε ≥ ε₀ and the run slipped (above μ or in tension, or, in the
    /// friction-enforced model, a contact really slipping): a counterexample to
    /// Theorem 2's claim as measured; `None` when ε or ε₀ is unknown.
    pub fn theorem2_counterexample(&self) -> Option<bool> {
        self.theorem2
            .margin_covers()
            .map(|c| c && (self.slipped() || self.slipping_time > 0.0))
    }

    /// The assumptions of Theorem 2 that failed in this run (empty if none did).
    pub fn failed_assumptions(&self) -> Vec<String> {
        let t = &self.theorem2;
        let mut out = Vec::new();
        if t.assumption9 == Some(false)
            && let Some(f) = t.friction
        {
            out.push(format!(
                "mu_hat {} > mu {} (Assumption 9)",
                f.mu_hat, self.mu
            ));
        }
        if t.low_margin_ticks > 0 {
            out.push(format!(
                "planned margin below eps at {} tick(s) (the QP relaxed (17))",
                t.low_margin_ticks
            ));
        }
        if t.relaxed_ticks > 0 {
            out.push(format!("solver_status != 0 at {} tick(s)", t.relaxed_ticks));
        }
        if t.invalid_ticks > 0 {
            out.push(format!("a contact invalid at {} tick(s)", t.invalid_ticks));
        }
        if t.unpaired_slip_ticks > 0 {
            out.push(format!(
                "slip at {} row(s) with no plan before them (first row or no planned force)",
                t.unpaired_slip_ticks
            ));
        }
        out
    }

    /// The text of the Theorem 2 verdict: "-" (not applicable), "no", or "YES: ...".
    pub fn theorem2_verdict(&self) -> String {
        match self.theorem2_counterexample() {
            None => "-".to_owned(),
            Some(false) => "no".to_owned(),
            Some(true) => {
                let f = self.failed_assumptions();
                if f.is_empty() {
                    "YES: no assumption failed".to_owned()
                } else {
                    format!("YES: {}", f.join("; "))
                }
            }
        }
    }
}

/// The columns `prefix[0]`, `prefix[1]`, ... of a recording, in index order, up to
/// the first index that is missing. Each name is formatted once (formatting it per
/// compared column cost 5 M instructions a run, more than the FMUs' import).
pub(crate) fn array_columns(columns: &[String], prefix: &str) -> Vec<usize> {
    let mut out = Vec::new();
    let mut name = String::new();
    for i in 0.. {
        name.clear();
        let _ = std::fmt::Write::write_fmt(&mut name, format_args!("{prefix}[{i}]"));
        match columns.iter().position(|c| *c == name) {
            Some(j) => out.push(j),
            None => break,
        }
    }
    out
}

/// The integer arrays the slip metric reads (`prefix[i]`).
const WANTED_INTEGER_ARRAYS: [&str; 2] = ["plant.contact_valid", "plant.slipping"];

/// Whether the slip metric or the run's summary ([`crate::paper::SummaryBuilder`])
/// reads the column: every real column (the finiteness check of
/// [`SlipReport::bounded`] covers each one; an integer column is finite by
/// construction, so leaving one out changes nothing), `time`, and of the integer
/// columns `controller.solver_status`, `plant.contact_valid[i]` and
/// `plant.slipping[i]`. The figures from the rows of these columns only are
/// those from the full rows.
pub(crate) fn summary_wants(name: &str, kind: ColumnKind) -> bool {
    kind == ColumnKind::Real
        || name == "time"
        || name == "controller.solver_status"
        || WANTED_INTEGER_ARRAYS
            .iter()
            .any(|p| name.strip_prefix(p).is_some_and(|r| r.starts_with('[')))
}

/// The sum of `row` in four interleaved partial sums: finite exactly when every
/// value is finite and the sum does not overflow.
fn finite_sum(row: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let mut chunks = row.chunks_exact(4);
    for c in &mut chunks {
        for k in 0..4 {
            acc[k] += c[k];
        }
    }
    let tail: f64 = chunks.remainder().iter().sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// A row's task error norms (t, ‖e_p‖, ‖e_o‖).
type ErrRow = (f64, f64, f64);

/// Builds a [`SlipReport`] row by row.
#[derive(Debug, Clone)]
pub struct SlipBuilder {
    mu: f64,
    friction: Option<ControllerFriction>,
    mu_tilde: f64,
    // columns
    time: Option<usize>,
    /// Per contact (one per `plant.required_friction[i]`).
    cols: Vec<ContactCols>,
    slipping: Vec<usize>,
    err: Vec<usize>,
    /// Every contact has its `plant.contact_force` and
    /// `controller.planned_contact_forces` columns (Theorem 2's pairs).
    have_forces: bool,
    status: Option<usize>,
    finite_cols: Vec<(usize, String)>,
    // state
    n: usize,
    t_first: f64,
    t_last: f64,
    contacts: Vec<ContactSlip>,
    /// Per contact, beside `contacts`.
    acc: Vec<ContactAcc>,
    any_ticks: usize,
    first_any: Option<f64>,
    last_any: Option<f64>,
    slipping_any: usize,
    nonfinite: Option<(String, f64)>,
    errs: Vec<ErrRow>,
    /// The previous row's time.
    prev_t: f64,
    thm: Theorem2,
}

/// One contact's columns of a row.
#[derive(Debug, Clone)]
struct ContactCols {
    /// `plant.required_friction[i]`.
    beta: usize,
    /// `plant.contact_valid[i]` (`None`: not recorded, the contact counts as valid).
    valid: Option<usize>,
    /// `plant.contact_force[3i..3i+3]` and `controller.planned_contact_forces[3i..3i+3]`
    /// (used when [`SlipBuilder::have_forces`]).
    force: [usize; 3],
    planned: [usize; 3],
}

/// One contact's counts of the rows seen so far.
#[derive(Debug, Clone, Default)]
struct ContactAcc {
    above: usize,
    tension: usize,
    graded: [usize; 3],
    raw: usize,
    /// The previous row's planned margin (`None`: no pair possible).
    prev_plan: Option<f64>,
}

/// The stability check compares the task error after this fraction of the run (its
/// last quarter) with the error before it.
const STABLE_SPLIT: f64 = 0.75;
/// The last quarter may exceed the earlier part's peak by this fraction: an error
/// that settles from below onto its final value (a reference step) is bounded.
const STABLE_GROWTH: f64 = 0.05;
/// Slack of the window bounds against the time grid's round-off [s].
const TIME_SLACK_S: f64 = 1e-9;
/// Round-off allowed on the planned margin against ε [N].
const MARGIN_ROUNDOFF_N: f64 = 1e-9;

impl SlipBuilder {
    /// `mu`: the plant's true μ; `friction`: the controller's settings (`None`:
    /// no Theorem 2 figures but the slip counts).
    pub fn new(mu: f64, friction: Option<ControllerFriction>) -> Self {
        let mu_tilde = friction.map_or(f64::NAN, |f| f.mu_tilde());
        Self {
            mu,
            friction,
            mu_tilde,
            time: None,
            cols: Vec::new(),
            slipping: Vec::new(),
            err: Vec::new(),
            have_forces: false,
            status: None,
            finite_cols: Vec::new(),
            n: 0,
            t_first: f64::NAN,
            t_last: f64::NAN,
            contacts: Vec::new(),
            acc: Vec::new(),
            any_ticks: 0,
            first_any: None,
            last_any: None,
            slipping_any: 0,
            nonfinite: None,
            errs: Vec::new(),
            prev_t: f64::NAN,
            thm: Theorem2 {
                friction,
                mu_tilde: friction.map(|f| f.mu_tilde()).filter(|m| m.is_finite()),
                eps0: None,
                eps0_t: None,
                pairs: 0,
                min_planned_margin: None,
                low_margin_ticks: 0,
                relaxed_ticks: 0,
                invalid_ticks: 0,
                unpaired_slip_ticks: 0,
                assumption9: friction.map(|f| f.mu_hat <= mu),
            },
        }
    }

    /// Rows seen so far.
    pub fn rows(&self) -> usize {
        self.n
    }

    /// The report of the rows seen so far.
    pub fn report(&self) -> Result<SlipReport> {
        if self.time.is_none() {
            return Err(RunnerError::Config("recording has no column time".into()));
        }
        if self.n == 0 {
            return Err(RunnerError::Config("empty recording".into()));
        }
        let ts = if self.n > 1 {
            (self.t_last - self.t_first) / (self.n - 1) as f64
        } else {
            0.0
        };
        let mut contacts = self.contacts.clone();
        for (c, a) in contacts.iter_mut().zip(&self.acc) {
            c.above_ticks = a.above;
            c.time_above_mu = a.above as f64 * ts;
            c.tension_ticks = a.tension;
            c.tension_time = a.tension as f64 * ts;
            c.time_above_mu_raw = a.raw as f64 * ts;
            for g in 0..GRADES.len() {
                c.time_above_graded[g] = a.graded[g] as f64 * ts;
            }
        }
        let (bounded, why) = self.boundedness(&contacts);
        Ok(SlipReport {
            mu: self.mu,
            sample_period: ts,
            rows: self.n,
            contacts,
            time_above_mu_any: self.any_ticks as f64 * ts,
            first_above_mu_any: self.first_any,
            last_above_mu_any: self.last_any,
            slipping_time: self.slipping_any as f64 * ts,
            bounded,
            unbounded_why: why,
            theorem2: self.thm.clone(),
        })
    }

    fn boundedness(&self, contacts: &[ContactSlip]) -> (bool, String) {
        let mut why = Vec::new();
        if let Some((c, t)) = &self.nonfinite {
            why.push(format!("{c} not finite at t = {t:.3} s"));
        }
        let lost: Vec<usize> = contacts
            .iter()
            .enumerate()
            .filter(|(_, c)| c.lost_at_end)
            .map(|(i, _)| i + 1)
            .collect();
        if !lost.is_empty() {
            why.push(format!("contact(s) {lost:?} invalid at the end"));
        }
        if self.err.len() < 6 {
            why.push("no task_error recorded".to_owned());
        } else {
            let split = self.t_first + STABLE_SPLIT * (self.t_last - self.t_first);
            let (first, last): (Vec<ErrRow>, Vec<ErrRow>) =
                self.errs.iter().partition(|r| r.0 < split - TIME_SLACK_S);
            let peak = |rows: &[ErrRow], f: fn(&ErrRow) -> f64| {
                rows.iter().map(f).fold(f64::NEG_INFINITY, |a, x| {
                    if x.is_nan() { f64::NAN } else { a.max(x) }
                })
            };
            let (p0, o0) = (peak(&first, |r| r.1), peak(&first, |r| r.2));
            let (p1, o1) = (peak(&last, |r| r.1), peak(&last, |r| r.2));
            let bp = (1.0 + STABLE_GROWTH) * p0.max(STABLE_POSITION_FLOOR_M);
            let bo = (1.0 + STABLE_GROWTH) * o0.max(STABLE_ORIENTATION_FLOOR_RAD);
            if p1.is_nan() || p1 > bp {
                why.push(format!(
                    "max |e_p| of the last part {p1:.3e} m > {bp:.3e} m (the earlier part's peak or floor, +5 %)"
                ));
            }
            if o1.is_nan() || o1 > bo {
                why.push(format!(
                    "max |e_o| of the last part {o1:.3e} rad > {bo:.3e} rad (the earlier part's peak or floor, +5 %)"
                ));
            }
        }
        (why.is_empty(), why.join("; "))
    }
}

fn norm3(row: &[f64], cols: &[usize]) -> f64 {
    cols.iter().map(|&j| row[j] * row[j]).sum::<f64>().sqrt()
}

impl RowSink for SlipBuilder {
    fn wants(&self, name: &str, kind: ColumnKind) -> bool {
        summary_wants(name, kind)
    }

    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.time = columns.iter().position(|c| c == "time");
        let beta = array_columns(columns, "plant.required_friction");
        let valid = array_columns(columns, "plant.contact_valid");
        self.slipping = array_columns(columns, "plant.slipping");
        self.err = array_columns(columns, "controller.task_error");
        let planned = array_columns(columns, "controller.planned_contact_forces");
        let force = array_columns(columns, "plant.contact_force");
        self.status = columns.iter().position(|c| c == "controller.solver_status");
        self.finite_cols = columns
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.starts_with("plant.required_friction"))
            .map(|(j, c)| (j, c.clone()))
            .collect();
        let nc = beta.len();
        self.have_forces = force.len() == 3 * nc && planned.len() == 3 * nc;
        let three = |v: &[usize], i: usize| -> [usize; 3] {
            if self.have_forces {
                [v[3 * i], v[3 * i + 1], v[3 * i + 2]]
            } else {
                [0; 3]
            }
        };
        self.cols = (0..nc)
            .map(|i| ContactCols {
                beta: beta[i],
                valid: valid.get(i).copied(),
                force: three(&force, i),
                planned: three(&planned, i),
            })
            .collect();
        self.contacts = vec![ContactSlip::new(); nc];
        self.acc = vec![ContactAcc::default(); nc];
        Ok(())
    }

    /// One pass over the contacts: the slip counts of each, then Theorem 2's pair
    /// of the previous row's plan with this row's force and this row's plan (the
    /// figures, and their order over the contacts, as two passes would give).
    fn push(&mut self, row: &[f64]) -> Result<()> {
        let Some(ti) = self.time else {
            return Err(RunnerError::Config("recording has no column time".into()));
        };
        let t = row[ti];
        if self.n == 0 {
            self.t_first = t;
        }
        self.t_last = t;
        self.n += 1;
        let mu = self.mu;
        // a row of finite numbers (almost every row) is one pass over the row: a sum
        // is finite only if every term is (a sum that overflows is searched, and
        // nothing is found)
        if self.nonfinite.is_none()
            && !finite_sum(row).is_finite()
            && let Some((_, c)) = self.finite_cols.iter().find(|(j, _)| !row[*j].is_finite())
        {
            self.nonfinite = Some((c.clone(), t));
        }
        // the thresholds as `above_mu` and the graded levels compute them
        let above_level = mu * (1.0 + SLIP_TOLERANCE);
        let graded_levels = GRADES.map(|lvl| mu * (1.0 + lvl));
        let status = self.status.map(|j| row[j]);
        let mt = self.mu_tilde;
        let pairing = self.have_forces && mt.is_finite();
        let eps = self.friction.and_then(|f| f.epsilon);
        let mut any = false;
        let mut any_invalid = false;
        let mut low_margin = false;
        let mut unpaired = false;
        for ((c, a), cols) in self.contacts.iter_mut().zip(&mut self.acc).zip(&self.cols) {
            // per contact: β, validity, slipping
            let b = row[cols.beta];
            let valid = cols.valid.is_none_or(|j| row[j] != 0.0);
            if b.is_nan() {
                c.nan_ticks += 1;
            } else {
                c.max_beta = if c.max_beta.is_nan() {
                    b
                } else {
                    c.max_beta.max(b)
                };
            }
            let above = b.is_finite() && b > above_level;
            if b.is_finite() {
                if above {
                    a.above += 1;
                    c.first_above_mu.get_or_insert(t);
                    c.last_above_mu = Some(t);
                }
                for (n, &level) in a.graded.iter_mut().zip(&graded_levels) {
                    if b > level {
                        *n += 1;
                    }
                }
                if b > mu {
                    a.raw += 1;
                }
                let ex = b - mu;
                c.max_excess = Some(c.max_excess.map_or(ex, |m| m.max(ex)));
            }
            let tension = valid && b == f64::INFINITY;
            if tension {
                a.tension += 1;
                c.first_tension.get_or_insert(t);
            }
            let slip_here = valid && (tension || above);
            any |= slip_here;
            if !valid {
                c.invalid_ticks += 1;
                any_invalid = true;
                c.lost_since.get_or_insert(t);
            } else {
                c.lost_since = None;
            }
            c.lost_at_end = !valid;
            // Theorem 2: the previous row's plan against this row's force
            let prev_plan = a.prev_plan;
            let mut plan_now = None;
            if pairing && valid {
                if let Some(m_plan) = prev_plan {
                    let f = cols.force.map(|j| row[j]);
                    let loss = m_plan - cone_margin(f, mt);
                    if loss.is_finite() {
                        self.thm.pairs += 1;
                        if self.thm.eps0.is_none_or(|e| loss > e) {
                            self.thm.eps0 = Some(loss);
                            self.thm.eps0_t = Some(self.prev_t);
                        }
                    }
                }
                let z = cols.planned.map(|j| row[j]);
                if z.iter().any(|x| *x != 0.0) && z.iter().all(|x| x.is_finite()) {
                    let m = cone_margin(z, mt);
                    plan_now = Some(m);
                    if status == Some(0.0) {
                        self.thm.min_planned_margin =
                            Some(self.thm.min_planned_margin.map_or(m, |x| x.min(m)));
                    }
                    if let Some(eps) = eps
                        && m < eps - MARGIN_ROUNDOFF_N
                    {
                        low_margin = true;
                    }
                }
            }
            if slip_here && !(pairing && prev_plan.is_some()) {
                unpaired = true;
            }
            a.prev_plan = plan_now;
        }
        if any {
            self.any_ticks += 1;
            self.first_any.get_or_insert(t);
            self.last_any = Some(t);
        }
        let mut slipping_now = false;
        for (i, &j) in self.slipping.iter().enumerate() {
            if row[j] != 0.0 {
                slipping_now = true;
                if let Some(c) = self.contacts.get_mut(i) {
                    c.slipping_ticks += 1;
                }
            }
        }
        if slipping_now {
            self.slipping_any += 1;
        }
        // the task error, for the stability check
        if self.err.len() >= 6 {
            let e = (t, norm3(row, &self.err[0..3]), norm3(row, &self.err[3..6]));
            self.errs.push(e);
        }
        if any_invalid {
            self.thm.invalid_ticks += 1;
        }
        if status.is_some_and(|s| s != 0.0) {
            self.thm.relaxed_ticks += 1;
        }
        if unpaired {
            self.thm.unpaired_slip_ticks += 1;
        }
        if low_margin {
            self.thm.low_margin_ticks += 1;
        }
        self.prev_t = t;
        Ok(())
    }
}

impl SlipReport {
    /// The report of a whole recording.
    pub fn from_recording(
        rec: &Recording,
        mu: f64,
        friction: Option<ControllerFriction>,
    ) -> Result<Self> {
        let mut b = SlipBuilder::new(mu, friction);
        b.begin(rec.columns())?;
        for i in 0..rec.n_rows() {
            b.push(rec.row(i))?;
        }
        b.report()
    }
}

/// A number for a CSV cell: `NaN` for `None`.
pub fn csv_opt(x: Option<f64>) -> String {
    x.map_or("NaN".to_owned(), |v| v.to_string())
}

#[cfg(test)]
mod tests;
