"""The MuJoCo plant (python/blindgrasp_mujoco): its frames and joint map against the
project's forward kinematics, its hand against MuJoCo Menagerie's Allegro model, bad
input, the Python-plant contract, and two physical checks of the 51 g lid.

Every residual is printed (run with ``-s`` to see them) and named in the assertion
messages. MuJoCo is part of the test environment (requirements.txt): a missing
``mujoco`` is an import error here, never a skip.
"""

from __future__ import annotations

import copy
import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_mujoco import (  # noqa: E402
    SHIPPED,
    MujocoPlant,
    SceneError,
    contact_frame,
    load_scene,
    required_friction,
)
from blindgrasp_mujoco.hold import HoldController, run_hold  # noqa: E402

MENAGERIE = ROOT / "tests" / "data" / "menagerie_allegro" / "right_hand.xml"

# The recorded outputs of the plant FMU (fmu/INTERFACE.md, value references 3001-3010).
FMU_OUTPUTS = [
    ("q", 9, "Float64"),
    ("qd", 9, "Float64"),
    ("p_fc", 9, "Float64"),
    ("contact_valid", 3, "Boolean"),
    ("n_g", 3, "Float64"),
    ("object_position", 3, "Float64"),
    ("object_orientation", 4, "Float64"),
    ("contact_force", 9, "Float64"),
    ("required_friction", 3, "Float64"),
    ("slipping", 3, "Boolean"),
]


def quat_mat(q) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=float))
    return m.reshape(3, 3)


@pytest.fixture(scope="module")
def plants():
    return {name: MujocoPlant(name) for name in SHIPPED}


# --------------------------------------------------------------------- (a) frames
def test_forward_kinematics_matches_the_projects_at_every_sample(plants):
    """F_i (site pose) and the fingertip centre at q0 and the 20 random q of each
    scene's fk_samples, against the project's hand model. Both compose the same
    double-precision transforms, so they agree to rounding: bound 1e-12 x the length
    scale for positions, 1e-12 for rotation-matrix entries."""
    for name, p in plants.items():
        ls = p.length_scale
        e_pos = e_rot = e_tip = 0.0
        samples = p.scene["fk_samples"]
        assert len(samples) == 21, f"{name}: expected q0 + 20 samples, got {len(samples)}"
        assert samples[0]["q_rad"] == p.scene["q0_rad"]
        for s in samples:
            p.set_joint_positions(s["q_rad"])
            frames = p.fingertip_frames()
            tips = p.fingertip_centres()
            for i, (pos, R) in enumerate(frames):
                e_pos = max(e_pos, np.abs(pos - s["fingertip_frame_pos_P_m"][i]).max())
                e_rot = max(e_rot, np.abs(R - quat_mat(s["fingertip_frame_quat_P_wxyz"][i])).max())
                e_tip = max(e_tip, np.abs(tips[i] - s["fingertip_centre_P_m"][i]).max())
        p.reset()
        print(
            f"\n{name}: max residual over {len(samples)} samples: F_i position {e_pos:.3e} m, "
            f"F_i rotation {e_rot:.3e}, fingertip centre {e_tip:.3e} m"
        )
        assert e_pos < 1e-12 * ls, f"{name}: F_i position residual {e_pos:.3e} m"
        assert e_rot < 1e-12, f"{name}: F_i rotation residual {e_rot:.3e}"
        assert e_tip < 1e-12 * ls, f"{name}: fingertip centre residual {e_tip:.3e} m"


