//! The integrators of [`PlantModel::step`] over the right-hand side of
//! [`super::eval`]: fixed-step classical RK4, the linearly implicit ROS2 for stiff
//! compliant contacts ([`crate::rosenbrock`]), its adaptive trapezoidal variant
//! ([`crate::trapezoidal`], the shipped scenarios' default for compliant contacts) and
//! adaptive Dormand–Prince 5(4) (the reference); each integrates one step of the flat ODE vector x and the end of the
//! step decides the contact modes and fills the reports.

use nalgebra::Vector6;

use super::{
    Integrator, MAX_SUBSTEPS_PER_STEP, MIN_SUBSTEP_S, PlantInput, PlantModel, PlantState,
    PlantWorkspace, ROS2_MAX_TURN_RAD, StepInfo,
};
use crate::PlantError;

/// One step's span and inputs, as every integrator sees them.
struct Span<'a> {
    t0: f64,
    dt: f64,
    u: &'a [f64],
    w: &'a Vector6<f64>,
    /// Multiplier of the substep count (1, or one of `DIVERGENCE_REFINEMENTS`).
    refine: usize,
}

impl Span<'_> {
    /// `ns` configured substeps times the refinement, capped by
    /// [`MAX_SUBSTEPS_PER_STEP`] (never below `ns`).
    fn refined(&self, ns: usize) -> usize {
        ns.saturating_mul(self.refine)
            .min(MAX_SUBSTEPS_PER_STEP.max(ns))
    }
}

/// What a fixed-step integration of `substeps` substeps reports.
fn fixed_steps(substeps: usize) -> StepInfo {
    StepInfo {
        substeps,
        ..StepInfo::default()
    }
}

/// Tolerances and step bounds of [`Integrator::Dp45`].
#[derive(Clone, Copy)]
struct Dp45Params {
    rtol: f64,
    atol: f64,
    h_max_s: f64,
    h_min_s: f64,
}

