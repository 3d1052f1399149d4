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

/// u_m,k = −K_p e_k − K_i T_s Σ_{j=0..k} e_j − (K_d/T_s)(e_k − e_{k−1})   (12)
///
/// The sum includes the current sample. On the first sample e_{−1} := e_0 (no
/// derivative kick; the paper does not specify it). With an [`IntegralStop`], e_k is
/// not added while inside the bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Pid {
    kp: Matrix6<f64>,
    ki: Matrix6<f64>,
    kd: Matrix6<f64>,
    ts: f64,
    stop: Option<IntegralStop>,
    sum: Vector6<f64>,
    prev: Option<Vector6<f64>>,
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
            sum: Vector6::zeros(),
            prev: None,
        }
    }

    /// One sample of (12) for the error e_k = x_k − r; updates the sum and e_{k−1}.
    pub fn step(&mut self, e: &Vector6<f64>) -> Vector6<f64> {
        let stopped = self.stop.is_some_and(|s| s.inside(e));
        if !stopped {
            self.sum += e;
        }
        let prev = self.prev.unwrap_or(*e);
        self.prev = Some(*e);
        -(self.kp * e) - (self.ki * self.sum) * self.ts - (self.kd * (e - prev)) / self.ts
    }

    /// Σ_{j=0..k} e_j so far (with stopped samples omitted).
    pub fn sum(&self) -> &Vector6<f64> {
        &self.sum
    }

    /// Clears the sum and the previous error.
    pub fn reset(&mut self) {
        self.sum = Vector6::zeros();
        self.prev = None;
    }
}
