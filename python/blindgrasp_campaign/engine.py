"""Running a campaign on Dask distributed.

``run_campaign(campaign, out_dir)`` starts a ``LocalCluster`` (``workers`` worker
processes, one thread each) or connects to ``scheduler`` (an address such as
``tcp://host:8786``), submits one task per run that is not stored yet, and collects
the rows as they complete (progress bar on stderr). Then it writes
``out_dir/results.parquet``, one row per run of the campaign.

Nothing is shared but the scheduler: the client is the one writer of ``out_dir``. It
sends the FMUs to the workers by content (:mod:`.transport`: their bytes with their hash,
unpacked once per worker into the worker's own cache), sends each run's other inputs
(its scenario reading as text, the true μ, a MuJoCo scene) with the run, and stores the
rows (and with ``traces`` the traces) that come back: ``out_dir/rows/<run_id>.json`` and
``out_dir/traces/<run_id>.parquet``, each written whole (temporary file, fsync, rename).

Durability and restarts:

* a restarted campaign (same spec, same ``out_dir``, same FMUs) skips every stored run;
  FMUs that differ from the ones the stored rows were made with are refused
  (:class:`OutDirError`: the stored rows belong to the old ones);
* a worker that dies in the middle of a campaign loses only what it was running (and a
  result the client had not fetched yet), which the scheduler gives to another worker;
  every run is stored once, by the client;
* a client that dies loses only the runs in flight; the same command continues;
* a run that fails is a row with ``ok = False`` and the error, and a run whose
  worker died more often than the scheduler allows (a crash in the run itself) is
  a row with ``ok = False`` and ``error = "KilledWorker: ..."``; a restart keeps
  these unless ``retry_failed`` (their rows then move to ``rows/failed/``);
* a stored file that is not a complete row of its run (empty, truncated, not a row,
  another run's: :func:`blindgrasp_campaign.run.row_problem`) is named in a warning,
  renamed to ``<run_id>.json.bad`` and the run redone;
* a row the client cannot store (a full disk) stops the campaign with a
  :class:`CampaignError` naming the file; nothing half-written is left, and every row
  stored before it stays.

``workers`` is 1 to :data:`MAX_WORKERS_PER_CORE` per core (None: one per core);
a ``scheduler`` must answer and have a worker within ``connect_timeout`` s
(:class:`SchedulerUnreachable` otherwise); an output directory that cannot hold the
campaign is an :class:`OutDirError`, raised before anything runs. Every worker must run
the client's version of this package (checked before anything is submitted, and again
by each run: :class:`WorkerMismatch`, no row written).
"""

from __future__ import annotations

import json
import os
import tempfile
import time
import uuid
from pathlib import Path
from typing import Callable

import numpy as np

from .run import execute_batch, failed_row, read_row, run_inputs, set_aside, store_row
from .spec import Campaign
from .transport import (FmuBlob, StoreError, WorkerMismatch, _identity_of, campaign_key, describe,
                        held_batches, held_results, identity, read_fmu, release_held,
                        write_atomic)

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


class WorkerRefused(CampaignError):
    """A worker without the package or with another version of it than the client's."""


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


def prepare_out(campaign: Campaign, out: Path, fmu_hashes: dict | None = None) -> None:
    """Create ``out`` (or check it) for ``campaign``: a writable directory holding no other
    campaign, and no rows made with other FMUs than ``fmu_hashes`` ({file name: sha256}).
    :class:`OutDirError` naming the path otherwise, before anything runs."""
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
        old = have.get("fmus")
        if fmu_hashes and old != fmu_hashes:
            rows = out / "rows"
            if isinstance(old, dict) and rows.is_dir() and any(rows.glob("*.json")):
                changed = sorted(k for k in set(old) | set(fmu_hashes)
                                 if old.get(k) != fmu_hashes.get(k))
                raise OutDirError(
                    f"{out}: its stored rows were made with other FMUs ("
                    + "; ".join(f"{k}: {str(old.get(k))[:12]}... now {str(fmu_hashes.get(k))[:12]}..."
                                for k in changed)
                    + "): the stored rows belong to the old ones; use another --out, or "
                    "remove it to redo the campaign with these")
            _write_spec(f, dict(have, fmus=fmu_hashes))
    else:
        _write_spec(f, dict(want, fmus=fmu_hashes) if fmu_hashes else want)


