"""One FMI 3.0 Co-Simulation instance over fmpy's low-level ``FMU3Slave`` API.

:class:`Fmu3` adds what a master needs on top of ``FMU3Slave``: variables by
name, array sizes, *blocks* (several variables of one type read or written in a
single ``fmi3Get*``/``fmi3Set*`` call into a preallocated ctypes buffer, viewed
as a numpy array: this keeps the per-tick Python overhead low), clocks, the
spec's call sequence at a clock tick (:meth:`Fmu3.clock_tick`), FMU state and
the FMU's log messages (collected in :attr:`Fmu3.log`).

fmpy raises :class:`fmpy.fmi1.FMICallException` (with ``.function`` and
``.status``) whenever a call returns Discard, Error or Fatal. The master turns it
into :class:`FmuError` (a subclass), which also carries the reason the FMU logged
(``.reason``, e.g. ``"object.mass_kg: must be finite and > 0"``) and the FMU's
name. :func:`call_status` turns a call into its status code, for tests that
provoke errors on purpose.
"""

from __future__ import annotations

import ctypes
import math
import shutil
from typing import Callable, Iterable, Sequence

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Clock, fmi3Float64, fmi3ValueReference

#: ctypes element type, fmpy raw function name suffix, numpy dtype, per FMI type
_TYPES = {
    "Float32": (ctypes.c_float, "Float32", np.float32),
    "Float64": (ctypes.c_double, "Float64", np.float64),
    "Int8": (ctypes.c_int8, "Int8", np.int8),
    "UInt8": (ctypes.c_uint8, "UInt8", np.uint8),
    "Int16": (ctypes.c_int16, "Int16", np.int16),
    "UInt16": (ctypes.c_uint16, "UInt16", np.uint16),
    "Int32": (ctypes.c_int32, "Int32", np.int32),
    "UInt32": (ctypes.c_uint32, "UInt32", np.uint32),
    "Int64": (ctypes.c_int64, "Int64", np.int64),
    "UInt64": (ctypes.c_uint64, "UInt64", np.uint64),
    "Enumeration": (ctypes.c_int64, "Int64", np.int64),
    "Boolean": (fmi3Boolean, "Boolean", np.bool_),
}

#: FMI status codes
OK, WARNING, DISCARD, ERROR, FATAL = range(5)

MAX_EVENT_ITERATIONS = 100


