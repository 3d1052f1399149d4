//! The control laws on pure nalgebra inputs: law A (11)+(12)+(13) and laws B/C
//! (19)+(20)+(12), with reference handling, torque clamp and safe output.
//!
//! [`ControlCore`] needs no hand model: it consumes a [`GraspSample`] (fingertip
//! centres, contact points, Ĵ_h, ĝ, all in P). [`crate::Controller`] is the thin layer
//! that produces the sample from the hand model and the sensors.

use std::time::Instant;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};

use crate::error::{InputError, ParamError};
use crate::friction::required_friction;
use crate::geometry::{
    TangentAxes, TangentReference, TangentRule, contact_frame_on, manipulation_matrix, task_frame,
};
use crate::params::{ControllerParams, LawKind, SafeOutput};
use crate::pid::{Pid, PidState};
use crate::qp::{GfoSpec, GraspForceQp, QpFailure, QpReport, QpStatus};

/// One tick's geometric inputs, all in the palm frame P.
#[derive(Debug, Clone, Copy)]
pub struct GraspSample<'a> {
    /// Fingertip centres p_t,i (n).
    pub p_t: &'a [Vector3<f64>],
    /// Measured contact points p_c,i (n).
    pub p_c: &'a [Vector3<f64>],
    /// Ĵ_h (3n × m) at the contact points.
    pub J_h: &'a DMatrix<f64>,
    /// ĝ (m), gravity torques to compensate.
    pub g_hat: &'a DVector<f64>,
}

/// What happened in a tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TickStatus {
    /// Law A: computed. Laws B/C: the QP (20) solved, (14), (17), (18) hold.
    Solved,
    /// Laws B/C fallback: the hard QP was infeasible or failed; the soft-wrench QP
    /// keeps (17) and (18), (14) holds only approximately (see
    /// `diagnostics.wrench_residual`).
    WrenchRelaxed,
    /// Laws B/C fallback: also the margin ε had to be reduced (to
    /// `diagnostics.margin_used` ≥ 0; the linearised cone still holds); (18) holds.
    MarginRelaxed,
    /// No usable QP point: `u` is the safe output ([`SafeOutput`]); z = f_c = 0.
    SolverFailed(QpFailure),
    /// Inputs rejected before any computation: `u` is the safe output, controller
    /// state (PID, reference, x, e) unchanged; z = f_c = 0.
    InvalidInput(InputError),
}

impl TickStatus {
    /// True when `u` comes from the control law (solved or a relaxed QP).
    pub fn is_law_output(&self) -> bool {
        matches!(
            self,
            Self::Solved | Self::WrenchRelaxed | Self::MarginRelaxed
        )
    }
}

/// Per-tick diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Diagnostics {
    /// QP report (laws B/C, valid-input ticks).
    pub qp: Option<QpReport>,
    /// QP iterations (hard + soft).
    pub qp_iterations: u32,
    /// clarabel solve time [s].
    pub qp_solve_time_s: f64,
    /// Wall time of the whole `step` [s].
    pub tick_time_s: f64,
    /// ‖W z − u_m‖∞ of the planned forces (law A: of its f_c).
    pub wrench_residual: f64,
    /// Friction margin the planned forces satisfy (ε, or less after relaxation).
    pub margin_used: f64,
    /// max_i β_i = ‖f_t,i‖/f_n,i of the planned contact forces.
    pub max_required_friction: f64,
    /// Whether the torque clamp changed u.
    pub saturated: bool,
}

/// Output of one tick. On `InvalidInput` only `u` and `status` are new.
#[derive(Debug, Clone, PartialEq)]
pub struct TickOutput {
    /// Joint torques u (m).
    pub u: DVector<f64>,
    /// Task state x = (p_a, γ_a).
    pub x: Vector6<f64>,
    /// Reference r.
    pub r: Vector6<f64>,
    /// Error e = x − r (orientation components wrapped to (−π, π]).
    pub e: Vector6<f64>,
    /// Manipulation term u_m (12).
    pub u_m: Vector6<f64>,
    /// Planned contact forces in the contact frames, (f_x, f_y, f_n) per contact.
    pub z: DVector<f64>,
    /// Planned contact forces in P, f_c = R_pc z.
    pub f_c: DVector<f64>,
    /// What happened.
    pub status: TickStatus,
    /// Diagnostics.
    pub diagnostics: Diagnostics,
}

