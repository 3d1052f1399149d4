"""Campaigns whose workers share nothing with the client but the scheduler (issue #30):
the FMUs travel by content into each worker's own cache, the client is the one writer of
the output directory, and the bad cases are refused before a row is written: FMUs that
changed since the stored rows, a worker with another version of the package or none, a
full disk on the client. (The cluster of separate hosts, with its faults, is
tests/test_cluster_netns.py.)"""

import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign import read_results, run_campaign, validate  # noqa: E402
from blindgrasp_campaign.engine import CampaignError, OutDirError, WorkerRefused  # noqa: E402
from blindgrasp_campaign.run import execute, read_row  # noqa: E402
from blindgrasp_campaign.transport import WorkerMismatch, identity, read_fmu  # noqa: E402

SMALL = {"name": "t-nothing", "seed": 4, "base": {"t_end": 0.03},
         "grid": {"epsilon": [0.3, 0.9, 1.5]}}
DASK = ROOT / ".venv" / "bin" / "dask"


def _copies(fmus, d: pathlib.Path):
    """The FMUs copied to ``d``: paths only the client has."""
    d.mkdir(parents=True, exist_ok=True)
    return tuple(shutil.copy(f, d / pathlib.Path(f).name) for f in fmus)


def _executions():
    log = pathlib.Path(os.environ["BLINDGRASP_EXECUTION_LOG"])
    return log.read_text().split("\n")[:-1] if log.exists() else []


def test_the_workers_run_from_their_own_cache_and_write_nothing_of_the_clients(fmus, tmp_path):
    mine = _copies(fmus, tmp_path / "client-fmus")
    c = validate(dict(SMALL, traces=True))
    out = tmp_path / "out"
    s = run_campaign(c, out, mine, workers=2, progress=False)
    assert s["ran"] == 3 and s["failed_total"] == 0, s
    cache = pathlib.Path(os.environ["BLINDGRASP_WORKER_CACHE"])
    # each FMU once in the worker cache, by its hash, byte for byte the client's
    for f in mine:
        blob = read_fmu(f)
        got = cache / "fmu" / blob.sha256 / blob.name
        assert got.read_bytes() == pathlib.Path(f).read_bytes()
    assert sorted(p.name for p in (cache / "fmu").iterdir()) == sorted(read_fmu(f).sha256 for f in mine)
    # the client wrote every row and trace; the rows' traces came back with them
    rows = sorted(p.stem for p in (out / "rows").glob("*.json"))
    assert rows == sorted(r.run_id for r in c.expand())
    assert sorted(p.stem for p in (out / "traces").glob("*.parquet")) == rows
    stored = [ln.split() for ln in (out / "executions.log").read_text().splitlines()]
    assert sorted(x[1] for x in stored if x[0] == "stored") == rows
    assert all(int(x[2]) == os.getpid() for x in stored), "a row stored by another process"
    # the workers ran each run once (their own log) and were other processes
    done = [ln.split() for ln in _executions() if ln.startswith("done ")]
    assert sorted(x[1] for x in done) == rows
    assert all(int(x[2]) != os.getpid() for x in done)
    # the cost summary adds up
    assert s["run_wall_median_s"] >= s["run_sim_median_s"] > 0, s
    assert 0 < s["worker_busy_fraction"] <= 1.0, s


def test_fmus_that_changed_since_the_stored_rows_are_refused(fmus, tmp_path):
    mine = _copies(fmus, tmp_path / "fmus")
    c = validate(SMALL)
    out = tmp_path / "out"
    run_campaign(c, out, mine, workers=1, progress=False)
    before = {p.name: p.stat().st_mtime_ns for p in (out / "rows").glob("*.json")}
    n_exec = len(_executions())
    with open(mine[1], "ab") as f:  # another build of the plant: other bytes
        f.write(b"\0")
    with pytest.raises(OutDirError) as e:
        run_campaign(c, out, mine, workers=1, progress=False)
    msg = str(e.value)
    assert "HandObjectPlant.fmu" in msg and "belong to the old" in msg, msg
    assert "BlindGraspController" not in msg, msg  # only what changed is named
    assert {p.name: p.stat().st_mtime_ns for p in (out / "rows").glob("*.json")} == before
    assert len(_executions()) == n_exec, "a run was started"
    # the old FMU again: the campaign is whole and nothing runs
    shutil.copy(fmus[1], mine[1])
    s = run_campaign(c, out, mine, workers=1, progress=False)
    assert s["ran"] == 0 and s["skipped_stored"] == 3, s


def test_a_worker_that_presents_another_identity_is_refused_by_the_run_itself(fmus, tmp_path):
    """A worker that joins after the client's check: the run refuses, no row."""
    c = validate(SMALL)
    r = c.expand()[0]
    blobs = [read_fmu(f) for f in fmus]
    other = dict(identity(), digest="0" * 16)
    with pytest.raises(WorkerMismatch, match="0000000000000000"):
        execute(r, {"scenario": "paper-sim", "mu": 0.9}, blobs, expect=other)
    assert not _executions(), "the refused run was started"


