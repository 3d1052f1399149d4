//! Allegro Hand kinematic and dynamic model: frames, Jacobians, M_h, Coriolis, gravity.
//!
//! Frames (monogram notation in names):
//! - `P`: the palm / inertial frame (the URDF `palm_link`). Fingers point along +z,
//!   flexion curls the tips toward +x, the index finger is on +y.
//! - `F_i`: the fingertip base frame of finger i: the frame of the distal link that
//!   carries the hemispherical tip (URDF `link_3.0`, `link_7.0`, `link_11.0`,
//!   `link_15.0`, after the locked joint(s)). `p_ft` is the fixed vector F_i → tip
//!   centre, `(0, 0, 0.0267)` (fingers) or `(0, 0, 0.0423)` (thumb) times the length
//!   scale.
//!
//! Equation (2) of the paper: `M_h(q) q̈ + C_h(q, q̇) q̇ + g(q) = u − J_hᵀ f_c + τ_e`,
//! with `g(q) = ∂V/∂q` the generalised gravity force (so gravity *compensation* adds
//! `+g` to the command, as the paper's `+ĝ` in (11) and (19)).
//!
//! Joint conventions: q holds the actuated joints finger by finger, in the order of
//! [`HandConfig::fingers`], three per finger in increasing joint order: finger i owns
//! `q[3i..3i+3]`. Angles and signs are the URDF's (`joint_0.0` … `joint_15.0`):
//! finger j0 about +z of its base (ab/adduction), j1–j3 about +y (positive flexion
//! curls toward +x, the palm side); thumb j12 about −x, j13 about +z, j14 and j15
//! about +y. Locked joints sit at [`FingerSelection::locked_angles_rad`] and their links
//! are merged into the composite rigid body of the preceding actuated joint.
//!
//! Parameter sources: see the `params` module (kinematics from the URDF, masses and
//! inertias from Drake's SPD set, centres of mass from MuJoCo menagerie). Lengths are
//! multiplied by `length_scale`, masses by `mass_scale`, inertias by
//! `mass_scale · length_scale²`.
//!
//! This file fixes the public API that the control law and the plant are written
//! against. Everything is SI inside (m, kg, rad, N, N m). Per-tick calls
//! (`forward_kinematics`, Jacobians, `mass_matrix`, `coriolis`, `gravity_torques`,
//! `forward_dynamics`) allocate nothing and never panic.

#![allow(non_snake_case)]
// Index loops mirror the equations (joint j, body b); iterator forms obscure them.
#![allow(clippy::needless_range_loop)]

mod ik;
mod params;
pub mod rng;

pub use ik::{IkOptions, IkSolution};

use nalgebra::{
    DMatrix, DVector, Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3,
};

use params::{AllegroParams, FingerData};

/// The parameter file shipped with the crate (`hand/data/allegro_params.json`,
/// the Allegro link lengths, masses and inertias), embedded at compile time.
pub const ALLEGRO_PARAMS_JSON: &str = include_str!("../data/allegro_params.json");

/// Fingertip hemisphere radius of the real Allegro Hand [m] (Allegro data sheet).
pub const FINGERTIP_RADIUS_M: f64 = 0.012;

/// Home pose of index/middle/ring [deg] (j0, j1, j2, j3) (plant/README.md).
pub const HOME_FINGER_DEG: [f64; 4] = [0.0, -10.0, 45.0, 45.0];
/// Home pose of the thumb [deg] (j12, j13, j14, j15) (plant/README.md).
pub const HOME_THUMB_DEG: [f64; 4] = [60.0, 25.0, 15.0, 45.0];

/// Errors of the hand model. Construction validates everything; per-tick calls only
/// fail on bad input (wrong length, non-finite values).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandError {
    /// A configuration field is invalid; the string names the field and why.
    #[error("invalid hand configuration: {0}")]
    Config(String),
    /// The parameter file could not be read or parsed.
    #[error("hand parameter data: {0}")]
    Params(String),
    /// A per-tick input has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// A per-tick input is NaN or infinite.
    #[error("{0} is not finite")]
    NonFinite(&'static str),
}

/// The four Allegro fingers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FingerName {
    Index,
    Middle,
    Ring,
    Thumb,
}

impl FingerName {
    /// All four, in Allegro joint-number order.
    pub const ALL: [FingerName; 4] = [
        FingerName::Index,
        FingerName::Middle,
        FingerName::Ring,
        FingerName::Thumb,
    ];

    /// Allegro number of the finger's first joint (index 0, middle 4, ring 8, thumb 12).
    pub fn first_joint(self) -> usize {
        4 * params::finger_slot(self)
    }

    /// Home pose of this finger's four joints [rad] (plant/README.md).
    pub fn home_angles_rad(self) -> [f64; 4] {
        let d = if self == FingerName::Thumb {
            HOME_THUMB_DEG
        } else {
            HOME_FINGER_DEG
        };
        d.map(f64::to_radians)
    }
}

/// Which joints of one finger are actuated (exactly three, so that m = 3n holds and
/// J_h is square) and the angles at which the others are locked.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingerSelection {
    pub finger: FingerName,
    /// Indices 0..4 of the finger's own joints (index: j0..j3; thumb: j12..j15 → 0..3)
    /// that are actuated, in increasing order.
    pub actuated: [usize; 3],
    /// Angle [rad] of each of the finger's four joints used when that joint is locked
    /// (entries of actuated joints are ignored).
    pub locked_angles_rad: [f64; 4],
}

impl FingerSelection {
    /// The paper-default selection of one finger: joints {0, 1, 2} actuated (j0–j2,
    /// or j12–j14 on the thumb), the fourth locked; `locked_angles_rad` holds the whole
    /// home pose (so [`HandConfig::nominal_q`] is the home pose).
    pub fn paper_default(finger: FingerName) -> Self {
        Self {
            finger,
            actuated: [0, 1, 2],
            locked_angles_rad: finger.home_angles_rad(),
        }
    }
}

/// Hand configuration: which fingers, the length scale and the mass scale.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandConfig {
    /// Length scale factor (1 = real Allegro, 10 = the paper's simulation).
    pub length_scale: f64,
    /// Mass scale factor of the links (1 = the real hand's masses; the shipped
    /// paper-sim scenario uses 10, see plant/README.md).
    pub mass_scale: f64,
    /// The fingers in contact order (contact i belongs to `fingers[i]`).
    pub fingers: Vec<FingerSelection>,
}

