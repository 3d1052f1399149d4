"""Locate (building if needed) the ``allegro-frames`` binary of the
``allegro-can`` crate. ``ALLEGRO_FRAMES`` overrides the path; otherwise it is
built with cargo into ``$CARGO_TARGET_DIR`` (default ``<repo>/target``)."""

from __future__ import annotations

import os
import subprocess
from functools import lru_cache
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


@lru_cache(maxsize=1)
def allegro_frames() -> str:
    explicit = os.environ.get("ALLEGRO_FRAMES")
    if explicit:
        return explicit
    subprocess.run(
        ["cargo", "build", "-q", "-p", "allegro-can", "--bin", "allegro-frames"],
        cwd=REPO,
        check=True,
    )
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    exe = target / "debug" / "allegro-frames"
    if not exe.exists():
        raise FileNotFoundError(exe)
    return str(exe)


_port = [0]


def unique_port() -> int:
    """A UDP port for one test's private bus (pid-based, so parallel runs of
    the suite do not hear each other)."""
    _port[0] += 1
    return 20000 + (os.getpid() % 4000) * 8 + _port[0] % 8


@lru_cache(maxsize=1)
def grasp_runner() -> str:
    """The ``grasp-runner`` binary (``GRASP_RUNNER`` overrides; otherwise built
    with cargo into ``$CARGO_TARGET_DIR``, default ``<repo>/target``)."""
    explicit = os.environ.get("GRASP_RUNNER")
    if explicit:
        return explicit
    subprocess.run(
        ["cargo", "build", "-q", "-p", "grasp-runner", "--bin", "grasp-runner"],
        cwd=REPO,
        check=True,
    )
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    exe = target / "debug" / "grasp-runner"
    if not exe.exists():
        raise FileNotFoundError(exe)
    return str(exe)


def find_fmu(model_identifier: str) -> Path | None:
    """``<id>.fmu`` from ``$FMU_DIR``, ``$CARGO_TARGET_DIR/fmu`` or
    ``<repo>/target/fmu`` (the runner's tests search the same places)."""
    dirs = []
    if os.environ.get("FMU_DIR"):
        dirs.append(Path(os.environ["FMU_DIR"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        dirs.append(Path(os.environ["CARGO_TARGET_DIR"]) / "fmu")
    dirs.append(REPO / "target" / "fmu")
    for d in dirs:
        p = d / f"{model_identifier}.fmu"
        if p.is_file():
            return p
    return None