def _scheduler_and_worker(tmp_path, pythonpath: str):
    from distributed import LocalCluster

    cluster = LocalCluster(n_workers=0, processes=False, protocol="tcp", dashboard_address=None)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    w = subprocess.Popen([str(DASK), "worker", cluster.scheduler_address, "--nworkers", "1",
                          "--nthreads", "1", "--no-dashboard"], cwd=tmp_path, env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return cluster, w


def _cli(argv):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    p = subprocess.run([sys.executable, "-m", "blindgrasp_campaign", *argv], capture_output=True,
                       text=True, timeout=300, env=env, cwd=ROOT)
    return p.returncode, p.stderr


@pytest.mark.parametrize("case", ["another version", "no package"])
def test_a_worker_with_another_version_or_none_is_refused_before_any_row(fmus, tmp_path, case):
    if case == "another version":
        py = tmp_path / "py"
        shutil.copytree(ROOT / "python", py, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        with open(py / "blindgrasp_campaign" / "spec.py", "a") as f:
            f.write("\n# another version of the package\n")
        pythonpath = str(py)
    else:
        pythonpath = ""
    spec = tmp_path / "s.toml"
    spec.write_text('name = "t-refuse"\n[base]\nt_end = 0.03\n[grid]\nepsilon = [0.3, 1.5]\n')
    cluster, w = _scheduler_and_worker(tmp_path, pythonpath)
    try:
        out = tmp_path / "out"
        rc, err = _cli(["--spec", str(spec), "--scheduler", cluster.scheduler_address,
                        "--connect-timeout", "60", "--no-progress", "--out", str(out),
                        "--fmu-dir", str(pathlib.Path(fmus[0]).parent)])
    finally:
        w.kill()
        w.wait()
        cluster.close()
    assert rc == 1 and "Traceback" not in err, (rc, err)
    assert "workers refused, nothing submitted" in err, err
    mine = identity()
    assert mine["digest"] in err and mine["version"] in err, err
    if case == "another version":
        from blindgrasp_campaign import transport

        transport._IDENTITY = None
        old_dir = transport.PYTHON_DIR
        try:
            transport.PYTHON_DIR = tmp_path / "py"
            theirs = transport.identity()
        finally:
            transport.PYTHON_DIR = old_dir
            transport._IDENTITY = None
        assert theirs["digest"] != mine["digest"] and theirs["digest"] in err, err
    else:
        assert "cannot load the package" in err and "ModuleNotFoundError" in err, err
    assert not list((out / "rows").glob("*.json")) if (out / "rows").exists() else True


def _mount_tmpfs(where: pathlib.Path, size: str):
    where.mkdir(parents=True, exist_ok=True)
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                       capture_output=True, text=True)
    if p.returncode != 0:
        pytest.fail(f"cannot mount a small tmpfs to fill (the test command runs as root): {p.stderr}")


def test_a_full_disk_on_the_client_names_the_file_and_leaves_nothing_half_written(fmus, tmp_path):
    d = tmp_path / "small"
    _mount_tmpfs(d, "512k")
    try:
        c = validate({"name": "t-full", "seed": 2, "base": {"t_end": 0.03},
                      "grid": {"epsilon": [0.3, 0.6, 0.9, 1.2, 1.5, 1.8]}})
        out = d / "out"
        # room for the spec and about two rows (a row is ~9 kB), then the disk is full
        out.mkdir()
        (out / "campaign.json").write_text("")  # placeholder so the filler leaves it room
        (out / "campaign.json").unlink()
        st = os.statvfs(d)
        free = st.f_bavail * st.f_frsize
        with open(d / "filler", "wb") as f:
            f.write(b"\0" * max(0, free - 24 * 1024))
        with pytest.raises(CampaignError) as e:
            run_campaign(c, out, fmus, workers=1, progress=False)
        msg = str(e.value)
        assert "No space left on device" in msg and str(out / "rows") in msg, msg
        stored = sorted((out / "rows").glob("*.json"))
        by_id = {r.run_id: r for r in c.expand()}
        for p in stored:  # every stored row whole
            row, bad = read_row(p, by_id[p.stem])
            assert row is not None, (p, bad)
        left = [p.name for p in out.rglob("*") if p.name.endswith(".tmp")]
        assert not left, left
        assert len(stored) < 6
        # room again: the same call finishes, the stored rows are not run again
        (d / "filler").unlink()
        n_done = len([ln for ln in _executions() if ln.startswith("done ")])
        s = run_campaign(c, out, fmus, workers=1, progress=False)
        assert s["skipped_stored"] == len(stored) and s["ran"] == 6 - len(stored), s
        assert len(read_results(out)) == 6 and read_results(out)["ok"].all()
        n_after = len([ln for ln in _executions() if ln.startswith("done ")])
        assert n_after - n_done == 6 - len(stored), "a stored run was run again"
    finally:
        time.sleep(0.2)
        subprocess.run(["umount", "-l", str(d)], capture_output=True)


def test_the_summary_json_is_written_with_the_costs(fmus, tmp_path):
    out = tmp_path / "out"
    run_campaign(validate(SMALL), out, fmus, workers=1, progress=False)
    s = json.loads((out / "last_summary.json").read_text())
    for k in ("run_wall_median_s", "run_sim_median_s", "run_metrics_median_s",
              "worker_busy_s", "worker_busy_fraction", "runs_per_s"):
        assert k in s and s[k] == s[k], (k, s)
