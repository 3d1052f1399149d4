//! The joint-mapping file (TOML): which Allegro joint and tactile finger each
//! joint and contact of the controller is, how the others are held, and how
//! torques become duty. Used by the HIL runner (`grasp-runner hil`, which reads
//! it from a file) and by the controller and plant FMUs' CAN bus terminals
//! (which take its text as the `bus_joint_map` parameter). No I/O.
//!
//! The controller FMU knows m actuated joints and n contacts (m = 9, n = 3 for
//! the paper's index, middle, thumb); the Allegro bus carries 16 joints (bus
//! order: index 0–3, middle 4–7, ring 8–11, thumb 12–15) and 4 tactile
//! fingers. The mapping file says which hand joint each FMU joint is, which
//! finger's tactile frames each FMU contact is, at which angle every other
//! joint is held (a joint PD, gains in the file) and how torques become duty.
//! Everything is checked when the file is loaded, before the bus is touched.
//!
//! ```toml
//! fmu_joints   = [0, 1, 2, 4, 5, 6, 12, 13, 14]   # FMU joint k -> hand joint
//! fmu_contacts = [0, 1, 3]                         # FMU contact i -> tactile finger
//!
//! [scale]            # FMU model / real hand (the bus always carries real-hand values)
//! length = 1.0       # p_fc(FMU) = length * p_fc(tactile frame)
//! mass = 1.0         # the controller's hand-model link-mass scale (`mass_scale`)
//! torque = 1.0       # tau(bus, N m) = tau(FMU) / torque
//!
//! [torque]           # allegro-can TorqueMap, bus N m
//! duty_per_nm = 1200.0
//! max_nm = [0.7, ...]          # 16 values, <= 0.7 (optional, default 0.7)
//! duty_limit = [375, ...]      # 16 values, <= 1200 (optional, default the driver's table)
//!
//! [locked]           # the joints the FMU does not drive, held by a joint PD (bus N m)
//! kp_nm_per_rad = 0.6
//! kd_nms_per_rad = 0.02
//! joints = [{ joint = 3, angle_deg = 45.0 }, ...]   # per-joint kp/kd optional
//!
//! [gravity]          # optional: fixed mount, unit gravity direction in the palm frame
//! n_g_palm = [0.0, 0.0, -1.0]
//!
//! [session]          # optional
//! max_step_rad = 0.2       # plausibility gate per position frame (0 = off)
//! require_tactile = true   # no torque before the first complete tactile sample
//! ```

use serde::Deserialize;

use crate::scaling::{DRIVER_DUTY_LIMITS, DUTY_PER_NM_V4, MAX_TORQUE_NM, TorqueMap};

/// Why a joint-mapping text was refused; the message says which key and why
/// (it starts with `joint map: `).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("joint map: {0}")]
pub struct JointMapError(pub String);

type Result<T> = std::result::Result<T, JointMapError>;

/// Number of joints on the bus.
pub const HAND_JOINTS: usize = 16;
/// Number of tactile fingers on the bus.
pub const TACTILE_FINGERS: usize = 4;
/// Encoder range of the v4 hand [deg].
pub const ANGLE_LIMIT_DEG: f64 = 166.6;
/// Accepted `torque.duty_per_nm`: the v4 driver uses 1200 (800 for 8 V supplies);
/// a table more than 2x off either is a wrong file, not a different hand.
pub const DUTY_PER_NM_RANGE: (f64, f64) = (100.0, 2400.0);
/// Accepted `scale.length` and `scale.mass` (FMU model / real hand).
pub const LENGTH_MASS_SCALE_RANGE: (f64, f64) = (1e-2, 1e2);
/// Accepted `scale.torque` (about mass x length: 1e-4 ..= 1e4).
pub const TORQUE_SCALE_RANGE: (f64, f64) = (1e-4, 1e4);
/// Largest locked-joint (and `builtin:hold`, in bus units) stiffness [N m/rad]:
/// 20 N m/rad reaches the 0.7 N m cap at 2 degrees.
pub const MAX_KP_NM_PER_RAD: f64 = 20.0;
/// Largest locked-joint (and `builtin:hold`, in bus units) damping [N m s/rad].
pub const MAX_KD_NMS_PER_RAD: f64 = 1.0;
/// Largest `session.max_step_rad` [rad] (half a turn; 0 turns the gate off).
pub const MAX_STEP_RAD_LIMIT: f64 = std::f64::consts::PI;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    #[allow(dead_code)]
    description: String,
    fmu_joints: Vec<usize>,
    fmu_contacts: Vec<usize>,
    #[serde(default)]
    scale: ScaleSection,
    #[serde(default)]
    torque: TorqueSection,
    locked: LockedSection,
    gravity: Option<GravitySection>,
    #[serde(default)]
    session: SessionSection,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScaleSection {
    #[serde(default = "one")]
    length: f64,
    #[serde(default = "one")]
    mass: f64,
    #[serde(default = "one")]
    torque: f64,
}

