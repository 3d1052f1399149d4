//! The page's data ([`PageData`]) from a recording, one step per function: the
//! time column ([`checked_time`]), the hand ([`hand_of`]), the recorded signals
//! ([`Signals::read`]), the up direction ([`up_direction`]), the pyramid (17)
//! ([`pyramid_of`]), the 3D frames kept ([`frame_ticks`]), the gaps
//! ([`gaps_per_tick`]), the 3D frames themselves ([`frames_of`]), the force scale
//! ([`force_scale`]), the object and the view ([`object_and_view`]), the curves
//! ([`curves_of`]) and the subtitle ([`subtitle_of`]). Every note goes to `notes`
//! in the order the page shows them.

use blind_grasp::friction::{effective_friction, linearised_friction};
use blind_grasp::geometry::{TangentRule, contact_frame_on};
use grasp_hil::map::{HAND_JOINTS, JointMap};
use grasp_law::{LawKind, fmu_value};
use grasp_master::Result;
use grasp_master::record::Recording;
use hand_model::{HandConfig, HandModel};
use hand_object_plant::ScenarioFile;
use hand_object_plant::scenario::ObjectSection;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use crate::{
    Beta, Curves, Frames, Gaps, MAX_CURVE_POINTS, MAX_EVENT_FRAMES, Meta, ObjectJson,
    POINTS_PER_FINGER, PageData, PyramidJson, ReplayOptions, array, bad, beta_json, finite_row,
    plant_contact_frame, push3, r5,
};

/// Columns of the recording, one `Vec` per element (`None`: not recorded).
type Columns = Option<Vec<Vec<f64>>>;

/// The page's data for `rec` drawn with `opts`.
pub(crate) fn page_data(rec: &Recording, opts: &ReplayOptions) -> Result<PageData> {
    let mut notes = Vec::new();
    let time = checked_time(rec)?;
    let n = time.len();
    let hand = hand_of(rec, opts)?;
    let nf = hand.model.n_fingers();
    let nc = nf;
    let mu = opts.mu.unwrap_or(hand.scen.contact.mu);
    if !(mu.is_finite() && mu > 0.0) {
        return Err(bad(format!("mu must be finite and > 0, got {mu}")));
    }
    let sig = Signals::read(rec, nc)?;
    sig.note_missing(&mut notes);
    let up = up_direction(&sig, hand.map.as_ref(), n, &mut notes);
    let pyramid = pyramid_of(opts, &sig, &mut notes);
    let (stride, ticks) = frame_ticks(n, opts.max_frames, &sig, nc);
    let (gaps, gap_of_tick) = gaps_per_tick(&hand.q, &sig, n);
    let radius = hand.model.fingertip_radius();
    let (fr, mut fmags) = frames_of(&hand, &sig, opts, &time, &ticks, &gap_of_tick);
    note_gaps(&gaps, &gap_of_tick, &time, &mut notes);
    let (f95, force_scale) = force_scale(&mut fmags, radius);
    let (object, view_dir) = object_and_view(&hand.scen, &sig, up);
    let curves = curves_of(&time, &sig, &mut notes);
    let subtitle = subtitle_of(opts, pyramid.as_ref(), mu, &hand.scen, &time, stride);
    let title = opts.title.clone().unwrap_or_else(|| {
        format!(
            "Replay: {}",
            opts.source.clone().unwrap_or_else(|| "recording".into())
        )
    });
    Ok(PageData {
        version: 1,
        meta: Meta {
            title,
            subtitle,
            n_fingers: nf,
            n_contacts: if sig.p_fc.is_some() { nc } else { 0 },
            points_per_finger: POINTS_PER_FINGER,
            fingertip_radius: radius,
            length_ref: hand.hc.length_scale,
            up: [up.x, up.y, up.z],
            view_dir: [view_dir.x, view_dir.y, view_dir.z],
            object,
            mu,
            force_scale_m_per_n: force_scale,
            cone_height_n: f95,
            has_planned: sig.planned.is_some(),
            pyramid,
            n_ticks: n,
            stride,
        },
        frames: fr,
        curves,
        notes,
        gap_reasons: gaps.reasons,
    })
}

