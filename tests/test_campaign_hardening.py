"""Hardening of the campaign CLI and runner (python/blindgrasp_campaign): every
option takes effect or is refused (a walk over the parser itself), --workers and
--scheduler checked, damaged rows set aside and redone, failed runs retried on
request, spec files and output directories refused with errors naming them, never a
traceback or a hang (subprocesses and FIFOs run under a timeout that turns a hang
into a failure)."""

import json
import os
import pathlib
import socket
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

import blindgrasp_campaign.engine as engine  # noqa: E402
from blindgrasp_campaign import read_results, run_campaign, validate  # noqa: E402
from blindgrasp_campaign.__main__ import main as campaign_main  # noqa: E402

HANG_S = 90  # a subprocess still running after this long hangs: a failure


@pytest.fixture
def no_cluster(monkeypatch):
    """Fails the test if a campaign gets as far as starting a cluster."""
    started = []

    def refuse(*args, **kwargs):
        started.append((args, kwargs))
        raise AssertionError(f"a cluster was started with {args} {kwargs}")

    monkeypatch.setattr(engine, "make_client", refuse)
    return started


def cli(argv, timeout=HANG_S):
    """The campaign CLI in a subprocess: (exit status, stdout, stderr)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    p = subprocess.run([sys.executable, "-m", "blindgrasp_campaign", *argv], capture_output=True,
                       text=True, timeout=timeout, env=env, cwd=ROOT)
    return p.returncode, p.stdout, p.stderr


def refused(argv, capsys, *words, status=2):
    """Run the CLI in process; it must refuse with ``status`` and an error naming
    ``words``, without a traceback (an exception escaping fails the test)."""
    try:
        rc = campaign_main(argv)
    except SystemExit as e:  # argparse's refusals
        rc = e.code
    err = capsys.readouterr().err
    assert rc == status, (rc, err)
    assert "Traceback" not in err
    for w in words:
        assert w in err, (w, err)
    return err


TINY = 'name = "{name}"\nseed = 2\n[base]\nt_end = 0.03\n[grid]\nepsilon = [0.3, 1.5]\n'


def tiny_spec(tmp_path, name="tiny"):
    p = tmp_path / f"{name}.toml"
    p.write_text(TINY.format(name=name))
    return p


def fake_runner(tmp_path, status=7):
    p = tmp_path / "fake-runner"
    p.write_text(f"#!/bin/sh\necho fake runner was called >&2\nexit {status}\n")
    p.chmod(0o755)
    return p


# -- --traces with --spec ------------------------------------------------------------------

def test_traces_with_a_spec_writes_the_traces(fmus, tmp_path, capsys):
    spec = tiny_spec(tmp_path)
    out = tmp_path / "out"
    assert campaign_main(["--spec", str(spec), "--traces", "--workers", "1", "--no-progress",
                          "--out", str(out)]) == 0
    ids = sorted(read_results(out)["run_id"])
    assert len(ids) == 2
    traces = sorted(p.stem for p in (out / "traces").glob("*.parquet"))
    assert traces == ids
    import pyarrow.parquet as pq

    t = pq.read_table(out / "traces" / f"{ids[0]}.parquet")
    assert t.num_rows == 11 and "beta_0" in t.column_names
    # the same directory without --traces is another campaign: refused, naming the key
    refused(["--spec", str(spec), "--workers", "1", "--no-progress", "--out", str(out)], capsys,
            "another spec", "differs in traces")


# -- --workers -----------------------------------------------------------------------------

@pytest.mark.parametrize("value, words", [
    ("-1", ["--workers", "between 1 and"]),
    ("0", ["--workers", "between 1 and", "auto"]),
    ("1000", ["--workers", "between 1 and", "per core"]),
    ("two", ["--workers", "not a positive integer"]),
    ("1.5", ["--workers", "not a positive integer"]),
])
def test_workers_outside_1_to_the_limit_are_refused(value, words, tmp_path, capsys, no_cluster):
    refused(["--spec", str(tiny_spec(tmp_path)), "--workers", value, "--no-progress",
             "--out", str(tmp_path / "o")], capsys, *words)
    assert not no_cluster and not (tmp_path / "o").exists()


def test_the_library_refuses_bad_workers_before_starting_a_cluster():
    # in a subprocess: the old code hung (LocalCluster(n_workers=-1))
    code = ("import sys; sys.path.insert(0, 'python'); from blindgrasp_campaign import engine\n"
            "for w in (-1, 0, 10**6, 2.0, True):\n"
            "    try:\n"
            "        engine.check_workers(w); engine.make_client(w)\n"
            "    except ValueError as e:\n"
            "        print('refused', w, e)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=HANG_S, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("refused") == 5, p.stdout


def test_workers_auto_is_one_per_core(monkeypatch, tmp_path):
    from blindgrasp_campaign.__main__ import build_parser

    a = build_parser().parse_args(["smoke", "--workers", "auto"])
    assert a.workers is None  # the LocalCluster's default: os.cpu_count()
    assert engine.check_workers(engine.max_workers()) == engine.max_workers()
    with pytest.raises(ValueError, match="between 1 and"):
        engine.check_workers(engine.max_workers() + 1)


# -- --scheduler ---------------------------------------------------------------------------

def _closed_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def _assert_one_line_error(rc, err, address):
    assert rc == 3, (rc, err)
    assert "Traceback" not in err, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: Dask scheduler ") and address in lines[0], err


def test_an_unreachable_scheduler_is_a_one_line_error(tmp_path):
    addr = f"tcp://127.0.0.1:{_closed_port()}"
    # the default connect timeout (10 s), not distributed's 120 s and a traceback
    rc, _, err = cli(["--spec", str(tiny_spec(tmp_path)), "--scheduler", addr, "--no-progress",
                      "--out", str(tmp_path / "o")], timeout=60)
    _assert_one_line_error(rc, err, addr)
    assert "10 s" in err or "cannot connect" in err, err


def test_a_scheduler_that_accepts_and_never_answers_is_a_one_line_error(tmp_path):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(8)  # accepts (the kernel's backlog), never answers the handshake
    try:
        addr = f"tcp://127.0.0.1:{s.getsockname()[1]}"
        rc, _, err = cli(["--spec", str(tiny_spec(tmp_path)), "--scheduler", addr,
                          "--connect-timeout", "2", "--no-progress", "--out", str(tmp_path / "o")])
    finally:
        s.close()
    _assert_one_line_error(rc, err, addr)
    assert "within 2 s" in err, err


def test_a_malformed_scheduler_address_is_a_one_line_error(tmp_path):
    rc, _, err = cli(["--spec", str(tiny_spec(tmp_path)), "--scheduler", "nosuchproto://x:1",
                      "--connect-timeout", "2", "--no-progress", "--out", str(tmp_path / "o")])
    _assert_one_line_error(rc, err, "nosuchproto://x:1")


# -- stored rows ---------------------------------------------------------------------------

ROWS3 = {"name": "t-rows", "seed": 4, "base": {"t_end": 0.03},
         "grid": {"epsilon": [0.3, 0.6, 1.5, 3.0]}}


def test_damaged_or_foreign_rows_are_set_aside_and_redone(fmus, tmp_path):
    c = validate(ROWS3)
    out = tmp_path / "r"
    s = run_campaign(c, out, fmus, workers=1, progress=False)
    assert s["ran"] == 4 and s["failed_total"] == 0
    ids = [r.run_id for r in c.expand()]
    rows = out / "rows"
    good = json.loads((rows / f"{ids[3]}.json").read_text())
    (rows / f"{ids[0]}.json").write_text("")  # empty
    text = (rows / f"{ids[1]}.json").read_text()
    (rows / f"{ids[1]}.json").write_text(text[: len(text) // 2])  # truncated
    (rows / f"{ids[2]}.json").write_text('{"hello": 1}')  # JSON, not a row
    (rows / f"{ids[3]}.json").write_text(json.dumps(dict(good, run_id=ids[0])))  # another run's
    warnings = []
    s2 = run_campaign(c, out, fmus, workers=1, progress=False, warn=warnings.append)
    assert s2["ran"] == 4 and s2["skipped_stored"] == 0 and s2["failed_total"] == 0, s2
    df = read_results(out)
    assert sorted(df["run_id"]) == sorted(ids) and df["ok"].all()
    for rid, why in zip(ids, ["empty", "not valid JSON", "run_id", "run_id"]):
        w = [m for m in warnings if f"{rid}.json" in m]
        assert len(w) == 1 and why in w[0] and "set aside" in w[0], (rid, warnings)
        assert (rows / f"{rid}.json.bad").is_file()
    # a complete row counts: a third call runs nothing
    s3 = run_campaign(c, out, fmus, workers=1, progress=False, warn=warnings.append)
    assert s3["ran"] == 0 and len(warnings) == 4


def test_a_row_missing_a_metric_is_not_complete():
    from blindgrasp_campaign.run import base_row, row_problem

    run = validate(ROWS3).expand()[0]
    row = dict(base_row(run), ok=True, error="", wall_s=0.1, worker_pid=1, engine="python")
    assert "missing" in row_problem(row, run)
    row["ok"] = False  # a failed row has no metrics
    assert row_problem(row, run) is None
    assert "ok is" in row_problem(dict(row, ok="yes"), run)
    assert "params" in row_problem(dict(row, params='{"epsilon": 9.0}'), run)
    assert "seed" in row_problem(dict(row, seed=row["seed"] + 1), run)


def test_failed_runs_are_kept_on_a_restart_and_rerun_with_retry_failed(fmus, tmp_path):
    c = validate({"name": "t-retry", "base": {"t_end": 0.03}, "grid": {"epsilon": [0.3, 1.5]}})
    out = tmp_path / "f"
    s = run_campaign(c, out, fmus, workers=1, engine="rust", runner=str(fake_runner(tmp_path)),
                     progress=False)
    assert s["failed_total"] == 2
    assert read_results(out)["error"].str.contains("fake runner was called").all()
    # the cause fixed (here: the python engine); a plain restart keeps the failures
    s = run_campaign(c, out, fmus, workers=1, progress=False)
    assert s["ran"] == 0 and s["failed_total"] == 2
    s = run_campaign(c, out, fmus, workers=1, progress=False, retry_failed=True)
    assert s["ran"] == 2 and s["retried_failed"] == 2 and s["failed_total"] == 0, s
    assert read_results(out)["ok"].all()
    kept = sorted(p.name for p in (out / "rows" / "failed").iterdir())
    assert len(kept) == 2 and all(n.endswith(".0.json") for n in kept)


# -- spec files ----------------------------------------------------------------------------

SPEC_CASES = {
    "nan-substeps.toml": ('name = "x"\n[grid]\nsubsteps = [nan]\n', ["grid.substeps[0]", "finite"]),
    "inf-substeps.json": ('{"name": "x", "grid": {"substeps": [Infinity]}}', ["grid.substeps[0]"]),
    "collide.toml": ('name = "x"\nsamples = 5\n[random]\nlaw = { choice = ["gfo", "centroid"] }\n',
                     ["`random`", "drew the same values"]),
    "malformed.toml": ('name = "x"\n[grid\nepsilon = [0.3]\n', ["<file>", "invalid TOML"]),
    "malformed.json": ('{"name": "x", ', ["<file>", "invalid JSON"]),
    "binary.toml": (b"\x00\xff\xfe\x89PNG\r\n", ["<file>", "not UTF-8"]),
    "dotdot.toml": ('name = ".."\n', ["`name`", "safe single path component"]),
    "dot.toml": ('name = "."\n', ["`name`"]),
    "slash.toml": ('name = "a/b"\n', ["`name`"]),
    "hidden.toml": ('name = ".hidden"\n', ["`name`"]),
    "option.toml": ('name = "-rf"\n', ["`name`"]),
    "long.toml": ('name = "' + "a" * 101 + '"\n', ["`name`"]),
    "list.json": ("[1, 2]", ["<spec>"]),
}


@pytest.mark.parametrize("fname", sorted(SPEC_CASES))
def test_bad_spec_files_are_refused_naming_the_file_and_the_field(fname, tmp_path, capsys,
                                                                   no_cluster):
    text, words = SPEC_CASES[fname]
    p = tmp_path / fname
    (p.write_bytes if isinstance(text, bytes) else p.write_text)(text)
    refused(["--spec", str(p), "--no-progress", "--out", str(tmp_path / "o")], capsys,
            str(p), *words)
    assert not (tmp_path / "o").exists()


def test_spec_paths_that_are_not_regular_files_are_refused_before_reading(tmp_path, capsys,
                                                                          no_cluster):
    refused(["--spec", str(tmp_path / "missing.toml")], capsys, "missing.toml", "cannot read")
    refused(["--spec", str(tmp_path)], capsys, str(tmp_path), "a directory")
    refused(["--spec", "/dev/zero"], capsys, "/dev/zero", "a device")
    big = tmp_path / "big.toml"
    big.write_text('name = "x"\n' + "#" * (1 << 21) + "\n")
    refused(["--spec", str(big)], capsys, str(big), "larger than the limit")


def test_a_fifo_spec_is_refused_without_hanging(tmp_path):
    fifo = tmp_path / "spec.toml"
    os.mkfifo(fifo)
    rc, _, err = cli(["--spec", str(fifo), "--print-spec"])  # the old code blocked in open()
    assert rc == 2 and str(fifo) in err and "a FIFO" in err and "Traceback" not in err, err


# -- --out ---------------------------------------------------------------------------------

def test_out_at_a_file_or_device_or_unwritable_is_refused(tmp_path, capsys, no_cluster, fmus):
    spec = str(tiny_spec(tmp_path))
    f = tmp_path / "a-file"
    f.write_text("x")
    for out, why in [(f, "not a directory"), (f / "sub", "cannot create"),
                     ("/dev/null", "not a directory"), ("/proc/campaign-out", "cannot create")]:
        refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys, str(out), why)
    # an existing directory where no file can be created: /proc (root included)
    refused(["--spec", spec, "--no-progress", "--out", "/proc"], capsys, "/proc", "not writable")
    if os.geteuid() != 0:  # the mode bits stop everyone but root
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o555)
        try:
            refused(["--spec", spec, "--no-progress", "--out", str(ro)], capsys, str(ro),
                    "not writable")
        finally:
            ro.chmod(0o755)
    assert f.read_text() == "x"


def test_out_holding_a_damaged_or_other_campaign_is_refused(tmp_path, capsys, no_cluster, fmus):
    spec = str(tiny_spec(tmp_path))
    out = tmp_path / "o"
    out.mkdir()
    (out / "campaign.json").write_text('{"name": "tiny", "spec_h')
    refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys,
            str(out / "campaign.json"), "unreadable")
    (out / "campaign.json").write_text('{"name": "other", "spec_hash": "0"}')
    refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys, str(out), "another spec")
    (out / "campaign.json").unlink()
    (out / "rows").write_text("")  # where the rows go
    refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys, str(out / "rows"),
            "not a directory")
    (out / "rows").unlink()
    (out / "results.parquet").mkdir()
    refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys,
            str(out / "results.parquet"), "a directory")
    (out / "results.parquet").rmdir()
    for name in ("campaign.json", "executions.log"):  # reading or appending would block
        os.mkfifo(out / name)
        refused(["--spec", spec, "--no-progress", "--out", str(out)], capsys, str(out / name),
                "not a regular file")
        (out / name).unlink()


def test_a_spec_named_like_a_study_whose_analysis_fails_keeps_its_results(fmus, tmp_path,
                                                                          capsys):
    spec = tmp_path / "ts.toml"
    spec.write_text(TINY.format(name="ts-sweep"))  # the T_s study's analysis: no T_s grid
    out = tmp_path / "o"
    assert campaign_main(["--spec", str(spec), "--workers", "1", "--no-progress", "--out",
                          str(out)]) == 0
    err = capsys.readouterr().err
    assert "warning: the 'ts-sweep' analysis failed" in err and "Traceback" not in err, err
    assert len(read_results(out)) == 2 and (out / "table.md").is_file()


# -- every option of the CLI: takes effect or is refused -----------------------------------

def _opt_study(tmp_path, capsys, fmus):
    assert campaign_main(["readings", "--print-spec"]) == 0
    assert json.loads(capsys.readouterr().out)["name"] == "readings"
    refused(["nosuchstudy"], capsys, "unknown study 'nosuchstudy'")
    refused(["smoke", "--spec", str(tiny_spec(tmp_path))], capsys, "not both")
    refused([], capsys, "give a STUDY")


def _opt_spec(tmp_path, capsys, fmus):
    assert campaign_main(["--spec", str(tiny_spec(tmp_path, "from-file")), "--print-spec"]) == 0
    assert json.loads(capsys.readouterr().out)["name"] == "from-file"


def _opt_small(tmp_path, capsys, fmus):
    assert campaign_main(["readings", "--small", "--print-spec"]) == 0
    assert json.loads(capsys.readouterr().out)["name"] == "readings-small"
    refused(["--spec", str(tiny_spec(tmp_path)), "--small"], capsys, "--small", "--spec")


def _opt_workers(tmp_path, capsys, fmus):
    # effect: the summary of a one-worker campaign (the traces test runs it too)
    out = tmp_path / "w"
    assert campaign_main(["--spec", str(tiny_spec(tmp_path)), "--workers", "1", "--no-progress",
                          "--out", str(out)]) == 0
    assert json.loads((out / "last_summary.json").read_text())["workers"] == 1
    refused(["smoke", "--workers", "0"], capsys, "--workers")
    refused(["smoke", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], capsys,
            "--workers", "--scheduler")


def _opt_scheduler(tmp_path, capsys, fmus):
    # effect: the address is contacted (and refused, here, as unreachable)
    addr = f"tcp://127.0.0.1:{_closed_port()}"
    err = refused(["--spec", str(tiny_spec(tmp_path)), "--scheduler", addr, "--connect-timeout",
                   "1", "--no-progress", "--out", str(tmp_path / "s")], capsys, addr, status=3)
    assert "Traceback" not in err
    refused(["smoke", "--scheduler", " "], capsys, "--scheduler: empty")


def _opt_connect_timeout(tmp_path, capsys, fmus):
    test_a_scheduler_that_accepts_and_never_answers_is_a_one_line_error(tmp_path)  # effect
    for bad in ["0", "-1", "nan", "inf", "abc"]:
        refused(["smoke", "--scheduler", "tcp://127.0.0.1:1", "--connect-timeout", bad], capsys,
                "--connect-timeout")
    refused(["smoke", "--connect-timeout", "5"], capsys, "--connect-timeout", "--scheduler")


def _opt_out(tmp_path, capsys, fmus):
    out = tmp_path / "given-out"
    assert campaign_main(["--spec", str(tiny_spec(tmp_path)), "--workers", "1", "--no-progress",
                          "--out", str(out)]) == 0
    assert (out / "results.parquet").is_file() and (out / "table.md").is_file()
    refused(["--spec", str(tiny_spec(tmp_path)), "--out", "/dev/null"], capsys, "/dev/null")


def _opt_engine(tmp_path, capsys, fmus):
    out = tmp_path / "e"
    runner = fake_runner(tmp_path)
    assert campaign_main(["--spec", str(tiny_spec(tmp_path)), "--engine", "rust", "--runner",
                          str(runner), "--workers", "1", "--no-progress", "--out", str(out)]) == 0
    df = read_results(out)
    assert (df["engine"] == "rust").all() and df["error"].str.contains("fake runner").all()
    refused(["smoke", "--engine", "java"], capsys, "--engine", "invalid choice")


def _opt_runner(tmp_path, capsys, fmus):
    _opt_engine(tmp_path, capsys, fmus)  # effect: the given runner ran
    refused(["--spec", str(tiny_spec(tmp_path)), "--runner", "/bin/true"], capsys,
            "--runner", "--engine rust")
    refused(["--spec", str(tiny_spec(tmp_path)), "--engine", "rust", "--runner",
             str(tmp_path / "none"), "--out", str(tmp_path / "r")], capsys, "not an executable")


def _opt_fmu_dir(tmp_path, capsys, fmus):
    empty = tmp_path / "no-fmus"
    empty.mkdir()
    refused(["--spec", str(tiny_spec(tmp_path)), "--fmu-dir", str(empty), "--out",
             str(tmp_path / "d")], capsys, str(empty / "BlindGraspController.fmu"), "not found")
    linked = tmp_path / "fmus"
    linked.mkdir()
    for f in fmus:
        (linked / pathlib.Path(f).name).symlink_to(f)
    assert campaign_main(["--spec", str(tiny_spec(tmp_path)), "--fmu-dir", str(linked),
                          "--workers", "1", "--no-progress", "--out", str(tmp_path / "d")]) == 0


def _opt_no_progress(tmp_path, capsys, fmus):
    spec = str(tiny_spec(tmp_path))
    capsys.readouterr()
    assert campaign_main(["--spec", spec, "--workers", "1", "--out", str(tmp_path / "p1")]) == 0
    assert "tiny:" in capsys.readouterr().err  # tqdm's bar on stderr, named by the campaign
    assert campaign_main(["--spec", spec, "--workers", "1", "--out", str(tmp_path / "p2"),
                          "--no-progress"]) == 0
    assert "tiny:" not in capsys.readouterr().err


def _opt_traces(tmp_path, capsys, fmus):
    test_traces_with_a_spec_writes_the_traces(fmus, tmp_path, capsys)
    capsys.readouterr()
    assert campaign_main(["smoke", "--traces", "--print-spec"]) == 0
    assert json.loads(capsys.readouterr().out)["traces"] is True


def _opt_retry_failed(tmp_path, capsys, fmus):
    spec = str(tiny_spec(tmp_path))
    out = str(tmp_path / "rf")
    runner = str(fake_runner(tmp_path))
    assert campaign_main(["--spec", spec, "--engine", "rust", "--runner", runner, "--workers",
                          "1", "--no-progress", "--out", out]) == 0
    assert "--retry-failed reruns them" in capsys.readouterr().out
    assert campaign_main(["--spec", spec, "--workers", "1", "--no-progress", "--out", out,
                          "--retry-failed"]) == 0
    assert "2 failed run(s) retried" in capsys.readouterr().out
    assert read_results(out)["ok"].all()


def _opt_list_parameters(tmp_path, capsys, fmus):
    assert campaign_main(["--list-parameters"]) == 0
    assert "| `epsilon` | controller |" in capsys.readouterr().out
    refused(["--list-parameters", "smoke"], capsys, "--list-parameters", "STUDY")
    refused(["--list-parameters", "--workers", "1"], capsys, "--workers")


def _opt_print_spec(tmp_path, capsys, fmus):
    _opt_spec(tmp_path, capsys, fmus)
    refused(["smoke", "--print-spec", "--workers", "1"], capsys, "--print-spec", "--workers")
    refused(["smoke", "--print-spec", "--out", "x"], capsys, "--out")


def _opt_help(tmp_path, capsys, fmus):
    with pytest.raises(SystemExit) as e:
        campaign_main(["--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    for action in _actions():
        for o in action.option_strings:
            assert o in out, o


OPTION_CASES = {
    "study": _opt_study, "--spec": _opt_spec, "--small": _opt_small, "--workers": _opt_workers,
    "--scheduler": _opt_scheduler, "--connect-timeout": _opt_connect_timeout, "--out": _opt_out,
    "--engine": _opt_engine, "--runner": _opt_runner, "--fmu-dir": _opt_fmu_dir,
    "--no-progress": _opt_no_progress, "--traces": _opt_traces,
    "--retry-failed": _opt_retry_failed, "--list-parameters": _opt_list_parameters,
    "--print-spec": _opt_print_spec, "--help": _opt_help,
}


def _actions():
    from blindgrasp_campaign.__main__ import build_parser

    return build_parser()._actions


def _option_names():
    names = set()
    for action in _actions():
        long = [o for o in action.option_strings if o.startswith("--")]
        names.add(long[0] if long else action.dest)
    return names


def test_every_option_of_the_cli_has_a_case():
    """A new option without a case below fails here (the walk reads the parser)."""
    assert _option_names() == set(OPTION_CASES)


@pytest.mark.parametrize("option", sorted(OPTION_CASES))
def test_every_option_takes_effect_or_is_refused(option, tmp_path, capsys, fmus):
    OPTION_CASES[option](tmp_path, capsys, fmus)


def test_the_shell_wrapper_passes_every_option_through(tmp_path):
    p = subprocess.run(["bash", str(ROOT / "scripts" / "campaign.sh"), "--spec",
                        str(tiny_spec(tmp_path)), "--small"], capture_output=True, text=True,
                       timeout=HANG_S)
    assert p.returncode == 2 and "--small" in p.stderr, p.stderr


# -- a real scheduler ----------------------------------------------------------------------

def test_a_real_scheduler_runs_the_campaign_and_one_without_workers_is_refused(
        fmus, tmp_path, capsys):
    from distributed import LocalCluster

    spec = str(tiny_spec(tmp_path))
    with LocalCluster(n_workers=0, processes=False, protocol="tcp",
                      dashboard_address=None) as empty:
        rc, _, err = cli(["--spec", spec, "--scheduler", empty.scheduler_address,
                          "--connect-timeout", "2", "--no-progress", "--out", str(tmp_path / "e")])
        _assert_one_line_error(rc, err, empty.scheduler_address)
        assert "no worker within 2 s" in err, err
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        out = tmp_path / "s"
        assert campaign_main(["--spec", spec, "--scheduler", cluster.scheduler_address,
                              "--no-progress", "--out", str(out)]) == 0
    assert read_results(out)["ok"].all() and len(read_results(out)) == 2


# -- SIGTERM -------------------------------------------------------------------------------

def test_sigterm_mid_campaign_says_so_and_closes_the_cluster(fmus, tmp_path):
    import signal

    spec = tmp_path / "long.toml"
    spec.write_text('name = "long"\n[base]\nt_end = 120.0\n[grid]\nepsilon = [0.3, 0.6, 0.9, 1.2]\n')
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    p = subprocess.Popen([sys.executable, "-m", "blindgrasp_campaign", "--spec", str(spec),
                          "--workers", "1", "--no-progress", "--out", str(tmp_path / "o")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                         cwd=ROOT)
    try:
        log = pathlib.Path(os.environ["BLINDGRASP_EXECUTION_LOG"])
        for _ in range(600):  # until the first run has started (a worker is up)
            if log.exists() and log.read_text():
                break
            if p.poll() is not None:
                break
            subprocess.run(["sleep", "0.1"])
        assert p.poll() is None, "the campaign ended before the test could stop it"
        kids = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True,
                              text=True).stdout.split()
        assert kids, "no worker process"
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=HANG_S)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 143, (p.returncode, err)
    assert "SIGTERM: campaign long stopped" in err and "Traceback" not in err, err

    def alive(pid):
        try:
            return pathlib.Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
        except OSError:
            return False

    for _ in range(300):  # the cluster's processes end (bounded wait, then a failure)
        if not any(alive(k) for k in kids):
            break
        subprocess.run(["sleep", "0.1"])
    assert not any(alive(k) for k in kids), f"worker processes {kids} outlived the campaign"
