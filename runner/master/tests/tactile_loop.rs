//! A tactile table in the master loop (mock controller and hand, no FMU): the
//! controller gets the perturbed p_fc, the recording keeps the hand's; a table that
//! does not cover the run, or a resumed run, is refused before the first row.
#![allow(clippy::unwrap_used)]

use grasp_master::closed_loop::{Checkpoint, NoCheckpoint, run_segment_tactile_into};
use grasp_master::record::Recording;
use grasp_master::tactile::TactileTable;
use grasp_master::{Hand, HandDims, Result, RunOptions, SampledController, SensorSample};

const DIMS: HandDims = HandDims {
    n_joints: 1,
    n_contacts: 2,
};

/// p_fc = (k, k, k) at contact 0 and (10 k, ...) at contact 1; contact 1 is invalid at
/// odd ticks. Records its own p_fc.
struct Hand2 {
    k: f64,
}

impl Hand for Hand2 {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<()> {
        Ok(())
    }
    fn read_sensors(&mut self, out: &mut SensorSample) -> Result<()> {
        let k = self.k;
        out.p_fc = vec![k, k, k, 10.0 * k, 10.0 * k, 10.0 * k];
        out.contact_valid = vec![true, (k as u64).is_multiple_of(2)];
        out.contacts_fresh = true;
        Ok(())
    }
    fn apply_torque(&mut self, _tau: &[f64]) -> Result<()> {
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        self.k += 1.0;
        Ok(())
    }
    fn diagnostic_names(&self) -> Vec<String> {
        vec!["plant.p_fc[0]".into(), "plant.p_fc[3]".into()]
    }
    fn read_diagnostics(&mut self, out: &mut Vec<f64>) -> Result<()> {
        out.extend([self.k, 10.0 * self.k]);
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Records the p_fc x values it receives.
struct Ctrl;

impl SampledController for Ctrl {
    fn dims(&self) -> HandDims {
        DIMS
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> Result<f64> {
        Ok(0.5)
    }
    fn tick(&mut self, _k: u64, _t: f64, s: &SensorSample, _tau: &mut [f64]) -> Result<()> {
        SEEN.with(|v| v.borrow_mut().push([s.p_fc[0], s.p_fc[3]]));
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> Result<()> {
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn record(&mut self, _out: &mut Vec<f64>) -> Result<()> {
        Ok(())
    }
    fn stop(&mut self) -> Result<()> {
        Ok(())
    }
}

thread_local! {
    static SEEN: std::cell::RefCell<Vec<[f64; 2]>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// bias 0.5 (contact 0) and 0.25 (contact 1) on x, e_k = 0.125 · k on x of both;
/// contact 0 stale at tick 2, contact 1 at ticks 2 and 3.
fn table(n_ticks: usize) -> TactileTable {
    let mut v = vec![0.5, 0.0, 0.0, 0.25, 0.0, 0.0];
    for k in 0..n_ticks {
        let e = 0.125 * k as f64;
        v.extend([e, 0.0, 0.0, e, 0.0, 0.0]);
        v.extend([(k == 2) as u8 as f64, (k == 2 || k == 3) as u8 as f64]);
    }
    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
    TactileTable::from_bytes(&bytes, 2, n_ticks).unwrap()
}

fn run(t: &TactileTable, cp: &mut dyn Checkpoint<Ctrl, Hand2>) -> (Result<()>, Recording) {
    SEEN.with(|v| v.borrow_mut().clear());
    let mut rec = Recording::default();
    let opts = RunOptions {
        t0: 0.0,
        t_end: 2.0,
    };
    let r = run_segment_tactile_into(
        &mut Ctrl,
        &mut Hand2 { k: 0.0 },
        &opts,
        &mut rec,
        cp,
        Some(t),
    );
    (r.map(|f| assert!(f.is_none(), "{f:?}")), rec)
}

#[test]
fn the_controller_gets_the_perturbed_values_the_recording_the_hands() {
    // t_end 2 s, T_s 0.5 s: ticks 0 .. 4, five rows
    let (r, rec) = run(&table(5), &mut NoCheckpoint);
    r.unwrap();
    assert_eq!(rec.n_rows(), 5);
    assert_eq!(
        rec.column("plant.p_fc[0]").unwrap(),
        [0.0, 1.0, 2.0, 3.0, 4.0]
    );
    let seen = SEEN.with(|v| v.borrow().clone());
    let d = |p: f64, b: f64, k: f64| (p + b) + 0.125 * k;
    let want = [
        [d(0.0, 0.5, 0.0), d(0.0, 0.25, 0.0)],
        [d(1.0, 0.5, 1.0), 10.0], // contact 1 invalid: unchanged
        [d(1.0, 0.5, 1.0), 10.0], // both stale: tick 1's delivered values
        [d(3.0, 0.5, 3.0), 10.0], // contact 1 stale (and invalid): still tick 1's
        [d(4.0, 0.5, 4.0), d(40.0, 0.25, 4.0)],
    ];
    assert_eq!(seen, want);
}

#[test]
fn a_short_table_or_a_resumed_run_is_refused_before_the_first_row() {
    let (r, rec) = run(&table(4), &mut NoCheckpoint);
    let e = r.unwrap_err().to_string();
    assert!(e.contains("4 tick(s), shorter than the run's 5"), "{e}");
    assert_eq!(rec.n_rows(), 0);
    assert!(SEEN.with(|v| v.borrow().is_empty()));

    struct Resumed;
    impl Checkpoint<Ctrl, Hand2> for Resumed {
        fn first_tick(&self) -> u64 {
            2
        }
    }
    let (r, rec) = run(&table(5), &mut Resumed);
    let e = r.unwrap_err().to_string();
    assert!(e.contains("not in a run resumed from saved states"), "{e}");
    assert_eq!(rec.n_rows(), 0);
}