def test_initial_sensors_match_the_projects_initial_grasp(plants):
    """At t = 0 (q0, the object's pose from the data): every contact touches and is
    valid, and p_fc is the project's contact point in F_i: both take the midpoint of
    the same penetration of the same geometry (p = c + (r - delta/2) n_c; MuJoCo's
    contact position), so they agree to rounding: bound 1e-12 x length scale."""
    for name, p in plants.items():
        p.reset()
        q, n_g, p_fc, valid = p.sensors()
        assert np.array_equal(q, p.scene["q0_rad"])
        assert valid.all(), f"{name}: contact_valid at t = 0 is {valid}"
        ref = np.concatenate([c["p_fc_F_m"] for c in p.scene["initial_contacts"]])
        e = np.abs(p_fc - ref).max()
        g = np.asarray(p.scene["gravity_P_m_per_s2"])
        e_g = np.abs(n_g - g / np.linalg.norm(g)).max()
        print(f"\n{name}: p_fc at t = 0 vs the project's: {e:.3e} m; n_g {e_g:.1e}")
        assert e < 1e-12 * p.length_scale, f"{name}: p_fc residual {e:.3e} m"
        assert e_g < 1e-15
        pos = p.output("object_position")
        assert np.array_equal(pos, p.scene["object"]["position_P_m"])


# --------------------------------------------------------------------- (b) Menagerie
MENAGERIE_PREFIX = ("ff", "mf", "rf", "th")
MENAGERIE_LINKS = ("base", "proximal", "medial", "distal")


def menagerie_joint(project_joint: str) -> str:
    """joint_<n>.0 -> Menagerie's <finger>j<k> (n = 4 finger + k)."""
    n = int(float(project_joint.split("_")[1]))
    return f"{MENAGERIE_PREFIX[n // 4]}j{n % 4}"


def menagerie_tip_offsets() -> dict[str, np.ndarray]:
    """The fingertip meshes' offsets on the distal links, from the file's visual default
    classes (fingertip_visual, thumbtip_visual)."""
    root = ET.parse(MENAGERIE).getroot()
    out = {}
    for d in root.iter("default"):
        if d.get("class") in ("fingertip_visual", "thumbtip_visual"):
            out[d.get("class")] = np.array([float(x) for x in d.find("geom").get("pos").split()])
    return out


def locked_angles(scene: dict, mm: mujoco.MjModel) -> dict[str, float]:
    """The locked joints' angles, read from the data: the scenes lock each finger's
    last joint, whose rotation is folded into the fingertip frame's quaternion
    (q_BF = q_joint_origin * rot(axis, theta)); the origin is Menagerie's distal body."""
    out = {}
    for f in scene["fingers"]:
        names = [b["joint_name"] for b in f["bodies"]]
        first = int(float(names[0].split("_")[1]))
        actuated = [int(float(n.split("_")[1])) - first for n in names]
        assert actuated == [0, 1, 2], f"{f['finger']}: locked joint not the last: {actuated}"
        locked = menagerie_joint(f"joint_{first + 3}.0")
        jid = mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_JOINT, locked)
        body = mm.jnt_bodyid[jid]
        q_origin = mm.body_quat[body]
        assert np.allclose(
            np.asarray(f["fingertip_frame_pos_m"]) / scene["length_scale"], mm.body_pos[body], atol=1e-15
        ), f"{f['finger']}: F_i origin is not Menagerie's {locked} body origin"
        rel = np.zeros(4)
        qc = np.zeros(4)
        mujoco.mju_negQuat(qc, q_origin)
        mujoco.mju_mulQuat(rel, qc, np.asarray(f["fingertip_frame_quat_wxyz"]))
        axis = mm.jnt_axis[jid]
        assert np.allclose(rel[1:], axis * (rel[1:] @ axis), atol=1e-15), f"{locked}: not a rotation about its axis"
        out[locked] = 2.0 * math.atan2(float(rel[1:] @ axis), float(rel[0]))
    return out


