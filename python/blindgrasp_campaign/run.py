"""One run of a campaign: one co-simulation of the controller FMU and the plant FMU,
reduced to one row of metrics.

Two engines do the co-simulation:

* ``python`` (default): the fmpy master of :mod:`blindgrasp_cosim`, in the worker's
  process. The tactile measurement model (noise, bias, dropouts) runs here, as the
  master's ``tactile_hook`` between the plant's ``p_fc``/``contact_valid`` outputs and
  the controller's inputs.
* ``rust``: the Rust master of ``grasp-runner`` (the ``fmi`` crate importer), one
  long-lived ``grasp-runner serve`` per worker process (:mod:`.serve`: the FMUs loaded
  once, the recording back as float64 values). The tactile model goes with each run as
  a table of its random parts (:meth:`TactileModel.table`), applied by the Rust master
  where the fmpy master applies the hook: the rows are the python engine's, value for
  value (tests/test_campaign_serve.py, every study's small version). No MuJoCo plant.

:func:`execute` never raises for a failed co-simulation: the row then has
``ok = False`` and ``error`` says why.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
import os
import stat
import subprocess
import tempfile
import time
import tomllib
import traceback
from pathlib import Path

import numpy as np

from .spec import PARAMS, RunSpec, palm_frames
from .tactile import TactileModel, tactile_model  # noqa: F401 (re-exported)
from .transport import StoreError, write_atomic

REPO = Path(__file__).resolve().parents[2]
SCENARIO_DIR = REPO / "examples" / "scenarios"
BASE_SCENARIO = "paper-sim"
#: The scenario of each `hand` choice.
HAND_SCENARIO = {"paper-10x": BASE_SCENARIO, "allegro": "experiment-box"}
N_CONTACTS = 3
# Fingertip-centre offsets in the fingertip frames F_i (index, middle, thumb) of the
# real Allegro [m] and its fingertip radius (the plant's hand data); times the length scale.
TIP_CENTRE_F_M = np.array([[0.0, 0.0, 0.0267], [0.0, 0.0, 0.0267], [0.0, 0.0, 0.0423]])
FINGERTIP_RADIUS_M = 0.012
NO_GRAVITY_M_PER_S2 = 1e-9
SOLVER_CODES = (-1, 0, 1, 2, 10, 11, 12, 13, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30)

# -- scenario readings ----------------------------------------------------------------------


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {v!r} to TOML")


def to_toml(doc: dict) -> str:
    """TOML text of a scenario-shaped dict (scalars, arrays, tables, arrays of tables)."""
    out = []
    for k, v in doc.items():
        if not isinstance(v, (dict, list)) or (isinstance(v, list) and v and not isinstance(v[0], dict)):
            out.append(f"{k} = {_toml_value(v)}")
    for k, v in doc.items():
        if isinstance(v, dict):
            out.append(f"\n[{k}]")
            out.extend(f"{kk} = {_toml_value(vv)}" for kk, vv in v.items())
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            for item in v:
                out.append(f"\n[[{k}]]")
                out.extend(f"{kk} = {_toml_value(vv)}" for kk, vv in item.items())
    return "\n".join(out) + "\n"


def scenario_doc(name: str = BASE_SCENARIO) -> dict:
    """A built-in scenario's document (a fresh copy: callers edit it)."""
    return copy.deepcopy(_scenario_doc(name))


@functools.lru_cache(maxsize=8)
def _scenario_doc(name: str) -> dict:
    with open(SCENARIO_DIR / f"{name}.toml", "rb") as f:
        return tomllib.load(f)


def reading_scenario(params: dict, cache_dir: Path) -> str:
    """The plant's ``scenario`` for a run: the built-in name when no reading changes it,
    else a TOML file (content-addressed in ``cache_dir``) with the reading applied."""
    text = reading_text(params)
    if text is None:
        return hand_scenario(params)
    path = cache_dir / f"scenario-{hashlib.sha1(text.encode()).hexdigest()[:12]}.toml"
    if not path.exists():
        cache_dir.mkdir(parents=True, exist_ok=True)
        write_atomic(path, text.encode())
    return str(path)


def reading_text(params: dict) -> str | None:
    """The TOML text of a run's scenario reading (:func:`reading_scenario`), or None when
    the run uses its hand's built-in scenario unchanged."""
    base = hand_scenario(params)
    edits = {}
    if params.get("gravity_on", True) is False:
        edits["gravity"] = False
    if "hand_mass_scale" in params:
        edits["hand_mass_scale"] = float(params["hand_mass_scale"])
    if int(params.get("palm_frame", -1)) >= 0:
        edits["palm_frame"] = int(params["palm_frame"])
    offset = (float(params.get("object_offset_y_m", 0.0)), float(params.get("object_offset_z_m", 0.0)))
    if offset != (0.0, 0.0):
        edits["object_offset"] = offset
    if not edits:
        return None
    doc = scenario_doc(base)
    if edits.get("gravity") is False:
        # No gravity term, but a defined n_g: the plant derives its n_g output from the
        # gravity vector, and the controller rejects n_g = 0 (status 27) at every tick.
        # 1e-9 m/s² keeps the direction with a weight of 5e-11 N on the box (the
        # controller's own gravity is 0, so its ĝ is 0).
        doc["gravity"]["acceleration_m_per_s2"] = NO_GRAVITY_M_PER_S2
        doc["name"] = doc["name"] + "-nogravity"
    if "hand_mass_scale" in edits:
        doc["hand"]["mass_scale"] = edits["hand_mass_scale"]
        doc["name"] = doc["name"] + f"-mass{edits['hand_mass_scale']:g}"
    if "palm_frame" in edits:
        k = edits["palm_frame"]
        f = palm_frames()[k]
        doc["paper_frame"] = {"rpy_rad": [float(x) for x in f["rpy_rad"]],
                              "origin_in_palm_m": [float(x) for x in f["origin_in_palm_m"]]}
        doc["name"] = doc["name"] + f"-frame{k}"
    if "object_offset" in edits:
        dy, dz = edits["object_offset"]
        g = doc["grasp"]
        # p_o + R_xyz(γ_a) (0, dy, dz): the offset in the task frame A of (6), (7), in P
        R = _rot_xyz(g["task_orientation_rad"])
        g["object_position_m"] = [float(x) for x in np.asarray(g["object_position_m"], float)
                                  + R @ np.array([0.0, dy, dz])]
        doc["name"] = doc["name"] + f"-offset{dy:g},{dz:g}"
    return to_toml(doc)


