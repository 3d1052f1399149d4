//! Tests of the hand model: FK against hand-computed cases, J_h against finite
//! differences, M_h / C_h q̇ / g against energy, scaling, configurations, validation.
#![allow(non_snake_case)]
// Index loops mirror the equations (joint j, body b); iterator forms obscure them.
#![allow(clippy::needless_range_loop)]

use hand_model::*;
use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, UnitQuaternion, Vector3};

fn model(cfg: &HandConfig) -> HandModel {
    HandModel::allegro(cfg).expect("valid config")
}

/// A deterministic pseudo-random sequence in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn q(&mut self, m: &HandModel) -> Vec<f64> {
        m.joint_limits()
            .iter()
            .map(|(lo, hi)| lo + (hi - lo) * self.next())
            .collect()
    }
    fn v(&mut self, m: usize, s: f64) -> Vec<f64> {
        (0..m).map(|_| s * (2.0 * self.next() - 1.0)).collect()
    }
}

fn fk(m: &HandModel, q: &[f64]) -> HandWorkspace {
    let mut ws = m.workspace();
    m.forward_kinematics(q, &mut ws).unwrap();
    ws
}

fn assert_vec_close(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64, what: &str) {
    assert!(
        (a - b).norm() < tol,
        "{what}: {a:?} vs {b:?} (|d| = {:e})",
        (a - b).norm()
    );
}

/// One finger with j0, j1, j2 actuated and all locked angles zero.
fn single(finger: FingerName, scale: f64) -> HandConfig {
    HandConfig {
        length_scale: scale,
        mass_scale: 1.0,
        fingers: vec![FingerSelection {
            finger,
            actuated: [0, 1, 2],
            locked_angles_rad: [0.0; 4],
        }],
    }
}

#[test]
fn paper_default_config() {
    let c = HandConfig::paper_default(10.0);
    assert_eq!(c.length_scale, 10.0);
    assert_eq!(c.mass_scale, 1.0);
    let names: Vec<_> = c.fingers.iter().map(|f| f.finger).collect();
    assert_eq!(
        names,
        [FingerName::Index, FingerName::Middle, FingerName::Thumb]
    );
    for f in &c.fingers {
        assert_eq!(f.actuated, [0, 1, 2]);
        assert!((f.locked_angles_rad[3] - 45f64.to_radians()).abs() < 1e-15);
    }
    let m = model(&c);
    assert_eq!(m.n_fingers(), 3);
    assert_eq!(m.n_joints(), 9);
    assert_eq!(
        m.joint_names(),
        [
            "joint_0.0",
            "joint_1.0",
            "joint_2.0",
            "joint_4.0",
            "joint_5.0",
            "joint_6.0",
            "joint_12.0",
            "joint_13.0",
            "joint_14.0"
        ]
    );
    assert!((m.fingertip_radius() - 0.12).abs() < 1e-15);
    assert_vec_close(
        &m.p_ft_F(0),
        &Vector3::new(0.0, 0.0, 0.267),
        1e-12,
        "p_ft index",
    );
    assert_vec_close(
        &m.p_ft_F(2),
        &Vector3::new(0.0, 0.0, 0.423),
        1e-12,
        "p_ft thumb",
    );
    assert_eq!(m.joint_limits()[0], (-0.47, 0.47));
    assert_eq!(m.joint_limits()[6], (0.263, 1.396));
    let home = m.nominal_q();
    let d = [0.0, -10.0, 45.0, 0.0, -10.0, 45.0, 60.0, 25.0, 15.0].map(f64::to_radians);
    for (a, b) in home.iter().zip(d) {
        assert!((a - b).abs() < 1e-15);
    }
}

#[test]
fn fk_zero_pose_index_from_chain_lengths() {
    let m = model(&single(FingerName::Index, 1.0));
    let ws = fk(&m, &[0.0; 3]);
    let base = Vector3::new(0.0, 0.0435, -0.001542);
    let R = Rotation3::from_axis_angle(&Vector3::x_axis(), -0.08726646255);
    let F = base + R * Vector3::new(0.0, 0.0, 0.0164 + 0.054 + 0.0384);
    let tip = base + R * Vector3::new(0.0, 0.0, 0.0164 + 0.054 + 0.0384 + 0.0267);
    assert_vec_close(&ws.frames[0].X_PF.translation.vector, &F, 1e-12, "p_f");
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-12, "p_t");
    // F_i axes: the base roll only
    let d = ws.frames[0].X_PF.rotation.to_rotation_matrix().matrix() - R.matrix();
    assert!(d.norm() < 1e-12);
}

#[test]
fn fk_middle_flexion_curls_toward_plus_x() {
    let m = model(&single(FingerName::Middle, 1.0));
    let ws = fk(&m, &[0.0, std::f64::consts::FRAC_PI_2, 0.0]);
    // j1 at 90°: the chain after j1 points along +x
    let tip = Vector3::new(0.054 + 0.0384 + 0.0267, 0.0, 0.0007 + 0.0164);
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-12, "p_t");
    // ab/adduction j0 = +30° swings the straight finger's tip... it stays on the z axis
    let ws = fk(&m, &[0.5, 0.0, 0.0]);
    let tip = Vector3::new(0.0, 0.0, 0.0007 + 0.0164 + 0.054 + 0.0384 + 0.0267);
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-12, "p_t j0");
    // j0 then flexion: the tip leaves the x-z plane toward +y for positive j0
    let ws = fk(&m, &[0.3, 0.5, 0.0]);
    let r = 0.054 + 0.0384 + 0.0267;
    let tip = Vector3::new(
        0.3f64.cos() * 0.5f64.sin() * r,
        0.3f64.sin() * 0.5f64.sin() * r,
        0.0171 + 0.5f64.cos() * r,
    );
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-12, "p_t j0+j1");
}

