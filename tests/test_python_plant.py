"""The fmpy master with a Python plant (``plant=``) in place of the plant FMU.

``FmuPlant`` (the HandObjectPlant FMU behind the Python-plant contract) is the
oracle: through ``plant=`` it must give, value for value, the recording of the
ordinary run through ``plant_fmu`` on every column both have (the FMU path also
records ``plant.bus_counters``, a UInt64 output outside the contract). Then every
refusal of the master, a plant that fails at some tick, and a plant whose sensors
report NaN in ``q`` (the controller's own answer, solver_status 20, as
fmu/INTERFACE.md specifies it and the controller FMU does today).

FMUs from ``$FMU_DIR`` (tests/conftest.py's ``fmus`` fixture: skipped when missing,
a failure under REQUIRE_FMUS=1).
"""

import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_cosim import (PAPER_CONTROLLER_PARAMETERS, CoSimulation, FmuPlant,  # noqa: E402
                              PythonPlant, ScaleMismatchError, run)

T_END = 0.3
PARAMS = PAPER_CONTROLLER_PARAMETERS
#: what the FMU path records and the FmuPlant (the contract's Float64/Boolean outputs) does not
FMU_ONLY = [f"plant.bus_counters[{i}]" for i in range(15)]


def _compare(a, b):
    """Assert that the FMU-path results ``a`` and the Python-plant results ``b`` are
    equal on every shared column; return the columns only ``a`` has."""
    only_a = [c for c in a.columns if c not in b.columns]
    only_b = [c for c in b.columns if c not in a.columns]
    assert only_b == [], f"columns only the Python plant records: {only_b}"
    common = [c for c in a.columns if c in b.columns]
    assert common == b.columns, "the shared columns are in the same order"
    assert a.data.shape[0] == b.data.shape[0] == round(a.info["t_end"] / a.info["sample_period"]) + 1
    ia = [a.columns.index(c) for c in common]
    da, db = a.data[:, ia], b.data
    same = (da == db) | (np.isnan(da) & np.isnan(db))
    bad = np.argwhere(~same)
    assert bad.size == 0, (f"first difference at row {bad[0][0]}, column {common[bad[0][1]]}: "
                           f"{da[tuple(bad[0])]} (FMU) vs {db[tuple(bad[0])]} (Python plant)")
    return only_a


# -- (a) the FmuPlant through plant= is the FMU path ----------------------------------

@pytest.mark.parametrize("friction_enforced, plant_parameters", [
    (False, None), (True, None), (True, {"mu": 0.7, "implicit_contacts": True})],
    ids=["bonded", "friction-enforced", "friction-enforced-mu0.7-ros2"])
def test_fmu_plant_through_plant_equals_the_fmu_path(fmus, friction_enforced, plant_parameters):
    ctrl, plant_fmu = fmus
    a = run(ctrl, plant_fmu, scenario="paper-sim", friction_enforced=friction_enforced,
            plant_parameters=plant_parameters, t_end=T_END, controller_parameters=PARAMS)
    with FmuPlant(plant_fmu, scenario="paper-sim", friction_enforced=friction_enforced,
                  parameters=plant_parameters) as p:
        b = run(ctrl, plant=p, t_end=T_END, controller_parameters=PARAMS)
        assert not p.fmu.freed, "run() must not close the caller's plant"
    assert _compare(a, b) == FMU_ONLY
    assert a.info.pop("plant") == "fmu" and b.info.pop("plant") == "python"
    assert a.info == b.info
    assert b.info["friction_enforced"] is friction_enforced
    assert b.info["contact_mu"] == (0.7 if plant_parameters else 0.9)
    if friction_enforced:  # the contacts really are compliant in this run
        assert np.any(b["plant.contact_force"] != a["plant.contact_force"][0])


