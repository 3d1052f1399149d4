"""Shared helpers of tests/test_windows.py (and the aarch64 test): the packaged
FMUs' binaries for one platform, the tools, and the configuration of
``tests/hosts/pair_host.c`` written from the FMUs' modelDescription.xml."""

from __future__ import annotations

import math
import os
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from blindgrasp_cosim.fmu import variable_size  # noqa: E402  (the master's own array sizing)

HOSTS = Path(__file__).resolve().parent
MODELS = ("BlindGraspController", "HandObjectPlant")
#: binaries/<platform>/ folder and library suffix of each FMI version's platforms
PLATFORMS = {
    3: {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll"},
    2: {"linux64": ".so", "win64": ".dll"},
}


def missing(msg: str):
    """A missing tool or binary: a failure in the test command (REQUIRE_FMUS=1),
    a skip otherwise (a developer without the cross tools)."""
    if os.environ.get("REQUIRE_FMUS") == "1":
        pytest.fail(msg)
    pytest.skip(msg)


def tool(*names: str, env: str | None = None, debian: str) -> str:
    """The first of ``names`` on PATH (or an absolute path), or ``$env``."""
    if env and os.environ.get(env):
        return os.environ[env]
    for n in names:
        p = shutil.which(n) if not os.path.isabs(n) else (n if os.access(n, os.X_OK) else None)
        if p:
            return p
    missing(f"none of {', '.join(names)} found: install the Debian package {debian}")
    raise AssertionError("unreachable")


def fmu_file(fmu_dir: Path, version: int, mid: str) -> Path:
    p = fmu_dir / ("fmi2" if version == 2 else "") / f"{mid}.fmu"
    if not p.is_file():
        missing(f"{p} is missing: run `cargo xtask fmu`")
    return p


def extract_binary(fmu: Path, platform: str, suffix: str, dest: Path) -> Path:
    """``binaries/<platform>/<modelIdentifier><suffix>`` out of the packaged FMU."""
    mid = fmu.stem
    name = f"binaries/{platform}/{mid}{suffix}"
    with zipfile.ZipFile(fmu) as z:
        if name not in z.namelist():
            missing(f"{fmu} has no {name}: package the FMUs for every platform "
                    f"(`cargo xtask fmu`, issue #26)")
        dest.mkdir(parents=True, exist_ok=True)
        out = dest / f"{mid}{suffix}"
        out.write_bytes(z.read(name))
    return out


def _by_name(md):
    return {v.name: v for v in md.modelVariables}


class Signal:
    """One variable of an FMU as the host addresses it: its value references
    (one per array in FMI 3.0, one per element in FMI 2.0) and element count."""

    def __init__(self, md, name: str):
        self.name = name
        byname = _by_name(md)
        if md.fmiVersion.startswith("3"):
            v = byname[name]
            self.vrs, self.n, self.type = [v.valueReference], variable_size(v), v.type
            self.columns = ([f"{name}[{i}]" for i in range(self.n)] if v.dimensions else [name])
        else:
            els = [byname[name]] if name in byname else []
            i = 1
            while f"{name}[{i}]" in byname:
                els.append(byname[f"{name}[{i}]"])
                i += 1
            if not els:
                raise KeyError(f"{md.modelName} has no {name}")
            self.vrs, self.n, self.type = [e.valueReference for e in els], len(els), els[0].type
            self.columns = [f"{name}[{i}]" for i in range(self.n)] if len(els) > 1 or \
                f"{name}[1]" in byname else [name]

    @property
    def kind(self) -> str:
        if self.type in ("Float64", "Real"):
            return "f64"
        if self.type == "Boolean":
            return "bool"
        raise TypeError(f"{self.name}: type {self.type} is not recorded")

    def refs(self) -> str:
        return f"{len(self.vrs)} {self.n} " + " ".join(map(str, self.vrs))


def _outputs(md, clocked: bool | None):
    """Float64/Real and Boolean outputs, one name per variable (array elements of
    FMI 2.0 folded), sorted by value reference."""
    names = []
    for v in sorted(md.modelVariables, key=lambda v: v.valueReference):
        if v.causality != "output" or v.type not in ("Float64", "Real", "Boolean"):
            continue
        if clocked is not None and bool(getattr(v, "clocks", None)) != clocked:
            continue
        base = v.name.split("[", 1)[0]
        if base not in names:
            names.append(base)
    return names


FEEDBACK = ("q", "n_g", "p_fc", "contact_valid")


def write_config(path: Path, version: int, libs: dict[str, str], fmus: dict[str, Path],
                 t_end: float, controller_params: dict, plant_params: dict,
                 loads: int = 0) -> list[str]:
    """The host's configuration for the pair; returns the output's column names
    (after ``k`` and ``time``)."""
    mds = {mid: read_model_description(str(fmus[mid])) for mid in MODELS}
    c, p = mds["BlindGraspController"], mds["HandObjectPlant"]
    cv, pv = _by_name(c), _by_name(p)
    ts_var = cv["sample_period"]
    period = float(ts_var.start)
    steps = int(math.floor(t_end / period + 1e-9))
    lines = [f"fmi {version}",
             f"lib controller {libs['BlindGraspController']}",
             f"lib plant {libs['HandObjectPlant']}",
             f"token controller {c.guid}",
             f"token plant {p.guid}",
             f"period {period!r}",
             f"sample_vr {ts_var.valueReference}",
             f"steps {steps}",
             f"loads {loads}"]
    if version == 3:
        lines += [f"clock {cv[n].valueReference}" for n in ("joints_clock", "contacts_clock")]

    def param(side, md, byname, name, value):
        v = byname[name]
        t = v.type
        kind = {"Float64": "f64", "Real": "f64", "Boolean": "bool", "Int64": "int",
                "Integer": "int", "Enumeration": "int", "String": "string"}[t]
        if kind == "bool":
            value = "1" if value else "0"
        lines.append(f"param {side} {kind} {v.valueReference} {value}")

    for k, val in controller_params.items():
        param("controller", c, cv, k, val)
    for k, val in plant_params.items():
        param("plant", p, pv, k, val)
    for name in FEEDBACK:
        sp, sc = Signal(p, name), Signal(c, name)
        assert sp.n == sc.n, name
        lines.append(f"couple {sp.kind} {len(sp.vrs)} {sp.n} " + " ".join(map(str, sp.vrs)) + " "
                     + " ".join(map(str, sc.vrs)))
    tc, tp = Signal(c, "tau"), Signal(p, "tau")
    lines.append(f"tau {len(tc.vrs)} {tc.n} " + " ".join(map(str, tc.vrs)) + " "
                 + " ".join(map(str, tp.vrs)))
    columns = []
    records = []
    # FMI 3.0: the host writes tau, then the records in order; FMI 2.0: the
    # plant's records, tau, then the controller's
    c_out = [n for n in _outputs(c, clocked=False if version == 3 else None) if n != "tau"]
    p_out = _outputs(p, None)
    for side, md, names in (("plant", p, p_out), ("controller", c, c_out)):
        for n in names:
            s = Signal(md, n)
            records.append((side, s))
            lines.append(f"record {side} {s.kind} {s.refs()}")
    tau_cols = [f"controller.{x}" for x in tc.columns]
    if version == 3:
        columns = tau_cols + [f"{side}.{x}" for side, s in records for x in s.columns]
    else:
        columns = ([f"plant.{x}" for side, s in records if side == "plant" for x in s.columns]
                   + tau_cols
                   + [f"controller.{x}" for side, s in records if side == "controller"
                      for x in s.columns])
    path.write_text("\n".join(lines) + "\n")
    return columns


def read_output(path: Path, columns: list[str]):
    """(ticks, times, rows) of the host's output: rows of IEEE bit patterns."""
    ticks, rows = [], []
    for line in path.read_text().splitlines():
        f = line.split()
        ticks.append(int(f[0]))
        bits = [int(x, 16) for x in f[1:]]
        if len(bits) != len(columns) + 1:
            raise AssertionError(f"{path}: {len(bits)} numbers on a line, expected "
                                 f"{len(columns) + 1}")
        rows.append(bits)
    return ticks, rows


def as_float(bits: int) -> float:
    return struct.unpack("<d", struct.pack("<Q", bits))[0]


def by_signal(columns, rows_a, rows_b):
    """Per signal (array elements together; ``time`` first): [ticks x elements
    with different bits, largest |a - b|, largest |a|, largest ulp distance]."""
    out = {}
    for j, name in enumerate(["time"] + columns):
        key = name.split("[", 1)[0]
        s = out.setdefault(key, [0, 0.0, 0.0, 0])
        for ra, rb in zip(rows_a, rows_b):
            a, b = as_float(ra[j]), as_float(rb[j])
            s[2] = max(s[2], abs(a)) if math.isfinite(a) else s[2]
            if ra[j] != rb[j]:
                s[0] += 1
                s[1] = max(s[1], abs(a - b)) if math.isfinite(a - b) else math.inf
                s[3] = max(s[3], abs(ra[j] - rb[j]))
    return out


def compare_probe(a: Path, b: Path):
    """{function: (differing results, results, largest ulp distance)} of two
    libm_probe outputs."""
    out = {}
    for la, lb in zip(a.read_text().splitlines(), b.read_text().splitlines()):
        fa, fb = la.split(), lb.split()
        assert fa[0] == fb[0] and len(fa) == len(fb), (fa[0], fb[0])
        d = [abs(int(x, 16) - int(y, 16)) for x, y in zip(fa[1:], fb[1:]) if x != y]
        out[fa[0]] = (len(d), len(fa) - 1, max(d, default=0))
    return out


def table(stats) -> str:
    lines = [f"{'signal':40s} {'differ':>7s} {'max |d|':>10s} {'max |x|':>10s} {'|d|/|x|':>9s}"]
    for k, (n, d, x, _) in stats.items():
        lines.append(f"{k:40s} {n:7d} {d:10.3g} {x:10.3g} {d / x if x else 0.0:9.2g}")
    return "\n".join(lines)


def run(cmd, timeout, env=None, cwd=None) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, cwd=cwd)
    if r.returncode != 0:
        raise AssertionError(f"{cmd[0]} failed ({r.returncode}):\n{r.stdout[-4000:]}\n"
                             f"{r.stderr[-4000:]}")
    return r