/// Warm start of the grasp-force QP (20) carried from tick to tick: the active set of
/// the last active-set answer (see [`crate::active_set::QpWarmStart`]). Part of
/// [`ControllerState`]; empty while no active-set answer exists (exact cone, clarabel).
pub use crate::active_set::QpWarmStart;

/// Everything the next tick of the law depends on, as plain data: the PID state of
/// (12), the reference r, the last law torque and the last ĝ (safe output), the
/// safe-run counter, the QP warm start. Constant size (m numbers for each torque
/// vector), serde-serialisable, no history. Scratch buffers live in [`ControlLaw`].
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerState {
    /// Σ e and e_{k−1} of (12).
    pub pid: PidState,
    /// r = (p_a [m], γ_a [rad]); `None` until latched (hold-initial-pose mode).
    pub reference: Option<[f64; 6]>,
    /// The last law torque u [N·m] (m), held by `SafeOutput::HoldLast`.
    pub u_last: Vec<f64>,
    /// The last ĝ [N·m] (m), the gravity-compensation safe output.
    pub g_last: Vec<f64>,
    /// Whether `g_last` holds a ĝ yet.
    pub have_g_last: bool,
    /// Consecutive ticks that emitted the safe output.
    pub safe_run: u64,
    /// QP warm start carried between ticks.
    pub qp_warm: QpWarmStart,
}

impl Clone for ControllerState {
    fn clone(&self) -> Self {
        ControllerState {
            pid: self.pid,
            reference: self.reference,
            u_last: self.u_last.clone(),
            g_last: self.g_last.clone(),
            have_g_last: self.have_g_last,
            safe_run: self.safe_run,
            qp_warm: self.qp_warm,
        }
    }
    /// Reuses the vectors' storage (no allocation when the sizes match).
    fn clone_from(&mut self, o: &Self) {
        self.pid = o.pid;
        self.reference = o.reference;
        self.u_last.clone_from(&o.u_last);
        self.g_last.clone_from(&o.g_last);
        self.have_g_last = o.have_g_last;
        self.safe_run = o.safe_run;
        self.qp_warm = o.qp_warm;
    }
}

impl ControllerState {
    /// The state of a law for m joints before its first tick, with an optional
    /// reference.
    pub fn initial(m: usize, reference: Option<[f64; 6]>) -> Self {
        ControllerState {
            pid: PidState::default(),
            reference,
            u_last: vec![0.0; m],
            g_last: vec![0.0; m],
            have_g_last: false,
            safe_run: 0,
            qp_warm: QpWarmStart::default(),
        }
    }

    /// The reference r, `None` until latched.
    pub fn reference(&self) -> Option<Vector6<f64>> {
        self.reference.map(Vector6::from)
    }

    /// Sets a piecewise-constant reference r = (p, γ). The PID state is kept (a step in
    /// r gives the derivative kick of (12), as in the paper).
    pub fn set_reference(&mut self, r: Vector6<f64>) -> Result<(), ParamError> {
        let mut a = [0.0; 6];
        a.copy_from_slice(r.as_slice());
        crate::params::check_reference(&a)?;
        self.reference = Some(r.into());
        Ok(())
    }

    /// Re-latches r = x at the next valid tick ("hold the current pose").
    pub fn hold_next_pose(&mut self) {
        self.reference = None;
    }

    /// Clears the PID state (sum, previous error) and the held torque.
    pub fn reset(&mut self) {
        self.pid.reset();
        self.u_last.fill(0.0);
        self.have_g_last = false;
        self.safe_run = 0;
    }

    /// Checks that the state fits a law with m joints and holds finite numbers where
    /// the law needs them (a restored state is checked before use).
    pub fn validate(&self, m: usize) -> Result<(), ParamError> {
        if self.u_last.len() != m || self.g_last.len() != m {
            return Err(ParamError::Size(format!(
                "controller state has {} / {} torques, the law m = {m}",
                self.u_last.len(),
                self.g_last.len()
            )));
        }
        let fin = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !fin(&self.pid.sum)
            || !self.pid.prev.is_none_or(|p| fin(&p))
            || !self.reference.is_none_or(|r| fin(&r))
            || !fin(&self.u_last)
            || !fin(&self.g_last)
        {
            return Err(ParamError::invalid(
                "controller state",
                "non-finite PID sum, error, reference or torque",
            ));
        }
        Ok(())
    }
}