def _write_spec(f: Path, doc: dict) -> None:
    try:
        write_atomic(f, json.dumps(doc, indent=1, sort_keys=True).encode())
    except StoreError as e:
        raise OutDirError(e.strerror) from None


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


def check_workers_identity(client) -> int:
    """The number of workers, after checking that each runs the client's package
    (:func:`transport.identity`); :class:`WorkerRefused` naming the worker and both
    versions otherwise (a worker without the package cannot even load the check)."""
    mine = identity()
    got = client.run(identity, on_error="return")
    bad = []
    for addr, ident in sorted(got.items()):
        if isinstance(ident, BaseException):
            bad.append(f"{addr}: cannot load the package ({type(ident).__name__}: "
                       f"{' '.join(str(ident).split())[:200]})")
        elif ident != mine:
            bad.append(f"{addr}: {describe(ident)}")
    if bad:
        raise WorkerRefused("workers refused, nothing submitted: the client runs "
                            f"blindgrasp_campaign {describe(mine)}, but " + "; ".join(bad)
                            + ": install the client's version (the project's python/ and venv) "
                            "on every worker")
    return len(got)


def _refusal(res) -> str | None:
    """The message of a task error that means the worker cannot run the campaign at all
    (another package, none): the campaign stops, no row is stored for it."""
    if isinstance(res, WorkerMismatch):
        return str(res)
    if isinstance(res, ImportError) and "blindgrasp" in str(res):
        return f"a worker cannot load the package ({type(res).__name__}: {res})"
    return None


#: runs per task at most: a task's own cost (scheduling, messages) shared by this many
MAX_BATCH = 16