/// The `time` column: present, not empty, finite and increasing.
fn checked_time(rec: &Recording) -> Result<Vec<f64>> {
    let time = rec
        .column("time")
        .ok_or_else(|| bad("the recording has no `time` column"))?;
    let n = time.len();
    if n == 0 {
        return Err(bad("the recording has no rows"));
    }
    for k in 0..n {
        if !time[k].is_finite() {
            return Err(bad(format!("time is not finite in row {}", k + 1)));
        }
        if k > 0 && time[k] <= time[k - 1] {
            return Err(bad(format!(
                "time does not increase at row {} ({} after {})",
                k + 1,
                time[k],
                time[k - 1]
            )));
        }
    }
    Ok(time)
}

fn load_scenario(name: &str) -> Result<ScenarioFile> {
    crate::scenario::load_scenario(name).map_err(|e| bad(format!("--scenario: {e}")))
}

/// The hand drawn: the scenario (or the joint map's length scale), its model and
/// the joint angles per tick.
struct DrawnHand {
    scen: ScenarioFile,
    map: Option<JointMap>,
    hc: HandConfig,
    model: HandModel,
    /// q by joint, one value per tick.
    q: Vec<Vec<f64>>,
}

/// Hand: scenario (or joint map) → model; joint angles (`plant.q`, or a HIL
/// recording's `hand.q` through the joint map).
fn hand_of(rec: &Recording, opts: &ReplayOptions) -> Result<DrawnHand> {
    let scen = load_scenario(&opts.scenario)?;
    let map = match &opts.joint_map {
        Some(p) => {
            let text = grasp_master::input::read_text_checked(
                p,
                "--joint-map",
                grasp_master::input::MAX_SMALL_INPUT_BYTES,
            )?;
            Some(
                JointMap::from_toml(&text)
                    .map_err(|e| bad(format!("--joint-map {}: {e}", p.display())))?,
            )
        }
        None => None,
    };
    let mut hc: HandConfig = scen.hand_config();
    if let Some(m) = &map {
        hc.length_scale = m.length_scale;
    }
    let model = HandModel::allegro(&hc).map_err(|e| bad(format!("hand model: {e}")))?;
    let m = model.n_joints();
    let q: Vec<Vec<f64>> = match array(rec, "plant.q", m)? {
        Some(q) => q,
        None => match (&map, array(rec, "hand.q", HAND_JOINTS)?) {
            (Some(jm), Some(q16)) => {
                if jm.fmu_joints.len() != m {
                    return Err(bad(format!(
                        "the joint map drives {} joints, the hand model has {m}",
                        jm.fmu_joints.len()
                    )));
                }
                jm.fmu_joints.iter().map(|&j| q16[j].clone()).collect()
            }
            (None, Some(_)) => {
                return Err(bad(
                    "the recording has hand.q[0..16] (a HIL recording) but no joint map: pass --joint-map FILE",
                ));
            }
            _ => {
                return Err(bad(format!(
                    "the recording has no joint angles (columns plant.q[0..{m}] or hand.q[0..{HAND_JOINTS}])"
                )));
            }
        },
    };
    Ok(DrawnHand {
        scen,
        map,
        hc,
        model,
        q,
    })
}

/// The recorded signals the page draws, each checked for its size.
struct Signals {
    n_g: Columns,
    obj_pos: Columns,
    obj_quat: Columns,
    p_fc: Columns,
    valid: Columns,
    force: Columns,
    beta: Columns,
    planned: Columns,
    err: Columns,
}

impl Signals {
    fn read(rec: &Recording, nc: usize) -> Result<Self> {
        Ok(Self {
            n_g: array(rec, "plant.n_g", 3)?,
            obj_pos: array(rec, "plant.object_position", 3)?,
            obj_quat: array(rec, "plant.object_orientation", 4)?,
            p_fc: array(rec, "plant.p_fc", 3 * nc)?,
            valid: array(rec, "plant.contact_valid", nc)?,
            force: array(rec, "plant.contact_force", 3 * nc)?,
            beta: array(rec, "plant.required_friction", nc)?,
            planned: array(rec, "controller.planned_contact_forces", 3 * nc)?,
            err: array(rec, "controller.task_error", 6)?,
        })
    }

    fn has_object(&self) -> bool {
        self.obj_pos.is_some() && self.obj_quat.is_some()
    }

