"""A plant in Python in place of the plant FMU (``CoSimulation(..., plant=...)``).

:class:`PythonPlant` is the contract (duck typing: any object with these members
works; nothing needs to inherit from it). :class:`FmuPlant` is one: the
HandObjectPlant FMU wrapped as a Python plant, so that a run through ``plant=``
can be compared value for value with the ordinary run through ``plant_fmu``.

The master drives a Python plant exactly as it drives the plant FMU (arrays
coupling, Gauss-Seidel, controller first). Per tick k, at ``t_k``::

    q, n_g, p_fc, valid = plant.sensors()
    (tactile_hook(k, t_k, p_fc.reshape(n, 3), valid) may edit p_fc and valid)
    controller tick -> tau
    record row: time, tick, controller.tau, controller outputs, plant.values()
    plant.set_tau(tau)
    plant.do_step(t_k, t_{k+1} - t_k)
    controller doStep

The plant's outputs are recorded as the columns ``f"plant.{name}[{i}]"``,
``i in range(size)``, in ``outputs`` order, after the controller's columns.
"""

from __future__ import annotations

import inspect
from typing import Protocol, Sequence, runtime_checkable

import numpy as np
from fmpy.fmi1 import FMICallException

from . import roles as _roles
from .fmu import Fmu3, published_scales, release

#: The outputs every Python plant has: name -> (size as a function of (m, n), type).
REQUIRED_OUTPUTS = {
    "q": (lambda m, n: m, "Float64"),
    "p_fc": (lambda m, n: 3 * n, "Float64"),
    "contact_valid": (lambda m, n: n, "Boolean"),
    "n_g": (lambda m, n: 3, "Float64"),
}
#: What ``outputs`` may declare as a type.
OUTPUT_TYPES = ("Float64", "Boolean")
#: The members the master uses: attributes (read after ``initialize`` where they
#: describe the built plant) and methods.
ATTRIBUTES = ("n_joints", "n_contacts", "outputs", "length_scale", "mass_scale",
              "sample_period", "contact_mu", "scenario", "friction_enforced")
METHODS = ("initialize", "sensors", "values", "set_tau", "do_step", "close")


@runtime_checkable
class PythonPlant(Protocol):
    """What ``CoSimulation(..., plant=obj)`` / ``run(..., plant=obj)`` needs of ``obj``.

    The master checks the members before the controller FMU is loaded (a missing
    one: ``TypeError`` naming it) and ``outputs`` against the controller's sizes
    (``ValueError`` naming the output). It reads ``length_scale``, ``mass_scale``,
    ``sample_period``, ``contact_mu``, ``scenario`` and ``friction_enforced`` after
    :meth:`initialize` (so they may describe what ``initialize`` built) and before
    the first tick. The caller owns the object: the master never calls
    :meth:`close` (``CoSimulation.close()`` frees only the controller FMU).
    """

    #: m, the number of joints: the controller's ``q`` size must equal it.
    n_joints: int
    #: n, the number of contacts: the controller's ``contact_valid`` size must equal it.
    n_contacts: int
    #: The recorded outputs in record order, ``(name, size, type)`` with type
    #: ``"Float64"`` or ``"Boolean"``; must contain ``("q", m, "Float64")``,
    #: ``("p_fc", 3n, "Float64")``, ``("contact_valid", n, "Boolean")``,
    #: ``("n_g", 3, "Float64")``. The plant FMU's ten, in its value-reference order:
    #: q (m), qd (m), p_fc (3n), contact_valid (n, Boolean), n_g (3),
    #: object_position (3), object_orientation (4: w, x, y, z), contact_force (3n:
    #: f_x, f_y, f_n per contact in its contact frame), required_friction (n),
    #: slipping (n, Boolean). Recorded as ``f"plant.{name}[{i}]"``.
    outputs: Sequence[tuple[str, int, str]]
    #: The hand it simulates, checked against the controller's ``length_scale`` and
    #: ``mass_scale`` before the first tick (``ScaleMismatchError``).
    length_scale: float
    mass_scale: float
    #: The scenario's T_s [s] if the plant has one (it must then equal the
    #: controller's ``sample_period``: ``ValueError`` naming both); None: no check.
    #: The master does not set it.
    sample_period: float | None
    #: The contacts' friction coefficient (``Results.info["contact_mu"]``), or None.
    contact_mu: float | None
    #: A label for ``Results.info["scenario"]``.
    scenario: str
    #: For ``Results.info["friction_enforced"]`` (None: not applicable).
    friction_enforced: bool | None

    def initialize(self, t0: float, t_end: float) -> None:
        """Once, before the first tick (after the controller's initialisation)."""

    def sensors(self):
        """``(q, n_g, p_fc, contact_valid)`` at the current time: float64 arrays of
        shapes (m,), (3,), (3n,) and a bool array (n,); copies (the master may
        modify them)."""

    def values(self) -> np.ndarray:
        """Every output concatenated in ``outputs`` order as float64 (Boolean as
        0.0 / 1.0), at the current time; length ``sum(size)``."""

    def set_tau(self, tau) -> None:
        """The joint torques [N m], float64 (m,), applied over the next
        :meth:`do_step`; a wrong length or a non-finite entry raises ``ValueError``
        naming ``tau`` (and the index)."""

    def do_step(self, t: float, h: float) -> None:
        """Advance from t to t + h [s] (h a multiple of the plant's internal step,
        else ``ValueError``); a failure raises (any exception: the master adds the
        time)."""

    def close(self) -> None:
        """Free what the plant holds (called by its owner, never by the master)."""


