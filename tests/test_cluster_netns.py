"""Campaigns on a cluster of separate hosts without a shared filesystem (issue #30).

A Dask scheduler, two workers and the campaign client, each on a host of its own:
network namespaces on a private switch (tests/cluster/netns.py), each worker in a mount
namespace of its own in which the client's directory (the campaign's --out and its copy
of the FMUs) and the FMUs' source directory are empty tmpfs mounts. So the workers can
reach the client's files only through the engine (FMUs by content, rows back as task
results). Four cases, each on a fresh cluster, each ending with every run stored
exactly once (rows/*.json, results.parquet, the client's ``stored`` lines) and counted
against the workers' execution logs (``done`` lines: a run done twice was executed
twice):

1. a clean campaign: every run executed once, the FMUs in the workers' caches, the
   workers' view of the client's directory still empty;
2. a worker host killed (every process of its namespace, SIGKILL) mid-campaign;
3. a worker host's link cut at the switch mid-campaign (noticed by the scheduler's
   worker-ttl);
4. the client SIGKILLed mid-campaign and started again: it reruns no stored run.

In 2-4 only runs that were in flight on the faulted host (or with the killed client)
may be executed twice. Needs root and iproute2 (``ip netns``): skipped without, a
failure under REQUIRE_FMUS=1 (the test command).
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from cluster import scenarios  # noqa: E402
from cluster.campaign_cluster import FMU_NAMES, CampaignCluster  # noqa: E402
from cluster.netns import unavailable  # noqa: E402
from conftest import locate_fmu_dir  # noqa: E402

#: runs a failing host may leave to be done again: a worker of one thread holds the one it
#: runs and one queued behind it (the scheduler's worker-saturation 1.1), and finished
#: ones whose results the client has not fetched yet (one, on a client keeping up)
MAX_IN_FLIGHT_PER_HOST = 3


@pytest.fixture
def cluster():
    why = unavailable()
    if why:
        msg = f"cannot make the cluster's network namespaces here: {why}"
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg + " (REQUIRE_FMUS=1: this test must run; run it as root with "
                        "iproute2 and util-linux installed)")
        pytest.skip(msg)
    fmu_dir = locate_fmu_dir()
    missing = [n for n in FMU_NAMES if not (fmu_dir / n).is_file()]
    if missing:
        msg = f"{missing} not in {fmu_dir}: build them with `cargo xtask fmu`"
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg)
        pytest.skip(msg)
    root = Path(tempfile.mkdtemp(prefix="bg-cluster-"))
    cl = CampaignCluster(root, fmu_dir)
    try:
        cl.start()
        yield cl
    finally:
        cl.close()
        left = cl.lab.leftovers()
        shutil.rmtree(root, ignore_errors=True)
        assert not left, f"namespaces left behind: {left}"
        assert not root.exists()


def check_stored_once(cl: CampaignCluster, res: dict, exact_stored_lines: bool = True,
                      faulted: bool = False):
    """Every run stored exactly once, none lost, none stored that is not the campaign's."""
    why = f"{scenarios.summary(res)}\n{cl.diagnostics()}"
    print(scenarios.summary(res))
    assert res["rc"] == 0, why
    assert res["lost"] == [], why
    assert res["rows"] == res["runs"] and res["rows_foreign"] == [], why
    assert res["parquet_rows"] == res["runs"] == res["parquet_once"], why
    assert res["failed"] == [], why  # every run ran (a worker without the FMUs fails its runs)
    assert res["stored_more"] == [], why
    if exact_stored_lines:
        assert res["stored_once"] == res["runs"], why
    # every stored row came from an execution on a worker; on a host killed or cut off,
    # the run it had completed and handed over to the scheduler just before (held there,
    # stored once, not run again) may lack its `done` line
    if faulted:
        assert set(res["never_done"]) <= set(res["in_flight"]) and len(res["never_done"]) <= 1, why
    else:
        assert res["never_done"] == [], why


def check_reruns_bounded(cl: CampaignCluster, res: dict, hosts: int = 1):
    """Only runs in flight on the faulted host(s) were executed twice, and few."""
    why = f"{scenarios.summary(res)}\n{cl.diagnostics()}"
    assert set(res["run_twice"]) <= set(res["in_flight"]), why
    assert len(res["run_twice"]) <= MAX_IN_FLIGHT_PER_HOST * hosts, why
    # nor was any other run even started again
    assert set(res["started_twice"]) <= set(res["in_flight"]), why


def test_clean_campaign_on_separate_hosts(cluster):
    cl = cluster
    res = scenarios.clean(cl)
    check_stored_once(cl, res)
    why = f"{scenarios.summary(res)}\n{cl.diagnostics()}"
    assert res["run_twice"] == res["started_twice"] == [], why
    assert res["executed_once"] == res["runs"], why
    # the workers could not see the client's files, before or after the campaign
    for w in cl.worker_names:
        for view in (res["views_before"][w], res["views_after"][w]):
            assert view == {"fstype": "tmpfs", "names": []}, (w, view)
    # both hosts worked, each from its own cache of the FMUs (by content)
    for w in cl.worker_names:
        assert res["done_by_host"].get(w, 0) > 0, why
        assert res["cached"][w] == {n: True for n in FMU_NAMES}, (w, res["cached"][w])
    # the client's log is the client's: stored lines only, none by a worker process
    assert res["client_log_whats"] == ["stored"], res["client_log_whats"]
    worker_pids = set().union(*res["worker_pids"].values())
    assert not res["client_log_pids"] & worker_pids


def test_worker_host_killed_mid_campaign(cluster):
    cl = cluster
    res = scenarios.kill_worker(cl, "w1")
    check_stored_once(cl, res, faulted=True)
    assert res["killed_pids"] >= 2  # the nanny and its worker
    assert res["rows_at_fault"] < res["runs"]
    check_reruns_bounded(cl, res)


def test_worker_link_down_mid_campaign(cluster):
    cl = cluster
    res = scenarios.link_down(cl, "w1")
    check_stored_once(cl, res, faulted=True)
    assert res["rows_at_fault"] < res["runs"]
    check_reruns_bounded(cl, res)


def test_client_restarted_mid_campaign(cluster):
    cl = cluster
    res = scenarios.restart_client(cl)
    # SIGKILL may fall between a row and its `stored` line: at most one line per run
    check_stored_once(cl, res, exact_stored_lines=False)
    why = f"{scenarios.summary(res)}\n{cl.diagnostics()}"
    assert res["rc_first"] == -9, why
    assert 0 < res["rows_at_fault"] < res["runs"], why
    # the second client ran only what was not stored
    assert res["rerun_stored"] == [], why
    assert f"({res['rows_at_fault']} already stored)" in res["client2_log"], res["client2_log"]
    check_reruns_bounded(cl, res, hosts=2)
