"""Hand models behind the emulator: a small interface so the simple
joint-space model can later be swapped for the plant FMU run through fmpy
(an ``FmpyPlantModel`` implementing the same four methods)."""

from __future__ import annotations

import math
from typing import Protocol, Sequence

# home pose [deg] (plant/README.md): fingers (0, -10, 45, 45), thumb (60, 25, 15, 45)
HOME_DEG = [0, -10, 45, 45] * 3 + [60, 25, 15, 45]
LIMIT_RAD = math.radians(166.6)


class HandModel(Protocol):
    """What the emulator needs from a simulated hand (16 joints, bus order)."""

    def reset(self, q0: Sequence[float]) -> None: ...

    def step(self, tau: Sequence[float], dt: float) -> None:
        """Advance by ``dt`` seconds with joint torques ``tau`` [N m]."""

    def joint_angles(self) -> list[float]:
        """16 joint angles [rad]."""

    def contacts(self) -> list[tuple[tuple[float, float, float], bool]] | None:
        """Per finger: contact location p_fc in the fingertip frame [m] and
        whether there is contact; ``None`` when the model has no tactile
        sensor."""


class JointSpaceModel:
    """Independent joints: I q'' = tau - b q' (semi-implicit Euler, sub-stepped),
    angles clamped to the encoder range. No contacts: reports p_fc = 0,
    not valid, so the tactile frames still flow."""

    def __init__(self, inertia: float = 5e-4, damping: float = 0.02, substeps: int = 4):
        self.inertia = inertia
        self.damping = damping
        self.substeps = max(1, substeps)
        self.q = [math.radians(d) for d in HOME_DEG]
        self.qd = [0.0] * 16

    def reset(self, q0: Sequence[float]) -> None:
        self.q = list(q0)
        self.qd = [0.0] * 16

    def step(self, tau: Sequence[float], dt: float) -> None:
        h = dt / self.substeps
        for _ in range(self.substeps):
            for j in range(16):
                qdd = (tau[j] - self.damping * self.qd[j]) / self.inertia
                self.qd[j] += h * qdd
                self.q[j] += h * self.qd[j]
                if abs(self.q[j]) > LIMIT_RAD:
                    self.q[j] = math.copysign(LIMIT_RAD, self.q[j])
                    self.qd[j] = 0.0

    def joint_angles(self) -> list[float]:
        return list(self.q)

    def contacts(self):
        return [((0.0, 0.0, 0.0), False) for _ in range(4)]
