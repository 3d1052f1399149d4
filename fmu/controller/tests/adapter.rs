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

/// The fingertip centres p_t (in P) of the controller's hand model at `q`, and the
/// task frame's ρ_z of (6) from them.
fn fingertips(q: &[f64]) -> (Vec<nalgebra::Vector3<f64>>, nalgebra::Vector3<f64>) {
    let hand =
        hand_model::HandModel::allegro(&hand_model::HandConfig::paper_default(10.0)).expect("hand");
    let mut ws = hand.workspace();
    hand.forward_kinematics(q, &mut ws).expect("fk");
    let p: Vec<_> = ws.frames.iter().map(|f| f.p_t_P).collect();
    let rho_z = (p[2] - p[0]).cross(&(p[1] - p[0])).normalize();
    (p, rho_z)
}

/// `inputs()` with the fingertips moved (inverse kinematics of the controller's hand
/// model) to `targets`; the tactile points stay where they are on each fingertip.
fn inputs_with_tips_at(targets: &[nalgebra::Vector3<f64>]) -> TickInputs {
    let hand =
        hand_model::HandModel::allegro(&hand_model::HandConfig::paper_default(10.0)).expect("hand");
    let mut i = inputs();
    let sol = hand
        .solve_ik(targets, &i.q, &hand_model::IkOptions::default())
        .expect("ik");
    assert!(sol.converged, "ik: {:?}", sol.residual_m);
    i.q = sol.q.try_into().expect("m");
    i
}

#[test]
fn tangent_reference_reaches_the_law_and_bad_values_name_the_parameter() {
    use BlindGraspController::tangent_reference::{PALM, TASK_NORMAL};
    // one tick with a reference 1 cm beside the task state (tangential forces asked)
    let tick = |inp: &TickInputs, tangent_reference: i64| {
        let mut probe = Model::new();
        probe.configure(&RawParams::default()).expect("configure");
        let mut reference = probe.control_tick(0.0, inp).expect("tick").task_state;
        reference[1] += 0.01;
        let mut m = Model::new();
        m.configure(&RawParams {
            tangent_reference,
            hold_initial_pose: false,
            reference,
            ..RawParams::default()
        })
        .expect("configure");
        let mut i = *inp;
        i.reference = reference;
        let o = *m.control_tick(0.0, &i).expect("tick");
        assert_eq!(o.solver_status, status::SOLVED, "{tangent_reference}");
        o
    };
    let max_diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let ez = nalgebra::Vector3::z();

    // the palm's z and ρ_z apart (fingertip 3 raised by 1.5 cm along the palm's z):
    // other tangent axes, other pyramids (17), other forces and torques
    let (p0, _) = fingertips(&inputs().q);
    let mut tilted = p0.clone();
    tilted[2].z += 0.015;
    let apart = inputs_with_tips_at(&tilted);
    let (_, rho_z) = fingertips(&apart.q);
    assert!(rho_z.dot(&ez).abs() < 0.99, "rho_z {rho_z}");
    let (palm, task) = (tick(&apart, PALM), tick(&apart, TASK_NORMAL));
    let d_tau = max_diff(&palm.tau, &task.tau);
    assert!(
        d_tau > 1e-6,
        "task_normal did not reach the law (max tau diff {d_tau})"
    );
    let default = tick(&apart, RawParams::default().tangent_reference);
    assert_eq!(default.tau, palm.tau, "the default is palm");
    assert_eq!(
        default.planned_contact_forces, palm.planned_contact_forces,
        "the default is palm"
    );

    // the fingertips level in the palm (moved along z to the same height, one the
    // three can reach): ρ_z = ±z, so both rules give the same contact frames up to a
    // turn by π about each normal (when ρ_z = −z), which the pyramid (17) does not
    // see: the same forces and torques
    let mut level = p0.clone();
    for p in &mut level {
        p.z = -0.13;
    }
    let mut agree = inputs_with_tips_at(&level);
    // and the tactile points where the normals are level too, pointing at the
    // fingertips' centroid (a pinch of an object there; no normal near ±z, so neither
    // rule switches to its secondary axis, palm y or ρ_y, which differ)
    {
        let hand = hand_model::HandModel::allegro(&hand_model::HandConfig::paper_default(10.0))
            .expect("hand");
        let mut ws = hand.workspace();
        hand.forward_kinematics(&agree.q, &mut ws).expect("fk");
        let c = level.iter().sum::<nalgebra::Vector3<f64>>() / N as f64;
        let (mut pf, valid) = agree.contacts.expect("contacts");
        for (i, f) in ws.frames.iter().enumerate() {
            let n = (c - f.p_t_P).component_mul(&nalgebra::Vector3::new(1.0, 1.0, 0.0));
            let p = hand.p_ft_F(i)
                + f.X_PF.rotation.inverse() * (n.normalize() * hand.fingertip_radius());
            pf[3 * i..3 * i + 3].copy_from_slice(p.as_slice());
        }
        agree.contacts = Some((pf, valid));
    }
    let (_, rho_z) = fingertips(&agree.q);
    let s = rho_z.dot(&ez);
    assert!(s.abs() > 1.0 - 1e-12, "rho_z {rho_z}");
    let (palm, task) = (tick(&agree, PALM), tick(&agree, TASK_NORMAL));
    let scale = 1.0 + palm.tau.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let d_tau = max_diff(&palm.tau, &task.tau);
    assert!(
        d_tau < 1e-9 * scale,
        "the rules agree here, tau differs by {d_tau}"
    );
    // z in the contact frames: the tangential parts flip with the sign of ρ_z·z
    let mut flipped = task.planned_contact_forces;
    for i in 0..N {
        flipped[3 * i] *= s.signum();
        flipped[3 * i + 1] *= s.signum();
    }
    let d_z = max_diff(&palm.planned_contact_forces, &flipped);
    assert!(d_z < 1e-7 * scale, "planned forces differ by {d_z}");

    // not an item of TangentReference: refused, naming the parameter
    for x in [2, -1] {
        let mut m = Model::new();
        let e = m
            .configure(&RawParams {
                tangent_reference: x,
                ..RawParams::default()
            })
            .expect_err("a value outside the enumeration accepted");
        assert!(
            e.to_string().contains("`tangent_reference`"),
            "message does not name the FMU parameter: {e}"
        );
    }
}