    /// One note per signal the page would draw that the recording lacks.
    fn note_missing(&self, notes: &mut Vec<String>) {
        for (have, what) in [
            (
                self.has_object(),
                "object pose (plant.object_position, plant.object_orientation): no object drawn",
            ),
            (
                self.p_fc.is_some(),
                "contact points (plant.p_fc): no contacts drawn",
            ),
            (
                self.force.is_some(),
                "contact forces (plant.contact_force): no force arrows",
            ),
            (
                self.beta.is_some(),
                "required friction (plant.required_friction): no β curves or colours",
            ),
            (
                self.err.is_some(),
                "task error (controller.task_error): no error curves",
            ),
        ] {
            if !have {
                notes.push(format!("not in this recording: {what}"));
            }
        }
    }
}

/// Up: −n_g (first finite sample), else the joint map's, else the scenario's paper +z.
fn up_direction(
    sig: &Signals,
    map: Option<&JointMap>,
    n: usize,
    notes: &mut Vec<String>,
) -> Vector3<f64> {
    sig.n_g
        .as_ref()
        .and_then(|g| (0..n).find_map(|k| finite_row(g, k)))
        .map(|g| -Vector3::new(g[0], g[1], g[2]))
        .or_else(|| map.and_then(|m| m.n_g).map(|g| -Vector3::from(g)))
        .filter(|v| v.norm() > 1e-9)
        .map(|v| v.normalize())
        .unwrap_or_else(|| {
            notes.push("no gravity direction recorded: P's +z drawn up".into());
            Vector3::z()
        })
}

/// The law's pyramid (17): μ' of the effective cone and ε (0 for the gfo law);
/// none for the centroid law or an unknown law.
fn pyramid_of(opts: &ReplayOptions, sig: &Signals, notes: &mut Vec<String>) -> Option<PyramidJson> {
    let law = opts.law;
    let pyramid = match law {
        Some(LawKind::ConventionalGfo | LawKind::Proposed) => {
            let eps = if law == Some(LawKind::ConventionalGfo) {
                0.0
            } else {
                opts.epsilon.unwrap_or(0.3)
            };
            effective_friction(opts.mu_hat, opts.rolling_angle)
                .map(linearised_friction)
                .map(|mp| PyramidJson {
                    mu_prime: mp,
                    epsilon: eps,
                })
        }
        _ => None,
    };
    if sig.planned.is_some() && law.is_none() {
        notes
            .push("law unknown (pass --law): planned forces drawn, the pyramid (17) is not".into());
    }
    pyramid
}

/// The ticks drawn in 3D: every `stride`-th (at most `max_frames`), plus the first
/// tick of every tension episode (f_n < 0), so a decimated page still shows it.
fn frame_ticks(n: usize, max_frames: usize, sig: &Signals, nc: usize) -> (usize, Vec<usize>) {
    let stride = n.div_ceil(max_frames.max(1)).max(1);
    let mut ticks: Vec<usize> = (0..n).step_by(stride).collect();
    if let Some(f) = &sig.force {
        let tense = |k: usize| (0..nc).any(|i| f[3 * i + 2][k] < 0.0);
        ticks.extend(
            (0..n)
                .filter(|&k| tense(k) && (k == 0 || !tense(k - 1)))
                .take(MAX_EVENT_FRAMES),
        );
        ticks.sort_unstable();
        ticks.dedup();
    }
    (stride, ticks)
}

/// The gap of every tick (0: none, k: `gaps.reasons[k - 1]`), over every tick so a
/// decimated frame still marks a gap in its window.
fn gaps_per_tick(q: &[Vec<f64>], sig: &Signals, n: usize) -> (Gaps, Vec<usize>) {
    let mut gaps = Gaps {
        reasons: Vec::new(),
    };
    let mut gap_of_tick = vec![0usize; n];
    let gap_checks: [(&Columns, &str); 6] = [
        (&sig.obj_pos, "object position not finite (object hidden)"),
        (
            &sig.obj_quat,
            "object orientation not finite (object hidden)",
        ),
        (&sig.p_fc, "contact point not finite (contact hidden)"),
        (&sig.force, "contact force not finite (arrow hidden)"),
        (&sig.planned, "planned force not finite (arrow hidden)"),
        (&sig.err, "task error not finite (curve broken)"),
    ];
    for k in 0..n {
        if q.iter().any(|c| !c[k].is_finite()) {
            gap_of_tick[k] = gaps.id("joint angles not finite (hand hidden)");
            continue;
        }
        for (cols, why) in gap_checks {
            if let Some(c) = cols
                && c.iter().any(|c| c[k].is_nan() || c[k].is_infinite())
            {
                gap_of_tick[k] = gaps.id(why);
                break;
            }
        }
        if gap_of_tick[k] == 0
            && let Some(b) = &sig.beta
            && b.iter().any(|c| c[k].is_nan())
        {
            gap_of_tick[k] = gaps.id("required friction is NaN");
        }
    }
    (gaps, gap_of_tick)
}

