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
  a row with ``ok = False`` and ``error = "KilledWorker: ..."``; a restart keeps
  these unless ``retry_failed`` (their rows then move to ``rows/failed/``);
* a stored file that is not a complete row of its run (empty, truncated, not a row,
  another run's: :func:`blindgrasp_campaign.run.row_problem`) is named in a warning,
  renamed to ``<run_id>.json.bad`` and the run redone.

``workers`` is 1 to :data:`MAX_WORKERS_PER_CORE` per core (None: one per core);
a ``scheduler`` must answer and have a worker within ``connect_timeout`` s
(:class:`SchedulerUnreachable` otherwise); an output directory that cannot hold the
campaign is an :class:`OutDirError`, raised before anything runs.

On a cluster, ``out_dir`` and the FMU files must be on a filesystem that every
worker sees at the same path (the usual shared home or project directory), and the
workers need this package and its requirements (the project's venv).
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path
from typing import Callable

import numpy as np

from .run import execute, failed_row, read_row, set_aside, store_row
from .spec import Campaign

SPEC_FILE = "campaign.json"
#: workers of a LocalCluster: at most this many per core (more only oversubscribe the
#: machine: each worker is a process running one co-simulation at a time)
MAX_WORKERS_PER_CORE = 4
#: seconds to reach a ``scheduler`` (connection and Dask handshake) before giving up
DEFAULT_CONNECT_TIMEOUT_S = 10.0
MAX_CONNECT_TIMEOUT_S = 3600.0


class CampaignError(RuntimeError):
    """A campaign that cannot start or finish; the message is one line naming the cause."""


class OutDirError(CampaignError):
    """The output directory cannot hold the campaign (a file, not writable, another spec)."""


class SchedulerUnreachable(CampaignError):
    """The Dask scheduler did not answer within the connect timeout."""


def max_workers() -> int:
    return MAX_WORKERS_PER_CORE * (os.cpu_count() or 1)


def check_workers(workers) -> int | None:
    """``workers`` as an int in 1..:func:`max_workers`, or None (the default: one per
    core); ValueError naming ``workers`` for anything else (0, negative, too many, not
    an integer)."""
    if workers is None:
        return None
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)):
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    if not 1 <= workers <= max_workers():
        raise ValueError(f"workers must be between 1 and {max_workers()} "
                         f"({MAX_WORKERS_PER_CORE} per core on this machine's "
                         f"{os.cpu_count() or 1}), got {workers}")
    return int(workers)


def check_connect_timeout(t) -> float:
    t = float(t)
    if not (0 < t <= MAX_CONNECT_TIMEOUT_S):  # also refuses NaN
        raise ValueError(f"connect timeout must be > 0 and <= {MAX_CONNECT_TIMEOUT_S:g} s, got {t!r}")
    return t


