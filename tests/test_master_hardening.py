"""The Python master refuses bad input with a named TypeError/ValueError and
reports FMU failures as a typed FmuError holding the FMU's logged reason
(hardening items 1, 6, 7); plus a Hypothesis run over its argument space."""

from __future__ import annotations

import os

import sys
from pathlib import Path

import pytest
from fmpy.fmi1 import FMICallException
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python"))

from blindgrasp_cosim import CoSimulation, FmuError  # noqa: E402
from blindgrasp_cosim.fmu import check_value  # noqa: E402


@pytest.fixture(scope="module")
def pair(fmu_path):
    return fmu_path("BlindGraspController"), fmu_path("HandObjectPlant")


def short(pair, **kw):
    kw.setdefault("t_end", 0.009)
    return CoSimulation(*pair, **kw)


def test_a_bad_scenario_raises_fmu_error_with_the_plants_reason(pair, tmp_path):
    text = (REPO / "examples/scenarios/paper-sim.toml").read_text()
    assert "mass_kg = 0.05" in text
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("mass_kg = 0.05", "mass_kg = -1.0", 1))
    with pytest.raises(FmuError) as e:
        short(pair, scenario=str(bad))
    assert "mass_kg" in e.value.reason, e.value
    assert e.value.fmu == "HandObjectPlant"
    assert isinstance(e.value, FMICallException)  # still catchable the old way
    assert "mass_kg" in str(e.value)


def test_a_plant_discard_is_the_plants_error_with_its_reason(pair):
    """A plant step that cannot be integrated (here: K_p = 1e5 without a D-term on
    bonded contacts) is reported as the plant's Discard with the plant's reason,
    never as the controller's (which was the first FMU of the step and may have
    logged warnings of its own)."""
    from blindgrasp_cosim import PAPER_CONTROLLER_PARAMETERS, run

    with pytest.raises(FmuError) as e:
        run(*pair, law="centroid", t_end=1.0,
            controller_parameters=dict(PAPER_CONTROLLER_PARAMETERS, Kp=[1e5] * 6, Kd=[0.0] * 6))
    assert e.value.fmu == "HandObjectPlant", e.value
    assert e.value.function == "fmi3DoStep" and e.value.status == 2
    assert "discarded" in e.value.reason and "not finite" in e.value.reason, e.value.reason


def test_a_torque_box_without_zero_is_refused_naming_tau_max(pair):
    with pytest.raises(FmuError) as e:
        short(pair, controller_parameters={"tau_max": -1.0})
    assert "tau_max" in e.value.reason and "excludes zero" in e.value.reason, e.value
    with pytest.raises(FmuError) as e:
        short(pair, controller_parameters={"tau_min": 0.5, "tau_max": 1.0})
    assert "tau_min" in e.value.reason, e.value


def test_run_after_close_raises_instead_of_crashing(pair):
    cs = short(pair)
    cs.close()
    for call in (cs.run, lambda: cs.advance_to_tick(1), cs.save_state):
        with pytest.raises(RuntimeError, match="closed"):
            call()
    cs.close()  # twice is fine


def test_swapped_fmus_are_named(pair):
    c, p = pair
    with pytest.raises(ValueError, match="swapped"):
        CoSimulation(p, c, t_end=0.009)


@pytest.mark.parametrize("kw, exc, name", [
    ({"friction_enforced": "false"}, TypeError, "friction_enforced"),
    ({"friction_enforced": 0}, TypeError, "friction_enforced"),
    ({"plant_parameters": {"substeps": 2**40}}, ValueError, "substeps"),
    ({"plant_parameters": {"substeps": -2**31 - 1}}, ValueError, "substeps"),
    ({"plant_parameters": {"substeps": 2.5}}, TypeError, "substeps"),
    ({"plant_parameters": {"mu": "0.5"}}, TypeError, "mu"),
    ({"controller_parameters": {"Kp": [1.0] * 7}}, ValueError, "Kp"),
    ({"controller_parameters": {"hold_initial_pose": 1}}, TypeError, "hold_initial_pose"),
    ({"law": 7}, ValueError, "law"),
    ({"law": True}, TypeError, "law"),
    ({"law": 2.0}, TypeError, "law"),
    ({"t_end": float("nan")}, ValueError, "t_end"),
    ({"t_end": "1"}, TypeError, "t_end"),
    ({"t0": 1.0, "t_end": 0.5}, ValueError, "t_end"),
    ({"scenario": 3}, TypeError, "scenario"),
    ({"parameters": [("mu", 1)]}, TypeError, "parameters"),
    ({"controller_parameters": {"no_such": 1.0}}, KeyError, "no_such"),
])
def test_bad_arguments_raise_naming_the_argument(pair, kw, exc, name):
    with pytest.raises(exc, match=name):
        short(pair, **kw)


