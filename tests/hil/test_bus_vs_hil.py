"""The bus-coupled FMU pair (``grasp-runner run --coupling bus``) against the HIL
path on the same inputs (``grasp-runner hil --bus udp`` with the controller FMU
against ``emulator.py --model plant-fmu --lockstep``, the plant FMU stepped by
fmpy inside the emulated hand): the same SET_TORQUE duty, cycle by cycle, bit
for bit, over 1 s of hand time.

Both paths run the same two FMUs and the same Allegro protocol: the HIL runner's
cycle assembler and torque mapping (allegro-can) are the controller FMU's bus
terminal's, and the emulator's quantisation (tests/hil/emulator.py,
plant_fmu_model.py: angles to encoder counts, contacts to 10 um, duty / 1200 N m
times the map's torque scale) is the plant FMU's bus node's. The HIL runner
takes the gravity direction from the scenario, the bus pair from the plant's
``n_g``; both are the scenario's.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np

from test_hil_e2e import E2E_SETS, PAPER_MAP, REPO, Rig, fmus, paper_runner_args, plant_emulator_args
from rustbin import grasp_runner

N = 334  # cycles: 1 s of hand time at 3 ms (t_0 .. t_333)
TS = 0.003


def test_bus_coupled_pair_gives_the_hil_duty(tmp_path):
    c, p = fmus()
    hil_csv = tmp_path / "hil.csv"
    rig = Rig(tmp_path, emu_args=plant_emulator_args(p),
              runner_args=paper_runner_args(c, *E2E_SETS, "--cycles", str(N),
                                            "--solver-ok", "any", "--out", str(hil_csv)))
    r, emu, _ = rig.finish()
    assert r["stop_reason"] == "completed" and r["cycles"] == N, (r, rig.stderr[-2000:])
    assert emu["lockstep_timeouts"] == 0, emu

    bus_csv = tmp_path / "bus.csv"
    sets = [a for a in E2E_SETS]
    pr = subprocess.run([grasp_runner(), "run", "--controller", str(c), "--plant", str(p),
                         "--coupling", "bus", "--joint-map", str(PAPER_MAP), "--scenario", "paper-sim",
                         "--law", "proposed", *sets, "--t-end", repr((N - 1) * TS),
                         "--out", str(bus_csv)], capture_output=True, text=True, cwd=REPO, timeout=600)
    assert pr.returncode == 0, pr.stdout + pr.stderr

    sys.path.insert(0, str(REPO / "python"))
    from blindgrasp_cosim import Results

    hil, bus = Results.from_csv(hil_csv), Results.from_csv(bus_csv)
    assert len(bus) == N, len(bus)
    assert len(hil) == N, len(hil)
    dh = hil["hand.duty"]
    db = bus["controller.bus_duty"]
    assert dh.shape == db.shape == (N, 16)
    diff = np.argwhere(dh != db)
    print(f"\nbus pair vs HIL over {N} cycles: {len(diff)} duty values differ; "
          f"max |duty| {np.abs(dh).max():.0f}")
    assert diff.size == 0, (f"first difference at cycle {diff[0][0]}, hand joint {diff[0][1]}: "
                            f"HIL {dh[tuple(diff[0])]} vs bus {db[tuple(diff[0])]}")
    assert np.abs(dh).max() > 0, "no torque was sent"
    # the emulated hand stepped the plant once per answered set, as the bus plant did
    assert emu["model"]["steps"] == N - 1
