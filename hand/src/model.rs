//! The constant hand model [`HandModel`]: built from the parameter data and a
//! [`crate::HandConfig`] (optionally perturbed, for an estimate model), its sizes,
//! names and limits, and the per-tick workspace [`HandWorkspace`] (sized, checked and
//! filled by the unchecked forward kinematics of every chain). Its public kinematics
//! are in `kinematics.rs`, its dynamics in `dynamics.rs`.

use nalgebra::{Isometry3, Vector3};

use crate::chain::{Chain, FingerFrames, FingerState};
use crate::chol3::Chol3;
use crate::params::{self, AllegroParams};
use crate::{
    ALLEGRO_PARAMS_JSON, FINGERTIP_RADIUS_M, FingerName, HandConfig, HandError, Perturbation, rng,
};

/// Preallocated buffers for one hand model: per-tick calls allocate nothing.
#[derive(Debug, Clone)]
pub struct HandWorkspace {
    /// Per-finger frames after [`HandModel::forward_kinematics`].
    pub frames: Vec<FingerFrames>,
    pub(crate) states: Vec<FingerState>,
    pub(crate) q: Vec<f64>,
    /// Per-finger q-only dynamics terms of [`HandModel::forward_dynamics_cached`],
    /// cleared by every forward kinematics.
    pub(crate) dyn_cache: Vec<Option<FingerDynCache>>,
}

/// The terms of finger i's forward dynamics that depend on q (and g_P) only.
#[derive(Debug, Clone)]
pub(crate) struct FingerDynCache {
    pub(crate) g_P: Vector3<f64>,
    pub(crate) armature: f64,
    pub(crate) g: Vector3<f64>,
    pub(crate) chol: Chol3,
}

impl HandWorkspace {
    /// The joint angles of the last forward kinematics.
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Origins of finger i's three actuated joints in P [m] after the last forward
    /// kinematics (for drawing the links, e.g. the replay page); `None` if there is
    /// no finger i.
    pub fn joint_origins_P(&self, finger: usize) -> Option<[Vector3<f64>; 3]> {
        self.states.get(finger).map(|s| s.o)
    }
}

/// The constant hand model (kinematic tree, inertias, limits). Built once, shared.
#[derive(Debug, Clone)]
pub struct HandModel {
    pub(crate) config: HandConfig,
    pub(crate) chains: Vec<Chain>,
    pub(crate) limits: Vec<(f64, f64)>,
    pub(crate) joint_names: Vec<String>,
    pub(crate) radius: f64,
}

pub(crate) fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), HandError> {
    if got == expected {
        Ok(())
    } else {
        Err(HandError::Length {
            what,
            expected,
            got,
        })
    }
}

pub(crate) fn check_finite(what: &'static str, x: &[f64]) -> Result<(), HandError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(HandError::NonFinite(what))
    }
}

/// [`rng::symmetric`] as a generator.
struct SplitMix(u64);
impl SplitMix {
    fn next_sym(&mut self) -> f64 {
        rng::symmetric(&mut self.0)
    }
}

