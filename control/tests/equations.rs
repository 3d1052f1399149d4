//! Unit tests of every equation group against hand-computed cases.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use approx::assert_relative_eq;
use blind_grasp::friction::*;
use blind_grasp::geometry::*;
use blind_grasp::law::{centroid_squeeze, pinv_apply};
use blind_grasp::pid::{IntegralStop, Pid};
use blind_grasp::{ControllerParams, InputError, LawKind, ParamError, TorqueLimits};
use common::Rng;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};

#[test]
fn task_frame_hand_computed() {
    // ρ_y = e_y, (p3−p1)×(p2−p1) = (1,−1,0)×(0,−2,0) = (0,0,−2) → ρ_z = −e_z, ρ_x = −e_x
    let p = [
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
    ];
    let tf = task_frame(&p).unwrap();
    assert_relative_eq!(tf.p_a, Vector3::new(1.0 / 3.0, 0.0, 0.0), epsilon = 1e-15);
    assert_relative_eq!(
        tf.R_pa,
        Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, -1.0)),
        epsilon = 1e-15
    );
    // γ1 = atan2(−ρ_z2, ρ_z3) = atan2(−0, −1) = −π (IEEE signed zero), γ2 = 0,
    // γ3 = atan2(−ρ_y1, ρ_x1) = atan2(−0, −1) = −π
    let pi = std::f64::consts::PI;
    assert_relative_eq!(tf.gamma, Vector3::new(-pi, 0.0, -pi), epsilon = 1e-12);
    assert_relative_eq!(rotation_xyz(&tf.gamma), tf.R_pa, epsilon = 1e-12);
}

#[test]
fn task_frame_identity_and_rotated() {
    // base configuration with R_pa = I: p1 − p2 ∥ +y, (p3−p1)×(p2−p1) ∥ +z
    let base = [
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(-1.0, 0.0, 0.0),
    ];
    let tf = task_frame(&base).unwrap();
    assert_relative_eq!(tf.R_pa, Matrix3::identity(), epsilon = 1e-15);
    assert_relative_eq!(tf.gamma, Vector3::zeros(), epsilon = 1e-15);
    // rotate by R(γ) and translate: (7) must return γ, (6) the translated centroid
    let gamma = Vector3::new(0.3, -0.2, 0.5);
    let R = rotation_xyz(&gamma);
    let t = Vector3::new(0.1, -0.2, 0.3);
    let moved: Vec<_> = base.iter().map(|p| R * p + t).collect();
    let tf = task_frame(&moved).unwrap();
    assert_relative_eq!(tf.gamma, gamma, epsilon = 1e-12);
    assert_relative_eq!(
        tf.p_a,
        R * Vector3::new(-1.0 / 3.0, 0.0, 0.0) + t,
        epsilon = 1e-12
    );
    // four fingertips: the centroid is over all four, the orientation uses 1, 2, 3
    let mut four = moved.clone();
    four.push(R * Vector3::new(2.0, 0.0, 0.0) + t);
    let tf4 = task_frame(&four).unwrap();
    assert_relative_eq!(tf4.gamma, gamma, epsilon = 1e-12);
    assert_relative_eq!(
        tf4.p_a,
        R * Vector3::new(0.25, 0.0, 0.0) + t,
        epsilon = 1e-12
    );
}

#[test]
fn task_frame_degenerate() {
    let col = [
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(2.0, 0.0, 0.0),
    ];
    assert_eq!(task_frame(&col), Err(InputError::DegenerateTaskFrame));
    let same = [
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(2.0, 1.0, 0.0),
    ];
    assert_eq!(task_frame(&same), Err(InputError::DegenerateTaskFrame));
    assert_eq!(task_frame(&col[..2]), Err(InputError::TooFewContacts(2)));
    let nan = [Vector3::new(f64::NAN, 0.0, 0.0), col[1], col[2]];
    assert!(matches!(task_frame(&nan), Err(InputError::NonFinite(_))));
    // gimbal lock: ρ_z = e_x → γ2 = π/2
    let gl = [
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
    ];
    assert_eq!(task_frame(&gl), Err(InputError::OrientationSingular));
}

#[test]
fn euler_round_trip() {
    let mut rng = Rng(7);
    for _ in 0..200 {
        let g = Vector3::new(
            rng.range(-3.0, 3.0),
            rng.range(-1.5, 1.5),
            rng.range(-3.0, 3.0),
        );
        assert_relative_eq!(euler_xyz(&rotation_xyz(&g)), g, epsilon = 1e-9);
    }
}

