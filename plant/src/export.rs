//! A built scenario as plain data for another physics engine: the hand's reduced
//! chains ([`hand_model::ChainExport`]), the object, the contact, gravity and
//! disturbance settings, the initial grasp the IK solved for, and forward-kinematics
//! samples of the project's hand model at random joint angles, so that the other
//! engine's model of the same hand can be checked against this one.
//!
//! The MuJoCo plant (`python/blindgrasp_mujoco`) builds its model from this data
//! (`grasp-runner mujoco-data`; the shipped scenarios' files are committed beside
//! it). Frames: everything is in the palm frame P, which the plant holds fixed (the
//! world of the other engine); quaternions are (w, x, y, z); SI units throughout.

use hand_model::{ChainExport, HandModel, pose_arrays, rng};
use nalgebra::Vector3;
use serde::Serialize;

use crate::{HandKind, PlantError, Scenario, Shape, WrenchEvent};

/// The format name and version of [`SceneExport`] (a reader refuses others).
pub const SCENE_EXPORT_FORMAT: &str = "blindgrasp-scene";
pub const SCENE_EXPORT_VERSION: u32 = 1;

/// The object: shape, mass, principal inertia about its centre of mass (O axes), and
/// its initial pose in P.
#[derive(Debug, Clone, Serialize)]
pub struct ObjectExport {
    /// `"box"` (full edge lengths `size_m`) or `"sphere"` (`radius_m`).
    pub shape: &'static str,
    pub size_m: Option<[f64; 3]>,
    pub radius_m: Option<f64>,
    pub mass_kg: f64,
    pub inertia_diag_kgm2: [f64; 3],
    pub position_P_m: [f64; 3],
    pub quat_PO_wxyz: [f64; 4],
}

/// The fingertip contacts' settings (the project's compliant model's constants, for
/// reference; another engine has its own contact model).
#[derive(Debug, Clone, Serialize)]
pub struct ContactExport {
    pub mu: f64,
    pub friction_enforced: bool,
    pub stiffness_N_per_m: f64,
    pub exponent: f64,
    pub hunt_crossley_c_r_s_per_m: f64,
}

/// One external wrench event on the object (3): force and torque in P at the centre of
/// mass, `w` = (f, τ); a step at `t0_s` (`t1_s` = `t0_s`) or a ramp from 0 at `t0_s`
/// to `w` at `t1_s`, held after.
#[derive(Debug, Clone, Serialize)]
pub struct WrenchExport {
    pub kind: &'static str,
    pub t0_s: f64,
    pub t1_s: f64,
    pub w: [f64; 6],
}

/// A fingertip's state in the initial grasp (the project's plant at t = 0).
#[derive(Debug, Clone, Serialize)]
pub struct InitialContactExport {
    pub p_c_P_m: [f64; 3],
    pub p_fc_F_m: [f64; 3],
    pub normal_force_N: f64,
    pub penetration_m: f64,
}

/// The project's forward kinematics at one q: each fingertip base frame F_i in P and
/// each fingertip centre p_t,i in P.
#[derive(Debug, Clone, Serialize)]
pub struct FkSample {
    pub q_rad: Vec<f64>,
    pub fingertip_frame_pos_P_m: Vec<[f64; 3]>,
    pub fingertip_frame_quat_P_wxyz: Vec<[f64; 4]>,
    pub fingertip_centre_P_m: Vec<[f64; 3]>,
}

/// A support plane under the object: {p : n·p = h} in P.
#[derive(Debug, Clone, Serialize)]
pub struct SupportExport {
    pub normal_P: [f64; 3],
    pub offset_m: f64,
    pub mu: f64,
}

/// Everything another engine needs to build the scenario (see the module doc).
#[derive(Debug, Clone, Serialize)]
pub struct SceneExport {
    pub format: &'static str,
    pub version: u32,
    pub scenario: String,
    pub length_scale: f64,
    pub mass_scale: f64,
    pub sample_period_s: f64,
    pub duration_s: f64,
    pub fingertip_radius_m: f64,
    /// Actuated joints in the controller's q order.
    pub joint_names: Vec<String>,
    pub fingers: Vec<ChainExport>,
    pub q0_rad: Vec<f64>,
    pub object: ObjectExport,
    pub contact: ContactExport,
    pub gravity_P_m_per_s2: [f64; 3],
    pub joint_damping_Nms_per_rad: f64,
    pub joint_armature_kgm2: f64,
    pub wrench: Vec<WrenchExport>,
    pub disturbance_rise_time_s: f64,
    pub support: Option<SupportExport>,
    pub initial_contacts: Vec<InitialContactExport>,
    /// The seed of the random joint angles of `fk_samples` (uniform within the limits);
    /// sample 0 is the initial grasp `q0_rad`.
    pub fk_seed: u64,
    pub fk_samples: Vec<FkSample>,
}

