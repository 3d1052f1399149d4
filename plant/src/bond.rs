//! Bonded (ideal) contacts: the paper's simulation method, `friction_enforced = false`.
//!
//! The paper's simulations "are not stopped if slip occurs": a fingertip that touches
//! the object stays on it, rolling without slipping or separating, and the required
//! friction β_i = ‖(f_x, f_y)‖ / f_n is read off the contact force that keeps it there.
//! Here that force is a constraint force, not a spring: per bonded contact i, the
//! material point of the distal link at the contact point p_i and the object's material
//! point at p_i must have the same acceleration,
//!
//! ```text
//!   J_v,i q̈_i + J̇_v,i q̇_i  =  a_o + ω̇_o × r_i + ω_o × (ω_o × r_i)  + a*_i,
//!   a*_i = −2λ v_rel,i − λ² e_i                     (Baumgarte stabilisation)
//! ```
//!
//! with r_i = p_i − p_o, v_rel,i the relative velocity of the two material points and
//! e_i the integrated relative velocity since the contact was made (its normal part is
//! the gap change exactly for a hemispherical tip on a face, its tangential part the
//! slip). Hand (2), q̈_i = q̈_free,i − (M_h,i + aI)⁻¹ J_v,iᵀ f_i, and object (3),
//! a_o = a_free + Σ f_j / m_o, ω̇_o = ω̇_free + I_P⁻¹ Σ r_j × f_j, give one symmetric
//! positive-definite system (A + W) f = a_free,f − a_free,o − a* for the forces f_i the
//! fingers apply on the object (P frame):
//!
//! ```text
//!   A = blockdiag(J_v,i (M_h,i + aI)⁻¹ J_v,iᵀ),   W_ij = I₃/m_o − [r_i]× I_P⁻¹ [r_j]×.
//! ```
//!
//! This is the rigid rolling-contact model of the paper's ode45 simulations: the
//! hand-object system keeps m + 6 − 3n degrees of freedom and no contact modes, so the
//! closed loop sees the rigid task-space inertia its gains were chosen for.

use nalgebra::{Matrix3, Vector3};

use crate::PlantError;

/// Baumgarte rate λ [1/s] of the bond drift correction (critically damped, time
/// constant 5 ms: well above the controller's bandwidth, well below the RK4 substep).
pub const BAUMGARTE_RATE_PER_S: f64 = 200.0;

/// One bonded contact's rows, filled by the plant's right-hand side.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Bond {
    /// The contact is bonded in this evaluation.
    pub on: bool,
    /// Contact point in P [m].
    pub p: Vector3<f64>,
    /// p − p_o [m].
    pub r: Vector3<f64>,
    /// Translational Jacobian of the distal link at p (3 × 3, finger i's joints).
    pub Jv: Matrix3<f64>,
    /// (M_h,i + aI)⁻¹ J_vᵀ (joint accelerations per unit contact force).
    pub MinvJt: Matrix3<f64>,
    /// J_v (M_h,i + aI)⁻¹ J_vᵀ [1/kg].
    pub A: Matrix3<f64>,
    /// J̇_v q̇ at the material point [m/s²].
    pub bias: Vector3<f64>,
    /// Finger material-point acceleration without contact forces [m/s²].
    pub a_free: Vector3<f64>,
    /// Relative velocity finger − object at p [m/s] and integrated drift e [m].
    pub v_rel: Vector3<f64>,
    pub e: Vector3<f64>,
    /// Constraint force the finger applies on the object, in P [N] (the solution).
    pub f: Vector3<f64>,
    /// Scratch of [`solve`]: I_P⁻¹ [r]×.
    pub Ir: Matrix3<f64>,
    /// [`solve`] released this bond: the system was not positive definite with it
    /// (a finger at a kinematic singularity along a direction the object cannot take
    /// up either), so it carries no force and the contact is reported lost.
    pub released: bool,
}

/// Object terms of the bond system: `None` for a fixed object.
pub(crate) struct ObjectFree {
    pub inv_mass: f64,
    pub I_P_inv: Matrix3<f64>,
    /// Accelerations of the object without contact forces [m/s², rad/s²] and ω [rad/s].
    pub a: Vector3<f64>,
    pub wd: Vector3<f64>,
    pub w: Vector3<f64>,
}