def test_fmu_plant_with_a_tactile_hook_equals_the_fmu_path(fmus):
    """The hook edits the controller's copy (noise on p_fc, contact 1 invalid at ticks
    40-49); the recording keeps the plant's values; both paths call it alike."""
    def make_hook(calls):
        def hook(k, t, p_fc, valid):
            calls.append((k, t, p_fc.shape, valid.shape, valid.dtype))
            p_fc += 1e-4 * np.sin(k + np.arange(p_fc.size)).reshape(p_fc.shape)
            if 40 <= k < 50:
                valid[1] = False
        return hook

    ctrl, plant_fmu = fmus
    ca, cb = [], []
    a = run(ctrl, plant_fmu, t_end=T_END, controller_parameters=PARAMS, tactile_hook=make_hook(ca))
    plain = run(ctrl, plant_fmu, t_end=T_END, controller_parameters=PARAMS)
    with FmuPlant(plant_fmu) as p:
        b = run(ctrl, plant=p, t_end=T_END, controller_parameters=PARAMS, tactile_hook=make_hook(cb))
    assert ca == cb and len(cb) == len(b)
    assert cb[0][2:] == ((3, 3), (3,), np.dtype(bool))
    assert _compare(a, b) == FMU_ONLY
    # the hook mattered: contact 1 invalid -> the controller's safe output (22) at those ticks
    st = b["controller.solver_status"]
    assert np.all(st[40:50] == 22) and np.all(plain["controller.solver_status"][40:50] == 0)


def test_parameters_go_to_the_controller_only(fmus):
    ctrl, plant_fmu = fmus
    a = run(ctrl, plant_fmu, t_end=0.06, parameters={"epsilon": 1.5}, controller_parameters=PARAMS)
    with FmuPlant(plant_fmu) as p:
        b = run(ctrl, plant=p, t_end=0.06, parameters={"epsilon": 1.5}, controller_parameters=PARAMS)
        with pytest.raises(KeyError, match="'mu'.*controller"):
            run(ctrl, plant=p, t_end=0.06, parameters={"mu": 0.5})
    _compare(a, b)


def test_sample_period_unchecked_with_check_sample_period_false(fmus):
    """FmuPlant(check_sample_period=False) gives sample_period None, so a controller
    at 2 ms runs, as the FMU path (arrays coupling) runs it."""
    ctrl, plant_fmu = fmus
    params = dict(PARAMS, sample_period=0.002)
    a = run(ctrl, plant_fmu, t_end=0.1, controller_parameters=params)
    with FmuPlant(plant_fmu, check_sample_period=False) as p:
        b = run(ctrl, plant=p, t_end=0.1, controller_parameters=params)
        assert p.sample_period is None
    assert b.info["sample_period"] == 0.002
    _compare(a, b)


def test_fmu_plant_is_a_python_plant_and_checks_tau(fmus):
    with FmuPlant(fmus[1], scenario="paper-sim") as p:
        assert isinstance(p, PythonPlant)
        assert p.length_scale is None, "the calculated parameters are known after initialize()"
        assert [o[0] for o in p.outputs] == ["q", "qd", "p_fc", "contact_valid", "n_g",
                                             "object_position", "object_orientation",
                                             "contact_force", "required_friction", "slipping"]
        assert [o[1] for o in p.outputs] == [9, 9, 9, 3, 3, 3, 4, 9, 3, 3]
        p.initialize(0.0, 1.0)
        assert (p.length_scale, p.mass_scale, p.sample_period, p.contact_mu) == (10.0, 10.0, 0.003, 0.9)
        with pytest.raises(ValueError, match=r"tau: shape \(8,\)"):
            p.set_tau(np.zeros(8))
        with pytest.raises(ValueError, match=r"tau\[4\] = nan"):
            p.set_tau(np.where(np.arange(9) == 4, np.nan, 0.0))
        q, n_g, p_fc, valid = p.sensors()
        q[:] = 99.0  # a copy
        assert not np.any(p.sensors()[0] == 99.0)
        assert p.values().shape == (55,)


# -- (b) refusals ----------------------------------------------------------------------