def prepare_out(campaign: Campaign, out: Path) -> None:
    """Create ``out`` (or check it) for ``campaign``: a writable directory holding no other
    campaign. :class:`OutDirError` naming the path otherwise, before anything runs."""
    if out.exists() and not out.is_dir():
        raise OutDirError(f"output directory {out}: exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutDirError(f"output directory {out}: cannot create it: {e.strerror or e}") from None
    for sub, want_dir in (("rows", True), ("traces", True), ("scenarios", True),
                          (SPEC_FILE, False), ("results.parquet", False), ("table.md", False),
                          ("executions.log", False), ("last_summary.json", False)):
        q = out / sub
        if q.exists() and not want_dir and not q.is_dir() and not q.is_file():
            raise OutDirError(f"{q}: not a regular file (a FIFO or a device), where the "
                              "campaign writes a file: use another --out or remove it")
        if q.exists() and q.is_dir() != want_dir:
            raise OutDirError(f"{q}: {'not a directory' if want_dir else 'a directory'}, where "
                              f"the campaign writes {'its ' + sub if want_dir else 'a file'}: "
                              "not a campaign directory; use another --out or remove it")
    try:  # writable? (permissions, a read-only filesystem; root ignores the mode bits)
        fd, probe = tempfile.mkstemp(prefix=".write-probe-", dir=out)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise OutDirError(f"output directory {out}: not writable: {e.strerror or e}") from None
    f = out / SPEC_FILE
    want = {"name": campaign.name, "spec_hash": campaign.spec_hash, "spec": campaign.raw}
    if f.exists() or f.is_symlink():
        try:
            have = json.loads(f.read_text())
            if not isinstance(have, dict):
                raise ValueError("not a JSON object")
        except (OSError, ValueError) as e:
            raise OutDirError(f"{f}: unreadable ({e}): not a campaign directory; use another "
                              "--out or remove it") from None
        if have.get("spec_hash") != campaign.spec_hash:
            old = have.get("spec") if isinstance(have.get("spec"), dict) else {}
            diff = sorted(k for k in set(old) | set(campaign.raw)
                          if old.get(k) != campaign.raw.get(k))
            raise OutDirError(
                f"{out} holds campaign {have.get('name')!r} with another spec "
                f"(hash {have.get('spec_hash')} != {campaign.spec_hash}"
                + (f"; it differs in {', '.join(diff)}" if diff and old else "")
                + "): use another --out or remove it")
    else:
        tmp = out / f".{SPEC_FILE}.{os.getpid()}.tmp"
        tmp.write_text(json.dumps(want, indent=1, sort_keys=True))
        os.replace(tmp, f)


_prepare_out = prepare_out


def stored_rows(out: Path, runs, warn=None) -> dict:
    """{run_id: row} of the runs whose stored row is complete; a file that is not a
    complete row (empty, truncated, not JSON, another run's) is set aside as ``.bad``
    with a warning, so that its run is redone."""
    d = out / "rows"
    have = {}
    if not d.is_dir():
        return have
    for r in runs:
        p = d / f"{r.run_id}.json"
        row, bad = read_row(p, r)
        if row is not None:
            have[r.run_id] = row
        elif bad:
            set_aside(p, bad, warn)
    return have


def stored_ids(out: Path, runs=None) -> set[str]:
    """The ids of the complete stored rows of ``runs`` (every ``rows/*.json`` without)."""
    if runs is not None:
        return set(stored_rows(out, runs))
    d = out / "rows"
    return {p.stem for p in d.glob("*.json")} if d.is_dir() else set()


def retire_failed(out: Path, have: dict) -> list[str]:
    """Move the stored failed rows to ``rows/failed/<id>.<n>.json`` (kept as a history)
    and drop them from ``have``; returns their ids."""
    ids = [rid for rid, row in have.items() if not row.get("ok")]
    if ids:
        (out / "rows" / "failed").mkdir(parents=True, exist_ok=True)
    for rid in ids:
        src = out / "rows" / f"{rid}.json"
        for n in range(1_000_000):
            dest = out / "rows" / "failed" / f"{rid}.{n}.json"
            if not dest.exists():
                break
        try:
            os.replace(src, dest)
        except FileNotFoundError:
            pass
        del have[rid]
    return ids


#: comm timeouts: generous, so that a loaded machine (the workers hold the CPU) does
#: not read as a lost connection
DASK_CONFIG = {"distributed.comm.timeouts.connect": "120s",
               "distributed.comm.timeouts.tcp": "600s",
               "distributed.scheduler.worker-ttl": "15 minutes"}
MAX_RECONNECTS = 3


def _probe_scheduler(address: str, timeout: float) -> None:
    """Connect to ``address`` and complete the Dask handshake within ``timeout`` s
    (distributed's own connect waits for ever for the handshake of a listener that
    accepts and never answers); :class:`SchedulerUnreachable` otherwise. Runs in a
    thread of its own, so that it works from inside an event loop (a notebook) too."""
    import asyncio
    from concurrent.futures import ThreadPoolExecutor

    from distributed.comm import connect
    from distributed.security import Security

    args = Security().get_connection_args("client")  # tls:// as the Client would

    async def probe():
        comm = await asyncio.wait_for(connect(address, timeout=timeout, **args), timeout)
        await comm.close()

    try:
        with ThreadPoolExecutor(1) as ex:
            ex.submit(asyncio.run, probe()).result()
    except (asyncio.TimeoutError, TimeoutError):
        raise SchedulerUnreachable(
            f"Dask scheduler {address}: no answer within {timeout:g} s (connection or "
            "handshake timed out): check the address and that the scheduler runs "
            "(--connect-timeout sets the wait)") from None
    except Exception as e:  # OSError (refused, unreachable), ValueError (a bad address)
        msg = " ".join(str(e).split()) or type(e).__name__
        raise SchedulerUnreachable(f"Dask scheduler {address}: cannot connect: {msg[:300]}") from None


def connect_scheduler(address: str, timeout: float = DEFAULT_CONNECT_TIMEOUT_S):
    """A Client of the scheduler at ``address`` that has at least one worker, or
    :class:`SchedulerUnreachable` within about ``timeout`` s for each of the probe, the
    client's registration and the wait for a worker (a scheduler without workers would
    otherwise hold the campaign for ever)."""
    from distributed import Client

    timeout = check_connect_timeout(timeout)
    _probe_scheduler(address, timeout)
    try:
        client = Client(address, timeout=timeout)
    except Exception as e:
        msg = " ".join(str(e).split()) or type(e).__name__
        raise SchedulerUnreachable(f"Dask scheduler {address}: {msg[:300]}") from None
    try:
        client.wait_for_workers(1, timeout=timeout)
    except Exception:
        client.close()
        raise SchedulerUnreachable(
            f"Dask scheduler {address}: no worker within {timeout:g} s: start workers "
            f"with `dask worker {address}` (from the project's venv)") from None
    return client


def make_client(workers: int | None = None, scheduler: str | None = None,
                connect_timeout: float = DEFAULT_CONNECT_TIMEOUT_S):
    import dask
    from distributed import Client, LocalCluster

    workers = check_workers(workers)
    dask.config.set(DASK_CONFIG)
    if scheduler:
        if workers is not None:
            raise ValueError("workers is for a LocalCluster: the scheduler's workers are "
                             "started with it (dask worker ADDRESS)")
        return connect_scheduler(scheduler, connect_timeout), None
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None, memory_limit=0,
                           silence_logs=40)
    return Client(cluster), cluster


