"""What the tests of the C++ co-simulation engines in the test's process (Ecos,
libcosim) share: their log caught from file descriptor 1 (their FMU log lines,
refusals included, go there, not through Python's ``sys.stdout``), and the
checks of a run that the engines do not make themselves."""

from __future__ import annotations

import contextlib
import math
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


def run_problems(ticks: int, steps: int, step_size: float, sample_period: float,
                 q0, q1, errors: list[str]) -> list[str]:
    """What is wrong with an engine's run of `steps` steps of `step_size`: the
    controller did not tick once per `sample_period`, the plant's joints did not
    move (`q0` before, `q1` after), an FMU logged an error. Empty when sound."""
    why = []
    expected = int(math.ceil(steps * step_size / sample_period - 1e-9))
    if ticks != expected:
        why.append(f"the controller ticked {ticks} times in {steps} steps of {step_size} s, not {expected}")
    if q1 == q0:
        why.append("the plant's joints did not move")
    if errors:
        why.append(f"{len(errors)} FMU error line(s)")
    return why
