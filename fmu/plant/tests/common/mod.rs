//! Shared helpers of the HandObjectPlant tests (over `fmu-testkit`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// This crate as the test kit sees it.
pub const BUILT: fmu_testkit::Built = fmu_testkit::Built {
    model_identifier: "HandObjectPlant",
    package: "hand-object-plant-fmu",
    model_description_xml: HandObjectPlant::model_description_xml,
};

/// `target/<profile>/libHandObjectPlant.so`.
pub fn cdylib_path() -> PathBuf {
    fmu_testkit::cdylib_path(&BUILT)
}

/// A unique temporary directory (removed by the caller).
pub fn temp_dir(tag: &str) -> PathBuf {
    fmu_testkit::temp_dir("plant-fmu", tag)
}

/// The packaged FMU if it matches this build, else one assembled in `dir`.
pub fn fmu_file(dir: &Path) -> PathBuf {
    fmu_testkit::fmu_file(&BUILT, dir)
}

/// A driver over the exported C ABI (FMU state, intervals).
pub mod raw {
    fmu_testkit::raw_driver!(HandObjectPlant);

    impl Raw {
        /// `fmi3ExitInitializationMode`, then `fmi3EnterStepMode`: the plant has
        /// clocks (its CAN terminal), so it is instantiated with eventModeUsed and
        /// is in Event Mode after initialization.
        pub fn exit_init_to_step(&self) -> fmi3Status {
            match self.exit_init() {
                s if s == fmi3OK => self.enter_step(),
                s => s,
            }
        }
    }
}
