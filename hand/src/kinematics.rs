//! Forward kinematics of the hand (the fingertip frames F_i and tip centres p_t,i of
//! (6)), the contact Jacobian J_h, the distal links' point Jacobians and their
//! velocity-product accelerations J̇_v q̇.

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Point3, Vector3};

use crate::chain::{Chain, FingerFrames, FingerState};
use crate::model::{check_finite, check_len};
use crate::{HandError, HandModel, HandWorkspace};

impl HandModel {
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
    /// The controller's kinematics of one tick in one pass over the fingers: for each
    /// finger i the forward kinematics (F_i, the tip centre p_t,i of (6)), the
    /// contact point p_c,i = p_f,i + R_f,i p_fc,i, its rows of the contact Jacobian
    /// J_h (3n × m, block diagonal; see [`Self::contact_jacobian`]) and its joints'
    /// gravity torques g(q) for `g_P` (see [`Self::gravity_torques`]). The same
    /// numbers, bit for bit, as `forward_kinematics`, `contact_jacobian` and
    /// `gravity_torques` in turn, without the rotated inertias of the dynamics and
    /// without a workspace. Allocates nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn contact_kinematics(
        &self,
        q: &[f64],
        p_fc_F: &[Vector3<f64>],
        g_P: &Vector3<f64>,
        p_t: &mut [Vector3<f64>],
        p_c: &mut [Vector3<f64>],
        J_h: &mut DMatrix<f64>,
        g: &mut DVector<f64>,
    ) -> Result<(), HandError> {
        let n = self.n_fingers();
        check_len("q", q.len(), self.n_joints())?;
        check_finite("q", q)?;
        check_len("p_fc_F", p_fc_F.len(), n)?;
        for p in p_fc_F {
            check_finite("p_fc_F", p.as_slice())?;
        }
        check_len("p_t", p_t.len(), n)?;
        check_len("p_c", p_c.len(), n)?;
        check_len("J_h rows", J_h.nrows(), 3 * n)?;
        check_len("J_h columns", J_h.ncols(), 3 * n)?;
        check_len("g", g.len(), 3 * n)?;
        J_h.as_mut_slice().fill(0.0);
        let mut st = FingerState::default();
        let mut fr = FingerFrames {
            X_PF: Isometry3::identity(),
            p_t_P: Vector3::zeros(),
        };
        for (i, ch) in self.chains.iter().enumerate() {
            ch.fk_with::<false>(&q[3 * i..3 * i + 3], &mut st, &mut fr);
            p_t[i] = fr.p_t_P;
            let p = (fr.X_PF * Point3::from(p_fc_F[i])).coords;
            p_c[i] = p;
            let (Jv, _) = Chain::point_jac(&st, &p);
            J_h.fixed_view_mut::<3, 3>(3 * i, 3 * i).copy_from(&Jv);
            g.fixed_rows_mut::<3>(3 * i)
                .copy_from(&ch.gravity(&st, g_P));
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
}
