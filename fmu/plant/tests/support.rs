//! The support plane and the smooth disturbance onset through the FMU: with their
//! parameters at the start values, or set explicitly to what leaves them off
//! (`support_plane` = false with other depths and friction, `disturbance_rise_time` =
//! 0), every output of paper-sim and experiment-box in both contact models is
//! bit-identical to the build before these parameters existed (the hashes below were
//! recorded from it, commit 1854451, with serde_json's `float_roundtrip` on, as in
//! the packaged FMUs: see this crate's Cargo.toml); with the plane on, an object the fingers let go
//! of lands on it and stays.

mod common;

use HandObjectPlant::{M, N, vr};
use common::raw::Raw;
use fmi_layer::abi::fmi3OK;

const T_S: f64 = 0.003;
const TICKS: usize = 200;

/// FNV-1a 64 over bytes.
fn fnv(h: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *h ^= u64::from(*b);
        *h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
}

/// Hash of every output's bits (and each step's status) over `TICKS` steps of T_s
/// with a fixed torque pattern, for `scenario` and `friction_enforced`, after `set`
/// has set further parameters in Initialization Mode.
fn outputs_hash(scenario: &str, fe: bool, set: &dyn Fn(&Raw)) -> u64 {
    let r = Raw::new(true);
    assert_eq!(r.set_string(vr::SCENARIO, scenario), fmi3OK);
    assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[fe]), fmi3OK);
    set(&r);
    assert_eq!(r.enter_init(0.0, 15.0), fmi3OK, "{:?}", r.messages());
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    let tau: Vec<f64> = (0..M).map(|j| 0.002 * (j as f64 - 4.0)).collect();
    assert_eq!(r.set_f64(vr::TAU, &tau), fmi3OK);
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for k in 0..=TICKS {
        if k > 0 {
            let s = r.do_step((k - 1) as f64 * T_S, T_S);
            assert_eq!(s, fmi3OK, "{scenario} step {k}: {:?}", r.messages());
            fnv(&mut h, &s.to_le_bytes());
        }
        for (v, n) in [
            (vr::Q, M),
            (vr::QD, M),
            (vr::P_FC, 3 * N),
            (vr::N_G, 3),
            (vr::OBJECT_POSITION, 3),
            (vr::OBJECT_ORIENTATION, 4),
            (vr::CONTACT_FORCE, 3 * N),
            (vr::REQUIRED_FRICTION, N),
        ] {
            for x in r.f64s(v, n) {
                fnv(&mut h, &x.to_bits().to_le_bytes());
            }
        }
        for v in [vr::CONTACT_VALID, vr::SLIPPING] {
            for b in r.bools(v, N) {
                fnv(&mut h, &[u8::from(b)]);
            }
        }
    }
    h
}

/// The cases and the hashes the build before the support plane and the rise time
/// gave for them. Friction-enforced cases run with `substeps = 24`: RK4 with the
/// substeps of the build before (T_s / 24), as the scenarios then integrated compliant
/// contacts; their default is now the trapezoidal method, which gives other bits.
const BEFORE: [(&str, bool, u64); 4] = [
    ("paper-sim", false, 0x2044_016b_2efe_9a3f),
    ("paper-sim", true, 0x7c59_5970_567c_0019),
    ("experiment-box", false, 0x83c5_9881_0a91_55dc),
    ("experiment-box", true, 0xaea0_5d63_77d3_9184),
];

#[test]
fn parameters_left_off_keep_every_output_bit_identical() {
    let off = |r: &Raw| {
        assert_eq!(r.set_bool(vr::SUPPORT_PLANE, &[false]), fmi3OK);
        assert_eq!(r.set_f64(vr::SUPPORT_DEPTH, &[0.05]), fmi3OK);
        assert_eq!(r.set_f64(vr::SUPPORT_MU, &[0.9]), fmi3OK);
        assert_eq!(r.set_f64(vr::DISTURBANCE_RISE_TIME, &[0.0]), fmi3OK);
    };
    let mut got = Vec::new();
    for (sc, fe, want) in BEFORE {
        let rk4 = |r: &Raw| {
            if fe {
                assert_eq!(r.set_i32(vr::SUBSTEPS, 24), fmi3OK);
            }
        };
        let default = outputs_hash(sc, fe, &rk4);
        let explicit = outputs_hash(sc, fe, &|r| {
            rk4(r);
            off(r)
        });
        println!("({sc:?}, {fe}, {default:#018x}),");
        assert_eq!(default, explicit, "{sc}, friction_enforced = {fe}");
        got.push((sc, fe, default, want));
    }
    for (sc, fe, default, want) in got {
        assert_eq!(
            default, want,
            "{sc}, friction_enforced = {fe}: outputs differ from the build before the support plane"
        );
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// n·p of the paper box's lowest corner along n = −n_g, from the outputs.
fn lowest(r: &Raw) -> f64 {
    let ng = r.f64s(vr::N_G, 3);
    let p = r.f64s(vr::OBJECT_POSITION, 3);
    let q = r.f64s(vr::OBJECT_ORIENTATION, 4);
    let (w, u) = (q[0], [q[1], q[2], q[3]]);
    let n = [-ng[0], -ng[1], -ng[2]];
    let h = [1.0, 0.165, 0.165];
    (0..8)
        .map(|k| {
            let c: [f64; 3] = std::array::from_fn(|a| if k & (1 << a) != 0 { h[a] } else { -h[a] });
            // R c = c + 2w (u × c) + 2 u × (u × c)
            let uc = cross(u, c);
            let uuc = cross(u, uc);
            let rc: [f64; 3] = std::array::from_fn(|a| c[a] + 2.0 * w * uc[a] + 2.0 * uuc[a]);
            dot(n, [p[0] + rc[0], p[1] + rc[1], p[2] + rc[2]])
        })
        .fold(f64::INFINITY, f64::min)
}

/// paper-sim with friction enforced and no torques: the limp hand lets the box go.
/// Without the plane it falls; with it (0.2 m = 0.02 m × length scale 10 below the
/// box's lowest corner) it is caught there and rests on it.
#[test]
fn the_plane_catches_the_dropped_paper_box() {
    let drop = |plane: bool| {
        let r = Raw::new(true);
        assert_eq!(r.set_bool(vr::FRICTION_ENFORCED, &[true]), fmi3OK);
        assert_eq!(r.set_bool(vr::SUPPORT_PLANE, &[plane]), fmi3OK);
        assert_eq!(r.enter_init(0.0, 15.0), fmi3OK, "{:?}", r.messages());
        assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
        let l0 = lowest(&r);
        for k in 0..500 {
            let s = r.do_step(k as f64 * T_S, T_S);
            assert_eq!(s, fmi3OK, "step {k}: {:?}", r.messages());
        }
        let (l1, v) = (lowest(&r), r.f64s(vr::OBJECT_POSITION, 3));
        println!("plane {plane}: lowest corner {l0:.4} -> {l1:.6}, centre {v:?}");
        l1 - l0
    };
    let fall = drop(false);
    let caught = drop(true);
    assert!(fall < -1.0, "without the plane the box falls: {fall} m");
    // on the plane: 0.2 m down, less the static penetration (< 1 µm)
    assert!((caught + 0.2).abs() < 1e-4, "caught at {caught} m");
}
