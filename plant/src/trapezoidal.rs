//! The trapezoidal Rosenbrock-W integrator of the compliant contacts: ROS2's two
//! stages ([`crate::rosenbrock`]) with γ = 1/2, and substeps chosen by the local
//! error of the trapezoidal rule.
//!
//! ## Why not ROS2 as it is
//!
//! The compliant contacts of [`crate::contact`] are stiff (k_n = 10⁶ N/m: the
//! hand–object contact modes ring at about 1.3 kHz) and lightly damped (Hunt–Crossley:
//! a fingertip hitting the box at 0.05 m/s comes back at 0.049 m/s). Explicit RK4
//! resolves them at 24 substeps per 3 ms period. ROS2 with γ = 1 + 1/√2 is L-stable:
//! its stability function
//!
//! ```text
//!   R(z) = (1 + (1 − 2γ) z + (γ² − 2γ + ½) z²) / (1 − γ z)²
//! ```
//!
//! (for y' = λy, z = hλ, A = λ) tends to 0 as |z| → ∞, so a contact mode it does not
//! resolve is damped away numerically: the 0.05 m/s impact becomes inelastic, and the
//! ringing of the contact forces after a torque step, which decides the largest β of
//! a run, is gone.
//!
//! ## γ = 1/2
//!
//! The same two stages,
//!
//! ```text
//!   (I − γ h A) k₁ = f(t, x)
//!   (I − γ h A) k₂ = f(t + h, x + h k₁) − 2 k₁
//!   x⁺ = x + (3/2) h k₁ + (1/2) h k₂,
//! ```
//!
//! are second order for every γ and every matrix A (a W-method: Verwer, Spee, Blom and
//! Hundsdorfer 1999; A holds the contact springs and dampers only, as in ROS2). With
//! γ = 1/2 the numerator above is 1 − z²/4 = (1 − z/2)(1 + z/2), so
//!
//! ```text
//!   R(z) = (1 + z/2) / (1 − z/2),
//! ```
//!
//! the stability function of the trapezoidal rule: A-stable (|R| ≤ 1 for Re z ≤ 0)
//! and |R(iy)| = 1 on the imaginary axis, so an undamped contact mode keeps its
//! amplitude at any substep and a damped one decays by its physical damping only.
//! Where A is zero (the non-stiff rest: gravity, Coriolis, the joints' own dynamics)
//! the stages are Heun's method whatever γ, and ROS2's rate limit
//! ([`crate::model::ROS2_MAX_TURN_RAD`]) carries over unchanged.
//!
//! What the trapezoidal rule does not do is resolve a mode it steps over: for ωh ≫ 1
//! the mode's phase advances by 2 atan(ωh/2) per substep instead of ωh, so the
//! contact's ringing has the wrong frequency, and an impact lasts the wrong time. That
//! is a matter of the substep, which the error control below chooses.
//!
//! ## The substep: the trapezoidal rule's local error
//!
//! The local error of the trapezoidal rule is −h³/12 · x⃛ (x'' ' the third time
//! derivative of the solution). With γ = 1/2 the one-stage solution x + h k₁ is itself
//! the trapezoidal rule on the linearised system, so ROS2's usual embedded estimate
//! x⁺ − (x + h k₁) vanishes there and cannot see an unresolved contact mode. Instead
//! the substeps go in pairs of equal length h from x₀ to x₁ to x₂, and the right-hand
//! side at the three points (each is the next substep's first stage, so nothing extra
//! is evaluated) gives x⃛ ≈ (f(x₂) − 2 f(x₁) + f(x₀)) / h²:
//!
//! ```text
//!   e = (h / 12) · |f(x₂) − 2 f(x₁) + f(x₀)|      (per position component)
//! ```
//!
//! taken over the positions only: the joint angles and the object's attitude against
//! `tol_rad`, the object's position and the contact anchors against `tol_m`. These are
//! what the contact forces are made of (f_n = k_n δ^e, f_t = k_t s): with k_n =
//! 10⁶ N/m, 10⁻⁹ m of position error is 1 mN of force. For a resolved mode of
//! amplitude a and frequency ω, e ≈ (ωh)³ a / 12, the phase error of the pair; for an
//! unresolved one e ≈ hωa/3. So a pair is accepted when e ≤ tol on every position
//! component, and the next substep is h · min(2, 0.9 (tol/e)^(1/3)); a rejected pair
//! is integrated again from its start (state and stick/slip modes restored) with
//! h · max(0.2, 0.9 (tol/e)^(1/3)). Only the anchors of contacts that stick at all
//! three points count: a slipping contact's anchor is return-mapped onto the cone at
//! each substep's start, and an open one's reset, so they are not integrated states;
//! and a pair of substeps of [`H_FLOOR_S`] is accepted whatever its estimate, so that
//! a switch the estimate cannot resolve is stepped over, not refused. A contact mode that rings above the tolerance is
//! therefore resolved, and the substep grows where it has died down.
//!
//! Each step (communication period) is split into equal pairs that end on it, and the
//! step proposed at its end starts the next one (kept in the plant state, so a
//! restored state continues identically). A torque step at a period's start shows up
//! in the first pair's differences, so a pair that steps over the ringing it excites
//! is rejected.
//!
//! ## Contact onset
//!
//! A contact that closes inside a substep is linearised at its predicted penetration
//! (as in ROS2), so its spring acts implicitly from the stage in which it touches, and
//! the pair that contains the impact sees the jump of the contact force in its second
//! difference: the error control shortens the substeps until the impact itself is
//! resolved, and the trapezoidal rule then keeps its energy: the rebound is the
//! model's (Hunt–Crossley's damping only), not the integrator's.
//!
//! Stick and slip are decided at each substep's start, as for RK4 and ROS2: a slip onset
//! is found at the first substep that starts beyond the cap, and below the cap the
//! tangential motion is the anchor spring's alone (no creep).

