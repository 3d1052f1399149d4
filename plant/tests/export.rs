//! The scene export for another engine (`export.rs`, `grasp-runner mujoco-data`): the
//! committed files of the MuJoCo plant are the exporter's output, and the exported
//! data is the project's model (chains, initial grasp, forward kinematics).

use hand_object_plant::Scenario;
use hand_object_plant::export::{SCENE_EXPORT_FORMAT, SceneExport, scene_export};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};

const SCENES: [&str; 3] = ["paper-sim", "experiment-sphere", "experiment-box"];

fn export(name: &str) -> SceneExport {
    let sc = Scenario::by_name(name).expect("scenario builds");
    scene_export(&sc, 20, 2026).expect("exports")
}

fn iso(p: &[f64; 3], q: &[f64; 4]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3])),
    )
}

#[test]
fn the_committed_scene_files_are_the_exporters_output() {
    for name in SCENES {
        let path = format!(
            "{}/../python/blindgrasp_mujoco/scenes/{name}.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&path).expect("the committed scene file");
        let committed: serde_json::Value = serde_json::from_str(&text).expect("JSON");
        let now = serde_json::to_value(export(name)).expect("serialises");
        assert!(
            committed == now,
            "{path} is stale: rewrite it with `grasp-runner mujoco-data --scenario {name} \
             --fk-samples 20 --seed 2026 --out {path}`"
        );
    }
}

#[test]
fn the_chains_reproduce_the_models_forward_kinematics() {
    for name in SCENES {
        let d = export(name);
        assert_eq!(d.format, SCENE_EXPORT_FORMAT);
        assert_eq!(d.joint_names.len(), 3 * d.fingers.len());
        assert_eq!(d.fk_samples.len(), 21);
        assert_eq!(d.fk_samples[0].q_rad, d.q0_rad);
        let mut worst = 0.0f64;
        for s in &d.fk_samples {
            for (i, f) in d.fingers.iter().enumerate() {
                // walk the exported chain: body frame, then the joint's turn
                let mut t = Isometry3::identity();
                for (k, b) in f.bodies.iter().enumerate() {
                    let q = s.q_rad[3 * i + k];
                    // the random samples lie within the limits (the grasp may not)
                    let inside = (b.lower_rad..=b.upper_rad).contains(&q);
                    assert!(inside || s.q_rad == d.q0_rad, "{name}: q = {q}");
                    let axis = nalgebra::Unit::new_normalize(Vector3::from(b.axis));
                    t = t * iso(&b.pos_m, &b.quat_wxyz) * UnitQuaternion::from_axis_angle(&axis, q);
                }
                let x_pf = t * iso(&f.fingertip_frame_pos_m, &f.fingertip_frame_quat_wxyz);
                let tip = x_pf * Point3::from(f.fingertip_centre_F_m);
                let want = Vector3::from(s.fingertip_centre_P_m[i]);
                let want_f = Vector3::from(s.fingertip_frame_pos_P_m[i]);
                worst = worst
                    .max((tip.coords - want).norm())
                    .max((x_pf.translation.vector - want_f).norm());
            }
        }
        assert!(worst < 1e-12 * d.length_scale, "{name}: residual {worst} m");
    }
}

#[test]
fn the_initial_contacts_sit_on_the_fingertips() {
    for name in SCENES {
        let d = export(name);
        let s0 = &d.fk_samples[0];
        for (i, c) in d.initial_contacts.iter().enumerate() {
            let x_pf = iso(
                &s0.fingertip_frame_pos_P_m[i],
                &s0.fingertip_frame_quat_P_wxyz[i],
            );
            let in_f = x_pf.inverse() * Point3::from(c.p_c_P_m);
            assert!(
                (in_f.coords - Vector3::from(c.p_fc_F_m)).norm() < 1e-9 * d.length_scale,
                "{name} contact {i}"
            );
            let r = (Vector3::from(c.p_c_P_m) - Vector3::from(s0.fingertip_centre_P_m[i])).norm();
            // the contact point is the fingertip surface point less half the penetration
            assert!(
                (r - (d.fingertip_radius_m - c.penetration_m / 2.0)).abs() < 1e-9 * d.length_scale,
                "{name} contact {i}: {r} m from the centre"
            );
            assert!(c.normal_force_N > 0.0 && c.penetration_m > 0.0);
        }
        let m: f64 = d
            .fingers
            .iter()
            .flat_map(|f| f.bodies.iter().map(|b| b.mass_kg))
            .sum();
        assert!(m > 0.0 && d.object.mass_kg > 0.0);
    }
}
