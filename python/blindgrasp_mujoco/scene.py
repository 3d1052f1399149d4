"""Scene data of the project's scenarios for another engine (format ``blindgrasp-scene``,
version 1, written by ``grasp-runner mujoco-data``; the layout is
``plant/src/export.rs``): loaded and checked before anything is built.

Frames: everything is in the palm frame P (the MuJoCo world), quaternions (w, x, y, z),
SI units.
"""

from __future__ import annotations

import copy
import json
import math
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .model import quat_to_mat

FORMAT = "blindgrasp-scene"
VERSION = 1

#: The scenes shipped with the package (``blindgrasp_mujoco/scenes/<name>.json``).
SHIPPED = ("paper-sim", "experiment-sphere", "experiment-box")


class SceneError(ValueError):
    """Scene data that cannot be used; the message names the file and the field."""


def shipped_scenes() -> tuple[str, ...]:
    return SHIPPED


def _read_shipped(name: str) -> tuple[dict, str]:
    f = resources.files("blindgrasp_mujoco").joinpath("scenes").joinpath(f"{name}.json")
    return json.loads(f.read_text(encoding="utf-8")), f"shipped scene {name!r}"


def load_scene(scene: str | Path | dict) -> dict:
    """The scene data of ``scene``: a shipped name (:data:`SHIPPED`), a path to a JSON
    file, or an already loaded dict; checked by :func:`validate_scene`."""
    if isinstance(scene, dict):
        data, where = scene, "scene data"
    elif isinstance(scene, str) and scene in SHIPPED:
        data, where = _read_shipped(scene)
    else:
        p = Path(scene)
        if not p.is_file():
            raise SceneError(
                f"scene {str(scene)!r}: neither a shipped scene ({', '.join(SHIPPED)}) "
                "nor a file"
            )
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except json.JSONDecodeError as e:
            raise SceneError(f"{p}: not JSON ({e})") from None
        where = str(p)
    validate_scene(data, where)
    return data


def _fail(where: str, field: str, why: str) -> None:
    raise SceneError(f"{where}: field {field!r} {why}")


def _get(d: Any, key: str, where: str, path: str) -> Any:
    if not isinstance(d, dict) or key not in d:
        _fail(where, f"{path}{key}", "is missing")
    return d[key]


