//! `grasp-runner`: co-simulate the BlindGraspController and HandObjectPlant FMUs
//! through the `fmi` crate.
#![deny(clippy::unwrap_used)]

use std::path::PathBuf;
use std::process::ExitCode;

use grasp_runner::config;
use grasp_runner::paper::{self, PaperOptions, RunSpec, Summary};
use grasp_runner::{Result, RunnerError};

const USAGE_HEAD: &str = "\
grasp-runner: co-simulation master for the BlindGraspController + HandObjectPlant FMUs
(FMI 3.0 Co-Simulation through the `fmi` crate; Gauss-Seidel, integer ticks t_k = k*T_s)

USAGE:
  grasp-runner paper [--fmu-dir DIR] [--out DIR] [--t-end S] [--mu MU] [--scenario NAME]
                     [--laws 0,1,2] [--friction off|on|both] [--margin-study E,...|none]
                     [--set NAME=VALUE]... [--plant-set NAME=VALUE]...
      The paper scenario for the three laws, friction_enforced false and true:
      prints the table (per law and contact: max beta vs mu, time above mu, final
      position/orientation error, final object displacement), writes one CSV per run,
      summary.{txt,csv}, fig6_errors*.svg and fig7_beta*.svg to --out. With law 2,
      also runs the proposed law with each --margin-study epsilon (default 1.5:
      Theorem 2's margin that this plant needs).
      Defaults: --fmu-dir target/fmu --out out/paper --t-end 15 --scenario paper-sim;
      mu from --mu, else the plant's `mu` parameter if >= 0, else 0.9 (Table I);
      the controller's joint-range check off (--set joint_limit_tolerance=-1: the
      paper's model has no joint limits).

  grasp-runner run [--config FILE] [--fmu-dir DIR | --controller FMU --plant FMU]
                   [--law N|NAME] [--scenario NAME] [--friction-enforced true|false]
                   [--t-end S] [--out FILE.csv] [--mu MU]
                   [--set NAME=VALUE]... [--plant-set NAME=VALUE]...
      One run; writes the recording as CSV (default out/run.csv; `--out none`: kept in
      memory only) and prints its summary.
      --set sets a controller parameter, --plant-set a plant parameter (arrays:
      comma-separated, one value is broadcast). Command-line values override --config.

";

const USAGE_TAIL: &str = "
  grasp-runner help
";

fn usage() -> String {
    format!(
        "{USAGE_HEAD}{}{}{USAGE_TAIL}",
        grasp_runner::hil_cli::USAGE,
        grasp_runner::replay::USAGE
    )
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match real_main(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("grasp-runner: error: {e}");
            ExitCode::FAILURE
        }
    }
}

struct Args<'a> {
    rest: std::slice::Iter<'a, String>,
}

impl<'a> Args<'a> {
    fn value(&mut self, flag: &str) -> Result<&'a str> {
        self.rest
            .next()
            .map(String::as_str)
            .ok_or_else(|| RunnerError::Config(format!("{flag} needs a value")))
    }
}

fn num(flag: &str, s: &str) -> Result<f64> {
    s.parse()
        .map_err(|_| RunnerError::Config(format!("{flag}: not a number: {s}")))
}

fn boolean(flag: &str, s: &str) -> Result<bool> {
    grasp_runner::fmu3::parse_bool_text(s)
        .ok_or_else(|| RunnerError::Config(format!("{flag}: not a boolean: {s}")))
}

fn real_main(argv: &[String]) -> Result<()> {
    let Some((cmd, rest)) = argv.split_first() else {
        print!("{}", usage());
        return Ok(());
    };
    let mut a = Args { rest: rest.iter() };
    match cmd.as_str() {
        "paper" => cmd_paper(&mut a),
        "run" => cmd_run(&mut a),
        "hil" => {
            let code = grasp_runner::hil_cli::cmd_hil(rest)?;
            if code != 0 {
                std::process::exit(i32::from(code));
            }
            Ok(())
        }
        "replay" => grasp_runner::replay::cmd_replay(rest),
        "help" | "-h" | "--help" => {
            print!("{}", usage());
            Ok(())
        }
        other => Err(RunnerError::Config(format!(
            "unknown command `{other}`\n\n{}",
            usage()
        ))),
    }
}