#[test]
fn thumb_base_transform() {
    // URDF rpy (0, -1.65806, -1.5708) equals the MJCF quaternion of th_base.
    let q_urdf = UnitQuaternion::from_euler_angles(0.0, -1.65806278845, -1.5707963259);
    let q_mjcf = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        0.47771409298610185,
        -0.52133410147665,
        -0.52133410147665,
        -0.47771409298610185,
    ));
    let ang = q_urdf.angle_to(&q_mjcf);
    assert!(
        ang < 1e-5,
        "URDF vs MJCF thumb base rotation differ by {ang} rad"
    );
    // Zero pose of the thumb against the link origins of Drake's SDF (its hand_root is
    // 0.095 m below palm_link): link_13, link_14, link_15.
    let m = model(&single(FingerName::Thumb, 1.0));
    let ws = fk(&m, &[0.0; 3]);
    let F = ws.frames[0].X_PF.translation.vector;
    assert_vec_close(
        &F,
        &Vector3::new(-0.0132, 0.125565, 0.012616 - 0.095),
        2e-5,
        "thumb F",
    );
    // and the tip by hand: F + R_F (0, 0, 0.0423), with R_F = R_base (joints at zero)
    let tip = F + q_urdf * Vector3::new(0.0, 0.0, 0.0423);
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-6, "thumb tip");
    // the thumb base itself: j12 origin is the URDF xyz
    let mut Jv = Matrix3::zeros();
    let mut Jw = Matrix3::zeros();
    m.distal_point_jacobian(&ws, 0, &Vector3::zeros(), &mut Jv, &mut Jw);
    // axis of j12 is −x of its frame: Drake's SDF gives it in the model frame
    let axis = Vector3::new(0.0, -0.087156, -0.996195);
    assert_vec_close(&Jw.column(0).into_owned(), &axis, 1e-6, "j12 axis");
    assert_vec_close(
        &Jw.column(0).into_owned(),
        &(q_urdf * -Vector3::x()),
        1e-12,
        "j12 axis",
    );
    // j13 axis in Drake: (0, 0.996195, -0.087156); j14 axis: (1, 0, 0)
    assert_vec_close(
        &Jw.column(1).into_owned(),
        &Vector3::new(0.0, 0.996195, -0.087156),
        1e-6,
        "j13",
    );
    assert_vec_close(&Jw.column(2).into_owned(), &Vector3::x(), 1e-6, "j14");
}

#[test]
fn locked_joint_moves_the_fingertip_frame() {
    let mut c = single(FingerName::Index, 1.0);
    c.fingers[0].locked_angles_rad[3] = std::f64::consts::FRAC_PI_2;
    let m = model(&c);
    let ws = fk(&m, &[0.0; 3]);
    let base = Vector3::new(0.0, 0.0435, -0.001542);
    let R = Rotation3::from_axis_angle(&Vector3::x_axis(), -0.08726646255);
    let tip = base + R * Vector3::new(0.0267, 0.0, 0.0164 + 0.054 + 0.0384);
    assert_vec_close(&ws.frames[0].p_t_P, &tip, 1e-12, "p_t with j3 = 90°");
}

fn vee_of_dR(Rp: &Matrix3<f64>, Rm: &Matrix3<f64>, R: &Matrix3<f64>, h: f64) -> Vector3<f64> {
    let W = (Rp - Rm) / (2.0 * h) * R.transpose();
    Vector3::new(
        W[(2, 1)] - W[(1, 2)],
        W[(0, 2)] - W[(2, 0)],
        W[(1, 0)] - W[(0, 1)],
    ) * 0.5
}

#[test]
fn jacobians_match_finite_differences() {
    for cfg in [
        HandConfig::paper_default(1.0),
        HandConfig::four_finger(10.0),
    ] {
        let m = model(&cfg);
        let n = m.n_fingers();
        let mut rng = Lcg(7);
        for _ in 0..20 {
            let q = rng.q(&m);
            let ws = fk(&m, &q);
            let p_fc: Vec<Vector3<f64>> = (0..n)
                .map(|i| {
                    m.p_ft_F(i)
                        + Vector3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5)
                            * m.fingertip_radius()
                })
                .collect();
            let mut J = DMatrix::zeros(3 * n, 3 * n);
            m.contact_jacobian(&ws, &p_fc, &mut J).unwrap();
            let h = 1e-6;
            for j in 0..3 * n {
                let mut qp = q.clone();
                qp[j] += h;
                let mut qm = q.clone();
                qm[j] -= h;
                let wp = fk(&m, &qp);
                let wm = fk(&m, &qm);
                for i in 0..n {
                    let pp = wp.frames[i].X_PF * nalgebra::Point3::from(p_fc[i]);
                    let pm = wm.frames[i].X_PF * nalgebra::Point3::from(p_fc[i]);
                    let fd = (pp - pm) / (2.0 * h);
                    let an = J.fixed_view::<3, 1>(3 * i, j).into_owned();
                    assert!(
                        (fd - an).norm() < 1e-6 * cfg.length_scale,
                        "J_h col {j} finger {i}"
                    );
                    // rotational Jacobian
                    let mut Jv = Matrix3::zeros();
                    let mut Jw = Matrix3::zeros();
                    let p = (ws.frames[i].X_PF * nalgebra::Point3::from(p_fc[i])).coords;
                    m.distal_point_jacobian(&ws, i, &p, &mut Jv, &mut Jw);
                    if m.finger_of_joint(j) == i {
                        let k = j - 3 * i;
                        assert!((Jv.column(k) - an).norm() < 1e-12);
                        let w = vee_of_dR(
                            wp.frames[i].X_PF.rotation.to_rotation_matrix().matrix(),
                            wm.frames[i].X_PF.rotation.to_rotation_matrix().matrix(),
                            ws.frames[i].X_PF.rotation.to_rotation_matrix().matrix(),
                            h,
                        );
                        assert!((w - Jw.column(k)).norm() < 1e-7, "J_w col {k} finger {i}");
                    } else {
                        assert_eq!(an, Vector3::zeros(), "block diagonal");
                    }
                }
            }
        }
    }
}