/// The 3D frames at `ticks`: the hand's links from forward kinematics, the object
/// pose, per contact the point and normal in P, the valid flag, the measured force
/// rotated into P, β and the planned force with its tangent. Also returns |f| of
/// every force drawn (for the drawing scale).
fn frames_of(
    hand: &DrawnHand,
    sig: &Signals,
    opts: &ReplayOptions,
    time: &[f64],
    ticks: &[usize],
    gap_of_tick: &[usize],
) -> (Frames, Vec<f64>) {
    let n = time.len();
    let model = &hand.model;
    let nf = model.n_fingers();
    let nc = nf;
    let has_object = sig.has_object();
    let (obj_pos, obj_quat, p_fc, valid, force, beta, planned) = (
        &sig.obj_pos,
        &sig.obj_quat,
        &sig.p_fc,
        &sig.valid,
        &sig.force,
        &sig.beta,
        &sig.planned,
    );
    let mut fr = Frames {
        obj_pos: has_object.then(Vec::new),
        obj_quat: has_object.then(Vec::new),
        pc: p_fc.as_ref().map(|_| Vec::new()),
        normal: p_fc.as_ref().map(|_| Vec::new()),
        valid: valid.as_ref().map(|_| Vec::new()),
        force: (force.is_some() && p_fc.is_some() && has_object).then(Vec::new),
        f_n: force.as_ref().map(|_| Vec::new()),
        beta: beta.as_ref().map(|_| Vec::new()),
        planned: (planned.is_some() && p_fc.is_some()).then(Vec::new),
        tx: (planned.is_some() && p_fc.is_some()).then(Vec::new),
        ..Frames::default()
    };
    let mut ws = model.workspace();
    let rule = TangentRule {
        rotation_rad: opts.tangent_rotation,
        reference: opts.tangent_reference,
        ..TangentRule::default()
    };
    let mut p_t: Vec<Vector3<f64>> = Vec::with_capacity(nf);
    let radius = model.fingertip_radius();
    let mut fmags: Vec<f64> = Vec::new();
    for (fi, &k) in ticks.iter().enumerate() {
        fr.t.push(r5(time[k]).unwrap_or(time[k]));
        let end = ticks.get(fi + 1).copied().unwrap_or(n);
        fr.gap.push(
            (k..end)
                .map(|j| gap_of_tick[j])
                .find(|g| *g != 0)
                .unwrap_or(0),
        );
        let qk: Vec<f64> = hand.q.iter().map(|c| c[k]).collect();
        let fk_ok = model.forward_kinematics(&qk, &mut ws).is_ok();
        for f in 0..nf {
            match (fk_ok, ws.joint_origins_P(f)) {
                (true, Some(o)) => {
                    let fr_f = &ws.frames[f];
                    for p in o {
                        push3(&mut fr.links, Some(p));
                    }
                    push3(&mut fr.links, Some(fr_f.X_PF.translation.vector));
                    push3(&mut fr.links, Some(fr_f.p_t_P));
                }
                _ => {
                    for _ in 0..POINTS_PER_FINGER {
                        push3(&mut fr.links, None);
                    }
                }
            }
        }
        // this frame's reference axes of the controller's tangent rule (task_normal:
        // the task frame's rho_z, rho_y of the fingertip centres; none if undefined)
        let axes = if fk_ok {
            p_t.clear();
            p_t.extend(ws.frames.iter().take(nf).map(|f| f.p_t_P));
            rule.axes_of(&p_t).ok()
        } else {
            None
        };
        let mut r_po: Option<Matrix3<f64>> = None;
        if let (Some(op), Some(oq), Some(vp), Some(vq)) =
            (obj_pos, obj_quat, fr.obj_pos.as_mut(), fr.obj_quat.as_mut())
        {
            for c in op {
                vp.push(r5(c[k]));
            }
            let qv: Vec<f64> = oq.iter().map(|c| c[k]).collect();
            let qn = qv.iter().map(|x| x * x).sum::<f64>().sqrt();
            if qv.iter().all(|x| x.is_finite()) && qn > 1e-9 {
                let uq =
                    UnitQuaternion::from_quaternion(Quaternion::new(qv[0], qv[1], qv[2], qv[3]));
                r_po = Some(*uq.to_rotation_matrix().matrix());
                vq.extend(qv.iter().map(|x| r5(*x)));
            } else {
                vq.extend([None; 4]);
            }
        }
        for i in 0..nc {
            // Contact point and normal in P.
            let pc_n = if fk_ok {
                p_fc.as_ref().and_then(|pf| {
                    let p = Vector3::new(pf[3 * i][k], pf[3 * i + 1][k], pf[3 * i + 2][k]);
                    if !p.iter().all(|x| x.is_finite()) {
                        return None;
                    }
                    let fr_f = &ws.frames[i];
                    let pc = fr_f.X_PF.transform_point(&p.into()).coords;
                    let d = pc - fr_f.p_t_P;
                    (d.norm() > 1e-12).then(|| (pc, d.normalize(), fr_f.p_t_P))
                })
            } else {
                None
            };
            if let Some(v) = fr.pc.as_mut() {
                push3(v, pc_n.map(|x| x.0));
            }
            if let Some(v) = fr.normal.as_mut() {
                push3(v, pc_n.map(|x| x.1));
            }
            if let (Some(v), Some(c)) = (fr.valid.as_mut(), valid) {
                v.push(r5(c[i][k]));
            }
            let f_c = force
                .as_ref()
                .map(|f| Vector3::new(f[3 * i][k], f[3 * i + 1][k], f[3 * i + 2][k]));
            if let (Some(v), Some(fc)) = (fr.f_n.as_mut(), f_c) {
                v.push(r5(fc.z));
            }
            if let Some(v) = fr.force.as_mut() {
                let fp = match (pc_n, f_c, r_po) {
                    (Some((_, nrm, _)), Some(fc), Some(r)) => {
                        plant_contact_frame(&nrm, &r).map(|rpc| rpc * fc)
                    }
                    _ => None,
                };
                if let Some(x) = fp.filter(|x| x.iter().all(|y| y.is_finite())) {
                    fmags.push(x.norm());
                }
                push3(v, fp);
            }
            if let (Some(v), Some(b)) = (fr.beta.as_mut(), beta) {
                v.push(beta_json(b[i][k]));
            }
            if let (Some(vp), Some(vt), Some(pl)) = (fr.planned.as_mut(), fr.tx.as_mut(), planned) {
                let rc = pc_n.zip(axes.as_ref()).and_then(|((pc, _, pt), axes)| {
                    contact_frame_on(&pt, &pc, radius, f64::INFINITY, &rule, axes).ok()
                });
                let z = Vector3::new(pl[3 * i][k], pl[3 * i + 1][k], pl[3 * i + 2][k]);
                push3(vp, rc.map(|r| r * z));
                push3(vt, rc.map(|r| r.column(0).into_owned()));
            }
        }
    }
    (fr, fmags)
}

