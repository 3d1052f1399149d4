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
    let (rho_y, rho_z) = task_plane_axes(p_t)?;
    let mut p_a = Vector3::zeros();
    for p in p_t {
        p_a += p;
    }
    p_a /= p_t.len() as f64;
    let rho_x = rho_y.cross(&rho_z);
    let R_pa = Matrix3::from_columns(&[rho_x, rho_y, rho_z]);
    let gamma = euler_xyz(&R_pa);
    if gamma.y.cos() < GIMBAL_COS_TOL {
        return Err(InputError::OrientationSingular);
    }
    Ok(TaskFrame { p_a, R_pa, gamma })
}

/// ρ_y and ρ_z of (6) from fingertips 1, 2, 3: [`task_frame`]'s axes and its checks
/// but the gimbal lock of (7) (ρ is defined there).
pub fn task_plane_axes(p_t: &[Vector3<f64>]) -> Result<(Vector3<f64>, Vector3<f64>), InputError> {
    let n = p_t.len();
    if n < 3 {
        return Err(InputError::TooFewContacts(n));
    }
    if p_t.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
        return Err(InputError::NonFinite("fingertip centre p_t"));
    }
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
    Ok((d12 / n12, c / nc))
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

/// Where the reference axes (a, b) of a [`TangentRule`] come from.
///
/// The paper does not say how it chose the tangent axes of its contact frames; the
/// linearised friction pyramid of (17) has its edges along t_x ± t_y, so the choice
/// decides which tangential forces the pyramid admits. With a palm-fixed reference
/// the pyramids turn with the hand's pose relative to the grasp; with
/// [`TangentReference::TaskNormal`] they are fixed to the grasp.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum TangentReference {
    /// a = `primary_P`, b = `secondary_P`, fixed in the palm frame P (default a = palm
    /// z, the finger direction; b = palm y). The rule of every earlier version.
    #[default]
    Palm,
    /// a = ρ_z, b = ρ_y of the task frame (6), (7) of this tick: the fingertip
    /// triangle's normal ρ_z = (p_t3 − p_t1) × (p_t2 − p_t1)/‖·‖ and
    /// ρ_y = (p_t1 − p_t2)/‖·‖, from the same fingertip centres and with the same
    /// signs as [`task_frame`]. The frames are then fixed to the grasp: rotating the
    /// whole grasp (p_t, p_c) by R about the palm origin rotates every C_i by R
    /// (R_pc,i → R R_pc,i), whatever the palm frame is. With n > 3 fingers, as for
    /// the task frame, fingertips 1, 2, 3 define ρ (n < 3 has no task frame: the law
    /// refuses such a hand at construction). `primary_P`, `secondary_P` are not used.
    TaskNormal,
}

/// The reference axes of one tick: the primary axis a and the secondary axis b of
/// [`TangentRule`], unit vectors in P.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentAxes {
    /// a (unit, in P).
    pub primary: Vector3<f64>,
    /// b (unit, in P), used when |a·n| > `switch_cos`.
    pub secondary: Vector3<f64>,
}

impl TangentAxes {
    /// a = ρ_z, b = ρ_y of the fingertip centres `p_t` ([`TangentReference::TaskNormal`];
    /// the errors of [`task_plane_axes`]).
    pub fn task_normal(p_t: &[Vector3<f64>]) -> Result<Self, InputError> {
        let (rho_y, rho_z) = task_plane_axes(p_t)?;
        Ok(Self {
            primary: rho_z,
            secondary: rho_y,
        })
    }

