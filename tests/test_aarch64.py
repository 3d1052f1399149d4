"""The aarch64 Linux binaries of the packaged FMUs, run for real under
qemu-aarch64 (issue #26).

``grasp-runner`` built for aarch64-unknown-linux-gnu runs the 15 s paper
co-simulation (``grasp-runner run --fmu-dir $FMU_DIR --law 2
--friction-enforced false --t-end 15 --set joint_limit_tolerance=-1``: the
paper's simulation has no joint limits) under ``qemu-aarch64 -L
/usr/aarch64-linux-gnu`` against ``binaries/aarch64-linux/*.so`` of the
packaged FMUs; the host's grasp-runner runs the same command against
``binaries/x86_64-linux/*.so``. The two CSVs are compared column by column.

The aarch64 runner is not built here (a cross build is minutes):
``scripts/cross-tests.sh`` builds it to
``<target>/aarch64-unknown-linux-gnu/release/grasp-runner``;
``GRASP_RUNNER_AARCH64`` overrides the path, ``GRASP_RUNNER`` the host's.

Result (measured on Debian 12, glibc 2.36, qemu 7.2, rustc 1.95): NOT
bit-identical. The header, the row count, the time and tick columns and the
discrete columns (contact_valid, slipping, solver_status...) are identical;
85 of 99 columns differ in their last bits from the first tick on (tau[0] by
1 ulp at t = 0), the largest difference relative to the column's largest
magnitude being 1.2e-8 (plant.contact_force; tau 3.4e-9, task_state 5e-12,
object_position 4.7e-12; the test prints the table). Cause: glibc's hypot
alone. The Rust code does the same IEEE operations on both targets (rustc
never fuses a multiply and an add on its own; sqrt is exact), and of the libm
functions the FMUs import (sin, cos, sincos, tan, atan, atan2, acos, exp,
log, pow, hypot) glibc 2.36 gives the same bits on both for 20 000 probed
arguments each except hypot (``tests/hosts/libm_probe.c``: 13 % of them, 1 ulp;
its aarch64 build takes a fused multiply-add path). The controller's
f64::hypot calls it, and the closed loop (the QP's solution is sensitive at
the 1e-12 level) carries the first tick's 1-ulp change into every later
tick. Proof in the test: with ``tests/hosts/hypot_shim.c`` (a hypot of plain
IEEE operations) preloaded into both runs, the two 15 s CSVs are
bit-identical. The test asserts all of that: identical header, rows, time
and discrete columns, every other column within ``REL_BOUND`` = 1e-7 of its
largest magnitude (8x the measured 1.2e-8), and, whenever anything differs,
bit-identity with the shim.

Tools (Debian): qemu-user (qemu-aarch64), libc6-arm64-cross (the sysroot
/usr/aarch64-linux-gnu), gcc-aarch64-linux-gnu (the probe), gcc. Missing tools
or binaries skip, or fail with REQUIRE_FMUS=1 (the test command).
"""

from __future__ import annotations

import csv
import math
import os
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "hosts"))

import hostcfg  # noqa: E402
from hostcfg import HOSTS, MODELS  # noqa: E402

SYSROOT = os.environ.get("AARCH64_SYSROOT", "/usr/aarch64-linux-gnu")
T_END = "15"
#: the paper's simulation has no joint limits (the controller's default 0.05 rad
#: rejects the paper run's ticks from t = 1.05 s on, status 21)
PAPER_SET = ["--set", "joint_limit_tolerance=-1"]
QEMU_TIMEOUT = 1800
#: largest difference allowed between the two runs, relative to the column's
#: largest magnitude over the run (see the module docstring)
REL_BOUND = 1e-7
#: columns that must be identical: the grid and the discrete signals
EXACT = ("time", "tick", "plant.contact_valid", "plant.slipping", "controller.solver_status",
         "controller.tick_count", "controller.contact_sample_age")


def aarch64_runner() -> Path:
    p = Path(os.environ.get("GRASP_RUNNER_AARCH64",
                            hostcfg.target_dir() / "aarch64-unknown-linux-gnu" / "release" / "grasp-runner"))
    if not p.is_file():
        hostcfg.missing(f"{p} is missing: run scripts/cross-tests.sh (or set GRASP_RUNNER_AARCH64)")
    return p


