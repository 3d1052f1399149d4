"""Issue 5, "Must show": the BlindGraspController + HandObjectPlant pair
co-simulated with fmpy (python/blindgrasp_cosim) and with the Rust runner
(grasp-runner, the fmi crate), on the paper scenario.

Physical criteria, not recorded numbers. The figures each test measures are
printed (run with ``-s`` to see them). Skips ONLY if an FMU file is missing
(REQUIRE_FMUS=1 makes that a failure); everything else is a failure.

Criteria and tolerances:
- β ≤ μ "at every contact for all 15 s": max β ≤ μ (1 + δ) over all ticks, δ =
  SLIP_TOLERANCE = 1e-3 (relative; blindgrasp_campaign.run, the campaigns' slip criterion).
- errors converge: the final ‖e_p‖, ‖e_o‖ are below 5 % of their peaks, and
  over the last second they are no larger than over the second before.
- "exceeds μ": max β > μ (1 + δ) (centroid at contacts 1 and 2; gfo at any contact
  after t = 0, when the step disturbance hits).
- gfo and proposed errors "coincide": max |e_gfo − e_prop| ≤ 1 % of max |e_prop|
  over the first 5 s and ≤ 15 % over the 15 s, per component group (position,
  orientation); see that test for why the two bounds.
- friction enforced: the proposed law holds (all contacts valid at 15 s, no
  contact slipping over the last 5 s, final displacement below 10 cm and below
  1/5 of the centroid law's); the centroid law slips (some contact reports
  slipping) and drops the object (it moves more than 1 m).
- the two masters agree: same columns, every value equal or within 1e-9·(1 + |x|)
  (both drive the same binaries through the same call sequence; identical
  results are expected, the tolerance only absorbs CSV round-off).
- FMU state: save at 5 s, run on, restore, rerun: bit-identical rows.

The plant runs the paper's method with `friction_enforced` false: contacts that
touch stay bonded (rigid rolling, no slip, no separation) and β is read off the
constraint forces, as in the paper's ode45 simulations; with `friction_enforced`
true the contacts are compliant and unilateral and really slip. The hand is the 10×
Allegro with lengths and masses ×10 (plant/README.md says why).

KNOWN FAILURE (a paper result that does not come out here): with ε = 0.3 the proposed law
exceeds μ at contact 2 for 0.39 s, from the step at t = 0 to t ≈ 0.33 s and briefly
near t = 1.05 s. At t = 0 the unknown 1.49 N (step plus the object's weight) reaches
the contacts before any sample has seen it; the 0.05 kg box is far lighter than the
fingers' reflected mass, so almost all of it passes through the contacts into the
hand, and the 0.47 N minimum squeeze that ε = 0.3 guarantees cannot carry it; with
friction enforced the box then slips out. Those two tests are xfail(strict=True).
Theorem 2's remedy, a larger ε, is tested separately: with ε = 1.5 β stays below μ
for all 15 s, and with friction enforced the box is held.
"""

import functools
import math
import os
import pathlib
import subprocess
import sys
import time

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_cosim import (PAPER_CONTROLLER_PARAMETERS, CoSimulation, Results,  # noqa: E402
                              call_status, run, save_restore_rerun)
from blindgrasp_cosim.fmu import ERROR  # noqa: E402
from blindgrasp_campaign.run import SLIP_TOLERANCE  # noqa: E402
from conftest import runner_binary  # noqa: E402

T_END = 15.0
PAPER_MU = 0.9  # Table I; used when the plant's `mu` parameter defers to its scenario
SCENARIO = "paper-sim"
LAWS = {"centroid": 0, "gfo": 1, "proposed": 2}


# -- helpers (local to this file; tests/conftest.py belongs to the packaging) -------

