"""Ecos (``ecospy``, pinned in requirements.txt; needs Debian's libtbb12) runs
``BlindGraspPaper.ssp``: the FMI 2.0 controller and plant, SSP 1.0 connections
and the ``margin`` parameter set, 15 s at the sample period.

Ecos couples Jacobi-style (every component steps from the outputs of the last
communication point), so the plant integrates each period with the torque of
the previous tick: one period more delay than the project's own masters (see
tests/fmi2_pair.py). The paper's claim checked here is the margin study's: with
epsilon = 1.5 the box is held. The sets use the paper's method (bonded
contacts, ``friction_enforced = false``): a bonded contact neither slips nor
opens, so "held" means what the paper asks of the law, the required friction
beta stays below mu = 0.9 at every contact for the whole run."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from engines import fd1_captured, run_problems

ecospy = pytest.importorskip("ecospy", reason="ecospy is pinned in requirements.txt")  # noqa: F841

from ecospy import EcosLib, EcosSimulation, SimulationListener  # noqa: E402

# Ecos passes the FMUs' log lines (their refusals included) to its own log at
# debug level only: without this a refused parameter is invisible.
EcosLib.set_log_level("debug")

T_S = 0.003
T_END = 15.0
N = 3  # contacts
MU = 0.9  # paper-sim's friction coefficient


class Recorder(SimulationListener):
    def __init__(self, sim):
        super().__init__()
        self.sim = sim
        self.rows = []

    def post(self, info):
        s = self.sim
        self.rows.append(
            [info.time, s.get_integer("controller::tick_count"), s.get_integer("controller::solver_status")]
            + [float(s.get_bool(f"plant::contact_valid[{i}]")) for i in range(1, N + 1)]
            + [float(s.get_bool(f"plant::slipping[{i}]")) for i in range(1, N + 1)]
            + [s.get_real(f"plant::object_position[{i}]") for i in range(1, 4)]
            + [s.get_real(f"plant::required_friction[{i}]") for i in range(1, N + 1)]
        )


class EcosRunFailed(AssertionError):
    """An Ecos run in which an FMU refused something: Ecos itself carries on (its
    init returns true, its steps go on with a component in the error state), so
    the check is ours: the controller ticked every period and the plant moved."""


_fd1_captured = fd1_captured  # the engine's log (C++, on file descriptor 1)


def _fmu_errors(lines: list[str]) -> list[str]:
    return [ln for ln in lines if "fmi2Error" in ln or "fmi2Fatal" in ln]


def run_checked(sim, steps: int, step_size: float, parameter_set: str | None = None):
    """init (with `parameter_set`) and `steps` steps of `sim`, then the checks Ecos
    does not make: the controller ticked once per sample period, the plant's
    joints moved, no FMU logged an error. Raises EcosRunFailed naming the FMUs'
    error lines (the first ones: the cause). Returns the wall time of the steps
    and the object's position after init."""
    with _fd1_captured() as log:
        ok = sim.init(parameter_set=parameter_set)
        start = np.array([sim.get_real(f"plant::object_position[{i}]") for i in range(1, 4)])
        q0 = [sim.get_real(f"plant::q[{j}]") for j in range(1, 10)]
        t0 = time.perf_counter()
        sim.step(steps)
        wall = time.perf_counter() - t0
        ticks = sim.get_integer("controller::tick_count")
        q1 = [sim.get_real(f"plant::q[{j}]") for j in range(1, 10)]
    for ln in log:
        print(ln)
    errors = _fmu_errors(log)
    why = [] if ok else ["Ecos could not initialise"]
    why += run_problems(ticks, steps, step_size, T_S, q0, q1, errors)
    if why:
        raise EcosRunFailed("; ".join(why) + "".join(f"\n  {e}" for e in errors[:5]))
    return wall, start


def _ecos(fmu_dir: Path, step_size: float):
    ssp = fmu_dir / "BlindGraspPaper.ssp"
    if not ssp.is_file():
        pytest.fail(f"{ssp} is missing: run `cargo xtask fmu`")
    sim = EcosSimulation(ssp_path=str(ssp), step_size=step_size)
    rec = Recorder(sim)
    sim.add_listener("recorder", rec)
    # step_until(15.0) stops one step short (time sums): a step count
    wall, start = run_checked(sim, int(round(T_END / step_size)), step_size, parameter_set="margin")
    applied = {
        "epsilon": sim.get_real("controller::epsilon"),
        "joint_limit_tolerance": sim.get_real("controller::joint_limit_tolerance"),
        "friction_enforced": sim.get_bool("plant::friction_enforced"),
        "start": start,
    }
    sim.terminate()
    print(f"Ecos, BlindGraspPaper.ssp, margin set, {T_END} s at {step_size} s: wall {wall:.2f} s")
    return np.array(rec.rows), applied, wall


