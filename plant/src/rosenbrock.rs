//! Linearly implicit integration of the compliant contacts: the two-stage Rosenbrock-W
//! method ROS2 (Verwer, Spee, Blom and Hundsdorfer, SIAM J. Sci. Comput. 1999),
//!
//! ```text
//!   (I − γ h A) k₁ = f(t, x)
//!   (I − γ h A) k₂ = f(t + h, x + h k₁) − 2 k₁
//!   x⁺ = x + (3/2) h k₁ + (1/2) h k₂,          γ = 1 + 1/√2,
//! ```
//!
//! second order for any matrix A (a W-method: A need not be the exact Jacobian of the
//! right-hand side f of (2)–(3)), and L-stable where A is exact. Here A holds only
//! the stiff part of the Jacobian: the contact springs and dampers of
//! [`crate::contact`] between each fingertip and the object, linearised at the
//! substep's start. With k_n = 10⁶ N/m the hand-object contact modes ring at about
//! 1.3 kHz; explicit RK4 must resolve them (about 24 substeps per 3 ms period), while
//! this method damps them and takes substeps sized for the motion itself.
//!
//! ## The stiff part A, and the solve in contact space
//!
//! Per touching contact i, with relative velocity v_rel,i = 𝒥_i v of the generalised
//! velocity v = (q̇, v_o, ω_o), 𝒥_i = \[J_v,i, −I, \[r_i\]×\] (r_i = p_i − p_o), the force
//! the finger applies on the object is F_i = −n f_n(δ, δ̇) + k_t P_t s_i + d_t P_t v_rel,i
//! (sticking; slipping: the normal part only), and the generalised force on hand and
//! object is −𝒥_iᵀ F_i. A keeps, of the Jacobian:
//!
//! - ∂ẏ/∂v exactly (q̇ = q̇, ṗ_o = v_o, the quaternion rate ½ (0, ω) ⊗ q);
//! - ∂v̇/∂y = −M⁻¹ 𝒥ᵀ K_n 𝒥 Y, K_n,i = (∂f_n/∂δ) n nᵀ (Y: pose increment to the
//!   displacement of position and rotation);
//! - ∂v̇/∂v = −M⁻¹ 𝒥ᵀ D 𝒥, D_i = (∂f_n/∂δ̇) n nᵀ + d_t P_t (sticking);
//! - ∂v̇/∂s = −M⁻¹ 𝒥ᵀ k_t P_t R and ∂ṡ/∂v = Rᵀ P_t 𝒥 (sticking; anchors stored in O);
//!
//! and drops the rest (gravity, Coriolis, the change of n, 𝒥 and M with the pose), which
//! are not stiff. Eliminating the position and anchor rows of (I − γhA) z = r leaves
//!
//! ```text
//!   (I + M⁻¹ 𝒥ᵀ B 𝒥) z_v = w,   B = γh D + (γh)² (K_n + k_t P_t),
//!   w = r_v − γh M⁻¹ 𝒥ᵀ (K_n 𝒥_pos Y r_y + k_t P_t R r_s),
//! ```
//!
//! solved in contact space: (I + B W) λ = B 𝒥 w with the Delassus matrix W = 𝒥 M⁻¹ 𝒥ᵀ
//! (3 per touching contact: W_ij = δ_ij J_v,i M_h,i⁻¹ J_v,iᵀ + I₃/m_o − \[r_i\]× I_P⁻¹
//! \[r_j\]×, the matrix of [`crate::bond`]), then z_v = w − M⁻¹ 𝒥ᵀ λ, z_y = r_y + γh E z_v
//! and z_s = r_s + γh Rᵀ P_t 𝒥 z_v. B and W are symmetric positive semi-definite, so
//! I + B W has eigenvalues ≥ 1 and is never singular; it is factored once per substep
//! (LU with partial pivoting, at most 12 × 12) and used by both stages.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use crate::PlantError;
use crate::bond::skew;
use crate::contact::ContactParams;
use crate::contact_lin::ContactLin;
use crate::hand::{self, HandKind, HandScratch};
use crate::object::ObjectParams;

/// γ of ROS2: 1 + 1/√2 (L-stability).
pub const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
/// γ of the trapezoidal variant ([`crate::trapezoidal`]): 1/2, the stability function
/// of the trapezoidal rule (A-stable, |R(iy)| = 1: no numerical damping).
pub const GAMMA_TRAPEZOIDAL: f64 = 0.5;