/// One note per gap reason: how many ticks, from when.
fn note_gaps(gaps: &Gaps, gap_of_tick: &[usize], time: &[f64], notes: &mut Vec<String>) {
    for (i, r) in gaps.reasons.iter().enumerate() {
        let first = gap_of_tick.iter().position(|g| *g == i + 1);
        let count = gap_of_tick.iter().filter(|g| **g == i + 1).count();
        if let Some(k) = first {
            notes.push(format!(
                "gap: {r}, {count} tick(s) from t = {:.4} s (marked red on the time bar)",
                time[k]
            ));
        }
    }
}

/// Force drawing scale: the 95th percentile of |f| drawn 3.5 fingertip radii long.
/// Returns (that percentile [N], the scale [m/N]).
fn force_scale(fmags: &mut [f64], radius: f64) -> (f64, f64) {
    fmags.sort_by(f64::total_cmp);
    let f95 = fmags
        .get(fmags.len().saturating_mul(95) / 100)
        .copied()
        .filter(|x| *x > 1e-9)
        .unwrap_or(1.0);
    (f95, 3.5 * radius / f95)
}

/// The object from the scenario (when its pose is recorded), and the view direction:
/// across the object's long axis (box x) at the first frame.
fn object_and_view(
    scen: &ScenarioFile,
    sig: &Signals,
    up: Vector3<f64>,
) -> (Option<ObjectJson>, Vector3<f64>) {
    let object = sig.has_object().then_some(match &scen.object {
        ObjectSection::Box { size_m, .. } => ObjectJson::Box { size: *size_m },
        ObjectSection::Sphere { radius_m, .. } => ObjectJson::Sphere { radius: *radius_m },
    });
    let view_dir = match (&sig.obj_quat, &object) {
        (Some(oq), Some(ObjectJson::Box { size })) => {
            let qv: Vec<f64> = oq.iter().map(|c| c[0]).collect();
            let uq = UnitQuaternion::from_quaternion(Quaternion::new(qv[0], qv[1], qv[2], qv[3]));
            let r = uq.to_rotation_matrix();
            let long = (0..3)
                .max_by(|a, b| size[*a].total_cmp(&size[*b]))
                .unwrap_or(0);
            let ax = r.matrix().column(long).into_owned();
            let v = up.cross(&ax);
            if v.iter().all(|x| x.is_finite()) && v.norm() > 1e-6 {
                v.normalize()
            } else {
                Vector3::x()
            }
        }
        _ => Vector3::x(),
    };
    (object, view_dir)
}

