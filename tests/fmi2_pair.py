"""A minimal FMI 2.0 master for the FMI 2.0 builds (fmpy's ``FMU2Slave``).

Used by the FMI 2 tests and ``scripts/bench-fmi2.sh``. Coupling, at the
communication points ``t_k = k * T_s``:

* ``gauss-seidel`` (the project's masters' order): read the plant's outputs at
  ``t_k`` → set the controller's inputs → ``fmi2DoStep`` controller (its tick
  at ``t_k`` runs inside) → read ``tau`` → set it on the plant → ``fmi2DoStep``
  plant. The plant integrates ``[t_k, t_{k+1}]`` with the torque of the tick at
  ``t_k``, as in the clocked FMI 3 pair.
* ``jacobi`` (what fixed-step system-level masters such as Ecos do): read all
  outputs at ``t_k``, set all inputs, step both. The plant then integrates
  ``[t_k, t_{k+1}]`` with the torque of the tick at ``t_{k-1}``: one sample
  period more delay. In the first step it uses the controller's outputs after
  initialization, which preview the tick at ``t_0`` from the inputs set in
  Initialization Mode (this master, like Ecos, sets them there).

Row ``k`` of the result holds the plant's outputs at ``t_k`` and the controller's
outputs after its step from ``t_k`` (the tick at ``t_k``), for ``k = 0 … N-1``.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

PLANT_OUTPUTS = ["q", "qd", "p_fc", "contact_valid", "n_g", "object_position",
                 "object_orientation", "contact_force", "required_friction", "slipping"]
CONTROLLER_OUTPUTS = ["tau", "task_state", "task_error", "planned_contact_forces",
                      "solver_status", "tick_count", "contact_sample_age"]
# controller input <- plant output of the same name
FEEDBACK = ["q", "n_g", "p_fc", "contact_valid"]


class Fmi2:
    """One FMI 2.0 Co-Simulation instance with name-based array access."""

    def __init__(self, path, instance_name):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier,
                               instanceName=instance_name)
        self.slave.instantiate()

    def elements(self, name):
        """The scalars of ``name``: ``[name]`` or ``name[1] … name[n]``."""
        if name in self.vars:
            return [self.vars[name]]
        out, i = [], 1
        while f"{name}[{i}]" in self.vars:
            out.append(self.vars[f"{name}[{i}]"])
            i += 1
        if not out:
            raise KeyError(f"{self.md.modelName} has no variable {name!r}")
        return out

    def get(self, name):
        els = self.elements(name)
        vrs = [v.valueReference for v in els]
        t = els[0].type
        if t == "Real":
            return np.array(self.slave.getReal(vrs))
        if t == "Boolean":
            return np.array(self.slave.getBoolean(vrs), dtype=float)
        if t in ("Integer", "Enumeration"):
            return np.array(self.slave.getInteger(vrs), dtype=float)
        raise TypeError(t)

    def set(self, name, values):
        els = self.elements(name)
        vrs = [v.valueReference for v in els]
        t = els[0].type
        vals = list(np.atleast_1d(values)) if not isinstance(values, str) else [values]
        if len(vals) != len(vrs):
            raise ValueError(f"{name}: {len(vals)} values for {len(vrs)} elements")
        if t == "Real":
            self.slave.setReal(vrs, [float(x) for x in vals])
        elif t == "Boolean":
            self.slave.setBoolean(vrs, [bool(x) for x in vals])
        elif t in ("Integer", "Enumeration"):
            self.slave.setInteger(vrs, [int(x) for x in vals])
        elif t == "String":
            self.slave.setString(vrs, [str(x) for x in vals])
        else:
            raise TypeError(t)

    def enter_initialization(self, parameters, t0=0.0):
        for k, v in (parameters or {}).items():
            self.set(k, v)
        self.slave.setupExperiment(startTime=t0)
        self.slave.enterInitializationMode()

    def initialize(self, parameters, t0=0.0):
        """Parameters, then Initialization Mode entered and left (no inputs set)."""
        self.enter_initialization(parameters, t0)
        self.slave.exitInitializationMode()

    def free(self):
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)


def run_pair(controller_fmu, plant_fmu, t_end=1.0, order="gauss-seidel", sample_period=0.003,
             controller_parameters=None, plant_parameters=None):
    """Co-simulate the FMI 2.0 pair; ``{"time": (N,), "plant.q": (N, 9), ...}``."""
    if order not in ("gauss-seidel", "jacobi"):
        raise ValueError(order)
    n = int(math.floor(t_end / sample_period + 1e-9))
    c = Fmi2(controller_fmu, "controller")
    p = Fmi2(plant_fmu, "plant")
    try:
        # as Ecos does: both in Initialization Mode, the connections transferred
        # (the plant's initial outputs to the controller), then both leave it; the
        # controller's outputs then preview its tick at t = 0 (see INTERFACE.md)
        p.enter_initialization(plant_parameters)
        c.enter_initialization(controller_parameters)
        for name in FEEDBACK:
            c.set(name, p.get(name))
        p.slave.exitInitializationMode()
        c.slave.exitInitializationMode()
        rec = {"time": np.zeros(n)}
        for name in PLANT_OUTPUTS:
            rec[f"plant.{name}"] = np.zeros((n, len(p.elements(name))))
        for name in CONTROLLER_OUTPUTS:
            rec[f"controller.{name}"] = np.zeros((n, len(c.elements(name))))
        tau = c.get("tau")
        for k in range(n):
            t = k * sample_period
            h = (k + 1) * sample_period - t
            rec["time"][k] = t
            for name in PLANT_OUTPUTS:
                rec[f"plant.{name}"][k] = p.get(name)
            for name in FEEDBACK:
                c.set(name, rec[f"plant.{name}"][k])
            if order == "jacobi":
                p.set("tau", tau)
            c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            for name in CONTROLLER_OUTPUTS:
                rec[f"controller.{name}"][k] = c.get(name)
            if order == "gauss-seidel":
                p.set("tau", rec["controller.tau"][k])
            else:
                tau = rec["controller.tau"][k]
            p.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return rec
    finally:
        c.free()
        p.free()
