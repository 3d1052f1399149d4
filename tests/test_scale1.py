"""The real-size hand (scale 1) through the Python master: a controller whose
``length_scale``/``mass_scale`` do not match the scales the plant FMU publishes for
its scenario is refused before the first tick with both values named (a plant that
publishes none is an error, not a skipped check), and the glasses case is rotated with Table
II's gains (the same set-up as ``grasp-runner experiments``). Its translation by the
experiments job's r_x = 0.01 m is a strict expected failure on this plant (a joint leaves
its range; the plant has no joint stops)."""

import os
import pathlib
import re
import sys
import zipfile

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_cosim import CoSimulation, ScaleMismatchError, run  # noqa: E402
from blindgrasp_cosim import TABLE_II_CONTROLLER_PARAMETERS as TABLE_II  # noqa: E402


def _find(model_identifier):
    dirs = [pathlib.Path(os.environ["FMU_DIR"])] if os.environ.get("FMU_DIR") else []
    dirs.append(ROOT / "target" / "fmu")
    for d in dirs:
        p = d / f"{model_identifier}.fmu"
        if p.is_file():
            return str(p)
    return None


@pytest.fixture(scope="module")
def fmus():
    c, p = _find("BlindGraspController"), _find("HandObjectPlant")
    if c is None or p is None:
        msg = "FMUs not built (cargo xtask fmu)"
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg)
        pytest.skip(msg)
    return c, p


def test_the_check_reads_the_scales_the_plant_publishes(fmus, tmp_path):
    c, p = fmus
    # the built-ins: the plant's calculated parameters, read after initialisation
    with CoSimulation(c, p, scenario="paper-sim", t_end=0.003) as cs:
        assert cs.plant_scales == (10.0, 10.0) and cs.contact_mu == 0.9
    with CoSimulation(c, p, scenario=None, t_end=0.003) as cs:  # the plant's default
        assert cs.plant_scales == (10.0, 10.0)
    with CoSimulation(c, p, scenario="experiment-box", t_end=0.003,
                      controller_parameters={"length_scale": 1.0, "mass_scale": 1.0},
                      plant_parameters={"mu": 0.6}) as cs:
        assert cs.plant_scales == (1.0, 1.0) and cs.contact_mu == 0.6
    # a scenario file outside the project (once skipped when the master could not read
    # it): the plant's own values, mismatch refused, match accepted
    text = (ROOT / "examples" / "scenarios" / "paper-sim.toml").read_text()
    assert "mass_scale = 10.0" in text
    f = tmp_path / "mass3.toml"
    f.write_text(text.replace("mass_scale = 10.0", "mass_scale = 3.0", 1))
    with pytest.raises(ScaleMismatchError, match=r"mass_scale = 10.*hand.mass_scale = 3"):
        CoSimulation(c, p, scenario=str(f), t_end=0.003)
    with CoSimulation(c, p, scenario=str(f), t_end=0.003,
                      controller_parameters={"mass_scale": 3.0}) as cs:
        assert cs.plant_scales == (10.0, 3.0)


def _without_published_scales(plant_fmu, out):
    """The plant FMU as built before it published its scales: the same binary, its
    modelDescription.xml without length_scale, mass_scale, contact_mu."""
    with zipfile.ZipFile(plant_fmu) as z:
        xml = z.read("modelDescription.xml").decode()
        stripped = re.sub(r'\n\s*<Float64 name="(length_scale|mass_scale|contact_mu)"[^\n]*', "", xml)
        stripped = re.sub(r'\n\s*<InitialUnknown valueReference="410[123]"/>', "", stripped)
        assert stripped.count("\n") == xml.count("\n") - 6, "the six lines of the three variables"
        with zipfile.ZipFile(out, "w") as w:
            for info in z.infolist():
                data = stripped.encode() if info.filename == "modelDescription.xml" else z.read(info)
                w.writestr(info, data)
    return str(out)


def test_a_plant_without_published_scales_is_an_error_not_a_skipped_check(fmus, tmp_path):
    c, p = fmus
    old = _without_published_scales(p, tmp_path / "HandObjectPlant.fmu")
    with pytest.raises(ValueError) as e:
        CoSimulation(c, old, scenario="paper-sim", t_end=0.003)
    msg = str(e.value)
    assert not isinstance(e.value, ScaleMismatchError)
    assert "plant_fmu" in msg and "length_scale, mass_scale" in msg, msg
    assert "scale check" in msg and "cannot run" in msg, msg


