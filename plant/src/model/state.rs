//! The plant's mutable state ([`PlantState`], plain data), the per-step input and
//! report ([`PlantInput`], [`StepInfo`]), the step's buffers ([`PlantWorkspace`]), the
//! checks of a state against its model, and the layout of the flat ODE vector x
//! (`pack`, `unpack`; see the module documentation of [`crate::model`]).

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

use super::PlantModel;
use super::config::finite3;
use crate::PlantError;
use crate::contact::{ContactReport, Mode};
use crate::hand::HandScratch;
use crate::object::ObjectState;

/// Per-step input: joint torques u of (2), held over the step, plus an extra wrench on
/// the object (in P, at the centre of mass) on top of the schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantInput {
    pub u_Nm: Vec<f64>,
    pub w_extra_P: Vector6<f64>,
}

impl PlantInput {
    pub fn zeros(m: usize) -> Self {
        Self {
            u_Nm: vec![0.0; m],
            w_extra_P: Vector6::zeros(),
        }
    }
}

/// Per-contact persistent state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ContactState {
    /// Tangential anchor (elastic tangential displacement finger vs object) in O [m].
    pub anchor_O_m: Vector3<f64>,
    pub mode: Mode,
}

/// Persistent state of one support-plane point ([`super::SupportPlane`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct SupportContactState {
    /// Tangential anchor (elastic tangential displacement plane vs object point) in P
    /// [m].
    pub anchor_P_m: Vector3<f64>,
    pub mode: Mode,
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    pub substeps: usize,
    pub rejected: usize,
    /// 0: the step went as configured; otherwise the substep count was multiplied by
    /// this factor after the configured one diverged ([`super::DIVERGENCE_REFINEMENTS`]).
    pub refined: usize,
}

/// The mutable plant state: plain data (serde), everything the next step depends on
/// and nothing else. The per-step buffers are a separate [`PlantWorkspace`] that the
/// caller keeps beside the state and lends to [`PlantModel::step`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantState {
    pub t_s: f64,
    /// Actuated joint angles [rad].
    pub q: Vec<f64>,
    /// Joint velocities [rad/s].
    pub qd: Vec<f64>,
    pub object: ObjectState,
    pub contacts: Vec<ContactState>,
    /// Contact reports at `t_s` (updated by `step` and [`PlantModel::refresh`]).
    pub reports: Vec<ContactReport>,
    /// Tactile noise generator state.
    pub rng: u64,
    /// The adaptive integrators' step size carried from step to step: DP45's last
    /// accepted step, the trapezoidal method's proposed substep.
    pub dp45_h_s: f64,
    /// The support plane's points (empty without a plane).
    #[serde(default)]
    pub support: Vec<SupportContactState>,
}

/// Per-step scratch of the plant: buffers only, sized for one model
/// ([`PlantModel::workspace`]), kept by the caller beside its [`PlantState`]s and lent
/// to [`PlantModel::step`], [`PlantModel::refresh`] and the hand queries. No value
/// survives a call except a cache of the hand kinematics keyed by the bits of q (a
/// pure function of q, so reusing it changes nothing): one workspace may serve any
/// number of states of its model, in any order, with bit-identical results.
#[derive(Debug, Clone, Default)]
pub struct PlantWorkspace {
    /// The model whose sizes and hand this workspace has (0: none yet).
    pub(super) model_id: u64,
    pub(super) es: EvalScratch,
    pub(super) x: Vec<f64>,
    pub(super) tmp: Vec<f64>,
    pub(super) k: [Vec<f64>; 7],
    pub(super) y: Vec<f64>,
    pub(super) reports: Vec<ContactReport>,
    pub(super) ros2: crate::rosenbrock::Ros2Scratch,
    /// The contact and support-point modes at the start of a trapezoidal pair
    /// (restored when the pair is rejected).
    pub(super) saved_modes: Vec<Mode>,
}

