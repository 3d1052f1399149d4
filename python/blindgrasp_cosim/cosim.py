"""The co-simulation master: BlindGraspController FMU + HandObjectPlant FMU.

Coupling (the same as the Rust runner, ``grasp-runner``):

* integer ticks: ``t_k = t0 + k*T_s`` (never accumulated), communication step
  ``h_k = t_{k+1} - t_k``; ``N = floor((t_end - t0)/T_s + 1e-9)`` steps, ``N + 1``
  recorded rows (the tick at ``t_end`` is computed and recorded, not stepped over);
* per tick: read the plant's outputs at ``t_k`` → controller tick (Event Mode,
  ``fmi3SetClock(joints_clock, contacts_clock)``, set ``q``, ``n_g``, ``p_fc``,
  ``contact_valid``, get ``tau`` while the clocks are active,
  ``fmi3UpdateDiscreteStates`` until settled, ``fmi3EnterStepMode``) → record →
  set ``tau`` on the plant → ``fmi3DoStep`` plant, then controller, over
  ``[t_k, t_{k+1}]``. **Gauss–Seidel**, controller first: the plant integrates
  each interval with the torque computed from its own outputs at its start.
* T_s: ``fmi3GetIntervalDecimal(joints_clock)`` in Initialization Mode, checked
  against the ``sample_period`` parameter (fmpy's ``read_model_description``
  leaves ``intervalDecimal`` None for a ``fixed`` clock).

``coupling="bus"``: the two FMUs exchange CAN frames through their CAN bus
terminals (FMI-LS-BUS 1.0, ``coupling = bus`` on both) instead of the arrays; the
loop of the Rust runner's ``grasp_fmi::bus`` (docs/runner.md, "Coupling through
the CAN bus terminals"): at every t_k, both in Event Mode, the plant's
``CAN.Tx_Data`` into the controller's ``CAN.Rx_Data``, the controller's
``CAN.Tx_Data`` into the plant's, ``fmi3UpdateDiscreteStates`` on both, record
(``controller.tau`` holds ``tau_hold``: the clocked ``tau`` is not readable
outside its clock), ``fmi3EnterStepMode``, ``fmi3DoStep`` plant then controller,
``fmi3EnterEventMode``. Same columns as the arrays coupling.

``plant=obj``: a Python object in place of the plant FMU (the contract:
:class:`blindgrasp_cosim.plant.PythonPlant`; :class:`~blindgrasp_cosim.plant.FmuPlant`
wraps the plant FMU as one). The controller FMU is driven as above (arrays
coupling): per tick ``q, n_g, p_fc, valid = plant.sensors()`` → controller tick →
record (``plant.values()`` as ``plant.<name>[i]`` in ``plant.outputs`` order) →
``plant.set_tau(tau)`` → ``plant.do_step(t_k, h_k)`` → controller ``fmi3DoStep``.
"""

from __future__ import annotations

import contextlib
import math
import numbers
from typing import Mapping

import numpy as np
from fmpy.fmi1 import FMICallException

from . import plant as _plant
from . import resume as _resume
from .fmu import SCALE_NAMES, Fmu3, FmuError, published_scales, release
from .roles import _CONTROLLER_NEEDS, _PLANT_NEEDS, _bundled_fmu, _check_mapping, _check_role
from .results import Results

LAWS = {"conventional-centroid": 0, "conventional-gfo": 1, "proposed": 2,
        "centroid": 0, "gfo": 1}
LAW_NAMES = ["conventional-centroid", "conventional-gfo", "proposed"]
TICK_TOLERANCE = 1e-9
COUPLINGS = {"arrays": 1, "bus": 2}
#: rounds of the bus exchange per instant before the loop gives up
MAX_BUS_ROUNDS = 4
#: the controller's bus_stop_reason codes
BUS_STOP_REASONS = {
    0: "running",
    1: "watchdog: no complete position set for bus_watchdog_periods periods",
    2: "CAN error frame or LS-BUS bus-off / error-passive",
    3: "hand STATUS fault",
    4: "CONFIG frame seen",
    5: "controller failure (torque not mappable)",
    6: "position sets faster than the period",
}
_CAN = ("CAN.Rx_Clock", "CAN.Rx_Data", "CAN.Tx_Clock", "CAN.Tx_Data")


class BusStopped(RuntimeError):
    """The controller's CAN bus terminal stopped (``bus_state`` = 3, the safe stop
    sent); ``.reason`` is ``bus_stop_reason``, ``.time`` the instant."""

    def __init__(self, reason: int, time: float):
        self.reason, self.time = reason, time
        super().__init__(f"controller: the CAN bus terminal stopped at t = {time} s (bus_state = 3, "
                         f"the safe stop sent): bus_stop_reason = {reason} "
                         f"({BUS_STOP_REASONS.get(reason, 'unknown reason')})")
#: rows preallocated for the recording (it grows by doubling past this)
_INITIAL_ROWS = 100_000


def law_value(law) -> int:
    """``law`` parameter value from 0/1/2 or a name."""
    if isinstance(law, (bool, np.bool_)):
        raise TypeError(f"law: expected 0/1/2 or a name, got {law!r}")
    if isinstance(law, (int, np.integer)):
        if int(law) not in (0, 1, 2):
            raise ValueError(f"law: {law} is not 0, 1 or 2 ({LAW_NAMES})")
        return int(law)
    if not isinstance(law, str):
        raise TypeError(f"law: expected 0/1/2 or a name, got {law!r}")
    s = law.strip().lower()
    if s in ("0", "1", "2"):
        return int(s)
    if s not in LAWS:
        raise ValueError(f"law: unknown law {law!r}: use 0/1/2 or {LAW_NAMES}")
    return LAWS[s]


class ScaleMismatchError(ValueError):
    """The controller's hand model (``length_scale``, ``mass_scale``) is not the
    plant's (the ``length_scale``, ``mass_scale`` the plant FMU publishes for the
    scenario it built). Raised before the first tick; the message names both sets
    of values."""


#: The plant FMU's default scenario (INTERFACE.md).
DEFAULT_SCENARIO = "paper-sim"



class _Default:
    """A keyword's default that tells "left out" from "given" (shown as its value)."""

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value

    def __repr__(self):
        return repr(self.value)


#: ``scenario`` and ``friction_enforced`` left out (with ``plant=`` they must be)
_SCENARIO_DEFAULT = _Default(DEFAULT_SCENARIO)
_FRICTION_DEFAULT = _Default(False)

#: What the master says to FMU-state calls with a Python plant.
_NO_FMU_STATES = ("FMU states need the plant FMU: this CoSimulation runs a Python plant "
                  "(plant=), whose state the master cannot save or restore")

def check_scales(controller_scales, plant_scales, scenario) -> None:
    """Raise :class:`ScaleMismatchError` naming both values if they differ."""
    (cl, cm), (pl, pm) = controller_scales, plant_scales
    if not (math.isclose(cl, pl, rel_tol=1e-9) and math.isclose(cm, pm, rel_tol=1e-9)):
        raise ScaleMismatchError(
            f"scale mismatch: the controller's hand model has length_scale = {cl:g}, "
            f"mass_scale = {cm:g}, but the plant's scenario {scenario or DEFAULT_SCENARIO!r} "
            f"has hand.length_scale = {pl:g}, hand.mass_scale = {pm:g}; set the controller's "
            f"length_scale and mass_scale to the scenario's")