impl Default for ScaleSection {
    fn default() -> Self {
        Self {
            length: 1.0,
            mass: 1.0,
            torque: 1.0,
        }
    }
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TorqueSection {
    #[serde(default = "duty_per_nm")]
    duty_per_nm: f64,
    max_nm: Option<Vec<f64>>,
    duty_limit: Option<Vec<i64>>,
}

fn duty_per_nm() -> f64 {
    DUTY_PER_NM_V4
}

impl Default for TorqueSection {
    fn default() -> Self {
        Self {
            duty_per_nm: DUTY_PER_NM_V4,
            max_nm: None,
            duty_limit: None,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LockedSection {
    kp_nm_per_rad: f64,
    kd_nms_per_rad: f64,
    joints: Vec<LockedEntry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LockedEntry {
    joint: usize,
    angle_deg: f64,
    kp_nm_per_rad: Option<f64>,
    kd_nms_per_rad: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GravitySection {
    n_g_palm: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SessionSection {
    #[serde(default = "max_step")]
    max_step_rad: f64,
    #[serde(default = "yes")]
    require_tactile: bool,
}

fn max_step() -> f64 {
    0.2
}

fn yes() -> bool {
    true
}

impl Default for SessionSection {
    fn default() -> Self {
        Self {
            max_step_rad: max_step(),
            require_tactile: true,
        }
    }
}

/// A joint the FMU does not drive, held at `angle_rad` by a PD.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LockedJoint {
    /// Hand joint 0..16 (bus order).
    pub joint: usize,
    pub angle_rad: f64,
    /// Bus N m per rad.
    pub kp: f64,
    /// Bus N m s per rad.
    pub kd: f64,
}

/// A validated joint-mapping file.
#[derive(Debug, Clone, PartialEq)]
pub struct JointMap {
    /// FMU joint k is hand joint `fmu_joints[k]`.
    pub fmu_joints: Vec<usize>,
    /// FMU contact i is tactile finger `fmu_contacts[i]` (0 index .. 3 thumb).
    pub fmu_contacts: Vec<usize>,
    /// FMU lengths / real-hand lengths (p_fc on the bus is real-hand sized).
    pub length_scale: f64,
    /// Link-mass scale of the hand behind the bus (the controller's `mass_scale`).
    pub mass_scale: f64,
    /// FMU torques / bus torques.
    pub torque_scale: f64,
    /// Clamps in N m and duty (bus units).
    pub torque: TorqueMap,
    pub locked: Vec<LockedJoint>,
    /// Unit gravity direction in the palm frame, if the file gives it.
    pub n_g: Option<[f64; 3]>,
    /// Plausibility gate of the cycle assembler (None = off).
    pub max_step_rad: Option<f64>,
    pub require_tactile: bool,
}

fn bad(what: impl Into<String>) -> JointMapError {
    JointMapError(what.into())
}

fn finite_nonneg(name: &str, x: f64) -> Result<f64> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(bad(format!("{name} must be finite and >= 0, got {x}")))
    }
}

fn in_range(name: &str, x: f64, (lo, hi): (f64, f64)) -> Result<f64> {
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(bad(format!(
            "{name} must be in [{lo:e}, {hi:e}], got {x:e}"
        )))
    }
}

fn gain(name: &str, x: f64, max: f64) -> Result<f64> {
    let x = finite_nonneg(name, x)?;
    if x > max {
        return Err(bad(format!("{name} must be <= {max}, got {x:e}")));
    }
    Ok(x)
}

fn unit(name: &str, v: [f64; 3]) -> std::result::Result<[f64; 3], String> {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if v.iter().all(|x| x.is_finite()) && n > 1e-9 {
        Ok(v.map(|x| x / n))
    } else {
        Err(format!(
            "{name} must be a finite non-zero vector, got {v:?}"
        ))
    }
}

impl JointMap {
    /// Parse and validate the TOML text.
    pub fn from_toml(text: &str) -> Result<Self> {
        let f: File = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        let mut owner: [Option<&'static str>; HAND_JOINTS] = [None; HAND_JOINTS];
        if f.fmu_joints.is_empty() {
            return Err(bad("fmu_joints is empty"));
        }
        for &j in &f.fmu_joints {
            let slot = owner
                .get_mut(j)
                .ok_or_else(|| bad(format!("fmu_joints: hand joint {j} out of range 0..16")))?;
            if slot.is_some() {
                return Err(bad(format!("fmu_joints: hand joint {j} listed twice")));
            }
            *slot = Some("fmu_joints");
        }
        let mut locked = Vec::with_capacity(f.locked.joints.len());
        let kp0 = gain(
            "locked.kp_nm_per_rad",
            f.locked.kp_nm_per_rad,
            MAX_KP_NM_PER_RAD,
        )?;
        let kd0 = gain(
            "locked.kd_nms_per_rad",
            f.locked.kd_nms_per_rad,
            MAX_KD_NMS_PER_RAD,
        )?;
        for e in &f.locked.joints {
            let slot = owner.get_mut(e.joint).ok_or_else(|| {
                bad(format!(
                    "locked.joints: hand joint {} out of range 0..16",
                    e.joint
                ))
            })?;
            if let Some(by) = slot {
                return Err(bad(format!(
                    "locked.joints: hand joint {} is already in {by}",
                    e.joint
                )));
            }
            *slot = Some("locked.joints");
            if !(e.angle_deg.is_finite() && e.angle_deg.abs() <= ANGLE_LIMIT_DEG) {
                return Err(bad(format!(
                    "locked.joints: joint {} angle_deg {} outside ±{ANGLE_LIMIT_DEG}",
                    e.joint, e.angle_deg
                )));
            }
            locked.push(LockedJoint {
                joint: e.joint,
                angle_rad: e.angle_deg.to_radians(),
                kp: gain(
                    "locked kp_nm_per_rad",
                    e.kp_nm_per_rad.unwrap_or(kp0),
                    MAX_KP_NM_PER_RAD,
                )?,
                kd: gain(
                    "locked kd_nms_per_rad",
                    e.kd_nms_per_rad.unwrap_or(kd0),
                    MAX_KD_NMS_PER_RAD,
                )?,
            });
        }
        let missing: Vec<usize> = (0..HAND_JOINTS).filter(|&j| owner[j].is_none()).collect();
        if !missing.is_empty() {
            return Err(bad(format!(
                "hand joints {missing:?} are neither in fmu_joints nor locked \
                 (every joint must be driven or held)"
            )));
        }
        if f.fmu_contacts.is_empty() {
            return Err(bad("fmu_contacts is empty"));
        }
        let mut seen = [false; TACTILE_FINGERS];
        for &c in &f.fmu_contacts {
            let s = seen.get_mut(c).ok_or_else(|| {
                bad(format!(
                    "fmu_contacts: finger {c} out of range 0..4 (0 index .. 3 thumb)"
                ))
            })?;
            if *s {
                return Err(bad(format!("fmu_contacts: finger {c} listed twice")));
            }
            *s = true;
        }
        let length_scale = in_range("scale.length", f.scale.length, LENGTH_MASS_SCALE_RANGE)?;
        let mass_scale = in_range("scale.mass", f.scale.mass, LENGTH_MASS_SCALE_RANGE)?;
        let torque_scale = in_range("scale.torque", f.scale.torque, TORQUE_SCALE_RANGE)?;
        in_range(
            "torque.duty_per_nm",
            f.torque.duty_per_nm,
            DUTY_PER_NM_RANGE,
        )?;
        let max_nm = match &f.torque.max_nm {
            None => [MAX_TORQUE_NM; HAND_JOINTS],
            Some(v) => <[f64; HAND_JOINTS]>::try_from(v.as_slice())
                .map_err(|_| bad(format!("torque.max_nm needs 16 values, has {}", v.len())))?,
        };
        let duty_limit = match &f.torque.duty_limit {
            None => DRIVER_DUTY_LIMITS,
            Some(v) => {
                let a = <[i64; HAND_JOINTS]>::try_from(v.as_slice()).map_err(|_| {
                    bad(format!(
                        "torque.duty_limit needs 16 values, has {}",
                        v.len()
                    ))
                })?;
                let mut out = [0i16; HAND_JOINTS];
                for (o, x) in out.iter_mut().zip(a) {
                    *o = i16::try_from(x)
                        .map_err(|_| bad(format!("torque.duty_limit {x} out of range")))?;
                }
                out
            }
        };
        let torque = TorqueMap {
            duty_per_nm: f.torque.duty_per_nm,
            max_torque_nm: max_nm,
            duty_limit,
        };
        torque
            .validate()
            .map_err(|e| bad(format!("[torque]: {e}")))?;
        let n_g = match f.gravity {
            None => None,
            Some(g) => Some(unit("gravity.n_g_palm", g.n_g_palm).map_err(bad)?),
        };
        let ms = f.session.max_step_rad;
        if !(ms.is_finite() && (0.0..=MAX_STEP_RAD_LIMIT).contains(&ms)) {
            return Err(bad(format!(
                "session.max_step_rad must be in [0, {MAX_STEP_RAD_LIMIT}], got {ms}"
            )));
        }
        Ok(Self {
            fmu_joints: f.fmu_joints,
            fmu_contacts: f.fmu_contacts,
            length_scale,
            mass_scale,
            torque_scale,
            torque,
            locked,
            n_g,
            max_step_rad: (ms > 0.0).then_some(ms),
            require_tactile: f.session.require_tactile,
        })
    }

    /// The controller's sizes (m joints, n contacts) must match the file.
    pub fn check_sizes(&self, n_joints: usize, n_contacts: usize) -> Result<()> {
        if n_joints != self.fmu_joints.len() || n_contacts != self.fmu_contacts.len() {
            return Err(bad(format!(
                "the controller has m = {n_joints} joints and n = {n_contacts} contacts; the file maps {} and {}",
                self.fmu_joints.len(),
                self.fmu_contacts.len()
            )));
        }
        Ok(())
    }

    /// The FMU's q from the 16 hand angles.
    pub fn fmu_q(&self, q16: &[f64; HAND_JOINTS], out: &mut [f64]) {
        for (o, &j) in out.iter_mut().zip(&self.fmu_joints) {
            *o = q16[j];
        }
    }

    /// 16 bus torques [N m]: FMU joints `tau / torque_scale`, locked joints
    /// `kp (angle − q) − kd q̇`. Not clamped (the [`TorqueMap`] does that).
    pub fn hand_torques(
        &self,
        tau_fmu: &[f64],
        q16: &[f64; HAND_JOINTS],
        qd16: &[f64; HAND_JOINTS],
        out: &mut [f64; HAND_JOINTS],
    ) {
        *out = [0.0; HAND_JOINTS];
        for (&t, &j) in tau_fmu.iter().zip(&self.fmu_joints) {
            out[j] = t / self.torque_scale;
        }
        for l in &self.locked {
            out[l.joint] = l.kp * (l.angle_rad - q16[l.joint]) - l.kd * qd16[l.joint];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = include_str!("../../examples/hil/paper_sim_joint_map.toml");
    const REAL: &str = include_str!("../../examples/hil/allegro_joint_map.toml");

    #[test]
    fn shipped_files_parse() {
        for text in [PAPER, REAL] {
            let m = JointMap::from_toml(text).expect("valid");
            assert_eq!(m.fmu_joints, vec![0, 1, 2, 4, 5, 6, 12, 13, 14]);
            assert_eq!(m.fmu_contacts, vec![0, 1, 3]);
            assert_eq!(m.locked.len(), 7);
            m.check_sizes(9, 3).expect("dims");
            assert!(m.check_sizes(12, 4).is_err());
        }
        let p = JointMap::from_toml(PAPER).expect("valid");
        assert_eq!(
            (p.length_scale, p.mass_scale, p.torque_scale),
            (10.0, 10.0, 100.0)
        );
        let r = JointMap::from_toml(REAL).expect("valid");
        assert_eq!(
            (r.length_scale, r.mass_scale, r.torque_scale),
            (1.0, 1.0, 1.0)
        );
        assert_eq!(r.torque.duty_limit, DRIVER_DUTY_LIMITS);
    }

    fn replace(text: &str, from: &str, to: &str) -> String {
        assert!(text.contains(from), "{from}");
        text.replacen(from, to, 1)
    }

    #[test]
    fn rejects_bad_files() {
        let cases = [
            replace(PAPER, "fmu_joints = [0, 1, 2,", "fmu_joints = [0, 0, 2,"),
            replace(PAPER, "fmu_joints = [0, 1, 2,", "fmu_joints = [16, 1, 2,"),
            replace(
                PAPER,
                "{ joint = 3, angle_deg = 45.0 }",
                "{ joint = 2, angle_deg = 45.0 }",
            ),
            replace(PAPER, "{ joint = 3, angle_deg = 45.0 },", ""),
            replace(
                PAPER,
                "{ joint = 3, angle_deg = 45.0 }",
                "{ joint = 3, angle_deg = 200.0 }",
            ),
            replace(
                PAPER,
                "fmu_contacts = [0, 1, 3]",
                "fmu_contacts = [0, 1, 4]",
            ),
            replace(
                PAPER,
                "fmu_contacts = [0, 1, 3]",
                "fmu_contacts = [0, 1, 1]",
            ),
            replace(PAPER, "length = 10.0", "length = -1.0"),
            replace(PAPER, "kp_nm_per_rad = ", "kp_nm_per_rad = -"),
            replace(PAPER, "duty_per_nm = 1200.0", "duty_per_nm = 0.0"),
            replace(PAPER, "[locked]", "bogus = 1\n[locked]"),
            "fmu_joints = [".to_owned(),
        ];
        for (i, c) in cases.iter().enumerate() {
            let e = JointMap::from_toml(c).expect_err(&format!("case {i} accepted"));
            assert!(e.to_string().starts_with("joint map: "), "{e}");
        }
        let e = JointMap::from_toml(&replace(PAPER, "{ joint = 3, angle_deg = 45.0 },", ""))
            .expect_err("missing joint");
        assert!(e.to_string().contains("[3]"), "{e}");
    }

    /// Issue 24: `duty_per_nm = 1e300`, `scale.torque = 1e-300` and `kp = 1e308` were
    /// accepted (the only checks were finite and > 0 / >= 0).
    #[test]
    fn rejects_values_outside_the_physical_bounds() {
        let cases = [
            (
                "duty_per_nm = 1200.0",
                "duty_per_nm = 1e300",
                "torque.duty_per_nm",
            ),
            (
                "duty_per_nm = 1200.0",
                "duty_per_nm = 10.0",
                "torque.duty_per_nm",
            ),
            ("torque = 100.0", "torque = 1e-300", "scale.torque"),
            ("torque = 100.0", "torque = 1e9", "scale.torque"),
            ("length = 10.0", "length = 1e6", "scale.length"),
            ("mass = 10.0", "mass = 1e-9", "scale.mass"),
            (
                "kp_nm_per_rad = 0.6",
                "kp_nm_per_rad = 1e308",
                "kp_nm_per_rad",
            ),
            (
                "kd_nms_per_rad = ",
                "kd_nms_per_rad = 1e3 #",
                "kd_nms_per_rad",
            ),
            (
                "{ joint = 3, angle_deg = 45.0 }",
                "{ joint = 3, angle_deg = 45.0, kp_nm_per_rad = 1e308 }",
                "kp_nm_per_rad",
            ),
            (
                "[session]",
                "[session]\nmax_step_rad = 1e300",
                "max_step_rad",
            ),
        ];
        for (from, to, needle) in cases {
            let text = replace(PAPER, from, to);
            let e = JointMap::from_toml(&text).expect_err(to);
            assert!(e.to_string().contains(needle), "{to}: {e}");
        }
        // the bounds themselves are accepted
        for (from, to) in [
            ("duty_per_nm = 1200.0", "duty_per_nm = 800.0"),
            ("duty_per_nm = 1200.0", "duty_per_nm = 2400.0"),
            ("torque = 100.0", "torque = 1e4"),
            ("kp_nm_per_rad = 0.6", "kp_nm_per_rad = 20.0"),
        ] {
            JointMap::from_toml(&replace(PAPER, from, to)).expect(to);
        }
    }

    #[test]
    fn maps_joints_and_torques() {
        let m = JointMap::from_toml(PAPER).expect("valid");
        let mut q16 = [0.0; 16];
        for (j, q) in q16.iter_mut().enumerate() {
            *q = j as f64 * 0.01;
        }
        let mut q9 = [0.0; 9];
        m.fmu_q(&q16, &mut q9);
        assert_eq!(q9[6], 0.12);
        assert_eq!(q9[3], 0.04);
        let tau9: Vec<f64> = (0..9).map(|k| k as f64).collect();
        let mut out = [0.0; 16];
        let qd = [0.0; 16];
        m.hand_torques(&tau9, &q16, &qd, &mut out);
        assert_eq!(out[12], 6.0 / 100.0);
        assert_eq!(out[5], 4.0 / 100.0);
        let l3 = m.locked.iter().find(|l| l.joint == 3).expect("j3");
        assert!((out[3] - l3.kp * (45f64.to_radians() - 0.03)).abs() < 1e-12);
    }
}