/// Buffers of the ROS2 solve (sized for n contacts), kept in the plant workspace.
#[derive(Debug, Clone, Default)]
pub(crate) struct Ros2Scratch {
    /// Contacts linearised in this substep (indices into the contact list), and per
    /// contact its stick flag and ∂f_n/∂δ [N/m] there.
    active: Vec<usize>,
    stick: Vec<bool>,
    k_n: Vec<f64>,
    /// (M_h,i + aI)⁻¹ J_v,iᵀ per contact.
    minv_jt: Vec<Matrix3<f64>>,
    /// B_i per contact.
    b: Vec<Matrix3<f64>>,
    /// LU factors of I + B W (row-major, 3·active) and the row permutation.
    lu: Vec<f64>,
    perm: Vec<usize>,
    /// Contact-space vectors (3·active).
    y: Vec<f64>,
    /// Object terms at the substep start: I_P⁻¹, 1/m_o (0 for a fixed object), R_PO,
    /// the unit quaternion and the raw stage quaternion.
    I_P_inv: Matrix3<f64>,
    inv_mass: f64,
    R: Matrix3<f64>,
    q_unit: Quaternion<f64>,
    q_raw: Quaternion<f64>,
    /// γh of the factorisation and k_t of the contacts.
    gh: f64,
    k_t: f64,
}

/// Everything [`Ros2Scratch::factor`] needs of the model, borrowed.
pub(crate) struct Setup<'a> {
    /// The hand and its scratch after the substep start's right-hand side (its `lin`,
    /// and the finger mass factors of its dynamics).
    pub hand: &'a HandKind,
    pub hs: &'a HandScratch,
    pub armature: f64,
    pub object: &'a ObjectParams,
    pub contact: &'a ContactParams,
    /// Offset of the object block in the state vector (2m).
    pub b: usize,
}

impl Ros2Scratch {
    pub fn new(n: usize) -> Self {
        Self {
            active: Vec::with_capacity(n),
            stick: vec![false; n],
            k_n: vec![0.0; n],
            minv_jt: vec![Matrix3::zeros(); n],
            b: vec![Matrix3::zeros(); n],
            lu: vec![0.0; 9 * n * n],
            perm: vec![0; 3 * n],
            y: vec![0.0; 3 * n],
            ..Self::default()
        }
    }

    /// Linearises the contacts and factors I + B W (B with `gamma` · h) at the start
    /// `x` of a substep of `h` seconds (after the right-hand side there wrote
    /// `setup.hs.lin`).
    pub fn factor(
        &mut self,
        setup: &Setup<'_>,
        x: &[f64],
        h: f64,
        gamma: f64,
    ) -> Result<(), PlantError> {
        let b0 = setup.b;
        let gh = gamma * h;
        let cp = setup.contact;
        self.gh = gh;
        self.k_t = cp.k_t;
        self.q_raw = Quaternion::new(x[b0 + 3], x[b0 + 4], x[b0 + 5], x[b0 + 6]);
        let uq = UnitQuaternion::new_normalize(self.q_raw);
        self.q_unit = *uq.quaternion();
        self.R = *uq.to_rotation_matrix().matrix();
        let obj = setup.object;
        if obj.fixed {
            self.inv_mass = 0.0;
            self.I_P_inv = Matrix3::zeros();
        } else {
            self.inv_mass = 1.0 / obj.mass_kg;
            self.I_P_inv = obj.inertia_inv_P(&self.R);
        }
        self.active.clear();
        let lin = &setup.hs.lin;
        for (i, l) in lin.iter().enumerate() {
            // a touching contact at its penetration; an open one that closes within the
            // substep at its predicted penetration, so that its spring acts implicitly
            // from the stage in which it touches
            let delta = if l.touching {
                l.delta
            } else {
                l.delta - h * l.v_n
            };
            if !l.on || delta <= 0.0 {
                continue;
            }
            let stick = l.stick || !l.touching;
            let (k_n, c_n) = cp.normal_force_derivatives(delta, -l.v_n);
            self.active.push(i);
            self.stick[i] = stick;
            self.k_n[i] = k_n;
            self.minv_jt[i] =
                hand::finger_mass_solve(setup.hand, setup.hs, i, setup.armature, &l.Jv.transpose())
                    .ok_or(PlantError::Diverged("ros2: finger mass matrix singular"))?;
            let nn = l.n * l.n.transpose();
            let mut d = nn * c_n;
            let mut k = nn * k_n;
            if stick {
                let pt = Matrix3::identity() - nn;
                d += pt * cp.d_t;
                k += pt * cp.k_t;
            }
            self.b[i] = d * gh + k * (gh * gh);
        }
        let na = self.active.len();
        let dim = 3 * na;
        let a = &mut self.lu[..dim * dim];
        // I + B W, block (a, c) = δ_ac I + B_a W_ac
        for (ia, &i) in self.active.iter().enumerate() {
            let li = &lin[i];
            let si = skew(&li.r);
            for (ic, &j) in self.active.iter().enumerate() {
                let lj = &lin[j];
                let mut w = Matrix3::identity() * self.inv_mass - si * self.I_P_inv * skew(&lj.r);
                if i == j {
                    w += li.Jv * self.minv_jt[i];
                }
                let mut blk = self.b[i] * w;
                if ia == ic {
                    blk += Matrix3::identity();
                }
                for r in 0..3 {
                    for c in 0..3 {
                        a[(3 * ia + r) * dim + 3 * ic + c] = blk[(r, c)];
                    }
                }
            }
        }
        lu_factor(a, &mut self.perm[..dim], dim)
    }

