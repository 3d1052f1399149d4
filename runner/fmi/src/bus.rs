//! The FMU pair coupled through their CAN bus terminals (FMI-LS-BUS 1.0, issue
//! #27): `coupling = bus` on both FMUs, the hand's frames (plant `CAN.Tx_Data`)
//! into the controller's `CAN.Rx_Data` and the controller's answer into the
//! plant's, at every instant t_k, in Event Mode.
//!
//! [`CanTerminal`] is one FMU's terminal `CAN` (the four variables and their
//! calls); [`configure_bus`] sets both FMUs up; [`run_bus_into`] is the loop of
//! the contract's "Timing" section (`/work/wt/lsbus-contract.md`, repeated in
//! `docs/runner.md`, "Coupling through the CAN bus terminals"):
//!
//! 1. plant: `fmi3GetClock(CAN.Tx_Clock)`, if active `fmi3GetBinary(CAN.Tx_Data)` = P;
//! 2. controller: if P is non-empty `fmi3SetClock(CAN.Rx_Clock)`,
//!    `fmi3SetBinary(CAN.Rx_Data, P)`; then its Tx the same way = C;
//! 3. plant: if C is non-empty, its Rx = C;
//! 4. `fmi3UpdateDiscreteStates` on both (until settled); a Tx clock that ticks
//!    again starts another round (at most [`MAX_BUS_ROUNDS`], then an error);
//! 5. record (the controller's `tau_hold` in the `controller.tau[i]` columns:
//!    the clocked `tau` is not readable outside its clock), `fmi3EnterStepMode`,
//!    `fmi3DoStep(t_k, T_s)` on both, `fmi3EnterEventMode` on both.
//!
//! The tick grid, the scale check, the recorder and its columns are the arrays
//! loop's ([`grasp_master::closed_loop`]); only the exchange differs.

use std::path::Path;

use grasp_master::closed_loop::{RunOptions, check_scales};
use grasp_master::record::RowSink;
use grasp_master::{Hand, Result, RunnerError, SampledController, TickGrid};

use crate::fmu3::{Fmu3Cs, LoadOptions, Var, VarType};
use crate::{ControllerConfig, ControllerFmu, PlantConfig, PlantFmuHand};

/// How the two FMUs are coupled (the FMUs' `coupling` parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coupling {
    /// The arrays interface (`joints_clock`, `contacts_clock`, `q`, `tau`, ...):
    /// the master's loop of [`grasp_master::closed_loop`].
    #[default]
    Arrays,
    /// The CAN bus terminals `CAN.*` ([`run_bus_into`]).
    Bus,
}

impl Coupling {
    /// The value of the FMUs' `coupling` enumeration (`arrays` = 1, `bus` = 2).
    pub fn fmu_value(self) -> i64 {
        match self {
            Coupling::Arrays => 1,
            Coupling::Bus => 2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Coupling::Arrays => "arrays",
            Coupling::Bus => "bus",
        }
    }
}

impl std::str::FromStr for Coupling {
    type Err = RunnerError;
    fn from_str(s: &str) -> Result<Self> {
        match s.trim() {
            "arrays" | "1" => Ok(Coupling::Arrays),
            "bus" | "2" => Ok(Coupling::Bus),
            other => Err(RunnerError::Config(format!(
                "coupling `{other}`: expected `arrays` or `bus`"
            ))),
        }
    }
}

/// Rounds of the exchange per instant before the loop gives up (the Tx clocks
/// should not tick again after `fmi3UpdateDiscreteStates`).
pub const MAX_BUS_ROUNDS: usize = 4;

/// The controller's `bus_state` of a terminal that stopped (safe stop sent).
pub const BUS_STATE_STOPPED: i32 = 3;

/// The controller's `bus_stop_reason` codes (its variable's description).
pub fn stop_reason_text(code: i32) -> &'static str {
    match code {
        0 => "running",
        1 => "watchdog: no complete position set for bus_watchdog_periods periods",
        2 => "CAN error frame or LS-BUS bus-off / error-passive",
        3 => "hand STATUS fault",
        4 => "CONFIG frame seen",
        5 => "controller failure (torque not mappable)",
        6 => "position sets faster than the period",
        _ => "unknown reason",
    }
}

