"""Section IV-B of the paper on both engines, side by side: the project's plant FMU
and the MuJoCo plant, each coupled to the same controller FMU by the same fmpy master
(``blindgrasp_cosim.run``; the MuJoCo plant through its ``plant=`` port).

The set-up is the experiments job's (``grasp-runner experiments``, docs/paper.md):
both objects (the 51 g thermos lid ``experiment-sphere``, the 129 g glasses case
``experiment-box``) on the real-size hand, the conventional-centroid and the proposed
law, rotation (r_psi = 0.1 rad) and translation (r_x = 0.01 m), Table II's gains,
friction enforced, a support plane 0.02 m under the object (friction 0.5), 10 s.
x(0) is the controller's task state at its first tick, read from a one-tick probe
with ``hold_initial_pose`` on, for each engine from its own initial state.

    python -m blindgrasp_mujoco.sidebyside --out out/engines

prints one table (held or dropped, max beta, time above mu, the final errors
against v_p and v_o, the displacement) and writes ``engines.json``, ``engines.md``
and each run's CSV to the output directory.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

OBJECTS = ("experiment-sphere", "experiment-box")
LAWS = ("conventional-centroid", "proposed")
TASKS = ("rotate", "translate")
#: "mujoco-free-joints": MuJoCo without joint stops, as the project's plant has none (the
#: diagnostic of a disagreement; not run by default)
ENGINES = ("plant", "mujoco", "mujoco-free-joints")
DEFAULT_ENGINES = ("plant", "mujoco")
R_PSI_RAD = 0.1
R_X_M = 0.01
V_P_M = 0.005
V_O_RAD = 0.07
DROP_DISPLACEMENT_M = 0.05
SUPPORT_DEPTH_M = 0.02
SUPPORT_MU = 0.5
T_END_S = 10.0
#: the experiments job's r_x sweep (glasses case, proposed law) [m]
RX_SWEEP_M = (0.002, 0.004, 0.006, 0.008, 0.01, 0.012, 0.015, 0.02, 0.03)
#: the paper's simulation (the 10x hand and its box): the paper job's controller settings
#: and task, the three laws, 15 s, friction enforced (MuJoCo has no bonded contacts)
PAPER_SIM = "paper-sim"
PAPER_LAWS = ("conventional-centroid", "conventional-gfo", "proposed")
PAPER_T_END_S = 15.0


def delta_r(task: str, r_x_m: float = R_X_M) -> np.ndarray:
    """Δr = (r_x, 0, 0, 0, 0, r_ψ) of the task (the experiments job's)."""
    d = np.zeros(6)
    if task == "rotate":
        d[5] = R_PSI_RAD
    elif task == "translate":
        d[0] = r_x_m
    else:
        raise ValueError(f"task: rotate or translate, got {task!r}")
    return d


def _find_fmus(fmu_dir=None):
    from blindgrasp_cosim import bundled

    if fmu_dir is None:
        return bundled.fmu_path("controller"), bundled.fmu_path("plant")
    d = Path(fmu_dir)
    out = []
    for name in ("BlindGraspController", "HandObjectPlant"):
        p = d / f"{name}.fmu"
        if not p.is_file():
            raise FileNotFoundError(f"--fmu-dir {d}: no {p.name} (build it with `cargo xtask fmu`)")
        out.append(str(p))
    return tuple(out)


class _TimedPlant:
    """A Python plant that counts the wall time of its ``do_step`` calls."""

    def __init__(self, inner):
        self._inner = inner
        self.step_s = 0.0
        self.steps = 0

    def __getattr__(self, name):
        return getattr(self._inner, name)

    def do_step(self, t, h):
        t0 = time.perf_counter()
        self._inner.do_step(t, h)
        self.step_s += time.perf_counter() - t0
        self.steps += 1


def make_plant(engine: str, obj: str, fmus, mujoco_options: dict | None = None):
    """The plant of one engine for one object, as the experiments run it: friction
    enforced, a support plane 0.02 m under the object (friction 0.5)."""
    if engine == "plant":
        from blindgrasp_cosim import FmuPlant

        # support_depth < 0: the plant's 0.02 m x the length scale
        return FmuPlant(fmus[1], scenario=obj, friction_enforced=True, reuse_extracted=True,
                        parameters={"support_plane": True, "support_depth": -1.0,
                                    "support_mu": SUPPORT_MU})
    if engine in ("mujoco", "mujoco-free-joints"):
        from .plant import MujocoPlant
        from .scene import with_support_plane

        return MujocoPlant(with_support_plane(obj, None, SUPPORT_MU),
                           joint_stops=engine == "mujoco", **(mujoco_options or {}))
    raise ValueError(f"engine: one of {ENGINES}, got {engine!r}")


def controller_settings(obj: str, **extra) -> dict:
    """Table II on the real-size objects; the paper job's settings on paper-sim."""
    from blindgrasp_cosim import PAPER_CONTROLLER_PARAMETERS, TABLE_II_CONTROLLER_PARAMETERS

    c = dict(PAPER_CONTROLLER_PARAMETERS if obj == PAPER_SIM else TABLE_II_CONTROLLER_PARAMETERS)
    c.update(extra)
    return c


def initial_task_state(engine, obj, law, fmus, mujoco_options=None) -> np.ndarray:
    """x(0): the controller's task state at its first tick on this engine's plant."""
    from blindgrasp_cosim import run

    plant = make_plant(engine, obj, fmus, mujoco_options)
    try:
        r = run(fmus[0], plant=plant, law=law, t_end=0.003,
                controller_parameters=controller_settings(obj, hold_initial_pose=True))
    finally:
        plant.close()
    st = int(r["controller.solver_status"][0])
    if st not in (0, 1, 2):
        raise RuntimeError(f"{engine} {obj}: the controller's first tick gave no law output "
                           f"(solver_status {st})")
    return np.asarray(r["controller.task_state"][0], float)


def summary(r, mu: float, controller: dict, failure: str | None = None) -> dict:
    """The experiments job's figures of one run (runner/jobs/src/experiments.rs,
    ``ExperimentSummary``) from the campaign's metrics (the same slip definitions)."""
    from blindgrasp_campaign.run import metrics

    m = metrics(r, mu, controller)
    t = r["time"]
    pos = r["plant.object_position"]
    valid = r["plant.contact_valid"] > 0.5
    disp = np.linalg.norm(pos - pos[0], axis=1)
    dropped = ~np.isfinite(disp) | (disp > DROP_DISPLACEMENT_M) | ~valid.any(axis=1)
    dropped_at = float(t[np.argmax(dropped)]) if dropped.any() else None
    e = r["controller.task_error"]
    lost = [i + 1 for i in range(valid.shape[1]) if not valid[-1, i]]
    why = []
    if failure:
        why.append(f"run failed: {failure}")
    if lost:
        why.append(f"contact(s) {lost} lost at the end")
    if dropped_at is not None:
        why.append(f"dropped at t = {dropped_at:.3f} s")
    n = valid.shape[1]
    return {
        "held": not why, "why": "; ".join(why),
        "max_beta": max((m[f"max_beta_c{i}"] for i in range(1, n + 1)
                         if not math.isnan(m[f"max_beta_c{i}"])), default=float("nan")),
        "time_above_mu_s": max(m[f"time_above_mu_c{i}"] for i in range(1, n + 1)),
        "slipping_time_s": m["slipping_time"],
        "final_e_p_inf_m": float(np.max(np.abs(e[-1, :3]))),
        "final_e_o_inf_rad": float(np.max(np.abs(e[-1, 3:]))),
        "final_e_x_m": float(e[-1, 0]), "final_e_psi_rad": float(e[-1, 5]),
        "displacement_m": float(disp[-1]), "dropped_at_s": dropped_at,
        "rejected_ticks": int(np.sum(~np.isin(r["controller.solver_status"].astype(int), (0, 1, 2)))),
    }


def run_case(engine, obj, law, task, fmus, t_end=T_END_S, mujoco_options=None, out_dir=None,
             r_x_m: float = R_X_M):
    """One experiment on one engine: the row of the table (``r_x_m``: the translation's
    r_x)."""
    from blindgrasp_campaign.run import controller_theorem2_settings, fmu_start_values
    from blindgrasp_cosim import run

    if task == "paper":
        # the paper's own task: the controller FMU's default reference (Table I)
        ctrl = controller_settings(obj)
    else:
        x0 = initial_task_state(engine, obj, law, fmus, mujoco_options)
        ref = x0 + delta_r(task, r_x_m)
        ctrl = controller_settings(obj, hold_initial_pose=False, reference=[float(x) for x in ref])
    plant = _TimedPlant(make_plant(engine, obj, fmus, mujoco_options))
    failure = None
    t_wall = time.perf_counter()
    try:
        r = run(fmus[0], plant=plant, law=law, t_end=t_end, controller_parameters=ctrl)
        mu = float(plant.contact_mu)
    except Exception as e:  # noqa: BLE001 - a failed run is a row of the table
        failure = f"{type(e).__name__}: {e}"
        r, mu = None, float("nan")
    finally:
        plant.close()
    wall = time.perf_counter() - t_wall
    row = {"engine": engine, "object": obj, "law": law, "task": task, "mu": mu,
           "r_x_m": r_x_m if task == "translate" else None,
           "wall_s": wall, "plant_step_s": plant.step_s, "periods": plant.steps}
    if r is None:
        row.update(held=False, why=f"run failed: {failure}")
        return row
    settings = controller_theorem2_settings(law, ctrl, fmu_start_values(fmus[0]))
    row.update(summary(r, mu, settings))
    if out_dir is not None:
        rx = f"-rx{r_x_m:g}" if task == "translate" and r_x_m != R_X_M else ""
        r.to_csv(Path(out_dir) / f"{engine}-{obj.removeprefix('experiment-')}-{law}-{task}{rx}.csv")
    return row


def _f(x, fmt="{:.3g}"):
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return fmt.format(x)


def table(rows) -> str:
    """The side-by-side table (Markdown); the final errors of a dropped run mean nothing."""
    head = ("| object | law | task | engine | held | max β | time above μ [s] | final e_p∞ [mm] "
            "(≤ 5) | final e_o∞ [rad] (≤ 0.07) | displacement [mm] | real slip [s] | "
            "rejected ticks | plant per period [µs] | run [s] |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        per = r["plant_step_s"] / r["periods"] * 1e6 if r.get("periods") else float("nan")
        held = "yes" if r.get("held") else f"no ({r.get('why', '')})"
        lines.append(
            f"| {r['object'].removeprefix('experiment-')} | {r['law']} | {r['task']}"
            f"{'' if r.get('r_x_m') in (None, R_X_M) else ' r_x = %g' % r['r_x_m']} | {r['engine']} "
            f"| {held} | {_f(r.get('max_beta'))} | {_f(r.get('time_above_mu_s'))} "
            f"| {_f(1e3 * r['final_e_p_inf_m']) if 'final_e_p_inf_m' in r else '-'} "
            f"| {_f(r.get('final_e_o_inf_rad'))} "
            f"| {_f(1e3 * r['displacement_m']) if 'displacement_m' in r else '-'} "
            f"| {_f(r.get('slipping_time_s'))} | {r.get('rejected_ticks', '-')} "
            f"| {_f(per, '{:.0f}')} | {_f(r['wall_s'], '{:.2f}')} |")
    return "\n".join(lines)


def cost_table(rows) -> str:
    """Per engine, over the runs of this invocation: the median wall time of the plant's
    ``do_step`` per 3 ms period and of a whole co-simulation (controller FMU, master and
    plant) per simulated second."""
    lines = ["| engine | runs | plant per period, median [µs] | co-simulation per simulated s, "
             "median [ms] |", "|---|---|---|---|"]
    for eng in dict.fromkeys(r["engine"] for r in rows):
        rs = [r for r in rows if r["engine"] == eng and r.get("periods")]
        per = [r["plant_step_s"] / r["periods"] * 1e6 for r in rs]
        run_s = [r["wall_s"] / (r["periods"] * 0.003) * 1e3 for r in rs]
        lines.append(f"| {eng} | {len(rs)} | {np.median(per):.0f} | {np.median(run_s):.0f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m blindgrasp_mujoco.sidebyside", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu-dir", help="directory of the two FMUs (default: the bundled ones)")
    ap.add_argument("--out", default="out/engines", help="output directory [out/engines]")
    ap.add_argument("--t-end", type=float, default=T_END_S, help="end time [s] [10]")
    ap.add_argument("--objects", nargs="+", default=list(OBJECTS), choices=OBJECTS)
    ap.add_argument("--laws", nargs="+", default=list(LAWS), choices=LAWS)
    ap.add_argument("--tasks", nargs="+", default=list(TASKS), choices=TASKS)
    ap.add_argument("--engines", nargs="+", default=list(DEFAULT_ENGINES), choices=ENGINES)
    ap.add_argument("--timestep", type=float, default=None, help="MuJoCo time step [s]")
    ap.add_argument("--impratio", type=float, default=None, help="MuJoCo's impratio")
    ap.add_argument("--condim", type=int, default=None, choices=(3, 4),
                    help="MuJoCo's contact dimension (3: point contact with friction; 4: and "
                         "torsional friction)")
    ap.add_argument("--noslip-iterations", type=int, default=None,
                    help="MuJoCo's no-slip iterations (0: no no-slip pass)")
    ap.add_argument("--rx-sweep", action="store_true",
                    help="also the r_x sweep of the glasses case's translation (proposed law; "
                         "0.002 ... 0.03 m, the experiments job's)")
    ap.add_argument("--no-paper-sim", dest="paper_sim", action="store_false",
                    help="leave out the paper's simulation (paper-sim, the three laws, 15 s)")
    a = ap.parse_args(argv)
    if not (math.isfinite(a.t_end) and a.t_end > 0):
        ap.error(f"--t-end: must be finite and > 0, got {a.t_end}")
    fmus = _find_fmus(a.fmu_dir)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    opts = {k: v for k, v in (("timestep", a.timestep), ("impratio", a.impratio),
                              ("noslip_iterations", a.noslip_iterations),
                              ("condim", a.condim)) if v is not None}
    rows = []
    cases = [(obj, law, task, a.t_end, R_X_M) for obj in a.objects for law in a.laws
             for task in a.tasks]
    if a.paper_sim:
        cases += [(PAPER_SIM, law, "paper", PAPER_T_END_S, R_X_M) for law in PAPER_LAWS]
    if a.rx_sweep:
        cases += [("experiment-box", "proposed", "translate", a.t_end, rx) for rx in RX_SWEEP_M
                  if rx != R_X_M]
    for obj, law, task, t_end, rx in cases:
        for eng in a.engines:
            row = run_case(eng, obj, law, task, fmus, t_end, opts, out, r_x_m=rx)
            print(f"{eng:6s} {obj} {law} {task}{'' if task != 'translate' else f' r_x {rx:g}'}: held {row.get('held')} "
                  f"({row.get('why', '')}), {row['wall_s']:.2f} s", flush=True)
            rows.append(row)
    md = table(rows) + "\n\n" + cost_table(rows)
    (out / "engines.md").write_text(md + "\n")
    (out / "engines.json").write_text(json.dumps(rows, indent=1, default=float) + "\n")
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
