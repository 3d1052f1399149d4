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
