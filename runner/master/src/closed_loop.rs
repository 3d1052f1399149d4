//! The co-simulation master loop: a [`SampledController`] closed over a [`Hand`].
//!
//! Per tick k, t_k = t0 + k·T_s (integer ticks, [`TickGrid`]):
//!
//! 1. `hand.read_sensors()`: q, n_g, p_fc, contact_valid at t_k (then, with a
//!    [`TactileTable`], its perturbation of p_fc: [`crate::tactile`]);
//! 2. `controller.tick()`: for the FMU, Event Mode → `fmi3SetClock(joints_clock,
//!    contacts_clock)` → set q, n_g, p_fc, contact_valid → get `tau` while the clocks
//!    are active → `fmi3UpdateDiscreteStates` until settled → `fmi3EnterStepMode`;
//! 3. record t_k, k, the controller's outputs (read in Step Mode) and the hand's
//!    (those of a variable some sink wants, [`RowSink::wants`]: a file gets every
//!    column, the summary of `--out none` every real one and the integer ones it
//!    reads);
//! 4. `hand.apply_torque(tau_k)` and then `hand.advance(t_k, h)`,
//!    `controller.advance(t_k, h)` over [t_k, t_{k+1}].
//!
//! Coupling: **Gauss–Seidel**, controller first. The plant integrates
//! [t_k, t_{k+1}] with the torque computed from its own outputs at t_k (the
//! sampled-data loop of the paper: a zero-order hold of tau_k, no extra delay);
//! the controller's step only advances its time (its state changes at ticks).
//! The last tick t_N = t_end is computed and recorded but not stepped over:
//! N + 1 rows for N communication steps.

use crate::controller::SampledController;
use crate::error::{Result, RunnerError};
use crate::hand::{Hand, SensorSample};
use crate::record::{ColumnKind, Recording, RowSink};
use crate::schedule::TickGrid;
use crate::tactile::TactileTable;

/// Time span of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    pub t0: f64,
    pub t_end: f64,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            t0: 0.0,
            t_end: 15.0,
        }
    }
}

/// The controller's hand model must be the hand's: `length_scale` and `mass_scale`
/// equal (relative 1e-9). An error naming both values otherwise (before the first
/// tick: a scale-10 controller on a scale-1 plant rejects every tick), and an error
/// when only one side knows its scales (the check cannot run; it is never skipped).
/// Neither side knowing them (a test double without a hand model) has nothing to
/// compare.
pub fn check_scales<C, H>(controller: &C, hand: &H) -> Result<()>
where
    C: SampledController + ?Sized,
    H: Hand + ?Sized,
{
    let ((cl, cm), (src, hl, hm)) = match (controller.hand_model_scales(), hand.hand_model_scales())
    {
        (Some(c), Some(h)) => (c, h),
        (None, None) => return Ok(()),
        (Some(_), None) => {
            return Err(RunnerError::Config(
                "scale check: the hand does not say its length_scale and mass_scale, the \
                 controller's hand model does; the check of controller vs plant cannot run"
                    .into(),
            ));
        }
        (None, Some((src, _, _))) => {
            return Err(RunnerError::Config(format!(
                "scale check: the controller does not say its length_scale and mass_scale, \
                 the plant's {src} does; the check of controller vs plant cannot run"
            )));
        }
    };
    let differs =
        |a: f64, b: f64| (a - b).abs().is_nan() || (a - b).abs() > 1e-9 * a.abs().max(b.abs());
    if differs(cl, hl) || differs(cm, hm) {
        return Err(RunnerError::Config(format!(
            "scale mismatch: the controller's hand model has length_scale = {cl}, mass_scale = {cm}, \
             but the plant's {src} has hand.length_scale = {hl}, hand.mass_scale = {hm}; \
             set the controller's (e.g. --set length_scale={hl} --set mass_scale={hm})"
        )));
    }
    Ok(())
}

