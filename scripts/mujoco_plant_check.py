"""Convergence and cost of the MuJoCo plant (python/blindgrasp_mujoco).

(i) The 51 g lid (experiment-sphere) held for 1 s by the joint-space hold of
    blindgrasp_mujoco.hold (K_p = 50 N m/rad, K_d = 0.2 N m s/rad, sampled every
    0.5 ms) at the default timestep (0.5 ms), at half of it and at a quarter: the
    largest differences of the object's position and of beta between the runs.
(ii) The plant's cost: one do_step(t, 3 ms) (the controller's sample period) with
    the lid held (contacts active), and 15 s of the held lid (30 000 do_step calls
    of 0.5 ms, as the hold samples), the wall time per 3 ms of simulated time and per
    15 s.

    .venv/bin/python scripts/mujoco_plant_check.py [--seconds 1.0]
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from blindgrasp_mujoco import DEFAULT_TIMESTEP, MujocoPlant, load_scene  # noqa: E402
from blindgrasp_mujoco.hold import HoldController, run_hold  # noqa: E402

KP, KD, T_HOLD = 50.0, 0.2, 0.0005


def held_scene() -> dict:
    d = copy.deepcopy(load_scene("experiment-sphere"))
    d["sample_period_s"] = T_HOLD
    return d


def convergence(seconds: float) -> None:
    runs = {}
    steps = (DEFAULT_TIMESTEP, DEFAULT_TIMESTEP / 2, DEFAULT_TIMESTEP / 4)
    for dt in steps:
        p = MujocoPlant(held_scene(), timestep=dt)
        runs[dt] = run_hold(p, seconds, kp=KP, kd=KD, record=["object_position", "required_friction", "contact_valid"])
        r = runs[dt]
        print(
            f"timestep {dt * 1e3:.3f} ms: lid moved at most {r['displacement'].max() * 1e3:.4f} mm, "
            f"contacts valid throughout: {bool(r['contact_valid'].all())}"
        )
    for dt, dt_f in ((steps[0], steps[1]), (steps[1], steps[2]), (steps[0], steps[2])):
        r, fine = runs[dt], runs[dt_f]
        dp = np.abs(r["object_position"] - fine["object_position"]).max()
        late = r["time"] >= 0.05
        db = np.abs(r["required_friction"][late] - fine["required_friction"][late]).max()
        db_all = np.abs(r["required_friction"] - fine["required_friction"]).max()
        print(
            f"timestep {dt * 1e3:.3f} ms vs {dt_f * 1e3:.3f} ms over {seconds} s: "
            f"max |object position difference| {dp:.3e} m, max |beta difference| {db:.3e} "
            f"(from t = 50 ms; {db_all:.3e} including the first 50 ms)"
        )


def timing() -> None:
    p = MujocoPlant(held_scene())
    hold = HoldController(p, kp=KP, kd=KD)
    p.initialize(0.0, 15.0)
    n = round(15.0 / T_HOLD)
    t_plant = 0.0
    t0 = time.perf_counter()
    for k in range(n):
        tau = hold.torques()
        a = time.perf_counter()
        p.set_tau(tau)
        p.do_step(k * T_HOLD, T_HOLD)
        t_plant += time.perf_counter() - a
    wall = time.perf_counter() - t0
    disp = np.linalg.norm(p.output("object_position") - np.asarray(p.scene["object"]["position_P_m"]))
    print(
        f"15 s of the held lid ({n} do_step calls of 0.5 ms): plant {t_plant:.2f} s, with the hold "
        f"controller {wall:.2f} s; {t_plant / 5000 * 1e3:.3f} ms of plant per 3 ms of simulated time "
        f"(lid {disp * 1e3:.2f} mm from its start after 15 s, contacts valid: "
        f"{p.output('contact_valid').tolist()})"
    )
    # one do_step over a whole 3 ms sample period, the torque held, contacts active
    tau = hold.torques()
    reps = 30
    best = []
    t = p.time
    for _ in range(reps):
        p.set_tau(tau)
        a = time.perf_counter()
        p.do_step(t, 0.003)
        best.append(time.perf_counter() - a)
        t = p.time
    per = float(np.median(best))
    print(
        f"do_step(t, 3 ms) (6 MuJoCo steps + the sensing): median {per * 1e3:.3f} ms over {reps} calls, "
        f"i.e. {per * 5000:.2f} s per 15 s (5000 periods); contacts valid: {p.output('contact_valid').tolist()}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=1.0)
    a = ap.parse_args()
    convergence(a.seconds)
    timing()


if __name__ == "__main__":
    main()
