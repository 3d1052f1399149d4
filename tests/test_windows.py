"""The Windows binaries of the packaged FMUs, run for real under wine (issue #26).

``tests/hosts/pair_host.c`` (plain C99, a dlopen/LoadLibrary shim, the call
sequence of ``python/blindgrasp_cosim/cosim.py`` for FMI 3.0 and of
``tests/fmi2_pair.py`` for FMI 2.0) is built twice: with gcc, loading
``binaries/x86_64-linux/*.so`` (FMI 2.0: ``linux64``), and with
x86_64-w64-mingw32-gcc, loading ``binaries/x86_64-windows/*.dll`` (``win64``)
under wine64. Both co-simulate the paper scenario (``paper-sim``, law
``proposed``, ``friction_enforced`` false, the controller's default
parameters = the paper's Table I, with ``joint_limit_tolerance = -1`` as in
every paper run: the paper's simulation has no joint limits) for 1 s and
write every tick's controller torques and outputs and the plant's outputs as
IEEE bit patterns.

Result (measured on Debian 12, wine 8.0, mingw-w64 gcc 12, rustc 1.95):
NOT bit-identical. The time grid and the discrete signals
(contact_valid, slipping, contact_sample_age) are identical; the continuous
signals differ in their last bits from the first tick on, the largest
difference relative to the signal's magnitude being 1.4e-11 (contact_force,
planned_contact_forces; tau 7e-12; q 2e-15; object_position 8e-16), the same
for FMI 3.0 and 2.0. Cause: the transcendental functions. Rust's f64::sin,
cos, sin_cos, tan, atan, atan2, acos, exp, ln, powf, hypot call the C
runtime's libm: glibc's on Linux, on windows-gnu msvcrt.dll's (under wine,
wine's own implementation) and mingw-w64's libmingwex (sincos, hypot,
linked statically). Each is within 1 ulp but they round some arguments
differently (``tests/hosts/libm_probe.c``: e.g. hypot 14 %, acos 8 %, atan
6 %, tan 4 %, sin/cos 0.1 % of 20 000 arguments, 1 ulp each), and the closed
loop (the QP's solution is sensitive to its data at the 1e-12 level) carries
a 1-ulp change of the first tick's kinematics into every later tick. So the
test asserts: identical tick grid and discrete signals, every continuous
signal within ``REL_BOUND`` = 1e-9 of its largest magnitude (70x the
measured 1.4e-11), and, whenever anything differs, that the probe finds
libm results that differ (the stated cause holds). On real Windows msvcrt.dll
is Microsoft's, not wine's: the last bits may differ again, by the same
mechanism.

Also checked on each DLL (``x86_64-w64-mingw32-objdump -p``): it is PE32+
x86-64, imports only DLLs of ``tests/hosts/windows_dlls.txt`` (each with why
every Windows 10+ has it), and exports the same fmi3*/fmi2* functions as the
Linux library's dynamic symbols.

wine 8.0 lacks ``bcryptprimitives.dll`` (Rust std's ``ProcessPrng``): the test
builds a stand-in (``tests/hosts/bcryptprimitives_stub.c``, over
``BCryptGenRandom``) next to the host executable; Windows 10+ has the real
one. The wine prefix is the test's own (a temporary directory), WINEDEBUG=-all,
every wine call has a timeout, and ``wineserver -k`` ends it.

Tools (Debian): gcc, gcc-mingw-w64-x86-64, binutils-mingw-w64-x86-64, wine64.
Missing tools or binaries skip, or fail with REQUIRE_FMUS=1 (the test command).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "hosts"))

import hostcfg  # noqa: E402
from hostcfg import HOSTS, MODELS  # noqa: E402

T_END = 1.0
CONTROLLER = {"law": 2, "joint_limit_tolerance": -1.0}
PLANT = {"scenario": "paper-sim", "friction_enforced": False}
WINE_TIMEOUT = 900
#: largest difference allowed between the two builds, relative to the signal's
#: largest magnitude over the run (measured: 1.4e-11, see the module docstring)
REL_BOUND = 1e-9
#: the Windows DLL and the Linux library of each FMI version's FMUs
WIN = {3: ("x86_64-windows", "x86_64-linux"), 2: ("win64", "linux64")}


def winpath(p: Path) -> str:
    """wine's drive Z: is the Unix root."""
    return "Z:" + str(p.resolve()).replace("/", "\\")


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """pair_host built natively and for Windows (with the bcryptprimitives stand-in)."""
    gcc = hostcfg.tool("gcc", "cc", env="CC", debian="gcc")
    mingw = hostcfg.tool("x86_64-w64-mingw32-gcc", debian="gcc-mingw-w64-x86-64")
    d = tmp_path_factory.mktemp("hosts")
    src = HOSTS / "pair_host.c"
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror"]
    hostcfg.run([gcc, *flags, "-o", str(d / "pair_host"), str(src), "-ldl"], 300)
    hostcfg.run([mingw, *flags, "-o", str(d / "pair_host.exe"), str(src), "-lpsapi"], 300)
    probe = HOSTS / "libm_probe.c"
    hostcfg.run([gcc, *flags, "-o", str(d / "libm_probe"), str(probe), "-lm"], 300)
    hostcfg.run([mingw, *flags, "-o", str(d / "libm_probe.exe"), str(probe)], 300)
    hostcfg.run([mingw, *flags, "-shared", "-o", str(d / "bcryptprimitives.dll"),
                 str(HOSTS / "bcryptprimitives_stub.c"), "-lbcrypt"], 300)
    return d


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """(wine64, environment) with a prefix of this test's own, ended at teardown."""
    yield from hostcfg.wine_prefix(tmp_path_factory, WINE_TIMEOUT)