@pytest.fixture(scope="module")
def ecos_run(fmu_dir: Path):
    return _ecos(fmu_dir, T_S)


def test_margin_parameter_set_is_applied(ecos_run):
    _, applied, _ = ecos_run
    assert applied["epsilon"] == 1.5
    assert applied["joint_limit_tolerance"] == -1.0
    assert applied["friction_enforced"] is False


def test_controller_ticks_every_period(ecos_run):
    rows, _, _ = ecos_run
    n = int(round(T_END / T_S))
    assert len(rows) == n
    ticks = rows[:, 1]
    # after the step from t_k the tick at t_k has run: k + 1 ticks
    assert np.array_equal(ticks, np.arange(1, n + 1)), ticks[:10]
    assert np.allclose(rows[:, 0], T_S * np.arange(1, n + 1), atol=1e-9)


def test_ecos_is_the_jacobi_coupling(ecos_run):
    """Ecos's fixed-step algorithm is the Jacobi order of tests/fmi2_pair.py: the
    same numbers bit for bit (first 3 s; Ecos records after the step from t_k,
    so its row k is the FMI 2 master's row k + 1)."""
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from fmi2_pair import run_pair

    rows, _, _ = ecos_run
    d = Path(__file__).resolve().parent.parent / "target" / "fmu"
    import os

    d = Path(os.environ.get("FMU_DIR", d))
    jac = run_pair(d / "fmi2" / "BlindGraspController.fmu", d / "fmi2" / "HandObjectPlant.fmu", t_end=3.0,
                   order="jacobi", controller_parameters={"joint_limit_tolerance": -1.0, "epsilon": 1.5})
    n = len(jac["time"]) - 1
    a, b = rows[:n, 6 + 2 * N:6 + 3 * N], jac["plant.required_friction"][1:n + 1]
    fin = np.isfinite(a) & np.isfinite(b)
    assert np.array_equal(np.isfinite(a), np.isfinite(b))
    rel = np.max(np.abs(a[fin] - b[fin]) / np.maximum(np.abs(b[fin]), 1e-12))
    pa, pb = rows[:n, 3 + 2 * N:6 + 2 * N], jac["plant.object_position"][1:n + 1]
    dp = np.max(np.abs(pa - pb))
    print(f"Ecos vs the FMI 2 Jacobi master, 3 s: max rel beta diff {rel:.2e}, max position diff {dp:.2e} m")
    # Ecos passes t_k as a running sum, the FMI 2 master as k * T_s: last-bit
    # differences in the plant's time only
    assert rel < 1e-9 and dp < 1e-12


@pytest.mark.xfail(strict=True, reason=(
    "Ecos couples Jacobi: the plant integrates each period with the torque of the previous "
    "tick (one T_s = 3 ms more delay than the clocked pair). With that delay the margin run "
    "(epsilon = 1.5) needs more friction than mu = 0.9 at 196 / 222 / 196 of 5000 samples, up to "
    "t = 14.31 s, and contacts open; the same FMUs coupled Gauss-Seidel keep max beta at "
    "0.43 / 0.60 / 0.36 (tests/test_fmi2.py is bit-identical to the clocked FMI 3 pair)."))
def test_plant_holds_the_box(ecos_run):
    rows, applied, _ = ecos_run
    last = rows[:, 0] >= T_END - 5.0
    valid = rows[last, 3:3 + N]
    slipping = rows[last, 3 + N:3 + 2 * N]
    assert np.all(valid == 1.0), "a contact opened in the last 5 s"
    assert np.all(slipping == 0.0), "a contact slipped in the last 5 s"
    disp = np.linalg.norm(rows[-1, 3 + 2 * N:6 + 2 * N] - applied["start"])
    beta = rows[:, 6 + 2 * N:6 + 3 * N]
    print(f"Ecos margin: object displacement at 15 s {disp * 1e3:.2f} mm, max beta {np.max(beta, axis=0)}")
    assert np.all(np.isfinite(rows[:, 3 + 2 * N:6 + 2 * N]))
    assert np.all(np.isfinite(beta))
    # stricter than the slip metric (β > μ (1 + δ), δ = 1e-3; slip.rs above_mu): a held
    # margin run stays far inside the cone (max β 0.60 at μ = 0.9)
    assert np.max(beta) < MU, f"beta reaches {np.max(beta, axis=0)} (mu = {MU})"


