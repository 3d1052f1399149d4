//! One finger's reduced kinematic chain: three actuated revolute joints with the links
//! locked to them merged into composite rigid bodies, its forward kinematics (into
//! [`FingerFrames`]), point and CoM Jacobians, and its blocks of M_h, g(q) and C_h q̇ of
//! (2).

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::FingerSelection;
use crate::params::FingerData;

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
pub(crate) struct FingerState {
    /// Origin of actuated joint k in P.
    pub(crate) o: [Vector3<f64>; 3],
    /// Unit axis of actuated joint k in P.
    pub(crate) z: [Vector3<f64>; 3],
    /// CoM of composite body k in P.
    pub(crate) com: [Vector3<f64>; 3],
    /// Rotational inertia of composite body k about its CoM, in P axes.
    pub(crate) Iw: [Matrix3<f64>; 3],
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

/// A composite rigid body (one actuated joint's link plus the links locked to it).
#[derive(Debug, Clone)]
pub(crate) struct Body {
    pub(crate) mass: f64,
    /// CoM in the body frame.
    pub(crate) com: Vector3<f64>,
    /// Rotational inertia about the CoM, body axes.
    pub(crate) inertia: Matrix3<f64>,
}

/// One finger's reduced chain: three actuated revolute joints.
#[derive(Debug, Clone)]
pub(crate) struct Chain {
    /// Previous body frame (P for k = 0) → frame of joint k before its rotation.
    pub(crate) X_prev: [Isometry3<f64>; 3],
    /// Axis of joint k in its own frame.
    pub(crate) axis: [Unit<Vector3<f64>>; 3],
    pub(crate) body: [Body; 3],
    /// Last body frame → F (the distal link frame).
    pub(crate) X_BF: Isometry3<f64>,
    pub(crate) p_ft_F: Vector3<f64>,
}

impl Chain {
    pub(crate) fn build(fd: &FingerData, sel: &FingerSelection, ls: f64, ms: f64) -> Self {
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
    pub(crate) fn fk(&self, q: &[f64], st: &mut FingerState, fr: &mut FingerFrames) {
        self.fk_with::<true>(q, st, fr);
    }

    /// [`Chain::fk`]; with `INERTIA = false` the rotated inertias `st.Iw` are not
    /// computed (left as they were): for the kinematics-only callers (J_h, g), which
    /// never read them. Every other quantity is computed by the same operations.
    #[inline]
    pub(crate) fn fk_with<const INERTIA: bool>(
        &self,
        q: &[f64],
        st: &mut FingerState,
        fr: &mut FingerFrames,
    ) {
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
            if INERTIA {
                st.Iw[k] = congruence_sym(&R, &self.body[k].inertia);
            }
        }
        fr.X_PF = T * self.X_BF;
        fr.p_t_P = (fr.X_PF * Point3::from(self.p_ft_F)).coords;
    }

    /// J_v, J_w of a point p (in P) on the distal body.
    pub(crate) fn point_jac(st: &FingerState, p: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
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
    pub(crate) fn com_jac(st: &FingerState) -> [[Vector3<f64>; 3]; 3] {
        let mut v = [[Vector3::zeros(); 3]; 3];
        for b in 0..3 {
            for j in 0..=b {
                v[b][j] = st.z[j].cross(&(st.com[b] - st.o[j]));
            }
        }
        v
    }

    /// The 3 × 3 block of M_h: Σ_b m_b J_v,bᵀ J_v,b + J_w,bᵀ I_b J_w,b.
    pub(crate) fn mass(&self, st: &FingerState) -> Matrix3<f64> {
        self.mass_with(st, &Self::com_jac(st))
    }

    /// [`Chain::mass`] with the CoM Jacobian columns given. Only the non-zero columns of
    /// J_v,b and J_w,b (j ≤ b) are visited, each entry summed in the order of the dense
    /// 3 × 3 products `(J_vᵀ J_v) m + (J_wᵀ I) J_w`, so the result is bit-identical to
    /// them.
    #[inline]
    pub(crate) fn mass_with(&self, st: &FingerState, v: &[[Vector3<f64>; 3]; 3]) -> Matrix3<f64> {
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
    pub(crate) fn gravity(&self, st: &FingerState, g_P: &Vector3<f64>) -> Vector3<f64> {
        self.gravity_with(&Self::com_jac(st), g_P)
    }

    #[inline]
    pub(crate) fn gravity_with(
        &self,
        v: &[[Vector3<f64>; 3]; 3],
        g_P: &Vector3<f64>,
    ) -> Vector3<f64> {
        let mut g = Vector3::zeros();
        for j in 0..3 {
            for b in j..3 {
                g[j] -= self.body[b].mass * v[b][j].dot(g_P);
            }
        }
        g
    }

    /// C_h q̇ = Σ_b J_v,bᵀ m_b (J̇_v,b q̇) + J_w,bᵀ (I_b J̇_w,b q̇ + ω_b × I_b ω_b).
    pub(crate) fn coriolis(&self, st: &FingerState, qd: &[f64]) -> Vector3<f64> {
        self.coriolis_rnea(st, qd)
    }

    /// C_h q̇ by the recursive Newton–Euler algorithm with q̈ = 0 and no gravity:
    /// forward pass for the body angular velocities ω_k, the velocity-product angular
    /// accelerations α_k and the linear accelerations of the joint origins and centres
    /// of mass; backward pass for the moments N_k about each joint origin, τ_k = z_k · N_k.
    /// The same sum as Σ_b J_v,bᵀ m_b (J̇_v,b q̇) + J_w,bᵀ (I_b J̇_w,b q̇ + ω_b × I_b ω_b),
    /// in about half the operations.
    #[inline]
    pub(crate) fn coriolis_rnea(&self, st: &FingerState, qd: &[f64]) -> Vector3<f64> {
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

    pub(crate) fn potential(&self, st: &FingerState, g_P: &Vector3<f64>) -> f64 {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ALLEGRO_PARAMS_JSON, FingerName, params};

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