def boot_prefix(wine64: str, server: str, env: dict, timeout: float, attempts: int = 3):
    """``wineboot --init`` in ``env``'s prefix, tried again after the prefix's
    wineserver has ended if it fails.

    With wine64 alone (no 32-bit wine) the first boot of a new prefix always
    reports the missing ``syswow64\\rundll32.exe`` and exits 0 here. On a CI
    machine it once exited 1 with "ShellExecuteEx failed: Internal error"
    while a second prefix booted fine in the same run; the cause was not
    reproduced. A second boot of the same prefix, once its wineserver has
    ended, is what a user would do. Every failure is kept and shown if none
    succeeds; the tests then check the FMUs under wine, not this step."""
    failures = []
    for _ in range(attempts):
        try:
            run([wine64, "wineboot", "--init"], timeout, env=env)
            return
        except AssertionError as e:
            failures.append(str(e))
            print(f"wineboot failed, trying again once the wineserver has ended:\n{e}",
                  file=sys.stderr)
            subprocess.run([server, "-w"], env=env, timeout=timeout, capture_output=True)
    raise AssertionError(f"wineboot failed {attempts} times:\n" + "\n---\n".join(failures))


def wine_prefix(tmp_path_factory, timeout: float):
    """A generator for a module-scoped fixture: (wine64, environment) with a
    prefix of the test module's own, its wineserver ended at teardown."""
    wine64 = tool("wine64", "/usr/lib/wine/wine64", "wine", env="WINE", debian="wine64")
    server = tool("wineserver", "/usr/lib/wine/wineserver64", env="WINESERVER", debian="wine64")
    env = dict(os.environ, WINEPREFIX=str(tmp_path_factory.mktemp("wineprefix")),
               WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=", WINEARCH="win64",
               DISPLAY="")
    try:
        boot_prefix(wine64, server, env, timeout)
        yield wine64, env
    finally:
        subprocess.run([server, "-k"], env=env, timeout=120, capture_output=True)