/// J̇_v q̇ of a distal material point against a central difference in time of its
/// velocity J_v(q(t)) q̇ along q(t) = q + t q̇ (q̈ = 0).
#[test]
fn bias_acceleration_matches_the_time_derivative_of_the_point_velocity() {
    for cfg in [
        HandConfig::paper_default(1.0),
        HandConfig::four_finger(10.0),
    ] {
        let m = model(&cfg);
        let n = m.n_fingers();
        let mut rng = Lcg(11);
        for _ in 0..20 {
            let q = rng.q(&m);
            let qd = rng.v(3 * n, 3.0);
            let ws = fk(&m, &q);
            let h = 1e-5;
            let at = |t: f64| {
                let qt: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + t * b).collect();
                fk(&m, &qt)
            };
            let (wp, wm) = (at(h), at(-h));
            for i in 0..n {
                let p_F = m.p_ft_F(i) + Vector3::new(0.3, -0.2, 0.5) * m.fingertip_radius();
                let qd_i = [qd[3 * i], qd[3 * i + 1], qd[3 * i + 2]];
                let v = |w: &HandWorkspace| {
                    let p = (w.frames[i].X_PF * nalgebra::Point3::from(p_F)).coords;
                    let (mut Jv, mut Jw) = (Matrix3::zeros(), Matrix3::zeros());
                    m.distal_point_jacobian(w, i, &p, &mut Jv, &mut Jw);
                    Jv * Vector3::from(qd_i)
                };
                let fd = (v(&wp) - v(&wm)) / (2.0 * h);
                let p = (ws.frames[i].X_PF * nalgebra::Point3::from(p_F)).coords;
                let an = m.distal_point_bias_acceleration(&ws, i, &p, &qd_i);
                assert!(
                    (fd - an).norm() < 1e-6 * (1.0 + an.norm()),
                    "finger {i}: {fd:?} vs {an:?}"
                );
            }
        }
        let ws = fk(&m, &rng.q(&m));
        assert!(
            m.distal_point_bias_acceleration(&ws, n, &Vector3::zeros(), &[1.0; 3])
                .iter()
                .all(|x| x.is_nan())
        );
    }
}

#[test]
fn mass_matrix_symmetric_positive_definite() {
    for cfg in [
        HandConfig::paper_default(1.0),
        HandConfig::paper_default(10.0),
        HandConfig::four_finger(1.0),
    ] {
        let m = model(&cfg);
        let mut rng = Lcg(3);
        let mut M = DMatrix::zeros(0, 0);
        for _ in 0..50 {
            let q = rng.q(&m);
            let mut ws = fk(&m, &q);
            m.mass_matrix(&mut ws, &mut M);
            assert_eq!(M.shape(), (m.n_joints(), m.n_joints()));
            assert!((&M - M.transpose()).norm() <= 1e-15 * M.norm());
            let eig = M.clone().symmetric_eigen().eigenvalues;
            assert!(eig.min() > 0.0, "eigenvalues {eig}");
            // block diagonal
            for r in 0..m.n_joints() {
                for c in 0..m.n_joints() {
                    if r / 3 != c / 3 {
                        assert_eq!(M[(r, c)], 0.0);
                    }
                }
            }
        }
    }
}

/// M_h by hand for the straight middle finger: the flexion diagonal entries are the
/// moments of inertia about the joint axes, Σ_l (I_yy,l + m_l (x_l² + z_l²)) over the
/// links beyond the joint (parallel-axis theorem with Drake's I_yy and the menagerie
/// CoMs), and M[0][0] is Σ_l (I_zz,l + m_l (x_l² + y_l²)).
#[test]
fn mass_matrix_by_hand_straight_finger() {
    let m = model(&single(FingerName::Middle, 1.0));
    let mut ws = fk(&m, &[0.0; 3]);
    let mut M = DMatrix::zeros(3, 3);
    m.mass_matrix(&mut ws, &mut M);
    // (mass, CoM (x, y, z) above the j1 origin, I_yy, I_zz); link 0 CoM is below j1
    let c3 = [
        (0.0096 * -0.0005208061494458402 + 0.0168 * -3.893121452535822e-19) / 0.0264,
        (0.0096 * -3.324990719006197e-06 + 0.0168 * 1.8180142632124828e-19) / 0.0264,
        (0.0096 * 0.007251289722540718 + 0.0168 * 0.026537503987435297) / 0.0264,
    ];
    let links = [
        (
            0.0119,
            [
                -0.0007781271910118962,
                -1.0286743408841952e-05,
                0.008282493391110582 - 0.0164,
            ],
            1.179e-06,
            1.497e-06,
        ),
        (
            0.065,
            [
                2.7523314156755777e-08,
                -9.059553557254605e-05,
                0.026999769560836905,
            ],
            7.438e-05,
            0.5406e-05,
        ),
        (
            0.0355,
            [
                -0.0001928815783625245,
                -7.790416435507658e-05,
                0.054 + 0.022586011487054032,
            ],
            3.105e-05,
            0.3203e-05,
        ),
        (
            0.0264,
            [c3[0], c3[1], 0.054 + 0.0384 + c3[2]],
            1.182e-05,
            0.2484e-05,
        ),
    ];
    let m00: f64 = links
        .iter()
        .map(|(ml, c, _, izz)| izz + ml * (c[0] * c[0] + c[1] * c[1]))
        .sum();
    let m11: f64 = links[1..]
        .iter()
        .map(|(ml, c, iyy, _)| iyy + ml * (c[0] * c[0] + c[2] * c[2]))
        .sum();
    let m22: f64 = links[2..]
        .iter()
        .map(|(ml, c, iyy, _)| iyy + ml * (c[0] * c[0] + (c[2] - 0.054) * (c[2] - 0.054)))
        .sum();
    assert!((M[(0, 0)] - m00).abs() < 1e-15, "{} vs {m00}", M[(0, 0)]);
    assert!((M[(1, 1)] - m11).abs() < 1e-15, "{} vs {m11}", M[(1, 1)]);
    assert!((M[(2, 2)] - m22).abs() < 1e-15, "{} vs {m22}", M[(2, 2)]);
}