def test_generated_hand_matches_menagerie_allegro(plants):
    """The generated hand against Menagerie's Allegro right hand: at 20 random q of each
    scene (locked joints at the angles found in the data, which are the home pose of
    hand/src/lib.rs: j3 = j15 = 45 deg), the fingertip base frames F_i (Menagerie's
    distal link frames), the fingertip centres (distal link + Menagerie's tip offset
    0.0267 / 0.0423 m) and every actuated joint's anchor and axis, all in the palm
    frame, lengths divided by the length scale. Both come from the same URDF numbers
    (Menagerie writes them with 6 or 7 digits, e.g. quat 0.999048 -0.0436194, the
    thumb's 0.477714 -0.521334 ...), so the bounds are 1e-6 m at scale 1 for positions
    and 5e-6 for axes and rotation-matrix entries (quaternion components rounded to
    5e-7 each move a rotation's entries by up to ~4 x 5e-7 = 2e-6). Masses are
    reported, not asserted: Menagerie's come from its meshes at density 800, the
    project's from Drake's SPD set."""
    mm = mujoco.MjModel.from_xml_path(str(MENAGERIE))
    md = mujoco.MjData(mm)
    tips = menagerie_tip_offsets()
    palm = mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_BODY, "palm")
    rng = np.random.default_rng(2026)
    for name, p in plants.items():
        sc = p.scene
        ls, ms = sc["length_scale"], sc["mass_scale"]
        locks = locked_angles(sc, mm)
        for jn, th in locks.items():
            home = 45.0  # HOME_FINGER_DEG[3], HOME_THUMB_DEG[3]
            assert abs(math.degrees(th) - home) < 1e-9, f"{name}: {jn} locked at {math.degrees(th)} deg"
        lo = np.array([b["lower_rad"] for f in sc["fingers"] for b in f["bodies"]])
        hi = np.array([b["upper_rad"] for f in sc["fingers"] for b in f["bodies"]])
        e_F = e_R = e_tip = e_anchor = e_axis = 0.0
        mj_jnt = [mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_JOINT, menagerie_joint(j)) for j in sc["joint_names"]]
        assert min(mj_jnt) >= 0
        # Menagerie's joint limits are the project's
        e_lim = max(
            max(abs(mm.jnt_range[j][0] - lo[k]), abs(mm.jnt_range[j][1] - hi[k])) for k, j in enumerate(mj_jnt)
        )
        for _ in range(20):
            q = lo + (hi - lo) * rng.random(lo.size)
            md.qpos[:] = 0.0
            for k, j in enumerate(mj_jnt):
                md.qpos[mm.jnt_qposadr[j]] = q[k]
            for jn, th in locks.items():
                md.qpos[mm.jnt_qposadr[mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_JOINT, jn)]] = th
            mujoco.mj_kinematics(mm, md)
            R_WP = md.xmat[palm].reshape(3, 3)
            p_WP = md.xpos[palm]
            p.set_joint_positions(q)
            frames = p.fingertip_frames()
            centres = p.fingertip_centres()
            for i, f in enumerate(sc["fingers"]):
                first = int(float(f["bodies"][0]["joint_name"].split("_")[1]))
                pre = MENAGERIE_PREFIX[first // 4]
                distal = mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_BODY, f"{pre}_distal")
                R_PD = R_WP.T @ md.xmat[distal].reshape(3, 3)
                p_PD = R_WP.T @ (md.xpos[distal] - p_WP)
                off = tips["thumbtip_visual" if pre == "th" else "fingertip_visual"]
                c = p_PD + R_PD @ off
                e_F = max(e_F, np.abs(frames[i][0] / ls - p_PD).max())
                e_R = max(e_R, np.abs(frames[i][1] - R_PD).max())
                e_tip = max(e_tip, np.abs(centres[i] / ls - c).max())
            for k, j in enumerate(mj_jnt):
                a_P = R_WP.T @ (md.xanchor[j] - p_WP)
                x_P = R_WP.T @ md.xaxis[j]
                jid = p._jnt[k]
                e_anchor = max(e_anchor, np.abs(p.data.xanchor[jid] / ls - a_P).max())
                e_axis = max(e_axis, np.abs(p.data.xaxis[jid] - x_P).max())
        p.reset()
        print(
            f"\n{name} vs Menagerie (per unit length scale, 20 random q): F_i origin {e_F:.3e} m, "
            f"F_i rotation {e_R:.3e}, fingertip centre {e_tip:.3e} m, joint anchors "
            f"{e_anchor:.3e} m, joint axes {e_axis:.3e}, joint limits {e_lim:.1e} rad"
        )
        for what, e in [("F_i origin", e_F), ("fingertip centre", e_tip), ("joint anchor", e_anchor)]:
            assert e < 1e-6, f"{name}: {what} differs from Menagerie's by {e:.3e} m (scale 1)"
        for what, e in [("F_i rotation", e_R), ("joint axis", e_axis)]:
            assert e < 5e-6, f"{name}: {what} differs from Menagerie's by {e:.3e}"
        assert e_lim == 0.0, f"{name}: joint limits differ from Menagerie's by {e_lim}"

        # masses and centres of mass of the composite bodies, summed as the project's
        # chain does: body k = actuated link k + the links locked after it (+ the tip)
        lines = []
        for f in sc["fingers"]:
            first = int(float(f["bodies"][0]["joint_name"].split("_")[1]))
            pre = MENAGERIE_PREFIX[first // 4]
            groups = [[MENAGERIE_LINKS[0]], [MENAGERIE_LINKS[1]], [MENAGERIE_LINKS[2], MENAGERIE_LINKS[3], "tip"]]
            for k, g in enumerate(groups):
                ids = [mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_BODY, f"{pre}_{x}") for x in g]
                m_men = float(sum(mm.body_mass[b] for b in ids))
                m_proj = f["bodies"][k]["mass_kg"] / ms
                lines.append(f"{pre} body {k} ({'+'.join(g)}): project {m_proj:.4f} kg, Menagerie {m_men:.4f} kg")
                assert m_proj > 0 and m_men > 0
                if len(g) == 1:
                    # a single link's centre of mass: the project takes Menagerie's
                    e_c = np.abs(np.asarray(f["bodies"][k]["com_m"]) / ls - mm.body_ipos[ids[0]]).max()
                    lines[-1] += f", CoM residual {e_c:.2e} m"
                    assert e_c < 1e-9, f"{name}: {pre} body {k} CoM differs from Menagerie's by {e_c:.3e} m"
        print(f"{name} masses (per unit mass scale):\n  " + "\n  ".join(lines))