def _rot_xyz(g) -> np.ndarray:
    """R_x(γ1) R_y(γ2) R_z(γ3) of (7) (plant/src/grasp.rs ``rot_xyz``)."""
    (c1, c2, c3), (s1, s2, s3) = np.cos(g), np.sin(g)
    rx = np.array([[1, 0, 0], [0, c1, -s1], [0, s1, c1]])
    ry = np.array([[c2, 0, s2], [0, 1, 0], [-s2, 0, c2]])
    rz = np.array([[c3, -s3, 0], [s3, c3, 0], [0, 0, 1]])
    return rx @ ry @ rz


def hand_scenario(params: dict) -> str:
    """The built-in scenario of the run's `hand`."""
    return HAND_SCENARIO[params.get("hand", PARAMS["hand"].default)]


def scenario_mu(params: dict) -> float:
    if "mu" in params:
        return float(params["mu"])
    return float(scenario_doc(hand_scenario(params))["contact"]["mu"])


#: the controller FMU's enumeration `tangent_reference` (fmu/INTERFACE.md)
TANGENT_REFERENCE_VALUES = {"palm": 0, "task_normal": 1}


def fmu_settings(params: dict, cache_dir: Path, scenario: str | None = None):
    """(law, friction_enforced, t_end, scenario, controller parameters, plant parameters);
    ``scenario`` is the run's scenario already resolved (a worker's file of the text the
    client sent, :func:`run_inputs`), else :func:`reading_scenario` in ``cache_dir``."""
    from blindgrasp_cosim import PAPER_CONTROLLER_PARAMETERS, TABLE_II_CONTROLLER_PARAMETERS

    ctrl = dict(PAPER_CONTROLLER_PARAMETERS)
    if params.get("hand", PARAMS["hand"].default) == "allegro":
        ctrl.update(TABLE_II_CONTROLLER_PARAMETERS)
    plant = {}
    for k, v in params.items():
        p = PARAMS[k]
        if p.target == "controller":
            if k == "tau_limit":
                ctrl["tau_min"], ctrl["tau_max"] = -float(v), float(v)
            elif k == "friction_cone":
                ctrl[k] = {"pyramid": 0, "exact": 1}[v]
            elif k == "cost":
                ctrl[k] = {"torque": 0, "internal_force": 1}[v]
            elif k == "tangent_reference":
                ctrl[k] = TANGENT_REFERENCE_VALUES[v]
            else:
                ctrl[k] = v
        elif p.target == "plant":
            plant[k] = v
    if params.get("gravity_on", True) is False:
        ctrl["gravity"] = 0.0  # the controller's ĝ: no gravity in this reading either
    if "hand_mass_scale" in params:
        ctrl["mass_scale"] = float(params["hand_mass_scale"])
    law = params.get("law", PARAMS["law"].default)
    fe = bool(params.get("friction_enforced", PARAMS["friction_enforced"].default))
    t_end = float(params.get("t_end", PARAMS["t_end"].default))
    scen = scenario if scenario is not None else reading_scenario(params, cache_dir)
    return law, fe, t_end, scen, ctrl, plant


# -- metrics ----------------------------------------------------------------------------------

#: The relative slip tolerance δ (issue #28): a contact is "above μ" at a tick when its β is
#: finite and β > μ (1 + δ). 1000x the round-off of β (~1e-6) and below any physically
#: meaningful difference (friction coefficients are not known to 0.1 %); a settled bonded
#: grasp on the pyramid's edge sits within 1e-3 of μ by construction when μ̂ = μ, α = 0.
SLIP_TOLERANCE = 1e-3
#: The graded thresholds reported beside the criterion: column suffix -> relative excess.
GRADES = (("0p1pct", 1e-3), ("1pct", 1e-2), ("5pct", 5e-2))
#: The controller parameters the metrics need (Theorem 2): law, ε, μ̂, α.
THEOREM2_PARAMETERS = ("mu_hat", "rolling_angle", "epsilon")
CONVENTIONAL_LAWS = ("centroid", "gfo", "conventional-centroid", "conventional-gfo")


def effective_friction(mu_hat: float, alpha: float) -> float:
    """μ̃ = tan(atan μ̂ − α) (control/src/friction.rs ``effective_friction``); NaN where the
    controller refuses the pair (μ̂ <= 0, α < 0, or an empty cone)."""
    if not (math.isfinite(mu_hat) and mu_hat > 0 and math.isfinite(alpha) and alpha >= 0):
        return float("nan")
    ang = math.atan(mu_hat) - alpha
    return math.tan(ang) if ang > 0 else float("nan")


