//! Shared helpers of the BlindGraspController tests (over `fmu-testkit`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// This crate as the test kit sees it.
pub const BUILT: fmu_testkit::Built = fmu_testkit::Built {
    model_identifier: "BlindGraspController",
    package: "blind-grasp-controller-fmu",
    model_description_xml: BlindGraspController::model_description_xml,
};

/// `target/<profile>/libBlindGraspController.so`.
pub fn cdylib_path() -> PathBuf {
    fmu_testkit::cdylib_path(&BUILT)
}

/// A unique temporary directory (removed by the caller).
pub fn temp_dir(tag: &str) -> PathBuf {
    fmu_testkit::temp_dir("controller-fmu", tag)
}

/// The packaged FMU if it matches this build, else one assembled in `dir`.
pub fn fmu_file(dir: &Path) -> PathBuf {
    fmu_testkit::fmu_file(&BUILT, dir)
}

/// A driver over the exported C ABI (FMU state, intervals).
pub mod raw {
    fmu_testkit::raw_driver!(BlindGraspController);
}

/// q, n_g, p_fc, contact_valid of paper-sim's initial state (the plant crate).
pub fn initial_sensors() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>) {
    let sc = hand_object_plant::Scenario::by_name("paper-sim").expect("paper-sim");
    let mut st = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut st, &mut s);
    let p: Vec<f64> = s.p_fc_F.iter().flat_map(|v| v.iter().copied()).collect();
    (
        s.q.as_slice().to_vec(),
        s.n_g_P.as_slice().to_vec(),
        p,
        s.contact_valid.clone(),
    )
}
