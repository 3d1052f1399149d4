"""libcosim (Open Simulation Platform; ``libcosimpy``, pinned in requirements.txt,
the C library inside its wheel) runs the SSP packages of ``cargo xtask fmu``: the
FMI 2.0 controller and plant, SSP 1.0 connections and one parameter set.

libcosim cannot select a parameter set by name: it applies the first
``<ssd:ParameterBinding>`` of each component. So ``BlindGraspPaper.ssp`` lists
the default set ``paper`` first, and ``BlindGraspPaper-<set>.ssp`` holds only
``<set>`` (xtask/src/ssp.rs). libcosim ignores FMI 2.0 Enumeration variables
("FMI 2.0 Enumeration variable type not supported"); the FMI 2.0 controller has
the Integer forms ``law_code``, ``friction_cone_code`` and ``cost_code`` of its
enumerations, the same parameters, and the sets set them.

libcosim's fixed-step algorithm couples Jacobi (every component steps from the
outputs of the last communication point), like Ecos: at h = T_s its numbers are
those of tests/fmi2_pair.py in Jacobi order and of Ecos, one period more delay
than the project's masters, and the margin run needs more friction than mu at
about 200 of 5000 samples per contact (a strict expected failure, as in
tests/test_ecos.py). At h = T_s/2 the margin set holds the box: the required
friction beta stays below mu = 0.9 at every contact the whole run (the paper's
claim for the margin study; the sets use the paper's bonded contacts, which
neither slip nor open, so beta is what "held" means)."""

from __future__ import annotations

import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from engines import fd1_captured, run_problems

try:
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
except ImportError as e:  # the test command has it: fail, never skip
    _IMPORT_ERROR: ImportError | None = e
else:
    _IMPORT_ERROR = None
    # the FMUs' log lines (their refusals included) reach libcosim's log at
    # warning level and above
    log_output_level(CosimLogLevel.WARNING)

T_S = 0.003
T_END = 15.0
N = 3  # contacts
MU = 0.9  # paper-sim's friction coefficient
MARGIN_EPSILON = 1.5  # xtask/src/ssp.rs MARGIN_EPSILON


@pytest.fixture(scope="module", autouse=True)
def libcosim_installed():
    if _IMPORT_ERROR is not None:
        pytest.fail(
            f"libcosimpy is not importable ({_IMPORT_ERROR}): it is pinned in requirements.txt "
            "(libcosimpy==0.0.6); install it into the test environment"
        )


def _ssp(fmu_dir: Path, name: str) -> Path:
    p = fmu_dir / name
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `cargo xtask fmu`")
    return p


_fd1_captured = fd1_captured  # the engine's log (C++, on file descriptor 1)


class LibcosimRunFailed(AssertionError):
    """A libcosim run that failed or in which an FMU refused something."""


SERIES_REAL = {
    "plant": [f"object_position[{i}]" for i in range(1, 4)] + [f"required_friction[{i}]" for i in range(1, N + 1)],
}
SERIES_INT = {"controller": ["tick_count", "solver_status"]}
SERIES_BOOL = {"plant": [f"contact_valid[{i}]" for i in range(1, N + 1)] + [f"slipping[{i}]" for i in range(1, N + 1)]}
APPLIED = {
    ("controller", "epsilon"): "real",
    ("controller", "joint_limit_tolerance"): "real",
    ("controller", "law_code"): "integer",
    ("controller", "friction_cone_code"): "integer",
    ("controller", "cost_code"): "integer",
    ("plant", "friction_enforced"): "boolean",
    ("plant", "scenario"): "string",
}