impl HandConfig {
    /// The paper's default: index, middle, thumb; {j0, j1, j2} on index and middle
    /// (j3 locked), {j12, j13, j14} on the thumb (j15 locked). Locked joints at the
    /// home pose (j3 = 45°, j15 = 45°), masses kept (`mass_scale` 1).
    pub fn paper_default(length_scale: f64) -> Self {
        Self {
            length_scale,
            mass_scale: 1.0,
            fingers: [FingerName::Index, FingerName::Middle, FingerName::Thumb]
                .into_iter()
                .map(FingerSelection::paper_default)
                .collect(),
        }
    }

    /// Four fingers: index, middle, ring, thumb (n = 4, m = 12), paper-style selection.
    pub fn four_finger(length_scale: f64) -> Self {
        Self {
            length_scale,
            mass_scale: 1.0,
            fingers: [
                FingerName::Index,
                FingerName::Middle,
                FingerName::Ring,
                FingerName::Thumb,
            ]
            .into_iter()
            .map(FingerSelection::paper_default)
            .collect(),
        }
    }

    /// Parses a configuration from JSON (unknown fields rejected) and validates it.
    pub fn from_json(s: &str) -> Result<Self, HandError> {
        let c: Self = serde_json::from_str(s).map_err(|e| HandError::Config(e.to_string()))?;
        c.validate()?;
        Ok(c)
    }

    /// Checks the configuration; errors name the offending field. (Joint-limit checks of
    /// the locked angles need the parameters and happen in [`HandModel::allegro`].)
    pub fn validate(&self) -> Result<(), HandError> {
        let cfg = |s: String| Err(HandError::Config(s));
        if !(self.length_scale.is_finite() && self.length_scale > 0.0) {
            return cfg(format!(
                "length_scale must be finite and > 0, got {}",
                self.length_scale
            ));
        }
        if !(self.mass_scale.is_finite() && self.mass_scale > 0.0) {
            return cfg(format!(
                "mass_scale must be finite and > 0, got {}",
                self.mass_scale
            ));
        }
        if self.fingers.is_empty() {
            return cfg("fingers must not be empty".into());
        }
        for (i, f) in self.fingers.iter().enumerate() {
            if let Some(k) = self.fingers[..i].iter().position(|g| g.finger == f.finger) {
                return cfg(format!(
                    "fingers[{i}].finger: duplicate finger {:?} (also fingers[{k}])",
                    f.finger
                ));
            }
            let a = f.actuated;
            if !(a[0] < a[1] && a[1] < a[2] && a[2] < 4) {
                return cfg(format!(
                    "fingers[{i}].actuated must be strictly increasing joint indices in 0..4, got {a:?}"
                ));
            }
            for (k, x) in f.locked_angles_rad.iter().enumerate() {
                if !x.is_finite() {
                    return cfg(format!(
                        "fingers[{i}].locked_angles_rad[{k}] is not finite ({x})"
                    ));
                }
            }
        }
        Ok(())
    }

    /// The angles stored in `locked_angles_rad` at the actuated joints, in q order (for
    /// the default configurations: the home pose in plant/README.md).
    pub fn nominal_q(&self) -> Vec<f64> {
        self.fingers
            .iter()
            .flat_map(|f| f.actuated.map(|a| f.locked_angles_rad[a]))
            .collect()
    }
}

/// Parameter perturbation for an estimate model (the controller's Ĵ_h, ĝ): every
/// length (joint offsets, CoMs, p_ft) is multiplied by `1 + length_rel·u` and every
/// mass (with its inertia) by `1 + mass_rel·u`, with independent u uniform in [−1, 1]
/// drawn deterministically from `seed`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Perturbation {
    /// Relative length error bound, in [0, 1).
    pub length_rel: f64,
    /// Relative mass error bound, in [0, 1).
    pub mass_rel: f64,
    /// Seed of the deterministic generator.
    pub seed: u64,
}

/// Per-finger pose results of forward kinematics, filled in place.
#[derive(Debug, Clone)]
pub struct FingerFrames {
    /// Pose of the fingertip base frame F_i in P (`R_PF`, `p_PF`).
    pub X_PF: Isometry3<f64>,
    /// Fingertip centre in P, p_t,i = p_f,i + R_f,i p_ft,i.
    pub p_t_P: Vector3<f64>,
}

/// Per-finger kinematic state in P (joint origins and axes, body CoMs, inertias).
#[derive(Debug, Clone)]
struct FingerState {
    /// Origin of actuated joint k in P.
    o: [Vector3<f64>; 3],
    /// Unit axis of actuated joint k in P.
    z: [Vector3<f64>; 3],
    /// CoM of composite body k in P.
    com: [Vector3<f64>; 3],
    /// Rotational inertia of composite body k about its CoM, in P axes.
    Iw: [Matrix3<f64>; 3],
}

impl Default for FingerState {
    fn default() -> Self {
        Self {
            o: [Vector3::zeros(); 3],
            z: [Vector3::zeros(); 3],
            com: [Vector3::zeros(); 3],
            Iw: [Matrix3::zeros(); 3],
        }
    }
}

/// Preallocated buffers for one hand model: per-tick calls allocate nothing.
#[derive(Debug, Clone)]
pub struct HandWorkspace {
    /// Per-finger frames after [`HandModel::forward_kinematics`].
    pub frames: Vec<FingerFrames>,
    states: Vec<FingerState>,
    q: Vec<f64>,
    /// Per-finger q-only dynamics terms of [`HandModel::forward_dynamics_cached`],
    /// cleared by every forward kinematics.
    dyn_cache: Vec<Option<FingerDynCache>>,
}

/// The terms of finger i's forward dynamics that depend on q (and g_P) only.
#[derive(Debug, Clone)]
struct FingerDynCache {
    g_P: Vector3<f64>,
    armature: f64,
    g: Vector3<f64>,
    chol: Chol3,
}

/// Cholesky factor L (M = L Lᵀ) of a symmetric positive-definite 3 × 3 block, written
/// out: nalgebra's generic decomposition and solve were a tenth of the plant's time
/// for matrices this small. Keeps the reciprocals of the pivots, so a solve is
/// multiplications only.
#[derive(Debug, Clone, Copy)]
pub struct Chol3 {
    l10: f64,
    l20: f64,
    l21: f64,
    inv_d: [f64; 3],
}

