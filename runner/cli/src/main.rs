//! `grasp-runner`: co-simulate the BlindGraspController and HandObjectPlant FMUs
//! through the `fmi` crate.
//!
//! The command line is clap's (derive): one [`Command`] variant per subcommand,
//! each with its own `Args` struct and `--help`; a new subcommand is one more
//! variant and one more `match` arm in [`real_main`].
#![deny(clippy::unwrap_used)]

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use grasp_jobs::pair::{LoadedPair, RunSpec};
use grasp_jobs::paper::{self, PaperOptions, SummaryBuilder};
use grasp_law::LawKind;
use grasp_master::record::{RunCsv, Tee, check_output_dir};
use grasp_master::{Result, RunnerError};

mod config;
mod serve;

#[derive(Debug, Parser)]
#[command(
    name = "grasp-runner",
    version,
    about = "Co-simulation master for the BlindGraspController + HandObjectPlant FMUs",
    long_about = "Co-simulation master for the BlindGraspController + HandObjectPlant FMUs \
                  (FMI 3.0 Co-Simulation through the `fmi` crate; Gauss-Seidel, integer \
                  ticks t_k = k*T_s), and the hardware-in-the-loop runner.\n\n\
                  Default paths: --fmu-dir is $FMU_DIR if set, else target/fmu in the \
                  current directory if it exists, else target/fmu of the source tree this \
                  binary was built from; outputs are relative to the current directory.",
    propagate_version = true
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The paper job: Table I scenario for the three laws, both contact models;
    /// table, CSVs, summary and Fig. 6 / Fig. 7 style SVGs.
    Paper(PaperArgs),
    /// One co-simulation run; streams the recording to a CSV and prints its summary.
    #[command(long_about = RUN_LONG_ABOUT)]
    Run(RunArgs),
    /// Hardware in the loop: the controller FMU drives an Allegro Hand v4 over CAN
    /// (docs/hil.md).
    #[command(long_about = grasp_hil::cli::HIL_LONG_ABOUT)]
    Hil(grasp_hil::cli::HilArgs),
    /// Section IV-B on the real-size hand (scale 1, Table II, friction enforced):
    /// centroid and proposed on the thermos lid and the glasses case, rotation
    /// (r_psi = 0.1 rad) and translation (r_x = 0.01 m), a range of true mu on the
    /// glasses case; table, CSVs, summary.txt and fig9_errors_*.svg.
    Experiments(ExperimentsArgs),
    /// A replay page (self-contained HTML) of a recorded run.
    #[command(long_about = grasp_replay::USAGE)]
    Replay(ReplayArgs),
    /// The seeded search for palm frames (a scenario's `[paper_frame]`) under which
    /// its grasp is reachable; writes the accepted frames as JSON (docs/studies.md,
    /// study (h)).
    #[command(long_about = FRAMES_LONG_ABOUT)]
    Frames(FramesArgs),
    /// Writes a scenario as plain data for another physics engine (the MuJoCo plant of
    /// python/blindgrasp_mujoco): the hand's chains, the object, the initial grasp and
    /// forward-kinematics samples of the project's hand model, as JSON
    MujocoData(MujocoDataArgs),
    /// Runs for a long-lived client: one request per stdin line (JSON
    /// `{"args": [...]}` with `run`'s arguments, no --out), each answered on stdout
    /// (a JSON line, then the recording as little-endian f64); the FMUs stay loaded
    /// between requests
    #[command(long_about = SERVE_LONG_ABOUT)]
    Serve,
}

