"""The FMU pair coupled through their CAN bus terminals (``coupling = bus``,
FMI-LS-BUS 1.0, issue #27), through both masters:

* the Rust master (``grasp-runner run --coupling bus``) and the fmpy master
  (``blindgrasp_cosim.run(coupling="bus")``) give bit-identical recordings;
* the bus coupling is not the arrays coupling (the bus quantises q to encoder
  counts, p_fc to 10 um, the torques to duty): the differences over the 15 s
  paper run are measured, printed and bounded;
* the paper scenario (15 s) through both: object held, final task error, vs the
  arrays coupling.

The FMUs come from $FMU_DIR (default target/fmu, ``cargo xtask fmu``): missing,
the tests skip, under REQUIRE_FMUS=1 they fail.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_cosim import PAPER_CONTROLLER_PARAMETERS, Results, run  # noqa: E402
from conftest import runner_binary  # noqa: E402

#: The paper job's settings (`grasp-runner paper`): the proposed law, bonded
#: contacts (the paper's method), no joint-range check.
PAPER = dict(scenario="paper-sim", law="proposed", friction_enforced=False,
             controller_parameters=PAPER_CONTROLLER_PARAMETERS)
RUST_PAPER = ["--scenario", "paper-sim", "--law", "2", "--friction-enforced", "false",
              *[a for k, v in PAPER_CONTROLLER_PARAMETERS.items() for a in ("--set", f"{k}={v}")]]
M = 9  # joints of the paper hand


def rust_run(fmus, out: pathlib.Path, coupling: str, t_end: float, *extra) -> Results:
    p = subprocess.run([str(runner_binary()), "run", "--controller", fmus[0], "--plant", fmus[1],
                        "--coupling", coupling, "--t-end", str(t_end), "--out", str(out),
                        *RUST_PAPER, *extra], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    return Results.from_csv(out)


def identical(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Element-wise bit equality (NaN equal to NaN, +inf to +inf)."""
    return (a == b) | (np.isnan(a) & np.isnan(b))


def figures(r: Results) -> dict:
    """What the paper job reports of one run."""
    e = r["controller.task_error"]
    valid = r["plant.contact_valid"].astype(bool)
    pos = r["plant.object_position"]
    return dict(
        held=bool(valid[-1].all()),
        final_position_error_m=float(np.linalg.norm(e[-1, :3])),
        final_orientation_error_rad=float(np.linalg.norm(e[-1, 3:])),
        object_displacement_m=float(np.linalg.norm(pos[-1] - pos[0])),
        solver_nonzero_ticks=int(np.count_nonzero(r["controller.solver_status"])),
    )


def test_rust_and_fmpy_masters_give_the_same_bus_recording(fmus, tmp_path):
    """1.5 s of the paper scenario, ``--coupling bus``: every column, every row,
    bit for bit (the CSV's shortest round-trip text reads back exactly)."""
    rs = rust_run(fmus, tmp_path / "bus.csv", "bus", 1.5)
    py = run(*fmus, t_end=1.5, coupling="bus", **PAPER)
    assert rs.columns == py.columns
    assert rs.data.shape == py.data.shape == (501, len(py.columns))
    same = identical(rs.data, py.data)
    bad = np.argwhere(~same)
    assert bad.size == 0, (f"first difference at row {bad[0][0]}, column {rs.columns[bad[0][1]]}: "
                           f"{rs.data[tuple(bad[0])]!r} vs {py.data[tuple(bad[0])]!r}")
    # the bus was used: the controller answered every position set with torques
    frames = py["controller.bus_counters"]
    assert frames[-1].max() > 0
    duty = py["controller.bus_duty"]
    assert np.count_nonzero(duty[1:]) > 0
    # the recorded torque is the controller's held torque, and nonzero
    assert np.array_equal(py["controller.tau"], py["controller.tau_hold"])
    assert np.abs(py["controller.tau"][1:]).max() > 0.1


@pytest.fixture(scope="module")
def paper_pair(fmus, tmp_path_factory):
    """The 15 s paper run, arrays and bus, through the Rust master; the bus run
    also through fmpy."""
    d = tmp_path_factory.mktemp("bus15")
    arrays = rust_run(fmus, d / "arrays.csv", "arrays", 15.0)
    bus = rust_run(fmus, d / "bus.csv", "bus", 15.0)
    bus_py = run(*fmus, t_end=15.0, coupling="bus", **PAPER)
    return arrays, bus, bus_py


