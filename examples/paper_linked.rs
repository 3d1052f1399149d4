//! The paper's closed loop linked directly as libraries (no FMI): the
//! `blind-grasp` controller and the `hand-object-plant` plant behind the master's
//! traits (`grasp_master::SampledController`, `grasp_master::Hand`), driven by the
//! same loop as the FMUs (`grasp_master::closed_loop`: Gauss–Seidel, controller
//! first, ticks counted as integers, t_k = k·T_s, N + 1 ticks for N steps), so a
//! timing difference to `grasp-runner run` is the FMI overhead.
//!
//! It is the baseline the FMU co-simulation is timed against:
//!
//!     cargo run --release -p grasp-examples --example paper_linked -- [law] [repeats] [contacts]
//!
//! `law` is 0 (conventional-centroid), 1 (conventional-gfo) or 2 (proposed,
//! default); `contacts` is `bonded` (the paper's method, `friction_enforced =
//! false`, default) or `enforced`. Prints the wall time of each 15 s run, their median, the final task
//! error, the object displacement, and per contact the largest β and the time
//! spent above μ.
//!
//! The controller is set as the paper job sets the FMU: Table I, the hand model at
//! the scenario's length and mass scale, no joint-range check.
//!
//! Environment, for experiments: `PAPER_LINKED_SCENARIO` (a scenario TOML path
//! instead of the built-in `paper-sim`), `PAPER_LINKED_EPSILON` (the proposed law's
//! margin ε), `PAPER_LINKED_TRACE` / `PAPER_LINKED_TRACE2` (per-tick traces on
//! stderr).

use std::time::Instant;

use blind_grasp::{Controller, ControllerParams, LawKind};
use grasp_master::closed_loop::{RunOptions, run_closed_loop_into};
use grasp_master::record::RowSink;
use grasp_master::{
    Hand, HandDims, Result as MasterResult, RunnerError, SampledController, SensorSample,
};
use hand_model::{HandConfig, HandModel, HandSensors};
use hand_object_plant::{PlantInput, PlantState, PlantWorkspace, Scenario};
use nalgebra::Vector3;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let law = match args.next().as_deref() {
        None | Some("2") => LawKind::Proposed,
        Some("1") => LawKind::ConventionalGfo,
        Some("0") => LawKind::ConventionalCentroid,
        Some(other) => return Err(format!("law must be 0, 1 or 2, not {other:?}").into()),
    };
    let repeats: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(5);
    let friction_enforced = match args.next().as_deref() {
        None | Some("bonded") | Some("false") => false,
        Some("enforced") | Some("true") => true,
        Some(other) => {
            return Err(format!("contacts must be `bonded` or `enforced`, not {other:?}").into());
        }
    };

    let mut walls = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let (wall, summary) = run(law, friction_enforced)?;
        println!("{wall:.4} s  {summary}");
        walls.push(wall);
    }
    walls.sort_by(f64::total_cmp);
    println!(
        "median wall time of the 15 s paper scenario, linked as libraries: {:.4} s (min {:.4}, max {:.4}, {} runs)",
        walls[walls.len() / 2],
        walls[0],
        walls[walls.len() - 1],
        walls.len()
    );
    Ok(())
}

/// The `blind-grasp` controller as the master's [`SampledController`]: the controller
/// FMU's tick without FMI (the sensors copied into the law's input, the torques out).
struct LinkedController {
    ctrl: Controller,
    dims: HandDims,
    ts: f64,
    /// The law's input, filled from the master's sample each tick (qd stays 0: the
    /// paper's controller does not use it, the FMU gets none either).
    input: HandSensors,
    scales: (f64, f64),
    /// e = x − r of the last tick.
    e_last: [f64; 6],
    trace: bool,
    trace2: bool,
}

