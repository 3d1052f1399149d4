//! The replay page of a run: one self-contained HTML file (three.js viewer, bundled
//! in `viewer/dist/replay.js` and embedded here) made from a [`Recording`].
//!
//! Everything the page draws is computed here, so the page needs no kinematics:
//!
//! - the hand: forward kinematics of the recorded joint angles `plant.q` (or, for a
//!   HIL recording, `hand.q` through the joint map) with the hand model of the
//!   scenario (`hand_model::HandModel`, the same chains the plant and the
//!   controller use); per finger the three actuated joint origins, the fingertip
//!   base frame F_i and the fingertip centre p_t,i (6), all in the palm frame P [m];
//! - the object: `plant.object_position` [m] and `plant.object_orientation`
//!   (unit quaternion w, x, y, z) in P, the shape and size from the scenario file;
//! - the contacts: p_c,i = X_PF,i `plant.p_fc` [m] in P; the normal n_c,i from
//!   p_t,i through p_c,i (into the object); the measured force
//!   `plant.contact_force` [N], given in the plant's contact frame (t₁ = the object
//!   axis least aligned with n_c, projected; t₂ = n_c × t₁), rotated into P; its
//!   normal part f_n < 0 marks a contact in tension; β = `plant.required_friction`;
//! - the planned forces `controller.planned_contact_forces` [N], given in the
//!   controller's contact frames C_i (`blind_grasp::geometry::contact_frame_on` with
//!   the tangent rule of `tangent_reference` and `tangent_rotation`), rotated into P,
//!   and the pyramid (17)
//!   Λ(μ̃′) z ≥ ε with μ̃′ = (√2/2) tan(atan μ̂ − α) (15)–(16) when the law is the
//!   gfo (ε = 0) or proposed one;
//! - the curves: β per contact and `controller.task_error` (e_p [m], e_o [rad]).
//!
//! Frames are decimated to at most [`ReplayOptions::max_frames`] plus the first tick
//! of every tension episode (the curves keep
//! every tick up to [`MAX_CURVE_POINTS`]), numbers are rounded to five significant
//! digits, so a 15 s paper run's page stays near 2 MB.
//!
//! Bad input: a recording without `time` or joint angles, with a non-increasing or
//! non-finite time, or with array columns of the wrong size is an error that names
//! the column. Non-finite values elsewhere become gaps: the element is hidden in
//! that frame, the frame is marked red on the time bar and the reason shown.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use blind_grasp::friction::effective_friction;
pub use blind_grasp::geometry::TangentReference;
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use grasp_law::{LAW_NAMES, LAWS, LawKind};
use grasp_master::record::Recording;
use grasp_master::{Result, RunnerError};

mod page_data;
pub mod scenario;

use page_data::page_data;

/// The bundled viewer (three.js + `viewer/src/main.js`), built by `npm run build` in
/// `viewer/` and committed; `tests/test_replay.py` checks it matches a fresh build.
pub const VIEWER_JS: &str = include_str!("../../../viewer/dist/replay.js");

/// Curves keep every tick up to this many; longer runs keep each bucket's extreme.
pub const MAX_CURVE_POINTS: usize = 6000;

/// At most this many frames added for tension onsets.
const MAX_EVENT_FRAMES: usize = 300;

/// Points drawn per finger: three joint origins, the F_i origin, the tip centre.
const POINTS_PER_FINGER: usize = 5;

/// What the recording does not say about the run (the page's labels and the
/// pyramid of (17)).
#[derive(Debug, Clone)]
pub struct ReplayOptions {
    /// Page title (default: the recording's file name).
    pub title: Option<String>,
    /// Scenario name or TOML path: hand scale, object shape and size, μ (default `paper-sim`).
    pub scenario: String,
    /// The law (0, 1, 2); `None`: from a file name `lawN-...` (the paper job's), else unknown.
    pub law: Option<LawKind>,
    /// ε [N] of (17) (default: from a file name `-epsE-`, else Table I's 0.3; law 1 uses 0).
    pub epsilon: Option<f64>,
    /// μ̂ of the controller (default Table I's 0.9).
    pub mu_hat: f64,
    /// α [rad] of the controller (default 0).
    pub rolling_angle: f64,
    /// The controller's `tangent_rotation` [rad] (default 0): the contact frames that
    /// the planned forces and the pyramid are drawn in.
    pub tangent_rotation: f64,
    /// The controller's `tangent_reference` (default palm): where those frames'
    /// tangent axes come from.
    pub tangent_reference: TangentReference,
    /// True μ for the cones and the β colours (default: the scenario's).
    pub mu: Option<f64>,
    /// HIL joint-map file: maps `hand.q[0..16]` to the FMU's joints and gives the
    /// length scale and gravity (needed for `grasp-runner hil` recordings).
    pub joint_map: Option<PathBuf>,
    /// Upper bound on the 3D frames kept (decimation stride = ceil(ticks / this)).
    pub max_frames: usize,
    /// Lines shown under the title (law, ε, contact model, ...).
    pub subtitle: Vec<String>,
    /// File name shown as the source.
    pub source: Option<String>,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        Self {
            title: None,
            scenario: "paper-sim".into(),
            law: None,
            epsilon: None,
            mu_hat: 0.9,
            rolling_angle: 0.0,
            tangent_rotation: 0.0,
            tangent_reference: TangentReference::Palm,
            mu: None,
            joint_map: None,
            max_frames: 1500,
            subtitle: Vec::new(),
            source: None,
        }
    }
}