/// The cross-product matrix [v]×: [v]× a = v × a.
pub(crate) fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Assembles and solves the bond system; writes each active bond's `f`. `k` and `rhs`
/// are scratch of at least (3n)² and 3n.
///
/// A degenerate bond (the Cholesky pivot of one of its rows is not positive, relative
/// to the system's scale: a finger at a kinematic singularity whose constraint the
/// object cannot take up either) is released — `on = false`, `released = true`, no
/// force — and the system is solved again without it: the physics of a contact that
/// can no longer be held, never a dead plant. Errors only if the result is not finite.
pub(crate) fn solve(
    bonds: &mut [Bond],
    object: Option<&ObjectFree>,
    k: &mut [f64],
    rhs: &mut [f64],
) -> Result<(), PlantError> {
    for b in bonds.iter_mut() {
        b.released = false;
    }
    for _ in 0..=bonds.len() {
        assemble(bonds, object, k, rhs);
        let dim = 3 * bonds.len();
        match cholesky_solve(&mut k[..dim * dim], &mut rhs[..dim], dim)? {
            None => {
                for (i, b) in bonds.iter_mut().enumerate() {
                    b.f = if b.on {
                        Vector3::new(rhs[3 * i], rhs[3 * i + 1], rhs[3 * i + 2])
                    } else {
                        Vector3::zeros()
                    };
                }
                return Ok(());
            }
            Some(row) => {
                let b = &mut bonds[row / 3];
                if !b.on {
                    // an identity block cannot fail: not a bond to release
                    break;
                }
                b.on = false;
                b.released = true;
                b.f = Vector3::zeros();
            }
        }
    }
    Err(PlantError::Diverged(
        "bonded contacts: constraint system not positive definite",
    ))
}

/// Writes the lower triangle (with the diagonal blocks) of the row-major system
/// matrix `k` (3n × 3n) and its right-hand side: all [`cholesky_solve`] reads.
fn assemble(bonds: &mut [Bond], object: Option<&ObjectFree>, k: &mut [f64], rhs: &mut [f64]) {
    let lam = BAUMGARTE_RATE_PER_S;
    let n = bonds.len();
    let dim = 3 * n;
    let k = &mut k[..dim * dim];
    let rhs = &mut rhs[..dim];
    k.fill(0.0);
    if let Some(o) = object {
        for b in bonds.iter_mut().filter(|b| b.on) {
            b.Ir = o.I_P_inv * skew(&b.r);
        }
    }
    // Inactive bonds keep an identity block and a zero right-hand side (f = 0).
    for (i, bi) in bonds.iter().enumerate() {
        if !bi.on {
            for a in 0..3 {
                k[(3 * i + a) * dim + 3 * i + a] = 1.0;
                rhs[3 * i + a] = 0.0;
            }
            continue;
        }
        let a_o = match object {
            Some(o) => o.a + o.wd.cross(&bi.r) + o.w.cross(&o.w.cross(&bi.r)),
            None => Vector3::zeros(),
        };
        let target = -bi.v_rel * (2.0 * lam) - bi.e * (lam * lam);
        let r = bi.a_free - a_o - target;
        rhs[3 * i..3 * i + 3].copy_from_slice(r.as_slice());
        let skew_i = skew(&bi.r);
        for (j, bj) in bonds.iter().enumerate().take(i + 1) {
            if !bj.on {
                continue;
            }
            // W_ij = I₃/m_o − [r_i]× I_P⁻¹ [r_j]×, plus A_i on the diagonal
            let mut blk = match object {
                Some(o) => Matrix3::identity() * o.inv_mass - skew_i * bj.Ir,
                None => Matrix3::zeros(),
            };
            if i == j {
                blk += bi.A;
            }
            for a in 0..3 {
                let row = &mut k[(3 * i + a) * dim + 3 * j..(3 * i + a) * dim + 3 * j + 3];
                for b in 0..3 {
                    row[b] = blk[(a, b)];
                }
            }
        }
    }
}

/// Relative pivot threshold of [`cholesky_solve`]: a pivot below this fraction of its
/// diagonal entry means the row is (numerically) a combination of the earlier ones.
const PIVOT_RTOL: f64 = 1e-10;