impl SampledController for LinkedController {
    fn dims(&self) -> HandDims {
        self.dims
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> MasterResult<f64> {
        Ok(self.ts)
    }
    fn tick(&mut self, k: u64, _t: f64, s: &SensorSample, tau: &mut [f64]) -> MasterResult<()> {
        self.input.q.as_mut_slice().copy_from_slice(&s.q);
        self.input.n_g_P = Vector3::from(s.n_g);
        for (i, p) in self.input.p_fc_F.iter_mut().enumerate() {
            *p = Vector3::new(s.p_fc[3 * i], s.p_fc[3 * i + 1], s.p_fc[3 * i + 2]);
        }
        self.input.contact_valid.copy_from_slice(&s.contact_valid);
        let out = self.ctrl.tick(&self.input);
        if self.trace2 && k < 12 {
            let z: Vec<String> = out.z.iter().map(|v| format!("{v:.3}")).collect();
            let um: Vec<String> = out.u_m.iter().map(|v| format!("{v:.3}")).collect();
            let u: Vec<String> = out.u.iter().map(|v| format!("{v:.3}")).collect();
            eprintln!("k={k} {:?}\n  u_m={um:?}\n  z={z:?}\n  u={u:?}", out.status);
        }
        if self.trace && (k < 5 || k.is_multiple_of(100)) {
            eprintln!(
                "k={k} status={:?} |u|={:.3e} e={:?}",
                out.status,
                out.u.amax(),
                out.e.as_slice()
            );
        }
        tau.copy_from_slice(out.u.as_slice());
        self.e_last.copy_from_slice(out.e.as_slice());
        Ok(())
    }
    fn advance(&mut self, _t: f64, _h: f64) -> MasterResult<()> {
        Ok(())
    }
    fn record_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn hand_model_scales(&self) -> Option<(f64, f64)> {
        Some(self.scales)
    }
    fn record(&mut self, _out: &mut Vec<f64>) -> MasterResult<()> {
        Ok(())
    }
    fn stop(&mut self) -> MasterResult<()> {
        Ok(())
    }
}

/// The `hand-object-plant` plant as the master's [`Hand`]: the plant FMU's step
/// without FMI, with the run's friction figures kept per contact.
struct LinkedPlant {
    sc: Scenario,
    st: PlantState,
    ws: PlantWorkspace,
    sensors: HandSensors,
    input: PlantInput,
    dims: HandDims,
    p0: Vector3<f64>,
    mu: f64,
    beta_max: Vec<f64>,
    t_above: Vec<f64>,
    trace2: bool,
    steps: u64,
}

fn plant_error(e: impl std::fmt::Display) -> RunnerError {
    RunnerError::Protocol {
        fmu: "linked plant".into(),
        what: e.to_string(),
    }
}

impl Hand for LinkedPlant {
    fn dims(&self) -> HandDims {
        self.dims
    }
    fn start(&mut self, _t0: f64, _t_end: f64) -> MasterResult<()> {
        Ok(())
    }
    fn read_sensors(&mut self, out: &mut SensorSample) -> MasterResult<()> {
        self.sc.model.sense(&mut self.st, &mut self.sensors);
        let s = &self.sensors;
        out.q.copy_from_slice(s.q.as_slice());
        out.n_g.copy_from_slice(s.n_g_P.as_slice());
        for (i, p) in s.p_fc_F.iter().enumerate() {
            out.p_fc[3 * i..3 * i + 3].copy_from_slice(p.as_slice());
        }
        out.contact_valid.copy_from_slice(&s.contact_valid);
        out.contacts_fresh = true;
        Ok(())
    }
    fn apply_torque(&mut self, tau: &[f64]) -> MasterResult<()> {
        self.input.u_Nm.copy_from_slice(tau);
        Ok(())
    }
    fn advance(&mut self, _t: f64, h: f64) -> MasterResult<()> {
        if self.trace2 && self.steps < 12 {
            let fz: Vec<String> = self
                .st
                .reports
                .iter()
                .map(|r| format!("{:.3}/{:.3}/{:.3}", r.f_C_N.x, r.f_C_N.y, r.f_C_N.z))
                .collect();
            eprintln!("  plant f_C={fz:?}");
        }
        self.sc
            .model
            .step(&mut self.st, &mut self.ws, &self.input, h)
            .map_err(plant_error)?;
        self.steps += 1;
        for (i, r) in self.st.reports.iter().enumerate() {
            self.beta_max[i] = self.beta_max[i].max(r.beta);
            if r.beta > self.mu {
                self.t_above[i] += h;
            }
        }
        Ok(())
    }
    fn stop(&mut self) -> MasterResult<()> {
        Ok(())
    }
    fn hand_model_scales(&self) -> Option<(String, f64, f64)> {
        let h = &self.sc.file.hand;
        Some((
            format!("scenario {}", self.sc.file.name),
            h.length_scale,
            h.mass_scale,
        ))
    }
}

/// No recording: the benchmark times the loop, not a CSV.
struct Discard;

impl RowSink for Discard {
    fn begin(&mut self, _columns: &[String]) -> MasterResult<()> {
        Ok(())
    }
    fn push(&mut self, _row: &[f64]) -> MasterResult<()> {
        Ok(())
    }
}

/// One 15 s run; returns the wall time and a one-line summary.
fn run(law: LawKind, friction_enforced: bool) -> Result<(f64, String), Box<dyn std::error::Error>> {
    let start = Instant::now();
    let sc = match std::env::var("PAPER_LINKED_SCENARIO") {
        Ok(path) => Scenario::from_path(path)?,
        Err(_) => Scenario::by_name("paper-sim")?,
    };
    // the plant FMU's `friction_enforced` parameter: rebuild with that contact model
    let sc = sc.with_friction_enforced(friction_enforced)?;
    let mut params = ControllerParams::table_i(law);
    // the paper job's setting: no joint-range check (the paper's model has no limits)
    params.joint_limit_tol = f64::INFINITY;
    if let Ok(v) = std::env::var("PAPER_LINKED_EPSILON") {
        params.epsilon = v.parse()?;
    }
    let ts = params.ts;
    // the controller's nominal hand at the scenario's scales (as the FMU's defaults)
    let mut cfg = HandConfig::paper_default(sc.file.hand.length_scale);
    cfg.mass_scale = sc.file.hand.mass_scale;
    let hand = HandModel::allegro(&cfg)?;
    let scales = (cfg.length_scale, cfg.mass_scale);
    let ctrl = Controller::new(hand, params)?;
    let model = &sc.model;
    let dims = HandDims {
        n_joints: model.n_joints(),
        n_contacts: model.n_fingers(),
    };
    let trace = std::env::var_os("PAPER_LINKED_TRACE").is_some();
    let trace2 = std::env::var_os("PAPER_LINKED_TRACE2").is_some();
    let mut controller = LinkedController {
        ctrl,
        dims,
        ts,
        input: model.sensors_buffer(),
        scales,
        e_last: [0.0; 6],
        trace,
        trace2,
    };
    let mu = sc.file.contact.mu;
    let t_end = sc.file.duration_s;
    let mut plant = LinkedPlant {
        st: sc.initial.clone(),
        ws: model.workspace(),
        sensors: model.sensors_buffer(),
        input: PlantInput::zeros(dims.n_joints),
        dims,
        p0: sc.initial.object.p_P_m,
        mu,
        beta_max: vec![0.0; dims.n_contacts],
        t_above: vec![0.0; dims.n_contacts],
        trace2,
        steps: 0,
        sc,
    };
    let failure = run_closed_loop_into(
        &mut controller,
        &mut plant,
        &RunOptions { t0: 0.0, t_end },
        &mut Discard,
    )?;
    if let Some(e) = failure {
        return Err(e.into());
    }
    let wall = start.elapsed().as_secs_f64();
    let e = controller.e_last;
    let ep = (e[0].powi(2) + e[1].powi(2) + e[2].powi(2)).sqrt();
    let eo = (e[3].powi(2) + e[4].powi(2) + e[5].powi(2)).sqrt();
    let d = (plant.st.object.p_P_m - plant.p0).norm();
    let (beta_max, t_above) = (&plant.beta_max, &plant.t_above);
    Ok((
        wall,
        format!(
            "|e_p| = {ep:.3e} m, |e_o| = {eo:.3e} rad, object moved {d:.3e} m, max beta {beta_max:.3?} (mu {mu}), time above mu {t_above:.3?} s"
        ),
    ))
}