class Run:
    """One libcosim execution of an SSP package: the components' variables by
    name, a last-value observer for reading them."""

    def __init__(self, ssp: Path, step_size: float):
        self.h = step_size
        with _fd1_captured() as log:
            self.ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step_size * 1e9)))
        self.log = log
        self.obs = CosimObserver.create_last_value()
        self.ex.add_observer(self.obs)
        self.index = {n: self.ex.slave_index_from_instance_name(n) for n in ("controller", "plant")}
        if None in self.index.values():
            raise LibcosimRunFailed(f"components of {ssp.name}: {self.index}")
        self.vr = {
            n: {v.name.decode(): v.reference for v in self.ex.slave_variables(i)} for n, i in self.index.items()
        }

    def get(self, component: str, names: list[str], kind: str) -> list:
        f = {
            "real": self.obs.last_real_values,
            "integer": self.obs.last_integer_values,
            "boolean": self.obs.last_boolean_values,
            "string": self.obs.last_string_values,
        }[kind]
        return f(self.index[component], [self.vr[component][n] for n in names])

    def step(self, steps: int) -> tuple[np.ndarray, float]:
        """`steps` steps, the series recorded after each: columns time, then
        SERIES_INT, SERIES_BOOL, SERIES_REAL in that order. Returns the rows and
        the wall time of the steps (the reads included)."""
        rows = []
        with _fd1_captured() as log:
            t0 = time.perf_counter()
            for _ in range(steps):
                if not self.ex.step(1):
                    break
                row = [self.ex.status().current_time * 1e-9]
                for kind, table in (("integer", SERIES_INT), ("boolean", SERIES_BOOL), ("real", SERIES_REAL)):
                    for comp, names in table.items():
                        row += [float(x) for x in self.get(comp, names, kind)]
                rows.append(row)
            wall = time.perf_counter() - t0
        self.log += log
        return np.array(rows), wall

    def applied(self) -> dict[str, object]:
        out = {}
        for (comp, name), kind in APPLIED.items():
            (out[name],) = self.get(comp, [name], kind)
            if isinstance(out[name], bytes):
                out[name] = out[name].decode()
        return out


def _errors(lines: list[str]) -> list[str]:
    return [ln for ln in lines if "status=error" in ln or "status=fatal" in ln or "[error]" in ln]


def run_checked(ssp: Path, step_size: float, t_end: float):
    """A run of `ssp` at `step_size` for `t_end`, then the checks libcosim does not
    make: every step succeeded, the controller ticked once per sample period, the
    plant's joints moved, no FMU logged an error. Returns (rows, applied
    parameters, object position after the first step, wall time)."""
    r = Run(ssp, step_size)
    steps = int(round(t_end / step_size))
    q = [f"q[{j}]" for j in range(1, 10)]
    rows, wall = r.step(1)
    q0 = r.get("plant", q, "real")
    more, wall_more = r.step(steps - 1)
    rows = np.vstack([rows, more]) if len(more) else rows
    q1 = r.get("plant", q, "real")
    applied = r.applied()
    for ln in r.log:
        print(ln)
    errors = _errors(r.log)
    why = []
    if len(rows) != steps:
        why.append(f"libcosim stopped after {len(rows)} of {steps} steps: {r.ex.status()}")
    ticks = int(rows[-1, 1]) if len(rows) else 0
    why += run_problems(ticks, steps, step_size, T_S, q0, q1, errors)
    if why:
        raise LibcosimRunFailed("; ".join(why) + "".join(f"\n  {e}" for e in errors[:5]))
    print(f"libcosim, {ssp.name}, {t_end} s at {step_size} s: wall {wall + wall_more:.2f} s")
    return rows, applied, rows[0, 9:12], wall + wall_more


# columns of the rows: time, tick_count, solver_status, contact_valid[1..3],
# slipping[1..3], object_position[1..3], required_friction[1..3]
TICKS, STATUS = 1, 2
VALID = slice(3, 3 + N)
SLIPPING = slice(3 + N, 3 + 2 * N)
POSITION = slice(3 + 2 * N, 6 + 2 * N)
BETA = slice(6 + 2 * N, 6 + 3 * N)


