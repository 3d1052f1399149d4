#![allow(non_snake_case, unused)]
use hand_object_plant::*;
use hand_object_plant::scenario::*;
use hand_model::*;
use nalgebra::{UnitQuaternion, Vector3, Vector6};
#[test]
fn dbg_scan() {
    let text = ScenarioFile::embedded("paper-sim").unwrap();
    let base = ScenarioFile::parse(text, "x").unwrap();
    let mut best = vec![];
    for ox in [-0.6f64, -0.4, -0.2, 0.0, 0.2, 0.4] { for oy in [-0.4f64, -0.2, 0.0, 0.2] { for oz in [-0.6f64, -0.4,-0.2, 0.0, 0.2] { for s in [0.3, 0.45, 0.6] {
        let mut f = base.clone();
        f.grasp.palm_in_paper_m = [ox, oy, oz];
        f.grasp.finger_spacing_m = s;
        match Scenario::build(f, "x") {
            Ok(sc) => { let g = &sc.grasp; let h = g.hemisphere_angle_rad.iter().cloned().fold(0.0, f64::max);
                best.push((h, g.joint_limit_margin_rad, [ox,oy,oz,s])); }
            Err(e) => {}
        }
    }}}}
    best.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    for b in best.iter().take(25) { println!("{:?}", b); }
    println!("{} feasible", best.len());
}