def test_bus_coupling_differs_from_arrays_by_the_bus_quantisation(paper_pair):
    """Not identical: the bus quantises q to encoder counts (0.005 deg), p_fc to
    10 um / length scale and tau to duty (1/1200 N m at the hand, x100 at the 10x
    hand). At t = 0 the torque differs only by what that input quantisation does
    through the law (no history yet): measured 4.7e-4 N m, bound 1e-2. From the
    second tick the derivative term of (12) amplifies the angle quantum by
    K_d / T_s (tests/hil/test_hil_e2e.py: 0.1-0.6 N m per tick on the 10x hand's
    levers), and the two closed loops drift apart: measured max |dtau| 3.8 N m
    (of 5.8 N m), the object at most 8.4 cm apart (after the unknown step at 6 s,
    whose transient is of that size in both runs), 6.8 mm at the end; the bounds
    are those with a margin (0.75 of the largest torque, 0.1 m, 1 cm)."""
    arrays, bus, _ = paper_pair
    assert arrays.columns == bus.columns
    assert arrays.data.shape == bus.data.shape
    ta, tb = arrays["controller.tau"], bus["controller.tau"]
    dtau = np.abs(ta - tb)
    pa, pb = arrays["plant.object_position"], bus["plant.object_position"]
    dpos = np.linalg.norm(pa - pb, axis=1)
    qa, qb = arrays["plant.object_orientation"], bus["plant.object_orientation"]
    dori = np.abs(qa - qb).max(axis=1)
    t = bus["time"]
    print(f"\nbus vs arrays, 15 s paper run: |dtau| at t = 0 {dtau[0].max():.3g} N m; max |dtau| = "
          f"{dtau.max():.4g} N m (at t = {t[dtau.max(axis=1).argmax()]:.3f} s, max |tau| = "
          f"{np.abs(ta).max():.3g}), mean |dtau| = {dtau.mean():.3g} N m; object position max "
          f"{dpos.max():.3g} m (at t = {t[dpos.argmax()]:.3f} s, final {dpos[-1]:.3g} m), "
          f"orientation max {dori.max():.3g}")
    assert not np.array_equal(ta, tb), "the bus changed nothing: it is not in the loop"
    assert 0.0 < dtau[0].max() < 1e-2, dtau[0]
    assert dtau.max() < 0.75 * np.abs(ta).max(), (dtau.max(), np.abs(ta).max())
    assert dpos.max() < 0.1, dpos.max()
    assert dpos[-1] < 1e-2, dpos[-1]


def test_paper_run_through_both_masters_bus_vs_arrays(paper_pair):
    """The paper scenario (15 s, the paper job's settings) over the bus: the Rust
    and fmpy masters agree bit for bit, the object is held as with the arrays,
    and the final task error is the arrays run's within the bus quantisation."""
    arrays, bus, bus_py = paper_pair
    assert np.all(identical(bus.data, bus_py.data)), "Rust and fmpy bus recordings differ"
    fa, fb = figures(arrays), figures(bus)
    print(f"\npaper run 15 s, arrays: {fa}\npaper run 15 s, bus:    {fb}")
    # measured: arrays 1.96 mm / 1.4e-4 rad, bus 3.77 mm / 8.5e-4 rad
    assert fa["held"] and fb["held"]
    assert fb["final_position_error_m"] < 5e-3 and fb["final_orientation_error_rad"] < 5e-3, fb
    assert fb["solver_nonzero_ticks"] == 0


def test_a_safe_stop_ends_the_run_in_both_masters_naming_the_reason(fmus, tmp_path):
    """The hand on another device id (plant ``bus_device_id`` = 1): the controller
    (device 0) sees no position set, its watchdog (5 periods) sends the safe stop
    and the run ends with an error naming ``bus_stop_reason``, in both masters,
    after the same rows."""
    from blindgrasp_cosim import BusStopped

    out = tmp_path / "wd.csv"
    p = subprocess.run([str(runner_binary()), "run", "--controller", fmus[0], "--plant", fmus[1],
                        "--coupling", "bus", "--t-end", "1", "--out", str(out),
                        "--plant-set", "bus_device_id=1"], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 1, p.stdout + p.stderr
    assert "the CAN bus terminal stopped" in p.stderr and "bus_stop_reason = 1 (watchdog" in p.stderr, p.stderr
    partial = Results.from_csv(tmp_path / "wd.csv.partial")
    with pytest.raises(BusStopped, match=r"bus_stop_reason = 1 \(watchdog") as e:
        run(*fmus, t_end=1.0, coupling="bus", plant_parameters={"bus_device_id": 1})
    assert e.value.reason == 1 and e.value.time == partial["time"][-1]
    assert partial["controller.bus_state"][-1] == 3
    assert len(partial) == 7  # t_0 .. t_6: the watchdog's 5 periods after the first instant, + 1


@pytest.mark.parametrize("args, message", [
    (["--coupling", "buss"], "coupling `buss`: expected `arrays` or `bus`"),
    (["--joint-map", "examples/hil/paper_sim_joint_map.toml"], "--joint-map is the bus coupling's"),
    (["--coupling", "bus", "--save-state", "out/never", "--at", "0.03"], "--save-state and --resume are not supported"),
])
def test_bus_options_refused_before_the_run(fmus, args, message):
    p = subprocess.run([str(runner_binary()), "run", "--controller", fmus[0], "--plant", fmus[1],
                        "--t-end", "0.1", "--out", "none", *args], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 1 and message in p.stderr, p.stderr
