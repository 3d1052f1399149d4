"""Running a campaign on Dask distributed.

``run_campaign(campaign, out_dir)`` starts a ``LocalCluster`` (``workers`` worker
processes, one thread each) or connects to ``scheduler`` (an address such as
``tcp://host:8786``), submits one task per run that is not stored yet, and collects
the rows as they complete (progress bar on stderr). Then it writes
``out_dir/results.parquet``, one row per run of the campaign.

Durability and restarts: a task writes its row to ``out_dir/rows/<run_id>.json``
(atomic rename) before it returns, and a task whose row exists returns it without
running again. So

* a restarted campaign (same spec, same ``out_dir``) skips every completed run;
* a worker that dies in the middle of a campaign loses only the run it was doing,
  which the scheduler gives to another worker; a completed run whose result was
  still in the dead worker's memory is read back from its row, not run twice;
* a run that fails is a row with ``ok = False`` and the error, and a run whose
  worker died more often than the scheduler allows (a crash in the run itself) is
  a row with ``ok = False`` and ``error = "KilledWorker: ..."``.

On a cluster, ``out_dir`` and the FMU files must be on a filesystem that every
worker sees at the same path (the usual shared home or project directory), and the
workers need this package and its requirements (the project's venv).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Callable

import numpy as np

from .run import execute, failed_row, store_row
from .spec import Campaign

SPEC_FILE = "campaign.json"


def _prepare_out(campaign: Campaign, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    f = out / SPEC_FILE
    want = {"name": campaign.name, "spec_hash": campaign.spec_hash, "spec": campaign.raw}
    if f.exists():
        have = json.loads(f.read_text())
        if have.get("spec_hash") != campaign.spec_hash:
            raise RuntimeError(
                f"{out} holds campaign {have.get('name')!r} with another spec "
                f"(hash {have.get('spec_hash')} != {campaign.spec_hash}): use another --out "
                "or remove it")
    else:
        f.write_text(json.dumps(want, indent=1, sort_keys=True))


def stored_ids(out: Path) -> set[str]:
    d = out / "rows"
    return {p.stem for p in d.glob("*.json")} if d.is_dir() else set()


#: comm timeouts: generous, so that a loaded machine (the workers hold the CPU) does
#: not read as a lost connection
DASK_CONFIG = {"distributed.comm.timeouts.connect": "120s",
               "distributed.comm.timeouts.tcp": "600s",
               "distributed.scheduler.worker-ttl": "15 minutes"}
MAX_RECONNECTS = 3


def make_client(workers: int | None = None, scheduler: str | None = None):
    import dask
    from distributed import Client, LocalCluster

    dask.config.set(DASK_CONFIG)
    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None, memory_limit=0,
                           silence_logs=40)
    return Client(cluster), cluster


def run_campaign(campaign: Campaign, out_dir, fmus, *, workers: int | None = None,
                 scheduler: str | None = None, engine: str = "python", runner=None,
                 progress: bool = True, on_row: Callable | None = None, client=None) -> dict:
    """Run every run of ``campaign`` that ``out_dir`` does not hold yet; write
    ``results.parquet``. Returns a summary dict (counts, wall time, runs/s).

    ``on_row(n_done, row, client)`` is called after each completed row (tests use it
    to kill a worker in the middle)."""
    from concurrent.futures import CancelledError

    from distributed import Client, as_completed

    out = Path(out_dir).resolve()
    runs = campaign.expand()
    _prepare_out(campaign, out)
    have = stored_ids(out)
    todo = [r for r in runs if r.run_id not in have]
    fmus = tuple(str(Path(f).resolve()) for f in fmus)
    t0 = time.perf_counter()
    n_workers = None
    own = client is None
    cluster = None
    n_fail = 0
    n = 0
    interrupted = 0
    if todo:
        if own:
            client, cluster = make_client(workers, scheduler)
        bar = _bar(len(todo), campaign.name, progress)
        try:
            n_workers = len(client.scheduler_info().get("workers", {}))
            for attempt in range(MAX_RECONNECTS + 1):
                if attempt:  # the client lost the scheduler: reconnect, submit the rest
                    now = stored_ids(out)
                    todo = [r for r in todo if r.run_id not in now]
                    if not todo:
                        break
                    client.close()
                    client = Client(cluster) if cluster is not None else Client(scheduler)
                by_key = {}
                futs = []
                for r in todo:
                    fut = client.submit(execute, r, fmus, str(out), engine, runner,
                                        campaign.traces, key=f"run-{campaign.name}-{r.run_id}",
                                        pure=False)
                    by_key[fut.key] = r
                    futs.append(fut)
                interrupted = 0
                # results fetched in batches (one round trip for many completed runs)
                done = as_completed(futs, with_results=True, raise_errors=False)
                for batch in done.batches():
                    for fut, res in batch:
                        r = by_key[fut.key]
                        if isinstance(res, CancelledError):
                            # not the run's failure: the client lost the scheduler; the
                            # run stays to do (its row, if it completed, is stored)
                            interrupted += 1
                            continue
                        if isinstance(res, BaseException) or fut.status == "error":
                            # KilledWorker (the run's worker died too often) or a failure
                            # outside execute()
                            row = failed_row(r, f"{type(res).__name__}: {res}"[:2000])
                            row["engine"] = engine
                            store_row(out, row)
                        else:
                            row = res
                        n_fail += 0 if row.get("ok") else 1
                        n += 1
                        if on_row is not None:
                            on_row(n, row, client)
                        fut.release()
                        bar.update(1)
                    bar.set_postfix(failed=n_fail, refresh=False)
                if not interrupted:
                    break
        finally:
            bar.close()
            if own:
                client.close()
                if cluster is not None:
                    cluster.close()
    missing = [r.run_id for r in runs if r.run_id not in stored_ids(out)]
    if missing:
        raise RuntimeError(f"campaign {campaign.name}: {len(missing)} run(s) not done (the "
                           f"client lost the scheduler {MAX_RECONNECTS + 1} times); run the "
                           "same command again to continue")
    wall = time.perf_counter() - t0
    table = write_results(out, [r.run_id for r in runs])
    summary = {"campaign": campaign.name, "runs": len(runs), "skipped_stored": len(have),
               "ran": len(runs) - len(have), "failed_now": n_fail, "failed_total": int((~table["ok"]).sum()),
               "wall_s": wall,
               "runs_per_s": ((len(runs) - len(have)) / wall) if len(runs) > len(have) else float("nan"),
               "workers": n_workers, "engine": engine, "out": str(out)}
    (out / "last_summary.json").write_text(json.dumps(summary, indent=1))
    return summary


def _bar(total, name, on):
    from tqdm import tqdm

    return tqdm(total=total, desc=name, unit="run", disable=not on, smoothing=0.05)


def load_rows(out: Path, ids) -> list[dict]:
    rows = []
    for rid in ids:
        p = out / "rows" / f"{rid}.json"
        if not p.exists():
            raise RuntimeError(f"run {rid} has no stored row in {out / 'rows'}")
        row = json.loads(p.read_text())
        row.pop("_from_store", None)
        rows.append(row)
    return rows


def write_results(out: Path, ids):
    """``results.parquet`` from the stored rows (in campaign order); returns a pandas frame."""
    import pandas as pd

    rows = load_rows(out, ids)
    df = pd.DataFrame(rows)
    for c in df.columns:  # mixed None/float columns: floats; object columns stay strings
        if df[c].dtype == object and c.startswith("p_"):
            df[c] = df[c].astype(str).where(df[c].notna(), None)
    df["ok"] = df["ok"].astype(bool)
    if "error" in df:
        df["error"] = df["error"].fillna("").astype(str)
    tmp = out / ".results.parquet.tmp"
    df.to_parquet(tmp, index=False)
    os.replace(tmp, out / "results.parquet")
    return df


def read_results(out_dir):
    import pandas as pd

    return pd.read_parquet(Path(out_dir) / "results.parquet")


def nanfloat(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return np.nan