/// Polarisation identity of the kinetic energy: q̇ᵀ M v = T(q̇ + v) − T(q̇) − T(v).
#[test]
fn kinetic_energy_polarisation() {
    let m = model(&HandConfig::paper_default(10.0));
    let mut rng = Lcg(11);
    let q = rng.q(&m);
    let mut ws = fk(&m, &q);
    let mut M = DMatrix::zeros(9, 9);
    m.mass_matrix(&mut ws, &mut M);
    let a = rng.v(9, 1.0);
    let b = rng.v(9, 1.0);
    let s: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x + y).collect();
    let lhs = DVector::from_column_slice(&a).dot(&(&M * DVector::from_column_slice(&b)));
    let rhs = m.kinetic_energy(&ws, &s) - m.kinetic_energy(&ws, &a) - m.kinetic_energy(&ws, &b);
    assert!((lhs - rhs).abs() < 1e-12 * lhs.abs().max(1e-6));
}

#[test]
fn coriolis_matches_christoffel_form_of_finite_differences_of_M() {
    for cfg in [
        HandConfig::paper_default(1.0),
        HandConfig::four_finger(10.0),
    ] {
        let m = model(&cfg);
        let nj = m.n_joints();
        let mut rng = Lcg(5);
        for _ in 0..10 {
            let q = rng.q(&m);
            let qd = rng.v(nj, 2.0);
            let mut ws = fk(&m, &q);
            let mut c = DVector::zeros(nj);
            m.coriolis(&mut ws, &qd, &mut c);
            // dM/dq_k by central differences
            let h = 1e-6;
            let mut dM = Vec::new();
            for k in 0..nj {
                let mut Mp = DMatrix::zeros(nj, nj);
                let mut Mm = DMatrix::zeros(nj, nj);
                let mut qp = q.clone();
                qp[k] += h;
                let mut qm = q.clone();
                qm[k] -= h;
                let mut wp = fk(&m, &qp);
                let mut wm = fk(&m, &qm);
                m.mass_matrix(&mut wp, &mut Mp);
                m.mass_matrix(&mut wm, &mut Mm);
                dM.push((Mp - Mm) / (2.0 * h));
            }
            // c_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k
            let mut cc: DVector<f64> = DVector::zeros(nj);
            for i in 0..nj {
                for j in 0..nj {
                    for k in 0..nj {
                        cc[i] += (dM[k][(i, j)] - 0.5 * dM[i][(j, k)]) * qd[j] * qd[k];
                    }
                }
            }
            let scale = cc.norm().max(1e-12);
            assert!(
                (&c - &cc).norm() < 1e-5 * scale,
                "C q̇ {c} vs Christoffel {cc}"
            );
            // Ṁ − 2C skew-symmetry implies q̇ᵀ(Ṁ q̇ − 2 C q̇) = 0
            let mut Mdot = DMatrix::zeros(nj, nj);
            for k in 0..nj {
                Mdot += &dM[k] * qd[k];
            }
            let qdv = DVector::from_column_slice(&qd);
            let s = qdv.dot(&(&Mdot * &qdv)) - 2.0 * qdv.dot(&c);
            assert!(s.abs() < 1e-5 * qdv.dot(&(&Mdot * &qdv)).abs().max(scale * qdv.norm()));
        }
    }
}

#[test]
fn gravity_is_gradient_of_potential() {
    for cfg in [
        HandConfig::paper_default(1.0),
        HandConfig::four_finger(10.0),
    ] {
        let m = model(&cfg);
        let nj = m.n_joints();
        let mut rng = Lcg(9);
        for _ in 0..10 {
            let q = rng.q(&m);
            let gP = Vector3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5).normalize()
                * 9.81;
            let mut ws = fk(&m, &q);
            let mut g = DVector::zeros(nj);
            m.gravity_torques(&mut ws, &gP, &mut g);
            let h = 1e-6;
            for j in 0..nj {
                let mut qp = q.clone();
                qp[j] += h;
                let mut qm = q.clone();
                qm[j] -= h;
                let fd = (m.potential_energy(&fk(&m, &qp), &gP)
                    - m.potential_energy(&fk(&m, &qm), &gP))
                    / (2.0 * h);
                assert!(
                    (fd - g[j]).abs() < 1e-7 * cfg.length_scale,
                    "g[{j}] {} vs {fd}",
                    g[j]
                );
            }
        }
    }
}

