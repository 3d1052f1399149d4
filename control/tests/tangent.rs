//! The tangent rule's reference (`TangentReference`): the task-normal frames are
//! orthonormal, right-handed and fixed to the grasp (a rotation of the whole grasp
//! rotates them with it), the palm rule's are not; the default rule is today's, bit
//! for bit; the switch to the secondary axis.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use approx::assert_relative_eq;
use blind_grasp::geometry::{
    TangentAxes, TangentReference, TangentRule, contact_frame, contact_frame_on, contact_frames,
    task_frame, task_plane_axes,
};
use blind_grasp::{ControlCore, ControllerParams, GraspSample, InputError, LawKind, TickStatus};
use common::{Rng, block_mask, random_grasp};
use nalgebra::{DMatrix, Matrix3, Vector3};

const R_TIP: f64 = 0.012;

fn task_normal(theta: f64) -> TangentRule {
    TangentRule {
        reference: TangentReference::TaskNormal,
        rotation_rad: theta,
        ..TangentRule::default()
    }
}

fn frames(g: &common::Grasp, rule: &TangentRule) -> Result<Vec<Matrix3<f64>>, InputError> {
    let mut R = vec![Matrix3::zeros(); g.n];
    contact_frames(&g.p_t, &g.p_c, g.radius, 0.5, rule, &mut R)?;
    Ok(R)
}

/// ρ_y, ρ_z of (6) written out here from the fingertip centres (not the crate's code).
fn rho(p_t: &[Vector3<f64>]) -> (Vector3<f64>, Vector3<f64>) {
    let y = (p_t[0] - p_t[1]).normalize();
    let z = (p_t[2] - p_t[0]).cross(&(p_t[1] - p_t[0])).normalize();
    (y, z)
}

/// The grasp turned by R about the palm origin (p_t, p_c, and Ĵ_h's rows: the
/// fingertip velocities in P turn with it).
fn rotated(g: &common::Grasp, R: &Matrix3<f64>) -> common::Grasp {
    let mut h = g.clone();
    for i in 0..g.n {
        h.p_t[i] = R * g.p_t[i];
        h.p_c[i] = R * g.p_c[i];
        let b = R * g.J_h.view((3 * i, 3 * i), (3, 3));
        h.J_h.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&b);
    }
    h
}

fn max_abs(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).amax()
}

#[test]
fn task_normal_frames_are_orthonormal_right_handed_and_built_on_rho() {
    let mut rng = Rng(31);
    let (mut primary, mut secondary) = (0, 0);
    for case in 0..400 {
        let n = 3 + case % 2;
        let mut g = random_grasp(&mut rng, n);
        if case % 2 == 1 {
            // contact points anywhere on the fingertips: normals near ρ_z too
            for i in 0..n {
                g.p_c[i] = g.p_t[i] + rng.unit() * g.radius;
            }
        }
        let theta = if case % 3 == 0 {
            0.0
        } else {
            rng.range(-3.1, 3.1)
        };
        let rule = task_normal(theta);
        let R = frames(&g, &rule).expect("frames");
        let (rho_y, rho_z) = rho(&g.p_t);
        for i in 0..n {
            let Ri = R[i];
            assert_relative_eq!(Ri.transpose() * Ri, Matrix3::identity(), epsilon = 1e-12);
            assert_relative_eq!(Ri.determinant(), 1.0, epsilon = 1e-12);
            let nrm = (g.p_c[i] - g.p_t[i]).normalize();
            assert_relative_eq!(Ri.column(2).into_owned(), nrm, epsilon = 1e-12);
            // t_x before the rotation θ: ρ_z projected on the tangent plane, or ρ_y
            // when |ρ_z·n| > switch_cos
            let a = if rho_z.dot(&nrm).abs() > rule.switch_cos {
                secondary += 1;
                rho_y
            } else {
                primary += 1;
                rho_z
            };
            let t0 = (a - nrm * a.dot(&nrm)).normalize();
            let t = t0 * theta.cos() + nrm.cross(&t0) * theta.sin();
            assert_relative_eq!(Ri.column(0).into_owned(), t, epsilon = 1e-12);
            assert_relative_eq!(Ri.column(1).into_owned(), nrm.cross(&t), epsilon = 1e-12);
        }
    }
    // both branches run
    assert!(primary > 100 && secondary > 20, "{primary} {secondary}");
}

