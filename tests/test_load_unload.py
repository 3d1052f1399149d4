"""No leak per load, through fmpy: fmpy loads an FMU's shared library when an
instance is created and unloads it in ``freeInstance``, so a campaign on the fmpy
engine loads both FMUs for every run. Each cycle here: a new fmpy instance
(the library loaded), instantiate, initialise, terminate, free (the library
unloaded). The resident set must grow by less than 2 MB over the measured
cycles; it grew by 45-70 KB a cycle when the FMUs' tables were ``static``s that
an unload never freed (300 cycles: +25.7 MB).

``LOAD_CYCLES`` sets the measured cycles (default 1000 here, for the test
command's time; ``scripts/load-unload-fmpy.sh`` runs 10 000). The dlopen/dlclose
tests of the FMU crates (``fmu/*/tests/load_unload.rs``) run 10 000 each.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

LIMIT = 2 << 20


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def cycles() -> int:
    return int(os.environ.get("LOAD_CYCLES", "1000"))


def _cycle(cls, md, unzipdir: str, fmi3: bool) -> None:
    s = cls(
        guid=md.guid if not fmi3 else md.instantiationToken,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="cycle",
    )
    if fmi3:
        s.instantiate(eventModeUsed=True)
    else:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()


def _growth(path: Path, tmp_path: Path, fmi3: bool, n: int) -> int:
    md = read_model_description(str(path))
    unzipdir = extract(str(path), unzipdir=str(tmp_path / path.stem))
    cls = FMU3Slave if fmi3 else FMU2Slave
    for _ in range(100):
        _cycle(cls, md, unzipdir, fmi3)
    before = rss_bytes()
    for _ in range(n):
        _cycle(cls, md, unzipdir, fmi3)
    return rss_bytes() - before


@pytest.mark.parametrize("mid", ["ClockedGain", "BlindGraspController", "HandObjectPlant"])
def test_fmi3_load_unload_cycles_through_fmpy_keep_memory_flat(fmu_path, tmp_path, mid):
    n = cycles()
    g = _growth(fmu_path(mid), tmp_path, True, n)
    print(f"{mid} (FMI 3.0): {n} fmpy load/free cycles: RSS growth {g / 1024:.0f} KiB")
    assert g < LIMIT, f"{mid}: RSS grew by {g / 1024:.0f} KiB over {n} cycles"


@pytest.mark.parametrize("mid", ["BlindGraspController", "HandObjectPlant"])
def test_fmi2_load_unload_cycles_through_fmpy_keep_memory_flat(fmu_dir, tmp_path, mid):
    p = fmu_dir / "fmi2" / f"{mid}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `cargo xtask fmu`")
    n = cycles()
    g = _growth(p, tmp_path, False, n)
    print(f"{mid} (FMI 2.0): {n} fmpy load/free cycles: RSS growth {g / 1024:.0f} KiB")
    assert g < LIMIT, f"{mid}: RSS grew by {g / 1024:.0f} KiB over {n} cycles"
