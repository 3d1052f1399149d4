#!/usr/bin/env python3
"""The campaign's throughput, engine x workers x run length (not a test).

Runs a campaign of the paper run (campaign defaults: paper-sim, proposed law, bonded)
of 15 s and of 2 s on a LocalCluster of 1 and 2 workers, with engine python and engine
rust (``grasp-runner serve``, one per worker), and prints a table: runs/s (from the
first submission to the last row; the cluster is started before), the per-run wall
inside the worker (the rows' ``wall_s``, median) and the co-simulation's own time
(``grasp-runner run --out none``'s "ticks in X s wall" for the same run). Then, in this
process, where a rust-engine run's time goes: the server's set-up and load, the
co-simulation, the transfer of the recording, and the row's metrics.

    .venv/bin/python scripts/bench-campaign.py [--runs 40] [--python-runs 8]
        [--fmu-dir DIR] [--runner PATH] [--out DIR]

FMUs: --fmu-dir, else $FMU_DIR, else target/fmu. Runner: --runner, else $GRASP_RUNNER,
else target/release/grasp-runner.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))


def campaign(t_end: float, runs: int):
    from blindgrasp_campaign import validate

    return validate({"name": f"bench-{t_end:g}s-{runs}", "seed": 5, "replicates": runs,
                     "base": {"t_end": t_end}})


def cosim_wall(runner, fmus, t_end, cache: Path) -> float:
    """``grasp-runner run --out none`` of the campaign's run: its own "X s wall"."""
    from blindgrasp_campaign.run import rust_command, rust_env

    cmd = rust_command({"t_end": t_end}, fmus, runner, cache / "scenarios", "none")
    best = float("inf")
    for _ in range(3):
        p = subprocess.run(cmd, capture_output=True, text=True, env=rust_env(cache / "scenarios"),
                           check=True)
        m = re.search(r"ticks in ([0-9.]+) s wall", p.stdout)
        best = min(best, float(m.group(1)))
    return best


def breakdown(runner, fmus, t_end, cache: Path, n: int = 20) -> dict:
    """Medians over ``n`` rust-engine runs in this process (one server), in seconds."""
    from blindgrasp_campaign.run import (controller_theorem2_settings, fmu_settings,
                                         fmu_start_values, metrics, rust_command, rust_env,
                                         scenario_mu)
    from blindgrasp_campaign.serve import RunnerServer

    params = {"t_end": t_end}
    args = rust_command(params, fmus, runner, cache / "scenarios")[2:]
    s = RunnerServer(runner, rust_env(cache / "scenarios"))
    rows = {"first load (import, instantiate)": [], "load (cached import: instantiate, set-up)": [],
            "co-simulation": [], "transfer + Results": [], "metrics": [], "total": []}
    try:
        for i in range(n + 1):
            t0 = time.perf_counter()
            r = s.run(args)
            t1 = time.perf_counter()
            law, _, _, _, ctrl, _ = fmu_settings(params, cache / "scenarios")
            m = metrics(r, scenario_mu(params),
                        controller_theorem2_settings(law, ctrl, fmu_start_values(fmus[0])))
            t2 = time.perf_counter()
            assert m["n_ticks"] == len(r)
            if i == 0:
                rows["first load (import, instantiate)"].append(r.load_s)
                continue
            rows["load (cached import: instantiate, set-up)"].append(r.load_s)
            rows["co-simulation"].append(r.wall_s)
            rows["transfer + Results"].append((t1 - t0) - r.load_s - r.wall_s)
            rows["metrics"].append(t2 - t1)
            rows["total"].append(t2 - t0)
    finally:
        s.close()
    return {k: statistics.median(v) for k, v in rows.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=40, help="runs per rust campaign")
    ap.add_argument("--python-runs", type=int, default=8, help="runs per python campaign")
    ap.add_argument("--fmu-dir", default=os.environ.get("FMU_DIR", str(ROOT / "target" / "fmu")))
    ap.add_argument("--runner", default=os.environ.get(
        "GRASP_RUNNER", str(ROOT / "target" / "release" / "grasp-runner")))
    ap.add_argument("--out", help="the campaigns' directory (default: a temporary one)")
    ap.add_argument("--lengths", default="15,2", help="run lengths [s], comma-separated")
    ap.add_argument("--workers", default="1,2", help="LocalCluster sizes, comma-separated")
    ap.add_argument("--engines", default="python,rust")
    a = ap.parse_args(argv)
    from distributed import Client, LocalCluster

    from blindgrasp_campaign import read_results, run_campaign

    fmus = tuple(str(Path(a.fmu_dir, f).resolve())
                 for f in ("BlindGraspController.fmu", "HandObjectPlant.fmu"))
    runner = str(Path(a.runner).resolve())
    base = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="bench-campaign-"))
    lengths = [float(x) for x in a.lengths.split(",")]
    table = []
    for t_end in lengths:
        cw = cosim_wall(runner, fmus, t_end, base / "cosim")
        for workers in [int(x) for x in a.workers.split(",")]:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, memory_limit=0)
            client = Client(cluster)
            try:
                for engine in a.engines.split(","):
                    n = a.runs if engine == "rust" else a.python_runs
                    out = base / f"{engine}-{workers}w-{t_end:g}s"
                    shutil.rmtree(out, ignore_errors=True)
                    s = run_campaign(campaign(t_end, n), out, fmus, engine=engine,
                                     runner=runner if engine == "rust" else None,
                                     progress=False, client=client)
                    df = read_results(out)
                    assert df["ok"].all(), df.loc[~df["ok"], "error"].tolist()[:3]
                    table.append((engine, workers, t_end, n, s["runs_per_s"],
                                  float(df["wall_s"].median()), cw))
                    print(f"  {engine} {workers}w {t_end:g}s: {s['runs_per_s']:.2f} runs/s",
                          file=sys.stderr, flush=True)
            finally:
                client.close()
                cluster.close()
    print("| engine | workers | run [s] | runs | runs/s | worker wall per run [s] (median) "
          "| co-simulation [s] (run --out none) |")
    print("|---|---|---|---|---|---|---|")
    for e, w, t, n, rps, wall, cw in table:
        print(f"| {e} | {w} | {t:g} | {n} | {rps:.2f} | {wall:.4f} | {cw:.4f} |")
    if "rust" in a.engines:
        for t_end in lengths:
            b = breakdown(runner, fmus, t_end, base / "breakdown")
            print(f"\nrust engine, one {t_end:g} s run in this process (median of 20, seconds):")
            for k, v in b.items():
                print(f"  {k:45s} {v:.4f}")
    if not a.out:
        shutil.rmtree(base, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
