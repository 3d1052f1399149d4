//! The real-size (scale 1) Allegro plant of the experiments (Section IV-B): stable and
//! converged at T_s = 3 ms with both contact models, no creep of a held grasp, slip
//! onset where β reaches μ. Held by the joint-space holding controller of the files.
#![allow(non_snake_case)]
use hand_object_plant::scenario::{self, IntegratorSection, ScenarioFile};
use hand_object_plant::*;
use nalgebra::Vector3;

fn scenario(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    let mut f = ScenarioFile::parse(ScenarioFile::embedded(name).unwrap(), name).unwrap();
    edit(&mut f);
    Scenario::build(f, name).unwrap()
}

/// Holds the initial grasp for `steps` periods; calls `f` after every step.
fn hold(sc: &Scenario, steps: usize, mut f: impl FnMut(usize, &PlantState)) -> PlantState {
    let model = &sc.model;
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    let mut hold = sc.holding_controller().unwrap();
    let mut inp = PlantInput::zeros(model.n_joints());
    let dt = sc.file.sample_period_s;
    for k in 0..steps {
        hold.torques(model, &st, &mut ws, &mut inp.u_Nm).unwrap();
        model.step(&mut st, &mut ws, &inp, dt).unwrap();
        f(k, &st);
    }
    st
}

/// `n` RK4 substeps per period for the compliant contacts too (not the file's
/// trapezoidal method).
fn set_substeps(f: &mut ScenarioFile, n: usize) {
    if let IntegratorSection::Rk4 {
        substeps,
        compliant,
        ..
    } = &mut f.integrator
    {
        *substeps = Some(n);
        *compliant = scenario::CompliantIntegrator::Rk4;
    }
}

/// The compliant contacts on the linearly implicit ROS2 with 1 ms substeps
/// (`compliant = "ros2"`) instead of the file's trapezoidal method.
fn set_ros2(f: &mut ScenarioFile) {
    if let IntegratorSection::Rk4 {
        substeps,
        max_substep_s,
        compliant,
        ..
    } = &mut f.integrator
    {
        *substeps = None;
        *max_substep_s = Some(1e-3);
        *compliant = scenario::CompliantIntegrator::Ros2;
    }
}

/// Both objects, friction enforced: after 1 s of settling the held object creeps less
/// than 0.1 mm over the following 9 s, and no contact slips; with the file's
/// trapezoidal method, with RK4 (24 substeps) and with ROS2.
#[test]
fn scale1_held_grasps_do_not_creep_in_10_s() {
    for name in ["experiment-sphere", "experiment-box"] {
        for kind in ["trapezoidal", "RK4", "ROS2"] {
            scale1_hold_without_creep(name, kind);
        }
    }
}

fn scale1_hold_without_creep(name: &str, kind: &str) {
    {
        let sc = scenario(name, |f| match kind {
            "RK4" => set_substeps(f, 24),
            "ROS2" => set_ros2(f),
            _ => {}
        });
        let got = match sc.model.config().integrator {
            Integrator::Ros2MaxSubstep(_) => "ROS2",
            Integrator::Rk4Substeps(24) => "RK4",
            Integrator::Trapezoidal { .. } => "trapezoidal",
            other => panic!("{other:?}"),
        };
        assert_eq!(got, kind);
        let name = format!("{name} ({kind})");
        assert_eq!(sc.file.hand.length_scale, 1.0);
        assert!(sc.file.contact.friction_enforced);
        let settle = 333;
        let mut p1 = Vector3::zeros();
        let (mut creep, mut slips) = (0.0f64, 0usize);
        hold(&sc, 3334, |k, s| {
            if k == settle {
                p1 = s.object.p_P_m;
            }
            if k > settle {
                creep = creep.max((s.object.p_P_m - p1).norm());
                slips += s.reports.iter().filter(|r| r.slipping || !r.active).count();
            }
        });
        println!("{name}: creep over 1..10 s {creep:.3e} m, slipping/open contact-steps {slips}");
        assert!(creep < 1e-4, "{name}: creep {creep}");
        assert_eq!(slips, 0, "{name}");
    }
}

/// Halving the RK4 substep (24 → 48 per 3 ms) changes the object position at 10 s by
/// less than 1e-4 m, with compliant (friction enforced) and with bonded contacts
/// (4 → 8).
#[test]
fn scale1_halving_the_substep_changes_the_pose_at_10_s_by_less_than_0_1_mm() {
    for name in ["experiment-sphere", "experiment-box"] {
        for bonded in [false, true] {
            let run = |n: usize| {
                let sc = scenario(name, |f| {
                    f.contact.friction_enforced = !bonded;
                    if bonded {
                        if let IntegratorSection::Rk4 {
                            bonded_substeps, ..
                        } = &mut f.integrator
                        {
                            *bonded_substeps = Some(n / 6);
                        }
                    } else {
                        set_substeps(f, n);
                    }
                });
                let st = hold(&sc, 3334, |_, _| {});
                (st.object.p_P_m, st.object.q_PO)
            };
            let (pa, qa) = run(24);
            let (pb, qb) = run(48);
            let dp = (pa - pb).norm();
            let dq = qa.angle_to(&qb);
            println!("{name} bonded={bonded}: |dp_o| {dp:.3e} m, angle {dq:.3e} rad");
            assert!(dp < 1e-4, "{name} bonded={bonded}: {dp}");
            if !bonded {
                // the file's trapezoidal method against RK4/48
                let st = hold(&scenario(name, |_| {}), 3334, |_, _| {});
                let dt = (st.object.p_P_m - pb).norm();
                println!("{name} trapezoidal against RK4/48: |dp_o| {dt:.3e} m");
                assert!(dt < 1e-4, "{name} trapezoidal: {dt}");
            }
        }
    }
}