def run_campaign(campaign: Campaign, out_dir, fmus, *, workers: int | None = None,
                 scheduler: str | None = None, engine: str = "python", runner=None,
                 progress: bool = True, on_row: Callable | None = None, client=None,
                 retry_failed: bool = False,
                 connect_timeout: float = DEFAULT_CONNECT_TIMEOUT_S, warn=None) -> dict:
    """Run every run of ``campaign`` that ``out_dir`` does not hold yet; write
    ``results.parquet``. Returns a summary dict (counts, wall time, runs/s).

    A stored failed run (``ok = False``) counts as done unless ``retry_failed``: then
    its row moves to ``rows/failed/`` and the run is redone. A stored file that is not
    a complete row is set aside (``.bad``, with a warning through ``warn``, default
    stderr) and its run redone.

    ``on_row(n_done, row, client)`` is called after each completed row (tests use it
    to kill a worker in the middle)."""
    from concurrent.futures import CancelledError

    from distributed import Client, as_completed

    workers = check_workers(workers)
    if engine not in ("python", "rust"):
        raise ValueError(f"engine must be 'python' or 'rust', got {engine!r}")
    if scheduler and workers is not None:
        raise ValueError("workers is for a LocalCluster, not with a scheduler")
    connect_timeout = check_connect_timeout(connect_timeout)
    out = Path(out_dir).resolve()
    runs = campaign.expand()
    if engine == "rust" and any(r.params.get("plant") == "mujoco" for r in runs):
        raise ValueError("engine rust: the Rust runner has no MuJoCo plant; plant = mujoco "
                         "runs on engine python")
    prepare_out(campaign, out)
    have = stored_rows(out, runs, warn)
    retried = retire_failed(out, have) if retry_failed else []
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
            client, cluster = make_client(workers, scheduler, connect_timeout)
        bar = _bar(len(todo), campaign.name, progress)
        try:
            n_workers = len(client.scheduler_info().get("workers", {}))
            for attempt in range(MAX_RECONNECTS + 1):
                if attempt:  # the client lost the scheduler: reconnect, submit the rest
                    now = stored_ids(out, todo)
                    todo = [r for r in todo if r.run_id not in now]
                    if not todo:
                        break
                    client.close()
                    client = (Client(cluster) if cluster is not None
                              else connect_scheduler(scheduler, connect_timeout))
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
    stored = stored_ids(out, runs)  # once: per run it was quadratic in the campaign's size
    missing = [r.run_id for r in runs if r.run_id not in stored]
    if missing:
        raise CampaignError(f"campaign {campaign.name}: {len(missing)} run(s) not done (the "
                            f"client lost the scheduler {MAX_RECONNECTS + 1} times); run the "
                            "same command again to continue")
    wall = time.perf_counter() - t0
    table = write_results(out, runs)
    summary = {"campaign": campaign.name, "runs": len(runs), "skipped_stored": len(have),
               "ran": len(runs) - len(have), "retried_failed": len(retried),
               "failed_now": n_fail, "failed_total": int((~table["ok"]).sum()),
               "wall_s": wall,
               "runs_per_s": ((len(runs) - len(have)) / wall) if len(runs) > len(have) else float("nan"),
               "workers": n_workers, "engine": engine, "out": str(out)}
    (out / "last_summary.json").write_text(json.dumps(summary, indent=1))
    return summary


def _bar(total, name, on):
    from tqdm import tqdm

    return tqdm(total=total, desc=name, unit="run", disable=not on, smoothing=0.05)


def load_rows(out: Path, runs) -> list[dict]:
    """The stored rows of ``runs`` (RunSpecs), each checked complete."""
    rows = []
    for r in runs:
        p = out / "rows" / f"{r.run_id}.json"
        row, bad = read_row(p, r)
        if row is None:
            raise CampaignError(f"run {r.run_id}: {p}: " + (bad or "no stored row"))
        row.pop("_from_store", None)
        rows.append(row)
    return rows


def write_results(out: Path, runs):
    """``results.parquet`` from the stored rows of ``runs`` (in campaign order); returns a
    pandas frame."""
    import pandas as pd

    rows = load_rows(out, runs)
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
