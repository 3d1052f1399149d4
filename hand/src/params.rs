//! Parsing of the shipped Allegro parameter file (`hand/data/allegro_params.json`).
//!
//! Sources, per quantity (all at real size, SI):
//! - kinematics (joint origins `xyz`/`rpy`, axes, limits, fingertip offsets): the
//!   `urdf_simlab_v4` block (identical to the MuJoCo menagerie MJCF tree);
//! - link masses and rotational inertias: the `drake_sdf_right` block (the URDF tensors
//!   are not positive definite). Distal link and fingertip are lumped, as in Drake.
//!   Drake gives diagonal tensors (its off-diagonals are < 1 % of the diagonal); they
//!   are used as the inertia about the link's centre of mass, in link axes;
//! - centres of mass: the `menagerie_compiled` block (`ipos`, mesh-derived, in the same
//!   link frames as the URDF); the lumped distal + tip CoM is the URDF-mass-weighted
//!   mean of the menagerie distal and tip CoMs. (Drake puts most CoMs at the joint,
//!   which would make gravity torques of the flexion joints unrealistically small.)

use nalgebra::Vector3;
use serde_json::Value;

use crate::{FingerName, HandError};

/// One revolute joint: fixed origin from the parent link frame, axis in the joint
/// frame, limits.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct JointData {
    pub xyz: Vector3<f64>,
    pub rpy: Vector3<f64>,
    pub axis: Vector3<f64>,
    pub lower: f64,
    pub upper: f64,
    pub name: String,
}

/// One rigid link: mass, CoM in link frame, principal inertia about the CoM (link axes).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LinkData {
    pub mass: f64,
    pub com: Vector3<f64>,
    pub inertia_diag: Vector3<f64>,
}

/// One finger: four joints, four links (link 3 includes the fingertip), tip offset.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FingerData {
    pub joints: [JointData; 4],
    pub links: [LinkData; 4],
    /// Distal link frame → fingertip sphere centre (p_ft), in the distal frame.
    pub tip_offset: Vector3<f64>,
}

/// All four fingers, in [`FingerName`] order (index, middle, ring, thumb).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct AllegroParams {
    pub fingers: [FingerData; 4],
}

impl AllegroParams {
    pub fn finger(&self, name: FingerName) -> &FingerData {
        &self.fingers[finger_slot(name)]
    }
}

pub(crate) fn finger_slot(name: FingerName) -> usize {
    match name {
        FingerName::Index => 0,
        FingerName::Middle => 1,
        FingerName::Ring => 2,
        FingerName::Thumb => 3,
    }
}

fn perr(msg: impl Into<String>) -> HandError {
    HandError::Params(msg.into())
}

fn get<'a>(v: &'a Value, key: &str, ctx: &str) -> Result<&'a Value, HandError> {
    v.get(key)
        .ok_or_else(|| perr(format!("missing key `{key}` in {ctx}")))
}

fn num(v: &Value, ctx: &str) -> Result<f64, HandError> {
    let x = match v {
        Value::Number(n) => n.as_f64(),
        Value::String(s) => s.trim().parse::<f64>().ok(),
        _ => None,
    }
    .ok_or_else(|| perr(format!("{ctx}: expected a number, got {v}")))?;
    if !x.is_finite() {
        return Err(perr(format!("{ctx}: not finite")));
    }
    Ok(x)
}

/// A URDF-style "x y z" string, or a JSON array of three numbers; `null` → `default`.
fn vec3(v: &Value, ctx: &str, default: Option<Vector3<f64>>) -> Result<Vector3<f64>, HandError> {
    match v {
        Value::Null => default.ok_or_else(|| perr(format!("{ctx}: missing vector"))),
        Value::String(s) => {
            let parts: Vec<&str> = s.split_whitespace().collect();
            if parts.len() != 3 {
                return Err(perr(format!("{ctx}: expected 3 numbers, got `{s}`")));
            }
            let mut out = Vector3::zeros();
            for (k, p) in parts.iter().enumerate() {
                out[k] = p
                    .parse::<f64>()
                    .map_err(|_| perr(format!("{ctx}: bad number `{p}`")))?;
            }
            if out.iter().all(|x| x.is_finite()) {
                Ok(out)
            } else {
                Err(perr(format!("{ctx}: not finite")))
            }
        }
        Value::Array(a) if a.len() == 3 => Ok(Vector3::new(
            num(&a[0], ctx)?,
            num(&a[1], ctx)?,
            num(&a[2], ctx)?,
        )),
        _ => Err(perr(format!("{ctx}: expected a 3-vector, got {v}"))),
    }
}

