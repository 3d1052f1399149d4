//! A step the plant cannot integrate is discarded, not fatal (hardening issue, item
//! 2): `fmi3DoStep` returns `fmi3Discard` with a logged reason, the state and the
//! outputs stay those of the step's start, and the instance stays usable.

mod common;

use HandObjectPlant::{M, vr};
use common::raw::Raw;
use fmi_layer::abi::{fmi3Discard, fmi3Error, fmi3OK};

const T_S: f64 = 0.003;

#[test]
fn a_diverging_step_is_discarded_with_the_state_intact_and_the_instance_alive() {
    let r = Raw::new(false);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK);
    // bonded contacts (the paper's method): a legal but absurd torque drives the
    // fingers against their bonds until the integration fails
    assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[false]), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.set_f64(vr::TAU, &[1e12; M]), fmi3OK);
    let mut t = 0.0;
    let mut discarded = None;
    for _ in 0..400 {
        let q_before = r.f64s(vr::Q, M);
        let s = r.do_step(t, T_S);
        assert_ne!(s, fmi3Error, "a dead instance: {:?}", r.messages());
        if s == fmi3Discard {
            discarded = Some(q_before);
            break;
        }
        assert_eq!(s, fmi3OK);
        t += T_S;
    }
    let q_before = discarded.expect("1e12 N m on bonded contacts never diverged");
    println!("discarded at t = {t}: {:?}", r.messages().last());
    // the outputs are those of the step's start, the reason is logged
    assert_eq!(r.f64s(vr::Q, M), q_before);
    assert!(
        r.messages()
            .iter()
            .any(|(_, m)| m.contains("discarded, the state is that of t =")),
        "{:?}",
        r.messages()
    );
    // alive: a gentler input steps on from the same time
    assert_eq!(r.set_f64(vr::TAU, &[0.0; M]), fmi3OK);
    let s = r.do_step(t, T_S);
    assert!(
        s == fmi3OK || s == fmi3Discard,
        "status {s}: {:?}",
        r.messages()
    );
}
