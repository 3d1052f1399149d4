//! Task frame (6), orientation parameterisation (7), S(γ) and P(x), the approximate
//! grasp map Ĝ (10) and the contact frames C_i from the tactile measurement.
//!
//! Everything here is pure math on nalgebra types; nothing allocates except the
//! functions that explicitly take `&mut DMatrix` outputs (they only write into them).

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3};

use crate::error::InputError;

/// Relative threshold below which the fingertip triangle of (6) is treated as
/// degenerate (sine of the angle between p_t3 − p_t1 and p_t2 − p_t1).
pub const COLLINEAR_SIN_TOL: f64 = 1e-6;
/// Threshold on cos γ2 = det S(γ) below which the X-Y-Z parameterisation (7) is
/// singular (gimbal lock) and P(x) is not invertible.
pub const GIMBAL_COS_TOL: f64 = 1e-6;

/// The skew-symmetric matrix v× with (v×) w = v × w.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Task frame A of (6): origin p_a, rotation R_pa = [ρ_x ρ_y ρ_z], and the X-Y-Z
/// Euler angles γ_a of (7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskFrame {
    /// Centroid of the fingertip centres, p_a = (1/n) Σ p_t,i (6).
    pub p_a: Vector3<f64>,
    /// R_pa = [ρ_x ρ_y ρ_z] (6).
    pub R_pa: Matrix3<f64>,
    /// γ_a (7), R_pa = R_x(γ1) R_y(γ2) R_z(γ3).
    pub gamma: Vector3<f64>,
}

impl TaskFrame {
    /// Task state x = (p_a, γ_a) ∈ R⁶.
    pub fn x(&self) -> nalgebra::Vector6<f64> {
        let mut x = nalgebra::Vector6::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&self.p_a);
        x.fixed_rows_mut::<3>(3).copy_from(&self.gamma);
        x
    }
}

/// Task frame (6) and orientation (7) from the fingertip centres p_t,i in P.
///
/// p_a is the centroid over **all** n fingertips; the orientation uses fingertips
/// 1, 2, 3 (indices 0, 1, 2) exactly as (6):
/// ρ_y = (p_t1 − p_t2)/‖·‖, ρ_z = (p_t3 − p_t1)×(p_t2 − p_t1)/‖·‖, ρ_x = ρ_y × ρ_z.
///
/// Errors: fewer than 3 fingertips, non-finite positions, coincident fingertips 1, 2,
/// collinear fingertips 1, 2, 3 (Assumption 2 violated), or the gimbal-lock
/// singularity of (7) (cos γ2 < [`GIMBAL_COS_TOL`]).
pub fn task_frame(p_t: &[Vector3<f64>]) -> Result<TaskFrame, InputError> {
    let n = p_t.len();
    if n < 3 {
        return Err(InputError::TooFewContacts(n));
    }
    if p_t.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
        return Err(InputError::NonFinite("fingertip centre p_t"));
    }
    let mut p_a = Vector3::zeros();
    for p in p_t {
        p_a += p;
    }
    p_a /= n as f64;

    let d12 = p_t[0] - p_t[1];
    let a = p_t[2] - p_t[0];
    let b = p_t[1] - p_t[0];
    let c = a.cross(&b);
    let (na, nb, nc) = (a.norm(), b.norm(), c.norm());
    let n12 = d12.norm();
    if n12 <= f64::MIN_POSITIVE || na <= f64::MIN_POSITIVE {
        return Err(InputError::DegenerateTaskFrame);
    }
    if nc <= COLLINEAR_SIN_TOL * na * nb {
        return Err(InputError::DegenerateTaskFrame);
    }
    let rho_y = d12 / n12;
    let rho_z = c / nc;
    let rho_x = rho_y.cross(&rho_z);
    let R_pa = Matrix3::from_columns(&[rho_x, rho_y, rho_z]);
    let gamma = euler_xyz(&R_pa);
    if gamma.y.cos() < GIMBAL_COS_TOL {
        return Err(InputError::OrientationSingular);
    }
    Ok(TaskFrame { p_a, R_pa, gamma })
}

/// γ of (7) for R = R_x(γ1) R_y(γ2) R_z(γ3):
/// γ1 = atan2(−ρ_z,2, ρ_z,3), γ2 = atan2(ρ_z,1, √(1 − ρ_z,1²)), γ3 = atan2(−ρ_y,1, ρ_x,1).
pub fn euler_xyz(R: &Matrix3<f64>) -> Vector3<f64> {
    let rz1 = R[(0, 2)].clamp(-1.0, 1.0);
    Vector3::new(
        (-R[(1, 2)]).atan2(R[(2, 2)]),
        rz1.atan2((1.0 - rz1 * rz1).max(0.0).sqrt()),
        (-R[(0, 1)]).atan2(R[(0, 0)]),
    )
}

/// R(γ) = R_x(γ1) R_y(γ2) R_z(γ3), the inverse of [`euler_xyz`] (7).
pub fn rotation_xyz(gamma: &Vector3<f64>) -> Matrix3<f64> {
    let (s1, c1) = gamma.x.sin_cos();
    let (s2, c2) = gamma.y.sin_cos();
    let (s3, c3) = gamma.z.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, c1, -s1, 0.0, s1, c1);
    let ry = Matrix3::new(c2, 0.0, s2, 0.0, 1.0, 0.0, -s2, 0.0, c2);
    let rz = Matrix3::new(c3, -s3, 0.0, s3, c3, 0.0, 0.0, 0.0, 1.0);
    rx * ry * rz
}