const SERVE_LONG_ABOUT: &str = "\
Runs for a long-lived client (the campaign's rust engine): reads one request per
line from stdin, JSON {\"args\": [...]} where args are exactly the arguments of
`grasp-runner run` (--out, --save-state and --resume are refused), runs it
without writing a file and answers on stdout with one JSON line

    {\"ok\": true, \"columns\": [...], \"rows\": N, \"wall_s\": x, \"load_s\": y}

followed by exactly N*len(columns) little-endian f64 values (row-major; the
values of `run`'s CSV, bit for bit), or {\"ok\": false, \"error\": \"...\"} where
`run` would fail (also for a bad request line, or one over 1 MiB; the server
goes on). End of input: exit 0. The FMUs are imported once per server and kept
loaded between requests. Logs go to stderr.";

/// `mujoco-data`'s options.
#[derive(Debug, Args)]
struct MujocoDataArgs {
    /// An embedded scenario name or a scenario file [default: paper-sim]
    #[arg(long, value_name = "NAME|FILE", default_value = "paper-sim")]
    scenario: String,
    /// Forward-kinematics samples at random joint angles (besides the initial grasp)
    #[arg(long, default_value_t = 20)]
    fk_samples: usize,
    /// Seed of those joint angles
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output JSON file, or `-` for stdout
    #[arg(long, value_name = "FILE.json|-", default_value = "-")]
    out: String,
}

const FRAMES_LONG_ABOUT: &str = "The seeded search for palm frames under which a scenario's \
grasp is reachable. The paper does not say where its frame P sits on the hand; a \
scenario's [paper_frame] places it. Each candidate draws a uniform rotation and a task \
centroid uniform in a cube (half-width --half-width x the hand's length scale) about the \
fingertips' centroid at the nominal joint angles, and is accepted when the scenario builds \
(IK reachable, every contact touching), every contact is on its fingertip's hemisphere \
(at least 0.1 rad inside its rim) and every joint is at least --min-joint-margin inside its limits. The same seed gives the \
same frames. Output: JSON with the accepted frames (rpy_rad, origin_in_palm_m, the grasp's \
joint angles and margins, gravity in the palm frame) and the counts of rejected candidates.";

#[derive(Debug, Args)]
struct FramesArgs {
    /// An embedded scenario name or a scenario file [default: paper-sim]
    #[arg(long, value_name = "NAME|FILE", default_value = "paper-sim")]
    scenario: String,
    /// Seed of the candidate stream
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Candidates drawn at most
    #[arg(long, default_value_t = 20_000)]
    samples: usize,
    /// Stop after this many accepted frames
    #[arg(long, default_value_t = 20)]
    keep: usize,
    /// Half-width of the cube of task centroids per unit of length scale [m]
    #[arg(long, value_name = "M", default_value_t = 0.05, value_parser = finite,
          allow_negative_numbers = true)]
    half_width: f64,
    /// Smallest accepted joint-limit margin [rad]
    #[arg(long, value_name = "RAD", default_value_t = 0.1, value_parser = finite,
          allow_negative_numbers = true)]
    min_joint_margin: f64,
    /// Output JSON file, or `-` for stdout
    #[arg(long, value_name = "FILE.json|-", default_value = "-")]
    out: String,
}

/// `experiments`' options.
#[derive(Debug, Args)]
struct ExperimentsArgs {
    /// Directory holding both FMUs [default: see `grasp-runner --help`]
    #[arg(long, value_name = "DIR")]
    fmu_dir: Option<PathBuf>,
    /// Output directory
    #[arg(long, value_name = "DIR", default_value = "out/experiments")]
    out: PathBuf,
    /// Duration of each run [s]
    #[arg(long, value_name = "S", default_value_t = 10.0)]
    t_end: f64,
    /// The r_x sweep of the translation task (glasses case, proposed law, Table II
    /// unchanged): comma-separated r_x values [m], or `none`; the table says for each
    /// whether it translates (held, final errors within v_p, v_o), the largest r_x
    /// that works, the first that fails and why (the controller's solver_status and,
    /// for a joint out of range, the joint) [default: 0.002,0.004,...,0.03]
    #[arg(long, value_name = "LIST")]
    rx_sweep: Option<String>,
}

/// `--rx-sweep`'s values [m]: finite, > 0; `none` = no sweep.
fn rx_sweep_values(s: &str) -> Result<Vec<f64>> {
    if s.trim() == "none" {
        return Ok(Vec::new());
    }
    s.split(',')
        .map(|v| match v.trim().parse::<f64>() {
            Ok(x) if x.is_finite() && x > 0.0 && x <= 1.0 => Ok(x),
            _ => Err(cfg_err(format!(
                "--rx-sweep: each value an r_x in (0, 1] m, comma-separated, or `none`; got `{v}`"
            ))),
        })
        .collect()
}

/// `replay`'s own options, passed through to its parser (see --help).
#[derive(Debug, Args)]
struct ReplayArgs {
    /// The recording CSV and the replay options
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "ARGS"
    )]
    args: Vec<String>,
}

/// `NAME=VALUE`.
fn assignment(s: &str) -> std::result::Result<(String, String), String> {
    grasp_master::input::parse_assignment(s).map_err(|e| e.to_string())
}

/// A finite number.
fn finite(s: &str) -> std::result::Result<f64, String> {
    let x: f64 = s.trim().parse().map_err(|_| format!("not a number: {s}"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("must be finite, got {s}"))
    }
}

/// A finite, positive number of seconds.
fn seconds(s: &str) -> std::result::Result<f64, String> {
    let x = finite(s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("must be > 0 s, got {s}"))
    }
}

/// μ: finite and > 0.
fn mu(s: &str) -> std::result::Result<f64, String> {
    let x = finite(s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("mu must be > 0, got {s}"))
    }
}

fn law(s: &str) -> std::result::Result<LawKind, String> {
    grasp_law::parse(s).map_err(|e| match e {
        RunnerError::Config(m) if m.starts_with("law must be") => m,
        e => e.to_string(),
    })
}