impl ReplayOptions {
    /// Fill `law` and `epsilon` from a paper-job file name (`law2-proposed-eps1.5-no-slip.csv`)
    /// where they are not set. An ε in the name is held to the same range as
    /// `--epsilon` (finite, ≥ 0): `eps1e999` is an error naming the file.
    pub fn infer_from_file_name(&mut self, path: &Path) -> Result<()> {
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            return Ok(());
        };
        if self.law.is_none()
            && let Some(rest) = name.strip_prefix("law")
            && let Some(d) = rest.chars().next().and_then(|c| c.to_digit(10))
            && (d as usize) < LAW_NAMES.len()
            && rest[1..].starts_with(&format!("-{}", LAW_NAMES[d as usize]))
        {
            self.law = Some(LAWS[d as usize]);
        }
        if self.epsilon.is_none()
            && let Some(i) = name.find("-eps")
        {
            let tail = &name[i + 4..];
            let end = tail
                .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e'))
                .unwrap_or(tail.len());
            if let Ok(e) = tail[..end].trim_end_matches('.').parse::<f64>() {
                check_epsilon(e).map_err(|why| {
                    bad(format!(
                        "{}: the file name's epsilon {}: {why} (give --epsilon)",
                        path.display(),
                        &tail[..end]
                    ))
                })?;
                self.epsilon = Some(e);
            }
        }
        if self.source.is_none() {
            self.source = Some(name.to_owned());
        }
        Ok(())
    }

    /// The options in the controller FMU's ranges (`law` one of its enumeration
    /// items, `mu_hat` > 0, 0 ≤ `rolling_angle` < atan `mu_hat` (a non-empty
    /// effective cone), `epsilon` ≥ 0, |`tangent_rotation`| ≤ π, all finite) and a
    /// true μ > 0: the page draws what the controller would run, or nothing.
    pub fn validate(&self) -> Result<()> {
        if let Some(e) = self.epsilon {
            check_epsilon(e).map_err(|why| bad(format!("--epsilon {e}: {why}")))?;
        }
        if !(self.mu_hat.is_finite() && self.mu_hat > 0.0) {
            return Err(bad(format!(
                "--mu-hat {}: must be finite and > 0 (the controller's mu_hat)",
                self.mu_hat
            )));
        }
        let a = self.rolling_angle;
        if !(a.is_finite() && a >= 0.0) {
            return Err(bad(format!(
                "--alpha {a}: must be finite and >= 0 (the controller's rolling_angle)"
            )));
        }
        if effective_friction(self.mu_hat, a).is_none() {
            return Err(bad(format!(
                "--alpha {a}: must be below atan(mu_hat) = {:.6} rad (mu_hat {}), else the \
                 effective friction cone is empty",
                self.mu_hat.atan(),
                self.mu_hat
            )));
        }
        let r = self.tangent_rotation;
        if !(r.is_finite() && r.abs() <= std::f64::consts::PI) {
            return Err(bad(format!(
                "--tangent-rotation {r}: must be finite with |value| <= pi"
            )));
        }
        if let Some(m) = self.mu
            && !(m.is_finite() && m > 0.0)
        {
            return Err(bad(format!("--mu {m}: must be finite and > 0")));
        }
        if self.max_frames == 0 {
            return Err(bad("--max-frames: a whole number >= 1, got 0"));
        }
        Ok(())
    }
}

/// ε of (17): finite and ≥ 0 (the controller's `epsilon`).
fn check_epsilon(e: f64) -> std::result::Result<(), &'static str> {
    if e.is_finite() && e >= 0.0 {
        Ok(())
    } else {
        Err("must be finite and >= 0 (the controller's epsilon)")
    }
}

fn bad(what: impl Into<String>) -> RunnerError {
    RunnerError::Config(format!("replay: {}", what.into()))
}

/// Five significant digits; `None` for a non-finite value (a JSON null, a gap).
fn r5(x: f64) -> Option<f64> {
    if !x.is_finite() {
        return None;
    }
    if x == 0.0 {
        return Some(0.0);
    }
    format!("{x:.4e}").parse().ok()
}

