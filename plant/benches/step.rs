//! One 3 ms period with three contacts, and the 15 s paper scenario under the holding
//! controller, with compliant contacts (friction enforced, 24 RK4 substeps per period)
//! and bonded ones (the paper's method, one 3 ms substep). `cargo bench -p hand-object-plant
//! --bench step`; `plant/examples/paper_hold.rs` is the same 15 s run as a plain
//! binary (medians of repeated runs, a bit-identity fingerprint, for profilers).
use criterion::{Criterion, criterion_group, criterion_main};
use hand_object_plant::*;
use std::hint::black_box;

/// paper-sim with a 5 N squeeze (the joint-space holding controller keeps the box with
/// it; the shipped 0.5 N is what the paper's law starts from), compliant or bonded.
fn scenario(bonded: bool) -> Scenario {
    let text = hand_object_plant::scenario::ScenarioFile::embedded("paper-sim")
        .unwrap()
        .replace("normal_force_N = 0.5", "normal_force_N = 5.0");
    let sc = Scenario::from_toml(&text, "paper-sim-5N").unwrap();
    if bonded {
        sc.with_friction_enforced(false).unwrap()
    } else {
        sc
    }
}

fn bench(c: &mut Criterion) {
    for (label, bonded) in [("compliant", false), ("bonded", true)] {
        let sc = scenario(bonded);
        let dt = sc.file.sample_period_s;
        let hold = sc.holding_controller().unwrap();
        let mut ws = sc.model.workspace();
        let mut inp = PlantInput::zeros(sc.model.n_joints());
        hold.clone()
            .torques(&sc.model, &sc.initial, &mut ws, &mut inp.u_Nm)
            .unwrap();
        c.bench_function(&format!("paper-sim one 3 ms period, {label}"), |b| {
            b.iter(|| {
                let mut s = sc.initial.clone();
                sc.model.step(&mut s, &mut ws, black_box(&inp), dt).unwrap();
                black_box(s.object.p_P_m)
            })
        });
        let mut g = c.benchmark_group("paper-sim 15 s");
        g.sample_size(10);
        g.bench_function(
            format!("15 s held by the holding controller, {label}"),
            |b| {
                b.iter(|| {
                    let mut s = sc.initial.clone();
                    let mut h = hold.clone();
                    let mut u = PlantInput::zeros(sc.model.n_joints());
                    for _ in 0..sc.n_periods() {
                        h.torques(&sc.model, &s, &mut ws, &mut u.u_Nm).unwrap();
                        sc.model.step(&mut s, &mut ws, &u, dt).unwrap();
                    }
                    black_box(s.object.p_P_m)
                })
            },
        );
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
