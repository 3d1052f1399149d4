//! The linearised geometry of one compliant contact at a ROS2 substep's start: written
//! by the plant's right-hand side ([`crate::model`]) when it decides the contact modes,
//! kept in the hand's scratch ([`crate::hand`]), and read by the ROS2 linearisation
//! ([`crate::rosenbrock`]).

use nalgebra::{Matrix3, Vector3};

/// One compliant contact's geometry at a substep's start, written by the plant's
/// right-hand side when it decides the contact modes; [`crate::rosenbrock::Ros2Scratch::factor`]
/// linearises the contact from it.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ContactLin {
    /// A compliant contact (not bonded) whose geometry is below.
    pub on: bool,
    /// Touching at the substep start (else open, linearised only if it closes within
    /// the substep: δ − h v_n > 0).
    pub touching: bool,
    /// Sticking: the tangential spring and damper act (slipping: only the normal one).
    pub stick: bool,
    /// Penetration δ [m] (open: minus the gap) and the normal relative speed
    /// v_n = n · v_rel = −δ̇ [m/s].
    pub delta: f64,
    pub v_n: f64,
    /// Object outward normal at the contact, in P.
    pub n: Vector3<f64>,
    /// p_i − p_o [m].
    pub r: Vector3<f64>,
    /// Translational Jacobian of the distal link at the contact point (finger i).
    pub Jv: Matrix3<f64>,
}
