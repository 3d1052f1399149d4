//! The runner on the real pair (BlindGraspController + HandObjectPlant), a short
//! run; skips while the FMUs are not packaged (REQUIRE_FMUS=1: fail instead).
#![allow(clippy::unwrap_used)]

#[path = "../../cli/tests/common/mod.rs"]
mod common;

use grasp_fmi::{ControllerConfig, ControllerFmu, PlantConfig, PlantFmuHand};
use grasp_jobs::pair::{RunSpec, run_pair};
use grasp_jobs::paper::Summary;
use grasp_law::LawKind;
use grasp_master::{FmiStatus, Hand, RunnerError, SampledController, SensorSample};

fn pair() -> Option<(std::path::PathBuf, std::path::PathBuf)> {
    Some((
        common::fmu("BlindGraspController")?,
        common::fmu("HandObjectPlant")?,
    ))
}

#[test]
fn short_paper_run_records_every_output() {
    let Some((c, p)) = pair() else { return };
    let mut spec = RunSpec::new(std::path::Path::new("."));
    spec.controller_fmu = c;
    spec.plant_fmu = p;
    // The conventional-centroid law with friction enforced: the case that runs to the
    // end (the paper's proposed loop diverges on this plant at ~0.3 s, see
    // tests/test_cosim.py).
    spec.law = Some(LawKind::ConventionalCentroid);
    spec.scenario = Some("paper-sim".into());
    spec.friction_enforced = Some(true);
    spec.t_end = 0.3;
    let out = run_pair(&spec).unwrap();
    let rec = &out.recording;
    assert_eq!(rec.n_rows(), 101);
    for sig in [
        "controller.tau",
        "controller.tau_hold",
        "controller.task_error",
        "plant.q",
        "plant.required_friction",
        "plant.object_position",
    ] {
        let cols = rec.array(sig);
        assert!(!cols.is_empty(), "{sig} not recorded");
        assert!(
            cols.iter().flatten().all(|x| x.is_finite()),
            "{sig} not finite"
        );
    }
    let s = Summary::from_recording(rec, 0.9).unwrap();
    assert_eq!(s.contacts.len(), 3);
}

#[test]
fn clocked_controller_variables_in_step_mode_are_error_statuses() {
    let Some((c, p)) = pair() else { return };
    let mut ctrl = ControllerFmu::load(&c, &ControllerConfig::default()).unwrap();
    let mut hand = PlantFmuHand::load(&p, &PlantConfig::default()).unwrap();
    ctrl.start(0.0, 1.0).unwrap();
    hand.start(0.0, 1.0).unwrap();
    let mut s = SensorSample::zeros(hand.dims());
    let mut tau = vec![0.0; hand.dims().n_joints];
    hand.read_sensors(&mut s).unwrap();
    ctrl.tick(0, 0.0, &s, &mut tau).unwrap();
    let f = ctrl.fmu_mut();
    let (tau_v, q_v) = (f.var("tau").unwrap(), f.var("q").unwrap());
    let mut buf = vec![0.0; tau_v.size];
    let is_err = |r| {
        matches!(
            r,
            Err(RunnerError::Status {
                status: FmiStatus::Error,
                ..
            })
        )
    };
    assert!(is_err(f.get_f64(tau_v, &mut buf)), "get tau in Step Mode");
    assert!(is_err(f.set_f64(q_v, &s.q)), "set q in Step Mode");
    let hold = f.var("tau_hold").unwrap();
    f.get_f64(hold, &mut buf).unwrap();
    assert_eq!(buf, tau, "tau_hold holds the last tau");
    // the loop goes on
    ctrl.advance(0.0, 0.003).unwrap();
    hand.apply_torque(&tau).unwrap();
    hand.advance(0.0, 0.003).unwrap();
    hand.read_sensors(&mut s).unwrap();
    ctrl.tick(1, 0.003, &s, &mut tau).unwrap();
    assert!(tau.iter().all(|x| x.is_finite()));
}

