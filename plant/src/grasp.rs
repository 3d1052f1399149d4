//! Initial grasps from an inverse-kinematics solve, matched to the paper's task frame.
//!
//! The layout (in the task frame A of (6), (7): origin the centroid p_a of the three
//! fingertip centres, ρ_y along p_t1 − p_t2, ρ_z normal to their plane):
//!
//! - fingertip centres p_t1 = (a, s/2 + e, 0), p_t2 = (a, −s/2 + e, 0), p_t3 = (−2a,
//!   −2e, 0), so that their centroid is the origin and (6), (7) give back exactly the
//!   requested p_a and γ_a; s is the index–middle spacing and the thumb sits at
//!   d = −3e along ρ_y from the index–middle midpoint;
//! - box: index and middle on the face with outward normal +ρ_x (the box's −y face:
//!   R_PO = R_pa R_z(90°), so the long box axis x runs along ρ_y), the thumb on the
//!   opposite face; a follows from the thickness and the penetrations, 3a = 2h + 2r −
//!   δ₁ − δ₃; the box centre's ρ_y and ρ_z coordinates are free (the contact geometry
//!   fixes only ρ_x) and are taken from the paper's p_o when given;
//! - sphere: all three on the sphere in the task plane, centre on the ρ_x axis;
//! - penetrations give the requested normal force f at index and middle and the force
//!   that balances them at the thumb (2f for a box), so the object starts in (normal)
//!   force and moment balance.
//!
//! The paper's P frame (origin and axes) is not published; the palm frame here is the
//! URDF `palm_link`, and the file's `[paper_frame]` gives the transform
//! p_palm = R_palm_paper p_paper + origin_in_palm (see `plant/README.md`).

use hand_model::{HandModel, IkOptions};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::PlantError;
use crate::contact::ContactParams;
use crate::object::{ObjectState, Shape};

/// R_pa = R_x(γ1) R_y(γ2) R_z(γ3) of (7).
pub fn rot_xyz(g: &Vector3<f64>) -> Matrix3<f64> {
    (Rotation3::from_axis_angle(&Vector3::x_axis(), g.x)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), g.y)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), g.z))
    .into_inner()
}

/// X-Y-Z Euler angles of (7): the inverse of [`rot_xyz`].
pub fn euler_xyz(R: &Matrix3<f64>) -> Vector3<f64> {
    let (rx, ry, rz) = (R.column(0), R.column(1), R.column(2));
    let g1 = (-rz.y).atan2(rz.z);
    let g2 = rz.x.atan2((1.0 - rz.x * rz.x).max(0.0).sqrt());
    let g3 = (-ry.x).atan2(rx.x);
    Vector3::new(g1, g2, g3)
}

/// The task frame (6), (7) from three fingertip centres: (p_a, R_pa, γ_a).
pub fn task_frame(p_t: &[Vector3<f64>; 3]) -> (Vector3<f64>, Matrix3<f64>, Vector3<f64>) {
    let p_a = (p_t[0] + p_t[1] + p_t[2]) / 3.0;
    let ry = (p_t[0] - p_t[1]).normalize();
    let rz = (p_t[2] - p_t[0]).cross(&(p_t[1] - p_t[0])).normalize();
    let rx = ry.cross(&rz);
    let R = Matrix3::from_columns(&[rx, ry, rz]);
    (p_a, R, euler_xyz(&R))
}

/// The paper's P frame relative to the palm_link frame: p_palm = R_palm_paper p_paper +
/// origin_in_palm. The paper's P origin and axes are not published.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperFrame {
    pub R_palm_paper: Matrix3<f64>,
    pub origin_in_palm_m: Vector3<f64>,
}

impl PaperFrame {
    pub fn identity() -> Self {
        Self {
            R_palm_paper: Matrix3::identity(),
            origin_in_palm_m: Vector3::zeros(),
        }
    }
    /// Point from the paper frame into the palm frame.
    pub fn to_palm(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.R_palm_paper * p + self.origin_in_palm_m
    }
    /// Point from the palm frame into the paper frame.
    pub fn to_paper(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.R_palm_paper.transpose() * (p - self.origin_in_palm_m)
    }
}

