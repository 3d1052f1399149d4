//! Section IV-B of the paper linked as libraries: Table II's controller on the real-size
//! (scale 1) Allegro plant, the reference r = x(0) + Δr with Δr = (r_x, 0, 0, 0, 0, r_ψ),
//! and the figures the experiments job reports (held or dropped, max β, time above μ,
//! final errors against v_p and v_o, object displacement). "Above μ" is the jobs' one
//! slip rule, [`grasp_jobs::slip::above_mu`]: β finite and β > μ(1 + δ) with δ =
//! [`grasp_jobs::slip::SLIP_TOLERANCE`]; a contact in tension (β = +∞) is counted
//! apart, as the experiments job does.

use blind_grasp::{Controller, ControllerParams, IntegralStop, LawKind};
use grasp_jobs::slip::above_mu;
use hand_model::{HandConfig, HandModel};
use hand_object_plant::{PlantInput, Scenario};
use nalgebra::Vector6;

/// Error bound v_p of the integral stop of (12) (Table II experiments) [m].
pub const V_P_M: f64 = 0.005;
/// Error bound v_o of the integral stop of (12) [rad].
pub const V_O_RAD: f64 = 0.07;
/// The rotation task of Fig. 9: r_ψ = 0.1 rad about the task frame's Z axis.
pub const R_PSI_RAD: f64 = 0.1;
/// The translation task along X. The paper gives no r_x; 0.01 m is chosen: twice
/// v_p (so the task is not already inside the bound at t = 0) and well inside the
/// fingers' workspace around the grasp (about 3 cm of reach each way at scale 1).
pub const R_X_M: f64 = 0.01;
/// A contact lost for good or an object moved further than this from its start
/// (beyond the task) counts as dropped [m].
pub const DROP_DISPLACEMENT_M: f64 = 0.05;

/// The manipulation task of the experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Task {
    /// Δr = (0, 0, 0, 0, 0, r_ψ).
    Rotate,
    /// Δr = (r_x, 0, 0, 0, 0, 0).
    Translate,
    /// Δr = 0 (hold the initial pose; creep tests).
    Hold,
}

impl Task {
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "rotate" | "rotation" => Ok(Self::Rotate),
            "translate" | "translation" => Ok(Self::Translate),
            "hold" => Ok(Self::Hold),
            o => Err(format!("task: rotate|translate|hold, not {o:?}")),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Self::Rotate => "rotate",
            Self::Translate => "translate",
            Self::Hold => "hold",
        }
    }
    /// Δr of the task.
    pub fn delta_r(self) -> Vector6<f64> {
        match self {
            Self::Rotate => Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, R_PSI_RAD),
            Self::Translate => Vector6::new(R_X_M, 0.0, 0.0, 0.0, 0.0, 0.0),
            Self::Hold => Vector6::zeros(),
        }
    }
}

pub fn parse_law(s: &str) -> Result<LawKind, String> {
    match s {
        "0" | "centroid" | "conventional-centroid" => Ok(LawKind::ConventionalCentroid),
        "1" | "gfo" | "conventional-gfo" => Ok(LawKind::ConventionalGfo),
        "2" | "proposed" => Ok(LawKind::Proposed),
        o => Err(format!("law: centroid|gfo|proposed, not {o:?}")),
    }
}

/// Table II: K_p, K_i, K_d diagonals, μ̃ = 2.5 (α = 0, so μ̂ = μ̃), ε = 1.25, K_f = 80,
/// the integral stop with v_p, v_o; T_s = 3 ms. The joint-range check stays on (the
/// real hand has limits).
pub fn table_ii(law: LawKind) -> ControllerParams {
    ControllerParams {
        law,
        kp: [200.0, 200.0, 200.0, 1.15, 1.15, 1.15],
        ki: [30.0, 30.0, 30.0, 0.4, 0.4, 0.4],
        kd: [0.005, 0.005, 0.005, 0.05, 0.05, 0.05],
        kf: 80.0,
        mu_hat: 2.5,
        alpha_rad: 0.0,
        epsilon: 1.25,
        integral_stop: Some(IntegralStop {
            v_p: V_P_M,
            v_o: V_O_RAD,
        }),
        ts: 0.003,
        ..ControllerParams::default()
    }
}

/// What one experiment run gave.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentResult {
    pub held: bool,
    /// max β_i over the run (∞ if a bonded contact pulled).
    pub max_beta: Vec<f64>,
    /// Time with β_i > μ(1 + δ), β_i finite ([`above_mu`]) [s].
    pub time_above_mu: Vec<f64>,
    /// Time with contact i active and in tension (β_i = +∞) [s].
    pub tension_time: Vec<f64>,
    /// Time with the contact slipping (Coulomb cap active) [s].
    pub time_slipping: Vec<f64>,
    pub mu: f64,
    /// Final error (‖e_1..3‖_∞ [m], ‖e_4..6‖_∞ [rad]) of the last law tick.
    pub final_e_p_inf: f64,
    pub final_e_o_inf: f64,
    /// Largest ‖e_1..3‖_∞ over the last second [m].
    pub late_e_p_inf_max: f64,
    pub final_e_psi: f64,
    /// ‖p_o(t_end) − p_o(0)‖ [m].
    pub displacement_m: f64,
    /// p_o(t_end) in P [m].
    pub final_p_o_m: [f64; 3],
    /// Ticks whose output was not the law's (rejected input or solver failure).
    pub rejected_ticks: usize,
    pub ticks: usize,
    /// When a contact was first lost [s].
    pub first_contact_lost_s: Option<f64>,
    /// e(t) of every tick (6 per tick) and t.
    pub t: Vec<f64>,
    pub e: Vec<[f64; 6]>,
}

