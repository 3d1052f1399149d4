//! The block-diagonal fast path of the grasp-force QP (T, Q̂ and the active-set
//! factor by 3 × 3 blocks when Ĵ_h is block diagonal) gives the answers of the dense
//! path (the same Ĵ_h declared dense): bit for bit where the active-set solver
//! answers (clarabel's problem differs with the declared structure, so its answers
//! agree to its tolerance only).
#![allow(non_snake_case)]

mod common;

use blind_grasp::{ControlCore, ControllerParams, GraspSample, LawKind, TorqueLimits};
use common::{Rng, block_mask, random_grasp};

#[test]
fn block_path_equals_dense_path() {
    let mut solved = 0;
    for n in [3usize, 4] {
        for (law, tau) in [
            (LawKind::Proposed, 50.0),
            (LawKind::Proposed, 7.0),
            (LawKind::ConventionalGfo, 50.0),
        ] {
            let p = ControllerParams {
                law,
                torque_limits: TorqueLimits::Symmetric(tau),
                ..ControllerParams::default()
            };
            let mut block = ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
            let mut dense = ControlCore::new(&p, n, 3 * n, None, 0.012).unwrap();
            let mut rng = Rng(99 + n as u64);
            for _ in 0..40 {
                let g = random_grasp(&mut rng, n);
                let s = GraspSample {
                    p_t: &g.p_t,
                    p_c: &g.p_c,
                    J_h: &g.J_h,
                    g_hat: &g.g_hat,
                };
                // a fresh reference per grasp, r = x (u_m = 0: the squeeze of (17) alone)
                for c in [&mut block, &mut dense] {
                    c.reset();
                    c.hold_next_pose();
                }
                let a = block.step(&s).clone();
                let b = dense.step(&s).clone();
                assert_eq!(a.status, b.status);
                let by_active_set = |o: &blind_grasp::TickOutput| {
                    o.diagnostics
                        .qp
                        .is_some_and(|q| q.hard_status.is_none() && q.active_set.is_some())
                };
                if by_active_set(&a) && by_active_set(&b) {
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(a.z.as_slice()), bits(b.z.as_slice()), "z");
                    assert_eq!(bits(a.u.as_slice()), bits(b.u.as_slice()), "u");
                    solved += 1;
                } else {
                    assert!((&a.z - &b.z).amax() <= 1e-6 * (1.0 + b.z.amax()), "z");
                }
            }
        }
    }
    // the bit-for-bit comparison covered many active-set answers
    assert!(solved > 100, "only {solved} active-set answers");
}