#[test]
fn gravity_sign_and_magnitude_by_hand() {
    // Middle finger straight along +z, gravity along −x (the palm, which faces +x,
    // points up): positive flexion lifts the tip toward +x, so V grows with j1 and
    // g[1] > 0 is the holding torque. By hand, ∂x/∂q1 of a point at height h above j1
    // is h, so g[1] = 9.81 Σ_b m_b h_b with the menagerie CoM heights.
    let m = model(&single(FingerName::Middle, 1.0));
    let mut ws = fk(&m, &[0.0; 3]);
    let mut g = DVector::zeros(3);
    m.gravity_torques(&mut ws, &Vector3::new(-9.81, 0.0, 0.0), &mut g);
    let c3 = (0.0096 * 0.007251289722540718 + 0.0168 * 0.026537503987435297) / 0.0264;
    let g1 = 9.81
        * (0.065 * 0.026999769560836905
            + 0.0355 * (0.054 + 0.022586011487054032)
            + 0.0264 * (0.054 + 0.0384 + c3));
    let g2 = 9.81 * (0.0355 * 0.022586011487054032 + 0.0264 * (0.0384 + c3));
    assert!((g[1] - g1).abs() < 1e-12, "{} vs {g1}", g[1]);
    assert!((g[2] - g2).abs() < 1e-12, "{} vs {g2}", g[2]);
    assert!(g[0].abs() < 1e-4); // only the tiny lateral CoM offsets
    let mass = m.finger_mass(0);
    assert!((mass - (0.0119 + 0.065 + 0.0355 + 0.0264)).abs() < 1e-12);
}

#[test]
fn energy_is_conserved_without_torque() {
    // RK4 with τ = 0 under gravity: T + V stays constant (checks M, C q̇, g together).
    let m = model(&HandConfig::paper_default(10.0));
    let nj = m.n_joints();
    let gP = Vector3::new(-9.81, 0.0, -1.0);
    let mut ws = m.workspace();
    let mut q = m.nominal_q();
    let mut qd = vec![0.3; nj];
    let tau = vec![0.0; nj];
    let energy = |ws: &mut HandWorkspace, q: &[f64], qd: &[f64]| {
        m.forward_kinematics(q, ws).unwrap();
        m.kinetic_energy(ws, qd) + m.potential_energy(ws, &gP)
    };
    let e0 = energy(&mut ws, &q, &qd);
    let dt = 2e-4;
    let mut acc = DVector::zeros(nj);
    let mut f = |ws: &mut HandWorkspace, q: &[f64], qd: &[f64]| -> (Vec<f64>, Vec<f64>) {
        m.forward_kinematics(q, ws).unwrap();
        m.forward_dynamics(ws, qd, &tau, &gP, &mut acc).unwrap();
        (qd.to_vec(), acc.iter().cloned().collect())
    };
    let mut emax: f64 = 0.0;
    for _ in 0..1000 {
        let (k1q, k1v) = f(&mut ws, &q, &qd);
        let add = |a: &[f64], b: &[f64], s: f64| {
            a.iter().zip(b).map(|(x, y)| x + s * y).collect::<Vec<_>>()
        };
        let (k2q, k2v) = f(&mut ws, &add(&q, &k1q, dt / 2.0), &add(&qd, &k1v, dt / 2.0));
        let (k3q, k3v) = f(&mut ws, &add(&q, &k2q, dt / 2.0), &add(&qd, &k2v, dt / 2.0));
        let (k4q, k4v) = f(&mut ws, &add(&q, &k3q, dt), &add(&qd, &k3v, dt));
        for j in 0..nj {
            q[j] += dt / 6.0 * (k1q[j] + 2.0 * k2q[j] + 2.0 * k3q[j] + k4q[j]);
            qd[j] += dt / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j]);
        }
        let e = energy(&mut ws, &q, &qd);
        emax = emax.max((e - e0).abs());
    }
    let t = {
        m.forward_kinematics(&q, &mut ws).unwrap();
        m.kinetic_energy(&ws, &qd)
    };
    assert!(t > 1e-3, "the hand moved (T = {t})");
    assert!(emax < 1e-8 * (t + e0.abs()), "energy drift {emax}");
}

#[test]
fn forward_and_inverse_dynamics_agree() {
    let m = model(&HandConfig::four_finger(10.0));
    let nj = m.n_joints();
    let mut rng = Lcg(21);
    let q = rng.q(&m);
    let qd = rng.v(nj, 1.0);
    let qdd = rng.v(nj, 5.0);
    let gP = Vector3::new(0.0, 0.0, -9.81);
    let ws = fk(&m, &q);
    let mut tau = DVector::zeros(nj);
    m.inverse_dynamics(&ws, &qd, &qdd, &gP, &mut tau).unwrap();
    let mut acc = DVector::zeros(nj);
    m.forward_dynamics(&ws, &qd, tau.as_slice(), &gP, &mut acc)
        .unwrap();
    assert!((acc - DVector::from_column_slice(&qdd)).norm() < 1e-9);
}

