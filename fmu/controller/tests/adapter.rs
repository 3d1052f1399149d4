//! The adapter's logic without the FMI layer: non-finite inputs (which the layer's
//! fmi3SetFloat64 already refuses) still give a status and a finite tau.

mod common;

use BlindGraspController::{BlindGraspController as Model, N, RawParams, TickInputs, status};

fn inputs() -> TickInputs {
    let (q, ng, p, valid) = common::initial_sensors();
    let mut pf = [0.0; 3 * N];
    pf.copy_from_slice(&p);
    let mut v = [false; N];
    v.copy_from_slice(&valid);
    TickInputs {
        q: q.try_into().expect("m"),
        n_g: ng.try_into().expect("3"),
        contacts: Some((pf, v)),
        reference: [0.0; 6],
    }
}

#[test]
fn non_finite_inputs_give_a_status_and_a_finite_tau() {
    let mut m = Model::new();
    m.configure(&RawParams::default()).expect("configure");
    let good = inputs();
    let o = *m.control_tick(0.0, &good).expect("tick");
    assert_eq!(o.solver_status, status::SOLVED);
    assert!(m.commit(0.0, good.contacts).is_none());
    let law_tau = o.tau;

    let mut nan_q = good;
    nan_q.q[3] = f64::NAN;
    let o = *m.control_tick(0.003, &nan_q).expect("tick");
    assert_eq!(o.solver_status, status::Q_NON_FINITE);
    assert_eq!(o.tau, law_tau, "safe output: the last law torque");
    assert!(matches!(
        m.commit(0.003, None),
        Some(BlindGraspController::Note::Warning(_))
    ));
    // same episode: not logged again
    let mut inf_q = good;
    inf_q.q[0] = f64::INFINITY;
    inf_q.contacts = None;
    let o = *m.control_tick(0.006, &inf_q).expect("tick");
    assert_eq!(o.solver_status, status::Q_NON_FINITE);
    assert!(m.commit(0.006, None).is_none());

    let mut nan_p = good;
    if let Some((p, _)) = nan_p.contacts.as_mut() {
        p[4] = f64::NAN;
    }
    let o = *m.control_tick(0.009, &nan_p).expect("tick");
    assert_eq!(o.solver_status, status::P_FC_NON_FINITE);
    assert!(o.tau.iter().all(|x| x.is_finite()));
    m.commit(0.009, None);

    let mut zero_g = good;
    zero_g.n_g = [0.0; 3];
    let o = *m.control_tick(0.012, &zero_g).expect("tick");
    assert_eq!(o.solver_status, status::GRAVITY_DIRECTION);
    m.commit(0.012, None);

    // back to valid inputs: the law resumes, the recovery is an event
    let o = *m.control_tick(0.015, &good).expect("tick");
    assert_eq!(o.solver_status, status::SOLVED);
    assert!(matches!(
        m.commit(0.015, good.contacts),
        Some(BlindGraspController::Note::Event(_))
    ));
    assert_eq!(m.tick_count(), 6);
}

#[test]
fn non_finite_reference_is_rejected_when_used() {
    let mut m = Model::new();
    let p = RawParams {
        hold_initial_pose: false,
        ..RawParams::default()
    };
    m.configure(&p).expect("configure");
    let mut i = inputs();
    i.reference = [f64::NAN; 6];
    let o = *m.control_tick(0.0, &i).expect("tick");
    assert_eq!(o.solver_status, status::REFERENCE_NON_FINITE);
    assert!(o.tau.iter().all(|x| x.is_finite()));
}

#[test]
fn status_codes_are_unique_and_documented() {
    let mut codes: Vec<i32> = status::CODES.iter().map(|(c, _)| *c).collect();
    codes.sort_unstable();
    codes.dedup();
    assert_eq!(codes.len(), status::CODES.len());
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../INTERFACE.md"))
        .expect("INTERFACE.md");
    for (c, _) in status::CODES {
        assert!(
            doc.contains(&format!("| {c} |")),
            "INTERFACE.md lacks code {c}"
        );
    }
}

#[test]
fn tangent_rotation_turns_the_planned_forces_and_bad_values_name_the_parameter() {
    // the task state at the initial grasp, then a reference 1 cm beside it, so that the
    // law asks for tangential contact forces
    let mut probe = Model::new();
    probe.configure(&RawParams::default()).expect("configure");
    let mut reference = probe.control_tick(0.0, &inputs()).expect("tick").task_state;
    reference[1] += 0.01;
    let tick = |rot: f64| {
        let mut m = Model::new();
        m.configure(&RawParams {
            tangent_rotation: rot,
            hold_initial_pose: false,
            reference,
            ..RawParams::default()
        })
        .expect("configure");
        let mut i = inputs();
        i.reference = reference;
        *m.control_tick(0.0, &i).expect("tick")
    };
    let (o0, o45) = (tick(0.0), tick(std::f64::consts::FRAC_PI_4));
    assert_eq!(o0.solver_status, status::SOLVED);
    assert_eq!(o45.solver_status, status::SOLVED);
    // z is given in the contact frames: turned frames split the tangential force
    // differently
    let diff = o0
        .planned_contact_forces
        .iter()
        .zip(&o45.planned_contact_forces)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        diff > 1e-6,
        "rotation did not reach the law (max diff {diff})"
    );
    for rot in [4.0, f64::NAN] {
        let mut m = Model::new();
        let e = m
            .configure(&RawParams {
                tangent_rotation: rot,
                ..RawParams::default()
            })
            .expect_err("out-of-range rotation accepted");
        assert!(
            e.to_string().contains("`tangent_rotation`"),
            "message does not name the FMU parameter: {e}"
        );
    }
}
