//! Fingertip-object contact: Hunt–Crossley normal force, stick-anchor tangential
//! spring, Coulomb cap (the friction cone (1) of the paper), and the per-contact report.
//!
//! Model (per contact i; the choices are in `plant/README.md`): fingertip sphere centre c, radius
//! r, object outward normal n at the closest feature, gap g, penetration δ = max(0, −g),
//! contact point p = c − (r − δ/2) n. Relative velocity v_rel = v_finger(p) −
//! (v_o + ω_o × (p − p_o)), δ̇ = −n·v_rel, v_t = (I − nnᵀ) v_rel.
//!
//! - normal: f_n = max(0, k_n δ^e (1 + 1.5 c_r δ̇)) (Hunt–Crossley);
//! - tangential: anchor s (elastic tangential displacement, stored in the object frame
//!   O and projected on the current tangent plane), ṡ = v_t; trial force on the object
//!   f_t* = k_t s + d_t v_t;
//! - Coulomb cap: if ‖f_t*‖ > μ f_n the contact slips, f_t = μ f_n f_t*/‖f_t*‖, and the
//!   anchor is return-mapped so that k_t s + d_t v_t = f_t. Below μ the tangential
//!   motion is only elastic: no creep.
//!
//! With `friction_enforced = false` touching contacts are bonded instead (`crate::bond`,
//! the paper's simulations, "not stopped if slip occurs"); β = ‖f_t‖/f_n is reported
//! against μ either way.

use nalgebra::{Matrix3, Vector3};

/// Constant contact parameters (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactParams {
    /// True friction coefficient μ of (1).
    pub mu: f64,
    /// Coulomb cap on (true), or the paper's method (false): touching contacts are
    /// bonded (`crate::bond`) and this model is not used for them.
    pub friction_enforced: bool,
    /// Normal stiffness k_n [N/m^e].
    pub k_n: f64,
    /// Hunt–Crossley exponent e (1 or 1.5).
    pub exponent: f64,
    /// Hunt–Crossley damping c_r [s/m].
    pub c_r: f64,
    /// Tangential stiffness k_t [N/m].
    pub k_t: f64,
    /// Tangential damping d_t [N s/m].
    pub d_t: f64,
}

impl ContactParams {
    pub(crate) fn validate(&self) -> Result<(), crate::PlantError> {
        let chk = |v: f64, f: &str, pos: bool| {
            if !v.is_finite() || v < 0.0 || (pos && v == 0.0) {
                Err(crate::PlantError::Config(format!(
                    "contact.{f}: must be finite and {}",
                    if pos { "> 0" } else { ">= 0" }
                )))
            } else {
                Ok(())
            }
        };
        chk(self.mu, "mu", true)?;
        chk(self.k_n, "k_n_N_per_m", true)?;
        chk(self.exponent, "exponent", true)?;
        chk(self.c_r, "c_r_s_per_m", false)?;
        chk(self.k_t, "k_t_N_per_m", true)?;
        chk(self.d_t, "d_t_Ns_per_m", false)?;
        if !(1.0..=2.0).contains(&self.exponent) {
            return Err(crate::PlantError::Config(
                "contact.exponent: must lie in [1, 2] (1 or 1.5 usual)".into(),
            ));
        }
        Ok(())
    }

    /// Hunt–Crossley normal force for penetration δ ≥ 0 and rate δ̇.
    #[inline]
    pub fn normal_force(&self, delta: f64, delta_dot: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        let el = if self.exponent == 1.0 {
            self.k_n * delta
        } else {
            self.k_n * delta.powf(self.exponent)
        };
        (el * (1.0 + 1.5 * self.c_r * delta_dot)).max(0.0)
    }

    /// Derivatives (∂f_n/∂δ [N/m], ∂f_n/∂δ̇ [N s/m]) of [`Self::normal_force`] at (δ,
    /// δ̇); zero where the force is zero (no contact, or the damping term pulling).
    #[inline]
    pub fn normal_force_derivatives(&self, delta: f64, delta_dot: f64) -> (f64, f64) {
        if delta <= 0.0 {
            return (0.0, 0.0);
        }
        let (el, del) = if self.exponent == 1.0 {
            (self.k_n * delta, self.k_n)
        } else {
            let p = delta.powf(self.exponent - 1.0);
            (self.k_n * p * delta, self.exponent * self.k_n * p)
        };
        let damp = 1.0 + 1.5 * self.c_r * delta_dot;
        if el * damp <= 0.0 {
            return (0.0, 0.0);
        }
        (del * damp, 1.5 * self.c_r * el)
    }

