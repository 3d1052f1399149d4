//! Friction: effective (rolling) coefficient, the inscribed pyramid Λ(μ̃′) of (15)–(17),
//! and the exact second-order cone with margin (beyond the paper).

use nalgebra::{Matrix4x3, Vector3};

/// Effective friction coefficient for hemispherical tips rolling by at most α between
/// samples (Assumption 10): μ̃ = tan(atan(μ̂) − α).
///
/// Returns `None` when the effective cone is empty (α ≥ atan μ̂) or inputs are invalid
/// (μ̂ ≤ 0, α < 0, non-finite).
pub fn effective_friction(mu_hat: f64, alpha: f64) -> Option<f64> {
    if !(mu_hat.is_finite() && mu_hat > 0.0 && alpha.is_finite() && alpha >= 0.0) {
        return None;
    }
    let ang = mu_hat.atan() - alpha;
    (ang > 0.0).then(|| ang.tan())
}

/// Linearised coefficient of the l_s = 4 inscribed pyramid: μ̃′ = (√2/2) μ̃.
pub fn linearised_friction(mu_tilde: f64) -> f64 {
    std::f64::consts::FRAC_1_SQRT_2 * mu_tilde
}

/// One contact's block of Λ(μ′) (4 × 3) acting on (f_x, f_y, f_n) in C_i, rows
/// μ′f_n − f_x, μ′f_n + f_x, μ′f_n − f_y, μ′f_n + f_y. Λ(μ′) z ≥ 0 implies the true
/// cone (15); Λ z ≥ ε is (17). The full Λ is block diagonal in these blocks.
pub fn pyramid_block(mu_prime: f64) -> Matrix4x3<f64> {
    Matrix4x3::new(
        -1.0, 0.0, mu_prime, //
        1.0, 0.0, mu_prime, //
        0.0, -1.0, mu_prime, //
        0.0, 1.0, mu_prime,
    )
}

/// Friction constraint used in the grasp-force QP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionModel {
    /// The paper's inscribed 4-sided pyramid, Λ(μ̃′) z ≥ ε (17).
    #[default]
    Pyramid,
    /// Exact cone with margin (beyond the paper): μ̃ f_n − ‖(f_x, f_y)‖ ≥ √2 ε per
    /// contact, see [`soc_margin`].
    SecondOrderCone,
}

/// Margin of the second-order-cone constraint that is consistent with the pyramid's ε:
/// ε_soc = √2 ε.
///
/// Justification: if μ̃′f_n ± f_x ≥ ε and μ̃′f_n ± f_y ≥ ε then |f_x|, |f_y| ≤ μ̃′f_n − ε,
/// so ‖f_t‖ ≤ √2(μ̃′f_n − ε) = μ̃ f_n − √2 ε. Hence the SOC set
/// {μ̃ f_n − ‖f_t‖ ≥ √2 ε} is the smallest cone-with-margin containing the pyramid set
/// (17): it keeps the same minimum normal force ε/μ̃′ at f_t = 0 and the same
/// distance to the cone surface measured along a pyramid face's diagonal, and its
/// optimum is never worse than the pyramid's.
pub fn soc_margin(epsilon: f64) -> f64 {
    std::f64::consts::SQRT_2 * epsilon
}

/// Value of the SOC constraint μ̃ f_n − ‖f_t‖ − ε_soc for a contact force in C_i
/// (≥ 0 when satisfied).
pub fn soc_slack(f: &Vector3<f64>, mu_tilde: f64, eps_soc: f64) -> f64 {
    mu_tilde * f.z - (f.x * f.x + f.y * f.y).sqrt() - eps_soc
}

/// The paper's diagnostic, the required friction β = ‖f_t‖ / f_n (∞ for f_n ≤ 0).
pub fn required_friction(f: &Vector3<f64>) -> f64 {
    if f.z <= 0.0 {
        f64::INFINITY
    } else {
        (f.x * f.x + f.y * f.y).sqrt() / f.z
    }
}