def _fmu_dirs():
    dirs = []
    if os.environ.get("FMU_DIR"):
        dirs.append(pathlib.Path(os.environ["FMU_DIR"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        dirs.append(pathlib.Path(os.environ["CARGO_TARGET_DIR"]) / "fmu")
    dirs.append(ROOT / "target" / "fmu")
    return dirs


def _find(model_identifier):
    for d in _fmu_dirs():
        p = d / f"{model_identifier}.fmu"
        if p.is_file():
            return p
    return None


@pytest.fixture(scope="module")
def fmus():
    ctrl, plant = _find("BlindGraspController"), _find("HandObjectPlant")
    missing = [n for n, p in (("BlindGraspController", ctrl), ("HandObjectPlant", plant)) if p is None]
    if missing:
        msg = (f"FMU(s) {missing} not found in {[str(d) for d in _fmu_dirs()]}: "
               "build them with `cargo xtask fmu`")
        if os.environ.get("REQUIRE_FMUS") == "1":
            pytest.fail(msg)
        pytest.skip(msg)
    return str(ctrl), str(plant)


@functools.lru_cache(maxsize=None)
def _run(ctrl, plant, law, friction_enforced, epsilon=None):
    params = dict(PAPER_CONTROLLER_PARAMETERS)
    if epsilon is not None:
        params["epsilon"] = epsilon
    t = time.perf_counter()
    r = run(ctrl, plant, scenario=SCENARIO, law=law, friction_enforced=friction_enforced,
            t_end=T_END, controller_parameters=params)
    return r, time.perf_counter() - t


def sim(fmus, law, friction_enforced=False, epsilon=None):
    return _run(fmus[0], fmus[1], LAWS[law], friction_enforced, epsilon)[0]


@pytest.fixture(scope="module")
def mu(fmus):
    """The plant's μ: its `mu` parameter if it holds a value (≥ 0), else Table I's."""
    cs = CoSimulation(*fmus, scenario=SCENARIO, t_end=0.0)
    try:
        m = float(cs.plant.get("mu"))
    finally:
        cs.close()
    return m if m >= 0 else PAPER_MU


def beta(r):
    return r["plant.required_friction"]


def err_norms(r):
    e = r["controller.task_error"]
    return np.linalg.norm(e[:, :3], axis=1), np.linalg.norm(e[:, 3:6], axis=1)


def displacement(r):
    p = r["plant.object_position"]
    return float(np.linalg.norm(p[-1] - p[0]))


def _assert_converges(name, en, r):
    t = r["time"]
    last = en[t >= t[-1] - 1.0]
    before = en[(t >= t[-1] - 2.0) & (t < t[-1] - 1.0)]
    print(f"{name}: peak {en.max():.4g}, final {en[-1]:.4g}")
    assert np.all(np.isfinite(en)), f"{name}: non-finite error"
    assert en[-1] <= 0.05 * en.max() + 1e-12, f"{name}: final {en[-1]} not below 5 % of peak {en.max()}"
    assert last.max() <= before.max() + 1e-12, f"{name}: still growing in the last second"


# -- Must show ------------------------------------------------------------------------

EPS_TOO_SMALL = pytest.mark.xfail(
    strict=True,
    reason="with epsilon = 0.3 contact 2 exceeds mu for ~0.39 s after the step: the "
    "unknown load passes through the contacts into the (much heavier) hand before the "
    "first sample; see the module docstring",
)
# The paper's main case, used by the mechanics tests.
MECH_LAW, MECH_FRICTION = "proposed", False


@EPS_TOO_SMALL
def test_proposed_keeps_beta_below_mu(fmus, mu):
    r = sim(fmus, "proposed")
    b, t = beta(r), r["time"]
    above = np.max(b, axis=1) > mu * (1 + SLIP_TOLERANCE)
    print(f"proposed (eps 0.3): max beta per contact {b.max(axis=0)} vs mu {mu}; above mu for "
          f"{above.sum() * (t[1] - t[0]):.3f} s")
    assert b.max() <= mu * (1 + SLIP_TOLERANCE), f"max β {b.max(axis=0)} > μ (1 + δ), μ = {mu}"


def test_proposed_errors_converge(fmus):
    r = sim(fmus, "proposed")
    ep, eo = err_norms(r)
    _assert_converges("proposed |e_p| [m]", ep, r)
    _assert_converges("proposed |e_o| [rad]", eo, r)


def test_proposed_with_a_larger_margin_never_exceeds_mu(fmus, mu):
    """Theorem 2: a friction margin that covers what happens between samples keeps
    every contact inside its cone. ε = 1.5 (the law's 0.47 N minimum squeeze × 5)."""
    r = sim(fmus, "proposed", epsilon=1.5)
    b = beta(r)
    print(f"proposed (eps 1.5): max beta per contact {b.max(axis=0)} vs mu {mu}")
    assert np.all(np.isfinite(b)), "every contact pushes (no pulling bond) at every tick"
    assert b.max() <= mu * (1 + SLIP_TOLERANCE), f"max β {b.max(axis=0)} > μ (1 + δ), μ = {mu}"
    ep, eo = err_norms(r)
    _assert_converges("proposed eps 1.5 |e_p| [m]", ep, r)
    _assert_converges("proposed eps 1.5 |e_o| [rad]", eo, r)


#: Assumption 6 (disturbances continuously differentiable): the plant's smooth onset,
#: w_e, tau_e and the box's weight rising as 3u^2 - 2u^3 over five samples
ONSET_RISE_TIME_S = 0.015


@functools.lru_cache(maxsize=None)
def _onset(ctrl, plant, epsilon):
    params = dict(PAPER_CONTROLLER_PARAMETERS, epsilon=epsilon)
    return run(ctrl, plant, scenario=SCENARIO, law=LAWS["proposed"], friction_enforced=False,
               t_end=T_END, controller_parameters=params,
               plant_parameters={"disturbance_rise_time": ONSET_RISE_TIME_S})


def _onset_slip(fmus, mu, epsilon):
    """(slipped, eps0) of the smooth-onset Fig. 7c run: a valid contact above mu (1 + delta)
    or in tension at some tick; eps0 from the campaigns' Theorem 2 metric."""
    from blindgrasp_campaign.run import controller_theorem2_settings, fmu_start_values, metrics

    r = _onset(fmus[0], fmus[1], epsilon)
    ctrl = controller_theorem2_settings("proposed", dict(PAPER_CONTROLLER_PARAMETERS,
                                                         epsilon=epsilon),
                                        fmu_start_values(fmus[0]))
    m = metrics(r, mu, ctrl)
    print(f"smooth onset {ONSET_RISE_TIME_S} s, eps {epsilon}: time above mu or in tension "
          f"{m['time_above_mu_any']:.3f} s, eps0 {m['eps0']:.4f} N at t = {m['eps0_t']:.3f} s")
    return m["time_above_mu_any"] > 0, m["eps0"]


@pytest.mark.xfail(strict=True, reason="with the disturbance's onset smooth over five samples "
                   "(Assumption 6 holds) epsilon = 0.3 still lets contact 2 exceed mu for "
                   "~0.40 s: eps0 = 1.03 N, the margin lost between plan and force in the "
                   "transient, is larger than 0.3 N")
def test_with_a_smooth_onset_epsilon_0_3_keeps_beta_below_mu(fmus, mu):
    slipped, _ = _onset_slip(fmus, mu, 0.3)
    assert not slipped


def test_with_a_smooth_onset_theorem2s_bound_separates_slip_from_no_slip(fmus, mu):
    """Theorem 2 computed: on the smooth-onset run the margin lost between a plan and the
    force that acted is eps0 = 1.03 N; epsilon = 1.0 < eps0 slips, epsilon = 1.1 >= eps0
    does not (the bound is tight to 0.1 N here)."""
    slip_lo, eps0_lo = _onset_slip(fmus, mu, 1.0)
    slip_hi, eps0_hi = _onset_slip(fmus, mu, 1.1)
    assert 1.0 < eps0_hi <= 1.1, f"eps0 {eps0_hi} N not between the two margins"
    assert slip_lo, "epsilon = 1.0 < eps0 should slip"
    assert not slip_hi, "epsilon = 1.1 >= eps0 should not slip (Theorem 2)"


def test_centroid_exceeds_mu_at_contacts_1_and_2(fmus, mu):
    b = beta(sim(fmus, "centroid"))
    mx = np.max(b, axis=0)
    print(f"centroid: max beta per contact {mx} vs mu {mu}")
    lim = mu * (1 + SLIP_TOLERANCE)
    assert mx[0] > lim and mx[1] > lim, f"centroid max β {mx} should exceed μ (1 + δ), μ = {mu}, at contacts 1 and 2"


#: Fig. 7b: gfo exceeds mu "as the step acts, and between t = 0.29 s and t = 2.61 s"; the
#: studies' rule: the first exceedance at the step (t <= 0.01 s), the last by 2.61 + 0.5 s
FIG7B_LAST_S = 2.61 + 0.5


@functools.lru_cache(maxsize=None)
def _gfo(ctrl, plant, tangent_reference):
    params = dict(PAPER_CONTROLLER_PARAMETERS, tangent_reference=tangent_reference)
    return run(ctrl, plant, scenario=SCENARIO, law=LAWS["gfo"], friction_enforced=False,
               t_end=T_END, controller_parameters=params)


def _gfo_window(fmus, mu, tangent_reference):
    """(first, last) time a valid contact is above mu (1 + delta) or in tension in gfo."""
    r = _gfo(fmus[0], fmus[1], tangent_reference)
    b, t = beta(r), r["time"]
    valid = r["plant.contact_valid"] > 0.5
    above = (valid & ((b > mu * (1 + SLIP_TOLERANCE)) | ~np.isfinite(b))).any(axis=1)
    first, last = float(t[above][0]), float(t[above][-1])
    print(f"gfo, tangent_reference {tangent_reference}: above mu from {first:.3f} s to "
          f"{last:.3f} s, {above.sum() * (t[1] - t[0]):.3f} s in all")
    return first, last


@pytest.mark.xfail(strict=True, reason="with the controller's default tangent axes (the palm's "
                   "z) gfo's contact 2 stays above mu (1 + delta) until t = 15 s (above 1.01 mu "
                   "until 12.2 s), far past Fig. 7b's 2.61 s (docs/studies.md, (a) and (h))")
def test_gfo_exceeds_mu_only_inside_fig7bs_window(fmus, mu):
    first, last = _gfo_window(fmus, mu, 0)
    assert first <= 0.01 and last <= FIG7B_LAST_S


def test_with_tangent_axes_fixed_to_the_grasp_gfos_exceedance_ends_inside_fig7bs_window(fmus, mu):
    """Study (h): with tangent_reference = task_normal (the pyramid fixed to the grasp, not
    to the palm) gfo exceeds mu from the step until t = 2.32 s, inside Fig. 7b's window."""
    first, last = _gfo_window(fmus, mu, 1)
    assert first <= 0.01, f"the first exceedance at {first} s, not at the step"
    assert last <= FIG7B_LAST_S, f"the last exceedance at {last} s, after the window"


def test_gfo_exceeds_mu_after_the_disturbance(fmus, mu):
    r = sim(fmus, "gfo")
    b, t = beta(r), r["time"]
    above = np.max(b, axis=1) > mu * (1 + SLIP_TOLERANCE)
    print(f"gfo: max beta per contact {np.max(b, axis=0)}; "
          f"above mu for {above.sum() * (t[1] - t[0]):.3f} s, first at "
          f"{t[above][0] if above.any() else None} s")
    assert above[t > 0].any(), "gfo should exceed μ after the step disturbance at t = 0"


def test_gfo_and_proposed_error_trajectories_coincide(fmus):
    """(14) gives both laws the same object wrench; their internal forces differ and
    do no work on the rigid grasp (plant/tests/bonded_contacts.rs), so the errors
    coincide up to what the zero-order hold leaks between samples: within 1 % of
    the peak over the first 5 s, and within 15 % over the whole run (a transient near
    t = 6-8 s amplifies the leak)."""
    rg, rp = sim(fmus, "gfo"), sim(fmus, "proposed")
    eg, ep = rg["controller.task_error"], rp["controller.task_error"]
    assert eg.shape == ep.shape
    early = rp["time"] <= 5.0
    for sl, name in ((slice(0, 3), "position"), (slice(3, 6), "orientation")):
        d = np.abs(eg[:, sl] - ep[:, sl])
        scale = np.abs(ep[:, sl]).max()
        d5, d15 = d[early].max(), d.max()
        print(f"{name}: max |e_gfo - e_prop| = {d5:.3g} up to 5 s, {d15:.3g} over 15 s; "
              f"max |e_prop| = {scale:.3g}")
        assert d5 <= 0.01 * scale, f"{name} errors differ by {d5} before 5 s (1 % of {scale})"
        assert d15 <= 0.15 * scale, f"{name} errors differ by {d15} (15 % of {scale})"


def _friction_enforced_case(fmus, epsilon):
    rp, rc = sim(fmus, "proposed", True, epsilon), sim(fmus, "centroid", True)
    dp, dc = displacement(rp), displacement(rc)
    slip_p = rp["plant.slipping"].any(axis=1).mean()
    slip_c = rc["plant.slipping"].any(axis=1)
    t = rp["time"]
    late_slip = int(rp["plant.slipping"][t >= t[-1] - 5.0].any(axis=1).sum())
    held = bool(rp["plant.contact_valid"][-1].all())
    print(f"friction enforced, eps {epsilon}: proposed displacement {dp:.4g} m (slipping "
          f"{100 * slip_p:.2f} % of ticks, {late_slip} in the last 5 s, contacts valid at the "
          f"end: {held}); centroid displacement {dc:.4g} m (slipping at {slip_c.sum()} ticks)")
    assert slip_c.any(), "centroid law should slip at some contact"
    assert dc > 1.0, f"centroid law should lose the object, moved {dc} m"
    assert held and late_slip == 0, "proposed law should still hold the object, not slipping, at 15 s"
    assert dp < 0.1 and dp < 0.2 * dc, f"proposed law should hold the object, moved {dp} m"


@pytest.mark.xfail(strict=True, reason="with epsilon = 0.3 the proposed law slips at "
                   "contact 2 after the step and drops the box (the same cause as the "
                   "no-slip exceedance; see the module docstring)")
def test_friction_enforced_proposed_holds_and_centroid_slips(fmus):
    _friction_enforced_case(fmus, None)


def test_friction_enforced_proposed_with_a_larger_margin_holds_and_centroid_slips(fmus):
    _friction_enforced_case(fmus, 1.5)


def test_implicit_contacts_parameter_follows_rk4_through_fmpy(fmus):
    """The plant's `implicit_contacts` (friction-enforced contacts on the linearly
    implicit ROS2, 1 ms substeps) set through fmpy: the proposed law with the larger
    margin follows the RK4 run (object within 2e-5 m over 0.5 s; measured 9e-6 m at
    1 s by the Rust runner's test) and keeps every contact."""
    params = dict(PAPER_CONTROLLER_PARAMETERS, epsilon=1.5)
    kw = dict(scenario=SCENARIO, law="proposed", friction_enforced=True, t_end=0.5,
              controller_parameters=params)
    r_rk4 = run(*fmus, **kw)
    r_ros2 = run(*fmus, plant_parameters={"implicit_contacts": True}, **kw)
    d = np.linalg.norm(r_rk4["plant.object_position"] - r_ros2["plant.object_position"], axis=1)
    print(f"implicit contacts: object within {d.max():.3g} m of RK4 over 0.5 s")
    assert d.max() > 0.0, "the parameter changed nothing"
    assert d.max() <= 2e-5, f"object {d.max()} m from the RK4 run"
    assert bool(r_ros2["plant.contact_valid"][-1].all())


def test_the_two_masters_agree(fmus, tmp_path):
    out = tmp_path / "rust.csv"
    t = time.perf_counter()
    subprocess.run([str(runner_binary()), "run", "--controller", fmus[0], "--plant", fmus[1],
                    "--law", str(LAWS[MECH_LAW]), "--scenario", SCENARIO,
                    "--friction-enforced", str(MECH_FRICTION).lower(),
                    "--t-end", str(T_END), "--out", str(out)]
                   + [a for k, v in PAPER_CONTROLLER_PARAMETERS.items() for a in ("--set", f"{k}={v}")],
                   check=True, cwd=ROOT)
    rust_wall = time.perf_counter() - t
    rs = Results.from_csv(out)
    py = sim(fmus, MECH_LAW, MECH_FRICTION)
    assert py["time"][-1] == pytest.approx(T_END), "the mechanics case runs all 15 s"
    print(f"rust runner: {rust_wall:.2f} s wall (process), {len(rs)} rows, {len(rs.columns)} columns")
    assert rs.columns == py.columns
    assert rs.data.shape == py.data.shape
    a, b = rs.data, py.data
    same = (np.isnan(a) & np.isnan(b)) | (a == b)  # β is +inf where a bond pulls
    with np.errstate(invalid="ignore"):  # inf - inf where both are +inf: `same` covers it
        diff = np.where(same, 0.0, np.abs(a - b))
    tol = 1e-9 * (1.0 + np.abs(b))
    bad = np.argwhere(~(diff <= tol))
    print(f"max |rust - fmpy| = {np.nanmax(diff):.3g}")
    assert bad.size == 0, f"first mismatch at row {bad[0][0]}, column {rs.columns[bad[0][1]]}"


def test_clocked_variables_out_of_their_clock_give_an_error_status(fmus):
    with CoSimulation(*fmus, scenario=SCENARIO, law=LAWS[MECH_LAW],
                      friction_enforced=MECH_FRICTION, t_end=0.3) as cs:
        cs.advance_to_tick(10)  # both FMUs in Step Mode
        c = cs.controller
        tau, q, p_fc = c.block(["tau"]), c.block(["q"]), c.block(["p_fc"])
        assert call_status(tau.read) == ERROR, "get tau (clocked) in Step Mode"
        assert call_status(lambda: q.write(np.zeros(cs.m))) == ERROR, "set q (clocked) in Step Mode"
        held = c.get("tau_hold")
        assert np.all(np.isfinite(held)), "tau_hold is readable in Step Mode"
        s = c.slave
        s.fmi3EnterEventMode(s.component)
        c.set_clocks(["joints_clock"])
        assert call_status(lambda: p_fc.write(np.zeros(3 * cs.n))) == ERROR, \
            "set p_fc without contacts_clock"
        # finish this tick properly and run on
        c.block(["q", "n_g"]).write(np.concatenate([cs.plant.get("q"), cs.plant.get("n_g")]))
        cs._tau[:] = tau.read()
        cs.data[cs.k, :] = np.nan  # this tick is not recorded
        c.update_discrete_states_until_settled()
        s.fmi3EnterStepMode(s.component)
        cs._in_event_mode = False
        t = cs.time(cs.k)
        for f in (cs.plant, c):
            f.do_step(t, cs.time(cs.k + 1) - t)
        cs.k += 1
        r = cs.run()
        assert np.all(np.isfinite(r.data[cs.k - 1])), "the run continues after the error statuses"


def test_fmu_state_save_at_5s_restore_rerun_identical(fmus):
    a, b, k = save_restore_rerun(*fmus, t_save=5.0, scenario=SCENARIO, law=LAWS[MECH_LAW],
                                 friction_enforced=MECH_FRICTION, t_end=8.0)
    assert len(a) == len(b) and k > 0
    print(f"saved at tick {k} (t = {a['time'][k]} s), compared {len(a) - k} rows after it")
    np.testing.assert_array_equal(a.data[k:], b.data[k:])


def test_benchmark_fmpy_master_wall_time(fmus):
    """Issue 5: the 15 s scenario through the fmpy master in ≤ 2 s wall. Asserted
    only with COSIM_BENCH=1 (the machine is shared while developing)."""
    _, wall = _run(fmus[0], fmus[1], LAWS[MECH_LAW], MECH_FRICTION)
    print(f"fmpy master, {MECH_LAW} law, friction enforced, {T_END} s simulated: {wall:.2f} s wall")
    if os.environ.get("COSIM_BENCH") == "1":
        assert wall <= 2.0, f"{wall:.2f} s > 2 s"
    assert math.isfinite(wall)