/// One FMU's network terminal `CAN`: the four variables of the contract.
#[derive(Debug, Clone, Copy)]
pub struct CanTerminal {
    pub rx_clock: Var,
    pub rx_data: Var,
    pub tx_clock: Var,
    pub tx_data: Var,
}

impl CanTerminal {
    /// The terminal's variables in `fmu` (an FMU without them, e.g. an FMI 2.0
    /// build or an older FMU, is refused naming the first one missing).
    pub fn of(fmu: &Fmu3Cs) -> Result<Self> {
        let need = |name: &str, ty: VarType| {
            if !fmu.has(name) {
                return Err(RunnerError::Protocol {
                    fmu: fmu.label().to_owned(),
                    what: format!(
                        "no CAN bus terminal: the FMU has no `{name}` (--coupling bus needs \
                         the FMI 3.0 FMUs of this source tree, `cargo xtask fmu`)"
                    ),
                });
            }
            fmu.var_typed(name, ty)
        };
        Ok(Self {
            rx_clock: need("CAN.Rx_Clock", VarType::Clock)?,
            rx_data: need("CAN.Rx_Data", VarType::Binary)?,
            tx_clock: need("CAN.Tx_Clock", VarType::Clock)?,
            tx_data: need("CAN.Tx_Data", VarType::Binary)?,
        })
    }

    /// In Event Mode: `fmi3GetClock(CAN.Tx_Clock)` (skipped when `known_active`)
    /// and, if it ticked, `fmi3GetBinary(CAN.Tx_Data)` appended to `out`. Returns
    /// whether it ticked.
    pub fn take_tx(&self, fmu: &mut Fmu3Cs, known_active: bool, out: &mut Vec<u8>) -> Result<bool> {
        let active = known_active || fmu.get_clock(self.tx_clock)?;
        if active {
            fmu.get_binary(self.tx_data, out)?;
        }
        Ok(active)
    }

    /// In Event Mode: `fmi3SetClock(CAN.Rx_Clock)` and `fmi3SetBinary(CAN.Rx_Data,
    /// ops)`; nothing for an empty `ops`.
    pub fn deliver(&self, fmu: &mut Fmu3Cs, ops: &[u8]) -> Result<()> {
        if ops.is_empty() {
            return Ok(());
        }
        fmu.activate_clocks(&[self.rx_clock])?;
        fmu.set_binary(self.rx_data, ops)
    }
}

/// Load the pair for the bus coupling: both instantiated with `eventModeUsed`
/// (the plant's Tx ticks at the end of its steps), then [`configure_bus`].
pub fn load_bus_pair(
    controller_fmu: &Path,
    controller_cfg: &ControllerConfig,
    plant_fmu: &Path,
    plant_cfg: &PlantConfig,
    joint_map: Option<&str>,
) -> Result<(ControllerFmu, PlantFmuHand)> {
    let mut controller = ControllerFmu::load(controller_fmu, controller_cfg)?;
    let plant = Fmu3Cs::load(
        plant_fmu,
        "plant",
        &LoadOptions {
            logging_on: false,
            event_mode_used: Some(true),
        },
    )?;
    let mut plant = PlantFmuHand::from_fmu(plant, plant_cfg)?;
    configure_bus(&mut controller, &mut plant, joint_map)?;
    Ok((controller, plant))
}

/// `coupling = bus` on both FMUs and, if given, the same `bus_joint_map` text on
/// both (`None`: the FMUs' default, the paper-sim map). Before initialisation.
pub fn configure_bus(
    controller: &mut ControllerFmu,
    plant: &mut PlantFmuHand,
    joint_map: Option<&str>,
) -> Result<()> {
    for fmu in [controller.fmu_mut(), plant.fmu_mut()] {
        CanTerminal::of(fmu)?;
        let c = fmu.var_typed("coupling", VarType::Int64)?;
        fmu.set_i64(c, &[Coupling::Bus.fmu_value()])?;
        if let Some(text) = joint_map {
            let m = fmu.var_typed("bus_joint_map", VarType::String)?;
            fmu.set_string(m, text)?;
        }
    }
    Ok(())
}

