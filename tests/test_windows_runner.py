"""``grasp-runner`` built for Windows (x86_64-pc-windows-gnu), run for real under
wine64 (issue #27, item 5).

The Windows runner is not built here (a cross build is minutes):
``scripts/cross-tests.sh`` builds it to
``<target>/x86_64-pc-windows-gnu/release/grasp-runner.exe``;
``GRASP_RUNNER_WINDOWS`` overrides the path, ``GRASP_RUNNER`` the host's.

* HIL: ``grasp-runner.exe hil --bus udp:PORT --controller builtin:hold
  --cycles 300`` under wine against ``tests/hil/emulator.py`` (python-can, the
  joint-space model with tactile frames first, in lockstep: the hand waits for a
  set's 4 torques before it sends the next) on the loopback UDP multicast bus: the
  Windows process (wine's Winsock over the host's sockets: SO_REUSEADDR, no
  SO_REUSEPORT; the receive deadline by WSAPoll) and the Linux emulator share the
  group 239.74.163.2 on 127.0.0.1. Asserted: the report line (completed, 300
  cycles, each with its latency, safe stop complete, exit 0) and the emulator's frame
  log: the handshake, every position set sent after SERVO_ON answered by
  SET_TORQUE of the 4 fingers before the next set, and the safe stop at the end
  (zero torque on the 4 fingers, SET_PERIOD 0, SERVO_OFF).
* Ctrl-C: SIGINT to the wine process (wine turns it into CTRL_C_EVENT; the
  runner's console control handler, not signal-hook on Windows, see
  runner/master/src/ctrl_c.rs) ends the run with the safe stop and status 130;
  during ``grasp-runner run`` it ends the run with the rows so far in
  ``<out>.partial`` and status 130.
* The executable: PE32+ x86-64 console program importing only DLLs of
  tests/hosts/windows_dlls.txt (every Windows 10+ has them).
* ``--bus socketcan:can0``, ``--realtime`` and ``--cpu`` on Windows: refused
  (exit 1, nothing sent) with the messages of docs/hil.md ("On Windows").
* Co-simulation: ``grasp-runner.exe run`` of the FMU pair (the Windows DLLs of
  ``$FMU_DIR/*.fmu``) on the paper run (law 2, friction not enforced, no joint
  limits, ``T_END`` = 15 s) against the host's runner (the Linux libraries of the
  same FMUs). NOT bit-identical, for the reason tests/test_windows.py states (the C
  runtime's libm: msvcrt.dll under wine and mingw-w64's libmingwex round some
  results 1 ulp apart from glibc, and the closed loop carries the first tick's
  difference on). Measured (Debian 12, wine 8.0, mingw-w64 gcc 12): 85 of 99
  columns differ, the largest difference relative to the column's largest
  magnitude 1.2e-8 (plant.contact_force) over 15 s, 9.4e-11 over the first 1 s
  (tests/test_windows.py's pair host: 1.4e-11 over 1 s); the time grid and the
  discrete columns are identical. Asserted: identical header, row count, time grid
  and discrete columns; every other column within ``REL_BOUND`` = 1e-7 of its
  largest magnitude. The test prints the table of the columns that differ.

wine 8.0 lacks ``bcryptprimitives.dll`` (Rust std's ``ProcessPrng``): the
test runs a copy of the runner next to the stand-in that tests/test_windows.py
builds too (``tests/hosts/bcryptprimitives_stub.c``; the application directory
comes first in the DLL search order, so the FMUs' DLLs find it as well). The wine
prefix is the test's own (a temporary directory), WINEDEBUG=-all, every wine call
has a timeout, and ``wineserver -k`` ends it.

Tools (Debian): wine64, gcc-mingw-w64-x86-64 (the stand-in DLL; the runner's
cross build), binutils-mingw-w64-x86-64 (objdump: the imported DLLs), python-can
and cantools (the emulator, requirements.txt). Missing
tools or binaries skip, or fail with REQUIRE_FMUS=1 (the test command).
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE / "hosts"))
sys.path.insert(0, str(HERE / "hil"))

import hostcfg  # noqa: E402
from emulator import read_log, safe_stop_observed  # noqa: E402
from rustbin import unique_port  # noqa: E402

EMULATOR = HERE / "hil" / "emulator.py"
REAL_MAP = ROOT / "examples" / "hil" / "allegro_joint_map.toml"
PERIOD_MS = 3
HIL_CYCLES = 300
WINE_TIMEOUT = 900
#: the paper co-simulation's length [s] (tests/test_aarch64.py's 15 s run)
T_END = "15"
#: largest difference allowed between the two runs, relative to the column's largest
#: magnitude over the run (measured: 1.2e-8, see the module docstring)
REL_BOUND = 1e-7
#: columns that must be identical: the grid and the discrete signals
EXACT = ("time", "tick", "plant.contact_valid", "plant.slipping", "controller.solver_status",
         "controller.tick_count", "controller.contact_sample_age")
PAPER = ["--law", "2", "--friction-enforced", "false", "--t-end", T_END,
         "--set", "joint_limit_tolerance=-1"]


def winpath(p: Path) -> str:
    """wine's drive Z: is the Unix root."""
    return "Z:" + str(Path(p).resolve()).replace("/", "\\")