/// The columns of the rows: `time`, `tick`, the controller's and the hand's
/// recorded signals, each side asked to leave out the columns `sink` does not
/// want ([`RowSink::wants`]; a summary with no file reads a few integer
/// columns only), and asked nothing when the sink wants them all.
fn recorded_columns<C, H>(
    controller: &mut C,
    hand: &mut H,
    sink: &dyn RowSink,
) -> Result<Vec<String>>
where
    C: SampledController + ?Sized,
    H: Hand + ?Sized,
{
    let wanted = |names: &[String], kinds: &[ColumnKind]| -> Option<Vec<bool>> {
        let w: Vec<bool> = names
            .iter()
            .enumerate()
            .map(|(i, n)| sink.wants(n, kinds.get(i).copied().unwrap_or(ColumnKind::Real)))
            .collect();
        (!w.iter().all(|&x| x)).then_some(w)
    };
    let mut columns = vec!["time".to_owned(), "tick".to_owned()];
    let names = controller.record_names();
    match wanted(&names, &controller.record_kinds()) {
        None => columns.extend(names),
        Some(w) => columns.extend(controller.select_record(&w)?),
    }
    let names = hand.diagnostic_names();
    match wanted(&names, &hand.diagnostic_kinds()) {
        None => columns.extend(names),
        Some(w) => columns.extend(hand.select_diagnostics(&w)?),
    }
    Ok(columns)
}

/// Run the closed loop over [t0, t_end] and return the recording
/// (columns: `time`, `tick`, controller record names, hand diagnostic names).
pub fn run_closed_loop(
    controller: &mut dyn SampledController,
    hand: &mut dyn Hand,
    opts: &RunOptions,
) -> Result<Recording> {
    let (rec, failure) = run_closed_loop_partial(controller, hand, opts)?;
    match failure {
        Some(e) => Err(e),
        None => Ok(rec),
    }
}

/// As [`run_closed_loop`], but a failure after the loop has started (an FMU
/// error mid-run, a plant that diverges) returns the rows recorded up to it
/// together with the error, so that what came out can still be reported. Set-up
/// failures (sizes, initialisation) are errors.
pub fn run_closed_loop_partial(
    controller: &mut dyn SampledController,
    hand: &mut dyn Hand,
    opts: &RunOptions,
) -> Result<(Recording, Option<RunnerError>)> {
    let mut rec = Recording::default();
    let failure = run_closed_loop_into(controller, hand, opts, &mut rec)?;
    Ok((rec, failure))
}

/// The loop itself, each row handed to `sink` as it is recorded (a streaming
/// sink keeps memory flat: a 10⁵ s run needs no more than a 1 s one). Returns the
/// failure after the start, if any; set-up failures are errors.
pub fn run_closed_loop_into(
    controller: &mut dyn SampledController,
    hand: &mut dyn Hand,
    opts: &RunOptions,
    sink: &mut dyn RowSink,
) -> Result<Option<RunnerError>> {
    run_segment_into(controller, hand, opts, sink, &mut NoCheckpoint)
}

/// Where a run starts and stops on its tick grid, and how the FMU states are
/// restored and saved there (`grasp_jobs::resume`: a run split across processes).
pub trait Checkpoint<C: ?Sized, H: ?Sized> {
    /// The first tick recorded (0: a run from t0; k > 0: the states are restored
    /// by [`Self::restore`] before tick k).
    fn first_tick(&self) -> u64 {
        0
    }
    /// The tick at which [`Self::save`] is called instead of recording it, and the
    /// run ends (its rows are 0..k, tick k excluded).
    fn save_tick(&self) -> Option<u64> {
        None
    }
    /// Called once both are started, with the grid, before the header.
    fn check_grid(&mut self, _grid: &TickGrid) -> Result<()> {
        Ok(())
    }
    /// Restore both states (both are started; the run continues at `first_tick`).
    fn restore(&mut self, _controller: &mut C, _hand: &mut H) -> Result<()> {
        Ok(())
    }
    /// Save both states at the start of tick `k` (both in Step Mode at t_k).
    fn save(&mut self, _controller: &mut C, _hand: &mut H, _k: u64, _rows: u64) -> Result<()> {
        Ok(())
    }
}

/// A run from t0 to t_end, nothing saved.
pub struct NoCheckpoint;

impl<C: ?Sized, H: ?Sized> Checkpoint<C, H> for NoCheckpoint {}

