"""The fmpy master's generic machinery (python/blindgrasp_cosim) against the
fixture FMU ClockedGain (fmu/clocked-gain): interval from the FMU, the clock-tick
call sequence, clocked access out of its clock → error status, FMU state.

Skips only if ClockedGain.fmu is missing (set REQUIRE_FMUS=1 to make that a failure).
"""

import os
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_cosim import Fmu3, call_status, n_steps  # noqa: E402
from blindgrasp_cosim.fmu import ERROR, OK  # noqa: E402


def _fmu_dirs():
    dirs = []
    if os.environ.get("FMU_DIR"):
        dirs.append(pathlib.Path(os.environ["FMU_DIR"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        dirs.append(pathlib.Path(os.environ["CARGO_TARGET_DIR"]) / "fmu")
    dirs.append(ROOT / "target" / "fmu")
    return dirs


def find_fmu(model_identifier):
    for d in _fmu_dirs():
        p = d / f"{model_identifier}.fmu"
        if p.is_file():
            return p
    msg = f"{model_identifier}.fmu not found in {[str(d) for d in _fmu_dirs()]} (run `cargo xtask fmu`)"
    if os.environ.get("REQUIRE_FMUS") == "1":
        pytest.fail(msg)
    pytest.skip(msg)


@pytest.fixture
def gain():
    f = Fmu3(find_fmu("ClockedGain"), "clocked-gain", event_mode_used=True, logging_on=True)
    yield f
    f.free()


def test_interval_from_the_fmu_and_tick_sequence(gain):
    gain.set("sample_period", 0.003)
    gain.set("gain", 1.5)
    gain.set("mode", 2)  # Negate (an Enumeration)
    gain.slave.enterInitializationMode(startTime=0.0, stopTime=0.03)
    ts = gain.interval_decimal("sample_clock")
    assert ts == 0.003 == gain.get("sample_period")
    gain.slave.exitInitializationMode()
    u, y = gain.block(["u"]), gain.block(["y"])
    n = n_steps(0.0, ts, 0.03)
    assert n == 10
    for k in range(n + 1):
        x = np.array([k, 2.0 * k, -1.0])
        out = {}

        def io():
            u.write(x)
            out["y"] = y.read().copy()

        gain.clock_tick(["sample_clock"], io, in_event_mode=(k == 0))
        np.testing.assert_array_equal(out["y"], -1.5 * x)
        np.testing.assert_array_equal(gain.get("y_held"), out["y"])
        assert gain.get("tick_count") == k + 1
        if k < n:
            t = k * ts
            gain.do_step(t, (k + 1) * ts - t)
    gain.terminate()


def test_clocked_access_out_of_its_clock_is_an_error_status(gain):
    gain.slave.enterInitializationMode(startTime=0.0)
    gain.slave.exitInitializationMode()
    u, y, off = gain.block(["u"]), gain.block(["y"]), gain.block(["offset_in"])
    gain.clock_tick(["sample_clock"], lambda: u.write([1.0, 2.0, 3.0]), in_event_mode=True)
    # Step Mode: clocked get and set fail with fmi3Error, the process lives on
    assert call_status(y.read) == ERROR
    assert call_status(lambda: u.write([0.0, 0.0, 0.0])) == ERROR
    gain.do_step(0.0, 0.01)
    s = gain.slave
    s.fmi3EnterEventMode(s.component)
    assert call_status(lambda: u.write([0.0, 0.0, 0.0])) == ERROR  # no clock active
    gain.set_clocks(["sample_clock"])
    assert call_status(lambda: off.write([1.0])) == ERROR  # trigger_clock not active
    assert call_status(lambda: u.write([1.0, 1.0, 1.0])) == OK
    np.testing.assert_array_equal(y.read(), [2.0, 2.0, 2.0])
    gain.update_discrete_states_until_settled()
    s.fmi3EnterStepMode(s.component)
    assert any(status == ERROR for status, _, _ in gain.log), "errors are logged"
    gain.terminate()


def test_fmu_state_save_restore_rerun_is_identical(gain):
    assert gain.can_get_and_set_fmu_state
    gain.slave.enterInitializationMode(startTime=0.0)
    gain.slave.exitInitializationMode()
    u, y = gain.block(["u"]), gain.block(["y"])

    def run(k0, k1, first=False):
        ys = []
        for k in range(k0, k1):
            out = {}

            def io():
                u.write([np.sin(k), np.cos(k), k])
                out["y"] = y.read().copy()

            gain.clock_tick(["sample_clock"], io, in_event_mode=first and k == k0)
            ys.append(np.concatenate([out["y"], [gain.get("tick_count")]]))
            gain.do_step(k * 0.01, 0.01)
        return np.array(ys)

    run(0, 5, first=True)
    state = gain.slave.getFMUState()
    a = run(5, 12)
    gain.slave.setFMUState(state)
    b = run(5, 12)
    gain.slave.freeFMUState(state)
    np.testing.assert_array_equal(a, b)
    assert a[-1, -1] == 12
    gain.terminate()
