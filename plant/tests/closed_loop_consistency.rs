//! Controller ↔ plant consistency on the paper scenario (the instability
//! investigation of `examples/paper_linked.rs`): frames, signs, gravity, and the
//! sampled-data limit of the Euler derivative term of (12) on the task-space inertia.
#![allow(non_snake_case)]
use blind_grasp::{Controller, ControllerParams, LawKind};
use hand_model::{HandConfig, HandModel};
use hand_object_plant::*;
use nalgebra::{DMatrix, Matrix3, Matrix3x6, Matrix6, Vector3};

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

fn paper_sim_05() -> Scenario {
    let sc = Scenario::by_name("paper-sim").unwrap();
    assert_eq!(sc.file.grasp.normal_force_N, 0.5);
    sc
}

/// The controller's nominal hand model at the scenario's scales.
fn controller_hand(sc: &Scenario) -> HandModel {
    let mut cfg = HandConfig::paper_default(sc.file.hand.length_scale);
    cfg.mass_scale = sc.file.hand.mass_scale;
    HandModel::allegro(&cfg).unwrap()
}

/// Hypothesis 1 of the investigation: with the object held fixed, u = Ĵ_hᵀ R_pc z + ĝ
/// must hold the fingers in static equilibrium with the plant's contact forces equal
/// to the planned ones (contact normals, f_c convention, J_hᵀ sign, ĝ in the palm frame
/// although gravity is given in the rotated paper frame).
#[test]
fn fixed_object_equilibrium_reproduces_the_planned_contact_forces() {
    let sc = paper_sim_05();
    let mut cfg = sc.model.config().clone();
    cfg.object.fixed = true;
    let model = PlantModel::new(cfg, sc.model.hand().clone()).unwrap();
    let mut st = model
        .initial_state(&sc.initial.q, &sc.initial.qd, sc.initial.object)
        .unwrap();
    let mut ws = model.workspace();
    let hand = controller_hand(&sc);
    let mut ctrl = Controller::new(hand, ControllerParams::table_i(LawKind::Proposed)).unwrap();
    let mut sensors = model.sensors_buffer();
    model.sense(&mut st, &mut sensors);
    let out = ctrl.tick(&sensors).clone();
    assert!(out.status.is_law_output(), "{:?}", out.status);
    // ĝ = u − Ĵ_hᵀ f_c equals the plant's hand gravity
    let m = model.n_joints();
    let (mut g, mut jtf) = (vec![0.0; m], vec![0.0; m]);
    let q = st.q.clone();
    model.hand_gravity(&mut ws, &q, &mut g).unwrap();
    let pc: Vec<_> = st.reports.iter().map(|r| r.p_c_P_m).collect();
    let fc: Vec<_> = (0..3)
        .map(|i| out.f_c.fixed_rows::<3>(3 * i).into_owned())
        .collect();
    model
        .jacobian_transpose_times(&st, &mut ws, &pc, &fc, &mut jtf)
        .unwrap();
    for j in 0..m {
        assert!((out.u[j] - jtf[j] - g[j]).abs() < 1e-9, "joint {j}");
    }
    // contact normals: controller (p_t → p_c) = plant (into the object)
    for (i, r) in st.reports.iter().enumerate() {
        let n_ctrl = out.f_c.fixed_rows::<3>(3 * i).into_owned();
        let n_plan = out.z[3 * i + 2];
        let n_plant = r.R_PC.column(2).into_owned();
        assert!((n_ctrl.dot(&n_plant) - n_plan).abs() < 1e-9, "contact {i}");
    }
    let mut input = PlantInput::zeros(m);
    input.u_Nm.copy_from_slice(out.u.as_slice());
    for _ in 0..2000 {
        model.step(&mut st, &mut ws, &input, 0.003).unwrap();
    }
    for (i, r) in st.reports.iter().enumerate() {
        let planned = out.f_c.fixed_rows::<3>(3 * i).into_owned();
        let err = (r.f_P_N - planned).norm();
        assert!(err < 1e-4 * (1.0 + planned.norm()), "contact {i}: {err}");
        // and in the contact frame: same normal force
        assert!((r.f_C_N.z - out.z[3 * i + 2]).abs() < 1e-4, "contact {i}");
    }
}