fn a3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn fk_sample(hand: &HandModel, q: &[f64]) -> Result<FkSample, PlantError> {
    let mut ws = hand.workspace();
    hand.forward_kinematics(q, &mut ws)
        .map_err(|e| PlantError::Config(format!("forward kinematics: {e}")))?;
    let mut s = FkSample {
        q_rad: q.to_vec(),
        fingertip_frame_pos_P_m: Vec::new(),
        fingertip_frame_quat_P_wxyz: Vec::new(),
        fingertip_centre_P_m: Vec::new(),
    };
    for fr in &ws.frames {
        let (p, qt) = pose_arrays(&fr.X_PF);
        s.fingertip_frame_pos_P_m.push(p);
        s.fingertip_frame_quat_P_wxyz.push(qt);
        s.fingertip_centre_P_m.push(a3(&fr.p_t_P));
    }
    Ok(s)
}

/// The scenario as [`SceneExport`], with `fk_samples` random joint-angle samples (plus
/// the initial grasp) drawn from `seed`.
pub fn scene_export(
    sc: &Scenario,
    fk_samples: usize,
    seed: u64,
) -> Result<SceneExport, PlantError> {
    let HandKind::Allegro(hand) = sc.model.hand() else {
        return Err(PlantError::Config(
            "scene export: only the Allegro hand can be exported (not point fingers)".into(),
        ));
    };
    let cfg = sc.model.config();
    let fingers = (0..hand.n_fingers())
        .map(|i| {
            hand.chain_export(i)
                .ok_or_else(|| PlantError::Config(format!("scene export: no finger {i}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let o = &cfg.object;
    let (shape, size_m, radius_m) = match o.shape {
        Shape::Box { size_m } => ("box", Some(a3(&size_m)), None),
        Shape::Sphere { radius_m } => ("sphere", None, Some(radius_m)),
    };
    let init = &sc.initial;
    let qo = init.object.q_PO.quaternion();
    let object = ObjectExport {
        shape,
        size_m,
        radius_m,
        mass_kg: o.mass_kg,
        inertia_diag_kgm2: a3(&o.inertia_diag_kgm2),
        position_P_m: a3(&init.object.p_P_m),
        quat_PO_wxyz: [qo.w, qo.i, qo.j, qo.k],
    };
    let c = &cfg.contact;
    let wrench = cfg
        .wrench
        .iter()
        .map(|w| match w {
            WrenchEvent::Step { t_s, w } => WrenchExport {
                kind: "step",
                t0_s: *t_s,
                t1_s: *t_s,
                w: std::array::from_fn(|k| w[k]),
            },
            WrenchEvent::Ramp { t0_s, t1_s, w } => WrenchExport {
                kind: "ramp",
                t0_s: *t0_s,
                t1_s: *t1_s,
                w: std::array::from_fn(|k| w[k]),
            },
        })
        .collect();
    let mut samples = vec![fk_sample(hand, &init.q)?];
    let mut s = seed;
    for _ in 0..fk_samples {
        let q: Vec<f64> = hand
            .joint_limits()
            .iter()
            .map(|&(lo, hi)| lo + (hi - lo) * rng::uniform01(&mut s))
            .collect();
        samples.push(fk_sample(hand, &q)?);
    }
    Ok(SceneExport {
        format: SCENE_EXPORT_FORMAT,
        version: SCENE_EXPORT_VERSION,
        scenario: sc.file.name.clone(),
        length_scale: sc.file.hand.length_scale,
        mass_scale: sc.file.hand.mass_scale,
        sample_period_s: sc.file.sample_period_s,
        duration_s: sc.file.duration_s,
        fingertip_radius_m: hand.fingertip_radius(),
        joint_names: hand.joint_names().to_vec(),
        fingers,
        q0_rad: init.q.clone(),
        object,
        contact: ContactExport {
            mu: c.mu,
            friction_enforced: c.friction_enforced,
            stiffness_N_per_m: c.k_n,
            exponent: c.exponent,
            hunt_crossley_c_r_s_per_m: c.c_r,
        },
        gravity_P_m_per_s2: a3(&cfg.gravity_P_m_per_s2),
        joint_damping_Nms_per_rad: cfg.joint_damping_Nms_per_rad,
        joint_armature_kgm2: cfg.joint_armature_kgm2,
        wrench,
        disturbance_rise_time_s: cfg.disturbance_rise_time_s,
        support: cfg.support.as_ref().map(|p| SupportExport {
            normal_P: a3(&p.normal_P),
            offset_m: p.offset_m,
            mu: p.mu,
        }),
        initial_contacts: init
            .reports
            .iter()
            .map(|r| InitialContactExport {
                p_c_P_m: a3(&r.p_c_P_m),
                p_fc_F_m: a3(&r.p_fc_F_m),
                normal_force_N: r.f_C_N.z,
                penetration_m: r.penetration_m,
            })
            .collect(),
        fk_seed: seed,
        fk_samples: samples,
    })
}