#[test]
fn s_matrix_matches_numerical_derivative() {
    // ω× = Ṙ Rᵀ with Ṙ from a central difference along γ̇
    let mut rng = Rng(11);
    for _ in 0..100 {
        let g = Vector3::new(
            rng.range(-3.0, 3.0),
            rng.range(-1.4, 1.4),
            rng.range(-3.0, 3.0),
        );
        let gd = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        let h = 1e-6;
        let Rd = (rotation_xyz(&(g + gd * h)) - rotation_xyz(&(g - gd * h))) / (2.0 * h);
        let W = Rd * rotation_xyz(&g).transpose();
        // skew-symmetric to FD accuracy
        assert_relative_eq!(W, -W.transpose(), epsilon = 1e-8);
        let w = Vector3::new(W[(2, 1)], W[(0, 2)], W[(1, 0)]);
        assert_relative_eq!(w, s_matrix(&g) * gd, epsilon = 1e-8);
        let P = p_matrix(&g);
        assert_relative_eq!(P.fixed_view::<3, 3>(0, 0).into_owned(), Matrix3::identity());
        assert_relative_eq!(P.fixed_view::<3, 3>(3, 3).into_owned(), s_matrix(&g));
        assert_relative_eq!(P.fixed_view::<3, 3>(0, 3).into_owned(), Matrix3::zeros());
    }
    // hand value at γ = (π/2, 0, ·): S = [[1,0,0],[0,0,−1],[0,1,0]]
    let S = s_matrix(&Vector3::new(std::f64::consts::FRAC_PI_2, 0.0, 0.3));
    assert_relative_eq!(
        S,
        Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0),
        epsilon = 1e-15
    );
}

#[test]
fn grasp_map_matches_cross_products() {
    let mut rng = Rng(3);
    for n in [3usize, 4, 5] {
        let p_c: Vec<_> = (0..n).map(|_| rng.unit() * rng.range(0.01, 0.2)).collect();
        let p_a = rng.unit() * 0.05;
        let mut G = DMatrix::zeros(6, 3 * n);
        grasp_map_hat(&p_c, &p_a, &mut G);
        let f = DVector::from_fn(3 * n, |_, _| rng.range(-2.0, 2.0));
        let w = &G * &f;
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        for i in 0..n {
            let fi = Vector3::new(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
            force += fi;
            moment += (p_c[i] - p_a).cross(&fi);
        }
        assert_relative_eq!(w.fixed_rows::<3>(0).into_owned(), force, epsilon = 1e-12);
        assert_relative_eq!(w.fixed_rows::<3>(3).into_owned(), moment, epsilon = 1e-12);
        // W = Pᵀ Ĝ R_pc
        let gamma = Vector3::new(0.2, -0.1, 0.4);
        let R: Vec<_> = (0..n).map(|_| rng.rotation()).collect();
        let mut W = DMatrix::zeros(6, 3 * n);
        manipulation_matrix(&p_c, &p_a, &gamma, &R, &mut W);
        let mut Rpc = DMatrix::zeros(3 * n, 3 * n);
        for i in 0..n {
            Rpc.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&R[i]);
        }
        let P = DMatrix::from_fn(6, 6, |r, c| p_matrix(&gamma)[(r, c)]);
        assert_relative_eq!(W, P.transpose() * &G * Rpc, epsilon = 1e-12);
    }
}

#[test]
fn pid_hand_computed_sequence() {
    // K_p = 2, K_i = 3, K_d = 0.5, T_s = 0.1 on component 0; e = 1, 2, −1
    let I = Matrix6::identity();
    let mut pid = Pid::new(I * 2.0, I * 3.0, I * 0.5, 0.1, None);
    let e = |v: f64| Vector6::new(v, 0.0, 0.0, 0.0, 0.0, 0.0);
    // u0 = −2·1 − 3·0.1·1 − 0 (e_{−1} := e_0)                  = −2.3
    assert_relative_eq!(pid.step(&e(1.0))[0], -2.3, epsilon = 1e-12);
    // u1 = −2·2 − 0.3·(1+2) − 5·(2−1)                          = −9.9
    assert_relative_eq!(pid.step(&e(2.0))[0], -9.9, epsilon = 1e-12);
    // u2 = −2·(−1) − 0.3·(1+2−1) − 5·(−1−2)                    = 16.4
    assert_relative_eq!(pid.step(&e(-1.0))[0], 16.4, epsilon = 1e-12);
    assert_relative_eq!(pid.sum()[0], 2.0);
    // per-component gains act per component
    let kp = Matrix6::from_diagonal(&Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0));
    let mut pid = Pid::new(kp, Matrix6::zeros(), Matrix6::zeros(), 0.1, None);
    assert_relative_eq!(
        pid.step(&Vector6::repeat(1.0)),
        -Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
    );
}