/// What the initial grasp asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspSpec {
    /// The paper's frame relative to the palm.
    pub paper_frame: PaperFrame,
    /// Target task-frame centroid p_a in the paper's frame [m].
    pub task_centroid_m: Vector3<f64>,
    /// Target γ_a [rad].
    pub task_orientation_rad: Vector3<f64>,
    /// The paper's object position p_o (paper frame) to match where the geometry
    /// leaves it free.
    pub object_position_m: Option<Vector3<f64>>,
    /// Index–middle fingertip spacing s [m].
    pub finger_spacing_m: f64,
    /// Thumb offset d along ρ_y from the index–middle midpoint [m] (box only).
    pub thumb_offset_m: f64,
    /// Initial normal force at index and middle [N].
    pub normal_force_N: f64,
    /// IK seed (default: the hand's nominal q).
    pub q_seed_rad: Option<Vec<f64>>,
}

/// What was matched and how closely (all positions in the paper's frame).
#[derive(Debug, Clone, PartialEq)]
pub struct GraspReport {
    pub q_rad: Vec<f64>,
    pub ik_residual_m: f64,
    pub p_a_target_m: Vector3<f64>,
    pub p_a_achieved_m: Vector3<f64>,
    pub gamma_a_target_rad: Vector3<f64>,
    pub gamma_a_achieved_rad: Vector3<f64>,
    /// Object position the grasp uses (paper frame) and the paper's, if given.
    pub p_o_m: Vector3<f64>,
    pub p_o_paper_m: Option<Vector3<f64>>,
    /// γ_a as the controller sees it (palm frame).
    pub gamma_a_palm_rad: Vector3<f64>,
    /// p_o − p_o,paper in task-frame coordinates (ρ_x, ρ_y, ρ_z) [m]: the ρ_x part is
    /// fixed by the contact geometry, the others are matched.
    pub p_o_error_task_m: Option<Vector3<f64>>,
    /// Initial penetrations δ_i [m] and normal forces [N].
    pub penetration_m: Vec<f64>,
    pub normal_force_N: Vec<f64>,
    /// Smallest distance of an actuated joint to its limit [rad].
    pub joint_limit_margin_rad: f64,
    /// Angle between each fingertip's hemisphere axis and its contact normal [rad]
    /// (< 90° means the contact is on the hemisphere).
    pub hemisphere_angle_rad: Vec<f64>,
}

/// The solved initial configuration (palm frame).
#[derive(Debug, Clone)]
pub struct InitialGrasp {
    pub q: Vec<f64>,
    pub object: ObjectState,
    pub report: GraspReport,
}

