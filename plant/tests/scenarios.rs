//! Scenario files and the Allegro-hand plant: loading, validation, holding, reference
//! integrator, determinism, free-finger dynamics, rolling geometry.
#![allow(non_snake_case)]
use hand_object_plant::scenario::{IntegratorSection, ScenarioFile};
use hand_object_plant::*;
use nalgebra::{DVector, Vector3};

/// paper-sim with the 5 N squeeze these holding-controller tests were written for (the
/// shipped 0.5 N is what the paper's law holds with; the joint-space holding PD needs
/// more to keep the box inside the cones under the step).
fn paper_sim_held() -> Scenario {
    let text = ScenarioFile::embedded("paper-sim")
        .unwrap()
        .replace("normal_force_N = 0.5", "normal_force_N = 5.0");
    Scenario::from_toml(&text, "paper-sim-5N").unwrap()
}

fn run(
    sc: &Scenario,
    model: &PlantModel,
    steps: usize,
    mut f: impl FnMut(usize, &PlantState),
) -> PlantState {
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

#[test]
fn embedded_scenarios_build_with_the_paper_task_frame_matched() {
    for name in Scenario::names() {
        let sc = Scenario::by_name(name).unwrap();
        let g = &sc.grasp;
        assert!(g.ik_residual_m < 1e-8, "{name}: {}", g.ik_residual_m);
        assert!((g.p_a_achieved_m - g.p_a_target_m).norm() < 1e-8, "{name}");
        assert!(
            (g.gamma_a_achieved_rad - g.gamma_a_target_rad).norm() < 1e-8,
            "{name}"
        );
        assert!(
            sc.initial
                .reports
                .iter()
                .all(|r| r.active && r.on_hemisphere && r.on_face),
            "{name}"
        );
        println!(
            "{name}: hemisphere angles {:?} rad, joint margin {:.3} rad, p_o error (task frame) {:?}",
            g.hemisphere_angle_rad,
            g.joint_limit_margin_rad,
            g.p_o_error_task_m.map(|v| v.as_slice().to_vec())
        );
    }
    let sc = Scenario::by_name("paper-sim").unwrap();
    let e = sc.grasp.p_o_error_task_m.unwrap();
    // along the face: matched exactly; across it: fixed by thickness and tip radius
    assert!(e.y.abs() < 1e-9 && e.z.abs() < 1e-9);
    assert!(e.x.abs() < 0.3);
}

#[test]
fn bad_scenario_files_are_rejected_naming_the_field() {
    let good = ScenarioFile::embedded("paper-sim").unwrap();
    let cases = [
        (good.replace("mu = 0.9", "mu = 0.9\nmuu = 1.0"), "muu"),
        (good.replace("mass_kg = 0.05", "mass_kg = -0.05"), "mass_kg"),
        (
            good.replace("k_n_N_per_m = 1.0e6", "k_n_N_per_m = \"stiff\""),
            "k_n_N_per_m",
        ),
        (good.replace("shape = \"box\"", "shape = \"cone\""), "cone"),
        (
            good.replace("substeps = 24", "substeps = 24\nmax_substep_s = 1e-4"),
            "max_substep_s",
        ),
        (
            good.replace(
                "direction = [0.0, 0.0, -1.0]",
                "direction = [0.0, 0.0, 0.0]",
            ),
            "gravity.direction",
        ),
        (
            good.replace("duration_s = 15.0", "duration_s = 0.0"),
            "duration_s",
        ),
        (
            good.replace("finger_spacing_m = 0.432", "finger_spacing_m = 9.0"),
            "unreachable",
        ),
        (good.replace("kind = \"step\"", "kind = \"pulse\""), "pulse"),
    ];
    for (text, needle) in cases {
        let e = Scenario::from_toml(&text, "bad.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(needle) && e.contains("bad.toml"),
            "expected `{needle}` in: {e}"
        );
    }
    let e = Scenario::by_name("no-such").unwrap_err().to_string();
    assert!(e.contains("paper-sim"), "{e}");
    let e = Scenario::from_path("/nonexistent/x.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("/nonexistent/x.toml"), "{e}");
    // loading by path gives the same as by name
    let p = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/scenarios/experiment-box.toml"
    );
    let a = Scenario::from_path(p).unwrap();
    let b = Scenario::by_name("experiment-box").unwrap();
    assert!(a.initial == b.initial);
}

/// The 15 s paper scenario held by the joint-space holding controller: after the
/// step's transient the object does not creep.
#[test]
fn paper_grasp_inside_the_cones_holds_over_15_s() {
    let sc = paper_sim_held();
    let mut p1 = Vector3::zeros();
    let (mut drift, mut beta_max, mut total) = (0.0f64, 0.0f64, 0.0f64);
    let p0 = sc.initial.object.p_P_m;
    let n = sc.n_periods();
    let settle = 2000; // 6 s: the step transient and the holding PD (on the ×10-mass hand) have settled
    run(&sc, &sc.model, n, |k, s| {
        if k == settle {
            p1 = s.object.p_P_m;
        }
        if k > settle {
            drift = drift.max((s.object.p_P_m - p1).norm());
        }

        total = total.max((s.object.p_P_m - p0).norm());
        for r in &s.reports {
            assert!(r.active && !r.slipping, "step {k}: {r:?}");
            beta_max = beta_max.max(r.beta);
        }
    });
    println!(
        "paper-sim hold: object creep over 6..15 s {drift:.3e} m; largest object displacement from t=0 {total:.3e} m (the soft holding PD sags under the load); beta max {beta_max:.3} (mu 0.9)"
    );
    assert!(drift < 1e-4);
}

#[test]
fn fixed_step_rk4_agrees_with_the_dp45_reference_on_the_paper_scenario() {
    let sc = paper_sim_held();
    let dp = sc.model.with_integrator(Integrator::Dp45 {
        rtol: 1e-9,
        atol: 1e-11,
        h_max_s: 1e-3,
        h_min_s: 1e-9,
    });
    let steps = 500; // 1.5 s: the step transient and the settling
    let mut a = Vec::new();
    let mut b = Vec::new();
    run(&sc, &sc.model, steps, |_, s| {
        a.push((s.object.p_P_m, s.object.q_PO, s.reports[1].beta))
    });
    run(&sc, &dp, steps, |_, s| {
        b.push((s.object.p_P_m, s.object.q_PO, s.reports[1].beta))
    });
    let (mut ep, mut er, mut eb) = (0.0f64, 0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(&b) {
        ep = ep.max((x.0 - y.0).norm());
        er = er.max(x.1.angle_to(&y.1));
        eb = eb.max((x.2 - y.2).abs());
    }
    println!(
        "RK4 (24 x 0.125 ms) vs DP45 (rtol 1e-9): max position error {ep:.3e} m, orientation {er:.3e} rad, beta {eb:.3e}"
    );
    // β is a ratio of stiff-spring forces (k = 1e6 N/m): looser than the pose
    assert!(ep < 1e-5 && er < 1e-4 && eb < 1e-2);
}

#[test]
fn two_allegro_runs_give_identical_bits() {
    let sc = paper_sim_held();
    let a = run(&sc, &sc.model, 300, |_, _| {});
    let b = run(&sc, &sc.model, 300, |_, _| {});
    assert!(a == b);
    let bits = |s: &PlantState| {
        s.q.iter()
            .chain(s.object.p_P_m.iter())
            .map(|v| v.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
}

/// A finger out of contact follows M_h q̈ + C_h q̇ + g = u − b q̇ (integrated here
/// independently with small Euler-free RK4 steps on the hand model alone).
#[test]
fn finger_without_contact_follows_its_joint_space_dynamics() {
    let sc = paper_sim_held();
    let HandKind::Allegro(hand) = sc.model.hand() else {
        panic!()
    };
    let mut st = sc.initial.clone();
    st.object.p_P_m += Vector3::new(0.0, 0.0, 100.0); // far away: no contact
    let mut pws = sc.model.workspace();
    sc.model.refresh(&mut st, &mut pws).unwrap();
    assert!(st.reports.iter().all(|r| !r.active));
    let m = sc.model.n_joints();
    let u: Vec<f64> = (0..m).map(|j| 0.05 * ((j % 3) as f64 - 1.0)).collect();
    let inp = PlantInput {
        u_Nm: u.clone(),
        w_extra_P: Default::default(),
    };
    let g = sc.model.config().gravity_P_m_per_s2;
    let b = sc.model.config().joint_damping_Nms_per_rad;
    let (mut q, mut qd) = (st.q.clone(), st.qd.clone());
    let mut ws = hand.workspace();
    let f = |q: &[f64], qd: &[f64], ws: &mut hand_model::HandWorkspace| {
        hand.forward_kinematics(q, ws).unwrap();
        let tau: Vec<f64> = (0..m).map(|j| u[j] - b * qd[j]).collect();
        let mut a = DVector::zeros(m);
        hand.forward_dynamics(ws, qd, &tau, &g, &mut a).unwrap();
        a
    };
    let h = 1e-4;
    for _ in 0..100 {
        sc.model.step(&mut st, &mut pws, &inp, 0.003).unwrap();
        for _ in 0..30 {
            let k1v = qd.clone();
            let k1a = f(&q, &qd, &mut ws);
            let q2: Vec<f64> = (0..m).map(|j| q[j] + 0.5 * h * k1v[j]).collect();
            let v2: Vec<f64> = (0..m).map(|j| qd[j] + 0.5 * h * k1a[j]).collect();
            let k2a = f(&q2, &v2, &mut ws);
            let q3: Vec<f64> = (0..m).map(|j| q[j] + 0.5 * h * v2[j]).collect();
            let v3: Vec<f64> = (0..m).map(|j| qd[j] + 0.5 * h * k2a[j]).collect();
            let k3a = f(&q3, &v3, &mut ws);
            let q4: Vec<f64> = (0..m).map(|j| q[j] + h * v3[j]).collect();
            let v4: Vec<f64> = (0..m).map(|j| qd[j] + h * k3a[j]).collect();
            let k4a = f(&q4, &v4, &mut ws);
            for j in 0..m {
                q[j] += h / 6.0 * (k1v[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]);
                qd[j] += h / 6.0 * (k1a[j] + 2.0 * k2a[j] + 2.0 * k3a[j] + k4a[j]);
            }
        }
    }
    let err =
        st.q.iter()
            .zip(&q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    println!("free fingers after 0.3 s: max joint-angle difference {err:.3e} rad");
    assert!(err < 1e-6, "{err}");
}

/// Fingertip rolling on a fixed box face: the reported contact point is the tip centre
/// minus (r − δ/2) n, its F_i coordinates are R_PFᵀ(p_c − p_PF) with ‖p_fc − p_ft‖ =
/// r − δ/2, and the object-side point lies on the face plane (minus δ/2), at each step.
#[test]
fn rolling_fingertip_contact_points_match_the_geometry() {
    let mut f = ScenarioFile::parse(ScenarioFile::embedded("paper-sim").unwrap(), "p").unwrap();
    f.integrator = IntegratorSection::Rk4 {
        substeps: Some(6),
        max_substep_s: None,
        bonded_substeps: None,
        bonded_max_substep_s: None,
        compliant: Default::default(),
        tol_m: None,
        tol_rad: None,
        trapezoidal_max_substep_s: None,
    };
    let sc = Scenario::build(f, "p").unwrap();
    let mut cfg = sc.model.config().clone();
    cfg.object.fixed = true;
    let HandKind::Allegro(hand) = sc.model.hand() else {
        panic!()
    };
    let model = PlantModel::new(cfg, HandKind::Allegro(hand.clone())).unwrap();
    let mut st = model
        .initial_state(&sc.initial.q, &sc.initial.qd, sc.initial.object)
        .unwrap();
    let mut hold = HoldingController::hold_state(&model, &st, 20.0, 0.5, 1.0).unwrap();
    let r = hand.fingertip_radius();
    let h = 0.165;
    let mut ws = hand.workspace();
    let mut pws = model.workspace();
    let mut inp = PlantInput::zeros(9);
    let mut moved: f64 = 0.0;
    let p0 = st.reports[0].p_fc_F_m;
    for k in 0..400 {
        // sweep the index finger's flexion target: the tip rolls/slides on the face
        hold.q_ref[1] = sc.initial.q[1] + 0.4 * (k as f64 * 0.02).sin();
        hold.torques(&model, &st, &mut pws, &mut inp.u_Nm).unwrap();
        model.step(&mut st, &mut pws, &inp, 0.003).unwrap();
        hand.forward_kinematics(&st.q, &mut ws).unwrap();
        let c = &st.reports[0];
        if !c.active {
            continue;
        }
        let fr = &ws.frames[0];
        let n_c = c.R_PC.column(2).into_owned();
        let pc = fr.p_t_P + n_c * (r - 0.5 * c.penetration_m);
        assert!((pc - c.p_c_P_m).norm() < 1e-12);
        let pf = fr.X_PF.inverse_transform_point(&pc.into()).coords;
        assert!((pf - c.p_fc_F_m).norm() < 1e-12);
        assert!(((pf - hand.p_ft_F(0)).norm() - (r - 0.5 * c.penetration_m)).abs() < 1e-12);
        assert!((c.p_co_O_m.y.abs() - (h - 0.5 * c.penetration_m)).abs() < 1e-12);
        moved = moved.max((c.p_fc_F_m - p0).norm());
    }
    assert!(
        moved > 1e-3,
        "the contact point moved on the fingertip by {moved}"
    );
}

#[test]
fn sensors_report_contacts_and_seeded_noise_is_reproducible() {
    let sc = paper_sim_held();
    let mut st = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut st, &mut s);
    assert!(s.contact_valid.iter().all(|v| *v));
    assert_eq!(s.p_fc_F[0], st.reports[0].p_fc_F_m);
    assert!((s.n_g_P.norm() - 1.0).abs() < 1e-12);
    let mut cfg = sc.model.config().clone();
    cfg.tactile = TactileNoise {
        std_m: 1e-3,
        bias_F_m: Vector3::new(0.0, 0.0, 1e-3),
        seed: 7,
    };
    let HandKind::Allegro(hand) = sc.model.hand() else {
        panic!()
    };
    let noisy = PlantModel::new(cfg, HandKind::Allegro(hand.clone())).unwrap();
    let sample = || {
        let mut st = noisy
            .initial_state(&sc.initial.q, &sc.initial.qd, sc.initial.object)
            .unwrap();
        let mut s = noisy.sensors_buffer();
        noisy.sense(&mut st, &mut s);
        noisy.sense(&mut st, &mut s);
        s
    };
    let (a, b) = (sample(), sample());
    assert_eq!(a, b);
    assert!((a.p_fc_F[0] - st.reports[0].p_fc_F_m).norm() > 1e-5);
}
