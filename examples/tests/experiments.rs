//! The paper's experimental claims (Section IV-B) on the real-size Allegro plant with
//! Table II's controller, linked as libraries (the experiments job runs the same
//! set-up through the two FMUs). Friction enforced: real slip. 10 s per run.
//!
//! - on the sphere (thermos lid) both laws manipulate without dropping it;
//! - on the glasses case the centroid law slips and drops it while the proposed law
//!   manipulates it;
//! - the proposed law succeeds on both objects for both tasks (the translation task
//!   on the glasses case does NOT come out: see the test asserting the failure);
//! - Fig. 9: the orientation error converges into v_o and the position error stays
//!   inside v_p.

use blind_grasp::LawKind;
use grasp_examples::experiment::{ExperimentResult, R_PSI_RAD, Task, V_O_RAD, V_P_M, run};
use hand_object_plant::Scenario;

const T_END_S: f64 = 10.0;

fn exp(object: &str, law: LawKind, task: Task) -> ExperimentResult {
    let sc = Scenario::by_name(object).unwrap();
    assert!(sc.file.contact.friction_enforced, "{object}: real slip");
    let r = run(&sc, law, task, T_END_S, false).unwrap();
    println!("{object} {law:?} {}: {r}", task.name());
    r
}

#[test]
fn sphere_both_laws_manipulate_it_without_dropping_it() {
    for law in [LawKind::ConventionalCentroid, LawKind::Proposed] {
        for task in [Task::Rotate, Task::Translate] {
            let r = exp("experiment-sphere", law, task);
            assert!(r.held, "{law:?} {task:?}: {r}");
            assert_eq!(r.rejected_ticks, 0, "{law:?} {task:?}: {r}");
            assert!(r.first_contact_lost_s.is_none(), "{law:?} {task:?}: {r}");
        }
    }
}

#[test]
fn glasses_case_the_centroid_law_slips_and_drops_it() {
    for task in [Task::Rotate, Task::Translate] {
        let r = exp("experiment-box", LawKind::ConventionalCentroid, task);
        assert!(!r.held, "{task:?}: {r}");
        assert!(r.time_slipping.iter().any(|t| *t > 0.0), "{task:?}: {r}");
        // it is lost within the first second, not by the end of a long drift
        assert!(
            r.first_contact_lost_s.is_some_and(|t| t < 1.0),
            "{task:?}: {r}"
        );
    }
}

#[test]
fn glasses_case_the_proposed_law_rotates_it() {
    let r = exp("experiment-box", LawKind::Proposed, Task::Rotate);
    assert!(r.held, "{r}");
    assert!(r.final_e_psi.abs() <= V_O_RAD, "{r}");
}

/// Does NOT come out: the proposed law drops the glasses case in the translation task
/// (r_x = 0.01 m) at t ≈ 3 s. The paper reports success on both objects for both
/// tasks; here the fingers roll toward their joint limits while the box is moved along
/// X and the controller's joint-range check rejects the inputs (status 21): the safe
/// output cannot hold a 129 g box and it is lost. Asserts the documented failure, so
/// it turns into a failing test the day it holds (then move it to the claims above).
#[test]
fn glasses_case_the_proposed_law_translation_task_is_lost_documented_failure() {
    let r = exp("experiment-box", LawKind::Proposed, Task::Translate);
    assert!(!r.held, "now holds: move to the claims: {r}");
    assert!(r.rejected_ticks > 0, "{r}");
    assert!(r.first_contact_lost_s.is_some_and(|t| t > 2.0), "{r}");
}

/// Fig. 9 (proposed law, r_ψ = 0.1 rad): the orientation error converges into v_o and
/// the position error stays inside v_p, on both objects.
#[test]
fn fig9_orientation_error_converges_into_v_o_position_error_stays_inside_v_p() {
    for object in ["experiment-sphere", "experiment-box"] {
        let r = exp(object, LawKind::Proposed, Task::Rotate);
        assert!(r.held, "{object}: {r}");
        // starts outside the bound (the task) ...
        let e0 = r.e[0];
        assert!(
            (e0[5] + R_PSI_RAD).abs() < 1e-9,
            "{object}: e_psi(0) {}",
            e0[5]
        );
        // ... and is inside it for the last 5 s
        let late: Vec<&[f64; 6]> =
            r.t.iter()
                .zip(&r.e)
                .filter(|(t, _)| **t >= T_END_S - 5.0)
                .map(|(_, e)| e)
                .collect();
        assert!(!late.is_empty());
        for e in &late {
            let eo = e[3..].iter().fold(0.0f64, |a, x| a.max(x.abs()));
            assert!(eo <= V_O_RAD, "{object}: |e_o| {eo}");
        }
        let ep_max =
            r.e.iter()
                .map(|e| e[..3].iter().fold(0.0f64, |a, x| a.max(x.abs())))
                .fold(0.0f64, f64::max);
        println!("{object}: max |e_p|inf over the run {ep_max:.3e} m (v_p {V_P_M})");
        assert!(ep_max <= V_P_M, "{object}: |e_p| {ep_max}");
    }
}
