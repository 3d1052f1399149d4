"""The emulator's hand model backed by the ``HandObjectPlant`` FMU (fmpy).

Implements the emulator's model interface (``reset``, ``step``,
``joint_angles``, ``contacts``; see ``hand_model.HandModel``) by stepping the
plant FMU with the torques received on the bus:

* the 16 bus torques are mapped back onto the FMU's m joints with the same
  joint-mapping file the runner uses (``examples/hil/*.toml``, ``fmu_joints``)
  and multiplied by ``scale.torque`` (the bus carries real-Allegro torques,
  the paper's hand is 10x longer, so its torques are 10x larger);
* the 16 angles reported are the plant's m joint angles at their hand joints
  and the locked joints at their locked angles from the file (the plant holds
  them rigidly at the same angles);
* the tactile contacts are the plant's ``p_fc`` / ``contact_valid`` for the
  fingers in ``fmu_contacts``, divided by ``scale.length`` so they fit the
  project's tactile frame (+-0.327 m, 10 um); unmapped fingers report
  no contact.

Angles are the same on the bus and in the model (lengths do not change
angles), which is what makes the 10x paper hand usable behind a bus built
for the real one.

The plant FMU is stepped with the period the host asked for (SET_PERIOD), so
hand time = cycles x period whatever the wall clock did.
"""

from __future__ import annotations

import math
import sys
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))
from blindgrasp_cosim.fmu import Fmu3  # noqa: E402

TACTILE_LIMIT_M = 0.32767


def load_joint_map(path) -> dict:
    """The parts of a joint-mapping file the emulator needs (validated lightly;
    the runner does the full check)."""
    with open(path, "rb") as f:
        d = tomllib.load(f)
    joints = [int(j) for j in d["fmu_joints"]]
    contacts = [int(c) for c in d["fmu_contacts"]]
    locked = {int(e["joint"]): math.radians(float(e["angle_deg"])) for e in d["locked"]["joints"]}
    if sorted(joints + list(locked)) != list(range(16)):
        raise ValueError(f"{path}: fmu_joints + locked joints must cover 0..15 exactly once")
    scale = d.get("scale", {})
    return dict(
        fmu_joints=joints,
        fmu_contacts=contacts,
        locked=locked,
        length_scale=float(scale.get("length", 1.0)),
        torque_scale=float(scale.get("torque", 1.0)),
    )


class PlantFmuModel:
    """``HandObjectPlant`` behind the emulator's model interface."""

    def __init__(self, fmu_path, joint_map_path, scenario: str | None = "paper-sim",
                 friction_enforced: bool | None = None, parameters: dict | None = None):
        self.map = load_joint_map(joint_map_path)
        # the plant has clocks (its CAN terminal, inert with coupling = arrays):
        # FMI 3.0 asks for eventModeUsed; Event Mode at t0, then Step Mode
        self.fmu = Fmu3(fmu_path, "plant", event_mode_used=True)
        f = self.fmu
        if scenario is not None:
            f.set("scenario", scenario)
        if friction_enforced is not None:
            f.set("friction_enforced", friction_enforced)
        for k, v in (parameters or {}).items():
            f.set(k, v)
        self.m = f.size("q")
        self.n = f.size("contact_valid")
        if self.m != len(self.map["fmu_joints"]) or self.n != len(self.map["fmu_contacts"]):
            raise ValueError(f"plant has m = {self.m}, n = {self.n}; the joint map has "
                             f"{len(self.map['fmu_joints'])} joints, {len(self.map['fmu_contacts'])} contacts")
        f.slave.enterInitializationMode(startTime=0.0)
        f.slave.exitInitializationMode()
        f.update_discrete_states_until_settled()
        f.slave.fmi3EnterStepMode(f.slave.component)
        self.t = 0.0
        self.steps = 0
        self._tau = f.block(["tau"])
        self._out = f.block(["q", "p_fc", "object_position"])
        self._valid = f.block(["contact_valid"])
        self._read()
        self.object_position0 = self.object_position.copy()
        self.max_displacement = 0.0
        self.failed: str | None = None

    def _read(self):
        v = self._out.read()
        m, n = self.m, self.n
        self.q = v[:m].copy()
        self.p_fc = v[m:m + 3 * n].reshape(n, 3).copy()
        self.object_position = v[m + 3 * n:m + 3 * n + 3].copy()
        self.valid = self._valid.read().copy()

    # -- the model interface ------------------------------------------------------------

    def reset(self, q0) -> None:  # the plant starts from its scenario's grasp
        pass

    def step(self, tau16, dt: float) -> None:
        if self.failed:
            return
        ts = self.map["torque_scale"]
        self._tau.write(np.array([tau16[j] * ts for j in self.map["fmu_joints"]], dtype=float))
        try:
            self.fmu.do_step(self.t, dt)
        except Exception as e:  # noqa: BLE001 - reported in the summary, the hand freezes
            self.failed = f"doStep at t = {self.t}: {e}"
            return
        prev = (self.q, self.p_fc, self.object_position, self.valid)
        self._read()
        if not (np.all(np.isfinite(self.q)) and np.all(np.isfinite(self.p_fc))):
            self.q, self.p_fc, self.object_position, self.valid = prev
            self.failed = f"non-finite plant state after t = {self.t}"
            return
        self.t += dt
        self.steps += 1
        d = float(np.linalg.norm(self.object_position - self.object_position0))
        self.max_displacement = max(self.max_displacement, d)

    def joint_angles(self) -> list[float]:
        q = [0.0] * 16
        for j, a in self.map["locked"].items():
            q[j] = a
        for k, j in enumerate(self.map["fmu_joints"]):
            q[j] = float(self.q[k])
        return q

    def contacts(self):
        out = [((0.0, 0.0, 0.0), False) for _ in range(4)]
        ls = self.map["length_scale"]
        for i, finger in enumerate(self.map["fmu_contacts"]):
            p = tuple(max(-TACTILE_LIMIT_M, min(TACTILE_LIMIT_M, float(x) / ls)) for x in self.p_fc[i])
            out[finger] = (p, bool(self.valid[i]))
        return out

    # -- diagnostics ------------------------------------------------------------------------

    def summary(self) -> dict:
        return dict(
            kind="plant-fmu",
            t=self.t,
            steps=self.steps,
            object_position0=self.object_position0.tolist(),
            object_position=self.object_position.tolist(),
            displacement=float(np.linalg.norm(self.object_position - self.object_position0)),
            max_displacement=self.max_displacement,
            contact_valid=[bool(v) for v in self.valid],
            failed=self.failed,
        )

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.free()