def controller_theorem2_settings(law: str, ctrl: dict, defaults: dict) -> dict:
    """What the controller ran with, for Theorem 2: ``law``, ``mu_hat``, ``rolling_angle``,
    ``epsilon`` (the set values ``ctrl``, else the FMU's start values ``defaults``), and the
    effective ``epsilon_used``, ``mu_tilde`` of its QP (control/src/params.rs
    ``effective_margin_and_friction``: the conventional laws run with ε = 0 and μ̃ = μ̂;
    the proposed law with ε and tan(atan μ̂ − α))."""
    out = {"law": str(law)}
    for k in THEOREM2_PARAMETERS:
        v = ctrl.get(k, defaults.get(k))
        if v is None:
            raise KeyError(f"the controller parameter {k!r} has no value and no start value")
        out[k] = float(v)
    if out["law"] in CONVENTIONAL_LAWS:
        out["epsilon_used"], out["mu_tilde"] = 0.0, out["mu_hat"]
    else:
        out["epsilon_used"] = out["epsilon"]
        out["mu_tilde"] = effective_friction(out["mu_hat"], out["rolling_angle"])
    return out


_START_VALUES: dict = {}


def fmu_start_values(fmu_path) -> dict:
    """The start values of the controller FMU's Float64 parameters (its modelDescription.xml),
    cached per file and modification time."""
    import xml.etree.ElementTree as ET
    import zipfile

    p = Path(fmu_path)
    key = (str(p.resolve()), p.stat().st_mtime_ns)
    if key not in _START_VALUES:
        with zipfile.ZipFile(p) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        vals = {}
        for v in root.iter("Float64"):
            if v.get("causality") == "parameter" and v.get("start") is not None:
                parts = v.get("start").split()
                vals[v.get("name")] = float(parts[0]) if len(parts) == 1 else [float(x) for x in parts]
        _START_VALUES.clear()
        _START_VALUES[key] = vals
    return _START_VALUES[key]


def cone_margin(f, mu_tilde: float):
    """m(f) = (μ̃ f_n − ‖(f_x, f_y)‖)/√2 of contact forces ``f`` (..., 3) in a contact frame:
    >= ε when the pyramid (17) Λ(μ̃′)z >= ε holds, >= 0 inside the μ̃ cone."""
    f = np.asarray(f, dtype=float)
    return (mu_tilde * f[..., 2] - np.hypot(f[..., 0], f[..., 1])) / math.sqrt(2.0)


def _times(t, mask):
    return (float(t[mask][0]), float(t[mask][-1])) if mask.any() else (float("nan"), float("nan"))


#: the stability check compares the task error after this fraction of the run (its
#: last quarter) with the error before it
STABLE_SPLIT = 0.75
#: the last quarter may exceed the earlier part's peak by this fraction: an error that
#: settles from below onto its final value (a reference step) is bounded
STABLE_GROWTH = 0.05


def _window_masks(t):
    """(earlier, last) parts of the stability check: the last quarter of the run and
    the three quarters before it."""
    split = t[0] + STABLE_SPLIT * (t[-1] - t[0])
    last = t >= split - 1e-9
    return ~last, last


def is_stable(r, ok: bool = True) -> bool:
    """Stable, apart from β: the run completed, every recorded signal except
    ``plant.required_friction`` is finite at every row, every contact is valid at the end,
    and the task error is bounded: its largest ‖e_p‖ over the last quarter of the run is
    at most 5 % above that of the three quarters before (or of 1 mm, whichever is
    more), the same for ‖e_o‖ (or 0.01 rad). β = +inf in tension is not instability."""
    if not ok or len(r) < 2:
        return False
    keep = [i for i, c in enumerate(r.columns) if not c.startswith("plant.required_friction")]
    if not np.isfinite(r.data[:, keep]).all():
        return False
    if not (r["plant.contact_valid"][-1] > 0.5).all():
        return False
    t = r["time"]
    e = r["controller.task_error"]
    ep, eo = np.linalg.norm(e[:, :3], axis=1), np.linalg.norm(e[:, 3:6], axis=1)
    first, last = _window_masks(t)
    g = 1.0 + STABLE_GROWTH
    return bool(ep[last].max() <= g * max(ep[first].max(), 1e-3)
                and eo[last].max() <= g * max(eo[first].max(), 1e-2))