    /// Generalised velocity of contact i's relative motion: 𝒥_i v for v given as the
    /// joint rates of finger i and the object's (v_o, ω_o).
    #[inline]
    fn rel(
        &self,
        l: &ContactLin,
        qd_i: &Vector3<f64>,
        v_o: &Vector3<f64>,
        w_o: &Vector3<f64>,
    ) -> Vector3<f64> {
        l.Jv * qd_i - (v_o + w_o.cross(&l.r))
    }

    /// Solves (I − γhA) z = r for the A of the last [`Self::factor`]. `m` joints, the
    /// object block at 2m, anchors after it.
    pub fn solve(&mut self, lin: &[ContactLin], m: usize, r: &[f64], z: &mut [f64]) {
        let b0 = 2 * m;
        let gh = self.gh;
        let v3 = |s: &[f64], o: usize| Vector3::new(s[o], s[o + 1], s[o + 2]);
        z.copy_from_slice(r);
        // w = r_v − γh M⁻¹ 𝒥ᵀ g,  g_i = K_n,i 𝒥_pos,i Y r_y + k_t P_t R r_s,i
        let r_p = v3(r, b0);
        let rq = Quaternion::new(r[b0 + 3], r[b0 + 4], r[b0 + 5], r[b0 + 6]);
        let r_th = (rq * self.q_unit.conjugate() * 2.0).imag();
        let mut f_o = Vector3::zeros();
        let mut t_o = Vector3::zeros();
        for &i in &self.active {
            let l = &lin[i];
            let d = self.rel(l, &v3(r, 3 * i), &r_p, &r_th);
            let mut g = l.n * (self.k_n[i] * l.n.dot(&d));
            if self.stick[i] {
                let s_P = self.R * v3(r, b0 + 13 + 3 * i);
                g += (s_P - l.n * l.n.dot(&s_P)) * self.k_t;
            }
            let dq = self.minv_jt[i] * g * gh;
            for k in 0..3 {
                z[m + 3 * i + k] -= dq[k];
            }
            f_o += g;
            t_o += l.r.cross(&g);
        }
        if !self.active.is_empty() {
            let dv = f_o * (gh * self.inv_mass);
            let dw = self.I_P_inv * t_o * gh;
            for k in 0..3 {
                z[b0 + 7 + k] += dv[k];
                z[b0 + 10 + k] += dw[k];
            }
        }
        // (I + B W) λ = B 𝒥 w;  z_v = w − M⁻¹ 𝒥ᵀ λ
        let na = self.active.len();
        if na > 0 {
            let dim = 3 * na;
            let w_v = v3(z, b0 + 7);
            let w_w = v3(z, b0 + 10);
            for (ia, &i) in self.active.iter().enumerate() {
                let l = &lin[i];
                let by = self.b[i] * self.rel(l, &v3(z, m + 3 * i), &w_v, &w_w);
                self.y[3 * ia..3 * ia + 3].copy_from_slice(by.as_slice());
            }
            lu_solve(
                &self.lu[..dim * dim],
                &self.perm[..dim],
                &mut self.y[..dim],
                dim,
            );
            let mut f_o = Vector3::zeros();
            let mut t_o = Vector3::zeros();
            for (ia, &i) in self.active.iter().enumerate() {
                let lam = v3(&self.y, 3 * ia);
                let dq = self.minv_jt[i] * lam;
                for k in 0..3 {
                    z[m + 3 * i + k] -= dq[k];
                }
                f_o += lam;
                t_o += lin[i].r.cross(&lam);
            }
            let dv = f_o * self.inv_mass;
            let dw = self.I_P_inv * t_o;
            for k in 0..3 {
                z[b0 + 7 + k] += dv[k];
                z[b0 + 10 + k] += dw[k];
            }
        }
        // z_y = r_y + γh E z_v
        for j in 0..m {
            z[j] = r[j] + gh * z[m + j];
        }
        let z_v = v3(z, b0 + 7);
        let z_w = v3(z, b0 + 10);
        for k in 0..3 {
            z[b0 + k] = r[b0 + k] + gh * z_v[k];
        }
        let dq = Quaternion::new(0.0, z_w.x, z_w.y, z_w.z) * self.q_raw * (0.5 * gh);
        z[b0 + 3] = r[b0 + 3] + dq.w;
        z[b0 + 4] = r[b0 + 4] + dq.i;
        z[b0 + 5] = r[b0 + 5] + dq.j;
        z[b0 + 6] = r[b0 + 6] + dq.k;
        // z_s = r_s + γh Rᵀ P_t 𝒥 z_v (every touching contact: ṡ = Rᵀ v_t)
        for &i in &self.active {
            let l = &lin[i];
            let v = self.rel(l, &v3(z, m + 3 * i), &z_v, &z_w);
            let vt = v - l.n * l.n.dot(&v);
            let ds = self.R.transpose() * vt * gh;
            let o = b0 + 13 + 3 * i;
            for k in 0..3 {
                z[o + k] = r[o + k] + ds[k];
            }
        }
    }
}