#[test]
fn task_normal_frames_turn_with_the_grasp_and_palm_frames_do_not() {
    let mut rng = Rng(77);
    let mut palm_moved = 0;
    for case in 0..300 {
        let n = 3 + case % 2;
        let g = random_grasp(&mut rng, n);
        // a turn by at least 0.3 rad about an axis at least 45° from palm z, so that
        // it moves palm z against the grasp
        let axis = loop {
            let a = rng.unit();
            if a.z.abs() < std::f64::consts::FRAC_1_SQRT_2 {
                break a;
            }
        };
        let ang = rng.range(0.3, 3.0) * if rng.f() < 0.5 { -1.0 } else { 1.0 };
        let Rot = *nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), ang)
            .matrix();
        let h = rotated(&g, &Rot);
        let theta = rng.range(-3.1, 3.1);
        let (R0, R1) = (
            frames(&g, &task_normal(theta)).expect("frames"),
            frames(&h, &task_normal(theta)).expect("frames of the turned grasp"),
        );
        for i in 0..n {
            assert!(
                max_abs(&R1[i], &(Rot * R0[i])) < 1e-12,
                "case {case} contact {i}: {}",
                max_abs(&R1[i], &(Rot * R0[i]))
            );
        }
        let palm = TangentRule {
            rotation_rad: theta,
            ..TangentRule::default()
        };
        let (P0, P1) = (
            frames(&g, &palm).expect("frames"),
            frames(&h, &palm).expect("frames"),
        );
        let d = (0..n)
            .map(|i| max_abs(&P1[i], &(Rot * P0[i])))
            .fold(0.0, f64::max);
        // the normal turns with the grasp either way; the palm rule's t_x does not
        for i in 0..n {
            assert_relative_eq!(
                P1[i].column(2).into_owned(),
                Rot * P0[i].column(2),
                epsilon = 1e-12
            );
        }
        if d > 1e-3 {
            palm_moved += 1;
        }
    }
    assert_eq!(
        palm_moved, 300,
        "the palm rule's frames stayed fixed to the grasp"
    );
}

/// The contact frame of the rule before `TangentReference` existed, copied from it.
fn frame_before(
    p_t: &Vector3<f64>,
    p_c: &Vector3<f64>,
    radius: f64,
    radius_tol: f64,
    rule: &TangentRule,
) -> Result<Matrix3<f64>, InputError> {
    let d = p_c - p_t;
    let dist = d.norm();
    if !dist.is_finite() {
        return Err(InputError::NonFinite("contact point"));
    }
    if (dist - radius).abs() > radius_tol * radius || dist <= f64::MIN_POSITIVE {
        return Err(InputError::ContactOffFingertip);
    }
    let n = d / dist;
    let a = Vector3::from(rule.primary_P).normalize();
    let a = if a.dot(&n).abs() > rule.switch_cos {
        Vector3::from(rule.secondary_P).normalize()
    } else {
        a
    };
    let t = a - n * a.dot(&n);
    let tn = t.norm();
    if tn <= 1e-9 {
        return Err(InputError::ContactOffFingertip);
    }
    let mut tx = t / tn;
    if rule.rotation_rad != 0.0 {
        let (s, c) = rule.rotation_rad.sin_cos();
        tx = tx * c + n.cross(&tx) * s;
    }
    let ty = n.cross(&tx);
    Ok(Matrix3::from_columns(&[tx, ty, n]))
}

