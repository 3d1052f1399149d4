//! The hand side of the plant: the Allegro model of `hand-model` (the truth the plant
//! integrates, (2)), or a trivial stand-in of free point-mass fingertip spheres for
//! tests of the contact model and the integrators.

use hand_model::{HandModel, HandWorkspace};
use nalgebra::{DVector, Isometry3, Matrix3, Vector3};

use crate::PlantError;

/// Free fingertip spheres: finger i has three translational joints q[3i..3i+3] = the
/// sphere centre in P, mass `mass_kg`, F_i = a translation to the centre (identity
/// rotation), so J = I, M = m I, C = 0, g(q) = −m g_P. No hemisphere limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointFingers {
    pub n_fingers: usize,
    pub mass_kg: f64,
    pub radius_m: f64,
}

/// The hand the plant integrates.
#[derive(Debug, Clone)]
pub enum HandKind {
    /// The Allegro model of `hand-model` with its configuration.
    Allegro(Box<HandModel>),
    /// Point-mass fingertip spheres (tests, benchmarks of the contact model).
    PointFingers(PointFingers),
}

impl HandKind {
    pub fn n_fingers(&self) -> usize {
        match self {
            HandKind::Allegro(h) => h.n_fingers(),
            HandKind::PointFingers(p) => p.n_fingers,
        }
    }
    pub fn n_joints(&self) -> usize {
        match self {
            HandKind::Allegro(h) => h.n_joints(),
            HandKind::PointFingers(p) => 3 * p.n_fingers,
        }
    }
    pub fn fingertip_radius(&self) -> f64 {
        match self {
            HandKind::Allegro(h) => h.fingertip_radius(),
            HandKind::PointFingers(p) => p.radius_m,
        }
    }
    /// Unit axis of the fingertip hemisphere in F_i (F_i → tip centre), or `None`
    /// (whole sphere) for point fingers.
    pub fn hemisphere_axis_F(&self, i: usize) -> Option<Vector3<f64>> {
        match self {
            HandKind::Allegro(h) => {
                let a = h.p_ft_F(i);
                let n = a.norm();
                (n > 0.0).then(|| a / n)
            }
            HandKind::PointFingers(_) => None,
        }
    }
    pub(crate) fn validate(&self) -> Result<(), PlantError> {
        if let HandKind::PointFingers(p) = self
            && (p.n_fingers == 0
                || !(p.mass_kg.is_finite() && p.mass_kg > 0.0)
                || !(p.radius_m.is_finite() && p.radius_m > 0.0))
        {
            return Err(PlantError::Config(
                "point_fingers: need n_fingers > 0, mass_kg > 0, radius_m > 0".into(),
            ));
        }
        Ok(())
    }
}

/// Preallocated hand buffers (one per state; the per-step path allocates nothing).
#[derive(Debug, Clone)]
pub(crate) struct HandScratch {
    pub ws: Option<HandWorkspace>,
    pub c: DVector<f64>,
    pub g: DVector<f64>,
    /// Contact-free joint accelerations and their torque copy (length m).
    pub qdd_free: Vec<f64>,
    pub tau_free: Vec<f64>,
    /// Bonded-contact rows and the dense 3n × 3n system (see `crate::bond`).
    pub bonds: Vec<crate::bond::Bond>,
    pub bond_k: Vec<f64>,
    pub bond_rhs: Vec<f64>,
    /// Compliant contacts' geometry at a ROS2 substep's start (`crate::rosenbrock`).
    pub lin: Vec<crate::contact_lin::ContactLin>,
}

/// Empty buffers (a workspace not yet sized for a model).
impl Default for HandScratch {
    fn default() -> Self {
        Self {
            ws: None,
            c: DVector::zeros(0),
            g: DVector::zeros(0),
            qdd_free: Vec::new(),
            tau_free: Vec::new(),
            bonds: Vec::new(),
            bond_k: Vec::new(),
            bond_rhs: Vec::new(),
            lin: Vec::new(),
        }
    }
}

impl HandScratch {
    pub fn new(hand: &HandKind) -> Self {
        let m = hand.n_joints();
        let n = hand.n_fingers();
        Self {
            ws: match hand {
                HandKind::Allegro(h) => Some(h.workspace()),
                HandKind::PointFingers(_) => None,
            },
            c: DVector::zeros(m),
            g: DVector::zeros(m),
            qdd_free: vec![0.0; m],
            tau_free: vec![0.0; m],
            bonds: vec![crate::bond::Bond::default(); n],
            bond_k: vec![0.0; 9 * n * n],
            bond_rhs: vec![0.0; 3 * n],
            lin: vec![crate::contact_lin::ContactLin::default(); n],
        }
    }
}

/// `(M_h,i + a I)⁻¹ B` for finger i's 3 × 3 block of (2) (a the joint armature), from
/// the factor that the last [`joint_accelerations`] at this q kept (Allegro) or the
/// point mass; `None` if there is no such factor.
pub(crate) fn finger_mass_solve(
    hand: &HandKind,
    hs: &HandScratch,
    i: usize,
    armature: f64,
    B: &Matrix3<f64>,
) -> Option<Matrix3<f64>> {
    match hand {
        HandKind::Allegro(h) => {
            let chol = h.cached_finger_mass_cholesky(hs.ws.as_ref()?, i)?;
            Some(chol.solve_mat(B))
        }
        HandKind::PointFingers(p) => Some(B / (p.mass_kg + armature)),
    }
}