# --------------------------------------------------------------------- (c) bad input
@pytest.fixture(scope="module")
def sphere_mjcf(tmp_path_factory, plants):
    path = tmp_path_factory.mktemp("mjcf") / "experiment-sphere.xml"
    plants["experiment-sphere"].write_mjcf(path)
    return path


def mjcf_args(p: MujocoPlant) -> dict:
    return dict(
        joint_names=list(p.names.joints),
        fingertip_geoms=list(p.names.fingertip_geoms),
        fingertip_frames=list(p.names.fingertip_frames),
        object_body="object",
    )


def test_from_mjcf_names_every_missing_joint_geom_and_frame(sphere_mjcf, plants):
    args = mjcf_args(plants["experiment-sphere"])
    args["joint_names"][4] = "joint_5.0_typo"
    args["fingertip_geoms"][2] = "thumb_tipp"
    args["fingertip_frames"][0] = "index_FF"
    args["object_body"] = "lid"
    with pytest.raises(ValueError) as e:
        MujocoPlant.from_mjcf(sphere_mjcf, **args)
    msg = str(e.value)
    print("\nfrom_mjcf error:", msg)
    for part in (
        "joint 'joint_5.0_typo' (joint_names[4])",
        "geom 'thumb_tipp' (fingertip_geoms[2])",
        "site or body 'index_FF' (fingertip_frames[0])",
        "body 'lid' (object_body)",
        str(sphere_mjcf),
    ):
        assert part in msg, f"{part!r} not in {msg!r}"
    args = mjcf_args(plants["experiment-sphere"])
    with pytest.raises(ValueError, match="3 joint_names per fingertip"):
        MujocoPlant.from_mjcf(sphere_mjcf, **{**args, "joint_names": args["joint_names"][:8]})
    with pytest.raises(ValueError, match="'index_body0' \\(object_body\\) is not a free body"):
        MujocoPlant.from_mjcf(sphere_mjcf, **{**args, "object_body": "index_body0"})


