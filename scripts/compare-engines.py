#!/usr/bin/env python3
"""Every study's small version on both campaign engines, row against row (not a test:
the test, tests/test_campaign_serve.py, shortens the runs to 0.3 s).

Runs each study of ``blindgrasp_campaign.studies`` (``--small``, the main job's version)
with engine python and engine rust on a LocalCluster, and compares every metric of every
run (``run.METRIC_KEYS``, NaN equal to NaN). Prints one line per study: runs, runs equal,
the first differences, and each engine's wall time; exit 1 if any row differs.

    .venv/bin/python scripts/compare-engines.py [--workers 2] [--studies a,b] [--out DIR]

FMUs: $FMU_DIR, else target/fmu. Runner: $GRASP_RUNNER, else target/release/grasp-runner.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))


def same(u, v) -> bool:
    if isinstance(u, float) and isinstance(v, float) and math.isnan(u) and math.isnan(v):
        return True
    return u == v


def main() -> int:
    from blindgrasp_campaign import read_results, run_campaign, studies, validate
    from blindgrasp_campaign.run import METRIC_KEYS

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--studies", default=",".join(sorted(studies.STUDIES)))
    ap.add_argument("--out", help="the campaigns' directory (default: a temporary one)")
    a = ap.parse_args()
    fmu_dir = Path(os.environ.get("FMU_DIR", ROOT / "target" / "fmu"))
    fmus = (fmu_dir / "BlindGraspController.fmu", fmu_dir / "HandObjectPlant.fmu")
    runner = os.environ.get("GRASP_RUNNER", str(ROOT / "target" / "release" / "grasp-runner"))
    base = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="compare-engines-"))
    bad_studies = 0
    print(f"{'study':24} {'runs':>5} {'equal':>5} {'python s':>9} {'rust s':>7}  differences")
    for name in a.studies.split(","):
        c = validate(studies.STUDIES[name](True))
        walls = {}
        for engine in ("python", "rust"):
            t = time.perf_counter()
            run_campaign(c, base / name / engine, fmus, workers=a.workers, engine=engine,
                         runner=runner if engine == "rust" else None, progress=False)
            walls[engine] = time.perf_counter() - t
        p = read_results(base / name / "python").set_index("run_id")
        r = read_results(base / name / "rust").set_index("run_id")
        diffs = []
        for rid in p.index:
            for k in ("ok", *[k for k in METRIC_KEYS if k in p.columns]):
                if not same(p.loc[rid, k], r.loc[rid, k]):
                    diffs.append(f"{rid}.{k}: {p.loc[rid, k]!r} != {r.loc[rid, k]!r}")
        n_equal = sum(1 for rid in p.index if not any(d.startswith(rid + ".") for d in diffs))
        bad_studies += bool(diffs) or len(p) != len(r)
        print(f"{name:24} {len(p):5d} {n_equal:5d} {walls['python']:9.1f} {walls['rust']:7.1f}  "
              + ("; ".join(diffs[:3]) or "none"), flush=True)
    print(f"campaigns in {base}")
    return 1 if bad_studies else 0


if __name__ == "__main__":
    sys.exit(main())
