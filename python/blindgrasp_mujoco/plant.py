"""``MujocoPlant``: the MuJoCo plant in place of the plant FMU (HandObjectPlant.fmu),
a Python plant for ``blindgrasp_cosim`` (``plant=``; the contract is
``blindgrasp_cosim.plant.PythonPlant``).

Outputs: the plant FMU's ten outputs (fmu/INTERFACE.md, in its value-reference order,
sizes and conventions, plant/src/contact.rs and plant/src/model/mod.rs):

- ``q``, ``qd`` [rad, rad/s]: the actuated joints in the controller's q order;
- ``p_fc`` [m]: per contact the contact point in the fingertip base frame F_i
  (MuJoCo's contact position, the midpoint of the penetration, as the project's
  p = c + (r - delta/2) n_c); zeros without contact;
- ``contact_valid``: touching and on the fingertip's hemisphere, i.e. the contact
  normal n_c (from the fingertip into the object) has a non-negative component along
  the hemisphere axis, the direction of the fingertip centre p_ft in F_i;
- ``n_g``: the unit gravity direction in P (zeros for |g| = 0, as the plant FMU);
- ``object_position`` [m], ``object_orientation`` (unit quaternion w, x, y, z): the
  object's frame O in P;
- ``contact_force`` [N]: (f_x, f_y, f_n), the force the finger applies on the object
  in the contact frame C (z = n_c into the object, x = the object axis least aligned
  with n_c projected on the tangent plane, y = z x x: plant/src/contact.rs
  ``contact_frame``);
- ``required_friction``: beta = |f_t| / f_n (0 without contact, inf for f_n = 0 <
  |f_t|);
- ``slipping``: touching and the tangential velocity of the fingertip relative to
  the object at the contact point above ``slip_threshold_m_per_s`` (default 1 mm/s
  times the hand's length scale).

Outputs are sensed at the start and at the end of every ``do_step``: the state is
MuJoCo's after the step, the contact forces MuJoCo's constraint forces at that state
under the torque held over the step (one ``mj_forward``).
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

from .model import DEFAULT_SOLIMP, DEFAULT_SOLREF, ModelNames, build_spec
from .scene import load_scene

#: Default MuJoCo timestep [s]: 6 steps per 3 ms sample period. The plant alone
#: converges in it (scripts/mujoco_plant_check.py); under the controller FMU the results
#: agree from 1 ms to 0.5 ms but not below (docs/mujoco.md, "The time step").
DEFAULT_TIMESTEP = 0.0005
DEFAULT_NOSLIP_ITERATIONS = 20
DEFAULT_IMPRATIO = 10.0
#: Slip threshold at length scale 1 [m/s] (scaled with the hand).
SLIP_THRESHOLD_M_PER_S = 1e-3

OUTPUT_LAYOUT = (
    ("q", "m", "Float64"),
    ("qd", "m", "Float64"),
    ("p_fc", "3n", "Float64"),
    ("contact_valid", "n", "Boolean"),
    ("n_g", "3", "Float64"),
    ("object_position", "3", "Float64"),
    ("object_orientation", "4", "Float64"),
    ("contact_force", "3n", "Float64"),
    ("required_friction", "n", "Float64"),
    ("slipping", "n", "Boolean"),
)


def required_friction(f_t: float, f_n: float) -> float:
    """beta = |f_t| / f_n (plant/src/contact.rs ``required_friction``)."""
    if f_n > 0.0:
        return f_t / f_n
    if f_t > 0.0:
        return math.inf
    return 0.0


def contact_frame(n_c: np.ndarray, R_PO: np.ndarray) -> np.ndarray:
    """Columns (t1, t2, n_c): plant/src/contact.rs ``contact_frame``, the same rule and
    tie-break (the first axis unless another is less aligned by more than 1e-12)."""
    best, al = 0, math.inf
    for j in range(3):
        a = abs(float(R_PO[:, j] @ n_c))
        if a < al - 1e-12:
            al, best = a, j
    e = R_PO[:, best]
    t1 = e - n_c * float(n_c @ e)
    t1 = t1 / np.linalg.norm(t1)
    t2 = np.cross(n_c, t1)
    return np.column_stack([t1, t2, n_c])


def _rise_scale(T_r: float, t: float) -> float:
    if T_r <= 0.0:
        return 1.0
    u = min(max(t / T_r, 0.0), 1.0)
    return 3 * u * u - 2 * u * u * u


class MujocoPlant:
    """The MuJoCo plant of a scene (a shipped name, a path or a loaded dict):
    ``MujocoPlant("experiment-sphere")``; a user's MJCF: :meth:`from_mjcf`."""

    def __init__(
        self,
        scene: str | Path | dict = "experiment-sphere",
        *,
        timestep: float = DEFAULT_TIMESTEP,
        noslip_iterations: int = DEFAULT_NOSLIP_ITERATIONS,
        impratio: float = DEFAULT_IMPRATIO,
        mu: float | None = None,
        condim: int = 3,
        solref=DEFAULT_SOLREF,
        solimp=DEFAULT_SOLIMP,
        integrator: str = "implicitfast",
        slip_threshold_m_per_s: float | None = None,
        visual_links: bool = True,
        joint_stops: bool = True,
    ):
        data = load_scene(scene)
        _check_timestep(timestep, data["sample_period_s"])
        spec, names = build_spec(
            data,
            timestep=timestep,
            noslip_iterations=noslip_iterations,
            impratio=impratio,
            mu=mu,
            condim=condim,
            solref=solref,
            solimp=solimp,
            visual_links=visual_links,
            integrator=integrator,
            joint_stops=joint_stops,
        )
        self.scene = data
        ls = float(data["length_scale"])
        hemi = [np.asarray(f["fingertip_centre_F_m"], dtype=float) for f in data["fingers"]]
        self._setup(
            spec,
            spec.compile(),
            names,
            scenario=data["scenario"],
            length_scale=ls,
            mass_scale=float(data["mass_scale"]),
            sample_period=float(data["sample_period_s"]),
            contact_mu=float(data["contact"]["mu"]) if mu is None else float(mu),
            q0=np.asarray(data["q0_rad"], dtype=float),
            object_pose=(data["object"]["position_P_m"], data["object"]["quat_PO_wxyz"]),
            hemisphere_F=hemi,
            wrench=data["wrench"],
            rise_time_s=float(data["disturbance_rise_time_s"]),
            palm_body=None,
            use_actuators=True,
            slip_threshold=SLIP_THRESHOLD_M_PER_S * ls
            if slip_threshold_m_per_s is None
            else float(slip_threshold_m_per_s),
            keyframe=None,
        )

    # ------------------------------------------------------------------ user MJCF
    @classmethod
    def from_mjcf(
        cls,
        path: str | Path | mujoco.MjSpec,
        *,
        joint_names: list[str],
        fingertip_geoms: list[str],
        fingertip_frames: list[str],
        object_body: str,
        object_geoms: list[str] | None = None,
        palm_body: str | None = None,
        q0: list[float] | None = None,
        keyframe: str | None = None,
        length_scale: float = 1.0,
        mass_scale: float = 1.0,
        sample_period: float | None = None,
        contact_mu: float | None = None,
        scenario: str | None = None,
        timestep: float | None = None,
        hemisphere_axes: list | None = None,
        slip_threshold_m_per_s: float | None = None,
        wrench: list[dict] | None = None,
    ) -> "MujocoPlant":
        """The same plant on a user's MuJoCo scene: an MJCF file (or an ``MjSpec``)
        with the hand and the object. The model's own options (timestep unless given,
        contact settings, solver) are kept.

        - ``joint_names``: the controller's q order (3 per finger, finger by finger);
          hinge or slide joints. The torques are applied as generalised forces
          (``qfrc_applied``) on these joints; the model's own actuators, if any, are
          disabled (``mjDSBL_ACTUATION``). Other joints get no torque: lock them in
          the MJCF (remove them, or an equality constraint).
        - ``fingertip_geoms``: contact i's collision geom (any geom type) on finger i.
        - ``fingertip_frames``: the fingertip base frame F_i of each finger, a site or
          a body name (what p_fc is expressed in, as the controller's hand model).
        - ``object_body``: the object (a free body); ``object_geoms`` its contact
          geoms (default: all geoms of that body).
        - ``palm_body``: the palm frame P (a body welded to the world; default: the
          world frame). n_g, the object pose and the wrench events are in P.
        - ``hemisphere_axes``: per finger the tactile hemisphere's axis in F_i
          (default: F_i's origin towards the fingertip geom's centre; None entries
          or a geom centred on F_i: every touching contact is valid).
        - ``q0`` (controller order) or ``keyframe``: the initial state (default: the
          model's qpos0); velocities start at zero.
        - ``length_scale``, ``mass_scale``, ``sample_period``, ``contact_mu``: what the
          master checks against the controller (give the hand model's values).
        - ``wrench``: wrench events on the object as in the scene data
          (``{"kind": "step"|"ramp", "t0_s", "t1_s", "w": [f, tau] in P}``).

        Missing names are one ``ValueError`` naming each.
        """
        given_spec = isinstance(path, mujoco.MjSpec)
        given_spec_obj = path
        path = Path(path.modelname or "MjSpec") if given_spec else Path(path)
        n = len(fingertip_geoms)
        if len(joint_names) != 3 * n or len(fingertip_frames) != n:
            raise ValueError(
                f"need 3 joint_names per fingertip: {len(joint_names)} joint_names, "
                f"{n} fingertip_geoms, {len(fingertip_frames)} fingertip_frames"
            )
        try:
            spec = given_spec_obj if given_spec else mujoco.MjSpec.from_file(str(path))
            if timestep is not None:
                spec.option.timestep = float(timestep)
            model = spec.compile()
        except Exception as e:
            raise ValueError(f"{path}: MuJoCo cannot load it: {e}") from None
        if sample_period is not None:
            _check_timestep(model.opt.timestep, sample_period)

        def nid(kind, name):
            return mujoco.mj_name2id(model, kind, name)

        missing = []
        for k, jn in enumerate(joint_names):
            j = nid(mujoco.mjtObj.mjOBJ_JOINT, jn)
            if j < 0:
                missing.append(f"joint {jn!r} (joint_names[{k}])")
            elif int(model.jnt_type[j]) not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)):
                missing.append(f"joint {jn!r} (joint_names[{k}]) is not a hinge or slide joint")
        for k, g in enumerate(fingertip_geoms):
            if nid(mujoco.mjtObj.mjOBJ_GEOM, g) < 0:
                missing.append(f"geom {g!r} (fingertip_geoms[{k}])")
        for k, s in enumerate(fingertip_frames):
            if nid(mujoco.mjtObj.mjOBJ_SITE, s) < 0 and nid(mujoco.mjtObj.mjOBJ_BODY, s) < 0:
                missing.append(f"site or body {s!r} (fingertip_frames[{k}])")
        ob = nid(mujoco.mjtObj.mjOBJ_BODY, object_body)
        if ob < 0:
            missing.append(f"body {object_body!r} (object_body)")
        else:
            ja = model.body_jntadr[ob]
            if model.body_jntnum[ob] != 1 or int(model.jnt_type[ja]) != int(mujoco.mjtJoint.mjJNT_FREE):
                missing.append(f"body {object_body!r} (object_body) is not a free body (one free joint)")
        if object_geoms is None and ob >= 0:
            object_geoms = [
                mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"#{g}"
                for g in range(model.ngeom)
                if model.geom_bodyid[g] == ob
            ]
            if not object_geoms:
                missing.append(f"geoms of body {object_body!r} (object_body has none)")
        for k, g in enumerate(object_geoms or []):
            if not g.startswith("#") and nid(mujoco.mjtObj.mjOBJ_GEOM, g) < 0:
                missing.append(f"geom {g!r} (object_geoms[{k}])")
        if palm_body is not None:
            pb = nid(mujoco.mjtObj.mjOBJ_BODY, palm_body)
            if pb < 0:
                missing.append(f"body {palm_body!r} (palm_body)")
            elif model.body_weldid[pb] != 0:
                missing.append(f"body {palm_body!r} (palm_body) is not welded to the world")
        if keyframe is not None and nid(mujoco.mjtObj.mjOBJ_KEY, keyframe) < 0:
            missing.append(f"keyframe {keyframe!r} (keyframe)")
        if missing:
            raise ValueError(f"{path}: not found or unusable: " + "; ".join(missing))

        self = cls.__new__(cls)
        self.scene = None
        names = ModelNames(
            joints=list(joint_names),
            actuators=[],
            fingertip_geoms=list(fingertip_geoms),
            fingertip_frames=list(fingertip_frames),
            object_body=object_body,
            object_geoms=list(object_geoms),
        )
        self._setup(
            spec,
            model,
            names,
            scenario=scenario or path.stem,
            length_scale=float(length_scale),
            mass_scale=float(mass_scale),
            sample_period=None if sample_period is None else float(sample_period),
            contact_mu=None if contact_mu is None else float(contact_mu),
            q0=None if q0 is None else np.asarray(q0, dtype=float),
            object_pose=None,
            hemisphere_F=hemisphere_axes,
            wrench=list(wrench or []),
            rise_time_s=0.0,
            palm_body=palm_body,
            use_actuators=False,
            slip_threshold=SLIP_THRESHOLD_M_PER_S * float(length_scale)
            if slip_threshold_m_per_s is None
            else float(slip_threshold_m_per_s),
            keyframe=keyframe,
        )
        return self

    # ------------------------------------------------------------------ set-up
    def _setup(
        self,
        spec,
        model,
        names: ModelNames,
        *,
        scenario,
        length_scale,
        mass_scale,
        sample_period,
        contact_mu,
        q0,
        object_pose,
        hemisphere_F,
        wrench,
        rise_time_s,
        palm_body,
        use_actuators,
        slip_threshold,
        keyframe,
    ):
        M = mujoco.mjtObj
        self.spec = spec
        self.model = model
        self.data = mujoco.MjData(model)
        self.names = names
        self.scenario = scenario
        self.length_scale = length_scale
        self.mass_scale = mass_scale
        self.sample_period = sample_period
        self.contact_mu = contact_mu
        self.friction_enforced = True  # MuJoCo's contacts keep to the friction cone
        self.timestep = float(model.opt.timestep)
        self.slip_threshold_m_per_s = slip_threshold
        self.n_contacts = n = len(names.fingertip_geoms)
        self.n_joints = m = len(names.joints)
        sizes = {"m": m, "n": n, "3n": 3 * n, "3": 3, "4": 4}
        self.outputs = [(nm, sizes[s], ty) for nm, s, ty in OUTPUT_LAYOUT]

        self._jnt = np.array([mujoco.mj_name2id(model, M.mjOBJ_JOINT, j) for j in names.joints])
        self._qadr = model.jnt_qposadr[self._jnt].copy()
        self._dadr = model.jnt_dofadr[self._jnt].copy()
        self._act = (
            np.array([mujoco.mj_name2id(model, M.mjOBJ_ACTUATOR, a) for a in names.actuators])
            if use_actuators
            else None
        )
        if not use_actuators and model.nu > 0:
            model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
        self._tip = np.array([mujoco.mj_name2id(model, M.mjOBJ_GEOM, g) for g in names.fingertip_geoms])
        self._tip_body = model.geom_bodyid[self._tip].copy()
        self._frames = []
        for s in names.fingertip_frames:
            sid = mujoco.mj_name2id(model, M.mjOBJ_SITE, s)
            self._frames.append(("site", sid) if sid >= 0 else ("body", mujoco.mj_name2id(model, M.mjOBJ_BODY, s)))
        self._obj = mujoco.mj_name2id(model, M.mjOBJ_BODY, names.object_body)
        self._obj_geoms = set()
        for g in names.object_geoms:
            self._obj_geoms.add(int(g[1:]) if g.startswith("#") else mujoco.mj_name2id(model, M.mjOBJ_GEOM, g))
        self._obj_qadr = int(model.jnt_qposadr[model.body_jntadr[self._obj]])
        self._obj_dadr = int(model.jnt_dofadr[model.body_jntadr[self._obj]])
        self._geom_finger = {int(g): i for i, g in enumerate(self._tip)}
        self._palm = None if palm_body is None else mujoco.mj_name2id(model, M.mjOBJ_BODY, palm_body)
        self._wrench = wrench
        self._rise = rise_time_s
        self._damping0 = model.dof_damping[self._dadr].copy()
        self._q0 = q0
        self._object_pose = object_pose
        self._keyframe = None if keyframe is None else mujoco.mj_name2id(model, M.mjOBJ_KEY, keyframe)
        self._tau = np.zeros(m)
        self._jacp = np.zeros((3, model.nv))
        self._jacp2 = np.zeros((3, model.nv))
        self._f6 = np.zeros(6)
        self._badqacc = 0
        # palm frame (static: read once after a kinematics pass)
        d = self.data
        mujoco.mj_kinematics(model, d)
        if self._palm is None:
            self._R_WP, self._p_WP = np.eye(3), np.zeros(3)
        else:
            self._R_WP = d.xmat[self._palm].reshape(3, 3).copy()
            self._p_WP = d.xpos[self._palm].copy()
        self._q_PW = np.zeros(4)
        q_WP = np.zeros(4)
        mujoco.mju_mat2Quat(q_WP, self._R_WP.reshape(9))
        mujoco.mju_negQuat(self._q_PW, q_WP)
        g = np.asarray(model.opt.gravity, dtype=float)
        self._g_W = g.copy()
        gn = np.linalg.norm(g)
        self._n_g = self._R_WP.T @ g / gn if gn > 0 else np.zeros(3)
        # hemisphere axes in F_i
        self._hemi = []
        for i in range(n):
            a = None
            if hemisphere_F is not None and i < len(hemisphere_F):
                a = hemisphere_F[i]
            elif hemisphere_F is None:
                R_WF, p_WF = self._frame_pose(i)
                a = R_WF.T @ (d.geom_xpos[self._tip[i]] - p_WF)
            if a is not None:
                a = np.asarray(a, dtype=float)
                nrm = np.linalg.norm(a)
                a = a / nrm if nrm > 1e-12 * max(length_scale, 1.0) else None
            self._hemi.append(a)
        self._out = {nm: np.zeros(sz) for nm, sz, _ in self.outputs}
        self._t0 = 0.0
        self._k = 0
        self.reset(0.0)

    def _frame_pose(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        kind, k = self._frames[i]
        d = self.data
        if kind == "site":
            return d.site_xmat[k].reshape(3, 3), d.site_xpos[k]
        return d.xmat[k].reshape(3, 3), d.xpos[k]

    # ------------------------------------------------------------------ contract
    def reset(self, t0: float = 0.0) -> None:
        """The initial state at time t0: q0 and the object's pose from the data (or
        the keyframe / qpos0), zero velocities, zero torque; then ``mj_forward``."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        if self._keyframe is not None:
            mujoco.mj_resetDataKeyframe(m, d, self._keyframe)
        d.qvel[:] = 0.0
        if self._q0 is not None:
            d.qpos[self._qadr] = self._q0
        if self._object_pose is not None:
            p, q = self._object_pose
            d.qpos[self._obj_qadr : self._obj_qadr + 3] = p
            d.qpos[self._obj_qadr + 3 : self._obj_qadr + 7] = q
        d.ctrl[:] = 0.0
        d.qfrc_applied[:] = 0.0
        d.xfrc_applied[:] = 0.0
        self._tau[:] = 0.0
        self._t0 = float(t0)
        self._k = 0
        d.time = self._t0
        self._badqacc = int(d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number)
        self._apply(self._t0)
        mujoco.mj_forward(m, d)
        self._sense()

    def initialize(self, t0: float, t_end: float) -> None:
        self.reset(t0)

    @property
    def time(self) -> float:
        return self._t0 + self._k * self.timestep

    def sensors(self):
        o = self._out
        return (
            o["q"].copy(),
            o["n_g"].copy(),
            o["p_fc"].copy(),
            o["contact_valid"].astype(bool),
        )

    def values(self) -> np.ndarray:
        return np.concatenate([self._out[nm].astype(float) for nm, _, _ in self.outputs])

    def output(self, name: str) -> np.ndarray:
        """One output by name (a copy; Boolean outputs as bool arrays)."""
        v = self._out[name].copy()
        ty = dict((nm, t) for nm, _, t in self.outputs)[name]
        return v.astype(bool) if ty == "Boolean" else v

    def set_tau(self, tau) -> None:
        t = np.asarray(tau, dtype=float).reshape(-1)
        if t.shape[0] != self.n_joints:
            raise ValueError(f"tau: expected length {self.n_joints}, got {t.shape[0]}")
        bad = np.flatnonzero(~np.isfinite(t))
        if bad.size:
            raise ValueError(f"tau[{int(bad[0])}] is not finite ({t[bad[0]]})")
        self._tau[:] = t

    def do_step(self, t: float, h: float) -> None:
        dt = self.timestep
        if not (math.isfinite(h) and h > 0):
            raise ValueError(f"h = {h}: must be finite and > 0")
        k = round(h / dt)
        if k < 1 or abs(k * dt - h) > 1e-9 * h:
            raise ValueError(f"h = {h} s is not a multiple of the plant's timestep {dt} s")
        now = self.time
        tol = 1e-9 * max(abs(t - self._t0), 1.0) + 2.2e-16 * abs(t)
        if abs(t - now) > tol:
            raise ValueError(f"do_step(t = {t}): the plant is at t = {now}")
        m, d = self.model, self.data
        if self._act is not None:
            d.ctrl[self._act] = self._tau
        else:
            d.qfrc_applied[self._dadr] = self._tau
        for _ in range(k):
            ts = self.time
            self._apply(ts)
            d.time = ts
            mujoco.mj_step(m, d)
            self._k += 1
            nb = int(d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number)
            if nb != self._badqacc or not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
                self._badqacc = nb
                raise RuntimeError(f"MuJoCo step from t = {ts} diverged (bad or non-finite acceleration)")
        te = self.time
        d.time = te
        self._apply(te)
        mujoco.mj_forward(m, d)
        self._sense()

    def close(self) -> None:
        pass

    # ------------------------------------------------------------------ extras
    def mjcf(self) -> str:
        """The model as MJCF text (``MjSpec.to_xml``; MuJoCo writes 6 significant
        digits)."""
        return self.spec.to_xml()

    def write_mjcf(self, path: str | Path) -> Path:
        p = Path(path)
        p.write_text(self.mjcf(), encoding="utf-8")
        return p

    def fingertip_frames(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(p_PF, R_PF) of every fingertip base frame at the current state."""
        out = []
        for i in range(self.n_contacts):
            R, p = self._frame_pose(i)
            out.append((self._R_WP.T @ (p - self._p_WP), self._R_WP.T @ R))
        return out

    def fingertip_centres(self) -> np.ndarray:
        """The fingertip geoms' centres in P, (n, 3)."""
        d = self.data
        return (self._R_WP.T @ (d.geom_xpos[self._tip] - self._p_WP).T).T

    def set_joint_positions(self, q) -> None:
        """Kinematics only: q (controller order) into qpos and ``mj_kinematics``
        (for frame checks; the dynamic state is otherwise left alone)."""
        self.data.qpos[self._qadr] = np.asarray(q, dtype=float)
        mujoco.mj_kinematics(self.model, self.data)

    # ------------------------------------------------------------------ internals
    def _apply(self, t: float) -> None:
        """The object's external wrench at time t (xfrc_applied, at its CoM, world
        frame) and the onset scale of the disturbances."""
        d = self.data
        w = np.zeros(6)
        for e in self._wrench:
            if e["kind"] == "step":
                if t >= e["t0_s"]:
                    w += e["w"]
            else:
                s = min(max((t - e["t0_s"]) / (e["t1_s"] - e["t0_s"]), 0.0), 1.0)
                w += s * np.asarray(e["w"], dtype=float)
        F = self._R_WP @ w[:3]
        T = self._R_WP @ w[3:]
        if self._rise > 0.0:
            s = _rise_scale(self._rise, t - self._t0)
            F = F * s - (1.0 - s) * self.model.body_mass[self._obj] * self._g_W
            T = T * s
            self.model.dof_damping[self._dadr] = self._damping0 * s
        d.xfrc_applied[self._obj, :3] = F
        d.xfrc_applied[self._obj, 3:] = T

    def _sense(self) -> None:
        m, d, o = self.model, self.data, self._out
        n = self.n_contacts
        o["q"][:] = d.qpos[self._qadr]
        o["qd"][:] = d.qvel[self._dadr]
        o["n_g"][:] = self._n_g
        R_WP, p_WP = self._R_WP, self._p_WP
        o["object_position"][:] = R_WP.T @ (d.xpos[self._obj] - p_WP)
        q = np.zeros(4)
        mujoco.mju_mulQuat(q, self._q_PW, d.xquat[self._obj])
        o["object_orientation"][:] = q
        for key in ("p_fc", "contact_valid", "contact_force", "required_friction", "slipping"):
            o[key][:] = 0.0
        # per finger: summed force on the object, the deepest contact's geometry
        F = np.zeros((n, 3))
        deep = [None] * n
        touching = [False] * n
        nc = d.ncon
        if nc:
            g1 = d.contact.geom1[:nc]
            g2 = d.contact.geom2[:nc]
            dist = d.contact.dist[:nc]
        for c in range(nc):
            a, b = int(g1[c]), int(g2[c])
            if a in self._geom_finger and b in self._obj_geoms:
                i, sgn = self._geom_finger[a], 1.0
            elif b in self._geom_finger and a in self._obj_geoms:
                i, sgn = self._geom_finger[b], -1.0
            else:
                continue
            mujoco.mj_contactForce(m, d, c, self._f6)
            fr = d.contact.frame[c].reshape(3, 3)  # rows: normal (geom1 -> geom2), t1, t2
            f_W = sgn * (fr.T @ self._f6[:3])  # on the object (geom2 for sgn = +1)
            F[i] += f_W
            if dist[c] < 0.0 or self._f6[0] > 0.0:
                touching[i] = True
            if deep[i] is None or dist[c] < deep[i][0]:
                deep[i] = (float(dist[c]), d.contact.pos[c].copy(), sgn * fr[0].copy())
        R_WO = d.xmat[self._obj].reshape(3, 3)
        for i in range(n):
            if not touching[i]:
                continue
            _, p_W, n_c = deep[i]
            n_c = n_c / np.linalg.norm(n_c)
            R_WF, p_WF = self._frame_pose(i)
            o["p_fc"][3 * i : 3 * i + 3] = R_WF.T @ (p_W - p_WF)
            a = self._hemi[i]
            on_hemi = True if a is None else float((R_WF @ a) @ n_c) >= 0.0
            o["contact_valid"][i] = 1.0 if on_hemi else 0.0
            R_WC = contact_frame(n_c, R_WO)
            f_C = R_WC.T @ F[i]
            o["contact_force"][3 * i : 3 * i + 3] = f_C
            o["required_friction"][i] = required_friction(math.hypot(f_C[0], f_C[1]), f_C[2])
            mujoco.mj_jac(m, d, self._jacp, None, p_W, int(self._tip_body[i]))
            mujoco.mj_jac(m, d, self._jacp2, None, p_W, int(self._obj))
            v_rel = (self._jacp - self._jacp2) @ d.qvel
            v_t = v_rel - n_c * float(n_c @ v_rel)
            o["slipping"][i] = 1.0 if np.linalg.norm(v_t) > self.slip_threshold_m_per_s else 0.0


def _check_timestep(dt: float, sample_period: float) -> None:
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"timestep = {dt}: must be finite and > 0")
    k = round(sample_period / dt)
    if k < 1 or abs(k * dt - sample_period) > 1e-9 * sample_period:
        raise ValueError(
            f"timestep = {dt} s does not divide the sample period {sample_period} s"
        )
