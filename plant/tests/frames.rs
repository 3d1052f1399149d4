//! The palm-frame search (`frames.rs`): seeded and repeatable, the committed frames
//! are its output, every accepted frame meets the criteria, bad settings are refused.

use hand_object_plant::frames::{FrameSearch, search_paper_frames};
use hand_object_plant::{Scenario, ScenarioFile};

fn paper_sim() -> ScenarioFile {
    let text = ScenarioFile::embedded("paper-sim").expect("embedded paper-sim");
    ScenarioFile::parse(text, "paper-sim.toml").expect("parses")
}

fn committed() -> serde_json::Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/scenarios/paper-sim-frames.json"
    );
    let text = std::fs::read_to_string(path).expect("the committed frames file");
    serde_json::from_str(&text).expect("JSON")
}

#[test]
fn the_committed_frames_are_the_searchs_output_for_seed_2026() {
    let c = committed();
    assert_eq!(c["seed"], 2026);
    let frames = c["frames"].as_array().expect("frames");
    assert_eq!(frames.len(), 20);
    // the stream is sequential: keep = 2 finds the file's first two frames
    let opts = FrameSearch {
        seed: 2026,
        keep: 2,
        ..FrameSearch::default()
    };
    let r = search_paper_frames(&paper_sim(), &opts).expect("search");
    assert_eq!(r.frames.len(), 2);
    for (f, want) in r.frames.iter().zip(frames) {
        assert_eq!(
            f.candidate as u64,
            want["candidate"].as_u64().expect("candidate")
        );
        for (k, got) in [
            ("rpy_rad", f.rpy_rad),
            ("origin_in_palm_m", f.origin_in_palm_m),
        ] {
            for (x, w) in got.iter().zip(want[k].as_array().expect(k)) {
                let w = w.as_f64().expect("number");
                assert!((x - w).abs() <= 1e-12 * (1.0 + w.abs()), "{k}: {x} vs {w}");
            }
        }
    }
    assert_eq!(
        r.candidates_drawn,
        frames[1]["candidate"].as_u64().expect("candidate") as usize + 1
    );
}

#[test]
fn every_accepted_frame_meets_the_criteria_and_builds() {
    let opts = FrameSearch {
        seed: 7,
        keep: 2,
        ..FrameSearch::default()
    };
    let file = paper_sim();
    let r = search_paper_frames(&file, &opts).expect("search");
    assert_eq!(
        r.frames.len(),
        2,
        "2 frames within {} candidates",
        opts.samples
    );
    assert_eq!(
        r.candidates_drawn,
        r.rejected_unbuilt + r.rejected_grasp + r.frames.len()
    );
    for f in &r.frames {
        assert!(f.joint_limit_margin_rad >= opts.min_joint_margin_rad);
        assert!(
            f.hemisphere_angle_rad
                .iter()
                .all(|a| *a < opts.max_hemisphere_angle_rad)
        );
        let g = nalgebra::Vector3::from(f.gravity_dir_palm);
        assert!((g.norm() - 1.0).abs() < 1e-12);
        // the frame, written into the file, builds the same grasp
        let mut file = file.clone();
        file.paper_frame.rpy_rad = f.rpy_rad;
        file.paper_frame.origin_in_palm_m = f.origin_in_palm_m;
        let sc = Scenario::build(file, "frame").expect("builds");
        for (a, b) in sc.grasp.q_rad.iter().zip(&f.q_rad) {
            assert!((a - b).abs() < 1e-12);
        }
        // the task is the same in P: p_a and γ_a are matched
        assert!((sc.grasp.p_a_achieved_m - sc.grasp.p_a_target_m).norm() < 1e-6);
        assert!((sc.grasp.gamma_a_achieved_rad - sc.grasp.gamma_a_target_rad).norm() < 1e-6);
    }
    // another seed, other frames; the same seed, the same ones
    let again = search_paper_frames(&file, &opts).expect("search");
    assert_eq!(again, r);
    let other = search_paper_frames(
        &file,
        &FrameSearch {
            seed: 8,
            keep: 1,
            ..opts.clone()
        },
    )
    .expect("search");
    assert_ne!(other.frames[0].rpy_rad, r.frames[0].rpy_rad);
}

#[test]
fn the_scenarios_own_frame_meets_the_same_criteria() {
    let sc = Scenario::by_name("paper-sim").expect("builds");
    let d = FrameSearch::default();
    assert!(sc.grasp.joint_limit_margin_rad >= d.min_joint_margin_rad);
    assert!(
        sc.grasp
            .hemisphere_angle_rad
            .iter()
            .all(|a| *a < d.max_hemisphere_angle_rad)
    );
}

#[test]
fn bad_settings_are_refused_with_the_field_named() {
    let file = paper_sim();
    for (opts, field) in [
        (
            FrameSearch {
                half_width_per_length_scale_m: 0.0,
                ..FrameSearch::default()
            },
            "half_width",
        ),
        (
            FrameSearch {
                max_hemisphere_angle_rad: f64::NAN,
                ..FrameSearch::default()
            },
            "max_hemisphere_angle",
        ),
        (
            FrameSearch {
                min_joint_margin_rad: -1.0,
                ..FrameSearch::default()
            },
            "min_joint_margin",
        ),
    ] {
        let e = search_paper_frames(&file, &opts).expect_err("refused");
        assert!(e.to_string().contains(field), "{e}");
    }
    // no candidates: an empty report, not an error
    let r = search_paper_frames(
        &file,
        &FrameSearch {
            samples: 0,
            ..FrameSearch::default()
        },
    )
    .expect("search");
    assert!(r.frames.is_empty() && r.candidates_drawn == 0);
}
