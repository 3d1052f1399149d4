//! Allegro Hand kinematic and dynamic model: frames, Jacobians, M_h, Coriolis, gravity.
//!
//! Frames (monogram notation in names):
//! - `P`: the palm / inertial frame (the URDF `palm_link`). Fingers point along +z,
//!   flexion curls the tips toward +x, the index finger is on +y.
//! - `F_i`: the fingertip base frame of finger i: the frame of the distal link that
//!   carries the hemispherical tip. `p_ft` is the fixed vector F_i → tip centre.
//!
//! Equation (2) of the paper: `M_h(q) q̈ + C_h(q, q̇) q̇ + g(q) = u − J_hᵀ f_c + τ_e`,
//! with `g(q) = ∂V/∂q` the generalised gravity force (so gravity *compensation* adds
//! `+g` to the command, as the paper's `+ĝ` in (11) and (19)).
//!
//! This file fixes the public API that the control law and the plant are written
//! against. Everything is SI inside (m, kg, rad, N, N m).

#![allow(non_snake_case)]

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Vector3};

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

/// Hand configuration: which fingers, the length scale and the mass scale.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandConfig {
    /// Length scale factor (1 = real Allegro, 10 = the paper's simulation).
    pub length_scale: f64,
    /// Mass scale factor (1 = masses kept, as in the paper's simulation).
    pub mass_scale: f64,
    /// The fingers in contact order (contact i belongs to `fingers[i]`).
    pub fingers: Vec<FingerSelection>,
}

impl HandConfig {
    /// The paper's default: index, middle, thumb; {j0, j1, j2} on index and middle
    /// (j3 locked), {j12, j13, j14} on the thumb (j15 locked).
    pub fn paper_default(length_scale: f64) -> Self {
        let _ = length_scale;
        todo!("hand model helper")
    }
}

/// Per-finger pose results of forward kinematics, filled in place.
#[derive(Debug, Clone)]
pub struct FingerFrames {
    /// Pose of the fingertip base frame F_i in P (`R_PF`, `p_PF`).
    pub X_PF: Isometry3<f64>,
    /// Fingertip centre in P, p_t,i = p_f,i + R_f,i p_ft,i.
    pub p_t_P: Vector3<f64>,
}

/// Preallocated buffers for one hand model: per-tick calls allocate nothing.
#[derive(Debug, Clone)]
pub struct HandWorkspace {
    /// Per-finger frames after [`HandModel::forward_kinematics`].
    pub frames: Vec<FingerFrames>,
    // private per-link buffers are added by the implementation
}

/// The constant hand model (kinematic tree, inertias, limits). Built once, shared.
#[derive(Debug, Clone)]
pub struct HandModel {}

impl HandModel {
    /// Builds the Allegro model from the shipped parameter data (`allegro_params.json`,
    /// embedded at compile time) and a configuration. Validates everything.
    pub fn allegro(config: &HandConfig) -> Result<Self, HandError> {
        let _ = config;
        todo!("hand model helper")
    }

    /// Number of fingers (contacts) n.
    pub fn n_fingers(&self) -> usize {
        todo!()
    }
    /// Number of actuated joints m = 3n.
    pub fn n_joints(&self) -> usize {
        todo!()
    }
    /// Fingertip hemisphere radius [m] (scaled).
    pub fn fingertip_radius(&self) -> f64 {
        todo!()
    }
    /// F_i → fingertip centre, in F_i [m] (scaled).
    pub fn p_ft_F(&self, finger: usize) -> Vector3<f64> {
        let _ = finger;
        todo!()
    }
    /// Joint limits [rad] of the actuated joints, in q order.
    pub fn joint_limits(&self) -> &[(f64, f64)] {
        todo!()
    }
    /// The finger index (0..n) that actuated joint j belongs to; joints of finger i
    /// are q[3i..3i+3].
    pub fn finger_of_joint(&self, j: usize) -> usize {
        j / 3
    }
    /// Fresh workspace sized for this model.
    pub fn workspace(&self) -> HandWorkspace {
        todo!()
    }

    /// Forward kinematics for q (length m): fills `ws.frames` and internal link poses.
    pub fn forward_kinematics(&self, q: &[f64], ws: &mut HandWorkspace) -> Result<(), HandError> {
        let _ = (q, ws);
        todo!()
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
        let _ = (ws, p_fc_F, J_h);
        todo!()
    }

    /// Translational (3 × 3) and rotational (3 × 3) Jacobians of finger i's distal link
    /// at the point `p_P` (given in P), with respect to that finger's three actuated
    /// joints q[3i..3i+3].
    pub fn distal_point_jacobian(
        &self,
        ws: &HandWorkspace,
        finger: usize,
        p_P: &Vector3<f64>,
        J_v: &mut Matrix3<f64>,
        J_w: &mut Matrix3<f64>,
    ) {
        let _ = (ws, finger, p_P, J_v, J_w);
        todo!()
    }

    /// Joint-space mass matrix M_h(q) (m × m, block-diagonal by finger, symmetric
    /// positive definite). Requires a prior `forward_kinematics` on `ws`.
    pub fn mass_matrix(&self, ws: &mut HandWorkspace, M: &mut DMatrix<f64>) {
        let _ = (ws, M);
        todo!()
    }

    /// Coriolis/centrifugal torques C_h(q, q̇) q̇ (length m).
    pub fn coriolis(&self, ws: &mut HandWorkspace, qd: &[f64], c: &mut DVector<f64>) {
        let _ = (ws, qd, c);
        todo!()
    }

    /// Generalised gravity force g(q) = ∂V/∂q for the gravity acceleration vector
    /// `g_P` [m/s²] in P (e.g. 9.81 · n_g).
    pub fn gravity_torques(&self, ws: &mut HandWorkspace, g_P: &Vector3<f64>, g: &mut DVector<f64>) {
        let _ = (ws, g_P, g);
        todo!()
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