/// In-place Cholesky solve of the dense SPD system `a x = b` (row-major n × n; `b`
/// receives x). `Ok(Some(j))`: the pivot of row j is not positive (relative to its
/// diagonal entry, [`PIVOT_RTOL`]); `a` and `b` are then garbage. No allocation. On
/// success `a` holds L below the diagonal and 1/L_jj on it.
fn cholesky_solve(a: &mut [f64], b: &mut [f64], n: usize) -> Result<Option<usize>, PlantError> {
    // the hands' sizes with a constant dimension (loops unrolled, bounds checks gone)
    match n {
        9 => cholesky_solve_impl(a, b, 9),
        12 => cholesky_solve_impl(a, b, 12),
        _ => cholesky_solve_impl(a, b, n),
    }
}

#[inline(always)]
fn cholesky_solve_impl(
    a: &mut [f64],
    b: &mut [f64],
    n: usize,
) -> Result<Option<usize>, PlantError> {
    let a = &mut a[..n * n];
    let b = &mut b[..n];
    // only the lower triangle of `a` is read (and overwritten by the factor L)
    for j in 0..n {
        let (row_j, below) = a[j * n..].split_at_mut(n);
        let diag = row_j[j];
        let lj = &row_j[..j];
        let d = lj.iter().fold(diag, |d, v| d - v * v);
        if !d.is_finite() {
            return Err(PlantError::Diverged("bonded contacts: non-finite system"));
        }
        if d.is_nan() || d <= PIVOT_RTOL * diag.abs() || d <= 0.0 {
            return Ok(Some(j));
        }
        // the diagonal keeps 1/L_jj: the eliminations and both substitutions
        // multiply (a division each would be the longest latency on this path)
        let inv = 1.0 / d.sqrt();
        row_j[j] = inv;
        let lj = &row_j[..j];
        for row_i in below.chunks_exact_mut(n) {
            let s = row_i[..j]
                .iter()
                .zip(lj)
                .fold(row_i[j], |s, (x, y)| s - x * y);
            row_i[j] = s * inv;
        }
    }
    // L y = b, then Lᵀ x = y
    for i in 0..n {
        let row = &a[i * n..i * n + i + 1];
        let s = row[..i]
            .iter()
            .zip(&b[..i])
            .fold(b[i], |s, (l, y)| s - l * y);
        b[i] = s * row[i];
    }
    // Lᵀ x = y as column sweeps: once x_i is known, take it out of rows k < i along
    // row i of L (contiguous)
    for i in (0..n).rev() {
        let row = &a[i * n..i * n + i + 1];
        let xi = b[i] * row[i];
        b[i] = xi;
        for (bk, l) in b[..i].iter_mut().zip(&row[..i]) {
            *bk -= l * xi;
        }
    }
    if b.iter().all(|v| v.is_finite()) {
        Ok(None)
    } else {
        Err(PlantError::Diverged("bonded contacts: non-finite force"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_a_known_system() {
        // A = L Lᵀ with L = [[2,0,0],[1,3,0],[0.5,-1,1]], x = (1, -2, 0.5)
        let l = [[2.0, 0.0, 0.0], [1.0, 3.0, 0.0], [0.5, -1.0, 1.0]];
        let mut a = vec![0.0; 9];
        for i in 0..3 {
            for j in 0..3 {
                a[i * 3 + j] = (0..3).map(|k| l[i][k] * l[j][k]).sum();
            }
        }
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| a[i * 3 + j] * x[j]).sum())
            .collect();
        assert_eq!(cholesky_solve(&mut a, &mut b, 3), Ok(None));
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-12, "{b:?}");
        }
        // a degenerate bond is released (no force, reported), the others are solved
        let good = Bond {
            on: true,
            A: Matrix3::identity() * 2.0,
            a_free: Vector3::new(2.0, 0.0, -4.0),
            ..Bond::default()
        };
        let mut degenerate = good;
        degenerate.A = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0)); // singular along z
        let mut bonds = [good, degenerate];
        let (mut k, mut rhs) = (vec![0.0; 36], vec![0.0; 6]);
        solve(&mut bonds, None, &mut k, &mut rhs).expect("released, not an error");
        assert!(bonds[0].on && !bonds[0].released);
        assert!((bonds[0].f - Vector3::new(1.0, 0.0, -2.0)).norm() < 1e-12);
        assert!(!bonds[1].on && bonds[1].released && bonds[1].f == Vector3::zeros());
        let mut singular = vec![1.0, 1.0, 1.0, 1.0];
        let mut rhs = vec![1.0, 1.0];
        assert_eq!(cholesky_solve(&mut singular, &mut rhs, 2), Ok(Some(1)));
    }
}