/// S(γ) with ω_a = S(γ) γ̇ (ω_a in P) for the X-Y-Z parameterisation (7):
/// S = [[1, 0, sin γ2], [0, cos γ1, −sin γ1 cos γ2], [0, sin γ1, cos γ1 cos γ2]].
pub fn s_matrix(gamma: &Vector3<f64>) -> Matrix3<f64> {
    let (s1, c1) = gamma.x.sin_cos();
    let (s2, c2) = gamma.y.sin_cos();
    Matrix3::new(1.0, 0.0, s2, 0.0, c1, -s1 * c2, 0.0, s1, c1 * c2)
}

/// P(x) = diag(I₃, S(γ_a)), (ṗ_a, ω_a) = P(x) ẋ.
pub fn p_matrix(gamma: &Vector3<f64>) -> Matrix6<f64> {
    let mut P = Matrix6::identity();
    P.fixed_view_mut::<3, 3>(3, 3).copy_from(&s_matrix(gamma));
    P
}

/// Approximate grasp map Ĝ (10), written into `G` (6 × 3n):
/// Ĝ = [[I₃ … I₃], [(p_c1 − p_a)× … (p_cn − p_a)×]].
///
/// # Panics
/// Never for correctly sized `G` (6 × 3·p_c.len()); callers inside this crate size it
/// at construction. A wrongly sized `G` is a programming error and panics on indexing.
pub fn grasp_map_hat(p_c: &[Vector3<f64>], p_a: &Vector3<f64>, G: &mut DMatrix<f64>) {
    G.as_mut_slice().fill(0.0);
    for (i, pc) in p_c.iter().enumerate() {
        G.fixed_view_mut::<3, 3>(0, 3 * i)
            .copy_from(&Matrix3::identity());
        G.fixed_view_mut::<3, 3>(3, 3 * i)
            .copy_from(&skew(&(pc - p_a)));
    }
}

/// Writes W = Pᵀ Ĝ R_pc (6 × 3n), the matrix of the manipulation constraint (14) and of
/// law A's (P_kᵀĜ_k) (with identity R_pc blocks). Block i: [R_i; Sᵀ (p_ci − p_a)× R_i].
pub fn manipulation_matrix(
    p_c: &[Vector3<f64>],
    p_a: &Vector3<f64>,
    gamma: &Vector3<f64>,
    R_pc: &[Matrix3<f64>],
    W: &mut DMatrix<f64>,
) {
    let St = s_matrix(gamma).transpose();
    for (i, (pc, R)) in p_c.iter().zip(R_pc).enumerate() {
        W.fixed_view_mut::<3, 3>(0, 3 * i).copy_from(R);
        W.fixed_view_mut::<3, 3>(3, 3 * i)
            .copy_from(&(St * skew(&(pc - p_a)) * R));
    }
}

/// How the tangent axes of a contact frame are chosen (deterministic).
///
/// t_x = normalise(a − (a·n) n) for the primary axis a (in P); if |a·n| > `switch_cos`
/// the secondary axis b is used instead. t_y = n × t_x, so R_pc,i = [t_x t_y n] is a
/// right-handed rotation (t_x × t_y = n). The choice is continuous as long as the
/// normal stays away from a (default a = palm z, the finger direction, which is
/// roughly perpendicular to the contact normals of a pinch grasp).
///
/// The paper does not say how the tangent axes are chosen; with the linearised
/// friction pyramid of (17) the choice matters (the pyramid's edges lie along
/// t_x ± t_y). `rotation_rad` turns both tangent axes about n by a fixed angle θ:
/// t_x' = cos θ t_x + sin θ t_y, t_y' = n × t_x'. θ = 0 is the rule above.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TangentRule {
    /// Primary reference axis a in P (need not be unit).
    pub primary_P: [f64; 3],
    /// Secondary reference axis b in P, used when |â·n| > `switch_cos`.
    pub secondary_P: [f64; 3],
    /// Switch threshold on |â·n|, in (0, 1).
    pub switch_cos: f64,
    /// Rotation θ of the tangent axes about the normal [rad], |θ| ≤ π.
    #[serde(default)]
    pub rotation_rad: f64,
}

impl Default for TangentRule {
    fn default() -> Self {
        Self {
            primary_P: [0.0, 0.0, 1.0],
            secondary_P: [0.0, 1.0, 0.0],
            switch_cos: 0.9,
            rotation_rad: 0.0,
        }
    }
}

/// Contact frame C_i for a hemispherical fingertip: the normal is the unit vector from
/// the fingertip centre p_t through the measured contact point p_c, pointing **into
/// the object** (the direction the finger pushes), so a pushing contact has f_n > 0.
/// Returns R_pc,i = [t_x t_y n] (C_i → P); see [`TangentRule`].
///
/// `radius` is the fingertip radius and `radius_tol` the accepted relative deviation of
/// ‖p_c − p_t‖ from it (the tactile point must lie on the hemisphere).
pub fn contact_frame(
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
