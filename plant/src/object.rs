//! The rigid object of (3): shape, mass, inertia, and its Newton–Euler state.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::PlantError;

/// Object geometry, in the object body frame O (origin at the centre of mass, which is
/// the geometric centre: homogeneous bodies).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A rectangular box with full edge lengths `size_m` along the O axes.
    Box { size_m: Vector3<f64> },
    /// A sphere of radius `radius_m`.
    Sphere { radius_m: f64 },
}

/// Constant object parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectParams {
    pub shape: Shape,
    pub mass_kg: f64,
    /// Principal moments of inertia about the O axes at the centre of mass [kg m²].
    pub inertia_diag_kgm2: Vector3<f64>,
    /// A fixed (kinematic) object: it never moves. For tests (rolling on a fixed face).
    pub fixed: bool,
}

impl ObjectParams {
    /// Builds and validates the parameters. `inertia` `None` computes the inertia of a
    /// homogeneous solid from the shape and mass: box `m/12 (b² + c²)` etc., sphere
    /// `2/5 m R²`.
    ///
    /// Table I prints the box inertia as diag(0.0009, 0.0171, 0.0171)·10⁻³ kg m²; for a
    /// 2.0 × 0.33 × 0.33 m box of 0.05 kg, m/12 (b² + c²) = 0.0009075 and m/12 (a² + c²) =
    /// 0.0171 kg m² *without* the 10⁻³, so the factor is read as a typesetting slip and
    /// the computed (homogeneous solid) value is used.
    pub fn new(
        shape: Shape,
        mass_kg: f64,
        inertia: Option<Vector3<f64>>,
        fixed: bool,
    ) -> Result<Self, PlantError> {
        let bad = |f: &str, why: &str| Err(PlantError::Config(format!("{f}: {why}")));
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return bad("object.mass_kg", "must be finite and > 0");
        }
        let computed = match shape {
            Shape::Box { size_m } => {
                if !size_m.iter().all(|s| s.is_finite() && *s > 0.0) {
                    return bad("object.size_m", "all three edges must be finite and > 0");
                }
                let (a2, b2, c2) = (size_m.x.powi(2), size_m.y.powi(2), size_m.z.powi(2));
                Vector3::new(b2 + c2, a2 + c2, a2 + b2) * (mass_kg / 12.0)
            }
            Shape::Sphere { radius_m } => {
                if !(radius_m.is_finite() && radius_m > 0.0) {
                    return bad("object.radius_m", "must be finite and > 0");
                }
                Vector3::repeat(0.4 * mass_kg * radius_m * radius_m)
            }
        };
        let inertia_diag_kgm2 = match inertia {
            Some(i) => {
                if !i.iter().all(|v| v.is_finite() && *v > 0.0) {
                    return bad(
                        "object.inertia_kgm2",
                        "all three moments must be finite and > 0",
                    );
                }
                // triangle inequality of principal moments
                if i.x > i.y + i.z + 1e-15 || i.y > i.x + i.z + 1e-15 || i.z > i.x + i.y + 1e-15 {
                    return bad(
                        "object.inertia_kgm2",
                        "violates the triangle inequality (not a physical body)",
                    );
                }
                i
            }
            None => computed,
        };
        Ok(Self {
            shape,
            mass_kg,
            inertia_diag_kgm2,
            fixed,
        })
    }

    /// Inertia tensor about the centre of mass, in O.
    pub fn inertia_O(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&self.inertia_diag_kgm2)
    }

    /// Inverse inertia tensor in P for the orientation `R` = R_PO: I_P = R I_O Rᵀ with
    /// I_O diagonal and positive (validated), so its inverse is R I_O⁻¹ Rᵀ, no general
    /// inversion.
    pub fn inertia_inv_P(&self, R: &Matrix3<f64>) -> Matrix3<f64> {
        let inv_O = Matrix3::from_diagonal(&self.inertia_diag_kgm2.map(|v| 1.0 / v));
        R * inv_O * R.transpose()
    }
}

/// The object's state: pose and twist of O in P.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObjectState {
    /// Centre of mass p_o in P [m].
    pub p_P_m: Vector3<f64>,
    /// Orientation R_PO as a unit quaternion.
    pub q_PO: UnitQuaternion<f64>,
    /// Linear velocity of the centre of mass in P [m/s].
    pub v_P_m_per_s: Vector3<f64>,
    /// Angular velocity in P [rad/s].
    pub w_P_rad_per_s: Vector3<f64>,
}

impl ObjectState {
    /// At rest at the given pose.
    pub fn at_rest(p_P_m: Vector3<f64>, q_PO: UnitQuaternion<f64>) -> Self {
        Self {
            p_P_m,
            q_PO,
            v_P_m_per_s: Vector3::zeros(),
            w_P_rad_per_s: Vector3::zeros(),
        }
    }
}

/// Closest-feature geometry of a sphere (centre `c_P`, radius `r`) against the object.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Proximity {
    /// Signed gap [m] (negative: penetration).
    pub gap: f64,
    /// Outward unit normal of the object at the closest point, in P.
    pub n_P: Vector3<f64>,
    /// Whether the closest feature is the interior of a face (not an edge or a corner).
    pub on_face: bool,
}

/// Sphere-vs-object proximity. For a box the closest point of the box to the sphere
/// centre gives the normal (faces, rounded edges and corners all handled); a centre
/// inside the box uses the face of least depth. For a sphere object: the line of
/// centres.
pub(crate) fn proximity(
    shape: &Shape,
    p_o: &Vector3<f64>,
    R_PO: &Matrix3<f64>,
    c_P: &Vector3<f64>,
    r: f64,
) -> Proximity {
    let d_P = c_P - p_o;
    match *shape {
        Shape::Sphere { radius_m } => {
            let dist = d_P.norm();
            let n_P = if dist > 0.0 {
                d_P / dist
            } else {
                R_PO.column(2).into_owned()
            };
            Proximity {
                gap: dist - radius_m - r,
                n_P,
                on_face: true,
            }
        }
        Shape::Box { size_m } => {
            let h = size_m * 0.5;
            let c_O = R_PO.transpose() * d_P;
            let mut q = c_O;
            let mut clamped = 0;
            for k in 0..3 {
                if q[k] > h[k] {
                    q[k] = h[k];
                    clamped += 1;
                } else if q[k] < -h[k] {
                    q[k] = -h[k];
                    clamped += 1;
                }
            }
            if clamped > 0 {
                let d = c_O - q;
                let dist = d.norm();
                let n_O = d / dist;
                Proximity {
                    gap: dist - r,
                    n_P: R_PO * n_O,
                    on_face: clamped == 1,
                }
            } else {
                // centre inside the box: the face of least depth
                let mut best = 0;
                let mut depth = f64::INFINITY;
                for k in 0..3 {
                    let dk = h[k] - c_O[k].abs();
                    if dk < depth {
                        depth = dk;
                        best = k;
                    }
                }
                let mut n_O = Vector3::zeros();
                n_O[best] = if c_O[best] >= 0.0 { 1.0 } else { -1.0 };
                Proximity {
                    gap: -depth - r,
                    n_P: R_PO * n_O,
                    on_face: true,
                }
            }
        }
    }
}