#[derive(Debug, Args)]
struct PaperArgs {
    /// Directory holding BlindGraspController.fmu and HandObjectPlant.fmu [default:
    /// see `grasp-runner --help`]
    #[arg(long, value_name = "DIR")]
    fmu_dir: Option<PathBuf>,
    /// Output directory (CSVs, summary.txt/csv, SVGs); checked before any run
    #[arg(long, value_name = "DIR", default_value = "out/paper")]
    out: PathBuf,
    /// End time [s]
    #[arg(long, value_name = "S", default_value = "15", value_parser = seconds)]
    t_end: f64,
    /// μ of the table and plots [default: the plant's published contact_mu: its `mu`
    /// parameter if >= 0, else its scenario's]
    #[arg(long, value_name = "MU", value_parser = mu)]
    mu: Option<f64>,
    /// The plant's scenario (built-in name or file path)
    #[arg(long, value_name = "NAME", default_value = "paper-sim")]
    scenario: String,
    /// Laws to run (0 centroid, 1 gfo, 2 proposed, or names)
    #[arg(long, value_name = "L,..", value_delimiter = ',', default_value = "0,1,2", value_parser = law)]
    laws: Vec<LawKind>,
    /// Contact models: off (bonded, the paper's method), on (real slip) or both
    #[arg(long, value_name = "off|on|both", default_value = "both")]
    friction: String,
    /// With law 2, extra runs with these friction margins ε, or `none` (Theorem 2's
    /// margin this plant needs: 1.5)
    #[arg(long, value_name = "E,..|none", default_value = "1.5")]
    margin_study: String,
    /// A controller FMU parameter (repeatable); the job already sets
    /// joint_limit_tolerance=-1 (the paper's model has no joint limits)
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = assignment)]
    sets: Vec<(String, String)>,
    /// A plant FMU parameter (repeatable)
    #[arg(long = "plant-set", value_name = "NAME=VALUE", value_parser = assignment)]
    plant_sets: Vec<(String, String)>,
}

const RUN_LONG_ABOUT: &str = "\
One co-simulation run of the two FMUs. The recording is streamed to --out as CSV
while the run goes (memory does not grow with --t-end); `--out none` keeps only
the summary. The output path is checked (and the file created) before the run.

--set sets a controller FMU parameter, --plant-set a plant FMU parameter, by name
(arrays: comma-separated, one value is broadcast). Unknown names and bad values
are refused with the FMU's own reason.