/// Solves the initial grasp for a three-finger hand (index, middle, thumb order).
pub fn solve_grasp(
    hand: &HandModel,
    shape: &Shape,
    contact: &ContactParams,
    spec: &GraspSpec,
) -> Result<InitialGrasp, PlantError> {
    if hand.n_fingers() != 3 {
        return Err(PlantError::Grasp(format!(
            "the initial grasp needs 3 fingers (index, middle, thumb), the hand has {}",
            hand.n_fingers()
        )));
    }
    let r = hand.fingertip_radius();
    let s = spec.finger_spacing_m;
    let f = spec.normal_force_N;
    if !(s.is_finite() && s > 0.0) {
        return Err(PlantError::Config(
            "grasp.finger_spacing_m: must be > 0".into(),
        ));
    }
    if !(f.is_finite() && f > 0.0) {
        return Err(PlantError::Config(
            "grasp.normal_force_N: must be > 0".into(),
        ));
    }
    let pf = spec.paper_frame;
    let R_pa = pf.R_palm_paper * rot_xyz(&spec.task_orientation_rad); // task frame in the palm frame
    let p_a = pf.to_palm(&spec.task_centroid_m);
    let d1 = contact.penetration_for(f);
    let e = -spec.thumb_offset_m / 3.0;
    let (t, c_A, R_PO, f3) = match *shape {
        Shape::Box { size_m } => {
            let h = 0.5 * size_m.y;
            let f3 = 2.0 * f;
            let d3 = contact.penetration_for(f3);
            let a = (2.0 * h + 2.0 * r - d1 - d3) / 3.0;
            let mut c = Vector3::new(a - r + d1 - h, 0.0, 0.0);
            if let Some(po) = spec.object_position_m {
                let rel = R_pa.transpose() * (pf.to_palm(&po) - p_a);
                c.y = rel.y;
                c.z = rel.z;
            }
            let R_PO = R_pa
                * Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2)
                    .into_inner();
            (a, c, R_PO, f3)
        }
        Shape::Sphere { radius_m } => {
            let rho1 = radius_m + r - d1;
            if s / 2.0 >= rho1 {
                return Err(PlantError::Config(
                    "grasp.finger_spacing_m: too wide for the sphere".into(),
                ));
            }
            let w = (rho1 * rho1 - s * s / 4.0).sqrt();
            let f3 = 2.0 * f * w / rho1;
            let rho3 = radius_m + r - contact.penetration_for(f3);
            let a = (w + rho3) / 3.0;
            (a, Vector3::new(-2.0 * a + rho3, 0.0, 0.0), R_pa, f3)
        }
    };
    let _ = f3;
    let tips_A = [
        Vector3::new(t, 0.5 * s + e, 0.0),
        Vector3::new(t, -0.5 * s + e, 0.0),
        Vector3::new(-2.0 * t, -2.0 * e, 0.0),
    ];
    let targets: Vec<Vector3<f64>> = tips_A.iter().map(|v| p_a + R_pa * v).collect();
    let seed = spec.q_seed_rad.clone().unwrap_or_else(|| hand.nominal_q());
    if seed.len() != hand.n_joints() {
        return Err(PlantError::Config(format!(
            "grasp.q_seed_rad: expected {} angles, got {}",
            hand.n_joints(),
            seed.len()
        )));
    }
    let opts = IkOptions {
        tolerance_m: 1e-10 * hand.config().length_scale,
        max_iterations: 2000,
        ..IkOptions::default()
    };
    let sol = hand.solve_ik(&targets, &seed, &opts)?;
    let tol = 1e-6 * hand.config().length_scale;
    if sol.max_residual_m > tol {
        return Err(PlantError::Grasp(format!(
            "fingertip targets unreachable: IK residuals {:?} m (tolerance {tol:e}); \
             adjust paper_frame, grasp.finger_spacing_m or grasp.q_seed_rad",
            sol.residual_m
        )));
    }
    let mut ws = hand.workspace();
    hand.forward_kinematics(&sol.q, &mut ws)?;
    let tips: [Vector3<f64>; 3] = std::array::from_fn(|i| ws.frames[i].p_t_P);
    let (pa_ach, R_ach, ga_palm) = task_frame(&tips);
    let ga_ach = euler_xyz(&(pf.R_palm_paper.transpose() * R_ach));
    let p_o = p_a + R_pa * c_A;
    let object = ObjectState::at_rest(p_o, UnitQuaternion::from_matrix(&R_PO));
    let lim = hand.joint_limits();
    let margin = sol
        .q
        .iter()
        .zip(lim)
        .map(|(q, (lo, hi))| (q - lo).min(hi - q))
        .fold(f64::INFINITY, f64::min);
    let p_o_paper = pf.to_paper(&p_o);
    let hemi: Vec<f64> = (0..3)
        .map(|i| {
            let fr = &ws.frames[i];
            let axis = (fr.X_PF.rotation * hand.p_ft_F(i)).normalize();
            // contact normal from the tip centre towards the object
            let n_c = match *shape {
                Shape::Box { .. } => {
                    if i < 2 {
                        -R_pa.column(0).into_owned()
                    } else {
                        R_pa.column(0).into_owned()
                    }
                }
                Shape::Sphere { .. } => (p_o - fr.p_t_P).normalize(),
            };
            axis.dot(&n_c).clamp(-1.0, 1.0).acos()
        })
        .collect();
    let report = GraspReport {
        q_rad: sol.q.clone(),
        ik_residual_m: sol.max_residual_m,
        p_a_target_m: spec.task_centroid_m,
        p_a_achieved_m: pf.to_paper(&pa_ach),
        gamma_a_target_rad: spec.task_orientation_rad,
        gamma_a_achieved_rad: ga_ach,
        gamma_a_palm_rad: ga_palm,
        p_o_m: p_o_paper,
        p_o_paper_m: spec.object_position_m,
        p_o_error_task_m: spec
            .object_position_m
            .map(|po| R_pa.transpose() * pf.R_palm_paper * (p_o_paper - po)),
        penetration_m: vec![],
        normal_force_N: vec![],
        joint_limit_margin_rad: margin,
        hemisphere_angle_rad: hemi,
    };
    Ok(InitialGrasp {
        q: sol.q,
        object,
        report,
    })
}
