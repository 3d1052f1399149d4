//! Loads the controller FMU through the `fmi` crate's importer (rust-fmi 0.8) and
//! runs the clock sequence of FMI 3.0.2 (spec 4.2 with clocks) with the plant's
//! initial sensors of paper-sim.

mod common;

use BlindGraspController::{M, N, status, vr};
use fmi::EventFlags;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;

const T_S: f64 = 0.003;

#[test]
fn fmi_crate_runs_the_clock_sequence() {
    let (q, ng, p, valid) = common::initial_sensors();
    assert!(valid.iter().all(|v| *v));
    let dir = common::temp_dir("importer");
    let fmu = common::fmu_file(&dir);
    let import: Fmi3Import = fmi::import::from_path(&fmu).expect("import");
    assert_eq!(
        import.model_description().model_name,
        "BlindGraspController"
    );
    let mut inst = import
        .instantiate_cs("controller", false, true, true, false, &[])
        .expect("instantiate");
    Common::enter_initialization_mode(&mut inst, None, 0.0, Some(15.0)).expect("init");
    let mut st = [0i32];
    inst.get_int32(&[vr::SOLVER_STATUS], &mut st)
        .expect("status");
    assert_eq!(st[0], status::NO_TICK);
    Common::exit_initialization_mode(&mut inst).expect("exit init"); // Event Mode at t0

    for k in 0..5u64 {
        let t = k as f64 * T_S;
        if k > 0 {
            Common::enter_event_mode(&mut inst).expect("enter event mode");
        }
        inst.set_clock(&[vr::JOINTS_CLOCK, vr::CONTACTS_CLOCK], &[true, true])
            .expect("set clocks");
        inst.set_float64(&[vr::Q], &q).expect("q");
        inst.set_float64(&[vr::N_G], &ng).expect("n_g");
        inst.set_float64(&[vr::P_FC], &p).expect("p_fc");
        inst.set_boolean(&[vr::CONTACT_VALID], &valid)
            .expect("contact_valid");
        let mut tau = [0.0; M];
        inst.get_float64(&[vr::TAU], &mut tau)
            .expect("tau while the clock is active");
        assert!(tau.iter().all(|x| x.is_finite()), "{tau:?}");
        assert!(tau.iter().any(|x| *x != 0.0), "{tau:?}");
        inst.get_int32(&[vr::SOLVER_STATUS], &mut st)
            .expect("status");
        assert_eq!(st[0], status::SOLVED, "tick {k}");
        let mut flags = EventFlags::default();
        loop {
            Common::update_discrete_states(&mut inst, &mut flags).expect("update");
            if !flags.discrete_states_need_update {
                break;
            }
        }
        assert!(!flags.terminate_simulation);
        CoSimulation::enter_step_mode(&mut inst).expect("step mode");
        // clocked variables: no get and no set in Step Mode (an error, not a crash)
        let mut x = [0.0; M];
        assert!(inst.get_float64(&[vr::TAU], &mut x).is_err());
        assert!(inst.set_float64(&[vr::Q], &q).is_err());
        let mut held = [0.0; M];
        inst.get_float64(&[vr::TAU_HOLD], &mut held)
            .expect("tau_hold");
        assert_eq!(held, tau);
        let mut count = [0u64];
        inst.get_uint64(&[vr::TICK_COUNT], &mut count)
            .expect("count");
        assert_eq!(count[0], k + 1);
        let mut age = [0.0];
        inst.get_float64(&[vr::CONTACT_SAMPLE_AGE], &mut age)
            .expect("age");
        assert_eq!(age[0], 0.0);
        let mut f = [0.0; 3 * N];
        inst.get_float64(&[vr::PLANNED_CONTACT_FORCES], &mut f)
            .expect("z");
        assert!(f.iter().all(|x| x.is_finite()));
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(t, T_S, true, &mut ev, &mut term, &mut early, &mut last)
            .expect("do_step");
        assert!(!ev && !term && !early);
    }
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
}
