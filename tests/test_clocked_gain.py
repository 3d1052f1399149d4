"""Drive the packaged ClockedGain fixture FMU with fmpy's low-level FMU3Slave API.

The event-mode call sequence follows FMI 3.0.2 (spec 4.2, "Co-Simulation with
clocks"):
  doStep never over a tick -> enterEventMode -> setClock -> set clocked inputs ->
  get clocked outputs -> getClock (output clocks) -> updateDiscreteStates until
  no update is needed -> enterStepMode.

The FMU is looked up in $FMU_DIR (default: <repo>/target/fmu), as written by
`cargo xtask fmu`.
"""

import ctypes
import math
import os
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave, fmi3Float64, fmi3IntervalQualifier, fmi3UInt64, fmi3ValueReference
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR", REPO / "target" / "fmu"))
FMU = FMU_DIR / "ClockedGain.fmu"

# value references (fmu/clocked-gain-model/src/lib.rs, module `vr`)
SAMPLE_CLOCK, TRIGGER_CLOCK, THRESHOLD_CLOCK = 1001, 1002, 1003
U, OFFSET_IN, ENABLE, FRAME_IN = 2001, 2002, 2003, 2004
Y, Y_HELD, TICK_COUNT, Y_SUM, FRAME_OUT, TRIGGER_COUNT = 3001, 3002, 3003, 3004, 3005, 3006
SAMPLE_PERIOD, GAIN, LABEL, MODE, THRESHOLD, SAMPLE_RATE = 4001, 4002, 4003, 4004, 4005, 4006

FMI3_INTERVAL_CHANGED = 2
FMI3_INTERVAL_UNCHANGED = 1

T_S = 0.01  # sample period set in the tests
SUBSTEPS = 2  # doStep calls per sample period
H = T_S / SUBSTEPS


@pytest.fixture(scope="module")
def unzipdir(tmp_path_factory):
    if not FMU.is_file():
        pytest.fail(f"{FMU} not found: run `cargo xtask fmu` first (or set FMU_DIR)")
    d = tmp_path_factory.mktemp("ClockedGain")
    extract(str(FMU), str(d))
    yield d
    shutil.rmtree(d, ignore_errors=True)


class Log:
    def __init__(self):
        self.messages = []

    def __call__(self, env, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))


def make(unzipdir, name="cg", log=None):
    md = read_model_description(str(unzipdir))
    fmu = FMU3Slave(
        guid=md.guid,
        unzipDirectory=str(unzipdir),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate(eventModeUsed=True, logMessage=log)
    return fmu


def test_validate_fmu_reports_no_problems():
    assert FMU.is_file(), f"{FMU} not found: run `cargo xtask fmu` first"
    assert validate_fmu(str(FMU)) == []


def test_instantiate_without_event_mode_fails_with_a_reason(unzipdir):
    md = read_model_description(str(unzipdir))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=str(unzipdir), modelIdentifier="ClockedGain")
    log = Log()
    with pytest.raises(Exception):
        fmu.instantiate(eventModeUsed=False, logMessage=log)
    assert any("eventModeUsed" in m for _, _, m in log.messages), log.messages
    fmu = FMU3Slave(guid="{wrong}", unzipDirectory=str(unzipdir), modelIdentifier="ClockedGain")
    log = Log()
    with pytest.raises(Exception):
        fmu.instantiate(eventModeUsed=True, logMessage=log)
    assert any("instantiationToken" in m for _, _, m in log.messages), log.messages


def initialize(fmu, gain=1.5, threshold=10.0):
    fmu.setFloat64([SAMPLE_PERIOD, GAIN, THRESHOLD], [T_S, gain, threshold])
    fmu.setString([LABEL], ["pytest"])
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.0)
    vrs = (fmi3ValueReference * 1)(SAMPLE_CLOCK)
    intervals = (fmi3Float64 * 1)()
    qualifiers = (fmi3IntervalQualifier * 1)()
    fmu.getIntervalDecimal(vrs, intervals, qualifiers)
    assert intervals[0] == pytest.approx(T_S)
    assert qualifiers[0] == FMI3_INTERVAL_CHANGED
    fmu.getIntervalDecimal(vrs, intervals, qualifiers)
    assert qualifiers[0] == FMI3_INTERVAL_UNCHANGED
    counters = (fmi3UInt64 * 1)()
    resolutions = (fmi3UInt64 * 1)()
    fmu.getIntervalFraction(vrs, counters, resolutions, qualifiers)
    assert (counters[0], resolutions[0]) == (10_000, 1_000_000)
    shifts = (fmi3Float64 * 1)()
    fmu.getShiftDecimal(vrs, shifts)
    assert shifts[0] == 0.0
    assert fmu.getFloat64([SAMPLE_RATE]) == [pytest.approx(1.0 / T_S)]
    fmu.exitInitializationMode()  # -> Event Mode at t0 (eventModeUsed)