class FakePlant:
    """A plant object for the checks the master makes before any tick (it is never
    stepped: each test below is refused before the first tick)."""

    def __init__(self, m=9, n=3, outputs=None, **attrs):
        self.n_joints, self.n_contacts = m, n
        self.outputs = outputs if outputs is not None else [
            ("q", m, "Float64"), ("p_fc", 3 * n, "Float64"), ("contact_valid", n, "Boolean"),
            ("n_g", 3, "Float64")]
        self.length_scale = self.mass_scale = 10.0
        self.sample_period, self.contact_mu = 0.003, 0.9
        self.scenario, self.friction_enforced = "fake", None
        self.initialized = 0
        for k, v in attrs.items():
            setattr(self, k, v)

    def initialize(self, t0, t_end):
        self.initialized += 1

    def sensors(self):
        raise AssertionError("never reached")

    values = set_tau = do_step = close = sensors


@pytest.mark.parametrize("kwargs, name", [
    ({"scenario": "paper-sim"}, "scenario"), ({"scenario": None}, "scenario"),
    ({"friction_enforced": False}, "friction_enforced"),
    ({"friction_enforced": True}, "friction_enforced"),
    ({"plant_parameters": {}}, "plant_parameters"),
    ({"coupling": "bus"}, "coupling='bus'"),
    ({"joint_map": "x"}, "joint_map"),
])
def test_plant_options_are_refused_with_plant(fmus, kwargs, name):
    with pytest.raises(ValueError, match=f"^{name}.*own scenario") as e:
        CoSimulation(fmus[0], plant=FakePlant(), **kwargs)
    print(e.value)
    with pytest.raises(ValueError, match=f"^{name}.*own scenario"):
        run(fmus[0], plant=FakePlant(), **kwargs)


def test_plant_fmu_and_plant_together_are_refused(fmus):
    with pytest.raises(ValueError, match="plant_fmu and plant"):
        run(*fmus, plant=FakePlant())


@pytest.mark.parametrize("member", ["n_joints", "outputs", "length_scale", "sample_period",
                                    "friction_enforced", "initialize", "do_step", "close"])
def test_a_missing_member_is_named(fmus, member):
    methods = {k: v for k, v in vars(FakePlant).items() if callable(v) and k != member}
    p = type("Without", (), methods)()
    FakePlant.__init__(p)
    p.__dict__.pop(member, None)
    assert not hasattr(p, member)
    with pytest.raises(TypeError, match=rf"Without\): has no {member} "):
        CoSimulation(fmus[0], plant=p)


def test_a_member_that_is_not_callable_is_named(fmus):
    with pytest.raises(TypeError, match=r"\.do_step: not callable"):
        CoSimulation(fmus[0], plant=FakePlant(do_step=3))


def _outs(**change):
    o = {"q": (9, "Float64"), "p_fc": (9, "Float64"), "contact_valid": (3, "Boolean"),
         "n_g": (3, "Float64")}
    o.update(change)
    return [(k, *v) for k, v in o.items() if v is not None]


@pytest.mark.parametrize("outputs, match", [
    (_outs(q=None), "outputs: has no q"),
    (_outs(p_fc=None), "outputs: has no p_fc"),
    (_outs(contact_valid=None), "outputs: has no contact_valid"),
    (_outs(n_g=None), "outputs: has no n_g"),
    (_outs(q=(8, "Float64")), "outputs: q has size 8"),
    (_outs(p_fc=(6, "Float64")), "outputs: p_fc has size 6"),
    (_outs(contact_valid=(2, "Boolean")), "outputs: contact_valid has size 2"),
    (_outs(n_g=(4, "Float64")), "outputs: n_g has size 4"),
    (_outs(contact_valid=(3, "Float64")), "outputs: contact_valid is Float64, expected Boolean"),
    (_outs(q=(9, "Int32")), r"outputs\[0\] \(q\): type 'Int32'"),
    ([("q", 9, "Float64")] + _outs(), "outputs: q appears twice"),
])
def test_outputs_without_the_sensors_or_of_other_sizes_are_named(fmus, outputs, match):
    with pytest.raises((ValueError, TypeError), match=match):
        CoSimulation(fmus[0], plant=FakePlant(outputs=outputs))