/// A scale-10 controller (the FMU's defaults) against the scale-1 plant scenario is
/// refused before the first tick, naming both values; with the scales set it runs.
#[test]
fn mismatched_controller_and_plant_scales_are_refused_before_the_first_tick() {
    let Some((c, p)) = pair() else { return };
    let mut spec = RunSpec::new(std::path::Path::new("."));
    spec.controller_fmu = c;
    spec.plant_fmu = p;
    spec.law = Some(LawKind::Proposed);
    spec.scenario = Some("experiment-box".into());
    spec.friction_enforced = Some(true);
    spec.t_end = 0.03;
    let e = run_pair(&spec).unwrap_err().to_string();
    assert!(e.contains("scale mismatch"), "{e}");
    assert!(
        e.contains("length_scale = 10") && e.contains("hand.length_scale = 1"),
        "{e}"
    );
    assert!(
        e.contains("mass_scale = 10") && e.contains("hand.mass_scale = 1"),
        "{e}"
    );
    assert!(e.contains("experiment-box"), "{e}");
    spec.controller_overrides = grasp_jobs::experiments::table_ii_overrides();
    let out = run_pair(&spec).unwrap();
    assert_eq!(out.recording.n_rows(), 11);
    grasp_jobs::experiments::check_rejections(&out.recording).unwrap();
}

/// Regression (hardening issue, item 2): with the controller's defaults and the gfo
/// law on bonded contacts, the loop goes unstable (the joint-range check rejects the
/// inputs from t = 1.04 s, the safe output holds the last law torques of up to
/// ~1700 N m on the 10x hand) and at t = 1.722 s the plant's step diverges ("qd is
/// not finite"), also with 4x and 16x finer substeps. The plant FMU used to return
/// fmi3Error there, a dead instance. Now the step is discarded: fmi3Discard, the
/// state and outputs those of t = 1.722 s, the reason logged, the instance alive.
#[test]
fn gfo_with_controller_defaults_on_bonded_contacts_discards_the_step_instead_of_dying() {
    let Some((c, p)) = pair() else { return };
    let mut spec = RunSpec::new(std::path::Path::new("."));
    spec.controller_fmu = c;
    spec.plant_fmu = p;
    spec.law = Some(LawKind::ConventionalGfo);
    spec.scenario = Some("paper-sim".into());
    spec.friction_enforced = Some(false);
    spec.t_end = 2.0;
    let out = grasp_jobs::pair::run_pair_partial(&spec).unwrap();
    let Some(RunnerError::Status { status, reason, .. }) = &out.failure else {
        // the day the loop stays stable, this is the good outcome
        let t = out.recording.column("time").unwrap();
        assert!(*t.last().unwrap() > 1.99, "stopped at t = {:?}", t.last());
        return;
    };
    assert_eq!(*status, FmiStatus::Discard, "{reason}");
    assert!(
        reason.contains("discarded, the state is that of t ="),
        "{reason}"
    );
    // the plant's own reason, not the controller's warnings logged earlier in the
    // run (the joint-range rejections from t = 1.04 s)
    assert!(!reason.contains("solver_status"), "{reason}");
    for sig in ["plant.q", "plant.object_position", "controller.tau"] {
        assert!(
            out.recording
                .array(sig)
                .iter()
                .flatten()
                .all(|x| x.is_finite()),
            "{sig} not finite"
        );
    }
}