#[test]
fn the_default_rule_is_the_rule_before_bit_for_bit() {
    assert_eq!(TangentRule::default().reference, TangentReference::Palm);
    // a rule written before the field existed reads as Palm
    let old: TangentRule = serde_json::from_str(
        r#"{"primary_P":[0.0,0.0,1.0],"secondary_P":[0.0,1.0,0.0],"switch_cos":0.9}"#,
    )
    .expect("old rule");
    assert_eq!(old, TangentRule::default());
    let tn: TangentRule = serde_json::from_str(
        r#"{"primary_P":[0.0,0.0,1.0],"secondary_P":[0.0,1.0,0.0],"switch_cos":0.9,"reference":"task_normal"}"#,
    )
    .expect("task_normal rule");
    assert_eq!(tn.reference, TangentReference::TaskNormal);
    let mut rng = Rng(5);
    let p_t = Vector3::new(0.1, 0.0, 0.2);
    for k in 0..2000 {
        let rule = if k % 2 == 0 {
            TangentRule {
                rotation_rad: if k % 4 == 0 {
                    0.0
                } else {
                    rng.range(-3.1, 3.1)
                },
                ..TangentRule::default()
            }
        } else {
            // other palm axes, thresholds and angles
            let a = rng.unit() * rng.range(0.5, 2.0);
            let b = a.cross(&rng.unit()) * rng.range(0.5, 2.0);
            TangentRule {
                primary_P: a.into(),
                secondary_P: b.into(),
                switch_cos: rng.range(0.6, 0.95),
                rotation_rad: rng.range(-3.1, 3.1),
                reference: TangentReference::Palm,
            }
        };
        let pc = p_t + rng.unit() * R_TIP * rng.range(0.9, 1.1);
        let want = frame_before(&p_t, &pc, R_TIP, 0.5, &rule);
        assert_eq!(contact_frame(&p_t, &pc, R_TIP, 0.5, &rule), want);
        assert_eq!(
            contact_frame_on(&p_t, &pc, R_TIP, 0.5, &rule, &rule.palm_axes()),
            want
        );
    }
    // and on whole grasps, through contact_frames
    for case in 0..200 {
        let g = random_grasp(&mut rng, 3 + case % 2);
        let rule = TangentRule {
            rotation_rad: rng.range(-3.1, 3.1),
            ..TangentRule::default()
        };
        let want: Vec<_> = (0..g.n)
            .map(|i| frame_before(&g.p_t[i], &g.p_c[i], g.radius, 0.5, &rule).expect("frame"))
            .collect();
        assert_eq!(frames(&g, &rule).expect("frames"), want);
    }
}

#[test]
fn the_switch_to_the_secondary_axis() {
    // fingertips in the palm's x-y plane, counter-clockwise seen from +z: ρ_z = −e_z
    // (ρ_z = (p_t3 − p_t1) × (p_t2 − p_t1)), ρ_y = (p_t1 − p_t2)/‖·‖ = e_y
    let p_t = [
        Vector3::new(0.0, 0.05, 0.1),
        Vector3::new(0.0, -0.05, 0.1),
        Vector3::new(0.06, 0.0, 0.1),
    ];
    let (rho_y, rho_z) = task_plane_axes(&p_t).expect("axes");
    assert_relative_eq!(rho_z, -Vector3::z(), epsilon = 1e-15);
    assert_relative_eq!(rho_y, Vector3::y(), epsilon = 1e-15);
    let tf = task_frame(&p_t).expect("task frame");
    let axes = task_normal(0.0).axes(&tf);
    assert_eq!(axes, TangentAxes::task_normal(&p_t).expect("axes"));
    assert_eq!((axes.primary, axes.secondary), (rho_z, rho_y));
    let rule = task_normal(0.0);
    // normal +x (away from ρ_z): t_x = ρ_z = −e_z, t_y = n × t_x = e_y
    let R = contact_frame_on(
        &p_t[0],
        &(p_t[0] + Vector3::x() * R_TIP),
        R_TIP,
        0.5,
        &rule,
        &axes,
    )
    .expect("frame");
    assert_relative_eq!(R.column(0).into_owned(), -Vector3::z(), epsilon = 1e-15);
    assert_relative_eq!(R.column(1).into_owned(), Vector3::y(), epsilon = 1e-15);
    // normal within acos(0.9) of ρ_z: the secondary ρ_y, projected
    let nrm = (-Vector3::z() * 0.95 + Vector3::x() * 0.3).normalize();
    assert!(nrm.dot(&rho_z).abs() > rule.switch_cos);
    let R = contact_frame_on(&p_t[0], &(p_t[0] + nrm * R_TIP), R_TIP, 0.5, &rule, &axes)
        .expect("frame");
    assert_relative_eq!(R.column(0).into_owned(), Vector3::y(), epsilon = 1e-15);
    assert_relative_eq!(R.column(2).into_owned(), nrm, epsilon = 1e-15);
    // just outside the threshold: still the primary
    let c = 0.89_f64;
    let nrm = (-Vector3::z() * c + Vector3::y() * (1.0 - c * c).sqrt()).normalize();
    let R = contact_frame_on(&p_t[0], &(p_t[0] + nrm * R_TIP), R_TIP, 0.5, &rule, &axes)
        .expect("frame");
    let t = (rho_z - nrm * rho_z.dot(&nrm)).normalize();
    assert_relative_eq!(R.column(0).into_owned(), t, epsilon = 1e-14);
    // the palm rule on the same contact: a = e_z = −ρ_z, not switched either, so
    // t_x = −t: here the two rules differ by π about n
    let Rp = contact_frame(
        &p_t[0],
        &(p_t[0] + nrm * R_TIP),
        R_TIP,
        0.5,
        &TangentRule::default(),
    )
    .expect("frame");
    assert_relative_eq!(Rp.column(0).into_owned(), -t, epsilon = 1e-14);
    // collinear fingertips: no ρ, so no task-normal frames (the task frame's error)
    let flat = [p_t[0], p_t[1], (p_t[0] + p_t[1]) / 2.0];
    let g = common::Grasp {
        n: 3,
        radius: R_TIP,
        p_t: flat.to_vec(),
        p_c: flat.iter().map(|p| p + Vector3::x() * R_TIP).collect(),
        J_h: DMatrix::identity(9, 9),
        g_hat: nalgebra::DVector::zeros(9),
        R_o: Matrix3::identity(),
    };
    assert_eq!(
        frames(&g, &task_normal(0.0)),
        Err(InputError::DegenerateTaskFrame)
    );
    assert!(frames(&g, &TangentRule::default()).is_ok());
}