def u_of(k):
    return [1.0 + k, -0.5 * k, 0.25 * k * k]


def event(fmu, k, state, trigger=None):
    """Event Mode at tick k; returns what the FMU computed."""
    fmu.setClock([SAMPLE_CLOCK], [True])
    if trigger is not None:
        fmu.setClock([TRIGGER_CLOCK], [True])
        fmu.setFloat64([OFFSET_IN], [trigger])
        fmu.setBinary([FRAME_IN], [bytes([k, 0xAB])])
    u = u_of(k)
    fmu.setFloat64([U], u)
    y = fmu.getFloat64([Y], 3)
    expected = [state["gain"] * ui + state["offset"] for ui in u]
    assert y == pytest.approx(expected, rel=1e-15, abs=1e-15), f"tick {k}"
    ticked = fmu.getClock([THRESHOLD_CLOCK])[0]
    assert ticked == (sum(expected) > state["threshold"]), f"tick {k}"
    if ticked:
        assert fmu.getFloat64([Y_SUM]) == [pytest.approx(sum(expected))]
    else:
        with pytest.raises(Exception):
            fmu.getFloat64([Y_SUM])  # its clock is not active
    need_update = True
    while need_update:
        need_update, terminate, _, _, _, _ = fmu.updateDiscreteStates()
        assert not terminate
    # the latch takes effect at the next sample tick
    if trigger is not None:
        state["offset"] = trigger
        state["triggers"] += 1
        state["frame"] = bytes([k, 0xAB])
    state["ticks"] += 1
    state["acc"] += y[0]
    state["held"] = y
    fmu.enterStepMode()


def steps(fmu, k):
    """The doStep calls from tick k to tick k+1, never over a tick."""
    for j in range(SUBSTEPS):
        t = k * T_S + j * H  # integer counting: no accumulated round-off
        event_needed, terminate, early, last = fmu.doStep(t, H)
        assert not terminate and not early
        assert not event_needed
        assert last == pytest.approx(k * T_S + (j + 1) * H)


def check_step_mode_outputs(fmu, state):
    assert fmu.getFloat64([Y_HELD], 3) == pytest.approx(state["held"])
    assert fmu.getUInt64([TICK_COUNT]) == [state["ticks"]]
    assert fmu.getInt32([TRIGGER_COUNT]) == [state["triggers"]]
    assert fmu.getBinary([FRAME_OUT]) == [state["frame"]]
    with pytest.raises(Exception):
        fmu.getFloat64([Y], 3)  # clocked: not readable in Step Mode


def fresh_state(gain=1.5, threshold=10.0):
    return dict(gain=gain, threshold=threshold, offset=0.0, ticks=0, triggers=0, frame=b"", acc=0.0, held=[0.0] * 3)


def test_event_mode_sequence_tick_by_tick(unzipdir):
    log = Log()
    fmu = make(unzipdir, log=log)
    try:
        initialize(fmu)
        state = fresh_state()
        triggers = {3: 0.75, 7: -2.0}
        n_ticks = 12
        for k in range(n_ticks):
            if k > 0:
                fmu.enterEventMode()
            event(fmu, k, state, triggers.get(k))
            check_step_mode_outputs(fmu, state)
            steps(fmu, k)
        assert state["ticks"] == n_ticks
        # some ticks exceeded the threshold and some did not
        sums = [sum(1.5 * ui for ui in u_of(k)) for k in range(n_ticks)]
        assert min(sums) < 10.0 < max(sums)
        # Terminate, and errors after it are reported, not crashes
        fmu.terminate()
        with pytest.raises(Exception):
            fmu.doStep(n_ticks * T_S, H)
        assert any(status == 3 and "fmi3DoStep" in m for status, _, m in log.messages)
    finally:
        fmu.freeInstance()