#[test]
fn pid_integral_stop() {
    let I = Matrix6::identity();
    let stop = IntegralStop {
        v_p: 0.005,
        v_o: 0.07,
    };
    let mut pid = Pid::new(I, I, Matrix6::zeros(), 1.0, Some(stop));
    // outside (position error 0.01 > v_p): summed
    pid.step(&Vector6::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0));
    assert_relative_eq!(pid.sum()[0], 0.01);
    // inside both bounds: not summed, the frozen sum still acts
    let u = pid.step(&Vector6::new(0.004, 0.0, 0.0, 0.05, 0.0, 0.0));
    assert_relative_eq!(pid.sum()[0], 0.01);
    assert_relative_eq!(u[0], -0.004 - 0.01, epsilon = 1e-15);
    assert_relative_eq!(u[3], -0.05, epsilon = 1e-15);
    // position inside, orientation outside (0.08 > v_o): summed
    pid.step(&Vector6::new(0.004, 0.0, 0.0, 0.08, 0.0, 0.0));
    assert_relative_eq!(pid.sum()[0], 0.014, epsilon = 1e-15);
    assert_relative_eq!(pid.sum()[3], 0.08, epsilon = 1e-15);
    pid.reset();
    assert_eq!(pid.sum(), Vector6::zeros());
}

#[test]
fn friction_hand_computed() {
    assert_relative_eq!(effective_friction(0.9, 0.0).unwrap(), 0.9, epsilon = 1e-15);
    // tan(atan 0.9 − 0.1) = 0.7334352418741308
    assert_relative_eq!(
        effective_friction(0.9, 0.1).unwrap(),
        0.733_435_241_874_130_8,
        epsilon = 1e-14
    );
    assert_eq!(effective_friction(0.9, 0.9_f64.atan()), None);
    assert_eq!(effective_friction(-1.0, 0.0), None);
    // μ̃′ = √2/2 · 0.9 = 0.6364 (Table I: 0.64)
    assert_relative_eq!(
        linearised_friction(0.9),
        0.636_396_103_067_892_8,
        epsilon = 1e-15
    );
    let L = pyramid_block(0.5);
    let f = Vector3::new(0.1, -0.2, 1.0);
    let lz = L * f;
    assert_relative_eq!(
        lz,
        nalgebra::Vector4::new(0.4, 0.6, 0.7, 0.3),
        epsilon = 1e-15
    );
    assert_relative_eq!(soc_margin(0.3), 0.3 * 2f64.sqrt());
    assert_relative_eq!(required_friction(&Vector3::new(3.0, 4.0, 10.0)), 0.5);
    // pyramid with margin ⊂ SOC with √2 margin (the consistency argument of soc_margin)
    let mut rng = Rng(5);
    let (mu, eps) = (0.9, 0.3);
    let mp = linearised_friction(mu);
    for _ in 0..2000 {
        let f = Vector3::new(
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(0.0, 4.0),
        );
        if (pyramid_block(mp) * f).iter().all(|&v| v >= eps) {
            assert!(soc_slack(&f, mu, soc_margin(eps)) >= -1e-12);
        }
    }
}