def _has(obj, name: str) -> bool:
    """Whether ``obj`` has ``name`` without calling a property getter."""
    try:
        inspect.getattr_static(obj, name)
        return True
    except AttributeError:
        return hasattr(obj, name)  # __getattr__-based objects


def check_structure(plant) -> list[tuple[str, int, str]]:
    """The checks that need no controller: every member present, the methods
    callable, ``n_joints``/``n_contacts`` whole numbers, ``outputs`` well formed and
    holding the four sensor outputs consistent with ``n_joints``/``n_contacts``.
    Returns ``outputs`` as a list of ``(name, size, type)``. ``TypeError`` for a
    missing member or a wrong type, ``ValueError`` for a wrong size; both name the
    member."""
    what = f"plant ({type(plant).__name__})"
    missing = [a for a in ATTRIBUTES + METHODS if not _has(plant, a)]
    if missing:
        raise TypeError(f"{what}: has no {', '.join(missing)} (a Python plant needs "
                        f"{', '.join(ATTRIBUTES + METHODS)}; see blindgrasp_cosim.PythonPlant)")
    for name in METHODS:
        if not callable(getattr(plant, name)):
            raise TypeError(f"{what}.{name}: not callable")
    sizes = {}
    for name in ("n_joints", "n_contacts"):
        v = getattr(plant, name)
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
            raise TypeError(f"{what}.{name}: expected an int, got {v!r}")
        if v < 1:
            raise ValueError(f"{what}.{name}: must be >= 1, got {v}")
        sizes[name] = int(v)
    outs = getattr(plant, "outputs")
    if isinstance(outs, (str, bytes)) or not isinstance(outs, Sequence):
        raise TypeError(f"{what}.outputs: expected a list of (name, size, type), got {outs!r}")
    norm, seen = [], set()
    for i, o in enumerate(outs):
        if not (isinstance(o, (tuple, list)) and len(o) == 3):
            raise TypeError(f"{what}.outputs[{i}]: expected (name, size, type), got {o!r}")
        name, size, typ = o
        if not isinstance(name, str) or not name:
            raise TypeError(f"{what}.outputs[{i}]: the name must be a non-empty str, got {name!r}")
        if isinstance(size, (bool, np.bool_)) or not isinstance(size, (int, np.integer)) or size < 1:
            raise TypeError(f"{what}.outputs[{i}] ({name}): the size must be an int >= 1, got {size!r}")
        if typ not in OUTPUT_TYPES:
            raise TypeError(f"{what}.outputs[{i}] ({name}): type {typ!r}, expected one of {OUTPUT_TYPES}")
        if name in seen:
            raise ValueError(f"{what}.outputs: {name} appears twice")
        seen.add(name)
        norm.append((name, int(size), typ))
    m, n = sizes["n_joints"], sizes["n_contacts"]
    by_name = {nm: (sz, tp) for nm, sz, tp in norm}
    for name, (size_of, typ) in REQUIRED_OUTPUTS.items():
        if name not in by_name:
            raise ValueError(f"{what}.outputs: has no {name} (a Python plant's outputs must contain "
                             f"{', '.join(REQUIRED_OUTPUTS)})")
        sz, tp = by_name[name]
        if tp != typ:
            raise ValueError(f"{what}.outputs: {name} is {tp}, expected {typ}")
        if sz != size_of(m, n):
            raise ValueError(f"{what}.outputs: {name} has size {sz}, but n_joints = {m}, "
                             f"n_contacts = {n} give {size_of(m, n)}")
    return norm