@pytest.fixture(scope="module")
def qemu():
    q = hostcfg.tool("qemu-aarch64", "qemu-aarch64-static", env="QEMU_AARCH64", debian="qemu-user")
    if not (Path(SYSROOT) / "lib" / "ld-linux-aarch64.so.1").exists():
        hostcfg.missing(f"{SYSROOT}/lib/ld-linux-aarch64.so.1 is missing: install the Debian "
                        f"package libc6-arm64-cross (or set AARCH64_SYSROOT)")
    return [q, "-L", SYSROOT]


def read_csv(path: Path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def _value(s: str) -> float:
    return float(s) if s else math.nan


def test_packaged_fmus_hold_aarch64_binaries(fmu_dir, tmp_path):
    for mid in MODELS:
        fmu = hostcfg.fmu_file(fmu_dir, 3, mid)
        so = hostcfg.extract_binary(fmu, "aarch64-linux", ".so", tmp_path)
        head = so.read_bytes()[:20]
        assert head[:4] == b"\x7fELF" and head[4] == 2, f"{so}: not a 64-bit ELF"
        machine = int.from_bytes(head[18:20], "little")
        assert machine == 183, f"{so}: e_machine {machine}, not EM_AARCH64 (183)"


def test_aarch64_runner_paper_run_matches_x86_64(fmu_dir, qemu, tmp_path):
    cmd = ["run", "--fmu-dir", str(fmu_dir), "--law", "2", "--friction-enforced", "false",
           "--t-end", T_END, *PAPER_SET]
    x86, arm = tmp_path / "x86_64.csv", tmp_path / "aarch64.csv"
    t = time.perf_counter()
    hostcfg.run([str(hostcfg.host_runner()), *cmd, "--out", str(x86)], 900, cwd=str(tmp_path))
    t_x86 = time.perf_counter() - t
    t = time.perf_counter()
    hostcfg.run([*qemu, str(aarch64_runner()), *cmd, "--out", str(arm)], QEMU_TIMEOUT,
                cwd=str(tmp_path))
    t_arm = time.perf_counter() - t
    head_x, rows_x = read_csv(x86)
    head_a, rows_a = read_csv(arm)
    assert head_a == head_x, "the two runs wrote different columns"
    assert len(rows_a) == len(rows_x) == 5001, f"{len(rows_x)} and {len(rows_a)} rows"
    print(f"\npaper run 15 s: x86_64 {t_x86:.1f} s, aarch64 under qemu {t_arm:.1f} s")
    stats = hostcfg.column_stats(head_x, rows_x, rows_a)
    differing = {k: v for k, v in stats.items() if v[0]}
    print(f"{len(differing)} of {len(head_x)} columns differ:\n" + hostcfg.table(differing))
    bases = {h.split("[", 1)[0] for h in head_x}
    assert set(EXACT) <= bases, f"columns missing: {sorted(set(EXACT) - bases)}"
    for name, (nd, _, _, _) in stats.items():
        if name.split("[", 1)[0] in EXACT:
            assert nd == 0, f"{name} differs between aarch64 and x86_64 ({nd} rows)"
    too_far = {k: v for k, v in stats.items() if v[1] > REL_BOUND * max(v[2], 1e-300)}
    assert not too_far, "aarch64 vs x86_64 beyond the bound:\n" + hostcfg.table(too_far)
    if differing:
        probe = libm_probe(qemu, tmp_path)
        print("libm, aarch64 vs x86_64:\n" + "\n".join(
            f"  {f}: {n} of {m} results differ, at most {u} ulp" for f, (n, m, u) in probe.items()))
        # the stated cause: glibc's hypot. With a hypot of plain IEEE operations
        # preloaded into both runs they are bit-identical.
        shims = build_hypot_shims(tmp_path)
        x86_s, arm_s = tmp_path / "x86_64-shim.csv", tmp_path / "aarch64-shim.csv"
        hostcfg.run([str(hostcfg.host_runner()), *cmd, "--out", str(x86_s)], 900, cwd=str(tmp_path),
                    env=dict(os.environ, LD_PRELOAD=str(shims[0])))
        hostcfg.run([*qemu, "-E", f"LD_PRELOAD={shims[1]}", str(aarch64_runner()), *cmd,
                     "--out", str(arm_s)], QEMU_TIMEOUT, cwd=str(tmp_path))
        assert x86_s.read_bytes() != x86.read_bytes(), "the preloaded hypot was not used"
        assert arm_s.read_bytes() == x86_s.read_bytes(), (
            "with the same hypot in both runs they still differ: glibc's hypot is not the "
            "only cause")
        print("with tests/hosts/hypot_shim.c preloaded into both: bit-identical")


def build_hypot_shims(tmp_path):
    gcc = hostcfg.tool("gcc", "cc", env="CC", debian="gcc")
    cross = hostcfg.tool("aarch64-linux-gnu-gcc", debian="gcc-aarch64-linux-gnu")
    src = HOSTS / "hypot_shim.c"
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-ffp-contract=off", "-fPIC",
             "-shared"]
    out = (tmp_path / "hypot_shim.so", tmp_path / "hypot_shim.aarch64.so")
    hostcfg.run([gcc, *flags, "-o", str(out[0]), str(src), "-lm"], 300)
    hostcfg.run([cross, *flags, "-o", str(out[1]), str(src), "-lm"], 300)
    return out