/// Parses the parameter JSON (the format of `hand/data/allegro_params.json`).
pub(crate) fn parse(json: &str) -> Result<AllegroParams, HandError> {
    let root: Value = serde_json::from_str(json).map_err(|e| perr(format!("JSON: {e}")))?;
    let urdf = get(&root, "urdf_simlab_v4", "root")?;
    let ujoints = get(urdf, "joints", "urdf_simlab_v4")?;
    let ulinks = get(urdf, "links", "urdf_simlab_v4")?;
    let men = get(
        get(&root, "menagerie_compiled", "root")?,
        "bodies",
        "menagerie_compiled",
    )?;
    let drake = get(&root, "drake_sdf_right", "root")?;
    let dmass = get(drake, "mass", "drake_sdf_right")?;
    let dinert = get(drake, "inertia_diag", "drake_sdf_right")?;

    // (first URDF joint number, menagerie prefix, drake link numbers)
    let specs: [(usize, &str, [usize; 4]); 4] = [
        (0, "ff", [0, 1, 2, 3]),
        (4, "mf", [0, 1, 2, 3]),
        (8, "rf", [0, 1, 2, 3]),
        (12, "th", [12, 13, 14, 15]),
    ];
    let men_names = ["base", "proximal", "medial", "distal"];

    let mut fingers = Vec::with_capacity(4);
    for (j0, pre, dl) in specs {
        let mut joints = Vec::with_capacity(4);
        let mut links = Vec::with_capacity(4);
        for a in 0..4 {
            let jn = format!("joint_{}.0", j0 + a);
            let ctx = format!("urdf_simlab_v4.joints.{jn}");
            let j = get(ujoints, &jn, "urdf_simlab_v4.joints")?;
            let lim = get(j, "limit", &ctx)?;
            let lower = num(get(lim, "lower", &ctx)?, &format!("{ctx}.limit.lower"))?;
            let upper = num(get(lim, "upper", &ctx)?, &format!("{ctx}.limit.upper"))?;
            if lower >= upper {
                return Err(perr(format!("{ctx}.limit: lower >= upper")));
            }
            let axis = vec3(get(j, "axis", &ctx)?, &format!("{ctx}.axis"), None)?;
            if axis.norm() < 1e-9 {
                return Err(perr(format!("{ctx}.axis: zero")));
            }
            joints.push(JointData {
                xyz: vec3(
                    get(j, "xyz", &ctx)?,
                    &format!("{ctx}.xyz"),
                    Some(Vector3::zeros()),
                )?,
                rpy: vec3(
                    j.get("rpy").unwrap_or(&Value::Null),
                    &format!("{ctx}.rpy"),
                    Some(Vector3::zeros()),
                )?,
                axis: axis.normalize(),
                lower,
                upper,
                name: jn,
            });

            // mass and inertia: Drake
            let dname = format!("link_{}", dl[a]);
            let mkey = if a == 3 {
                format!("{dname}(+tip)")
            } else {
                dname.clone()
            };
            let mass = num(
                get(dmass, &mkey, "drake_sdf_right.mass")?,
                &format!("drake_sdf_right.mass.{mkey}"),
            )?;
            let inertia_diag = vec3(
                get(dinert, &dname, "drake_sdf_right.inertia_diag")?,
                &format!("drake_sdf_right.inertia_diag.{dname}"),
                None,
            )?;
            // centre of mass: menagerie ipos
            let bname = format!("{pre}_{}", men_names[a]);
            let body = get(men, &bname, "menagerie_compiled.bodies")?;
            let mut com = vec3(
                get(body, "ipos", &bname)?,
                &format!("menagerie_compiled.bodies.{bname}.ipos"),
                None,
            )?;
            if a == 3 {
                // lump the tip: weights are the URDF masses of link_k.0 and link_k.0_tip
                let tname = format!("{pre}_tip");
                let tbody = get(men, &tname, "menagerie_compiled.bodies")?;
                let tcom = vec3(
                    get(tbody, "ipos", &tname)?,
                    &format!("menagerie_compiled.bodies.{tname}.ipos"),
                    None,
                )?;
                let ln = format!("link_{}.0", j0 + 3);
                let tn = format!("link_{}.0_tip", j0 + 3);
                let md = num(get(get(ulinks, &ln, "urdf links")?, "mass", &ln)?, &ln)?;
                let mt = num(get(get(ulinks, &tn, "urdf links")?, "mass", &tn)?, &tn)?;
                com = (com * md + tcom * mt) / (md + mt);
            }
            if mass <= 0.0 || inertia_diag.iter().any(|&x| x <= 0.0) {
                return Err(perr(format!(
                    "link {dname}: mass and inertia must be positive"
                )));
            }
            let d = inertia_diag;
            if d[0] + d[1] < d[2] || d[1] + d[2] < d[0] || d[0] + d[2] < d[1] {
                return Err(perr(format!(
                    "link {dname}: inertia violates the triangle inequality"
                )));
            }
            links.push(LinkData {
                mass,
                com,
                inertia_diag,
            });
        }
        let tn = format!("joint_{}.0_tip", j0 + 3);
        let tj = get(ujoints, &tn, "urdf_simlab_v4.joints")?;
        let tip_offset = vec3(
            get(tj, "xyz", &tn)?,
            &format!("urdf_simlab_v4.joints.{tn}.xyz"),
            None,
        )?;
        fingers.push(FingerData {
            joints: joints.try_into().expect("four joints"),
            links: links.try_into().expect("four links"),
            tip_offset,
        });
    }
    Ok(AllegroParams {
        fingers: fingers.try_into().expect("four fingers"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_params_parse_with_expected_values() {
        let p = parse(crate::ALLEGRO_PARAMS_JSON).unwrap();
        let idx = p.finger(FingerName::Index);
        assert_eq!(idx.joints[0].name, "joint_0.0");
        assert_eq!(idx.joints[0].xyz, Vector3::new(0.0, 0.0435, -0.001542));
        assert_eq!(idx.joints[0].rpy, Vector3::new(-0.08726646255, 0.0, 0.0));
        assert_eq!(idx.joints[0].axis, Vector3::z());
        assert_eq!(idx.joints[1].axis, Vector3::y());
        assert_eq!((idx.joints[3].lower, idx.joints[3].upper), (-0.227, 1.618));
        assert_eq!(idx.tip_offset, Vector3::new(0.0, 0.0, 0.0267));
        let masses: Vec<f64> = idx.links.iter().map(|l| l.mass).collect();
        assert_eq!(masses, [0.0119, 0.065, 0.0355, 0.0264]);
        // lumped distal + tip CoM lies between the two
        let c3 = idx.links[3].com.z;
        assert!(c3 > 0.00725 && c3 < 0.02654);
        let th = p.finger(FingerName::Thumb);
        assert_eq!(th.joints[0].axis, -Vector3::x());
        assert_eq!(th.joints[1].xyz, Vector3::new(-0.027, 0.005, 0.0399));
        assert_eq!(th.tip_offset, Vector3::new(0.0, 0.0, 0.0423));
        assert_eq!(th.links[3].mass, 0.0556);
        assert_eq!(
            th.links[3].inertia_diag,
            Vector3::new(7.054e-05, 6.564e-05, 1.954e-05)
        );
        // ring is index mirrored
        let ring = p.finger(FingerName::Ring);
        assert_eq!(ring.joints[0].xyz, Vector3::new(0.0, -0.0435, -0.001542));
        assert_eq!(ring.joints[0].rpy.x, 0.08726646255);
    }

    /// The URDF joint origins equal the MJCF (menagerie) body positions: both sources
    /// describe the same kinematic tree.
    #[test]
    fn urdf_and_mjcf_trees_agree() {
        let v: Value = serde_json::from_str(crate::ALLEGRO_PARAMS_JSON).unwrap();
        let p = parse(crate::ALLEGRO_PARAMS_JSON).unwrap();
        let names = ["base", "proximal", "medial", "distal"];
        for (f, pre) in p.fingers.iter().zip(["ff", "mf", "rf", "th"]) {
            for a in 0..4 {
                let b = &v["menagerie_compiled"]["bodies"][format!("{pre}_{}", names[a])];
                let pos = vec3(&b["pos"], "pos", None).unwrap();
                assert!((pos - f.joints[a].xyz).norm() < 1e-12, "{pre} {a}");
                let q = b["quat"].as_array().unwrap();
                let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                    q[0].as_f64().unwrap(),
                    q[1].as_f64().unwrap(),
                    q[2].as_f64().unwrap(),
                    q[3].as_f64().unwrap(),
                ));
                let r = f.joints[a].rpy;
                let u = nalgebra::UnitQuaternion::from_euler_angles(r.x, r.y, r.z);
                assert!(q.angle_to(&u) < 1e-5, "{pre} {a}: {}", q.angle_to(&u));
            }
        }
    }

    #[test]
    fn missing_or_bad_fields_are_named() {
        let mut v: Value = serde_json::from_str(crate::ALLEGRO_PARAMS_JSON).unwrap();
        v["drake_sdf_right"]["mass"]
            .as_object_mut()
            .unwrap()
            .remove("link_13");
        let e = parse(&v.to_string()).unwrap_err();
        assert!(
            matches!(&e, HandError::Params(s) if s.contains("link_13")),
            "{e}"
        );
        let mut v: Value = serde_json::from_str(crate::ALLEGRO_PARAMS_JSON).unwrap();
        v["urdf_simlab_v4"]["joints"]["joint_5.0"]["xyz"] = Value::String("0 0 x".into());
        let e = parse(&v.to_string()).unwrap_err();
        assert!(
            matches!(&e, HandError::Params(s) if s.contains("joint_5.0")),
            "{e}"
        );
    }
}