def test_check_value_refuses_wraparound_truncation_and_truthiness():
    assert check_value("x", "Int32", 2**31 - 1, 1) == [2**31 - 1]
    assert check_value("x", "Float64", 1, 3) == [1.0, 1.0, 1.0]
    assert check_value("x", "Boolean", False, 1) == [False]
    for bad, exc in [(2**31, ValueError), (-2**31 - 1, ValueError), ("1", TypeError),
                     (1.5, TypeError), (None, TypeError)]:
        with pytest.raises(exc):
            check_value("x", "Int32", bad, 1)
    with pytest.raises(ValueError):
        check_value("x", "Float64", [1.0, 2.0], 3)
    with pytest.raises(TypeError):
        check_value("x", "Boolean", "false", 1)


# -- Hypothesis: any argument value either works or raises TypeError, ValueError,
#    KeyError or FmuError; never a crash, a bare StopIteration or a hang. ------

_ANY = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-2**70, max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.lists(st.floats(allow_nan=True), max_size=12),
)
_NAMES = st.sampled_from(["Kp", "Kf", "epsilon", "mu_hat", "tau_min", "tau_max", "law",
                          "sample_period", "joint_limit_tolerance", "hold_initial_pose",
                          "reference", "gravity", "q"])
_PLANT_NAMES = st.sampled_from(["mu", "substeps", "contact_stiffness", "disturbance",
                                "disturbance_override", "friction_enforced", "scenario",
                                "implicit_contacts"])


#: 60 in the test command; a longer run: HYPOTHESIS_EXAMPLES=2000 .venv/bin/pytest -k hypothesis
_EXAMPLES = int(os.environ.get("HYPOTHESIS_EXAMPLES", "60"))


@settings(max_examples=_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(law=st.one_of(st.none(), _ANY), fe=st.one_of(st.none(), _ANY),
       c=st.dictionaries(_NAMES, _ANY, max_size=2), p=st.dictionaries(_PLANT_NAMES, _ANY, max_size=2),
       t_end=st.one_of(st.floats(min_value=0.0, max_value=0.012), _ANY))
def test_hypothesis_any_arguments_give_a_result_or_a_clear_error(pair, law, fe, c, p, t_end):
    try:
        cs = CoSimulation(*pair, law=law, friction_enforced=fe, controller_parameters=c,
                          plant_parameters=p, t_end=t_end)
    except (TypeError, ValueError, KeyError, FmuError) as e:
        assert str(e), "an error must say what is wrong"
        return
    try:
        if cs.n_steps <= 4:
            cs.run()
    except FmuError as e:
        assert e.reason or e.function
    finally:
        cs.close()


_SIMULATE_DIVERGING_PLANT = r"""
import sys
from fmpy import simulate_fmu
tau = {f"tau[{j}]": 1e12 for j in range(1, 10)}
r = simulate_fmu(sys.argv[1], stop_time=2.0, output_interval=0.003,
                 start_values=dict(tau, friction_enforced=False), output=["q[1]"])
print("END", r["time"][-1])
"""


def test_fmpy_simulate_fmu_ends_a_run_whose_plant_step_is_discarded_again(fmu_dir):
    """fmpy's simulate_fmu retries a discarded FMI 2.0 step with the same step for
    ever unless fmi2GetBooleanStatus(fmi2Terminated) says true (939 515 warnings in
    60 s before): the plant now ends the run when the same step is discarded again.
    A subprocess with a timeout turns a hang into a failure."""
    import subprocess

    plant = fmu_dir / "fmi2" / "HandObjectPlant.fmu"
    try:
        p = subprocess.run([sys.executable, "-c", _SIMULATE_DIVERGING_PLANT, str(plant)],
                           capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        pytest.fail("simulate_fmu on a diverging plant did not return within 60 s")
    assert p.returncode == 0, p.stderr[-2000:]
    end = [ln for ln in p.stdout.splitlines() if ln.startswith("END")]
    assert end, p.stdout[-2000:]
    t_end = float(end[0].split()[1])
    # the run ended early, at the discarded step's start (before 2 s)
    assert 0.0 < t_end < 2.0, t_end
