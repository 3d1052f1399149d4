//! One 3 ms period with three contacts, and the 15 s paper scenario under the holding
//! controller. `cargo bench -p hand-object-plant --bench step`.
use criterion::{Criterion, criterion_group, criterion_main};
use hand_object_plant::*;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    // paper-sim with a 5 N squeeze: the joint-space holding controller keeps the box
    // with it (the shipped 0.5 N is what the paper's law starts from).
    let text = hand_object_plant::scenario::ScenarioFile::embedded("paper-sim")
        .unwrap()
        .replace("normal_force_N = 0.5", "normal_force_N = 5.0");
    let sc = Scenario::from_toml(&text, "paper-sim-5N").unwrap();
    let dt = sc.file.sample_period_s;
    let mut hold = sc.holding_controller().unwrap();
    let mut inp = PlantInput::zeros(sc.model.n_joints());
    let mut st = sc.initial.clone();
    hold.torques(&sc.model, &mut st, &mut inp.u_Nm).unwrap();
    c.bench_function(
        "paper-sim one 3 ms period (3 contacts, 24 RK4 substeps)",
        |b| {
            b.iter(|| {
                let mut s = sc.initial.clone();
                sc.model.step(&mut s, black_box(&inp), dt).unwrap();
                black_box(s.object.p_P_m)
            })
        },
    );
    let mut g = c.benchmark_group("paper-sim 15 s");
    g.sample_size(10);
    g.bench_function("15 s held by the joint-space holding controller", |b| {
        b.iter(|| {
            let mut s = sc.initial.clone();
            let mut h = hold.clone();
            let mut u = PlantInput::zeros(sc.model.n_joints());
            for _ in 0..sc.n_periods() {
                h.torques(&sc.model, &mut s, &mut u.u_Nm).unwrap();
                sc.model.step(&mut s, &u, dt).unwrap();
            }
            black_box(s.object.p_P_m)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