impl std::fmt::Display for ExperimentResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} max beta {:.3?} (mu {}) above mu {:.3?} s tension {:.3?} s slipping {:.3?} s |e_p|inf {:.2e} m |e_o|inf {:.2e} rad e_psi {:.3e} moved {:.3e} m rejected {}/{} lost {:?} p_o {:.7?}",
            if self.held { "held" } else { "DROPPED" },
            self.max_beta,
            self.mu,
            self.time_above_mu,
            self.tension_time,
            self.time_slipping,
            self.final_e_p_inf,
            self.final_e_o_inf,
            self.final_e_psi,
            self.displacement_m,
            self.rejected_ticks,
            self.ticks,
            self.first_contact_lost_s,
            self.final_p_o_m
        )
    }
}

fn inf3(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Runs one experiment on a built scenario (its contact model as built) for `t_end` s.
pub fn run(
    sc: &Scenario,
    law: LawKind,
    task: Task,
    t_end: f64,
    trace: bool,
) -> Result<ExperimentResult, Box<dyn std::error::Error>> {
    let params = table_ii(law);
    let ts = params.ts;
    let mut cfg = HandConfig::paper_default(sc.file.hand.length_scale);
    cfg.mass_scale = sc.file.hand.mass_scale;
    let hand = HandModel::allegro(&cfg)?;
    let model = &sc.model;
    let mut st = sc.initial.clone();
    let mut sensors = model.sensors_buffer();
    let mut ws = model.workspace();
    // r = x(0) + Δr from the first tick on (as the experiments job sets the FMU's
    // `reference`): x(0) from a probe controller's first tick on the same sample; the
    // PID takes e_{-1} = e_0, so the step gives no derivative kick.
    let mut params = params;
    {
        let mut probe = Controller::new(hand.clone(), params.clone())?;
        model.sense(&mut st.clone(), &mut sensors);
        let out = probe.tick(&sensors);
        if !out.status.is_law_output() {
            return Err(format!("first tick gave no law output: {:?}", out.status).into());
        }
        let r = out.x + task.delta_r();
        let mut rr = [0.0; 6];
        rr.copy_from_slice(r.as_slice());
        params.reference = Some(rr);
    }
    let mut ctrl = Controller::new(hand, params)?;
    let mut input = PlantInput::zeros(model.n_joints());
    let p0 = st.object.p_P_m;
    let n = model.n_fingers();
    let mu = sc.file.contact.mu;
    let n_steps = (t_end / ts).round() as usize;
    let mut r = ExperimentResult {
        held: true,
        max_beta: vec![0.0; n],
        time_above_mu: vec![0.0; n],
        tension_time: vec![0.0; n],
        time_slipping: vec![0.0; n],
        mu,
        final_e_p_inf: f64::NAN,
        final_e_o_inf: f64::NAN,
        late_e_p_inf_max: 0.0,
        final_e_psi: f64::NAN,
        displacement_m: 0.0,
        final_p_o_m: [0.0; 3],
        rejected_ticks: 0,
        ticks: 0,
        first_contact_lost_s: None,
        t: Vec::with_capacity(n_steps + 1),
        e: Vec::with_capacity(n_steps + 1),
    };
    for k in 0..=n_steps {
        let t = k as f64 * ts;
        model.sense(&mut st, &mut sensors);
        let out = ctrl.tick(&sensors);
        r.ticks += 1;
        if out.status.is_law_output() {
            let e = out.e;
            r.final_e_p_inf = inf3(&e.as_slice()[..3]);
            r.final_e_o_inf = inf3(&e.as_slice()[3..]);
            r.final_e_psi = e[5];
            if t >= t_end - 1.0 {
                r.late_e_p_inf_max = r.late_e_p_inf_max.max(r.final_e_p_inf);
            }
            let mut ee = [0.0; 6];
            ee.copy_from_slice(e.as_slice());
            r.t.push(t);
            r.e.push(ee);
        } else {
            if r.rejected_ticks == 0 && trace {
                eprintln!("first rejected tick t={t:.3}: {:?}", out.status);
            }
            r.rejected_ticks += 1;
        }
        if trace && (k < 8 || k % 100 == 0) {
            eprintln!(
                "t={t:.3} {:?} e={:.4?} beta={:.3?} f_n={:.3?} slip={:?}",
                out.status,
                out.e.as_slice(),
                st.reports.iter().map(|c| c.beta).collect::<Vec<_>>(),
                st.reports.iter().map(|c| c.f_C_N.z).collect::<Vec<_>>(),
                st.reports.iter().map(|c| c.slipping).collect::<Vec<_>>(),
            );
        }
        input.u_Nm.copy_from_slice(out.u.as_slice());
        if k == n_steps {
            break;
        }
        model.step(&mut st, &mut ws, &input, ts)?;
        for (i, c) in st.reports.iter().enumerate() {
            if !c.active && r.first_contact_lost_s.is_none() {
                r.first_contact_lost_s = Some(t + ts);
            }
            r.max_beta[i] = r.max_beta[i].max(c.beta);
            if above_mu(c.beta, mu) {
                r.time_above_mu[i] += ts;
            } else if c.active && c.beta == f64::INFINITY {
                r.tension_time[i] += ts;
            }
            if c.slipping {
                r.time_slipping[i] += ts;
            }
        }
    }
    r.displacement_m = (st.object.p_P_m - p0).norm();
    r.final_p_o_m.copy_from_slice(st.object.p_P_m.as_slice());
    let all_on = st.reports.iter().all(|c| c.active);
    r.held = all_on && r.displacement_m < DROP_DISPLACEMENT_M;
    Ok(r)
}
