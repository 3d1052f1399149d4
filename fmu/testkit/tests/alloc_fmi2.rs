//! The FMI 2.0 per-tick path allocates nothing (ARCHITECTURE.md Rules): after
//! warm-up ticks, N more ticks of get/set and the step with a clock tick count
//! no allocation of the calling thread. Over the model libraries and the
//! layer's generic entry points: a test binary of a cdylib crate links its
//! `LoadAllocator`, which cannot be replaced by a counting one.

use fmu_testkit::alloc_count::{Counting, fmi2_tick_allocations};

#[global_allocator]
static COUNT: Counting = Counting;

const WARMUP: usize = 20;
const TICKS: usize = 200;

#[test]
fn ticks_allocate_nothing() {
    let n = [
        (
            "BlindGraspController",
            fmi2_tick_allocations::<blind_grasp_controller_model::BlindGraspController>(
                WARMUP, TICKS,
            ),
        ),
        (
            "HandObjectPlant",
            fmi2_tick_allocations::<hand_object_plant_model::HandObjectPlant>(WARMUP, TICKS),
        ),
    ];
    println!("allocations over {TICKS} ticks: {n:?}");
    assert!(
        n.iter().all(|(_, k)| *k == 0),
        "allocations over {TICKS} ticks: {n:?}"
    );
}
