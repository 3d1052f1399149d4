//! `PlantState` is plain data: it round-trips through serde unchanged, and the
//! workspace that the step borrows holds nothing the results depend on (a fresh one,
//! a shared one or one of another model give the same bits).
use hand_object_plant::*;

fn bits(s: &PlantState) -> Vec<u64> {
    let mut v: Vec<u64> = s.q.iter().chain(&s.qd).map(|x| x.to_bits()).collect();
    let o = &s.object;
    v.extend(o.p_P_m.iter().map(|x| x.to_bits()));
    v.extend(o.q_PO.coords.iter().map(|x| x.to_bits()));
    v.extend(o.v_P_m_per_s.iter().map(|x| x.to_bits()));
    v.extend(o.w_P_rad_per_s.iter().map(|x| x.to_bits()));
    for (c, r) in s.contacts.iter().zip(&s.reports) {
        v.extend(c.anchor_O_m.iter().map(|x| x.to_bits()));
        v.extend(r.f_C_N.iter().map(|x| x.to_bits()));
    }
    v.push(s.t_s.to_bits());
    v
}

/// `steps` periods under the scenario's holding controller.
fn hold(
    sc: &Scenario,
    hold: &mut HoldingController,
    st: &mut PlantState,
    ws: &mut PlantWorkspace,
    steps: usize,
) {
    let mut u = PlantInput::zeros(sc.model.n_joints());
    for _ in 0..steps {
        hold.torques(&sc.model, st, ws, &mut u.u_Nm).unwrap();
        sc.model.step(st, ws, &u, sc.file.sample_period_s).unwrap();
    }
}

#[test]
fn plant_state_round_trips_through_serde_and_needs_no_workspace() {
    for bonded in [false, true] {
        let sc = Scenario::by_name("paper-sim")
            .unwrap()
            .with_friction_enforced(!bonded)
            .unwrap();
        let mut h = sc.holding_controller().unwrap();
        let mut st = sc.initial.clone();
        let mut ws = sc.model.workspace();
        hold(&sc, &mut h, &mut st, &mut ws, 30);

        let text = serde_json::to_string(&st).unwrap();
        let back: PlantState = serde_json::from_str(&text).unwrap();
        assert_eq!(back, st);
        assert_eq!(bits(&back), bits(&st));

        // on: the original with its workspace, the copy with a fresh one, and a third
        // copy with the default (empty) workspace, which the step sizes itself
        let (mut a, mut b, mut c) = (st.clone(), back, st.clone());
        let (mut ha, mut hb, mut hc) = (h.clone(), h.clone(), h.clone());
        hold(&sc, &mut ha, &mut a, &mut ws, 30);
        hold(&sc, &mut hb, &mut b, &mut sc.model.workspace(), 30);
        hold(&sc, &mut hc, &mut c, &mut PlantWorkspace::default(), 30);
        assert_eq!(bits(&a), bits(&b), "bonded = {bonded}");
        assert_eq!(bits(&a), bits(&c), "bonded = {bonded}");
    }
}

#[test]
fn one_workspace_serves_several_states_and_models() {
    let sc = Scenario::by_name("paper-sim").unwrap();
    let h = sc.holding_controller().unwrap();
    // reference: two states, each with its own workspace
    let mut a = sc.initial.clone();
    let mut b = sc.initial.clone();
    b.qd[0] = 0.01;
    let (mut ha, mut hb) = (h.clone(), h.clone());
    let (mut wa, mut wb) = (sc.model.workspace(), sc.model.workspace());
    let (mut a2, mut b2) = (a.clone(), b.clone());
    let (mut ha2, mut hb2) = (h.clone(), h);
    // interleaved on one workspace, which another model used in between
    let other = Scenario::by_name("experiment-sphere").unwrap();
    let mut shared = other.model.workspace();
    let mut so = other.initial.clone();
    let uo = PlantInput::zeros(other.model.n_joints());
    for _ in 0..20 {
        hold(&sc, &mut ha, &mut a, &mut wa, 1);
        hold(&sc, &mut hb, &mut b, &mut wb, 1);
        hold(&sc, &mut ha2, &mut a2, &mut shared, 1);
        other
            .model
            .step(&mut so, &mut shared, &uo, other.file.sample_period_s)
            .unwrap();
        hold(&sc, &mut hb2, &mut b2, &mut shared, 1);
    }
    assert_eq!(bits(&a), bits(&a2));
    assert_eq!(bits(&b), bits(&b2));
    assert_ne!(bits(&a), bits(&b));
}