CONFIG FILE (--config FILE): TOML; unknown keys, duplicate keys or sections and
other nesting are refused. Top-level keys are the options of this
command without the dashes (`-` may be written `_`): fmu_dir, controller (or
controller_fmu), plant (or plant_fmu), law, scenario, friction_enforced, t_end,
out, mu. A [controller] and a [plant] section set FMU parameters by name (with a
section, give the FMU's path as controller_fmu / plant_fmu). Command-line values
override the file. Example:

    law = \"proposed\"            # or 2
    scenario = \"paper-sim\"
    friction_enforced = false
    t_end = 15.0
    out = \"out/run.csv\"

    [controller]
    Kf = 10.0
    Kp = [10.02, 10.02, 10.02, 10.02, 10.02, 10.02]

    [plant]
    mu = 0.9
";

#[derive(Debug, Args)]
#[command(long_about = RUN_LONG_ABOUT)]
struct RunArgs {
    /// Config file (format: see --help)
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Directory holding both FMUs [default: see `grasp-runner --help`]
    #[arg(long, value_name = "DIR")]
    fmu_dir: Option<PathBuf>,
    /// The controller FMU (instead of --fmu-dir)
    #[arg(long, value_name = "FMU")]
    controller: Option<PathBuf>,
    /// The plant FMU (instead of --fmu-dir)
    #[arg(long, value_name = "FMU")]
    plant: Option<PathBuf>,
    /// Law: 0/conventional-centroid, 1/conventional-gfo, 2/proposed [default: the FMU's]
    #[arg(long, value_name = "N|NAME")]
    law: Option<String>,
    /// The plant's scenario (built-in name or file path) [default: the FMU's]
    #[arg(long, value_name = "NAME")]
    scenario: Option<String>,
    /// The plant's contact model: false = bonded (the paper's method), true = real slip
    #[arg(long, value_name = "true|false")]
    friction_enforced: Option<String>,
    /// End time [s] [default: 15]
    #[arg(long, value_name = "S")]
    t_end: Option<String>,
    /// Recording CSV, or `none` [default: out/run.csv]
    #[arg(long, value_name = "FILE.csv|none")]
    out: Option<String>,
    /// μ of the summary [default: the plant's `mu` parameter if >= 0, else 0.9]
    #[arg(long, value_name = "MU")]
    mu: Option<String>,
    /// A controller FMU parameter (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = assignment)]
    sets: Vec<(String, String)>,
    /// A plant FMU parameter (repeatable)
    #[arg(long = "plant-set", value_name = "NAME=VALUE", value_parser = assignment)]
    plant_sets: Vec<(String, String)>,
    /// Save both FMUs' states to DIR at the tick --at and end the run there
    /// (docs/runner.md, "Resume in another process")
    #[arg(long, value_name = "DIR", requires = "at")]
    save_state: Option<PathBuf>,
    /// The time of the tick at which --save-state saves (on the tick grid, after
    /// t0, at most t_end)
    #[arg(long, value_name = "T", requires = "save_state", value_parser = finite)]
    at: Option<f64>,
    /// Continue a run from the states saved in DIR (give the same options as the
    /// run that saved them); the recording starts at the saved tick
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// How the FMUs are coupled: `arrays` (q, tau, ... through the arrays
    /// interface) or `bus` (the hand's and the controller's CAN frames through
    /// their CAN bus terminals, docs/runner.md) [default: arrays]
    #[arg(long, value_name = "arrays|bus")]
    coupling: Option<String>,
    /// With --coupling bus: a joint-mapping file (docs/hil.md), set as
    /// `bus_joint_map` on both FMUs [default: the FMUs' own, the paper-sim map]
    #[arg(long, value_name = "FILE")]
    joint_map: Option<PathBuf>,
    /// A tactile measurement perturbation of the controller's p_fc: the table of
    /// the campaign's tactile model (layout: grasp_master::tactile; made by
    /// TactileModel.table in python/blindgrasp_campaign/tactile.py)
    #[arg(long, value_name = "FILE", conflicts_with_all = ["save_state", "resume"])]
    tactile_table: Option<PathBuf>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if !matches!(cli.command, Command::Hil(_)) {
        // `grasp-runner run ... | head -1`: a closed stdout ends the process quietly
        // by SIGPIPE (status 141 in a shell), as a filter's should, instead of a panic
        // in `println!` (the HIL runner keeps Rust's default: it must stop the hand);
        // Windows has no SIGPIPE (a closed pipe is a write error there)
        #[cfg(unix)]
        let _ = signal_hook::flag::register_conditional_default(
            signal_hook::consts::SIGPIPE,
            std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true)),
        );
    }
    match real_main(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("grasp-runner: error: {e}");
            match e {
                // 128 + the signal number, as a shell reports a process it ended
                RunnerError::Interrupted { signal, .. } => {
                    ExitCode::from(128u8.saturating_add(signal.clamp(0, 127) as u8))
                }
                _ => ExitCode::FAILURE,
            }
        }
    }
}

fn real_main(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Paper(a) => cmd_paper(a).map(|()| ExitCode::SUCCESS),
        Command::Run(a) => cmd_run(a).map(|()| ExitCode::SUCCESS),
        Command::Hil(a) => grasp_hil::cli::cmd_hil(a).map(ExitCode::from),
        Command::Experiments(a) => cmd_experiments(a).map(|()| ExitCode::SUCCESS),
        Command::Replay(a) => grasp_replay::cmd_replay(&a.args).map(|()| ExitCode::SUCCESS),
        Command::Frames(a) => cmd_frames(a).map(|()| ExitCode::SUCCESS),
        Command::MujocoData(a) => cmd_mujoco_data(a).map(|()| ExitCode::SUCCESS),
        Command::Serve => serve::cmd_serve().map(|()| ExitCode::SUCCESS),
    }
}

fn cmd_mujoco_data(a: MujocoDataArgs) -> Result<()> {
    use hand_object_plant::Scenario;
    let plant_err = |e: hand_object_plant::PlantError| cfg_err(e.to_string());
    if a.fk_samples > 100_000 {
        return Err(cfg_err(format!(
            "--fk-samples: at most 100000, got {}",
            a.fk_samples
        )));
    }
    let (text, label) = grasp_replay::scenario::scenario_text(&a.scenario)?;
    let sc = Scenario::from_toml(&text, &label).map_err(plant_err)?;
    let data =
        hand_object_plant::export::scene_export(&sc, a.fk_samples, a.seed).map_err(plant_err)?;
    let json = serde_json::to_string_pretty(&data)
        .map_err(|e| cfg_err(format!("mujoco-data: JSON: {e}")))?;
    write_json_out(&a.out, json)
}

/// `json` to stdout (`-`) or to the file `out`.
fn write_json_out(out: &str, json: String) -> Result<()> {
    if out == "-" {
        println!("{json}");
        Ok(())
    } else {
        std::fs::write(out, json + "\n").map_err(|e| cfg_err(format!("--out {out}: {e}")))
    }
}