/// Bias accelerations J̇_v q̇ of the bonded contacts' material points (the point of the
/// distal link at `bonds[i].p`), in `bonds[i].bias`, at the q of the last
/// [`kinematics`]. Point fingers have J = I: zero.
pub(crate) fn bond_bias_accelerations(hand: &HandKind, qd: &[f64], hs: &mut HandScratch) {
    let ws = hs.ws.as_ref();
    for (i, b) in hs.bonds.iter_mut().enumerate() {
        b.bias = match (hand, ws) {
            (HandKind::Allegro(h), Some(ws)) if b.on => {
                let qd_i = [qd[3 * i], qd[3 * i + 1], qd[3 * i + 2]];
                h.distal_point_bias_acceleration(ws, i, &b.p, &qd_i)
            }
            _ => Vector3::zeros(),
        };
    }
}

/// Forward kinematics into the scratch.
pub(crate) fn kinematics(
    hand: &HandKind,
    q: &[f64],
    hs: &mut HandScratch,
) -> Result<(), PlantError> {
    if let HandKind::Allegro(h) = hand {
        let ws = hs.ws.as_mut().expect("allegro workspace");
        if !same_bits(ws.q(), q) {
            h.forward_kinematics(q, ws)?;
        }
    }
    Ok(())
}

/// Whether the workspace already holds the kinematics of exactly these joint angles
/// (bitwise; forward kinematics is a pure function of q, so reusing it changes nothing).
/// The end-of-step report, the holding controller's g(q) and the first RK4 stage of
/// the next step all evaluate the same q.
#[inline]
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Fingertip base frame F_i and tip centre of finger i after [`kinematics`].
#[inline]
pub(crate) fn finger_frame(
    hand: &HandKind,
    q: &[f64],
    hs: &HandScratch,
    i: usize,
) -> (Isometry3<f64>, Vector3<f64>) {
    match hand {
        HandKind::Allegro(_) => {
            let f = &hs.ws.as_ref().expect("allegro workspace").frames[i];
            (f.X_PF, f.p_t_P)
        }
        HandKind::PointFingers(_) => {
            let c = Vector3::new(q[3 * i], q[3 * i + 1], q[3 * i + 2]);
            (Isometry3::translation(c.x, c.y, c.z), c)
        }
    }
}

/// Translational Jacobian (3 × 3, w.r.t. q[3i..3i+3]) of finger i's distal link at p_P.
#[inline]
pub(crate) fn point_jacobian(
    hand: &HandKind,
    hs: &HandScratch,
    i: usize,
    p_P: &Vector3<f64>,
) -> Matrix3<f64> {
    match hand {
        HandKind::Allegro(h) => {
            let mut Jv = Matrix3::zeros();
            let mut Jw = Matrix3::zeros();
            h.distal_point_jacobian(
                hs.ws.as_ref().expect("allegro workspace"),
                i,
                p_P,
                &mut Jv,
                &mut Jw,
            );
            Jv
        }
        HandKind::PointFingers(_) => Matrix3::identity(),
    }
}

/// Joint accelerations from (2): (M_h + a I) q̈ = u − C_h q̇ − g(q) − b q̇ − τ_c, with
/// `tau` holding u − τ_c on entry and a the joint armature (reflected drive inertia). Solves block-wise (the palm is fixed, M_h is
/// block-diagonal by finger). `qdd` receives q̈.
#[allow(clippy::too_many_arguments)]
pub(crate) fn joint_accelerations(
    hand: &HandKind,
    qd: &[f64],
    g_P: &Vector3<f64>,
    b: f64,
    armature: f64,
    hs: &mut HandScratch,
    tau: &mut [f64],
    qdd: &mut [f64],
) -> Result<(), PlantError> {
    match hand {
        HandKind::Allegro(h) => {
            let ws = hs.ws.as_mut().expect("allegro workspace");
            for j in 0..tau.len() {
                tau[j] -= b * qd[j];
            }
            h.forward_dynamics_cached_with_armature(ws, qd, tau, g_P, armature, &mut hs.c)?;
            qdd.copy_from_slice(hs.c.as_slice());
        }
        HandKind::PointFingers(p) => {
            for j in 0..tau.len() {
                qdd[j] = if armature == 0.0 {
                    (tau[j] - b * qd[j]) / p.mass_kg + g_P[j % 3]
                } else {
                    (tau[j] - b * qd[j] + p.mass_kg * g_P[j % 3]) / (p.mass_kg + armature)
                };
            }
        }
    }
    Ok(())
}

/// The input checks of [`joint_accelerations`] without the dynamics (report-only
/// evaluations): the same errors for non-finite q̇ or τ.
pub(crate) fn check_dynamics_inputs(
    hand: &HandKind,
    qd: &[f64],
    tau: &[f64],
) -> Result<(), PlantError> {
    if let HandKind::Allegro(_) = hand {
        if !qd.iter().all(|v| v.is_finite()) {
            return Err(hand_model::HandError::NonFinite("qd").into());
        }
        if !tau.iter().all(|v| v.is_finite()) {
            return Err(hand_model::HandError::NonFinite("tau").into());
        }
    }
    Ok(())
}

/// Generalised gravity force g(q) for gravity compensation (holding controller).
pub(crate) fn gravity_torques(
    hand: &HandKind,
    q: &[f64],
    g_P: &Vector3<f64>,
    hs: &mut HandScratch,
    out: &mut [f64],
) -> Result<(), PlantError> {
    match hand {
        HandKind::Allegro(h) => {
            let ws = hs.ws.as_mut().expect("allegro workspace");
            if !same_bits(ws.q(), q) {
                h.forward_kinematics(q, ws)?;
            }
            h.gravity_torques(ws, g_P, &mut hs.g);
            out.copy_from_slice(hs.g.as_slice());
        }
        HandKind::PointFingers(p) => {
            for j in 0..out.len() {
                out[j] = -p.mass_kg * g_P[j % 3];
            }
        }
    }
    Ok(())
}
