//! The search for the paper's P frame: palm frames under which a scenario's grasp is
//! reachable.
//!
//! The paper gives the task frame's pose p_a, γ_a of (6), (7), the gravity direction
//! and the wrench in its frame P, but not where P sits on the hand. A scenario's
//! `[paper_frame]` places it (p_palm = R_xyz(rpy) p_paper + origin). This module makes
//! the search for such a frame a seeded, repeatable function, so that the frame can be
//! treated as the unknown it is and swept.
//!
//! Sampling, per candidate:
//! - the rotation R_palm_paper is uniform on SO(3) (a uniform unit quaternion,
//!   Shoemake's method from three uniform numbers);
//! - the task centroid in the palm frame, p_a,palm, is uniform in a cube of half-width
//!   [`FrameSearch::half_width_per_length_scale_m`] × the hand's length scale about the
//!   centroid of the three fingertip centres at the hand's nominal joint angles;
//! - the origin follows: origin_in_palm = p_a,palm − R_palm_paper p_a,paper.
//!
//! A candidate is accepted when the scenario builds with it (IK residual within
//! tolerance, every contact touching at t = 0) and the grasp is one a hand can hold:
//! every contact on its fingertip's hemisphere (the angle between the hemisphere's
//! axis and the contact normal below [`FrameSearch::max_hemisphere_angle_rad`]) and
//! every joint at least [`FrameSearch::min_joint_margin_rad`] inside its limits.
//! Everything else in the scenario (p_a, γ_a, the object, gravity and the wrench in
//! P) is unchanged, so each accepted frame poses the same task to the hand in another
//! orientation relative to it and to gravity.

use hand_model::HandModel;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::PlantError;
use crate::grasp::euler_xyz;
use crate::rng;
use crate::scenario::{PaperFrameSection, Scenario, ScenarioFile};

/// The search's settings (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameSearch {
    /// Seed of the SplitMix64 stream (`hand_model::rng`).
    pub seed: u64,
    /// Candidates drawn at most.
    pub samples: usize,
    /// Stop after this many accepted frames.
    pub keep: usize,
    /// Half-width of the cube of task centroids, per unit of the hand's length scale [m].
    pub half_width_per_length_scale_m: f64,
    /// Largest accepted angle between a fingertip's hemisphere axis and its contact
    /// normal [rad] (π/2: on the hemisphere's rim; the default keeps 0.1 rad inside
    /// it, the margin the joints keep from their limits).
    pub max_hemisphere_angle_rad: f64,
    /// Smallest accepted distance of a joint to its limits [rad].
    pub min_joint_margin_rad: f64,
}

impl Default for FrameSearch {
    fn default() -> Self {
        Self {
            seed: 1,
            samples: 20_000,
            keep: 20,
            half_width_per_length_scale_m: 0.05,
            max_hemisphere_angle_rad: std::f64::consts::FRAC_PI_2 - 0.1,
            min_joint_margin_rad: 0.1,
        }
    }
}

/// An accepted frame and what its grasp looks like.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoundFrame {
    /// The candidate's index in the seeded stream (0-based).
    pub candidate: usize,
    /// `[paper_frame]` of the scenario.
    pub rpy_rad: [f64; 3],
    pub origin_in_palm_m: [f64; 3],
    /// The grasp's joint angles [rad], its smallest joint-limit margin [rad] and the
    /// hemisphere angles of its contacts [rad].
    pub q_rad: Vec<f64>,
    pub joint_limit_margin_rad: f64,
    pub hemisphere_angle_rad: Vec<f64>,
    /// The gravity direction in the palm frame (what the controller's n_g reads at t = 0).
    pub gravity_dir_palm: [f64; 3],
}

/// What a search did: the frames it accepted and how many candidates it spent.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FrameSearchReport {
    pub scenario: String,
    pub seed: u64,
    pub candidates_drawn: usize,
    /// Candidates whose scenario did not build (IK unreachable, a contact not touching).
    pub rejected_unbuilt: usize,
    /// Built, but a contact off its hemisphere or a joint too close to its limit.
    pub rejected_grasp: usize,
    pub frames: Vec<FoundFrame>,
}