def windows_runner() -> Path:
    p = Path(os.environ.get("GRASP_RUNNER_WINDOWS",
                            hostcfg.target_dir() / "x86_64-pc-windows-gnu" / "release" / "grasp-runner.exe"))
    if not p.is_file():
        hostcfg.missing(f"{p} is missing: run scripts/cross-tests.sh (or set GRASP_RUNNER_WINDOWS)")
    return p


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """(wine64, environment) with a prefix of this test's own, ended at teardown."""
    yield from hostcfg.wine_prefix(tmp_path_factory, WINE_TIMEOUT)


@pytest.fixture(scope="module")
def runner_exe(tmp_path_factory) -> Path:
    """A copy of grasp-runner.exe beside the bcryptprimitives.dll stand-in."""
    exe = windows_runner()
    mingw = hostcfg.tool("x86_64-w64-mingw32-gcc", debian="gcc-mingw-w64-x86-64")
    d = tmp_path_factory.mktemp("winrunner")
    shutil.copy2(exe, d / "grasp-runner.exe")
    hostcfg.run([mingw, "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror", "-shared",
                 "-o", str(d / "bcryptprimitives.dll"),
                 str(HERE / "hosts" / "bcryptprimitives_stub.c"), "-lbcrypt"], 300)
    return d / "grasp-runner.exe"


def test_runner_is_a_windows_executable(runner_exe):
    """PE32+ x86-64 (IMAGE_FILE_MACHINE_AMD64), a console program."""
    b = runner_exe.read_bytes()
    assert b[:2] == b"MZ", "not a DOS/PE executable"
    pe = int.from_bytes(b[0x3C:0x40], "little")
    assert b[pe:pe + 4] == b"PE\0\0", "no PE header"
    assert int.from_bytes(b[pe + 4:pe + 6], "little") == 0x8664, "not x86-64"
    opt = pe + 24
    assert int.from_bytes(b[opt:opt + 2], "little") == 0x20B, "not PE32+"
    subsystem = int.from_bytes(b[opt + 68:opt + 70], "little")
    assert subsystem == 3, f"subsystem {subsystem}, not IMAGE_SUBSYSTEM_WINDOWS_CUI (3)"