/// The control law on pure-math inputs: everything built once from the parameters
/// (gains, limits, the QP solver) plus per-tick scratch; the tick
/// [`ControlLaw::step`] reads and writes a [`ControllerState`]. `step` allocates
/// nothing.
pub struct ControlLaw {
    law: LawKind,
    n: usize,
    m: usize,
    kf: f64,
    radius: f64,
    radius_tol: f64,
    rule: TangentRule,
    /// `rule.palm_axes()`, normalised once at construction.
    palm_axes: TangentAxes,
    safe: SafeOutput,
    tau_min: Vec<f64>,
    tau_max: Vec<f64>,
    jh_mask: DMatrix<bool>,
    pid: Pid,
    initial_reference: Option<[f64; 6]>,
    qp: Option<GraspForceQp>,
    R_pc: Vec<Matrix3<f64>>,
    ident: Vec<Matrix3<f64>>,
    W: DMatrix<f64>,
    /// `SafeOutput::HoldLast` repeats `u_last` for at most this many safe ticks in a
    /// row, then falls back to gravity compensation.
    hold_limit_ticks: u64,
    out: TickOutput,
}

impl std::fmt::Debug for ControlLaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ControlLaw")
            .field("law", &self.law)
            .field("n", &self.n)
            .field("m", &self.m)
            .finish_non_exhaustive()
    }
}

/// A [`ControlLaw`] with its own [`ControllerState`] (the convenient form when the
/// state need not be saved separately).
pub struct ControlCore {
    law: ControlLaw,
    state: ControllerState,
}

impl std::fmt::Debug for ControlCore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ControlCore")
            .field("law", &self.law.law)
            .field("n", &self.law.n)
            .field("m", &self.law.m)
            .field("reference", &self.state.reference)
            .finish_non_exhaustive()
    }
}

impl ControlCore {
    /// Builds the law (see [`ControlLaw::new`]) and its initial state.
    pub fn new(
        params: &ControllerParams,
        n: usize,
        m: usize,
        jh_mask: Option<DMatrix<bool>>,
        fingertip_radius: f64,
    ) -> Result<Self, ParamError> {
        let law = ControlLaw::new(params, n, m, jh_mask, fingertip_radius)?;
        let state = law.initial_state();
        Ok(ControlCore { law, state })
    }
    /// The constant law.
    pub fn law(&self) -> &ControlLaw {
        &self.law
    }
    /// The law's state (what a save/restore keeps).
    pub fn state(&self) -> &ControllerState {
        &self.state
    }
    /// Replaces the state (checked against the law's size).
    pub fn set_state(&mut self, st: &ControllerState) -> Result<(), ParamError> {
        st.validate(self.law.m)?;
        self.state.clone_from(st);
        Ok(())
    }
    /// The law and its state, split (to tick on another state).
    pub fn parts_mut(&mut self) -> (&mut ControlLaw, &mut ControllerState) {
        (&mut self.law, &mut self.state)
    }
    /// Number of contacts n.
    pub fn n(&self) -> usize {
        self.law.n
    }
    /// Number of joints m.
    pub fn m(&self) -> usize {
        self.law.m
    }
    /// The last output.
    pub fn output(&self) -> &TickOutput {
        &self.law.out
    }
    /// The grasp-force QP (laws B/C).
    pub fn qp(&self) -> Option<&GraspForceQp> {
        self.law.qp.as_ref()
    }
    /// Mutable access to the QP (e.g. for allocation accounting in tests).
    #[doc(hidden)]
    pub fn qp_mut(&mut self) -> Option<&mut GraspForceQp> {
        self.law.qp.as_mut()
    }
    /// The current reference, `None` until latched (hold-initial-pose mode).
    pub fn reference(&self) -> Option<Vector6<f64>> {
        self.state.reference()
    }
    /// See [`ControllerState::set_reference`].
    pub fn set_reference(&mut self, r: Vector6<f64>) -> Result<(), ParamError> {
        self.state.set_reference(r)
    }
    /// See [`ControllerState::hold_next_pose`].
    pub fn hold_next_pose(&mut self) {
        self.state.hold_next_pose();
    }
    /// See [`ControllerState::reset`].
    pub fn reset(&mut self) {
        self.state.reset();
    }
    /// Rejects this tick with `err` and emits the safe output.
    pub fn reject(&mut self, err: InputError) -> &TickOutput {
        self.law.reject(&mut self.state, err)
    }
    /// One control tick on a grasp sample (see [`ControlLaw::step`]).
    pub fn step(&mut self, s: &GraspSample<'_>) -> &TickOutput {
        self.law.step(&mut self.state, s)
    }
}

fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let w = a - two_pi * (a / two_pi).round();
    if w <= -std::f64::consts::PI {
        w + two_pi
    } else {
        w
    }
}

impl ControlLaw {
    /// Builds the law for n contacts and m joints (n ≥ 3, m = 3n). `jh_mask` is the
    /// structural pattern of Ĵ_h (3n × m; `None` = dense), `fingertip_radius` the
    /// hemisphere radius [m].
    pub fn new(
        params: &ControllerParams,
        n: usize,
        m: usize,
        jh_mask: Option<DMatrix<bool>>,
        fingertip_radius: f64,
    ) -> Result<Self, ParamError> {
        params.validate()?;
        if n < 3 {
            return Err(ParamError::Size(format!(
                "n = {n}: need at least 3 contacts"
            )));
        }
        if m != 3 * n {
            return Err(ParamError::Size(format!(
                "m = {m}, n = {n}: Assumption 1 needs m = 3n"
            )));
        }
        if !(fingertip_radius.is_finite() && fingertip_radius > 0.0) {
            return Err(ParamError::invalid(
                "fingertip_radius",
                "must be finite and > 0",
            ));
        }
        let jh_mask = match jh_mask {
            Some(mk) if mk.shape() == (3 * n, m) => mk,
            Some(_) => return Err(ParamError::invalid("jh_mask", "must be 3n × m")),
            None => DMatrix::from_element(3 * n, m, true),
        };
        let (tau_min, tau_max) = params.torque_limits.expand(m)?;
        let diag = |v: &[f64; 6]| Matrix6::from_diagonal(&Vector6::from_column_slice(v));
        let pid = Pid::new(
            diag(&params.kp),
            diag(&params.ki),
            diag(&params.kd),
            params.ts,
            params.integral_stop,
        );
        let qp = match params.law {
            LawKind::ConventionalCentroid => None,
            LawKind::ConventionalGfo | LawKind::Proposed => {
                let (epsilon, mu_tilde) = params.effective_margin_and_friction()?;
                Some(GraspForceQp::new(GfoSpec {
                    n,
                    m,
                    friction: params.friction_model,
                    cost: params.cost,
                    mu_tilde,
                    epsilon,
                    tau_min: tau_min.clone(),
                    tau_max: tau_max.clone(),
                    jh_mask: Some(jh_mask.clone()),
                    settings: params.qp,
                })?)
            }
        };
        Ok(Self {
            law: params.law,
            n,
            m,
            kf: params.kf,
            radius: fingertip_radius,
            radius_tol: params.contact_radius_tol,
            rule: params.tangent_rule,
            palm_axes: params.tangent_rule.palm_axes(),
            safe: params.safe_output,
            tau_min,
            tau_max,
            jh_mask,
            pid,
            initial_reference: params.reference,
            qp,
            R_pc: vec![Matrix3::identity(); n],
            ident: vec![Matrix3::identity(); n],
            W: DMatrix::zeros(6, 3 * n),
            hold_limit_ticks: hold_limit_ticks(params.hold_last_max_s, params.ts),
            out: TickOutput {
                u: DVector::zeros(m),
                x: Vector6::zeros(),
                r: Vector6::zeros(),
                e: Vector6::zeros(),
                u_m: Vector6::zeros(),
                z: DVector::zeros(3 * n),
                f_c: DVector::zeros(3 * n),
                status: TickStatus::InvalidInput(InputError::HandModel),
                diagnostics: Diagnostics::default(),
            },
        })
    }

    /// The state before the first tick (the parameters' reference, if any).
    pub fn initial_state(&self) -> ControllerState {
        ControllerState::initial(self.m, self.initial_reference)
    }
    /// Number of contacts n.
    pub fn n(&self) -> usize {
        self.n
    }
    /// Number of joints m.
    pub fn m(&self) -> usize {
        self.m
    }
    /// The last output.
    pub fn output(&self) -> &TickOutput {
        &self.out
    }
    /// The grasp-force QP (laws B/C).
    pub fn qp(&self) -> Option<&GraspForceQp> {
        self.qp.as_ref()
    }