/// A scenario file whose compliant contacts use the linearly implicit ROS2
/// (`[integrator] compliant = "ros2"`, 1 ms substeps), given to the plant FMU by path:
/// the proposed law with ε = 1.5 and friction enforced (the paper job's run that
/// holds the box) follows the RK4 scenario's run, and keeps every contact.
#[test]
fn ros2_scenario_file_runs_through_the_plant_fmu() {
    let Some((c, p)) = pair() else { return };
    let dir = std::env::temp_dir().join(format!("ros2-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(root.join("examples/scenarios/paper-sim.toml")).unwrap();
    assert!(text.contains("\nsubsteps = 24\n"));
    let file = dir.join("paper-sim-ros2.toml");
    std::fs::write(
        &file,
        text.replace("compliant = \"trapezoidal\"\n", "").replace(
            "\nsubsteps = 24\n",
            "\ncompliant = \"ros2\"\nmax_substep_s = 0.001\n",
        ),
    )
    .unwrap();
    let run = |scenario: &str| {
        let mut spec = RunSpec::new(std::path::Path::new("."));
        spec.controller_fmu = c.clone();
        spec.plant_fmu = p.clone();
        spec.law = Some(LawKind::Proposed);
        spec.scenario = Some(scenario.into());
        spec.friction_enforced = Some(true);
        spec.t_end = 1.0;
        for (k, v) in [("epsilon", "1.5"), ("joint_limit_tolerance", "-1")] {
            spec.controller_overrides.push((k.into(), v.into()));
        }
        let out = run_pair(&spec).unwrap();
        let s = Summary::from_recording(&out.recording, 0.9).unwrap();
        let pos = out.recording.array("plant.object_position");
        let last: Vec<f64> = pos.iter().map(|c| *c.last().unwrap()).collect();
        (s, last)
    };
    // the shipped scenario: its compliant contacts on the trapezoidal method
    let (rk4, p_rk4) = run("paper-sim");
    let (ros2, p_ros2) = run(file.to_str().unwrap());
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        !ros2.dropped(),
        "ROS2 dropped the box at {:?}",
        ros2.dropped_at
    );
    let dp = p_rk4
        .iter()
        .zip(&p_ros2)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    let de = (rk4.final_position_error - ros2.final_position_error).abs();
    eprintln!("after 1 s: object {dp:e} m apart, position errors {de:e} m apart");
    assert!(dp <= 2e-5, "object positions {dp:e} m apart");
    assert!(de <= 2e-5, "position errors {de:e} m apart");
}

/// The contact ringing that sets the largest β (plant/README.md): the proposed law
/// with ε = 1.5 and friction enforced, the first 0.1 s, where the sampled contact
/// forces ring and contact 1 touches the cone (t = 0.009 s). The shipped scenario's
/// trapezoidal method gives RK4/48's largest β per contact to 0.01 (measured over
/// 15 s: 0.900, 0.865, 0.391 against 0.900, 0.862, 0.391); the plant FMU's ROS2
/// (`implicit_contacts`) damps the ringing and stays far below on contact 1.
#[test]
fn the_default_integrator_keeps_the_ringing_that_sets_the_largest_beta() {
    let Some((c, p)) = pair() else { return };
    let run = |plant: &[(&str, &str)]| {
        let mut spec = RunSpec::new(std::path::Path::new("."));
        spec.controller_fmu = c.clone();
        spec.plant_fmu = p.clone();
        spec.law = Some(LawKind::Proposed);
        spec.scenario = Some("paper-sim".into());
        spec.friction_enforced = Some(true);
        spec.t_end = 0.1;
        for (k, v) in [("epsilon", "1.5"), ("joint_limit_tolerance", "-1")] {
            spec.controller_overrides.push((k.into(), v.into()));
        }
        for (k, v) in plant {
            spec.plant_overrides.push(((*k).into(), (*v).into()));
        }
        let out = run_pair(&spec).unwrap();
        let s = Summary::from_recording(&out.recording, 0.9).unwrap();
        s.contacts.iter().map(|c| c.max_beta).collect::<Vec<_>>()
    };
    let trapezoidal = run(&[]);
    let rk4 = run(&[("substeps", "48")]);
    let ros2 = run(&[("implicit_contacts", "true")]);
    eprintln!("max beta over 0.1 s: trapezoidal {trapezoidal:?}, RK4/48 {rk4:?}, ROS2 {ros2:?}");
    for (i, (a, b)) in trapezoidal.iter().zip(&rk4).enumerate() {
        assert!((a - b).abs() <= 0.01, "contact {}: {a} against {b}", i + 1);
    }
    assert!(rk4[0] > 0.85, "RK4/48's ringing: {}", rk4[0]);
    assert!(ros2[0] < rk4[0] - 0.2, "ROS2 damps it: {}", ros2[0]);
}

/// The slip metric's controller defaults (μ̂, α, ε used when a run sets none) are the
/// controller FMU's own start values.
#[test]
fn the_slip_metrics_controller_defaults_are_the_fmus_start_values() {
    use fmi::schema::fmi3::{AbstractVariableTrait, Variable};
    let Some((c, _)) = pair() else { return };
    let fmu =
        grasp_fmi::Fmu3Cs::load(&c, "controller", &grasp_fmi::LoadOptions::default()).unwrap();
    let start = |name: &str| -> f64 {
        fmu.model_description()
            .model_variables
            .variables
            .iter()
            .find_map(|v| match v {
                Variable::Float64(f) if f.name() == name => {
                    f.start.as_ref().and_then(|s| s.first().copied())
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("no Float64 {name} with a start value"))
    };
    assert_eq!(start("mu_hat"), grasp_jobs::slip::DEFAULT_MU_HAT);
    assert_eq!(
        start("rolling_angle"),
        grasp_jobs::slip::DEFAULT_ROLLING_ANGLE_RAD
    );
    assert_eq!(start("epsilon"), grasp_jobs::slip::DEFAULT_EPSILON_N);
    assert_eq!(
        start("joint_limit_tolerance"),
        grasp_jobs::experiments::JOINT_LIMIT_TOLERANCE_RAD
    );
}

/// The paper job on a short run: the summary CSV has the slip metric's columns, the
/// bonded run carries the friction-enforced run's slip beside it, and the proposed
/// law's planned margin meets ε = 0.3 on the ticks the QP solved.
#[test]
fn the_paper_job_reports_eps0_beside_epsilon_and_the_friction_enforced_slip() {
    let Some((c, _)) = pair() else { return };
    let dir = tempfile::tempdir().unwrap();
    let mut o = grasp_jobs::paper::PaperOptions::new(
        c.parent().unwrap().to_path_buf(),
        dir.path().to_path_buf(),
    );
    o.t_end = 0.3;
    o.laws = vec![LawKind::Proposed];
    o.margin_study.clear();
    let (runs, table) = grasp_jobs::paper::paper_job(&o).unwrap();
    assert_eq!(runs.len(), 2);
    let bonded = runs.iter().find(|r| !r.friction_enforced).unwrap();
    let t2 = &bonded.summary.slip.theorem2;
    assert_eq!(t2.friction.and_then(|f| f.epsilon), Some(0.3));
    assert_eq!(t2.assumption9, Some(true));
    let eps0 = t2.eps0.unwrap();
    assert!(eps0.is_finite() && t2.pairs > 0, "{t2:?}");
    let mpm = t2.min_planned_margin.unwrap();
    assert!(mpm >= 0.3 - 1e-6, "min planned margin {mpm} below eps");
    assert!(table.contains(&format!("eps0 = {eps0:.4} N")), "{table}");
    assert!(
        table.contains("friction-enforced model, same run: slipping"),
        "{table}"
    );
    let csv = std::fs::read_to_string(dir.path().join("summary.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(grasp_jobs::paper::SUMMARY_CSV_COLUMNS));
    let cols: Vec<&str> = grasp_jobs::paper::SUMMARY_CSV_COLUMNS.split(',').collect();
    let at = |row: &str, name: &str| -> String {
        let i = cols.iter().position(|c| *c == name).unwrap();
        row.split(',').nth(i).unwrap().to_owned()
    };
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 6, "2 runs x 3 contacts");
    let bonded_row = rows
        .iter()
        .find(|r| at(r, "friction_enforced") == "false")
        .unwrap();
    assert_eq!(at(bonded_row, "eps0").parse::<f64>().unwrap(), eps0);
    assert!(!at(bonded_row, "fe_slipping_time").is_empty());
    let fe_row = rows
        .iter()
        .find(|r| at(r, "friction_enforced") == "true")
        .unwrap();
    assert!(at(fe_row, "fe_slipping_time").is_empty());
}

/// The plant's outputs are read once per period: `read_sensors` reads every output
/// and takes the sensors from those values, and the `read_diagnostics` that follows
/// records them without reading again. Both must be what the FMU gives when each
/// variable is read on its own, and a `read_diagnostics` after a step must read the
/// new values, not the kept ones.
#[test]
fn the_plant_outputs_read_once_are_the_fmus_values() {
    let Some((_, p)) = pair() else { return };
    let mut hand = PlantFmuHand::load(&p, &PlantConfig::default()).unwrap();
    hand.start(0.0, 1.0).unwrap();
    let d = hand.dims();
    let direct = |hand: &mut PlantFmuHand| {
        let f = hand.fmu_mut();
        let mut q = vec![0.0; d.n_joints];
        let mut n_g = [0.0; 3];
        let mut p_fc = vec![0.0; 3 * d.n_contacts];
        let mut valid = vec![false; d.n_contacts];
        let v = f.var("q").unwrap();
        f.get_f64(v, &mut q).unwrap();
        let v = f.var("n_g").unwrap();
        f.get_f64(v, &mut n_g).unwrap();
        let v = f.var("p_fc").unwrap();
        f.get_f64(v, &mut p_fc).unwrap();
        let v = f.var("contact_valid").unwrap();
        f.get_bool(v, &mut valid).unwrap();
        (q, n_g, p_fc, valid)
    };
    for step in 0..3 {
        let mut s = SensorSample::zeros(d);
        hand.read_sensors(&mut s).unwrap();
        let mut kept = Vec::new();
        hand.read_diagnostics(&mut kept).unwrap();
        let mut again = Vec::new();
        hand.read_diagnostics(&mut again).unwrap();
        assert_eq!(
            kept, again,
            "step {step}: kept outputs differ from a new read"
        );
        assert!(!kept.is_empty());
        let (q, n_g, p_fc, valid) = direct(&mut hand);
        assert_eq!(s.q, q, "step {step}");
        assert_eq!(s.n_g, n_g, "step {step}");
        assert_eq!(s.p_fc, p_fc, "step {step}");
        assert_eq!(s.contact_valid, valid, "step {step}");
        assert!(s.contacts_fresh);
        // a torque and a step: the next reads must see the new state
        hand.apply_torque(&vec![0.05; d.n_joints]).unwrap();
        hand.advance(step as f64 * 0.003, 0.003).unwrap();
        let mut after = Vec::new();
        hand.read_diagnostics(&mut after).unwrap();
        assert_ne!(
            after, kept,
            "step {step}: the outputs did not change over a step"
        );
    }
    hand.stop().unwrap();
}

/// The run's summary alone as the sink (`grasp-runner run --out none`): the FMUs
/// read only the variables of the columns it wants (every real one, and of the
/// integer ones `solver_status`, `contact_valid`, `slipping`; the plant's sensors
/// always), and the summary is that of the run recorded whole.
#[test]
fn the_summary_alone_has_fewer_columns_read_and_the_same_figures() {
    use grasp_jobs::pair::LoadedPair;
    use grasp_jobs::paper::SummaryBuilder;
    use grasp_master::record::{ColumnKind, Recording, RowSink, Tee};

    /// The summary, keeping the columns it was given.
    struct Seen(SummaryBuilder, Vec<String>);
    impl RowSink for Seen {
        fn begin(&mut self, columns: &[String]) -> grasp_master::Result<()> {
            self.1 = columns.to_vec();
            self.0.begin(columns)
        }
        fn push(&mut self, row: &[f64]) -> grasp_master::Result<()> {
            self.0.push(row)
        }
        fn wants(&self, name: &str, kind: ColumnKind) -> bool {
            self.0.wants(name, kind)
        }
    }

    let Some((c, p)) = pair() else { return };
    let mut spec = RunSpec::new(std::path::Path::new("."));
    spec.controller_fmu = c;
    spec.plant_fmu = p;
    spec.law = Some(LawKind::ConventionalCentroid);
    spec.friction_enforced = Some(true);
    spec.t_end = 0.3;
    let mut rec = Recording::default();
    let mut whole = SummaryBuilder::new(0.9);
    let (failure, _) = LoadedPair::load(&spec)
        .unwrap()
        .run_into(&mut Tee(&mut rec, &mut whole))
        .unwrap();
    assert!(failure.is_none(), "{failure:?}");
    let mut alone = Seen(SummaryBuilder::new(0.9), Vec::new());
    let (failure, _) = LoadedPair::load(&spec)
        .unwrap()
        .run_into(&mut alone)
        .unwrap();
    assert!(failure.is_none(), "{failure:?}");
    let (all, seen) = (rec.columns(), &alone.1);
    for gone in [
        "controller.tick_count",
        "controller.bus_duty[0]",
        "controller.bus_counters[0]",
        "plant.bus_counters[0]",
    ] {
        assert!(all.iter().any(|c| c == gone), "{gone} not recorded");
        assert!(
            !seen.iter().any(|c| c == gone),
            "{gone} read for the summary"
        );
    }
    for kept in [
        "controller.tau[0]",
        "controller.solver_status",
        "controller.contact_sample_age",
        "plant.q[0]",
        "plant.contact_valid[2]",
        "plant.slipping[0]",
        "plant.required_friction[2]",
    ] {
        assert!(seen.iter().any(|c| c == kept), "{kept} not read");
    }
    assert!(seen.iter().all(|c| all.contains(c)));
    assert_eq!(alone.0.rows(), rec.n_rows());
    assert_eq!(
        format!("{:?}", alone.0.summary().unwrap()),
        format!("{:?}", whole.summary().unwrap())
    );
    assert_eq!(alone.0.status_histogram(), whole.status_histogram());
}
