//! The plant FMU's state as plain data (the plant's `PlantState`, no scratch): constant
//! size over a run, and every truncated, bit-flipped, other-version or extended
//! serialised state refused with fmi3Error and a log line (none accepted).

mod common;

use HandObjectPlant::{M, vr};
use common::raw::Raw;
use fmi_layer::abi::fmi3OK;

const T_S: f64 = 0.003;

fn started() -> Raw {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    let tau: Vec<f64> = (0..M).map(|j| 0.01 * (j as f64 - 4.0)).collect();
    assert_eq!(r.set_f64(vr::TAU, &tau), fmi3OK);
    r
}

#[test]
fn serialized_state_size_is_constant_and_small() {
    let r = started();
    let mut sizes = Vec::new();
    for k in 0..200 {
        assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK, "{:?}", r.messages());
        if k == 0 || k == 50 || k == 199 {
            sizes.push(r.serialized_state().len());
        }
    }
    println!("serialized plant FMU state: {sizes:?} bytes");
    // every field is a fixed-size float, bool or enum; MessagePack integers (the
    // noise generator) vary by at most 8 bytes
    let (lo, hi) = (sizes[0], sizes[sizes.len() - 1]);
    assert!(hi.abs_diff(lo) <= 8, "sizes {sizes:?}");
    assert!(hi <= 8192, "state of {hi} bytes");
}

#[test]
fn corrupted_truncated_other_version_and_extended_states_are_refused() {
    let r = started();
    for k in 0..20 {
        assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK, "{:?}", r.messages());
    }
    let good = r.serialized_state();
    r.assert_only_intact_state_accepted(&good, true);
}