    /// Rejects this tick with `err` and emits the safe output (the PID state,
    /// reference and ĝ unchanged; the safe-run counter counts the tick).
    pub fn reject(&mut self, st: &mut ControllerState, err: InputError) -> &TickOutput {
        let start = Instant::now();
        self.emit_safe(st, false);
        self.out.status = TickStatus::InvalidInput(err);
        self.out.diagnostics = Diagnostics {
            tick_time_s: start.elapsed().as_secs_f64(),
            ..Diagnostics::default()
        };
        &self.out
    }

    fn emit_safe(&mut self, st: &mut ControllerState, g_now: bool) {
        let hold = self.safe == SafeOutput::HoldLast && st.safe_run < self.hold_limit_ticks;
        st.safe_run = st.safe_run.saturating_add(1);
        match (self.safe, hold) {
            (SafeOutput::HoldLast, true) => self.out.u.copy_from_slice(&st.u_last),
            _ => {
                if g_now || st.have_g_last {
                    self.out.u.copy_from_slice(&st.g_last);
                } else {
                    self.out.u.fill(0.0);
                }
            }
        }
        for j in 0..self.m {
            // The box contains zero (validated at construction), so a non-finite
            // held or gravity torque becomes 0, which lies in it.
            let u = self.out.u[j];
            self.out.u[j] = if u.is_finite() {
                u.clamp(self.tau_min[j], self.tau_max[j])
            } else {
                0.0
            };
        }
        self.out.z.as_mut_slice().fill(0.0);
        self.out.f_c.as_mut_slice().fill(0.0);
    }

    /// The tick's sizes, finiteness and Jacobian structure (the contact frames are
    /// [`Self::contact_frames`]).
    fn validate(&self, s: &GraspSample<'_>) -> Result<(), InputError> {
        let (n, m) = (self.n, self.m);
        let len = |what, expected, got| {
            if expected == got {
                Ok(())
            } else {
                Err(InputError::Length {
                    what,
                    expected,
                    got,
                })
            }
        };
        len("p_t", n, s.p_t.len())?;
        len("p_c", n, s.p_c.len())?;
        len("J_h rows", 3 * n, s.J_h.nrows())?;
        len("J_h columns", m, s.J_h.ncols())?;
        len("g_hat", m, s.g_hat.len())?;
        let fin3 = |v: &[Vector3<f64>]| v.iter().all(|p| p.iter().all(|x| x.is_finite()));
        if !fin3(s.p_t) {
            return Err(InputError::NonFinite("fingertip centre p_t"));
        }
        if !fin3(s.p_c) {
            return Err(InputError::NonFinite("contact point p_c"));
        }
        // one pass over Ĵ_h: finite, and |entry| ≤ 1e-12 off its structure (the
        // errors in the order finite Ĵ_h, finite ĝ, structure)
        let (mut finite, mut structured) = (true, true);
        for (v, &mk) in s.J_h.as_slice().iter().zip(self.jh_mask.as_slice()) {
            finite &= v.is_finite();
            structured &= mk || v.abs() <= 1e-12;
        }
        if !finite {
            return Err(InputError::NonFinite("J_h"));
        }
        if !s.g_hat.as_slice().iter().all(|x| x.is_finite()) {
            return Err(InputError::NonFinite("g_hat"));
        }
        if !structured {
            return Err(InputError::JacobianStructure);
        }
        Ok(())
    }

    /// The contact frames C_i of this tick into `R_pc` on this tick's reference axes
    /// ([`TangentRule::axes`]).
    fn contact_frames(
        &mut self,
        s: &GraspSample<'_>,
        axes: &TangentAxes,
    ) -> Result<(), InputError> {
        for i in 0..self.n {
            self.R_pc[i] = contact_frame_on(
                &s.p_t[i],
                &s.p_c[i],
                self.radius,
                self.radius_tol,
                &self.rule,
                axes,
            )?;
        }
        Ok(())
    }