def test_from_mjcf_is_the_same_plant_on_the_written_model(sphere_mjcf, plants):
    """The generated model written as MJCF (6 significant digits) and loaded back with
    from_mjcf gives the same plant: initial sensors within 1e-5 m / 1e-5, and 100 ms of
    the same torques within 1e-4 m of the object's position."""
    ref = MujocoPlant("experiment-sphere")
    sc = ref.scene
    user = MujocoPlant.from_mjcf(
        sphere_mjcf,
        **mjcf_args(ref),
        q0=sc["q0_rad"],
        length_scale=1.0,
        mass_scale=1.0,
        sample_period=sc["sample_period_s"],
        contact_mu=sc["contact"]["mu"],
    )
    assert user.outputs == ref.outputs and user.n_joints == 9 and user.n_contacts == 3
    e0 = np.abs(user.values() - ref.values())
    lay = np.cumsum([0] + [s for _, s, _ in ref.outputs])
    per = {nm: float(e0[lay[k] : lay[k + 1]].max()) for k, (nm, _, _) in enumerate(ref.outputs)}
    print("\nfrom_mjcf vs generated at t = 0, max difference per output:", per)
    for nm in ("q", "p_fc", "n_g", "object_position", "object_orientation"):
        assert per[nm] < 1e-5, f"{nm}: {per[nm]:.3e}"
    assert per["contact_valid"] == 0.0
    tau = HoldController(ref).torques()
    ref.reset()
    user.reset()
    for k in range(33):
        for p in (ref, user):
            p.set_tau(tau)
            p.do_step(k * 0.003, 0.003)
    e = np.abs(user.output("object_position") - ref.output("object_position")).max()
    print(f"from_mjcf vs generated after 0.1 s: object position {e:.3e} m")
    assert e < 1e-4, f"object position after 0.1 s differs by {e:.3e} m"


def test_set_tau_refuses_wrong_length_and_non_finite():
    p = MujocoPlant("experiment-box")
    with pytest.raises(ValueError, match=r"tau: expected length 9, got 8"):
        p.set_tau(np.zeros(8))
    for bad in (math.nan, math.inf, -math.inf):
        t = np.zeros(9)
        t[4] = bad
        with pytest.raises(ValueError, match=r"tau\[4\] is not finite"):
            p.set_tau(t)
    p.set_tau(np.ones(9))
    with pytest.raises(ValueError, match="not a multiple of the plant's timestep"):
        p.do_step(0.0, 0.0007)
    with pytest.raises(ValueError, match="the plant is at t = 0"):
        p.do_step(0.003, 0.003)
    p.do_step(0.0, 0.003)
    assert abs(p.time - 0.003) < 1e-15


def test_scene_errors_name_the_field(tmp_path):
    good = load_scene("experiment-sphere")
    cases = [
        (lambda d: d.update(format="other"), "field 'format' must be 'blindgrasp-scene'"),
        (lambda d: d.update(version=2), "field 'version' must be 1"),
        (lambda d: d.pop("gravity_P_m_per_s2"), "field 'gravity_P_m_per_s2' is missing"),
        (lambda d: d["fingers"][1]["bodies"][2].pop("inertia_kgm2"), "'fingers[1].bodies[2].inertia_kgm2' is missing"),
        (lambda d: d["object"].update(shape="cone"), "'object.shape' must be 'box' or 'sphere'"),
        (lambda d: d["fingers"][0]["bodies"][0].update(joint_name="j"), "fingers[0].bodies[0].joint_name"),
    ]
    for k, (edit, want) in enumerate(cases):
        d = copy.deepcopy(good)
        edit(d)
        path = tmp_path / f"bad{k}.json"
        path.write_text(json.dumps(d))
        with pytest.raises(SceneError) as e:
            MujocoPlant(path)
        assert want in str(e.value) and str(path) in str(e.value), str(e.value)
    with pytest.raises(SceneError, match="neither a shipped scene"):
        MujocoPlant("no-such-scene")
    with pytest.raises(ValueError, match="does not divide the sample period"):
        MujocoPlant("experiment-sphere", timestep=0.0007)


