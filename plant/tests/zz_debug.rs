#![allow(non_snake_case, unused)]
mod common;
use common::*;
use hand_object_plant::*;
use nalgebra::{UnitQuaternion, Vector3, Vector6};
#[test]
fn dbg_pinch() {
    let G = Vector3::new(0.0, 0.0, -9.81);
    let model = PlantModel::new(
        config(paper_box(), contact(0.9, true), G, step_wrench([0.0, 0.0, -1.0, 0.0, 0.0, 0.0])),
        point_hand(3),
    ).unwrap();
    let mut st = pinch(&model, 0.4, 3.0);
    for r in &st.reports { println!("{:?} {:?} beta {} pen {}", r.f_C_N.as_slice(), r.f_P_N.as_slice(), r.beta, r.penetration_m); }
    let mut hold = HoldingController::hold_state(&model, &mut st, 500.0, 5.0, 1.0).unwrap();
    println!("tau_sq {:?}", hold.tau_sq);
    run_hold(&model, &mut st, &mut hold, 0.003, 60, |k, s| {
        if k % 3 == 0 {
        println!("{k} z {:.6} {}", s.object.p_P_m.z, s.reports.iter().map(|r| format!("[{} {} b{:.3} fn{:.3}]", r.active as u8, r.slipping as u8, r.beta, r.f_C_N.z)).collect::<String>());
        }
    });
}