/// β in JSON: a number, `"inf"` for +∞ (f_n ≤ 0 < ‖f_t‖), null for NaN.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(untagged)]
enum Beta {
    Num(f64),
    Inf(&'static str),
    Gap(Option<f64>),
}

fn beta_json(x: f64) -> Beta {
    if x == f64::INFINITY {
        Beta::Inf("inf")
    } else if x == f64::NEG_INFINITY {
        Beta::Inf("-inf")
    } else {
        match r5(x) {
            Some(v) => Beta::Num(v),
            None => Beta::Gap(None),
        }
    }
}

#[derive(Debug, Serialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
enum ObjectJson {
    Box { size: [f64; 3] },
    Sphere { radius: f64 },
}

#[derive(Debug, Serialize)]
struct PyramidJson {
    mu_prime: f64,
    epsilon: f64,
}

#[derive(Debug, Serialize)]
struct Meta {
    title: String,
    subtitle: Vec<String>,
    n_fingers: usize,
    n_contacts: usize,
    points_per_finger: usize,
    fingertip_radius: f64,
    length_ref: f64,
    up: [f64; 3],
    view_dir: [f64; 3],
    object: Option<ObjectJson>,
    mu: f64,
    #[serde(rename = "force_scale_m_per_N")]
    force_scale_m_per_n: f64,
    #[serde(rename = "cone_height_N")]
    cone_height_n: f64,
    pyramid: Option<PyramidJson>,
    has_planned: bool,
    n_ticks: usize,
    stride: usize,
}

#[derive(Debug, Default, Serialize)]
struct Frames {
    t: Vec<f64>,
    links: Vec<Option<f64>>,
    obj_pos: Option<Vec<Option<f64>>>,
    obj_quat: Option<Vec<Option<f64>>>,
    pc: Option<Vec<Option<f64>>>,
    normal: Option<Vec<Option<f64>>>,
    valid: Option<Vec<Option<f64>>>,
    force: Option<Vec<Option<f64>>>,
    #[serde(rename = "fn")]
    f_n: Option<Vec<Option<f64>>>,
    beta: Option<Vec<Beta>>,
    planned: Option<Vec<Option<f64>>>,
    tx: Option<Vec<Option<f64>>>,
    /// 0 = no gap, k = `gap_reasons[k - 1]`.
    gap: Vec<usize>,
}

#[derive(Debug, Default, Serialize)]
struct Curves {
    t: Vec<f64>,
    beta: Vec<Vec<Beta>>,
    err: Vec<Vec<Option<f64>>>,
}

#[derive(Debug, Serialize)]
struct PageData {
    version: u32,
    meta: Meta,
    frames: Frames,
    curves: Curves,
    notes: Vec<String>,
    gap_reasons: Vec<String>,
}

/// A named array signal of the recording, checked for its size: `Ok(None)` if
/// absent, an error if present with another size.
fn array(rec: &Recording, prefix: &str, size: usize) -> Result<Option<Vec<Vec<f64>>>> {
    let a = rec.array(prefix);
    if a.is_empty() {
        return Ok(None);
    }
    if a.len() != size {
        return Err(bad(format!(
            "column {prefix}[..] has {} entries, {size} expected",
            a.len()
        )));
    }
    Ok(Some(a))
}

struct Gaps {
    reasons: Vec<String>,
}

impl Gaps {
    fn id(&mut self, reason: &str) -> usize {
        match self.reasons.iter().position(|r| r == reason) {
            Some(i) => i + 1,
            None => {
                self.reasons.push(reason.to_owned());
                self.reasons.len()
            }
        }
    }
}

/// The plant's contact frame C_i → P (columns t₁, t₂, n_c): t₁ is the object axis
/// least aligned with n_c, projected on the tangent plane (as the plant reports
/// `contact_force`).
fn plant_contact_frame(n_c: &Vector3<f64>, r_po: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let mut best = 0;
    let mut al = f64::INFINITY;
    for j in 0..3 {
        let a = r_po.column(j).dot(n_c).abs();
        if a < al - 1e-12 {
            al = a;
            best = j;
        }
    }
    let e = r_po.column(best).into_owned();
    let t = e - n_c * n_c.dot(&e);
    let tn = t.norm();
    if tn.is_nan() || tn <= 1e-12 {
        return None;
    }
    let t1 = t / tn;
    let t2 = n_c.cross(&t1);
    Some(Matrix3::from_columns(&[t1, t2, *n_c]))
}

fn push3(out: &mut Vec<Option<f64>>, v: Option<Vector3<f64>>) {
    match v {
        Some(v) if v.iter().all(|x| x.is_finite()) => out.extend(v.iter().map(|x| r5(*x))),
        _ => out.extend([None, None, None]),
    }
}

fn finite_row(cols: &[Vec<f64>], k: usize) -> Option<Vec<f64>> {
    let v: Vec<f64> = cols.iter().map(|c| c[k]).collect();
    v.iter().all(|x| x.is_finite()).then_some(v)
}

/// Build the page's HTML for `rec`.
pub fn page_html(rec: &Recording, opts: &ReplayOptions) -> Result<String> {
    let data = page_data(rec, opts)?;
    let mut json = serde_json::to_string(&data).map_err(|e| bad(format!("JSON: {e}")))?;
    // Inside <script>: no "</script>" and no "<!--" can appear.
    json = json.replace('<', "\\u003c");
    let title = html_escape(&data.meta.title);
    let mut s = String::with_capacity(json.len() + VIEWER_JS.len() + 2048);
    let _ = write!(
        s,
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <meta name=\"generator\" content=\"grasp-runner replay\">\
         <title>{title}</title></head><body>\n\
         <div id=\"replay-loading\" style=\"padding:20px;font:15px system-ui,sans-serif\">\
         Replay of {title}: loading. If this text stays, JavaScript is off or failed in this \
         browser; the page needs a current browser with JavaScript (it is offline, no network).</div>\n\
         <noscript>This replay needs JavaScript.</noscript>\n\
         <script id=\"replay-data\" type=\"application/json\">{json}</script>\n<script>"
    );
    s.push_str(&VIEWER_JS.replace("</script", "<\\/script"));
    s.push_str("</script>\n</body></html>\n");
    Ok(s)
}

/// Text for the page's markup (`<title>` and the loading note): quick-xml's escaper
/// (`&`, `<`, `>`, `"`, `'`), so no recording name or `--title` can open a tag, a
/// comment or close the script.
fn html_escape(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// Write the page for `rec` to `out` (directories created); errors name `out`.
/// The page is written to `<out>.partial` and renamed when complete, so a failed
/// write (a full disk) leaves no truncated page under the name.
pub fn write_page(rec: &Recording, opts: &ReplayOptions, out: &Path) -> Result<()> {
    opts.validate()?;
    write_html(&page_html(rec, opts)?, out)
}

fn write_html(html: &str, out: &Path) -> Result<()> {
    let err = |why: String| bad(format!("page {}: {why}", out.display()));
    if out.is_dir() {
        return Err(err(
            "is a directory (give a file name, e.g. DIR/page.html)".into()
        ));
    }
    if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| err(format!("cannot create its directory: {e}")))?;
    }
    let is_regular_or_new = std::fs::metadata(out).map_or(true, |m| m.is_file());
    if !is_regular_or_new {
        // a device (`/dev/full`, `/dev/null`): written in place, errors named
        return std::fs::write(out, html).map_err(|e| err(e.to_string()));
    }
    let mut tmp = out.as_os_str().to_owned();
    tmp.push(".partial");
    let tmp = PathBuf::from(tmp);
    if let Err(e) = std::fs::write(&tmp, html) {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(e.to_string()));
    }
    std::fs::rename(&tmp, out).map_err(|e| err(e.to_string()))
}