# --------------------------------------------------------------------- contract
def test_python_plant_contract(plants):
    p = plants["experiment-sphere"]
    assert p.outputs == FMU_OUTPUTS
    assert (p.n_joints, p.n_contacts) == (9, 3)
    assert (p.length_scale, p.mass_scale, p.sample_period, p.contact_mu) == (1.0, 1.0, 0.003, 1.0)
    assert plants["paper-sim"].length_scale == 10.0 and plants["paper-sim"].mass_scale == 10.0
    assert p.scenario == "experiment-sphere" and p.friction_enforced is True
    p.initialize(0.0, 1.0)
    q, n_g, p_fc, valid = p.sensors()
    assert q.shape == (9,) and n_g.shape == (3,) and p_fc.shape == (9,) and valid.dtype == bool
    q[:] = 99.0  # copies
    assert p.sensors()[0][0] != 99.0
    v = p.values()
    assert v.dtype == np.float64 and v.shape == (sum(s for _, s, _ in FMU_OUTPUTS),)
    # the layout: q first, contact_valid as 0/1, the quaternion a unit one
    assert np.array_equal(v[:9], p.output("q"))
    assert set(v[27:30]) <= {0.0, 1.0}
    assert abs(np.linalg.norm(p.output("object_orientation")) - 1.0) < 1e-12
    p.close()


def test_contact_force_convention_and_beta(plants):
    """contact_force is the finger's force on the object in the project's contact frame:
    f_n > 0 at every touching contact, beta = |f_t|/f_n, and the frame rebuilt from the
    object's axes maps it back to the force in P that MuJoCo applies."""
    p = plants["experiment-box"]
    p.reset()
    p.set_tau(HoldController(p).torques())
    p.do_step(0.0, 0.003)
    f = p.output("contact_force").reshape(3, 3)
    beta = p.output("required_friction")
    for i in range(3):
        assert f[i, 2] > 0, f"contact {i}: f_n = {f[i, 2]}"
        assert abs(beta[i] - math.hypot(f[i, 0], f[i, 1]) / f[i, 2]) < 1e-15
    assert required_friction(0.0, 0.0) == 0.0 and required_friction(1.0, 0.0) == math.inf
    # the frame rule: t1 the object axis least aligned with n, projected; t2 = n x t1
    R = quat_mat([0.9, 0.1, -0.3, 0.2] / np.linalg.norm([0.9, 0.1, -0.3, 0.2]))
    n = R[:, 2] * 0.8 + R[:, 0] * 0.6
    C = contact_frame(n, R)
    assert np.allclose(C[:, 2], n) and np.allclose(C[:, 0], R[:, 1]) and np.allclose(C[:, 1], np.cross(n, R[:, 1]))
    p.reset()


def test_zero_gravity_gives_zero_n_g():
    """|g| = 0: n_g is (0, 0, 0), as the plant FMU's sense() gives."""
    d = copy.deepcopy(load_scene("experiment-sphere"))
    d["gravity_P_m_per_s2"] = [0.0, 0.0, 0.0]
    p = MujocoPlant(d)
    assert np.array_equal(p.sensors()[1], np.zeros(3))


# --------------------------------------------------------------------- (d) physics
def test_without_torque_the_lid_falls_away_along_gravity():
    """Zero torque: the 51 g lid leaves the hand and falls along n_g (after 0.3 s
    more than half the free fall 0.44 m, in the direction of n_g within 1 degree)."""
    p = MujocoPlant("experiment-sphere")
    r = run_hold(p, 0.3, hold=False, record=["object_position", "contact_valid"])
    d = r["object_position"][-1] - r["object_position"][0]
    n_g = p.output("n_g")
    ang = math.degrees(math.acos(min(1.0, float(d @ n_g) / np.linalg.norm(d))))
    print(f"\nzero torque: the lid fell {np.linalg.norm(d):.3f} m in 0.3 s, {ang:.3f} deg off n_g")
    assert np.linalg.norm(d) > 0.5 * 0.5 * 9.81 * 0.3**2
    assert ang < 1.0
    assert not r["contact_valid"][-1].any()


