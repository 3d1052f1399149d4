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


def _executions(out=None, with_time=False):
    """The workers' start/done lines (conftest: ``$BLINDGRASP_EXECUTION_LOG``); the client's
    ``out/executions.log`` has only its ``stored`` lines."""
    log = pathlib.Path(os.environ["BLINDGRASP_EXECUTION_LOG"])
    lines = log.read_text().split() if log.exists() else []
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


# -- metrics on hand-made recordings (defs28 items 1-3) ------------------------------------

def _recording(n=400, ts=0.01, beta=None, fn=1.0, planned=None, valid=None, status=None,
               err=None, force=None):
    """A Results with the signals metrics() reads: constant forces unless given."""
    from blindgrasp_cosim import Results

    t = np.arange(n) * ts
    sig = {"time": t[:, None], "controller.tau": np.zeros((n, 9)),
           "controller.task_error": np.zeros((n, 6)) if err is None else err,
           "controller.planned_contact_forces": np.tile([0.0, 0.0, 1.0], (n, 3))
           if planned is None else planned,
           "controller.solver_status": np.zeros((n, 1)) if status is None else status[:, None],
           "plant.contact_force": np.tile([0.0, 0.0, fn], (n, 3)) if force is None else force,
           "plant.contact_valid": np.ones((n, 3)) if valid is None else valid,
           "plant.required_friction": np.zeros((n, 3)) if beta is None else beta,
           "plant.slipping": np.zeros((n, 3)), "plant.object_position": np.zeros((n, 3))}
    cols, data = [], []
    for k, a in sig.items():
        scalar = k in ("time", "controller.solver_status")  # scalar signals: no index
        cols += [k] if scalar else [f"{k}[{j}]" for j in range(a.shape[1])]
        data.append(a)
    return Results(cols, np.hstack(data))


CTRL = {"law": "proposed", "mu_hat": 0.9, "rolling_angle": 0.0, "epsilon": 0.3,
        "epsilon_used": 0.3, "mu_tilde": 0.9}


def test_a_beta_just_over_mu_within_the_tolerance_is_not_slip_and_tension_is_counted_apart():
    from blindgrasp_campaign.run import SLIP_TOLERANCE, metrics

    mu, n = 0.9, 400
    beta = np.full((n, 3), 0.5)
    beta[10:20, 0] = mu * (1 + 0.5 * SLIP_TOLERANCE)  # within δ: not above μ
    beta[30:35, 1] = mu * (1 + 2 * SLIP_TOLERANCE)    # above μ(1+δ), below 1.01 μ
    beta[40:42, 1] = mu * 1.02                         # above 1.01 μ, below 1.05 μ
    beta[50:53, 2] = np.inf                            # tension: its own count
    beta[60:61, 0] = mu * 1.06
    m = metrics(_recording(n, beta=beta), mu, CTRL)
    ts = 0.01
    assert m["time_above_mu_raw_c1"] == pytest.approx(11 * ts)
    assert m["time_above_mu_c1"] == pytest.approx(1 * ts)  # only the 1.06 μ tick
    assert m["time_above_mu_0p1pct_c1"] == pytest.approx(1 * ts)
    assert m["time_above_mu_5pct_c1"] == pytest.approx(1 * ts)
    assert m["first_above_mu_c1"] == pytest.approx(0.60)
    assert m["time_above_mu_c2"] == pytest.approx(7 * ts)
    assert m["time_above_mu_1pct_c2"] == pytest.approx(2 * ts)
    assert m["time_above_mu_5pct_c2"] == 0.0
    assert m["max_excess_c2"] == pytest.approx(0.02 * mu)
    assert m["max_excess_c3"] == pytest.approx(0.5 - mu)  # finite β only: negative
    assert m["time_above_mu_c3"] == 0.0 and m["time_above_mu_raw_c3"] == 0.0
    assert m["tension_time_c3"] == pytest.approx(3 * ts) and m["tension_time_c1"] == 0.0
    assert m["tension_time_any"] == pytest.approx(3 * ts)
    assert m["time_above_mu_any"] == pytest.approx((1 + 7 + 3) * ts)  # above or tension
    assert m["last_above_mu_1pct_any"] == pytest.approx(0.60)
    assert m["slipped"]
    # only the within-δ excursion: no slip
    beta2 = np.full((n, 3), 0.5)
    beta2[10:20, 0] = mu * (1 + 0.5 * SLIP_TOLERANCE)
    m2 = metrics(_recording(n, beta=beta2), mu, CTRL)
    assert m2["time_above_mu_any"] == 0.0 and not m2["slipped"]
    assert m2["time_above_mu_raw_any"] == pytest.approx(10 * ts)
    # an invalid contact in "tension" is not tension
    valid = np.ones((n, 3))
    valid[:, 2] = 0
    m3 = metrics(_recording(n, beta=beta, valid=valid), mu, CTRL)
    assert m3["tension_time_c3"] == 0.0


