//! The paper's closed loop linked directly as libraries (no FMI): the
//! `blind-grasp` controller and the `hand-object-plant` plant, coupled exactly as
//! the co-simulation masters couple the two FMUs (Gauss–Seidel, controller first,
//! ticks counted as integers, t_k = k·T_s).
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
use hand_model::{HandConfig, HandModel};
use hand_object_plant::{PlantInput, Scenario};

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
    let mut ctrl = Controller::new(hand, params)?;
    let model = &sc.model;
    let mut st = sc.initial.clone();
    let mut sensors = model.sensors_buffer();
    let mut ws = model.workspace();
    let mut input = PlantInput::zeros(model.n_joints());
    let p0 = st.object.p_P_m;
    let n_steps = (sc.file.duration_s / ts).round() as u64;
    let mut e_final = [0.0; 6];
    let n = model.n_fingers();
    let mut beta_max = vec![0.0f64; n];
    let mut t_above = vec![0.0f64; n];
    let mu = sc.file.contact.mu;
    for k in 0..=n_steps {
        model.sense(&mut st, &mut sensors);
        let out = ctrl.tick(&sensors);
        if std::env::var_os("PAPER_LINKED_TRACE2").is_some() && k < 12 {
            let z: Vec<String> = out.z.iter().map(|v| format!("{v:.3}")).collect();
            let um: Vec<String> = out.u_m.iter().map(|v| format!("{v:.3}")).collect();
            let u: Vec<String> = out.u.iter().map(|v| format!("{v:.3}")).collect();
            let fz: Vec<String> = st
                .reports
                .iter()
                .map(|r| format!("{:.3}/{:.3}/{:.3}", r.f_C_N.x, r.f_C_N.y, r.f_C_N.z))
                .collect();
            eprintln!(
                "k={k} {:?}\n  u_m={um:?}\n  z={z:?}\n  u={u:?}\n  plant f_C={fz:?}",
                out.status
            );
        }
        if std::env::var_os("PAPER_LINKED_TRACE").is_some() && (k < 5 || k % 100 == 0) {
            eprintln!(
                "k={k} status={:?} |u|={:.3e} e={:?} qd_max={:.3e}",
                out.status,
                out.u.amax(),
                out.e.as_slice(),
                st.qd.iter().fold(0.0f64, |a, x| a.max(x.abs()))
            );
        }
        input.u_Nm.copy_from_slice(out.u.as_slice());
        e_final.copy_from_slice(out.e.as_slice());
        model.step(&mut st, &mut ws, &input, ts)?;
        for (i, r) in st.reports.iter().enumerate() {
            beta_max[i] = beta_max[i].max(r.beta);
            if r.beta > mu {
                t_above[i] += ts;
            }
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let ep = (e_final[0].powi(2) + e_final[1].powi(2) + e_final[2].powi(2)).sqrt();
    let eo = (e_final[3].powi(2) + e_final[4].powi(2) + e_final[5].powi(2)).sqrt();
    let d = (st.object.p_P_m - p0).norm();
    Ok((
        wall,
        format!(
            "|e_p| = {ep:.3e} m, |e_o| = {eo:.3e} rad, object moved {d:.3e} m, max beta {beta_max:.3?} (mu {mu}), time above mu {t_above:.3?} s"
        ),
    ))
}
