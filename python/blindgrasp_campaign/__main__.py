"""Command line: ``python -m blindgrasp_campaign STUDY|--spec FILE [options]``.

Also ``python -m blindgrasp_campaign regenerate [--data DIR] [--docs FILE] [--figures DIR]
[--check [--figures-too]]`` (every study's table and figure from the published data: 0 done, 1 a table
differs (``--check``), 2 a missing marker or bad data) and ``python -m blindgrasp_campaign
publish OUT_DIR [--data DIR] [--study STUDY]`` (copy a finished campaign's results.parquet
into the published data, with its manifest).

Every option takes effect or is refused with a message saying why (an option that
another one makes pointless, such as ``--workers`` with ``--scheduler``, is refused,
not ignored). Exit status: 0 done (failed runs are rows, listed); 2 refused before
any run (an argument, the spec, the output directory, the FMUs, the runner); 3 the
Dask scheduler did not answer (or had no worker) within ``--connect-timeout``; 1 the
campaign could not finish (run the same command again to continue); 130 interrupted
(Ctrl-C), 143 terminated (SIGTERM), the LocalCluster closed and the completed runs kept.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import sys
import threading
from pathlib import Path

from . import studies
from .engine import (DEFAULT_CONNECT_TIMEOUT_S, MAX_CONNECT_TIMEOUT_S, MAX_WORKERS_PER_CORE,
                     CampaignError, OutDirError, SchedulerUnreachable, check_workers,
                     cost_lines, read_results, run_campaign)
from .run import REPO
from .spec import SpecError, describe_parameters, load, validate

#: options that act on a run only (refused with --print-spec and --list-parameters)
RUN_OPTIONS = ("workers", "scheduler", "connect_timeout", "out", "engine", "runner", "fmu_dir",
               "no_progress", "retry_failed")


def _fmu_dir() -> Path:
    if os.environ.get("FMU_DIR"):
        return Path(os.environ["FMU_DIR"])
    if os.environ.get("CARGO_TARGET_DIR"):
        return Path(os.environ["CARGO_TARGET_DIR"]) / "fmu"
    return REPO / "target" / "fmu"


def _workers(text: str):
    """``--workers``: ``auto`` (one per core, the default) or an integer in
    1..MAX_WORKERS_PER_CORE x cores."""
    if text.strip().lower() == "auto":
        return None
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a positive integer or 'auto'") from None
    try:
        return check_workers(n)
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"{e} ('auto' = one per core)") from None


def _timeout(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(t) and 0 < t <= MAX_CONNECT_TIMEOUT_S):
        raise argparse.ArgumentTypeError(f"must be > 0 and <= {MAX_CONNECT_TIMEOUT_S:g} s, got {text}")
    return t


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="campaign", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", nargs="?", help=f"one of {sorted(studies.STUDIES)} (or the "
                    "commands regenerate, publish: see their --help)")
    ap.add_argument("--spec", help="a campaign spec file (.toml, or .json) instead of a study")
    ap.add_argument("--small", action="store_true",
                    help="the study's small version (main job); not with --spec")
    ap.add_argument("--workers", type=_workers, default=None, metavar="N|auto",
                    help=f"LocalCluster worker processes, 1 to {MAX_WORKERS_PER_CORE} per core "
                         "(default auto: one per core); not with --scheduler")
    ap.add_argument("--scheduler", default=None, help="Dask scheduler address (a cluster)")
    ap.add_argument("--connect-timeout", type=_timeout, default=None, metavar="SECONDS",
                    help="how long to wait for --scheduler to answer (default "
                         f"{DEFAULT_CONNECT_TIMEOUT_S:g} s); only with --scheduler")
    ap.add_argument("--out", default=None, help="output directory (default out/campaign/NAME)")
    ap.add_argument("--engine", choices=["python", "rust"], default=None,
                    help="python (fmpy master, default) or rust (grasp-runner per run)")
    ap.add_argument("--runner", default=None,
                    help="grasp-runner binary (default target/release/grasp-runner); "
                         "only with --engine rust")
    ap.add_argument("--fmu-dir", default=None,
                    help="directory of the two FMUs (default $FMU_DIR, else target/fmu)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    ap.add_argument("--traces", action="store_true",
                    help="also write per-run traces (a study's or a spec's runs)")
    ap.add_argument("--retry-failed", action="store_true",
                    help="rerun the stored failed runs (their rows move to rows/failed/); "
                         "without it a restart keeps them")
    ap.add_argument("--list-parameters", action="store_true",
                    help="print the parameter table and exit (no other option)")
    ap.add_argument("--print-spec", action="store_true",
                    help="print the spec and exit (with STUDY [--small] or --spec, --traces)")
    return ap


def _given(a, dest: str) -> bool:
    v = getattr(a, dest)
    return v not in (None, False)


def _opt(dest: str) -> str:
    return "--" + dest.replace("_", "-")


def _check_combinations(ap: argparse.ArgumentParser, a) -> None:
    """Refuse (argparse error, exit 2) every option that would have no effect."""
    if a.list_parameters:
        others = [d for d in ("study", "spec", "small", "traces", "print_spec", *RUN_OPTIONS)
                  if _given(a, d)]
        if others:
            names = ", ".join("STUDY" if d == "study" else _opt(d) for d in others)
            ap.error(f"--list-parameters prints the table and takes no other option: {names}")
        return
    if a.spec and a.study:
        ap.error(f"give a STUDY or --spec, not both ({a.study!r} and --spec {a.spec})")
    if not a.spec and not a.study:
        ap.error(f"give a STUDY (one of {sorted(studies.STUDIES)}) or --spec FILE")
    if a.spec and a.small:
        ap.error("--small chooses a built-in study's small version: a --spec has none")
    if a.print_spec:
        others = [_opt(d) for d in RUN_OPTIONS if _given(a, d)]
        if others:
            ap.error(f"--print-spec prints the spec and runs nothing: {', '.join(others)} "
                     "would have no effect")
        return
    if a.scheduler is not None and not a.scheduler.strip():
        ap.error("--scheduler: empty address")
    if a.scheduler and a.workers is not None:
        ap.error("--workers sizes the LocalCluster; with --scheduler the cluster's workers "
                 "are started with it (dask worker ADDRESS)")
    if a.connect_timeout is not None and not a.scheduler:
        ap.error("--connect-timeout is the wait for --scheduler; without one a LocalCluster "
                 "is started")
    if a.runner is not None and a.engine != "rust":
        ap.error("--runner is the rust engine's binary: give --engine rust as well")


class _Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the LocalCluster is closed on the way out."""


