"""`grasp-runner hil` against the Python hand emulator on the loopback UDP bus.

* With both FMUs (BlindGraspController, HandObjectPlant; found like the
  runner's tests: $FMU_DIR, $CARGO_TARGET_DIR/fmu, target/fmu): the end-to-end
  run (the proposed law holds the paper's object for 5 s of hand time, the
  plant FMU running inside the emulator through fmpy) and the latency figure.
  Without them these tests are reported as skipped, saying why; with
  REQUIRE_FMUS=1 a missing FMU fails them.
* Always: watchdog, corrupt frames, SIGTERM, bus faults, files rejected before
  SERVO_ON, the SocketCAN error, with the runner's ``builtin:hold`` controller
  and the emulator's joint-space model.

The UDP bus on a loaded 2-core machine is not real time: the end-to-end run
uses the emulator's lockstep mode (the hand waits for the torques of a set
before it sends the next one) and a loose watchdog; the fault tests use a
20-period (60 ms) watchdog and check sequences exactly, times loosely.
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))
from emulator import read_log, safe_stop_observed  # noqa: E402
from rustbin import find_fmu, grasp_runner, unique_port  # noqa: E402

EMULATOR = HERE / "emulator.py"
REAL_MAP = REPO / "examples" / "hil" / "allegro_joint_map.toml"
PAPER_MAP = REPO / "examples" / "hil" / "paper_sim_joint_map.toml"
PERIOD_MS = 3


def fmus():
    c, p = find_fmu("BlindGraspController"), find_fmu("HandObjectPlant")
    if c is None or p is None:
        msg = "BlindGraspController.fmu / HandObjectPlant.fmu not built (cargo xtask fmu)"
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg)
        pytest.skip(msg)
    return c, p


class Rig:
    """Emulator first (until it prints ready), then the runner."""

    def __init__(self, tmp_path: Path, emu_args=(), runner_args=(), max_seconds=120):
        # built before the emulator starts: its --max-seconds clock must not run
        # during a cargo build
        runner_exe = grasp_runner()
        self.port = unique_port()
        self.log = tmp_path / f"emu-{self.port}.jsonl"
        self.emu = subprocess.Popen(
            [sys.executable, str(EMULATOR), "--port", str(self.port), "--log", str(self.log),
             "--exit-after-safe-stop", "--max-seconds", str(max_seconds), *emu_args],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        ready = json.loads(self.emu.stdout.readline() or "{}")
        assert ready.get("ready"), self.emu.stderr.read()
        self.runner = subprocess.Popen(
            # 1 s per INFORMATION/SERIAL reply (default 200 ms): on a loaded 2-core
            # machine the Python emulator's first reply can take longer than that.
            [runner_exe, "hil", "--bus", f"udp:{self.port}", "--period-ms", str(PERIOD_MS),
             "--reply-timeout-ms", "1000", *runner_args],
            cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )

    def finish(self, timeout=180, stop_emulator=False):
        try:
            out, err = self.runner.communicate(timeout=timeout)
            if stop_emulator and self.emu.poll() is None:
                self.emu.send_signal(signal.SIGTERM)
            emu_out, emu_err = self.emu.communicate(timeout=60)
        finally:
            for p in (self.runner, self.emu):
                if p.poll() is None:
                    p.kill()
        self.rc = self.runner.returncode
        self.stderr = err
        lines = [json.loads(x) for x in out.splitlines() if x.strip().startswith("{")]
        report = lines[-1] if lines else {}
        emu_lines = [json.loads(x) for x in emu_out.splitlines() if x.strip()]
        summary = next((x["summary"] for x in reversed(emu_lines) if "summary" in x), None)
        assert summary is not None, emu_out + emu_err
        return report, summary, read_log(self.log)


def rx(log, name):
    return [r for r in log if r["dir"] == "rx" and r["name"] == name]


def hold_args(*extra):
    return ["--controller", "builtin:hold", "--joint-map", str(REAL_MAP), *extra]


# -- end to end with both FMUs ---------------------------------------------------------------


#: The proposed law as the co-simulation shows it holding the paper's box with real
#: friction (tests/test_cosim.py): Theorem 2's margin epsilon = 1.5 (with Table I's 0.3
#: the box slips out after the step on this plant, through CAN as in the plain
#: co-simulation), and no joint-range check (the emulated 10x hand has no joint stops;
#: the middle finger passes its Allegro range while rolling).
E2E_SETS = ["--set", "epsilon=1.5", "--set", "joint_limit_tolerance=-1"]


@pytest.fixture(scope="module")
def e2e(tmp_path_factory):
    c, p = fmus()
    tmp = tmp_path_factory.mktemp("e2e")
    csv = tmp / "hil.csv"
    rig = Rig(tmp, emu_args=plant_emulator_args(p),
              runner_args=paper_runner_args(c, *E2E_SETS, "--duration", "5", "--out", str(csv),
                                            "--report-latency"),
              max_seconds=300)
    report, emu, log = rig.finish(timeout=400)
    return dict(report=report, emu=emu, log=log, rc=rig.rc, stderr=rig.stderr, csv=csv)


def test_e2e_proposed_law_holds_the_paper_object_for_5_s(e2e):
    r, emu = e2e["report"], e2e["emu"]
    assert r.get("stop_reason") == "completed", (r, e2e["stderr"][-3000:])
    assert e2e["rc"] == 0
    assert r["cycles"] == 1667 and r["hand_time_s"] >= 5.0
    assert r["frames"]["corrupt"] == 0 and r["safe_stop_complete"]
    m = emu["model"]
    assert m["kind"] == "plant-fmu" and m["failed"] is None, m
    # the hand stepped the plant once per answered set (the first set is the initial state)
    assert m["steps"] >= 1666 and m["t"] >= 4.99, m
    # the object is held: every contact valid at the end, and the box (2.0 x 0.33 x
    # 0.33 m, on the 10x hand) sags under the unknown step by no more than the task
    # error's transient (about 0.12 m in the co-simulation) before the integral lifts it
    assert all(m["contact_valid"]), m
    assert m["max_displacement"] < 0.2, m
    assert safe_stop_observed(e2e["log"]) and emu["safe_stop_observed"]
    assert emu["lockstep_timeouts"] == 0, emu
    print(f"\nHIL e2e: object max displacement {m['max_displacement']:.2e} m over {m['t']:.3f} s; "
          f"latency {r['latency_us']}; missed cycles {r['missed_cycles']}")


def test_hil_recording_replays_with_the_joint_map(e2e, tmp_path):
    """`grasp-runner hil`'s recording of the run above becomes a replay page: the hand
    from `hand.q` through the joint map, the controller's curves, no console error."""
    sys.path.insert(0, str(REPO / "tests"))
    from pagecheck import console_errors, page_status

    page = tmp_path / "hil.html"
    p = subprocess.run([grasp_runner(), "replay", str(e2e["csv"]), "-o", str(page),
                        "--joint-map", str(PAPER_MAP), "--scenario", "paper-sim", "--law", "2",
                        "--epsilon", "1.5"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    st, err = page_status(tmp_path, page, 2.0)
    assert st["ready"] and st["errors"] == [] and console_errors(err) == [], st
    assert st["boxes"]["hand"] is not None, st
    assert "no object drawn" in page.read_text()


def plant_emulator_args(plant, *, scenario="paper-sim", joint_map=PAPER_MAP):
    """The emulator running the plant FMU in lockstep (the scenario's contact model:
    every scenario used here enforces friction)."""
    return ["--model", "plant-fmu", "--plant-fmu", str(plant), "--scenario", scenario,
            "--joint-map", str(joint_map), "--lockstep"]


def paper_runner_args(controller, *extra, scenario="paper-sim", joint_map=PAPER_MAP):
    """The runner with the controller FMU, the proposed law and a loose watchdog
    (the paper's 10x hand unless told otherwise)."""
    return ["--controller", str(controller), "--joint-map", str(joint_map), "--scenario", scenario,
            "--law", "proposed", "--periods-timeout", "50", *extra]


def test_hil_reproduces_the_cosimulation(tmp_path):
    """Over the bus (angles in 0.005 deg counts, contacts in 10 um, torques in
    duty) the closed loop is the co-simulation's: the same controller output
    tick by tick and the same object motion, within the bus quantisation. Both
    sides run with K_d = 0: the derivative term of (12) would amplify the angle
    quantum ((K_d / T_s) * 8.7e-5 rad on the 10x hand's ~1 m levers is 0.1-0.6 N m
    of torque, as much as 30 % of a joint's torque in these 20 ticks), which is a
    property of the gains, not of the bus mapping this test checks."""
    import numpy as np

    c, p = fmus()
    sys.path.insert(0, str(REPO / "python"))
    from blindgrasp_cosim.cosim import run as cosim_run

    n = 20  # 60 ms: short enough for a quick test, long enough to compare trajectories
    # the emulator runs the scenario as written (friction enforced, as on a real hand)
    ref = cosim_run(str(c), str(p), scenario="paper-sim", law="proposed", friction_enforced=True,
                    t_end=(n - 1) * 0.003,
                    controller_parameters={"epsilon": 1.5, "joint_limit_tolerance": -1.0,
                                           "Kd": [0.0] * 6})
    csv = tmp_path / "hil.csv"
    rig = Rig(tmp_path, emu_args=plant_emulator_args(p),
              runner_args=paper_runner_args(c, *E2E_SETS, "--set", "Kd=0", "--cycles", str(n),
                                            "--solver-ok", "any", "--out", str(csv)))
    r, emu, log = rig.finish()
    assert r["stop_reason"] == "completed" and r["cycles"] == n, r
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    for j in range(9):
        col = f"controllertau{j}"  # numpy strips the brackets and dots from the names
        hil, cos = rows[col], ref[f"controller.tau[{j}]"][:n]
        # one duty count (1/1200 N m on the bus) is 100/1200 = 0.083 N m at the 10x hand
        assert np.max(np.abs(hil - cos)) < 100.0 / 1200.0, (j, np.max(np.abs(hil - cos)))
    assert np.array_equal(rows["controllersolver_status"], ref["controller.solver_status"][:n])
    # the emulator stepped the plant n - 1 times (the first set is the initial state)
    m = emu["model"]
    assert m["steps"] == n - 1
    pos_ref = [ref[f"plant.object_position[{k}]"][n - 1] for k in range(3)]
    assert np.max(np.abs(np.array(m["object_position"]) - pos_ref)) < 2e-3, (m["object_position"], pos_ref)
    assert safe_stop_observed(log)


def test_latency_benchmark_last_position_to_last_torque(tmp_path):
    """Last POSITION frame received -> last SET_TORQUE frame sent, the FMU tick
    included, on loopback against the emulator (2000 cycles). The emulated hand
    reports the paper's initial grasp every cycle (--freeze-model), so every
    tick has valid contacts and solves the law's QP (the expensive path). The
    p99 figure is printed; only a generous bound on the median is asserted
    (a shared, loaded machine)."""
    c, p = fmus()
    rig = Rig(tmp_path, emu_args=[*plant_emulator_args(p), "--freeze-model"],
              runner_args=paper_runner_args(c, "--cycles", "2000", "--report-latency"))
    r, emu, log = rig.finish(timeout=600)
    assert r["stop_reason"] == "completed", r
    lat, tick = r["latency_us"], r["tick_us"]
    assert lat["n"] == r["cycles"] == 2000
    # the tick is inside the latency window; the frames went out after it
    assert 0 < tick["p50"] <= lat["p50"] <= lat["p99"] <= lat["max"]
    assert "latency (last position frame received" in rig.stderr
    print(f"\nlatency last POSITION rx -> last SET_TORQUE tx over {lat['n']} cycles: "
          f"p50 {lat['p50']:.0f} us, p99 {lat['p99']:.0f} us, max {lat['max']:.0f} us "
          f"(controller FMU tick p50 {tick['p50']:.0f} us, p99 {tick['p99']:.0f} us); target p99 <= 300 us")
    assert lat["p50"] < 1000, lat


def test_latency_benchmark_with_busy_polling(tmp_path):
    """The same benchmark with ``--busy-poll``: the runner spins on the bus
    between frames instead of sleeping, so the tick starts with warm caches. The
    figures are printed; the run must complete with every cycle measured."""
    c, p = fmus()
    rig = Rig(tmp_path, emu_args=[*plant_emulator_args(p), "--freeze-model"],
              runner_args=paper_runner_args(c, "--cycles", "2000", "--report-latency",
                                            "--busy-poll"))
    r, emu, log = rig.finish(timeout=600)
    assert r["stop_reason"] == "completed", r
    lat, tick = r["latency_us"], r["tick_us"]
    assert lat["n"] == r["cycles"] == 2000
    assert 0 < tick["p50"] <= lat["p50"] <= lat["p99"] <= lat["max"]
    print(f"\nbusy-poll latency last POSITION rx -> last SET_TORQUE tx over {lat['n']} cycles: "
          f"p50 {lat['p50']:.0f} us, p99 {lat['p99']:.0f} us, max {lat['max']:.0f} us "
          f"(controller FMU tick p50 {tick['p50']:.0f} us, p99 {tick['p99']:.0f} us)")
    assert lat["p50"] < 1000, lat


def test_zero_torque_drops_the_object(tmp_path):
    """The displacement check of the e2e test can fail: with the FMU joints
    left limp (builtin:hold, kp = kd = 0) the same plant loses the object."""
    _, p = fmus()
    rig = Rig(tmp_path, emu_args=plant_emulator_args(p),
              runner_args=["--controller", "builtin:hold", "--joint-map", str(PAPER_MAP), "--scenario",
                           "paper-sim", "--duration", "1", "--periods-timeout", "50"])
    r, emu, _ = rig.finish()
    assert r["stop_reason"] == "completed", r
    assert emu["model"]["max_displacement"] > 0.05, emu["model"]



# -- the real hand at scale 1: Section IV-B's glasses case over the bus ----------------------

#: Table II as the runner's --set options: the same settings as the experiments job
#: (runner/jobs/src/experiments.rs, table_ii_overrides(); tests/test_scale1.py TABLE_II)
#: except length_scale and mass_scale, which the runner takes from the joint map
#: (examples/hil/allegro_joint_map.toml: scale 1, torque scale 1).
TABLE_II_SETS = [
    "--set", "Kp=200,200,200,1.15,1.15,1.15",
    "--set", "Ki=30,30,30,0.4,0.4,0.4",
    "--set", "Kd=0.005,0.005,0.005,0.05,0.05,0.05",
    "--set", "Kf=80", "--set", "mu_hat=2.5", "--set", "rolling_angle=0", "--set", "epsilon=1.25",
    "--set", "error_bound_position=0.005", "--set", "error_bound_orientation=0.07",
]
#: The rotation task of Fig. 9: r = x(0) + (0, 0, 0, 0, 0, r_psi), r_psi = 0.1 rad.
DELTA_R = [0.0, 0.0, 0.0, 0.0, 0.0, 0.1]
#: v_o of (12)'s integral stop [rad].
V_O = 0.07
#: The law's outputs, and status 22 (a contact not valid: the tick holds the last law
#: torque). The compliant scale-1 contacts flicker once at start-up: the co-simulation
#: of the same set-up (and the experiments job's box-proposed-rotate) has status 22 at
#: tick 2 and nowhere else; the default 0,1,2 would stop the run there.
SCALE1_SOLVER_OK = "0,1,2,22"
#: Hand time of the scale-1 run [s]. The co-simulation has |e_psi| < v_o from 0.027 s
#: on and the object's displacement at 3 s within 8 % of its 10 s value.
SCALE1_SECONDS = 3.0
SCALE1_CYCLES = math.ceil(SCALE1_SECONDS / (PERIOD_MS / 1e3) - 1e-9)


def scale1_sim_args(controller, plant, x0, t_end, out):
    """`grasp-runner run`: the same set-up as the experiments job's box-proposed-rotate
    run (experiment-box, friction enforced, Table II at scale 1) with the HIL run's
    reference r = x0 + DELTA_R (x0 the HIL run's x(0))."""
    sets = [x for x in TABLE_II_SETS]
    r = ",".join(f"{a + b:.17g}" for a, b in zip(x0, DELTA_R))
    return [grasp_runner(), "run", "--controller", str(controller), "--plant", str(plant),
            "--scenario", "experiment-box", "--friction-enforced", "true", "--law", "proposed",
            "--t-end", f"{t_end:.6f}", "--out", str(out), *sets,
            "--set", "length_scale=1", "--set", "mass_scale=1",
            "--set", "hold_initial_pose=false", "--set", f"reference={r}"]


@pytest.fixture(scope="module")
def scale1(tmp_path_factory):
    """The real hand's joint map (scale 1) against the emulator running the scale-1
    plant FMU on the glasses case (experiment-box, friction enforced), the proposed
    law with Table II, reference x(0) + (0, 0, 0, 0, 0, 0.1) from the runner's
    --reference-delta; then the co-simulation of the same set-up for comparison."""
    import numpy as np

    c, p = fmus()
    tmp = tmp_path_factory.mktemp("scale1")
    csv = tmp / "hil.csv"
    t0 = time.monotonic()
    rig = Rig(tmp, emu_args=[*plant_emulator_args(p, scenario="experiment-box", joint_map=REAL_MAP),
                             "--friction-enforced", "true"],
              runner_args=paper_runner_args(c, *TABLE_II_SETS, "--reference-delta",
                                            ",".join(map(str, DELTA_R)), "--duration", str(SCALE1_SECONDS),
                                            "--solver-ok", SCALE1_SOLVER_OK, "--out", str(csv),
                                            scenario="experiment-box", joint_map=REAL_MAP),
              max_seconds=300)
    report, emu, log = rig.finish(timeout=400)
    wall = time.monotonic() - t0
    out = dict(report=report, emu=emu, log=log, rc=rig.rc, stderr=rig.stderr, wall_s=wall, hil=None, sim=None)
    if report.get("stop_reason") != "completed" or not csv.exists():
        return out
    out["hil"] = np.genfromtxt(csv, delimiter=",", names=True)
    x0 = report["reference"]["x0"]
    sim_csv = tmp / "sim.csv"
    # the co-simulation's tick k is the HIL run's cycle k (same grid, t_k = k T_s)
    sim = subprocess.run(scale1_sim_args(c, p, x0, (SCALE1_CYCLES - 1) * PERIOD_MS / 1e3, sim_csv),
                         cwd=REPO, capture_output=True, text=True, timeout=300)
    assert sim.returncode == 0, sim.stdout + sim.stderr
    out["sim"] = np.genfromtxt(sim_csv, delimiter=",", names=True)
    return out


def _e_psi(rows):
    return rows["controllertask_error5"]  # numpy strips the brackets and dots


def test_scale1_run_completes_over_the_bus(scale1):
    import numpy as np

    r, emu = scale1["report"], scale1["emu"]
    assert r.get("stop_reason") == "completed", (r, scale1["stderr"][-3000:])
    assert scale1["rc"] == 0
    assert r["cycles"] == SCALE1_CYCLES and r["hand_time_s"] >= SCALE1_SECONDS - 1e-9
    assert r["frames"]["corrupt"] == 0 and r["safe_stop_complete"]
    assert safe_stop_observed(scale1["log"]) and emu["safe_stop_observed"]
    assert emu["lockstep_timeouts"] == 0, emu
    m = emu["model"]
    assert m["kind"] == "plant-fmu" and m["failed"] is None, m
    assert m["steps"] >= SCALE1_CYCLES - 1, m
    # every tick a law output but for the start-up flicker, on the co-simulation's ticks
    status, sim_status = scale1["hil"]["controllersolver_status"], scale1["sim"]["controllersolver_status"]
    rejected = np.nonzero(~np.isin(status, [0, 1, 2]))[0]
    assert len(rejected) <= 3 and all(k < 10 for k in rejected), (rejected, status[rejected])
    assert set(rejected) <= set(np.nonzero(~np.isin(sim_status, [0, 1, 2]))[0]) | {0, 1, 2, 3, 4}, rejected
    print(f"\nHIL scale 1: {r['cycles']} cycles = {r['hand_time_s']:.3f} s hand time in "
          f"{scale1['wall_s']:.1f} s wall; clamped cycles {r['clamped_cycles']}, max |duty| "
          f"{r['max_abs_duty']}, missed {r['missed_cycles']}")


def test_scale1_reference_is_x0_plus_delta_from_the_first_tick(scale1):
    """--reference-delta: x(0) is the first tick's task state, and that tick already
    tracks r = x(0) + delta (task_error = x - r = -delta at tick 0)."""
    import numpy as np

    r = scale1["report"]
    assert scale1["hil"] is not None, r
    x0, ref = np.array(r["reference"]["x0"]), np.array(r["reference"]["r"])
    np.testing.assert_allclose(ref, x0 + DELTA_R, rtol=0, atol=1e-15)
    rows = scale1["hil"]
    first = np.array([rows[f"controllertask_state{i}"][0] for i in range(6)])
    np.testing.assert_allclose(first, x0, rtol=0, atol=1e-12)
    e0 = np.array([rows[f"controllertask_error{i}"][0] for i in range(6)])
    np.testing.assert_allclose(e0, -np.array(DELTA_R), rtol=0, atol=1e-12)


def test_scale1_proposed_law_holds_the_glasses_case(scale1):
    m = scale1["emu"]["model"]
    assert scale1["hil"] is not None, scale1["report"]
    assert all(m["contact_valid"]), m
    assert m["max_displacement"] < 0.01, m
    print(f"\nHIL scale 1: object displacement {m['displacement']:.2e} m at the end, "
          f"max {m['max_displacement']:.2e} m")


def test_scale1_orientation_error_converges_into_v_o(scale1):
    rows = scale1["hil"]
    assert rows is not None, scale1["report"]
    e_psi = _e_psi(rows)
    assert abs(e_psi[-1]) < V_O, e_psi[-1]
    print(f"\nHIL scale 1: final e_psi {e_psi[-1]:.4f} rad (v_o {V_O})")


def test_scale1_hil_matches_the_cosimulation(scale1):
    """The same closed loop over the bus and in the co-simulation (Rust master, same
    FMUs, same reference): e_psi tick by tick and the object's final position."""
    import numpy as np

    hil, sim = scale1["hil"], scale1["sim"]
    assert hil is not None and sim is not None, scale1["report"]
    n = min(len(hil), len(sim))
    assert n == SCALE1_CYCLES, (len(hil), len(sim))
    d_psi = np.max(np.abs(_e_psi(hil)[:n] - _e_psi(sim)[:n]))
    m = scale1["emu"]["model"]
    x0_hil = np.array(scale1["report"]["reference"]["x0"])
    x0_sim = np.array([sim[f"controllertask_state{i}"][0] for i in range(6)])
    sim_pos = np.array([sim[f"plantobject_position{k}"][n - 1] for k in range(3)])
    d_pos = float(np.linalg.norm(np.array(m["object_position"]) - sim_pos))
    print(f"\nHIL vs co-simulation over {n} ticks: x(0) difference {np.abs(x0_hil - x0_sim).tolist()}, "
          f"max |d e_psi| {d_psi:.2e} rad, "
          f"final e_psi HIL {_e_psi(hil)[-1]:.4f} / sim {_e_psi(sim)[n - 1]:.4f} rad, "
          f"final object position difference {d_pos:.2e} m")
    # x(0) over the bus (angles in 0.005 deg counts, contacts in 10 um) and in the
    # co-simulation (exact sensors)
    assert np.max(np.abs(x0_hil - x0_sim)[:3]) < 5e-5 and np.max(np.abs(x0_hil - x0_sim)[3:]) < 5e-4, \
        (x0_hil, x0_sim)
    # measured: 1.3e-3 rad (the start-up transient), 1.4e-5 m
    assert d_psi < 5e-3, d_psi
    assert d_pos < 2e-4, d_pos


# -- faults (no FMU needed) ---------------------------------------------------------------------


def test_feedback_stop_trips_the_watchdog_and_the_safe_stop_is_observed(tmp_path):
    n = 20
    rig = Rig(tmp_path, emu_args=["--tactile", "--stop-feedback-at-cycle", "150"],
              runner_args=hold_args("--periods-timeout", str(n)))
    r, emu, log = rig.finish()
    assert r["stop_reason"] == "feedback_timeout", r
    assert rig.rc == 3
    deadline_ms = n * PERIOD_MS
    assert r["watchdog_timeout_ms"] == deadline_ms
    assert deadline_ms <= r["tripped_after_ms"] <= deadline_ms + 250, r
    assert 100 <= r["cycles"] <= 150
    assert safe_stop_observed(log) and emu["safe_stop_observed"] and not emu["servo_on"]
    assert all(v == 0 for v in emu["periods"].values())
    # on the emulator's clock: last position set sent -> SET_PERIOD(0) received
    stop_at = next(x["t"] for x in rx(log, "SET_PERIOD") if not any(x["signals"].values()))
    gap_ms = (stop_at - emu["last_position_tx"]) * 1e3
    assert deadline_ms * 0.8 <= gap_ms <= deadline_ms + 500, gap_ms


@pytest.mark.parametrize("mode", ["truncate", "garbage"])
def test_corrupt_frames_are_counted_and_ignored_without_a_torque_jump(tmp_path, mode):
    rig = Rig(tmp_path, emu_args=["--tactile", "--corrupt-at-cycle", "60", "--corrupt-count", "8",
                                  "--corrupt-mode", mode],
              runner_args=hold_args("--cycles", "200", "--periods-timeout", "40", "--set", "kp=0.5",
                                    "--set", "kd=0.005"))
    r, emu, log = rig.finish()
    assert r["stop_reason"] == "completed", r
    assert emu["counts"]["corrupt_sent"] == 8
    f = r["frames"]
    if mode == "truncate":
        assert f["corrupt"] == 8, f
    else:
        assert f["corrupt"] + f["implausible"] >= 7, f  # random payloads; the step gate catches them
    # a corrupt angle taken at face value would command hundreds of duty; the hold of
    # a still hand (and the locked joints at their angles) stays near zero
    assert emu["max_abs_duty"] < 20, emu
    assert r["max_abs_duty"] < 20, r
    assert safe_stop_observed(log)


@pytest.mark.parametrize("emu_args, kind", [
    (["--status-bits-at-cycle", "80", "--status-bits", "0x08"], "status_fault"),
    (["--error-frame-at-cycle", "80", "--error-class", "0x40"], "bus_error"),
])
def test_bus_faults_stop_with_safe_stop(tmp_path, emu_args, kind):
    rig = Rig(tmp_path, emu_args=["--tactile", *emu_args], runner_args=hold_args("--periods-timeout", "40"))
    r, emu, log = rig.finish()
    assert r["stop_reason"] == kind, r
    assert 70 <= r["cycles"] <= 81, r
    assert safe_stop_observed(log) and emu["safe_stop_observed"]


@pytest.mark.parametrize("sig, status, name", [(signal.SIGTERM, 143, "SIGTERM"), (signal.SIGINT, 130, "SIGINT")])
def test_sigterm_sends_the_safe_stop(tmp_path, sig, status, name):
    """The first SIGTERM / SIGINT: the safe stop, a message and the status 128 + signal
    (issue 24: the run ended with status 0, like a completed one, and said nothing)."""
    rig = Rig(tmp_path, emu_args=["--tactile"], runner_args=hold_args("--periods-timeout", "40"))
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if rig.log.exists() and '"SERVO_ON"' in rig.log.read_text():
            break
        time.sleep(0.05)
    time.sleep(0.5)
    rig.runner.send_signal(sig)
    r, emu, log = rig.finish()
    assert r["stop_reason"] == "signal", r
    assert rig.rc == status, rig.stderr
    assert f"stopped by {name}" in rig.stderr and "safe stop sent" in rig.stderr, rig.stderr
    assert r["cycles"] > 20
    assert safe_stop_observed(log) and emu["safe_stop_observed"] and not emu["servo_on"]


def _bad_files(tmp_path):
    good = REAL_MAP.read_text()
    dup = tmp_path / "dup.toml"
    dup.write_text(good.replace("fmu_joints = [0, 1, 2,", "fmu_joints = [0, 0, 2,"))
    uncovered = tmp_path / "uncovered.toml"
    uncovered.write_text(good.replace("{ joint = 15, angle_deg = 45.0 },", ""))
    scen = (REPO / "examples" / "scenarios" / "paper-sim.toml").read_text()
    wrong_period = tmp_path / "period.toml"
    wrong_period.write_text(scen.replace("sample_period_s = 0.003", "sample_period_s = 0.004"))
    broken = tmp_path / "broken.toml"
    broken.write_text(scen.replace("[hand]", "[hand"))
    paper = ["--controller", "builtin:hold", "--joint-map", str(PAPER_MAP), "--scenario"]
    return [
        (hold_args()[:2] + ["--joint-map", str(dup)], "listed twice"),
        (hold_args()[:2] + ["--joint-map", str(uncovered)], "neither in fmu_joints nor locked"),
        (hold_args()[:2] + ["--joint-map", str(tmp_path / "missing.toml")], "cannot read"),
        (paper + [str(wrong_period)], "sample_period_s"),
        (paper + [str(broken)], "scenario"),
        # the real-hand map (scale 1) with the 10x paper scenario
        (hold_args("--scenario", "paper-sim"), "length_scale"),
        # --reference-delta: the FMU's law only, and it sets the reference itself
        (hold_args("--reference-delta", "0,0,0,0,0,0.1"), "needs the controller FMU"),
        (["--controller", str(tmp_path / "any.fmu"), "--joint-map", str(REAL_MAP), "--reference-delta",
          "0,0,0,0,0,0.1", "--set", "hold_initial_pose=true"], "drop --set hold_initial_pose"),
    ]


def test_bad_joint_map_or_scenario_is_rejected_before_servo_on(tmp_path):
    for args, needle in _bad_files(tmp_path):
        rig = Rig(tmp_path, emu_args=["--tactile", "--max-seconds", "3"], runner_args=args, max_seconds=3)
        r, emu, log = rig.finish(stop_emulator=True)
        assert rig.rc == 1, (args, rig.stderr)
        assert needle in rig.stderr, (needle, rig.stderr)
        assert r == {}, r
        assert not rx(log, "SERVO_ON") and not rx(log, "SET_PERIOD"), args
        assert not emu["servo_on"]


def test_socketcan_backend_reports_a_clear_error_here(tmp_path):
    p = subprocess.run([grasp_runner(), "hil", "--bus", "socketcan:vcan0", *hold_args()],
                       cwd=REPO, capture_output=True, text=True, timeout=60)
    assert p.returncode == 1, p.stdout + p.stderr
    try:
        socket.socket(29, socket.SOCK_RAW, 1).close()  # AF_CAN, CAN_RAW
        has_socketcan = True
    except OSError:
        has_socketcan = False
    if has_socketcan:
        assert "vcan0" in p.stderr, p.stderr
    else:
        assert "no SocketCAN in this kernel" in p.stderr, p.stderr


def test_silent_hand_is_refused(tmp_path):
    port = unique_port()
    p = subprocess.run([grasp_runner(), "hil", "--bus", f"udp:{port}", "--reply-timeout-ms", "100",
                        *hold_args()], cwd=REPO, capture_output=True, text=True, timeout=60)
    # 5: handshake refused (2 is the usage-error status only)
    assert p.returncode == 5, p.stdout + p.stderr
    r = json.loads(p.stdout.splitlines()[-1])
    assert r["stop_reason"] == "handshake" and "INFORMATION" in r["detail"], r
    assert r["safe_stop_sent"] == 6
