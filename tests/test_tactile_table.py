"""The tactile model's precomputed table (issue #30): ``TactileModel.table`` in
python/blindgrasp_campaign/tactile.py, applied by the Rust master (``grasp-runner run
--tactile-table``, grasp_master::tactile), gives the fmpy master's ``tactile_hook`` run
bit for bit.

- without FMUs: the table's numpy application reproduces the hook exactly on random
  inputs (invalid contacts, stale samples, the first tick), its counters are the
  hook's, and its bytes are the documented layout;
- with the FMUs: a 0.3 s run of the campaign's paper hand with noise, bias, burst
  dropouts and a lost contact through the fmpy master with the hook and through
  ``grasp-runner run --tactile-table``: every recorded value equal (the sign of zero
  too; the runner's CSV is shortest round-trip text, and the run without a table is
  bit-identical to the fmpy master's run without a hook), the counters equal, and the
  controller's output differs from the undisturbed run's;
- the same with contacts turning invalid (the real hand losing its grasp, 0.5 s);
- the table of a model without errors changes nothing (the CSV byte for byte);
- refusals: a short table, a table of the wrong length, with --coupling bus, with
  --resume / --save-state.
"""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign.run import fmu_settings, rust_command, rust_env  # noqa: E402
from blindgrasp_campaign.tactile import (  # noqa: E402
    TactileModel, TactileTable, tactile_model, tactile_table, tick_times)
from conftest import runner_binary  # noqa: E402

T_END = 0.3
#: noise, bias, bursts of 5 ticks losing 30 % of the samples, the thumb lost for 0.1 s
PARAMS = {"hand": "paper-10x", "law": "proposed", "epsilon": 1.25, "t_end": T_END,
          "tactile_noise_m": 0.004, "tactile_bias_m": 0.006, "tactile_dropout": 0.3,
          "tactile_burst_len": 5, "tactile_lost_contact": "thumb",
          "tactile_lost_at_s": 0.1, "tactile_lost_for_s": 0.1}
SEED = 4242
MODELS = [dict(noise_m=0.002, bias_m=0.001, dropout=0.4, seed=12345),
          dict(noise_m=0.0, bias_m=0.0, dropout=0.5, seed=7, burst_len=4, lost_contact=1,
               lost_at_s=0.01, lost_for_s=0.02),
          dict(noise_m=0.001, bias_m=0.0, dropout=0.0, seed=3),
          dict(noise_m=0.0, bias_m=0.003, dropout=0.0, seed=3, lost_contact=0, lost_at_s=0.0,
               lost_for_s=0.005)]


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.int64)


@pytest.mark.parametrize("kw", MODELS, ids=["noise-bias-dropout", "bursts-lost", "noise",
                                            "bias-lost-from-0"])
def test_the_tables_application_is_the_hooks_bit_for_bit(kw):
    times = np.arange(60) * 1e-3
    hook, table = TactileModel(**kw), TactileModel(**kw).table(times)
    rng = np.random.default_rng(1)
    last = None
    for k, t in enumerate(times):
        p = rng.normal(scale=0.01, size=(3, 3))
        p[rng.random((3, 3)) < 0.05] = -0.0  # the sign of zero passes as the hook passes it
        valid = rng.random(3) < 0.7
        got = p.copy()
        hook(k, t, got, valid.copy())
        want, last = table.apply(k, p, valid, last)
        assert (bits(got) == bits(want)).all(), (k, got, want)
        assert (hook.stale == table.stale[k]).all()
    assert (hook.dropped, hook.bursts, hook.lost_ticks) == \
        (table.dropped, table.bursts, table.lost_ticks)
    assert table.dropped == table.dropped_over(len(times)) == int(table.stale.sum())
    assert not table.stale[0].any()  # the first tick is always delivered
    if kw["dropout"] > 0 or kw.get("lost_contact") is not None:
        assert table.dropped > 0
    if kw["noise_m"] == 0:
        assert (bits(table.e) == bits(np.full_like(table.e, -0.0))).all()


def test_table_layout_and_a_used_model_is_refused(tmp_path):
    m = TactileModel(0.002, 0.001, 0.4, seed=9, burst_len=3)
    t = m.table(np.arange(5) * 0.01)
    raw = np.frombuffer(t.table_bytes(), dtype="<f8")
    n, N = 3, 5
    assert raw.size == 3 * n + 4 * n * N
    assert (bits(raw[:3 * n]) == bits(m.bias.ravel())).all()
    ticks = raw[3 * n:].reshape(N, 4 * n)
    assert (bits(ticks[:, :3 * n]) == bits(t.e.reshape(N, 3 * n))).all()
    assert (ticks[:, 3 * n:] == t.stale.astype(float)).all()
    assert set(np.unique(ticks[:, 3 * n:])) <= {0.0, 1.0}
    assert t.write_table(tmp_path / "t.bin").read_bytes() == t.table_bytes()
    m(0, 0.0, np.zeros((3, 3)), np.ones(3, dtype=bool))  # the table below must refuse it
    with pytest.raises(ValueError, match="has run 1 tick"):
        m.table([0.0])
    # inactive: the identity, no model for the campaign either
    z = TactileModel(0.0, 0.0, 0.0, seed=1).table([0.0, 0.01])
    assert (bits(z.bias) == bits(np.full((3, 3), -0.0))).all() and not z.stale.any()
    assert tactile_table({"tactile_noise_m": 0.0}, 1, [0.0]) is None
    with pytest.raises(ValueError, match="shapes"):
        TactileTable(np.zeros((3, 3)), np.zeros((2, 2, 3)), np.zeros((2, 2), bool), 0, 0, 0)