fn cmd_frames(a: FramesArgs) -> Result<()> {
    use hand_object_plant::ScenarioFile;
    use hand_object_plant::frames::{FrameSearch, search_paper_frames};
    let plant_err = |e: hand_object_plant::PlantError| cfg_err(e.to_string());
    // a built-in name or a file, resolved as the plant FMU resolves its `scenario`
    let (text, label) = grasp_replay::scenario::scenario_text(&a.scenario)?;
    let file = ScenarioFile::parse(&text, &label).map_err(plant_err)?;
    if a.half_width <= 0.0 {
        return Err(cfg_err(format!(
            "--half-width: must be > 0, got {}",
            a.half_width
        )));
    }
    if a.min_joint_margin < 0.0 {
        return Err(cfg_err(format!(
            "--min-joint-margin: must be >= 0, got {}",
            a.min_joint_margin
        )));
    }
    let opts = FrameSearch {
        seed: a.seed,
        samples: a.samples,
        keep: a.keep,
        half_width_per_length_scale_m: a.half_width,
        min_joint_margin_rad: a.min_joint_margin,
        ..FrameSearch::default()
    };
    let report = search_paper_frames(&file, &opts).map_err(plant_err)?;
    let json =
        serde_json::to_string_pretty(&report).map_err(|e| cfg_err(format!("frames: JSON: {e}")))?;
    eprintln!(
        "frames: {} accepted of {} candidates ({} not reachable, {} off a hemisphere or near a joint limit)",
        report.frames.len(),
        report.candidates_drawn,
        report.rejected_unbuilt,
        report.rejected_grasp
    );
    write_json_out(&a.out, json)
}

fn cfg_err(what: impl Into<String>) -> RunnerError {
    RunnerError::Config(what.into())
}

fn cmd_paper(a: PaperArgs) -> Result<()> {
    let fmu_dir = a.fmu_dir.unwrap_or_else(grasp_master::default_fmu_dir);
    let mut o = PaperOptions::new(fmu_dir, a.out);
    o.t_end = a.t_end;
    o.mu = a.mu;
    o.scenario = Some(a.scenario);
    o.laws = a.laws;
    o.friction = match a.friction.as_str() {
        "off" | "false" => vec![false],
        "on" | "true" => vec![true],
        "both" => vec![false, true],
        v => return Err(cfg_err(format!("--friction off|on|both, got {v}"))),
    };
    o.margin_study = if a.margin_study == "none" {
        Vec::new()
    } else {
        a.margin_study
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|e| e.is_finite() && *e >= 0.0)
                    .ok_or_else(|| {
                        cfg_err(format!(
                            "--margin-study: epsilon values >= 0 or `none`, got {x:?}"
                        ))
                    })
            })
            .collect::<Result<_>>()?
    };
    o.controller_overrides.extend(a.sets);
    o.plant_overrides.extend(a.plant_sets);
    // every output path is checked before the first run
    check_output_dir(&o.out_dir)?;
    let (_, table) = paper::paper_job(&o)?;
    print!("{table}");
    println!(
        "\nwrote CSVs, summary.txt/csv and SVG figures to {}",
        o.out_dir.display()
    );
    Ok(())
}

fn cmd_experiments(a: ExperimentsArgs) -> Result<()> {
    use grasp_jobs::experiments::{ExperimentOptions, experiments_job};
    if !(a.t_end.is_finite() && a.t_end > 0.0) {
        return Err(cfg_err(format!(
            "--t-end: a duration > 0 s, got {}",
            a.t_end
        )));
    }
    let fmu_dir = a.fmu_dir.unwrap_or_else(grasp_master::default_fmu_dir);
    let mut o = ExperimentOptions::new(fmu_dir, a.out);
    o.t_end = a.t_end;
    if let Some(v) = &a.rx_sweep {
        o.rx_sweep = rx_sweep_values(v)?;
    }
    check_output_dir(&o.out_dir)?;
    let (_, table) = experiments_job(&o)?;
    print!("{table}");
    println!(
        "\nwrote CSVs, summary.txt and SVG figures to {}",
        o.out_dir.display()
    );
    Ok(())
}

fn boolean(flag: &str, s: &str) -> Result<bool> {
    grasp_fmi::fmu3::parse_bool_text(s)
        .ok_or_else(|| cfg_err(format!("{flag}: not a boolean: {s}")))
}

fn tactile_bytes(p: &std::path::Path) -> Result<Vec<u8>> {
    let max = grasp_master::tactile::MAX_TACTILE_TABLE_BYTES;
    grasp_master::input::read_bytes_checked(p, "tactile table", max)
}