def metrics(r, mu: float, controller: dict) -> dict:
    """The row's metrics from a recording (:class:`blindgrasp_cosim.Results`); ``controller``
    is :func:`controller_theorem2_settings` of the run (what the controller ran with)."""
    t = r["time"]
    n_ticks = len(t)
    ts = float(t[1] - t[0]) if n_ticks > 1 else float("nan")
    beta = r["plant.required_friction"]
    f = r["plant.contact_force"]
    valid = r["plant.contact_valid"] > 0.5
    out = {"n_ticks": n_ticks, "sample_period_s": ts, "mu": mu}
    bound = mu * (1.0 + SLIP_TOLERANCE)
    any_above = np.zeros(n_ticks, bool)
    any_tension = np.zeros(n_ticks, bool)
    any_grade = {g: np.zeros(n_ticks, bool) for g, _ in GRADES}
    any_raw = np.zeros(n_ticks, bool)
    for i in range(beta.shape[1]):
        b = beta[:, i]
        fin = np.isfinite(b)
        above = fin & (b > bound)
        raw = fin & (b > mu)
        tension = valid[:, i] & np.isposinf(b)
        any_above |= above & valid[:, i]
        any_tension |= tension
        any_raw |= raw & valid[:, i]
        c = f"c{i + 1}"
        out[f"max_beta_{c}"] = float(b[fin].max()) if fin.any() else float("nan")
        out[f"max_excess_{c}"] = float((b[fin] - mu).max()) if fin.any() else float("nan")
        out[f"time_above_mu_{c}"] = float(above.sum() * ts)
        out[f"time_above_mu_raw_{c}"] = float(raw.sum() * ts)
        for g, rel in GRADES:
            m = fin & (b > mu * (1.0 + rel))
            any_grade[g] |= m & valid[:, i]
            out[f"time_above_mu_{g}_{c}"] = float(m.sum() * ts)
        out[f"first_above_mu_{c}"], out[f"last_above_mu_{c}"] = _times(t, above)
        out[f"tension_time_{c}"] = float(tension.sum() * ts)
        out[f"invalid_ticks_{c}"] = int((~valid[:, i]).sum())
    slip_ticks = any_above | any_tension
    out["time_above_mu_any"] = float(slip_ticks.sum() * ts)
    out["first_above_mu_any"], out["last_above_mu_any"] = _times(t, slip_ticks)
    out["tension_time_any"] = float(any_tension.sum() * ts)
    out["time_above_mu_raw_any"] = float(any_raw.sum() * ts)
    for g, _ in GRADES:
        out[f"time_above_mu_{g}_any"] = float(any_grade[g].sum() * ts)
    out["last_above_mu_1pct_any"] = _times(t, any_grade["1pct"])[1]
    slipping = r["plant.slipping"] > 0.5
    out["slipping_time"] = float(slipping.any(axis=1).sum() * ts)
    e = r["controller.task_error"]
    ep, eo = np.linalg.norm(e[:, :3], axis=1), np.linalg.norm(e[:, 3:6], axis=1)
    out["final_position_error_m"] = float(ep[-1])
    out["final_orientation_error_rad"] = float(eo[-1])
    out["peak_position_error_m"] = float(np.nanmax(ep)) if np.isfinite(ep).any() else float("nan")
    out["peak_orientation_error_rad"] = float(np.nanmax(eo)) if np.isfinite(eo).any() else float("nan")
    out["converged"] = bool(_converges(t, ep) and _converges(t, eo))
    pos = r["plant.object_position"]
    out["object_displacement_m"] = float(np.linalg.norm(pos[-1] - pos[0]))
    out["contacts_valid_at_end"] = bool(valid[-1].all())
    tau = r["controller.tau"]
    out["max_abs_tau_Nm"] = float(np.nanmax(np.abs(tau))) if np.isfinite(tau).any() else float("nan")
    st = r["controller.solver_status"].astype(int)
    codes, counts = np.unique(st, return_counts=True)
    out["solver_status_hist"] = json.dumps({str(int(c)): int(n) for c, n in zip(codes, counts)})
    out["solver_nonzero_ticks"] = int((st != 0).sum())
    out["solver_fallback_ticks"] = int(np.isin(st, (1, 2)).sum())
    out["solver_failed_ticks"] = int((st >= 10).sum())
    # slip: above μ (1 + δ) or in tension (bonded model), or really slipping (compliant model)
    out["slipped"] = bool(out["time_above_mu_any"] > 0 or out["slipping_time"] > 0)
    out["finite"] = bool(np.isfinite(r.data).all())
    out["stable"] = is_stable(r)
    # Theorem 2's claim is about slip of either kind: above μ (1 + δ) or in tension
    # (bonded), or a contact really slipping (friction enforced)
    out.update(theorem2(r, mu, controller, valid, st, out["slipped"]))
    return out


def theorem2(r, mu, controller, valid, status, slipped) -> dict:
    """defs28 item 3: eps0 = max over k, i of m(z_k,i) − m(f_k+1,i) (the plan of row k
    against the plant's contact force of row k + 1, contacts valid at both rows; only the
    recorded instants: between-sample excursions are not seen), its time, the smallest
    planned margin on ticks with solver status 0, Assumption 9, and Theorem 2's claim."""
    t = r["time"]
    mt = float(controller["mu_tilde"])
    eps = float(controller["epsilon_used"])
    n = valid.shape[1]
    z = r["controller.planned_contact_forces"].reshape(len(t), n, 3)
    f = r["plant.contact_force"].reshape(len(t), n, 3)
    mz = cone_margin(z, mt)
    out = {"epsilon_used": eps, "mu_hat_used": float(controller["mu_hat"]), "mu_tilde_used": mt}
    eps0, eps0_t = float("nan"), float("nan")
    if len(t) > 1:
        loss = mz[:-1] - cone_margin(f[1:], mt)
        pair = valid[:-1] & valid[1:] & np.isfinite(loss)
        if pair.any():
            k, i = np.unravel_index(np.argmax(np.where(pair, loss, -np.inf)), loss.shape)
            eps0, eps0_t = float(loss[k, i]), float(t[k])
    out["eps0"], out["eps0_t"] = eps0, eps0_t
    planned = valid & (status == 0)[:, None] & np.isfinite(mz)
    out["min_planned_margin"] = float(mz[planned].min()) if planned.any() else float("nan")
    out["assumption9"] = bool(controller["mu_hat"] <= mu)
    ce = bool(math.isfinite(eps0) and eps >= eps0 and slipped)
    out["theorem2_counterexample"] = ce
    why = []
    if ce:
        if not out["assumption9"]:
            why.append(f"mu_hat {controller['mu_hat']:g} > mu {mu:g}")
        nz = int((status != 0).sum())
        if nz:
            why.append(f"solver status != 0 at {nz} ticks (the QP relaxed (17))")
        # the QP meets (17) to its tolerance (min_planned_margin >= ε - 1.1e-6 in study (a))
        below = valid & (mz < eps - 1e-5 * (1.0 + abs(eps)))
        if below.any():
            why.append(f"planned margin below epsilon at {int(below.any(axis=1).sum())} ticks")
        inv = int((~valid).any(axis=1).sum())
        if inv:
            why.append(f"an invalid contact at {inv} ticks")
        if not why:
            why.append("none found (A9 holds, (17) held at every tick, contacts valid)")
    out["theorem2_failed_assumption"] = "; ".join(why)
    return out