# -- through both masters ---------------------------------------------------------------------


def _python_run(fmus, params, seed, cache):
    from blindgrasp_cosim import run

    law, fe, t_end, scen, ctrl, plant = fmu_settings(params, cache)
    hook = tactile_model(params, seed)
    r = run(fmus[0], fmus[1], scenario=scen, law=law, friction_enforced=fe, t_end=t_end,
            controller_parameters=ctrl, plant_parameters=plant, tactile_hook=hook)
    return r, hook


def _rust_run(fmus, params, cache, out, *extra, check=True):
    cmd = rust_command(params, fmus, runner_binary(), cache, out) + list(extra)
    p = subprocess.run(cmd, capture_output=True, text=True, env=rust_env(cache))
    if check:
        assert p.returncode == 0, p.stderr
    return p


def _same(a, b):
    """Every value equal, the sign of zero too; NaN where both are NaN."""
    both_nan = np.isnan(a) & np.isnan(b)
    return both_nan | ((a == b) & (np.signbit(a) == np.signbit(b)))


@pytest.fixture(scope="module")
def runs(fmus, tmp_path_factory):
    from blindgrasp_cosim import Results

    d = tmp_path_factory.mktemp("tactile-table")
    cache = d / "cache"
    cache.mkdir()
    py, hook = _python_run(fmus, PARAMS, SEED, cache)
    plain = {k: v for k, v in PARAMS.items() if not k.startswith("tactile_")}
    py0, hook0 = _python_run(fmus, plain, SEED, cache)
    assert hook is not None and hook0 is None
    table = tactile_table(PARAMS, SEED, py["time"])
    path = table.write_table(d / "table.bin")
    _rust_run(fmus, PARAMS, cache, d / "rs.csv", "--tactile-table", str(path))
    _rust_run(fmus, plain, cache, d / "rs0.csv")
    return dict(py=py, hook=hook, py0=py0, table=table, path=path, dir=d, cache=cache,
                rs=Results.from_csv(d / "rs.csv"), rs0=Results.from_csv(d / "rs0.csv"))


def test_the_runner_with_the_table_records_the_fmpy_hooks_run_bit_for_bit(runs):
    py, rs, py0, rs0 = runs["py"], runs["rs"], runs["py0"], runs["rs0"]
    assert rs.columns == py.columns and rs.data.shape == py.data.shape
    assert py["time"][-1] == pytest.approx(T_END) and len(py) == runs["table"].n_ticks
    # the tick times can be had before the run: the grid's
    assert (bits(tick_times(T_END, py.info["sample_period"])) == bits(py["time"])).all()
    # the CSV is exact: without a tactile model the two masters agree bit for bit
    assert rs0.columns == py0.columns and _same(rs0.data, py0.data).all()
    bad = np.argwhere(~_same(rs.data, py.data))
    assert bad.size == 0, (f"{len(bad)} values differ, the first at row {bad[0][0]}, "
                           f"column {rs.columns[bad[0][1]]}")
    # the perturbation reached the controller: its outputs differ from the undisturbed run
    tau = [i for i, c in enumerate(py.columns) if c.startswith("controller.tau")]
    assert tau and not _same(rs.data[:, tau], rs0.data[:, tau]).all()


def test_the_tables_counters_are_the_hooks(runs):
    hook, table = runs["hook"], runs["table"]
    assert hook.ticks == table.n_ticks
    assert (hook.dropped, hook.bursts, hook.lost_ticks) == \
        (table.dropped, table.bursts, table.lost_ticks)
    # every kind of error was there: bursts, the thumb lost for 0.1 s (about 1/3 of the run)
    assert table.bursts > 0 and table.lost_ticks > 0 and table.dropped > table.lost_ticks
    assert np.abs(table.e).max() > 0 and np.abs(table.bias).max() > 0