def test_sizes_other_than_the_controllers_are_named(fmus):
    """Consistent in itself (8 joints, 2 contacts) but not the controller's 9 and 3."""
    with pytest.raises(ValueError, match=r"n_joints = 8, but the controller's q has 9"):
        CoSimulation(fmus[0], plant=FakePlant(m=8))
    with pytest.raises(ValueError, match=r"n_contacts = 2, but the controller's contact_valid has 3"):
        CoSimulation(fmus[0], plant=FakePlant(n=2))


def test_scale_mismatch_is_refused(fmus):
    p = FakePlant(length_scale=1.0, mass_scale=1.0, scenario="allegro-1x")
    with pytest.raises(ScaleMismatchError, match=r"length_scale = 10.*'allegro-1x'.*length_scale = 1"):
        CoSimulation(fmus[0], plant=p, controller_parameters=PARAMS)
    assert p.initialized == 1, "the scales are read after the plant's initialize()"
    with pytest.raises(TypeError, match=r"\.mass_scale: expected a finite number"):
        CoSimulation(fmus[0], plant=FakePlant(mass_scale=None))


def test_sample_period_mismatch_is_refused_naming_both(fmus):
    with FmuPlant(fmus[1]) as p:
        with pytest.raises(ValueError, match=r"sample_period: the controller's sample_period = "
                                             r"0\.002 s, the plant's \(plant\.sample_period\) = 0\.003 s"):
            CoSimulation(fmus[0], plant=p, controller_parameters=dict(PARAMS, sample_period=0.002))


def test_fmu_state_calls_need_the_plant_fmu(fmus, tmp_path):
    with FmuPlant(fmus[1]) as p:
        with CoSimulation(fmus[0], plant=p, t_end=0.06, controller_parameters=PARAMS) as cs:
            cs.advance_to_tick(5)
            for call in (cs.save_state, lambda: cs.restore_state(None), lambda: cs.free_state(None),
                         lambda: cs.save_state_to(tmp_path / "s"), lambda: cs.resume_from(tmp_path)):
                with pytest.raises(RuntimeError, match="FMU states need the plant FMU"):
                    call()
            r = cs.run()  # the run goes on after the refusals
            assert len(r) == 21 and np.all(np.isfinite(r["controller.tau"]))
        for kw in ({"save_state_to": tmp_path / "s", "save_at": 0.03}, {"resume_from": tmp_path}):
            with pytest.raises(RuntimeError, match="FMU states need the plant FMU"):
                run(fmus[0], plant=p, t_end=0.06, **kw)
        assert not (tmp_path / "s").exists()


def test_close_leaves_the_plant_to_its_owner(fmus):
    with FmuPlant(fmus[1]) as p:
        cs = CoSimulation(fmus[0], plant=p, t_end=0.06, controller_parameters=PARAMS)
        cs.advance_to_tick(7)
        cs.close()
        assert cs.controller.freed and not p.fmu.freed
        assert cs.plant_time == cs.time(7)
        q = p.sensors()[0]  # still usable, at the end of its last do_step
        assert q.shape == (9,) and np.all(np.isfinite(q))
        p.do_step(cs.time(7), 0.003)
    assert p.fmu.freed


# -- (c) a plant that fails at some tick --------------------------------------------------

class FailingPlant(FmuPlant):
    def __init__(self, *a, fail_in="do_step", fail_at_tick=10, **kw):
        super().__init__(*a, **kw)
        self.fail_in, self.fail_at_tick, self.steps = fail_in, fail_at_tick, 0

    def set_tau(self, tau):
        if self.fail_in == "set_tau" and self.steps == self.fail_at_tick:
            raise ValueError("tau[3] = 1e9 is beyond the motor's limit")
        super().set_tau(tau)

    def do_step(self, t, h):
        if self.fail_in == "do_step" and self.steps == self.fail_at_tick:
            raise FloatingPointError("the contact solver diverged")
        super().do_step(t, h)
        self.steps += 1


