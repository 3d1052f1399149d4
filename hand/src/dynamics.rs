//! The hand's dynamics (2): M_h(q), C_h(q, q̇) q̇, g(q) and the potential and kinetic
//! energies, forward dynamics (block-wise per finger, with the optional per-finger cache
//! of the q-only terms and the joint armature) and inverse dynamics.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use crate::chain::Chain;
use crate::chol3::Chol3;
use crate::model::{FingerDynCache, check_finite, check_len};
use crate::{HandError, HandModel, HandWorkspace};

impl HandModel {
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