impl Chol3 {
    /// The factor of `m` (its lower triangle is read), or `None` if a pivot is not
    /// positive and finite (not positive definite).
    #[inline]
    pub fn new(m: &Matrix3<f64>) -> Option<Self> {
        let ok = |d: f64| d > 0.0 && d.is_finite();
        let a00 = m[(0, 0)];
        if !ok(a00) {
            return None;
        }
        let d0 = a00.sqrt();
        let i0 = 1.0 / d0;
        let l10 = m[(1, 0)] * i0;
        let l20 = m[(2, 0)] * i0;
        let a11 = m[(1, 1)] - l10 * l10;
        if !ok(a11) {
            return None;
        }
        let d1 = a11.sqrt();
        let i1 = 1.0 / d1;
        let l21 = (m[(2, 1)] - l20 * l10) * i1;
        let a22 = m[(2, 2)] - l20 * l20 - l21 * l21;
        if !ok(a22) {
            return None;
        }
        let i2 = 1.0 / a22.sqrt();
        Some(Self {
            l10,
            l20,
            l21,
            inv_d: [i0, i1, i2],
        })
    }

    /// x = M⁻¹ b.
    #[inline]
    pub fn solve(&self, b: &Vector3<f64>) -> Vector3<f64> {
        let [i0, i1, i2] = self.inv_d;
        // L y = b
        let y0 = b.x * i0;
        let y1 = (b.y - self.l10 * y0) * i1;
        let y2 = (b.z - self.l20 * y0 - self.l21 * y1) * i2;
        // Lᵀ x = y
        let x2 = y2 * i2;
        let x1 = (y1 - self.l21 * x2) * i1;
        let x0 = (y0 - self.l10 * x1 - self.l20 * x2) * i0;
        Vector3::new(x0, x1, x2)
    }

    /// X = M⁻¹ B, column by column.
    #[inline]
    pub fn solve_mat(&self, b: &Matrix3<f64>) -> Matrix3<f64> {
        let c0 = self.solve(&b.column(0).into_owned());
        let c1 = self.solve(&b.column(1).into_owned());
        let c2 = self.solve(&b.column(2).into_owned());
        Matrix3::from_columns(&[c0, c1, c2])
    }
}

impl HandWorkspace {
    /// The joint angles of the last forward kinematics.
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Origins of finger i's three actuated joints in P [m] after the last forward
    /// kinematics (for drawing the links, e.g. the replay page); `None` if there is
    /// no finger i.
    pub fn joint_origins_P(&self, finger: usize) -> Option<[Vector3<f64>; 3]> {
        self.states.get(finger).map(|s| s.o)
    }
}

/// A composite rigid body (one actuated joint's link plus the links locked to it).
#[derive(Debug, Clone)]
struct Body {
    mass: f64,
    /// CoM in the body frame.
    com: Vector3<f64>,
    /// Rotational inertia about the CoM, body axes.
    inertia: Matrix3<f64>,
}

/// One finger's reduced chain: three actuated revolute joints.
#[derive(Debug, Clone)]
struct Chain {
    /// Previous body frame (P for k = 0) → frame of joint k before its rotation.
    X_prev: [Isometry3<f64>; 3],
    /// Axis of joint k in its own frame.
    axis: [Unit<Vector3<f64>>; 3],
    body: [Body; 3],
    /// Last body frame → F (the distal link frame).
    X_BF: Isometry3<f64>,
    p_ft_F: Vector3<f64>,
}