/// A ramped pull on the held glasses case: with friction enforced the first slip
/// is at the step (±1) where the bonded model's β first reaches μ; with the compliant
/// contacts on the file's trapezoidal method, on RK4 and on ROS2.
#[test]
fn scale1_slip_starts_at_the_step_where_beta_reaches_mu() {
    slip_onset("trapezoidal");
    slip_onset("RK4");
    slip_onset("ROS2");
}

fn slip_onset(kind: &str) {
    let ramp = |f: &mut ScenarioFile| {
        f.wrench = vec![hand_object_plant::scenario::WrenchSection::Ramp {
            t0_s: 0.0,
            t1_s: 3.0,
            w_N_Nm: [0.0, 0.0, -6.0, 0.0, 0.0, 0.0],
        }];
    };
    let capped = scenario("experiment-box", |f| {
        ramp(f);
        match kind {
            "RK4" => set_substeps(f, 24),
            "ROS2" => set_ros2(f),
            _ => {}
        }
    });
    let bonded = scenario("experiment-box", |f| {
        ramp(f);
        f.contact.friction_enforced = false;
    });
    let mu = capped.file.contact.mu;
    let mut t_cross = None;
    hold(&bonded, 1000, |k, s| {
        let b = s.reports.iter().map(|r| r.beta).fold(0.0, f64::max);
        if t_cross.is_none() && b >= mu {
            t_cross = Some(k);
        }
    });
    let mut t_slip = None;
    let mut beta_before = 0.0;
    hold(&capped, 1000, |k, s| {
        if t_slip.is_none() {
            if s.reports.iter().any(|r| r.slipping) {
                t_slip = Some(k);
            } else {
                beta_before = s.reports.iter().map(|r| r.beta).fold(0.0, f64::max);
            }
        }
    });
    let (tc, ts) = (t_cross.unwrap(), t_slip.unwrap());
    println!(
        "{kind}: beta reaches mu at step {tc} (bonded), first slip at step {ts}, beta before {beta_before:.4}"
    );
    assert!((tc as i64 - ts as i64).abs() <= 1, "onset {tc} vs {ts}");
    assert!(beta_before <= mu && beta_before > mu - 0.05);
}

/// Issue "unbounded work per step": out-of-range integrator settings and sample
/// periods are refused naming the field; a FIFO, a device and a directory are not
/// scenario files; a communication step needing too many substeps is refused before
/// any work with the state intact.
#[test]
fn unbounded_work_is_refused_and_scenario_paths_must_be_small_regular_files() {
    let base = ScenarioFile::embedded("experiment-box").unwrap();
    for (from, to, field) in [
        (
            "substeps = 24",
            "substeps = 100000000",
            "integrator.substeps",
        ),
        (
            "bonded_substeps = 4",
            "bonded_substeps = 1000000000",
            "integrator.bonded_substeps",
        ),
        (
            "sample_period_s = 0.003",
            "sample_period_s = 3e-9",
            "sample_period_s",
        ),
        ("duration_s = 15.0", "duration_s = 1e300", "duration_s"),
        (
            "substeps = 24",
            "max_substep_s = 1e-300",
            "integrator.max_substep_s",
        ),
        (
            "bonded_substeps = 4",
            "bonded_max_substep_s = 1e-300",
            "integrator.bonded_max_substep_s",
        ),
        (
            "bonded_substeps = 4",
            "bonded_max_substep_s = -0.003",
            "integrator.bonded_max_substep_s",
        ),
        (
            "bonded_substeps = 4",
            "bonded_substeps = 4\nbonded_max_substep_s = 0.003",
            "at most one of `bonded_substeps` and `bonded_max_substep_s`",
        ),
    ] {
        let text = base.replace(from, to);
        assert_ne!(text, base, "{from}");
        let e = Scenario::from_toml(&text, "t").unwrap_err().to_string();
        assert!(e.contains(field), "{to}: {e}");
    }
    let dp = base.replace(
        "kind = \"rk4\"\nsubsteps = 24\nbonded_substeps = 4\ncompliant = \"trapezoidal\"",
        "kind = \"dp45\"\nrtol = 1e-300\natol = 1e-300\nh_max_s = 1e-3\nh_min_s = 1e-300",
    );
    assert_ne!(dp, base);
    let e = Scenario::from_toml(&dp, "t").unwrap_err().to_string();
    assert!(e.contains("dp45"), "{e}");

    for p in ["/dev/zero", "/dev/null", "/tmp"] {
        let e = Scenario::from_path(p).unwrap_err().to_string();
        assert!(e.contains("not a regular file"), "{p}: {e}");
    }
    let dir = std::env::temp_dir().join(format!("scale1-fifo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("fifo.toml");
    let _ = std::fs::remove_file(&fifo);
    let ok = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if ok {
        let e = Scenario::from_path(&fifo).unwrap_err().to_string();
        assert!(e.contains("not a regular file"), "{e}");
    }
    let big = dir.join("big.toml");
    std::fs::write(
        &big,
        vec![b'#'; (scenario::MAX_SCENARIO_FILE_BYTES + 1) as usize],
    )
    .unwrap();
    let e = Scenario::from_path(&big).unwrap_err().to_string();
    assert!(e.contains("limit"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);

    // one step that would need more than MAX_SUBSTEPS_PER_STEP substeps
    let sc = Scenario::by_name("experiment-box").unwrap();
    let model = sc.model.with_integrator(Integrator::Rk4MaxSubstep(1e-6));
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    let before = st.clone();
    let e = model
        .step(&mut st, &mut ws, &PlantInput::zeros(model.n_joints()), 1.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("substeps"), "{e}");
    assert!(st == before);
}
