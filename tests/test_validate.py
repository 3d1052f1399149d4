"""Every packaged FMU passes fmpy's validation and has the FMI 3.0 layout."""

from __future__ import annotations

import zipfile
from pathlib import Path
from xml.etree import ElementTree

from fmpy.validation import validate_fmu

from binfmt import PLATFORMS

# The FMUs `cargo xtask fmu` must produce. Add one line per new FMU.
EXPECTED_FMUS = [
    "ClockedGain",
    "BlindGraspController",
    "HandObjectPlant",
]


def test_expected_fmus_are_packaged(fmu_dir: Path):
    present = {p.stem for p in fmu_dir.glob("*.fmu")}
    missing = [m for m in EXPECTED_FMUS if m not in present]
    assert not missing, f"missing in {fmu_dir}: {missing} (present: {sorted(present)})"


def test_fmpy_validation_reports_no_problems(packaged_fmu: Path):
    problems = validate_fmu(str(packaged_fmu))
    assert problems == [], "\n".join(problems)


def test_archive_layout(packaged_fmu: Path):
    fmu = packaged_fmu
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
        assert root.tag == "fmiModelDescription"
        assert root.get("fmiVersion", "").startswith("3.")
        cs = root.find("CoSimulation")
        assert cs is not None, "not a Co-Simulation FMU"
        model_identifier = cs.get("modelIdentifier")
        assert model_identifier == fmu.stem, "file name differs from modelIdentifier"
        for platform, (ext, _, _) in PLATFORMS.items():
            assert f"binaries/{platform}/{model_identifier}.{ext}" in names
        assert "documentation/index.html" in names
        for info in z.infolist():
            assert info.date_time == (1980, 1, 1, 0, 0, 0), info.filename
            assert "\\" not in info.filename
        assert z.testzip() is None
