//! Counting global allocator: a tick allocates nothing of its own. Allocations are
//! counted per thread, so the test harness's own threads (which may allocate while a
//! tick runs, e.g. on a loaded machine) are not blamed on the tick.
#![allow(non_snake_case, clippy::needless_range_loop)]

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use blind_grasp::geometry::TangentReference;
use blind_grasp::{
    ControlCore, ControllerParams, FrictionModel, GraspSample, LawKind, QpMethod, QpSettings,
    TorqueLimits,
};
use common::{Rng, block_mask, random_grasp};

struct Counting;
thread_local! {
    // const-initialised, no destructor: reading it never allocates
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

fn bump() {
    // `try_with`: a thread being torn down has no slot left; its allocations are not
    // a tick's
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        bump();
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, s: usize) -> *mut u8 {
        bump();
        unsafe { System.realloc(p, l, s) }
    }
}

#[global_allocator]
static A: Counting = Counting;

/// Allocations made by this thread while `f` runs.
fn count<F: FnOnce()>(f: F) -> usize {
    let a = ALLOCS.with(Cell::get);
    f();
    ALLOCS.with(Cell::get) - a
}

// One test function (the ticks run on this thread; the count is this thread's).
#[test]
fn ticks_allocate_nothing_of_their_own() {
    for n in [3usize, 4] {
        let mut rng = Rng(123 + n as u64);
        let g = random_grasp(&mut rng, n);
        let s = GraspSample {
            p_t: &g.p_t,
            p_c: &g.p_c,
            J_h: &g.J_h,
            g_hat: &g.g_hat,
        };
        // law A: no solver at all → exactly zero
        let p = ControllerParams {
            law: LawKind::ConventionalCentroid,
            ..ControllerParams::default()
        };
        let mut a = ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
        a.step(&s);
        let k = count(|| {
            for _ in 0..100 {
                a.step(&s);
            }
        });
        assert_eq!(k, 0, "law A allocated {k} times in 100 ticks");
        // invalid input path: zero
        let mut bad = g.p_t.clone();
        bad[0].x = f64::NAN;
        let sb = GraspSample { p_t: &bad, ..s };
        assert_eq!(
            count(|| {
                a.step(&sb);
            }),
            0
        );
        // laws B/C, pyramid, active-set solver (the default): exactly zero
        let p = ControllerParams {
            law: LawKind::Proposed,
            torque_limits: TorqueLimits::Symmetric(5.0),
            ..ControllerParams::default()
        };
        let mut c = ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
        c.step(&s);
        let k = count(|| {
            for _ in 0..100 {
                c.step(&s);
            }
        });
        let rep = c.output().diagnostics.qp.unwrap();
        assert!(rep.hard_status.is_none(), "clarabel ran: {rep:?}");
        assert_eq!(k, 0, "active-set ticks allocated {k} times in 100 ticks");
        // the same with the task-normal tangent rule (ρ of the tick's task frame)
        let mut p_tn = p.clone();
        p_tn.tangent_rule.reference = TangentReference::TaskNormal;
        let mut c = ControlCore::new(&p_tn, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
        c.step(&s);
        let k = count(|| {
            for _ in 0..100 {
                c.step(&s);
            }
        });
        assert!(c.output().status.is_law_output(), "{:?}", c.output().status);
        assert_eq!(k, 0, "task-normal ticks allocated {k} times in 100 ticks");
        // laws B/C on clarabel (exact cone, or the pyramid forced to clarabel): every
        // allocation comes from inside clarabel's solve (its timers); compare one tick
        // with a bare clarabel re-solve of the same data
        for (friction, method) in [
            (FrictionModel::Pyramid, QpMethod::Clarabel),
            (FrictionModel::SecondOrderCone, QpMethod::ActiveSet),
        ] {
            let p = ControllerParams {
                law: LawKind::Proposed,
                friction_model: friction,
                torque_limits: TorqueLimits::Symmetric(5.0),
                qp: QpSettings {
                    method,
                    ..QpSettings::default()
                },
                ..ControllerParams::default()
            };
            let mut c = ControlCore::new(&p, n, 3 * n, Some(block_mask(n)), 0.012).unwrap();
            c.step(&s);
            c.step(&s);
            let tick = count(|| {
                c.step(&s);
            });
            let bare = count(|| c.qp_mut().unwrap().resolve_hard_only());
            eprintln!("n={n} {friction:?}: tick allocations {tick}, bare clarabel solve {bare}");
            assert_eq!(
                tick,
                bare,
                "the crate's own code allocated {} times",
                tick as i64 - bare as i64
            );
        }
    }
}
