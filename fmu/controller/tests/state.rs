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

/// Recomputes the trailing FNV-1a 64 checksum of a serialised state.
fn reseal(b: &mut [u8]) {
    let n = b.len() - 8;
    let sum = fmi_layer::fnv::fnv1a64(&b[..n], fmi_layer::fnv::FNV_OFFSET);
    b[n..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn forged_states_with_a_recomputed_checksum_are_refused_naming_the_field() {
    let s = common::initial_sensors();
    let r = started();
    for k in 0..20 {
        tick(&r, &s, k);
    }
    let good = r.serialized_state();
    let id_len = usize::from(u16::from_le_bytes([good[12], good[13]]));
    let mode_at = 14 + id_len + 16;
    let time_at = mode_at + 1;
    let forge = |at: usize, bytes: &[u8]| {
        let mut b = good.clone();
        b[at..at + bytes.len()].copy_from_slice(bytes);
        reseal(&mut b);
        b
    };
    for (what, b, field) in [
        ("fatal mode", forge(mode_at, &[6]), "mode"),
        ("unknown mode", forge(mode_at, &[7]), "mode"),
        ("NaN time", forge(time_at, &f64::NAN.to_le_bytes()), "time"),
        (
            "time before the start",
            forge(time_at, &(-1.0f64).to_le_bytes()),
            "time",
        ),
    ] {
        let before = r.messages().len();
        let (code, st) = r.deserialize(&b);
        assert_eq!(code, fmi_layer::abi::fmi3Error, "{what}: accepted");
        assert!(st.is_null());
        let msgs = r.messages();
        assert!(
            msgs[before..].iter().any(|(_, m)| m.contains(field)),
            "{what}: no line naming {field:?}: {:?}",
            &msgs[before..]
        );
    }
}

#[test]
fn a_model_state_that_says_something_impossible_is_refused_and_changes_nothing() {
    use BlindGraspController::BlindGraspController as Model;
    let mut m = Model::new();
    m.configure(&BlindGraspController::RawParams::default())
        .expect("defaults");
    let good = m.state().clone();
    type Edit = Box<dyn Fn(&mut BlindGraspController::ControllerFmuState)>;
    let cases: Vec<(&str, Edit)> = vec![
        (
            "episode_start",
            Box::new(|s| s.episode_start = s.tick_count + 1),
        ),
        ("episode", Box::new(|s| s.episode = 12345)),
        ("held", Box::new(|s| s.held.solver_status = 99)),
        ("held", Box::new(|s| s.held.tau[0] = f64::NAN)),
        (
            "latch_time",
            Box::new(|s| s.latch_time = Some(f64::INFINITY)),
        ),
        (
            "sample_period",
            Box::new(|s| {
                if let Some(r) = s.raw.as_mut() {
                    r.sample_period = 1e-12;
                }
            }),
        ),
    ];
    for (field, edit) in cases {
        let mut forged = good.clone();
        edit(&mut forged);
        let e = m.restore(&forged).expect_err(field);
        assert!(e.to_string().contains(field), "{field}: {e}");
        assert_eq!(
            m.state(),
            &good,
            "{field}: a refused state changed the model"
        );
    }
    m.restore(&good).expect("the intact state");
}
