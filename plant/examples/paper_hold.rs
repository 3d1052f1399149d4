//! The 15 s paper scenario under the joint-space holding controller (the second
//! benchmark of `benches/step.rs`) as a plain binary, for profilers
//! (`valgrind --tool=callgrind`, `perf`). Prints the wall time, the final object
//! position and a hash of the bits of every state along the run (a determinism and
//! bit-identity fingerprint); with `PAPER_HOLD_REPS=N`, runs N times and also prints
//! the median, min and max wall time. With an argument `PATH`, writes the object position of
//! every period to PATH (one line `t x y z`, full precision) for comparisons. With
//! `PAPER_HOLD_BONDED=1`, the contacts are bonded (the paper's method,
//! `friction_enforced = false`, one 3 ms substep) instead of compliant (24 substeps);
//! `PAPER_HOLD_SUBSTEPS=N` sets the substeps per period of either,
//! `PAPER_HOLD_MASS_SCALE=S` the hand's mass scale, and `PAPER_HOLD_DP45=RTOL,ATOL,HMAX`
//! replaces the RK4 integrator by the adaptive DP45 (for convergence checks);
//! `PAPER_HOLD_ROS2=H` integrates the compliant contacts with the linearly implicit
//! ROS2 at substeps of at most H seconds instead.
use hand_object_plant::*;

