//! Tests of the slip metric (`slip.rs`): graded counts, tension, Theorem 2's
//! pairs, the stability check.
#![allow(clippy::unwrap_used)]
use super::*;

const TS: f64 = 0.003;

/// A one-contact recording: β, the planned and the actual force per row, with
/// the other signals (valid, task error, status) given per row.
struct Rows {
    cols: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Rows {
    fn new() -> Self {
        let mut cols = vec!["time".to_owned(), "controller.solver_status".to_owned()];
        for i in 0..6 {
            cols.push(format!("controller.task_error[{i}]"));
        }
        for i in 0..3 {
            cols.push(format!("controller.planned_contact_forces[{i}]"));
        }
        cols.push("plant.contact_valid[0]".to_owned());
        for i in 0..3 {
            cols.push(format!("plant.contact_force[{i}]"));
        }
        cols.push("plant.required_friction[0]".to_owned());
        Self {
            cols,
            rows: Vec::new(),
        }
    }
    /// One row: plan z, force f, β computed from f (as the plant does).
    fn push(&mut self, z: [f64; 3], f: [f64; 3], valid: bool, ep: f64, status: f64) {
        let beta = if f[2] <= 0.0 {
            if f[0].hypot(f[1]) > 0.0 {
                f64::INFINITY
            } else {
                0.0
            }
        } else {
            f[0].hypot(f[1]) / f[2]
        };
        self.push_beta(z, f, beta, valid, ep, status);
    }
    fn push_beta(
        &mut self,
        z: [f64; 3],
        f: [f64; 3],
        beta: f64,
        valid: bool,
        ep: f64,
        status: f64,
    ) {
        let k = self.rows.len();
        let mut r = vec![k as f64 * TS, status, ep, 0.0, 0.0, 0.0, 0.0, 0.0];
        r.extend(z);
        r.push(if valid { 1.0 } else { 0.0 });
        r.extend(f);
        r.push(beta);
        self.rows.push(r);
    }
    fn rec(&self) -> Recording {
        let mut r = Recording::new(self.cols.clone(), self.rows.len());
        for row in &self.rows {
            r.push_row(row).unwrap();
        }
        r
    }
}

/// The one-pass check of a row for non-finite values: a NaN or an infinity
/// outside β is named, an infinite β (tension) is not, and finite values whose
/// sum overflows are not mistaken for one.
#[test]
fn a_non_finite_value_is_named_and_an_overflowing_sum_is_not() {
    let ok = |r: &Rows| SlipReport::from_recording(&r.rec(), 0.9, None).unwrap();
    let z = [0.1, 0.0, 1.0];
    let mut r = Rows::new();
    for _ in 0..9 {
        r.push(z, [0.1, 0.0, 1.0], true, 0.0, 0.0);
    }
    assert!(ok(&r).bounded, "{}", ok(&r).unbounded_why);
    let mut huge = r.rows.clone();
    r.push(z, [f64::MAX, f64::MAX, 1.0], true, 0.0, 0.0);
    r.push(z, [0.1, -0.0, -1.0], true, 0.0, 0.0); // tension: beta = inf
    let rep = ok(&r);
    assert!(rep.bounded, "{}", rep.unbounded_why);
    huge.push(r.rows[9].clone());
    huge[9][13] = f64::NAN; // plant.contact_force[1]
    r.rows = huge;
    let rep = ok(&r);
    assert!(!rep.bounded);
    assert!(
        rep.unbounded_why
            .contains("plant.contact_force[1] not finite at t = 0.027 s"),
        "{}",
        rep.unbounded_why
    );
    assert!((finite_sum(&[1.0, 2.0, 3.0, 4.0, 5.0]) - 15.0).abs() == 0.0);
}

fn proposed(mu_hat: f64, eps: f64) -> ControllerFriction {
    ControllerFriction {
        mu_hat,
        rolling_angle: 0.0,
        epsilon: Some(eps),
    }
}

#[test]
fn the_tolerance_separates_the_pyramid_edge_from_real_excess() {
    let mu = 0.9;
    for (factor, above) in [(1.0 + 5e-4, false), (1.002, true)] {
        let mut r = Rows::new();
        // f on the pyramid edge of mu: |f_t| = beta f_n
        let fn_ = 2.0;
        let ft = factor * mu * fn_;
        for _ in 0..4 {
            r.push(
                [0.0, 0.0, 1.0],
                [ft / 2f64.sqrt(), ft / 2f64.sqrt(), fn_],
                true,
                0.0,
                0.0,
            );
        }
        let s = SlipReport::from_recording(&r.rec(), mu, None).unwrap();
        let c = &s.contacts[0];
        assert_eq!(c.above_ticks, if above { 4 } else { 0 }, "factor {factor}");
        assert_eq!(s.slipped(), above, "factor {factor}");
        // with no tolerance both are above
        assert!(
            (c.time_above_mu_raw - 4.0 * TS).abs() < 1e-12,
            "{}",
            c.time_above_mu_raw
        );
        // graded: 1.002 mu is above 1.001 mu, below 1.01 mu
        assert_eq!(c.time_above_graded[0] > 0.0, above);
        assert_eq!(c.time_above_graded[1], 0.0);
        let ex = c.max_excess.unwrap();
        assert!((ex - (factor - 1.0) * mu).abs() < 1e-12, "{ex}");
    }
}

#[test]
fn tension_is_counted_apart_and_is_slip_but_not_instability() {
    let mu = 0.9;
    let mut r = Rows::new();
    // 1 s + of rows (stable window), one tension tick in the middle
    let n = 800;
    for k in 0..n {
        let f = if k == 400 {
            [0.1, 0.0, -0.5]
        } else {
            [0.1, 0.0, 1.0]
        };
        r.push(
            [0.0, 0.0, 1.0],
            f,
            true,
            1e-3 * (-(k as f64) * TS).exp(),
            0.0,
        );
    }
    let s = SlipReport::from_recording(&r.rec(), mu, None).unwrap();
    let c = &s.contacts[0];
    assert_eq!(c.max_beta, f64::INFINITY);
    assert_eq!(c.tension_ticks, 1);
    assert_eq!(c.above_ticks, 0, "tension is not in the above-mu count");
    assert_eq!(c.time_above_graded, [0.0; 3]);
    assert_eq!(c.time_above_mu_raw, 0.0);
    assert_eq!(c.first_tension, Some(400.0 * TS));
    assert!(s.slipped(), "tension fails the no-slip criterion");
    assert!((s.time_above_mu_any - TS).abs() < 1e-12);
    assert!(s.bounded, "{}", s.unbounded_why);
    assert!(s.stable(true));
    assert!(
        !s.stable(false),
        "a run that did not complete is not stable"
    );
}

#[test]
fn a_growing_error_or_a_nan_signal_or_a_lost_contact_is_not_stable() {
    let mk = |ep: &dyn Fn(usize) -> f64, lose_last: bool, nan_at: Option<usize>| {
        let mut r = Rows::new();
        let n = 1000;
        for k in 0..n {
            let mut f = [0.1, 0.0, 1.0];
            if nan_at == Some(k) {
                f[0] = f64::NAN;
            }
            r.push([0.0, 0.0, 1.0], f, !(lose_last && k == n - 1), ep(k), 0.0);
        }
        SlipReport::from_recording(&r.rec(), 0.9, None).unwrap()
    };
    let steady = mk(&|_| 2e-3, false, None);
    assert!(steady.bounded, "{}", steady.unbounded_why);
    // an error that starts at zero and settles (the rotate task) is bounded
    let settling = mk(&|k| 6e-3 * (1.0 - (-(k as f64) / 100.0).exp()), false, None);
    assert!(settling.bounded, "{}", settling.unbounded_why);
    let growing = mk(&|k| 2e-3 * (1.0 + k as f64 / 100.0), false, None);
    assert!(!growing.bounded);
    assert!(
        growing.unbounded_why.contains("e_p"),
        "{}",
        growing.unbounded_why
    );
    // small errors under the floor are fine even when they grow
    let tiny = mk(&|k| 1e-6 * (1.0 + k as f64 / 100.0), false, None);
    assert!(tiny.bounded, "{}", tiny.unbounded_why);
    let lost = mk(&|_| 2e-3, true, None);
    assert!(!lost.bounded && lost.unbounded_why.contains("invalid at the end"));
    let nan = mk(&|_| 2e-3, false, Some(10));
    assert!(!nan.bounded && nan.unbounded_why.contains("plant.contact_force[0]"));
    // beta NaN / inf is not a signal of the check
    let mut r = Rows::new();
    for k in 0..10 {
        r.push_beta(
            [0.0, 0.0, 1.0],
            [0.0, 0.0, 1.0],
            if k == 3 { f64::NAN } else { 0.0 },
            true,
            0.0,
            0.0,
        );
    }
    let s = SlipReport::from_recording(&r.rec(), 0.9, None).unwrap();
    assert!(s.bounded, "{}", s.unbounded_why);
    assert_eq!(s.contacts[0].nan_ticks, 1);
}

#[test]
fn eps0_of_a_constructed_plan_and_force_pair_is_the_hand_computed_value() {
    // mu_hat = 1, alpha = 0: mu_tilde = 1; m(f) = (f_n - |f_t|)/sqrt2
    let fr = proposed(1.0, 0.3);
    let s2 = 2f64.sqrt();
    let mut r = Rows::new();
    // row 0: plan (0,0,1.5) m = 1.5/sqrt2; force irrelevant (no plan before it)
    r.push([0.0, 0.0, 1.5], [0.0, 0.0, 2.0], true, 0.0, 0.0);
    // row 1: force (0.6, 0.8, 2): |f_t| = 1 -> m = 1/sqrt2; loss = 0.5/sqrt2
    //        plan (3,4,6): m = (6-5)/sqrt2 = 1/sqrt2
    r.push([3.0, 4.0, 6.0], [0.6, 0.8, 2.0], true, 0.0, 0.0);
    // row 2: force (0, 0, 0.2): m = 0.2/sqrt2, loss = 0.8/sqrt2 (the max)
    //        plan (0,0,1): m = 1/sqrt2
    r.push([0.0, 0.0, 1.0], [0.0, 0.0, 0.2], true, 0.0, 0.0);
    // row 3: force (0,0,1): loss 0
    r.push([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], true, 0.0, 0.0);
    let s = SlipReport::from_recording(&r.rec(), 1.0, Some(fr)).unwrap();
    let t = &s.theorem2;
    assert_eq!(t.pairs, 3);
    let eps0 = t.eps0.unwrap();
    assert!((eps0 - 0.8 / s2).abs() < 1e-12, "{eps0}");
    assert_eq!(t.eps0_t, Some(TS), "the plan's time, row 1");
    let mpm = t.min_planned_margin.unwrap();
    assert!((mpm - 1.0 / s2).abs() < 1e-12, "{mpm}");
    assert_eq!(t.assumption9, Some(true));
    // eps = 0.3 < eps0 = 0.566: not a counterexample (the hypothesis fails)
    assert_eq!(t.margin_covers(), Some(false));
    assert_eq!(s.theorem2_counterexample(), Some(false));
    // margin of the conventional centroid law: no eps, no verdict
    let c = ControllerFriction {
        epsilon: None,
        ..fr
    };
    let s = SlipReport::from_recording(&r.rec(), 1.0, Some(c)).unwrap();
    assert_eq!(s.theorem2_counterexample(), None);
    assert!((s.theorem2.eps0.unwrap() - 0.8 / s2).abs() < 1e-12);
}

#[test]
fn a_counterexample_names_the_failed_assumption() {
    // mu_hat 2.5 against mu 1.0 (Table II's setting): plan deep in the 2.5 cone,
    // force at beta = 2 (inside mu_tilde, above mu): eps0 <= 0, eps >= eps0, slipped
    let fr = proposed(2.5, 1.25);
    let mut r = Rows::new();
    for _ in 0..5 {
        r.push([2.0, 0.0, 1.0], [2.0, 0.0, 1.0], true, 0.0, 0.0);
    }
    let s = SlipReport::from_recording(&r.rec(), 1.0, Some(fr)).unwrap();
    assert!(s.slipped());
    assert_eq!(s.theorem2.assumption9, Some(false));
    assert!(s.theorem2.eps0.unwrap().abs() < 1e-12);
    assert_eq!(s.theorem2_counterexample(), Some(true));
    let v = s.theorem2_verdict();
    assert!(v.contains("mu_hat 2.5 > mu 1 (Assumption 9)"), "{v}");
    // the plan's margin (2.5 - 2)/sqrt2 = 0.354 < eps = 1.25: (17) was relaxed
    assert!(v.contains("planned margin below eps at 5 tick(s)"), "{v}");
    assert!(v.contains("slip at 1 row(s) with no plan"), "{v}");
    // the same with mu = 2.5 and a plan that meets eps: no slip, no counterexample
    let mut r = Rows::new();
    for _ in 0..5 {
        r.push([0.1, 0.0, 1.0], [0.1, 0.0, 1.0], true, 0.0, 0.0);
    }
    let s = SlipReport::from_recording(&r.rec(), 2.5, Some(proposed(2.5, 0.5))).unwrap();
    assert!(!s.slipped());
    assert_eq!(s.theorem2_counterexample(), Some(false));
    assert!(
        s.failed_assumptions().is_empty(),
        "{:?}",
        s.failed_assumptions()
    );
}

#[test]
fn settings_come_from_the_overrides_last_one_wins() {
    let o = |v: &[(&str, &str)]| -> Vec<(String, String)> {
        v.iter()
            .map(|(a, b)| ((*a).to_owned(), (*b).to_owned()))
            .collect()
    };
    let f = ControllerFriction::from_settings(LawKind::Proposed, &[]).unwrap();
    assert_eq!(f, proposed(DEFAULT_MU_HAT, DEFAULT_EPSILON_N));
    let f = ControllerFriction::from_settings(
        LawKind::Proposed,
        &o(&[("epsilon", "1.5"), ("mu_hat", "2.5"), ("epsilon", "1.25")]),
    )
    .unwrap();
    assert_eq!((f.mu_hat, f.epsilon), (2.5, Some(1.25)));
    assert!((f.mu_tilde() - 2.5).abs() < 1e-12);
    let g = ControllerFriction::from_settings(LawKind::ConventionalGfo, &o(&[("epsilon", "1")]))
        .unwrap();
    assert_eq!(g.epsilon, Some(0.0));
    let c = ControllerFriction::from_settings(LawKind::ConventionalCentroid, &[]).unwrap();
    assert_eq!(c.epsilon, None);
    let a = ControllerFriction::from_settings(LawKind::Proposed, &o(&[("rolling_angle", "0.1")]))
        .unwrap();
    assert!((a.mu_tilde() - (0.9f64.atan() - 0.1).tan()).abs() < 1e-12);
    assert!(ControllerFriction::from_settings(LawKind::Proposed, &o(&[("mu_hat", "x")])).is_err());
}

/// The columns the summary wants (`summary_wants`): every real column, `time`,
/// `controller.solver_status`, `plant.contact_valid[i]`, `plant.slipping[i]`, and
/// no other integer column; the summary of the rows cut to those columns is the
/// summary of the full rows, a NaN in a real column and a slipping contact
/// included.
#[test]
fn the_summary_of_the_wanted_columns_is_the_summary_of_all_of_them() {
    use crate::paper::SummaryBuilder;
    let mut r = Rows::new();
    let z = [0.1, 0.0, 1.0];
    for k in 0..40 {
        let f = if k == 20 {
            [2.0, 0.0, 1.0]
        } else {
            [0.1, 0.0, 1.0]
        };
        r.push(z, f, k != 30, 1e-3 * f64::from(k), f64::from(k % 3));
    }
    r.rows[25][2] = f64::NAN; // controller.task_error[0]
    // integer columns the summary does not read, and a slipping flag it does
    let extra = [
        ("controller.tick_count", ColumnKind::Integer),
        ("controller.bus_duty[0]", ColumnKind::Integer),
        ("plant.bus_counters[0]", ColumnKind::Integer),
        ("plant.slipping[0]", ColumnKind::Integer),
        ("plant.object_position[0]", ColumnKind::Real),
    ];
    for (name, _) in extra {
        r.cols.push(name.to_owned());
    }
    for (k, row) in r.rows.iter_mut().enumerate() {
        row.extend([k as f64, 3.0, 1e19, f64::from(u8::from(k == 7)), 0.5]);
    }
    let kind = |name: &str| match name {
        "controller.solver_status" | "plant.contact_valid[0]" => ColumnKind::Integer,
        n => extra
            .iter()
            .find(|(e, _)| *e == n)
            .map_or(ColumnKind::Real, |&(_, k)| k),
    };
    let full = SummaryBuilder::with_friction(0.9, Some(proposed(0.9, 0.3)));
    let keep: Vec<bool> = r.cols.iter().map(|c| full.wants(c, kind(c))).collect();
    let dropped: Vec<&str> = (r.cols.iter().zip(&keep))
        .filter(|(_, k)| !**k)
        .map(|(c, _)| c.as_str())
        .collect();
    assert_eq!(
        dropped,
        [
            "controller.tick_count",
            "controller.bus_duty[0]",
            "plant.bus_counters[0]"
        ]
    );
    let summary = |cols: &[String], rows: &[Vec<f64>]| {
        let mut b = SummaryBuilder::with_friction(0.9, Some(proposed(0.9, 0.3)));
        b.begin(cols).unwrap();
        for row in rows {
            b.push(row).unwrap();
        }
        (b.summary().unwrap(), b.status_histogram())
    };
    let cut = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(x, _)| *x)
            .collect()
    };
    let cols: Vec<String> = (r.cols.iter().zip(&keep))
        .filter(|(_, k)| **k)
        .map(|(c, _)| c.clone())
        .collect();
    let rows: Vec<Vec<f64>> = r.rows.iter().map(|row| cut(row)).collect();
    let (a, ha) = summary(&r.cols, &r.rows);
    let (b, hb) = summary(&cols, &rows);
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
    assert_eq!(ha, hb);
    assert_eq!(ha, [(0, 14), (1, 13), (2, 13)]);
    assert!(!a.slip.bounded && a.slip.unbounded_why.contains("controller.task_error[0]"));
    assert_eq!(a.contacts[0].slipping_ticks, 1);
    assert!(a.slip.slipped());
}