/// Hypothesis 2: a reference displaced by +1 cm along x gives a planned and an actual
/// net force on the object along +x (the object moves toward the reference).
#[test]
fn reference_offset_pushes_the_object_toward_the_reference() {
    let sc = paper_sim_05();
    let mut cfg = sc.model.config().clone();
    cfg.wrench.clear();
    let w = -cfg.gravity_P_m_per_s2 * cfg.object.mass_kg;
    let model = PlantModel::new(cfg, sc.model.hand().clone()).unwrap();
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    let hand = controller_hand(&sc);
    let mut ctrl = Controller::new(hand, ControllerParams::table_i(LawKind::Proposed)).unwrap();
    let mut sensors = model.sensors_buffer();
    model.sense(&mut st, &mut sensors);
    let mut r = ctrl.tick(&sensors).x;
    r[0] += 0.01;
    ctrl.set_reference(r).unwrap();
    let out = ctrl.tick(&sensors).clone();
    assert!(out.status.is_law_output());
    assert!(out.u_m[0] > 0.0);
    let mut sum = Vector3::zeros();
    for i in 0..3 {
        sum += out.f_c.fixed_rows::<3>(3 * i);
    }
    assert!((sum.x - out.u_m[0]).abs() < 1e-6 && sum.x > 0.0);
    let mut input = PlantInput::zeros(model.n_joints());
    input.w_extra_P.fixed_rows_mut::<3>(0).copy_from(&w);
    input.u_Nm.copy_from_slice(out.u.as_slice());
    let x0 = st.object.p_P_m.x;
    // the compliant contacts take a few periods to pass the new force on
    for _ in 0..10 {
        model.step(&mut st, &mut ws, &input, 0.003).unwrap();
    }
    assert!(
        st.object.v_P_m_per_s.x > 0.0 && st.object.p_P_m.x > x0,
        "{:?} {}",
        st.object.v_P_m_per_s,
        st.object.p_P_m.x - x0
    );
}

/// Task-space inertia M_x of the rigid hand + object in (ṗ_a, ω) coordinates, with the
/// joint armature a added to M_h.
fn task_inertia(sc: &Scenario, armature: f64) -> Matrix6<f64> {
    let HandKind::Allegro(hand) = sc.model.hand() else {
        unreachable!()
    };
    let st = &sc.initial;
    let mut ws = hand.workspace();
    hand.forward_kinematics(&st.q, &mut ws).unwrap();
    let pt: Vec<Vector3<f64>> = (0..3).map(|i| ws.frames[i].p_t_P).collect();
    let pa = (pt[0] + pt[1] + pt[2]) / 3.0;
    let mut Mx = Matrix6::zeros();
    for i in 0..3 {
        let pc = st.reports[i].p_c_P_m;
        let (mut Jv, mut Jw) = (Matrix3::zeros(), Matrix3::zeros());
        hand.distal_point_jacobian(&ws, i, &pc, &mut Jv, &mut Jw);
        let Mi = hand.finger_mass_matrix(&ws, i) + Matrix3::identity() * armature;
        let Ji = Jv.try_inverse().unwrap();
        let L = Ji.transpose() * Mi * Ji;
        let mut A = Matrix3x6::zeros();
        A.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        A.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-skew(&(pc - pa))));
        Mx += A.transpose() * L * A;
    }
    let cfg = sc.model.config();
    let o = &st.object;
    let R = *o.q_PO.to_rotation_matrix().matrix();
    let mut Ao = Matrix6::identity();
    Ao.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&(o.p_P_m - pa))));
    let mut D = Matrix6::zeros();
    D.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * cfg.object.mass_kg));
    D.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(R * cfg.object.inertia_O() * R.transpose()));
    Mx + Ao.transpose() * D * Ao
}

