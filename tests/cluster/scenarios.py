"""The cluster scenarios of tests/test_cluster_netns.py (and scripts/cluster-netns.sh):
a clean campaign, a worker host killed, a worker's link cut, the client restarted.

Each takes a started :class:`CampaignCluster` and returns a dict: the counts of
:meth:`CampaignCluster.counts` plus what the fault case needs to judge them
(``in_flight``: the runs that were on the faulted host, or with the killed client, and
not stored when the fault came: the runs that may have been executed twice).
"""

from __future__ import annotations

import signal
import subprocess
import time
from pathlib import Path

from .campaign_cluster import CampaignCluster, run_ids, spec_text

#: a fault comes once this many rows are stored (of 24)
FAULT_AFTER_ROWS = 6
CLIENT_TIMEOUT_S = 240


def _spec(cl: CampaignCluster, name: str) -> tuple[Path, list[str]]:
    spec = cl.root / f"{name}.toml"
    spec.write_text(spec_text(name))
    return spec, run_ids(spec)


def _finish(cl: CampaignCluster, proc: subprocess.Popen, n: int = 1) -> int:
    try:
        return proc.wait(timeout=CLIENT_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise RuntimeError(f"client {n} did not finish in {CLIENT_TIMEOUT_S} s\n"
                           + cl.diagnostics()) from None


def _started_on(cl: CampaignCluster, host: str) -> set[str]:
    return {e.run_id for e in cl.executions() if e.host == host and e.what == "start"}


def clean(cl: CampaignCluster) -> dict:
    spec, ids = _spec(cl, "cluster-clean")
    views_before = {w: cl.worker_view(w) for w in cl.worker_names}
    t0 = time.monotonic()
    rc = _finish(cl, cl.start_client(spec))
    res = cl.counts(ids)
    res.update(name="clean", rc=rc, wall_s=time.monotonic() - t0,
               views_before=views_before,
               views_after={w: cl.worker_view(w) for w in cl.worker_names},
               cached={w: cl.cached_fmus(w) for w in cl.worker_names},
               worker_pids={w: {e.pid for e in cl.executions() if e.host == w}
                            for w in cl.worker_names},
               client_log_pids={e.pid for e in cl.executions() if e.host == "client"} - {None},
               client_log_whats=sorted({e.what for e in cl.executions() if e.host == "client"}))
    return res


def _host_fault(cl: CampaignCluster, spec_name: str, name: str, host: str, fault,
                in_flight_after_finish: bool) -> dict:
    """A campaign with ``fault(host)`` once FAULT_AFTER_ROWS rows are stored: its counts,
    and ``in_flight`` the runs started on ``host`` and not stored at the fault (read at
    once for a dead host, whose log is complete; after the campaign for a cut-off one,
    which goes on with what it was given)."""
    spec, ids = _spec(cl, spec_name)
    t0 = time.monotonic()
    proc = cl.start_client(spec)
    before = cl.wait_rows(FAULT_AFTER_ROWS, proc)
    t_fault = time.monotonic() - t0
    extra = fault(host)
    in_flight = None if in_flight_after_finish else _started_on(cl, host) - before
    rc = _finish(cl, proc)
    if in_flight is None:
        in_flight = _started_on(cl, host) - before
    res = cl.counts(ids)
    res.update(name=f"{name} {host}", rc=rc, wall_s=time.monotonic() - t0, fault_at_s=t_fault,
               rows_at_fault=len(before), in_flight=sorted(in_flight), **extra)
    return res


def kill_worker(cl: CampaignCluster, host: str = "w1") -> dict:
    return _host_fault(cl, "cluster-kill", "kill", host,
                       lambda h: {"killed_pids": len(cl.lab.kill_host(h))},
                       in_flight_after_finish=False)


def link_down(cl: CampaignCluster, host: str = "w1") -> dict:
    return _host_fault(cl, "cluster-link", "link down", host,
                       lambda h: cl.lab.link(h, up=False) or {}, in_flight_after_finish=True)


def restart_client(cl: CampaignCluster) -> dict:
    spec, ids = _spec(cl, "cluster-restart")
    t0 = time.monotonic()
    first = cl.start_client(spec, 1)
    cl.wait_rows(FAULT_AFTER_ROWS, first)
    first.send_signal(signal.SIGKILL)
    rc1 = first.wait(timeout=30)
    t_fault = time.monotonic() - t0
    time.sleep(1.0)  # the scheduler drops the dead client's tasks (a started one runs on)
    stored_at_restart = cl.stored_rows()
    t_restart = time.time()
    t1 = time.monotonic()
    rc2 = _finish(cl, cl.start_client(spec, 2), 2)
    second_s = time.monotonic() - t1
    ex = cl.executions()
    started_before = {e.run_id for e in ex if e.what == "start" and e.t < t_restart
                      and e.host != "client"}
    rerun_stored = sorted({e.run_id for e in ex if e.what == "done" and e.t > t_restart
                           and e.host != "client"} & stored_at_restart)
    res = cl.counts(ids)
    res.update(name="restart client", rc=rc2, rc_first=rc1, wall_s=time.monotonic() - t0,
               fault_at_s=t_fault, rows_at_fault=len(stored_at_restart), second_s=second_s,
               in_flight=sorted(started_before - stored_at_restart),
               rerun_stored=rerun_stored, client2_log=cl.client_log(2))
    return res


SCENARIOS = {"clean": clean, "kill": kill_worker, "link": link_down, "restart": restart_client}

#: the counts a report shows
SHOWN = ("runs", "rows", "failed", "parquet_rows", "stored_lines", "stored_once", "done_lines",
         "executed_once", "run_twice", "started_twice", "lost", "in_flight", "rows_at_fault", "done_by_host",
         "rerun_stored", "fault_at_s", "second_s", "wall_s")


def summary(res: dict) -> str:
    parts = []
    for k in SHOWN:
        if k not in res:
            continue
        v = res[k]
        if isinstance(v, list):
            v = f"{len(v)}" + (f" {v}" if v and len(v) <= 4 else "")
        elif isinstance(v, float):
            v = f"{v:.1f}"
        parts.append(f"{k}={v}")
    return f"{res['name']}: rc={res['rc']} " + " ".join(parts)