/// `grasp-runner replay <recording.csv> -o <page.html>`: read, build, write.
/// Errors about the recording's content name it.
pub fn replay_file(csv: &Path, out: &Path, opts: &ReplayOptions) -> Result<()> {
    let mut o = opts.clone();
    o.infer_from_file_name(csv)?;
    o.validate()?;
    let rec = Recording::read_csv(csv)?;
    let html = page_html(&rec, &o).map_err(|e| match e {
        RunnerError::Config(m) => RunnerError::Config(format!(
            "{m} (recording {})",
            grasp_master::input::quote_for_message(&csv.display().to_string(), 200)
        )),
        e => e,
    })?;
    write_html(&html, out)
}

/// Usage text of `grasp-runner replay`.
pub const USAGE: &str = "
  grasp-runner replay <recording.csv> [-o|--out PAGE.html] [--scenario NAME|FILE]
                      [--law N|NAME] [--epsilon E] [--mu MU] [--mu-hat MU] [--alpha RAD]
                      [--tangent-rotation RAD] [--tangent-reference palm|task_normal]
                      [--joint-map FILE] [--max-frames N] [--title TEXT]
      One self-contained HTML page (three.js, opens offline) replaying a recording
      of `run`, `paper`, the Python master or `hil`: the hand from the recorded q,
      the object, contact points, measured forces, friction cones, planned forces
      and the pyramid (17), beta and error curves. Defaults: --out <recording>.html,
      --scenario paper-sim (hand scale, object, mu), law and epsilon from a paper-job
      file name (law2-proposed-eps1.5-...), else epsilon 0.3 (Table I); mu-hat 0.9,
      alpha 0, tangent rotation 0, tangent reference palm (as the controller's parameters;
      task_normal or 1: the tangent axes from the task frame's rho_z, as the controller's
      tangent_reference = task_normal); --max-frames 1500 (3D frames kept; the curves keep every tick).
      A `hil` recording needs --joint-map (hand.q -> the FMU's joints).
";

/// Every option of `grasp-runner replay` (its own parser, below; the option walk
/// test checks that each is handled and has a case).
pub const OPTIONS: &[&str] = &[
    "-o",
    "--out",
    "--scenario",
    "--law",
    "--epsilon",
    "--mu",
    "--mu-hat",
    "--alpha",
    "--tangent-rotation",
    "--tangent-reference",
    "--joint-map",
    "--max-frames",
    "--title",
];

/// `grasp-runner replay ...` (arguments after the subcommand).
pub fn cmd_replay(args: &[String]) -> Result<()> {
    let mut o = ReplayOptions::default();
    let mut csv: Option<PathBuf> = None;
    let mut out: Option<PathBuf> = None;
    let mut it = args.iter();
    let num = |flag: &str, v: Option<&String>| -> Result<f64> {
        let v = v.ok_or_else(|| bad(format!("{flag} needs a value")))?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| bad(format!("{flag}: not a finite number: {v}")))
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "-o" | "--out" => {
                out = Some(
                    it.next()
                        .ok_or_else(|| bad(format!("{a} needs a value")))?
                        .into(),
                )
            }
            "--scenario" => {
                o.scenario = it
                    .next()
                    .ok_or_else(|| bad("--scenario needs a value"))?
                    .clone()
            }
            "--law" => {
                let v = it.next().ok_or_else(|| bad("--law needs a value"))?;
                o.law = Some(grasp_law::parse(v).map_err(|e| match e {
                    RunnerError::Config(m) => bad(format!("--law: {m}")),
                    e => e,
                })?)
            }
            "--epsilon" => o.epsilon = Some(num(a, it.next())?),
            "--mu" => o.mu = Some(num(a, it.next())?),
            "--mu-hat" => o.mu_hat = num(a, it.next())?,
            "--alpha" => o.rolling_angle = num(a, it.next())?,
            "--tangent-rotation" => o.tangent_rotation = num(a, it.next())?,
            "--tangent-reference" => {
                let v = it
                    .next()
                    .ok_or_else(|| bad("--tangent-reference needs a value"))?;
                o.tangent_reference = tangent_reference(v).ok_or_else(|| {
                    bad(format!(
                        "--tangent-reference {}: palm (0) or task_normal (1), the controller's tangent_reference",
                        grasp_master::input::quote_for_message(v, 60)
                    ))
                })?
            }
            "--joint-map" => {
                o.joint_map = Some(
                    it.next()
                        .ok_or_else(|| bad("--joint-map needs a value"))?
                        .into(),
                )
            }
            "--max-frames" => {
                let v = num(a, it.next())?;
                if !(v >= 1.0 && v.fract() == 0.0) {
                    return Err(bad(format!("--max-frames: a whole number >= 1, got {v}")));
                }
                o.max_frames = v as usize;
            }
            "--title" => {
                o.title = Some(
                    it.next()
                        .ok_or_else(|| bad("--title needs a value"))?
                        .clone(),
                )
            }
            f if f.starts_with('-') => {
                return Err(bad(format!(
                    "unknown option {}\n{USAGE}",
                    grasp_master::input::quote_for_message(f, 60)
                )));
            }
            f => {
                if csv.is_some() {
                    return Err(bad(format!("one recording at a time, got a second: {f}")));
                }
                csv = Some(f.into());
            }
        }
    }
    let csv = csv.ok_or_else(|| bad(format!("which recording?\n{USAGE}")))?;
    let out = out.unwrap_or_else(|| csv.with_extension("html"));
    replay_file(&csv, &out, &o)?;
    let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
    println!(
        "wrote {} ({:.2} MB)",
        out.display(),
        size as f64 / 1_048_576.0
    );
    Ok(())
}