def _on_sigterm(signum, frame):
    raise _Terminated()


def main(argv=None) -> int:
    """The CLI; SIGTERM ends it like Ctrl-C (cluster closed, exit 143) while it runs."""
    if threading.current_thread() is not threading.main_thread():
        return _main(argv)
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        return _main(argv)
    finally:
        signal.signal(signal.SIGTERM, previous)


def build_regenerate_parser() -> argparse.ArgumentParser:
    from . import regenerate as rg

    ap = argparse.ArgumentParser(
        prog="campaign regenerate",
        description="Rebuild every study's table (into the docs page, between "
                    "<!-- generated:STUDY:begin --> and <!-- generated:STUDY:end -->) and "
                    "figure from the published results.parquet files.")
    ap.add_argument("--data", default=str(rg.DATA_DIR),
                    help="published data: <data>/<study>/results.parquet and campaign.json")
    ap.add_argument("--docs", default=str(rg.DOCS_PAGE), help="the page holding the markers")
    ap.add_argument("--figures", default=str(rg.FIGURES_DIR), help="where the figures go")
    ap.add_argument("--check", action="store_true",
                    help="rewrite nothing; exit 1 naming the first table that differs")
    ap.add_argument("--figures-too", action="store_true",
                    help="with --check: also exit 1 naming the first committed figure (in "
                         "--figures) that is not byte for byte the one the data give")
    ap.add_argument("--study", action="append", choices=rg.PUBLISHED, default=None,
                    help="only this study (repeatable; default: every study with data)")
    return ap


def build_publish_parser() -> argparse.ArgumentParser:
    from . import regenerate as rg

    ap = argparse.ArgumentParser(
        prog="campaign publish",
        description="Copy a finished campaign's results.parquet into the published data "
                    "(<data>/<study>/) and write its manifest (campaign.json).")
    ap.add_argument("out", help="the campaign's output directory (--out of the run)")
    ap.add_argument("--data", default=str(rg.DATA_DIR), help="published data directory")
    ap.add_argument("--study", default=None, choices=rg.PUBLISHED,
                    help="the study (default: the campaign's name without -small)")
    return ap


