//! Times 10 000 full control ticks on the Allegro pinch grasp and prints percentiles,
//! one line per law in a fixed format (`proposed/pyramid  median … µs  p90 …  p99 …`)
//! so that figures can be compared across versions. `proposed/pyramid-clarabel` is the
//! same law with the QP forced to clarabel (the reference, and the pre-active-set tick).
//! `cargo run --release -p blind-grasp --example tick_percentiles` (`TICK_ONLY=<name>`
//! times one line, `TICK_N=<ticks>` sets the count: for a profiler; `TICK_SLEEP_US=<µs>`
//! sleeps between the ticks, as a HIL loop does while it waits for the bus)
#![allow(non_snake_case)]

use std::time::Instant;

use blind_grasp::active_set::AsPath;
use blind_grasp::demo::pinch_sensors;
use blind_grasp::{
    Controller, ControllerParams, FrictionModel, LawKind, QpMethod, QpSettings, TickStatus,
    TorqueLimits,
};
/// The paper's simulation: the 10× Allegro with Table I gains.
const SCALE: f64 = 10.0;
/// A torque box so that (18) has its rows (Table I gives none).
const TAU_MAX: f64 = 7.0;

use hand_model::{HandConfig, HandModel};

fn main() {
    let h = HandModel::allegro(&HandConfig::paper_default(SCALE)).unwrap();
    let q0 = h.nominal_q();
    let traj: Vec<_> = (0..256)
        .map(|k| {
            let q: Vec<f64> = q0
                .iter()
                .enumerate()
                .map(|(j, v)| {
                    v + 1e-4 * (std::f64::consts::TAU * k as f64 / 256.0 + j as f64).sin()
                })
                .collect();
            pinch_sensors(&h, &q).unwrap()
        })
        .collect();
    use QpMethod::{ActiveSet, Clarabel};
    for (name, law, friction, method) in [
        (
            "proposed/pyramid",
            LawKind::Proposed,
            FrictionModel::Pyramid,
            ActiveSet,
        ),
        (
            "proposed/pyramid-clarabel",
            LawKind::Proposed,
            FrictionModel::Pyramid,
            Clarabel,
        ),
        (
            "proposed/soc",
            LawKind::Proposed,
            FrictionModel::SecondOrderCone,
            ActiveSet,
        ),
        (
            "conventional-gfo/pyramid",
            LawKind::ConventionalGfo,
            FrictionModel::Pyramid,
            ActiveSet,
        ),
        (
            "conventional-centroid",
            LawKind::ConventionalCentroid,
            FrictionModel::Pyramid,
            ActiveSet,
        ),
    ] {
        // TICK_ONLY=<name> times one line only (for a profiler)
        if std::env::var("TICK_ONLY").is_ok_and(|only| only != name) {
            continue;
        }
        let p = ControllerParams {
            law,
            friction_model: friction,
            torque_limits: TorqueLimits::Symmetric(TAU_MAX),
            qp: QpSettings {
                method,
                ..QpSettings::default()
            },
            ..ControllerParams::default()
        };
        let mut ctl = Controller::new(h.clone(), p).unwrap();
        for s in traj.iter().take(100) {
            ctl.tick(s);
        }
        if std::env::var("DIAG").is_ok() {
            let o = ctl.tick(&traj[0]);
            println!("{:?}\n e {:?}\n u_m {:?}", o.diagnostics, o.e, o.u_m);
        }
        let n: usize = std::env::var("TICK_N")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(10_000);
        let mut t = Vec::with_capacity(n);
        let (mut solved, mut relaxed, mut other, mut iters) = (0, 0, 0, 0u64);
        // which solver answered: active set warm / cold, clarabel
        let (mut warm, mut cold, mut clarabel) = (0, 0, 0);
        // TICK_SLEEP_US=<µs>: sleep between ticks, as a HIL loop waits for its frames
        // (cold caches at every tick)
        let sleep = std::env::var("TICK_SLEEP_US")
            .ok()
            .and_then(|v| v.parse::<u64>().ok())
            .map(std::time::Duration::from_micros);
        for k in 0..n {
            if let Some(d) = sleep {
                std::thread::sleep(d);
            }
            let s = &traj[k % traj.len()];
            let t0 = Instant::now();
            let out = ctl.tick(s);
            t.push(t0.elapsed().as_secs_f64() * 1e6);
            iters += out.diagnostics.qp_iterations as u64;
            if let Some(q) = out.diagnostics.qp {
                match (q.hard_status, q.active_set.map(|a| a.path)) {
                    (None, Some(AsPath::Warm)) => warm += 1,
                    (None, _) => cold += 1,
                    (Some(_), _) => clarabel += 1,
                }
            }
            match out.status {
                TickStatus::Solved => solved += 1,
                TickStatus::WrenchRelaxed | TickStatus::MarginRelaxed => relaxed += 1,
                _ => other += 1,
            }
        }
        t.sort_by(f64::total_cmp);
        let pct = |p: f64| t[((n as f64 - 1.0) * p).round() as usize];
        println!(
            "{name:26} median {:7.1} µs  p90 {:7.1}  p99 {:7.1}  max {:7.1}  | solved {solved} relaxed {relaxed} other {other}, mean QP iterations {:.1}, answered by active set warm {warm} cold {cold}, clarabel {clarabel}",
            pct(0.5),
            pct(0.9),
            pct(0.99),
            t[n - 1],
            iters as f64 / n as f64
        );
    }
}
