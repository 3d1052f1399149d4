"""Command line: ``python -m blindgrasp_campaign STUDY|--spec FILE [options]``."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from . import studies
from .engine import read_results, run_campaign
from .run import REPO
from .spec import SpecError, describe_parameters, load, validate


def _fmu_dir() -> Path:
    if os.environ.get("FMU_DIR"):
        return Path(os.environ["FMU_DIR"])
    if os.environ.get("CARGO_TARGET_DIR"):
        return Path(os.environ["CARGO_TARGET_DIR"]) / "fmu"
    return REPO / "target" / "fmu"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="campaign", description=__doc__)
    ap.add_argument("study", nargs="?", help=f"one of {sorted(studies.STUDIES)}")
    ap.add_argument("--spec", help="a campaign spec file (.toml or .json) instead of a study")
    ap.add_argument("--small", action="store_true", help="the study's small version (main job)")
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: cores)")
    ap.add_argument("--scheduler", default=None, help="Dask scheduler address (a cluster)")
    ap.add_argument("--out", default=None, help="output directory (default out/campaign/NAME)")
    ap.add_argument("--engine", choices=["python", "rust"], default="python")
    ap.add_argument("--runner", default=None, help="grasp-runner binary (engine rust)")
    ap.add_argument("--fmu-dir", default=None)
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--traces", action="store_true", help="also write per-run traces")
    ap.add_argument("--list-parameters", action="store_true")
    ap.add_argument("--print-spec", action="store_true", help="print the spec and exit")
    a = ap.parse_args(argv)
    if a.list_parameters:
        print(describe_parameters())
        return 0
    try:
        if a.spec:
            campaign = load(a.spec)
            study = campaign.name
        else:
            if a.study not in studies.STUDIES:
                ap.error(f"unknown study {a.study!r}: use one of {sorted(studies.STUDIES)} or --spec")
            raw = studies.STUDIES[a.study](a.small)
            if a.traces:
                raw["traces"] = True
            campaign = validate(raw)
            study = a.study
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.print_spec:
        print(json.dumps(campaign.raw, indent=1))
        return 0
    fmu_dir = Path(a.fmu_dir) if a.fmu_dir else _fmu_dir()
    fmus = (fmu_dir / "BlindGraspController.fmu", fmu_dir / "HandObjectPlant.fmu")
    for f in fmus:
        if not f.is_file():
            print(f"error: {f} not found (cargo xtask fmu)", file=sys.stderr)
            return 2
    runner = a.runner or str(REPO / "target" / "release" / "grasp-runner")
    out = Path(a.out) if a.out else REPO / "out" / "campaign" / campaign.name
    n = len(campaign.expand())
    where = a.scheduler or f"LocalCluster, {a.workers or os.cpu_count()} worker(s)"
    print(f"campaign {campaign.name}: {n} runs, engine {a.engine}, {where}, out {out}", flush=True)
    s = run_campaign(campaign, out, fmus, workers=a.workers, scheduler=a.scheduler,
                     engine=a.engine, runner=runner, progress=not a.no_progress)
    if s["ran"]:
        print(f"ran {s['ran']} run(s) ({s['skipped_stored']} already stored) in {s['wall_s']:.1f} s"
              f" = {s['runs_per_s']:.2f} runs/s on {s['workers']} worker(s); "
              f"failed: {s['failed_total']} of {s['runs']}")
    else:
        print(f"nothing to run: all {s['skipped_stored']} run(s) stored; "
              f"failed: {s['failed_total']} of {s['runs']}")
    df = read_results(out)
    if not df["ok"].all():
        print("failed runs (run_id: error):")
        for _, r in df[~df["ok"]].head(20).iterrows():
            print(f"  {r['run_id']}: {r['error']}")
    table = studies.analyse(study, df, out)
    print(table)
    print(f"results: {out / 'results.parquet'}; table: {out / 'table.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
