"""Studies (h) and (i), the paper's unknowns (docs/studies.md, "The unknowns' criteria"):

- the campaign parameters palm_frame and object_offset_*_m reach the plant as scenario
  edits (the search's frame, p_o moved in the task frame), and nothing else changes;
- specs that cannot run are refused before any run, naming the field;
- the counts over groups leave out the baseline and the failed groups, and the rule
  comparison names the frames that differ;
- the published offset study's zero-offset runs are study (a)'s runs, value for value.
"""

import json
import math
import pathlib
import sys
import tomllib

import numpy as np
import pandas as pd
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign import SpecError, validate  # noqa: E402
from blindgrasp_campaign import studies, unknowns  # noqa: E402
from blindgrasp_campaign.run import _rot_xyz, fmu_settings, reading_scenario, scenario_doc  # noqa: E402
from blindgrasp_campaign.spec import PALM_FRAMES_FILE, palm_frames  # noqa: E402

DATA = ROOT / "docs" / "studies" / "data"


def _doc(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def test_a_palm_frame_puts_the_searchs_frame_into_the_scenario_and_changes_nothing_else(tmp_path):
    frames = palm_frames()
    assert len(frames) == unknowns.PALM_FRAMES == 20
    assert json.loads(PALM_FRAMES_FILE.read_text())["seed"] == 2026
    base = scenario_doc("paper-sim")
    path = reading_scenario({"palm_frame": 7}, tmp_path)
    doc = _doc(path)
    assert doc["paper_frame"]["rpy_rad"] == frames[7]["rpy_rad"]
    assert doc["paper_frame"]["origin_in_palm_m"] == frames[7]["origin_in_palm_m"]
    assert doc["name"] == "paper-sim-frame7"
    for k in base:
        if k not in ("paper_frame", "name"):
            assert doc[k] == base[k], k
    # -1 and zero offsets are the built-in scenario itself, not a file
    assert reading_scenario({"palm_frame": -1, "object_offset_y_m": 0.0,
                             "object_offset_z_m": 0.0}, tmp_path) == "paper-sim"


def test_an_offset_moves_p_o_along_the_task_frames_axes(tmp_path):
    base = scenario_doc("paper-sim")["grasp"]
    doc = _doc(reading_scenario({"object_offset_y_m": 0.2, "object_offset_z_m": -0.04}, tmp_path))
    g = doc["grasp"]
    R = _rot_xyz(base["task_orientation_rad"])
    before = R.T @ (np.array(base["object_position_m"]) - base["task_centroid_m"])
    after = R.T @ (np.array(g["object_position_m"]) - g["task_centroid_m"])
    np.testing.assert_allclose(after - before, [0.0, 0.2, -0.04], atol=1e-14)
    assert g["task_centroid_m"] == base["task_centroid_m"]
    assert g["task_orientation_rad"] == base["task_orientation_rad"]
    # R_x R_y R_z of (7), as the plant's rot_xyz
    c, s = math.cos(0.3), math.sin(0.3)
    np.testing.assert_allclose(_rot_xyz([0.0, 0.3, 0.0]), [[c, 0, s], [0, 1, 0], [-s, 0, c]])


def test_the_tangent_rule_reaches_the_controller_as_its_enumeration_value(tmp_path):
    *_, ctrl, _ = fmu_settings({"tangent_reference": "task_normal"}, tmp_path)
    assert ctrl["tangent_reference"] == 1
    *_, ctrl, _ = fmu_settings({"tangent_reference": "palm"}, tmp_path)
    assert ctrl["tangent_reference"] == 0


@pytest.mark.parametrize("raw, field, words", [
    ({"grid": {"palm_frame": [0, 20]}}, "grid.palm_frame", "has 20"),
    ({"base": {"hand": "allegro"}, "grid": {"palm_frame": [3]}}, "grid.palm_frame", "paper-10x"),
    ({"grid": {"palm_frame": [-2]}}, "palm_frame", ">= -1"),
    ({"samples": 3, "random": {"palm_frame": {"integers": [0, 25]}}}, "random.palm_frame",
     "has 20"),
    ({"base": {"hand": "allegro"}, "samples": 2, "random": {"palm_frame": {"choice": [1, 2]}}},
     "random.palm_frame", "paper-10x"),
    ({"grid": {"tangent_reference": ["rho_z"]}}, "tangent_reference", "one of"),
    ({"grid": {"object_offset_y_m": [float("nan")]}}, "object_offset_y_m", "finite"),
])
def test_specs_the_unknowns_cannot_run_are_refused_before_any_run(raw, field, words):
    with pytest.raises(SpecError) as e:
        validate({"name": "x", **raw})
    assert field in str(e.value) and words in str(e.value), str(e.value)


def test_the_studies_specs_are_complete():
    h = validate(studies.STUDIES["palm-frames"](False))
    i = validate(studies.STUDIES["object-offset"](False))
    assert len(h.expand()) == 21 * 2 * 2 * (2 + len(studies.EPS_GRID)) == 924
    assert len(i.expand()) == 25 * 2 * (2 + len(studies.EPS_GRID)) == 550


def _group(**kw):
    rec = {"gravity": True, "rule": "palm", "frame": 0, "fig6": True, "fig7a": True,
           "fig7b": True, "fig7b_window": False, "fig7c": False, "smallest_eps_7c": 1.25,
           "t2_slipped": 0}
    rec.update(kw)
    return rec


def test_counts_leave_out_the_baseline_and_the_failed_groups():
    t = pd.DataFrame([_group(frame=-1, fig7c=True, smallest_eps_7c=0.3),
                      _group(frame=0), _group(frame=1, fig7c=True, smallest_eps_7c=0.3),
                      _group(frame=2, fig7c="run failed", smallest_eps_7c=float("nan"))])
    c = unknowns.claim_counts(t, "frame", ["gravity", "rule"]).set_index("claim")
    assert c.at["Fig. 7c (ε = 0.3)", "holds"].startswith("1 of 2 [")
    assert c.at["Fig. 7c (ε = 0.3)", "run_failed"] == 1
    assert bool(c.at["Fig. 7c (ε = 0.3)", "baseline"]) and not bool(c.at["Fig. 7b window", "baseline"])
    assert c.at["Fig. 7a", "holds"].startswith("3 of 3 [")
    assert c.at["smallest ε with 7c [N]", "holds"].startswith("0.3 .. ")
    assert "none of the grid in 1 of 3" in c.at["smallest ε with 7c [N]", "holds"]


def test_the_rule_comparison_names_the_frames_that_differ():
    t = pd.DataFrame([_group(frame=0), _group(frame=0, rule="task_normal"),
                      _group(frame=1), _group(frame=1, rule="task_normal", fig7c=True,
                                              smallest_eps_7c=0.3),
                      _group(frame=2), _group(frame=2, rule="task_normal", fig6="run failed")])
    d = unknowns.rule_differences(t).iloc[0]
    assert d["frames"] == 3
    assert d["fig7c"] == "1/3 (frames 1)"
    assert d["fig6"] == "0/2"  # frame 2's verdict is unknown under one rule
    assert d["smallest_eps_7c"] == "1/3 (frames 1)"


def test_the_published_zero_offset_runs_are_study_a_s_runs():
    off = pd.read_parquet(DATA / "object-offset" / "results.parquet")
    rd = pd.read_parquet(DATA / "readings" / "results.parquet")
    zero = off[(off["p_object_offset_y_m"] == 0.0) & (off["p_object_offset_z_m"] == 0.0)]
    assert len(zero) == 2 * (2 + len(studies.EPS_GRID))
    rd = rd[(rd["p_hand_mass_scale"] == 10.0) & (rd["p_friction_cone"] == "pyramid")
            & (rd["p_tangent_rotation"].fillna(0.0) == 0.0)]
    key = ["p_gravity_on", "p_law", "p_epsilon"]
    m = zero.merge(rd, on=key, suffixes=("_off", "_a"), how="left", validate="one_to_one")
    assert len(m) == len(zero) and m["ok_a"].notna().all()
    for col in ("time_above_mu_any", "eps0", "final_position_error_m", "max_beta_c2"):
        a, b = m[f"{col}_off"].astype(float), m[f"{col}_a"].astype(float)
        assert np.array_equal(a.to_numpy(), b.to_numpy(), equal_nan=True), col