def _converges(t, en) -> bool:
    """Final error below 5 % of its peak and, over the last second, no larger than over
    the second before (the criterion of the co-simulation tests)."""
    if not np.isfinite(en).all():
        return False
    if en[-1] > 0.05 * en.max() + 1e-12:
        return False
    last = en[t >= t[-1] - 1.0]
    before = en[(t >= t[-1] - 2.0) & (t < t[-1] - 1.0)]
    return bool(before.size == 0 or last.max() <= before.max() + 1e-12)


# -- the engines ------------------------------------------------------------------------------


def _simulate_python(params, seed, fmus, cache_dir, scenario=None, mujoco_scene=None):
    from blindgrasp_cosim import run

    law, fe, t_end, scen, ctrl, plant = fmu_settings(params, cache_dir, scenario)
    hook = tactile_model(params, seed)
    if params.get("plant", PARAMS["plant"].default) == "mujoco":
        mj = mujoco_plant(scen, plant, cache_dir, mujoco_scene)
        try:
            r = run(fmus[0], plant=mj, law=law, t_end=t_end, controller_parameters=ctrl,
                    tactile_hook=hook, reuse_extracted=True)
        finally:
            mj.close()
    else:
        r = run(fmus[0], fmus[1], scenario=scen, law=law, friction_enforced=fe, t_end=t_end,
                controller_parameters=ctrl, plant_parameters=plant, tactile_hook=hook,
                reuse_extracted=True)
    extra = {"tactile_dropped": hook.dropped if hook else 0}
    return r, extra


def mujoco_scene(scenario: str, cache_dir: Path):
    """The MuJoCo plant's scene data of a run's scenario: the shipped file of a built-in
    name, else ``grasp-runner mujoco-data`` of the scenario file (a reading), cached by
    the file's content in ``cache_dir`` (``GRASP_RUNNER`` names the binary, else
    ``target/release/grasp-runner`` or ``target/debug/grasp-runner`` of this checkout)."""
    from blindgrasp_mujoco.scene import SHIPPED

    if scenario in SHIPPED:
        return scenario
    text = Path(scenario).read_bytes()
    out = Path(cache_dir) / f"mujoco-{hashlib.sha1(text).hexdigest()[:12]}.json"
    if out.exists():
        return str(out)
    runner = os.environ.get("GRASP_RUNNER")
    if not runner:
        for build in ("release", "debug"):
            cand = REPO / "target" / build / "grasp-runner"
            if cand.is_file():
                runner = str(cand)
                break
    if not runner:
        raise FileNotFoundError("plant = mujoco with a scenario reading needs grasp-runner "
                                "(mujoco-data) to export it: set GRASP_RUNNER or build it "
                                "(cargo build --release -p grasp-runner)")
    tmp = out.with_suffix(f".{os.getpid()}.tmp")
    p = subprocess.run([runner, "mujoco-data", "--scenario", scenario, "--fk-samples", "0",
                        "--out", str(tmp)], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"grasp-runner mujoco-data exit {p.returncode}: {p.stderr.strip()[-400:]}")
    os.replace(tmp, out)
    return str(out)


def mujoco_plant(scenario: str, plant: dict, cache_dir: Path, scene: str | None = None):
    """The MuJoCo plant of a run: its scene (``scene``, a file or a shipped name already
    resolved, else :func:`mujoco_scene` of ``scenario``), the plant parameters
    it shares with the plant FMU (``mu``; ``support_plane``, ``support_depth``,
    ``support_mu``; ``disturbance_rise_time``; spec.MUJOCO_REFUSED are refused there)."""
    from blindgrasp_mujoco import MujocoPlant
    from blindgrasp_mujoco.scene import load_scene, with_support_plane

    data = load_scene(scene if scene is not None else mujoco_scene(scenario, cache_dir))
    if plant.get("support_plane"):
        depth = plant.get("support_depth", -1.0)
        data = with_support_plane(data, None if depth < 0 else depth, plant.get("support_mu", 0.5))
    if plant.get("disturbance_rise_time", 0.0) > 0:
        data = dict(data, disturbance_rise_time_s=float(plant["disturbance_rise_time"]))
    unused = sorted(set(plant) - {"mu", "support_plane", "support_depth", "support_mu",
                                  "disturbance_rise_time"})
    if unused:
        raise ValueError(f"plant = mujoco: no use for {', '.join(unused)}")
    return MujocoPlant(data, mu=plant.get("mu"))


