//! Discrete manipulation term (12) with the experiments' integral stop (Table II).

use nalgebra::{Matrix6, Vector6};

/// Integral stop of the experiments: the summation in (12) is frozen while
/// ‖(e1, e2, e3)‖∞ ≤ v_p and ‖(e4, e5, e6)‖∞ ≤ v_o.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegralStop {
    /// Position error bound v_p [m] (paper's experiment: 0.005).
    pub v_p: f64,
    /// Orientation error bound v_o [rad] (paper's experiment: 0.07).
    pub v_o: f64,
}

impl IntegralStop {
    /// Whether the error is inside the bounds (summation stopped).
    pub fn inside(&self, e: &Vector6<f64>) -> bool {
        let ep = e.fixed_rows::<3>(0).amax();
        let eo = e.fixed_rows::<3>(3).amax();
        ep <= self.v_p && eo <= self.v_o
    }
}

/// The state of (12) the next sample depends on: Σ e_j so far and e_{k−1}. Plain data
/// (part of [`crate::ControllerState`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PidState {
    /// Σ_{j=0..k} e_j so far (stopped samples omitted).
    pub sum: [f64; 6],
    /// e_{k−1}; `None` before the first sample.
    pub prev: Option<[f64; 6]>,
}

impl PidState {
    /// Clears the sum and the previous error.
    pub fn reset(&mut self) {
        *self = PidState::default();
    }
}

/// u_m,k = −K_p e_k − K_i T_s Σ_{j=0..k} e_j − (K_d/T_s)(e_k − e_{k−1})   (12)
///
/// The sum includes the current sample. On the first sample e_{−1} := e_0 (no
/// derivative kick; the paper does not specify it). With an [`IntegralStop`], e_k is
/// not added while inside the bounds. The gains are constant; the sum and e_{k−1}
/// live in a [`PidState`] passed to [`Pid::step_with`]. [`Pid::step`] uses a state the
/// `Pid` owns (convenience).
#[derive(Debug, Clone, PartialEq)]
pub struct Pid {
    kp: Matrix6<f64>,
    ki: Matrix6<f64>,
    kd: Matrix6<f64>,
    ts: f64,
    stop: Option<IntegralStop>,
    state: PidState,
}

impl Pid {
    /// New PID with zero state. Gains are general 6 × 6 matrices (the paper's are
    /// positive-definite, Table I: multiples of I₆); `ts` > 0 is the sample time.
    pub fn new(
        kp: Matrix6<f64>,
        ki: Matrix6<f64>,
        kd: Matrix6<f64>,
        ts: f64,
        stop: Option<IntegralStop>,
    ) -> Self {
        Self {
            kp,
            ki,
            kd,
            ts,
            stop,
            state: PidState::default(),
        }
    }

    /// One sample of (12) for the error e_k = x_k − r on an external state; updates
    /// the sum and e_{k−1} in `st`.
    pub fn step_with(&self, st: &mut PidState, e: &Vector6<f64>) -> Vector6<f64> {
        let stopped = self.stop.is_some_and(|s| s.inside(e));
        let mut sum = Vector6::from(st.sum);
        if !stopped {
            sum += e;
        }
        st.sum = sum.into();
        let prev = st.prev.map_or(*e, Vector6::from);
        st.prev = Some((*e).into());
        -(self.kp * e) - (self.ki * sum) * self.ts - (self.kd * (e - prev)) / self.ts
    }

    /// One sample of (12) on the `Pid`'s own state.
    pub fn step(&mut self, e: &Vector6<f64>) -> Vector6<f64> {
        let mut st = self.state;
        let u = self.step_with(&mut st, e);
        self.state = st;
        u
    }

    /// Σ_{j=0..k} e_j so far of the own state (with stopped samples omitted).
    pub fn sum(&self) -> Vector6<f64> {
        Vector6::from(self.state.sum)
    }

    /// Clears the own state's sum and previous error.
    pub fn reset(&mut self) {
        self.state.reset();
    }
}