/// Spectral radius of the sampled loop of (12) (ZOH, Euler PID) on a rigid mode of
/// inertia `lam`: state (x_k, v_k, x_{k−1}, Σ).
fn pid_spectral_radius(lam: f64, kp: f64, ki: f64, kd: f64, ts: f64) -> f64 {
    let a = 1.0 / lam;
    let (cx, cxp, cs) = (-kp - ki * ts - kd / ts, kd / ts, -ki * ts);
    let mut A = DMatrix::<f64>::zeros(4, 4);
    let h2 = 0.5 * ts * ts * a;
    A[(0, 0)] = 1.0 + h2 * cx;
    A[(0, 1)] = ts;
    A[(0, 2)] = h2 * cxp;
    A[(0, 3)] = h2 * cs;
    A[(1, 0)] = ts * a * cx;
    A[(1, 1)] = 1.0;
    A[(1, 2)] = ts * a * cxp;
    A[(1, 3)] = ts * a * cs;
    A[(2, 0)] = 1.0;
    A[(3, 0)] = 1.0;
    A[(3, 3)] = 1.0;
    A.complex_eigenvalues()
        .iter()
        .map(|c| c.norm())
        .fold(0.0, f64::max)
}

/// The root cause of the instability with the hand's masses kept: the Euler
/// derivative term (K_d/T_s)(e_k − e_{k−1}) of (12) on a rigid mode of inertia I has
/// |z|² = K_d T_s/(2I), so Table I (K_d = 4.05, T_s = 3 ms) needs I ≥ 0.0061 in every
/// task direction. The 10× hand with its masses kept and the 0.05 kg box has a
/// rotational mode of ≈ 0.0047 kg m²; with the masses ×10 (the shipped paper-sim) every
/// mode is above the limit.
#[test]
fn table_i_derivative_term_needs_task_inertia_above_kd_ts_over_2() {
    let sc = paper_sim_05();
    assert_eq!(sc.file.hand.mass_scale, 10.0);
    let kept = Scenario::from_toml(
        &ScenarioFile::embedded("paper-sim")
            .unwrap()
            .replace("mass_scale = 10.0", "mass_scale = 1.0"),
        "paper-sim-masses-kept",
    )
    .unwrap();
    let (kp, ki, kd, ts) = (10.02, 4.0, 4.05, 0.003);
    let min_eig = |sc: &Scenario| {
        task_inertia(sc, 0.0)
            .symmetric_eigen()
            .eigenvalues
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    };
    let bare = min_eig(&kept);
    assert!(bare < 0.5 * kd * ts, "{bare}");
    assert!(pid_spectral_radius(bare, kp, ki, kd, ts) > 1.05);
    let shipped = min_eig(&sc);
    assert!(shipped > 0.5 * kd * ts, "{shipped}");
    for l in task_inertia(&sc, 0.0).symmetric_eigen().eigenvalues.iter() {
        assert!(pid_spectral_radius(*l, kp, ki, kd, ts) < 1.0, "{l}");
    }
    // a joint armature (reflected drive inertia) also lifts the masses-kept hand
    let with_drive = task_inertia(&kept, 0.01)
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!(with_drive > 0.5 * kd * ts, "{with_drive}");
}

/// The no-load closed loop (object gravity cancelled, no wrench) on the shipped
/// paper-sim with bonded contacts (the paper's method): stable for 3 s, the error stays
/// at the origin.
#[test]
fn no_load_closed_loop_is_stable_on_the_paper_hand() {
    let sc = Scenario::by_name("paper-sim")
        .unwrap()
        .with_friction_enforced(false)
        .unwrap();
    assert!(!sc.model.config().contact.friction_enforced);
    let mut cfg = sc.model.config().clone();
    cfg.wrench.clear();
    let w = -cfg.gravity_P_m_per_s2 * cfg.object.mass_kg;
    let model = PlantModel::new(cfg, sc.model.hand().clone()).unwrap();
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    let hand = controller_hand(&sc);
    let mut ctrl = Controller::new(hand, ControllerParams::table_i(LawKind::Proposed)).unwrap();
    let mut sensors = model.sensors_buffer();
    let mut input = PlantInput::zeros(model.n_joints());
    input.w_extra_P.fixed_rows_mut::<3>(0).copy_from(&w);
    for _ in 0..1000 {
        model.sense(&mut st, &mut sensors);
        let out = ctrl.tick(&sensors);
        assert!(out.status.is_law_output(), "{:?}", out.status);
        input.u_Nm.copy_from_slice(out.u.as_slice());
        model.step(&mut st, &mut ws, &input, 0.003).unwrap();
    }
    let e = ctrl.output().e;
    assert!(e.amax() < 1e-6, "{e:?}");
    // the bonds held: no drift of the contact points
    for c in &st.contacts {
        assert!(c.anchor_O_m.norm() < 1e-6, "{:?}", c.anchor_O_m);
    }
}

