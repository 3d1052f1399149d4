"""The FMI 2.0 Co-Simulation builds in fmpy: validation, layout, model
structure, ``fmpy.simulate_fmu`` on each FMU alone, the FMI 2.0 pair against
the clocked FMI 3.0 pair, and FMU state."""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from fmi2_pair import Fmi2, run_pair  # noqa: E402

FMI2 = ["BlindGraspController", "HandObjectPlant"]
T_S = 0.003
PAPER = {"joint_limit_tolerance": -1.0}


@pytest.fixture(scope="module")
def fmi2_path(fmu_dir: Path):
    def find(model_identifier: str) -> Path:
        p = fmu_dir / "fmi2" / f"{model_identifier}.fmu"
        if not p.is_file():
            pytest.fail(f"{p} is missing: run `cargo xtask fmu`")
        return p

    return find


@pytest.mark.parametrize("mid", FMI2)
def test_fmpy_validation_passes(fmi2_path, mid):
    problems = validate_fmu(str(fmi2_path(mid)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("mid", FMI2)
def test_layout_names_units_dependencies(fmi2_path, mid):
    with zipfile.ZipFile(fmi2_path(mid)) as z:
        names = set(z.namelist())
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    assert root.get("fmiVersion") == "2.0"
    assert root.get("variableNamingConvention") == "structured"
    assert f"binaries/linux64/{mid}.so" in names
    assert "documentation/index.html" in names
    assert "documentation/licenses/LICENSE.txt" in names
    svs = root.find("ModelVariables").findall("ScalarVariable")
    by_name = {sv.get("name"): sv for sv in svs}
    q = [f"q[{i}]" for i in range(1, 10)]
    assert all(n in by_name for n in q), sorted(by_name)[:20]
    assert "q[0]" not in by_name and "q[10]" not in by_name
    assert by_name["q[1]"].find("Real").get("unit") == "rad"
    outputs = root.find("ModelStructure").find("Outputs").findall("Unknown")
    expected = [i + 1 for i, sv in enumerate(svs) if sv.get("causality") == "output"]
    assert [int(u.get("index")) for u in outputs] == expected
    # both builds: no direct feedthrough (the plant integrates tau; the
    # controller samples inside fmi2DoStep), so no algebraic loop tau -> q -> tau
    assert all(u.get("dependencies") == "" for u in outputs)


def _plant_initial_outputs(fmi2_path):
    p = Fmi2(fmi2_path("HandObjectPlant"), "plant0")
    try:
        p.initialize({})
        return {n: p.get(n) for n in ("q", "n_g", "p_fc", "contact_valid")}
    finally:
        p.free()


def test_simulate_fmu_controller_alone_ticks(fmi2_path):
    init = _plant_initial_outputs(fmi2_path)
    start = {"joint_limit_tolerance": -1.0}
    for name, vals in init.items():
        for i, x in enumerate(vals, start=1):
            start[f"{name}[{i}]"] = bool(x) if name == "contact_valid" else float(x)
    r = fmpy.simulate_fmu(str(fmi2_path("BlindGraspController")), stop_time=0.3, step_size=T_S,
                          output_interval=T_S, start_values=start,
                          output=["tick_count", "solver_status", "tau[1]", "task_error[1]"])
    ticks = r["tick_count"]
    assert len(ticks) == 101
    # one control tick per 3 ms communication step, fed constant joint angles; the
    # row at t = 0 (after initialization) previews the tick at t = 0 from the start
    # values, which fmi2DoStep(0) runs again and commits
    assert ticks[0] == 1
    assert np.array_equal(ticks[1:], np.arange(1, 101)), ticks[:10]
    assert np.all(r["solver_status"] == 0), np.unique(r["solver_status"])
    assert np.all(np.isfinite(r["tau[1]"]))


def test_simulate_fmu_controller_step_multiple_of_period(fmi2_path):
    # h = 4 T_s: four ticks per fmi2DoStep, the inputs held over them (row 0: the
    # preview of the tick at t = 0)
    r = fmpy.simulate_fmu(str(fmi2_path("BlindGraspController")), stop_time=0.12, step_size=4 * T_S,
                          output_interval=4 * T_S, output=["tick_count"])
    assert r["tick_count"][0] == 1
    assert np.array_equal(r["tick_count"][1:], 4 * np.arange(1, len(r))), r["tick_count"]


def test_simulate_fmu_plant_alone(fmi2_path):
    r = fmpy.simulate_fmu(str(fmi2_path("HandObjectPlant")), stop_time=0.3, step_size=T_S,
                          output_interval=T_S, output=["q[1]", "object_position[3]", "contact_valid[1]"])
    assert len(r) == 101
    assert np.all(np.isfinite(r["q[1]"])) and np.all(np.isfinite(r["object_position[3]"]))
    # without torques the fingers move under gravity and the load
    assert np.max(np.abs(r["q[1]"] - r["q[1]"][0])) > 0.0


@pytest.fixture(scope="module")
def pairs(fmi2_path, fmu_dir):
    from blindgrasp_cosim import run

    t_end = 1.0
    fmi3 = run(str(fmu_dir / "BlindGraspController.fmu"), str(fmu_dir / "HandObjectPlant.fmu"),
               scenario="paper-sim", law="proposed", friction_enforced=False, t_end=t_end,
               controller_parameters=PAPER)
    gs = run_pair(fmi2_path("BlindGraspController"), fmi2_path("HandObjectPlant"), t_end=t_end,
                  order="gauss-seidel", controller_parameters=PAPER)
    jac = run_pair(fmi2_path("BlindGraspController"), fmi2_path("HandObjectPlant"), t_end=t_end,
                   order="jacobi", controller_parameters=PAPER)
    return fmi3, gs, jac


@pytest.mark.parametrize("signal", ["plant.q", "plant.required_friction", "plant.object_position",
                                    "controller.tau", "controller.task_error"])
def test_fmi2_pair_gauss_seidel_is_bit_identical_to_fmi3(pairs, signal):
    fmi3, gs, _ = pairs
    n = len(gs["time"])
    a = fmi3[signal][:n]
    b = gs[signal]
    assert a.shape == b.shape
    assert np.array_equal(a, b), f"max |diff| {np.max(np.abs(a - b))}"


def test_fmi2_pair_jacobi_is_one_period_later(pairs):
    """Jacobi coupling feeds the plant the previous tick's torque: not the same
    trajectory, but the box is still held over the first second."""
    _, gs, jac = pairs
    d = np.max(np.abs(gs["plant.q"] - jac["plant.q"]))
    print(f"FMI 2 Jacobi vs Gauss-Seidel over 1 s: max |q diff| = {d:.3e} rad")
    assert d > 0.0
    assert np.all(jac["plant.contact_valid"] == 1.0)


def test_outputs_after_initialization_preview_the_first_tick(fmi2_path):
    """The FMI 2 controller's outputs after fmi2ExitInitializationMode are those of
    its tick at t = 0 from the inputs set in Initialization Mode (what a Jacobi
    master such as Ecos gives the plant for its first step); fmi2DoStep(0) runs
    that tick again from the inputs set before it and commits it. Inputs left at
    their start values preview the start values' tick (no contacts: status 22)."""
    init = _plant_initial_outputs(fmi2_path)
    c = Fmi2(fmi2_path("BlindGraspController"), "c")
    try:
        c.enter_initialization(PAPER)
        for name, vals in init.items():
            c.set(name, vals)
        c.slave.exitInitializationMode()
        preview = {n: c.get(n) for n in ("tau", "solver_status", "tick_count", "task_state")}
        assert preview["solver_status"][0] == 0 and preview["tick_count"][0] == 1
        assert np.any(preview["tau"] != 0.0)
        c.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T_S)
        after = {n: c.get(n) for n in preview}
        for n in preview:  # the same tick, computed twice from the same inputs
            assert np.array_equal(preview[n], after[n]), n
    finally:
        c.free()
    c = Fmi2(fmi2_path("BlindGraspController"), "c2")
    try:
        c.initialize(PAPER)  # no inputs set: start values
        assert c.get("solver_status")[0] == 22
        assert np.all(c.get("tau") == 0.0)
        for name, vals in init.items():
            c.set(name, vals)
        c.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T_S)
        # the preview was taken back: this is the first committed tick, on the set inputs
        assert c.get("solver_status")[0] == 0 and c.get("tick_count")[0] == 1
    finally:
        c.free()