/// The curves: every tick up to [`MAX_CURVE_POINTS`], else buckets (β: each point
/// the largest of its bucket; the task error: the bucket's first tick).
fn curves_of(time: &[f64], sig: &Signals, notes: &mut Vec<String>) -> Curves {
    let n = time.len();
    let mut curves = Curves::default();
    let cstride = n.div_ceil(MAX_CURVE_POINTS).max(1);
    if cstride > 1 {
        notes.push(format!(
            "curves: {n} ticks shown as {} points (β: each point the largest of its {cstride} ticks)",
            n.div_ceil(cstride)
        ));
    }
    let buckets: Vec<(usize, usize)> = (0..n)
        .step_by(cstride)
        .map(|a| (a, (a + cstride).min(n)))
        .collect();
    curves.t = buckets
        .iter()
        .map(|(a, _)| r5(time[*a]).unwrap_or(time[*a]))
        .collect();
    if let Some(b) = &sig.beta {
        curves.beta = b
            .iter()
            .map(|c| {
                buckets
                    .iter()
                    .map(|&(a, e)| {
                        let w = &c[a..e];
                        if w.iter().any(|x| x.is_nan()) {
                            Beta::Gap(None)
                        } else {
                            beta_json(w.iter().copied().fold(f64::NEG_INFINITY, f64::max))
                        }
                    })
                    .collect()
            })
            .collect();
    }
    if let Some(e) = &sig.err {
        curves.err = e
            .iter()
            .map(|c| buckets.iter().map(|&(a, _)| r5(c[a])).collect())
            .collect();
    }
    curves
}

/// The subtitle: the job's lines (else the law and ε), then μ, the scenario and the
/// span of the recording.
fn subtitle_of(
    opts: &ReplayOptions,
    pyramid: Option<&PyramidJson>,
    mu: f64,
    scen: &ScenarioFile,
    time: &[f64],
    stride: usize,
) -> Vec<String> {
    let n = time.len();
    let mut subtitle = opts.subtitle.clone();
    if subtitle.is_empty() {
        if let Some(l) = opts.law {
            subtitle.push(format!("law {} {}", fmu_value(l), grasp_law::name(l)));
        }
        if let Some(p) = pyramid {
            subtitle.push(format!("\u{3b5} = {} N", p.epsilon));
        }
    }
    subtitle.push(format!("\u{3bc} = {mu}"));
    subtitle.push(format!("scenario {}", scen.name));
    subtitle.push(format!(
        "{} ticks, {:.3}\u{2013}{:.3} s, 3D every {stride} tick(s)",
        n,
        time[0],
        time[n - 1]
    ));
    subtitle
}
