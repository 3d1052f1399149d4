//! Loads the FMU through the `fmi` crate's importer (rust-fmi 0.8) and runs the
//! clock sequence of FMI 3.0.2 (spec 4.2 with clocks): Event Mode at each tick,
//! set the input clocks, set clocked inputs, get clocked outputs and output
//! clocks, update discrete states, Step Mode, doStep never over a tick.

mod common;

use ClockedGain::vr;
use fmi::EventFlags;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;

const T_S: f64 = 0.02;
const SUBSTEPS: usize = 4;

fn u_of(k: usize) -> [f64; 3] {
    let k = k as f64;
    [k, 1.0 - k, 0.5 * k]
}

#[test]
fn fmi_crate_runs_the_clock_sequence() {
    let dir = common::temp_dir("importer");
    let fmu = common::fmu_file(&dir);
    let import: Fmi3Import = fmi::import::from_path(&fmu).expect("import");
    // fmi-schema parsed the XML strictly: a second, independent parse
    assert_eq!(import.model_description().model_name, "ClockedGain");

    let mut inst = import
        .instantiate_cs("importer", false, true, true, false, &[])
        .expect("instantiate");
    inst.set_float64(
        &[vr::SAMPLE_PERIOD, vr::GAIN, vr::THRESHOLD],
        &[T_S, -3.0, 10.0],
    )
    .expect("parameters");
    inst.set_int64(&[vr::MODE], &[ClockedGain::mode::NEGATE])
        .expect("mode");
    Common::enter_initialization_mode(&mut inst, None, 0.0, Some(1.0)).expect("init");
    let mut rate = [0.0];
    inst.get_float64(&[vr::SAMPLE_RATE], &mut rate)
        .expect("rate");
    assert!((rate[0] - 1.0 / T_S).abs() < 1e-9);
    Common::exit_initialization_mode(&mut inst).expect("exit init"); // Event Mode

    // y = -gain*u + offset = 3u + offset
    let mut offset = 0.0;
    let mut thresholds = 0;
    let n = 10;
    for k in 0..n {
        if k > 0 {
            Common::enter_event_mode(&mut inst).expect("enter event mode");
        }
        inst.set_clock(&[vr::SAMPLE_CLOCK], &[true])
            .expect("set clock");
        let trigger = k % 4 == 2;
        if trigger {
            inst.set_clock(&[vr::TRIGGER_CLOCK], &[true])
                .expect("trigger");
            inst.set_float64(&[vr::OFFSET_IN], &[k as f64])
                .expect("offset");
        }
        inst.set_float64(&[vr::U], &u_of(k)).expect("u");
        let mut y = [0.0; 3];
        inst.get_float64(&[vr::Y], &mut y).expect("y");
        let expected = u_of(k).map(|u| 3.0 * u + offset);
        assert_eq!(y, expected, "tick {k}");
        let mut ticked = [false];
        inst.get_clock(&[vr::THRESHOLD_CLOCK], &mut ticked)
            .expect("get clock");
        assert_eq!(ticked[0], expected.iter().sum::<f64>() > 10.0, "tick {k}");
        if ticked[0] {
            thresholds += 1;
            let mut s = [0.0];
            inst.get_float64(&[vr::Y_SUM], &mut s).expect("y_sum");
            assert_eq!(s[0], expected.iter().sum::<f64>());
        }
        let mut flags = EventFlags::default();
        loop {
            Common::update_discrete_states(&mut inst, &mut flags).expect("update");
            if !flags.discrete_states_need_update {
                break;
            }
        }
        assert!(!flags.terminate_simulation);
        if trigger {
            offset = k as f64;
        }
        let held = y;
        CoSimulation::enter_step_mode(&mut inst).expect("step mode");
        // clocked outputs are not readable in Step Mode; the held copy is
        assert!(inst.get_float64(&[vr::Y], &mut y).is_err());
        let mut h = [0.0; 3];
        inst.get_float64(&[vr::Y_HELD], &mut h).expect("held");
        assert_eq!(h, held);
        let mut count = [0u64];
        inst.get_uint64(&[vr::TICK_COUNT], &mut count)
            .expect("count");
        assert_eq!(count[0], k as u64 + 1);
        for j in 0..SUBSTEPS {
            let h = T_S / SUBSTEPS as f64;
            let t = k as f64 * T_S + j as f64 * h;
            let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
            inst.do_step(t, h, true, &mut ev, &mut term, &mut early, &mut last)
                .expect("do_step");
            assert!(!ev && !term && !early);
            assert!((last - (t + h)).abs() < 1e-12);
        }
    }
    assert!(
        thresholds > 0 && thresholds < n,
        "threshold clock ticked {thresholds}×"
    );
    let mut trig = [0i32];
    inst.get_int32(&[vr::TRIGGER_COUNT], &mut trig)
        .expect("trigger count");
    assert_eq!(trig[0], 2); // k % 4 == 2 for k < 10: ticks 2 and 6
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
}
