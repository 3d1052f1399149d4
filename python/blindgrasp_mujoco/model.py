"""The MuJoCo model of a scene (``scene.py``) built with ``mujoco.MjSpec``.

The palm is fixed at the world origin (MuJoCo's world frame is the palm frame P).
Each finger is a chain of three bodies, one hinge joint each (the project's reduced
chain, ``hand/src/chain.rs``: the locked joints are folded into the body frames and
composite inertias of the data); the last body carries a site at the fingertip base
frame F_i and the fingertip sphere (the only collision geometry of the hand) at the
fingertip centre. The object is a free body (box or sphere) with the data's mass and
principal inertia. Collisions are explicit contact pairs only: fingertip-object (and
object-support plane when the scene has one), with

- ``condim`` 3: point contact with isotropic Coulomb friction and no torsional
  friction, the project's contact model (its compliant model and its bonds carry
  forces only, no contact torque; the paper's point contact with friction). condim 4
  (``condim=4``) adds torsional friction (coefficient 5 mm x length scale), which the
  project's plant does not have;
- elliptic friction cones (the true cone (1) of the paper, not a pyramid);
- the no-slip pass (``noslip_iterations``), which removes the soft constraints'
  creep within the cone;
- ``impratio`` > 1 (friction impedance stiffer than the normal's).

One ``motor`` actuator per actuated joint, in the controller's q order, gear 1, no
control limit: the controller's torque is applied as it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

#: Contact solver reference (time constant [s], damping ratio) of the fingertip and
#: support contacts. MuJoCo's default (0.02, 1) lets the held 51 g lid sink 0.46-0.71 mm
#: into the fingertips (0.35 mm drift in 1 s); 2 ms gives 7.5-15 um (the project's
#: compliant contacts: ~1 um at k_n = 1e6 N/m) and 5.5 um drift. It needs timestep
#: <= 1 ms (MuJoCo clamps the time constant to 2 timesteps).
DEFAULT_SOLREF = (0.002, 1.0)
#: Contact impedance (MuJoCo's default).
DEFAULT_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)


@dataclass
class ModelNames:
    """Names of what the plant reads in the compiled model."""

    joints: list[str]
    actuators: list[str]
    fingertip_geoms: list[str]
    fingertip_frames: list[str]  # site names
    object_body: str
    object_geoms: list[str]
    support_geom: str | None = None
    fingers: list[str] = field(default_factory=list)


def _quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def quat_to_mat(q) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=float))
    return m.reshape(3, 3)


def _z_to(n) -> np.ndarray:
    """A unit quaternion rotating +z onto the unit vector n."""
    q = np.zeros(4)
    mujoco.mju_quatZ2Vec(q, np.asarray(n, dtype=float))
    return q


def build_spec(
    scene: dict,
    *,
    timestep: float,
    noslip_iterations: int,
    impratio: float,
    mu: float | None = None,
    condim: int = 3,
    solref=DEFAULT_SOLREF,
    solimp=DEFAULT_SOLIMP,
    visual_links: bool = True,
    integrator: str = "implicitfast",
    joint_stops: bool = True,
) -> tuple[mujoco.MjSpec, ModelNames]:
    """The scene (already validated) as an ``MjSpec`` and the names the plant reads.
    ``joint_stops``: the hinges are limited to the Allegro ranges (MuJoCo's joint-limit
    constraints, as the real hand's mechanical stops); False leaves them free, as the
    project's plant (which has no joint stops) does."""
    if condim not in (3, 4):
        raise ValueError(f"condim must be 3 or 4, got {condim}")
    ls = float(scene["length_scale"])
    r_tip = float(scene["fingertip_radius_m"])
    mu_c = float(scene["contact"]["mu"]) if mu is None else float(mu)
    if not (math.isfinite(mu_c) and mu_c > 0):
        raise ValueError(f"mu must be finite and > 0, got {mu_c}")

    spec = mujoco.MjSpec()
    spec.modelname = f"blindgrasp_{scene['scenario']}"
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.autolimits = False
    spec.compiler.degree = False
    opt = spec.option
    opt.timestep = timestep
    opt.gravity = list(scene["gravity_P_m_per_s2"])
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    opt.noslip_iterations = int(noslip_iterations)
    opt.impratio = float(impratio)
    opt.integrator = {
        "euler": mujoco.mjtIntegrator.mjINT_EULER,
        "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
        "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
        "rk4": mujoco.mjtIntegrator.mjINT_RK4,
    }[integrator]
    opt.tolerance = 1e-10
    # visual scale: the hand's size
    spec.stat.meansize = 0.02 * ls
    spec.stat.extent = 0.3 * ls
    spec.stat.center = list(scene["object"]["position_P_m"])

    palm = spec.worldbody.add_body(name="palm")
    palm.add_site(name="P", size=[0.004 * ls, 0, 0], rgba=[1, 0, 0, 1])

    names = ModelNames([], [], [], [], "object", [])
    b = float(scene["joint_damping_Nms_per_rad"])
    arm = float(scene["joint_armature_kgm2"])
    for f in scene["fingers"]:
        fname = f["finger"]
        names.fingers.append(fname)
        parent = palm
        for k, bd in enumerate(f["bodies"]):
            body = parent.add_body(
                name=f"{fname}_body{k}", pos=list(bd["pos_m"]), quat=list(bd["quat_wxyz"])
            )
            body.explicitinertial = True
            body.mass = float(bd["mass_kg"])
            body.ipos = list(bd["com_m"])
            I = bd["inertia_kgm2"]
            body.fullinertia = [I[0][0], I[1][1], I[2][2], I[0][1], I[0][2], I[1][2]]
            body.add_joint(
                name=bd["joint_name"],
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=list(bd["axis"]),
                range=[bd["lower_rad"], bd["upper_rad"]],
                limited=mujoco.mjtLimited.mjLIMITED_TRUE if joint_stops
                else mujoco.mjtLimited.mjLIMITED_FALSE,
                damping=b,
                armature=arm,
            )
            names.joints.append(bd["joint_name"])
            if visual_links:
                if k < 2:
                    end = np.asarray(f["bodies"][k + 1]["pos_m"], dtype=float)
                else:
                    end = np.asarray(f["fingertip_frame_pos_m"], dtype=float)
                if np.linalg.norm(end) > 1e-9:
                    body.add_geom(
                        name=f"{fname}_link{k}",
                        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                        fromto=[0, 0, 0, *end],
                        size=[0.5 * r_tip, 0, 0],
                        contype=0,
                        conaffinity=0,
                        group=1,
                        rgba=[0.25, 0.25, 0.25, 0.6],
                    )
            parent = body
        site = f"{fname}_F"
        parent.add_site(
            name=site,
            pos=list(f["fingertip_frame_pos_m"]),
            quat=list(f["fingertip_frame_quat_wxyz"]),
            size=[0.003 * ls, 0, 0],
        )
        names.fingertip_frames.append(site)
        R_BF = quat_to_mat(f["fingertip_frame_quat_wxyz"])
        c_B = np.asarray(f["fingertip_frame_pos_m"]) + R_BF @ np.asarray(f["fingertip_centre_F_m"])
        geom = f"{fname}_tip"
        parent.add_geom(
            name=geom,
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            pos=list(c_B),
            size=[r_tip, 0, 0],
            contype=0,
            conaffinity=0,
            group=0,
            rgba=[0.9, 0.9, 0.9, 1],
        )
        names.fingertip_geoms.append(geom)

    for k, jn in enumerate(names.joints):
        a = spec.add_actuator(name=f"motor_{jn}", target=jn)
        a.trntype = mujoco.mjtTrn.mjTRN_JOINT
        a.gear = [1, 0, 0, 0, 0, 0]
        a.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
        a.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
        a.gainprm = [1] + [0] * 9
        a.biasprm = [0] * 10
        a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        a.biastype = mujoco.mjtBias.mjBIAS_NONE
        names.actuators.append(a.name)

    o = scene["object"]
    ob = spec.worldbody.add_body(name="object", pos=list(o["position_P_m"]), quat=list(o["quat_PO_wxyz"]))
    ob.add_freejoint(name="object_free")
    ob.explicitinertial = True
    ob.mass = float(o["mass_kg"])
    ob.ipos = [0, 0, 0]
    ob.inertia = list(o["inertia_diag_kgm2"])
    if o["shape"] == "box":
        og = ob.add_geom(
            name="object_geom",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.5 * s for s in o["size_m"]],
        )
    else:
        og = ob.add_geom(name="object_geom", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[o["radius_m"], 0, 0])
    og.contype = 0
    og.conaffinity = 0
    og.rgba = [0.2, 0.5, 0.9, 0.8]
    names.object_geoms.append("object_geom")

    # a pair's friction: (tangent 1, tangent 2, torsional, rolling 1, rolling 2);
    # isotropic sliding mu, the torsional coefficient [m] only used with condim 4
    fr = [mu_c, mu_c, 0.005 * ls, 0.0, 0.0]
    for g in names.fingertip_geoms:
        spec.add_pair(
            name=f"{g}_object",
            geomname1=g,
            geomname2="object_geom",
            condim=condim,
            friction=fr,
            solref=list(solref),
            solimp=list(solimp),
        )
    sup = scene.get("support")
    if sup is not None:
        n = np.asarray(sup["normal_P"], dtype=float)
        spec.worldbody.add_geom(
            name="support",
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            pos=list(n * float(sup["offset_m"])),
            quat=list(_z_to(n)),
            size=[2.0 * ls, 2.0 * ls, 0.01 * ls],
            contype=0,
            conaffinity=0,
            rgba=[0.6, 0.6, 0.6, 0.5],
        )
        spec.add_pair(
            name="support_object",
            geomname1="support",
            geomname2="object_geom",
            condim=3,
            friction=[float(sup["mu"]), float(sup["mu"]), 0.0, 0.0, 0.0],
            solref=list(solref),
            solimp=list(solimp),
        )
        names.support_geom = "support"
    return spec, names