fn cmd_paper(a: &mut Args) -> Result<()> {
    let mut o = PaperOptions::new(PathBuf::from("target/fmu"), PathBuf::from("out/paper"));
    while let Some(flag) = a.rest.next() {
        match flag.as_str() {
            "--fmu-dir" => o.fmu_dir = a.value(flag)?.into(),
            "--out" => o.out_dir = a.value(flag)?.into(),
            "--t-end" => o.t_end = num(flag, a.value(flag)?)?,
            "--mu" => o.mu = Some(num(flag, a.value(flag)?)?),
            "--scenario" => o.scenario = Some(a.value(flag)?.to_owned()),
            "--laws" => {
                o.laws = a
                    .value(flag)?
                    .split(',')
                    .map(paper::parse_law)
                    .collect::<Result<_>>()?
            }
            "--margin-study" => {
                let v = a.value(flag)?;
                o.margin_study = if v == "none" {
                    Vec::new()
                } else {
                    v.split(',')
                        .map(|x| {
                            x.parse::<f64>()
                                .ok()
                                .filter(|e| e.is_finite() && *e >= 0.0)
                                .ok_or_else(|| {
                                    RunnerError::Config(format!(
                                        "--margin-study: epsilon values >= 0 or `none`, got {x:?}"
                                    ))
                                })
                        })
                        .collect::<Result<_>>()?
                };
            }
            "--friction" => {
                o.friction = match a.value(flag)? {
                    "off" | "false" => vec![false],
                    "on" | "true" => vec![true],
                    "both" => vec![false, true],
                    v => {
                        return Err(RunnerError::Config(format!(
                            "--friction off|on|both, got {v}"
                        )));
                    }
                }
            }
            "--set" => o
                .controller_overrides
                .push(config::parse_assignment(a.value(flag)?)?),
            "--plant-set" => o
                .plant_overrides
                .push(config::parse_assignment(a.value(flag)?)?),
            f => {
                return Err(RunnerError::Config(format!(
                    "paper: unknown option {f}\n\n{}",
                    usage()
                )));
            }
        }
    }
    let (_, table) = paper::paper_job(&o)?;
    print!("{table}");
    println!(
        "\nwrote CSVs, summary.txt/csv and SVG figures to {}",
        o.out_dir.display()
    );
    Ok(())
}

fn cmd_run(a: &mut Args) -> Result<()> {
    let mut spec = RunSpec::new(&PathBuf::from("target/fmu"));
    let mut out = PathBuf::from("out/run.csv");
    let mut mu: Option<f64> = None;
    // command-line settings, applied after the config file
    let mut cli: Vec<(String, String, String)> = Vec::new();
    let mut config_file: Option<PathBuf> = None;
    while let Some(flag) = a.rest.next() {
        let f = flag.as_str();
        match f {
            "--config" => config_file = Some(a.value(f)?.into()),
            "--fmu-dir"
            | "--controller"
            | "--plant"
            | "--law"
            | "--scenario"
            | "--friction-enforced"
            | "--t-end"
            | "--out"
            | "--mu" => {
                let key = f.trim_start_matches("--").replace('-', "_");
                cli.push((String::new(), key, a.value(f)?.to_owned()));
            }
            "--set" => {
                let (k, v) = config::parse_assignment(a.value(f)?)?;
                cli.push(("controller".into(), k, v));
            }
            "--plant-set" => {
                let (k, v) = config::parse_assignment(a.value(f)?)?;
                cli.push(("plant".into(), k, v));
            }
            other => {
                return Err(RunnerError::Config(format!(
                    "run: unknown option {other}\n\n{}",
                    usage()
                )));
            }
        }
    }
    let mut entries: Vec<(String, String, String)> = Vec::new();
    if let Some(p) = &config_file {
        let text = std::fs::read_to_string(p)?;
        entries.extend(
            config::parse(&text)?
                .into_iter()
                .map(|e| (e.section, e.key, e.value)),
        );
    }
    entries.extend(cli);
    for (section, key, value) in entries {
        match (section.as_str(), key.as_str()) {
            ("", "fmu_dir") => {
                let d = PathBuf::from(&value);
                spec.controller_fmu = d.join(paper::CONTROLLER_FMU);
                spec.plant_fmu = d.join(paper::PLANT_FMU);
            }
            ("", "controller" | "controller_fmu") => spec.controller_fmu = value.into(),
            ("", "plant" | "plant_fmu") => spec.plant_fmu = value.into(),
            ("", "law") => spec.law = Some(paper::parse_law(&value)?),
            ("", "scenario") => spec.scenario = Some(value),
            ("", "friction_enforced") => {
                spec.friction_enforced = Some(boolean("friction_enforced", &value)?)
            }
            ("", "t_end") => spec.t_end = num("t_end", &value)?,
            ("", "out") => out = value.into(),
            ("", "mu") => mu = Some(num("mu", &value)?),
            ("controller", _) => spec.controller_overrides.push((key, value)),
            ("plant", _) => spec.plant_overrides.push((key, value)),
            (s, k) => return Err(RunnerError::Config(format!("unknown setting [{s}] {k}"))),
        }
    }
    let result = paper::run_pair(&spec)?;
    let write = out.as_os_str() != "none";
    if write {
        result.recording.write_csv(&out)?;
    }
    let mu = mu.or(result.plant_mu).unwrap_or(paper::PAPER_MU);
    let s = Summary::from_recording(&result.recording, mu)?;
    println!(
        "{} ticks in {:.3} s wall -> {}",
        result.recording.n_rows(),
        result.wall_seconds,
        if write {
            out.display().to_string()
        } else {
            "(not written)".to_owned()
        }
    );
    for (i, c) in s.contacts.iter().enumerate() {
        println!(
            "contact {}: max beta {:.4} (mu {mu}), {:.3} s above mu",
            i + 1,
            c.max_beta,
            c.time_above_mu
        );
    }
    println!(
        "final |e_p| {:.3e} m, |e_o| {:.3e} rad, object displacement {:.3e} m",
        s.final_position_error, s.final_orientation_error, s.final_object_displacement
    );
    Ok(())
}
