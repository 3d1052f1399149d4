"""Campaign specifications: a grid and/or a seeded random sample over controller
parameters, plant parameters, scenario readings and the tactile measurement model.

A spec is a mapping (Python dict, or a TOML/JSON file with the same keys)::

    name = "eps-sweep"              # required, one safe path component (NAME_PATTERN)
    description = "..."             # optional
    seed = 1                        # campaign seed (random sample, per-run seeds)
    replicates = 1                  # runs per parameter point, each with its own seed
    samples = 0                     # random draws per grid point (needs [random])
    traces = false                  # write a per-run trace (Parquet) as well
    [base]                          # fixed values for every run
    law = "proposed"
    t_end = 1.0
    [grid]                          # cartesian product
    epsilon = [0.3, 0.6, 1.5]
    [random]                        # per draw: uniform / loguniform / choice / integers
    tactile_noise_m = { uniform = [0.0, 0.005] }

Every field is checked by :func:`validate` before any run: an unknown key or
parameter, an empty grid, a bad range or a value outside its parameter's domain
raises :class:`SpecError` naming the field (``grid.epsilon[2]``,
``random.mu.uniform``, ...).
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
import math
import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np


class SpecError(ValueError):
    """A campaign spec that cannot run; ``field`` names the offending field and
    ``path`` the spec file (when it came from one)."""

    def __init__(self, field_name: str, message: str, path: str | Path | None = None):
        where = f"campaign spec {path}" if path is not None else "campaign spec"
        super().__init__(f"{where}: `{field_name}`: {message}")
        self.field = field_name
        self.message = message
        self.path = None if path is None else str(path)


# -- the parameters a campaign can set -------------------------------------------------


@dataclass(frozen=True)
class Param:
    name: str
    target: str  # "run", "controller", "plant", "reading", "tactile"
    kind: str  # "float", "int", "bool", "choice"
    doc: str
    lo: float | None = None  # domain (inclusive unless open)
    hi: float | None = None
    lo_open: bool = False
    choices: tuple = ()
    default: Any = None

    def check(self, where: str, v) -> Any:
        """The value, normalised; SpecError naming ``where`` if it is outside the domain."""
        if self.kind == "bool":
            if isinstance(v, (bool, np.bool_)):
                return bool(v)
            raise SpecError(where, f"{self.name} must be true or false, got {v!r}")
        if self.kind == "choice":
            key = v.strip().lower() if isinstance(v, str) else v
            if key not in self.choices:
                raise SpecError(where, f"{self.name} must be one of {list(self.choices)}, got {v!r}")
            return key
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise SpecError(where, f"{self.name} must be a number, got {v!r}")
        if not math.isfinite(float(v)):
            raise SpecError(where, f"{self.name} must be finite, got {v!r}")
        if self.kind == "int":
            if float(v) != int(v):
                raise SpecError(where, f"{self.name} must be an integer, got {v!r}")
            v = int(v)
        else:
            v = float(v)
        if self.lo is not None and (v < self.lo or (self.lo_open and v == self.lo)):
            op = ">" if self.lo_open else ">="
            raise SpecError(where, f"{self.name} must be {op} {self.lo}, got {v!r}")
        if self.hi is not None and v > self.hi:
            raise SpecError(where, f"{self.name} must be <= {self.hi}, got {v!r}")
        return v


LAW_CHOICES = ("proposed", "conventional-gfo", "conventional-centroid", "gfo", "centroid")

_PARAMS = [
    # the run
    Param("law", "run", "choice", "controller law", choices=LAW_CHOICES, default="proposed"),
    Param("t_end", "run", "float", "end time [s]", 0.0, 120.0, lo_open=True, default=15.0),
    Param("hand", "run", "choice",
          "paper-10x: the paper's simulation (10x hand, paper-sim scenario, Table I); "
          "allegro: the real hand at scale 1 holding the glasses case (experiment-box "
          "scenario, Table II's settings)", choices=("paper-10x", "allegro"),
          default="paper-10x"),
    Param("friction_enforced", "run", "bool",
          "plant contact model: false = bonded (the paper's method), true = real slip",
          default=False),
    Param("plant", "run", "choice",
          "the physics engine: fmu = the project's plant FMU; mujoco = the MuJoCo plant "
          "(python/blindgrasp_mujoco; friction enforced, python engine only)",
          choices=("fmu", "mujoco"), default="fmu"),
    # controller FMU parameters
    Param("epsilon", "controller", "float", "friction-cone margin ε [N]", 0.0, 1e3),
    Param("sample_period", "controller", "float", "T_s [s]", 0.0, 0.1, lo_open=True),
    Param("Kp", "controller", "float", "K_p (all six diagonals)", 0.0, 1e6),
    Param("Ki", "controller", "float", "K_i (all six diagonals)", 0.0, 1e6),
    Param("Kd", "controller", "float", "K_d (all six diagonals)", 0.0, 1e6),
    Param("Kf", "controller", "float", "K_f", 0.0, 1e6),
    Param("mu_hat", "controller", "float", "the controller's friction estimate μ̂", 0.0, 10.0,
          lo_open=True),
    Param("rolling_angle", "controller", "float", "rolling margin α [rad]", 0.0, math.pi / 2),
    Param("friction_cone", "controller", "choice", "QP friction model",
          choices=("pyramid", "exact")),
    Param("cost", "controller", "choice", "QP cost", choices=("torque", "internal_force")),
    Param("tangent_rotation", "controller", "float",
          "rotation of the contact frames' tangent axes (and so of the friction pyramid) "
          "about the normal [rad]; 0 = primary axis along the palm's z", 0.0, math.pi / 2,
          default=0.0),
    Param("tangent_reference", "controller", "choice",
          "the contact frames' primary tangent axis: palm = the palm's z (the FMU's default); "
          "task_normal = the normal rho_z of the fingertips' plane (the same relative to the "
          "grasp in every palm frame)", choices=("palm", "task_normal"), default="palm"),
    Param("tau_limit", "controller", "float",
          "symmetric joint torque bound −tau_limit ≤ τ_j ≤ tau_limit in (18) [N m]", 0.0, 1e9, lo_open=True),
    # plant FMU parameters
    Param("mu", "plant", "float", "true friction coefficient μ", 0.0, 10.0, lo_open=True),
    Param("substeps", "plant", "int",
          "RK4 substeps per T_s (friction-enforced contacts then on fixed RK4 substeps, "
          "not the scenario's trapezoidal method)", 1, 10000),
    Param("contact_stiffness", "plant", "float", "normal stiffness k_n [N/m]", 0.0, 1e12,
          lo_open=True),
    Param("implicit_contacts", "plant", "bool",
          "true: friction-enforced contacts on the linearly implicit ROS2 (contact modes "
          "damped, impacts inelastic); false: the scenario's integrator (the adaptive "
          "trapezoidal method, which keeps them)"),
    Param("disturbance_rise_time", "plant", "float",
          "onset of w_e, tau_e and the object's weight as 3u^2 - 2u^3 over this time [s] "
          "(Assumption 6); 0: the scenario's step at t = 0", 0.0, 120.0),
    Param("support_plane", "plant", "bool",
          "true: a table plane under the object (friction enforced) catches a dropped one"),
    Param("support_depth", "plant", "float",
          "gap along gravity from the object's lowest point at t = 0 down to the table [m]",
          0.0, 100.0),
    Param("support_mu", "plant", "float", "object-table friction coefficient", 0.0, 10.0),
    # readings of the paper's unknowns (edit the scenario file and the controller's model)
    Param("gravity_on", "reading", "bool",
          "true: gravity acts on box and hand and the controller compensates it; "
          "false: Table I literal, no gravity term", default=True),
    Param("hand_mass_scale", "reading", "float",
          "hand link-mass scale of plant and controller model (the paper's '10x scaled model')",
          0.0, 1e4, lo_open=True),
    Param("palm_frame", "reading", "int",
          "the paper's frame P on the hand: -1 = the scenario's own [paper_frame]; k >= 0 = "
          "frame k of the seeded search examples/scenarios/paper-sim-frames.json (hand = "
          "paper-10x; `grasp-runner frames`)", -1, 999, default=-1),
    Param("object_offset_y_m", "reading", "float",
          "the object's centre moved along the task frame's rho_y (the box's long axis) from "
          "the scenario's p_o [m]; the contacts stay where they are", -2.0, 2.0, default=0.0),
    Param("object_offset_z_m", "reading", "float",
          "the object's centre moved along the task frame's rho_z (normal to the fingertips' "
          "plane) from the scenario's p_o [m]", -2.0, 2.0, default=0.0),
    # tactile measurement model, between the plant's outputs and the controller's inputs
    Param("tactile_noise_m", "tactile", "float",
          "contact-location noise, N(0, σ²) per component per tick [m]", 0.0, 0.1, default=0.0),
    Param("tactile_bias_m", "tactile", "float",
          "contact-location bias: a fixed vector of this length per contact, direction "
          "drawn per run [m]", 0.0, 0.1, default=0.0),
    Param("tactile_dropout", "tactile", "float",
          "probability per tick and contact that the tactile sample is lost (the controller "
          "gets the last delivered one)", 0.0, 1.0, default=0.0),
    Param("tactile_burst_len", "tactile", "int",
          "ticks a dropout event lasts for its contact (1: independent dropouts per tick); "
          "events start at the rate that loses the fraction tactile_dropout of the samples",
          1, 100000, default=1),
    Param("tactile_lost_contact", "tactile", "choice",
          "a contact whose tactile samples are lost (stale: the controller keeps the last "
          "delivered location) from tactile_lost_at_s for tactile_lost_for_s",
          choices=("none", "index", "middle", "thumb"), default="none"),
    Param("tactile_lost_at_s", "tactile", "float", "start of the lost contact's interval [s]",
          0.0, 120.0, default=0.0),
    Param("tactile_lost_for_s", "tactile", "float",
          "length of the lost contact's interval [s] (default: to the end of any run)",
          0.0, 120.0, default=120.0),
]
PARAMS: dict[str, Param] = {p.name: p for p in _PARAMS}

TOP_KEYS = {"name", "description", "seed", "replicates", "samples", "traces", "base", "grid",
            "random"}
DISTRIBUTIONS = ("uniform", "loguniform", "choice", "integers")
MAX_RUNS = 1_000_000
#: a campaign name is a directory name and part of Dask keys: one safe path component
#: (not ".", "..", hidden or option-like)
NAME_PATTERN = r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}"
#: the largest spec file read
MAX_SPEC_BYTES = 1 << 20


@dataclass(frozen=True)
class RunSpec:
    """One run: every parameter value and its seed."""

    run_id: str
    index: int
    params: dict
    seed: int


@dataclass
class Campaign:
    name: str
    description: str
    seed: int
    replicates: int
    samples: int
    traces: bool
    base: dict
    grid: dict
    random: dict
    raw: dict = field(repr=False, default_factory=dict)

    @property
    def spec_hash(self) -> str:
        return hashlib.sha256(canonical(self.raw).encode()).hexdigest()[:16]

    def expand(self) -> list[RunSpec]:
        """Every run of the campaign, in a fixed order, with stable ids (computed once,
        by :func:`validate`, which so refuses a spec whose runs collide)."""
        cached = getattr(self, "_runs", None)
        if cached is not None:
            return list(cached)
        points = []
        for g in getattr(self, "grids", [self.grid]):
            names = list(g)
            points += [dict(zip(names, vals)) for vals in itertools.product(*g.values())] \
                if names else [{}]
        rng = np.random.default_rng(self.seed)
        runs: list[RunSpec] = []
        seen: dict[str, int] = {}
        for gp in points:
            draws = [dict()] if not self.random else [
                {k: _draw(rng, d) for k, d in self.random.items()} for _ in range(self.samples)]
            for dp in draws:
                for rep in range(self.replicates):
                    params = {**self.base, **gp, **dp}
                    idx = len(runs)
                    # id and seed depend on the values, the replicate and the campaign
                    # seed only (not on the order of the runs)
                    rid = hashlib.sha1(canonical({"p": params, "rep": rep, "s": self.seed})
                                       .encode()).hexdigest()[:16]
                    seed = int(rid[:8], 16)
                    if rid in seen and dp:
                        raise SpecError(
                            "random", f"runs {seen[rid]} and {idx} drew the same values "
                            f"({params}): the [random] distributions have fewer distinct "
                            f"values than samples = {self.samples} can draw without repeats; "
                            "use fewer samples, a grid, or wider distributions")
                    if rid in seen:
                        raise SpecError("grid", f"runs {seen[rid]} and {idx} are identical "
                                                f"({params}): a grid lists a value twice")
                    seen[rid] = idx
                    runs.append(RunSpec(rid, idx, params, seed))
        self._runs = tuple(runs)
        return runs


def canonical(obj) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=_json_default)


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(f"not JSON: {o!r}")


def _draw(rng: np.random.Generator, d: tuple):
    kind, arg, param = d
    if kind == "uniform":
        v = float(rng.uniform(arg[0], arg[1]))
    elif kind == "loguniform":
        v = float(math.exp(rng.uniform(math.log(arg[0]), math.log(arg[1]))))
    elif kind == "integers":
        v = int(rng.integers(arg[0], arg[1] + 1))
    else:
        v = arg[int(rng.integers(0, len(arg)))]
    return param.check("random." + param.name, v)


def _param(where: str, name: str) -> Param:
    if name not in PARAMS:
        raise SpecError(where, f"unknown parameter {name!r}; known: {sorted(PARAMS)}")
    return PARAMS[name]


def validate(raw: Mapping) -> Campaign:
    """Check a spec completely (before any run) and return the campaign."""
    if not isinstance(raw, Mapping):
        raise SpecError("<spec>", "must be a table/mapping")
    for k in raw:
        if k not in TOP_KEYS:
            raise SpecError(k, f"unknown key; allowed: {sorted(TOP_KEYS)}")
    name = raw.get("name")
    if not isinstance(name, str) or not re.fullmatch(NAME_PATTERN, name):
        raise SpecError("name", "must be a safe single path component: 1 to 100 characters "
                                "of [A-Za-z0-9_.-], the first a letter, digit or _, "
                                f"got {name!r}")
    desc = raw.get("description", "")
    if not isinstance(desc, str):
        raise SpecError("description", "must be a string")

    def count(key, default, lo):
        v = raw.get(key, default)
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
            raise SpecError(key, f"must be an integer >= {lo}, got {v!r}")
        return int(v)

    seed = count("seed", 0, 0)
    replicates = count("replicates", 1, 1)
    samples = count("samples", 0, 0)
    traces = raw.get("traces", False)
    if not isinstance(traces, bool):
        raise SpecError("traces", f"must be true or false, got {traces!r}")

    def table(key):
        v = raw.get(key, {})
        if not isinstance(v, Mapping):
            raise SpecError(key, "must be a table/mapping")
        return v

    base = {}
    for k, v in table("base").items():
        base[k] = _param(f"base.{k}", k).check(f"base.{k}", v)
    # `grid` is one table (a cartesian product) or a list of tables (the union of
    # their products, e.g. the conventional laws without ε plus the proposed law
    # over ε)
    graw = raw.get("grid", {})
    if isinstance(graw, Mapping):
        gtables, gname = [graw], lambda j: "grid"
    elif isinstance(graw, (list, tuple)) and graw and all(isinstance(g, Mapping) for g in graw):
        gtables, gname = list(graw), lambda j: f"grid[{j}]"
    else:
        raise SpecError("grid", "must be a table or a non-empty list of tables")
    grids = []
    for j, gt in enumerate(gtables):
        grid = {}
        gn = gname(j)
        if not gt and len(gtables) > 1:
            raise SpecError(gn, "empty grid table")
        for k, vals in gt.items():
            p = _param(f"{gn}.{k}", k)
            if k in base:
                raise SpecError(f"{gn}.{k}", "also set in [base]")
            if isinstance(vals, (str, bytes, Mapping)) or not hasattr(vals, "__len__"):
                raise SpecError(f"{gn}.{k}", f"must be a list of values, got {vals!r}")
            if len(vals) == 0:
                raise SpecError(f"{gn}.{k}", "empty grid: give at least one value")
            checked = [p.check(f"{gn}.{k}[{i}]", v) for i, v in enumerate(vals)]
            if len(set(map(canonical, checked))) != len(checked):
                raise SpecError(f"{gn}.{k}", f"a value is listed twice: {list(vals)}")
            grid[k] = checked
        grids.append(grid)
    grid = {k: v for g in grids for k, v in g.items()}
    random = {}
    for k, d in table("random").items():
        where = f"random.{k}"
        p = _param(where, k)
        if k in base or k in grid:
            raise SpecError(where, "also set in [base] or [grid]")
        if not isinstance(d, Mapping) or len(d) != 1 or next(iter(d)) not in DISTRIBUTIONS:
            raise SpecError(where, f"must be one of {{{', '.join(DISTRIBUTIONS)} = ...}}, got {d!r}")
        kind, arg = next(iter(d.items()))
        where = f"{where}.{kind}"
        if kind == "choice":
            if not isinstance(arg, (list, tuple)) or len(arg) == 0:
                raise SpecError(where, "must be a non-empty list")
            arg = [p.check(f"{where}[{i}]", v) for i, v in enumerate(arg)]
        else:
            if not isinstance(arg, (list, tuple)) or len(arg) != 2:
                raise SpecError(where, f"must be [low, high], got {arg!r}")
            if p.kind not in ("float", "int"):
                raise SpecError(where, f"{k} is not numeric: use choice")
            lo, hi = (p.check(f"{where}[{i}]", v) for i, v in enumerate(arg))
            if not lo < hi:
                raise SpecError(where, f"bad range: low {lo} must be < high {hi}")
            if kind == "loguniform" and lo <= 0:
                raise SpecError(where, f"bad range: loguniform needs low > 0, got {lo}")
            if kind == "integers" and p.kind != "int":
                raise SpecError(where, f"{k} is not an integer parameter: use uniform")
            arg = (lo, hi)
        random[k] = (kind, arg, p)
    if random and samples == 0:
        raise SpecError("samples", "a [random] table needs samples >= 1")
    if samples and not random:
        raise SpecError("samples", "samples > 0 needs a [random] table")
    n = replicates * max(1, samples) * sum(math.prod(len(v) for v in g.values()) for g in grids)
    if n > MAX_RUNS:
        raise SpecError("grid", f"{n} runs exceed the limit of {MAX_RUNS}")
    # cross-field checks on every combination that a grid can produce
    values = {**{k: [v] for k, v in base.items()}, **grid}
    if "sample_period" in values:
        for ts in values["sample_period"]:
            for te in values.get("t_end", [PARAMS["t_end"].default]):
                if te < ts:
                    raise SpecError("t_end", f"t_end = {te} is shorter than sample_period {ts}")
    drawn = {}
    for k, (kind, arg, _) in random.items():
        # the values a [random] draw can take: a choice's list, an integer range's ends
        drawn[k] = list(arg) if kind in ("choice", "integers") else []
    for g in grids:
        gv = {**{k: [v] for k, v in base.items()}, **g, **drawn}
        if "mujoco" in gv.get("plant", []):
            where = ("random.plant" if "plant" in drawn else "grid.plant" if "plant" in g
                     else "base.plant")
            if False in gv.get("friction_enforced", [PARAMS["friction_enforced"].default]):
                raise SpecError(where, "plant = mujoco has no bonded contacts (MuJoCo's enforce "
                                       "friction): set friction_enforced = true")
            fmu_only = sorted(k for k in gv if k in MUJOCO_REFUSED)
            if fmu_only:
                raise SpecError(where, f"plant = mujoco: {', '.join(fmu_only)} "
                                       f"{'is a parameter' if len(fmu_only) == 1 else 'are parameters'}"
                                       f" of the plant FMU's contact model only")
        frames = [f for f in gv.get("palm_frame", []) if f >= 0]
        if frames:
            where = ("random.palm_frame" if "palm_frame" in drawn else "grid.palm_frame"
                     if "palm_frame" in g else "base.palm_frame")
            if any(h != "paper-10x" for h in gv.get("hand", [PARAMS["hand"].default])):
                raise SpecError(where, "the palm frames of the search are the paper-sim "
                                       "scenario's: palm_frame >= 0 needs hand = paper-10x")
            n_frames = len(palm_frames())
            if max(frames) >= n_frames:
                raise SpecError(where, f"frame {max(frames)} does not exist: the search file "
                                       f"has {n_frames} (0 .. {n_frames - 1})")
    plain = json.loads(canonical(dict(raw)))
    c = Campaign(name, desc, seed, replicates, samples, traces, base, grid, random, plain)
    c.grids = grids
    c.expand()  # refuses colliding runs now, not at the first run
    return c


#: Plant FMU parameters that mean nothing to the MuJoCo plant (its own contact model):
#: refused with ``plant = mujoco``.
MUJOCO_REFUSED = ("substeps", "contact_stiffness", "implicit_contacts")

#: The palm frames of the seeded search (`grasp-runner frames --seed 2026 --keep 20`), for
#: the paper-sim scenario; the campaign parameter ``palm_frame`` indexes them.
PALM_FRAMES_FILE = Path(__file__).resolve().parents[2] / "examples" / "scenarios" / "paper-sim-frames.json"


@functools.lru_cache(maxsize=1)
def palm_frames() -> tuple[dict, ...]:
    """The accepted frames of :data:`PALM_FRAMES_FILE` (``rpy_rad``, ``origin_in_palm_m``,
    ...), read once per process (each run's scenario and the spec check index them)."""
    with open(PALM_FRAMES_FILE, encoding="utf-8") as f:
        return tuple(json.load(f)["frames"])


def read_spec_text(path: str | Path) -> str:
    """The text of a spec file, checked before it is read: a regular file (not a FIFO,
    a device or a directory, which could hang or never end), at most
    :data:`MAX_SPEC_BYTES`, UTF-8. :class:`SpecError` naming the file otherwise."""
    p = Path(path)
    try:
        st = os.stat(p)
    except OSError as e:
        raise SpecError("<file>", f"cannot read: {e.strerror or e}", path=p) from None
    if not stat.S_ISREG(st.st_mode):
        kind = ("a directory" if stat.S_ISDIR(st.st_mode) else "a FIFO"
                if stat.S_ISFIFO(st.st_mode) else "a device or socket")
        raise SpecError("<file>", f"is {kind}, not a regular file", path=p)
    if st.st_size > MAX_SPEC_BYTES:
        raise SpecError("<file>", f"{st.st_size} bytes: larger than the limit of "
                                  f"{MAX_SPEC_BYTES} bytes for a spec", path=p)
    try:
        # O_NONBLOCK: a path swapped for a FIFO after the stat does not block the open
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as e:
        raise SpecError("<file>", f"cannot read: {e.strerror or e}", path=p) from None
    with os.fdopen(fd, "rb") as f:
        if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
            raise SpecError("<file>", "is not a regular file", path=p)
        data = f.read(MAX_SPEC_BYTES + 1)
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError("<file>", f"larger than the limit of {MAX_SPEC_BYTES} bytes", path=p)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError("<file>", f"not UTF-8 text (a binary file?): byte {e.start} "
                                  f"is {data[e.start]:#04x}", path=p) from None


def load(path: str | Path, overrides: Mapping | None = None) -> Campaign:
    """A spec from a .json file, or a TOML file (any other suffix), with ``overrides``
    (top-level keys, e.g. ``{"traces": True}``) applied on top. Every refusal is a
    :class:`SpecError` naming the file and the field."""
    p = Path(path)
    text = read_spec_text(p)
    if p.suffix == ".json":
        try:
            raw = json.loads(text)
        except json.JSONDecodeError as e:
            raise SpecError("<file>", f"invalid JSON: {e}", path=p) from None
    else:
        import tomllib
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise SpecError("<file>", f"invalid TOML: {e}", path=p) from None
    if overrides and isinstance(raw, Mapping):
        raw = {**raw, **overrides}
    try:
        return validate(raw)
    except SpecError as e:
        raise SpecError(e.field, e.message, path=p) from None


def describe_parameters() -> str:
    """The parameter table, for the docs and ``--list-parameters``."""
    lines = ["| name | goes to | kind | domain | meaning |", "|---|---|---|---|---|"]
    for p in _PARAMS:
        if p.kind == "choice":
            dom = ", ".join(p.choices)
        elif p.kind == "bool":
            dom = "true/false"
        else:
            lo = "" if p.lo is None else (f"({p.lo}" if p.lo_open else f"[{p.lo}")
            dom = f"{lo}, {p.hi}]"
        lines.append(f"| `{p.name}` | {p.target} | {p.kind} | {dom} | {p.doc} |")
    return "\n".join(lines)


Check = Callable[[str, Any], Any]
