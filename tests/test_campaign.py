"""The campaign runner (python/blindgrasp_campaign) on Dask distributed, through the
real FMUs: spec refusals before any run, one row per run in results.parquet,
restart without re-running, failed runs recorded with their reason, and a worker
killed in the middle of a campaign (the campaign finishes, no completed run lost or
run twice)."""

import json
import os
import pathlib
import signal
import sys
import time

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign import SpecError, read_results, run_campaign, validate  # noqa: E402
from blindgrasp_campaign.__main__ import main as campaign_main  # noqa: E402
from blindgrasp_campaign.run import TactileModel  # noqa: E402


def _executions(out, with_time=False):
    lines = (pathlib.Path(out) / "executions.log").read_text().split()
    recs = [lines[i:i + 4] for i in range(0, len(lines), 4)]
    if with_time:
        return [(w, rid, int(pid), float(t)) for w, rid, pid, t in recs]
    return [(w, rid, int(pid)) for w, rid, pid, _ in recs]


# -- specs ---------------------------------------------------------------------------------

@pytest.mark.parametrize("raw, field", [
    ({"name": "x", "grid": {"epsilom": [0.3]}}, "grid.epsilom"),
    ({"name": "x", "base": {"Kq": 1.0}}, "base.Kq"),
    ({"name": "x", "grid": {"epsilon": []}}, "grid.epsilon"),
    ({"name": "x", "grid": [{"law": ["gfo"]}, {}]}, "grid[1]"),
    ({"name": "x", "random": {"epsilon": {"uniform": [2.0, 1.0]}}, "samples": 3},
     "random.epsilon.uniform"),
    ({"name": "x", "random": {"mu": {"loguniform": [0.0, 1.0]}}, "samples": 3},
     "random.mu.loguniform[0]"),
    ({"name": "x", "grid": {"sample_period": [0.003, -0.001]}}, "grid.sample_period[1]"),
    ({"name": "x", "grid": {"tactile_dropout": [0.5, 1.5]}}, "grid.tactile_dropout[1]"),
    ({"name": "x", "base": {"law": "pid"}}, "base.law"),
    ({"name": "x", "grid": {"epsilon": [0.3, 0.3]}}, "grid.epsilon"),
    ({"name": "x", "random": {"epsilon": {"uniform": [0.1, 1.0]}}}, "samples"),
    ({"name": "x", "replicates": 0}, "replicates"),
    ({"name": "", "base": {}}, "name"),
    ({"name": "x", "gird": {}}, "gird"),
    ({"name": "x", "grid": {"tangent_rotation": [0.0, 2.0]}}, "grid.tangent_rotation[1]"),
    ({"name": "x", "base": {"hand": "shadow"}}, "base.hand"),
])
def test_bad_specs_are_refused_naming_the_field(raw, field):
    with pytest.raises(SpecError) as e:
        validate(raw)
    assert e.value.field == field
    assert f"`{field}`" in str(e.value)


def test_a_bad_spec_file_is_refused_before_any_run(tmp_path, capsys):
    spec = tmp_path / "bad.toml"
    spec.write_text('name = "bad"\n[base]\nt_end = 0.1\n[grid]\nepsilon = [0.3, 1.5]\nmuu = [0.5]\n')
    out = tmp_path / "out"
    assert campaign_main(["--spec", str(spec), "--out", str(out), "--no-progress"]) == 2
    assert "grid.muu" in capsys.readouterr().err
    assert not out.exists()


def test_run_ids_and_seeds_are_stable_and_distinct():
    raw = {"name": "ids", "seed": 3, "replicates": 3, "grid": {"epsilon": [0.3, 1.5]}}
    a, b = validate(raw).expand(), validate(raw).expand()
    assert [r.run_id for r in a] == [r.run_id for r in b]
    assert [r.seed for r in a] == [r.seed for r in b]
    assert len({r.run_id for r in a}) == len(a) == 6
    assert len({r.seed for r in a}) == 6
    other = validate(dict(raw, seed=4)).expand()
    assert not {r.run_id for r in a} & {r.run_id for r in other}


