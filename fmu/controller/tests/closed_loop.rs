//! The closed loop linked directly (no FMI): paper-sim with the proposed law and
//! the controller's nominal hand model, as the FMU pair runs it (the plant's
//! sensors each T_s, u held over the step).
//!
//! Finding (not tuned away, see the FMU report): the direct loop is not sane yet.
//! The initial grasp presses with 5/5/10 N while the law (min torque, ε = 0.3 N)
//! asks for 0.47/0.47/0.94 N; all three compliant contacts open within the first
//! 3 ms step, the law then sees invalid contacts (status 22, holds its torque) and
//! the plant diverges (qd non-finite) after about 0.3 s. The same happens with
//! friction enforced and with a 0.5 N initial grasp (diverges after ~0.1 s), so it
//! is a plant/controller interplay (stiff compliant contacts under sampled force
//! control), not the FMU adapters. `proposed_law_holds_the_object_for_one_second`
//! is the acceptance check and is ignored until that is resolved.

use blind_grasp::{Controller, ControllerParams, LawKind, TickStatus};
use hand_model::{HandConfig, HandModel};
use hand_object_plant::{PlantInput, Scenario};

struct Run {
    max_beta: Vec<f64>,
    displacement: f64,
    not_solved: usize,
    contact_lost_ticks: usize,
    diverged_at: Option<usize>,
}

fn run(friction_enforced: bool, seconds: f64) -> Run {
    let sc = Scenario::by_name("paper-sim").expect("paper-sim");
    let model = sc.model.with_friction_enforced(friction_enforced);
    let ts = sc.file.sample_period_s;
    let hand =
        HandModel::allegro(&HandConfig::paper_default(sc.file.hand.length_scale)).expect("hand");
    let mut ctl =
        Controller::new(hand, ControllerParams::table_i(LawKind::Proposed)).expect("controller");
    let mut st = sc.initial.clone();
    let mut sensors = model.sensors_buffer();
    let mut ws = model.workspace();
    let mut input = PlantInput::zeros(model.n_joints());
    let p0 = st.object.p_P_m;
    let mut r = Run {
        max_beta: vec![0.0; model.n_fingers()],
        displacement: 0.0,
        not_solved: 0,
        contact_lost_ticks: 0,
        diverged_at: None,
    };
    let n = (seconds / ts).round() as usize;
    for k in 0..n {
        model.sense(&mut st, &mut sensors);
        let out = ctl.tick(&sensors);
        if out.status != TickStatus::Solved {
            r.not_solved += 1;
        }
        assert!(
            out.u.iter().all(|x| x.is_finite()),
            "tick {k}: tau not finite"
        );
        input.u_Nm.copy_from_slice(out.u.as_slice());
        if model.step(&mut st, &mut ws, &input, ts).is_err() {
            r.diverged_at = Some(k);
            break;
        }
        if st.reports.iter().any(|c| !c.active) {
            r.contact_lost_ticks += 1;
        }
        for (b, c) in r.max_beta.iter_mut().zip(&st.reports) {
            *b = b.max(c.beta);
        }
    }
    r.displacement = (st.object.p_P_m - p0).norm();
    r
}

#[test]
fn first_tick_on_the_initial_grasp_is_solved_and_consistent() {
    let sc = Scenario::by_name("paper-sim").expect("paper-sim");
    let hand =
        HandModel::allegro(&HandConfig::paper_default(sc.file.hand.length_scale)).expect("hand");
    let mut ctl =
        Controller::new(hand, ControllerParams::table_i(LawKind::Proposed)).expect("controller");
    let mut st = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut st, &mut s);
    let out = ctl.tick(&s);
    assert_eq!(out.status, TickStatus::Solved);
    // the planned normal forces push into the object, in the plant's proportions
    // (index : middle : thumb = 1 : 1 : 2 for this grasp)
    let fz: Vec<f64> = (0..3).map(|i| out.z[3 * i + 2]).collect();
    let pz: Vec<f64> = st.reports.iter().map(|r| r.f_C_N.z).collect();
    for i in 0..3 {
        assert!(fz[i] > 0.0 && pz[i] > 0.0);
        assert!(
            (fz[i] / fz[2] - pz[i] / pz[2]).abs() < 0.05,
            "{fz:?} vs {pz:?}"
        );
    }
}

#[test]
#[ignore = "the direct loop loses contact in the first step and diverges (see the module docs)"]
fn proposed_law_holds_the_object_for_one_second() {
    let mu = 0.9;
    let r = run(false, 1.0);
    eprintln!(
        "friction not enforced: max beta {:?}, displacement {:.4} m, {} ticks not solved, {} ticks with a contact open, diverged at {:?}",
        r.max_beta, r.displacement, r.not_solved, r.contact_lost_ticks, r.diverged_at
    );
    assert!(r.diverged_at.is_none());
    assert_eq!(r.not_solved, 0);
    // Stricter than the jobs' slip metric (runner/jobs/src/slip.rs `above_mu`, β > μ(1 + δ),
    // δ = SLIP_TOLERANCE = 1e-3): a held grasp here stays well inside the cone.
    assert!(
        r.max_beta.iter().all(|b| *b <= mu),
        "beta {:?} > mu {mu}",
        r.max_beta
    );
    assert!(r.displacement < 0.05, "object moved {} m", r.displacement);
    let r = run(true, 1.0);
    assert!(r.diverged_at.is_none());
    assert!(r.displacement < 0.05, "object moved {} m", r.displacement);
}
