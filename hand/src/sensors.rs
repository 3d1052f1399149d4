//! The sensor sample shared by the controller and the plant (Assumption 3).

use nalgebra::{DVector, Vector3};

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