impl Chain {
    fn build(fd: &FingerData, sel: &FingerSelection, ls: f64, ms: f64) -> Self {
        let mut T = Isometry3::identity();
        let mut k = 0usize;
        let mut X_prev = [Isometry3::identity(); 3];
        let mut axis = [Vector3::z_axis(); 3];
        let mut link_in_body: [Option<(usize, Isometry3<f64>)>; 4] = [None; 4];
        for a in 0..4 {
            let j = &fd.joints[a];
            let origin = Isometry3::from_parts(
                Translation3::from(j.xyz * ls),
                UnitQuaternion::from_euler_angles(j.rpy.x, j.rpy.y, j.rpy.z),
            );
            T *= origin;
            let ax = Unit::new_normalize(j.axis);
            if k < 3 && sel.actuated[k] == a {
                X_prev[k] = T;
                axis[k] = ax;
                T = Isometry3::identity();
                k += 1;
            } else {
                T *= Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(&ax, sel.locked_angles_rad[a]),
                );
            }
            if k > 0 {
                link_in_body[a] = Some((k - 1, T));
            }
        }
        let body = std::array::from_fn(|b| {
            let mut m = 0.0;
            let mut mc = Vector3::zeros();
            for a in 0..4 {
                if let Some((bb, X)) = link_in_body[a]
                    && bb == b
                {
                    let l = &fd.links[a];
                    let p = X * Point3::from(l.com * ls);
                    m += l.mass * ms;
                    mc += p.coords * (l.mass * ms);
                }
            }
            let com = mc / m;
            let mut I = Matrix3::zeros();
            for a in 0..4 {
                if let Some((bb, X)) = link_in_body[a]
                    && bb == b
                {
                    let l = &fd.links[a];
                    let ml = l.mass * ms;
                    let R = X.rotation.to_rotation_matrix();
                    let Il = Matrix3::from_diagonal(&(l.inertia_diag * (ms * ls * ls)));
                    let d = (X * Point3::from(l.com * ls)).coords - com;
                    I += R.matrix() * Il * R.matrix().transpose()
                        + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * ml;
                }
            }
            Body {
                mass: m,
                com,
                inertia: (I + I.transpose()) * 0.5,
            }
        });
        Self {
            X_prev,
            axis,
            body,
            X_BF: T,
            p_ft_F: fd.tip_offset * ls,
        }
    }

    /// Forward kinematics of one finger for its three joint angles.
    fn fk(&self, q: &[f64], st: &mut FingerState, fr: &mut FingerFrames) {
        let mut T = Isometry3::identity();
        for k in 0..3 {
            // T_j = T X_prev,k (the palm frame is the identity for k = 0); then the joint
            // rotation, a pure rotation (its zero translation contributes nothing).
            let Tj = if k == 0 {
                self.X_prev[0]
            } else {
                T * self.X_prev[k]
            };
            st.o[k] = Tj.translation.vector;
            T = Isometry3::from_parts(
                Tj.translation,
                Tj.rotation * UnitQuaternion::from_axis_angle(&self.axis[k], q[k]),
            );
            // One rotation matrix per body serves the axis, the CoM and the inertia: the
            // joint's rotation leaves its own axis fixed, so z_k = R_j a_k = R a_k.
            let R = *T.rotation.to_rotation_matrix().matrix();
            st.z[k] = R * self.axis[k].into_inner();
            st.com[k] = R * self.body[k].com + T.translation.vector;
            st.Iw[k] = congruence_sym(&R, &self.body[k].inertia);
        }
        fr.X_PF = T * self.X_BF;
        fr.p_t_P = (fr.X_PF * Point3::from(self.p_ft_F)).coords;
    }

    /// J_v, J_w of a point p (in P) on the distal body.
    fn point_jac(st: &FingerState, p: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
        let mut Jv = Matrix3::zeros();
        let mut Jw = Matrix3::zeros();
        for j in 0..3 {
            Jv.set_column(j, &st.z[j].cross(&(p - st.o[j])));
            Jw.set_column(j, &st.z[j]);
        }
        (Jv, Jw)
    }

    /// The point Jacobian columns of the composite bodies' centres of mass,
    /// `v[b][j] = z_j × (c_b − o_j)` for j ≤ b (zero for j > b), shared by
    /// [`Chain::mass_with`], [`Chain::gravity_with`] and [`Chain::coriolis_with`].
    #[inline]
    fn com_jac(st: &FingerState) -> [[Vector3<f64>; 3]; 3] {
        let mut v = [[Vector3::zeros(); 3]; 3];
        for b in 0..3 {
            for j in 0..=b {
                v[b][j] = st.z[j].cross(&(st.com[b] - st.o[j]));
            }
        }
        v
    }

    /// The 3 × 3 block of M_h: Σ_b m_b J_v,bᵀ J_v,b + J_w,bᵀ I_b J_w,b.
    fn mass(&self, st: &FingerState) -> Matrix3<f64> {
        self.mass_with(st, &Self::com_jac(st))
    }

    /// [`Chain::mass`] with the CoM Jacobian columns given. Only the non-zero columns of
    /// J_v,b and J_w,b (j ≤ b) are visited, each entry summed in the order of the dense
    /// 3 × 3 products `(J_vᵀ J_v) m + (J_wᵀ I) J_w`, so the result is bit-identical to
    /// them.
    #[inline]
    fn mass_with(&self, st: &FingerState, v: &[[Vector3<f64>; 3]; 3]) -> Matrix3<f64> {
        let z = &st.z;
        let mut M = [[0.0f64; 3]; 3];
        for b in 0..3 {
            let m = self.body[b].mass;
            let I = &st.Iw[b];
            // A_i = row i of J_wᵀ I (i ≤ b)
            let mut A = [[0.0f64; 3]; 3];
            for i in 0..=b {
                for l in 0..3 {
                    A[i][l] = z[i].x * I[(0, l)] + z[i].y * I[(1, l)] + z[i].z * I[(2, l)];
                }
            }
            let vb = &v[b];
            for i in 0..=b {
                for j in 0..=b {
                    let d = vb[i].x * vb[j].x + vb[i].y * vb[j].y + vb[i].z * vb[j].z;
                    let w = A[i][0] * z[j].x + A[i][1] * z[j].y + A[i][2] * z[j].z;
                    M[i][j] += d * m + w;
                }
            }
        }
        Matrix3::from_fn(|i, j| (M[i][j] + M[j][i]) * 0.5)
    }

    /// g = ∂V/∂q = −Σ_b m_b J_v,bᵀ g_P.
    fn gravity(&self, st: &FingerState, g_P: &Vector3<f64>) -> Vector3<f64> {
        self.gravity_with(&Self::com_jac(st), g_P)
    }

    #[inline]
    fn gravity_with(&self, v: &[[Vector3<f64>; 3]; 3], g_P: &Vector3<f64>) -> Vector3<f64> {
        let mut g = Vector3::zeros();
        for j in 0..3 {
            for b in j..3 {
                g[j] -= self.body[b].mass * v[b][j].dot(g_P);
            }
        }
        g
    }

    /// C_h q̇ = Σ_b J_v,bᵀ m_b (J̇_v,b q̇) + J_w,bᵀ (I_b J̇_w,b q̇ + ω_b × I_b ω_b).
    fn coriolis(&self, st: &FingerState, qd: &[f64]) -> Vector3<f64> {
        self.coriolis_rnea(st, qd)
    }

    /// C_h q̇ by the recursive Newton–Euler algorithm with q̈ = 0 and no gravity:
    /// forward pass for the body angular velocities ω_k, the velocity-product angular
    /// accelerations α_k and the linear accelerations of the joint origins and centres
    /// of mass; backward pass for the moments N_k about each joint origin, τ_k = z_k · N_k.
    /// The same sum as Σ_b J_v,bᵀ m_b (J̇_v,b q̇) + J_w,bᵀ (I_b J̇_w,b q̇ + ω_b × I_b ω_b),
    /// in about half the operations.
    #[inline]
    fn coriolis_rnea(&self, st: &FingerState, qd: &[f64]) -> Vector3<f64> {
        let mut f = [Vector3::zeros(); 3];
        let mut n = [Vector3::zeros(); 3];
        let mut d = [Vector3::zeros(); 3];
        let mut w_prev = Vector3::zeros();
        let mut a_prev = Vector3::zeros();
        let mut acc_o = Vector3::zeros(); // acceleration of joint origin k
        for k in 0..3 {
            if k > 0 {
                let r = st.o[k] - st.o[k - 1];
                acc_o += a_prev.cross(&r) + w_prev.cross(&w_prev.cross(&r));
            }
            let zq = st.z[k] * qd[k];
            let w = w_prev + zq;
            let a = a_prev + w_prev.cross(&zq);
            d[k] = st.com[k] - st.o[k];
            let acc_c = acc_o + a.cross(&d[k]) + w.cross(&w.cross(&d[k]));
            f[k] = acc_c * self.body[k].mass;
            let Iw = &st.Iw[k];
            n[k] = Iw * a + w.cross(&(Iw * w));
            w_prev = w;
            a_prev = a;
        }
        let mut c = Vector3::zeros();
        let mut F = Vector3::zeros();
        let mut N = Vector3::zeros();
        for k in (0..3).rev() {
            if k < 2 {
                N += (st.o[k + 1] - st.o[k]).cross(&F);
            }
            N += n[k] + d[k].cross(&f[k]);
            F += f[k];
            c[k] = st.z[k].dot(&N);
        }
        c
    }

    fn potential(&self, st: &FingerState, g_P: &Vector3<f64>) -> f64 {
        (0..3)
            .map(|b| -self.body[b].mass * g_P.dot(&st.com[b]))
            .sum()
    }
}

