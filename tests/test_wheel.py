"""The wheel of blindgrasp_cosim with the FMUs bundled (scripts/wheel.sh), installed
the way a user would: a clean venv (``python -m venv``, none of the project's
site-packages), ``pip install <wheel>`` with its dependencies (fmpy, numpy: pip's
normal client, its configured find-links and cache; versions constrained to
requirements.txt's pins), a PATH with no cargo or rustc, and a working directory
outside the checkout. Then:

1. the one-liner ``print(b.run(scenario='paper-sim', law='proposed', t_end=1.0))``
   prints the run's summary, equal to the one of the same run on the FMUs in
   $FMU_DIR through the checkout's package;
2. an fmpy script reads and validates every bundled FMU (read_model_description,
   validate_fmu) through ``fmu_path(...)`` and simulates the FMI 2.0 plant alone
   with ``fmpy.simulate_fmu``;
3. the error paths: an unknown name, an FMI version that does not exist; and, in
   the checkout (no bundle), FmusNotBundledError saying how to get the FMUs;
4. the wheel imported as a zip: two processes extract the same FMU into one empty
   cache at once and both get its exact bytes.

Also: the wheel is reproducible (built twice, in two target directories: the same
bytes), holds exactly the bundled files byte for byte, leaves python/ untouched,
and wheel.sh fails naming the file when an FMU is missing.

Nothing here skips: a missing FMU, tool or package is a failure. About 25-40 s
with pip's cache warm (the venv and the install are most of it); the first run on
a machine also downloads fmpy's and numpy's wheels (~60 MB with their dependencies).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import locate_fmu_dir

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

import blindgrasp_cosim as checkout_pkg  # noqa: E402

BUNDLED = ["BlindGraspController.fmu", "BlindGraspPaper.ssp", "HandObjectPlant.fmu",
           "fmi2/BlindGraspController.fmu", "fmi2/HandObjectPlant.fmu"]
ONE_LINER = ("import blindgrasp_cosim as b; print(b.run(scenario='paper-sim', "
             "law='proposed', t_end=1.0))")
WHEEL_NAME = f"blindgrasp_cosim-{checkout_pkg.__version__}-py3-none-any.whl"


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _wheel_sh(target_dir: Path, fmu_dir: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, CARGO_TARGET_DIR=str(target_dir), FMU_DIR=str(fmu_dir))
    return subprocess.run(["bash", str(ROOT / "scripts/wheel.sh")], env=env, cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def _git_status(path: str) -> str:
    return subprocess.run(["git", "status", "--porcelain", "--ignored", "--", path], cwd=ROOT,
                          capture_output=True, text=True, check=True).stdout


def _fmu_dir() -> Path:
    d = locate_fmu_dir()
    missing = [f for f in BUNDLED if not (d / f).is_file()]
    if missing:
        pytest.fail(f"FMUs missing in {d}: {', '.join(missing)}: run `cargo xtask fmu`")
    return d


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel, built by scripts/wheel.sh into the target directory the FMUs are in
    (target/wheels next to target/fmu), and built a second time elsewhere: same bytes."""
    fmu_dir = _fmu_dir()
    target = Path(os.environ["CARGO_TARGET_DIR"]).resolve() if os.environ.get("CARGO_TARGET_DIR") \
        else ROOT / "target"
    before = _git_status("python")
    r = _wheel_sh(target, fmu_dir)
    assert r.returncode == 0, f"scripts/wheel.sh failed:\n{r.stdout}\n{r.stderr}"
    whl = target / "wheels" / WHEEL_NAME
    assert whl.is_file(), f"no {whl}; wheel.sh said:\n{r.stdout}"
    other = tmp_path_factory.mktemp("target2")
    r2 = _wheel_sh(other, fmu_dir)
    assert r2.returncode == 0, f"second wheel.sh failed:\n{r2.stdout}\n{r2.stderr}"
    assert _sha256(other / "wheels" / WHEEL_NAME) == _sha256(whl), \
        "the same sources and FMUs gave different wheel bytes (not reproducible)"
    assert _git_status("python") == before, "wheel.sh wrote into python/"
    return whl


