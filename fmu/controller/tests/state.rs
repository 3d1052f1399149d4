//! The controller FMU's state as plain data: constant size over a run, and every
//! truncated, bit-flipped, other-version or foreign serialised state refused with
//! fmi3Error and a log line (none accepted).

mod common;

use BlindGraspController::{M, vr};
use common::raw::Raw;
use fmi_layer::abi::fmi3OK;

const T_S: f64 = 0.003;

fn started() -> Raw {
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1e6), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    r
}

fn tick(r: &Raw, s: &(Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>), k: usize) {
    if k > 0 {
        assert_eq!(r.enter_event(), fmi3OK);
    }
    assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
    if k.is_multiple_of(10) {
        assert_eq!(r.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
        assert_eq!(r.set_f64(vr::P_FC, &s.2), fmi3OK);
        assert_eq!(r.set_bool(vr::CONTACT_VALID, &s.3), fmi3OK);
    }
    let q: Vec<f64> =
        s.0.iter()
            .enumerate()
            .map(|(j, q)| q + 1e-3 * ((k as f64) * 0.37 + j as f64).sin())
            .collect();
    assert_eq!(r.set_f64(vr::Q, &q), fmi3OK);
    assert_eq!(r.set_f64(vr::N_G, &s.1), fmi3OK);
    assert_eq!(r.f64s(vr::TAU, M).len(), M);
    assert_eq!(r.update(), fmi3OK);
    assert_eq!(r.enter_step(), fmi3OK);
    assert_eq!(r.do_step(k as f64 * T_S, T_S), fmi3OK);
}

#[test]
fn serialized_state_size_is_bounded_and_small() {
    let s = common::initial_sensors();
    let r = started();
    let mut sizes = Vec::new();
    for k in 0..2000 {
        tick(&r, &s, k);
        if k == 1 || k == 100 || k == 1999 {
            sizes.push(r.serialized_state().len());
        }
    }
    assert_eq!(r.u64(vr::TICK_COUNT), 2000);
    // constant up to the variable-length MessagePack integers (tick count,
    // episode start: at most 9 bytes each), independent of the number of ticks
    let (lo, hi) = (sizes[0], sizes[sizes.len() - 1]);
    assert!(hi >= lo && hi - lo <= 16, "sizes {sizes:?}");
    assert!(hi <= 8192, "state of {hi} bytes");
}

#[test]
fn corrupted_truncated_other_version_and_foreign_states_are_refused() {
    let s = common::initial_sensors();
    let r = started();
    for k in 0..20 {
        tick(&r, &s, k);
    }
    let good = r.serialized_state();
    r.assert_only_intact_state_accepted(&good, true);
}