/// In-place LU factorisation with partial pivoting of the row-major n × n matrix `a`
/// (L below the diagonal with a unit diagonal, U on and above it); `perm[k]` is the
/// row swapped with row k at step k. Errors on a zero or non-finite pivot.
fn lu_factor(a: &mut [f64], perm: &mut [usize], n: usize) -> Result<(), PlantError> {
    for k in 0..n {
        let mut p = k;
        let mut best = a[k * n + k].abs();
        for r in k + 1..n {
            let v = a[r * n + k].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
        if !(best.is_finite() && best > 0.0) {
            return Err(PlantError::Diverged("ros2: contact system singular"));
        }
        perm[k] = p;
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
        }
        let inv = 1.0 / a[k * n + k];
        for r in k + 1..n {
            let f = a[r * n + k] * inv;
            a[r * n + k] = f;
            if f != 0.0 {
                for c in k + 1..n {
                    a[r * n + c] -= f * a[k * n + c];
                }
            }
        }
    }
    Ok(())
}

/// Solves with the factors of [`lu_factor`]; `b` receives the solution.
fn lu_solve(a: &[f64], perm: &[usize], b: &mut [f64], n: usize) {
    for k in 0..n {
        b.swap(k, perm[k]);
    }
    for r in 1..n {
        let mut s = b[r];
        for c in 0..r {
            s -= a[r * n + c] * b[c];
        }
        b[r] = s;
    }
    for r in (0..n).rev() {
        let mut s = b[r];
        for c in r + 1..n {
            s -= a[r * n + c] * b[c];
        }
        b[r] = s / a[r * n + r];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_a_system_that_needs_pivoting() {
        // a zero leading pivot: row exchanges needed
        let a0 = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, 2.0, -1.0];
        let mut b = [0.0; 3];
        for r in 0..3 {
            for c in 0..3 {
                b[r] += a0[r * 3 + c] * x[c];
            }
        }
        let mut a = a0;
        let mut p = [0; 3];
        lu_factor(&mut a, &mut p, 3).expect("regular");
        lu_solve(&a, &p, &mut b, 3);
        for k in 0..3 {
            assert!((b[k] - x[k]).abs() < 1e-14, "{} vs {}", b[k], x[k]);
        }
        let mut z = [0.0; 4];
        let mut pz = [0; 2];
        assert!(lu_factor(&mut z, &mut pz, 2).is_err());
    }
}