/// `run`'s options resolved (the config file, then the command line): the run and
/// what `run` does around it. Shared by `run` and `serve` (one request = one `run`'s
/// arguments).
pub(crate) struct RunPlan {
    pub(crate) spec: RunSpec,
    /// `--out` / `out` if given (`run`'s default: out/run.csv).
    pub(crate) out: Option<String>,
    mu: Option<f64>,
    save_state: Option<PathBuf>,
    at: Option<f64>,
    resume: Option<PathBuf>,
    /// `--tactile-table`'s bytes (parsed once the FMUs are loaded: the layout has no
    /// header, the contact count is the hand's)
    tactile: Option<Vec<u8>>,
}

/// Every option of `run` checked and applied to a [`RunSpec`] (nothing runs, no
/// file is written; the config file and a joint map are read).
pub(crate) fn run_plan(a: RunArgs) -> Result<RunPlan> {
    let mut spec = RunSpec::new(&grasp_master::default_fmu_dir());
    let mut out: Option<String> = None;
    let mut mu_opt: Option<f64> = None;
    // (section, key, value): the config file first, then the command line
    let mut entries: Vec<(String, String, String)> = Vec::new();
    if let Some(p) = &a.config {
        let text = config::read_config_file(p)?;
        entries.extend(
            config::parse(&text)
                .map_err(|e| match e {
                    RunnerError::Config(m) => cfg_err(format!("{}: {m}", p.display())),
                    e => e,
                })?
                .into_iter()
                .map(|e| (e.section, e.key.replace('-', "_"), e.value)),
        );
    }
    let top = |k: &str, v: &Option<String>| v.clone().map(|v| (String::new(), k.to_owned(), v));
    let path = |p: &Option<PathBuf>| p.as_ref().map(|p| p.display().to_string());
    entries.extend(
        [
            top("fmu_dir", &path(&a.fmu_dir)),
            top("controller", &path(&a.controller)),
            top("plant", &path(&a.plant)),
            top("law", &a.law),
            top("scenario", &a.scenario),
            top("friction_enforced", &a.friction_enforced),
            top("t_end", &a.t_end),
            top("out", &a.out),
            top("mu", &a.mu),
        ]
        .into_iter()
        .flatten(),
    );
    entries.extend(
        a.sets
            .into_iter()
            .map(|(k, v)| ("controller".to_owned(), k, v)),
    );
    entries.extend(
        a.plant_sets
            .into_iter()
            .map(|(k, v)| ("plant".to_owned(), k, v)),
    );
    for (section, key, value) in entries {
        match (section.as_str(), key.as_str()) {
            ("", "fmu_dir") => {
                let d = PathBuf::from(&value);
                spec.controller_fmu = d.join(grasp_fmi::CONTROLLER_FMU);
                spec.plant_fmu = d.join(grasp_fmi::PLANT_FMU);
            }
            ("", "controller" | "controller_fmu") => spec.controller_fmu = value.into(),
            ("", "plant" | "plant_fmu") => spec.plant_fmu = value.into(),
            ("", "law") => spec.law = Some(law(&value).map_err(|e| cfg_err(format!("law: {e}")))?),
            ("", "scenario") => spec.scenario = Some(value),
            ("", "friction_enforced") => {
                spec.friction_enforced = Some(boolean("friction_enforced", &value)?)
            }
            ("", "t_end") => {
                spec.t_end = seconds(&value).map_err(|e| cfg_err(format!("t_end: {e}")))?
            }
            ("", "out") => out = Some(value),
            ("", "mu") => mu_opt = Some(mu(&value).map_err(|e| cfg_err(format!("mu: {e}")))?),
            ("controller", _) => spec.controller_overrides.push((key, value)),
            ("plant", _) => spec.plant_overrides.push((key, value)),
            (s, k) => return Err(cfg_err(format!("unknown setting [{s}] {k}"))),
        }
    }
    if let Some(c) = &a.coupling {
        spec.coupling = c.parse()?;
    }
    if spec.coupling == grasp_fmi::Coupling::Bus && (a.save_state.is_some() || a.resume.is_some()) {
        return Err(cfg_err(
            "--coupling bus: --save-state and --resume are not supported (the bus loop has no \
             checkpoint)",
        ));
    }
    if let Some(p) = &a.joint_map {
        if spec.coupling != grasp_fmi::Coupling::Bus {
            return Err(cfg_err(
                "--joint-map is the bus coupling's: give --coupling bus".to_owned(),
            ));
        }
        spec.joint_map = Some(grasp_master::input::read_text_checked(
            p,
            "joint map",
            1 << 20,
        )?);
    }
    let tactile = a.tactile_table.as_deref().map(tactile_bytes).transpose()?;
    Ok(RunPlan {
        spec,
        out,
        mu: mu_opt,
        save_state: a.save_state,
        at: a.at,
        resume: a.resume,
        tactile,
    })
}

