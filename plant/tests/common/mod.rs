#![allow(dead_code, non_snake_case)]
use hand_object_plant::*;
use nalgebra::{UnitQuaternion, Vector3, Vector6};

pub fn contact(mu: f64, enforced: bool) -> ContactParams {
    ContactParams {
        mu,
        friction_enforced: enforced,
        k_n: 3e4,
        exponent: 1.0,
        c_r: 0.2,
        k_t: 3e4,
        d_t: 30.0,
    }
}

pub fn paper_box() -> ObjectParams {
    ObjectParams::new(
        Shape::Box {
            size_m: Vector3::new(2.0, 0.33, 0.33),
        },
        0.05,
        None,
        false,
    )
    .unwrap()
}

pub const R_TIP: f64 = 0.12;
pub const M_TIP: f64 = 0.05;

pub fn point_hand(n: usize) -> HandKind {
    HandKind::PointFingers(PointFingers {
        n_fingers: n,
        mass_kg: M_TIP,
        radius_m: R_TIP,
    })
}

pub fn config(
    object: ObjectParams,
    contact: ContactParams,
    g: Vector3<f64>,
    wrench: Vec<WrenchEvent>,
) -> PlantConfig {
    PlantConfig {
        object,
        contact,
        gravity_P_m_per_s2: g,
        joint_damping_Nms_per_rad: 0.001,
        joint_armature_kgm2: 0.0,
        wrench,
        integrator: Integrator::Rk4Substeps(12),
        tactile: TactileNoise::default(),
        disturbance_rise_time_s: 0.0,
        support: None,
    }
}

/// Three point fingertips pinching the paper box across its y thickness: fingers 1, 2
/// on the +y face at x = ±s/2, finger 3 on the −y face at x = 0, pressing with f_n
/// (fingers 1, 2) and 2 f_n (finger 3): a force-balanced initial grasp.
pub fn pinch(model: &PlantModel, s: f64, f_n: f64) -> PlantState {
    let cp = model.config().contact;
    let h = 0.165;
    let d1 = cp.penetration_for(f_n);
    let d3 = cp.penetration_for(2.0 * f_n);
    let y1 = h + R_TIP - d1;
    let y3 = -(h + R_TIP - d3);
    let q = vec![0.5 * s, y1, 0.0, -0.5 * s, y1, 0.0, 0.0, y3, 0.0];
    let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    model.initial_state(&q, &[0.0; 9], o).unwrap()
}

pub fn step_wrench(w: [f64; 6]) -> Vec<WrenchEvent> {
    vec![WrenchEvent::Step {
        t_s: 0.0,
        w: Vector6::from_row_slice(&w),
    }]
}

/// Runs `steps` periods of `dt` under the holding controller, calling `f` after each.
pub fn run_hold(
    model: &PlantModel,
    st: &mut PlantState,
    hold: &mut HoldingController,
    dt: f64,
    steps: usize,
    mut f: impl FnMut(usize, &PlantState),
) {
    let mut inp = PlantInput::zeros(model.n_joints());
    let mut ws = model.workspace();
    for k in 0..steps {
        hold.torques(model, st, &mut ws, &mut inp.u_Nm).unwrap();
        model.step(st, &mut ws, &inp, dt).unwrap();
        f(k, st);
    }
}

/// Per period: the object position, the contact modes, the contact points on the
/// fingertips.
pub type HoldRun = (Vec<Vector3<f64>>, Vec<Vec<Mode>>, Vec<Vec<Vector3<f64>>>);

/// paper-sim with friction enforced and a 5 N squeeze under the joint-space holding
/// controller, `periods` periods, and optionally an extra wrench on the object growing
/// linearly at `ramp_N_per_s` along x (P) from t = 0: per period the object position
/// and the contact modes.
pub fn paper_hold_run(integrator: Integrator, periods: usize, ramp_N_per_s: f64) -> HoldRun {
    let text = scenario::ScenarioFile::embedded("paper-sim")
        .unwrap()
        .replace("normal_force_N = 0.5", "normal_force_N = 5.0");
    let mut sc = Scenario::from_toml(&text, "paper-sim-5N").unwrap();
    sc.model = sc.model.with_integrator(integrator);
    let mut hold = sc.holding_controller().unwrap();
    let mut st = sc.initial.clone();
    let mut ws = sc.model.workspace();
    let mut inp = PlantInput::zeros(sc.model.n_joints());
    let (mut path, mut modes, mut points) = (vec![], vec![], vec![]);
    for k in 0..periods {
        hold.torques(&sc.model, &st, &mut ws, &mut inp.u_Nm)
            .unwrap();
        let t = k as f64 * 0.003;
        inp.w_extra_P = Vector6::new(ramp_N_per_s * t, 0.0, 0.0, 0.0, 0.0, 0.0);
        sc.model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
        path.push(st.object.p_P_m);
        modes.push(st.contacts.iter().map(|c| c.mode).collect());
        points.push(st.reports.iter().map(|r| r.p_fc_F_m).collect());
    }
    (path, modes, points)
}

pub fn max_distance(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

/// Speed of the tip in [`tip_impact`] [m/s] and its start 0.1 mm off the +y face [m].
pub const IMPACT_V0: f64 = 0.05;
pub const IMPACT_Y0: f64 = 0.165 + R_TIP + 1e-4;

/// One point fingertip (0.05 kg, stiff contacts k_n = k_t = 10⁶ N/m) starting 0.1 mm
/// off the fixed box's +y face and moving in at [`IMPACT_V0`], fingers 2 and 3 far
/// away, no gravity: the model under `integrator` and its initial state.
pub fn tip_impact(integrator: Integrator) -> (PlantModel, PlantState) {
    let mut cp = contact(0.9, true);
    cp.k_n = 1e6;
    cp.k_t = 1e6;
    let mut obj = paper_box();
    obj.fixed = true;
    let mut cfg = config(obj, cp, Vector3::zeros(), vec![]);
    cfg.integrator = integrator;
    let model = PlantModel::new(cfg, point_hand(3)).unwrap();
    let q = vec![0.0, IMPACT_Y0, 0.0, 5.0, 5.0, 5.0, -5.0, -5.0, -5.0];
    let mut qd = vec![0.0; 9];
    qd[1] = -IMPACT_V0;
    let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    let st = model.initial_state(&q, &qd, o).unwrap();
    (model, st)
}