@pytest.mark.parametrize("fail_in, cause", [("do_step", FloatingPointError), ("set_tau", ValueError)])
def test_a_plant_failure_names_the_plant_and_the_time(fmus, fail_in, cause):
    with FailingPlant(fmus[1], fail_in=fail_in, fail_at_tick=10) as p:
        cs = CoSimulation(fmus[0], plant=p, t_end=T_END, controller_parameters=PARAMS)
        with cs:
            t = cs.time(10)
            with pytest.raises(RuntimeError, match=rf"^plant: FailingPlant\.{fail_in}.* failed at "
                                                   rf"t = {t} s \(tick 10\)") as e:
                cs.run()
            print(e.value)
            assert isinstance(e.value.__cause__, cause)
            assert str(e.value.__cause__) in str(e.value)
            assert cs.plant_time == t, "the plant is left at the end of its last completed step"
            assert len(cs.results()) == 10 and cs.k == 10


def test_a_plant_fmu_discard_through_fmu_plant_names_the_fmus_reason(fmus):
    """An FMU failure inside FmuPlant.do_step (a step the HandObjectPlant refuses: h < 0)
    comes with the FMU's error and the time."""
    class Backwards(FmuPlant):
        def do_step(self, t, h):
            super().do_step(t, -h if t > 0.02 else h)

    with Backwards(fmus[1]) as p:
        with pytest.raises(RuntimeError, match=r"^plant: Backwards\.do_step.*at t = 0\.021.* "
                                               r"FmuError: HandObjectPlant: fmi3DoStep"):
            run(fmus[0], plant=p, t_end=T_END, controller_parameters=PARAMS)


# -- (d) NaN in the sensors' q ---------------------------------------------------------

class NanQPlant(FmuPlant):
    """q[2] reads NaN at ticks [k0, k1) (a sensor fault); the plant itself is fine."""

    def __init__(self, *a, k0=20, k1=30, **kw):
        super().__init__(*a, **kw)
        self.k0, self.k1, self.reads = k0, k1, 0

    def sensors(self):
        q, n_g, p_fc, valid = super().sensors()
        if self.k0 <= self.reads < self.k1:
            q[2] = np.nan
        self.reads += 1
        return q, n_g, p_fc, valid


def test_nan_in_q_gives_the_controllers_safe_output(fmus):
    """fmu/INTERFACE.md: q accepts NaN in fmi3SetFloat64 (a sensor fault is data); the
    tick reports solver_status 20 ("input rejected: q is not finite") with the safe tau,
    the last law torque clamped to the torque box (tau_max = 1e10 here: that torque),
    task_state/task_error held from the last committed tick, planned_contact_forces
    zero; the first tick of the episode is logged as a warning; back to 0 after."""
    with NanQPlant(fmus[1]) as p:
        with CoSimulation(fmus[0], plant=p, t_end=T_END, logging_on=True,
                          controller_parameters=PARAMS) as cs:
            r = cs.run()
            log = list(cs.controller.log)
    st = r["controller.solver_status"]
    assert np.all(st[:20] == 0) and np.all(st[20:30] == 20) and np.all(st[30:] == 0), st[15:35]
    tau = r["controller.tau"]
    assert np.all(np.isfinite(tau))
    np.testing.assert_array_equal(tau[20:30], np.tile(tau[19], (10, 1)))
    assert np.any(tau[30] != tau[19]), "the law runs again after the fault"
    for s in ("controller.task_state", "controller.task_error"):
        np.testing.assert_array_equal(r[s][20:30], np.tile(r[s][19], (10, 1)))
    assert np.all(r["controller.planned_contact_forces"][20:30] == 0.0)
    assert np.all(np.isfinite(r["plant.q"])), "the recording keeps the plant's values"
    warned = [m for st_, _, m in log if st_ == 1]
    print(warned)
    assert len(warned) == 1 and warned[0].startswith("tick 20 at t = "), warned
    assert "solver_status 20 (input rejected: q is not finite)" in warned[0]