def test_tactile_model_is_seeded_and_keeps_invalid_contacts():
    p = np.array([[0.0, 0.1, 0.2], [0.0, -0.1, 0.2], [0.1, 0.0, 0.3]])
    valid = np.array([True, False, True])
    outs = []
    for _ in range(2):
        m = TactileModel(0.002, 0.005, 0.5, seed=42)
        seq = []
        for k in range(20):
            q = p.copy()
            m(k, 0.003 * k, q, valid)
            seq.append(q)
        outs.append(np.array(seq))
    assert np.array_equal(outs[0], outs[1])
    assert np.all(outs[0][:, 1] == p[1])  # the invalid contact carries no reading
    d = outs[0][:, [0, 2]] - p[[0, 2]]
    assert 0.001 < np.abs(d).mean() < 0.02  # the bias and the noise are there
    assert m.dropped > 0


def test_readings_reach_the_fmus_as_parameters_and_scenarios(tmp_path):
    from blindgrasp_campaign.run import fmu_settings, scenario_mu
    from blindgrasp_cosim import TABLE_II_CONTROLLER_PARAMETERS

    law, fe, t_end, scen, ctrl, plant = fmu_settings(
        {"law": "proposed", "tangent_rotation": 0.5, "t_end": 2.0}, tmp_path)
    assert (law, fe, t_end, scen) == ("proposed", False, 2.0, "paper-sim")
    assert ctrl["tangent_rotation"] == 0.5 and ctrl["joint_limit_tolerance"] == -1.0
    # the real hand: its scenario, Table II's settings, and the campaign's values on top
    law, fe, t_end, scen, ctrl, plant = fmu_settings(
        {"hand": "allegro", "epsilon": 3.0, "tau_limit": 0.7}, tmp_path)
    assert scen == "experiment-box"
    assert ctrl["length_scale"] == ctrl["mass_scale"] == 1.0
    assert ctrl["Kp"] == TABLE_II_CONTROLLER_PARAMETERS["Kp"]
    assert ctrl["epsilon"] == 3.0 and (ctrl["tau_min"], ctrl["tau_max"]) == (-0.7, 0.7)
    assert scenario_mu({"hand": "allegro"}) == 1.0 and scenario_mu({}) == 0.9
    # a reading on the real hand edits the real hand's scenario
    _, _, _, scen, _, _ = fmu_settings({"hand": "allegro", "gravity_on": False}, tmp_path)
    assert "experiment-box-nogravity" in pathlib.Path(scen).read_text()


# -- campaigns through the FMUs ------------------------------------------------------------

SMALL = {"name": "t-small", "seed": 5, "base": {"t_end": 0.06},
         "grid": [{"law": ["centroid"]}, {"epsilon": [0.3, 1.5], "tactile_noise_m": [0.0, 0.003]}]}


def test_campaign_rows_restart_and_failures(fmus, tmp_path):
    c = validate(SMALL)
    out = tmp_path / "c"
    s = run_campaign(c, out, fmus, workers=2, progress=False)
    assert s["runs"] == 5 and s["ran"] == 5 and s["failed_total"] == 0, s
    df = read_results(out)
    assert len(df) == 5 and df["run_id"].is_unique
    for col in ["run_id", "ok", "seed", "p_epsilon", "p_law", "p_tactile_noise_m",
                "max_beta_c1", "time_above_mu_c2", "tension_time_c3", "final_position_error_m",
                "final_orientation_error_rad", "object_displacement_m", "solver_status_hist",
                "wall_s"]:
        assert col in df.columns, col
    assert df["ok"].all()
    assert (df["n_ticks"] == 21).all()
    hist = json.loads(df["solver_status_hist"].iloc[0])
    assert sum(hist.values()) == 21
    # noise changes what the controller sees, not the plant's recording of t = 0
    assert df["wall_s"].gt(0).all()
    # restart: nothing runs again
    n_exec = len(_executions(out))
    s2 = run_campaign(c, out, fmus, workers=1, progress=False)
    assert s2["ran"] == 0 and s2["skipped_stored"] == 5
    assert len(_executions(out)) == n_exec
    # another spec in the same directory is refused
    with pytest.raises(RuntimeError, match="another spec"):
        run_campaign(validate(dict(SMALL, seed=6)), out, fmus, workers=1, progress=False)