/// [`run_closed_loop_into`] over one segment of the tick grid: from
/// `cp.first_tick()` (states restored by `cp`) to `cp.save_tick()` (states saved,
/// that tick not recorded) or to t_end. The rows of the segments of a split run
/// are the rows of the whole run: tick k's row depends only on the states at t_k.
pub fn run_segment_into<C, H>(
    controller: &mut C,
    hand: &mut H,
    opts: &RunOptions,
    sink: &mut dyn RowSink,
    cp: &mut dyn Checkpoint<C, H>,
) -> Result<Option<RunnerError>>
where
    C: SampledController + ?Sized,
    H: Hand + ?Sized,
{
    run_segment_tactile_into(controller, hand, opts, sink, cp, None)
}

/// [`run_segment_into`] with the controller's p_fc perturbed by `tactile` at every
/// tick ([`crate::tactile`]; the recording keeps the hand's values). The table must
/// cover every tick of the run and the run must start at tick 0 and not save its
/// states (the perturbation's last delivered values are not saved): errors before
/// the first tick otherwise.
pub fn run_segment_tactile_into<C, H>(
    controller: &mut C,
    hand: &mut H,
    opts: &RunOptions,
    sink: &mut dyn RowSink,
    cp: &mut dyn Checkpoint<C, H>,
    tactile: Option<&TactileTable>,
) -> Result<Option<RunnerError>>
where
    C: SampledController + ?Sized,
    H: Hand + ?Sized,
{
    let (dc, dh) = (controller.dims(), hand.dims());
    if dc != dh {
        return Err(RunnerError::Config(format!(
            "controller sizes {dc:?} do not match the hand's {dh:?}"
        )));
    }
    let ts = controller.start(opts.t0, opts.t_end)?;
    hand.start(opts.t0, opts.t_end)?;
    let set_up = (|| {
        check_scales(controller, hand)?;
        let grid = TickGrid::new(opts.t0, ts, opts.t_end)?;
        cp.check_grid(&grid)?;
        if let Some(t) = tactile {
            if cp.first_tick() > 0 || cp.save_tick().is_some() {
                return Err(RunnerError::Config(
                    "tactile table: not in a run resumed from saved states or saving them \
                     (--resume, --save-state: its last delivered values are not saved)"
                        .into(),
                ));
            }
            t.check_run(dh.n_contacts, grid.n_steps() + 1)?;
        }
        if cp.first_tick() > 0 {
            cp.restore(controller, hand)?;
        }
        Ok(grid)
    })();
    let grid = match set_up {
        Ok(g) => g,
        Err(e) => {
            let _ = controller.stop();
            let _ = hand.stop();
            return Err(e);
        }
    };

    let columns = match recorded_columns(controller, hand, sink) {
        Ok(c) => c,
        Err(e) => {
            let _ = controller.stop();
            let _ = hand.stop();
            return Err(e);
        }
    };
    sink.begin(&columns)?;

    let mut sensors = SensorSample::zeros(dh);
    let mut tau = vec![0.0; dh.n_joints];
    let mut row: Vec<f64> = Vec::with_capacity(columns.len());
    let (first, save_at) = (cp.first_tick(), cp.save_tick());
    let mut rows = 0u64;
    let mut measured = tactile.map(TactileTable::start);
    let result = (|| -> Result<()> {
        for k in first..=grid.n_steps() {
            if save_at == Some(k) {
                return cp.save(controller, hand, k, first + rows);
            }
            let t = grid.time(k);
            hand.read_sensors(&mut sensors)?;
            if let Some(m) = measured.as_mut() {
                m.apply(k, &mut sensors)?;
            }
            controller.tick(k, t, &sensors, &mut tau)?;
            row.clear();
            row.push(t);
            row.push(k as f64);
            controller.record(&mut row)?;
            hand.read_diagnostics(&mut row)?;
            sink.push(&row)?;
            rows += 1;
            if k == grid.n_steps() {
                break;
            }
            let h = grid.step(k);
            // Gauss–Seidel: the plant gets tau_k before it steps.
            hand.apply_torque(&tau)?;
            hand.advance(t, h)?;
            controller.advance(t, h)?;
        }
        Ok(())
    })();
    // Terminate both even after an error; report the first error.
    let stop_c = controller.stop();
    let stop_h = hand.stop();
    let finished = sink.finish();
    Ok(result.and(stop_c).and(stop_h).and(finished).err())
}