def _num(v: Any, where: str, field: str, *, positive=False, nonneg=False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        _fail(where, field, f"must be a finite number, got {v!r}")
    if positive and not v > 0:
        _fail(where, field, f"must be > 0, got {v!r}")
    if nonneg and not v >= 0:
        _fail(where, field, f"must be >= 0, got {v!r}")
    return float(v)


def _vec(v: Any, n: int, where: str, field: str) -> list[float]:
    if not isinstance(v, list) or len(v) != n:
        _fail(where, field, f"must be a list of {n} numbers, got {v!r}")
    return [_num(x, where, f"{field}[{k}]") for k, x in enumerate(v)]


def _unit_quat(v: Any, where: str, field: str) -> None:
    q = _vec(v, 4, where, field)
    if abs(math.sqrt(sum(x * x for x in q)) - 1.0) > 1e-9:
        _fail(where, field, f"must be a unit quaternion (w, x, y, z), got {q}")


def validate_scene(d: dict, where: str = "scene data") -> None:
    """Checks format, version and every field the plant reads; a failure is a
    :class:`SceneError` naming ``where`` and the field."""
    if not isinstance(d, dict):
        raise SceneError(f"{where}: not a JSON object")
    fmt = _get(d, "format", where, "")
    if fmt != FORMAT:
        _fail(where, "format", f"must be {FORMAT!r}, got {fmt!r}")
    ver = _get(d, "version", where, "")
    if ver != VERSION:
        _fail(where, "version", f"must be {VERSION} (this reader's), got {ver!r}")
    if not isinstance(_get(d, "scenario", where, ""), str):
        _fail(where, "scenario", "must be a string")
    for k in ("length_scale", "mass_scale", "sample_period_s", "fingertip_radius_m"):
        _num(_get(d, k, where, ""), where, k, positive=True)
    _num(_get(d, "duration_s", where, ""), where, "duration_s", nonneg=True)
    names = _get(d, "joint_names", where, "")
    fingers = _get(d, "fingers", where, "")
    if not isinstance(fingers, list) or not fingers:
        _fail(where, "fingers", "must be a non-empty list")
    m = 3 * len(fingers)
    if not isinstance(names, list) or len(names) != m or not all(isinstance(s, str) for s in names):
        _fail(where, "joint_names", f"must be {m} strings (3 per finger)")
    for i, f in enumerate(fingers):
        fp = f"fingers[{i}]."
        if not isinstance(_get(f, "finger", where, fp), str):
            _fail(where, fp + "finger", "must be a string")
        bodies = _get(f, "bodies", where, fp)
        if not isinstance(bodies, list) or len(bodies) != 3:
            _fail(where, fp + "bodies", "must be a list of 3 bodies")
        for k, b in enumerate(bodies):
            bp = f"{fp}bodies[{k}]."
            jn = _get(b, "joint_name", where, bp)
            if jn != names[3 * i + k]:
                _fail(where, bp + "joint_name", f"is {jn!r}, joint_names[{3 * i + k}] is {names[3 * i + k]!r}")
            _vec(_get(b, "pos_m", where, bp), 3, where, bp + "pos_m")
            _unit_quat(_get(b, "quat_wxyz", where, bp), where, bp + "quat_wxyz")
            ax = _vec(_get(b, "axis", where, bp), 3, where, bp + "axis")
            if abs(math.sqrt(sum(x * x for x in ax)) - 1.0) > 1e-9:
                _fail(where, bp + "axis", f"must be a unit vector, got {ax}")
            lo = _num(_get(b, "lower_rad", where, bp), where, bp + "lower_rad")
            hi = _num(_get(b, "upper_rad", where, bp), where, bp + "upper_rad")
            if not lo < hi:
                _fail(where, bp + "upper_rad", f"must be > lower_rad ({lo}), got {hi}")
            _num(_get(b, "mass_kg", where, bp), where, bp + "mass_kg", positive=True)
            _vec(_get(b, "com_m", where, bp), 3, where, bp + "com_m")
            I = _get(b, "inertia_kgm2", where, bp)
            if not isinstance(I, list) or len(I) != 3:
                _fail(where, bp + "inertia_kgm2", "must be a 3x3 matrix")
            for r in range(3):
                _vec(I[r], 3, where, f"{bp}inertia_kgm2[{r}]")
        _vec(_get(f, "fingertip_frame_pos_m", where, fp), 3, where, fp + "fingertip_frame_pos_m")
        _unit_quat(_get(f, "fingertip_frame_quat_wxyz", where, fp), where, fp + "fingertip_frame_quat_wxyz")
        _vec(_get(f, "fingertip_centre_F_m", where, fp), 3, where, fp + "fingertip_centre_F_m")
    _vec(_get(d, "q0_rad", where, ""), m, where, "q0_rad")
    o = _get(d, "object", where, "")
    shape = _get(o, "shape", where, "object.")
    if shape == "box":
        sz = _vec(_get(o, "size_m", where, "object."), 3, where, "object.size_m")
        if not all(s > 0 for s in sz):
            _fail(where, "object.size_m", f"must be > 0, got {sz}")
    elif shape == "sphere":
        _num(_get(o, "radius_m", where, "object."), where, "object.radius_m", positive=True)
    else:
        _fail(where, "object.shape", f"must be 'box' or 'sphere', got {shape!r}")
    _num(_get(o, "mass_kg", where, "object."), where, "object.mass_kg", positive=True)
    inert = _vec(_get(o, "inertia_diag_kgm2", where, "object."), 3, where, "object.inertia_diag_kgm2")
    if not all(x > 0 for x in inert):
        _fail(where, "object.inertia_diag_kgm2", f"must be > 0, got {inert}")
    _vec(_get(o, "position_P_m", where, "object."), 3, where, "object.position_P_m")
    _unit_quat(_get(o, "quat_PO_wxyz", where, "object."), where, "object.quat_PO_wxyz")
    c = _get(d, "contact", where, "")
    _num(_get(c, "mu", where, "contact."), where, "contact.mu", positive=True)
    _vec(_get(d, "gravity_P_m_per_s2", where, ""), 3, where, "gravity_P_m_per_s2")
    _num(_get(d, "joint_damping_Nms_per_rad", where, ""), where, "joint_damping_Nms_per_rad", nonneg=True)
    _num(_get(d, "joint_armature_kgm2", where, ""), where, "joint_armature_kgm2", nonneg=True)
    wr = _get(d, "wrench", where, "")
    if not isinstance(wr, list):
        _fail(where, "wrench", "must be a list")
    for k, w in enumerate(wr):
        wp = f"wrench[{k}]."
        kind = _get(w, "kind", where, wp)
        if kind not in ("step", "ramp"):
            _fail(where, wp + "kind", f"must be 'step' or 'ramp', got {kind!r}")
        t0 = _num(_get(w, "t0_s", where, wp), where, wp + "t0_s")
        t1 = _num(_get(w, "t1_s", where, wp), where, wp + "t1_s")
        if kind == "ramp" and not t1 > t0:
            _fail(where, wp + "t1_s", f"must be > t0_s ({t0}) for a ramp, got {t1}")
        _vec(_get(w, "w", where, wp), 6, where, wp + "w")
    _num(_get(d, "disturbance_rise_time_s", where, ""), where, "disturbance_rise_time_s", nonneg=True)
    sup = _get(d, "support", where, "")
    if sup is not None:
        n = _vec(_get(sup, "normal_P", where, "support."), 3, where, "support.normal_P")
        if abs(math.sqrt(sum(x * x for x in n)) - 1.0) > 1e-9:
            _fail(where, "support.normal_P", f"must be a unit vector, got {n}")
        _num(_get(sup, "offset_m", where, "support."), where, "support.offset_m")
        _num(_get(sup, "mu", where, "support."), where, "support.mu", nonneg=True)
    ic = _get(d, "initial_contacts", where, "")
    if not isinstance(ic, list) or len(ic) != len(fingers):
        _fail(where, "initial_contacts", f"must be a list of {len(fingers)} contacts")
    for i, x in enumerate(ic):
        ip = f"initial_contacts[{i}]."
        _vec(_get(x, "p_c_P_m", where, ip), 3, where, ip + "p_c_P_m")
        _vec(_get(x, "p_fc_F_m", where, ip), 3, where, ip + "p_fc_F_m")
        _num(_get(x, "normal_force_N", where, ip), where, ip + "normal_force_N")
    samples = _get(d, "fk_samples", where, "")
    if not isinstance(samples, list):
        _fail(where, "fk_samples", "must be a list")
    n = len(fingers)
    for s_i, s in enumerate(samples):
        sp = f"fk_samples[{s_i}]."
        _vec(_get(s, "q_rad", where, sp), m, where, sp + "q_rad")
        for key in ("fingertip_frame_pos_P_m", "fingertip_frame_quat_P_wxyz", "fingertip_centre_P_m"):
            v = _get(s, key, where, sp)
            size = 4 if "quat" in key else 3
            if not isinstance(v, list) or len(v) != n:
                _fail(where, sp + key, f"must be a list of {n} entries")
            for i, e in enumerate(v):
                _vec(e, size, where, f"{sp}{key}[{i}]")


def with_support_plane(scene: str | Path | dict, depth_m: float | None = None,
                       mu: float = 0.5) -> dict:
    """The scene data with a support plane (a table) under the object, as the plant FMU's
    ``support_plane`` parameter places it (plant/src/model/config.rs,
    ``SupportPlane::below``): normal against gravity, ``depth_m`` below the object's
    lowest point at t = 0 along gravity (None: 0.02 m x the length scale), object-plane
    friction ``mu``. A scene without gravity cannot have one (ValueError)."""
    data = copy.deepcopy(load_scene(scene))
    g = np.asarray(data["gravity_P_m_per_s2"], dtype=float)
    if not (np.all(np.isfinite(g)) and np.linalg.norm(g) > 0.0):
        raise ValueError("support plane: the plane's normal is against gravity, and this scene "
                         "has none")
    depth = 0.02 * float(data["length_scale"]) if depth_m is None else float(depth_m)
    if not math.isfinite(depth):
        raise ValueError(f"support plane: depth_m must be finite, got {depth_m}")
    if not (math.isfinite(mu) and mu >= 0.0):
        raise ValueError(f"support plane: mu must be finite and >= 0, got {mu}")
    n = -g / np.linalg.norm(g)
    o = data["object"]
    p = np.asarray(o["position_P_m"], dtype=float)
    if o["shape"] == "sphere":
        lowest = float(n @ p) - float(o["radius_m"])
    else:
        R = quat_to_mat(o["quat_PO_wxyz"])
        h = 0.5 * np.asarray(o["size_m"], dtype=float)
        corners = [np.array([sx, sy, sz]) * h for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        lowest = min(float(n @ (p + R @ c)) for c in corners)
    data["support"] = {"normal_P": [float(v) for v in n], "offset_m": lowest - depth, "mu": float(mu)}
    return data