def packaged(fmu_dir: Path, version: int, platform: str, dest: Path):
    """{model: library path} taken out of the packaged FMUs, and {model: .fmu}."""
    suffix = hostcfg.PLATFORMS[version][platform]
    fmus = {m: hostcfg.fmu_file(fmu_dir, version, m) for m in MODELS}
    libs = {m: hostcfg.extract_binary(fmus[m], platform, suffix, dest) for m in MODELS}
    return libs, fmus


def run_both(fmu_dir, hosts, wine, version, tmp_path, loads=0):
    win, lin = WIN[version]
    lin_libs, fmus = packaged(fmu_dir, version, lin, tmp_path / lin)
    win_libs, _ = packaged(fmu_dir, version, win, tmp_path / win)
    cfg_l, cfg_w = tmp_path / "linux.cfg", tmp_path / "windows.cfg"
    cols = hostcfg.write_config(cfg_l, version, {m: str(p) for m, p in lin_libs.items()}, fmus,
                                T_END, CONTROLLER, PLANT, loads)
    cols_w = hostcfg.write_config(cfg_w, version, {m: winpath(p) for m, p in win_libs.items()},
                                  fmus, T_END, CONTROLLER, PLANT, loads)
    assert cols == cols_w
    out_l, out_w = tmp_path / "linux.out", tmp_path / "windows.out"
    hostcfg.run([str(hosts / "pair_host"), str(cfg_l), str(out_l)], 600)
    wine64, env = wine
    hostcfg.run([wine64, str(hosts / "pair_host.exe"), winpath(cfg_w), winpath(out_w)],
                WINE_TIMEOUT, env=env, cwd=str(hosts))
    return cols, hostcfg.read_output(out_l, cols), hostcfg.read_output(out_w, cols)


@pytest.mark.parametrize("version", [3, 2], ids=["fmi3", "fmi2"])
def test_windows_pair_matches_linux(fmu_dir, hosts, wine, version, tmp_path):
    cols, (ticks_l, rows_l), (ticks_w, rows_w) = run_both(fmu_dir, hosts, wine, version, tmp_path)
    n_expected = int(T_END / 0.003 + 1e-9) + (1 if version == 3 else 0)
    assert ticks_l == list(range(n_expected)), "the Linux run did not record every tick"
    assert ticks_w == ticks_l, "the Windows run did not record every tick"
    # the run did something: the object is held, the torques are not all zero
    tau = [j + 1 for j, c in enumerate(cols) if c.startswith("controller.tau")]
    assert any(hostcfg.as_float(r[j]) != 0.0 for r in rows_l for j in tau)
    stats = hostcfg.by_signal(cols, rows_l, rows_w)
    print(f"\nFMI {version}.0, Windows (wine) vs Linux, {len(rows_l)} ticks:\n"
          + hostcfg.table(stats))
    # discrete signals and the time grid: bit-identical
    for key in ("time", "plant.contact_valid", "plant.slipping",
                "controller.contact_sample_age"):
        assert stats[key][0] == 0, f"{key} differs between Windows and Linux"
    # the rest: within 1e-9 of each signal's largest magnitude (measured: 3e-11)
    too_far = {k: v for k, v in stats.items() if v[1] > REL_BOUND * max(v[2], 1e-300)}
    assert not too_far, ("Windows vs Linux beyond the rounding of the C runtime's libm:\n"
                         + hostcfg.table(too_far))
    if any(v[0] for v in stats.values()):
        # the stated cause: the two C runtimes' libm round some results differently
        probe = libm_probe(hosts, wine, tmp_path)
        print("libm, Windows (wine) vs Linux:\n" + "\n".join(
            f"  {f}: {n} of {m} results differ, at most {u} ulp" for f, (n, m, u) in probe.items()))
        assert any(n for n, _, _ in probe.values()), (
            "the FMU outputs differ but the two C runtimes' libm agree on every probed "
            "argument: the stated cause does not hold")


def libm_probe(hosts, wine, tmp_path):
    """{function: (results that differ, results, largest ulp distance)} of
    tests/hosts/libm_probe.c, Linux build vs Windows build under wine."""
    lin, win = tmp_path / "libm.linux", tmp_path / "libm.windows"
    hostcfg.run([str(hosts / "libm_probe"), str(lin)], 120)
    wine64, env = wine
    hostcfg.run([wine64, str(hosts / "libm_probe.exe"), winpath(win)], WINE_TIMEOUT, env=env,
                cwd=str(hosts))
    return hostcfg.compare_probe(lin, win)


