//! The thin hand-model layer: sensors → kinematics → [`ControlCore`].

use hand_model::{HandModel, HandSensors};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};

use crate::error::{InputError, ParamError};
use crate::law::{ControlCore, ControllerState, GraspSample, TickOutput};
use crate::params::ControllerParams;

/// Largest |p_fc| component [m] looked at: no fingertip is a kilometre wide.
const P_FC_MAX_M: f64 = 1.0e3;

/// The blind-grasping controller on the hand model's estimates (Ĵ_h, ĝ).
///
/// Per tick: validate the sensors, forward kinematics, contact points
/// p_c,i = p_f,i + R_f,i p_fc,i, Ĵ_h at the contact points, ĝ(q, g·n_g), then the law.
pub struct Controller {
    hand: HandModel,
    core: ControlCore,
    limits: Vec<(f64, f64)>,
    joint_tol: f64,
    gravity: f64,
    p_t: Vec<Vector3<f64>>,
    p_c: Vec<Vector3<f64>>,
    J_h: DMatrix<f64>,
    g: DVector<f64>,
}

impl std::fmt::Debug for Controller {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Controller")
            .field("core", &self.core)
            .finish_non_exhaustive()
    }
}

impl Controller {
    /// Builds the controller for a hand model (the controller's estimate) and validated
    /// parameters. n = `hand.n_fingers()` ≥ 3 and m = `hand.n_joints()` = 3n.
    pub fn new(hand: HandModel, params: ControllerParams) -> Result<Self, ParamError> {
        let n = hand.n_fingers();
        let m = hand.n_joints();
        if m != 3 * n {
            return Err(ParamError::Size(format!(
                "hand has n = {n}, m = {m}; need m = 3n"
            )));
        }
        // Ĵ_h is block diagonal: joint j only moves the contact of its own finger
        let mut mask = DMatrix::from_element(3 * n, m, false);
        for j in 0..m {
            let i = hand.finger_of_joint(j);
            if i >= n {
                return Err(ParamError::Size(format!(
                    "joint {j} maps to finger {i} ≥ n"
                )));
            }
            for k in 0..3 {
                mask[(3 * i + k, j)] = true;
            }
        }
        let core = ControlCore::new(&params, n, m, Some(mask), hand.fingertip_radius())?;
        let limits = hand.joint_limits().to_vec();
        if limits.len() != m {
            return Err(ParamError::Size(format!(
                "hand reports {} joint limits for m = {m}",
                limits.len()
            )));
        }
        Ok(Self {
            core,
            limits,
            joint_tol: params.joint_limit_tol,
            gravity: params.gravity,
            p_t: vec![Vector3::zeros(); n],
            p_c: vec![Vector3::zeros(); n],
            J_h: DMatrix::zeros(3 * n, m),
            g: DVector::zeros(m),
            hand,
        })
    }

    /// The law without the hand layer.
    pub fn core(&self) -> &ControlCore {
        &self.core
    }
    /// Mutable access to the law (reference, reset).
    pub fn core_mut(&mut self) -> &mut ControlCore {
        &mut self.core
    }
    /// The hand model (the controller's estimate).
    pub fn hand(&self) -> &HandModel {
        &self.hand
    }
    /// Sets the set-point r = (p_a, γ_a).
    pub fn set_reference(&mut self, r: Vector6<f64>) -> Result<(), ParamError> {
        self.core.set_reference(r)
    }
    /// The last output.
    pub fn output(&self) -> &TickOutput {
        self.core.output()
    }
    /// The state the next tick depends on (plain data; see [`ControllerState`]).
    pub fn state(&self) -> &ControllerState {
        self.core.state()
    }
    /// Replaces the controller's own state (checked against the law's size).
    pub fn set_state(&mut self, st: &ControllerState) -> Result<(), ParamError> {
        self.core.set_state(st)
    }
    /// The state before the first tick.
    pub fn initial_state(&self) -> ControllerState {
        self.core.law().initial_state()
    }

    fn prepare(&mut self, s: &HandSensors) -> Result<(), InputError> {
        let (n, m) = (self.core.n(), self.core.m());
        let len = |what, expected: usize, got: usize| {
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
        len("q", m, s.q.len())?;
        len("p_fc_F", n, s.p_fc_F.len())?;
        len("contact_valid", n, s.contact_valid.len())?;
        if !s.q.iter().all(|v| v.is_finite()) {
            return Err(InputError::NonFinite("q"));
        }
        for (j, (&q, &(lo, hi))) in s.q.iter().zip(&self.limits).enumerate() {
            if q < lo - self.joint_tol || q > hi + self.joint_tol {
                return Err(InputError::JointOutOfRange(j));
            }
        }
        if let Some(i) = s.contact_valid.iter().position(|v| !v) {
            return Err(InputError::ContactInvalid(i));
        }
        if !s.p_fc_F.iter().all(|p| p.iter().all(|v| v.is_finite())) {
            return Err(InputError::NonFinite("p_fc_F"));
        }
        // A finite contact point far off any fingertip (1e300) is off the
        // hemisphere; caught here, before the transforms overflow.
        if s.p_fc_F
            .iter()
            .any(|p| p.iter().any(|v| v.abs() > P_FC_MAX_M))
        {
            return Err(InputError::ContactOffFingertip);
        }
        let ng = s.n_g_P;
        let ngn = ng.norm();
        if !ngn.is_finite() || ngn < 1e-9 {
            return Err(InputError::GravityDirection);
        }
        // one pass over the fingers: p_t, p_c, Ĵ_h and ĝ(q, g·n_g)
        let g_P = ng * (self.gravity / ngn);
        self.hand
            .contact_kinematics(
                s.q.as_slice(),
                &s.p_fc_F,
                &g_P,
                &mut self.p_t,
                &mut self.p_c,
                &mut self.J_h,
                &mut self.g,
            )
            .map_err(|_| InputError::HandModel)?;
        Ok(())
    }

    /// One control tick. Always returns an output; check `status` (see
    /// [`crate::TickStatus`]). Invalid sensors give `InvalidInput` and the safe output.
    pub fn tick(&mut self, sensors: &HandSensors) -> &TickOutput {
        if let Err(e) = self.prepare(sensors) {
            return self.core.reject(e);
        }
        let sample = GraspSample {
            p_t: &self.p_t,
            p_c: &self.p_c,
            J_h: &self.J_h,
            g_hat: &self.g,
        };
        self.core.step(&sample)
    }

    /// Rejects a tick on an external state `st` with `err`: the safe output.
    pub fn reject_with(&mut self, st: &mut ControllerState, err: InputError) -> &TickOutput {
        self.core.parts_mut().0.reject(st, err)
    }

    /// One control tick on an external state `st` (the controller's own state is not
    /// touched): the form for a host that saves and restores the state itself.
    pub fn tick_with(&mut self, st: &mut ControllerState, sensors: &HandSensors) -> &TickOutput {
        if let Err(e) = self.prepare(sensors) {
            return self.core.parts_mut().0.reject(st, e);
        }
        let sample = GraspSample {
            p_t: &self.p_t,
            p_c: &self.p_c,
            J_h: &self.J_h,
            g_hat: &self.g,
        };
        let (law, _) = self.core.parts_mut();
        law.step(st, &sample)
    }
}
