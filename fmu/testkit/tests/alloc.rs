//! The per-tick path allocates nothing (ARCHITECTURE.md Rules), one test per
//! FMI version: after warm-up ticks, N more ticks of get/set and the step with
//! a clock tick count no allocation of the calling thread. Over the model
//! libraries and the layer's generic entry points: a test binary of a cdylib
//! crate links its `LoadAllocator`, which cannot be replaced by a counting one.

use blind_grasp_controller_model::BlindGraspController;
use clocked_gain_model::ClockedGain;
use fmu_testkit::alloc_count::{
    Counting, assert_none, fmi2_tick_allocations as fmi2, fmi3_tick_allocations as fmi3,
};
use hand_object_plant_model::HandObjectPlant;

#[global_allocator]
static COUNT: Counting = Counting;

const WARMUP: usize = 20;
const TICKS: usize = 200;

#[test]
fn fmi3_ticks_allocate_nothing() {
    assert_none(
        "FMI 3.0",
        TICKS,
        &[
            ("ClockedGain", fmi3::<ClockedGain>(WARMUP, TICKS)),
            (
                "BlindGraspController",
                fmi3::<BlindGraspController>(WARMUP, TICKS),
            ),
            ("HandObjectPlant", fmi3::<HandObjectPlant>(WARMUP, TICKS)),
        ],
    );
}

/// ClockedGain has no FMI 2.0 view.
#[test]
fn fmi2_ticks_allocate_nothing() {
    assert_none(
        "FMI 2.0",
        TICKS,
        &[
            (
                "BlindGraspController",
                fmi2::<BlindGraspController>(WARMUP, TICKS),
            ),
            ("HandObjectPlant", fmi2::<HandObjectPlant>(WARMUP, TICKS)),
        ],
    );
}
