//! Regression tests of the hardening issue on the real FMU pair: errors carry the
//! FMU's reason, the torque box is refused, user settings are parameters only, the
//! recording streams, and the summary counts tension and drops honestly.
#![allow(clippy::unwrap_used)]

#[path = "../../cli/tests/common/mod.rs"]
mod common;

use grasp_jobs::pair::{LoadedPair, RunSpec, run_pair};
use grasp_jobs::paper::{Summary, SummaryBuilder};
use grasp_law::LawKind;
use grasp_master::record::{CsvSink, Recording, RowSink, Tee};

fn spec() -> Option<RunSpec> {
    let mut s = RunSpec::new(std::path::Path::new("."));
    s.controller_fmu = common::fmu("BlindGraspController")?;
    s.plant_fmu = common::fmu("HandObjectPlant")?;
    s.scenario = Some("paper-sim".into());
    s.friction_enforced = Some(false);
    s.law = Some(LawKind::Proposed);
    s.t_end = 0.06;
    s.controller_overrides = vec![("joint_limit_tolerance".into(), "-1".into())];
    Some(s)
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("grasp-runner-hardening-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn err_text(s: &RunSpec) -> String {
    match run_pair(s) {
        Ok(_) => panic!("run must fail"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_bad_scenario_error_carries_the_plants_reason() {
    let Some(mut s) = spec() else { return };
    let text = grasp_runner_paper_sim_with("mass_kg = 0.05", "mass_kg = -1.0");
    let f = tmp("bad-mass.toml");
    std::fs::write(&f, text).unwrap();
    s.scenario = Some(f.display().to_string());
    let e = err_text(&s);
    assert!(e.contains("mass_kg"), "{e}");
    assert!(e.contains("plant"), "{e}");
}

/// The paper-sim scenario's text with one replacement (a file in the repo).
fn grasp_runner_paper_sim_with(from: &str, to: &str) -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/scenarios/paper-sim.toml");
    let t = std::fs::read_to_string(p).unwrap();
    assert!(t.contains(from), "paper-sim.toml has no `{from}`");
    t.replacen(from, to, 1)
}

#[test]
fn a_torque_box_without_zero_is_refused_naming_the_parameter() {
    let Some(mut s) = spec() else { return };
    s.controller_overrides.push(("tau_max".into(), "-1".into()));
    let e = err_text(&s);
    assert!(e.contains("tau_max"), "{e}");
    assert!(e.contains("excludes zero"), "{e}");
    let Some(mut s) = spec() else { return };
    s.controller_overrides
        .push(("tau_min".into(), "0.5".into()));
    s.controller_overrides.push(("tau_max".into(), "1".into()));
    let e = err_text(&s);
    assert!(e.contains("tau_min") && e.contains("excludes zero"), "{e}");
}

#[test]
fn only_parameters_can_be_set() {
    let Some(mut s) = spec() else { return };
    s.controller_overrides.push(("q".into(), "0".into()));
    let e = err_text(&s);
    assert!(e.contains("`q` is not a parameter"), "{e}");
    let Some(mut s) = spec() else { return };
    s.plant_overrides
        .push(("required_friction".into(), "0".into()));
    let e = err_text(&s);
    assert!(e.contains("not a parameter (an output)"), "{e}");
}

/// A sink that keeps nothing: memory is constant however long the run.
#[derive(Default)]
struct Count(usize, usize);

impl RowSink for Count {
    fn begin(&mut self, c: &[String]) -> grasp_master::Result<()> {
        self.1 = c.len();
        Ok(())
    }
    fn push(&mut self, r: &[f64]) -> grasp_master::Result<()> {
        assert_eq!(r.len(), self.1);
        self.0 += 1;
        Ok(())
    }
}

#[test]
fn the_recording_streams_and_the_streamed_summary_equals_the_stored_one() {
    let Some(s) = spec() else { return };
    let stored = run_pair(&s).unwrap();
    let path = tmp("stream.csv");
    let mut csv = CsvSink::create(&path).unwrap();
    let mut sb = SummaryBuilder::new(0.9);
    let pair = LoadedPair::load(&s).unwrap();
    let (failure, _) = pair.run_into(&mut Tee(&mut csv, &mut sb)).unwrap();
    assert!(failure.is_none());
    let back = Recording::read_csv(&path).unwrap();
    assert_eq!(back.n_rows(), stored.recording.n_rows());
    assert_eq!(back.columns(), stored.recording.columns());
    for i in 0..back.n_rows() {
        for (a, b) in back.row(i).iter().zip(stored.recording.row(i)) {
            assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()));
        }
    }
    assert_eq!(
        sb.summary().unwrap(),
        Summary::from_recording(&stored.recording, 0.9).unwrap()
    );
    let mut n = Count::default();
    let pair = LoadedPair::load(&s).unwrap();
    pair.run_into(&mut n).unwrap();
    assert_eq!(n.0, stored.recording.n_rows());
}

#[test]
fn summary_counts_tension_apart_from_above_mu_and_reports_a_drop() {
    let cols: Vec<String> = [
        "time",
        "plant.required_friction[0]",
        "plant.required_friction[1]",
        "plant.contact_valid[0]",
        "plant.contact_valid[1]",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut r = Recording::new(cols, 4);
    r.push_row(&[0.0, 0.1, 0.2, 1.0, 1.0]).unwrap();
    r.push_row(&[0.003, f64::INFINITY, 0.2, 1.0, 1.0]).unwrap();
    r.push_row(&[0.006, 16.0, f64::NAN, 1.0, 0.0]).unwrap();
    r.push_row(&[0.009, 0.5, 0.0, 1.0, 0.0]).unwrap();
    let s = Summary::from_recording(&r, 0.9).unwrap();
    let c0 = &s.contacts[0];
    assert_eq!(c0.max_beta, f64::INFINITY);
    // above mu: finite beta only (16 at t = 0.006); tension (inf at 0.003) apart
    assert_eq!(c0.first_above_mu, Some(0.006));
    assert_eq!(c0.first_tension, Some(0.003));
    assert_eq!(c0.tension_ticks, 1);
    assert!((c0.time_above_mu - 0.003).abs() < 1e-12);
    assert!((c0.tension_time - 0.003).abs() < 1e-12);
    // both fail the no-slip criterion
    assert!(s.slip.slipped());
    assert!((s.slip.time_above_mu_any - 2.0 * 0.003).abs() < 1e-12);
    let c1 = &s.contacts[1];
    assert_eq!(c1.nan_ticks, 1);
    assert!(c1.lost_at_end);
    assert_eq!(s.dropped_at, Some(0.006));
    let table = grasp_jobs::paper::format_table(
        &[grasp_jobs::paper::PaperRun {
            law: LawKind::Proposed,
            epsilon: None,
            friction_enforced: true,
            failure: None,
            recording: r,
            summary: s,
            wall_seconds: 0.0,
        }],
        0.9,
        "test",
        &[],
    );
    assert!(table.contains("tension"), "{table}");
    assert!(table.contains("lost"), "{table}");
    assert!(table.contains("DROPPED"), "{table}");
    assert!(!table.contains(" yes "), "{table}");
}

#[test]
fn an_unwritable_output_is_refused_before_anything_runs() {
    let d = tmp("a-directory");
    std::fs::create_dir_all(&d).unwrap();
    let e = CsvSink::create(&d).err().unwrap().to_string();
    assert!(e.contains("is a directory"), "{e}");
    let f = tmp("a-file");
    std::fs::write(&f, "x").unwrap();
    let e = grasp_master::record::check_output_dir(&f)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not a directory"), "{e}");
}