#[test]
fn length_scale_scales_positions_and_mass_matrix() {
    let m1 = model(&HandConfig::paper_default(1.0));
    let m10 = model(&HandConfig::paper_default(10.0));
    let mut rng = Lcg(1);
    for _ in 0..10 {
        let q = rng.q(&m1);
        let mut w1 = fk(&m1, &q);
        let mut w10 = fk(&m10, &q);
        for i in 0..3 {
            assert_vec_close(
                &(w1.frames[i].p_t_P * 10.0),
                &w10.frames[i].p_t_P,
                1e-12,
                "p_t ×10",
            );
            assert_vec_close(
                &(w1.frames[i].X_PF.translation.vector * 10.0),
                &w10.frames[i].X_PF.translation.vector,
                1e-12,
                "p_f ×10",
            );
        }
        let mut M1 = DMatrix::zeros(9, 9);
        let mut M10 = DMatrix::zeros(9, 9);
        m1.mass_matrix(&mut w1, &mut M1);
        m10.mass_matrix(&mut w10, &mut M10);
        assert!((&M1 * 100.0 - &M10).norm() < 1e-12 * M10.norm());
        let gP = Vector3::new(0.0, 0.0, -9.81);
        let mut g1 = DVector::zeros(9);
        let mut g10 = DVector::zeros(9);
        m1.gravity_torques(&mut w1, &gP, &mut g1);
        m10.gravity_torques(&mut w10, &gP, &mut g10);
        assert!((&g1 * 10.0 - &g10).norm() < 1e-12 * g10.norm());
    }
    assert!((m10.fingertip_radius() - 0.12).abs() < 1e-15);
    // mass_scale multiplies M
    let mut c = HandConfig::paper_default(10.0);
    c.mass_scale = 2.0;
    let m2 = model(&c);
    let q = m2.nominal_q();
    let mut wa = fk(&m10, &q);
    let mut wb = fk(&m2, &q);
    let mut Ma = DMatrix::zeros(9, 9);
    let mut Mb = DMatrix::zeros(9, 9);
    m10.mass_matrix(&mut wa, &mut Ma);
    m2.mass_matrix(&mut wb, &mut Mb);
    assert!((&Ma * 2.0 - &Mb).norm() < 1e-12 * Mb.norm());
}

#[test]
fn four_finger_config_works() {
    let m = model(&HandConfig::four_finger(10.0));
    assert_eq!((m.n_fingers(), m.n_joints()), (4, 12));
    assert_eq!(m.finger_name(2), FingerName::Ring);
    assert_eq!(m.finger_of_joint(11), 3);
    let ws = fk(&m, &m.nominal_q());
    let p: Vec<_> = (0..4).map(|i| m.p_ft_F(i)).collect();
    let mut J = DMatrix::zeros(12, 12);
    m.contact_jacobian(&ws, &p, &mut J).unwrap();
    let s = J.clone().svd(false, false).singular_values;
    assert!(
        s.min() > 1e-3 * s.max(),
        "J_h well conditioned at home: {s}"
    );
    // ring is the mirror of index about the x-z plane (zero ab/adduction at home)
    let (a, b) = (ws.frames[0].p_t_P, ws.frames[2].p_t_P);
    assert_vec_close(
        &a,
        &Vector3::new(b.x, -b.y, b.z),
        1e-12,
        "index/ring mirror",
    );
}

#[test]
fn paper_default_jacobian_invertible_at_home() {
    let m = model(&HandConfig::paper_default(10.0));
    let ws = m.workspace();
    let p: Vec<_> = (0..3).map(|i| m.p_ft_F(i)).collect();
    let mut J = DMatrix::zeros(9, 9);
    m.contact_jacobian(&ws, &p, &mut J).unwrap();
    assert!(J.determinant().abs() > 1e-6);
}

fn config_err(c: &HandConfig) -> String {
    match HandModel::allegro(c) {
        Err(HandError::Config(s)) => s,
        other => panic!("expected a config error, got {other:?}"),
    }
}

#[test]
fn bad_configs_are_rejected_naming_the_field() {
    let mut c = HandConfig::paper_default(10.0);
    c.fingers[2].finger = FingerName::Index;
    assert!(config_err(&c).contains("fingers[2].finger"));

    let mut c = HandConfig::paper_default(10.0);
    c.fingers[1].actuated = [0, 2, 1];
    assert!(config_err(&c).contains("fingers[1].actuated"));
    c.fingers[1].actuated = [1, 1, 2];
    assert!(config_err(&c).contains("fingers[1].actuated"));
    c.fingers[1].actuated = [1, 2, 4];
    assert!(config_err(&c).contains("fingers[1].actuated"));

    for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let c = HandConfig::paper_default(s);
        assert!(config_err(&c).contains("length_scale"));
    }
    let mut c = HandConfig::paper_default(10.0);
    c.mass_scale = 0.0;
    assert!(config_err(&c).contains("mass_scale"));

    let mut c = HandConfig::paper_default(10.0);
    c.fingers[0].locked_angles_rad[3] = f64::NAN;
    assert!(config_err(&c).contains("fingers[0].locked_angles_rad[3]"));
    // NaN in an actuated entry is rejected too (the value is otherwise ignored)
    let mut c = HandConfig::paper_default(10.0);
    c.fingers[0].locked_angles_rad[3] = 3.0;
    let e = config_err(&c);
    assert!(
        e.contains("fingers[0].locked_angles_rad[3]") && e.contains("joint_3.0"),
        "{e}"
    );

    let mut c = HandConfig::paper_default(10.0);
    c.fingers.clear();
    assert!(config_err(&c).contains("fingers"));

    // JSON: unknown fields are rejected
    let e =
        HandConfig::from_json(r#"{"length_scale": 1, "mass_scale": 1, "fingers": [], "bogus": 1}"#)
            .unwrap_err();
    assert!(matches!(e, HandError::Config(s) if s.contains("bogus")));
}

#[test]
fn config_json_round_trip() {
    let c = HandConfig::paper_default(10.0);
    let s = serde_json::to_string(&c).unwrap();
    assert!(s.contains("\"thumb\""));
    assert_eq!(HandConfig::from_json(&s).unwrap(), c);
}