impl RunPlan {
    /// The saved states and the save directory, checked before anything runs.
    pub(crate) fn checkpoint(&self) -> Result<grasp_jobs::resume::RunCheckpoint> {
        grasp_jobs::resume::RunCheckpoint::new(
            &self.spec,
            self.resume.as_deref(),
            self.save_state.as_deref().zip(self.at),
        )
    }

    /// Checks the FMUs (FMI 3.0) and the scenario, loads the pair and makes the
    /// summary of the run (its μ: `mu`, else the plant's, else the scenario's).
    pub(crate) fn load(&self) -> Result<(LoadedPair, SummaryBuilder, f64)> {
        let spec = &self.spec;
        // `run` imports FMI 3.0: an FMI 2.0 build is named as such, not a schema error
        grasp_fmi::archive::require_fmi3(&spec.controller_fmu, "--controller")?;
        grasp_fmi::archive::require_fmi3(&spec.plant_fmu, "--plant")?;
        // a scenario path goes through the plant's checked reader before the FMUs load
        if let Some(s) = &spec.scenario {
            grasp_replay::scenario::scenario_text(s)?;
        }
        let mut pair = LoadedPair::load(spec)?;
        if let Some(b) = &self.tactile {
            let table =
                grasp_master::tactile::TactileTable::from_bytes_for_contacts(b, pair.n_contacts());
            pair.set_tactile(table?)?;
        }
        let mu_v = match self.mu {
            Some(m) => m,
            None => {
                // the plant's rule (its `mu` parameter if >= 0, else the scenario's),
                // checked against what the plant publishes once it is initialised
                let m = match plant_mu_parameter(&spec.plant_overrides) {
                    Some(m) => m,
                    None => grasp_jobs::experiments::scenario_mu(
                        spec.scenario.as_deref().unwrap_or("paper-sim"),
                    )
                    .unwrap_or(paper::PAPER_MU),
                };
                pair.expect_plant_mu(m);
                m
            }
        };
        // the controller's friction settings of this run (its law, its settings, else
        // the FMU's defaults): Theorem 2's eps0 in the summary
        let friction = grasp_jobs::slip::ControllerFriction::from_settings(
            spec.law.unwrap_or(grasp_law::LawKind::Proposed),
            &spec.controller_overrides,
        )
        .ok();
        Ok((pair, SummaryBuilder::with_friction(mu_v, friction), mu_v))
    }
}

/// The plant's `mu` parameter as `--plant-set` gives it (the last one), if it is a
/// number >= 0 (the plant's override of its scenario's μ; below 0: the scenario's).
fn plant_mu_parameter(overrides: &[(String, String)]) -> Option<f64> {
    let (_, v) = overrides.iter().rev().find(|(k, _)| k == "mu")?;
    v.trim().parse::<f64>().ok().filter(|m| *m >= 0.0)
}

