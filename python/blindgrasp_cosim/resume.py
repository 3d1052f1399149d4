"""A co-simulation split across processes: both FMU states saved to a directory
between two ticks, and resumed from it in a new process.

The directory holds ``controller.fmustate`` and ``plant.fmustate`` (each FMU's
``fmi3SerializeFMUState`` bytes) and ``manifest.json``: the format and its
version, the tick ``k`` and its time, the sample period, the rows recorded before
``k``, each FMU's identity (model identifier, instantiationToken, size and SHA-256
of the ``.fmu`` file, size and SHA-256 of its state file) and the run's options
(scenario and the scenario file's hash, law, contact model, t0, t_end, every
parameter set, the tactile hook's name). The files are written under temporary
names and renamed, the manifest last.

Resuming refuses, naming what differs, before any FMU is stepped: another format
or version, a damaged state file (size or hash), an FMU of another model or
version, other options. State bytes that the FMU itself refuses raise its
:class:`~blindgrasp_cosim.fmu.FmuError` with the FMU's reason. The hashes detect
accidents (a rebuilt FMU, an edited file), not forgery.

The rows recorded after a resume are bit for bit the uninterrupted run's rows
from ``k`` on (``tests/test_resume.py``).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import stat
from pathlib import Path

import numpy as np

MANIFEST = "manifest.json"
CONTROLLER_STATE = "controller.fmustate"
PLANT_STATE = "plant.fmustate"
FORMAT = "blindgrasp-cosim-fmu-states"
VERSION = 1
_MAX_MANIFEST = 1 << 20
_MAX_STATE = 64 << 20
_MAX_HASHED = 1 << 30


class ResumeError(ValueError):
    """A state directory that cannot be saved to or resumed from (the message names
    the directory and what is wrong)."""


def _read_regular(path: Path, kind: str, limit: int) -> bytes:
    """At most ``limit`` bytes of the regular file ``path`` (a FIFO, a device or a
    directory is refused before it is opened)."""
    try:
        st = os.stat(path)
    except OSError as e:
        raise ResumeError(f"{kind} {path}: {e.strerror or e}") from None
    if not stat.S_ISREG(st.st_mode):
        raise ResumeError(f"{kind} {path}: not a regular file")
    if st.st_size > limit:
        raise ResumeError(f"{kind} {path}: {st.st_size} bytes, more than {limit}")
    with open(path, "rb") as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise ResumeError(f"{kind} {path}: more than {limit} bytes")
    return data


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _jsonable(x):
    """Parameters as JSON values (numpy arrays and scalars to lists and numbers)."""
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in sorted(x.items(), key=lambda kv: str(kv[0]))}
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in list(x)]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        v = float(x)
        return v if math.isfinite(v) else repr(v)
    return x if x is None or isinstance(x, str) else repr(x)


def run_identity(scenario, law, friction_enforced, controller_parameters, plant_parameters,
                 parameters, t0, t_end, tactile_hook) -> dict:
    """The options a run's rows depend on, as JSON values."""
    scenario_hash = None
    if isinstance(scenario, str) and os.path.isfile(scenario):
        scenario_hash = sha256_hex(_read_regular(Path(scenario), "scenario", _MAX_HASHED))
    hook = None if tactile_hook is None else getattr(
        tactile_hook, "__qualname__", type(tactile_hook).__qualname__)
    return _jsonable({
        "scenario": scenario, "scenario_hash": scenario_hash, "law": law,
        "friction_enforced": friction_enforced,
        "controller_parameters": dict(controller_parameters or {}),
        "plant_parameters": dict(plant_parameters or {}),
        "parameters": dict(parameters or {}),
        "t0": float(t0), "t_end": float(t_end), "tactile_hook": hook,
    })


def fmu_identity(fmu, state_file: str, state: bytes) -> dict:
    data = _read_regular(Path(fmu.path), "FMU", _MAX_HASHED)
    return {
        "model_identifier": fmu.model_identifier,
        "instantiation_token": fmu.md.guid,
        "fmu_path": fmu.path, "fmu_size": len(data), "fmu_hash": sha256_hex(data),
        "state_file": state_file, "state_size": len(state), "state_hash": sha256_hex(state),
    }


def _write_atomic(directory: Path, name: str, data: bytes) -> None:
    tmp = directory / f".{name}.tmp"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, directory / name)
    except OSError as e:
        raise ResumeError(f"save_state_to {directory}: writing {name}: {e.strerror or e}") from None


