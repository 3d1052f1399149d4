"""What a C++ engine in the test's process (Ecos, libcosim) writes to file
descriptor 1, caught into a list of lines: their FMU log lines (refusals
included) go there, not through Python's ``sys.stdout``."""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile


@contextlib.contextmanager
def fd1_captured():
    """The lines written to file descriptor 1 inside the block, in a list
    filled when the block ends."""
    lines: list[str] = []
    sys.stdout.flush()
    with tempfile.TemporaryFile(mode="w+b") as f:
        saved = os.dup(1)
        os.dup2(f.fileno(), 1)
        try:
            yield lines
        finally:
            os.dup2(saved, 1)
            os.close(saved)
            f.seek(0)
            lines.extend(f.read().decode("utf-8", "replace").splitlines())