def test_at_half_the_sample_period_the_plant_holds_the_box(fmu_dir):
    """Jacobi coupling at h = T_s/2 halves the extra delay. Then β stays below μ
    (0.42 / 0.60 / 0.36 measured, the Gauss–Seidel figures) at every sample, the
    first one included: Ecos sets the controller's inputs from the plant's initial
    outputs in Initialization Mode, and the FMI 2 controller's outputs after
    fmi2ExitInitializationMode preview its tick at t = 0 from them, so the plant's
    first step already has that tick's torque (before this preview, that step ran
    with the start value tau = 0 and the bonded contacts pulled, β = ∞)."""
    rows, applied, _ = _ecos(fmu_dir, T_S / 2)
    n = int(round(T_END / (T_S / 2)))
    assert len(rows) == n
    # a tick every other step: after the step from t_j, ceil((j + 1) / 2) ticks
    assert np.array_equal(rows[:, 1], (np.arange(n) + 2) // 2), rows[:6, 1]
    assert np.all(rows[:, 2] == 0), np.unique(rows[:, 2])
    beta = rows[:, 6 + 2 * N:6 + 3 * N]
    assert np.all(np.isfinite(beta)), "a contact in tension"
    disp = np.linalg.norm(rows[-1, 3 + 2 * N:6 + 2 * N] - applied["start"])
    print(f"Ecos at T_s/2: max beta {np.max(beta, axis=0)}, object displacement {disp * 1e3:.2f} mm")
    # stricter than the slip metric (β > μ (1 + δ), δ = 1e-3; slip.rs above_mu): a held
    # margin run stays far inside the cone (max β 0.60 at μ = 0.9)
    assert np.max(beta) < MU, f"beta reaches {np.max(beta, axis=0)} (mu = {MU})"
    valid = rows[:, 3:3 + N]
    assert np.all(valid == 1.0), "a contact opened"
    assert np.all(rows[:, 3 + N:3 + 2 * N] == 0.0), "a contact slipped"


def _refused(fmu_dir: Path, setup) -> str:
    """The EcosRunFailed message of a short run after `setup(sim)`."""
    sim = EcosSimulation(ssp_path=str(fmu_dir / "BlindGraspPaper.ssp"), step_size=T_S)
    setup(sim)
    with pytest.raises(EcosRunFailed) as e:
        run_checked(sim, 10, T_S)
    sim.terminate()
    return str(e.value)


def test_a_refused_controller_parameter_fails_the_run_visibly(fmu_dir):
    """epsilon = -1: the controller refuses it at fmi2ExitInitializationMode; Ecos
    initialises anyway and steps a controller in the error state (no ticks). The
    checked run fails, naming the parameter from the FMU's log."""
    msg = _refused(fmu_dir, lambda s: s.set_real("controller::epsilon", -1.0))
    assert "ticked 0 times" in msg, msg
    assert "epsilon" in msg, msg


def test_a_plant_scenario_that_is_not_a_scenario_fails_the_run_visibly(fmu_dir, tmp_path):
    bad = tmp_path / "not-a-scenario.toml"
    bad.write_text("this is = not [ a scenario\n")
    msg = _refused(fmu_dir, lambda s: s.set_string("plant::scenario", str(bad)))
    assert "did not move" in msg, msg
    assert "not-a-scenario.toml" in msg, msg


def test_unknown_names_are_refused_by_ecos(fmu_dir):
    sim = EcosSimulation(ssp_path=str(fmu_dir / "BlindGraspPaper.ssp"), step_size=T_S)
    with pytest.raises(Exception, match="no_such"):
        sim.set_real("controller::no_such", 1.0)
    with pytest.raises(Exception, match="no_such"):
        sim.set_real("no_such::epsilon", 1.0)