#[test]
fn bad_inputs_are_rejected() {
    let m = model(&HandConfig::paper_default(10.0));
    let mut ws = m.workspace();
    let mut q = m.nominal_q();
    q[4] = f64::NAN;
    assert_eq!(
        m.forward_kinematics(&q, &mut ws),
        Err(HandError::NonFinite("q"))
    );
    assert_eq!(
        m.forward_kinematics(&q[..8], &mut ws),
        Err(HandError::Length {
            what: "q",
            expected: 9,
            got: 8
        })
    );
    let p = vec![Vector3::zeros(); 2];
    let mut J = DMatrix::zeros(9, 9);
    assert!(matches!(
        m.contact_jacobian(&ws, &p, &mut J),
        Err(HandError::Length { what: "p_fc_F", .. })
    ));
    let p = vec![Vector3::new(f64::NAN, 0.0, 0.0); 3];
    assert_eq!(
        m.contact_jacobian(&ws, &p, &mut J),
        Err(HandError::NonFinite("p_fc_F"))
    );
    let mut J = DMatrix::zeros(9, 8);
    let p = vec![Vector3::zeros(); 3];
    assert!(matches!(
        m.contact_jacobian(&ws, &p, &mut J),
        Err(HandError::Length { .. })
    ));
    let mut c = DVector::zeros(9);
    m.coriolis(&mut ws, &[f64::NAN; 9], &mut c);
    assert!(c.iter().all(|x| x.is_nan()));
    assert_eq!(
        m.try_coriolis(&ws, &[0.0; 3], &mut c),
        Err(HandError::Length {
            what: "qd",
            expected: 9,
            got: 3
        })
    );
    // a workspace of another model is refused
    let m4 = model(&HandConfig::four_finger(10.0));
    let mut ws4 = m4.workspace();
    assert!(matches!(
        m.forward_kinematics(&m.nominal_q(), &mut ws4),
        Err(HandError::Length { .. })
    ));
}

#[test]
fn ik_recovers_a_pose() {
    for cfg in [
        HandConfig::paper_default(10.0),
        HandConfig::four_finger(1.0),
    ] {
        let m = model(&cfg);
        let mut rng = Lcg(17);
        for _ in 0..10 {
            let q_true = rng.q(&m);
            let ws = fk(&m, &q_true);
            let targets: Vec<_> = ws.frames.iter().map(|f| f.p_t_P).collect();
            let sol = m
                .solve_ik(&targets, &m.nominal_q(), &IkOptions::default())
                .unwrap();
            assert!(sol.converged, "residuals {:?}", sol.residual_m);
            assert!(sol.max_residual_m < 1e-9);
            for (x, (lo, hi)) in sol.q.iter().zip(m.joint_limits()) {
                assert!(lo <= x && x <= hi);
            }
            let ws2 = fk(&m, &sol.q);
            for i in 0..m.n_fingers() {
                assert_vec_close(&ws2.frames[i].p_t_P, &targets[i], 1e-8, "ik fk");
            }
        }
    }
}

#[test]
fn ik_unreachable_target_reports_residual() {
    let m = model(&HandConfig::paper_default(1.0));
    let mut targets: Vec<_> = m.workspace().frames.iter().map(|f| f.p_t_P).collect();
    targets[1] = Vector3::new(0.0, 0.0, 1.0); // 1 m away: out of reach
    let sol = m
        .solve_ik(&targets, &m.nominal_q(), &IkOptions::default())
        .unwrap();
    assert!(!sol.converged);
    assert!(sol.residual_m[0] < 1e-9 && sol.residual_m[2] < 1e-9);
    assert!(sol.residual_m[1] > 0.7);
    assert!(
        m.solve_ik(&targets[..2], &m.nominal_q(), &IkOptions::default())
            .is_err()
    );
}

#[test]
fn perturbed_model_is_deterministic_and_close() {
    let c = HandConfig::paper_default(10.0);
    let nominal = model(&c);
    let zero = HandModel::allegro_perturbed(
        &c,
        &Perturbation {
            length_rel: 0.0,
            mass_rel: 0.0,
            seed: 1,
        },
    )
    .unwrap();
    let p = Perturbation {
        length_rel: 0.05,
        mass_rel: 0.2,
        seed: 42,
    };
    let a = HandModel::allegro_perturbed(&c, &p).unwrap();
    let b = HandModel::allegro_perturbed(&c, &p).unwrap();
    let other = HandModel::allegro_perturbed(&c, &Perturbation { seed: 43, ..p }).unwrap();
    let q = nominal.nominal_q();
    let tips = |m: &HandModel| fk(m, &q).frames.iter().map(|f| f.p_t_P).collect::<Vec<_>>();
    let (tn, tz, ta, tb, to) = (
        tips(&nominal),
        tips(&zero),
        tips(&a),
        tips(&b),
        tips(&other),
    );
    for i in 0..3 {
        assert_eq!(tn[i], tz[i]);
        assert_eq!(ta[i], tb[i]);
        assert!(ta[i] != tn[i] && ta[i] != to[i]);
        // each tip is within 5 % of the chain length (≈ 1.5–2 m at 10×)
        assert!((ta[i] - tn[i]).norm() < 0.05 * 2.5);
    }
    let mut g = DVector::zeros(9);
    let mut ws = fk(&a, &q);
    a.gravity_torques(&mut ws, &Vector3::new(0.0, 0.0, -9.81), &mut g);
    assert!(g.iter().all(|x| x.is_finite()));
    assert!(
        HandModel::allegro_perturbed(
            &c,
            &Perturbation {
                length_rel: 1.5,
                ..p
            }
        )
        .is_err()
    );
    assert!(
        HandModel::allegro_perturbed(
            &c,
            &Perturbation {
                mass_rel: f64::NAN,
                ..p
            }
        )
        .is_err()
    );
}