def _check_time(name: str, x) -> float:
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real):
        raise TypeError(f"{name}: expected a number of seconds, got {x!r}")
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"{name}: must be finite, got {x}")
    return x


def n_steps(t0: float, period: float, t_end: float) -> int:
    """Communication steps of the tick grid (same rule as the Rust runner)."""
    if not (math.isfinite(period) and period > 0):
        raise ValueError(f"sample period must be finite and > 0, got {period}")
    if not (t_end >= t0):
        raise ValueError(f"need t0 <= t_end, got {t0}, {t_end}")
    return int(math.floor((t_end - t0) / period + TICK_TOLERANCE))


class CoSimState:
    """A saved state of the pair (both FMU states, the tick, the recording length)."""

    def __init__(self, k, controller_state, plant_state, tau):
        self.k = k
        self.controller_state = controller_state
        self.plant_state = plant_state
        self.tau = tau.copy()


class CoSimulation:
    """The pair of FMUs, initialised and stepped tick by tick.

    Parameters
    ----------
    controller_fmu, plant_fmu : str or path-like or None
        Paths of ``BlindGraspController.fmu`` and ``HandObjectPlant.fmu``; None
        (default) = the FMI 3.0 FMUs bundled in the wheel (:func:`fmu_path`).
    scenario : str or None
        The plant's ``scenario`` (a built-in name or a file path); None = default.
    law : int or str or None
        The controller's ``law``: 0/"conventional-centroid", 1/"conventional-gfo",
        2/"proposed"; None = the FMU default.
    friction_enforced : bool or None
        The plant's ``friction_enforced`` (False = the paper's method: bonded contacts, no slip or separation).
    controller_parameters, plant_parameters : dict
        Further parameters by name (scalars broadcast to arrays).
    parameters : dict
        Parameters routed by name: to the controller if it has a variable of that
        name, else to the plant (a name in both goes to both, e.g. none today).
    t0, t_end : float
    logging_on : bool
        ``loggingOn`` of both instances; messages in ``.controller.log``/``.plant.log``.
    tactile_hook : callable or None
        Optional measurement model between the plant's tactile outputs and the
        controller's inputs: ``tactile_hook(k, t, p_fc, valid)`` is called at every
        tick with copies of the plant's ``p_fc`` as an (n, 3) array [m, fingertip
        frames] and ``contact_valid`` as an (n,) bool array, and may change both in
        place; the controller receives the changed values, the recording keeps the
        plant's. None (default): the controller gets the plant's outputs unchanged.
    reuse_extracted : bool
        Extract each FMU file once per process and keep it (``Fmu3``); for campaigns.
    coupling : str
        ``"arrays"`` (default: ``q``, ``tau``, ... through the arrays interface) or
        ``"bus"`` (the CAN frames through both FMUs' CAN bus terminals; no
        ``tactile_hook``, no FMU state save/restore).
    joint_map : str or None
        With ``coupling="bus"``: the joint-mapping file's *text*, set as
        ``bus_joint_map`` on both FMUs; None = the FMUs' default (paper-sim map).
    plant : PythonPlant or None
        A Python object in place of the plant FMU (keyword only; the contract is
        :class:`blindgrasp_cosim.plant.PythonPlant`, e.g.
        :class:`~blindgrasp_cosim.plant.FmuPlant` or a MuJoCo plant). ``plant_fmu``
        must then be None, and ``scenario``, ``friction_enforced``,
        ``plant_parameters``, ``coupling="bus"`` and ``joint_map`` must be left out
        (``ValueError``: the Python plant was built with its own scenario);
        ``parameters`` go to the controller only. The object is checked before the
        controller FMU is loaded (a missing member: ``TypeError``; ``outputs``
        without ``q``/``p_fc``/``contact_valid``/``n_g`` or of sizes other than the
        controller's m, 3n, n, 3: ``ValueError``; both name the member);
        ``plant.initialize(t0, t_end)`` runs after the controller's initialisation,
        then its ``length_scale``/``mass_scale`` are checked against the controller's
        (:class:`ScaleMismatchError`) and its ``sample_period``, unless None, against
        the controller's (``ValueError``). The tick sequence and the controller's
        columns are those of the plant FMU (arrays coupling); the plant's columns
        are ``plant.<name>[i]`` in ``plant.outputs`` order. An exception of the
        plant's ``sensors``, ``values``, ``set_tau`` or ``do_step`` becomes a
        ``RuntimeError`` "plant: ... at t = ..." (the original as its cause). FMU
        state calls (``save_state``, ``restore_state``, ``save_state_to``,
        ``resume_from``) raise ``RuntimeError``. The caller owns the object:
        :meth:`close` frees the controller FMU only and never calls
        ``plant.close()``; after an error the plant is left at the end of its last
        completed ``do_step`` (``plant_time``).

    Attributes set at initialisation (besides ``sample_period``, ``n_steps``):
    ``plant_scales``, the ``(length_scale, mass_scale)`` the plant FMU publishes for
    the hand it built, checked against the controller's before the first tick
    (:class:`ScaleMismatchError`; an FMU that publishes none is a ``ValueError``);
    ``contact_mu``, the friction coefficient of the plant's contacts (its
    ``contact_mu``: the ``mu`` override if >= 0, else the scenario's). With a
    Python plant both come from the object (``plant.length_scale``,
    ``plant.mass_scale``, ``plant.contact_mu``), ``plant`` is the object and
    ``plant_time`` the time it has reached.
    """

    def __init__(self, controller_fmu=None, plant_fmu=None,
                 scenario: str | None = _SCENARIO_DEFAULT,
                 law=None, friction_enforced: bool | None = _FRICTION_DEFAULT,
                 controller_parameters: Mapping | None = None,
                 plant_parameters: Mapping | None = None,
                 parameters: Mapping | None = None,
                 t0: float = 0.0, t_end: float = 15.0, logging_on: bool = False,
                 tactile_hook=None, reuse_extracted: bool = False,
                 coupling: str = "arrays", joint_map: str | None = None, *, plant=None):
        self._closed = True  # until fully set up: close() frees what exists
        self.controller = self.plant = None
        self._python_plant = plant is not None
        if plant is not None:
            self._init_python_plant(plant, controller_fmu, plant_fmu, scenario, law,
                                    friction_enforced, controller_parameters, plant_parameters,
                                    parameters, t0, t_end, logging_on, tactile_hook,
                                    reuse_extracted, coupling, joint_map)
            return
        if scenario is _SCENARIO_DEFAULT:
            scenario = DEFAULT_SCENARIO
        if friction_enforced is _FRICTION_DEFAULT:
            friction_enforced = False
        if coupling not in COUPLINGS:
            raise ValueError(f"coupling: expected one of {sorted(COUPLINGS)}, got {coupling!r}")
        self.coupling = coupling
        if joint_map is not None and not isinstance(joint_map, str):
            raise TypeError(f"joint_map: expected the joint-mapping file's text (str), got {joint_map!r}")
        if joint_map is not None and coupling != "bus":
            raise ValueError("joint_map: only with coupling='bus'")
        self._joint_map = joint_map
        if coupling == "bus" and tactile_hook is not None:
            raise ValueError("tactile_hook: not with coupling='bus' (the tactile values go as CAN frames)")
        # -- argument checks, before any FMU is loaded ---------------------------------
        self._take_common(tactile_hook, reuse_extracted, t0, t_end)
        if scenario is not None and not isinstance(scenario, str):
            raise TypeError(f"scenario: expected a name or a path as str, got {scenario!r}")
        if friction_enforced is not None and not isinstance(friction_enforced, (bool, np.bool_)):
            raise TypeError(f"friction_enforced: expected True, False or None, got {friction_enforced!r}")
        if not isinstance(logging_on, (bool, np.bool_)):
            raise TypeError(f"logging_on: expected True or False, got {logging_on!r}")
        law = None if law is None else law_value(law)
        controller_parameters = _check_mapping("controller_parameters", controller_parameters)
        plant_parameters = _check_mapping("plant_parameters", plant_parameters)
        parameters = _check_mapping("parameters", parameters)
        # what the rows depend on, for save_state_to / resume_from
        self._options = _resume.run_identity(scenario, law, friction_enforced, controller_parameters,
                                             plant_parameters, parameters, self.t0, self.t_end,
                                             tactile_hook)
        if controller_fmu is None:
            controller_fmu = _bundled_fmu("controller_fmu", "controller")
        if plant_fmu is None:
            plant_fmu = _bundled_fmu("plant_fmu", "plant")
        try:
            self._setup(controller_fmu, plant_fmu, scenario, law, friction_enforced,
                        controller_parameters, plant_parameters, parameters, bool(logging_on))
        except BaseException:
            self._free_all()
            raise
        self._closed = False

    # -- a Python plant (plant=) ---------------------------------------------------------

    def _init_python_plant(self, plant, controller_fmu, plant_fmu, scenario, law, friction_enforced,
                           controller_parameters, plant_parameters, parameters, t0, t_end,
                           logging_on, tactile_hook, reuse_extracted, coupling, joint_map):
        """``__init__`` with ``plant=``: the argument checks, then :meth:`_setup_python`."""
        own = "the Python plant (plant=) was built with its own scenario"
        if plant_fmu is not None:
            raise ValueError(f"plant_fmu and plant: give one of them, not both ({own}; plant= "
                             f"takes the place of the plant FMU)")
        for name, given in (("scenario", scenario is not _SCENARIO_DEFAULT),
                            ("friction_enforced", friction_enforced is not _FRICTION_DEFAULT),
                            ("plant_parameters", plant_parameters is not None),
                            ("joint_map", joint_map is not None)):
            if given:
                raise ValueError(f"{name}: not with plant= ({own}, contact model and parameters: "
                                 f"give {name} to the plant, not to the master)")
        if coupling not in COUPLINGS:
            raise ValueError(f"coupling: expected one of {sorted(COUPLINGS)}, got {coupling!r}")
        if coupling != "arrays":
            raise ValueError(f"coupling={coupling!r}: not with plant= ({own} and no CAN bus "
                             f"terminal; a Python plant couples through the arrays)")
        self.coupling = "arrays"
        self._joint_map = None
        self._take_common(tactile_hook, reuse_extracted, t0, t_end)
        if not isinstance(logging_on, (bool, np.bool_)):
            raise TypeError(f"logging_on: expected True or False, got {logging_on!r}")
        law = None if law is None else law_value(law)
        controller_parameters = _check_mapping("controller_parameters", controller_parameters)
        parameters = _check_mapping("parameters", parameters)
        outputs = _plant.check_structure(plant)
        self._options = None  # no FMU states to save or resume
        if controller_fmu is None:
            controller_fmu = _bundled_fmu("controller_fmu", "controller")
        try:
            self._setup_python(controller_fmu, plant, outputs, law, controller_parameters,
                               parameters, bool(logging_on))
        except BaseException:
            self._free_all()
            raise
        self._closed = False

    def _setup_python(self, controller_fmu, plant, outputs, law, controller_parameters,
                      parameters, logging_on):
        self.controller = c = Fmu3(controller_fmu, "controller", event_mode_used=True,
                                   logging_on=logging_on, reuse_extracted=self._reuse_extracted)
        _check_role(c, "controller_fmu", _CONTROLLER_NEEDS, "plant")
        self.m = c.size("q")
        self.n = c.size("contact_valid")
        for name, size in (("tau", self.m), ("p_fc", 3 * self.n), ("n_g", 3)):
            if c.size(name) != size:
                raise ValueError(f"{c.model_identifier}.{name}: size {c.size(name)}, expected {size}")
        _plant.check_against_controller(plant, outputs, self.m, self.n)
        self._c_in_f64 = c.block(["q", "n_g", "p_fc"])
        self._c_in_bool = c.block(["contact_valid"])
        self._c_tau = c.block(["tau"])
        self._clocks = ["joints_clock", "contacts_clock"]

        # -- columns: those of the FMU path for the controller, then the plant's outputs
        columns = ["time", "tick"] + [f"controller.tau[{i}]" for i in range(self.m)]
        self._blocks = []
        names = c.outputs(clocked=False)
        by_type, col_of = {}, {}
        for nme in names:
            t = c.variable(nme).type
            by_type.setdefault("Int64" if t == "Enumeration" else t, []).append(nme)
            col_of[nme] = np.arange(len(columns), len(columns) + c.size(nme))
            if c.is_array(nme):
                columns.extend(f"controller.{nme}[{i}]" for i in range(c.size(nme)))
            else:
                columns.append(f"controller.{nme}")
        for group in by_type.values():
            self._blocks.append((c, c.block(group), np.concatenate([col_of[g] for g in group])))
        start = len(columns)
        for nme, size, _ in outputs:
            columns.extend(f"plant.{nme}[{i}]" for i in range(size))
        self._py_cols = slice(start, len(columns))
        self._py_n_values = len(columns) - start
        self.columns = columns

        # -- parameters: the controller's only
        if law is not None:
            c.set("law", law)
        for k, v in controller_parameters.items():
            c.set(k, v)
        for k, v in parameters.items():
            if k not in c.vars:
                raise KeyError(f"parameter {k!r}: the controller has no such variable (with plant=, "
                               f"parameters go to the controller only)")
            c.set(k, v)

        # -- initialise: the controller (as with the plant FMU), then the plant
        ctl_scales = self._initialize_controller(c)
        self.plant = plant
        try:
            plant.initialize(self.t0, self.t_end)
        except Exception as e:
            raise RuntimeError(f"plant: {type(plant).__name__}.initialize(t0 = {self.t0}, t_end = "
                               f"{self.t_end}) failed at t = {self.t0} s: {type(e).__name__}: {e}") from e
        self.plant_time = self.t0

        def number(name, none_ok):
            v = getattr(plant, name)
            if v is None and none_ok:
                return None
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                raise TypeError(f"plant ({type(plant).__name__}).{name}: expected a finite number"
                                f"{' or None' if none_ok else ''} after initialize(), got {v!r}")
            return float(v)

        self.plant_scales = (number("length_scale", False), number("mass_scale", False))
        plant_ts = number("sample_period", True)
        self.contact_mu = number("contact_mu", True)
        check_scales(ctl_scales, self.plant_scales, plant.scenario)
        if plant_ts is not None and not math.isclose(plant_ts, self.sample_period, rel_tol=1e-12,
                                                     abs_tol=0.0):
            raise ValueError(f"sample_period: the controller's sample_period = {self.sample_period} s, "
                             f"the plant's (plant.sample_period) = {plant_ts} s; they must be equal")
        law_now = int(c.get("law")) if "law" in c.vars else law
        fe = plant.friction_enforced
        self.info = {
            "scenario": plant.scenario,
            "law": LAW_NAMES[law_now] if law_now in range(len(LAW_NAMES)) else law_now,
            "friction_enforced": None if fe is None else bool(fe),
            "t0": self.t0, "t_end": self.t_end, "sample_period": self.sample_period,
            "contact_mu": self.contact_mu, "coupling": "arrays", "plant": "python",
        }
        self.n_steps = n_steps(self.t0, self.sample_period, self.t_end)
        self.data = np.full((min(self.n_steps + 1, _INITIAL_ROWS), len(columns)), np.nan)
        self.k = 0
        self._first = 0
        self._in_event_mode = True
        self._tau = np.zeros(self.m)
        self._loop_fmus = (c,)
        # the Python plant's loop (the FMU path's _tick/_step stay as they are)
        self._tick = self._tick_python
        self._step = self._step_python

    def _take_common(self, tactile_hook, reuse_extracted, t0, t_end) -> None:
        """The arguments both plant kinds take, checked: ``tactile_hook``,
        ``reuse_extracted``, ``t0`` <= ``t_end``."""
        if tactile_hook is not None and not callable(tactile_hook):
            raise TypeError(f"tactile_hook: expected a callable or None, got {tactile_hook!r}")
        self.tactile_hook = tactile_hook
        self._reuse_extracted = bool(reuse_extracted)
        self.t0, self.t_end = _check_time("t0", t0), _check_time("t_end", t_end)
        if self.t_end < self.t0:
            raise ValueError(f"t_end: must be >= t0, got t0 = {self.t0}, t_end = {self.t_end}")

    def _initialize_controller(self, c: Fmu3):
        """The controller through Initialization Mode: T_s from
        ``fmi3GetIntervalDecimal(joints_clock)``, checked against ``sample_period``
        (``self.sample_period``, ``self.interval_from_fmu``); returns its published
        (length_scale, mass_scale). It ends in Event Mode at t0 (eventModeUsed)."""
        with self._fmi(c):
            c.slave.enterInitializationMode(startTime=self.t0, stopTime=self.t_end)
            ctl_scales = published_scales(c, "controller_fmu")
            ts_param = float(c.get("sample_period"))
            ts_iv = c.interval_decimal("joints_clock")
            if ts_iv is not None and not math.isclose(ts_iv, ts_param, rel_tol=1e-12, abs_tol=0.0):
                raise RuntimeError(f"getIntervalDecimal(joints_clock) = {ts_iv} but sample_period = {ts_param}")
            self.sample_period = ts_iv if ts_iv is not None else ts_param
            self.interval_from_fmu = ts_iv is not None
            c.slave.exitInitializationMode()  # eventModeUsed: now in Event Mode at t0
        return ctl_scales

    def _plant_error(self, what: str, k: int, e: Exception) -> RuntimeError:
        return RuntimeError(f"plant: {type(self.plant).__name__}.{what} failed at t = {self.time(k)} s "
                            f"(tick {k}): {type(e).__name__}: {e}")

    def _tick_python(self) -> None:
        k = self.k
        t = self.time(k)
        m, n, pl = self.m, self.n, self.plant
        try:
            q, n_g, p_fc, valid = pl.sensors()
        except Exception as e:
            raise self._plant_error("sensors()", k, e) from e
        q, n_g, p_fc = (np.asarray(x, dtype=np.float64) for x in (q, n_g, p_fc))
        valid = np.asarray(valid)
        for name, x, shape in (("q", q, (m,)), ("n_g", n_g, (3,)), ("p_fc", p_fc, (3 * n,)),
                               ("contact_valid", valid, (n,))):
            if x.shape != shape:
                raise ValueError(f"plant ({type(pl).__name__}).sensors(): {name} has shape {x.shape} "
                                 f"at t = {t} s, expected {shape}")
        if valid.dtype != np.bool_:
            raise TypeError(f"plant ({type(pl).__name__}).sensors(): contact_valid is {valid.dtype} "
                            f"at t = {t} s, expected bool")
        if self.tactile_hook is not None:
            valid = np.array(valid, dtype=bool)
            p3 = np.array(p_fc, dtype=np.float64).reshape(n, 3)
            self.tactile_hook(k, t, p3, valid)
            p_fc = p3.ravel()
        sens = np.concatenate((q, n_g, p_fc))
        cin, cbool, ctau = self._c_in_f64, self._c_in_bool, self._c_tau

        def io():
            cin.write(sens)
            cbool.write(valid)
            self._tau[:] = ctau.read()

        flags = self.controller.clock_tick(self._clocks, io, in_event_mode=self._in_event_mode)
        self._in_event_mode = False
        if flags[1]:
            raise RuntimeError(f"controller asked to terminate at t = {t}")
        try:
            vals = pl.values()
        except Exception as e:
            raise self._plant_error("values()", k, e) from e
        vals = np.asarray(vals, dtype=np.float64)
        if vals.shape != (self._py_n_values,):
            raise ValueError(f"plant ({type(pl).__name__}).values(): shape {vals.shape} at t = {t} s, "
                             f"expected ({self._py_n_values},) (the sizes in plant.outputs)")
        self._grow(k)
        row = self.data[k]
        row[0] = t
        row[1] = k
        row[2:2 + m] = self._tau
        for _, b, idx in self._blocks:
            row[idx] = b.read()
        row[self._py_cols] = vals

    def _step_python(self) -> None:
        k = self.k
        t = self.time(k)
        h = self.time(k + 1) - t
        pl = self.plant
        try:
            pl.set_tau(self._tau.copy())  # Gauss–Seidel: the plant gets tau_k first
        except Exception as e:
            raise self._plant_error("set_tau(tau)", k, e) from e
        try:
            pl.do_step(t, h)
        except Exception as e:
            raise self._plant_error(f"do_step(t = {t}, h = {h})", k, e) from e
        self.plant_time = t + h
        self._step_fmus((self.controller,), t, h)

    @contextlib.contextmanager
    def _fmi(self, *fmus):
        """FMI calls on ``fmus``: an ``FMICallException`` becomes :class:`FmuError`
        with the reason the failing FMU logged."""
        marks = [len(f.log) for f in fmus]
        try:
            yield
        except FmuError:
            raise
        except FMICallException as e:
            # the FMU that logged an error is the one that failed
            for f, mk in zip(fmus, marks):
                if any(m[0] >= 2 for m in f.log[mk:]):
                    raise f.error_from(e, mk) from e
            raise fmus[0].error_from(e, marks[0]) from e

    def _setup(self, controller_fmu, plant_fmu, scenario, law, friction_enforced,
               controller_parameters, plant_parameters, parameters, logging_on):
        self.controller = Fmu3(controller_fmu, "controller", event_mode_used=True,
                               logging_on=logging_on, reuse_extracted=self._reuse_extracted)
        _check_role(self.controller, "controller_fmu", _CONTROLLER_NEEDS, "plant")
        bus = self.coupling == "bus"
        self.plant = Fmu3(plant_fmu, "plant", logging_on=logging_on,
                          event_mode_used=True if bus else None,
                          reuse_extracted=self._reuse_extracted)
        _check_role(self.plant, "plant_fmu", _PLANT_NEEDS, "controller")
        c, p = self.controller, self.plant

        # -- resolve names once --------------------------------------------------
        self.m = c.size("q")
        self.n = c.size("contact_valid")
        for name, fmu, size in (("tau", c, self.m), ("tau", p, self.m), ("q", p, self.m),
                                ("p_fc", c, 3 * self.n), ("p_fc", p, 3 * self.n),
                                ("contact_valid", p, self.n), ("n_g", c, 3), ("n_g", p, 3)):
            if fmu.size(name) != size:
                raise ValueError(f"{fmu.model_identifier}.{name}: size {fmu.size(name)}, expected {size}")
        self._c_in_f64 = c.block(["q", "n_g", "p_fc"])
        self._c_in_bool = c.block(["contact_valid"])
        self._c_tau = c.block(["tau"])
        self._p_tau = p.block(["tau"])
        self._clocks = ["joints_clock", "contacts_clock"]

        # -- recorded signals: time, tick, controller.tau, controller outputs that
        #    are not clocked, plant outputs; each group sorted by value reference.
        columns = ["time", "tick"]
        columns += [f"controller.tau[{i}]" for i in range(self.m)]
        self._blocks = []  # (fmu, Block, column indices)

        def add_outputs(fmu, prefix, names):
            by_type = {}
            for nme in names:
                t = fmu.variable(nme).type
                by_type.setdefault("Int64" if t == "Enumeration" else t, []).append(nme)
            start = len(columns)
            for nme in names:
                if fmu.is_array(nme):
                    columns.extend(f"{prefix}.{nme}[{i}]" for i in range(fmu.size(nme)))
                else:
                    columns.append(f"{prefix}.{nme}")
            # column index of every element, in name order
            col_of, pos = {}, start
            for nme in names:
                col_of[nme] = np.arange(pos, pos + fmu.size(nme))
                pos += fmu.size(nme)
            for t, group in by_type.items():
                b = fmu.block(group)
                idx = np.concatenate([col_of[g] for g in group])
                self._blocks.append((fmu, b, idx))
            return by_type

        add_outputs(c, "controller", c.outputs(clocked=False))
        p_types = add_outputs(p, "plant", p.outputs())
        self.columns = columns
        # the plant's sensor signals inside its output blocks
        self._p_f64 = next(b for f, b, _ in self._blocks if f is p and b.type == "Float64")
        self._p_bool = next(b for f, b, _ in self._blocks if f is p and b.type == "Boolean")
        for needed in ("q", "n_g", "p_fc"):
            if needed not in self._p_f64.slices:
                raise ValueError(f"plant output {needed} missing")
        if "contact_valid" not in self._p_bool.slices:
            raise ValueError("plant output contact_valid missing")
        del p_types
        self._sens = np.concatenate([np.arange(self._p_f64.n_values)[self._p_f64.slices[s]]
                                     for s in ("q", "n_g", "p_fc")])
        self._valid = self._p_bool.slices["contact_valid"]
        self._p_fc_in_sens = slice(self.m + 3, self.m + 3 + 3 * self.n)

        # -- parameters (Instantiated state) -----------------------------------------
        if law is not None:
            c.set("law", law)
        if scenario is not None:
            p.set("scenario", scenario)
        if friction_enforced is not None:
            p.set("friction_enforced", bool(friction_enforced))
        for k, v in (controller_parameters or {}).items():
            c.set(k, v)
        for k, v in (plant_parameters or {}).items():
            p.set(k, v)
        for k, v in (parameters or {}).items():
            routed = False
            if k in c.vars:
                c.set(k, v)
                routed = True
            if k in p.vars:
                p.set(k, v)
                routed = True
            if not routed:
                raise KeyError(f"parameter {k!r} is in neither FMU")
        if bus:
            for fmu, arg in ((c, "controller_fmu"), (p, "plant_fmu")):
                missing = [n for n in _CAN + ("coupling", "bus_joint_map") if n not in fmu.vars]
                if missing:
                    raise ValueError(f"{arg}: {fmu.path} ({fmu.model_identifier}) has no CAN bus "
                                     f"terminal ({', '.join(missing)}): coupling='bus' needs the "
                                     f"FMI 3.0 FMUs of this source tree")
                fmu.set("coupling", COUPLINGS["bus"])
                if self._joint_map is not None:
                    fmu.set("bus_joint_map", self._joint_map)
            self._bus_vr = {(id(f), n): f.vr(n) for f in (c, p) for n in _CAN}
            self._tau_hold = c.block(["tau_hold"])
            self._bus_state = c.block(["bus_state"])
            # the plant first: the controller's gravity direction is the plant's
            # n_g after its initialisation (as the HIL runner takes the scenario's)
            with self._fmi(p):
                p.slave.enterInitializationMode(startTime=self.t0, stopTime=self.t_end)
                p.slave.exitInitializationMode()  # eventModeUsed: Event Mode at t0
                self.plant_scales = published_scales(p, "plant_fmu")
                self.contact_mu = float(p.get("contact_mu")) if "contact_mu" in p.vars else None
                n_g = p.get("n_g")
            c.set("bus_gravity_direction", [float(x) for x in n_g])

        # -- initialise ------------------------------------------------------------
        ctl_scales = self._initialize_controller(c)
        if bus:
            plant_ts = float(p.get("sample_period"))
            if not math.isclose(plant_ts, self.sample_period, rel_tol=1e-12, abs_tol=0.0):
                raise ValueError(
                    f"coupling='bus': the controller's sample_period = {self.sample_period} s, the "
                    f"plant's = {plant_ts} s; the hand reports once per plant period and the "
                    f"controller answers each report, so both must be equal")
        else:
            with self._fmi(p):
                p.slave.enterInitializationMode(startTime=self.t0, stopTime=self.t_end)
                p.slave.exitInitializationMode()
                if p.event_mode_used:
                    p.update_discrete_states_until_settled()
                    p.slave.fmi3EnterStepMode(p.slave.component)
                # what the plant built from its scenario and overrides (its calculated
                # parameters), read after initialisation
                self.plant_scales = published_scales(p, "plant_fmu")
                self.contact_mu = float(p.get("contact_mu")) if "contact_mu" in p.vars else None
        check_scales(ctl_scales, self.plant_scales, scenario)
        # what the run is, as the FMUs have it (defaults included), for Results.info
        law_now = int(c.get("law")) if "law" in c.vars else law
        self.info = {
            "scenario": p.get("scenario") if "scenario" in p.vars else scenario,
            "law": LAW_NAMES[law_now] if law_now in range(len(LAW_NAMES)) else law_now,
            "friction_enforced": (bool(p.get("friction_enforced")) if "friction_enforced" in p.vars
                                  else friction_enforced),
            "t0": self.t0, "t_end": self.t_end, "sample_period": self.sample_period,
            "contact_mu": self.contact_mu, "coupling": self.coupling, "plant": "fmu",
        }
        self._loop_fmus = (c, p)  # the FMUs a tick calls

        self.n_steps = n_steps(self.t0, self.sample_period, self.t_end)
        # rows are allocated as the run goes (doubling), not for t_end up front:
        # a long t_end costs memory only for the ticks actually run
        self.data = np.full((min(self.n_steps + 1, _INITIAL_ROWS), len(columns)), np.nan)
        self.k = 0  # next tick to compute
        self._first = 0  # first recorded tick (> 0 after resume_from)
        self._in_event_mode = True
        self._tau = np.zeros(self.m)

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("CoSimulation is closed: its FMU instances were freed")

    # -- the loop ------------------------------------------------------------------

    def time(self, k: int) -> float:
        return self.t0 + k * self.sample_period

    def _grow(self, k: int) -> None:
        if k >= self.data.shape[0]:
            rows = min(self.n_steps + 1, max(2 * self.data.shape[0], k + 1))
            grown = np.full((rows, self.data.shape[1]), np.nan)
            grown[: self.data.shape[0]] = self.data
            self.data = grown

    # -- the bus coupling ----------------------------------------------------------

    def _take_tx(self, fmu, known_active: bool) -> tuple[bool, bytes]:
        """In Event Mode: ``fmi3GetClock(CAN.Tx_Clock)`` (skipped if ``known_active``)
        and, if it ticked, ``fmi3GetBinary(CAN.Tx_Data)``."""
        s = fmu.slave
        active = known_active or bool(s.getClock([self._bus_vr[(id(fmu), "CAN.Tx_Clock")]])[0])
        if not active:
            return False, b""
        value = s.getBinary([self._bus_vr[(id(fmu), "CAN.Tx_Data")]])[0]
        return True, bytes(value or b"")

    def _deliver(self, fmu, ops: bytes) -> None:
        """In Event Mode: ``fmi3SetClock(CAN.Rx_Clock)``, ``fmi3SetBinary(CAN.Rx_Data)``."""
        if not ops:
            return
        s = fmu.slave
        s.setClock([self._bus_vr[(id(fmu), "CAN.Rx_Clock")]], [True])
        s.setBinary([self._bus_vr[(id(fmu), "CAN.Rx_Data")]], [ops])

    def _exchange(self, t: float) -> None:
        c, p = self.controller, self.plant
        p_again = c_again = False
        for _ in range(MAX_BUS_ROUNDS):
            _, frames = self._take_tx(p, p_again)
            self._deliver(c, frames)
            _, answer = self._take_tx(c, c_again)
            self._deliver(p, answer)
            for fmu in (c, p):
                flags = fmu.update_discrete_states_until_settled()
                if flags[1]:
                    raise RuntimeError(f"{fmu.model_identifier}: fmi3UpdateDiscreteStates at t = {t} "
                                       f"asked to terminate the simulation")
            p_again = bool(p.slave.getClock([self._bus_vr[(id(p), "CAN.Tx_Clock")]])[0])
            c_again = bool(c.slave.getClock([self._bus_vr[(id(c), "CAN.Tx_Clock")]])[0])
            if not (p_again or c_again):
                return
        who = "controller" if c_again else "plant"
        raise RuntimeError(f"{who}: CAN.Tx_Clock still ticks at t = {t} after {MAX_BUS_ROUNDS} "
                           f"rounds of the bus exchange and fmi3UpdateDiscreteStates")

    def _tick_bus(self) -> None:
        k = self.k
        t = self.time(k)
        self._exchange(t)
        self._tau[:] = self._tau_hold.read()
        self._grow(k)
        row = self.data[k]
        row[0] = t
        row[1] = k
        row[2:2 + self.m] = self._tau
        for fmu, b, idx in self._blocks:
            row[idx] = b.read()
        if int(self._bus_state.read()[0]) == 3:
            self.k = k + 1  # the row of the stop is kept
            reason = int(self.controller.get("bus_stop_reason"))
            raise BusStopped(reason, t)

    def _step_bus(self) -> None:
        k = self.k
        t = self.time(k)
        h = self.time(k + 1) - t
        self._step_both(t, h, enter_step_mode=True)
        for fmu in (self.plant, self.controller):
            fmu.slave.fmi3EnterEventMode(fmu.slave.component)

    # -- the arrays coupling ---------------------------------------------------------

    def _tick(self) -> None:
        if self.coupling == "bus":
            self._tick_bus()
            return
        k = self.k
        c = self.controller
        f64 = self._p_f64.read()
        sens = f64[self._sens]
        pbool = self._p_bool.read()
        valid = pbool[self._valid]
        if self.tactile_hook is not None:
            valid = np.array(valid, dtype=bool)
            p_fc = sens[self._p_fc_in_sens].reshape(self.n, 3)  # sens is a copy
            self.tactile_hook(k, self.time(k), p_fc, valid)
            sens[self._p_fc_in_sens] = p_fc.ravel()
        cin, cbool, ctau = self._c_in_f64, self._c_in_bool, self._c_tau

        def io():
            cin.write(sens)
            cbool.write(valid)
            self._tau[:] = ctau.read()

        flags = c.clock_tick(self._clocks, io, in_event_mode=self._in_event_mode)
        self._in_event_mode = False
        if flags[1]:
            raise RuntimeError(f"controller asked to terminate at t = {self.time(k)}")
        self._grow(k)
        row = self.data[k]
        row[0] = self.time(k)
        row[1] = k
        row[2:2 + self.m] = self._tau
        for fmu, b, idx in self._blocks:
            if b is self._p_f64:
                row[idx] = f64
            elif b is self._p_bool:
                row[idx] = pbool
            else:
                row[idx] = b.read()

    def _step(self) -> None:
        if self.coupling == "bus":
            self._step_bus()
            return
        k = self.k
        t = self.time(k)
        h = self.time(k + 1) - t
        self._p_tau.write(self._tau)  # Gauss–Seidel: the plant gets tau_k first
        self._step_both(t, h)

    def _step_both(self, t: float, h: float, enter_step_mode: bool = False) -> None:
        """fmi3DoStep(t, h) on the plant, then the controller (:meth:`_step_fmus`)."""
        self._step_fmus((self.plant, self.controller), t, h, enter_step_mode)

    def _step_fmus(self, fmus, t: float, h: float, enter_step_mode: bool = False) -> None:
        """fmi3DoStep(t, h) on each of ``fmus`` in order (each entering Step Mode first
        when asked); a failed call is that FMU's error with its own log, a step that
        terminates or returns early is an error."""
        for fmu in fmus:
            mark = len(fmu.log)
            try:
                if enter_step_mode:
                    fmu.slave.fmi3EnterStepMode(fmu.slave.component)
                _, terminate, early, last = fmu.do_step(t, h)
            except FMICallException as e:
                # this FMU's call failed: its own reason, never the other's log
                raise fmu.error_from(e, mark) from e
            if terminate or early:
                raise RuntimeError(f"{fmu.model_identifier}: doStep at t = {t} asked to terminate "
                                   f"({terminate}) or returned early ({early}) at {last}")

    def advance_to_tick(self, k_stop: int) -> None:
        """Compute ticks up to (excluding) ``k_stop``, stepping after each, so that
        both FMUs end in Step Mode at ``t_{k_stop}`` (``k_stop <= n_steps``)."""
        self._check_open()
        if isinstance(k_stop, (bool, np.bool_)) or not isinstance(k_stop, (int, np.integer)):
            raise TypeError(f"k_stop: expected a tick number, got {k_stop!r}")
        if not (self.k <= k_stop <= self.n_steps):
            raise ValueError(f"k_stop: cannot advance from tick {self.k} to {k_stop} (n_steps {self.n_steps})")
        with self._fmi(*self._loop_fmus):
            while self.k < k_stop:
                self._tick()
                self._step()
                self.k += 1

    def tick_of(self, t: float) -> int:
        """The tick at (or just before) time t."""
        return min(self.n_steps, n_steps(self.t0, self.sample_period, max(t, self.t0)))

    def run(self) -> Results:
        """Run to ``t_end`` (including the last tick) and return the results."""
        self.advance_to_tick(self.n_steps)
        if self.k == self.n_steps:
            with self._fmi(*self._loop_fmus):
                self._tick()
            self.k += 1
        return self.results()

    def results(self) -> Results:
        """The rows recorded so far (after :meth:`resume_from`: from the saved tick on)."""
        return Results(self.columns, self.data[self._first: self.k].copy(), info=self.info)

    def tick_at(self, t: float) -> int:
        """The tick k with ``t_k = t`` (within 1e-9 ticks); a time off the tick grid,
        at t0 or beyond the last tick is refused naming it."""
        x = (float(t) - self.t0) / self.sample_period
        if math.isfinite(x) and x > self.n_steps + 0.5:
            raise ValueError(f"at = {t}: beyond t_end (the last tick is t = {self.time(self.n_steps)})")
        k = round(x) if math.isfinite(x) else 0
        if not math.isfinite(x) or abs(x - k) > TICK_TOLERANCE * max(1, abs(k)):
            raise ValueError(f"at = {t}: not on the tick grid t_k = {self.t0} + k*{self.sample_period} s")
        if k <= 0:
            raise ValueError(f"at = {t}: the first tick (t0 = {self.t0}): nothing to save before it")
        return int(k)

    # -- FMU state in files (another process resumes) ----------------------------------

    def save_state_to(self, directory) -> dict:
        """Save both FMU states between ticks (after :meth:`advance_to_tick`, both in
        Step Mode at ``t_k``, 0 < k <= n_steps) to ``directory`` with a manifest
        (:mod:`blindgrasp_cosim.resume`); returns the manifest. A new process
        continues with :meth:`resume_from`."""
        self._check_open()
        if self._python_plant:
            raise RuntimeError(_NO_FMU_STATES)
        if self.coupling == "bus":
            raise RuntimeError("FMU states are not saved or restored with coupling='bus'")
        if self._in_event_mode or not (0 < self.k <= self.n_steps):
            raise RuntimeError(f"save_state_to: only between ticks, after the first and before the "
                               f"last (tick {self.k} of 0..{self.n_steps})")
        d = _resume.prepare_directory(directory)
        blobs = []
        for f in (self.controller, self.plant):
            if not f.can_get_and_set_fmu_state:
                raise RuntimeError(f"{f.model_identifier} does not declare canGetAndSetFMUState")
            with self._fmi(f):
                st = f.slave.getFMUState()
                try:
                    blobs.append(bytes(f.slave.serializeFMUState(st)))
                finally:
                    f.slave.freeFMUState(st)
        manifest = {
            "format": _resume.FORMAT, "version": _resume.VERSION,
            "tick": self.k, "time": self.time(self.k), "sample_period": self.sample_period,
            "rows_recorded": self.k, "options": self._options,
            "controller": _resume.fmu_identity(self.controller, _resume.CONTROLLER_STATE, blobs[0]),
            "plant": _resume.fmu_identity(self.plant, _resume.PLANT_STATE, blobs[1]),
        }
        _resume.write_states(d, manifest, blobs[0], blobs[1])
        return manifest

    def resume_from(self, directory) -> int:
        """Restore the states saved by :meth:`save_state_to` (possibly in another
        process) into this new, initialised pair, built with the same options;
        returns the tick it continues from. The recording then starts at that
        tick. Other options, other FMUs or damaged files raise
        :class:`~blindgrasp_cosim.resume.ResumeError` naming which; bytes the FMU
        refuses raise its :class:`FmuError`."""
        self._check_open()
        if self._python_plant:
            raise RuntimeError(_NO_FMU_STATES)
        if self.coupling == "bus":
            raise RuntimeError("FMU states are not saved or restored with coupling='bus'")
        if self.k != 0 or not self._in_event_mode:
            raise RuntimeError("resume_from: only on a new CoSimulation, before any tick")
        m, cs, ps = _resume.read_states(directory)
        _resume.check_identity(directory, m, self._options, self.controller, self.plant)
        k = m["tick"]
        if m["sample_period"] != self.sample_period or k > self.n_steps or m["time"] != self.time(k):
            raise _resume.ResumeError(
                f"resume_from {directory}: tick {k} at t = {m['time']} (sample period "
                f"{m['sample_period']}) is not a tick of this run (0..{self.n_steps}, sample period "
                f"{self.sample_period})")
        for f, data in ((self.controller, cs), (self.plant, ps)):
            with self._fmi(f):
                st = f.slave.deserializeFMUState(data)
                try:
                    f.slave.setFMUState(st)
                finally:
                    f.slave.freeFMUState(st)
        self.k = self._first = k
        self._in_event_mode = False
        return k

    # -- FMU state ---------------------------------------------------------------------

    def save_state(self) -> CoSimState:
        """Save both FMU states between ticks (both in Step Mode at ``t_k``)."""
        self._check_open()
        if self._python_plant:
            raise RuntimeError(_NO_FMU_STATES)
        if self.coupling == "bus":
            raise RuntimeError("FMU states are not saved or restored with coupling='bus'")
        for f in (self.controller, self.plant):
            if not f.can_get_and_set_fmu_state:
                raise RuntimeError(f"{f.model_identifier} does not declare canGetAndSetFMUState")
        if self._in_event_mode or self.k > self.n_steps:
            raise RuntimeError("save_state only between ticks, before the end")
        return CoSimState(self.k, self.controller.slave.getFMUState(),
                          self.plant.slave.getFMUState(), self._tau)

    def restore_state(self, s: CoSimState) -> None:
        """Restore a saved state; the recording is cut back to its tick."""
        self._check_open()
        if self._python_plant:
            raise RuntimeError(_NO_FMU_STATES)
        if not isinstance(s, CoSimState):
            raise TypeError(f"s: expected a CoSimState from save_state(), got {type(s).__name__}")
        self.controller.slave.setFMUState(s.controller_state)
        self.plant.slave.setFMUState(s.plant_state)
        self.data[s.k:] = np.nan
        self.k = s.k
        self._tau[:] = s.tau
        self._in_event_mode = False

    def free_state(self, s: CoSimState) -> None:
        self._check_open()
        if self._python_plant:
            raise RuntimeError(_NO_FMU_STATES)
        if not isinstance(s, CoSimState):
            raise TypeError(f"s: expected a CoSimState from save_state(), got {type(s).__name__}")
        self.controller.slave.freeFMUState(s.controller_state)
        self.plant.slave.freeFMUState(s.plant_state)

    # -- lifetime --------------------------------------------------------------------

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._free_all()

    def _free_all(self) -> None:
        # a Python plant belongs to the caller: never closed here
        for f in ((self.controller,) if self._python_plant else (self.controller, self.plant)):
            release(f)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