def test_the_hold_keeps_the_lid_in_the_hand_for_1_s():
    """The project's initial grasp held as the project's HoldingController does
    (blindgrasp_mujoco.hold: PD to q0 with the scenario file's gains K_p = 2 N m/rad,
    K_d = 0.005 N m s/rad, gravity compensation, the squeeze J^T f of the initial
    contact forces), sampled every T_s = 3 ms: the lid stays within 0.1 mm of its
    initial position for 1 s (the project's plant: < 0.1 mm creep over 9 s,
    plant/tests/scale1.rs), every contact stays valid and sticks, and beta stays below
    mu once the hold acts (t >= 50 ms; the outputs at t = 0 are sensed under zero
    torque, where the lid starts to slide: beta = mu)."""
    p = MujocoPlant("experiment-sphere")
    r = run_hold(p, 1.0, record=["object_position", "contact_valid", "required_friction", "slipping"])
    disp = r["displacement"]
    beta = r["required_friction"][r["time"] >= 0.05]
    print(
        f"\nhold, 1 s: max displacement {disp.max() * 1e3:.4f} mm, final {disp[-1] * 1e3:.4f} mm, "
        f"max beta from 50 ms {beta.max():.3f} (mu = {p.contact_mu}), "
        f"slipping samples {int(r['slipping'].sum())}"
    )
    assert disp.max() < 1e-4, f"the lid moved {disp.max() * 1e3:.3f} mm"
    assert r["contact_valid"].all()
    assert not r["slipping"][r["time"] >= 0.05].any()
    assert beta.max() < 0.5 * p.contact_mu


def test_from_mjcf_with_a_moved_palm_reports_in_the_palm_frame(tmp_path):
    """The written model with the palm (and so the whole hand), the object and gravity
    moved by one rigid transform of the world: with ``palm_body="palm"`` every output
    is the same as the generated plant's (in P) to rounding (the moved model as an
    ``MjSpec``, in full precision: the written MJCF's 6 digits move the object by ~1e-6 m,
    the size of the initial penetrations)."""
    ref = MujocoPlant("experiment-sphere")
    spec = ref.spec.copy()
    q_W = np.array([0.8, 0.3, -0.4, 0.33])
    q_W /= np.linalg.norm(q_W)
    R_W = quat_mat(q_W)
    t_W = np.array([0.3, -0.2, 1.1])
    spec.body("palm").pos = list(t_W)
    spec.body("palm").quat = list(q_W)
    ob = spec.body("object")
    qo = np.zeros(4)
    mujoco.mju_mulQuat(qo, q_W, np.asarray(ob.quat, dtype=float))
    ob.pos = list(R_W @ np.asarray(ob.pos, dtype=float) + t_W)
    ob.quat = list(qo)
    spec.option.gravity = list(R_W @ np.asarray(spec.option.gravity, dtype=float))
    user = MujocoPlant.from_mjcf(spec, **mjcf_args(ref), palm_body="palm", q0=ref.scene["q0_rad"])
    lay = np.cumsum([0] + [s for _, s, _ in ref.outputs])
    tau = HoldController(ref).torques()
    ref.reset()
    for p in (ref, user):
        p.set_tau(tau)
        p.do_step(0.0, 0.003)
    e = np.abs(user.values() - ref.values())
    per = {nm: float(e[lay[k] : lay[k + 1]].max()) for k, (nm, _, _) in enumerate(ref.outputs)}
    print("\nmoved palm vs generated after one period, max difference per output:", per)
    for nm, bound in per.items():
        assert bound < 1e-8, f"{nm}: {bound:.3e}"