def batch_size(n_runs: int, n_workers) -> int:
    """Runs per task: about eight tasks per worker in all, 1 to :data:`MAX_BATCH` (a
    short campaign keeps one run per task, so that a fault costs a single run)."""
    return max(1, min(MAX_BATCH, n_runs // (8 * max(1, n_workers or 1))))


def _blob_futures(client, blobs):
    """The FMU blobs as Dask task results (one copy per worker that needs one; recomputed
    from the task if the worker holding it dies)."""
    import warnings

    with warnings.catch_warnings():  # "large object in the task graph": that is the point
        warnings.simplefilter("ignore")
        return [client.submit(_identity_of, b, key=f"fmu-{b.sha256[:24]}", pure=False)
                for b in blobs]


def run_campaign(campaign: Campaign, out_dir, fmus, *, workers: int | None = None,
                 scheduler: str | None = None, engine: str = "python", runner=None,
                 progress: bool = True, on_row: Callable | None = None, client=None,
                 retry_failed: bool = False,
                 connect_timeout: float = DEFAULT_CONNECT_TIMEOUT_S, warn=None) -> dict:
    """Run every run of ``campaign`` that ``out_dir`` does not hold yet; write
    ``results.parquet``. Returns a summary dict (counts, wall time, runs/s, cost).

    A stored failed run (``ok = False``) counts as done unless ``retry_failed``: then
    its row moves to ``rows/failed/`` and the run is redone. A stored file that is not
    a complete row is set aside (``.bad``, with a warning through ``warn``, default
    stderr) and its run redone.

    ``on_row(n_done, row, client)`` is called after each stored row (tests use it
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
    blobs: list[FmuBlob] = []
    for f in fmus:
        try:
            blobs.append(read_fmu(f))
        except (OSError, ValueError) as e:
            raise CampaignError(f"FMU {f}: cannot read it: {getattr(e, 'strerror', None) or e}") from None
    prepare_out(campaign, out, {b.name: b.sha256 for b in blobs})
    have = stored_rows(out, runs, warn)
    retried = retire_failed(out, have) if retry_failed else []
    todo = [r for r in runs if r.run_id not in have]
    cache = out / "scenarios"  # the client's own: scenario readings, MuJoCo scene exports
    t0 = time.perf_counter()
    n_workers = None
    t_started = None
    own = client is None
    cluster = None
    n_fail = 0
    n = 0
    interrupted = 0
    costs = []
    if todo:
        try:
            inputs = {r.run_id: run_inputs(r.params, cache) for r in todo}
        except Exception as e:
            raise CampaignError(f"campaign {campaign.name}: cannot prepare the runs' inputs: "
                                f"{type(e).__name__}: {' '.join(str(e).split())[:300]}") from None
        if own:
            client, cluster = make_client(workers, scheduler, connect_timeout)
        bar = _bar(len(todo), campaign.name, progress)
        futs = []
        try:
            n_workers = check_workers_identity(client)
            t_started = time.perf_counter()
            expect = identity()
            # results held under this key belong to this spec, these FMUs and this --out
            hold = campaign_key(campaign.spec_hash + "".join(b.sha256[:16] for b in blobs), out)

            def store(r, row, trace):
                nonlocal n, n_fail
                try:
                    store_row(out, row, trace)
                except StoreError as e:
                    raise CampaignError(f"campaign {campaign.name} stopped: {e.strerror}; "
                                        f"the {n} row(s) stored before it are kept, the same "
                                        "command continues once there is room") from None
                costs.append((row.get("wall_s"), row.get("sim_s"), row.get("metrics_s"),
                               row.get("loop_s"), row.get("load_s")))
                n_fail += 0 if row.get("ok") else 1
                n += 1
                if on_row is not None:
                    on_row(n, row, client)
                bar.update(1)
            for attempt in range(MAX_RECONNECTS + 1):
                if attempt:  # the client lost the scheduler: reconnect, submit the rest
                    now = stored_ids(out, todo)
                    todo = [r for r in todo if r.run_id not in now]
                    if not todo:
                        break
                    client.close()
                    client = (Client(cluster) if cluster is not None
                              else connect_scheduler(scheduler, connect_timeout))
                    check_workers_identity(client)
                # what runs of an earlier client of this campaign completed meanwhile
                held = held_results(client, hold)
                for r in [r for r in todo if r.run_id in held]:
                    res = held[r.run_id]
                    if isinstance(res.get("row"), dict) and res["row"].get("run_id") == r.run_id:
                        store(r, res["row"], res.get("trace"))
                for b in held_batches(client, hold):
                    release_held(client, hold, b)
                if held:
                    now = stored_ids(out, todo)
                    todo = [r for r in todo if r.run_id not in now]
                if not todo:
                    break
                blob_futs = _blob_futures(client, blobs)
                session = uuid.uuid4().hex[:8]
                by_key = {}

                def submit(batch_runs):
                    bid = f"{session}-{len(by_key)}"
                    fut = client.submit(execute_batch, bid, batch_runs,
                                        [inputs[r.run_id] for r in batch_runs], blob_futs,
                                        engine, runner, campaign.traces, expect, hold,
                                        key=f"runs-{hold}-{bid}", pure=False)
                    by_key[fut.key] = (bid, batch_runs)
                    return fut

                size = batch_size(len(todo), n_workers)
                futs = [submit(todo[i:i + size]) for i in range(0, len(todo), size)]
                interrupted = 0
                # results fetched in batches (one round trip for many completed tasks)
                done = as_completed(futs, with_results=True, raise_errors=False)
                for got in done.batches():
                    for fut, res in got:
                        bid, batch_runs = by_key[fut.key]
                        if isinstance(res, CancelledError):
                            # not the runs' failure: the client lost the scheduler; the
                            # runs stay to do
                            interrupted += 1
                            continue
                        why = _refusal(res)
                        if why:
                            raise WorkerRefused(f"campaign {campaign.name} stopped, run "
                                                f"{batch_runs[0].run_id} not stored: {why}")
                        if isinstance(res, BaseException) or fut.status == "error":
                            # KilledWorker (a worker died on this task too often) or a
                            # failure outside execute(): the task's completed runs are
                            # held; of several runs, each other one is tried alone (the
                            # culprit becomes its own failed row); one run fails
                            kept = held_results(client, hold) if hold else {}
                            rest = []
                            for r in batch_runs:
                                k = kept.get(r.run_id)
                                if isinstance(k, dict) and isinstance(k.get("row"), dict):
                                    store(r, k["row"], k.get("trace"))
                                elif len(batch_runs) > 1:
                                    rest.append(r)
                                else:
                                    row = failed_row(r, f"{type(res).__name__}: {res}"[:2000])
                                    row["engine"] = engine
                                    store(r, row, None)
                            for r in rest:
                                f = submit([r])
                                futs.append(f)
                                done.add(f)
                        else:
                            for r, one in zip(batch_runs, res):
                                store(r, one["row"], one["trace"])
                        if hold:
                            release_held(client, hold, bid)
                        fut.release()
                    bar.set_postfix(failed=n_fail, refresh=False)
                if not interrupted:
                    break
        finally:
            bar.close()
            for f in futs:
                f.cancel()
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
    try:
        table = write_results(out, runs)
    except StoreError as e:
        raise CampaignError(f"campaign {campaign.name}: every row is stored, but {e.strerror}; "
                            "the same command writes it once there is room") from None
    summary = {"campaign": campaign.name, "runs": len(runs), "skipped_stored": len(have),
               "ran": len(runs) - len(have), "retried_failed": len(retried),
               "failed_now": n_fail, "failed_total": int((~table["ok"]).sum()),
               "wall_s": wall,
               "runs_per_s": ((len(runs) - len(have)) / wall) if len(runs) > len(have) else float("nan"),
               "workers": n_workers, "engine": engine, "out": str(out),
               "start_s": (t_started - t0) if t_started else 0.0,
               **cost_summary(costs, wall - ((t_started - t0) if t_started else 0.0), n_workers)}
    try:
        write_atomic(out / "last_summary.json", json.dumps(summary, indent=1).encode())
    except StoreError as e:
        raise CampaignError(e.strerror) from None
    return summary


def cost_summary(costs, wall: float, n_workers) -> dict:
    """Where the time went, from the rows of this session: the median wall of a run in
    its worker, of its co-simulation (``sim_s``: the FMUs' instantiation and the loop)
    and of its metrics; the workers' busy fraction (the rest is scheduling, transfer and
    the client's stores)."""
    def med(i):
        v = [c[i] for c in costs if isinstance(c[i], (int, float)) and c[i] == c[i]]
        return float(np.median(v)) if v else float("nan")

    busy = sum(c[0] for c in costs if isinstance(c[0], (int, float)) and c[0] == c[0])
    cap = wall * n_workers if n_workers else float("nan")
    return {"running_s": wall,
            "runs_per_s_running": len(costs) / wall if costs and wall > 0 else float("nan"),
            "run_wall_median_s": med(0), "run_sim_median_s": med(1),
            "run_metrics_median_s": med(2), "run_loop_median_s": med(3),
            "run_load_median_s": med(4), "worker_busy_s": busy,
            "worker_busy_fraction": busy / cap if cap and cap == cap and cap > 0 else float("nan")}


def cost_lines(s: dict) -> list[str]:
    """The summary's cost, for people (:func:`cost_summary`)."""
    if not s.get("ran") or s.get("run_wall_median_s") != s.get("run_wall_median_s"):
        return []
    w, sim, m = s["run_wall_median_s"], s["run_sim_median_s"], s["run_metrics_median_s"]
    rest = w - (sim if sim == sim else 0.0) - (m if m == m else 0.0)
    loop, load = s.get("run_loop_median_s", float("nan")), s.get("run_load_median_s", float("nan"))
    inner = (f" (the master's loop {loop * 1e3:.1f} ms, the FMUs' load {load * 1e3:.1f} ms, the "
             f"rest the recording's transfer)" if loop == loop and load == load else "")
    return [f"start (cluster, inputs, the workers' check) {s['start_s']:.1f} s, then "
            f"{s['runs_per_s_running']:.2f} runs/s for {s['running_s']:.1f} s",
            f"per run in a worker (median): {w * 1e3:.1f} ms = co-simulation {sim * 1e3:.1f} ms"
            f"{inner} + metrics {m * 1e3:.1f} ms + inputs/cache/trace {rest * 1e3:.1f} ms",
            f"workers busy {100 * s['worker_busy_fraction']:.0f} % of {s['workers']} x "
            f"{s['running_s']:.1f} s; the rest: scheduling, transfer, the client's stores"]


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
    import io

    buf = io.BytesIO()
    df.to_parquet(buf, index=False)
    write_atomic(out / "results.parquet", buf.getvalue())
    return df


def read_results(out_dir):
    import pandas as pd

    return pd.read_parquet(Path(out_dir) / "results.parquet")


def nanfloat(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return np.nan