class FmuError(FMICallException):
    """An FMI call returned Discard, Error or Fatal; carries what the FMU logged.

    Attributes: ``fmu`` (model identifier), ``function`` (the ``fmi3*`` call),
    ``status`` (FMI status code), ``reason`` (the FMU's logged messages, joined;
    empty if it logged none) and ``messages`` (the (status, category, message)
    tuples)."""

    def __init__(self, fmu: str, function: str, status: int,
                 messages: Sequence[tuple[int, str, str]]):
        super().__init__(function, status)
        self.fmu = fmu
        self.messages = list(messages)
        self.reason = "; ".join(m for _, _, m in self.messages)

    def __str__(self) -> str:
        names = {1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal"}
        st = names.get(int(self.status), str(self.status))
        base = f"{self.fmu}: {self.function} returned {st}"
        return f"{base}: {self.reason}" if self.reason else base


#: The integer ranges of the FMI integer types, for range checks before a set.
_INT_RANGES = {
    "Int8": (-2**7, 2**7 - 1), "UInt8": (0, 2**8 - 1),
    "Int16": (-2**15, 2**15 - 1), "UInt16": (0, 2**16 - 1),
    "Int32": (-2**31, 2**31 - 1), "UInt32": (0, 2**32 - 1),
    "Int64": (-2**63, 2**63 - 1), "UInt64": (0, 2**64 - 1),
    "Enumeration": (-2**63, 2**63 - 1),
}


def check_value(name: str, fmi_type: str, value, n: int):
    """``value`` as a flat numpy array of ``n`` elements of ``fmi_type``, or
    TypeError/ValueError naming ``name``: no silent truncation, wrap-around,
    rounding or truthiness (``"false"`` is not True)."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name}: expected a {fmi_type} value, got the string {value!r}")
    arr = np.atleast_1d(np.asarray(value, dtype=object)).ravel()
    if arr.size == 1 and n > 1:
        arr = np.full(n, arr[0], dtype=object)
    if arr.size != n:
        raise ValueError(f"{name}: {arr.size} values for {n} element(s)")
    out = []
    for x in arr:
        if fmi_type == "Boolean":
            if not isinstance(x, (bool, np.bool_)):
                raise TypeError(f"{name}: expected True or False, got {x!r}")
            out.append(bool(x))
        elif fmi_type in _INT_RANGES:
            if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, np.integer)):
                if isinstance(x, (float, np.floating)) and float(x).is_integer():
                    x = int(x)
                else:
                    raise TypeError(f"{name}: expected an integer ({fmi_type}), got {x!r}")
            lo, hi = _INT_RANGES[fmi_type]
            if not lo <= int(x) <= hi:
                raise ValueError(f"{name}: {int(x)} is outside the {fmi_type} range [{lo}, {hi}]")
            out.append(int(x))
        elif fmi_type in ("Float64", "Float32"):
            if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating)):
                raise TypeError(f"{name}: expected a number, got {x!r}")
            out.append(float(x))
        else:
            raise TypeError(f"{name}: type {fmi_type} cannot be set from {x!r}")
    return out


def call_status(fn: Callable[[], object]) -> int:
    """Run ``fn`` and return the FMI status it produced (0 if it did not raise)."""
    try:
        fn()
    except FMICallException as e:
        return int(e.status)
    return OK


def variable_size(v) -> int:
    """Flattened number of elements of an fmpy ``ModelVariable``."""
    n = 1
    for d in v.dimensions or []:
        if d.start is not None:
            n *= int(d.start)
        elif d.variable is not None and d.variable.start is not None:
            n *= int(d.variable.start)
        else:
            raise ValueError(f"{v.name}: cannot size dimension {d}")
    return n


class Block:
    """Variables of one FMI type, read/written with one call each.

    ``values`` is a numpy view on the ctypes buffer: valid until the next
    :meth:`read` (copy it to keep it).
    """

    def __init__(self, fmu: "Fmu3", names: Sequence[str]):
        if not names:
            raise ValueError("empty block")
        vs = [fmu.variable(n) for n in names]
        types = {("Int64" if v.type == "Enumeration" else v.type) for v in vs}
        if len(types) != 1:
            raise ValueError(f"mixed types in one block: {names} {types}")
        t = types.pop()
        if t not in _TYPES:
            raise TypeError(f"{names}: type {t} has no block access")
        ctype, suffix, dtype = _TYPES[t]
        self.type = t
        self.names = list(names)
        self.sizes = [variable_size(v) for v in vs]
        self.n_values = sum(self.sizes)
        self._vrs = (fmi3ValueReference * len(vs))(*[v.valueReference for v in vs])
        self._n_vrs = len(vs)
        self._buf = (ctype * self.n_values)()
        self.values = np.ctypeslib.as_array(self._buf) if t != "Boolean" else None
        self._get = getattr(fmu.slave, "fmi3Get" + suffix)
        self._set = getattr(fmu.slave, "fmi3Set" + suffix)
        self._fmu = fmu
        offs = np.cumsum([0] + self.sizes)
        #: name -> slice into the block's values
        self.slices = {n: slice(int(offs[i]), int(offs[i + 1])) for i, n in enumerate(names)}

    def read(self) -> np.ndarray:
        """One ``fmi3Get<Type>`` for all variables; returns the values."""
        self._get(self._fmu.slave.component, self._vrs, self._n_vrs, self._buf, self.n_values)
        if self.values is None:  # Boolean: ctypes c_bool array → numpy bool copy
            return np.array(self._buf[:], dtype=np.bool_)
        return self.values

    def write(self, values) -> None:
        """One ``fmi3Set<Type>`` for all variables (``values``: n_values elements)."""
        if len(values) != self.n_values:
            raise ValueError(f"{self.names}: {len(values)} values for {self.n_values} elements")
        if self.values is None:
            for i, x in enumerate(values):
                self._buf[i] = bool(x)
        else:
            self.values[:] = values
        self._set(self._fmu.slave.component, self._vrs, self._n_vrs, self._buf, self.n_values)


class Fmu3:
    """An extracted, instantiated FMI 3.0 Co-Simulation FMU.

    Parameters
    ----------
    path : str
        The ``.fmu`` file.
    instance_name : str
    event_mode_used : bool or None
        ``eventModeUsed``; ``None`` = the FMU's ``hasEventMode``.
    logging_on : bool
        ``loggingOn``; messages are appended to :attr:`log` (and printed if
        ``print_log``).
    reuse_extracted : bool
        False (default): extract the FMU into a fresh directory, removed by
        :meth:`free`. True: use one extraction and one parsed modelDescription per
        process and file (:func:`extracted`), kept until the process ends (for
        campaigns that instantiate the same FMU thousands of times).
    """

    def __init__(self, path, instance_name: str, event_mode_used: bool | None = None,
                 logging_on: bool = False, print_log: bool = False,
                 reuse_extracted: bool = False):
        if not isinstance(path, (str, bytes)) and not hasattr(path, "__fspath__"):
            raise TypeError(f"{instance_name} FMU: expected a path, got {path!r}")
        self.path = str(path)
        import os
        if not os.path.isfile(self.path):
            raise FileNotFoundError(f"{instance_name} FMU: no file {self.path}")
        if reuse_extracted:
            unzipdir, self.md = extracted(self.path)
        else:
            self.md = read_model_description(self.path)
        cs = self.md.coSimulation
        if cs is None:
            raise ValueError(f"{path}: no CoSimulation interface")
        self.model_identifier = cs.modelIdentifier
        self.has_event_mode = bool(cs.hasEventMode)
        self.can_get_and_set_fmu_state = bool(getattr(cs, "canGetAndSetFMUstate", False))
        self.event_mode_used = self.has_event_mode if event_mode_used is None else event_mode_used
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.log: list[tuple[int, str, str]] = []
        self._print_log = print_log
        self._freed = True  # until instantiated: free() has nothing to do
        self._owns_unzipdir = not reuse_extracted
        self._unzipdir = unzipdir if reuse_extracted else extract(self.path)
        self._pool_key = (self._unzipdir, instance_name) if reuse_extracted else None
        pooled = _SLAVES.get(self._pool_key) if reuse_extracted else None
        if pooled:
            self.slave = pooled.pop()  # library loaded, previous instance freed
        else:
            self.slave = FMU3Slave(guid=self.md.guid, unzipDirectory=self._unzipdir,
                                   modelIdentifier=self.model_identifier,
                                   instanceName=instance_name)
        mark = len(self.log)
        try:
            self.slave.instantiate(loggingOn=logging_on, eventModeUsed=self.event_mode_used,
                                   logMessage=self._on_log)
        except Exception as e:
            if self._owns_unzipdir:
                shutil.rmtree(self._unzipdir, ignore_errors=True)
            raise FmuError(self.model_identifier, "fmi3InstantiateCoSimulation", ERROR,
                           self.messages_since(mark)) from e
        self._freed = False

    @property
    def freed(self) -> bool:
        """Whether the instance was freed (any further call would use a dangling pointer)."""
        return self._freed

    def messages_since(self, mark: int) -> list[tuple[int, str, str]]:
        """Log messages from index ``mark`` on with status Warning or worse, worst
        first (Error/Fatal/Discard before Warning)."""
        new = [m for m in self.log[mark:] if m[0] >= WARNING]
        bad = [m for m in new if m[0] >= DISCARD]
        return bad or new

    def error_from(self, e: FMICallException, mark: int) -> FmuError:
        """``e`` with the reason this FMU logged since ``mark``."""
        if isinstance(e, FmuError):
            return e
        return FmuError(self.model_identifier, str(getattr(e, "function", "?")),
                        int(getattr(e, "status", ERROR)), self.messages_since(mark))

    # -- logging ---------------------------------------------------------------

    def _on_log(self, env, status, category, message):
        cat = category.decode("utf-8", "replace") if category else ""
        msg = message.decode("utf-8", "replace") if message else ""
        self.log.append((int(status), cat, msg))
        if self._print_log:
            print(f"[{self.slave.instanceName}:{status}:{cat}] {msg}")

    # -- variables ---------------------------------------------------------------

    def variable(self, name: str):
        try:
            return self.vars[name]
        except KeyError:
            raise KeyError(f"{self.model_identifier}: no variable named {name!r}") from None

    def vr(self, name: str) -> int:
        return self.variable(name).valueReference

    def size(self, name: str) -> int:
        return variable_size(self.variable(name))

    def is_array(self, name: str) -> bool:
        return bool(self.variable(name).dimensions)

    def block(self, names: Sequence[str]) -> Block:
        return Block(self, names)

    def get(self, name: str):
        """Read one variable (numpy array for arrays, a scalar otherwise)."""
        v = self.variable(name)
        if v.type == "String":
            return self.slave.getString([v.valueReference])[0]
        if v.type == "Clock":
            return bool(self.slave.getClock([v.valueReference])[0])
        vals = Block(self, [name]).read().copy()
        return vals if v.dimensions else vals[0].item()

    def set(self, name: str, value) -> None:
        """Set one variable from a Python value (scalars broadcast to arrays)."""
        v = self.variable(name)
        if v.type == "String":
            if not isinstance(value, str):
                raise TypeError(f"{name}: expected a string, got {value!r}")
            self.slave.setString([v.valueReference], [value])
            return
        n = variable_size(v)
        values = check_value(name, v.type, value, n)
        mark = len(self.log)
        try:
            Block(self, [name]).write(values)
        except FMICallException as e:
            raise self.error_from(e, mark) from e

    def outputs(self, clocked: bool | None = None, numeric_only: bool = True) -> list[str]:
        """Output names sorted by value reference; ``clocked`` filters by having clocks."""
        out = []
        for v in sorted(self.md.modelVariables, key=lambda v: v.valueReference):
            if v.causality != "output":
                continue
            if numeric_only and v.type not in _TYPES:
                continue
            if clocked is not None and bool(v.clocks) != clocked:
                continue
            out.append(v.name)
        return out

    # -- clocks and modes ----------------------------------------------------------

    def interval_decimal(self, clock: str) -> float | None:
        """``fmi3GetIntervalDecimal`` of one clock (Initialization Mode for ``fixed``);
        None if the FMU refuses."""
        vrs = (fmi3ValueReference * 1)(self.vr(clock))
        iv = (fmi3Float64 * 1)()
        q = (ctypes.c_int * 1)()
        try:
            self.slave.getIntervalDecimal(vrs, iv, q)
        except FMICallException:
            return None
        return float(iv[0])

    def set_clocks(self, names: Iterable[str]) -> None:
        names = list(names)
        vrs = (fmi3ValueReference * len(names))(*[self.vr(n) for n in names])
        on = (fmi3Clock * len(names))(*([True] * len(names)))
        self.slave.fmi3SetClock(self.slave.component, vrs, len(names), on)

    def update_discrete_states_until_settled(self, max_iterations: int = MAX_EVENT_ITERATIONS):
        """``fmi3UpdateDiscreteStates`` until ``discreteStatesNeedUpdate`` is false.
        Returns fmpy's flag tuple of the last call."""
        for _ in range(max_iterations):
            flags = self.slave.updateDiscreteStates()
            if not flags[0] or flags[1]:
                return flags
        raise RuntimeError(f"{self.model_identifier}: event iteration did not settle "
                           f"in {max_iterations} calls")

    def clock_tick(self, clocks: Sequence[str], io: Callable[[], None], in_event_mode: bool = False):
        """The spec's call sequence at a clock tick (FMI 3.0 standard, section 4.2):
        ``fmi3EnterEventMode`` (skipped if ``in_event_mode``, i.e. right after
        ``fmi3ExitInitializationMode``), ``fmi3SetClock(clocks)``, ``io()`` (set the
        clocked inputs, get the clocked outputs while the clocks are active),
        ``fmi3UpdateDiscreteStates`` until settled, ``fmi3EnterStepMode``.
        Returns the last update flags."""
        s = self.slave
        if not in_event_mode:
            s.fmi3EnterEventMode(s.component)
        if clocks:
            self.set_clocks(clocks)
        io()
        flags = self.update_discrete_states_until_settled()
        s.fmi3EnterStepMode(s.component)
        return flags

    def do_step(self, t: float, h: float):
        """``fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint=False)`` (False: the
        master may restore earlier states). Returns fmpy's tuple."""
        return self.slave.doStep(t, h, noSetFMUStatePriorToCurrentPoint=False)

    # -- lifetime --------------------------------------------------------------------

    def terminate(self) -> None:
        self.slave.terminate()

    def free(self) -> None:
        if self._freed:
            return
        self._freed = True
        try:
            if self._pool_key is not None:
                # keep the library loaded for the next instance of this process
                self.slave.fmi3FreeInstance(self.slave.component)
                self.slave.component = None
                _SLAVES.setdefault(self._pool_key, []).append(self.slave)
            else:
                self.slave.freeInstance()
        finally:
            if self._owns_unzipdir:
                shutil.rmtree(self._unzipdir, ignore_errors=True)

    def __del__(self):
        try:
            self.free()
        except Exception:
            pass


_EXTRACTED: dict = {}
#: loaded FMU libraries (fmpy FMU3Slave objects without an instance), per unzip
#: directory and instance name, reused by ``Fmu3(..., reuse_extracted=True)``
_SLAVES: dict = {}


def extracted(path: str):
    """(unzip directory, modelDescription) of an FMU file, extracted once per process
    and (path, size, mtime); the directory is removed when the process exits."""
    import atexit
    import os

    st = os.stat(path)
    key = (os.path.realpath(path), st.st_size, st.st_mtime_ns)
    if key not in _EXTRACTED:
        d = extract(path)
        atexit.register(shutil.rmtree, d, True)
        _EXTRACTED[key] = (d, read_model_description(path))
    return _EXTRACTED[key]


def nan_to_none(x: float):
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else x


def release(f: Fmu3 | None) -> None:
    """Terminate and free an instance (None or already freed: nothing). A failing
    ``fmi3Terminate`` is ignored: the instance is being let go either way."""
    if f is None or f.freed:
        return
    try:
        f.terminate()
    except Exception:
        pass
    f.free()


#: What the scale check reads from both FMUs: the controller's parameters and the
#: plant's calculated parameters of these names (fmu/INTERFACE.md).
SCALE_NAMES = ("length_scale", "mass_scale")


def published_scales(fmu: Fmu3, arg: str):
    """(length_scale, mass_scale) an FMU publishes (the controller's parameters, the
    plant's calculated parameters). An FMU without them cannot be checked: that is a
    ``ValueError`` saying so, never a skipped check."""
    missing = [n for n in SCALE_NAMES if n not in fmu.vars]
    if missing:
        raise ValueError(
            f"{arg}: {fmu.path} ({fmu.model_identifier}) has no {', '.join(missing)}: the "
            f"scale check of controller and plant cannot run (an older build? the plant "
            f"publishes them since its calculated parameters 4101/4102; rebuild with "
            f"`cargo xtask fmu`)")
    return float(fmu.get("length_scale")), float(fmu.get("mass_scale"))