#[test]
fn contact_frame_hemisphere() {
    let r = 0.012;
    let rule = TangentRule::default();
    let p_t = Vector3::new(0.1, 0.0, 0.2);
    // contact on the +x side of the tip: normal +x (into the object), t_x = e_z, t_y = n × t_x = −e_y
    let R = contact_frame(&p_t, &(p_t + Vector3::new(r, 0.0, 0.0)), r, 0.5, &rule).unwrap();
    assert_relative_eq!(
        R,
        Matrix3::new(0.0, 0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.0),
        epsilon = 1e-15
    );
    assert_relative_eq!(R.determinant(), 1.0, epsilon = 1e-15);
    // normal along the primary axis → secondary e_y: t_x = e_y, t_y = e_z × e_y = −e_x
    let R = contact_frame(&p_t, &(p_t + Vector3::new(0.0, 0.0, r)), r, 0.5, &rule).unwrap();
    assert_relative_eq!(R.column(2).into_owned(), Vector3::z(), epsilon = 1e-15);
    assert_relative_eq!(R.column(0).into_owned(), Vector3::y(), epsilon = 1e-15);
    assert_relative_eq!(R.column(1).into_owned(), -Vector3::x(), epsilon = 1e-15);
    // random directions: orthonormal, right-handed, normal through the contact point
    let mut rng = Rng(9);
    for _ in 0..500 {
        let d = rng.unit();
        let R = contact_frame(&p_t, &(p_t + d * r * 1.01), r, 0.5, &rule).unwrap();
        assert_relative_eq!(R.transpose() * R, Matrix3::identity(), epsilon = 1e-12);
        assert_relative_eq!(R.determinant(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(R.column(2).into_owned(), d, epsilon = 1e-12);
    }
    // point not on the hemisphere
    assert_eq!(
        contact_frame(&p_t, &(p_t + Vector3::new(0.03, 0.0, 0.0)), r, 0.5, &rule),
        Err(InputError::ContactOffFingertip)
    );
    assert_eq!(
        contact_frame(&p_t, &p_t, r, 0.5, &rule),
        Err(InputError::ContactOffFingertip)
    );
}

#[test]
fn contact_frame_rotated_tangent_axes() {
    let r = 0.012;
    let p_t = Vector3::new(0.1, 0.0, 0.2);
    // normal +x: θ = 0 gives t_x = e_z, t_y = −e_y; θ = 90° turns t_x onto the old t_y
    let quarter = TangentRule {
        rotation_rad: std::f64::consts::FRAC_PI_2,
        ..TangentRule::default()
    };
    let R = contact_frame(&p_t, &(p_t + Vector3::new(r, 0.0, 0.0)), r, 0.5, &quarter).unwrap();
    assert_relative_eq!(R.column(0).into_owned(), -Vector3::y(), epsilon = 1e-15);
    assert_relative_eq!(R.column(1).into_owned(), -Vector3::z(), epsilon = 1e-15);
    assert_relative_eq!(R.column(2).into_owned(), Vector3::x(), epsilon = 1e-15);
    // any θ: same normal, right-handed, t_x turned by exactly θ about n
    let mut rng = Rng(21);
    for _ in 0..300 {
        let theta = rng.range(-3.1, 3.1);
        let rule = TangentRule {
            rotation_rad: theta,
            ..TangentRule::default()
        };
        let d = rng.unit();
        let pc = p_t + d * r;
        let R0 = contact_frame(&p_t, &pc, r, 0.5, &TangentRule::default()).unwrap();
        let R = contact_frame(&p_t, &pc, r, 0.5, &rule).unwrap();
        assert_relative_eq!(R.transpose() * R, Matrix3::identity(), epsilon = 1e-12);
        assert_relative_eq!(R.determinant(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(
            R.column(2).into_owned(),
            R0.column(2).into_owned(),
            epsilon = 1e-15
        );
        let (c, s) = (theta.cos(), theta.sin());
        assert_relative_eq!(R.column(0).dot(&R0.column(0)), c, epsilon = 1e-12);
        assert_relative_eq!(R.column(0).dot(&R0.column(1)), s, epsilon = 1e-12);
    }
    // out of range: refused naming the field
    for bad in [4.0, f64::NAN, f64::INFINITY] {
        let mut p = ControllerParams::table_i(LawKind::Proposed);
        p.tangent_rule.rotation_rad = bad;
        match p.validate() {
            Err(ParamError::Invalid { field, .. }) => {
                assert_eq!(field, "tangent_rule.rotation_rad")
            }
            other => panic!("rotation {bad} accepted: {other:?}"),
        }
    }
}

#[test]
fn pseudo_inverse_matches_svd() {
    let mut rng = Rng(13);
    for k in [9usize, 12] {
        let A = DMatrix::from_fn(6, k, |_, _| rng.range(-1.0, 1.0));
        let u = Vector6::from_fn(|_, _| rng.range(-1.0, 1.0));
        let mut f = DVector::zeros(k);
        pinv_apply(&A, &u, &mut f);
        let pinv = A.clone().pseudo_inverse(1e-12).unwrap();
        let uu = DVector::from_column_slice(u.as_slice());
        assert_relative_eq!(f, &pinv * &uu, epsilon = 1e-10);
        assert_relative_eq!(&A * &f, uu, epsilon = 1e-10);
    }
    // rank-deficient: duplicate a row → still the Moore–Penrose solution
    let mut A = DMatrix::from_fn(6, 9, |_, _| rng.range(-1.0, 1.0));
    let r0 = A.row(0).into_owned();
    A.row_mut(5).copy_from(&r0);
    let u = Vector6::from_fn(|_, _| rng.range(-1.0, 1.0));
    let mut f = DVector::zeros(9);
    pinv_apply(&A, &u, &mut f);
    let pinv = A.clone().pseudo_inverse(1e-10).unwrap();
    assert_relative_eq!(
        f,
        &pinv * DVector::from_column_slice(u.as_slice()),
        epsilon = 1e-8
    );
}

#[test]
fn centroid_squeeze_hand_computed() {
    let p = [
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(3.0, 0.0, 0.0),
        Vector3::new(0.0, 3.0, 0.0),
    ];
    let mut uf = DVector::zeros(9);
    centroid_squeeze(&p, 2.0, &mut uf);
    // p̄ = (1, 1, 0); u_f = 2 (p̄ − p_i)
    let expect = DVector::from_vec(vec![2.0, 2.0, 0.0, -4.0, 2.0, 0.0, 2.0, -4.0, 0.0]);
    assert_relative_eq!(uf, expect, epsilon = 1e-15);
    // in Ker(Ĝ) for p_a anywhere
    let mut G = DMatrix::zeros(6, 9);
    grasp_map_hat(&p, &Vector3::new(0.3, -0.7, 0.2), &mut G);
    assert_relative_eq!(&G * &uf, DVector::zeros(6), epsilon = 1e-12);
}

#[test]
fn params_defaults_serde_and_validation() {
    let p = ControllerParams::default();
    assert_eq!(p.kp, [10.02; 6]);
    assert_eq!(p.ki, [4.0; 6]);
    assert_eq!(p.kd, [4.05; 6]);
    assert_eq!(
        (p.kf, p.mu_hat, p.alpha_rad, p.epsilon, p.ts),
        (10.0, 0.9, 0.0, 0.3, 0.003)
    );
    p.validate().unwrap();
    let js = serde_json::to_string(&p).unwrap();
    let back: ControllerParams = serde_json::from_str(&js).unwrap();
    assert_eq!(back, p);
    let partial: ControllerParams =
        serde_json::from_str(r#"{"law":"conventional_gfo","torque_limits":{"symmetric":0.7}}"#)
            .unwrap();
    assert_eq!(partial.law, LawKind::ConventionalGfo);
    assert_eq!(partial.torque_limits, TorqueLimits::Symmetric(0.7));
    assert!(serde_json::from_str::<ControllerParams>(r#"{"kpp":[1,1,1,1,1,1]}"#).is_err());
    let bad = |f: fn(&mut ControllerParams)| {
        let mut p = ControllerParams::default();
        f(&mut p);
        p.validate().unwrap_err()
    };
    assert!(matches!(
        bad(|p| p.kp[2] = 0.0),
        ParamError::Invalid { field: "kp", .. }
    ));
    assert!(matches!(
        bad(|p| p.ts = -1.0),
        ParamError::Invalid { field: "ts", .. }
    ));
    assert!(matches!(
        bad(|p| p.mu_hat = f64::NAN),
        ParamError::Invalid {
            field: "mu_hat",
            ..
        }
    ));
    assert!(matches!(
        bad(|p| p.alpha_rad = 1.0),
        ParamError::Invalid {
            field: "alpha_rad",
            ..
        }
    ));
    assert!(matches!(
        bad(|p| p.epsilon = -0.1),
        ParamError::Invalid {
            field: "epsilon",
            ..
        }
    ));
    assert!(matches!(
        bad(|p| p.torque_limits = TorqueLimits::Symmetric(0.0)),
        ParamError::Invalid {
            field: "torque_limits",
            ..
        }
    ));
    assert!(
        TorqueLimits::PerJoint {
            min: vec![0.0; 9],
            max: vec![0.0; 9]
        }
        .expand(9)
        .is_err()
    );
    assert!(TorqueLimits::Symmetric(0.7).expand(9).is_ok());
}
