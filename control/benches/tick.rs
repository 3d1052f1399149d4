//! One full control tick (kinematics, task frame, PID, QP) on the Allegro pinch grasp;
//! `tick/proposed-pyramid-clarabel` is the same law with the QP forced to clarabel.
//! `cargo bench -p blind-grasp --bench tick`; percentiles: `cargo run --release -p
//! blind-grasp --example tick_percentiles`.
#![allow(non_snake_case)]

use blind_grasp::demo::pinch_sensors;
use blind_grasp::{
    Controller, ControllerParams, FrictionModel, LawKind, QpMethod, QpSettings, TorqueLimits,
};
use criterion::{Criterion, criterion_group, criterion_main};
/// The paper's simulation: the 10× Allegro with Table I gains.
const SCALE: f64 = 10.0;
/// A torque box so that (18) has its rows (Table I gives none).
const TAU_MAX: f64 = 7.0;

use hand_model::{HandConfig, HandModel, HandSensors};

fn trajectory(h: &HandModel, len: usize) -> Vec<HandSensors> {
    let q0 = h.nominal_q();
    (0..len)
        .map(|k| {
            let q: Vec<f64> = q0
                .iter()
                .enumerate()
                .map(|(j, v)| {
                    v + 1e-4 * (std::f64::consts::TAU * k as f64 / 256.0 + j as f64).sin()
                })
                .collect();
            pinch_sensors(h, &q).unwrap()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let h = HandModel::allegro(&HandConfig::paper_default(SCALE)).unwrap();
    let traj = trajectory(&h, 256);
    use QpMethod::{ActiveSet, Clarabel};
    for (name, law, friction, method) in [
        (
            "tick/proposed-pyramid",
            LawKind::Proposed,
            FrictionModel::Pyramid,
            ActiveSet,
        ),
        (
            "tick/proposed-pyramid-clarabel",
            LawKind::Proposed,
            FrictionModel::Pyramid,
            Clarabel,
        ),
        (
            "tick/proposed-soc",
            LawKind::Proposed,
            FrictionModel::SecondOrderCone,
            ActiveSet,
        ),
        (
            "tick/conventional-centroid",
            LawKind::ConventionalCentroid,
            FrictionModel::Pyramid,
            ActiveSet,
        ),
    ] {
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
        let mut k = 0;
        c.bench_function(name, |b| {
            b.iter(|| {
                let out = ctl.tick(&traj[k % traj.len()]);
                k += 1;
                std::hint::black_box(out.u[0])
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
