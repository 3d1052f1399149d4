//! The `fmi` crate's FMI 2.0 importer (rust-fmi 0.8, a second FMI 2 tool beside
//! fmpy) loads both packaged FMI 2.0 builds from `target/fmu/fmi2/` (written by
//! `cargo xtask fmu`, which `scripts/test.sh` runs before the Rust tests), runs
//! the closed loop for 0.3 s and checks that the controller ticks once per step.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

const T_S: f64 = 0.003;

fn packaged(id: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target"));
    let p = target.join("fmu/fmi2").join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmu` first",
        p.display()
    );
    p
}

fn vrs(import: &Fmi2Import, base: &str, n: usize) -> Vec<u32> {
    let md = import.model_description();
    (1..=n)
        .map(|i| {
            let name = if n == 1 {
                base.to_string()
            } else {
                format!("{base}[{i}]")
            };
            md.model_variables
                .variables
                .iter()
                .find(|v| v.name == name)
                .map(|v| v.value_reference)
                .unwrap_or_else(|| panic!("no variable {name}"))
        })
        .collect()
}

#[test]
fn fmi_crate_loads_both_fmi2_builds_and_closes_the_loop() {
    let ci: Fmi2Import =
        fmi::import::from_path(packaged("BlindGraspController")).expect("controller import");
    let pi: Fmi2Import = fmi::import::from_path(packaged("HandObjectPlant")).expect("plant import");
    assert_eq!(ci.model_description().fmi_version, "2.0");
    assert_eq!(pi.model_description().model_name, "HandObjectPlant");
    let mut c = ci
        .instantiate_cs("controller", false, true)
        .expect("controller instance");
    let mut p = pi
        .instantiate_cs("plant", false, true)
        .expect("plant instance");

    let jlt = vrs(&ci, "joint_limit_tolerance", 1);
    c.set_real(&jlt, &[-1.0]).expect("joint_limit_tolerance");
    c.setup_experiment(None, 0.0, None).expect("setup");
    c.enter_initialization_mode().expect("init");
    c.exit_initialization_mode().expect("exit init");
    p.setup_experiment(None, 0.0, None).expect("setup");
    p.enter_initialization_mode().expect("init");
    p.exit_initialization_mode().expect("exit init");
    let (pq, pn, pp, pv) = (
        vrs(&pi, "q", 9),
        vrs(&pi, "n_g", 3),
        vrs(&pi, "p_fc", 9),
        vrs(&pi, "contact_valid", 3),
    );
    let (cq, cn, cp, cv) = (
        vrs(&ci, "q", 9),
        vrs(&ci, "n_g", 3),
        vrs(&ci, "p_fc", 9),
        vrs(&ci, "contact_valid", 3),
    );
    let (ctau, ptau) = (vrs(&ci, "tau", 9), vrs(&pi, "tau", 9));
    let ticks = vrs(&ci, "tick_count", 1);
    let status = vrs(&ci, "solver_status", 1);
    let (mut q, mut n, mut pf, mut tau) = ([0.0; 9], [0.0; 3], [0.0; 9], [0.0; 9]);
    let mut valid = [0; 3];
    for k in 0..100 {
        let t = k as f64 * T_S;
        p.get_real(&pq, &mut q).expect("q");
        p.get_real(&pn, &mut n).expect("n_g");
        p.get_real(&pp, &mut pf).expect("p_fc");
        p.get_boolean(&pv, &mut valid).expect("contact_valid");
        c.set_real(&cq, &q).expect("set q");
        c.set_real(&cn, &n).expect("set n_g");
        c.set_real(&cp, &pf).expect("set p_fc");
        c.set_boolean(&cv, &valid).expect("set contact_valid");
        c.do_step(t, T_S, true).expect("controller step");
        c.get_real(&ctau, &mut tau).expect("tau");
        assert!(tau.iter().all(|x| x.is_finite()), "{tau:?}");
        p.set_real(&ptau, &tau).expect("set tau");
        p.do_step(t, T_S, true).expect("plant step");
    }
    let mut nt = [0];
    c.get_integer(&ticks, &mut nt).expect("tick_count");
    assert_eq!(nt[0], 100);
    let mut s = [0];
    c.get_integer(&status, &mut s).expect("solver_status");
    assert_eq!(s[0], 0, "the proposed law solves on paper-sim");
    assert!(valid.iter().all(|v| *v != 0), "contacts held: {valid:?}");
    // FMU state through the importer
    let st = c.get_fmu_state().expect("state");
    let bytes = c.serialize_fmu_state(&st).expect("serialize");
    let st2 = c.deserialize_fmu_state(&bytes).expect("deserialize");
    assert!(
        !fmi::traits::FmiStatus::is_error(&c.set_fmu_state(&st2)),
        "set_fmu_state"
    );
    c.get_integer(&ticks, &mut nt).expect("tick_count");
    assert_eq!(nt[0], 100);
    c.terminate().expect("terminate");
    p.terminate().expect("terminate");
}