def test_a_failed_run_is_a_row_with_its_reason(fmus, tmp_path):
    c = validate({"name": "t-fail", "base": {"t_end": 0.03}, "grid": {"epsilon": [0.3, 1.5]}})
    out = tmp_path / "f"
    s = run_campaign(c, out, fmus, workers=1, engine="rust",
                     runner=str(tmp_path / "no-such-runner"), progress=False)
    assert s["failed_total"] == 2
    df = read_results(out)
    assert len(df) == 2 and not df["ok"].any()
    assert df["error"].str.contains("no-such-runner").all(), list(df["error"])


def test_the_rust_engine_gives_the_python_engines_metrics_and_extracts_the_fmus_once(
        fmus, tmp_path, monkeypatch):
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent / "hil"))
    from rustbin import grasp_runner

    monkeypatch.delenv("GRASP_RUNNER_FMU_CACHE", raising=False)
    c = validate({"name": "t-rust", "seed": 3, "base": {"t_end": 0.06},
                  "grid": {"epsilon": [0.3, 1.5], "law": ["gfo", "proposed"]}})
    py = run_campaign(c, tmp_path / "py", fmus, workers=1, progress=False)
    rs = run_campaign(c, tmp_path / "rs", fmus, workers=1, engine="rust", runner=grasp_runner(),
                      progress=False)
    assert py["failed_total"] == 0 and rs["failed_total"] == 0, (py, rs)
    a = read_results(tmp_path / "py").sort_values("run_id").reset_index(drop=True)
    b = read_results(tmp_path / "rs").sort_values("run_id").reset_index(drop=True)
    assert list(a["run_id"]) == list(b["run_id"]) and len(a) == 4
    for col in ["max_beta_c1", "max_beta_c2", "max_beta_c3", "time_above_mu_any",
                "final_position_error_m", "final_orientation_error_rad", "max_abs_tau_Nm",
                "solver_status_hist", "n_ticks"]:
        assert list(a[col]) == list(b[col]), col
    # four runs, two FMUs: each extracted once into the campaign's cache
    cache = tmp_path / "rs" / "fmu-cache"
    entries = sorted(p.name for p in cache.iterdir())
    assert len(entries) == 2 and all(len(n) == 16 for n in entries), entries


def test_a_killed_worker_loses_no_completed_run_and_runs_none_twice(fmus, tmp_path):
    c = validate({"name": "t-kill", "seed": 9, "replicates": 12,
                  "base": {"t_end": 0.15}, "grid": {"epsilon": [0.5, 1.5]}})
    out = tmp_path / "k"
    killed = []

    def kill_one(n_done, row, client):
        if n_done == 4 and not killed:
            pids = client.run(os.getpid)  # {worker address: pid}
            busy = sorted(pids.values())
            victim = busy[0]
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)
            killed.append(time.time())

    s = run_campaign(c, out, fmus, workers=2, progress=False, on_row=kill_one)
    assert killed, "the test did not kill a worker"
    df = read_results(out)
    runs = c.expand()
    assert len(df) == len(runs) == 24 and set(df["run_id"]) == {r.run_id for r in runs}
    assert df["ok"].all(), df.loc[~df["ok"], "error"].tolist()
    ex = _executions(out)
    done = [rid for w, rid, _ in ex if w == "done"]
    assert sorted(done) == sorted(r.run_id for r in runs), "a run completed twice or never"
    pids = {pid for _, _, pid in ex}
    assert killed[0] in pids, "the killed worker had run nothing"
    # runs completed after the kill, by the other worker(s)
    after = [(rid, pid) for w, rid, pid, t in _executions(out, with_time=True)
             if w == "done" and t > killed[1]]
    assert after and all(pid != killed[0] for _, pid in after), after
    # the killed worker's completed runs are still in the table, from that worker
    assert (df["worker_pid"] == killed[0]).any()
    print(f"killed worker {killed[0]}; executions {len(ex)}, workers {sorted(pids)}; {s}")
