//! The loop asks the controller and the hand to leave out the columns no sink
//! wants ([`RowSink::wants`]), whole variables at a time, and asks nothing when
//! every column is wanted (no FMU needed).
#![allow(clippy::unwrap_used)]

use grasp_master::closed_loop::run_closed_loop_into;
use grasp_master::record::{ColumnKind, Recording, RowSink, Tee};
use grasp_master::{Hand, HandDims, Result, RunOptions, SampledController, SensorSample};

const DIMS: HandDims = HandDims {
    n_joints: 1,
    n_contacts: 1,
};

/// Variables of (name, size, kind); a column is `name` or `name[i]`.
fn names(vars: &[(&str, usize, ColumnKind)]) -> Vec<String> {
    let mut out = Vec::new();
    for &(n, size, _) in vars {
        if size == 1 {
            out.push(n.to_owned());
        } else {
            out.extend((0..size).map(|i| format!("{n}[{i}]")));
        }
    }
    out
}

/// The variables kept: those with a wanted column.
fn keep(
    vars: &[(&'static str, usize, ColumnKind)],
    wanted: &[bool],
) -> Vec<(&'static str, usize, ColumnKind)> {
    let mut at = 0;
    let mut kept = Vec::new();
    for &v in vars {
        if wanted[at..at + v.1].iter().any(|&w| w) {
            kept.push(v);
        }
        at += v.1;
    }
    kept
}

/// Records each variable's columns as (variable index + 1) * 10 + element.
fn values(
    all: &[(&str, usize, ColumnKind)],
    now: &[(&str, usize, ColumnKind)],
    out: &mut Vec<f64>,
) {
    for v in now {
        let i = all.iter().position(|a| a.0 == v.0).unwrap();
        out.extend((0..v.1).map(|e| ((i + 1) * 10 + e) as f64));
    }
}

const CTRL: [(&str, usize, ColumnKind); 3] = [
    ("controller.x", 1, ColumnKind::Real),
    ("controller.count", 2, ColumnKind::Integer),
    ("controller.status", 1, ColumnKind::Integer),
];
const HAND: [(&str, usize, ColumnKind); 2] = [
    ("plant.flag", 2, ColumnKind::Integer),
    ("plant.y", 1, ColumnKind::Real),
];

struct Ctrl {
    vars: Vec<(&'static str, usize, ColumnKind)>,
    selected: usize,
}

impl SampledController for Ctrl {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<f64> {
        Ok(0.5)
    }
    fn tick(&mut self, _k: u64, _t: f64, _s: &SensorSample, tau: &mut [f64]) -> Result<()> {
        tau.fill(0.0);
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        names(&self.vars)
    }
    fn record_kinds(&self) -> Vec<ColumnKind> {
        self.vars
            .iter()
            .flat_map(|v| std::iter::repeat_n(v.2, v.1))
            .collect()
    }
    fn select_record(&mut self, wanted: &[bool]) -> Result<Vec<String>> {
        self.selected += 1;
        self.vars = keep(&self.vars, wanted);
        Ok(self.record_names())
    }
    fn record(&mut self, out: &mut Vec<f64>) -> Result<()> {
        values(&CTRL, &self.vars, out);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        Ok(())
    }
}

struct Plant {
    vars: Vec<(&'static str, usize, ColumnKind)>,
    selected: usize,
}

impl Hand for Plant {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<()> {
        Ok(())
    }
    fn read_sensors(&mut self, _out: &mut SensorSample) -> Result<()> {
        Ok(())
    }
    fn apply_torque(&mut self, _tau: &[f64]) -> Result<()> {
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        Ok(())
    }
    fn diagnostic_names(&self) -> Vec<String> {
        names(&self.vars)
    }
    fn diagnostic_kinds(&self) -> Vec<ColumnKind> {
        self.vars
            .iter()
            .flat_map(|v| std::iter::repeat_n(v.2, v.1))
            .collect()
    }
    fn select_diagnostics(&mut self, wanted: &[bool]) -> Result<Vec<String>> {
        self.selected += 1;
        self.vars = keep(&self.vars, wanted);
        Ok(self.diagnostic_names())
    }
    fn read_diagnostics(&mut self, out: &mut Vec<f64>) -> Result<()> {
        values(&HAND, &self.vars, out);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Wants the real columns and `controller.status` and `plant.flag[1]`; keeps
/// what it is given.
#[derive(Default)]
struct Few(Recording);

impl RowSink for Few {
    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.0.begin(columns)
    }
    fn push(&mut self, row: &[f64]) -> Result<()> {
        self.0.push(row)
    }
    fn wants(&self, name: &str, kind: ColumnKind) -> bool {
        kind == ColumnKind::Real || name == "controller.status" || name == "plant.flag[1]"
    }
}

fn run(sink: &mut dyn RowSink) -> (Ctrl, Plant) {
    let mut c = Ctrl {
        vars: CTRL.to_vec(),
        selected: 0,
    };
    let mut h = Plant {
        vars: HAND.to_vec(),
        selected: 0,
    };
    let opts = RunOptions {
        t0: 0.0,
        t_end: 1.0,
    };
    assert!(
        run_closed_loop_into(&mut c, &mut h, &opts, sink)
            .unwrap()
            .is_none()
    );
    (c, h)
}

#[test]
fn the_columns_no_sink_wants_are_left_out_whole_variables_at_a_time() {
    let mut few = Few::default();
    let (c, h) = run(&mut few);
    assert_eq!((c.selected, h.selected), (1, 1));
    let rec = few.0;
    assert_eq!(
        rec.columns(),
        [
            "time",
            "tick",
            "controller.x",
            "controller.status",
            "plant.flag[0]",
            "plant.flag[1]",
            "plant.y"
        ]
    );
    assert_eq!(rec.n_rows(), 3);
    assert_eq!(rec.row(2), [1.0, 2.0, 10.0, 30.0, 10.0, 11.0, 20.0]);
}

#[test]
fn a_sink_that_wants_every_column_asks_nothing_and_a_tee_wants_either_sides() {
    let mut all = Recording::default();
    let (c, h) = run(&mut all);
    assert_eq!((c.selected, h.selected), (0, 0));
    assert_eq!(all.columns().len(), 2 + 4 + 3);
    assert_eq!(all.row(0)[2..], [10.0, 20.0, 21.0, 30.0, 10.0, 11.0, 20.0]);

    let (mut few, mut rec) = (Few::default(), Recording::default());
    let (c, h) = run(&mut Tee(&mut few, &mut rec));
    assert_eq!((c.selected, h.selected), (0, 0));
    assert_eq!(rec.columns(), few.0.columns());
    assert_eq!(rec.columns().len(), 9);
}