impl HandModel {
    /// Builds the Allegro model from the shipped parameter data (`allegro_params.json`,
    /// embedded at compile time) and a configuration. Validates everything.
    pub fn allegro(config: &HandConfig) -> Result<Self, HandError> {
        Self::allegro_with_params(config, ALLEGRO_PARAMS_JSON)
    }
    /// As [`HandModel::allegro`] from a parameter JSON text in the format of
    /// `hand/data/allegro_params.json`.
    pub fn allegro_with_params(config: &HandConfig, params_json: &str) -> Result<Self, HandError> {
        let p = params::parse(params_json)?;
        Self::build(config, &p)
    }
    /// An estimate model with perturbed lengths and masses (see [`Perturbation`]), for
    /// the controller's Ĵ_h and ĝ. The fingertip radius is not perturbed.
    pub fn allegro_perturbed(config: &HandConfig, pert: &Perturbation) -> Result<Self, HandError> {
        for (name, v) in [("length_rel", pert.length_rel), ("mass_rel", pert.mass_rel)] {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return Err(HandError::Config(format!(
                    "perturbation.{name} must be in [0, 1), got {v}"
                )));
            }
        }
        let mut p = params::parse(ALLEGRO_PARAMS_JSON)?;
        let mut rng = SplitMix(pert.seed);
        for f in p.fingers.iter_mut() {
            for j in f.joints.iter_mut() {
                j.xyz *= 1.0 + pert.length_rel * rng.next_sym();
            }
            for l in f.links.iter_mut() {
                l.com *= 1.0 + pert.length_rel * rng.next_sym();
                let s = 1.0 + pert.mass_rel * rng.next_sym();
                l.mass *= s;
                l.inertia_diag *= s;
            }
            f.tip_offset *= 1.0 + pert.length_rel * rng.next_sym();
        }
        Self::build(config, &p)
    }
    fn build(config: &HandConfig, p: &AllegroParams) -> Result<Self, HandError> {
        config.validate()?;
        let ls = config.length_scale;
        let ms = config.mass_scale;
        let mut chains = Vec::with_capacity(config.fingers.len());
        let mut limits = Vec::with_capacity(3 * config.fingers.len());
        let mut joint_names = Vec::with_capacity(3 * config.fingers.len());
        for (i, sel) in config.fingers.iter().enumerate() {
            let fd = p.finger(sel.finger);
            for a in 0..4 {
                let j = &fd.joints[a];
                if sel.actuated.contains(&a) {
                    limits.push((j.lower, j.upper));
                    joint_names.push(j.name.clone());
                } else {
                    let x = sel.locked_angles_rad[a];
                    if x < j.lower - 1e-9 || x > j.upper + 1e-9 {
                        return Err(HandError::Config(format!(
                            "fingers[{i}].locked_angles_rad[{a}] = {x} rad is outside the limits [{}, {}] of {}",
                            j.lower, j.upper, j.name
                        )));
                    }
                }
            }
            chains.push(Chain::build(fd, sel, ls, ms));
        }
        Ok(Self {
            config: config.clone(),
            chains,
            limits,
            joint_names,
            radius: FINGERTIP_RADIUS_M * ls,
        })
    }
    /// The configuration this model was built from.
    pub fn config(&self) -> &HandConfig {
        &self.config
    }
    /// URDF names of the actuated joints, in q order (e.g. `joint_0.0`).
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }
    /// The finger of contact i.
    pub fn finger_name(&self, finger: usize) -> FingerName {
        self.config.fingers[finger].finger
    }
    /// Nominal joint angles (home pose for the default configurations), in q order.
    pub fn nominal_q(&self) -> Vec<f64> {
        self.config.nominal_q()
    }
    /// Number of fingers (contacts) n.
    pub fn n_fingers(&self) -> usize {
        self.chains.len()
    }
    /// Number of actuated joints m = 3n.
    pub fn n_joints(&self) -> usize {
        3 * self.chains.len()
    }
    /// Fingertip hemisphere radius [m] (scaled).
    pub fn fingertip_radius(&self) -> f64 {
        self.radius
    }
    /// F_i → fingertip centre, in F_i [m] (scaled).
    pub fn p_ft_F(&self, finger: usize) -> Vector3<f64> {
        self.chains[finger].p_ft_F
    }
    /// Joint limits [rad] of the actuated joints, in q order.
    pub fn joint_limits(&self) -> &[(f64, f64)] {
        &self.limits
    }
    /// The finger index (0..n) that actuated joint j belongs to; joints of finger i
    /// are q[3i..3i+3].
    pub fn finger_of_joint(&self, j: usize) -> usize {
        j / 3
    }
    /// Total mass of the moving composite bodies of finger i [kg] (scaled).
    pub fn finger_mass(&self, finger: usize) -> f64 {
        self.chains[finger].body.iter().map(|b| b.mass).sum()
    }
    /// Fresh workspace sized for this model, holding the forward kinematics of the
    /// nominal pose (clamped to the limits), so every query is valid from the start.
    pub fn workspace(&self) -> HandWorkspace {
        let n = self.n_fingers();
        let mut ws = HandWorkspace {
            frames: vec![
                FingerFrames {
                    X_PF: Isometry3::identity(),
                    p_t_P: Vector3::zeros(),
                };
                n
            ],
            states: vec![FingerState::default(); n],
            q: vec![0.0; 3 * n],
            dyn_cache: vec![None; n],
        };
        let q: Vec<f64> = self
            .nominal_q()
            .iter()
            .zip(&self.limits)
            .map(|(x, (lo, hi))| x.clamp(*lo, *hi))
            .collect();
        self.fk_unchecked(&q, &mut ws);
        ws
    }

    pub(crate) fn check_ws(&self, ws: &HandWorkspace) -> Result<(), HandError> {
        check_len("workspace fingers", ws.states.len(), self.n_fingers())?;
        check_len("workspace frames", ws.frames.len(), self.n_fingers())
    }

    pub(crate) fn fk_unchecked(&self, q: &[f64], ws: &mut HandWorkspace) {
        for (i, ch) in self.chains.iter().enumerate() {
            ch.fk(&q[3 * i..3 * i + 3], &mut ws.states[i], &mut ws.frames[i]);
        }
        ws.q.copy_from_slice(q);
        ws.dyn_cache.fill(None);
    }
}

