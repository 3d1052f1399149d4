//! The linearly implicit ROS2 integrator of compliant contacts (`crate::rosenbrock`):
//! against the fine RK4 reference on the paper scenario, its order as the substep
//! shrinks, contact onset inside a substep, and fast free fingers.
#![allow(non_snake_case)]
mod common;
use common::*;
use hand_object_plant::*;
use nalgebra::Vector3;

/// paper-sim with friction enforced and a 5 N squeeze, under the joint-space holding
/// controller (the `paper_hold` benchmark), `periods` periods: the object position after
/// every period.
fn paper_hold(integrator: Integrator, periods: usize) -> Vec<Vector3<f64>> {
    paper_hold_run(integrator, periods, 0.0).0
}

/// 0.6 s of the holding run (the contact transient when the controller takes over
/// is where the integrators differ most, at t ≈ 0.08 s): ROS2 with 1 ms and 3 ms
/// substeps against RK4 with 48 substeps per period (converged: 24 is within 1.3e-8 m
/// of it). The contact modes ring at about 1.3 kHz in the reference; ROS2 damps them,
/// and the object path differs by their amplitude (measured 1.4 µm at 1 ms, 4.2 µm at
/// 3 ms, over 15 s). With 0.03 ms substeps, which resolve the modes, ROS2 converges to
/// the reference (measured 1.1e-7 m).
#[test]
fn ros2_follows_the_rk4_reference_on_the_paper_hold() {
    let n = 200;
    let reference = paper_hold(Integrator::Rk4Substeps(48), n);
    for (h, tol) in [(1e-3, 3e-6), (3e-3, 1e-5), (3e-5, 3e-7)] {
        let d = max_distance(&paper_hold(Integrator::Ros2MaxSubstep(h), n), &reference);
        eprintln!("ROS2 substep {h} s: object path within {d:e} m of RK4/48");
        assert!(d <= tol, "ROS2 substep {h} s: {d:e} m > {tol:e} m");
    }
}

/// One fingertip driven at 0.05 m/s into a fixed box face through stiff contacts
/// (k_n = 10⁶ N/m, the point tip of 0.05 kg: ω h ≈ 4.5 at h = 1 ms), no gravity.
/// The contact closes inside a substep; without its predicted linearisation the
/// explicit part of the substep threw the tip back at 0.46 m/s, nine times its speed.
/// The tip must leave no faster than it came, and the contact force stays bounded by
/// what the impact can give. With 1 ms substeps the impact is inelastic (rebound
/// 0.0002 m/s): ROS2 damps the contact mode that would give the model's near-elastic
/// rebound (0.049 m/s with RK4 at 10 µs; 0.029 m/s with ROS2 at 0.1 ms).
#[test]
fn ros2_contact_onset_inside_a_substep_gains_no_energy() {
    // finger 1 starts 0.1 mm off the +y face and moves in at 0.05 m/s (closes within
    // the second substep); fingers 2 and 3 far away
    let (model, mut st) = tip_impact(Integrator::Ros2MaxSubstep(1e-3));
    let v0 = IMPACT_V0;
    let mut ws = model.workspace();
    let inp = PlantInput::zeros(9);
    let (mut touched, mut f_max) = (false, 0.0f64);
    for _ in 0..100 {
        model.step(&mut st, &mut ws, &inp, 1e-3).unwrap();
        touched |= st.reports[0].active;
        f_max = f_max.max(st.reports[0].f_C_N.z);
        let v = st.qd[1];
        assert!(
            v.is_finite() && v.abs() <= v0 * (1.0 + 1e-9),
            "tip speed {v} m/s after t = {}",
            st.t_s
        );
    }
    assert!(touched, "the tip never reached the face");
    assert!(
        st.qd[1].abs() <= 0.01 * v0,
        "rebound {} m/s: not the inelastic impact of 1 ms substeps",
        st.qd[1]
    );
    // the impact's peak force, M v ω at most (elastic), 0.05 · 0.05 · 4472 = 11 N
    assert!(f_max <= 11.2, "peak force {f_max} N");
}