#[test]
fn params_from_text() {
    let c = HandConfig::paper_default(1.0);
    assert!(HandModel::allegro_with_params(&c, ALLEGRO_PARAMS_JSON).is_ok());
    assert!(matches!(
        HandModel::allegro_with_params(&c, "{}"),
        Err(HandError::Params(_))
    ));
    assert!(matches!(
        HandModel::allegro_with_params(&c, "not json"),
        Err(HandError::Params(_))
    ));
}

#[test]
fn armature_zero_is_bit_identical_and_positive_armature_adds_to_the_diagonal() {
    let hand = HandModel::allegro(&HandConfig::paper_default(10.0)).unwrap();
    let q = hand.nominal_q();
    let m = hand.n_joints();
    let qd: Vec<f64> = (0..m).map(|j| 0.1 * (j as f64 + 1.0).sin()).collect();
    let tau: Vec<f64> = (0..m).map(|j| 0.05 * (j as f64).cos()).collect();
    let g = nalgebra::Vector3::new(0.0, 0.0, -9.81);
    let mut ws = hand.workspace();
    hand.forward_kinematics(&q, &mut ws).unwrap();
    let (mut a0, mut a1, mut b) = (
        nalgebra::DVector::zeros(m),
        nalgebra::DVector::zeros(m),
        nalgebra::DVector::zeros(m),
    );
    hand.forward_dynamics_cached(&mut ws, &qd, &tau, &g, &mut a0)
        .unwrap();
    hand.forward_dynamics_cached_with_armature(&mut ws, &qd, &tau, &g, 0.0, &mut a1)
        .unwrap();
    assert!(
        a0.iter()
            .zip(a1.iter())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
    // (M + a I) q̈ = τ − C q̇ − g: check against the plain mass matrix
    let a = 0.01;
    hand.forward_dynamics_cached_with_armature(&mut ws, &qd, &tau, &g, a, &mut b)
        .unwrap();
    let mut M = nalgebra::DMatrix::zeros(m, m);
    hand.mass_matrix(&mut ws, &mut M);
    // τ − C q̇ − g = M q̈₀ for the armature-free solution
    let rhs = &M * &a0;
    let lhs = (&M + nalgebra::DMatrix::identity(m, m) * a) * &b;
    assert!((lhs - rhs).amax() < 1e-9);
    assert!(
        hand.forward_dynamics_cached_with_armature(&mut ws, &qd, &tau, &g, -1.0, &mut b)
            .is_err()
    );
}

/// `contact_kinematics` (one pass, no inertias) gives the numbers of
/// `forward_kinematics`, the frames, `contact_jacobian` and `gravity_torques` in turn,
/// bit for bit, and refuses what they refuse.
#[test]
fn contact_kinematics_is_the_three_calls_bit_for_bit() {
    for cfg in [
        HandConfig::paper_default(10.0),
        HandConfig::paper_default(1.0),
    ] {
        let m = model(&cfg);
        let n = m.n_fingers();
        let mut rng = Lcg(7);
        let mut ws = m.workspace();
        let (mut p_t, mut p_c) = (vec![Vector3::zeros(); n], vec![Vector3::zeros(); n]);
        let (mut J, mut g) = (DMatrix::zeros(3 * n, 3 * n), DVector::zeros(3 * n));
        let (mut J2, mut g2) = (DMatrix::zeros(3 * n, 3 * n), DVector::zeros(3 * n));
        for _ in 0..50 {
            let q = rng.q(&m);
            let p_fc: Vec<Vector3<f64>> =
                (0..n).map(|_| Vector3::from_vec(rng.v(3, 0.01))).collect();
            let g_P = Vector3::from_vec(rng.v(3, 9.81));
            m.contact_kinematics(&q, &p_fc, &g_P, &mut p_t, &mut p_c, &mut J, &mut g)
                .unwrap();
            m.forward_kinematics(&q, &mut ws).unwrap();
            m.contact_jacobian(&ws, &p_fc, &mut J2).unwrap();
            m.gravity_torques(&mut ws, &g_P, &mut g2);
            for i in 0..n {
                let fr = &ws.frames[i];
                let pc = fr
                    .X_PF
                    .transform_point(&nalgebra::Point3::from(p_fc[i]))
                    .coords;
                assert_eq!(p_t[i], fr.p_t_P, "p_t of finger {i}");
                assert_eq!(p_c[i], pc, "p_c of finger {i}");
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(J.as_slice()), bits(J2.as_slice()), "J_h");
            assert_eq!(bits(g.as_slice()), bits(g2.as_slice()), "g");
        }
        let mut q = m.nominal_q();
        q[0] = f64::NAN;
        let p_fc = vec![Vector3::zeros(); n];
        let g_P = Vector3::new(0.0, 0.0, -9.81);
        assert!(
            m.contact_kinematics(&q, &p_fc, &g_P, &mut p_t, &mut p_c, &mut J, &mut g)
                .is_err()
        );
        let q = m.nominal_q();
        assert!(
            m.contact_kinematics(&q[1..], &p_fc, &g_P, &mut p_t, &mut p_c, &mut J, &mut g)
                .is_err()
        );
        assert!(
            m.contact_kinematics(&q, &p_fc[1..], &g_P, &mut p_t, &mut p_c, &mut J, &mut g)
                .is_err()
        );
    }
}