    /// a = ρ_z, b = ρ_y of a task frame (6) ([`TangentReference::TaskNormal`]; the
    /// same as [`Self::task_normal`] of its fingertips).
    pub fn of_task_frame(tf: &TaskFrame) -> Self {
        Self {
            primary: tf.R_pa.column(2).into_owned(),
            secondary: tf.R_pa.column(1).into_owned(),
        }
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
/// `reference` says where a and b come from ([`TangentReference`]): fixed in the palm
/// frame (`primary_P`, `secondary_P`; the default) or the task frame's ρ_z, ρ_y of
/// (6), (7), fixed to the grasp.
///
/// The paper does not say how the tangent axes are chosen; with the linearised
/// friction pyramid of (17) the choice matters (the pyramid's edges lie along
/// t_x ± t_y). `rotation_rad` turns both tangent axes about n by a fixed angle θ:
/// t_x' = cos θ t_x + sin θ t_y, t_y' = n × t_x'. θ = 0 is the rule above; θ applies
/// after either reference.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TangentRule {
    /// Primary reference axis a in P (need not be unit; [`TangentReference::Palm`]).
    pub primary_P: [f64; 3],
    /// Secondary reference axis b in P, used when |â·n| > `switch_cos`
    /// ([`TangentReference::Palm`]).
    pub secondary_P: [f64; 3],
    /// Switch threshold on |â·n|, in (0, 1).
    pub switch_cos: f64,
    /// Rotation θ of the tangent axes about the normal [rad], |θ| ≤ π.
    #[serde(default)]
    pub rotation_rad: f64,
    /// Where a and b come from (default [`TangentReference::Palm`]).
    #[serde(default)]
    pub reference: TangentReference,
}

impl Default for TangentRule {
    fn default() -> Self {
        Self {
            primary_P: [0.0, 0.0, 1.0],
            secondary_P: [0.0, 1.0, 0.0],
            switch_cos: 0.9,
            rotation_rad: 0.0,
            reference: TangentReference::Palm,
        }
    }
}

impl TangentRule {
    /// The palm-fixed axes: `primary_P` and `secondary_P`, normalised
    /// ([`TangentReference::Palm`], whatever `reference` says).
    pub fn palm_axes(&self) -> TangentAxes {
        TangentAxes {
            primary: Vector3::from(self.primary_P).normalize(),
            secondary: Vector3::from(self.secondary_P).normalize(),
        }
    }

    /// This tick's axes by `reference`: [`Self::palm_axes`] or ρ_z, ρ_y of `tf`, the
    /// task frame (6) of the same fingertip centres.
    pub fn axes(&self, tf: &TaskFrame) -> TangentAxes {
        match self.reference {
            TangentReference::Palm => self.palm_axes(),
            TangentReference::TaskNormal => TangentAxes::of_task_frame(tf),
        }
    }

    /// This tick's axes by `reference` from the fingertip centres `p_t` alone:
    /// [`Self::palm_axes`] (never an error) or [`TangentAxes::task_normal`].
    pub fn axes_of(&self, p_t: &[Vector3<f64>]) -> Result<TangentAxes, InputError> {
        match self.reference {
            TangentReference::Palm => Ok(self.palm_axes()),
            TangentReference::TaskNormal => TangentAxes::task_normal(p_t),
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
///
/// This is the frame on the rule's palm axes ([`TangentRule::palm_axes`]):
/// `rule.reference` is not looked at, since [`TangentReference::TaskNormal`] needs
/// every fingertip; use [`contact_frames`], or [`contact_frame_on`] with
/// [`TangentRule::axes`], for a rule of either reference.
pub fn contact_frame(
    p_t: &Vector3<f64>,
    p_c: &Vector3<f64>,
    radius: f64,
    radius_tol: f64,
    rule: &TangentRule,
) -> Result<Matrix3<f64>, InputError> {
    contact_frame_on(p_t, p_c, radius, radius_tol, rule, &rule.palm_axes())
}

/// [`contact_frame`] on given reference axes (this tick's [`TangentRule::axes`]);
/// `rule` gives `switch_cos` and `rotation_rad`.
pub fn contact_frame_on(
    p_t: &Vector3<f64>,
    p_c: &Vector3<f64>,
    radius: f64,
    radius_tol: f64,
    rule: &TangentRule,
    axes: &TangentAxes,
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
    let a = axes.primary;
    let a = if a.dot(&n).abs() > rule.switch_cos {
        axes.secondary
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

/// Every contact frame of one grasp by `rule` (either reference), written into
/// `R_pc` (one per contact): for [`TangentReference::TaskNormal`] the axes come from
/// ρ_z, ρ_y of `p_t` (so the errors of [`task_plane_axes`] are this function's too). `p_t`, `p_c` and `R_pc` have the same length.
pub fn contact_frames(
    p_t: &[Vector3<f64>],
    p_c: &[Vector3<f64>],
    radius: f64,
    radius_tol: f64,
    rule: &TangentRule,
    R_pc: &mut [Matrix3<f64>],
) -> Result<(), InputError> {
    let n = p_t.len();
    for (what, got) in [("p_c", p_c.len()), ("R_pc", R_pc.len())] {
        if got != n {
            return Err(InputError::Length {
                what,
                expected: n,
                got,
            });
        }
    }
    let axes = rule.axes_of(p_t)?;
    for ((pt, pc), R) in p_t.iter().zip(p_c).zip(R_pc.iter_mut()) {
        *R = contact_frame_on(pt, pc, radius, radius_tol, rule, &axes)?;
    }
    Ok(())
}