impl PlantModel {
    /// Integrates one step of `dt` from `st` into `x` (packed here) with the configured
    /// integrator and `refine` times its substeps; `dp45_h` carries DP45's step size.
    /// Ends with the mode decision and the reports at t0 + dt in `sc.reports`.
    // the state, its scratch, the output buffer and the step's four parameters: a
    // struct for them would be built and taken apart at the one call site
    #[allow(clippy::too_many_arguments)]
    pub(super) fn integrate(
        &self,
        st: &PlantState,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        dp45_h: &mut f64,
        input: &PlantInput,
        dt: f64,
        refine: usize,
    ) -> Result<StepInfo, PlantError> {
        self.pack(st, x);
        let t0 = st.t_s;
        self.modes_in(st, &mut sc.es);
        let span = Span {
            t0,
            dt,
            u: &input.u_Nm[..],
            w: &input.w_extra_P,
            refine,
        };
        let info = match self.cfg.integrator {
            Integrator::Rk4Substeps(n) => fixed_steps(self.rk4(sc, x, &span, n)?),
            Integrator::Rk4MaxSubstep(h) => {
                let ns = ((dt / h) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
                fixed_steps(self.rk4(sc, x, &span, ns)?)
            }
            Integrator::Ros2MaxSubstep(hmax) => fixed_steps(self.ros2(sc, x, &span, hmax)?),
            Integrator::Trapezoidal {
                tol_m,
                tol_rad,
                h_max_s,
            } => self.trapezoidal(sc, x, &span, dp45_h, tol_m, tol_rad, h_max_s)?,
            Integrator::Dp45 {
                rtol,
                atol,
                h_max_s,
                h_min_s,
            } => {
                let p = Dp45Params {
                    rtol,
                    atol,
                    h_max_s,
                    h_min_s,
                };
                self.dp45(sc, x, &span, dp45_h, p)?
            }
        };
        if matches!(self.cfg.integrator, Integrator::Trapezoidal { .. }) {
            // its last right-hand side decided the modes and reported at t0 + dt
            return Ok(info);
        }
        // end of step: decide modes (return map) and report at t0 + dt
        self.eval(
            t0 + dt,
            x,
            span.w,
            span.u,
            &mut sc.es,
            &mut sc.k[0],
            true,
            Some(&mut sc.reports),
        )?;
        Ok(info)
    }

    /// Classical RK4 with `ns` equal substeps (times the refinement, [`Span::refined`]);
    /// modes decided at each substep's start. Returns the substeps taken.
    fn rk4(
        &self,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        span: &Span<'_>,
        ns: usize,
    ) -> Result<usize, PlantError> {
        let (t0, dt, u, w) = (span.t0, span.dt, span.u, span.w);
        let b = 2 * self.m;
        let ns = span.refined(ns);
        let h = dt / ns as f64;
        for s in 0..ns {
            let t = t0 + s as f64 * h;
            let [k1, k2, k3, k4, ..] = &mut sc.k;
            self.eval(t, x, w, u, &mut sc.es, k1, true, None)?;
            axpy_to(&mut sc.tmp, x, 0.5 * h, k1);
            self.eval(t + 0.5 * h, &mut sc.tmp, w, u, &mut sc.es, k2, false, None)?;
            axpy_to(&mut sc.tmp, x, 0.5 * h, k2);
            self.eval(t + 0.5 * h, &mut sc.tmp, w, u, &mut sc.es, k3, false, None)?;
            axpy_to(&mut sc.tmp, x, h, k3);
            self.eval(t + h, &mut sc.tmp, w, u, &mut sc.es, k4, false, None)?;
            let h6 = h / 6.0;
            for ((((xj, a), b2), c), d) in x.iter_mut().zip(&*k1).zip(&*k2).zip(&*k3).zip(&*k4) {
                *xj += h6 * (a + 2.0 * b2 + 2.0 * c + d);
            }
            normalize_quat(&mut x[b + 3..b + 7]);
        }
        Ok(ns)
    }

    /// ROS2 ([`crate::rosenbrock`]) with the fewest equal substeps no longer than
    /// `hmax` that also turn no joint or the object by more than
    /// [`ROS2_MAX_TURN_RAD`] at the step's start rates (times the refinement). Returns
    /// the substeps taken.
    fn ros2(
        &self,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        span: &Span<'_>,
        hmax: f64,
    ) -> Result<usize, PlantError> {
        let (t0, dt, u, w) = (span.t0, span.dt, span.u, span.w);
        let b = 2 * self.m;
        // The explicit part of ROS2 (Heun's method where A is zero) amplifies
        // undamped oscillations, |1 + iy − y²/2| > 1: the gyroscopic terms of a
        // fast finger or a tumbling object (rates of order |q̇|, |ω_o|) get
        // substeps that turn them by at most ROS2_MAX_TURN_RAD.
        let rate = x[self.m..b]
            .iter()
            .chain(&x[b + 10..b + 13])
            .fold(0.0f64, |a, v| a.max(v.abs()));
        let ns_rate = (dt * rate / ROS2_MAX_TURN_RAD).ceil();
        let ns_rate = if ns_rate.is_finite() {
            ns_rate.min(MAX_SUBSTEPS_PER_STEP as f64)
        } else {
            1.0
        };
        let ns = (((dt / hmax) * (1.0 - 1e-12)).ceil().max(ns_rate).max(1.0)) as usize;
        let ns = span.refined(ns);
        let h = dt / ns as f64;
        for s in 0..ns {
            let t = t0 + s as f64 * h;
            let [k1, k2, f, f0, ..] = &mut sc.k;
            // stage 1: modes decided (and anchors return-mapped) at x, the
            // contacts linearised there, I − γhA factored
            self.eval(t, x, w, u, &mut sc.es, f0, true, None)?;
            let mut stages = Stages {
                k1,
                k2,
                f,
                tmp: &mut sc.tmp,
            };
            let g = crate::rosenbrock::GAMMA;
            self.ros2_substep(&mut sc.es, &mut sc.ros2, &mut stages, x, t, h, span, f0, g)?;
        }
        Ok(ns)
    }

    /// The trapezoidal Rosenbrock-W method ([`crate::trapezoidal`]): pairs of equal
    /// ROS2 substeps with γ = 1/2, each pair accepted when the local error of the
    /// trapezoidal rule, h³/12 · x⃛ with x⃛ from the second difference of the
    /// right-hand side over the pair, is within the tolerances on the positions;
    /// otherwise integrated again from the pair's start with a shorter substep.
    /// `h_state` carries the proposed substep from step to step (in the plant state).
    #[allow(clippy::too_many_arguments)]
    fn trapezoidal(
        &self,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        span: &Span<'_>,
        h_state: &mut f64,
        tol_m: f64,
        tol_rad: f64,
        h_max_s: f64,
    ) -> Result<StepInfo, PlantError> {
        use crate::trapezoidal::{GROW_MAX, H_FLOOR_S, SAFETY, SHRINK_MIN, sticking};
        let (t0, dt, u, w) = (span.t0, span.dt, span.u, span.w);
        let m = self.m;
        let b = 2 * m;
        let t_end = t0 + dt;
        // a divergence retry (refine > 1) caps the substep further
        let mut h_cap = (h_max_s / span.refine as f64).min(0.5 * dt);
        // the explicit part's rate limit, as in ROS2 (ROS2_MAX_TURN_RAD)
        let rate = x[m..b]
            .iter()
            .chain(&x[b + 10..b + 13])
            .fold(0.0f64, |a, v| a.max(v.abs()));
        if rate > 0.0 && rate.is_finite() {
            h_cap = h_cap.min(ROS2_MAX_TURN_RAD / rate);
        }
        let h_cap = h_cap.max(MIN_SUBSTEP_S);
        let mut h = if h_state.is_finite() && *h_state > 0.0 {
            h_state.min(h_cap)
        } else {
            h_cap
        };
        let mut info = StepInfo::default();
        let mut t = t0;
        let n = self.n;
        let [k1, k2, f, xs, fa, fb, fc] = &mut sc.k;
        let tol = crate::trapezoidal::PositionTolerances { m, tol_m, tol_rad };
        // f at the start with the modes decided (and the contacts linearised) there
        self.eval(t, x, w, u, &mut sc.es, fa, true, None)?;
        while t_end - t > 1e-15 * t_end.abs().max(1.0) {
            if info.substeps + info.rejected >= MAX_SUBSTEPS_PER_STEP {
                return Err(PlantError::Diverged(
                    "trapezoidal: more substeps in one step than MAX_SUBSTEPS_PER_STEP",
                ));
            }
            let rem = t_end - t;
            let pairs = ((rem / (2.0 * h)) * (1.0 - 1e-12)).ceil().max(1.0);
            let hh = rem / (2.0 * pairs);
            xs.copy_from_slice(x);
            sc.saved_modes[..n].copy_from_slice(&sc.es.modes);
            sc.saved_modes[n..].copy_from_slice(&sc.es.sup_modes);
            // substep 1 from f(x) = fa, substep 2 from f(x₁) = fb, then fc = f(x₂)
            let mut stages = Stages {
                k1,
                k2,
                f,
                tmp: &mut sc.tmp,
            };
            let mut stick = sticking(&sc.es.modes);
            let g = crate::rosenbrock::GAMMA_TRAPEZOIDAL;
            self.ros2_substep(&mut sc.es, &mut sc.ros2, &mut stages, x, t, hh, span, fa, g)?;
            self.eval(t + hh, x, w, u, &mut sc.es, fb, true, None)?;
            stick &= sticking(&sc.es.modes);
            self.ros2_substep(
                &mut sc.es,
                &mut sc.ros2,
                &mut stages,
                x,
                t + hh,
                hh,
                span,
                fb,
                g,
            )?;
            // the last pair's end is the step's: its reports are the step's
            let last = pairs <= 1.0;
            let t_c = if last { t_end } else { t + 2.0 * hh };
            let reports = last.then_some(&mut sc.reports[..]);
            self.eval(t_c, x, w, u, &mut sc.es, fc, true, reports)?;
            stick &= sticking(&sc.es.modes);
            let err = crate::trapezoidal::error_ratio(&tol, stick, hh, fa, fb, fc);
            // (the pair's equal split of the remainder may exceed a floor-sized h by
            // rounding)
            let at_floor = hh <= H_FLOOR_S * (1.0 + 1e-6);
            if err <= 1.0 || (at_floor && err.is_finite()) {
                t = t_c;
                info.substeps += 2;
                std::mem::swap(fa, fc);
                // a pair accepted at the floor with err > 1 shrinks the next one by
                // SHRINK_MIN at most, and never below the floor (else the substeps
                // could shrink without bound and exhaust MAX_SUBSTEPS_PER_STEP)
                let fac = if err > 0.0 {
                    (SAFETY * err.powf(-1.0 / 3.0)).clamp(SHRINK_MIN, GROW_MAX)
                } else {
                    GROW_MAX
                };
                h = (hh * fac).max(H_FLOOR_S).min(h_cap);
            } else {
                info.rejected += 2;
                if !err.is_finite() {
                    return Err(PlantError::Diverged(
                        "trapezoidal: non-finite error estimate",
                    ));
                }
                x.copy_from_slice(xs);
                sc.es.modes.copy_from_slice(&sc.saved_modes[..n]);
                sc.es.sup_modes.copy_from_slice(&sc.saved_modes[n..]);
                h = (hh * (SAFETY * err.powf(-1.0 / 3.0)).max(SHRINK_MIN)).max(H_FLOOR_S);
                // the linearisation at the pair's start again
                self.eval(t, x, w, u, &mut sc.es, fa, true, None)?;
            }
        }
        *h_state = h;
        Ok(info)
    }

    /// One ROS2 substep ([`crate::rosenbrock`]) of `h` with `gamma` from `x`, where the
    /// last deciding right-hand side wrote `f0` = f(t, x) and the contact
    /// linearisation: ROS2's own (γ = 1 + 1/√2) and the trapezoidal method's (γ = 1/2).
    #[allow(clippy::too_many_arguments)]
    fn ros2_substep(
        &self,
        es: &mut super::state::EvalScratch,
        ros2: &mut crate::rosenbrock::Ros2Scratch,
        st: &mut Stages<'_>,
        x: &mut [f64],
        t: f64,
        h: f64,
        span: &Span<'_>,
        f0: &[f64],
        gamma: f64,
    ) -> Result<(), PlantError> {
        let b = 2 * self.m;
        let setup = crate::rosenbrock::Setup {
            hand: &self.hand,
            hs: &es.hs,
            armature: self.cfg.joint_armature_kgm2,
            object: &self.cfg.object,
            contact: &self.cfg.contact,
            b,
        };
        ros2.factor(&setup, x, h, gamma)?;
        ros2.solve(&es.hs.lin, self.m, f0, st.k1);
        axpy_to(st.tmp, x, h, st.k1);
        self.eval(t + h, st.tmp, span.w, span.u, es, st.f, false, None)?;
        for (fj, k1j) in st.f.iter_mut().zip(&*st.k1) {
            *fj -= 2.0 * k1j;
        }
        ros2.solve(&es.hs.lin, self.m, st.f, st.k2);
        let (h1, h2) = (1.5 * h, 0.5 * h);
        for ((xj, a), c) in x.iter_mut().zip(&*st.k1).zip(&*st.k2) {
            *xj += h1 * a + h2 * c;
        }
        normalize_quat(&mut x[b + 3..b + 7]);
        Ok(())
    }

    /// Adaptive Dormand–Prince 5(4) from the step size `dp45_h` (left at the last
    /// accepted step's size), error atol + rtol |x| in the RMS norm, FSAL; modes
    /// decided at each attempted step's start.
    fn dp45(
        &self,
        sc: &mut PlantWorkspace,
        x: &mut [f64],
        span: &Span<'_>,
        dp45_h: &mut f64,
        p: Dp45Params,
    ) -> Result<StepInfo, PlantError> {
        let Dp45Params {
            rtol,
            atol,
            h_max_s,
            h_min_s,
        } = p;
        let (t0, dt, u, w) = (span.t0, span.dt, span.u, span.w);
        let nx = x.len();
        let b = 2 * self.m;
        let mut info = StepInfo::default();
        let t_end = t0 + dt;
        let mut t = t0;
        let mut h = dp45_h.clamp(h_min_s, h_max_s);
        while t_end - t > 1e-15 * t_end.abs().max(1.0) {
            if info.substeps + info.rejected >= MAX_SUBSTEPS_PER_STEP {
                return Err(PlantError::Diverged(
                    "dp45: more substeps in one step than MAX_SUBSTEPS_PER_STEP",
                ));
            }
            let last = h >= t_end - t;
            let hh = if last { t_end - t } else { h };
            self.eval(t, x, w, u, &mut sc.es, &mut sc.k[0], true, None)?;
            for s in 1..7 {
                for j in 0..nx {
                    let mut acc = x[j];
                    for (l, a) in DP_A[s].iter().enumerate().take(s) {
                        if *a != 0.0 {
                            acc += hh * a * sc.k[l][j];
                        }
                    }
                    sc.tmp[j] = acc;
                }
                let (ks, kr) = sc.k.split_at_mut(s);
                let _ = ks;
                self.eval(
                    t + DP_C[s] * hh,
                    &mut sc.tmp,
                    w,
                    u,
                    &mut sc.es,
                    &mut kr[0],
                    false,
                    None,
                )?;
            }
            // 5th-order solution is the stage-7 argument (FSAL): tmp
            let mut err2 = 0.0;
            for j in 0..nx {
                let mut e = 0.0;
                for l in 0..7 {
                    e += DP_E[l] * sc.k[l][j];
                }
                e *= hh;
                let sc_j = atol + rtol * x[j].abs().max(sc.tmp[j].abs());
                err2 += (e / sc_j) * (e / sc_j);
            }
            let err = (err2 / nx as f64).sqrt();
            if err <= 1.0 && err.is_finite() {
                x.copy_from_slice(&sc.tmp);
                normalize_quat(&mut x[b + 3..b + 7]);
                t = if last { t_end } else { t + hh };
                info.substeps += 1;
                let fac = if err > 0.0 { 0.9 * err.powf(-0.2) } else { 5.0 };
                if !last {
                    h = (hh * fac.clamp(0.2, 5.0)).clamp(h_min_s, h_max_s);
                }
            } else {
                info.rejected += 1;
                let fac = if err.is_finite() {
                    (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
                } else {
                    0.1
                };
                h = hh * fac;
                if h < h_min_s {
                    return Err(PlantError::Diverged("dp45 step size below h_min_s"));
                }
            }
        }
        *dp45_h = h;
        Ok(info)
    }
}

/// The stage buffers of a trapezoidal substep.
struct Stages<'a> {
    k1: &'a mut [f64],
    k2: &'a mut [f64],
    f: &'a mut [f64],
    tmp: &'a mut [f64],
}

/// `out = x + a k` (RK4 stage arguments), bounds-check free.
#[inline]
fn axpy_to(out: &mut [f64], x: &[f64], a: f64, k: &[f64]) {
    for ((o, xj), kj) in out.iter_mut().zip(x).zip(k) {
        *o = xj + a * kj;
    }
}

fn normalize_quat(q: &mut [f64]) {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    for v in q.iter_mut() {
        *v /= n;
    }
}

// Dormand–Prince 5(4) tableau.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
// b5 − b4
const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];