def libm_probe(qemu, tmp_path):
    gcc = hostcfg.tool("gcc", "cc", env="CC", debian="gcc")
    cross = hostcfg.tool("aarch64-linux-gnu-gcc", debian="gcc-aarch64-linux-gnu")
    src = HOSTS / "libm_probe.c"
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror"]
    hostcfg.run([gcc, *flags, "-o", str(tmp_path / "probe"), str(src), "-lm"], 300)
    hostcfg.run([cross, *flags, "-o", str(tmp_path / "probe.aarch64"), str(src), "-lm"], 300)
    a, b = tmp_path / "libm.x86_64", tmp_path / "libm.aarch64"
    hostcfg.run([str(tmp_path / "probe"), str(a)], 120)
    hostcfg.run([*qemu, str(tmp_path / "probe.aarch64"), str(b)], 600)
    return hostcfg.compare_probe(a, b)


LOAD_CYCLES = 150


def test_aarch64_load_unload_keeps_the_heap_flat(fmu_dir, qemu, tmp_path):
    """``LOAD_CYCLES`` x (dlopen, instantiate, free, dlclose) of both aarch64
    libraries of the packaged FMI 3.0 FMUs under qemu, by ``tests/hosts/pair_host.c``
    built for aarch64: glibc's heap in use (mallinfo2) grows by less than 1 MB
    (measured: 2 KB; without the layer's unload destructor a load leaves its
    tables, about 70 KB, as measured on Windows before its DllMain: 21 MB
    here). This replaces the FMU crates' ``load_unload_cycles_keep_memory_flat``
    under qemu (scripts/cross-tests.sh skips those): they measure the
    resident set, which under qemu-user grows by about 45 KB a load with
    qemu's own translated-code cache (the test prints both figures)."""
    cross = hostcfg.tool("aarch64-linux-gnu-gcc", debian="gcc-aarch64-linux-gnu")
    host = tmp_path / "pair_host.aarch64"
    hostcfg.run([cross, "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror", "-o",
                 str(host), str(HOSTS / "pair_host.c"), "-ldl"], 300)
    fmus = {m: hostcfg.fmu_file(fmu_dir, 3, m) for m in MODELS}
    libs = {m: str(hostcfg.extract_binary(fmus[m], "aarch64-linux", ".so", tmp_path / "lib"))
            for m in MODELS}
    cfg = tmp_path / "loads.cfg"
    hostcfg.write_config(cfg, 3, libs, fmus, 0.003, {"law": 2, "joint_limit_tolerance": -1.0},
                         {"scenario": "paper-sim", "friction_enforced": False},
                         loads=LOAD_CYCLES)
    r = hostcfg.run([*qemu, str(host), str(cfg), str(tmp_path / "out")], QEMU_TIMEOUT)
    line = next(x for x in r.stdout.splitlines() if x.startswith("loads "))
    n, rss0, rss1, _, _, heap0, heap1 = (int(x) for x in line.split()[1:8])
    print(f"\naarch64 under qemu, {n} load/instantiate/free/unload cycles of both libraries: "
          f"heap {heap0 // 1024} -> {heap1 // 1024} KiB, resident set (with qemu's code "
          f"cache) {rss0 // 1024} -> {rss1 // 1024} KiB")
    assert n == LOAD_CYCLES and heap0 > 0, line
    assert heap1 - heap0 < 1 << 20, f"the heap grew by {(heap1 - heap0) // 1024} KiB"
