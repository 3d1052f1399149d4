//! The support plane ([`SupportPlane`]) and the smooth disturbance onset
//! ([`smooth_step`], `PlantConfig::disturbance_rise_time_s`): a box and a sphere
//! dropped onto the plane come to rest at the height of the static penetration and
//! stay there; on a plane tilted against gravity a box below the friction angle
//! atan(μ_s) stays, one above it slides with the Coulomb acceleration; the onset
//! scale is C¹ and halves the wrench at T_r/2.

mod common;

use common::*;
use hand_object_plant::*;
use nalgebra::{UnitQuaternion, Vector3, Vector6};

const DT: f64 = 0.003;
/// The scenarios' stiff contacts (paper-sim, experiment-box): k_n = k_t = 10⁶.
fn stiff(mu: f64) -> ContactParams {
    ContactParams {
        mu,
        friction_enforced: true,
        k_n: 1e6,
        exponent: 1.0,
        c_r: 0.2,
        k_t: 1e6,
        d_t: 30.0,
    }
}

/// A model of `object` with three point fingers far away (held against gravity
/// by their torques), gravity `g`, the plane {z = h} with friction `mu_s`, RK4 at
/// T_s / 24 (the scenarios' compliant substeps).
fn model(object: ObjectParams, g: Vector3<f64>, h: f64, mu_s: f64) -> PlantModel {
    let mut cfg = config(object, stiff(1.0), g, vec![]);
    cfg.integrator = Integrator::Rk4Substeps(24);
    cfg.support = Some(SupportPlane {
        normal_P: Vector3::z(),
        offset_m: h,
        mu: mu_s,
    });
    PlantModel::new(cfg, point_hand(3)).unwrap()
}

/// Fingers 10 m away from the object, at rest.
fn far_fingers() -> Vec<f64> {
    vec![10.0, 0.0, 0.0, -10.0, 0.0, 0.0, 0.0, 10.0, 0.0]
}

/// Runs `steps` periods with the fingers held by gravity compensation u = g(q),
/// calling `f` after each.
fn run(
    model: &PlantModel,
    st: &mut PlantState,
    steps: usize,
    mut f: impl FnMut(usize, &PlantState),
) {
    let mut ws = model.workspace();
    let mut inp = PlantInput::zeros(model.n_joints());
    for k in 0..steps {
        let q = st.q.clone();
        model.hand_gravity(&mut ws, &q, &mut inp.u_Nm).unwrap();
        model.step(st, &mut ws, &inp, DT).unwrap();
        f(k, st);
    }
}

#[test]
fn dropped_box_comes_to_rest_on_the_plane_and_stays() {
    let g = Vector3::new(0.0, 0.0, -9.81);
    let bx = paper_box();
    let h = -0.185; // 0.02 m below the level box's lowest face
    let md = model(bx, g, h, 0.5);
    // tilted by 0.1 rad about x: it lands on an edge and falls onto its face
    let q0 = UnitQuaternion::from_euler_angles(0.1, 0.0, 0.0);
    let o = ObjectState::at_rest(Vector3::new(0.0, 0.0, 0.02), q0);
    let mut st = md.initial_state(&far_fingers(), &[0.0; 9], o).unwrap();
    assert_eq!(st.support.len(), 8);
    assert!(md.support_force(&st).norm() == 0.0, "no contact at t = 0");
    run(&md, &mut st, 700, |_, _| {}); // 2.1 s
    // resting on a 2.0 x 0.33 face of 4 corners: the static penetration m g / (4 k_n)
    let w = bx.mass_kg * 9.81;
    let delta = w / (4.0 * 1e6);
    let z_rest = h + 0.165 - delta;
    let p1 = st.object.p_P_m;
    let z_axis = st.object.q_PO * Vector3::z();
    println!(
        "box at rest: z = {:.12} (expected {z_rest:.12}), tilt {:.3e}, |v| = {:.3e}",
        p1.z,
        z_axis.angle(&Vector3::z()),
        st.object.v_P_m_per_s.norm()
    );
    assert!((p1.z - z_rest).abs() < 1e-8, "z = {} vs {z_rest}", p1.z);
    assert!(z_axis.angle(&Vector3::z()) < 1e-6, "flat on its face");
    // the plane carries the weight
    let fs = md.support_force(&st);
    assert!(
        (fs.z - w).abs() < 1e-6 * w,
        "support force {fs:?} vs weight {w}"
    );
    // and it stays: no drift or creep over 3 s more
    let mut max_dev = 0.0f64;
    run(&md, &mut st, 1000, |_, s| {
        max_dev = max_dev.max((s.object.p_P_m - p1).norm());
    });
    println!("drift over 3 s: {max_dev:.3e} m");
    assert!(max_dev < 1e-9, "the box moved by {max_dev} m at rest");
}