def test_a_tension_run_with_bounded_states_is_stable_and_a_growing_error_is_not():
    from blindgrasp_campaign.run import metrics

    n, ts = 400, 0.01  # 4 s
    t = np.arange(n) * ts
    err = np.zeros((n, 6))
    err[:, 0] = 0.02 * np.exp(-t)  # decaying position error
    beta = np.full((n, 3), 0.3)
    beta[100:300, 1] = np.inf      # a pulling contact for 2 s
    m = metrics(_recording(n, beta=beta, err=err), 0.9, CTRL)
    assert m["stable"] and not m["finite"] and m["slipped"]
    grow = err.copy()
    grow[:, 3] = 1e-3 * np.exp(t)  # orientation error growing past the first second's peak
    assert not metrics(_recording(n, beta=beta, err=grow), 0.9, CTRL)["stable"]
    small = err.copy()
    small[:, 3] = 1e-3 * t  # grows, but stays below the 1e-2 rad floor
    assert metrics(_recording(n, beta=beta, err=small), 0.9, CTRL)["stable"]
    nan_tau = _recording(n, beta=beta, err=err)
    nan_tau.data[200, nan_tau.columns.index("controller.tau[4]")] = np.nan
    assert not metrics(nan_tau, 0.9, CTRL)["stable"]
    valid = np.ones((n, 3))
    valid[-1, 0] = 0
    assert not metrics(_recording(n, beta=beta, err=err, valid=valid), 0.9, CTRL)["stable"]
    # an error that starts at zero and settles (a reference step, the rotate task) is
    # bounded: the last quarter is compared with everything before it
    settle = np.zeros((n, 6))
    settle[:, 0] = 0.006 * (1.0 - np.exp(-3.0 * t))
    assert metrics(_recording(n, beta=beta, err=settle), 0.9, CTRL)["stable"]


def test_eps0_on_a_hand_made_recording():
    from blindgrasp_campaign.run import cone_margin, metrics

    n, mu = 50, 0.9
    planned = np.tile([0.0, 0.0, 2.0], (n, 3))  # m(z) = 0.9 * 2 / √2
    planned[20, 3:6] = [0.3, 0.4, 2.0]           # m(z) = (1.8 - 0.5) / √2 at row 20, c2
    force = np.tile([0.0, 0.0, 2.0], (n, 3))
    # the force that acted after row 20's plan (row 21), contact 2: far less margin
    force[21, 3:6] = [0.6, 0.8, 1.5]              # m = (1.35 - 1.0) / √2
    rec = _recording(n, planned=planned, force=force)
    m = metrics(rec, mu, CTRL)
    want = ((1.8 - 0.5) - (1.35 - 1.0)) / np.sqrt(2)
    assert m["eps0"] == pytest.approx(want) and m["eps0_t"] == pytest.approx(20 * 0.01)
    # row 21's own plan against row 22 gains margin: the plan (row 21) is unchanged
    assert m["min_planned_margin"] == pytest.approx(1.3 / np.sqrt(2))
    assert cone_margin(np.array([3.0, 4.0, 10.0]), 0.9) == pytest.approx(4.0 / np.sqrt(2))
    assert m["assumption9"] and m["epsilon_used"] == 0.3 and m["mu_hat_used"] == 0.9
    # ε = 0.3 < eps0: the claim says nothing; ε >= eps0 with slip: a counterexample
    beta = np.zeros((n, 3))
    beta[30, 0] = 1.0
    rec2 = _recording(n, planned=planned, beta=beta, force=force)
    m2 = metrics(rec2, mu, CTRL)
    assert not m2["theorem2_counterexample"] and m2["eps0"] > 0.3
    big = dict(CTRL, epsilon=2.0, epsilon_used=2.0, mu_hat=1.0)
    m3 = metrics(rec2, mu, big)
    assert m3["theorem2_counterexample"]
    assert "mu_hat 1 > mu 0.9" in m3["theorem2_failed_assumption"]
    assert "planned margin below epsilon" in m3["theorem2_failed_assumption"]
    assert not m3["assumption9"]
    # a contact invalid at one of the two rows: that pair does not count
    valid = np.ones((n, 3))
    valid[21, 1] = 0
    m4 = metrics(_recording(n, planned=planned, valid=valid, force=force), mu, CTRL)
    assert m4["eps0"] == pytest.approx(0.0, abs=1e-12)