/// What one right-hand side evaluation writes besides the derivative: the hand's
/// scratch, the joint torques u − τ_c and the contact modes it decides.
#[derive(Debug, Clone, Default)]
pub(super) struct EvalScratch {
    pub(super) hs: HandScratch,
    pub(super) tau: Vec<f64>,
    pub(super) modes: Vec<Mode>,
    /// The support plane's point modes.
    pub(super) sup_modes: Vec<Mode>,
}

impl PlantModel {
    pub(super) fn nx(&self) -> usize {
        2 * self.m + 13 + 3 * self.n + 3 * self.sup_pts_O.len()
    }

    /// Index of the first support anchor in x.
    pub(super) fn support_index(&self) -> usize {
        2 * self.m + 13 + 3 * self.n
    }

    /// A state at time 0 with the given joint state and object state; anchors zero;
    /// reports computed. Validates lengths and finiteness.
    pub fn initial_state(
        &self,
        q: &[f64],
        qd: &[f64],
        object: ObjectState,
    ) -> Result<PlantState, PlantError> {
        let m = self.m;
        let mut st = PlantState {
            t_s: 0.0,
            q: vec![0.0; m],
            qd: vec![0.0; m],
            object,
            contacts: vec![ContactState::default(); self.n],
            reports: vec![ContactReport::default(); self.n],
            rng: self.cfg.tactile.seed,
            dp45_h_s: 1e-4,
            support: vec![SupportContactState::default(); self.sup_pts_O.len()],
        };
        self.check_vec("q", q)?;
        self.check_vec("qd", qd)?;
        st.q.copy_from_slice(q);
        st.qd.copy_from_slice(qd);
        Self::check_object(&object)?;
        self.refresh(&mut st, &mut self.workspace())?;
        Ok(st)
    }

    /// A workspace of the right sizes for this model.
    pub fn workspace(&self) -> PlantWorkspace {
        let nx = self.nx();
        PlantWorkspace {
            model_id: self.id,
            es: EvalScratch {
                hs: HandScratch::new(&self.hand),
                tau: vec![0.0; self.m],
                modes: vec![Mode::Open; self.n],
                sup_modes: vec![Mode::Open; self.sup_pts_O.len()],
            },
            x: vec![0.0; nx],
            tmp: vec![0.0; nx],
            k: std::array::from_fn(|_| vec![0.0; nx]),
            y: vec![0.0; nx],
            reports: vec![ContactReport::default(); self.n],
            ros2: crate::rosenbrock::Ros2Scratch::new(self.n),
            saved_modes: vec![Mode::Open; self.n + self.sup_pts_O.len()],
        }
    }

    /// Re-sizes a workspace that does not fit this model (a default one, or one of
    /// another model); allocation only then.
    pub(super) fn ensure_workspace(&self, ws: &mut PlantWorkspace) {
        if !self.fits(ws) {
            *ws = self.workspace();
        }
    }

    /// Whether `ws` was made by this model (or a clone of it): its sizes and hand.
    pub(super) fn fits(&self, ws: &PlantWorkspace) -> bool {
        ws.model_id == self.id
    }

    /// Checks that a state (e.g. a de-serialised one) fits this model: sizes of the
    /// joint, contact and report vectors, finite joint and object states.
    pub fn check_state(&self, st: &PlantState) -> Result<(), PlantError> {
        for (what, got) in [
            ("state.contacts", st.contacts.len()),
            ("state.reports", st.reports.len()),
            ("state.support", st.support.len()),
        ] {
            let expected = if what == "state.support" {
                self.sup_pts_O.len()
            } else {
                self.n
            };
            if got != expected {
                return Err(PlantError::Length {
                    what,
                    expected,
                    got,
                });
            }
        }
        if st.support.iter().any(|c| !finite3(&c.anchor_P_m)) {
            return Err(PlantError::NonFinite("state.support anchors".into()));
        }
        self.check_vec("state.q", &st.q)?;
        self.check_vec("state.qd", &st.qd)?;
        Self::check_object(&st.object)?;
        if !st.t_s.is_finite() {
            return Err(PlantError::NonFinite("state.t_s".into()));
        }
        Ok(())
    }