#[test]
fn dropped_sphere_comes_to_rest_on_the_plane_and_stays() {
    let g = Vector3::new(0.0, 0.0, -9.81);
    let r = 0.04;
    let sphere = ObjectParams::new(Shape::Sphere { radius_m: r }, 0.1, None, false).unwrap();
    let h = -r - 0.02;
    let md = model(sphere, g, h, 0.5);
    // dropped straight (a rolling sphere would roll on: the model has no rolling
    // resistance)
    let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    let mut st = md.initial_state(&far_fingers(), &[0.0; 9], o).unwrap();
    assert_eq!(st.support.len(), 1);
    run(&md, &mut st, 700, |_, _| {});
    let z_rest = h + r - 0.1 * 9.81 / 1e6;
    let p1 = st.object.p_P_m;
    println!(
        "sphere at rest: z = {:.12} (expected {z_rest:.12}), |v| = {:.3e}, |w| = {:.3e}",
        p1.z,
        st.object.v_P_m_per_s.norm(),
        st.object.w_P_rad_per_s.norm()
    );
    assert!((p1.z - z_rest).abs() < 1e-8, "z = {} vs {z_rest}", p1.z);
    let mut max_dev = 0.0f64;
    run(&md, &mut st, 1000, |_, s| {
        max_dev = max_dev.max((s.object.p_P_m - p1).norm());
    });
    println!("drift over 3 s: {max_dev:.3e} m");
    assert!(max_dev < 1e-9, "the sphere moved by {max_dev} m at rest");
}

/// The box resting on the level plane {z = h} (settled under vertical gravity for 1
/// s), then gravity turned by `theta` about y (the plane tilted against gravity):
/// its x displacement over the next `steps` periods, over `steps` more, and its
/// velocity then.
fn tilted(theta: f64, mu_s: f64, steps: usize) -> (f64, f64, f64) {
    let bx = paper_box();
    let h = -0.165;
    let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
    let level = model(bx, Vector3::new(0.0, 0.0, -9.81), h, mu_s);
    let mut st = level.initial_state(&far_fingers(), &[0.0; 9], o).unwrap();
    run(&level, &mut st, 333, |_, _| {});
    let g = 9.81 * Vector3::new(theta.sin(), 0.0, -theta.cos());
    let md = model(bx, g, h, mu_s);
    // the settled state carries over (same layout); the modes are re-decided
    let x0 = st.object.p_P_m.x;
    run(&md, &mut st, steps, |_, _| {});
    let x1 = st.object.p_P_m.x;
    run(&md, &mut st, steps, |_, _| {});
    (x1 - x0, st.object.p_P_m.x - x1, st.object.v_P_m_per_s.x)
}