def test_the_controller_settings_are_what_the_fmu_ran_with(fmus, tmp_path):
    from blindgrasp_campaign.run import (controller_theorem2_settings, fmu_settings,
                                         fmu_start_values)

    starts = fmu_start_values(fmus[0])
    assert starts["mu_hat"] == 0.9 and starts["epsilon"] == 0.3 and starts["rolling_angle"] == 0
    law, _, _, _, ctrl, _ = fmu_settings({"law": "proposed", "rolling_angle": 0.1}, tmp_path)
    s = controller_theorem2_settings(law, ctrl, starts)
    assert s["epsilon_used"] == 0.3 and s["mu_tilde"] == pytest.approx(np.tan(np.arctan(0.9) - 0.1))
    law, _, _, _, ctrl, _ = fmu_settings({"law": "gfo", "epsilon": 1.5}, tmp_path)
    s = controller_theorem2_settings(law, ctrl, starts)
    assert s["epsilon_used"] == 0.0 and s["mu_tilde"] == 0.9  # law B: ε = 0, α = 0
    law, _, _, _, ctrl, _ = fmu_settings({"hand": "allegro"}, tmp_path)
    s = controller_theorem2_settings(law, ctrl, starts)
    assert s["mu_hat"] == 2.5 and s["epsilon_used"] == 1.25  # Table II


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
    from blindgrasp_campaign.run import METRIC_KEYS

    for col in METRIC_KEYS:  # every metric, the new ones (eps0, stable, graded times) too
        x, y = list(a[col]), list(b[col])
        same = [u == v or (isinstance(u, float) and isinstance(v, float) and u != u and v != v)
                for u, v in zip(x, y)]
        assert all(same), (col, x, y)
    # four runs, two FMUs: each extracted once into the worker's cache
    cache = pathlib.Path(os.environ["BLINDGRASP_WORKER_CACHE"]) / "fmu-cache"
    entries = sorted(p.name for p in cache.iterdir())
    assert len(entries) == 2 and all(len(n) == 16 for n in entries), entries