    pub(super) fn check_vec(&self, what: &'static str, v: &[f64]) -> Result<(), PlantError> {
        if v.len() != self.m {
            return Err(PlantError::Length {
                what,
                expected: self.m,
                got: v.len(),
            });
        }
        if let Some(j) = v.iter().position(|x| !x.is_finite()) {
            return Err(PlantError::NonFinite(format!("{what}[{j}]")));
        }
        Ok(())
    }

    pub(super) fn check_object(o: &ObjectState) -> Result<(), PlantError> {
        let ok = finite3(&o.p_P_m)
            && finite3(&o.v_P_m_per_s)
            && finite3(&o.w_P_rad_per_s)
            && o.q_PO.coords.iter().all(|v| v.is_finite());
        if ok {
            Ok(())
        } else {
            Err(PlantError::NonFinite("object state".into()))
        }
    }

    pub(super) fn pack(&self, st: &PlantState, x: &mut [f64]) {
        let m = self.m;
        x[..m].copy_from_slice(&st.q);
        x[m..2 * m].copy_from_slice(&st.qd);
        let o = &st.object;
        let b = 2 * m;
        x[b..b + 3].copy_from_slice(o.p_P_m.as_slice());
        let qc = o.q_PO.quaternion();
        x[b + 3] = qc.w;
        x[b + 4] = qc.i;
        x[b + 5] = qc.j;
        x[b + 6] = qc.k;
        x[b + 7..b + 10].copy_from_slice(o.v_P_m_per_s.as_slice());
        x[b + 10..b + 13].copy_from_slice(o.w_P_rad_per_s.as_slice());
        for (i, c) in st.contacts.iter().enumerate() {
            x[b + 13 + 3 * i..b + 16 + 3 * i].copy_from_slice(c.anchor_O_m.as_slice());
        }
        let sb = self.support_index();
        for (j, c) in st.support.iter().enumerate() {
            x[sb + 3 * j..sb + 3 * j + 3].copy_from_slice(c.anchor_P_m.as_slice());
        }
    }

    pub(super) fn unpack(&self, x: &[f64], st: &mut PlantState) {
        let m = self.m;
        st.q.copy_from_slice(&x[..m]);
        st.qd.copy_from_slice(&x[m..2 * m]);
        let b = 2 * m;
        let o = &mut st.object;
        o.p_P_m = Vector3::from_column_slice(&x[b..b + 3]);
        o.q_PO =
            UnitQuaternion::new_normalize(Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]));
        o.v_P_m_per_s = Vector3::from_column_slice(&x[b + 7..b + 10]);
        o.w_P_rad_per_s = Vector3::from_column_slice(&x[b + 10..b + 13]);
        for (i, c) in st.contacts.iter_mut().enumerate() {
            c.anchor_O_m = Vector3::from_column_slice(&x[b + 13 + 3 * i..b + 16 + 3 * i]);
        }
        let sb = self.support_index();
        for (j, c) in st.support.iter_mut().enumerate() {
            c.anchor_P_m = Vector3::from_column_slice(&x[sb + 3 * j..sb + 3 * j + 3]);
        }
    }

    /// Copies the contact and support modes of `st` into the evaluation scratch.
    pub(super) fn modes_in(&self, st: &PlantState, es: &mut EvalScratch) {
        for i in 0..self.n {
            es.modes[i] = st.contacts[i].mode;
        }
        for (m, c) in es.sup_modes.iter_mut().zip(&st.support) {
            *m = c.mode;
        }
    }

    /// Copies the modes the evaluation decided into `st`.
    pub(super) fn modes_out(&self, es: &EvalScratch, st: &mut PlantState) {
        for i in 0..self.n {
            st.contacts[i].mode = es.modes[i];
        }
        for (c, m) in st.support.iter_mut().zip(&es.sup_modes) {
            c.mode = *m;
        }
    }
}