/// Safety factor on the substep the error predicts.
pub const SAFETY: f64 = 0.9;
/// Largest growth of the substep from one pair to the next.
pub const GROW_MAX: f64 = 2.0;
/// Largest shrink of the substep after a rejected pair.
pub const SHRINK_MIN: f64 = 0.2;

/// Shortest substep the error control asks for [s]: a pair of substeps this short is
/// accepted whatever its error estimate (a discontinuity the estimate cannot resolve,
/// e.g. a contact switching between stick and slip within the pair, is then stepped
/// over in microseconds rather than refused).
pub const H_FLOOR_S: f64 = 1e-6;

/// The position components of the flat state vector and their tolerances: the `m`
/// joint angles, the object's position and attitude (its quaternion, whose components
/// move at half the angle's rate) from `b`, the fingertip anchors from `b + 13`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PositionTolerances {
    pub m: usize,
    pub tol_m: f64,
    pub tol_rad: f64,
}

/// Bit i set: contact i sticks (its anchor is a state of the motion). A slipping
/// contact's anchor is return-mapped onto the cone at each substep's start and an open
/// one's is reset: neither is integrated, so their rows are not in the error.
pub(crate) fn sticking(modes: &[crate::Mode]) -> u64 {
    modes
        .iter()
        .take(64)
        .enumerate()
        .filter(|(_, m)| **m == crate::Mode::Stick)
        .fold(0, |a, (i, _)| a | (1 << i))
}

/// max over the position components of e / tol (see the module doc): ≤ 1 accepts the
/// pair of substeps of length `h` whose right-hand sides at its start, middle and end
/// are `fa`, `fb` and `fc`. NaN in, NaN out (never accepted).
pub(crate) fn error_ratio(
    tol: &PositionTolerances,
    stick: u64,
    h: f64,
    fa: &[f64],
    fb: &[f64],
    fc: &[f64],
) -> f64 {
    let m = tol.m;
    let b = 2 * m;
    let d2 = |j: usize| (fa[j] - 2.0 * fb[j] + fc[j]).abs();
    let mut rad = 0.0f64;
    let mut len = 0.0f64;
    let mut nan = false;
    let mut take = |acc: &mut f64, v: f64| {
        nan |= v.is_nan();
        *acc = acc.max(v);
    };
    for j in 0..m {
        take(&mut rad, d2(j));
    }
    for j in b + 3..b + 7 {
        take(&mut rad, 2.0 * d2(j));
    }
    for j in b..b + 3 {
        take(&mut len, d2(j));
    }
    for i in 0..64 {
        let j = b + 13 + 3 * i;
        if j + 3 > fa.len() {
            break;
        }
        if stick & (1 << i) != 0 {
            for j in j..j + 3 {
                take(&mut len, d2(j));
            }
        }
    }
    if nan {
        return f64::NAN;
    }
    (h / 12.0) * (rad / tol.tol_rad).max(len / tol.tol_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The estimate on x(t) = a sin(ωt) alone (m = 0, one anchor component carrying
    /// it): (ωh)³ a / 12 for ωh ≪ 1, the trapezoidal rule's local error.
    #[test]
    fn error_of_a_resolved_oscillation_is_the_trapezoidal_local_error() {
        let (a, w, h) = (1e-6, 8000.0, 1e-5);
        let nx = 13 + 3;
        let f_at = |t: f64| {
            let mut f = vec![0.0; nx];
            f[13] = a * w * (w * t).cos();
            f
        };
        let tol = PositionTolerances {
            m: 0,
            tol_m: 1.0,
            tol_rad: 1.0,
        };
        let t0 = 0.3 / w; // away from an inflection of the velocity
        let e = error_ratio(&tol, 1, h, &f_at(t0), &f_at(t0 + h), &f_at(t0 + 2.0 * h));
        let exact = (w * h).powi(3) * a / 12.0 * (w * (t0 + h)).cos();
        assert!(
            (e - exact.abs()).abs() <= 0.02 * exact.abs(),
            "{e} vs {exact}"
        );
    }

    #[test]
    fn nan_is_never_accepted() {
        let tol = PositionTolerances {
            m: 1,
            tol_m: 1.0,
            tol_rad: 1.0,
        };
        let mut fa = vec![0.0; 2 + 13];
        fa[0] = f64::NAN;
        let z = vec![0.0; 15];
        assert!(error_ratio(&tol, 0, 1e-3, &fa, &z, &z).is_nan());
    }
}
