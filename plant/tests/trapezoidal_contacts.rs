//! The trapezoidal Rosenbrock-W integrator of compliant contacts
//! (`hand_object_plant::trapezoidal`) against RK4 with many substeps as the
//! reference: the model's restitution at impact, the paper hold's path, the slip
//! onset's step, no creep below the cone, and the ringing of the contact forces.
#![allow(non_snake_case)]
mod common;
use common::*;
use hand_object_plant::*;
use nalgebra::Vector3;

/// The default trapezoidal settings of the paper scenario at `tol_m`.
fn trapezoidal(tol_m: f64, tol_rad: f64) -> Integrator {
    Integrator::Trapezoidal {
        tol_m,
        tol_rad,
        h_max_s: 0.0015,
    }
}

/// One point fingertip (0.05 kg, stiff contacts k_n = 10⁶ N/m, Hunt–Crossley c_r =
/// 0.2 s/m) driven at 0.05 m/s into the fixed box face from 0.1 mm away, no gravity,
/// integrated in communication steps of `dt`: the tip's velocity after 40 ms, long
/// after the impact (about 0.3 ms, inside one step), away from the face.
fn impact(integrator: Integrator, dt: f64) -> f64 {
    let (model, mut st) = tip_impact(integrator);
    let (v0, y1) = (IMPACT_V0, IMPACT_Y0);
    let mut ws = model.workspace();
    let inp = PlantInput::zeros(9);
    let n = (0.04 / dt).round() as usize;
    for _ in 0..n {
        model.step(&mut st, &mut ws, &inp, dt).unwrap();
        assert!(
            st.qd[1].abs() <= v0 * (1.0 + 1e-6),
            "tip faster than it came"
        );
    }
    assert!(
        st.q[1] > y1 - 1e-4,
        "the tip did not come back off the face"
    );
    st.qd[1]
}

/// The rebound of the near-elastic impact is the model's: within 1 % of RK4 at 10 µs
/// substeps (0.0495 m/s; measured 0.06 % off with 1 ms communication steps), with 1 ms
/// and 3 ms communication steps, where ROS2 at 1 ms makes it inelastic (0.0002 m/s).
#[test]
fn impact_rebounds_at_the_models_restitution() {
    let v_ref = impact(Integrator::Rk4MaxSubstep(1e-5), 1e-3);
    assert!(v_ref > 0.045 && v_ref < 0.05, "reference rebound {v_ref}");
    for dt in [1e-3, 3e-3] {
        let v = impact(trapezoidal(1e-9, 1e-9), dt);
        eprintln!("rebound: RK4 10 µs {v_ref} m/s, trapezoidal (dt {dt} s) {v} m/s");
        assert!(
            (v - v_ref).abs() <= 0.01 * v_ref,
            "dt {dt}: rebound {v} m/s against {v_ref} m/s"
        );
    }
    let v_ros2 = impact(Integrator::Ros2MaxSubstep(1e-3), 1e-3);
    assert!(
        v_ros2.abs() < 0.01 * v_ref,
        "ROS2 damps the impact: {v_ros2}"
    );
}

/// 0.6 s of the holding run (the contact transient when the controller takes over is
/// where integrators differ most): the object's path within 3e-7 m of RK4 with 48
/// substeps per period (measured 1.6e-7 m at tol_m = 1e-9, 4.1e-8 m at 1e-10; RK4/24
/// is within 1.3e-8 m, ROS2 at 1 ms 1.4e-6 m).
#[test]
fn paper_hold_follows_the_rk4_reference() {
    let n = 200;
    let (reference, _, _) = paper_hold_run(Integrator::Rk4Substeps(48), n, 0.0);
    let (path, _, _) = paper_hold_run(trapezoidal(1e-9, 1e-9), n, 0.0);
    let d = max_distance(&path, &reference);
    eprintln!("trapezoidal: object path within {d:e} m of RK4/48");
    assert!(d <= 3e-7, "{d:e} m");
}