fn core(reference: TangentReference, n: usize) -> ControlCore {
    let mut p = ControllerParams::table_i(LawKind::Proposed);
    p.tangent_rule.reference = reference;
    ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), R_TIP).expect("law")
}

/// Through the law: on the first tick (e = 0, u_m = 0) the hard QP (20) of a grasp
/// turned by R is the same problem under the task-normal rule, so the contact forces in P
/// turn with R (f_c' = R f_c) and the torques stay; under the palm rule the
/// pyramids (17) do not turn with the grasp and the forces change.
#[test]
fn the_law_sees_the_same_grasp_whatever_its_pose_under_task_normal() {
    let mut rng = Rng(2024);
    let (mut cases, mut palm_changed, mut solved) = (0, 0, 0);
    while cases < 60 {
        let n = 3 + cases % 2;
        let g = random_grasp(&mut rng, n);
        let axis = nalgebra::Unit::new_normalize(Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-0.3, 0.3),
        ));
        let Rot = *nalgebra::Rotation3::from_axis_angle(&axis, rng.range(0.4, 1.5)).matrix();
        let h = rotated(&g, &Rot);
        if task_frame(&g.p_t).is_err() || task_frame(&h.p_t).is_err() {
            continue;
        }
        cases += 1;
        let tick = |reference, g: &common::Grasp| {
            let mut c = core(reference, g.n);
            c.step(&GraspSample {
                p_t: &g.p_t,
                p_c: &g.p_c,
                J_h: &g.J_h,
                g_hat: &g.g_hat,
            })
            .clone()
        };
        let (a, b) = (
            tick(TangentReference::TaskNormal, &g),
            tick(TangentReference::TaskNormal, &h),
        );
        assert!(a.status.is_law_output(), "case {cases}: {:?}", a.status);
        assert_eq!(a.status, b.status, "case {cases}");
        if a.status != TickStatus::Solved {
            // the fallback's relaxed wrench is measured in the task coordinates (7),
            // which the turn changes: not the same problem
            continue;
        }
        solved += 1;
        let scale = 1.0 + a.f_c.amax();
        for i in 0..n {
            let fa = Rot * a.f_c.fixed_rows::<3>(3 * i);
            let fb = b.f_c.fixed_rows::<3>(3 * i).into_owned();
            assert!((fa - fb).amax() < 1e-7 * scale, "case {cases} contact {i}");
        }
        assert!((&a.z - &b.z).amax() < 1e-7 * scale, "case {cases}: z");
        assert!(
            (&a.u - &b.u).amax() < 1e-7 * (1.0 + a.u.amax()),
            "case {cases}: u"
        );
        let (pa, pb) = (
            tick(TangentReference::Palm, &g),
            tick(TangentReference::Palm, &h),
        );
        assert!(pa.status.is_law_output() && pb.status.is_law_output());
        let d = (0..n)
            .map(|i| (Rot * pa.f_c.fixed_rows::<3>(3 * i) - pb.f_c.fixed_rows::<3>(3 * i)).amax())
            .fold(0.0, f64::max);
        if d > 1e-5 * scale {
            palm_changed += 1;
        }
    }
    // an active pyramid face turns the optimum with it: most grasps
    assert!(solved >= 40, "{solved} of 60 solved by the hard QP");
    assert_eq!(
        palm_changed, solved,
        "the palm rule kept the forces of a turned grasp"
    );
}