def test_a_table_without_errors_changes_nothing(fmus, runs):
    d = runs["dir"]
    zero = TactileModel(0.0, 0.0, 0.0, SEED).table(runs["py0"]["time"])
    plain = {k: v for k, v in PARAMS.items() if not k.startswith("tactile_")}
    _rust_run(fmus, plain, runs["cache"], d / "rs-zero.csv", "--tactile-table",
              str(zero.write_table(d / "zero.bin")))
    assert (d / "rs-zero.csv").read_bytes() == (d / "rs0.csv").read_bytes()


def test_the_runner_refuses_tables_it_cannot_apply(fmus, runs):
    d, cache, table = runs["dir"], runs["cache"], runs["table"]
    short = TactileTable(table.bias, table.e[:-1], table.stale[:-1], 0, 0, 0)
    p = _rust_run(fmus, PARAMS, cache, d / "x.csv", "--tactile-table",
                  str(short.write_table(d / "short.bin")), check=False)
    assert p.returncode != 0 and "shorter than the run's" in p.stderr, p.stderr
    assert "ticks in" not in p.stdout  # refused before the first tick
    (d / "odd.bin").write_bytes(table.table_bytes()[:-8])
    p = _rust_run(fmus, PARAMS, cache, d / "x.csv", "--tactile-table", str(d / "odd.bin"),
                  check=False)
    assert p.returncode != 0 and "not 8 * (3n + 4nN)" in p.stderr, p.stderr
    bad = np.frombuffer(table.table_bytes(), dtype="<f8").copy()
    bad[3 * 3 + 4 * 3 + 9] = 0.5  # tick 1's first mask value
    (d / "mask.bin").write_bytes(bad.tobytes())
    p = _rust_run(fmus, PARAMS, cache, d / "x.csv", "--tactile-table", str(d / "mask.bin"),
                  check=False)
    assert p.returncode != 0 and "stale mask of contact 0) is 0.5" in p.stderr, p.stderr
    for extra in (["--coupling", "bus"], ["--resume", str(d)],
                  ["--save-state", str(d / "st"), "--at", "0.1"]):
        p = _rust_run(fmus, PARAMS, cache, d / "x.csv", "--tactile-table", str(runs["path"]),
                      *extra, check=False)
        assert p.returncode != 0 and "tactile" in p.stderr, (extra, p.stderr)


def test_invalid_contacts_pass_as_in_the_hook(fmus, tmp_path):
    # the real hand (fingertip radius 0.012 m) under the same errors loses its grasp:
    # contacts turn invalid (from about 0.13 s on) and the hook passes them unchanged
    from blindgrasp_cosim import Results

    params = dict(PARAMS, hand="allegro", t_end=0.5)
    py, hook = _python_run(fmus, params, SEED, tmp_path)
    invalid = int((py["plant.contact_valid"] == 0).sum())
    assert invalid > 0
    table = tactile_table(params, SEED, py["time"])
    p = _rust_run(fmus, params, tmp_path, tmp_path / "rs.csv", "--tactile-table",
                  str(table.write_table(tmp_path / "t.bin")), check=False)
    # the runner writes the whole recording, then refuses a run whose controller
    # rejected most ticks (the fmpy master reports no such verdict)
    assert p.returncode == 0 or "rejected or failed" in p.stderr, p.stderr
    rs = Results.from_csv(tmp_path / "rs.csv")
    assert rs.data.shape == py.data.shape and _same(rs.data, py.data).all()
    assert hook.dropped == table.dropped > 0


@pytest.mark.parametrize("kw", [
    dict(noise_m=0.002, bias_m=0.001, dropout=0.0),
    dict(noise_m=0.0, bias_m=0.0, dropout=0.2),
    dict(noise_m=0.0, bias_m=0.003, dropout=0.3, burst_len=5),
    dict(noise_m=0.001, bias_m=0.0, dropout=0.0, lost_contact=2, lost_at_s=0.1, lost_for_s=0.05),
    dict(noise_m=0.0, bias_m=0.0, dropout=0.1, burst_len=3, lost_contact=0, lost_at_s=0.0,
         lost_for_s=0.2),
])
def test_a_model_of_one_stream_draws_its_table_at_once_with_the_tick_loops_values(kw):
    """The fast path of TactileModel.table (noise or dropouts, not both: all the draws of
    a run at once) gives the tick loop's table exactly: the values, the masks, the counters."""
    times = tick_times(0.6, 0.003)
    for seed in (1, 77):
        a = TactileModel(seed=seed, **kw).table(times)
        b = TactileModel(seed=seed, **kw).table(times, _force_loop=True)
        assert np.array_equal(a.bias, b.bias) and np.array_equal(a.stale, b.stale)
        assert a.e.tobytes() == b.e.tobytes()  # -0.0 and all
        assert (a.dropped, a.bursts, a.lost_ticks) == (b.dropped, b.bursts, b.lost_ticks)
        assert a.table_bytes() == b.table_bytes()
    assert b.dropped > 0 or kw["dropout"] == 0 and "lost_contact" not in kw
