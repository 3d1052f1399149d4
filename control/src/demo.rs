//! A synthetic but kinematically consistent grasp sample for benchmarks, examples and
//! tests: every fingertip touches at the point of its hemisphere facing the centroid
//! of the fingertip centres (a pinch towards the grasp centre).

use hand_model::{HandModel, HandSensors};
use nalgebra::{DVector, Point3, Vector3};

/// Sensors for joint angles `q` with the "pinch towards the centroid" contacts.
/// Allocates (set-up helper, not a per-tick call).
pub fn pinch_sensors(hand: &HandModel, q: &[f64]) -> Result<HandSensors, hand_model::HandError> {
    let mut ws = hand.workspace();
    hand.forward_kinematics(q, &mut ws)?;
    let n = hand.n_fingers();
    let mut c = Vector3::zeros();
    for f in &ws.frames {
        c += f.p_t_P;
    }
    c /= n as f64;
    let r = hand.fingertip_radius();
    let p_fc_F = ws
        .frames
        .iter()
        .map(|f| {
            let d = (c - f.p_t_P).normalize();
            let p_c = f.p_t_P + d * r;
            f.X_PF.inverse_transform_point(&Point3::from(p_c)).coords
        })
        .collect();
    Ok(HandSensors {
        q: DVector::from_column_slice(q),
        qd: DVector::zeros(q.len()),
        p_fc_F,
        contact_valid: vec![true; n],
        n_g_P: Vector3::new(0.0, 0.0, -1.0),
    })
}