/// One composite body of a reduced finger chain as plain data, for building the same
/// hand in another engine (the MuJoCo plant, `python/blindgrasp_mujoco`): the frame of
/// actuated joint k in the previous body's frame (P for k = 0) before the joint turns
/// (the locked joints before it folded in), the joint's axis in that frame, its limits
/// and name, and the composite body (the joint's link and the links locked to it) with
/// its mass, centre of mass and rotational inertia about the centre of mass, in the
/// body's frame. Scaled as the model is (lengths × `length_scale`, masses ×
/// `mass_scale`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BodyExport {
    pub joint_name: String,
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
    pub axis: [f64; 3],
    pub lower_rad: f64,
    pub upper_rad: f64,
    pub mass_kg: f64,
    pub com_m: [f64; 3],
    pub inertia_kgm2: [[f64; 3]; 3],
}

/// One finger's reduced chain as plain data ([`BodyExport`] per actuated joint, in q
/// order), the fingertip base frame F_i in the last body's frame, and the fingertip
/// centre p_ft,i in F_i.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ChainExport {
    pub finger: FingerName,
    pub bodies: Vec<BodyExport>,
    pub fingertip_frame_pos_m: [f64; 3],
    pub fingertip_frame_quat_wxyz: [f64; 4],
    pub fingertip_centre_F_m: [f64; 3],
}

/// An isometry's translation and rotation (w, x, y, z) as arrays.
pub fn pose_arrays(x: &Isometry3<f64>) -> ([f64; 3], [f64; 4]) {
    let t = x.translation.vector;
    let q = x.rotation.quaternion();
    ([t.x, t.y, t.z], [q.w, q.i, q.j, q.k])
}

impl HandModel {
    /// Finger i's chain as plain data ([`ChainExport`]); `None` if there is no finger i.
    pub fn chain_export(&self, finger: usize) -> Option<ChainExport> {
        let c = self.chains.get(finger)?;
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        let bodies = (0..3)
            .map(|k| {
                let (pos_m, quat_wxyz) = pose_arrays(&c.X_prev[k]);
                let b = &c.body[k];
                let (lower_rad, upper_rad) = self.limits[3 * finger + k];
                BodyExport {
                    joint_name: self.joint_names[3 * finger + k].clone(),
                    pos_m,
                    quat_wxyz,
                    axis: v(&c.axis[k].into_inner()),
                    lower_rad,
                    upper_rad,
                    mass_kg: b.mass,
                    com_m: v(&b.com),
                    inertia_kgm2: std::array::from_fn(|r| {
                        std::array::from_fn(|s| b.inertia[(r, s)])
                    }),
                }
            })
            .collect();
        let (fingertip_frame_pos_m, fingertip_frame_quat_wxyz) = pose_arrays(&c.X_BF);
        Some(ChainExport {
            finger: self.config.fingers[finger].finger,
            bodies,
            fingertip_frame_pos_m,
            fingertip_frame_quat_wxyz,
            fingertip_centre_F_m: v(&c.p_ft_F),
        })
    }
}