/// An extra force along the box's long axis grows at 20 N/s until the grasp slips: the
/// first period in which a contact slips is that of RK4 with 96 substeps (ROS2 at 1 ms
/// finds it one period late), and over the 0.1 s after it, while the box slides
/// 32 mm, the path stays closer to RK4/96's than RK4/48's does (measured 0.12 mm
/// against 0.96 mm).
#[test]
fn slip_onset_comes_at_the_same_step_as_with_rk4() {
    let n = 80;
    let first_slip = |modes: &[Vec<Mode>]| modes.iter().position(|m| m.contains(&Mode::Slip));
    let (p_ref, m_ref, _) = paper_hold_run(Integrator::Rk4Substeps(96), n, 20.0);
    let (p48, _, _) = paper_hold_run(Integrator::Rk4Substeps(48), n, 20.0);
    let (p, m, _) = paper_hold_run(trapezoidal(1e-9, 1e-9), n, 20.0);
    let k_ref = first_slip(&m_ref).expect("the ramp makes the grasp slip within the run");
    eprintln!(
        "first slipping period: RK4/96 {k_ref}, trapezoidal {:?}",
        first_slip(&m)
    );
    assert_eq!(first_slip(&m), Some(k_ref));
    let end = k_ref + 33;
    assert!(end < n);
    let slid = (p_ref[end] - p_ref[k_ref]).norm();
    let d = max_distance(&p[..=end], &p_ref[..=end]);
    let d48 = max_distance(&p48[..=end], &p_ref[..=end]);
    eprintln!("slid {slid:e} m in 0.1 s; trapezoidal {d:e} m, RK4/48 {d48:e} m off RK4/96");
    assert!(slid > 0.01, "the box did not slide: {slid} m");
    assert!(d < d48, "{d:e} m against RK4/48's {d48:e} m");
}

/// Held below the cone (no ramp) from 0.5 s to 1.5 s, the contact points on the
/// fingertips move as they do with RK4/24 (the grasp rolls slowly under the holding
/// controller, by 2.0 mm in that second) to within 1e-7 m (measured 1.7e-8 m), with
/// every contact sticking: the method adds no creep of its own.
#[test]
fn no_creep_below_the_cone() {
    let n = 500;
    let moved = |points: &[Vec<Vector3<f64>>]| -> Vec<f64> {
        let (a, b) = (&points[166], &points[n - 1]);
        a.iter().zip(b).map(|(x, y)| (x - y).norm()).collect()
    };
    let (_, m_ref, pts_ref) = paper_hold_run(Integrator::Rk4Substeps(24), n, 0.0);
    let (_, m, pts) = paper_hold_run(trapezoidal(1e-9, 1e-9), n, 0.0);
    assert!(m_ref.iter().chain(&m).all(|p| !p.contains(&Mode::Slip)));
    for (i, (d, d_ref)) in moved(&pts).into_iter().zip(moved(&pts_ref)).enumerate() {
        eprintln!("contact {i}: moved {d:e} m (RK4/24: {d_ref:e} m) in 1 s");
        assert!(
            (d - d_ref).abs() <= 1e-7,
            "contact {i}: {d:e} m against {d_ref:e} m"
        );
    }
}

/// A tolerance far below the default (10⁻¹¹ m) through the slip of the load ramp and
/// the box's fall: the stick/slip switches are discontinuities the error estimate
/// cannot resolve, so pairs are accepted at the 1 µs floor, and the next substep never
/// proposed below it. (Before, a pair split from a floor-sized substep could come out
/// a rounding above the floor, be rejected, and be proposed at the floor again until a
/// step exceeded MAX_SUBSTEPS_PER_STEP, at t = 0.53 s.) The run of 1.2 s completes, with
/// the slip at RK4/96's period.
#[test]
fn a_tight_tolerance_through_the_slip_completes() {
    let n = 400;
    let (_, m, _) = paper_hold_run(trapezoidal(1e-11, 1e-11), n, 20.0);
    let (_, m_ref, _) = paper_hold_run(Integrator::Rk4Substeps(96), n, 20.0);
    let first = |modes: &[Vec<Mode>]| modes.iter().position(|m| m.contains(&Mode::Slip));
    assert_eq!(first(&m), first(&m_ref));
}