def _value(s: str) -> float:
    return float(s) if s else math.nan


def column_stats(head: list[str], rows_a: list[list[str]], rows_b: list[list[str]]) -> dict:
    """Per column of two CSV recordings (same columns, same rows): (rows whose
    text differs, largest absolute difference, largest finite |value| of a, 0)."""
    stats = {}
    for j, name in enumerate(head):
        nd, dmax, xmax = 0, 0.0, 0.0
        for ra, rb in zip(rows_a, rows_b):
            a, b = _value(ra[j]), _value(rb[j])
            if math.isfinite(a):
                xmax = max(xmax, abs(a))
            if ra[j] != rb[j]:
                nd += 1
                d = abs(a - b)
                dmax = max(dmax, d) if math.isfinite(d) else math.inf
        stats[name] = (nd, dmax, xmax, 0)
    return stats


ROOT = Path(__file__).resolve().parents[2]


def target_dir() -> Path:
    """Cargo's target directory ($CARGO_TARGET_DIR, relative to the checkout)."""
    t = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return t if t.is_absolute() else ROOT / t


def host_runner() -> Path:
    """This machine's grasp-runner: $GRASP_RUNNER, else target/{release,debug};
    missing (a failure under REQUIRE_FMUS) when there is none."""
    if os.environ.get("GRASP_RUNNER"):
        return Path(os.environ["GRASP_RUNNER"])
    for prof in ("release", "debug"):
        p = target_dir() / prof / "grasp-runner"
        if p.is_file():
            return p
    missing(f"no grasp-runner in {target_dir()}/{{release,debug}}: "
            f"`cargo build -p grasp-runner` (or set GRASP_RUNNER)")
    raise AssertionError("unreachable")