/// R I Rᵀ for a symmetric I: the upper triangle from B = R I, mirrored (exactly
/// symmetric, 45 products instead of the 54 of two dense 3 × 3 products).
#[inline]
fn congruence_sym(R: &Matrix3<f64>, I: &Matrix3<f64>) -> Matrix3<f64> {
    let B = R * I;
    let mut out = Matrix3::zeros();
    for i in 0..3 {
        for j in i..3 {
            let v = B[(i, 0)] * R[(j, 0)] + B[(i, 1)] * R[(j, 1)] + B[(i, 2)] * R[(j, 2)];
            out[(i, j)] = v;
            out[(j, i)] = v;
        }
    }
    out
}

/// The constant hand model (kinematic tree, inertias, limits). Built once, shared.
#[derive(Debug, Clone)]
pub struct HandModel {
    config: HandConfig,
    chains: Vec<Chain>,
    limits: Vec<(f64, f64)>,
    joint_names: Vec<String>,
    radius: f64,
}

fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), HandError> {
    if got == expected {
        Ok(())
    } else {
        Err(HandError::Length {
            what,
            expected,
            got,
        })
    }
}

fn check_finite(what: &'static str, x: &[f64]) -> Result<(), HandError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(HandError::NonFinite(what))
    }
}

/// [`rng::symmetric`] as a generator.
struct SplitMix(u64);
impl SplitMix {
    fn next_sym(&mut self) -> f64 {
        rng::symmetric(&mut self.0)
    }
}

impl HandModel {
    /// Builds the Allegro model from the shipped parameter data (`allegro_params.json`,
    /// embedded at compile time) and a configuration. Validates everything.
    pub fn allegro(config: &HandConfig) -> Result<Self, HandError> {
        Self::allegro_with_params(config, ALLEGRO_PARAMS_JSON)
    }

    /// As [`HandModel::allegro`] from a parameter JSON text in the format of
    /// `hand/data/allegro_params.json`.
    pub fn allegro_with_params(config: &HandConfig, params_json: &str) -> Result<Self, HandError> {
        let p = params::parse(params_json)?;
        Self::build(config, &p)
    }