fn cmd_run(a: RunArgs) -> Result<()> {
    let plan = run_plan(a)?;
    let out = plan.out.clone().unwrap_or_else(|| "out/run.csv".to_owned());
    // saved states and the save directory are checked before anything runs
    let mut checkpoint = plan.checkpoint()?;
    // the output file is created before anything runs (a bad path costs no run)
    let mut csv = if out == "none" {
        None
    } else {
        Some(RunCsv::create(std::path::Path::new(&out))?)
    };
    let (pair, mut summary, mu_v) = plan.load()?;
    let (failure, wall) = match csv.as_mut() {
        Some(c) => pair.run_segment_into(&mut Tee(c, &mut summary), &mut checkpoint)?,
        None => pair.run_segment_into(&mut summary, &mut checkpoint)?,
    };
    if let Some(m) = checkpoint.resumed_from() {
        println!(
            "resumed at tick {} (t = {} s) from {}",
            m.tick,
            m.time,
            plan.resume
                .as_ref()
                .map_or(String::new(), |d| d.display().to_string())
        );
    }
    if let (Some(m), Some(d)) = (&checkpoint.saved, &plan.save_state) {
        println!(
            "saved the FMU states at tick {} (t = {} s) to {}; continue with --resume {}",
            m.tick,
            m.time,
            d.display(),
            d.display()
        );
    }
    let rows = summary.rows();
    let written = csv.as_ref().map_or("(not written)".to_owned(), |c| {
        c.path().display().to_string()
    });
    if let Some(e) = failure {
        println!("{rows} ticks in {wall:.3} s wall -> {written} (run stopped early)");
        return Err(e);
    }
    // complete: `<out>.partial` becomes `<out>`
    let written = match csv {
        Some(c) => c.commit()?.display().to_string(),
        None => written,
    };
    let s = summary.summary()?;
    println!("{rows} ticks in {wall:.3} s wall -> {written}");
    for (i, c) in s.contacts.iter().enumerate() {
        let tension = if c.tension_ticks > 0 {
            format!(
                ", tension (beta = inf) {:.3} s ({} tick(s))",
                c.tension_time, c.tension_ticks
            )
        } else {
            String::new()
        };
        println!(
            "contact {}: max beta {:.4} (mu {mu_v}), {:.3} s above mu (beta > mu (1 + {})), \
             > 1.01 mu {:.3} s, > 1.05 mu {:.3} s, > mu raw {:.3} s, max excess {}{tension}{}",
            i + 1,
            c.max_beta,
            c.time_above_mu,
            grasp_jobs::slip::SLIP_TOLERANCE,
            c.time_above_graded[1],
            c.time_above_graded[2],
            c.time_above_mu_raw,
            c.max_excess
                .map_or("NaN".to_owned(), |x| format!("{x:+.4}")),
            if c.lost_at_end {
                ", lost at the end"
            } else {
                ""
            }
        );
    }
    println!(
        "slipped: {}; stable: {}{}",
        if s.slip.slipped() { "yes" } else { "no" },
        if s.slip.stable(true) { "yes" } else { "no" },
        if s.slip.bounded {
            String::new()
        } else {
            format!(" ({})", s.slip.unbounded_why)
        }
    );
    println!("{}", paper::theorem2_line(&s.slip));
    if let Some(t) = s.dropped_at {
        println!(
            "object dropped: a contact lost from t = {t:.3} s to the end; object displacement {:.3e} m",
            s.final_object_displacement
        );
    } else {
        println!(
            "final |e_p| {:.3e} m, |e_o| {:.3e} rad, object displacement {:.3e} m",
            s.final_position_error, s.final_orientation_error, s.final_object_displacement
        );
    }
    grasp_jobs::experiments::check_histogram(&summary.status_histogram())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn every_subcommand_has_help() {
        for sub in ["paper", "run", "hil"] {
            let e = Cli::try_parse_from(["grasp-runner", sub, "--help"]).unwrap_err();
            assert_eq!(e.kind(), clap::error::ErrorKind::DisplayHelp, "{sub}");
        }
        let help = Cli::command()
            .find_subcommand_mut("run")
            .unwrap()
            .render_long_help()
            .to_string();
        assert!(help.contains("CONFIG FILE"), "{help}");
    }

    #[test]
    fn bad_numbers_are_refused_at_parse_time() {
        for args in [
            ["grasp-runner", "paper", "--mu", "nan"],
            ["grasp-runner", "paper", "--mu", "-1"],
            ["grasp-runner", "paper", "--t-end", "inf"],
            ["grasp-runner", "paper", "--laws", "7"],
        ] {
            assert!(Cli::try_parse_from(args).is_err(), "{args:?}");
        }
    }

    mod option_cases {
        include!("../tests/common/option_cases.rs");
    }

    /// Issue 24, item 3: every option of every subcommand (clap's own list, and
    /// `replay`'s) has a case in the option walk's table (run by
    /// `tests/option_walk.rs`), and every case names an option that exists.
    #[test]
    fn every_option_of_every_subcommand_has_a_case_in_the_walk() {
        let mut options = Vec::new();
        for sub in Cli::command().get_subcommands() {
            let name = sub.get_name().to_owned();
            for a in sub.get_arguments() {
                if matches!(a.get_id().as_str(), "help" | "version") || a.is_positional() {
                    continue;
                }
                let long = a.get_long().expect("every option has a long name");
                options.push((name.clone(), format!("--{long}")));
            }
        }
        for o in grasp_replay::OPTIONS {
            options.push(("replay".to_owned(), (*o).to_owned()));
        }
        let cases: Vec<(String, String)> = option_cases::CASES
            .iter()
            .map(|(s, o, _, _)| ((*s).to_owned(), (*o).to_owned()))
            .collect();
        let missing: Vec<_> = options.iter().filter(|o| !cases.contains(o)).collect();
        assert!(
            missing.is_empty(),
            "options without a case in runner/cli/tests/common/option_cases.rs: {missing:?}"
        );
        let stale: Vec<_> = cases.iter().filter(|c| !options.contains(c)).collect();
        assert!(
            stale.is_empty(),
            "cases of options that do not exist: {stale:?}"
        );
        for (sub, opt, argv, _) in option_cases::CASES {
            assert_eq!(
                argv.first(),
                Some(sub),
                "{sub} {opt}: argv of another subcommand"
            );
            assert!(
                argv.contains(opt),
                "{sub} {opt}: the case does not use the option"
            );
        }
    }
}
