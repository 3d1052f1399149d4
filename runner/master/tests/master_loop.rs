//! The master loop with a mock controller and a mock hand (no FMU needed):
//! integer tick times, Gauss–Seidel order, N + 1 recorded rows, stop after errors.
#![allow(clippy::unwrap_used)]

use std::cell::RefCell;
use std::rc::Rc;

use grasp_master::{
    Hand, HandDims, Result, RunOptions, RunnerError, SampledController, SensorSample,
    run_closed_loop,
};

const DIMS: HandDims = HandDims {
    n_joints: 2,
    n_contacts: 1,
};

type Log = Rc<RefCell<Vec<String>>>;

/// A plant x' = tau (per joint), stepped exactly.
struct MockHand {
    log: Log,
    x: [f64; 2],
    tau: [f64; 2],
    fail_at_step: Option<usize>,
    steps: usize,
    scales: Option<(String, f64, f64)>,
}

impl Hand for MockHand {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn hand_model_scales(&self) -> Option<(String, f64, f64)> {
        self.scales.clone()
    }
    fn start(&mut self, t0: f64, _t_end: f64) -> Result<()> {
        self.log.borrow_mut().push(format!("hand.start {t0}"));
        Ok(())
    }
    fn read_sensors(&mut self, out: &mut SensorSample) -> Result<()> {
        self.log.borrow_mut().push("hand.read".into());
        out.q.copy_from_slice(&self.x);
        out.contacts_fresh = true;
        Ok(())
    }
    fn apply_torque(&mut self, tau: &[f64]) -> Result<()> {
        self.log.borrow_mut().push(format!("hand.tau {}", tau[0]));
        self.tau.copy_from_slice(tau);
        Ok(())
    }
    fn advance(&mut self, t: f64, h: f64) -> Result<()> {
        self.log.borrow_mut().push(format!("hand.step {t} {h}"));
        if self.fail_at_step == Some(self.steps) {
            return Err(RunnerError::Config("mock failure".into()));
        }
        self.steps += 1;
        for i in 0..2 {
            self.x[i] += h * self.tau[i];
        }
        Ok(())
    }
    fn diagnostic_names(&self) -> Vec<String> {
        vec!["plant.x[0]".into(), "plant.x[1]".into()]
    }
    fn read_diagnostics(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.extend_from_slice(&self.x);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        self.log.borrow_mut().push("hand.stop".into());
        Ok(())
    }
}

/// tau = r − q (a P controller with r = 1).
struct MockController {
    log: Log,
    period: f64,
    ticks: Vec<(u64, f64)>,
    scales: Option<(f64, f64)>,
}

impl SampledController for MockController {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<f64> {
        self.log.borrow_mut().push("ctrl.start".into());
        Ok(self.period)
    }
    fn tick(&mut self, k: u64, t: f64, s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        self.log.borrow_mut().push(format!("ctrl.tick {k}"));
        self.ticks.push((k, t));
        for (ti, qi) in tau.iter_mut().zip(&s.q) {
            *ti = 1.0 - qi;
        }
        Ok(())
    }
    fn advance(&mut self, t: f64, _h: f64) -> Result<()> {
        self.log.borrow_mut().push(format!("ctrl.step {t}"));
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        vec!["controller.k".into()]
    }
    fn hand_model_scales(&self) -> Option<(f64, f64)> {
        self.scales
    }
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.push(self.ticks.len() as f64);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        self.log.borrow_mut().push("ctrl.stop".into());
        Ok(())
    }
}

fn mocks(period: f64, fail_at_step: Option<usize>) -> (MockController, MockHand, Log) {
    let log: Log = Rc::default();
    (
        MockController {
            log: log.clone(),
            period,
            ticks: Vec::new(),
            scales: None,
        },
        MockHand {
            log: log.clone(),
            x: [0.0; 2],
            tau: [0.0; 2],
            fail_at_step,
            steps: 0,
            scales: None,
        },
        log,
    )
}