def check_against_controller(plant, outputs, m: int, n: int) -> None:
    """The plant's sizes against the controller's (m = its ``q`` size, n = its
    ``contact_valid`` size): ``ValueError`` naming the member and both sizes."""
    what = f"plant ({type(plant).__name__})"
    for name, want in (("n_joints", m), ("n_contacts", n)):
        if int(getattr(plant, name)) != want:
            raise ValueError(f"{what}.{name} = {int(getattr(plant, name))}, but the controller's "
                             f"{'q' if name == 'n_joints' else 'contact_valid'} has {want} elements")
    by_name = {nm: sz for nm, sz, _ in outputs}
    for name, (size_of, _) in REQUIRED_OUTPUTS.items():
        if by_name[name] != size_of(m, n):
            raise ValueError(f"{what}.outputs: {name} has size {by_name[name]}, the controller's "
                             f"{name} has {size_of(m, n)}")


class FmuPlant:
    """The HandObjectPlant FMU (FMI 3.0) as a :class:`PythonPlant`.

    Parameters
    ----------
    plant_fmu : str or path-like or None
        ``HandObjectPlant.fmu``; None = the one bundled in the wheel.
    scenario : str or None
        The FMU's ``scenario`` (a built-in name or a file path); None = the FMU's
        default.
    friction_enforced : bool or None
        The FMU's ``friction_enforced``; None = the FMU's default.
    parameters : dict or None
        Further plant FMU parameters by name (as ``plant_parameters`` of
        :class:`~blindgrasp_cosim.CoSimulation`); a name the FMU lacks: ``KeyError``.
    check_sample_period : bool
        True (default): ``sample_period`` is the FMU's (its calculated parameter, the
        scenario's T_s), so the master refuses a controller of another period. False:
        ``sample_period`` is None (no check; the plant FMU steps any h), as the
        ordinary FMU path does with the arrays coupling.
    logging_on, reuse_extracted : bool
        As for :class:`~blindgrasp_cosim.fmu.Fmu3`; the messages are in :attr:`log`.

    The FMU is instantiated and its parameters set here; :meth:`initialize` runs
    its initialisation. ``length_scale``, ``mass_scale``, ``sample_period`` and
    ``contact_mu`` are None until then (the FMU's calculated parameters, read after
    it), ``scenario`` and ``friction_enforced`` are the values asked for until then
    and the FMU's after. :attr:`outputs` are the FMU's Float64 and Boolean outputs
    in value-reference order (its ten; ``bus_counters``, UInt64, is left out).
    Outputs are read from the FMU once per point (after :meth:`initialize`,
    :meth:`set_tau`, :meth:`do_step`), so :meth:`sensors` and :meth:`values` at one
    tick cost one ``fmi3GetFloat64`` and one ``fmi3GetBoolean``. Close it (or use it
    as a context manager) when done: the master does not.
    """

    def __init__(self, plant_fmu=None, scenario: str | None = "paper-sim",
                 friction_enforced: bool | None = False, parameters=None, *,
                 check_sample_period: bool = True, logging_on: bool = False,
                 reuse_extracted: bool = False):

        if scenario is not None and not isinstance(scenario, str):
            raise TypeError(f"scenario: expected a name or a path as str, got {scenario!r}")
        if friction_enforced is not None and not isinstance(friction_enforced, (bool, np.bool_)):
            raise TypeError(f"friction_enforced: expected True, False or None, got {friction_enforced!r}")
        parameters = _roles._check_mapping("parameters", parameters)
        if plant_fmu is None:
            plant_fmu = _roles._bundled_fmu("plant_fmu", "plant")
        self._check_ts = bool(check_sample_period)
        self.fmu = None
        fmu = Fmu3(plant_fmu, "plant", logging_on=bool(logging_on),
                   reuse_extracted=bool(reuse_extracted))
        self.fmu = fmu
        try:
            _roles._check_role(fmu, "plant_fmu", _roles._PLANT_NEEDS, "controller")
            if scenario is not None:
                fmu.set("scenario", scenario)
            if friction_enforced is not None:
                fmu.set("friction_enforced", bool(friction_enforced))
            for k, v in parameters.items():
                if k not in fmu.vars:
                    raise KeyError(f"parameter {k!r}: {fmu.model_identifier} has no such variable")
                fmu.set(k, v)
            self.n_joints = fmu.size("q")
            self.n_contacts = fmu.size("contact_valid")
            names = [nm for nm in fmu.outputs() if fmu.variable(nm).type in OUTPUT_TYPES]
            self.outputs = [(nm, fmu.size(nm), fmu.variable(nm).type) for nm in names]
            f64 = [nm for nm, _, t in self.outputs if t == "Float64"]
            bools = [nm for nm, _, t in self.outputs if t == "Boolean"]
            self._f64, self._bool = fmu.block(f64), fmu.block(bools)
            self._tau = fmu.block(["tau"])
            if self._tau.n_values != self.n_joints:
                raise ValueError(f"{fmu.model_identifier}.tau: size {self._tau.n_values}, "
                                 f"expected {self.n_joints}")
            # where each block's values go in values()
            offs, pos = {}, 0
            for nm, sz, _ in self.outputs:
                offs[nm] = np.arange(pos, pos + sz)
                pos += sz
            self._n_values = pos
            self._f64_idx = np.concatenate([offs[nm] for nm in f64])
            self._bool_idx = np.concatenate([offs[nm] for nm in bools])
            s, b = self._f64.slices, self._bool.slices
            self._q, self._n_g, self._p_fc, self._valid = s["q"], s["n_g"], s["p_fc"], b["contact_valid"]
        except BaseException:
            self.close()
            raise
        self.scenario = scenario if scenario is not None else fmu.variable("scenario").start
        self.friction_enforced = friction_enforced
        self.length_scale = self.mass_scale = self.sample_period = self.contact_mu = None
        self._initialized = False
        self._fresh = False  # the blocks hold the outputs at the current time

    @property
    def log(self):
        """The FMU's log messages ``(status, category, message)``."""
        return self.fmu.log

    def _call(self, fn):
        if self.fmu.freed:
            raise RuntimeError("FmuPlant is closed: its FMU instance was freed")
        mark = len(self.fmu.log)
        try:
            return fn()
        except FMICallException as e:
            raise self.fmu.error_from(e, mark) from e

    def initialize(self, t0: float, t_end: float) -> None:
        """The FMU's initialisation at ``t0`` (stop time ``t_end``), as the master
        initialises the plant FMU; then reads its calculated parameters."""
        if self._initialized:
            raise RuntimeError("FmuPlant.initialize: already initialised (once per instance)")
        p = self.fmu

        def init():
            p.slave.enterInitializationMode(startTime=t0, stopTime=t_end)
            p.slave.exitInitializationMode()
            if p.event_mode_used:
                p.update_discrete_states_until_settled()
                p.slave.fmi3EnterStepMode(p.slave.component)
            self.length_scale, self.mass_scale = published_scales(p, "plant_fmu")
            self.contact_mu = float(p.get("contact_mu")) if "contact_mu" in p.vars else None
            ts = float(p.get("sample_period")) if "sample_period" in p.vars else None
            self.sample_period = ts if self._check_ts else None
            self.scenario = p.get("scenario")
            self.friction_enforced = bool(p.get("friction_enforced"))

        self._call(init)
        self._initialized = True
        self._fresh = False

    def _read(self) -> None:
        if not self._initialized:
            raise RuntimeError("FmuPlant: outputs are known after initialize()")
        self._call(self._f64.read)
        self._bools = self._call(self._bool.read)
        self._fresh = True

    def sensors(self):
        if not self._fresh:
            self._read()
        f = self._f64.values
        return (f[self._q].copy(), f[self._n_g].copy(), f[self._p_fc].copy(),
                self._bools[self._valid].copy())

    def values(self) -> np.ndarray:
        if not self._fresh:
            self._read()
        out = np.empty(self._n_values)
        out[self._f64_idx] = self._f64.values
        out[self._bool_idx] = self._bools
        return out

    def set_tau(self, tau) -> None:
        try:
            a = np.asarray(tau, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise TypeError(f"tau: expected {self.n_joints} numbers, got {tau!r}") from e
        if a.shape != (self.n_joints,):
            raise ValueError(f"tau: shape {a.shape}, expected ({self.n_joints},)")
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            raise ValueError(f"tau[{int(bad[0])}] = {a[bad[0]]}: not finite")
        self._call(lambda: self._tau.write(a))
        self._fresh = False

    def do_step(self, t: float, h: float) -> None:
        """``fmi3DoStep(t, h)``; a failed call raises the FMU's
        :class:`~blindgrasp_cosim.fmu.FmuError` (with its logged reason), a step that
        terminates or returns early a ``RuntimeError``."""
        self._fresh = False
        _, terminate, early, last = self._call(lambda: self.fmu.do_step(t, h))
        if terminate or early:
            raise RuntimeError(f"{self.fmu.model_identifier}: doStep at t = {t} asked to terminate "
                               f"({terminate}) or returned early ({early}) at {last}")

    def close(self) -> None:
        """Terminate and free the FMU instance (idempotent)."""
        release(self.fmu)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return (f"<FmuPlant scenario={self.scenario!r} friction_enforced={self.friction_enforced!r}"
                f"{' closed' if self.fmu is None or self.fmu.freed else ''}>")
