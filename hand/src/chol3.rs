//! A written-out Cholesky factor of a 3 × 3 symmetric positive-definite block (one
//! finger's M_h,i + aI of (2)).

use nalgebra::{Matrix3, Vector3};

/// Cholesky factor L (M = L Lᵀ) of a symmetric positive-definite 3 × 3 block, written
/// out: nalgebra's generic decomposition and solve were a tenth of the plant's time
/// for matrices this small. Keeps the reciprocals of the pivots, so a solve is
/// multiplications only.
#[derive(Debug, Clone, Copy)]
pub struct Chol3 {
    l10: f64,
    l20: f64,
    l21: f64,
    inv_d: [f64; 3],
}

impl Chol3 {
    /// The factor of `m` (its lower triangle is read), or `None` if a pivot is not
    /// positive and finite (not positive definite).
    #[inline]
    pub fn new(m: &Matrix3<f64>) -> Option<Self> {
        let ok = |d: f64| d > 0.0 && d.is_finite();
        let a00 = m[(0, 0)];
        if !ok(a00) {
            return None;
        }
        let d0 = a00.sqrt();
        let i0 = 1.0 / d0;
        let l10 = m[(1, 0)] * i0;
        let l20 = m[(2, 0)] * i0;
        let a11 = m[(1, 1)] - l10 * l10;
        if !ok(a11) {
            return None;
        }
        let d1 = a11.sqrt();
        let i1 = 1.0 / d1;
        let l21 = (m[(2, 1)] - l20 * l10) * i1;
        let a22 = m[(2, 2)] - l20 * l20 - l21 * l21;
        if !ok(a22) {
            return None;
        }
        let i2 = 1.0 / a22.sqrt();
        Some(Self {
            l10,
            l20,
            l21,
            inv_d: [i0, i1, i2],
        })
    }

    /// x = M⁻¹ b.
    #[inline]
    pub fn solve(&self, b: &Vector3<f64>) -> Vector3<f64> {
        let [i0, i1, i2] = self.inv_d;
        // L y = b
        let y0 = b.x * i0;
        let y1 = (b.y - self.l10 * y0) * i1;
        let y2 = (b.z - self.l20 * y0 - self.l21 * y1) * i2;
        // Lᵀ x = y
        let x2 = y2 * i2;
        let x1 = (y1 - self.l21 * x2) * i1;
        let x0 = (y0 - self.l10 * x1 - self.l20 * x2) * i0;
        Vector3::new(x0, x1, x2)
    }

    /// X = M⁻¹ B, column by column.
    #[inline]
    pub fn solve_mat(&self, b: &Matrix3<f64>) -> Matrix3<f64> {
        let c0 = self.solve(&b.column(0).into_owned());
        let c1 = self.solve(&b.column(1).into_owned());
        let c2 = self.solve(&b.column(2).into_owned());
        Matrix3::from_columns(&[c0, c1, c2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chol3_solves_and_refuses_indefinite_blocks() {
        // M = L Lᵀ with L = [[2,0,0],[1,3,0],[0.5,-1,1]]
        let l = Matrix3::new(2.0, 0.0, 0.0, 1.0, 3.0, 0.0, 0.5, -1.0, 1.0);
        let m = l * l.transpose();
        let c = Chol3::new(&m).expect("SPD");
        let x = Vector3::new(1.0, -2.0, 0.5);
        assert!((c.solve(&(m * x)) - x).norm() < 1e-13);
        let b = Matrix3::new(1.0, 2.0, 3.0, -1.0, 0.5, 0.0, 4.0, 0.0, -2.0);
        assert!((m * c.solve_mat(&b) - b).norm() < 1e-12);
        // against nalgebra's decomposition
        let n = m.cholesky().expect("SPD");
        assert!((n.solve(&b) - c.solve_mat(&b)).norm() < 1e-13);
        let indefinite = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        assert!(Chol3::new(&indefinite).is_none());
        assert!(Chol3::new(&(m * f64::NAN)).is_none());
        assert!(Chol3::new(&Matrix3::zeros()).is_none());
    }
}