/// A uniform rotation (Shoemake 1992: a unit quaternion from three uniforms).
fn uniform_rotation(s: &mut u64) -> UnitQuaternion<f64> {
    let (u1, u2, u3) = (rng::uniform01(s), rng::uniform01(s), rng::uniform01(s));
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    UnitQuaternion::from_quaternion(Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    ))
}

/// Runs the search on a parsed scenario file (its `[paper_frame]` is replaced by each
/// candidate). Errors only when the file itself is unusable (its hand does not build,
/// or the settings are out of range); unreachable candidates are counted, not errors.
pub fn search_paper_frames(
    file: &ScenarioFile,
    opts: &FrameSearch,
) -> Result<FrameSearchReport, PlantError> {
    let bad = |m: &str| PlantError::Config(format!("frame search: {m}"));
    if !(opts.half_width_per_length_scale_m.is_finite() && opts.half_width_per_length_scale_m > 0.0)
    {
        return Err(bad("half_width_per_length_scale_m must be > 0"));
    }
    if !(opts.max_hemisphere_angle_rad > 0.0
        && opts.max_hemisphere_angle_rad <= std::f64::consts::PI)
    {
        return Err(bad("max_hemisphere_angle_rad must be in (0, pi]"));
    }
    if !(opts.min_joint_margin_rad.is_finite() && opts.min_joint_margin_rad >= 0.0) {
        return Err(bad("min_joint_margin_rad must be >= 0"));
    }
    let hand = HandModel::allegro(&file.hand_config()).map_err(|e| bad(&format!("hand: {e}")))?;
    let mut ws = hand.workspace();
    hand.forward_kinematics(&hand.nominal_q(), &mut ws)?;
    let n = hand.n_fingers();
    let centre = (0..n).map(|i| ws.frames[i].p_t_P).sum::<Vector3<f64>>() / n as f64;
    let half = opts.half_width_per_length_scale_m * file.hand.length_scale;
    let p_a_paper = Vector3::from(file.grasp.task_centroid_m);
    let g_paper = Vector3::from(file.gravity.direction);
    let g_paper = if g_paper.norm() > 0.0 {
        g_paper.normalize()
    } else {
        g_paper
    };

    let mut s = opts.seed;
    let mut report = FrameSearchReport {
        scenario: file.name.clone(),
        seed: opts.seed,
        candidates_drawn: 0,
        rejected_unbuilt: 0,
        rejected_grasp: 0,
        frames: Vec::new(),
    };
    for candidate in 0..opts.samples {
        if report.frames.len() >= opts.keep {
            break;
        }
        report.candidates_drawn += 1;
        let R = uniform_rotation(&mut s).to_rotation_matrix().into_inner();
        let p_a_palm = centre
            + Vector3::new(
                rng::symmetric(&mut s),
                rng::symmetric(&mut s),
                rng::symmetric(&mut s),
            ) * half;
        let origin = p_a_palm - R * p_a_paper;
        let rpy = euler_xyz(&R);
        let mut f = file.clone();
        f.paper_frame = PaperFrameSection {
            rpy_rad: rpy.into(),
            origin_in_palm_m: origin.into(),
        };
        let label = format!("{} (frame candidate {candidate})", file.name);
        let Ok(sc) = Scenario::build(f, &label) else {
            report.rejected_unbuilt += 1;
            continue;
        };
        let g = &sc.grasp;
        let on_hemisphere = g
            .hemisphere_angle_rad
            .iter()
            .all(|a| *a < opts.max_hemisphere_angle_rad);
        if !on_hemisphere || g.joint_limit_margin_rad < opts.min_joint_margin_rad {
            report.rejected_grasp += 1;
            continue;
        }
        let built = sc.file.paper_frame.frame();
        report.frames.push(FoundFrame {
            candidate,
            rpy_rad: rpy.into(),
            origin_in_palm_m: origin.into(),
            q_rad: g.q_rad.clone(),
            joint_limit_margin_rad: g.joint_limit_margin_rad,
            hemisphere_angle_rad: g.hemisphere_angle_rad.clone(),
            gravity_dir_palm: (built.R_palm_paper * g_paper).into(),
        });
    }
    Ok(report)
}
