//! The paper's closed loop linked directly as libraries (no FMI): the
//! `blind-grasp` controller and the `hand-object-plant` plant, coupled exactly as
//! the co-simulation masters couple the two FMUs (Gauss–Seidel, controller first,
//! ticks counted as integers, t_k = k·T_s).
//!
//! It is the baseline the FMU co-simulation is timed against:
//!
//!     cargo run --release -p grasp-examples --example paper_linked -- [law] [repeats]
//!
//! `law` is 0 (conventional-centroid), 1 (conventional-gfo) or 2 (proposed,
//! default). Prints the wall time of each 15 s run, their median, the final task
//! error, the object displacement, and per contact the largest β and the time
//! spent above μ.
//!
//! Environment, for experiments: `PAPER_LINKED_SCENARIO` (a scenario TOML path
//! instead of the built-in `paper-sim`), `PAPER_LINKED_MASS_SCALE` (the
//! controller's hand-model mass scale, to match a scenario's `[hand] mass_scale`),
//! `PAPER_LINKED_TRACE` / `PAPER_LINKED_TRACE2` (per-tick traces on stderr).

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

    let mut walls = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let (wall, summary) = run(law)?;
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
fn run(law: LawKind) -> Result<(f64, String), Box<dyn std::error::Error>> {
    let start = Instant::now();
    let sc = match std::env::var("PAPER_LINKED_SCENARIO") {
        Ok(path) => Scenario::from_path(path)?,
        Err(_) => Scenario::by_name("paper-sim")?,
    };
    let mut params = ControllerParams::table_i(law);
    if let Ok(v) = std::env::var("PAPER_LINKED_EPSILON") {
        params.epsilon = v.parse()?;
    }
    if let Ok(v) = std::env::var("PAPER_LINKED_JOINT_TOL") {
        params.joint_limit_tol = v.parse()?;
    }
    let ts = params.ts;
    let mut cfg = HandConfig::paper_default(10.0);
    if let Ok(ms) = std::env::var("PAPER_LINKED_MASS_SCALE") {
        cfg.mass_scale = ms.parse()?;
    }
    let hand = HandModel::allegro(&cfg)?;
    let mut ctrl = Controller::new(hand, params)?;
    let model = &sc.model;
    let mut st = sc.initial.clone();
    let mut sensors = model.sensors_buffer();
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
        if std::env::var_os("PAPER_LINKED_TRACE3").is_some()
            && (k % 50 == 0 && k < 800 || k % 500 == 0)
        {
            let zp: Vec<String> = (0..n)
                .map(|i| {
                    format!(
                        "{:.2}/{:.2}/{:.2}",
                        out.z[3 * i],
                        out.z[3 * i + 1],
                        out.z[3 * i + 2]
                    )
                })
                .collect();
            let fz: Vec<String> = st
                .reports
                .iter()
                .map(|r| format!("{:.2}/{:.2}/{:.2}", r.f_C_N.x, r.f_C_N.y, r.f_C_N.z))
                .collect();
            eprintln!(
                "t={:.2} {:?} e={:.4?}\n  plan {zp:?}\n  real {fz:?}",
                k as f64 * ts,
                out.status,
                out.e.as_slice()
            );
        }
        input.u_Nm.copy_from_slice(out.u.as_slice());
        e_final.copy_from_slice(out.e.as_slice());
        model.step(&mut st, &input, ts)?;
        if std::env::var_os("PAPER_LINKED_QTRACE").is_some() && k % 100 == 0 {
            eprintln!(
                "t={:.2} q={:.2?} pen={:.2e} pco1={:.3?} pfc1={:.3?} anchor1={:.2e}",
                k as f64 * ts,
                st.q,
                st.reports[1].penetration_m,
                st.reports[1].p_co_O_m.as_slice(),
                st.reports[1].p_fc_F_m.as_slice(),
                st.contacts[1].anchor_O_m.norm()
            );
        }
        if std::env::var_os("PAPER_LINKED_BTRACE").is_some()
            && st.reports.iter().any(|r| r.beta > mu)
        {
            eprintln!(
                "t={:.3} beta={:.3?} fC={:.2?} e={:.4?}",
                (k + 1) as f64 * ts,
                st.reports.iter().map(|r| r.beta).collect::<Vec<_>>(),
                st.reports
                    .iter()
                    .map(|r| r.f_C_N.as_slice().to_vec())
                    .collect::<Vec<_>>(),
                out.e.as_slice()
            );
        }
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