    /// An estimate model with perturbed lengths and masses (see [`Perturbation`]), for
    /// the controller's Ĵ_h and ĝ. The fingertip radius is not perturbed.
    pub fn allegro_perturbed(config: &HandConfig, pert: &Perturbation) -> Result<Self, HandError> {
        for (name, v) in [("length_rel", pert.length_rel), ("mass_rel", pert.mass_rel)] {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return Err(HandError::Config(format!(
                    "perturbation.{name} must be in [0, 1), got {v}"
                )));
            }
        }
        let mut p = params::parse(ALLEGRO_PARAMS_JSON)?;
        let mut rng = SplitMix(pert.seed);
        for f in p.fingers.iter_mut() {
            for j in f.joints.iter_mut() {
                j.xyz *= 1.0 + pert.length_rel * rng.next_sym();
            }
            for l in f.links.iter_mut() {
                l.com *= 1.0 + pert.length_rel * rng.next_sym();
                let s = 1.0 + pert.mass_rel * rng.next_sym();
                l.mass *= s;
                l.inertia_diag *= s;
            }
            f.tip_offset *= 1.0 + pert.length_rel * rng.next_sym();
        }
        Self::build(config, &p)
    }

    fn build(config: &HandConfig, p: &AllegroParams) -> Result<Self, HandError> {
        config.validate()?;
        let ls = config.length_scale;
        let ms = config.mass_scale;
        let mut chains = Vec::with_capacity(config.fingers.len());
        let mut limits = Vec::with_capacity(3 * config.fingers.len());
        let mut joint_names = Vec::with_capacity(3 * config.fingers.len());
        for (i, sel) in config.fingers.iter().enumerate() {
            let fd = p.finger(sel.finger);
            for a in 0..4 {
                let j = &fd.joints[a];
                if sel.actuated.contains(&a) {
                    limits.push((j.lower, j.upper));
                    joint_names.push(j.name.clone());
                } else {
                    let x = sel.locked_angles_rad[a];
                    if x < j.lower - 1e-9 || x > j.upper + 1e-9 {
                        return Err(HandError::Config(format!(
                            "fingers[{i}].locked_angles_rad[{a}] = {x} rad is outside the limits [{}, {}] of {}",
                            j.lower, j.upper, j.name
                        )));
                    }
                }
            }
            chains.push(Chain::build(fd, sel, ls, ms));
        }
        Ok(Self {
            config: config.clone(),
            chains,
            limits,
            joint_names,
            radius: FINGERTIP_RADIUS_M * ls,
        })
    }

    /// The configuration this model was built from.
    pub fn config(&self) -> &HandConfig {
        &self.config
    }
    /// URDF names of the actuated joints, in q order (e.g. `joint_0.0`).
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }
    /// The finger of contact i.
    pub fn finger_name(&self, finger: usize) -> FingerName {
        self.config.fingers[finger].finger
    }
    /// Nominal joint angles (home pose for the default configurations), in q order.
    pub fn nominal_q(&self) -> Vec<f64> {
        self.config.nominal_q()
    }

    /// Number of fingers (contacts) n.
    pub fn n_fingers(&self) -> usize {
        self.chains.len()
    }
    /// Number of actuated joints m = 3n.
    pub fn n_joints(&self) -> usize {
        3 * self.chains.len()
    }
    /// Fingertip hemisphere radius [m] (scaled).
    pub fn fingertip_radius(&self) -> f64 {
        self.radius
    }
    /// F_i → fingertip centre, in F_i [m] (scaled).
    pub fn p_ft_F(&self, finger: usize) -> Vector3<f64> {
        self.chains[finger].p_ft_F
    }
    /// Joint limits [rad] of the actuated joints, in q order.
    pub fn joint_limits(&self) -> &[(f64, f64)] {
        &self.limits
    }
    /// The finger index (0..n) that actuated joint j belongs to; joints of finger i
    /// are q[3i..3i+3].
    pub fn finger_of_joint(&self, j: usize) -> usize {
        j / 3
    }
    /// Total mass of the moving composite bodies of finger i [kg] (scaled).
    pub fn finger_mass(&self, finger: usize) -> f64 {
        self.chains[finger].body.iter().map(|b| b.mass).sum()
    }
    /// Fresh workspace sized for this model, holding the forward kinematics of the
    /// nominal pose (clamped to the limits), so every query is valid from the start.
    pub fn workspace(&self) -> HandWorkspace {
        let n = self.n_fingers();
        let mut ws = HandWorkspace {
            frames: vec![
                FingerFrames {
                    X_PF: Isometry3::identity(),
                    p_t_P: Vector3::zeros(),
                };
                n
            ],
            states: vec![FingerState::default(); n],
            q: vec![0.0; 3 * n],
            dyn_cache: vec![None; n],
        };
        let q: Vec<f64> = self
            .nominal_q()
            .iter()
            .zip(&self.limits)
            .map(|(x, (lo, hi))| x.clamp(*lo, *hi))
            .collect();
        self.fk_unchecked(&q, &mut ws);
        ws
    }

    fn check_ws(&self, ws: &HandWorkspace) -> Result<(), HandError> {
        check_len("workspace fingers", ws.states.len(), self.n_fingers())?;
        check_len("workspace frames", ws.frames.len(), self.n_fingers())
    }

    fn fk_unchecked(&self, q: &[f64], ws: &mut HandWorkspace) {
        for (i, ch) in self.chains.iter().enumerate() {
            ch.fk(&q[3 * i..3 * i + 3], &mut ws.states[i], &mut ws.frames[i]);
        }
        ws.q.copy_from_slice(q);
        ws.dyn_cache.fill(None);
    }

    /// Forward kinematics for q (length m): fills `ws.frames` (F_i and p_t,i of (6))
    /// and internal link poses used by the Jacobian and dynamics calls.
    pub fn forward_kinematics(&self, q: &[f64], ws: &mut HandWorkspace) -> Result<(), HandError> {
        check_len("q", q.len(), self.n_joints())?;
        check_finite("q", q)?;
        self.check_ws(ws)?;
        self.fk_unchecked(q, ws);
        Ok(())
    }

    /// Contact Jacobian J_h (3n × m): rows 3i..3i+3 map q̇ to the P-frame velocity of the
    /// point of finger i's distal link located at `p_fc_F[i]` in F_i. Block diagonal.
    /// Requires a prior `forward_kinematics` on `ws`.
    pub fn contact_jacobian(
        &self,
        ws: &HandWorkspace,
        p_fc_F: &[Vector3<f64>],
        J_h: &mut DMatrix<f64>,
    ) -> Result<(), HandError> {
        let n = self.n_fingers();
        check_len("p_fc_F", p_fc_F.len(), n)?;
        for p in p_fc_F {
            check_finite("p_fc_F", p.as_slice())?;
        }
        check_len("J_h rows", J_h.nrows(), 3 * n)?;
        check_len("J_h columns", J_h.ncols(), 3 * n)?;
        self.check_ws(ws)?;
        J_h.as_mut_slice().fill(0.0);
        for i in 0..n {
            let p = (ws.frames[i].X_PF * Point3::from(p_fc_F[i])).coords;
            let (Jv, _) = Chain::point_jac(&ws.states[i], &p);
            J_h.fixed_view_mut::<3, 3>(3 * i, 3 * i).copy_from(&Jv);
        }
        Ok(())
    }

    /// Translational (3 × 3) and rotational (3 × 3) Jacobians of finger i's distal link
    /// at the point `p_P` (given in P), with respect to that finger's three actuated
    /// joints q[3i..3i+3]. A finger index out of range gives NaN matrices.
    pub fn distal_point_jacobian(
        &self,
        ws: &HandWorkspace,
        finger: usize,
        p_P: &Vector3<f64>,
        J_v: &mut Matrix3<f64>,
        J_w: &mut Matrix3<f64>,
    ) {
        match ws.states.get(finger) {
            Some(st) if finger < self.n_fingers() => {
                let (a, b) = Chain::point_jac(st, p_P);
                *J_v = a;
                *J_w = b;
            }
            _ => {
                J_v.fill(f64::NAN);
                J_w.fill(f64::NAN);
            }
        }
    }

    /// J̇_v q̇ of finger i: the acceleration [m/s²] of the material point of its distal
    /// link at `p_P` when q̈ = 0 (the velocity-product part of the point's
    /// acceleration), for the joint rates `qd` = q̇[3i..3i+3], at the q of the last
    /// `forward_kinematics`. Joint j's axis z_j and origin o_j ride on the link
    /// before it: ż_j = ω_{j−1} × z_j, ȯ_j = Σ_{k<j} z_k × (o_j − o_k) q̇_k, and
    /// J̇_v q̇ = Σ_j (ż_j × (p − o_j) + z_j × (ṗ − ȯ_j)) q̇_j. NaN for a bad finger.
    pub fn distal_point_bias_acceleration(
        &self,
        ws: &HandWorkspace,
        finger: usize,
        p_P: &Vector3<f64>,
        qd: &[f64; 3],
    ) -> Vector3<f64> {
        let Some(st) = ws.states.get(finger).filter(|_| finger < self.n_fingers()) else {
            return Vector3::repeat(f64::NAN);
        };
        let mut p_dot = Vector3::zeros();
        for k in 0..3 {
            p_dot += st.z[k].cross(&(p_P - st.o[k])) * qd[k];
        }
        let mut a = Vector3::zeros();
        let mut w = Vector3::zeros(); // ω of the link before joint j
        for j in 0..3 {
            let z_dot = w.cross(&st.z[j]);
            let mut o_dot = Vector3::zeros();
            for k in 0..j {
                o_dot += st.z[k].cross(&(st.o[j] - st.o[k])) * qd[k];
            }
            a += (z_dot.cross(&(p_P - st.o[j])) + st.z[j].cross(&(p_dot - o_dot))) * qd[j];
            w += st.z[j] * qd[j];
        }
        a
    }

    /// Resizes an output only if its shape is wrong (misuse; allocates once).
    fn ensure_vec(v: &mut DVector<f64>, m: usize) {
        if v.len() != m {
            *v = DVector::zeros(m);
        }
    }

    /// Joint-space mass matrix M_h(q) of (2) (m × m, block-diagonal by finger,
    /// symmetric positive definite). Requires a prior `forward_kinematics` on `ws`.
    /// `M` is resized (allocating) only if its shape is not m × m.
    pub fn mass_matrix(&self, ws: &mut HandWorkspace, M: &mut DMatrix<f64>) {
        let m = self.n_joints();
        if M.shape() != (m, m) {
            *M = DMatrix::zeros(m, m);
        }
        M.as_mut_slice().fill(0.0);
        for (i, ch) in self.chains.iter().enumerate() {
            M.fixed_view_mut::<3, 3>(3 * i, 3 * i)
                .copy_from(&ch.mass(&ws.states[i]));
        }
    }

    /// The 3 × 3 diagonal block of M_h for finger i (q[3i..3i+3]).
    pub fn finger_mass_matrix(&self, ws: &HandWorkspace, finger: usize) -> Matrix3<f64> {
        self.chains[finger].mass(&ws.states[finger])
    }

    /// Coriolis/centrifugal torques C_h(q, q̇) q̇ of (2) (length m), at the q of the last
    /// `forward_kinematics`. A `qd` of wrong length or non-finite gives NaN (use
    /// [`HandModel::try_coriolis`] for an error instead); `c` is resized only if its
    /// length is wrong.
    pub fn coriolis(&self, ws: &mut HandWorkspace, qd: &[f64], c: &mut DVector<f64>) {
        if self.try_coriolis(ws, qd, c).is_err() {
            Self::ensure_vec(c, self.n_joints());
            c.fill(f64::NAN);
        }
    }

    /// As [`HandModel::coriolis`] with input validation reported as an error.
    pub fn try_coriolis(
        &self,
        ws: &HandWorkspace,
        qd: &[f64],
        c: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        check_len("qd", qd.len(), self.n_joints())?;
        check_finite("qd", qd)?;
        self.check_ws(ws)?;
        Self::ensure_vec(c, self.n_joints());
        for (i, ch) in self.chains.iter().enumerate() {
            c.fixed_rows_mut::<3>(3 * i)
                .copy_from(&ch.coriolis(&ws.states[i], &qd[3 * i..3 * i + 3]));
        }
        Ok(())
    }

    /// Generalised gravity force g(q) = ∂V/∂q for the gravity acceleration vector
    /// `g_P` [m/s²] in P (e.g. 9.81 · n_g); the torque that holds the hand still
    /// against gravity is +g. `g` is resized only if its length is wrong.
    pub fn gravity_torques(
        &self,
        ws: &mut HandWorkspace,
        g_P: &Vector3<f64>,
        g: &mut DVector<f64>,
    ) {
        Self::ensure_vec(g, self.n_joints());
        for (i, ch) in self.chains.iter().enumerate() {
            g.fixed_rows_mut::<3>(3 * i)
                .copy_from(&ch.gravity(&ws.states[i], g_P));
        }
    }

    /// Gravitational potential energy V(q) = −Σ m_b g_Pᵀ c_b [J] of the moving bodies
    /// (zero at the P origin), at the q of the last `forward_kinematics`.
    pub fn potential_energy(&self, ws: &HandWorkspace, g_P: &Vector3<f64>) -> f64 {
        self.chains
            .iter()
            .zip(&ws.states)
            .map(|(ch, st)| ch.potential(st, g_P))
            .sum()
    }

    /// Forward dynamics of (2) with a generalised force: q̈ = M_h⁻¹ (τ − C_h q̇ − g(q)),
    /// per finger (3 × 3 Cholesky), at the q of the last `forward_kinematics`. `tau` is
    /// the total joint torque (u − J_hᵀ f_c + other τ_e).
    pub fn forward_dynamics(
        &self,
        ws: &HandWorkspace,
        qd: &[f64],
        tau: &[f64],
        g_P: &Vector3<f64>,
        qdd: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        let m = self.n_joints();
        check_len("qd", qd.len(), m)?;
        check_len("tau", tau.len(), m)?;
        check_len("qdd", qdd.len(), m)?;
        check_finite("qd", qd)?;
        check_finite("tau", tau)?;
        check_finite("g_P", g_P.as_slice())?;
        self.check_ws(ws)?;
        for (i, ch) in self.chains.iter().enumerate() {
            let st = &ws.states[i];
            let s = 3 * i..3 * i + 3;
            let v = Chain::com_jac(st);
            let rhs = Vector3::from_column_slice(&tau[s.clone()])
                - ch.coriolis_rnea(st, &qd[s])
                - ch.gravity_with(&v, g_P);
            let chol = Chol3::new(&ch.mass_with(st, &v))
                .ok_or(HandError::NonFinite("M_h (not positive definite)"))?;
            qdd.fixed_rows_mut::<3>(3 * i).copy_from(&chol.solve(&rhs));
        }
        Ok(())
    }

    /// As [`HandModel::forward_dynamics`] (bit-identical results), keeping the
    /// q-only terms (the Cholesky factor of each M_h block and g(q)) in `ws` until the
    /// next forward kinematics: repeated calls at the same q (e.g. integrator stages
    /// whose q did not change) only recompute C_h q̇ and the solves.
    pub fn forward_dynamics_cached(
        &self,
        ws: &mut HandWorkspace,
        qd: &[f64],
        tau: &[f64],
        g_P: &Vector3<f64>,
        qdd: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        self.forward_dynamics_cached_with_armature(ws, qd, tau, g_P, 0.0, qdd)
    }

    /// As [`HandModel::forward_dynamics_cached`] with a joint armature: the reflected
    /// drive inertia `armature` [kg m²] (rotor inertia × gear ratio²) added to every
    /// diagonal entry of M_h, i.e. (M_h + a I) q̈ = τ − C_h q̇ − g(q). The armature only
    /// adds kinetic energy ½ a ‖q̇‖² (no Coriolis or gravity terms, the rotors spin about
    /// fixed axes of their links to first order). `armature` = 0 is bit-identical to
    /// [`HandModel::forward_dynamics_cached`].
    pub fn forward_dynamics_cached_with_armature(
        &self,
        ws: &mut HandWorkspace,
        qd: &[f64],
        tau: &[f64],
        g_P: &Vector3<f64>,
        armature: f64,
        qdd: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        let m = self.n_joints();
        check_len("qd", qd.len(), m)?;
        check_len("tau", tau.len(), m)?;
        check_len("qdd", qdd.len(), m)?;
        check_finite("qd", qd)?;
        check_finite("tau", tau)?;
        check_finite("g_P", g_P.as_slice())?;
        if !(armature.is_finite() && armature >= 0.0) {
            return Err(HandError::NonFinite("armature (must be finite and >= 0)"));
        }
        self.check_ws(ws)?;
        check_len("workspace cache", ws.dyn_cache.len(), self.n_fingers())?;
        let same = |c: &FingerDynCache| {
            c.armature.to_bits() == armature.to_bits()
                && c.g_P
                    .iter()
                    .zip(g_P.iter())
                    .all(|(a, b)| a.to_bits() == b.to_bits())
        };
        for (i, ch) in self.chains.iter().enumerate() {
            let st = &ws.states[i];
            let s = 3 * i..3 * i + 3;
            let cache = &mut ws.dyn_cache[i];
            if !cache.as_ref().is_some_and(same) {
                let v = Chain::com_jac(st);
                let mut M = ch.mass_with(st, &v);
                if armature != 0.0 {
                    for k in 0..3 {
                        M[(k, k)] += armature;
                    }
                }
                let chol =
                    Chol3::new(&M).ok_or(HandError::NonFinite("M_h (not positive definite)"))?;
                *cache = Some(FingerDynCache {
                    g_P: *g_P,
                    armature,
                    g: ch.gravity_with(&v, g_P),
                    chol,
                });
            }
            let c = cache.as_ref().expect("filled above");
            let rhs =
                Vector3::from_column_slice(&tau[s.clone()]) - ch.coriolis_rnea(st, &qd[s]) - c.g;
            qdd.fixed_rows_mut::<3>(3 * i)
                .copy_from(&c.chol.solve(&rhs));
        }
        Ok(())
    }

    /// The Cholesky factor of finger i's 3 × 3 block of M_h + a I that the last
    /// [`HandModel::forward_dynamics_cached_with_armature`] kept in `ws` (with its
    /// armature a), valid until the next forward kinematics; `None` if there is none
    /// (no such call since the last forward kinematics, or no finger i). Lets a caller
    /// that needs (M_h,i + a I)⁻¹ for other right-hand sides (e.g. contact
    /// constraints) reuse the factor instead of forming and inverting the block again.
    pub fn cached_finger_mass_cholesky<'w>(
        &self,
        ws: &'w HandWorkspace,
        finger: usize,
    ) -> Option<&'w Chol3> {
        ws.dyn_cache.get(finger)?.as_ref().map(|c| &c.chol)
    }

    /// Inverse dynamics of (2): τ = M_h q̈ + C_h q̇ + g(q), at the q of the last
    /// `forward_kinematics`.
    pub fn inverse_dynamics(
        &self,
        ws: &HandWorkspace,
        qd: &[f64],
        qdd: &[f64],
        g_P: &Vector3<f64>,
        tau: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        let m = self.n_joints();
        check_len("qd", qd.len(), m)?;
        check_len("qdd", qdd.len(), m)?;
        check_len("tau", tau.len(), m)?;
        check_finite("qd", qd)?;
        check_finite("qdd", qdd)?;
        self.check_ws(ws)?;
        for (i, ch) in self.chains.iter().enumerate() {
            let st = &ws.states[i];
            let s = 3 * i..3 * i + 3;
            let t = ch.mass(st) * Vector3::from_column_slice(&qdd[s.clone()])
                + ch.coriolis(st, &qd[s])
                + ch.gravity(st, g_P);
            tau.fixed_rows_mut::<3>(3 * i).copy_from(&t);
        }
        Ok(())
    }

    /// Kinetic energy ½ q̇ᵀ M_h q̇ [J] at the q of the last `forward_kinematics`.
    pub fn kinetic_energy(&self, ws: &HandWorkspace, qd: &[f64]) -> f64 {
        self.chains
            .iter()
            .enumerate()
            .map(|(i, ch)| {
                let v = Vector3::from_column_slice(&qd[3 * i..3 * i + 3]);
                0.5 * v.dot(&(ch.mass(&ws.states[i]) * v))
            })
            .sum()
    }
}