/// The controller FMU's `tangent_reference` by item name or value (`palm` = 0,
/// `task_normal` = 1).
pub fn tangent_reference(v: &str) -> Option<TangentReference> {
    match v.trim() {
        "palm" | "0" => Some(TangentReference::Palm),
        "task_normal" | "1" => Some(TangentReference::TaskNormal),
        _ => None,
    }
}

/// Controller settings of a run as the page needs them: ε, μ̂, α, the tangent
/// rotation and reference from the `name=value` overrides (the last one wins),
/// where set.
pub fn apply_controller_settings(o: &mut ReplayOptions, overrides: &[(String, String)]) {
    let setting = |k: &str| {
        overrides
            .iter()
            .rev()
            .find(|(n, _)| n == k)
            .and_then(|(_, v)| v.parse::<f64>().ok())
    };
    o.epsilon = setting("epsilon");
    if let Some(x) = setting("mu_hat") {
        o.mu_hat = x;
    }
    if let Some(x) = setting("rolling_angle") {
        o.rolling_angle = x;
    }
    if let Some(x) = setting("tangent_rotation") {
        o.tangent_rotation = x;
    }
    if let Some(r) = overrides
        .iter()
        .rev()
        .find(|(n, _)| n == "tangent_reference")
        .and_then(|(_, v)| tangent_reference(v))
    {
        o.tangent_reference = r;
    }
}