#[test]
fn ticks_are_integer_multiples_and_coupling_is_gauss_seidel() {
    let (mut c, mut h, log) = mocks(0.003, None);
    let rec = run_closed_loop(
        &mut c,
        &mut h,
        &RunOptions {
            t0: 0.0,
            t_end: 0.03,
        },
    )
    .unwrap();
    // 10 steps, 11 rows (the tick at t_end is recorded, not stepped over)
    assert_eq!(rec.n_rows(), 11);
    assert_eq!(
        rec.columns(),
        ["time", "tick", "controller.k", "plant.x[0]", "plant.x[1]"]
    );
    let time = rec.column("time").unwrap();
    for (k, t) in time.iter().enumerate() {
        assert_eq!(*t, k as f64 * 0.003, "t_k = k*T_s exactly, tick {k}");
    }
    assert_eq!(c.ticks.len(), 11);
    // order within a tick: read → tick → tau → plant step → controller step
    let l = log.borrow();
    assert_eq!(l[0], "ctrl.start");
    assert_eq!(l[1], "hand.start 0");
    assert_eq!(
        &l[2..7],
        [
            "hand.read",
            "ctrl.tick 0",
            "hand.tau 1",
            "hand.step 0 0.003",
            "ctrl.step 0"
        ]
    );
    assert_eq!(l[l.len() - 2..], ["ctrl.stop", "hand.stop"]);
    // Gauss–Seidel: x_{k+1} = x_k + h (1 − x_k), the plant sees tau_k of its own x_k
    let x = rec.column("plant.x[0]").unwrap();
    let mut xe = 0.0;
    for (k, xk) in x.iter().enumerate() {
        assert!((xk - xe).abs() < 1e-15, "tick {k}: {xk} vs {xe}");
        xe += 0.003 * (1.0 - xe);
    }
}

#[test]
fn both_sides_are_stopped_after_an_error() {
    let (mut c, mut h, log) = mocks(0.01, Some(3));
    let r = run_closed_loop(
        &mut c,
        &mut h,
        &RunOptions {
            t0: 0.0,
            t_end: 1.0,
        },
    );
    assert!(matches!(r, Err(RunnerError::Config(_))));
    let l = log.borrow();
    assert!(l.iter().any(|s| s == "ctrl.stop") && l.iter().any(|s| s == "hand.stop"));
}

#[test]
fn paper_grid_gives_5001_rows() {
    let (mut c, mut h, _) = mocks(0.003, None);
    let rec = run_closed_loop(
        &mut c,
        &mut h,
        &RunOptions {
            t0: 0.0,
            t_end: 15.0,
        },
    )
    .unwrap();
    assert_eq!(rec.n_rows(), 5001);
    let t = rec.column("time").unwrap();
    assert!((t[5000] - 15.0).abs() < 1e-12);
}

/// The scale check runs before the first tick: equal scales pass, different ones
/// and a side that does not know its scales (the check cannot run) are errors that
/// say so, with no row recorded and both sides stopped; neither side knowing
/// scales (no hand model) has nothing to compare.
#[test]
fn the_scale_check_is_never_skipped() {
    let hand_scales = Some(("scenario s".to_owned(), 10.0, 10.0));
    let opts = RunOptions {
        t0: 0.0,
        t_end: 0.03,
    };
    for (c_scales, h_scales, expect) in [
        (None, None, None),
        (Some((10.0, 10.0)), hand_scales.clone(), None),
        (
            Some((1.0, 10.0)),
            hand_scales.clone(),
            Some("scale mismatch"),
        ),
        (
            Some((10.0, 1.0)),
            hand_scales.clone(),
            Some("scale mismatch"),
        ),
        (Some((10.0, 10.0)), None, Some("cannot run")),
        (None, hand_scales.clone(), Some("cannot run")),
    ] {
        let (mut c, mut h, log) = mocks(0.003, None);
        c.scales = c_scales;
        h.scales = h_scales.clone();
        let r = run_closed_loop(&mut c, &mut h, &opts);
        match expect {
            None => assert_eq!(r.expect("no mismatch").n_rows(), 11),
            Some(what) => {
                let e = r.expect_err("refused").to_string();
                assert!(e.contains(what), "{c_scales:?} {h_scales:?}: {e}");
                assert!(c.ticks.is_empty(), "a tick ran");
                let log = log.borrow();
                assert!(log.contains(&"ctrl.stop".to_owned()), "{log:?}");
            }
        }
    }
}
