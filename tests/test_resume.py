"""The fmpy master split across processes: ``run(save_state_to=DIR, save_at=T)`` in
one process, ``run(resume_from=DIR)`` in another; the rows from T on are bit for
bit the uninterrupted run's (CSV bytes). Other options, other FMU files, damaged
or foreign states are refused naming which."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from conftest import REPO_ROOT

PY = str(REPO_ROOT / "python")
sys.path.insert(0, PY)
# the proposed law on the paper hold, 400 ticks
OPTS = dict(law=2, t_end=1.2, controller_parameters={"joint_limit_tolerance": -1.0})


@pytest.fixture()
def pair(tmp_path, fmu_path):
    """Copies of both FMUs (their hashes stay fixed while target/fmu is rebuilt)."""
    c = tmp_path / "BlindGraspController.fmu"
    p = tmp_path / "HandObjectPlant.fmu"
    shutil.copy(fmu_path("BlindGraspController"), c)
    shutil.copy(fmu_path("HandObjectPlant"), p)
    return c, p


def in_process(pair, out_csv, **kwargs):
    """``run(...)`` in a new Python process, its rows written to ``out_csv``."""
    args = dict(OPTS, **kwargs)
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {PY!r})
        from blindgrasp_cosim import run
        r = run({str(pair[0])!r}, {str(pair[1])!r}, **{args!r})
        r.to_csv({str(out_csv)!r})
    """)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)


def rows(path):
    lines = Path(path).read_text().splitlines()
    return lines[0], lines[1:]


def test_a_run_split_across_three_processes_records_the_same_bytes(pair, tmp_path):
    for args in [dict(), dict(save_state_to=str(tmp_path / "s1"), save_at=0.45),
                 dict(resume_from=str(tmp_path / "s1"), save_state_to=str(tmp_path / "s2"),
                      save_at=0.9),
                 dict(resume_from=str(tmp_path / "s2"))]:
        name = "full" if not args else ("a" if "resume_from" not in args else
                                        "b" if "save_at" in args else "c")
        r = in_process(pair, tmp_path / f"{name}.csv", **args)
        assert r.returncode == 0, r.stderr
    h, full = rows(tmp_path / "full.csv")
    assert len(full) == 401
    parts = [rows(tmp_path / f"{n}.csv") for n in "abc"]
    assert all(ph == h for ph, _ in parts)
    a, b, c = (p for _, p in parts)
    assert (len(a), len(b), len(c)) == (150, 150, 101)
    assert a == full[:150]
    assert b == full[150:300]
    assert c == full[300:]
    m = json.loads((tmp_path / "s1" / "manifest.json").read_text())
    assert (m["tick"], m["rows_recorded"]) == (150, 150)
    assert m["controller"]["model_identifier"] == "BlindGraspController"


def test_refusals_name_what_differs(pair, tmp_path):
    from blindgrasp_cosim import FmuError, ResumeError, run

    st = tmp_path / "st"
    run(*pair, **OPTS, save_state_to=st, save_at=0.45)
    m_path = st / "manifest.json"
    pristine = m_path.read_bytes()

    def resume(**kw):
        return run(*pair, **dict(OPTS, **kw), resume_from=st)

    with pytest.raises(ResumeError, match=r"other options: controller_parameters"):
        resume(controller_parameters={"joint_limit_tolerance": -1.0, "Kf": 11.0})
    with pytest.raises(ResumeError, match=r"t_end: saved 1.2, this run 1.5"):
        resume(t_end=1.5)
    with pytest.raises(ResumeError, match=r"law: saved 2, this run 1"):
        resume(law=1)
    with pytest.raises(ResumeError, match=r"friction_enforced"):
        resume(friction_enforced=True)

    # another version of the plant FMU (same name, other bytes)
    other = tmp_path / "other"
    other.mkdir()
    shutil.copy(pair[0], other / pair[0].name)
    (other / pair[1].name).write_bytes(pair[1].read_bytes() + b"\0")
    with pytest.raises(ResumeError, match=r"the plant state was saved from another FMU file or version"):
        run(pair[0], other / pair[1].name, **OPTS, resume_from=st)

    # a damaged state file: caught by the manifest's hash, naming the file
    state = st / "controller.fmustate"
    good = state.read_bytes()
    bad = bytearray(good)
    bad[len(bad) // 2] ^= 0x40
    state.write_bytes(bytes(bad))
    with pytest.raises(ResumeError, match=r"controller state controller.fmustate: .*damaged"):
        resume()
    # ... and with a manifest that agrees, by the FMU, its reason reaching the caller
    import hashlib
    m = json.loads(pristine)
    m["controller"]["state_hash"] = hashlib.sha256(bytes(bad)).hexdigest()
    m_path.write_text(json.dumps(m))
    with pytest.raises(FmuError, match=r"(?i)checksum"):
        resume()
    state.write_bytes(good)

    # a state of another FMU, another FMU version, another manifest version
    for edit, msg in [
        (lambda m: m["controller"].update(model_identifier="HandObjectPlant"),
         r"the controller state is of FMU HandObjectPlant"),
        (lambda m: m["plant"].update(instantiation_token="{0}"),
         r"the plant state is of another version of HandObjectPlant"),
        (lambda m: m.update(version=2), r"manifest.json: version 2"),
    ]:
        m = json.loads(pristine)
        edit(m)
        m_path.write_text(json.dumps(m))
        with pytest.raises(ResumeError, match=msg):
            resume()
    m_path.write_bytes(b'{"format": ')
    with pytest.raises(ResumeError, match=r"manifest.json is not JSON"):
        resume()
    m_path.unlink()
    os.mkfifo(m_path)  # a FIFO is refused, not opened (no hang)
    with pytest.raises(ResumeError, match=r"not a regular file"):
        resume()
    m_path.unlink()
    m_path.write_bytes(pristine)
    assert len(resume()) == 251  # the pristine directory resumes


def test_save_times_off_the_grid_or_beyond_t_end_are_refused(pair, tmp_path):
    from blindgrasp_cosim import run

    for at, msg in [(0.4501, "not on the tick grid"), (2.0, "beyond t_end"),
                    (0.0, "the first tick"), (float("nan"), "not on the tick grid")]:
        with pytest.raises(ValueError, match=msg):
            run(*pair, **OPTS, save_state_to=tmp_path / "st", save_at=at)
        assert not (tmp_path / "st" / "manifest.json").exists()
    with pytest.raises(ValueError, match="go together"):
        run(*pair, **OPTS, save_at=0.45)
