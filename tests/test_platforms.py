"""Every packaged FMU carries a binary for every platform, and each binary is
what its folder says: the right format and machine, on Linux a glibc floor of
2.17, on macOS an ``@rpath`` install name, a code signature and every FMI
function exported; no build-machine path in any of them. And ``cargo xtask fmu``
refuses bad platform lists and missing toolchains with a clear message, writing
nothing.

The binaries are read out of the FMUs in ``$FMU_DIR`` (what a user gets), with the
parsers of ``tests/binfmt.py``. The Windows DLLs are run under wine and the
aarch64 ones under qemu by tests/test_windows.py and tests/test_aarch64.py; the
macOS ones are checked here only: nothing on this machine runs them."""

from __future__ import annotations

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from binfmt import (FMI2_FOLDERS, PLATFORMS, elf_exports, elf_needed_versions, machine,
                    macho_exports, macho_has_code_signature, macho_install_name,
                    macho_load_dylibs, version_key)

REPO = Path(__file__).resolve().parent.parent
FMI3_FMUS = ["ClockedGain", "BlindGraspController", "HandObjectPlant"]
FMI2_FMUS = ["BlindGraspController", "HandObjectPlant"]
GLIBC_FLOOR = (2, 17)


def _binaries(fmu: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(fmu) as z:
        return {n: z.read(n) for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/")}


def _all_fmus(fmu_dir: Path):
    for m in FMI3_FMUS:
        yield 3, m, fmu_dir / f"{m}.fmu"
    for m in FMI2_FMUS:
        yield 2, m, fmu_dir / "fmi2" / f"{m}.fmu"


def _all_binaries(fmu_dir: Path):
    """(fmi version, model identifier, FMI 3.0 tuple, archive path, bytes)."""
    for v, m, fmu in _all_fmus(fmu_dir):
        for name, data in _binaries(fmu).items():
            folder = name.split("/")[1]
            yield v, m, FMI2_FOLDERS.get(folder, folder) if v == 2 else folder, name, data


def test_every_fmu_carries_every_platform(fmu_dir: Path):
    for v, m, fmu in _all_fmus(fmu_dir):
        assert fmu.is_file(), fmu
        names = set(_binaries(fmu))
        if v == 3:
            want = {f"binaries/{t}/{m}.{ext}" for t, (ext, _, _) in PLATFORMS.items()}
        else:
            want = {f"binaries/{f}/{m}.{PLATFORMS[t][0]}" for f, t in FMI2_FOLDERS.items()}
        assert names == want, f"{fmu}: {sorted(names)} != {sorted(want)}"


def test_each_binary_is_of_its_platform(fmu_dir: Path):
    seen = set()
    for _v, _m, tuple_, name, data in _all_binaries(fmu_dir):
        _ext, fmt, arch = PLATFORMS[tuple_]
        assert machine(data) == (fmt, arch), name
        seen.add(tuple_)
    assert seen == set(PLATFORMS)


def test_linux_binaries_need_glibc_2_17_at_most(fmu_dir: Path):
    """The floor, read from every ``GLIBC_`` version each Linux library needs."""
    worst = {}
    for v, m, tuple_, name, data in _all_binaries(fmu_dir):
        if not tuple_.endswith("-linux"):
            continue
        needed = elf_needed_versions(data)
        glibc = {x for vs in needed.values() for x in vs if x.startswith("GLIBC_")}
        assert "libc.so.6" in needed and glibc, f"{name}: no glibc versions read: {needed}"
        top = max(glibc, key=version_key)
        assert version_key(top) <= GLIBC_FLOOR, f"FMI {v} {m} {name} needs {top}"
        worst[tuple_] = max(worst.get(tuple_, top), top, key=version_key)
    assert set(worst) == {"x86_64-linux", "aarch64-linux"}, worst
    print("newest glibc version needed:", worst)


def test_the_floor_check_can_fail():
    """The same reading on a library linked by this machine's own linker (the
    debug cdylib that `cargo build` makes for the importer tests) finds the
    newer versions it needs: the check above is not vacuous."""
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    so = target / "debug" / "libHandObjectPlant.so"
    if not so.is_file():
        pytest.fail(f"{so} missing: scripts/test.sh builds it (cargo build --workspace) first")
    needed = elf_needed_versions(so.read_bytes())
    glibc = {x for vs in needed.values() for x in vs if x.startswith("GLIBC_")}
    assert version_key(max(glibc, key=version_key)) > GLIBC_FLOOR, sorted(glibc, key=version_key)


def _fmi_functions(data: bytes, fmt: str) -> set[str]:
    names = elf_exports(data) if fmt == "elf" else macho_exports(data)
    return {n for n in names if n.startswith(("fmi2", "fmi3"))}


def test_macos_dylibs_statically(fmu_dir: Path):
    """Never run (no macOS here): exports, install name, signature, imports."""
    for v, m, fmu in _all_fmus(fmu_dir):
        bins = _binaries(fmu)
        linux = bins[f"binaries/{'x86_64-linux' if v == 3 else 'linux64'}/{m}.so"]
        want = _fmi_functions(linux, "elf")
        assert len(want) > (40 if v == 3 else 30), sorted(want)
        for name, data in bins.items():
            if not name.endswith(".dylib"):
                continue
            assert _fmi_functions(data, "macho") == want, name
            assert macho_install_name(data) == f"@rpath/{m}.dylib", name
            # arm64 macOS runs no unsigned code: an ad-hoc signature (the
            # linker's) is required there; x86_64 macOS needs none.
            if "/aarch64-darwin/" in name:
                assert macho_has_code_signature(data), f"{name}: no LC_CODE_SIGNATURE (ad-hoc)"
            libs = macho_load_dylibs(data)
            assert libs and all(lib.startswith("/usr/lib/") for lib in libs), (name, libs)


def test_no_build_machine_path_in_any_binary(fmu_dir: Path):
    needles = {str(REPO).encode(), str(Path.home()).encode()}
    cargo_home = os.environ.get("CARGO_HOME")
    if cargo_home:
        needles.add(cargo_home.encode())
    for _v, _m, _t, name, data in _all_binaries(fmu_dir):
        for n in needles:
            assert n not in data, f"{name} contains {n!r}"


# --- cargo xtask fmu on bad input ------------------------------------------------------

def _xtask() -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    exe = target / "debug" / "xtask"
    if not exe.is_file():
        subprocess.run(["cargo", "build", "--quiet", "-p", "xtask"], cwd=REPO, check=True)
    return exe


def _fmu_bytes(fmu_dir: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for p in sorted(fmu_dir.rglob("*.fmu"))}


def _run_xtask(args, env=None):
    return subprocess.run([str(_xtask()), "fmu", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=120, env=env)


def test_unknown_platform_is_refused_before_building(fmu_dir: Path):
    before = _fmu_bytes(fmu_dir)
    r = _run_xtask(["--platforms", "x86_64-linux,arm64-linux"])
    assert r.returncode != 0
    assert "unknown platform `arm64-linux`" in r.stderr, r.stderr
    assert "aarch64-linux" in r.stderr and "x86_64-windows" in r.stderr, r.stderr
    assert "cargo build" not in r.stderr and "zigbuild" not in r.stderr, r.stderr
    r = _run_xtask(["--platforms"])
    assert r.returncode != 0 and "--platforms needs a list" in r.stderr, r.stderr
    assert _fmu_bytes(fmu_dir) == before


def _bare_path(tmp_path: Path, *tools: str) -> str:
    """A PATH with only the named tools of this machine (symlinked)."""
    bin_ = tmp_path / "bin"
    bin_.mkdir(exist_ok=True)
    for t in tools:
        found = shutil.which(t)
        assert found, t
        (bin_ / t).symlink_to(found)
    return str(bin_)


def test_missing_toolchains_are_named_with_the_fix(fmu_dir: Path, tmp_path: Path):
    before = _fmu_bytes(fmu_dir)
    env = dict(os.environ, PATH=_bare_path(tmp_path, "cargo", "rustc"),
               XTASK_VENV=str(tmp_path / "no-venv"))
    # Windows without mingw-w64
    r = _run_xtask(["--platforms", "x86_64-windows"], env)
    assert r.returncode != 0
    assert "x86_64-windows: linker x86_64-w64-mingw32-gcc not found" in r.stderr, r.stderr
    assert "gcc-mingw-w64-x86-64" in r.stderr, r.stderr
    # aarch64 without cargo-zigbuild
    r = _run_xtask(["--platforms", "aarch64-linux,x86_64-windows"], env)
    assert r.returncode != 0
    assert "aarch64-linux: cargo-zigbuild not found" in r.stderr, r.stderr
    assert "x86_64-windows: linker" in r.stderr, r.stderr
    # a Rust target whose standard library is not installed (a rustc that
    # reports an empty target directory)
    fake = tmp_path / "rustc-no-targets"
    fake.write_text('#!/bin/sh\nfor a in "$@"; do [ "$a" = target-libdir ] && { echo /nonexistent; exit 0; }; done\n'
                    f'exec {shutil.which("rustc")} "$@"\n')
    fake.chmod(0o755)
    r = _run_xtask(["--platforms", "x86_64-darwin"], dict(env, RUSTC=str(fake)))
    assert r.returncode != 0
    assert "rustup target add x86_64-apple-darwin" in r.stderr, r.stderr
    assert _fmu_bytes(fmu_dir) == before, "a refused build wrote an FMU"