def test_misuse_is_an_error_with_a_log_message(unzipdir):
    log = Log()
    fmu = make(unzipdir, log=log)
    try:
        initialize(fmu)
        with pytest.raises(Exception):
            fmu.setFloat64([SAMPLE_PERIOD], [0.5])  # fixed parameter after init
        with pytest.raises(Exception):
            fmu.setFloat64([U], [1.0, 2.0, 3.0])  # clock not active
        fmu.setClock([SAMPLE_CLOCK], [True])
        with pytest.raises(Exception):
            fmu.setFloat64([U], [1.0, 2.0])  # wrong size
        with pytest.raises(Exception):
            fmu.setFloat64([U], [1.0, math.nan, 3.0])  # non-finite
        with pytest.raises(Exception):
            fmu.setFloat64([9999], [1.0])  # unknown value reference
        with pytest.raises(Exception):
            fmu.setFloat64([Y], [1.0, 2.0, 3.0])  # an output
        with pytest.raises(Exception):
            fmu.setInt64([MODE], [7])  # fixed, and not an item anyway
        with pytest.raises(Exception):
            fmu.doStep(0.0, H)  # not in Step Mode
        errors = [m for status, _, m in log.messages if status == 3]
        assert len(errors) >= 8, errors
        assert any("unknown value reference 9999" in m for m in errors)
        # nothing changed: the sequence still works
        fmu.setFloat64([U], [1.0, 2.0, 3.0])
        assert fmu.getFloat64([Y], 3) == pytest.approx([1.5, 3.0, 4.5])
    finally:
        fmu.freeInstance()


def run_ticks(fmu, state, k0, k1, triggers):
    trace = []
    for k in range(k0, k1):
        fmu.enterEventMode()
        event(fmu, k, state, triggers.get(k))
        trace.append((fmu.getFloat64([Y_HELD], 3), fmu.getUInt64([TICK_COUNT])[0], fmu.getBinary([FRAME_OUT])[0]))
        steps(fmu, k)
    return trace


def test_fmu_state_round_trip(unzipdir):
    fmu = make(unzipdir, "a")
    other = make(unzipdir, "b")
    try:
        initialize(fmu)
        state = fresh_state()
        event(fmu, 0, state)
        steps(fmu, 0)
        triggers = {2: 0.5, 4: 1.25}
        run_ticks(fmu, state, 1, 3, triggers)

        saved = fmu.getFMUState()
        saved_state = dict(state)
        reference = run_ticks(fmu, state, 3, 7, triggers)

        # get/set: rewinding reproduces the same trajectory
        fmu.setFMUState(saved)
        state = dict(saved_state)
        assert run_ticks(fmu, state, 3, 7, triggers) == reference

        # serialize / de-serialize into the same instance
        blob = fmu.serializeFMUState(saved)
        assert len(blob) > 0
        restored = fmu.deserializeFMUState(blob)
        fmu.setFMUState(restored)
        state = dict(saved_state)
        assert run_ticks(fmu, state, 3, 7, triggers) == reference

        # ... and into another instance of the same FMU
        other_state = other.deserializeFMUState(blob)
        other.setFMUState(other_state)
        state = dict(saved_state)
        assert run_ticks(other, state, 3, 7, triggers) == reference

        # a corrupted blob is rejected
        with pytest.raises(Exception):
            fmu.deserializeFMUState(blob[:-3])

        fmu.freeFMUState(saved)
        fmu.freeFMUState(restored)
        other.freeFMUState(other_state)
    finally:
        fmu.freeInstance()
        other.freeInstance()


def test_reset_returns_to_start_values(unzipdir):
    fmu = make(unzipdir)
    try:
        initialize(fmu, gain=3.0)
        state = fresh_state(gain=3.0)
        event(fmu, 0, state)
        steps(fmu, 0)
        assert fmu.getUInt64([TICK_COUNT]) == [1]
        fmu.reset()
        fmu.enterInitializationMode(startTime=0.0)
        assert fmu.getFloat64([GAIN]) == [2.0]
        assert fmu.getUInt64([TICK_COUNT]) == [0]
        assert fmu.getString([LABEL]) == ["clocked-gain"]
    finally:
        fmu.freeInstance()
