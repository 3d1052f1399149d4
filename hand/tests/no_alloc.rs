//! The per-tick calls allocate nothing (counting global allocator).
#![allow(non_snake_case)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use hand_model::{HandConfig, HandModel};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn per_tick_calls_do_not_allocate() {
    let m = HandModel::allegro(&HandConfig::four_finger(10.0)).unwrap();
    let nj = m.n_joints();
    let mut ws = m.workspace();
    let q = m.nominal_q();
    let qd = vec![0.1; nj];
    let tau = vec![0.01; nj];
    let p_fc: Vec<_> = (0..m.n_fingers()).map(|i| m.p_ft_F(i)).collect();
    let gP = Vector3::new(0.0, 0.0, -9.81);
    let mut J = DMatrix::zeros(nj, nj);
    let mut M = DMatrix::zeros(nj, nj);
    let mut c = DVector::zeros(nj);
    let mut g = DVector::zeros(nj);
    let mut qdd = DVector::zeros(nj);
    let mut Jv = Matrix3::zeros();
    let mut Jw = Matrix3::zeros();
    let before = ALLOCS.load(Ordering::SeqCst);
    for _ in 0..10 {
        m.forward_kinematics(&q, &mut ws).unwrap();
        m.contact_jacobian(&ws, &p_fc, &mut J).unwrap();
        m.distal_point_jacobian(&ws, 1, &ws.frames[1].p_t_P.clone(), &mut Jv, &mut Jw);
        m.mass_matrix(&mut ws, &mut M);
        m.coriolis(&mut ws, &qd, &mut c);
        m.gravity_torques(&mut ws, &gP, &mut g);
        m.forward_dynamics(&ws, &qd, &tau, &gP, &mut qdd).unwrap();
        m.inverse_dynamics(&ws, &qd, qdd.as_slice(), &gP, &mut c)
            .unwrap();
        std::hint::black_box((&J, &M, &c, &g, &qdd));
    }
    let after = ALLOCS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "allocations in the per-tick path");
}