def _allowed_dlls() -> dict[str, str]:
    out = {}
    for line in (HOSTS / "windows_dlls.txt").read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            name, _, why = line.partition(" ")
            assert why.strip(), f"windows_dlls.txt: {name} has no reason"
            out[name.lower()] = why.strip()
    return out


def _dynamic_fmi_symbols(objdump: str, so: Path, prefix: str) -> set[str]:
    text = hostcfg.run([objdump, "-T", str(so)], 120).stdout
    names = set()
    for line in text.splitlines():
        f = line.split()
        if len(f) >= 7 and ".text" in f and f[-1].startswith(prefix):
            names.add(f[-1])
    return names


@pytest.mark.parametrize("version", [3, 2], ids=["fmi3", "fmi2"])
@pytest.mark.parametrize("mid", MODELS)
def test_dll_imports_and_exports(fmu_dir, tmp_path, version, mid):
    pe_objdump = hostcfg.tool("x86_64-w64-mingw32-objdump", "llvm-objdump",
                              debian="binutils-mingw-w64-x86-64")
    objdump = hostcfg.tool("objdump", debian="binutils")
    win, lin = WIN[version]
    fmu = hostcfg.fmu_file(fmu_dir, version, mid)
    dll = hostcfg.extract_binary(fmu, win, ".dll", tmp_path / "win")
    so = hostcfg.extract_binary(fmu, lin, ".so", tmp_path / "lin")
    text = hostcfg.run([pe_objdump, "-p", str(dll)], 120).stdout
    assert re.search(r"file format pei-x86-64", text), text[:400]
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", text)}
    assert imports, "no import table found"
    allowed = _allowed_dlls()
    extra = sorted(imports - set(allowed))
    assert not extra, f"{dll.name} imports DLLs not on tests/hosts/windows_dlls.txt: {extra}"
    # the export table: "[   n] +base[   m] rva name"
    m = re.search(r"\[Ordinal/Name Pointer\] Table(.*?)(\n\n|\Z)", text, re.S)
    assert m, "no export table"
    exports = set(re.findall(r"\]\s+(\w+)\s*$", m.group(1), re.M))
    prefix = f"fmi{version}"
    want = _dynamic_fmi_symbols(objdump, so, prefix)
    assert len(want) > 20, f"{so.name}: only {sorted(want)}"
    got = {e for e in exports if e.startswith(prefix)}
    assert got == want, (f"{dll.name} exports differ from {so.name}: missing "
                         f"{sorted(want - got)}, extra {sorted(got - want)}")
    other = "fmi3" if version == 2 else "fmi2"
    assert not any(e.startswith(other) for e in exports), f"{dll.name} exports {other}* symbols"


LOAD_CYCLES = 150


@pytest.mark.parametrize("version", [3, 2], ids=["fmi3", "fmi2"])
def test_load_unload_keeps_memory_flat(fmu_dir, hosts, wine, version, tmp_path):
    """``LOAD_CYCLES`` x (LoadLibrary, instantiate, free, FreeLibrary) of both
    DLLs under wine, after 20 warm-up cycles: private bytes grow by less than
    2 MB (the layer's DllMain frees the tables at FreeLibrary: without it, 70 KB a
    load, 21 MB here). The same loop over the Linux libraries, for comparison.
    Kept below about 270 cycles: under wine 8.0 a process that loads the pair
    more often aborts with Rust std's "out of TLS indexes" (see the report of
    issue #26)."""
    win, lin = WIN[version]
    lin_libs, fmus = packaged(fmu_dir, version, lin, tmp_path / lin)
    win_libs, _ = packaged(fmu_dir, version, win, tmp_path / win)
    growth = {}
    for name, libs, conv in (("linux", lin_libs, str), ("windows", win_libs, winpath)):
        cfg, out = tmp_path / f"{name}-loads.cfg", tmp_path / f"{name}-loads.out"
        hostcfg.write_config(cfg, version, {m: conv(p) for m, p in libs.items()}, fmus, 0.003,
                             CONTROLLER, PLANT, loads=LOAD_CYCLES)
        if name == "linux":
            r = hostcfg.run([str(hosts / "pair_host"), str(cfg), str(out)], 600)
        else:
            wine64, env = wine
            r = hostcfg.run([wine64, str(hosts / "pair_host.exe"), winpath(cfg), winpath(out)],
                            WINE_TIMEOUT, env=env, cwd=str(hosts))
        line = next(x for x in r.stdout.splitlines() if x.startswith("loads "))
        n, before, after = (int(x) for x in line.split()[1:4])
        assert n == LOAD_CYCLES and before > 0, line
        growth[name] = after - before
        print(f"\nFMI {version}.0 {name}: {n} load/instantiate/free/unload cycles of both "
              f"libraries: memory {before // 1024} -> {after // 1024} KiB")
    for name, g in growth.items():
        assert g < 2 << 20, f"{name}: memory grew by {g // 1024} KiB over {LOAD_CYCLES} cycles"
