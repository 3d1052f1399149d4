//! `hil --scenario`'s check reads the scenario through the plant FMU: its published
//! scales and its `n_g` at t = 0 (skips while the FMUs are not packaged;
//! REQUIRE_FMUS=1: fail instead).
#![allow(clippy::unwrap_used)]

#[path = "../../cli/tests/common/mod.rs"]
mod common;

use std::path::Path;

use grasp_hil::map::JointMap;
use grasp_hil::scenario::ScenarioCheck;

const PAPER: &str = include_str!("../../../examples/hil/paper_sim_joint_map.toml");
const REAL: &str = include_str!("../../../examples/hil/allegro_joint_map.toml");

#[test]
fn scenario_gravity_in_palm_from_the_plant_fmu() {
    let Some(plant) = common::fmu("HandObjectPlant") else {
        return;
    };
    let s = ScenarioCheck::load("paper-sim", &plant).unwrap();
    assert_eq!(s.sample_period_s, 0.003);
    assert_eq!((s.length_scale, s.mass_scale), (10.0, 10.0));
    assert_eq!(s.gravity_m_per_s2, 9.81);
    let n = s.n_g_palm;
    assert!(((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() - 1.0).abs() < 1e-12);
    // R_x(a) R_y(b) R_z(c) (0,0,-1) = -(third column), paper-sim's paper_frame.rpy
    let (a, b) = (1.65f64, -0.7718f64);
    let col = [b.sin(), -a.sin() * b.cos(), a.cos() * b.cos()];
    for k in 0..3 {
        assert!((n[k] + col[k]).abs() < 1e-12, "{n:?}");
    }
    let m = JointMap::from_toml(PAPER).unwrap();
    s.check(0.003, &m).expect("consistent");
    assert!(s.check(0.004, &m).is_err());
    let real = JointMap::from_toml(REAL).unwrap();
    assert!(s.check(0.003, &real).is_err());
    // the same lengths with the masses of another hand
    let light = JointMap::from_toml(&PAPER.replacen("mass = 10.0", "mass = 1.0", 1)).unwrap();
    let e = s.check(0.003, &light).expect_err("mass scale differs");
    assert!(e.to_string().contains("mass_scale"), "{e}");
    // the scale-1 scenario of the real hand
    let s1 = ScenarioCheck::load("experiment-box", &plant).unwrap();
    assert_eq!((s1.length_scale, s1.mass_scale), (1.0, 1.0));
    s1.check(s1.sample_period_s, &real)
        .expect("the real hand's scenario");
}

#[test]
fn a_check_that_cannot_run_is_an_error() {
    let e = ScenarioCheck::load("paper-sim", Path::new("/nonexistent/HandObjectPlant.fmu"))
        .expect_err("no plant FMU")
        .to_string();
    assert!(
        e.contains("instantiates the plant FMU") && e.contains("/nonexistent/HandObjectPlant.fmu"),
        "{e}"
    );
    // a scenario the plant's parser refuses is refused before any FMU is loaded
    let d = tempfile::tempdir().unwrap();
    let bad = d.path().join("bad.toml");
    std::fs::write(&bad, "name = \"x\"\nsample_period_s = 0.003\n").unwrap();
    let e = ScenarioCheck::load(&bad.display().to_string(), Path::new("none.fmu"))
        .expect_err("incomplete scenario")
        .to_string();
    assert!(e.contains("bad.toml") && !e.contains("none.fmu"), "{e}");
}