def _no_rust_path(venv_bin: Path) -> str:
    dirs = [str(venv_bin)]
    project_bin = str((ROOT / ".venv" / "bin").resolve())
    for d in os.environ.get("PATH", "").split(os.pathsep):
        if not d or not os.path.isdir(d):
            continue
        if any(os.path.exists(os.path.join(d, t)) for t in ("cargo", "rustc", "rustup")):
            continue
        if os.path.realpath(d) == project_bin:
            continue
        dirs.append(d)
    path = os.pathsep.join(dirs)
    for tool in ("cargo", "rustc"):
        assert shutil.which(tool, path=path) is None, f"{tool} still on PATH {path}"
    return path


@pytest.fixture(scope="module")
def user_env(wheel, tmp_path_factory):
    """(python of a clean venv with the wheel installed, its environment, a cwd
    outside the checkout)."""
    home = tmp_path_factory.mktemp("user")
    venv = home / "venv"
    # the base interpreter, not the project's venv: the new venv sees none of its packages
    base = getattr(sys, "_base_executable", sys.executable)
    subprocess.run([base, "-m", "venv", str(venv)], check=True, timeout=300)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "FMU_DIR", "CARGO_TARGET_DIR",
                        "CARGO_HOME", "RUSTUP_HOME", "REQUIRE_FMUS")}
    env["PATH"] = _no_rust_path(venv / "bin")
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    cwd = home / "work"
    cwd.mkdir()
    assert ROOT not in cwd.resolve().parents
    # clean: neither the package nor fmpy before the install
    r = subprocess.run([str(py), "-c", "import fmpy"], env=env, cwd=cwd, capture_output=True)
    assert r.returncode != 0, "the new venv already sees fmpy: it is not clean"
    r = subprocess.run([str(py), "-m", "pip", "install", "--no-input", "--only-binary", ":all:",
                        "-c", str(ROOT / "requirements.txt"), str(wheel)],
                       env=env, cwd=cwd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, f"pip install of {wheel.name} failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return py, env, cwd


def _py(user_env, code: str, extra_env=None, timeout=300) -> str:
    py, env, cwd = user_env
    r = subprocess.run([str(py), "-c", code], env=dict(env, **(extra_env or {})), cwd=cwd,
                       capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{code}\nfailed:\n{r.stdout}\n{r.stderr}"
    return r.stdout


def test_wheel_holds_the_package_and_exactly_the_bundled_fmus(wheel):
    fmu_dir = _fmu_dir()
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        bundled = sorted(n.removeprefix("blindgrasp_cosim/fmus/") for n in names
                         if n.startswith("blindgrasp_cosim/fmus/"))
        extra_ssp = sorted(p.name for p in fmu_dir.glob("BlindGraspPaper-*.ssp"))
        assert bundled == sorted(BUNDLED + extra_ssp)
        for f in bundled:
            assert hashlib.sha256(z.read(f"blindgrasp_cosim/fmus/{f}")).hexdigest() == \
                _sha256(fmu_dir / f), f"{f} differs from {fmu_dir / f}"
        for m in ("__init__.py", "bundled.py", "cosim.py", "fmu.py", "results.py", "resume.py"):
            assert f"blindgrasp_cosim/{m}" in names
        assert not any(n.startswith("blindgrasp_campaign/") or n.endswith(".pyc") for n in names)
        # the MuJoCo plant and its scenes, without the side-by-side (it needs a checkout)
        for m in ("__init__.py", "plant.py", "model.py", "scene.py", "hold.py",
                  "scenes/experiment-sphere.json", "scenes/experiment-box.json",
                  "scenes/paper-sim.json"):
            assert f"blindgrasp_mujoco/{m}" in names, m
        assert "blindgrasp_mujoco/sidebyside.py" not in names
        wheel_meta = z.read(f"blindgrasp_cosim-{checkout_pkg.__version__}.dist-info/WHEEL").decode()
        assert "Tag: py3-none-any" in wheel_meta and "Root-Is-Purelib: true" in wheel_meta
        meta = z.read(f"blindgrasp_cosim-{checkout_pkg.__version__}.dist-info/METADATA").decode()
        assert "Requires-Dist: fmpy" in meta and "Requires-Python: >=3.11" in meta
        # reproducible zip times (SOURCE_DATE_EPOCH = 1980-01-01)
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}


def test_one_liner_in_a_clean_venv_prints_the_runs_summary(user_env):
    out = _py(user_env, ONE_LINER)
    print(out)
    assert "scenario 'paper-sim'" in out and "law 'proposed'" in out, out
    m = re.search(r"(\d+) ticks, t = 0 \.\. ([0-9.]+) s \(sample_period = ([0-9.]+) s, t_end = 1 s\)", out)
    assert m, out
    ts = float(m.group(3))
    assert int(m.group(1)) == math.floor(1.0 / ts + 1e-9) + 1
    assert "contacts closed at the last tick: 3 of 3" in out, out
    assert "ticks on the controller's safe output (solver_status not 0-2): 0 of" in out, out
    # the same run through the checkout's package on the FMUs in $FMU_DIR: the same summary
    fmu_dir = _fmu_dir()
    here = checkout_pkg.run(str(fmu_dir / "BlindGraspController.fmu"), str(fmu_dir / "HandObjectPlant.fmu"),
                            scenario="paper-sim", law="proposed", t_end=1.0)
    assert out.strip() == str(here).strip()


FMPY_SCRIPT = r"""
import json, os, sys, zipfile
import fmpy
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
import blindgrasp_cosim as b

out = {"package": b.__file__, "files": b.bundled_files(), "fmus": {}}
for name, v in [("controller", None), ("plant", None), ("controller", 2), ("plant", 2)]:
    p = b.fmu_path(name, fmi_version=v)
    md = read_model_description(str(p))
    out["fmus"][f"{name}-{v or 3}"] = {
        "path": str(p), "fmiVersion": md.fmiVersion,
        "modelIdentifier": md.coSimulation.modelIdentifier,
        "problems": validate_fmu(str(p)),
    }
ssp = b.fmu_path("ssp")
with zipfile.ZipFile(ssp) as z:
    out["ssp"] = {"path": str(ssp), "names": sorted(z.namelist())}
# the FMI 2.0 plant alone, through fmpy's own simulate_fmu (inputs at their start values)
res = simulate_fmu(str(b.fmu_path("plant", fmi_version=2)), stop_time=0.03, output_interval=0.003,
                   output=["q[1]", "contact_valid[1]"])
out["simulated"] = {"rows": len(res), "t_end": float(res["time"][-1]),
                    "q1_finite": bool(all(x == x for x in res["q[1]"]))}
errors = {}
for bad in [("nope", None), ("controller", 4)]:
    try:
        b.fmu_path(*bad)
    except ValueError as e:
        errors[repr(bad)] = str(e)
out["errors"] = errors
print(json.dumps(out))
"""


def test_fmpy_reads_validates_and_simulates_the_bundled_fmus(user_env):
    py, _env, _cwd = user_env
    site = py.parent.parent
    out = json.loads(_py(user_env, FMPY_SCRIPT).strip().splitlines()[-1])
    assert Path(out["package"]).resolve().is_relative_to(site.resolve()), out["package"]
    assert out["files"] == sorted(BUNDLED + [p.name for p in _fmu_dir().glob("BlindGraspPaper-*.ssp")])
    want = {"controller-3": ("3.0", "BlindGraspController"), "plant-3": ("3.0", "HandObjectPlant"),
            "controller-2": ("2.0", "BlindGraspController"), "plant-2": ("2.0", "HandObjectPlant")}
    for key, (version, ident) in want.items():
        f = out["fmus"][key]
        assert Path(f["path"]).resolve().is_relative_to(site.resolve()), f["path"]
        assert (f["fmiVersion"], f["modelIdentifier"]) == (version, ident), (key, f)
        assert f["problems"] == [], f"fmpy validate_fmu on {f['path']}: {f['problems']}"
        # the bundled file is the one of $FMU_DIR
        rel = f"{'fmi2/' if version == '2.0' else ''}{ident}.fmu"
        assert _sha256(Path(f["path"])) == _sha256(_fmu_dir() / rel)
    assert "SystemStructure.ssd" in out["ssp"]["names"], out["ssp"]
    assert out["simulated"] == {"rows": 11, "t_end": pytest.approx(0.03), "q1_finite": True}, out["simulated"]
    assert set(out["errors"]) == {"('nope', None)", "('controller', 4)"}, out["errors"]
    assert "unknown name 'nope'" in out["errors"]["('nope', None)"]
    assert "'controller', 'plant', 'ssp'" in out["errors"]["('nope', None)"]


def test_checkout_without_bundle_says_how_to_get_the_fmus():
    """The checkout's package (a source install) carries no FMUs: a clear error."""
    with pytest.raises(checkout_pkg.FmusNotBundledError, match=r"scripts/wheel\.sh.*cargo xtask fmu"):
        checkout_pkg.fmu_path("controller")
    with pytest.raises(checkout_pkg.FmusNotBundledError, match="controller_fmu not given"):
        checkout_pkg.run(t_end=0.0)
    with pytest.raises(ValueError, match="unknown name 'nope'"):
        checkout_pkg.fmu_path("nope")
    assert checkout_pkg.bundled_files() == []
    assert issubclass(checkout_pkg.FmusNotBundledError, FileNotFoundError)


ZIP_SCRIPT = r"""
import sys, blindgrasp_cosim as b
assert b.__file__.startswith(sys.argv[1]), b.__file__
p = b.fmu_path("plant")
print(p)
"""


def test_wheel_as_zip_extracts_once_safely_from_two_processes(user_env, wheel, tmp_path):
    """The wheel itself on sys.path (zip import): fmu_path copies the FMU into the cache;
    two processes at once on an empty cache both return the complete file."""
    py, env, cwd = user_env
    cache = tmp_path / "cache"
    penv = dict(env, PYTHONPATH=str(wheel), BLINDGRASP_COSIM_CACHE=str(cache))
    procs = [subprocess.Popen([str(py), "-c", ZIP_SCRIPT, str(wheel)], env=penv, cwd=cwd,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=120) for p in procs]
    for p, (o, e) in zip(procs, outs):
        assert p.returncode == 0, e
    paths = {o.strip() for o, _ in outs}
    assert len(paths) == 1, paths
    got = Path(paths.pop())
    assert got.resolve().is_relative_to(cache.resolve())
    assert _sha256(got) == _sha256(_fmu_dir() / "HandObjectPlant.fmu")
    assert not [p for p in cache.rglob(".part-*")], "a temporary file was left behind"


def test_wheel_sh_fails_naming_a_missing_fmu(tmp_path):
    src = _fmu_dir()
    fmu_dir = tmp_path / "fmu"
    shutil.copytree(src, fmu_dir)
    (fmu_dir / "fmi2" / "HandObjectPlant.fmu").unlink()
    r = _wheel_sh(tmp_path / "target", fmu_dir)
    assert r.returncode != 0
    assert f"missing: {fmu_dir}/fmi2/HandObjectPlant.fmu" in r.stderr, r.stderr
    assert "cargo xtask fmu" in r.stderr
    assert not list((tmp_path / "target").rglob("*.whl"))