def test_fmu_state_round_trip(fmi2_path):
    """getFMUstate at 0.3 s, run to 0.6 s, setFMUstate, rerun: identical; and the
    serialized state restores the same."""
    c = Fmi2(fmi2_path("BlindGraspController"), "c")
    p = Fmi2(fmi2_path("HandObjectPlant"), "p")
    try:
        p.initialize({})
        c.initialize(PAPER)

        def advance(k0, k1):
            for k in range(k0, k1):
                t = k * T_S
                for name in ("q", "n_g", "p_fc", "contact_valid"):
                    c.set(name, p.get(name))
                c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=T_S)
                p.set("tau", c.get("tau"))
                p.slave.doStep(currentCommunicationPoint=t, communicationStepSize=T_S)
            return np.concatenate([p.get("q"), c.get("tau"), c.get("tick_count")])

        advance(0, 100)
        sc, sp = c.slave.getFMUstate(), p.slave.getFMUstate()
        bc = c.slave.serializeFMUstate(sc)
        bp = p.slave.serializeFMUstate(sp)
        a = advance(100, 200)
        c.slave.setFMUstate(sc)
        p.slave.setFMUstate(sp)
        b = advance(100, 200)
        assert np.array_equal(a, b)
        c.slave.setFMUstate(c.slave.deSerializeFMUstate(bc))
        p.slave.setFMUstate(p.slave.deSerializeFMUstate(bp))
        b2 = advance(100, 200)
        assert np.array_equal(a, b2)
        assert a[-1] == 200
    finally:
        c.free()
        p.free()


@pytest.mark.parametrize("mid,deps", [("HandObjectPlant", ""), ("BlindGraspController", "2001 2002 2003 2004 2005")])
def test_fmi3_outputs_declare_dependencies(fmu_dir, mid, deps):
    """FMI 3.0 builds: the plant has no direct feedthrough from tau; the
    controller's outputs depend on its (clocked) inputs. The CAN bus terminal's
    outputs (``CAN.*``, ``bus_*``) are left out: they answer ``CAN.Rx_Data``."""
    with zipfile.ZipFile(fmu_dir / f"{mid}.fmu") as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    names = {v.get("valueReference"): v.get("name") for v in root.find("ModelVariables")}
    outs = [o for o in root.find("ModelStructure").findall("Output")
            if not names[o.get("valueReference")].startswith(("CAN.", "bus_"))]
    assert outs and all(o.get("dependencies") == deps for o in outs), [o.attrib for o in outs]
