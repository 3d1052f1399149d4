"""The controller FMU on the MuJoCo plant (issue #29): coupled by the fmpy master
through its ``plant=`` port exactly as with the plant FMU (same tick sequence, same
columns), holding the thermos lid, and the experiments' verdicts against the
project's plant: the centroid law drops the glasses case in both engines, and the
one disagreement (the proposed law's translation of the glasses case) is the joint
stops, which MuJoCo has and the project's plant has not.

``mujoco`` missing is an import error here, never a skip."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "tests" / "hil"))

from blindgrasp_cosim import TABLE_II_CONTROLLER_PARAMETERS, Results, run  # noqa: E402
from blindgrasp_mujoco import MujocoPlant  # noqa: E402
from blindgrasp_mujoco import sidebyside as sbs  # noqa: E402
from rustbin import grasp_runner  # noqa: E402

HOLD = dict(TABLE_II_CONTROLLER_PARAMETERS, hold_initial_pose=True)


@pytest.fixture(scope="module")
def fmus(fmu_dir):
    c, p = fmu_dir / "BlindGraspController.fmu", fmu_dir / "HandObjectPlant.fmu"
    assert c.is_file() and p.is_file(), f"no FMUs in {fmu_dir} (cargo xtask fmu)"
    return str(c), str(p)


@pytest.fixture(scope="module")
def sphere_hold(fmus):
    """1 s of the proposed law holding the lid's initial pose, on MuJoCo (``plant=``) and
    on the plant FMU (the ordinary FMU path, friction enforced as MuJoCo's contacts are)."""
    pl = MujocoPlant("experiment-sphere")
    try:
        m = run(fmus[0], plant=pl, law="proposed", t_end=1.0, controller_parameters=HOLD)
    finally:
        pl.close()
    p = run(fmus[0], fmus[1], scenario="experiment-sphere", friction_enforced=True,
            law="proposed", t_end=1.0, controller_parameters=HOLD)
    out = {"mujoco": m, "plant": p}
    return out


def test_the_controller_fmu_holds_the_sphere_on_mujoco(sphere_hold):
    r = sphere_hold["mujoco"]
    assert r.info["plant"] == "python" and r.info["scenario"] == "experiment-sphere"
    assert len(r) == 334  # t = 0, 0.003, ..., 0.999 (+ the tick at t_end)
    status = r["controller.solver_status"].astype(int)
    assert set(status) <= {0, 1, 2}, np.unique(status)
    assert (r["plant.contact_valid"] > 0.5).all()
    pos = r["plant.object_position"]
    disp = np.linalg.norm(pos - pos[0], axis=1)
    # held: the lid settles 2.5 mm into the grasp (the plant FMU: the same to 1 µm)
    assert disp.max() < 5e-3, disp.max()
    beta = r["plant.required_friction"]
    assert np.isfinite(beta).all() and beta.max() <= r.info["contact_mu"] * (1 + 1e-6)
    e = r["controller.task_error"]
    assert np.abs(e[-1, :3]).max() < 5e-3 and np.abs(e[-1, 3:]).max() < 0.07


def test_a_mujoco_recording_has_the_plant_fmus_columns(sphere_hold):
    m, p = sphere_hold["mujoco"], sphere_hold["plant"]
    # the plant FMU also records its CAN bus counters; nothing else differs
    assert set(p.columns) - set(m.columns) == {f"plant.bus_counters[{i}]" for i in range(15)}
    assert set(m.columns) <= set(p.columns)
    assert [c for c in p.columns if c in set(m.columns)] == m.columns
    # the same grasp at t = 0 (the same q0, object pose and contact points)
    for sig in ("plant.q", "plant.object_position", "plant.p_fc"):
        assert np.abs(m[sig][0] - p[sig][0]).max() < 1e-12, sig
    # and after 1 s of holding the two engines still agree (0.3 µm here)
    d = np.abs(m["plant.object_position"][-1] - p["plant.object_position"][-1]).max()
    assert d < 1e-4, d


def test_the_replay_page_reads_a_mujoco_recording(sphere_hold, tmp_path):
    csv = tmp_path / "mujoco-sphere.csv"
    sphere_hold["mujoco"].to_csv(csv)
    page = tmp_path / "mujoco-sphere.html"
    p = subprocess.run([grasp_runner(), "replay", str(csv), "--scenario", "experiment-sphere",
                        "-o", str(page)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert page.is_file() and page.stat().st_size > 100_000
    assert Results.from_csv(csv).columns == sphere_hold["mujoco"].columns


def test_the_centroid_law_drops_the_glasses_case_in_both_engines(fmus, tmp_path):
    """Section IV-B: the conventional-centroid law slips and drops the glasses case. The
    project's plant drops it at 0.039 s (rotate, `grasp-runner experiments`); MuJoCo
    must drop it too, early, and hold neither contact set at the end."""
    rows = {eng: sbs.run_case(eng, "experiment-box", "conventional-centroid", "rotate", fmus,
                              t_end=0.5)
            for eng in ("plant", "mujoco")}
    for eng, row in rows.items():
        assert not row["held"], (eng, row)
        assert row["dropped_at_s"] is not None and row["dropped_at_s"] < 0.2, (eng, row)
    assert rows["plant"]["dropped_at_s"] == pytest.approx(0.039, abs=1e-9)
    # and the proposed law holds the same box in both (rotate, 0.5 s)
    for eng in ("plant", "mujoco"):
        row = sbs.run_case(eng, "experiment-box", "proposed", "rotate", fmus, t_end=0.5)
        assert row["held"], (eng, row)


def test_the_engines_disagree_on_the_glasses_translation_by_the_joint_stops(fmus):
    """The proposed law's translation of the glasses case: the project's plant (no joint
    stops) lets the middle finger's joint_6.0 pass its lower limit by more than the
    controller's tolerance, the controller rejects its inputs (status 21) and the grasp
    is lost at 3.012 s. MuJoCo with the Allegro's joint stops holds it; MuJoCo without
    them loses it at the same tick as the project's plant."""
    rows = {eng: sbs.run_case(eng, "experiment-box", "proposed", "translate", fmus, t_end=3.5)
            for eng in ("plant", "mujoco", "mujoco-free-joints")}
    assert rows["mujoco"]["held"] and rows["mujoco"]["rejected_ticks"] == 0, rows["mujoco"]
    for eng in ("plant", "mujoco-free-joints"):
        assert not rows[eng]["held"], rows[eng]
        # the same moment (3.012 s here; ten ticks of room for another CPU's rounding)
        assert rows[eng]["dropped_at_s"] == pytest.approx(3.012, abs=0.03), rows[eng]
        assert rows[eng]["rejected_ticks"] > 0


def test_a_mujoco_plant_the_master_cannot_use_is_refused(fmus):
    pl = MujocoPlant("paper-sim")  # the 10x hand: the controller's Table II scales are 1
    try:
        with pytest.raises(ValueError, match="length_scale"):
            run(fmus[0], plant=pl, law="proposed", t_end=0.01, controller_parameters=HOLD)
    finally:
        pl.close()
    pl = MujocoPlant("experiment-sphere")
    try:
        with pytest.raises(ValueError, match="tau"):
            pl.set_tau(np.zeros(8))
        with pytest.raises(ValueError, match=r"tau\[4\]"):
            pl.set_tau(np.array([0, 0, 0, 0, np.inf, 0, 0, 0, 0.0]))
    finally:
        pl.close()


def _sphere_rotate(fmus, timestep, t_end=0.5):
    return sbs.run_case("mujoco", "experiment-sphere", "proposed", "rotate", fmus, t_end=t_end,
                        mujoco_options={"timestep": timestep})


def test_the_mujoco_results_agree_from_1_ms_to_the_default_half_ms(fmus):
    coarse, default = _sphere_rotate(fmus, 0.001), _sphere_rotate(fmus, 0.0005)
    assert coarse["held"] and default["held"]
    for k, tol in (("final_e_p_inf_m", 5e-5), ("final_e_o_inf_rad", 5e-4), ("displacement_m", 5e-5)):
        assert abs(coarse[k] - default[k]) < tol, (k, coarse[k], default[k])


@pytest.mark.xfail(strict=True, reason=(
    "not converged below the default step: at 0.25 ms a period-2 oscillation of the torques "
    "grows and the lid is flung (dropped at 0.108 s), in every MuJoCo contact and solver "
    "setting tried; it is the orientation D term of (12) at Table II's K_d,o = 0.05 against "
    "the lid's inertia (next test); docs/mujoco.md, 'The time step'"))
def test_halving_the_default_step_keeps_the_lid_held(fmus):
    assert _sphere_rotate(fmus, 0.00025)["held"]


def test_at_a_quarter_ms_the_lid_is_held_once_the_orientation_d_gain_is_halved(fmus):
    """The fast mode of the xfail above is the sampled orientation D term: K_d,o T_s / 2 =
    7.5e-5 kg m^2 is above the lid's own inertia (4.2e-5, a thin shell). Halving K_d,o
    (or setting it to 0) holds the lid at 0.25 ms; setting K_d,p to 0 does not."""
    from blindgrasp_cosim import TABLE_II_CONTROLLER_PARAMETERS as T2

    def hold(kd):
        pl = MujocoPlant("experiment-sphere", timestep=0.00025)
        try:
            r = run(fmus[0], plant=pl, law="proposed", t_end=0.6,
                    controller_parameters=dict(T2, hold_initial_pose=True, Kd=kd))
        finally:
            pl.close()
        return bool((r["plant.contact_valid"] > 0.5).all())

    assert hold([0.005] * 3 + [0.025] * 3)
    assert not hold([0.0] * 3 + [0.05] * 3)