def test_mismatched_scales_are_refused_naming_both_values(fmus):
    c, p = fmus
    # the controller FMU's defaults are the 10x paper hand; the plant runs the real hand
    with pytest.raises(ScaleMismatchError) as e:
        CoSimulation(c, p, scenario="experiment-box", law="proposed", t_end=0.03)
    msg = str(e.value)
    assert "length_scale = 10" in msg and "hand.length_scale = 1" in msg, msg
    assert "mass_scale = 10" in msg and "experiment-box" in msg, msg
    # and only the mass scale wrong
    with pytest.raises(ScaleMismatchError, match=r"mass_scale = 3.*hand.mass_scale = 1"):
        CoSimulation(c, p, scenario="experiment-box", law="proposed", t_end=0.03,
                     controller_parameters={"length_scale": 1.0, "mass_scale": 3.0})
    # a ValueError for callers that catch those
    assert issubclass(ScaleMismatchError, ValueError)


def test_proposed_law_rotates_the_glasses_case_at_scale_1(fmus):
    c, p = fmus
    # x(0): the controller's task state at its first tick (hold_initial_pose), then
    # r = x(0) + (0, 0, 0, 0, 0, 0.1) from the first tick on
    probe = run(c, p, scenario="experiment-box", law="proposed", friction_enforced=True,
                t_end=0.003, controller_parameters={**TABLE_II, "hold_initial_pose": True})
    x0 = np.asarray(probe["controller.task_state"])[0]
    r = run(c, p, scenario="experiment-box", law="proposed", friction_enforced=True, t_end=5.0,
            controller_parameters={**TABLE_II, "hold_initial_pose": False,
                                   "reference": list(x0 + [0, 0, 0, 0, 0, 0.1])})
    status = np.asarray(r["controller.solver_status"])
    valid = np.asarray(r["plant.contact_valid"])
    e = np.asarray(r["controller.task_error"])
    pos = np.asarray(r["plant.object_position"])
    assert (status <= 2).all() or (status > 2).sum() <= 2, np.unique(status, return_counts=True)
    assert valid[-1].all()
    assert np.linalg.norm(pos[-1] - pos[0]) < 0.05
    assert abs(e[0, 5] + 0.1) < 1e-3
    assert np.abs(e[-500:, 3:]).max() <= 0.07


# The experiments job's translation case (runner/jobs/src/experiments.rs, `run_case`):
# the glasses case, the proposed law, Table II, friction enforced, the support plane
# 0.02 m under the object (friction 0.5), r = x(0) + (r_x, 0, 0, 0, 0, 0) with the job's
# r_x = 0.01 m (twice v_p), 10 s.
R_X_M = 0.01
V_P_M, V_O_RAD = 0.005, 0.07
DROP_DISPLACEMENT_M = 0.05
SUPPORT_PLANE = {"support_plane": True, "support_depth": 0.02, "support_mu": 0.5}


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "Section IV-B: the proposed law translates the glasses case. On this project's plant, "
    "which has no joint stops, the middle finger's joint_6.0 leaves its range (below its "
    "lower limit -0.174 rad by more than the controller's 0.05 rad tolerance) for the "
    "experiments job's r_x = 0.01 m: the controller rejects its inputs from t = 2.91 s "
    "(solver status 21) and the grasp is lost at 3.01 s. MuJoCo with the Allegro's joint "
    "stops completes the move up to r_x = 0.015 m (docs/mujoco.md)."))
def test_proposed_law_translates_the_glasses_case_at_scale_1(fmus):
    """The paper's claim, by the experiments job's criterion (`task_done`): the case is
    held to the end (every contact valid, never displaced by more than 0.05 m) and the
    final errors are within v_p and v_o, with the controller's law output on every tick."""
    c, p = fmus
    probe = run(c, p, scenario="experiment-box", law="proposed", friction_enforced=True,
                t_end=0.003, controller_parameters={**TABLE_II, "hold_initial_pose": True},
                plant_parameters=SUPPORT_PLANE)
    x0 = np.asarray(probe["controller.task_state"])[0]
    r = run(c, p, scenario="experiment-box", law="proposed", friction_enforced=True,
            t_end=10.0, plant_parameters=SUPPORT_PLANE,
            controller_parameters={**TABLE_II, "hold_initial_pose": False,
                                   "reference": list(x0 + [R_X_M, 0, 0, 0, 0, 0])})
    t = np.asarray(r["time"])
    status = np.asarray(r["controller.solver_status"])
    valid = np.asarray(r["plant.contact_valid"]) > 0.5
    e = np.asarray(r["controller.task_error"])
    pos = np.asarray(r["plant.object_position"])
    rejected = ~np.isin(status.astype(int), (0, 1, 2))
    first = f"t = {t[np.argmax(rejected)]:.3f} s, status {int(status[np.argmax(rejected)])}" \
        if rejected.any() else "none"
    assert not rejected.any(), f"the controller rejected {int(rejected.sum())} ticks, first {first}"
    disp = np.linalg.norm(pos - pos[0], axis=1)
    assert valid[-1].all() and disp.max() <= DROP_DISPLACEMENT_M, (valid[-1], disp.max())
    assert np.abs(e[-1, :3]).max() <= V_P_M and np.abs(e[-1, 3:]).max() <= V_O_RAD, e[-1]
