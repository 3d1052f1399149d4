"""Shared pytest fixtures: where the packaged FMUs are.

The FMUs are written by ``cargo xtask fmu`` (``scripts/test.sh`` runs it
before pytest). Their directory is, in this order:

1. ``$FMU_DIR``;
2. ``$CARGO_TARGET_DIR/fmu`` (relative paths from the current directory,
   as cargo takes them);
3. ``<repo>/target/fmu``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent


def locate_fmu_dir() -> Path:
    """The directory holding the packaged ``<modelIdentifier>.fmu`` files."""
    if os.environ.get("FMU_DIR"):
        return Path(os.environ["FMU_DIR"]).resolve()
    if os.environ.get("CARGO_TARGET_DIR"):
        return (Path(os.environ["CARGO_TARGET_DIR"]) / "fmu").resolve()
    return REPO_ROOT / "target" / "fmu"


def packaged_fmus() -> list[Path]:
    """Every ``.fmu`` in the FMU directory, sorted (empty if none)."""
    d = locate_fmu_dir()
    return sorted(d.glob("*.fmu")) if d.is_dir() else []


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO_ROOT


@pytest.fixture(scope="session")
def fmu_dir() -> Path:
    """The FMU directory; fails if it does not exist."""
    d = locate_fmu_dir()
    if not d.is_dir():
        pytest.fail(f"FMU directory {d} does not exist: run `cargo xtask fmu` first")
    return d


@pytest.fixture(scope="session")
def fmu_path(fmu_dir: Path):
    """``fmu_path("ClockedGain")`` is the path of ``ClockedGain.fmu``; fails
    with a clear message if it has not been packaged."""

    def find(model_identifier: str) -> Path:
        p = fmu_dir / f"{model_identifier}.fmu"
        if not p.is_file():
            pytest.fail(f"{p} is missing: run `cargo xtask fmu`")
        return p

    return find


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    """A test taking a ``packaged_fmu`` argument runs once per ``.fmu``."""
    if "packaged_fmu" in metafunc.fixturenames:
        fmus = packaged_fmus()
        metafunc.parametrize("packaged_fmu", fmus, ids=[p.stem for p in fmus])


@pytest.fixture(scope="module")
def fmus():
    """``(controller, plant)`` paths of the packaged FMI 3.0 pair (strings); skips
    when they are missing, fails instead under ``REQUIRE_FMUS=1``."""
    d = locate_fmu_dir()
    ctrl, plant = d / "BlindGraspController.fmu", d / "HandObjectPlant.fmu"
    if not (ctrl.is_file() and plant.is_file()):
        msg = f"FMUs not found in {d}: build them with `cargo xtask fmu`"
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg)
        pytest.skip(msg)
    return str(ctrl), str(plant)


def runner_binary() -> Path:
    """The Rust runner: $GRASP_RUNNER, else target/{release,debug}/grasp-runner,
    else built with cargo (release)."""
    import shutil
    import subprocess

    if os.environ.get("GRASP_RUNNER"):
        return Path(os.environ["GRASP_RUNNER"])
    tdir = Path(os.environ.get("CARGO_TARGET_DIR", REPO_ROOT / "target"))
    for prof in ("release", "debug"):
        p = tdir / prof / "grasp-runner"
        if p.is_file():
            return p
    cargo = shutil.which("cargo")
    assert cargo, "neither a grasp-runner binary nor cargo found (set GRASP_RUNNER)"
    subprocess.run([cargo, "build", "--release", "-q", "-p", "grasp-runner"], cwd=REPO_ROOT,
                   check=True)
    return tdir / "release" / "grasp-runner"



@pytest.fixture(autouse=True)
def _campaign_worker_files(tmp_path, monkeypatch):
    """Each test's campaign workers (LocalCluster processes inherit the environment) get
    a cache of their own and log their executions (start/done lines) to
    ``tmp_path/worker-executions.log``: the client's output directory is never theirs."""
    monkeypatch.setenv("BLINDGRASP_WORKER_CACHE", str(tmp_path / "worker-cache"))
    monkeypatch.setenv("BLINDGRASP_EXECUTION_LOG", str(tmp_path / "worker-executions.log"))