def _start_epsilon(fmu_dir: Path) -> float:
    """epsilon's start value in the FMI 2.0 controller (Table I)."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu_dir / "fmi2" / "BlindGraspController.fmu"))
    (v,) = [v for v in md.modelVariables if v.name == "epsilon"]
    return float(v.start)


@pytest.fixture(scope="module")
def margin_half_period(fmu_dir: Path):
    return run_checked(_ssp(fmu_dir, "BlindGraspPaper-margin.ssp"), T_S / 2, T_END)


@pytest.fixture(scope="module")
def margin_sample_period(fmu_dir: Path):
    return run_checked(_ssp(fmu_dir, "BlindGraspPaper-margin.ssp"), T_S, T_END)


def test_the_margin_package_applies_the_margin_set(margin_half_period):
    _, applied, _, _ = margin_half_period
    assert applied["epsilon"] == MARGIN_EPSILON
    assert applied["joint_limit_tolerance"] == -1.0
    # the Integer forms of the enumerations: proposed, pyramid, torque
    assert (applied["law_code"], applied["friction_cone_code"], applied["cost_code"]) == (2, 0, 0)
    assert applied["friction_enforced"] is False
    assert applied["scenario"] == "paper-sim"


def test_the_default_package_applies_the_paper_set(fmu_dir: Path):
    """BlindGraspPaper.ssp binds paper and margin, paper first: libcosim, which
    takes the first binding, runs the default set (Table I's epsilon)."""
    rows, applied, _, _ = run_checked(_ssp(fmu_dir, "BlindGraspPaper.ssp"), T_S, 0.03)
    eps = _start_epsilon(fmu_dir)
    assert eps != MARGIN_EPSILON
    assert applied["epsilon"] == eps
    assert applied["joint_limit_tolerance"] == -1.0
    assert applied["friction_enforced"] is False
    rows_p, applied_p, _, _ = run_checked(_ssp(fmu_dir, "BlindGraspPaper-paper.ssp"), T_S, 0.03)
    assert applied_p == applied
    assert np.array_equal(rows_p, rows, equal_nan=True)


def test_an_integer_form_in_a_set_reaches_the_controller(fmu_dir: Path, tmp_path: Path):
    """The margin package with the set's law_code changed to 0 (conventional_centroid)
    and cost_code to 1: libcosim applies the Integer forms (it ignores the
    Enumerations `law` and `cost` themselves), the controller reads them back, and the
    run is not the margin run's."""
    src = _ssp(fmu_dir, "BlindGraspPaper-margin.ssp")
    dst = tmp_path / "BlindGraspPaper-margin-law0.ssp"
    entry = "resources/controller_margin.ssv"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == entry:
                text = data.decode()
                for name, old, new in (("law_code", "2", "0"), ("cost_code", "0", "1")):
                    before = f'<ssv:Parameter name="{name}"><ssv:Integer value="{old}"/></ssv:Parameter>'
                    assert before in text, f"{name} = {old} is not in {entry}"
                    text = text.replace(before, before.replace(f'"{old}"', f'"{new}"'))
                data = text.encode()
            zout.writestr(item, data)
    rows, applied, _, _ = run_checked(dst, T_S, 0.3)
    assert (applied["law_code"], applied["cost_code"]) == (0, 1)
    assert applied["epsilon"] == MARGIN_EPSILON
    ref, _, _, _ = run_checked(src, T_S, 0.3)
    assert not np.array_equal(rows[:, BETA], ref[:, BETA], equal_nan=True), "law_code changed nothing"


def test_controller_ticks_every_period(margin_half_period):
    rows, _, _, _ = margin_half_period
    n = int(round(T_END / (T_S / 2)))
    assert len(rows) == n
    # a tick every other step: after the step from t_j, ceil((j + 1) / 2) ticks
    assert np.array_equal(rows[:, TICKS], (np.arange(n) + 2) // 2), rows[:6, TICKS]
    assert np.allclose(rows[:, 0], T_S / 2 * np.arange(1, n + 1), atol=1e-9)
    assert np.all(rows[:, STATUS] == 0), np.unique(rows[:, STATUS])


def test_at_half_the_sample_period_the_plant_holds_the_box(margin_half_period):
    rows, _, start, wall = margin_half_period
    beta = rows[:, BETA]
    assert np.all(np.isfinite(rows[:, POSITION]))
    assert np.all(np.isfinite(beta)), "a contact in tension"
    disp = np.linalg.norm(rows[-1, POSITION] - start)
    print(f"libcosim margin at T_s/2: max beta {np.max(beta, axis=0)}, "
          f"object displacement {disp * 1e3:.2f} mm, wall {wall:.2f} s")
    # stricter than the slip metric (β > μ (1 + δ), δ = 1e-3; slip.rs above_mu): a held
    # margin run stays far inside the cone (max β 0.60 at μ = 0.9)
    assert np.max(beta) < MU, f"beta reaches {np.max(beta, axis=0)} (mu = {MU})"
    assert np.all(rows[:, VALID] == 1.0), "a contact opened"
    assert np.all(rows[:, SLIPPING] == 0.0), "a contact slipped"


def test_libcosim_is_the_jacobi_coupling(margin_sample_period, fmu_dir: Path):
    """libcosim's fixed-step algorithm at h = T_s is the Jacobi order of
    tests/fmi2_pair.py (and Ecos's): the same numbers (first 3 s; libcosim's row
    k is after the step from t_k, the FMI 2 master's row k + 1)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from fmi2_pair import run_pair

    rows, _, _, _ = margin_sample_period
    ticks = rows[:, TICKS]
    n = int(round(T_END / T_S))
    assert np.array_equal(ticks, np.arange(1, n + 1)), ticks[:10]
    jac = run_pair(fmu_dir / "fmi2" / "BlindGraspController.fmu", fmu_dir / "fmi2" / "HandObjectPlant.fmu",
                   t_end=3.0, order="jacobi",
                   controller_parameters={"joint_limit_tolerance": -1.0, "epsilon": MARGIN_EPSILON})
    m = len(jac["time"]) - 1
    a, b = rows[:m, BETA], jac["plant.required_friction"][1:m + 1]
    assert np.array_equal(np.isfinite(a), np.isfinite(b))
    fin = np.isfinite(a) & np.isfinite(b)
    rel = np.max(np.abs(a[fin] - b[fin]) / np.maximum(np.abs(b[fin]), 1e-12))
    dp = np.max(np.abs(rows[:m, POSITION] - jac["plant.object_position"][1:m + 1]))
    print(f"libcosim vs the FMI 2 Jacobi master, 3 s: max rel beta diff {rel:.2e}, max position diff {dp:.2e} m")
    # libcosim passes t_k as an integer count of nanoseconds, the FMI 2 master as
    # k * T_s: last-bit differences in the plant's time only
    assert rel < 1e-9 and dp < 1e-12


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "libcosim couples Jacobi, like Ecos: the plant integrates each period with the torque of the "
    "previous tick (one T_s = 3 ms more delay than the clocked pair). With that delay the margin run "
    "needs more friction than mu = 0.9 at 196 / 222 / 196 of 5000 samples and contacts go into "
    "tension (tests/test_ecos.py, the same numbers); at T_s/2 it holds."))
def test_at_the_sample_period_the_plant_holds_the_box(margin_sample_period):
    rows, _, _, _ = margin_sample_period
    beta = rows[:, BETA]
    print(f"libcosim margin at T_s: max beta {np.max(beta, axis=0)}, "
          f"samples with beta >= mu: {np.sum(~(beta < MU), axis=0)}")
    assert np.all(np.isfinite(beta)), "a contact in tension"
    # stricter than the slip metric (β > μ (1 + δ), δ = 1e-3; slip.rs above_mu): a held
    # margin run stays far inside the cone (max β 0.60 at μ = 0.9)
    assert np.max(beta) < MU, f"beta reaches {np.max(beta, axis=0)} (mu = {MU})"


def test_a_refused_parameter_fails_the_run_visibly(fmu_dir: Path, tmp_path: Path):
    """A set with epsilon = -1: the controller refuses it at
    fmi2ExitInitializationMode, and libcosim ends the process (its cosim::error
    is thrown where nothing catches it: std::terminate, SIGABRT) with the FMU's
    message, which names the parameter. Run in a child process."""
    import signal
    import subprocess

    src = _ssp(fmu_dir, "BlindGraspPaper-margin.ssp")
    dst = tmp_path / "bad-epsilon.ssp"
    entry = "resources/controller_margin.ssv"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == entry:
                before = b'<ssv:Parameter name="epsilon"><ssv:Real value="1.5"/></ssv:Parameter>'
                assert before in data
                data = data.replace(before, before.replace(b'"1.5"', b'"-1"'))
            zout.writestr(item, data)
    code = (
        "import sys\n"
        "from libcosimpy.CosimExecution import CosimExecution\n"
        f"ex = CosimExecution.from_ssp_file({str(dst)!r}, step_size=3000000)\n"
        "ok = ex.step(10)\n"
        "print('stepped', ok)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    out = p.stdout + p.stderr
    print(out[-2000:])
    assert "stepped True" not in out
    assert p.returncode == -signal.SIGABRT, (p.returncode, out[-2000:])
    assert "invalid parameter `epsilon`" in out, out[-2000:]
