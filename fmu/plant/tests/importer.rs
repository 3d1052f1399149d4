//! Loads the plant FMU through the `fmi` crate's importer (rust-fmi 0.8) and runs
//! paper-sim for a few steps; FMU state and error paths through the C ABI.

mod common;

use std::ffi::CString;

use HandObjectPlant::{M, N, vr};
use common::raw::Raw;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use fmi_layer::abi::{fmi3Error, fmi3OK};

const T_S: f64 = 0.003;

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[test]
fn fmi_crate_runs_paper_sim() {
    let dir = common::temp_dir("importer");
    let fmu = common::fmu_file(&dir);
    let import: Fmi3Import = fmi::import::from_path(&fmu).expect("import");
    assert_eq!(import.model_description().model_name, "HandObjectPlant");
    let mut inst = import
        .instantiate_cs("plant", false, true, true, false, &[])
        .expect("instantiate");
    Common::enter_initialization_mode(&mut inst, None, 0.0, Some(15.0)).expect("init");
    let mut q0 = [0.0; M];
    inst.get_float64(&[vr::Q], &mut q0)
        .expect("q in Initialization Mode");
    assert!(finite(&q0) && q0.iter().any(|x| *x != 0.0), "{q0:?}");
    Common::exit_initialization_mode(&mut inst).expect("exit init");
    // the plant has clocks (its CAN terminal): eventModeUsed, Event Mode at t0
    inst.enter_step_mode().expect("step mode");

    // a gravity-free hold is not the point: zero torque for a few steps
    inst.set_float64(&[vr::TAU], &[0.0; M]).expect("tau");
    let mut t = 0.0;
    for h in [T_S, T_S, T_S, 0.0017, T_S, 0.0043] {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(t, h, true, &mut ev, &mut term, &mut early, &mut last)
            .expect("do_step");
        assert!(!ev && !term && !early);
        t += h;
        assert!((last - t).abs() < 1e-12);
    }
    let mut q = [0.0; M];
    let mut qd = [0.0; M];
    let mut p = [0.0; 3 * N];
    let mut ng = [0.0; 3];
    let mut po = [0.0; 3];
    let mut quat = [0.0; 4];
    let mut f = [0.0; 3 * N];
    let mut beta = [0.0; N];
    inst.get_float64(&[vr::Q, vr::QD], &mut [q, qd].concat())
        .expect("q, qd");
    inst.get_float64(&[vr::Q], &mut q).expect("q");
    inst.get_float64(&[vr::QD], &mut qd).expect("qd");
    inst.get_float64(&[vr::P_FC], &mut p).expect("p_fc");
    inst.get_float64(&[vr::N_G], &mut ng).expect("n_g");
    inst.get_float64(&[vr::OBJECT_POSITION], &mut po)
        .expect("object_position");
    inst.get_float64(&[vr::OBJECT_ORIENTATION], &mut quat)
        .expect("object_orientation");
    inst.get_float64(&[vr::CONTACT_FORCE], &mut f)
        .expect("contact_force");
    inst.get_float64(&[vr::REQUIRED_FRICTION], &mut beta)
        .expect("beta");
    for (name, v) in [
        ("q", &q[..]),
        ("qd", &qd[..]),
        ("p_fc", &p[..]),
        ("n_g", &ng[..]),
        ("object_position", &po[..]),
        ("object_orientation", &quat[..]),
        ("contact_force", &f[..]),
    ] {
        assert!(finite(v), "{name}: {v:?}");
    }
    // β is +∞ exactly where a (bonded, the default paper method) contact pulls
    for i in 0..N {
        assert!(
            beta[i].is_finite() || (beta[i] == f64::INFINITY && f[3 * i + 2] <= 0.0),
            "required_friction[{i}] = {} with f_n = {}",
            beta[i],
            f[3 * i + 2]
        );
    }
    assert!((ng.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
    assert!((quat.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-9);
    assert!(q != q0, "the hand moved under zero torque");
    let mut valid = [false; N];
    inst.get_boolean(&[vr::CONTACT_VALID], &mut valid)
        .expect("contact_valid");
    let mut slip = [false; N];
    inst.get_boolean(&[vr::SLIPPING], &mut slip)
        .expect("slipping");
    // wrong sizes are errors
    let mut short = [0.0; 3];
    assert!(inst.get_float64(&[vr::P_FC], &mut short).is_err());
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fmi_crate_bad_scenario_is_an_error_not_a_crash() {
    let dir = common::temp_dir("bad");
    let fmu = common::fmu_file(&dir);
    let import: Fmi3Import = fmi::import::from_path(&fmu).expect("import");
    let mut inst = import
        .instantiate_cs("plant", false, true, true, false, &[])
        .expect("instantiate");
    inst.set_string(
        &[vr::SCENARIO],
        &[CString::new("no-such-scenario").expect("c")],
    )
    .expect("set scenario");
    Common::enter_initialization_mode(&mut inst, None, 0.0, Some(1.0)).expect("init");
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
}

fn error_message(r: &Raw) -> String {
    r.messages()
        .into_iter()
        .filter(|(s, _)| *s == fmi3Error)
        .map(|(_, m)| m)
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn bad_scenarios_and_overrides_name_the_field() {
    let r = Raw::new(true);
    assert_eq!(r.set_string(vr::SCENARIO, "no-such-scenario"), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3Error);
    let m = error_message(&r);
    assert!(
        m.contains("scenario") && m.contains("no-such-scenario"),
        "{m}"
    );

    let r = Raw::new(true);
    assert_eq!(r.set_f64(vr::MU, &[0.0]), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3Error);
    let m = error_message(&r);
    assert!(m.contains("contact.mu") && m.contains("mu = 0"), "{m}");

    // a file path: a broken scenario file names the field
    let dir = common::temp_dir("file");
    let path = dir.join("broken.toml");
    let text = hand_object_plant::ScenarioFile::embedded("paper-sim")
        .expect("embedded")
        .replace("sample_period_s = 0.003", "sample_period_s = -1.0");
    std::fs::write(&path, text).expect("write");
    let r = Raw::new(true);
    assert_eq!(
        r.set_string(vr::SCENARIO, path.to_str().expect("utf8")),
        fmi3OK
    );
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init(), fmi3Error);
    let m = error_message(&r);
    assert!(m.contains("sample_period_s"), "{m}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every output after `k` steps of T_s from `t0` under a fixed torque.
fn run(r: &Raw, t0: f64, k: usize) -> Vec<Vec<f64>> {
    let tau: Vec<f64> = (0..M).map(|j| 0.01 * (j as f64 - 4.0)).collect();
    assert_eq!(r.set_f64(vr::TAU, &tau), fmi3OK);
    let mut out = Vec::new();
    for i in 0..k {
        let t = t0 + i as f64 * T_S;
        assert_eq!(r.do_step(t, T_S), fmi3OK, "{:?}", r.messages());
        let mut row = r.f64s(vr::Q, M);
        row.extend(r.f64s(vr::QD, M));
        row.extend(r.f64s(vr::P_FC, 3 * N));
        row.extend(r.f64s(vr::OBJECT_POSITION, 3));
        row.extend(r.f64s(vr::OBJECT_ORIENTATION, 4));
        row.extend(r.f64s(vr::CONTACT_FORCE, 3 * N));
        row.extend(r.f64s(vr::REQUIRED_FRICTION, N));
        row.extend(
            r.bools(vr::SLIPPING, N)
                .iter()
                .map(|b| f64::from(u8::from(*b))),
        );
        out.push(row);
    }
    out
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let r = Raw::new(true);
    // with friction enforced and tactile noise off: the default scenario
    assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[true]), fmi3OK);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    run(&r, 0.0, 20);
    let s = r.get_state();
    let t1 = 20.0 * T_S;
    let first = run(&r, t1, 30);
    assert_eq!(r.set_state(s), fmi3OK);
    let again = run(&r, t1, 30);
    assert_eq!(bits(&first), bits(&again));

    // serialised into another instance (built with other parameters)
    let bytes = r.serialize(s);
    r.free_state(s);
    let r2 = Raw::new(true);
    assert_eq!(r2.set_f64(vr::MU, &[0.5]), fmi3OK);
    assert_eq!(r2.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r2.exit_init_to_step(), fmi3OK);
    let (st, s2) = r2.deserialize(&bytes);
    assert_eq!(st, fmi3OK);
    assert_eq!(r2.set_state(s2), fmi3OK, "{:?}", r2.messages());
    let third = run(&r2, t1, 30);
    assert_eq!(bits(&first), bits(&third));
    r2.free_state(s2);
}

#[test]
fn overrides_change_the_plant() {
    // substeps only change the integration; disturbance_override replaces the wrench
    let base = Raw::new(true);
    assert_eq!(base.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(base.exit_init_to_step(), fmi3OK);
    let a = run(&base, 0.0, 10);
    let r = Raw::new(true);
    assert_eq!(r.set_bool(vr::DISTURBANCE_OVERRIDE, &[true]), fmi3OK);
    assert_eq!(
        r.set_f64(vr::DISTURBANCE, &[0.0, 0.0, -1.0, 0.0, 0.0, 0.0]),
        fmi3OK
    );
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK);
    // paper-sim's own wrench is this step: identical
    assert_eq!(bits(&a), bits(&run(&r, 0.0, 10)));
    let r = Raw::new(true);
    assert_eq!(r.set_bool(vr::DISTURBANCE_OVERRIDE, &[true]), fmi3OK);
    assert_eq!(r.set_f64(vr::DISTURBANCE, &[0.0; 6]), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK);
    assert_ne!(bits(&a), bits(&run(&r, 0.0, 10)));
    // the scenario's own value (bonded_max_substep_s = T_s: one substep per period)
    let r = Raw::new(true);
    assert_eq!(r.set_i32(vr::SUBSTEPS, 1), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK);
    assert_eq!(bits(&a), bits(&run(&r, 0.0, 10)));
    // another value: the same motion to within the integration error, not the same bits
    let r = Raw::new(true);
    assert_eq!(r.set_i32(vr::SUBSTEPS, 4), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK);
    let b = run(&r, 0.0, 10);
    assert_ne!(bits(&a), bits(&b));
    for (ra, rb) in a.iter().zip(&b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!(
                x == y || (x - y).abs() <= 1e-4 * (1.0 + x.abs()),
                "{x} vs {y}"
            );
        }
    }
}

/// `implicit_contacts` with friction enforced: the compliant contacts on ROS2 with
/// 1 ms substeps, bit for bit the plant library's `Integrator::Ros2MaxSubstep(1e-3)`
/// on the same scenario and torques (and not RK4's bits). Without friction enforced
/// it changes nothing (bonded contacts stay on RK4).
#[test]
fn implicit_contacts_integrate_the_compliant_contacts_with_ros2() {
    use hand_object_plant::{Integrator, PlantInput, Scenario};
    let mk = |enforced: bool, implicit: bool| {
        let r = Raw::new(true);
        assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[enforced]), fmi3OK);
        assert_eq!(r.set_bool(vr::IMPLICIT_CONTACTS, &[implicit]), fmi3OK);
        assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
        assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
        run(&r, 0.0, 10)
    };
    let (rk4, ros2) = (mk(true, false), mk(true, true));
    assert_ne!(bits(&rk4), bits(&ros2));
    let sc = Scenario::by_name("paper-sim").unwrap();
    assert!(sc.model.config().contact.friction_enforced);
    let model = sc.model.with_integrator(Integrator::Ros2MaxSubstep(1e-3));
    let mut st = sc.initial.clone();
    let mut ws = model.workspace();
    let mut input = PlantInput::zeros(M);
    for (j, u) in input.u_Nm.iter_mut().enumerate() {
        *u = 0.01 * (j as f64 - 4.0);
    }
    for row in &ros2 {
        model.step(&mut st, &mut ws, &input, T_S).unwrap();
        let q: Vec<u64> = st.q.iter().map(|x| x.to_bits()).collect();
        let fmu: Vec<u64> = row[..M].iter().map(|x| x.to_bits()).collect();
        assert_eq!(q, fmu, "joints at t = {}", st.t_s);
    }
    assert_eq!(bits(&mk(false, false)), bits(&mk(false, true)));
}