def test_runner_imports_only_dlls_every_windows_has(runner_exe):
    """The DLLs the runner imports (``objdump -p``) are those of
    tests/hosts/windows_dlls.txt, the FMUs' list (each with why every Windows 10+
    has it)."""
    objdump = hostcfg.tool("x86_64-w64-mingw32-objdump", debian="binutils-mingw-w64-x86-64")
    text = hostcfg.run([objdump, "-p", str(runner_exe)], 120).stdout
    dlls = {line.split(":", 1)[1].strip().lower() for line in text.splitlines()
            if line.strip().startswith("DLL Name:")}
    allowed = set()
    for line in (HERE / "hosts" / "windows_dlls.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            allowed.add(line.split()[0].lower())
    assert "ws2_32.dll" in dlls, dlls  # the UDP bus: Winsock
    assert dlls <= allowed, f"not in windows_dlls.txt: {sorted(dlls - allowed)}"


def _wine_run(wine, args, timeout, cwd):
    wine64, env = wine
    return subprocess.run([wine64, *args], capture_output=True, text=True, timeout=timeout,
                          env=env, cwd=str(cwd))


# -- HIL under wine ------------------------------------------------------------------------------


def _position_sets(log):
    """Indices (into log) of the last POSITION frame of each set the hand sent."""
    return [i for i, r in enumerate(log) if r["dir"] == "tx" and r["name"] == "POSITION_F4"]


@pytest.fixture(scope="module")
def hil_run(wine, runner_exe, tmp_path_factory):
    """The Windows runner (builtin:hold) against the Linux emulator, in lockstep."""
    tmp = tmp_path_factory.mktemp("hil")
    port = unique_port()
    log_path = tmp / "emu.jsonl"
    emu = subprocess.Popen(
        [sys.executable, str(EMULATOR), "--port", str(port), "--log", str(log_path),
         "--exit-after-safe-stop", "--max-seconds", "240", "--tactile", "--tactile-first",
         "--lockstep"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        ready = json.loads(emu.stdout.readline() or "{}")
        assert ready.get("ready"), emu.stderr.read()
        t = time.monotonic()
        p = _wine_run(wine, [str(runner_exe), "hil", "--bus", f"udp:{port}",
                             "--controller", "builtin:hold", "--joint-map", winpath(REAL_MAP),
                             "--period-ms", str(PERIOD_MS), "--cycles", str(HIL_CYCLES),
                             "--periods-timeout", "40", "--reply-timeout-ms", "1000",
                             "--set", "kp=0.5", "--set", "kd=0.005", "--report-latency"],
                      timeout=300, cwd=tmp)
        wall = time.monotonic() - t
        emu_out, emu_err = emu.communicate(timeout=60)
    finally:
        if emu.poll() is None:
            emu.kill()
            emu.communicate()
    lines = [json.loads(x) for x in p.stdout.splitlines() if x.strip().startswith("{")]
    emu_lines = [json.loads(x) for x in emu_out.splitlines() if x.strip()]
    summary = next((x["summary"] for x in reversed(emu_lines) if "summary" in x), None)
    assert summary is not None, emu_out + emu_err
    return dict(rc=p.returncode, report=lines[-1] if lines else {}, stdout=p.stdout,
                stderr=p.stderr, emu=summary, log=read_log(log_path), wall_s=wall)


def test_hil_hold_under_wine_completes_with_the_safe_stop(hil_run):
    r = hil_run["report"]
    assert r.get("stop_reason") == "completed", (hil_run["rc"], hil_run["stdout"][-2000:],
                                                  hil_run["stderr"][-3000:])
    assert hil_run["rc"] == 0, hil_run["stderr"][-3000:]
    # (missed_cycles counts the hand's late sets: the lockstep emulator on a loaded
    # machine, not the runner; printed below)
    assert r["cycles"] == HIL_CYCLES, r
    assert r["frames"]["corrupt"] == 0 and r["frames"]["incomplete"] == 0, r
    assert r["safe_stop_sent"] > 0 and r["safe_stop_complete"], r
    # the handshake's replies came through wine's sockets; nothing of its own heard
    assert r["hand"]["serial"] == "SAH040E1" and r["hand"]["fw"] == 0x0402, r
    assert r["transport"]["received"] >= 4 * HIL_CYCLES and r["transport"]["malformed"] == 0, r
    assert r["latency_us"]["n"] == HIL_CYCLES, r
    emu = hil_run["emu"]
    assert emu["lockstep_timeouts"] == 0 and emu["malformed"] == 0, emu
    assert emu["safe_stop_observed"] and not emu["servo_on"], emu
    assert all(v == 0 for v in emu["periods"].values()), emu
    print(f"\nHIL under wine: {r['cycles']} cycles in {hil_run['wall_s']:.1f} s wall (wine start "
          f"included); latency last POSITION rx -> last SET_TORQUE tx p50 "
          f"{r['latency_us']['p50']:.0f} us, p99 {r['latency_us']['p99']:.0f} us, max "
          f"{r['latency_us']['max']:.0f} us; the hand's late sets {r['missed_cycles']}")


def test_hil_under_wine_answers_every_position_set(hil_run):
    """From the emulator's log: the handshake in order, then every position set sent
    after SERVO_ON answered by SET_TORQUE F1..F4 (each once) before the next set,
    and the frames end with the safe stop."""
    log = hil_run["log"]
    names = [(r["dir"], r["name"], r["rtr"]) for r in log]
    servo_on = next(i for i, r in enumerate(log) if r["dir"] == "rx" and r["name"] == "SERVO_ON")
    hs = [n for d, n, rtr in names[:servo_on + 1] if d == "rx"]
    for a, b in [("SERVO_OFF", "INFORMATION"), ("INFORMATION", "SERIAL"),
                 ("SERIAL", "SET_PERIOD"), ("SET_PERIOD", "SERVO_ON")]:
        assert hs.index(a) < hs.index(b), hs
    sets = [i for i in _position_sets(log) if i > servo_on]
    # the runner ticks once per set (lockstep: the hand waits for the 4 torques), so
    # the hand sent HIL_CYCLES sets, and up to two more if it was quicker than the
    # safe stop: one answering the last cycle's torques and one answering the safe
    # stop's 4 zero torques (also a complete SET_TORQUE set to the lockstep), sent
    # before SET_PERIOD 0 reached it (seen once under wine on a loaded machine: 302)
    assert HIL_CYCLES <= len(sets) <= HIL_CYCLES + 2, len(sets)
    fingers = [f"SET_TORQUE_F{f}" for f in range(1, 5)]
    answers = [[r["name"] for r in log[a + 1:b] if r["dir"] == "rx"
                and (r["name"] or "").startswith("SET_TORQUE")]
               for a, b in zip(sets, [*sets[1:], len(log)])]
    for k, got in enumerate(answers[:HIL_CYCLES - 1]):
        assert sorted(got) == fingers, (k, got)
    # after the last cycle's set: its 4 torques and the safe stop's 4 zero torques
    rest = [n for got in answers[HIL_CYCLES - 1:] for n in got]
    assert sorted(rest) == sorted(fingers * 2), rest
    # every SET_TORQUE a valid frame (the hold of a still hand: zero duty)
    assert all(r["signals"] is not None for r in log
               if r["dir"] == "rx" and (r["name"] or "").startswith("SET_TORQUE"))
    assert safe_stop_observed(log)
    tail = [r["name"] for r in log if r["dir"] == "rx"][-6:]
    assert tail[-2:] == ["SET_PERIOD", "SERVO_OFF"], tail


def test_ctrl_c_under_wine_sends_the_safe_stop(wine, runner_exe, tmp_path):
    """SIGINT to the wine process is Ctrl-C to the Windows program: the safe stop,
    the message and status 130, as on Linux (tests/hil/test_hil_e2e.py)."""
    port = unique_port()
    log_path = tmp_path / "emu.jsonl"
    emu = subprocess.Popen(
        [sys.executable, str(EMULATOR), "--port", str(port), "--log", str(log_path),
         "--exit-after-safe-stop", "--max-seconds", "120", "--tactile"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wine64, env = wine
    runner = None
    try:
        ready = json.loads(emu.stdout.readline() or "{}")
        assert ready.get("ready"), emu.stderr.read()
        runner = subprocess.Popen(
            [wine64, str(runner_exe), "hil", "--bus", f"udp:{port}", "--controller",
             "builtin:hold", "--joint-map", winpath(REAL_MAP), "--period-ms", str(PERIOD_MS),
             "--periods-timeout", "40", "--reply-timeout-ms", "1000"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
            cwd=str(tmp_path))
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and runner.poll() is None:
            if log_path.exists() and '"SERVO_ON"' in log_path.read_text():
                break
            time.sleep(0.05)
        time.sleep(0.5)
        runner.send_signal(signal.SIGINT)
        out, err = runner.communicate(timeout=120)
        emu_out, emu_err = emu.communicate(timeout=60)
    finally:
        for p in (runner, emu):
            if p is not None and p.poll() is None:
                p.kill()
                p.communicate()
    r = json.loads(out.splitlines()[-1]) if out.strip() else {}
    assert r.get("stop_reason") == "signal", (runner.returncode, out[-2000:], err[-3000:])
    assert runner.returncode == 130, err
    assert "stopped by SIGINT" in err and "safe stop sent" in err, err
    assert r["cycles"] > 20 and r["safe_stop_complete"], r
    summary = next(json.loads(x)["summary"] for x in reversed(emu_out.splitlines())
                   if x.strip().startswith('{"summary"'))
    log = read_log(log_path)
    assert safe_stop_observed(log) and summary["safe_stop_observed"] and not summary["servo_on"]


@pytest.mark.parametrize("args, needle", [
    (["--bus", "socketcan:can0"],
     "--bus socketcan:can0: SocketCAN is Linux-only; use --bus udp with the python-can bridge"),
    (["--realtime"], "--realtime: SCHED_FIFO and mlockall are Linux-only"),
    (["--cpu", "0"], "--cpu 0: sched_setaffinity is Linux-only"),
], ids=["socketcan", "realtime", "cpu"])
def test_linux_only_options_are_refused_on_windows(wine, runner_exe, tmp_path, args, needle):
    """Exit 1 (configuration error, nothing sent) with a message naming what to use."""
    port = unique_port()
    cmd = [str(runner_exe), "hil", "--controller", "builtin:hold", "--joint-map",
           winpath(REAL_MAP), *args]
    if "--bus" not in args:
        cmd += ["--bus", f"udp:{port}"]
    p = _wine_run(wine, cmd, timeout=300, cwd=tmp_path)
    assert p.returncode == 1, (p.returncode, p.stdout, p.stderr)
    assert needle in p.stderr, p.stderr
    assert not p.stdout.strip(), p.stdout


# -- co-simulation under wine --------------------------------------------------------------------


def _read_csv(path: Path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def _value(s: str) -> float:
    return float(s) if s else math.nan


def test_windows_runner_paper_run_matches_linux(fmu_dir, wine, runner_exe, tmp_path):
    for mid in hostcfg.MODELS:
        # the Windows runner loads binaries/x86_64-windows/ of the same FMUs
        hostcfg.extract_binary(hostcfg.fmu_file(fmu_dir, 3, mid), "x86_64-windows", ".dll",
                               tmp_path / "dll")
    lin, win = tmp_path / "linux.csv", tmp_path / "windows.csv"
    t = time.perf_counter()
    hostcfg.run([str(hostcfg.host_runner()), "run", "--fmu-dir", str(fmu_dir), *PAPER, "--out", str(lin)],
                900, cwd=str(tmp_path))
    t_lin = time.perf_counter() - t
    t = time.perf_counter()
    p = _wine_run(wine, [str(runner_exe), "run", "--fmu-dir", winpath(fmu_dir), *PAPER,
                         "--out", winpath(win)], timeout=WINE_TIMEOUT, cwd=tmp_path)
    t_win = time.perf_counter() - t
    assert p.returncode == 0, (p.returncode, p.stdout[-3000:], p.stderr[-3000:])
    head_l, rows_l = _read_csv(lin)
    head_w, rows_w = _read_csv(win)
    assert head_w == head_l, "the two runs wrote different columns"
    n = round(float(T_END) / (PERIOD_MS / 1e3)) + 1
    assert len(rows_w) == len(rows_l) == n, f"{len(rows_l)} and {len(rows_w)} rows, not {n}"
    tau = [j for j, h in enumerate(head_l) if h.startswith("controller.tau")]
    assert tau and any(_value(r[j]) != 0.0 for r in rows_l for j in tau), "no torque at all"
    print(f"\npaper run {T_END} s: Linux {t_lin:.1f} s, Windows under wine {t_win:.1f} s")
    stats = hostcfg.column_stats(head_l, rows_l, rows_w)
    differing = {k: v for k, v in stats.items() if v[0]}
    worst = max((v[1] / v[2] for v in stats.values() if v[2] > 0), default=0.0)
    print(f"{len(differing)} of {len(head_l)} columns differ; largest difference relative to "
          f"the column's largest magnitude {worst:.2g}:\n" + hostcfg.table(differing))
    bases = {h.split("[", 1)[0] for h in head_l}
    assert set(EXACT) <= bases, f"columns missing: {sorted(set(EXACT) - bases)}"
    for name, (nd, _, _, _) in stats.items():
        if name.split("[", 1)[0] in EXACT:
            assert nd == 0, f"{name} differs between Windows and Linux ({nd} rows)"
    too_far = {k: v for k, v in stats.items() if v[1] > REL_BOUND * max(v[2], 1e-300)}
    assert not too_far, "Windows vs Linux beyond the bound:\n" + hostcfg.table(too_far)


def test_ctrl_c_under_wine_ends_a_run_with_its_partial_file(fmu_dir, wine, runner_exe, tmp_path):
    """`grasp-runner run` under wine, SIGINT (Ctrl-C) mid-run: the rows so far in
    `<out>.partial`, the message, status 130 (as on Linux)."""
    wine64, env = wine
    out = tmp_path / "long.csv"
    p = subprocess.Popen(
        [wine64, str(runner_exe), "run", "--fmu-dir", winpath(fmu_dir), "--law", "2",
         "--friction-enforced", "false", "--t-end", "3600", "--set", "joint_limit_tolerance=-1",
         "--out", winpath(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=str(tmp_path))
    partial = tmp_path / "long.csv.partial"
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and p.poll() is None:
            if partial.exists() and partial.stat().st_size > 100_000:
                break
            time.sleep(0.1)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode == 130, (p.returncode, err[-3000:])
    assert "interrupted by SIGINT after the row of t = " in err, err
    assert partial.is_file() and not out.exists()
    rows = partial.read_text().splitlines()
    assert rows[0].startswith("time,") and len(rows) > 10, rows[:2]