/// The sensor sample the plant produces and the controller consumes (Assumption 3).
#[derive(Debug, Clone, PartialEq)]
pub struct HandSensors {
    /// Joint angles [rad], length m.
    pub q: DVector<f64>,
    /// Joint velocities [rad/s], length m (the paper's controller does not use them).
    pub qd: DVector<f64>,
    /// Contact point of finger i in F_i [m] (tactile sensor), length n.
    pub p_fc_F: Vec<Vector3<f64>>,
    /// Whether finger i's tactile sensor reports a contact.
    pub contact_valid: Vec<bool>,
    /// Unit gravity direction in P.
    pub n_g_P: Vector3<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chol3_solves_and_refuses_indefinite_blocks() {
        // M = L Lᵀ with L = [[2,0,0],[1,3,0],[0.5,-1,1]]
        let l = Matrix3::new(2.0, 0.0, 0.0, 1.0, 3.0, 0.0, 0.5, -1.0, 1.0);
        let m = l * l.transpose();
        let c = Chol3::new(&m).expect("SPD");
        let x = Vector3::new(1.0, -2.0, 0.5);
        assert!((c.solve(&(m * x)) - x).norm() < 1e-13);
        let b = Matrix3::new(1.0, 2.0, 3.0, -1.0, 0.5, 0.0, 4.0, 0.0, -2.0);
        assert!((m * c.solve_mat(&b) - b).norm() < 1e-12);
        // against nalgebra's decomposition
        let n = m.cholesky().expect("SPD");
        assert!((n.solve(&b) - c.solve_mat(&b)).norm() < 1e-13);
        let indefinite = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        assert!(Chol3::new(&indefinite).is_none());
        assert!(Chol3::new(&(m * f64::NAN)).is_none());
        assert!(Chol3::new(&Matrix3::zeros()).is_none());
    }

    #[test]
    fn composite_bodies_are_physical_for_any_lock() {
        let p = params::parse(ALLEGRO_PARAMS_JSON).unwrap();
        for name in FingerName::ALL {
            for actuated in [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]] {
                for lock in [-0.1, 0.0, 0.7, 1.5] {
                    let sel = FingerSelection {
                        finger: name,
                        actuated,
                        locked_angles_rad: [lock; 4],
                    };
                    let ch = Chain::build(p.finger(name), &sel, 10.0, 1.0);
                    for b in &ch.body {
                        assert!(b.mass > 0.0);
                        let e = b.inertia.symmetric_eigen().eigenvalues;
                        assert!(e.min() > 0.0);
                        // triangle inequality of the principal moments
                        let s = e.sum();
                        assert!(e.iter().all(|&x| x <= 0.5 * s * (1.0 + 1e-12)));
                    }
                }
            }
        }
    }
}