fn main() {
    let out = std::env::args().nth(1);
    let bonded = std::env::var_os("PAPER_HOLD_BONDED").is_some();
    // paper-sim with a 5 N squeeze: the joint-space holding controller keeps the box
    // with it (the shipped 0.5 N is what the paper's law starts from).
    let text = hand_object_plant::scenario::ScenarioFile::embedded("paper-sim")
        .unwrap()
        .replace("normal_force_N = 0.5", "normal_force_N = 5.0")
        .replace(
            "friction_enforced = true",
            if bonded {
                "friction_enforced = false"
            } else {
                "friction_enforced = true"
            },
        );
    // PAPER_HOLD_SUBSTEPS=N: N RK4 substeps per period instead of the scenario's
    // (for convergence checks against the fingerprint printed below)
    let text = match std::env::var("PAPER_HOLD_SUBSTEPS") {
        Ok(n) => text
            .replace(
                "bonded_max_substep_s = 0.003",
                &format!("bonded_substeps = {n}"),
            )
            .replace("substeps = 24", &format!("substeps = {n}")),
        Err(_) => text,
    };
    let text = match std::env::var("PAPER_HOLD_MASS_SCALE") {
        Ok(v) => text.replace("mass_scale = 10.0", &format!("mass_scale = {v}")),
        Err(_) => text,
    };
    let text = match std::env::var("PAPER_HOLD_DP45") {
        Ok(v) => {
            let i = text.find("[integrator]").unwrap();
            let j = text[i + 1..]
                .find("\n[")
                .map(|j| i + 1 + j)
                .unwrap_or(text.len());
            let mut it = v.split(',');
            let (r, a, hmax) = (it.next().unwrap(), it.next().unwrap(), it.next().unwrap());
            format!(
                "{}[integrator]\nkind = \"dp45\"\nrtol = {r}\natol = {a}\nh_max_s = {hmax}\nh_min_s = 1e-9\n{}",
                &text[..i],
                &text[j..]
            )
        }
        Err(_) => text,
    };
    let mut sc = Scenario::from_toml(&text, "paper-sim-5N").unwrap();
    // PAPER_HOLD_RK4=1: compliant contacts on RK4 with the scenario's 24 substeps per
    // period (the default before the trapezoidal method; PAPER_HOLD_SUBSTEPS=N sets N)
    if !bonded && std::env::var_os("PAPER_HOLD_RK4").is_some() {
        let n = std::env::var("PAPER_HOLD_SUBSTEPS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(24);
        sc.model = sc.model.with_integrator(Integrator::Rk4Substeps(n));
    }
    // PAPER_HOLD_ROS2=H: the linearly implicit ROS2 with substeps of at most H seconds
    if let Ok(h) = std::env::var("PAPER_HOLD_ROS2") {
        sc.model = sc
            .model
            .with_integrator(Integrator::Ros2MaxSubstep(h.parse().unwrap()));
    }
    // PAPER_HOLD_TRAP=TOL_M,TOL_RAD,HMAX: the trapezoidal Rosenbrock-W method
    if let Ok(v) = std::env::var("PAPER_HOLD_TRAP") {
        let p: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        sc.model = sc.model.with_integrator(Integrator::Trapezoidal {
            tol_m: p[0],
            tol_rad: p[1],
            h_max_s: p[2],
        });
    }
    let reps: usize = std::env::var("PAPER_HOLD_REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1)
        .max(1);
    let mut walls = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let r = run(&sc, out.is_some());
        walls.push(r.0);
        last = Some(r);
    }
    let (wall, hash, s, log) = last.unwrap();
    walls.sort_unstable();
    let p = s.object.p_P_m;
    let d = p - sc.initial.object.p_P_m;
    println!(
        "15 s simulated in {:.1} ms wall; final p_o = ({:e}, {:e}, {:e}); drift {:.3e} m; state hash {hash:016x}",
        wall.as_secs_f64() * 1e3,
        p.x,
        p.y,
        p.z,
        d.norm()
    );
    if reps > 1 {
        println!(
            "{} over {reps} runs: median {:.1} ms, min {:.1} ms, max {:.1} ms",
            if bonded { "bonded" } else { "compliant" },
            walls[reps / 2].as_secs_f64() * 1e3,
            walls[0].as_secs_f64() * 1e3,
            walls[reps - 1].as_secs_f64() * 1e3
        );
    }
    eprintln!(
        "substeps per period (accepted and rejected, mean): {:.2}",
        SUBSTEPS.load(std::sync::atomic::Ordering::Relaxed) as f64 / (reps * sc.n_periods()) as f64
    );
    if let Some(path) = out {
        std::fs::write(path, log).unwrap();
    }
}

/// Substeps taken (accepted and rejected) over all runs.
static SUBSTEPS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// One 15 s run: wall time, the bit fingerprint, the final state and (with `log`) the
/// object position of every period.
fn run(sc: &Scenario, log_positions: bool) -> (std::time::Duration, u64, PlantState, String) {
    let dt = sc.file.sample_period_s;
    let mut h = sc.holding_controller().unwrap();
    let mut s = sc.initial.clone();
    let mut ws = sc.model.workspace();
    let mut u = PlantInput::zeros(sc.model.n_joints());
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut mix = |x: f64| {
        hash ^= x.to_bits();
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    };
    let mut log = String::new();
    let t0 = std::time::Instant::now();
    for _ in 0..sc.n_periods() {
        h.torques(&sc.model, &s, &mut ws, &mut u.u_Nm).unwrap();
        let info = sc.model.step(&mut s, &mut ws, &u, dt).unwrap();
        SUBSTEPS.fetch_add(
            info.substeps + info.rejected,
            std::sync::atomic::Ordering::Relaxed,
        );
        s.q.iter().chain(&s.qd).for_each(|&x| mix(x));
        s.object.p_P_m.iter().for_each(|&x| mix(x));
        s.object.q_PO.coords.iter().for_each(|&x| mix(x));
        s.object.v_P_m_per_s.iter().for_each(|&x| mix(x));
        s.object.w_P_rad_per_s.iter().for_each(|&x| mix(x));
        for (c, r) in s.contacts.iter().zip(&s.reports) {
            c.anchor_O_m.iter().for_each(|&x| mix(x));
            r.f_C_N.iter().for_each(|&x| mix(x));
            r.p_fc_F_m.iter().for_each(|&x| mix(x));
        }
        if log_positions {
            let p = s.object.p_P_m;
            log.push_str(&format!("{:e} {:e} {:e} {:e}\n", s.t_s, p.x, p.y, p.z));
        }
    }
    (t0.elapsed(), hash, s, log)
}