@pytest.mark.parametrize("replicates", [12, 40])
def test_a_killed_worker_loses_no_completed_run_and_runs_none_twice(fmus, tmp_path, replicates):
    """24 runs (one per task) and 80 (five per task: the killed task's completed runs are
    taken from the scheduler, the others run once on the other worker)."""
    from blindgrasp_campaign.engine import batch_size

    c = validate({"name": "t-kill", "seed": 9, "replicates": replicates,
                  "base": {"t_end": 0.15}, "grid": {"epsilon": [0.5, 1.5]}})
    assert batch_size(2 * replicates, 2) == (1 if replicates == 12 else 5)
    out = tmp_path / "k"
    killed = []
    stored = set()

    def kill_one(n_done, row, client):
        stored.add(row["run_id"])
        if n_done == 4 and not killed:
            pids = client.run(os.getpid)  # {worker address: pid}
            # the victim is a worker that has completed runs (which must then be in the
            # table, from it), preferably one with completed runs not stored yet (the
            # runs of its task the scheduler hands over); picking a worker by its pid
            # alone sometimes killed one that had completed nothing, and the last
            # assertion below then had nothing to find
            done = {}
            for w, rid, pid in _executions():
                if w == "done":
                    done.setdefault(pid, set()).add(rid)
            completed = sorted(p for p in pids.values() if done.get(p))
            handing_over = [p for p in completed if done[p] - stored]
            victim = (handing_over or completed or sorted(pids.values()))[0]
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)
            killed.append(time.time())

    s = run_campaign(c, out, fmus, workers=2, progress=False, on_row=kill_one)
    assert killed, "the test did not kill a worker"
    df = read_results(out)
    runs = c.expand()
    assert len(df) == len(runs) == 2 * replicates and set(df["run_id"]) == {r.run_id for r in runs}
    assert df["ok"].all(), df.loc[~df["ok"], "error"].tolist()
    ex = _executions(out)
    done = [rid for w, rid, _ in ex if w == "done"]
    import collections

    twice = sorted(k for k, v in collections.Counter(done).items() if v > 1)
    never = sorted({r.run_id for r in runs} - set(done))
    assert not twice, f"completed twice: {twice}"
    # a run with no `done` line was completed and handed over by the killed worker, which
    # died before its log line (its row, with that worker's pid, is stored and ok)
    by_id = df.set_index("run_id")
    assert len(never) <= 1 and all(by_id.loc[i, "worker_pid"] == killed[0] for i in never), \
        (never, killed)
    pids = {pid for _, _, pid in ex}
    assert killed[0] in pids, "the killed worker had run nothing"
    # runs completed after the kill, by the other worker(s)
    after = [(rid, pid) for w, rid, pid, t in _executions(out, with_time=True)
             if w == "done" and t > killed[1]]
    assert after and all(pid != killed[0] for _, pid in after), after
    # the killed worker's completed runs are still in the table, from that worker
    assert (df["worker_pid"] == killed[0]).any()
    print(f"killed worker {killed[0]}; executions {len(ex)}, workers {sorted(pids)}; {s}")


# -- plant = "mujoco" ------------------------------------------------------------------------

@pytest.mark.parametrize("raw, field, what", [
    ({"name": "x", "base": {"plant": "mujoco"}}, "base.plant", "friction_enforced = true"),
    ({"name": "x", "base": {"friction_enforced": True}, "grid": {"plant": ["fmu", "mujoco"],
      "substeps": [12]}}, "grid.plant", "substeps"),
    ({"name": "x", "base": {"plant": "bullet"}}, "base.plant", "bullet"),
])
def test_a_mujoco_spec_the_engine_cannot_run_is_refused(raw, field, what):
    with pytest.raises(SpecError) as e:
        validate(raw)
    assert e.value.field == field and what in str(e.value)


def test_plant_mujoco_runs_a_study_on_the_mujoco_plant(fmus, tmp_path):
    """The same small grid on both engines: every run completes on MuJoCo, its rows have
    the campaign's metrics, and the plant parameter `mu` reaches the MuJoCo plant; the
    rust engine refuses the spec before any run."""
    spec = {"name": "t-mujoco", "seed": 4,
            "base": {"t_end": 0.3, "hand": "allegro", "friction_enforced": True, "law": "proposed"},
            "grid": {"plant": ["fmu", "mujoco"], "mu": [0.8, 1.2]}}
    c = validate(spec)
    s = run_campaign(c, tmp_path / "m", fmus, workers=1, progress=False)
    assert s["runs"] == 4 and s["failed_total"] == 0, s
    df = read_results(tmp_path / "m").set_index(["p_plant", "p_mu"]).sort_index()
    assert df["ok"].all() and (df["n_ticks"] == 101).all()
    assert list(df["mu"]) == [0.8, 1.2, 0.8, 1.2]
    for mu in (0.8, 1.2):
        fmu, mj = df.loc[("fmu", mu)], df.loc[("mujoco", mu)]
        # the same grasp on both engines: held, contacts valid, the object within 0.1 mm
        assert mj["contacts_valid_at_end"] and fmu["contacts_valid_at_end"]
        assert abs(mj["object_displacement_m"] - fmu["object_displacement_m"]) < 1e-4
    with pytest.raises(ValueError, match="no MuJoCo plant"):
        run_campaign(c, tmp_path / "r", fmus, workers=1, engine="rust", runner="unused",
                     progress=False)