    /// Penetration that gives the static normal force `f_n` [N].
    pub fn penetration_for(&self, f_n: f64) -> f64 {
        (f_n / self.k_n).powf(1.0 / self.exponent)
    }
}

/// Stick/slip mode of one contact, frozen over an integration substep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// No contact (gap ≥ 0): no force, anchor reset.
    #[default]
    Open,
    /// Sticking: f_t = f_t*, uncapped.
    Stick,
    /// Slipping: f_t capped at μ f_n, anchor return-mapped at the substep end.
    Slip,
}

/// What the plant reports about one contact at the end of a step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactReport {
    /// Penetration > 0 (the fingertip touches the object).
    pub active: bool,
    /// Force the finger applies on the object in the contact frame C: (f_x, f_y, f_n),
    /// f_n ≥ 0 pushing into the object [N].
    pub f_C_N: Vector3<f64>,
    /// The same force in P [N].
    pub f_P_N: Vector3<f64>,
    /// Required friction β = ‖(f_x, f_y)‖ / f_n (0 without contact; ∞ if f_n = 0 < ‖f_t‖).
    pub beta: f64,
    /// The contact slipped in the last substep (Coulomb cap active).
    pub slipping: bool,
    /// Tangential relative speed [m/s] while slipping (0 while sticking).
    pub slip_speed_m_per_s: f64,
    /// Penetration δ [m] (0 without contact).
    pub penetration_m: f64,
    /// Signed gap [m] (negative = penetration).
    pub gap_m: f64,
    /// The contact point lies on the fingertip's hemisphere (the tactile sensor's area).
    pub on_hemisphere: bool,
    /// The closest object feature is the interior of a face (not an edge or corner);
    /// always true for a sphere object.
    pub on_face: bool,
    /// Contact point in P [m].
    pub p_c_P_m: Vector3<f64>,
    /// Contact point in the fingertip base frame F_i [m] (what the tactile sensor sees).
    pub p_fc_F_m: Vector3<f64>,
    /// Contact point in the object frame O [m].
    pub p_co_O_m: Vector3<f64>,
    /// Contact frame C_i → P: columns (t₁, t₂, n_c), n_c pointing from the fingertip
    /// centre through the contact point into the object.
    pub R_PC: Matrix3<f64>,
}

impl Default for ContactReport {
    fn default() -> Self {
        Self {
            active: false,
            f_C_N: Vector3::zeros(),
            f_P_N: Vector3::zeros(),
            beta: 0.0,
            slipping: false,
            slip_speed_m_per_s: 0.0,
            penetration_m: 0.0,
            gap_m: f64::INFINITY,
            on_hemisphere: false,
            on_face: false,
            p_c_P_m: Vector3::zeros(),
            p_fc_F_m: Vector3::zeros(),
            p_co_O_m: Vector3::zeros(),
            R_PC: Matrix3::identity(),
        }
    }
}

/// Required friction β = ‖f_t‖ / f_n.
#[inline]
pub fn required_friction(f_t: f64, f_n: f64) -> f64 {
    if f_n > 0.0 {
        f_t / f_n
    } else if f_t > 0.0 {
        f64::INFINITY
    } else {
        0.0
    }
}

/// Contact frame with z = `n_c` (unit, into the object); t₁ is the object axis least
/// aligned with n_c, projected on the tangent plane; t₂ = n_c × t₁. Deterministic and
/// fixed to the object on a box face.
pub(crate) fn contact_frame(n_c: &Vector3<f64>, R_PO: &Matrix3<f64>) -> Matrix3<f64> {
    let mut best = 0;
    let mut al = f64::INFINITY;
    for j in 0..3 {
        let a = R_PO.column(j).dot(n_c).abs();
        if a < al - 1e-12 {
            al = a;
            best = j;
        }
    }
    let e = R_PO.column(best).into_owned();
    let t1 = (e - n_c * n_c.dot(&e)).normalize();
    let t2 = n_c.cross(&t1);
    Matrix3::from_columns(&[t1, t2, *n_c])
}