/// The bonded paper-sim's RK4 substeps are converged: under the proposed law (Table I,
/// the paper job's setting) and its disturbance step, the torques of 2 s stay within
/// `tol` of their largest value of the same loop at 16 substeps, the task errors within
/// 1e-7 and the object pose within 1e-9 m. The scenario's one substep per 3 ms
/// (`bonded_max_substep_s = 0.003`) on the paper's 10x hand and at mass scale 3; the
/// studies' four substeps (`STUDY_SUBSTEPS` of the campaign) at mass scale 2, next to
/// the sampled loop's stability bound, where one substep is not enough (measured
/// 3.8e-4). Fails if either is too coarse for the bonded model.
#[test]
fn bonded_paper_sim_substeps_are_converged() {
    for (mass_scale, substeps, tol) in [(10.0, 1, 1e-7), (3.0, 1, 1e-6), (2.0, 4, 1e-5)] {
        let mut f = ScenarioFile::parse(ScenarioFile::embedded("paper-sim").unwrap(), "p").unwrap();
        f.contact.friction_enforced = false;
        f.hand.mass_scale = mass_scale;
        let sc = Scenario::build(f, "p").unwrap();
        assert_eq!(
            sc.model.config().integrator,
            Integrator::Rk4MaxSubstep(0.003)
        );
        let coarse_model = if substeps == 1 {
            sc.model.clone()
        } else {
            sc.model.with_integrator(Integrator::Rk4Substeps(substeps))
        };
        let fine = sc.model.with_integrator(Integrator::Rk4Substeps(16));
        let run = |model: &PlantModel, substeps: usize| {
            let mut params = ControllerParams::table_i(LawKind::Proposed);
            params.joint_limit_tol = f64::INFINITY;
            let mut ctrl = Controller::new(controller_hand(&sc), params).unwrap();
            let mut st = sc.initial.clone();
            let mut ws = model.workspace();
            let mut sensors = model.sensors_buffer();
            let mut input = PlantInput::zeros(model.n_joints());
            let mut trace = Vec::new();
            for _ in 0..667 {
                model.sense(&mut st, &mut sensors);
                let out = ctrl.tick(&sensors);
                assert!(out.status.is_law_output(), "{:?}", out.status);
                trace.push((out.u.clone(), out.e));
                input.u_Nm.copy_from_slice(out.u.as_slice());
                let info = model.step(&mut st, &mut ws, &input, 0.003).unwrap();
                assert_eq!(info.substeps, substeps);
            }
            (trace, st.object)
        };
        let (coarse, o1) = run(&coarse_model, substeps);
        let (reference, o16) = run(&fine, 16);
        let (mut du, mut de, mut u_max, mut e_max) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for ((u1, e1), (u16, e16)) in coarse.iter().zip(&reference) {
            du = du.max((u1 - u16).amax());
            de = de.max((e1 - e16).amax());
            u_max = u_max.max(u16.amax());
            e_max = e_max.max(e16.amax());
        }
        eprintln!(
            "mass scale {mass_scale}: torques {:e}, task errors {:e} (relative), object {:e} m",
            du / u_max,
            de / e_max,
            (o1.p_P_m - o16.p_P_m).norm()
        );
        assert!(
            du <= tol * u_max,
            "mass scale {mass_scale}: torques: {du} of {u_max}"
        );
        assert!(
            de <= 1e-7 * e_max,
            "mass scale {mass_scale}: task errors: {de} of {e_max}"
        );
        let dp = (o1.p_P_m - o16.p_P_m).norm();
        assert!(
            dp < 1e-9,
            "mass scale {mass_scale}: object position differs by {dp} m"
        );
    }
}