/// The variables the loop uses besides the terminals.
struct BusVars {
    c_term: CanTerminal,
    p_term: CanTerminal,
    tau_hold: Var,
    bus_state: Var,
    bus_stop_reason: Var,
}

/// The frames of one instant, kept between instants (no allocation per tick once
/// they have grown).
#[derive(Default)]
struct Buffers {
    from_plant: Vec<u8>,
    from_controller: Vec<u8>,
}

/// The bus coupling over [t0, t_end]: each row to `sink` (the arrays loop's
/// columns: `time`, `tick`, the controller's, the plant's). Both FMUs must have
/// been set up by [`configure_bus`] (e.g. [`load_bus_pair`]). Returns the failure
/// after the start, if any (the rows up to it are in `sink`); set-up failures are
/// errors. A controller whose terminal stops (`bus_state` = 3: the safe stop sent)
/// ends the run with an error naming `bus_stop_reason`, after its row.
pub fn run_bus_into(
    controller: &mut ControllerFmu,
    plant: &mut PlantFmuHand,
    opts: &RunOptions,
    sink: &mut dyn RowSink,
) -> Result<Option<RunnerError>> {
    let (dc, dh) = (controller.dims(), plant.dims());
    if dc != dh {
        return Err(RunnerError::Config(format!(
            "controller sizes {dc:?} do not match the hand's {dh:?}"
        )));
    }
    let set_up = (|| -> Result<(TickGrid, BusVars)> {
        let vars = BusVars {
            c_term: CanTerminal::of(controller.fmu_mut())?,
            p_term: CanTerminal::of(plant.fmu_mut())?,
            tau_hold: controller
                .fmu_mut()
                .var_typed("tau_hold", VarType::Float64)?,
            bus_state: controller
                .fmu_mut()
                .var_typed("bus_state", VarType::Int32)?,
            bus_stop_reason: controller
                .fmu_mut()
                .var_typed("bus_stop_reason", VarType::Int32)?,
        };
        // the plant first: the controller's gravity direction is the plant's n_g
        // after its initialisation (as the HIL runner takes it from the scenario)
        plant.initialise(opts.t0, opts.t_end)?;
        let n_g = plant.gravity_direction()?;
        let g = controller
            .fmu_mut()
            .var_typed("bus_gravity_direction", VarType::Float64)?;
        controller.fmu_mut().set_f64(g, &n_g)?;
        let ts = controller.start(opts.t0, opts.t_end)?;
        check_scales(&*controller, &*plant)?;
        let plant_ts = plant.published("sample_period")?;
        if (plant_ts - ts).abs() > 1e-12 * ts.abs().max(plant_ts.abs()) {
            return Err(RunnerError::Config(format!(
                "--coupling bus: the controller's sample_period = {ts} s, the plant's = \
                 {plant_ts} s; the hand reports once per plant period and the controller \
                 answers each report, so both must be equal (set the controller's \
                 sample_period or the plant's scenario)"
            )));
        }
        Ok((TickGrid::new(opts.t0, ts, opts.t_end)?, vars))
    })();
    let (grid, vars) = match set_up {
        Ok(g) => g,
        Err(e) => {
            let _ = controller.stop();
            let _ = plant.stop();
            return Err(e);
        }
    };

    let mut columns = vec!["time".to_owned(), "tick".to_owned()];
    columns.extend(controller.record_names());
    columns.extend(plant.diagnostic_names());
    sink.begin(&columns)?;

    let mut row: Vec<f64> = Vec::with_capacity(columns.len());
    let mut bufs = Buffers::default();
    let mut tau_hold = vec![0.0; dc.n_joints];
    let result = (|| -> Result<()> {
        for k in 0..=grid.n_steps() {
            let t = grid.time(k);
            exchange(controller, plant, &vars, &mut bufs, t)?;
            controller.fmu_mut().get_f64(vars.tau_hold, &mut tau_hold)?;
            controller.recorded_tau_mut().copy_from_slice(&tau_hold);
            row.clear();
            row.push(t);
            row.push(k as f64);
            controller.record(&mut row)?;
            plant.read_diagnostics(&mut row)?;
            sink.push(&row)?;
            check_terminal(controller, &vars, t)?;
            if k == grid.n_steps() {
                break;
            }
            let h = grid.step(k);
            for fmu in [plant.fmu_mut(), controller.fmu_mut()] {
                fmu.enter_step_mode()?;
                let s = fmu.do_step(t, h)?;
                if s.terminate_simulation || s.early_return {
                    return Err(RunnerError::Protocol {
                        fmu: fmu.label().to_owned(),
                        what: format!(
                            "doStep at t = {t} asked to terminate ({}) or returned early ({}) at {}",
                            s.terminate_simulation, s.early_return, s.last_successful_time
                        ),
                    });
                }
            }
            plant.fmu_mut().enter_event_mode()?;
            controller.fmu_mut().enter_event_mode()?;
        }
        Ok(())
    })();
    let stop_c = controller.stop();
    let stop_h = plant.stop();
    let finished = sink.finish();
    Ok(result.and(stop_c).and(stop_h).and(finished).err())
}