#[test]
fn tilted_box_slides_above_the_friction_angle_and_sticks_below() {
    let mu_s: f64 = 0.5;
    let angle = mu_s.atan(); // 26.57°
    // below: 0.9 atan(μ) — elastic tangential deflection only, no creep
    let (dx_lo, creep, v_lo) = tilted(0.9 * angle, mu_s, 333);
    // above: 1.2 atan(μ) — Coulomb sliding, a = g (sin θ − μ cos θ)
    let th = 1.2 * angle;
    let t = 666.0 * DT;
    let (dx1, dx2, v_hi) = tilted(th, mu_s, 333);
    let dx_hi = dx1 + dx2;
    let a = 9.81 * (th.sin() - mu_s * th.cos());
    println!(
        "below: dx = {dx_lo:.3e} m, then {creep:.3e} m, v = {v_lo:.3e}; above: dx = {dx_hi:.4} m (Coulomb {:.4}), v = {v_hi:.4} (Coulomb {:.4})",
        0.5 * a * t * t,
        a * t
    );
    // the elastic deflection m g sin θ / (4 k_t) ~ 5e-8 m, and nothing more
    assert!(
        dx_lo.abs() < 1e-6 && v_lo.abs() < 1e-9,
        "{dx_lo} m, {v_lo} m/s"
    );
    // and no creep once deflected
    assert!(creep.abs() < 1e-12, "creep {creep} m in 1 s");
    assert!(
        (v_hi - a * t).abs() < 0.005 * a * t,
        "sliding speed {v_hi} vs {}",
        a * t
    );
    assert!((dx_hi - 0.5 * a * t * t).abs() < 0.005 * 0.5 * a * t * t);
}

#[test]
fn smooth_step_is_c1_with_the_ends_fixed() {
    assert_eq!(smooth_step(0.0), 0.0);
    assert_eq!(smooth_step(1.0), 1.0);
    assert_eq!(smooth_step(-0.5), 0.0);
    assert_eq!(smooth_step(2.0), 1.0);
    assert_eq!(smooth_step(0.5), 0.5);
    // slopes (one-sided differences) 0 at both ends, 1.5 in the middle
    let e = 1e-6;
    let d0 = (smooth_step(e) - smooth_step(0.0)) / e;
    let d1 = (smooth_step(1.0) - smooth_step(1.0 - e)) / e;
    let dm = (smooth_step(0.5 + e) - smooth_step(0.5 - e)) / (2.0 * e);
    assert!(d0.abs() < 1e-5 && d1.abs() < 1e-5, "{d0} {d1}");
    assert!((dm - 1.5).abs() < 1e-9, "{dm}");
    assert_eq!(rise_scale(0.0, 0.0), 1.0, "T_r = 0: the step");
    assert_eq!(rise_scale(0.2, 0.1), 0.5);
}

#[test]
fn rise_time_scales_the_wrench_weight_and_damping() {
    let w = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0];
    let mut cfg = config(
        paper_box(),
        stiff(0.9),
        Vector3::new(0.0, 0.0, -9.81),
        step_wrench(w),
    );
    let step = PlantModel::new(cfg.clone(), point_hand(3)).unwrap();
    cfg.disturbance_rise_time_s = 0.2;
    let smooth = PlantModel::new(cfg.clone(), point_hand(3)).unwrap();
    let we = Vector6::from_row_slice(&w);
    assert_eq!(step.wrench_at(0.0), we);
    assert_eq!(smooth.wrench_at(0.0), Vector6::zeros());
    assert_eq!(smooth.wrench_at(0.1), we * 0.5, "half at T_r / 2");
    assert_eq!(smooth.wrench_at(0.2), we);
    assert_eq!(smooth.wrench_at(5.0), we);
    // the free box's acceleration over the first period: with the step it falls at
    // g + 1 N / m_o from t = 0; with the onset it has barely started (∫ s ≈ 0)
    let fall = |md: &PlantModel| {
        let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
        let mut st = md.initial_state(&far_fingers(), &[0.0; 9], o).unwrap();
        let mut ws = md.workspace();
        md.step(&mut st, &mut ws, &PlantInput::zeros(9), DT)
            .unwrap();
        (st.object.v_P_m_per_s.z, st.qd[0])
    };
    let (v_step, _) = fall(&step);
    let (v_smooth, _) = fall(&smooth);
    let a = 9.81 + 1.0 / 0.05;
    assert!((v_step + a * DT).abs() < 1e-9 * a, "{v_step}");
    // v(T_s) = −a ∫₀^T_s s(t/T_r) dt = −a T_r (u³ − u⁴/2), u = T_s/T_r
    let u = DT / 0.2;
    let want = -a * 0.2 * (u.powi(3) - 0.5 * u.powi(4));
    assert!(
        (v_smooth - want).abs() < 1e-6 * want.abs(),
        "{v_smooth} vs {want}"
    );
    // the joint damping ramps too: a finger moving at 1 rad/s in free space (no
    // gravity) keeps its speed at t ≈ 0 with the onset, loses b/m per second without
    let mut cfg0 = config(paper_box(), stiff(0.9), Vector3::zeros(), vec![]);
    cfg0.joint_damping_Nms_per_rad = 1.0;
    let decel = |tr: f64| {
        let mut c = cfg0.clone();
        c.disturbance_rise_time_s = tr;
        let md = PlantModel::new(c, point_hand(3)).unwrap();
        let o = ObjectState::at_rest(Vector3::zeros(), UnitQuaternion::identity());
        let mut qd = [0.0; 9];
        qd[0] = 1.0;
        let mut st = md.initial_state(&far_fingers(), &qd, o).unwrap();
        let mut ws = md.workspace();
        md.step(&mut st, &mut ws, &PlantInput::zeros(9), 1e-3)
            .unwrap();
        1.0 - st.qd[0]
    };
    let (d_step, d_smooth) = (decel(0.0), decel(10.0));
    // b/m = 20 /s: 2 % in 1 ms with the step, ~0 with a 10 s onset
    assert!(
        (d_step - (1.0 - (-20.0f64 * 1e-3).exp())).abs() < 1e-6,
        "{d_step}"
    );
    assert!(d_smooth.abs() < 1e-8, "{d_smooth}");
}