#: Controller settings of the paper job (`grasp-runner paper` uses the same): the
#: joint-range check off, as the paper's model has no joint limits (the plant has no
#: joint stops; the middle finger passes its Allegro range while rolling on the box).
PAPER_CONTROLLER_PARAMETERS = {"joint_limit_tolerance": -1.0}

#: The paper's Table II (its experiments with the real hand), as controller FMU
#: parameters, with the hand model at scale 1 (the real Allegro Hand); the same
#: settings as ``grasp-runner experiments``.
TABLE_II_CONTROLLER_PARAMETERS = {
    "Kp": [200, 200, 200, 1.15, 1.15, 1.15],
    "Ki": [30, 30, 30, 0.4, 0.4, 0.4],
    "Kd": [0.005, 0.005, 0.005, 0.05, 0.05, 0.05],
    "Kf": 80.0, "mu_hat": 2.5, "rolling_angle": 0.0, "epsilon": 1.25,
    "error_bound_position": 0.005, "error_bound_orientation": 0.07,
    "length_scale": 1.0, "mass_scale": 1.0,
}


def run(controller_fmu=None, plant_fmu=None, scenario: str | None = _SCENARIO_DEFAULT,
        law="proposed", friction_enforced: bool | None = _FRICTION_DEFAULT, t_end: float = 15.0,
        parameters: Mapping | None = None, controller_parameters: Mapping | None = None,
        plant_parameters: Mapping | None = None, t0: float = 0.0,
        logging_on: bool = False, tactile_hook=None, reuse_extracted: bool = False,
        save_state_to=None, save_at: float | None = None, resume_from=None,
        coupling: str = "arrays", joint_map: str | None = None, *, plant=None) -> Results:
    """Co-simulate the pair from ``t0`` to ``t_end`` and return every output.

    ``controller_fmu``, ``plant_fmu``: paths of the two FMI 3.0 FMUs; left out, the
    ones bundled in the wheel (``fmu_path("controller")``, ``fmu_path("plant")``)::

        import blindgrasp_cosim as b
        print(b.run(scenario="paper-sim", law="proposed", t_end=1.0))   # a summary

    ``save_state_to=DIR, save_at=T``: run up to the tick at T (excluded), save both
    FMU states to DIR and return the rows before T. ``resume_from=DIR`` (with the
    same options as the run that saved): continue from the saved tick to
    ``t_end`` (or to ``save_at``), returning the rows from that tick on; the rows
    are bit for bit those of the uninterrupted run.

    ``coupling="bus"``: the FMUs exchange CAN frames through their CAN bus
    terminals (``joint_map``: the joint-mapping file's text for both, None = the
    FMUs' default); see :class:`CoSimulation`.

    ``plant=obj``: a Python plant in place of the plant FMU (``plant_fmu`` None;
    no ``scenario``, ``friction_enforced``, ``plant_parameters``, ``coupling="bus"``,
    ``joint_map``, ``save_state_to``, ``save_at``, ``resume_from``); see
    :class:`CoSimulation` and :class:`blindgrasp_cosim.plant.PythonPlant`. The caller
    owns ``obj`` and closes it::

        from blindgrasp_cosim import FmuPlant, run
        with FmuPlant("target/fmu/HandObjectPlant.fmu", scenario="paper-sim") as p:
            r = run("target/fmu/BlindGraspController.fmu", plant=p, t_end=1.0,
                    controller_parameters=PAPER_CONTROLLER_PARAMETERS)

    Example::

        from blindgrasp_cosim import run
        r = run("target/fmu/BlindGraspController.fmu", "target/fmu/HandObjectPlant.fmu",
                scenario="paper-sim", law="proposed", friction_enforced=False, t_end=15.0,
                parameters={"epsilon": 0.3},
                controller_parameters=PAPER_CONTROLLER_PARAMETERS)
        beta = r["plant.required_friction"]        # (N+1, n) array
        e = r["controller.task_error"]             # (N+1, 6)
        r.to_csv("out/proposed.csv")
    """
    if plant is not None and not (save_state_to is None and save_at is None and resume_from is None):
        raise RuntimeError(f"save_state_to / save_at / resume_from: {_NO_FMU_STATES}")
    with CoSimulation(controller_fmu, plant_fmu, scenario=scenario, law=law,
                      friction_enforced=friction_enforced, parameters=parameters,
                      controller_parameters=controller_parameters,
                      plant_parameters=plant_parameters, t0=t0, t_end=t_end,
                      logging_on=logging_on, tactile_hook=tactile_hook,
                      reuse_extracted=reuse_extracted, coupling=coupling,
                      joint_map=joint_map, plant=plant) as cs:
        if (save_state_to is None) != (save_at is None):
            raise ValueError("save_state_to and save_at go together")
        if resume_from is not None:
            cs.resume_from(resume_from)
        if save_state_to is None:
            return cs.run()
        k = cs.tick_at(save_at)
        if k <= cs.k:
            raise ValueError(f"save_at = {save_at}: not after the resumed tick {cs.k}")
        _resume.prepare_directory(save_state_to)
        cs.advance_to_tick(k)
        cs.save_state_to(save_state_to)
        return cs.results()


def save_restore_rerun(controller_fmu=None, plant_fmu=None, t_save: float = 5.0, **kwargs):
    """Run to ``t_save``, save both FMU states, run on to ``t_end`` (result A),
    restore, rerun to ``t_end`` (result B). Returns ``(A, B, k_save)``; A and B
    should be identical."""
    with CoSimulation(controller_fmu, plant_fmu, **kwargs) as cs:
        k_save = cs.tick_of(t_save)
        cs.advance_to_tick(k_save)
        state = cs.save_state()
        a = cs.run()
        cs.restore_state(state)
        b = cs.run()
        cs.free_state(state)
        return a, b, k_save
