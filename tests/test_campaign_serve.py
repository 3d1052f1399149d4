"""``grasp-runner serve`` and its client (python/blindgrasp_campaign/serve.py), the
campaign's rust engine: the recording equals ``grasp-runner run``'s CSV bit for bit, bad
requests and failed runs are answers and the server goes on, a killed or stuck server
makes one run fail and the next gets a fresh one, and the rows of engine rust equal
engine python's on every study's small version the rust engine can run."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import threading

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "tests" / "hil"))

from rustbin import grasp_runner  # noqa: E402

from blindgrasp_campaign import studies, validate  # noqa: E402
from blindgrasp_campaign.run import METRIC_KEYS, rust_command, rust_env, simulate  # noqa: E402
from blindgrasp_campaign.serve import (  # noqa: E402
    MAX_HEADER_BYTES, RunnerServer, run_on_server, server_for)
from blindgrasp_cosim import Results  # noqa: E402


@pytest.fixture(scope="module")
def runner():
    r = grasp_runner()  # GRASP_RUNNER, else the current debug build (cargo build)
    p = subprocess.run([str(r), "serve", "--help"], capture_output=True, text=True)
    assert p.returncode == 0 and "--out" in p.stdout, \
        f"{r} has no `serve` (an old build? set GRASP_RUNNER or rebuild): {p.stderr[-300:]}"
    return str(r)


def _args(fmus, tmp_path, **params):
    return rust_command(params, fmus, "grasp-runner", tmp_path / "scenarios")[2:]


def _bits(a):
    return np.ascontiguousarray(a, dtype="<f8").view("<u8")


def test_the_recording_is_the_csv_paths_bit_for_bit(runner, fmus, tmp_path):
    env = rust_env(tmp_path / "scenarios")
    for params in ({"t_end": 0.3}, {"t_end": 0.3, "friction_enforced": True, "epsilon": 1.5}):
        args = _args(fmus, tmp_path, **params)
        csv = tmp_path / "run.csv"
        p = subprocess.run([runner, "run", *args, "--out", str(csv)], capture_output=True,
                           text=True, env=env)
        assert p.returncode == 0, p.stderr
        a = Results.from_csv(csv)
        s = RunnerServer(runner, env)
        try:
            # the first run imports the FMUs, the second reuses the import and the
            # loaded libraries (fresh instances): both give the CSV's values
            b, again = s.run(args), s.run(args)
        finally:
            s.close()
        assert s.proc.returncode == 0
        for r in (b, again):
            assert r.columns == a.columns and r.data.shape == a.data.shape == (101, len(a.columns))
            assert np.array_equal(_bits(a.data), _bits(r.data)), params
            assert r.wall_s > 0 and r.load_s > 0
    # every value of a CSV row is a float the recording has: the CSV's own text
    text = csv.read_text().splitlines()
    assert text[0].split(",") == b.columns
    last = [float(x) for x in text[-1].split(",")]
    assert np.array_equal(_bits(last), _bits(b.data[-1]))


def _request(proc, line: bytes):
    proc.stdin.write(line)
    proc.stdin.flush()
    head = json.loads(proc.stdout.readline())
    data = b""
    if head["ok"]:
        data = proc.stdout.read(8 * head["rows"] * len(head["columns"]))
    return head, data


def test_bad_requests_and_failed_runs_are_answers_and_the_server_goes_on(runner, fmus, tmp_path):
    env = rust_env(tmp_path / "scenarios")
    good = _args(fmus, tmp_path, t_end=0.03)
    # the campaign's settings without joint_limit_tolerance = -1: the controller refuses
    # most ticks from about t = 1 s on, and `run` fails after a complete run
    longer = _args(fmus, tmp_path, t_end=3.0)
    refused = longer[:longer.index("--set")]
    p = subprocess.run([runner, "run", *refused, "--out", "none"], capture_output=True,
                       text=True, env=env)
    assert p.returncode != 0 and "rejected or failed" in p.stderr, p.stderr
    proc = subprocess.Popen([runner, "serve"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env)
    try:
        cases = [
            (b"not json\n", "bad request"),
            (b'{"argz": []}\n', "bad request"),
            (b"[" * ((1 << 20) + 1) + b"\n", "at most 1048576"),
            (json.dumps({"args": [*good, "--out", "x.csv"]}).encode() + b"\n", "--out"),
            (json.dumps({"args": [*good, "--resume", "d"]}).encode() + b"\n", "--resume"),
            (json.dumps({"args": [*good, "--no-such"]}).encode() + b"\n", "--no-such"),
            (json.dumps({"args": [*good, "--set", "nope=1"]}).encode() + b"\n", "nope"),
            (json.dumps({"args": [*good[:1], "/no/such.fmu", *good[2:]]}).encode() + b"\n",
             "/no/such.fmu"),
        ]
        for line, why in cases:
            head, _ = _request(proc, line)
            assert head["ok"] is False and why in head["error"], (line[:80], head)
            assert "\n" not in head["error"]
        # a complete run that `run` fails afterwards: its recording, with run's verdict
        head, data = _request(proc, json.dumps({"args": refused}).encode() + b"\n")
        assert head["ok"] and "rejected or failed" in head["verdict"], head
        assert len(data) == 8 * head["rows"] * len(head["columns"]) and head["rows"] == 1001
        head, data = _request(proc, json.dumps({"args": good}).encode() + b"\n")
        assert "verdict" not in head, head
        assert head["ok"] and head["rows"] == 11 and len(data) == 8 * 11 * len(head["columns"])
        assert np.frombuffer(data, "<f8").reshape(11, -1)[-1, 0] == pytest.approx(0.03)
        # the same answers through the client: a RuntimeError with the runner's reason
        s = RunnerServer(runner, env)
        r = s.run(refused)
        assert len(r) == 1001 and "rejected or failed" in r.verdict
        r = s.run(good)
        assert len(r) == 11 and r.verdict is None and s.alive()
        s.close()
    finally:
        proc.stdin.close()
        assert proc.wait(timeout=30) == 0, proc.stderr.read()
    # nothing but the protocol on stdout: the end-of-input line went to stderr
    assert proc.stdout.read() == b""
    assert b"end of input after 10 request(s)" in proc.stderr.read()


def test_a_killed_server_fails_its_run_and_the_next_run_gets_a_new_one(runner, fmus, tmp_path):
    env = rust_env(tmp_path / "scenarios")
    args = _args(fmus, tmp_path, t_end=0.03)
    s1 = server_for(runner, env)
    assert len(run_on_server(runner, env, args)) == 11
    assert server_for(runner, env) is s1  # kept between runs
    s1.proc.send_signal(signal.SIGKILL)
    s1.proc.wait()
    with pytest.raises(RuntimeError, match=r"exited with status -9"):
        s1.run(args)
    # the pool starts a fresh server for the next run
    assert len(run_on_server(runner, env, args)) == 11
    s2 = server_for(runner, env)
    assert s2 is not s1 and s2.alive() and s2.proc.pid != s1.proc.pid
    # found dead before a run: the pool starts a fresh one, the run does not fail
    s2.proc.send_signal(signal.SIGKILL)
    s2.proc.wait()
    assert len(run_on_server(runner, env, args)) == 11
    s3 = server_for(runner, env)
    assert s3 not in (s1, s2)
    # killed during a run (a 30 s run: 10 000 ticks, well over 20 ms): that run fails
    # naming the status, the next one gets a fresh server
    killer = threading.Timer(0.02, s3.proc.send_signal, (signal.SIGKILL,))
    killer.start()
    with pytest.raises(RuntimeError, match=r"exited with status -9 during the run"):
        run_on_server(runner, env, _args(fmus, tmp_path, t_end=30.0))
    killer.join()
    assert len(run_on_server(runner, env, args)) == 11
    assert server_for(runner, env) not in (s1, s2, s3)


def test_a_crashed_or_stuck_server_is_a_runtime_error(tmp_path):
    crash = tmp_path / "crash"
    crash.write_text("#!/bin/sh\nread line\necho crashed on purpose >&2\nexit 3\n")
    stuck = tmp_path / "stuck"
    stuck.write_text("#!/bin/sh\nexec sleep 60\n")
    garbled = tmp_path / "garbled"
    garbled.write_text("#!/bin/sh\nread line\necho '{not json'\nexec sleep 60\n")
    for f in (crash, stuck, garbled):
        f.chmod(0o755)
    s = RunnerServer(crash)
    with pytest.raises(RuntimeError, match="status 3.*crashed on purpose"):
        s.run(["--t-end", "0.03"])
    s = RunnerServer(stuck)
    with pytest.raises(RuntimeError, match="no answer within 0.5 s; killed"):
        s.run(["--t-end", "0.03"], timeout=0.5)
    assert not s.alive()
    s = RunnerServer(garbled)
    with pytest.raises(RuntimeError, match="bad answer"):
        s.run(["--t-end", "0.03"], timeout=10)
    assert not s.alive() and MAX_HEADER_BYTES > 0


# -- engine rust against engine python on the studies -------------------------------------

#: each run shortened to this (the small versions' parameters, not their 15 s)
T_END_S = 0.3


def _same(u, v):
    if isinstance(u, float) and isinstance(v, float) and np.isnan(u) and np.isnan(v):
        return True
    return u == v


@pytest.mark.parametrize("name", sorted(studies.STUDIES))
def test_engine_rust_rows_equal_engine_pythons_on_the_small_study(name, runner, fmus, tmp_path,
                                                                  monkeypatch):
    spec = dict(studies.STUDIES[name](small=True))
    spec["base"] = dict(spec.get("base", {}), t_end=T_END_S)
    runs = validate(spec).expand()
    assert runs
    cache = tmp_path / "scenarios"
    monkeypatch.setenv("GRASP_RUNNER_FMU_CACHE", str(tmp_path / "fmu-cache"))
    compared = verdicts = tactile = 0
    for run in runs:
        _, a = simulate(run, fmus, cache, "python")
        _, b = simulate(run, fmus, cache, "rust", runner)
        # every metric equal, the tactile model's drops too, and the runs `grasp-runner
        # run` would refuse (the controller rejected most ticks) recorded like fmpy's
        bad = [(k, a[k], b[k]) for k in METRIC_KEYS if not _same(a[k], b[k])]
        assert not bad, (run.params, bad[:5])
        compared += 1
        hist = {int(c): n for c, n in json.loads(a["solver_status_hist"]).items()}
        verdicts += 2 * sum(n for c, n in hist.items() if not 0 <= c <= 2) > a["n_ticks"]
        tactile += a["tactile_dropped"] > 0
    assert compared > 0
    # one server for the whole study, its runs and its refusals
    s = server_for(runner, rust_env(cache))
    assert s.runs == compared and s.alive(), (s.runs, compared)
    print(f"{name}: {compared} runs equal on both engines ({verdicts} that run refuses, "
          f"{tactile} with tactile drops)")