    /// One control tick on a grasp sample, advancing `st`. Never panics;
    /// allocation-free (clarabel's own internal bookkeeping aside, see the crate
    /// docs). `st` must fit the law ([`ControllerState::validate`]); a state of the
    /// wrong size gives the safe output with `InvalidInput(Length)`.
    pub fn step(&mut self, st: &mut ControllerState, s: &GraspSample<'_>) -> &TickOutput {
        let start = Instant::now();
        if st.u_last.len() != self.m || st.g_last.len() != self.m {
            let got = st.u_last.len();
            st.u_last.resize(self.m, 0.0);
            st.g_last.resize(self.m, 0.0);
            return self.reject(
                st,
                InputError::Length {
                    what: "controller state torques",
                    expected: self.m,
                    got,
                },
            );
        }
        if let Err(e) = self.validate(s) {
            return self.reject(st, e);
        }
        // The task frame (6), (7), computed once: its ρ_z, ρ_y are the tangent rule's
        // axes under `TangentReference::TaskNormal`. Under `Palm` a contact-frame error
        // is reported before a task-frame error, as always.
        let tf = task_frame(s.p_t);
        let axes = match (self.rule.reference, &tf) {
            (TangentReference::Palm, _) => self.palm_axes,
            (TangentReference::TaskNormal, Ok(tf)) => TangentAxes::of_task_frame(tf),
            (TangentReference::TaskNormal, Err(e)) => return self.reject(st, *e),
        };
        if let Err(e) = self.contact_frames(s, &axes) {
            return self.reject(st, e);
        }
        let tf = match tf {
            Ok(tf) => tf,
            Err(e) => return self.reject(st, e),
        };
        let x = tf.x();
        let r = Vector6::from(*st.reference.get_or_insert(x.into()));
        let mut e = x - r;
        for k in 3..6 {
            e[k] = wrap_angle(e[k]);
        }
        let u_m = self.pid.step_with(&mut st.pid, &e);
        st.g_last.copy_from_slice(s.g_hat.as_slice());
        st.have_g_last = true;
        let out = &mut self.out;
        out.x = x;
        out.r = r;
        out.e = e;
        out.u_m = u_m;
        let mut diag = Diagnostics::default();

        let status = match self.law {
            LawKind::ConventionalCentroid => {
                // (11): f_c = (PᵀĜ)† u_m + u_f, u_f from (13)
                manipulation_matrix(s.p_c, &tf.p_a, &tf.gamma, &self.ident, &mut self.W);
                pinv_apply(&self.W, &u_m, &mut out.f_c);
                centroid_squeeze_add(s.p_c, self.kf, &mut out.f_c);
                for i in 0..self.n {
                    let f = out.f_c.fixed_rows::<3>(3 * i).into_owned();
                    out.z
                        .fixed_rows_mut::<3>(3 * i)
                        .copy_from(&(self.R_pc[i].transpose() * f));
                }
                // torque u = Ĵ_hᵀ f_c + ĝ
                s.J_h.tr_mul_to(&out.f_c, &mut out.u);
                out.u += s.g_hat;
                let mut res: f64 = 0.0;
                for k in 0..6 {
                    let mut acc = -u_m[k];
                    for c in 0..3 * self.n {
                        acc += self.W[(k, c)] * out.f_c[c];
                    }
                    res = res.max(acc.abs());
                }
                diag.wrench_residual = res;
                diag.margin_used = f64::NAN;
                TickStatus::Solved
            }
            LawKind::ConventionalGfo | LawKind::Proposed => {
                let Some(qp) = self.qp.as_mut() else {
                    return self.reject(st, InputError::HandModel);
                };
                manipulation_matrix(s.p_c, &tf.p_a, &tf.gamma, &self.R_pc, &mut self.W);
                // the active set of the previous tick is state: in, solve, out
                qp.set_warm_start(st.qp_warm);
                let rep = qp.solve(&self.W, &self.R_pc, s.J_h, s.g_hat, &u_m);
                st.qp_warm = *qp.warm_start();
                diag.qp = Some(rep);
                diag.qp_iterations = rep.iterations + rep.soft_iterations;
                diag.qp_solve_time_s = rep.solve_time_s;
                diag.wrench_residual = rep.wrench_residual;
                diag.margin_used = rep.margin_used;
                match rep.status {
                    QpStatus::Failed(f) => TickStatus::SolverFailed(f),
                    st => {
                        out.z.copy_from(qp.z());
                        for i in 0..self.n {
                            let zi = out.z.fixed_rows::<3>(3 * i).into_owned();
                            out.f_c
                                .fixed_rows_mut::<3>(3 * i)
                                .copy_from(&(self.R_pc[i] * zi));
                        }
                        // (19): u = Ĵ_hᵀ R_pc z + ĝ
                        s.J_h.tr_mul_to(&out.f_c, &mut out.u);
                        out.u += s.g_hat;
                        match st {
                            QpStatus::Solved => TickStatus::Solved,
                            QpStatus::WrenchRelaxed => TickStatus::WrenchRelaxed,
                            _ => TickStatus::MarginRelaxed,
                        }
                    }
                }
            }
        };

        if status.is_law_output() {
            let out = &mut self.out;
            let mut sat = false;
            for j in 0..self.m {
                let c = out.u[j].clamp(self.tau_min[j], self.tau_max[j]);
                // the QP's box holds to its tolerance; only count real clamping
                if (c - out.u[j]).abs() > 1e-9 * (1.0 + c.abs()) {
                    sat = true;
                }
                out.u[j] = c;
            }
            diag.saturated = sat;
            let mut beta: f64 = 0.0;
            for i in 0..self.n {
                beta = beta.max(required_friction(
                    &out.z.fixed_rows::<3>(3 * i).into_owned(),
                ));
            }
            diag.max_required_friction = beta;
            st.u_last.copy_from_slice(out.u.as_slice());
            st.safe_run = 0;
        } else {
            self.emit_safe(st, true);
        }
        self.out.status = status;
        diag.tick_time_s = start.elapsed().as_secs_f64();
        self.out.diagnostics = diag;
        &self.out
    }
}

