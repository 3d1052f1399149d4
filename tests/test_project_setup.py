"""Set-up and docs (hardening items 12-14): the main command installs what it
needs, the docs stand alone, one supported Python range."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def _stub(dir_: Path, name: str, body: str) -> None:
    p = dir_ / name
    p.write_text("#!/bin/sh\n" + body + "\n")
    p.chmod(0o755)


def test_both_commands_run_the_system_setup_before_cargo():
    for script in ("scripts/paper.sh", "scripts/test.sh"):
        text = (REPO / script).read_text()
        setup = text.index("bash scripts/setup-deps.sh")
        first_cargo = min(m.start() for m in re.finditer(r"^cargo ", text, re.M))
        assert setup < first_cargo, script


def test_setup_without_root_and_without_libclang_says_what_to_run(tmp_path):
    stubs = tmp_path / "bin"
    stubs.mkdir()
    _stub(stubs, "id", 'echo 1000')          # not root
    _stub(stubs, "ldconfig", "exit 0")       # the loader knows no libclang
    env = {
        "PATH": f"{stubs}:/usr/bin:/bin",
        "SETUP_DEPS_LLVM_GLOB": str(tmp_path / "nowhere"),
        "HOME": str(tmp_path),
        "PYTHON": sys.executable,
    }
    if Path("/usr/bin/sudo").exists():
        _stub(stubs, "sudo", "exit 1")       # sudo that needs a password
    r = subprocess.run(["bash", str(REPO / "scripts/setup-deps.sh")], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1, r
    assert "libclang-dev" in r.stderr and "apt-get install" in r.stderr, r.stderr


def test_setup_finds_libclang_through_libclang_path(tmp_path):
    (tmp_path / "libclang.so.1").write_text("")
    stubs = tmp_path / "bin"
    stubs.mkdir()
    _stub(stubs, "ldconfig", "exit 0")
    env = {"PATH": f"{stubs}:/usr/bin:/bin", "LIBCLANG_PATH": str(tmp_path),
           "SETUP_DEPS_LLVM_GLOB": str(tmp_path / "nowhere"), "PYTHON": sys.executable}
    r = subprocess.run(["bash", str(REPO / "scripts/setup-deps.sh")], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "present" in r.stdout


def test_libclang_cpp_alone_is_not_libclang(tmp_path):
    """LLVM's packages can leave libclang-cpp.so.N without libclang.so (a fresh
    machine here had exactly that): bindgen cannot load it, so it must not count."""
    llvm = tmp_path / "llvm-14" / "lib"
    llvm.mkdir(parents=True)
    (llvm / "libclang-cpp.so.14").write_text("")
    stubs = tmp_path / "bin"
    stubs.mkdir()
    _stub(stubs, "id", 'echo 1000')
    _stub(stubs, "ldconfig", "echo '\tlibclang-cpp.so.14 (libc6,x86-64) => /x/libclang-cpp.so.14'")
    if Path("/usr/bin/sudo").exists():
        _stub(stubs, "sudo", "exit 1")
    env = {"PATH": f"{stubs}:/usr/bin:/bin", "HOME": str(tmp_path), "PYTHON": sys.executable,
           "SETUP_DEPS_LLVM_GLOB": str(tmp_path / "llvm-*" / "lib")}
    r = subprocess.run(["bash", str(REPO / "scripts/setup-deps.sh")], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "libclang-dev" in r.stderr, (r.stdout, r.stderr)
    (llvm / "libclang-14.so.1").write_text("")
    r = subprocess.run(["bash", str(REPO / "scripts/setup-deps.sh")], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "present" in r.stdout, (r.stdout, r.stderr)


def _project_text_files():
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                         check=True).stdout.split()
    for rel in out:
        p = REPO / rel
        if p.suffix in {".md", ".rs", ".py", ".toml", ".sh", ".txt", ".html", ""} and p.is_file():
            try:
                yield rel, p.read_text()
            except UnicodeDecodeError:
                continue


def test_docs_stand_alone_no_link_outside_the_repository():
    bad = []
    this = Path(__file__).name
    for rel, text in _project_text_files():
        if rel.endswith(this):
            continue
        for i, line in enumerate(text.splitlines(), 1):
            if re.search(r"(\.\./)+shared/|/work/shared|\bshared/(docs|data|paper)\b", line):
                bad.append(f"{rel}:{i}: {line.strip()}")
    assert not bad, "\n".join(bad)


def test_one_supported_python_range():
    proj = tomllib.loads((REPO / "python/pyproject.toml").read_text())["project"]
    assert proj["requires-python"] == ">=3.11"
    # the package does not force one fmpy release on its users
    assert not any(d.replace(" ", "").startswith("fmpy==") for d in proj["dependencies"])
    venv = (REPO / "scripts/venv.sh").read_text()
    assert "sys.version_info < (3, 11)" in venv
    readme = (REPO / "README.md").read_text()
    assert "Python 3.11 or newer" in readme
    # no other minimum is stated anywhere
    for rel, text in _project_text_files():
        for m in re.finditer(r"Python (3\.\d+)(?: or newer)?", text):
            assert m.group(1) == "3.11", f"{rel}: {m.group(0)}"
    assert sys.version_info >= (3, 11)


def test_readme_python_example_runs_as_written(tmp_path, fmu_dir):
    """The README's Python example, verbatim, in a directory whose `target/fmu` is the
    packaged FMUs: it runs, prints β per contact and the final error, and writes its CSV."""
    text = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1, "the README has one Python example"
    (tmp_path / "target").mkdir()
    (tmp_path / "target" / "fmu").symlink_to(fmu_dir)
    (tmp_path / "out").mkdir()
    script = tmp_path / "example.py"
    script.write_text(blocks[0])
    env = dict(os.environ, PYTHONPATH=str(REPO / "python"))
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    beta, err = p.stdout.rsplit("]", 1)
    assert len(beta.strip("[ \n").split()) == 3, p.stdout
    assert 0.0 < float(err) < 0.01, p.stdout      # Fig. 6: the error has converged
    assert (tmp_path / "out" / "proposed.csv").stat().st_size > 0


def test_runner_crates_depend_on_what_they_are():
    """The master and the importer carry no CAN and no math crates; the HIL runner is
    the only runner crate with CAN besides the replay page's joint map (`cargo tree`)."""
    def deps(crate):
        p = subprocess.run(["cargo", "tree", "--offline", "-p", crate, "-e", "normal",
                            "--prefix", "none", "--format", "{p}"],
                           cwd=REPO, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        return {line.split()[0] for line in p.stdout.splitlines() if line.strip()}
    heavy = {"allegro-can", "socketcan", "nalgebra", "hand-model", "blind-grasp",
             "hand-object-plant", "clarabel"}
    for crate in ("grasp-master", "grasp-fmi"):
        got = deps(crate)
        assert not heavy & got, f"{crate} depends on {sorted(heavy & got)}"
    assert "fmi" not in deps("grasp-master"), "the master loop needs no FMI importer"
    assert "allegro-can" in deps("grasp-hil")
