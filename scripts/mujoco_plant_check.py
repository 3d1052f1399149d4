"""Convergence and cost of the MuJoCo plant (python/blindgrasp_mujoco).

(i) The 51 g lid (experiment-sphere) held for 1 s as the project's HoldingController
    holds it (blindgrasp_mujoco.hold: the scenario file's gains, K_p = 2 N m/rad,
    K_d = 0.005 N m s/rad, gravity compensation and the initial grasp's squeeze,
    sampled every T_s = 3 ms) at the default timestep (0.5 ms), at half of it and at
    a quarter: the largest differences of the object's position and of beta between
    the runs.
(ii) The plant's cost per 3 ms sample period (one do_step(t, 3 ms): 6 MuJoCo steps
    and the sensing) and per 15 s (5000 periods) of the held lid, the hold
    controller's own time apart.

    .venv/bin/python scripts/mujoco_plant_check.py [--seconds 1.0]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from blindgrasp_mujoco import DEFAULT_TIMESTEP, MujocoPlant  # noqa: E402
from blindgrasp_mujoco.hold import HoldController, run_hold  # noqa: E402

SCENE = "experiment-sphere"


def convergence(seconds: float) -> None:
    steps = (DEFAULT_TIMESTEP, DEFAULT_TIMESTEP / 2, DEFAULT_TIMESTEP / 4)
    runs = {}
    for dt in steps:
        p = MujocoPlant(SCENE, timestep=dt)
        r = run_hold(p, seconds, record=["object_position", "required_friction", "contact_valid", "slipping"])
        runs[dt] = r
        print(
            f"timestep {dt * 1e3:.3f} ms: the lid moved at most {r['displacement'].max() * 1e3:.5f} mm "
            f"in {seconds} s; contacts valid throughout: {bool(r['contact_valid'].all())}; "
            f"slipping samples: {int(r['slipping'].sum())}"
        )
    for dt, dt_f in ((steps[0], steps[1]), (steps[1], steps[2]), (steps[0], steps[2])):
        r, f = runs[dt], runs[dt_f]
        dp = np.abs(r["object_position"] - f["object_position"]).max()
        late = r["time"] >= 0.05
        db = np.abs(r["required_friction"][late] - f["required_friction"][late]).max()
        db_all = np.abs(r["required_friction"] - f["required_friction"]).max()
        print(
            f"timestep {dt * 1e3:.3f} ms vs {dt_f * 1e3:.3f} ms: max |object position difference| "
            f"{dp:.3e} m, max |beta difference| {db:.3e} from t = 50 ms ({db_all:.3e} including t < 50 ms)"
        )


def timing() -> None:
    p = MujocoPlant(SCENE)
    hold = HoldController(p)
    p.initialize(0.0, 15.0)
    Ts = p.sample_period
    n = round(15.0 / Ts)
    per = []
    t_ctl = 0.0
    t0 = time.perf_counter()
    for k in range(n):
        a = time.perf_counter()
        tau = hold.torques()
        b = time.perf_counter()
        p.set_tau(tau)
        p.do_step(k * Ts, Ts)
        per.append(time.perf_counter() - b)
        t_ctl += b - a
    wall = time.perf_counter() - t0
    disp = np.linalg.norm(p.output("object_position") - np.asarray(p.scene["object"]["position_P_m"]))
    print(
        f"cost per 3 ms period (set_tau + do_step(t, 3 ms), {round(Ts / p.timestep)} MuJoCo steps + "
        f"sensing): median {statistics.median(per) * 1e3:.3f} ms, mean {np.mean(per) * 1e3:.3f} ms"
    )
    print(
        f"15 s ({n} periods): plant {sum(per):.2f} s, hold controller {t_ctl:.2f} s, loop {wall:.2f} s; "
        f"the lid {disp * 1e3:.4f} mm from its start after 15 s, contacts valid "
        f"{p.output('contact_valid').tolist()}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=1.0)
    a = ap.parse_args()
    convergence(a.seconds)
    timing()


if __name__ == "__main__":
    main()