/// Safe ticks in a row that `SafeOutput::HoldLast` may hold the last torque for.
fn hold_limit_ticks(max_s: f64, ts: f64) -> u64 {
    if max_s.is_infinite() {
        u64::MAX
    } else {
        (max_s / ts + 1e-9).floor() as u64
    }
}

/// Applies the Moore–Penrose pseudo-inverse of a wide A (6 × k, (11)'s PᵀĜ):
/// f = A† u = Aᵀ (A Aᵀ)† u, with (A Aᵀ)† from the symmetric eigen-decomposition
/// (eigenvalues below 1e-12 λ_max are treated as zero). Allocation-free.
pub fn pinv_apply(A: &DMatrix<f64>, u: &Vector6<f64>, f: &mut DVector<f64>) {
    let k = A.ncols();
    let mut M = Matrix6::zeros();
    for a in 0..6 {
        for b in a..6 {
            let mut acc = 0.0;
            for c in 0..k {
                acc += A[(a, c)] * A[(b, c)];
            }
            M[(a, b)] = acc;
            M[(b, a)] = acc;
        }
    }
    let eig = M.symmetric_eigen();
    let lmax = eig.eigenvalues.amax();
    let mut y = Vector6::zeros();
    if lmax > 0.0 && lmax.is_finite() {
        for i in 0..6 {
            let l = eig.eigenvalues[i];
            if l > 1e-12 * lmax {
                let v = eig.eigenvectors.column(i);
                y += v * (v.dot(u) / l);
            }
        }
    }
    for c in 0..k {
        let mut acc = 0.0;
        for a in 0..6 {
            acc += A[(a, c)] * y[a];
        }
        f[c] = acc;
    }
}

/// Centroid squeeze (13): u_f = K_f (p̄_c − p_c1, …, p̄_c − p_cn), p̄_c = (1/n) Σ p_c,i,
/// written into `u_f` (3n).
pub fn centroid_squeeze(p_c: &[Vector3<f64>], kf: f64, u_f: &mut DVector<f64>) {
    u_f.fill(0.0);
    centroid_squeeze_add(p_c, kf, u_f);
}

fn centroid_squeeze_add(p_c: &[Vector3<f64>], kf: f64, f: &mut DVector<f64>) {
    let mut c = Vector3::zeros();
    for p in p_c {
        c += p;
    }
    c /= p_c.len() as f64;
    for (i, p) in p_c.iter().enumerate() {
        let d = (c - p) * kf;
        for k in 0..3 {
            f[3 * i + k] += d[k];
        }
    }
}
