"""A joint-space holding controller for tests and checks (not the paper's controller),
as the project's ``plant/src/hold.rs``: PD to the initial grasp, gravity compensation
and a constant squeeze,

    tau = K_p (q0 - q) - K_d qd + g(q) + tau_sq,   tau_sq = sum_i J_v,i^T f_i,

with f_i the initial contact force of contact i at its initial contact point: the
data's normal force along the initial normal (from the fingertip centre through the
contact point into the object) plus the tangential force that balances the object's
weight and the wrench at t = 0 (the least-norm solution of the object's six
equilibrium equations; the data gives the normal forces only), so that the initial
grasp is an equilibrium as in the project's ``hold_state``. The gains default to the
scenario files' ``[hold]`` gains (examples/scenarios/*.toml). Sampled like a digital controller: :meth:`torques` once per period.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .plant import MujocoPlant


#: The scenario files' [hold] gains (K_p [N m/rad], K_d [N m s/rad]).
HOLD_GAINS = {
    "paper-sim": (20.0, 2.0),
    "experiment-sphere": (2.0, 0.005),
    "experiment-box": (2.0, 0.005),
}


def initial_contact_forces(scene: dict, centres: np.ndarray) -> np.ndarray:
    """(n, 3) forces in P the fingers apply on the object in the initial grasp: the
    data's normal forces along the initial normals plus the least-norm tangential
    forces that make the object's wrench zero (gravity and the wrench at t = 0)."""
    ic = scene["initial_contacts"]
    n = len(ic)
    o = scene["object"]
    p_o = np.asarray(o["position_P_m"], dtype=float)
    g = np.asarray(scene["gravity_P_m_per_s2"], dtype=float)
    w0 = np.zeros(6)
    for e in scene["wrench"]:
        if e["t0_s"] <= 0.0 and (e["kind"] == "step" or e["t1_s"] <= 0.0):
            w0 += np.asarray(e["w"], dtype=float)
    F_ext = o["mass_kg"] * g + w0[:3]
    T_ext = w0[3:].copy()
    f = np.zeros((n, 3))
    A = np.zeros((6, 2 * n))
    for i, c in enumerate(ic):
        p = np.asarray(c["p_c_P_m"], dtype=float)
        nc = p - centres[i]
        nc /= np.linalg.norm(nc)
        t1 = np.cross(nc, [1.0, 0.0, 0.0])
        if np.linalg.norm(t1) < 0.5:
            t1 = np.cross(nc, [0.0, 1.0, 0.0])
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(nc, t1)
        f[i] = float(c["normal_force_N"]) * nc
        r = p - p_o
        for k, t in enumerate((t1, t2)):
            A[:3, 2 * i + k] = t
            A[3:, 2 * i + k] = np.cross(r, t)
        F_ext += f[i]
        T_ext += np.cross(r, f[i])
    x = np.linalg.lstsq(A, -np.concatenate([F_ext, T_ext]), rcond=None)[0]
    for i in range(n):
        f[i] += A[:3, 2 * i] * x[2 * i] + A[:3, 2 * i + 1] * x[2 * i + 1]
    return f


class HoldController:
    def __init__(
        self,
        plant: MujocoPlant,
        *,
        kp: float | None = None,
        kd: float | None = None,
        squeeze: float = 1.0,
    ):
        sc = plant.scene
        if sc is None:
            raise ValueError("HoldController needs a plant built from scene data")
        ls = plant.length_scale
        kp0, kd0 = HOLD_GAINS.get(sc["scenario"], (2.0 * ls, 0.005 * ls))
        self.kp = kp0 if kp is None else kp
        self.kd = kd0 if kd is None else kd
        self.q0 = np.asarray(sc["q0_rad"], dtype=float)
        m, d = plant.model, plant.data
        plant.reset(plant.time)
        c = plant.fingertip_centres()
        self.tau_sq = np.zeros(plant.n_joints)
        jac = np.zeros((3, m.nv))
        self.f_P = initial_contact_forces(sc, c)
        for i, ic in enumerate(sc["initial_contacts"]):
            p = np.asarray(ic["p_c_P_m"], dtype=float)
            f = squeeze * self.f_P[i]
            mujoco.mj_jac(m, d, jac, None, p, int(plant._tip_body[i]))
            self.tau_sq += (jac.T @ f)[plant._dadr]
        self._plant = plant

    def torques(self) -> np.ndarray:
        p = self._plant
        d = p.data
        q = d.qpos[p._qadr]
        qd = d.qvel[p._dadr]
        g = d.qfrc_bias[p._dadr]  # gravity (+ Coriolis, small) at the sensed state
        return self.kp * (self.q0 - q) - self.kd * qd + g + self.tau_sq


def run_hold(
    plant: MujocoPlant,
    t_end: float,
    *,
    hold: bool = True,
    kp: float | None = None,
    kd: float | None = None,
    record=None,
) -> dict:
    """Runs the plant from its initial state for t_end with the hold torque (or zero
    torque), one sample period T_s at a time; returns the object's displacement and
    the outputs' history (``record`` names outputs to keep, default all)."""
    Ts = plant.sample_period
    plant.initialize(0.0, t_end)
    ctl = HoldController(plant, kp=kp, kd=kd) if hold else None
    plant.initialize(0.0, t_end)
    p0 = plant.output("object_position")
    k_end = round(t_end / Ts)
    hist = {nm: [] for nm, _, _ in plant.outputs} if record is None else {nm: [] for nm in record}
    hist["time"] = []
    for k in range(k_end + 1):
        hist["time"].append(k * Ts)
        for nm in hist:
            if nm != "time":
                hist[nm].append(plant.output(nm))
        if k == k_end:
            break
        plant.set_tau(ctl.torques() if ctl else np.zeros(plant.n_joints))
        plant.do_step(k * Ts, Ts)
    out = {nm: np.array(v) for nm, v in hist.items()}
    out["displacement"] = np.linalg.norm(out["object_position"] - p0, axis=1) if "object_position" in out else None
    return out