def test_wrench_events_push_the_free_object():
    """Wrench events (xfrc_applied at the CoM, in P): no gravity, the object away from
    the hand, a step of F at t = 6 ms and a ramp of F2 over [0, 30 ms]: the object's
    position is the double integral of (F + F2 s(t)) / m, to the first order of the
    timestep (bound 2 % of the displacement)."""
    d = copy.deepcopy(load_scene("experiment-sphere"))
    d["gravity_P_m_per_s2"] = [0.0, 0.0, 0.0]
    d["object"]["position_P_m"] = [1.0, 1.0, 1.0]
    F = np.array([0.2, -0.1, 0.05])
    F2 = np.array([0.0, 0.3, 0.0])
    d["wrench"] = [
        {"kind": "step", "t0_s": 0.006, "t1_s": 0.006, "w": [*F, 0.0, 0.0, 0.0]},
        {"kind": "ramp", "t0_s": 0.0, "t1_s": 0.03, "w": [*F2, 0.0, 0.0, 0.0]},
    ]
    p = MujocoPlant(d)
    m = d["object"]["mass_kg"]
    for k in range(20):
        p.set_tau(np.zeros(9))
        p.do_step(k * 0.003, 0.003)
    T = 0.06
    # step: F/m (T - 6 ms)^2 / 2; ramp: F2/m (t^3 / (6 t1) for t <= t1, then held)
    t1 = 0.03
    ramp = t1**2 / 6 + t1 / 2 * (T - t1) + (T - t1) ** 2 / 2
    want = F / m * (T - 0.006) ** 2 / 2 + F2 / m * ramp
    got = p.output("object_position") - np.array([1.0, 1.0, 1.0])
    e = np.linalg.norm(got - want)
    print(f"\nwrench events: displacement {got}, expected {want}, difference {e:.2e} m")
    assert e < 0.02 * np.linalg.norm(want)
    assert not p.output("contact_valid").any()


def test_support_plane_catches_the_falling_lid():
    """A support plane (the scene's optional `support`) 2 cm below the lid, normal
    against gravity: with zero torque the lid falls onto it and stays on it, 2 cm
    below its start along n_g (within 0.1 mm: the contact's penetration), at most
    rolling slowly (no rolling friction: the spin the fingers gave it stays)."""
    d = copy.deepcopy(load_scene("experiment-sphere"))
    g = np.asarray(d["gravity_P_m_per_s2"])
    n = -g / np.linalg.norm(g)
    p0 = np.asarray(d["object"]["position_P_m"])
    r = d["object"]["radius_m"]
    d["support"] = {"normal_P": list(n), "offset_m": float(n @ p0 - r - 0.02), "mu": 0.5}
    p = MujocoPlant(d)
    res = run_hold(p, 1.0, hold=False, record=["object_position"])
    drop = float((p0 - res["object_position"][-1]) @ n)
    v = p.data.qvel[p._obj_dadr : p._obj_dadr + 3]
    print(
        f"\nsupport plane: the lid dropped {drop * 1e3:.3f} mm along gravity, speed "
        f"{np.linalg.norm(v):.2e} m/s, normal speed {abs(v @ n):.1e} m/s"
    )
    assert abs(drop - 0.02) < 1e-4 and np.linalg.norm(v) < 1e-2 and abs(v @ n) < 1e-4


def test_disturbance_rise_time_scales_the_weight():
    """disturbance_rise_time_s = T_r > 0: the object's weight rises as s(t/T_r) =
    3u^2 - 2u^3 (plant FMU 4012): away from the hand the object falls 0.15 g T_r^2 in
    T_r (free fall: 0.5 g T_r^2), within 2 %."""
    d = copy.deepcopy(load_scene("experiment-sphere"))
    d["object"]["position_P_m"] = [1.0, 1.0, 1.0]
    d["disturbance_rise_time_s"] = 0.09
    p = MujocoPlant(d)
    for k in range(30):
        p.set_tau(np.zeros(9))
        p.do_step(k * 0.003, 0.003)
    g = np.asarray(d["gravity_P_m_per_s2"])
    want = 0.15 * g * 0.09**2
    got = p.output("object_position") - 1.0
    print(f"\nrise time: fell {np.linalg.norm(got) * 1e3:.4f} mm, expected {np.linalg.norm(want) * 1e3:.4f} mm")
    assert np.linalg.norm(got - want) < 0.02 * np.linalg.norm(want)
    assert np.allclose(p.model.dof_damping[p._dadr], d["joint_damping_Nms_per_rad"])