def prepare_directory(directory) -> Path:
    """Create ``directory`` (and check that it takes files) before a run saves to it."""
    d = Path(directory)
    if d.exists() and not d.is_dir():
        raise ResumeError(f"save_state_to {d}: exists and is not a directory")
    try:
        d.mkdir(parents=True, exist_ok=True)
        probe = d / ".blindgrasp-probe"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise ResumeError(f"save_state_to {d}: not writable: {e.strerror or e}") from None
    return d


def write_states(directory, manifest: dict, controller_state: bytes, plant_state: bytes) -> None:
    d = prepare_directory(directory)
    try:
        (d / MANIFEST).unlink()
    except FileNotFoundError:
        pass
    _write_atomic(d, CONTROLLER_STATE, controller_state)
    _write_atomic(d, PLANT_STATE, plant_state)
    _write_atomic(d, MANIFEST, json.dumps(manifest, indent=2).encode())


def read_states(directory):
    """``(manifest, controller_state, plant_state)`` of ``directory``, the state
    files checked against the manifest (size and hash)."""
    d = Path(directory)

    def bad(what):
        return ResumeError(f"resume_from {d}: {what}")

    if not d.is_dir():
        raise bad("not a directory of saved states")
    try:
        text = _read_regular(d / MANIFEST, "manifest", _MAX_MANIFEST)
    except ResumeError as e:
        raise bad(str(e)) from None
    try:
        m = json.loads(text)
    except (ValueError, UnicodeDecodeError) as e:
        raise bad(f"{MANIFEST} is not JSON: {e}") from None
    if not isinstance(m, dict) or m.get("format") != FORMAT:
        got = m.get("format") if isinstance(m, dict) else None
        raise bad(f"{MANIFEST}: format {got!r}, expected {FORMAT!r}")
    if m.get("version") != VERSION:
        raise bad(f"{MANIFEST}: version {m.get('version')!r} (written by another version of "
                  f"blindgrasp_cosim), this one reads version {VERSION}")
    for key in ("tick", "time", "sample_period", "rows_recorded", "options", "controller", "plant"):
        if key not in m:
            raise bad(f"{MANIFEST}: no {key!r}")
    if not isinstance(m["tick"], int) or m["tick"] < 1 or m["rows_recorded"] != m["tick"]:
        raise bad(f"{MANIFEST}: tick {m['tick']!r}, rows_recorded {m['rows_recorded']!r}")
    states = []
    for which, name in (("controller", CONTROLLER_STATE), ("plant", PLANT_STATE)):
        ident = m[which]
        if not isinstance(ident, dict) or ident.get("state_file") != name:
            raise bad(f"{MANIFEST}: {which}.state_file is not {name!r}")
        try:
            data = _read_regular(d / name, f"{which} state", _MAX_STATE)
        except ResumeError as e:
            raise bad(str(e)) from None
        if len(data) != ident.get("state_size") or sha256_hex(data) != ident.get("state_hash"):
            raise bad(f"{which} state {name}: {len(data)} bytes with hash {sha256_hex(data)[:16]}..., "
                      f"the manifest says {ident.get('state_size')} bytes with hash "
                      f"{str(ident.get('state_hash'))[:16]}...: the file is damaged")
        states.append(data)
    return m, states[0], states[1]


def check_identity(directory, m: dict, options: dict, controller, plant) -> None:
    """Refuse a saved run of other options or other FMUs, naming each difference."""
    def bad(what):
        return ResumeError(f"resume_from {directory}: {what}")

    saved = m["options"]
    diffs = [f"{k}: saved {saved.get(k)!r}, this run {options.get(k)!r}"
             for k in sorted(set(saved) | set(options)) if saved.get(k) != options.get(k)]
    if diffs:
        raise bad("the states were saved by a run with other options: " + "; ".join(diffs))
    for which, fmu in (("controller", controller), ("plant", plant)):
        ident = m[which]
        if ident.get("model_identifier") != fmu.model_identifier:
            raise bad(f"the {which} state is of FMU {ident.get('model_identifier')}, this run's "
                      f"{which} is {fmu.model_identifier}")
        if ident.get("instantiation_token") != fmu.md.guid:
            raise bad(f"the {which} state is of another version of {fmu.model_identifier} "
                      f"(instantiationToken {ident.get('instantiation_token')}, this FMU's is "
                      f"{fmu.md.guid})")
        data = _read_regular(Path(fmu.path), "FMU", _MAX_HASHED)
        if len(data) != ident.get("fmu_size") or sha256_hex(data) != ident.get("fmu_hash"):
            raise bad(f"the {which} state was saved from another FMU file or version: "
                      f"{ident.get('fmu_path')} ({ident.get('fmu_size')} bytes), this run's "
                      f"{which} FMU is {fmu.path} ({len(data)} bytes, another hash)")