/// Writes a job's page of one run to `<out_dir>/replay/<csv stem>.html`.
pub fn write_job_page(
    out_dir: &Path,
    csv_name: &str,
    mut o: ReplayOptions,
    rec: &Recording,
) -> Result<PathBuf> {
    o.source = Some(csv_name.to_owned());
    o.title = Some(format!("Replay: {csv_name}"));
    let stem = csv_name.strip_suffix(".csv").unwrap_or(csv_name);
    let path = out_dir.join("replay").join(format!("{stem}.html"));
    write_page(rec, &o, &path)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use grasp_hil::map::HAND_JOINTS;
    use hand_model::{HandConfig, HandModel};
    use hand_object_plant::Scenario;

    /// The plant's own contact reports at the initial state of paper-sim: the
    /// contact points rebuilt from q and p_fc, the normals and the forces rotated
    /// into P match what the plant computed (so the page draws the plant's forces).
    #[test]
    fn contact_geometry_matches_the_plant() {
        let s = Scenario::by_name("paper-sim").expect("scenario");
        let model = HandModel::allegro(&s.file.hand_config()).expect("model");
        let mut ws = model.workspace();
        model.forward_kinematics(&s.initial.q, &mut ws).expect("fk");
        let r_po = *s.initial.object.q_PO.to_rotation_matrix().matrix();
        let mut checked = 0;
        for (i, rep) in s.initial.reports.iter().enumerate() {
            if !rep.active {
                continue;
            }
            let f = &ws.frames[i];
            let pc = f.X_PF.transform_point(&rep.p_fc_F_m.into()).coords;
            assert!((pc - rep.p_c_P_m).norm() < 1e-9, "contact {i} point");
            let n = (pc - f.p_t_P).normalize();
            let r = plant_contact_frame(&n, &r_po).expect("frame");
            assert!(
                (r - rep.R_PC).norm() < 1e-6,
                "contact {i} frame {r} vs {}",
                rep.R_PC
            );
            assert!((r * rep.f_C_N - rep.f_P_N).norm() < 1e-9 * (1.0 + rep.f_P_N.norm()));
            checked += 1;
        }
        assert_eq!(checked, 3);
    }

    fn tiny(cols: &[&str], rows: &[Vec<f64>]) -> Recording {
        let mut r = Recording::new(cols.iter().map(|s| (*s).to_owned()).collect(), rows.len());
        for row in rows {
            r.push_row(row).expect("row");
        }
        r
    }

    #[test]
    fn missing_time_or_joints_is_a_clear_error() {
        let o = ReplayOptions::default();
        let e = page_html(&tiny(&["x"], &[vec![1.0]]), &o).expect_err("no time");
        assert!(e.to_string().contains("no `time` column"), "{e}");
        let e = page_html(&tiny(&["time"], &[vec![0.0]]), &o).expect_err("no q");
        assert!(e.to_string().contains("no joint angles"), "{e}");
        let mut cols = vec!["time".to_owned()];
        cols.extend((0..5).map(|i| format!("plant.q[{i}]")));
        let c: Vec<&str> = cols.iter().map(String::as_str).collect();
        let e = page_html(&tiny(&c, &[vec![0.0; 6]]), &o).expect_err("wrong size");
        assert!(
            e.to_string()
                .contains("plant.q[..] has 5 entries, 9 expected"),
            "{e}"
        );
    }

    fn q_cols() -> Vec<String> {
        let mut cols = vec!["time".to_owned()];
        cols.extend((0..9).map(|i| format!("plant.q[{i}]")));
        cols
    }

    #[test]
    fn non_finite_time_is_an_error_and_non_finite_q_a_marked_gap() {
        let o = ReplayOptions::default();
        let cols = q_cols();
        let c: Vec<&str> = cols.iter().map(String::as_str).collect();
        let q0 = HandModel::allegro(&HandConfig::paper_default(10.0))
            .expect("m")
            .nominal_q();
        let row = |t: f64, bad: bool| {
            let mut r = vec![t];
            r.extend(q0.iter().map(|x| if bad { f64::NAN } else { *x }));
            r
        };
        let e = page_html(&tiny(&c, &[row(0.0, false), row(f64::NAN, false)]), &o)
            .expect_err("nan time");
        assert!(e.to_string().contains("time is not finite in row 2"), "{e}");
        let e = page_html(&tiny(&c, &[row(0.1, false), row(0.1, false)]), &o)
            .expect_err("repeated time");
        assert!(e.to_string().contains("does not increase"), "{e}");
        let d = page_data(
            &tiny(&c, &[row(0.0, false), row(0.003, true), row(0.006, false)]),
            &o,
        )
        .expect("page");
        assert_eq!(d.frames.gap, vec![0, 1, 0]);
        assert!(d.gap_reasons[0].contains("joint angles not finite"));
        assert!(
            d.notes.iter().any(|n| n.contains("gap: joint angles")),
            "{:?}",
            d.notes
        );
        assert!(d.notes.iter().any(|n| n.contains("no object drawn")));
        // frame 1: all link points null, frames 0 and 2 finite
        let per = 3 * POINTS_PER_FINGER * 3;
        assert!(d.frames.links[per..2 * per].iter().all(Option::is_none));
        assert!(d.frames.links[..per].iter().all(Option::is_some));
    }

    /// A `grasp-runner hil` recording: `hand.q[0..16]` through the joint map; no
    /// object or contacts, said in the notes.
    #[test]
    fn hil_recordings_need_the_joint_map_and_draw_the_hand() {
        let mut cols = vec!["time".to_owned()];
        cols.extend((0..HAND_JOINTS).map(|j| format!("hand.q[{j}]")));
        cols.extend((0..6).map(|j| format!("controller.task_error[{j}]")));
        let c: Vec<&str> = cols.iter().map(String::as_str).collect();
        let rows: Vec<Vec<f64>> = (0..3)
            .map(|k| {
                let mut r = vec![0.003 * k as f64];
                r.extend((0..HAND_JOINTS).map(|j| 0.1 + 0.01 * j as f64));
                r.extend([0.001; 6]);
                r
            })
            .collect();
        let rec = tiny(&c, &rows);
        let e = page_data(&rec, &ReplayOptions::default()).expect_err("no map");
        assert!(e.to_string().contains("pass --joint-map"), "{e}");
        let map =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/hil/allegro_joint_map.toml");
        let o = ReplayOptions {
            joint_map: Some(map),
            ..ReplayOptions::default()
        };
        let d = page_data(&rec, &o).expect("page");
        assert_eq!(d.meta.n_contacts, 0);
        assert!(d.meta.object.is_none());
        assert!(d.frames.links.iter().all(Option::is_some));
        assert_eq!(d.curves.err.len(), 6);
        assert!(
            d.notes.iter().any(|n| n.contains("no object drawn")),
            "{:?}",
            d.notes
        );
    }

    /// The planned forces are drawn in the controller's contact frames of the run's
    /// `tangent_reference`: with `task_normal` the tangent t_x is the task frame's ρ_z
    /// (6) projected on each tangent plane, with `palm` the palm's z projected; the
    /// option, the overrides of a job and the command line all set it.
    #[test]
    fn planned_forces_follow_the_tangent_reference() {
        let s = Scenario::by_name("paper-sim").expect("scenario");
        let model = HandModel::allegro(&s.file.hand_config()).expect("model");
        let mut ws = model.workspace();
        model.forward_kinematics(&s.initial.q, &mut ws).expect("fk");
        let mut cols = q_cols();
        cols.extend((0..9).map(|i| format!("plant.p_fc[{i}]")));
        cols.extend((0..9).map(|i| format!("controller.planned_contact_forces[{i}]")));
        let c: Vec<&str> = cols.iter().map(String::as_str).collect();
        let mut row = vec![0.0];
        row.extend(s.initial.q.iter());
        for rep in &s.initial.reports {
            row.extend(rep.p_fc_F_m.iter());
        }
        for _ in 0..3 {
            row.extend([1.0, 0.5, 2.0]);
        }
        let rec = tiny(&c, &[row]);
        let tx_of = |o: &ReplayOptions| {
            let d = page_data(&rec, o).expect("page");
            let tx: Vec<f64> = d.frames.tx.expect("tx").into_iter().flatten().collect();
            assert_eq!(tx.len(), 9);
            tx
        };
        let p: Vec<Vector3<f64>> = ws.frames.iter().map(|f| f.p_t_P).collect();
        let rho_z = (p[2] - p[0]).cross(&(p[1] - p[0])).normalize();
        let rho_y = (p[0] - p[1]).normalize();
        // t_x: the primary axis a projected, the secondary b when |a·n| > 0.9
        let want = |a: Vector3<f64>, b: Vector3<f64>, i: usize| {
            let f = &ws.frames[i];
            let pc = f
                .X_PF
                .transform_point(&s.initial.reports[i].p_fc_F_m.into())
                .coords;
            let n = (pc - f.p_t_P).normalize();
            let a = if a.dot(&n).abs() > 0.9 { b } else { a };
            (a - n * a.dot(&n)).normalize()
        };
        let palm = tx_of(&ReplayOptions::default());
        let mut o = ReplayOptions {
            tangent_reference: TangentReference::TaskNormal,
            ..ReplayOptions::default()
        };
        let task = tx_of(&o);
        for i in 0..3 {
            let (a, b) = (want(Vector3::z(), Vector3::y(), i), want(rho_z, rho_y, i));
            for k in 0..3 {
                assert!((palm[3 * i + k] - a[k]).abs() < 1e-4, "palm {i}");
                assert!((task[3 * i + k] - b[k]).abs() < 1e-4, "task_normal {i}");
            }
            assert!((a - b).norm() > 0.1, "contact {i}: the rules agree here");
        }
        // a job's overrides, as names or values
        for v in ["task_normal", "1"] {
            let mut j = ReplayOptions::default();
            apply_controller_settings(&mut j, &[("tangent_reference".into(), v.into())]);
            assert_eq!(j.tangent_reference, TangentReference::TaskNormal, "{v}");
        }
        o.tangent_reference = TangentReference::Palm;
        apply_controller_settings(&mut o, &[("tangent_reference".into(), "wrist".into())]);
        assert_eq!(
            o.tangent_reference,
            TangentReference::Palm,
            "not an item: kept"
        );
        let e = cmd_replay(&["--tangent-reference".into(), "wrist".into()])
            .expect_err("not an item")
            .to_string();
        assert!(e.contains("--tangent-reference"), "{e}");
    }

    #[test]
    fn every_listed_option_is_handled_and_no_other() {
        for o in OPTIONS {
            let e = cmd_replay(&[(*o).to_owned()]).expect_err(o).to_string();
            assert!(e.contains("needs a value"), "{o}: {e}");
        }
        let e = cmd_replay(&["--nope".to_owned()])
            .expect_err("unknown")
            .to_string();
        assert!(e.contains("unknown option"), "{e}");
    }

    #[test]
    fn file_names_of_the_paper_job_give_law_and_epsilon() {
        let mut o = ReplayOptions::default();
        o.infer_from_file_name(Path::new("out/law2-proposed-eps1.5-no-slip.csv"))
            .expect("a valid name");
        assert_eq!((o.law, o.epsilon), (Some(LawKind::Proposed), Some(1.5)));
        let mut o = ReplayOptions::default();
        o.infer_from_file_name(Path::new("law1-conventional-gfo-friction-enforced.csv"))
            .expect("a valid name");
        assert_eq!((o.law, o.epsilon), (Some(LawKind::ConventionalGfo), None));
        let mut o = ReplayOptions::default();
        o.infer_from_file_name(Path::new("run.csv"))
            .expect("a valid name");
        assert_eq!((o.law, o.epsilon), (None, None));
    }

    #[test]
    fn beta_infinity_is_kept_as_inf_and_html_cannot_close_the_script() {
        assert_eq!(
            serde_json::to_string(&beta_json(f64::INFINITY)).expect("j"),
            "\"inf\""
        );
        assert_eq!(
            serde_json::to_string(&beta_json(f64::NAN)).expect("j"),
            "null"
        );
        assert_eq!(
            serde_json::to_string(&beta_json(0.123456)).expect("j"),
            "0.12346"
        );
        let cols = q_cols();
        let c: Vec<&str> = cols.iter().map(String::as_str).collect();
        let q0 = HandModel::allegro(&HandConfig::paper_default(10.0))
            .expect("m")
            .nominal_q();
        let mut r = vec![0.0];
        r.extend(q0);
        let o = ReplayOptions {
            title: Some("</script><b>x".into()),
            ..ReplayOptions::default()
        };
        let html = page_html(&tiny(&c, &[r]), &o).expect("page");
        assert_eq!(
            html.matches("</script>").count(),
            2,
            "only the two closing tags"
        );
        assert!(html.contains("&lt;/script&gt;&lt;b&gt;x"));
    }

    #[test]
    fn hostile_titles_stay_text() {
        let e = html_escape("</script><!-- \"a\" 'b' &amp; \u{1}\u{7f}");
        assert_eq!(
            e,
            "&lt;/script&gt;&lt;!-- &quot;a&quot; &apos;b&apos; &amp;amp; \u{1}\u{7f}"
        );
        assert!(!e.contains('<') && !e.contains('>') && !e.contains('"'));
        // plain text is unchanged (the page bytes of the jobs' titles)
        assert_eq!(
            html_escape("Replay: law2-proposed-no-slip.csv"),
            "Replay: law2-proposed-no-slip.csv"
        );
    }
}