/// Steps 1-4 of the contract's Timing at t (both FMUs in Event Mode).
fn exchange(
    controller: &mut ControllerFmu,
    plant: &mut PlantFmuHand,
    vars: &BusVars,
    bufs: &mut Buffers,
    t: f64,
) -> Result<()> {
    let (mut p_again, mut c_again) = (false, false);
    for _ in 0..MAX_BUS_ROUNDS {
        bufs.from_plant.clear();
        bufs.from_controller.clear();
        vars.p_term
            .take_tx(plant.fmu_mut(), p_again, &mut bufs.from_plant)?;
        vars.c_term
            .deliver(controller.fmu_mut(), &bufs.from_plant)?;
        vars.c_term
            .take_tx(controller.fmu_mut(), c_again, &mut bufs.from_controller)?;
        vars.p_term
            .deliver(plant.fmu_mut(), &bufs.from_controller)?;
        for fmu in [controller.fmu_mut(), plant.fmu_mut()] {
            let flags = fmu.update_discrete_states_until_settled(Fmu3Cs::MAX_EVENT_ITERATIONS)?;
            if flags.terminate_simulation {
                return Err(RunnerError::Protocol {
                    fmu: fmu.label().to_owned(),
                    what: format!(
                        "fmi3UpdateDiscreteStates at t = {t} asked to terminate the simulation"
                    ),
                });
            }
        }
        p_again = plant.fmu_mut().get_clock(vars.p_term.tx_clock)?;
        c_again = controller.fmu_mut().get_clock(vars.c_term.tx_clock)?;
        if !p_again && !c_again {
            return Ok(());
        }
    }
    Err(RunnerError::Protocol {
        fmu: if c_again { "controller" } else { "plant" }.to_owned(),
        what: format!(
            "CAN.Tx_Clock still ticks at t = {t} after {MAX_BUS_ROUNDS} rounds of the bus \
             exchange and fmi3UpdateDiscreteStates"
        ),
    })
}

/// A stopped terminal (the controller sent its safe stop) ends the run.
fn check_terminal(controller: &mut ControllerFmu, vars: &BusVars, t: f64) -> Result<()> {
    let fmu = controller.fmu_mut();
    let mut state = [0i32];
    fmu.get_i32(vars.bus_state, &mut state)?;
    if state[0] != BUS_STATE_STOPPED {
        return Ok(());
    }
    let mut reason = [0i32];
    fmu.get_i32(vars.bus_stop_reason, &mut reason)?;
    Err(RunnerError::Protocol {
        fmu: fmu.label().to_owned(),
        what: format!(
            "the CAN bus terminal stopped at t = {t} s (bus_state = 3, the safe stop sent): \
             bus_stop_reason = {} ({})",
            reason[0],
            stop_reason_text(reason[0])
        ),
    })
}
