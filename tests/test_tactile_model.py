"""The tactile measurement model (python/blindgrasp_campaign/tactile.py) and the knee
studies' specs and analysis: the existing parameters' random stream is the one of the
model before bursts and lost contacts (frozen arrays computed with that code), dropouts
lose the asked fraction of samples (binomial / renewal tolerance), bursts last their
length, stale samples are the last delivered ones, a lost contact is stale over exactly
its interval, and the knee table counts failed runs apart."""

import math
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign import SpecError, validate  # noqa: E402
from blindgrasp_campaign import run as run_mod  # noqa: E402
from blindgrasp_campaign import tactile as tm  # noqa: E402
from blindgrasp_campaign.studies import ANALYSES, STUDIES  # noqa: E402
from blindgrasp_campaign.tactile import (  # noqa: E402
    TactileModel, burst_start_probability, knee_table, slipped, tactile_model, wilson)

# The model's output over 8 ticks for (noise_m, bias_m, dropout, seed), then the dropped
# count and the delivered p_fc per tick; inputs: _frozen_inputs(). Computed with
# run.TactileModel as it was before this file (commit 1854451), printed with repr().
FROZEN = [
    ((0.002, 0.001, 0.4, 12345), 13, [
        [[-0.014476874446334062, 0.0016204909440481587, 0.014400086587323183],
         [9.254081573956976e-05, 0.01091084578074491, 0.0038974999445385147],
         [-0.007365215278012764, 0.007414616276127148, -0.005447348660058363]],
        [[-0.014476874446334062, 0.0016204909440481587, 0.014400086587323183],
         [9.254081573956976e-05, 0.01091084578074491, 0.0038974999445385147],
         [0.00016778523810754854, 0.016635895451302098, -0.0090552145387518]],
        [[-0.014476874446334062, 0.0016204909440481587, 0.014400086587323183],
         [0.005531538602639951, 0.012495865205372169, 0.011411499950989721],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
        [[-0.014476874446334062, 0.0016204909440481587, 0.014400086587323183],
         [-0.006163113757597559, -0.012125637066578546, 0.01401656181977415],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
        [[-0.014476874446334062, 0.0016204909440481587, 0.014400086587323183],
         [-0.006449088007738881, 0.0077190468918071995, -0.016078841272263143],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
        [[-0.005694584744035598, -0.002319387531199634, -0.00304300244599869],
         [-0.006449088007738881, 0.0077190468918071995, -0.016078841272263143],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
        [[-0.007127778254085535, -0.004457170330014341, -0.009485185076077825],
         [-0.006449088007738881, 0.0077190468918071995, -0.016078841272263143],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
        [[-0.005506985696561302, -0.01282349130344215, 0.015016307075208957],
         [-0.006449088007738881, 0.0077190468918071995, -0.016078841272263143],
         [0.008173042550576664, -0.0023605930520461597, 0.010593637634930436]],
    ]),
    ((0.0, 0.0, 0.5, 7), 10, [
        [[-0.009891, -0.003678, 0.012879],
         [0.00194, 0.009202, 0.005771],
         [-0.006365, 0.00542, -0.003166]],
        [[-0.009891, -0.003678, 0.012879],
         [0.00194, 0.009202, 0.005771],
         [-0.006365, 0.00542, -0.003166]],
        [[-0.009891, -0.003678, 0.012879],
         [0.00194, 0.009202, 0.005771],
         [0.007548, -0.00146, 0.012819]],
        [[0.01074, 0.003926, 5.1e-05],
         [-0.003618, -0.012302, 0.012262],
         [-0.02172, -0.003701, 0.001644]],
        [[0.008599, 0.017617, 0.009933],
         [-0.002915, 0.007281, -0.012616],
         [-0.02172, -0.003701, 0.001644]],
        [[0.008599, 0.017617, 0.009933],
         [0.022899, -0.007182, 0.000326],
         [-0.02172, -0.003701, 0.001644]],
        [[0.008599, 0.017617, 0.009933],
         [-0.014882, 0.002163, 0.009844],
         [-0.02172, -0.003701, 0.001644]],
        [[-0.004606, -0.014363, 0.013651],
         [0.00439, -0.007117, 0.002972],
         [-0.004385, -0.002116, 0.00364]],
    ]),
    ((0.003, 0.0, 0.0, 99), 0, [
        [[-0.007095623931615614, -0.001653058549261184, 0.016612323605406307],
         [0.004619262266670647, 0.009991014827511645, 0.006756553545647498],
         [-0.003559268917775391, 0.00278716102039499, -0.0033036882651547206]],
        [[-0.0020783847794442617, -0.0003856169230674184, -0.013094005355190633],
         [0.010865509778214079, -0.004692608926319525, 0.010424869882693349],
         [0.0027506820490307386, 0.010767041255908914, -0.009180892641707595]],
        [[0.0009157063262708711, 0.003912258962512037, -0.02231895485748684],
         [0.011170102230619403, 0.01766866672426337, 0.011127724183050585],
         [0.005618757329930835, 0.004422804481690917, 0.014891161356602137]],
        [[0.006023834665981281, 0.006444396405841522, 0.0023564340378085568],
         [-0.0011762465807038033, -0.013513684558267533, 0.016675993748526095],
         [-0.02172, -0.003701, 0.001644]],
        [[0.013691016688002856, 0.016451164521080485, 0.012022271886178533],
         [-0.00038050529834099704, 0.0063097179695168915, -0.012582243362706223],
         [0.01305519156491496, -0.00013027014369496894, -0.004672365695958462]],
        [[-0.007265968007878938, 0.00042380678652449667, -0.005673655961212705],
         [0.021335703416664704, -0.012949760567991336, -0.0031961267309576075],
         [-0.0017418011597788003, 0.0006075482724848592, 0.005113989977860743]],
        [[-0.004008875347287922, -0.005559917101946231, -0.007578296756903291],
         [-0.019086465295298248, 0.0023081401761611553, 0.0072396580244032],
         [-0.0071521617407274965, 0.0005229033523128724, 0.0023771183902623456]],
        [[-0.0016745431139022194, -0.01273397770713816, 0.01516179587388843],
         [0.001494643413094003, -0.010883352623328908, 0.003976159796580812],
         [-0.005726579728880624, -0.004446159209476497, 0.0033990328022324022]],
    ]),
]


def _frozen_inputs(ticks=8):
    """The true p_fc and validity per tick the frozen arrays were computed from."""
    rs = np.random.default_rng(123)
    for k in range(ticks):
        p = np.round(rs.normal(size=(3, 3)) * 0.01, 6)
        yield k, p, np.array([True, True, k % 5 != 3])


@pytest.mark.parametrize("args, dropped, expected", FROZEN, ids=["all", "dropout", "noise"])
def test_existing_parameters_keep_their_random_stream(args, dropped, expected):
    for m in (TactileModel(*args), TactileModel(*args, burst_len=1, lost_contact=None),
              tactile_model({"tactile_noise_m": args[0], "tactile_bias_m": args[1],
                             "tactile_dropout": args[2]}, args[3])):
        out = []
        for k, p, valid in _frozen_inputs():
            m(k, k * 0.003, p, valid)
            out.append(p.copy())
        assert np.array_equal(np.array(out), np.array(expected))  # bit for bit
        assert m.dropped == dropped


def test_run_module_reexports_the_model():
    assert run_mod.TactileModel is TactileModel and run_mod.tactile_model is tactile_model
    assert tm.CONTACT_NAMES == ("index", "middle", "thumb")
    assert len(tm.CONTACT_NAMES) == run_mod.N_CONTACTS


def test_burst_start_probability_formula():
    for d in (0.0, 0.1, 0.5, 0.9, 0.99, 1.0):
        assert burst_start_probability(d, 1) == d  # independent dropouts: q = d
    for d, L in ((0.5, 30), (0.9, 100), (0.99, 300), (0.2, 7)):
        q = burst_start_probability(d, L)
        assert 0 < q <= d
        assert math.isclose(L / (1 / q + L - 1), d, rel_tol=1e-12)  # renewal: lost / cycle
    assert burst_start_probability(1.0, 50) == 1.0
    with pytest.raises(ValueError):
        burst_start_probability(0.5, 0)


def _drive(m, ticks, n=3, valid=None, period=0.003, true=None):
    """Outputs (ticks, n, 3) and stale masks (ticks, n) of ``m`` fed a moving true p_fc."""
    valid = np.ones(n, bool) if valid is None else valid
    outs, stale = np.empty((ticks, n, 3)), np.empty((ticks, n), bool)
    for k in range(ticks):
        p = np.full((n, 3), 0.001 * k) + np.arange(n)[:, None] if true is None else true(k)
        m(k, k * period, p, valid)
        outs[k], stale[k] = p, m.stale
    return outs, stale


@pytest.mark.parametrize("d, L", [(0.3, 1), (0.9, 1), (0.5, 30), (0.9, 100), (0.99, 300)])
def test_dropouts_lose_the_asked_fraction(d, L):
    ticks = 40000
    m = TactileModel(0.0, 0.0, d, seed=5, burst_len=L)
    _, stale = _drive(m, ticks)
    frac = stale[1:].mean()  # the first tick is always delivered
    n = 3 * (ticks - 1)
    if L == 1:
        sd = math.sqrt(d * (1 - d) / n)  # binomial
    else:
        # renewal-reward: cycles of C = G + L - 1 ticks (G ~ Geom(q)) losing L each;
        # over T ticks the lost fraction has sd L sqrt(Var C / (E C^3 T)); plus the
        # burst cut at the end of the run
        q = burst_start_probability(d, L)
        ec, vc = 1 / q + L - 1, (1 - q) / q ** 2
        sd = L * math.sqrt(vc / (ec ** 3 * n)) + L / ticks
    assert abs(frac - d) < 5 * sd, (frac, d, sd)
    assert m.dropped == int(stale.sum())


@pytest.mark.parametrize("L", [2, 7, 120])
def test_bursts_last_their_length(L):
    m = TactileModel(0.0, 0.0, 0.4, seed=11, burst_len=L)
    ticks = 20000
    _, stale = _drive(m, ticks)
    starts = 0
    for c in range(3):
        s = stale[:, c].astype(int)
        edges = np.flatnonzero(np.diff(np.r_[0, s, 0]))
        runs = edges[1::2] - edges[::2]
        complete = runs[:-1] if edges[-1] == ticks else runs  # the last may be cut
        # back-to-back bursts join: every run of stale ticks is whole bursts
        assert len(complete) > 10 and np.all(complete % L == 0), complete[complete % L != 0]
        starts += int(runs.sum() // L) + (1 if runs[-1] % L else 0)
    assert m.bursts == starts
    # a single-tick dropout model never keeps a contact stale by itself
    m1 = TactileModel(0.0, 0.0, 0.4, seed=11, burst_len=1)
    _drive(m1, 100)
    assert m1.bursts == 0


def test_stale_samples_are_the_last_delivered_ones():
    m = TactileModel(0.002, 0.003, 0.6, seed=3, burst_len=5)
    outs, stale = _drive(m, 3000)
    assert not stale[0].any()
    for k in range(1, len(outs)):
        for c in range(3):
            if stale[k, c]:
                assert np.array_equal(outs[k, c], outs[k - 1, c])
            else:  # noise on a moving p_fc: a delivered sample is a new one
                assert not np.array_equal(outs[k, c], outs[k - 1, c])
    assert 0 < stale.mean() < 1


def test_lost_contact_is_stale_over_exactly_its_interval():
    period = 0.003
    m = tactile_model({"tactile_noise_m": 0.001, "tactile_lost_contact": "middle",
                       "tactile_lost_at_s": 0.3, "tactile_lost_for_s": 0.15}, seed=9)
    assert m.lost_contact == 1
    outs, stale = _drive(m, 400, period=period)
    t = np.arange(400) * period
    inside = (t >= 0.3 - 1e-9) & (t < 0.45 - 1e-9)
    assert inside.sum() == 50
    assert np.array_equal(stale[:, 1], inside)
    assert not stale[:, [0, 2]].any()
    assert m.lost_ticks == 50 and m.dropped == 50
    held = outs[inside, 1]
    assert np.all(held == outs[np.flatnonzero(inside)[0] - 1, 1])  # the last delivered one
    # default: from t = 0 to the end of any run; the first tick is still delivered
    m = tactile_model({"tactile_lost_contact": "thumb"}, seed=1)
    assert m is not None and (m.lost_at_s, m.lost_for_s) == (0.0, tm.LOST_FOR_DEFAULT_S)
    outs, stale = _drive(m, 50)
    assert not stale[0].any() and stale[1:, 2].all() and not stale[:, :2].any()
    assert np.all(outs[1:, 2] == outs[0, 2])
    # with dropouts as well: each stale sample counted once
    m = TactileModel(0.0, 0.0, 0.5, seed=2, lost_contact=0, lost_at_s=0.0, lost_for_s=1.0)
    _, stale = _drive(m, 200)
    assert m.dropped == int(stale.sum()) and stale[1:, 0].all()


def test_no_error_gives_no_model_and_invalid_contacts_pass():
    assert tactile_model({}, 1) is None
    assert tactile_model({"tactile_burst_len": 50, "tactile_lost_contact": "none"}, 1) is None
    assert tactile_model({"tactile_lost_contact": "index", "tactile_lost_for_s": 0.0}, 1) is None
    m = TactileModel(0.0, 0.0, 0.0, 1, lost_contact=2, lost_for_s=10.0)
    valid = np.array([True, True, False])
    outs, _ = _drive(m, 10, valid=valid)
    # an invalid contact carries no reading: its stale value is the true one of tick 0
    assert np.all(outs[1:, 2] == outs[0, 2])
    with pytest.raises(ValueError):
        TactileModel(0.0, 0.0, 0.0, 1, lost_contact=3)


@pytest.mark.parametrize("key, value", [("tactile_burst_len", 0), ("tactile_burst_len", 2.5),
                                        ("tactile_lost_contact", "pinky"),
                                        ("tactile_lost_at_s", -1.0),
                                        ("tactile_lost_for_s", 121.0)])
def test_spec_refuses_bad_tactile_values(key, value):
    with pytest.raises(SpecError) as e:
        validate({"name": "x", "grid": {key: [value]}})
    assert e.value.field == f"grid.{key}[0]"


# -- the knee studies ---------------------------------------------------------------------------

@pytest.mark.parametrize("study", ["tactile-knee-paper", "tactile-knee-allegro"])
@pytest.mark.parametrize("small", [True, False])
def test_knee_specs(study, small):
    assert ANALYSES[study] is tm.analyse_knee
    c = validate(STUDIES[study](small))
    runs = c.expand()
    hand = "paper-10x" if study.endswith("paper") else "allegro"
    per_level = {}
    for r in runs:
        assert r.params["hand"] == hand and r.params["epsilon"] == 1.25
        assert r.params["t_end"] == tm.KNEE_T_END_S[hand] and r.params["law"] == "proposed"
        assert 0.0 <= r.params["tactile_lost_at_s"] <= tm.KNEE_LOST_AT_MAX_S[hand]
        key = tm.knee_kind({f"p_{k}": v for k, v in r.params.items()})[:2]
        per_level.setdefault(key, []).append(r.seed)
    seeds = tm.KNEE_SEEDS["small" if small else "full"]
    assert all(len(s) == seeds for s in per_level.values())
    assert len({s for v in per_level.values() for s in v}) == len(runs)  # a seed per run
    kinds = {k for k, _ in per_level}
    assert {"noise", "bias", "dropout", "burst"} <= kinds
    assert any(k.startswith("lost ") for k in kinds)
    if not small:
        assert {"lost index", "lost middle", "lost thumb"} <= kinds
        radius = 0.12 if hand == "paper-10x" else 0.012
        # past the probe's breaking point: every probe run slipped or failed from
        # 0.02 m (paper hand) and 0.002 m (real hand) of noise on, about 1/6 of the radius
        assert max(lv for k, lv in per_level if k == "noise") >= radius / 6
        assert max(lv for k, lv in per_level if k == "dropout") == 0.99
        assert max(lv for k, lv in per_level if k == "burst") >= 300


def _rows(kind_params, outcomes):
    """Rows of a knee table: outcomes is a string, one char per run: 's' slipped,
    'h' held, 'f' failed (ok = false)."""
    import pandas as pd

    rows = []
    for params, outs in zip(kind_params, outcomes):
        for o in outs:
            r = {"p_hand": "paper-10x", "p_tactile_noise_m": 0.0, "p_tactile_bias_m": 0.0,
                 "p_tactile_dropout": 0.0, "p_tactile_burst_len": 1,
                 "p_tactile_lost_contact": "none", "p_tactile_lost_for_s": 120.0,
                 "ok": o != "f", "slipped": {"s": True, "h": False, "f": float("nan")}[o],
                 "time_above_mu_any": {"s": 0.1, "h": 0.0, "f": float("nan")}[o],
                 "final_position_error_m": 0.01, "final_orientation_error_rad": 0.001,
                 "max_beta_c1": 0.5, "max_beta_c2": 1.0 if o == "s" else 0.6, "max_beta_c3": 0.4}
            r.update(params)
            rows.append(r)
    return pd.DataFrame(rows)


def test_wilson_interval():
    z2 = 1.96 ** 2
    lo, hi = wilson(0, 200)
    assert lo == 0.0 and math.isclose(hi, z2 / (200 + z2))  # s = 0: z²/(n + z²)
    lo, hi = wilson(200, 200)
    assert hi == 1.0 and math.isclose(lo, 200 / (200 + z2))
    lo, hi = wilson(50, 100)
    assert math.isclose(0.5 - lo, hi - 0.5) and 0.40 < lo < 0.41
    assert all(math.isnan(x) for x in wilson(0, 0))


def test_knee_table_counts_failed_runs_apart_and_finds_the_knee():
    noise = [{"p_tactile_noise_m": v} for v in (0.0, 0.01, 0.02, 0.05)]
    burst = [{"p_tactile_dropout": 0.5, "p_tactile_burst_len": L} for L in (1, 30)]
    lost = [{"p_tactile_lost_contact": "index", "p_tactile_lost_for_s": 0.3}]
    df = _rows(noise + burst + lost,
               ["h" * 20, "h" * 18 + "ff", "h" * 17 + "s" * 3, "s" * 5 + "f" * 15,
                "h" * 20, "h" * 19 + "s", "h" * 20])
    t = knee_table(df)
    assert list(dict.fromkeys(t["kind"])) == ["noise", "burst", "lost index"]
    n = t[t["kind"] == "noise"].set_index("level")
    assert list(n["runs"]) == [20] * 4
    assert list(n["failed"]) == [0, 2, 0, 15] and list(n["slipped"]) == [0, 0, 3, 5]
    assert n.loc[0.01, "p"] == 0.0 and n.loc[0.01, "completed"] == 18  # failed: not slips
    assert math.isclose(n.loc[0.02, "p"], 3 / 20)
    assert (n.loc[0.02, "ci_lo"], n.loc[0.02, "ci_hi"]) == wilson(3, 20)
    assert n.loc[0.05, "p"] == 1.0 and math.isclose(n.loc[0.05, "p_break"], 1.0)
    assert math.isclose(n.loc[0.01, "p_fail"], 0.1)
    # the slip knee: the lowest level whose interval excludes 0 (0.02); the breakdown
    # knee (slip or failed): 0.01 is 2 of 20, whose interval excludes 0 too
    assert list(n.index[n["knee"]]) == [0.02] and list(n.index[n["knee_break"]]) == [0.01]
    assert tm.knees(t) == {"noise": (0.02, 0.01), "burst": (30.0, 30.0),
                           "lost index": (None, None)}
    b = t[t["kind"] == "burst"]
    assert list(b["level"]) == [1.0, 30.0]
    assert n.loc[0.02, "max_beta_median"] == 0.6
    # the same verdict from time_above_mu_any when there is no `slipped` column
    t2 = knee_table(df.drop(columns="slipped"))
    assert t2[["slipped", "failed", "knee"]].equals(t[["slipped", "failed", "knee"]])
    assert list(slipped(df)) == list(df["ok"] & (df["slipped"] == True))  # noqa: E712


def test_analyse_knee_writes_table_and_figure(tmp_path):
    pytest.importorskip("matplotlib")
    df = _rows([{"p_tactile_noise_m": v} for v in (0.0, 0.02)]
               + [{"p_tactile_dropout": 0.9}], ["h" * 10, "hs" * 5, "f" * 10])
    text = tm.analyse_knee(df, tmp_path)
    assert "knees (paper-10x): noise: slip 20 mm" in text
    assert "dropout: slip none, slip or failed 0.9" in text
    for f in ("tactile_knee_table.csv", "tactile_knee.png", "tactile_knee.svg"):
        assert (tmp_path / f).stat().st_size > 0


def test_lost_contact_through_the_fmus(fmus, tmp_path):
    """The model in the fmpy master: a lost contact's stale samples are counted per tick
    and the run completes (paper hand, 0.3 s)."""
    from blindgrasp_campaign.run import simulate
    from blindgrasp_campaign.spec import RunSpec

    p = {"t_end": 0.3, "epsilon": 1.25, "tactile_lost_contact": "middle",
         "tactile_lost_at_s": 0.09, "tactile_lost_for_s": 0.06}
    _, m = simulate(RunSpec("x", 0, p, 4), fmus, tmp_path)
    assert m["tactile_dropped"] == 20  # t = 0.090 ... 0.147 s at T_s = 3 ms
    assert m["n_ticks"] == 101


def test_the_knee_analysis_reports_theorem2_and_summarises_many_flagged_runs(tmp_path):
    """The knee studies' blocks carry Theorem 2's line, as every study's: per level
    eps0's median, the runs with ε ≥ eps0 and those of them that slipped; past
    ``T2_LISTED`` flagged runs the line counts their failed assumptions instead of
    listing them (and counts the runs with none failed, the counterexamples)."""
    pytest.importorskip("matplotlib")
    from blindgrasp_campaign.studies import T2_LISTED, theorem2_line

    df = _rows([{"p_tactile_noise_m": 0.0}, {"p_tactile_noise_m": 0.02}], ["h" * 4, "s" * 8])
    df["epsilon_used"] = 1.25
    df["eps0"] = [1.0] * 4 + [1.1] * 6 + [2.0] * 2  # two slips below eps0: not flagged
    df["assumption9"] = False
    df["run_id"] = [f"r{i}" for i in range(len(df))]
    why = (["mu_hat 2.5 > mu 1"] * 3
           + [f"mu_hat 2.5 > mu 1; solver status != 0 at {n} ticks (the QP relaxed (17))"
              for n in (4, 9)] + ["none found (A9 holds, (17) held at every tick, contacts valid)"])
    df["theorem2_failed_assumption"] = [""] * 4 + why + ["", ""]
    t = knee_table(df).set_index("level")
    assert list(t["eps0_median"]) == [1.0, 1.1] and list(t["t2_covered"]) == [4, 6]
    assert list(t["t2_covered_slipped"]) == [0, 6]
    line = theorem2_line(df)
    assert T2_LISTED < 6 and "10 of 12 ok runs have ε ≥ eps0" in line and "6 of them slipped" in line
    assert "Of the 6 that slipped with ε ≥ eps0, 1 have every assumption met" in line
    assert "mu_hat 2.5 > mu 1: 5 runs, 3 with it alone (e.g. r4)" in line
    assert "solver status != 0 at 4–9 ticks (the QP relaxed (17)): 2 runs, 0 with it alone" in line
    assert "r5:" not in line  # summarised, not listed
    assert line in tm.analyse_knee(df, tmp_path)
    # up to T2_LISTED flagged runs are still listed one by one
    few = df.iloc[:4 + T2_LISTED - 1]
    assert "Slipped with ε ≥ eps0: r4: mu_hat 2.5 > mu 1;" in theorem2_line(few)


def test_the_knee_table_leaves_runs_without_a_law_output_out_of_the_error_medians():
    """A run whose controller rejected its inputs on every tick but at most the first
    reports task_error's start value 0 (or e(0)) as its final error, which nothing
    measured: the table counts such runs (`no_law_output`) and leaves them out of the
    final-error medians (the real hand at a bias of 10 mm: 106 of 170)."""
    df = _rows([{"p_tactile_bias_m": 0.01}], ["s" * 5])
    df["solver_status_hist"] = ['{"22": 318, "24": 1683}', '{"0": 1, "22": 318, "24": 1682}',
                                '{"0": 2001}', '{"0": 1500, "24": 501}', '{"2": 2001}']
    df["final_position_error_m"] = [0.0, 0.0, 0.004, 0.006, 0.008]
    df["final_orientation_error_rad"] = [0.0, 0.0, 0.01, 0.02, 0.03]
    r = knee_table(df).iloc[0]
    assert r["no_law_output"] == 2 and r["completed"] == 5 and r["slipped"] == 5
    assert r["final_e_p_median_m"] == 0.006 and r["final_e_o_median_rad"] == 0.02
    # without the histogram every completed run counts
    r2 = knee_table(df.drop(columns="solver_status_hist")).iloc[0]
    assert r2["final_e_p_median_m"] == 0.004 and "no_law_output" in r2 and r2["no_law_output"] == 0