#[test]
fn support_plane_is_checked() {
    let mut cfg = config(
        paper_box(),
        stiff(0.9),
        Vector3::new(0.0, 0.0, -9.81),
        vec![],
    );
    cfg.support = Some(SupportPlane {
        normal_P: Vector3::new(0.0, 0.0, 2.0),
        offset_m: 0.0,
        mu: 0.5,
    });
    assert!(
        PlantModel::new(cfg.clone(), point_hand(3)).is_err(),
        "normal not unit"
    );
    cfg.support = Some(SupportPlane {
        normal_P: Vector3::z(),
        offset_m: 0.0,
        mu: -0.1,
    });
    assert!(
        PlantModel::new(cfg.clone(), point_hand(3)).is_err(),
        "mu < 0"
    );
    cfg.support = Some(SupportPlane {
        normal_P: Vector3::z(),
        offset_m: 0.0,
        mu: 0.5,
    });
    cfg.integrator = Integrator::Ros2MaxSubstep(1e-3);
    let e = PlantModel::new(cfg.clone(), point_hand(3)).unwrap_err();
    assert!(e.to_string().contains("ROS2"), "{e}");
    cfg.integrator = Integrator::Rk4Substeps(12);
    cfg.disturbance_rise_time_s = -1.0;
    assert!(PlantModel::new(cfg, point_hand(3)).is_err(), "T_r < 0");
    // the plane below a pose: 0.02 m under the lowest corner of the tilted box
    let q = UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1);
    let p = Vector3::new(0.1, 0.2, 0.3);
    let sp = SupportPlane::below(
        &paper_box().shape,
        &p,
        q.to_rotation_matrix().matrix(),
        &Vector3::new(0.0, 0.0, 9.81),
        0.02,
        0.5,
    )
    .unwrap();
    let h = Vector3::new(1.0, 0.165, 0.165);
    let lowest = (0..8)
        .map(|k| {
            let c = Vector3::new(
                if k & 1 != 0 { h.x } else { -h.x },
                if k & 2 != 0 { h.y } else { -h.y },
                if k & 4 != 0 { h.z } else { -h.z },
            );
            (p + q * c).z
        })
        .fold(f64::INFINITY, f64::min);
    assert!((sp.offset_m - (lowest - 0.02)).abs() < 1e-15);
    assert_eq!(sp.normal_P, Vector3::z());
}