/// The free Allegro fingers of paper-sim (the object taken away) spun up by constant
/// torques for 1.5 s to over 100 rad/s: the gyroscopic terms then turn faster than a
/// period, where Heun's explicit part of ROS2 amplifies them unless its substeps follow
/// the rates (`ROS2_MAX_TURN_RAD`; without it the run reached 10⁵⁶ rad/s). Fingers 2
/// and 3 tumble chaotically (RK4 with 24 and 96 substeps differ by radians there);
/// finger 1 does not and must stay on the path of RK4 with 96 substeps (measured
/// 7e-3 rad after 78 rad of travel), and no joint may run faster than the reference's
/// fastest.
#[test]
fn ros2_follows_fast_free_fingers() {
    let sc = Scenario::by_name("paper-sim").unwrap();
    let mut o = sc.initial.object;
    o.p_P_m += Vector3::new(0.0, 0.0, 1e3);
    let run = |integrator| {
        let model = sc.model.with_integrator(integrator);
        let mut st = model
            .initial_state(&sc.initial.q, &sc.initial.qd, o)
            .unwrap();
        let mut ws = model.workspace();
        let mut inp = PlantInput::zeros(9);
        for (j, u) in inp.u_Nm.iter_mut().enumerate() {
            *u = if j % 2 == 0 { 40.0 } else { -30.0 };
        }
        for _ in 0..500 {
            model.step(&mut st, &mut ws, &inp, 0.003).unwrap();
        }
        st
    };
    let a = run(Integrator::Ros2MaxSubstep(1e-3));
    let b = run(Integrator::Rk4Substeps(96));
    let fastest = |s: &PlantState| s.qd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    eprintln!(
        "fastest joint: ROS2 {} rad/s, RK4 {} rad/s",
        fastest(&a),
        fastest(&b)
    );
    assert!(fastest(&b) > 100.0, "the fingers did not spin up");
    assert!(
        fastest(&a) <= 1.5 * fastest(&b),
        "ROS2 spun up to {} rad/s",
        fastest(&a)
    );
    for j in 0..3 {
        assert!(
            (a.q[j] - b.q[j]).abs() <= 2e-2,
            "joint {j}: {} vs {} rad",
            a.q[j],
            b.q[j]
        );
    }
}

/// `compliant = "ros2"` in `[integrator]`: ROS2 for friction-enforced contacts, with
/// `max_substep_s` or T_s / `substeps` as its maximum substep; bonded contacts keep
/// RK4 (`bonded_max_substep_s`), and without the key the compliant contacts do too.
#[test]
fn scenario_key_selects_ros2_for_compliant_contacts_only() {
    let shipped = ScenarioFile::embedded("paper-sim").unwrap();
    // the shipped file's compliant contacts are on the trapezoidal method; without the
    // key they are on RK4
    let trapezoidal = "compliant = \"trapezoidal\"\n";
    assert!(shipped.contains(trapezoidal));
    let base = &shipped.replace(trapezoidal, "");
    let build = |text: &str, enforced: bool| {
        let mut f = ScenarioFile::parse(text, "p").unwrap();
        f.contact.friction_enforced = enforced;
        Scenario::build(f, "p").map(|sc| sc.model.config().integrator)
    };
    let max = base.replace(
        "substeps = 24",
        "compliant = \"ros2\"\nmax_substep_s = 0.001",
    );
    assert_eq!(
        build(&max, true).unwrap(),
        Integrator::Ros2MaxSubstep(0.001)
    );
    assert_eq!(
        build(&max, false).unwrap(),
        Integrator::Rk4MaxSubstep(0.003)
    );
    let per_period = base.replace("substeps = 24", "compliant = \"ros2\"\nsubsteps = 3");
    assert_eq!(
        build(&per_period, true).unwrap(),
        Integrator::Ros2MaxSubstep(0.001)
    );
    assert_eq!(build(base, true).unwrap(), Integrator::Rk4Substeps(24));
    let explicit = base.replace("substeps = 24", "compliant = \"rk4\"\nsubsteps = 24");
    assert_eq!(build(&explicit, true).unwrap(), Integrator::Rk4Substeps(24));
    // refused: an unknown method (naming the key), zero substeps, a tiny substep
    let e = ScenarioFile::parse(
        &base.replace("substeps = 24", "compliant = \"euler\"\nsubsteps = 24"),
        "p",
    )
    .map(|_| ())
    .unwrap_err()
    .to_string();
    assert!(e.contains("compliant") || e.contains("euler"), "{e}");
    let zero = base.replace("substeps = 24", "compliant = \"ros2\"\nsubsteps = 0");
    assert!(
        build(&zero, true)
            .unwrap_err()
            .to_string()
            .contains("substeps")
    );
    let tiny = base.replace(
        "substeps = 24",
        "compliant = \"ros2\"\nmax_substep_s = 1e-300",
    );
    assert!(
        build(&tiny, true)
            .unwrap_err()
            .to_string()
            .contains("max_substep_s")
    );
}