def _regenerate_main(argv) -> int:
    from . import regenerate as rg

    a = build_regenerate_parser().parse_args(argv)
    try:
        if a.figures_too and not a.check:
            print("error: --figures-too goes with --check", file=sys.stderr)
            return 2
        code, msg = rg.regenerate(a.data, a.docs, a.figures, check=a.check, only=a.study,
                                  check_figures=a.figures_too)
    except rg.RegenerateError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(msg, file=sys.stderr if code else sys.stdout)
    return code


def _publish_main(argv) -> int:
    from . import regenerate as rg

    a = build_publish_parser().parse_args(argv)
    try:
        dest = rg.publish(a.out, a.data, a.study)
    except rg.RegenerateError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"published {dest / rg.RESULTS} and {dest / rg.MANIFEST}")
    return 0


def _main(argv) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] == "regenerate":
        return _regenerate_main(args[1:])
    if args and args[0] == "publish":
        return _publish_main(args[1:])
    ap = build_parser()
    a = ap.parse_args(args)
    _check_combinations(ap, a)
    if a.list_parameters:
        print(describe_parameters())
        return 0
    try:
        if a.spec:
            campaign = load(a.spec, {"traces": True} if a.traces else None)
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
    engine = a.engine or "python"
    fmu_dir = Path(a.fmu_dir) if a.fmu_dir else _fmu_dir()
    fmus = (fmu_dir / "BlindGraspController.fmu", fmu_dir / "HandObjectPlant.fmu")
    for f in fmus:
        if not f.is_file():
            print(f"error: {f} not found (cargo xtask fmu)", file=sys.stderr)
            return 2
    runner = a.runner or str(REPO / "target" / "release" / "grasp-runner")
    # on a cluster the runner is the worker's (--runner, else its GRASP_RUNNER or checkout)
    if (engine == "rust" and not a.scheduler
            and not (os.path.isfile(runner) and os.access(runner, os.X_OK))):
        print(f"error: --runner {runner}: not an executable file"
              + ("" if a.runner else " (cargo build --release -p grasp-runner)"), file=sys.stderr)
        return 2
    out = Path(a.out) if a.out else REPO / "out" / "campaign" / campaign.name
    n = len(campaign.expand())
    where = a.scheduler or f"LocalCluster, {a.workers or os.cpu_count()} worker(s)"
    print(f"campaign {campaign.name}: {n} runs, engine {engine}, {where}, out {out}", flush=True)
    try:
        s = run_campaign(campaign, out, fmus, workers=a.workers, scheduler=a.scheduler,
                         engine=engine, runner=a.runner if a.scheduler else runner,
                         progress=not a.no_progress,
                         retry_failed=a.retry_failed,
                         connect_timeout=a.connect_timeout or DEFAULT_CONNECT_TIMEOUT_S)
    except OutDirError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except SchedulerUnreachable as e:
        print(f"error: {e}", file=sys.stderr)
        return 3
    except CampaignError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as e:
        what = "SIGTERM" if isinstance(e, _Terminated) else "interrupted"
        print(f"{what}: campaign {campaign.name} stopped; its completed runs are stored in "
              f"{out / 'rows'} and the same command continues", file=sys.stderr)
        return 143 if isinstance(e, _Terminated) else 130
    retried = f", {s['retried_failed']} failed run(s) retried" if s["retried_failed"] else ""
    if s["ran"]:
        print(f"ran {s['ran']} run(s) ({s['skipped_stored']} already stored{retried}) in "
              f"{s['wall_s']:.1f} s = {s['runs_per_s']:.2f} runs/s on {s['workers']} worker(s); "
              f"failed: {s['failed_total']} of {s['runs']}")
        for line in cost_lines(s):
            print(line)
    else:
        print(f"nothing to run: all {s['skipped_stored']} run(s) stored; "
              f"failed: {s['failed_total']} of {s['runs']}")
    df = read_results(out)
    if not df["ok"].all():
        print("failed runs (run_id: error):")
        for _, r in df[~df["ok"]].head(20).iterrows():
            print(f"  {r['run_id']}: {r['error']}")
        if not a.retry_failed:
            print("(stored failed runs are kept on a restart; --retry-failed reruns them)")
    try:
        table = studies.analyse(study, df, out)
    except Exception as e:  # the rows and results.parquet are stored: never lose them here
        msg = " ".join(str(e).split())[:300]
        print(f"warning: the {study!r} analysis failed on these results ({type(e).__name__}: "
              f"{msg}); the generic table instead", file=sys.stderr)
        table = studies.analyse("generic", df, out)
    print(table)
    print(f"results: {out / 'results.parquet'}; table: {out / 'table.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