def _arg(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(float(v)) if isinstance(v, float) else str(v)


def rust_command(params, fmus, runner, cache_dir, out_csv=None, scenario=None):
    """``grasp-runner run`` of a run (with ``--out out_csv`` if given); ``[2:]`` of it
    without ``--out`` is the request of ``grasp-runner serve``."""
    law, fe, t_end, scen, ctrl, plant = fmu_settings(params, cache_dir, scenario)
    cmd = [str(runner), "run", "--controller", str(fmus[0]), "--plant", str(fmus[1]),
           "--law", str(law), "--scenario", scen, "--friction-enforced", _arg(fe),
           "--t-end", _arg(t_end)]
    if out_csv is not None:
        cmd += ["--out", str(out_csv)]
    for k, v in ctrl.items():
        cmd += ["--set", f"{k}={_arg(v)}"]
    for k, v in plant.items():
        cmd += ["--plant-set", f"{k}={_arg(v)}"]
    return cmd


def rust_env(cache_dir):
    """The runner's environment: the FMUs are extracted once, into ``fmu-cache`` beside
    the campaign's ``scenarios`` cache (``GRASP_RUNNER_FMU_CACHE``, unless already set),
    instead of in every run."""
    env = dict(os.environ)
    if not env.get("GRASP_RUNNER_FMU_CACHE"):
        env["GRASP_RUNNER_FMU_CACHE"] = str(Path(cache_dir).parent / "fmu-cache")
    return env


def _simulate_rust(params, seed, fmus, cache_dir, runner, scenario=None):
    """The run on this worker's ``grasp-runner serve`` (:mod:`.serve`: one long-lived
    runner per worker process, the FMUs loaded once; the recording comes back as
    float64 values, the same as ``grasp-runner run``'s CSV). The tactile model's random
    parts go with it as a table (:meth:`TactileModel.table`, ``--tactile-table``), which
    the Rust master applies as the fmpy master applies the hook: the same recording."""
    from .serve import run_on_server
    from .tactile import tactile_table, tick_times

    if params.get("plant", PARAMS["plant"].default) == "mujoco":
        raise ValueError("the rust engine has no MuJoCo plant: plant = mujoco needs engine python")
    args = rust_command(params, fmus, runner, cache_dir, None, scenario)[2:]
    law, _, t_end, _, ctrl, _ = fmu_settings(params, cache_dir, scenario)
    period = ctrl.get("sample_period", fmu_start_values(fmus[0]).get("sample_period"))
    table = tactile_table(params, seed, tick_times(t_end, float(period)))
    if table is None:
        r = run_on_server(runner, rust_env(cache_dir), args)
        return r, {"tactile_dropped": 0, "loop_s": r.wall_s, "load_s": r.load_s}
    fd, path = tempfile.mkstemp(prefix="tactile-", suffix=".f64", dir=_mkdir(cache_dir))
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(table.table_bytes())
        r = run_on_server(runner, rust_env(cache_dir), [*args, "--tactile-table", path])
    finally:
        os.unlink(path)
    return r, {"tactile_dropped": table.dropped, "loop_s": r.wall_s, "load_s": r.load_s}


def _mkdir(d: Path) -> Path:
    Path(d).mkdir(parents=True, exist_ok=True)
    return Path(d)


def run_inputs(params: dict, cache_dir: Path) -> dict:
    """What a worker needs of a run besides its parameters and the FMUs, made on the client
    and sent by content (the workers share no files with it): the scenario (a built-in name,
    or the TOML text of the reading), the true μ the metrics use, and for ``plant = mujoco``
    the scene (a shipped name, or its JSON exported here by ``grasp-runner mujoco-data``
    into ``cache_dir``, the client's own cache)."""
    text = reading_text(params)
    out = {"mu": scenario_mu(params)}
    if text is None:
        out["scenario"] = hand_scenario(params)
    else:
        out["scenario_toml"] = text
    if params.get("plant", PARAMS["plant"].default) == "mujoco":
        scen = out.get("scenario") or reading_scenario(params, cache_dir)
        scene = mujoco_scene(scen, cache_dir)
        from blindgrasp_mujoco.scene import SHIPPED

        out["mujoco_scene"] = scene if scene in SHIPPED else {"json": Path(scene).read_text()}
    return out


def resolve_inputs(inputs: dict, cache: Path) -> tuple[str, str | None]:
    """(scenario, mujoco scene) of a run's :func:`run_inputs` on the worker: names stay
    names, texts become files of the worker's cache."""
    from .transport import local_text

    scen = inputs.get("scenario")
    if scen is None:
        scen = local_text(inputs["scenario_toml"], "scenario", ".toml", cache)
    scene = inputs.get("mujoco_scene")
    if isinstance(scene, dict):
        scene = local_text(scene["json"], "mujoco", ".json", cache)
    return scen, scene


def simulate(run: RunSpec, fmus, cache_dir: Path, engine: str = "python", runner=None,
             inputs: dict | None = None):
    """(Results, metrics row) of one run; raises if the co-simulation fails. ``inputs``:
    :func:`run_inputs` (sent by the client), else made here in ``cache_dir``."""
    if inputs is None:
        inputs = run_inputs(run.params, cache_dir)
    scen, scene = resolve_inputs(inputs, cache_dir)
    t = time.perf_counter()
    if engine == "python":
        r, extra = _simulate_python(run.params, run.seed, fmus, cache_dir, scen, scene)
    elif engine == "rust":
        r, extra = _simulate_rust(run.params, run.seed, fmus, cache_dir, runner, scen)
    else:
        raise ValueError(f"unknown engine {engine!r}")
    t_sim = time.perf_counter() - t
    law, _, _, _, ctrl, _ = fmu_settings(run.params, cache_dir, scen)
    settings = controller_theorem2_settings(law, ctrl, fmu_start_values(fmus[0]))
    m = metrics(r, float(inputs["mu"]), settings)
    m.update(extra)
    m["sim_s"] = t_sim
    m["metrics_s"] = time.perf_counter() - t - t_sim
    return r, m


def base_row(run: RunSpec) -> dict:
    row = {"run_id": run.run_id, "run_index": run.index, "seed": run.seed}
    for k, p in PARAMS.items():
        row[f"p_{k}"] = run.params.get(k, p.default)
    row["params"] = json.dumps(run.params, sort_keys=True)
    return row


def failed_row(run: RunSpec, error: str, wall_s: float = float("nan")) -> dict:
    row = base_row(run)
    row.update(ok=False, error=error, wall_s=wall_s, worker_pid=os.getpid())
    return row


def trace_table(r):
    """A compact per-run trace: time, β, task error, object position, the plant's contact
    forces and the controller's planned ones (eps0 can be recomputed from it), contact
    validity, solver status."""
    cols = {"time": r["time"]}
    for name, sig in (("beta", "plant.required_friction"), ("task_error", "controller.task_error"),
                      ("object_position", "plant.object_position"),
                      ("contact_force", "plant.contact_force"),
                      ("planned_contact_force", "controller.planned_contact_forces"),
                      ("contact_valid", "plant.contact_valid")):
        a = r[sig]
        for j in range(a.shape[1]):
            cols[f"{name}_{j}"] = a[:, j]
    cols["solver_status"] = r["controller.solver_status"]
    return cols


# -- stored rows --------------------------------------------------------------------------

#: the metrics of an ok row (:func:`metrics` plus the engine's extras)
METRIC_KEYS = (
    "n_ticks", "sample_period_s", "mu",
    *[f"{m}_c{i}" for i in range(1, N_CONTACTS + 1)
      for m in ("max_beta", "max_excess", "time_above_mu", "time_above_mu_raw",
                "time_above_mu_0p1pct", "time_above_mu_1pct", "time_above_mu_5pct",
                "first_above_mu", "last_above_mu", "tension_time", "invalid_ticks")],
    "time_above_mu_any", "first_above_mu_any", "last_above_mu_any", "tension_time_any",
    "time_above_mu_raw_any", "time_above_mu_0p1pct_any", "time_above_mu_1pct_any",
    "time_above_mu_5pct_any", "last_above_mu_1pct_any", "slipping_time",
    "final_position_error_m", "final_orientation_error_rad", "peak_position_error_m",
    "peak_orientation_error_rad", "converged", "object_displacement_m",
    "contacts_valid_at_end", "max_abs_tau_Nm", "solver_status_hist", "solver_nonzero_ticks",
    "solver_fallback_ticks", "solver_failed_ticks", "slipped", "finite", "stable",
    "epsilon_used", "mu_hat_used", "mu_tilde_used", "eps0", "eps0_t", "min_planned_margin",
    "assumption9", "theorem2_counterexample", "theorem2_failed_assumption", "tactile_dropped")
#: the largest row file read (a row is a few kB)
MAX_ROW_BYTES = 1 << 20


def row_problem(row, run: RunSpec) -> str | None:
    """Why ``row`` is not a complete row of ``run`` (None if it is): the keys of every row
    with their types, the run's id, seed and parameters, and the metrics of an ok row."""
    if not isinstance(row, dict):
        return f"not a JSON object but {type(row).__name__}"
    if row.get("run_id") != run.run_id:
        return f"run_id is {row.get('run_id')!r}, not {run.run_id!r}"
    if not isinstance(row.get("ok"), bool):
        return f"ok is {row.get('ok')!r}, not true or false"
    for k, types in (("run_index", int), ("seed", int), ("worker_pid", int),
                     ("params", str), ("error", str), ("engine", str),
                     ("wall_s", (int, float))):
        if k not in row:
            return f"no {k!r}"
        if isinstance(row[k], bool) or not isinstance(row[k], types):
            return f"{k} is {row[k]!r}"
    if row["seed"] != run.seed:
        return f"seed is {row['seed']}, not the run's {run.seed}"
    try:
        params = json.loads(row["params"])
    except ValueError:
        return "params is not JSON"
    if params != json.loads(json.dumps(run.params, sort_keys=True)):
        return f"params {row['params']} are not the run's"
    missing = [f"p_{k}" for k in PARAMS if f"p_{k}" not in row]
    if row["ok"]:
        missing += [k for k in METRIC_KEYS if k not in row]
    if missing:
        return f"missing {', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''}"
    return None


def read_row(path: Path, run: RunSpec) -> tuple[dict | None, str | None]:
    """(row, None) for a complete stored row of ``run``, (None, reason) for a file that is
    not one (empty, truncated, not JSON, another run's, too large, not a file), and
    (None, None) for no file."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None, None
    except OSError as e:
        return None, f"cannot read: {e.strerror or e}"
    if not stat.S_ISREG(st.st_mode):
        return None, "not a regular file"
    if st.st_size > MAX_ROW_BYTES:
        return None, f"{st.st_size} bytes, larger than a row ({MAX_ROW_BYTES} at most)"
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_ROW_BYTES + 1)
    except FileNotFoundError:
        return None, None
    except OSError as e:
        return None, f"cannot read: {e.strerror or e}"
    if not data.strip():
        return None, "empty"
    try:
        row = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        return None, f"not valid JSON (truncated?): {e}"
    why = row_problem(row, run)
    return (None, why) if why else (row, None)


def set_aside(path: Path, reason: str, warn=None) -> Path | None:
    """Rename a bad row ``<id>.json`` to ``<id>.json.bad`` (``.bad.1``, ... if taken) so
    that the run is redone, and warn naming the file and the reason. Returns the new path
    (None if another process moved it first)."""
    for n in range(1000):
        dest = path.with_name(path.name + (".bad" if n == 0 else f".bad.{n}"))
        if dest.exists():
            continue
        try:
            os.replace(path, dest)
        except FileNotFoundError:
            return None
        msg = f"warning: {path}: {reason}: not a complete row; set aside as {dest.name}, the run is redone"
        (warn or _warn)(msg)
        return dest
    return None


def _warn(msg: str) -> None:
    import sys

    print(msg, file=sys.stderr, flush=True)


def execute(run: RunSpec, inputs: dict, blobs, engine: str = "python", runner=None,
            traces: bool = False, expect: dict | None = None, log_done: bool = True) -> dict:
    """One run on a worker: ``{"row": row, "trace": parquet bytes or None}``. The worker
    writes nothing of the client's: the FMUs (``blobs``, :class:`transport.FmuBlob`) and
    the inputs (:func:`run_inputs`) go into its own cache, the row and the trace go back
    to the client, which stores them. A failed co-simulation is a row with ok = False;
    a worker with another package than the client's (``expect``) raises
    :class:`transport.WorkerMismatch` (no row: the client stops the campaign)."""
    from .transport import check_identity, local_fmu, log_execution, worker_cache_dir

    check_identity(expect)
    cache = worker_cache_dir()
    trace = None
    log_execution("start", run.run_id)
    t = time.perf_counter()
    try:
        fmus = tuple(local_fmu(b, cache) for b in blobs)
        r, m = simulate(run, fmus, cache / "scenarios", engine,
                        worker_runner(runner) if engine == "rust" else None, inputs)
        row = base_row(run)
        row.update(ok=True, error="", **m)
        if traces:
            trace = trace_bytes(r)
    except Exception as e:  # a failed run is a row, never a lost run
        tb = traceback.format_exception_only(type(e), e)[-1].strip()
        row = failed_row(run, tb[:2000])
    row["wall_s"] = time.perf_counter() - t
    row["worker_pid"] = os.getpid()
    row["engine"] = engine
    if log_done:
        log_execution("done", run.run_id)
    return {"row": row, "trace": trace}


def execute_batch(batch: str, runs, inputs, blobs, engine: str = "python", runner=None,
                  traces: bool = False, expect: dict | None = None,
                  hold: str | None = None) -> list[dict]:
    """Several runs in one task (:func:`execute` each; one task's overhead for all).
    ``hold`` (the campaign's key): each run's result is left on the scheduler as it
    completes (:func:`transport.hold_result`, under the batch ``batch``), so that when
    the worker dies, or the client, the completed runs of the batch are not run again:
    the repeated task, or the next client, takes them from there."""
    from .transport import check_identity, held_batch, hold_result, log_execution

    check_identity(expect)
    held = held_batch(hold, batch) if hold else {}
    out = []
    for run, inp in zip(runs, inputs):
        res = held.get(run.run_id)
        if res is None:
            res = execute(run, inp, blobs, engine, runner, traces, None, log_done=not hold)
            if hold:
                hold_result(hold, batch, run.run_id, res)
                log_execution("done", run.run_id)  # completed and handed over
        out.append(res)
    return out


def worker_runner(hint=None) -> str:
    """The worker's ``grasp-runner``: ``hint`` (the client's ``--runner``, which must then
    be an executable file on the worker), else ``$GRASP_RUNNER``, else target/release or
    target/debug of the checkout this package is imported from; FileNotFoundError naming
    what was looked for otherwise."""
    if hint:
        if os.path.isfile(hint) and os.access(hint, os.X_OK):
            return str(hint)
        raise FileNotFoundError(f"engine rust: runner {hint}: not an executable file on this worker")
    cands = [c for c in (os.environ.get("GRASP_RUNNER"),
                         str(REPO / "target" / "release" / "grasp-runner"),
                         str(REPO / "target" / "debug" / "grasp-runner")) if c]
    for c in cands:
        if os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    raise FileNotFoundError("engine rust: no grasp-runner on this worker (looked for "
                            + ", ".join(cands) + "): set GRASP_RUNNER in the worker's "
                            "environment or build it (cargo build --release -p grasp-runner)")


def trace_bytes(r) -> bytes:
    """:func:`trace_table` as Parquet bytes (what a worker sends back with ``--traces``)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    buf = pa.BufferOutputStream()
    pq.write_table(pa.table(trace_table(r)), buf)
    return buf.getvalue().to_pybytes()


def store_row(out: Path, row: dict, trace: bytes | None = None) -> None:
    """The client stores a run: its trace (if any) first, then its row, each whole or not
    at all, then a ``stored`` line in ``executions.log``. The row is what makes the run
    done, so a crash between the two leaves the run to do, never a row without its trace."""
    rows = out / "rows"
    try:
        rows.mkdir(parents=True, exist_ok=True)
        if trace is not None:
            (out / "traces").mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise StoreError(e.errno, f"{rows}: cannot create it: {e.strerror or e}") from None
    if trace is not None:
        write_atomic(out / "traces" / f"{row['run_id']}.parquet", trace)
    write_atomic(rows / f"{row['run_id']}.json", json.dumps(row, default=_jsonable).encode())
    try:
        _log(out, "stored", row["run_id"])
    except OSError:
        pass  # the log is a diagnostic; the row is stored


def _jsonable(o):
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(repr(o))


def _log(out: Path, what: str, run_id: str) -> None:
    """One line per row the client stored, in its ``executions.log`` (O_APPEND)."""
    line = f"{what} {run_id} {os.getpid()} {time.time():.6f}\n".encode()
    fd = os.open(out / "executions.log", os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(fd, line)
    finally:
        os.close(fd)


def nan_safe(x):
    return None if isinstance(x, float) and math.isnan(x) else x
