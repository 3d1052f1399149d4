"""The tactile measurement model and the tactile knee studies (issue #28, item 7).

The model (:class:`TactileModel`, built per run by :func:`tactile_model`) sits between
the plant's ``p_fc``/``contact_valid`` outputs and the controller's inputs (the fmpy
master's ``tactile_hook``): noise, a bias, dropouts (single ticks or bursts) and a lost
contact. Its draws do not depend on the simulation: :meth:`TactileModel.table` makes
them in advance into a :class:`TactileTable` that the Rust master applies
(``grasp-runner run --tactile-table``) with the hook's results bit for bit. The knee studies (:func:`knee_paper`, :func:`knee_allegro`) raise each error
until the grasp slips; :func:`analyse_knee` draws the slip probability with its 95 %
Wilson interval and marks the knee.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

#: the contacts in the order of the FMUs' arrays (c1, c2, c3)
CONTACT_NAMES = ("index", "middle", "thumb")


def burst_start_probability(dropout: float, burst_len: int) -> float:
    """The probability q per tick that a contact not in a burst starts one, such that
    the long-run fraction of lost samples is ``dropout``.

    A burst loses ``L = burst_len`` consecutive ticks, its start tick included; the
    contact is then available again and may start the next burst at once. A renewal
    cycle is a geometric wait G ~ Geom(q) (E G = 1/q ticks, the last of them the start)
    followed by L − 1 more lost ticks: E[cycle] = 1/q + L − 1 ticks of which L are lost,
    so the fraction is d = L / (1/q + L − 1) and

        q = d / (L (1 − d) + d).

    L = 1 gives q = d: independent dropouts per tick (the model before bursts)."""
    d, L = float(dropout), int(burst_len)
    if not 0.0 <= d <= 1.0 or L < 1:
        raise ValueError(f"dropout {d} must be in [0, 1] and burst_len {L} >= 1")
    if d == 0.0:
        return 0.0
    return d / (L * (1.0 - d) + d)


class TactileModel:
    """p̃_fc = p_fc + b_i + N(0, σ² I) per tick and contact (the plant's own noise model,
    done here so that bias directions, dropouts and seeds are per run). A sample that is
    lost is *stale*: the controller gets the last delivered one again. Samples are lost

    * by dropouts: with ``burst_len = 1`` with probability ``dropout`` per tick and
      contact; with ``burst_len = L > 1`` a contact not in a burst starts one with
      probability :func:`burst_start_probability` per tick, and the burst loses L
      consecutive ticks of that contact (long-run fraction lost: ``dropout``);
    * by a lost contact: the contact ``lost_contact`` (0, 1, 2 or None) delivers nothing
      for lost_at_s ≤ t < lost_at_s + lost_for_s.

    The first tick is always delivered (before it there is nothing to repeat). An
    invalid contact passes through unchanged (it carries no reading). Seeded: the same
    seed gives the same errors; the random stream of noise, bias and single-tick
    dropouts is the one of the model before bursts and lost contacts (the burst state
    draws the same one uniform per tick and contact; the lost contact draws nothing).

    Counters: ``ticks``; ``dropped`` (stale samples delivered, either cause, each sample
    once); ``bursts`` (dropout events started); ``lost_ticks`` (stale by the lost
    contact). ``stale`` is the (n,) mask of the last tick's stale samples."""

    def __init__(self, noise_m: float, bias_m: float, dropout: float, seed: int,
                 n: int = len(CONTACT_NAMES), burst_len: int = 1,
                 lost_contact: int | None = None, lost_at_s: float = 0.0,
                 lost_for_s: float = 0.0):
        self.noise_m, self.bias_m, self.dropout = float(noise_m), float(bias_m), float(dropout)
        self.rng = np.random.default_rng(seed)
        d = self.rng.normal(size=(n, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        self.bias = self.bias_m * d
        self.burst_len = int(burst_len)
        self.start_probability = burst_start_probability(self.dropout, self.burst_len)
        if lost_contact is not None and not 0 <= int(lost_contact) < n:
            raise ValueError(f"lost_contact {lost_contact} is not one of the {n} contacts")
        self.lost_contact = None if lost_contact is None else int(lost_contact)
        self.lost_at_s, self.lost_for_s = float(lost_at_s), float(lost_for_s)
        self._left = np.zeros(n, dtype=np.int64)  # ticks of the current burst still to lose
        self.last = None
        self.stale = np.zeros(n, dtype=bool)
        self.dropped = 0
        self.bursts = 0
        self.lost_ticks = 0
        self.ticks = 0

    @property
    def active(self) -> bool:
        return (self.noise_m > 0 or self.bias_m > 0 or self.dropout > 0
                or (self.lost_contact is not None and self.lost_for_s > 0))

    def _dropouts(self, n: int) -> np.ndarray:
        u = self.rng.random(n)
        if self.burst_len == 1:
            return u < self.dropout
        in_burst = self._left > 0
        start = ~in_burst & (u < self.start_probability)
        self._left[in_burst] -= 1
        self._left[start] = self.burst_len - 1
        self.bursts += int(start.sum())
        return in_burst | start

    def _contact_lost(self, t: float) -> bool:
        # half-open [lost_at, lost_at + lost_for); 1e-9 s absorbs the round-off of t_k
        return (self.lost_contact is not None and self.lost_for_s > 0
                and self.lost_at_s - 1e-9 <= t < self.lost_at_s + self.lost_for_s - 1e-9)

    def __call__(self, k, t, p_fc, valid):
        n = p_fc.shape[0]
        meas = p_fc + self.bias
        if self.noise_m > 0:
            meas += self.noise_m * self.rng.standard_normal((n, 3))
        meas = np.where(valid[:, None], meas, p_fc)  # an invalid contact carries no reading
        stale = np.zeros(n, dtype=bool)
        if self.last is not None:
            if self.dropout > 0:
                stale |= self._dropouts(n)
            if self._contact_lost(t):
                stale[self.lost_contact] = True
                self.lost_ticks += 1
            meas[stale] = self.last[stale]
            self.dropped += int(stale.sum())
        self.stale = stale
        self.ticks += 1
        self.last = meas.copy()
        p_fc[:] = meas

    def table(self, times, _force_loop: bool = False) -> TactileTable:
        """What this model as the hook would do at the ticks of ``times`` (t_0 .. t_{N-1}
        [s], the master's tick times: the lost contact's interval is read off them)
        given the same seed: its draws in the hook's order, per tick the noise (n, 3)
        if ``noise_m`` > 0, then from the second tick on the dropout uniforms (n) if
        ``dropout`` > 0. The model must be fresh (no tick run) and is left unchanged
        (the draws are made on a copy). An inactive model (:attr:`active` false, the
        one :func:`tactile_model` gives None for and no hook runs) gives the identity:
        bias and e −0.0, nothing stale."""
        import copy

        if self.ticks or self.last is not None:
            raise ValueError(f"table: the model has run {self.ticks} tick(s); a table "
                             f"starts at tick 0 (build a fresh model with the same seed)")
        times = np.asarray(times, dtype=np.float64)
        if times.ndim != 1 or times.size == 0:
            raise ValueError(f"table: times must be a non-empty 1-d array, got shape {times.shape}")
        n = self.bias.shape[0]
        e = np.full((times.size, n, 3), -0.0)
        stale = np.zeros((times.size, n), dtype=bool)
        if not self.active:
            return TactileTable(np.full((n, 3), -0.0), e, stale, 0, 0, 0)
        m = copy.deepcopy(self)
        if not (m.noise_m > 0 and m.dropout > 0) and not _force_loop:
            return m._table_one_stream(times, e, stale)
        for k, t in enumerate(times):
            if m.noise_m > 0:
                e[k] = m.noise_m * m.rng.standard_normal((n, 3))
            if k > 0:
                if m.dropout > 0:
                    stale[k] |= m._dropouts(n)
                if m._contact_lost(float(t)):
                    stale[k, m.lost_contact] = True
                    m.lost_ticks += 1
                m.dropped += int(stale[k].sum())
        return TactileTable(self.bias.copy(), e, stale, m.dropped, m.bursts, m.lost_ticks)


    def _table_one_stream(self, times, e, stale) -> TactileTable:
        """:meth:`table` of a model (a fresh copy) that draws one kind per tick, noise or
        dropout uniforms, not both: the per-tick draws are then one stream, and numpy's
        Generator gives the same values drawn at once as drawn a tick at a time (tested
        against the tick loop in tests/test_tactile_table.py)."""
        N, n = stale.shape
        if self.noise_m > 0:
            e[:] = self.noise_m * self.rng.standard_normal((N, n, 3))
        if self.dropout > 0 and N > 1:
            u = self.rng.random((N - 1, n))
            if self.burst_len == 1:
                stale[1:] = u < self.dropout
            else:
                left = self._left
                for k in range(1, N):
                    in_burst = left > 0
                    start = ~in_burst & (u[k - 1] < self.start_probability)
                    left[in_burst] -= 1
                    left[start] = self.burst_len - 1
                    self.bursts += int(start.sum())
                    stale[k] = in_burst | start
        if self.lost_contact is not None and self.lost_for_s > 0 and N > 1:
            t = times[1:]
            lost = (self.lost_at_s - 1e-9 <= t) & (t < self.lost_at_s + self.lost_for_s - 1e-9)
            stale[1:, self.lost_contact] |= lost
            self.lost_ticks += int(lost.sum())
        self.dropped = int(stale[1:].sum())
        return TactileTable(self.bias.copy(), e, stale, self.dropped, self.bursts, self.lost_ticks)


class TactileTable:
    """What a :class:`TactileModel` hook does over a run, its random draws made in
    advance (:meth:`TactileModel.table`): the Rust master's ``grasp-runner run
    --tactile-table`` applies it (``grasp_master::tactile``) with the results of the
    hook bit for bit. Per tick k and contact i::

        meas_i = valid_i ? (p_fc_i + bias_i) + e[k, i] : p_fc_i     (this order of f64 ops)
        k >= 1 and stale[k, i]:  meas_i = last_i                    (the last delivered)
        last = meas

    ``bias`` (n, 3) [m]; ``e`` (N, n, 3) [m], the term the hook adds after the bias
    (``noise_m * standard_normal``; −0.0 where the hook adds nothing, x + (−0.0) = x
    for every x); ``stale`` (N, n) bool. The counters are those the hook reports
    after these N ticks; none depends on the simulation (``dropped`` counts the stale
    samples whether the contact is valid or not, :meth:`dropped_over` for a shorter
    run)."""

    def __init__(self, bias, e, stale, dropped: int, bursts: int, lost_ticks: int):
        self.bias = np.asarray(bias, dtype=np.float64)
        self.e = np.asarray(e, dtype=np.float64)
        self.stale = np.asarray(stale, dtype=bool)
        n = self.bias.shape[0]
        if self.bias.shape != (n, 3) or self.e.shape[1:] != (n, 3) or \
                self.stale.shape != self.e.shape[:2]:
            raise ValueError(f"shapes: bias {self.bias.shape}, e {self.e.shape}, "
                             f"stale {self.stale.shape}")
        self.dropped, self.bursts, self.lost_ticks = int(dropped), int(bursts), int(lost_ticks)

    @property
    def n_contacts(self) -> int:
        return self.bias.shape[0]

    @property
    def n_ticks(self) -> int:
        return self.e.shape[0]

    def dropped_over(self, ticks: int) -> int:
        """The hook's ``dropped`` after the first ``ticks`` ticks."""
        return int(self.stale[:ticks].sum())

    def apply(self, k: int, p_fc: np.ndarray, valid: np.ndarray, last):
        """The perturbation at tick k (numpy; what the Rust master does): returns
        (meas, last) for the (n, 3) ``p_fc`` and the (n,) ``valid`` of the tick and the
        ``last`` returned at tick k − 1 (None at tick 0)."""
        meas = np.where(valid[:, None], (p_fc + self.bias) + self.e[k], p_fc)
        if last is not None:
            meas[self.stale[k]] = last[self.stale[k]]
        return meas, meas.copy()

    def table_bytes(self) -> bytes:
        """The layout of ``grasp_master::tactile`` (little-endian f64, no header): the
        bias, 3n values (contact-major: contact 0's x, y, z, then contact 1's, ...),
        then per tick k = 0 .. N−1 e[k] (3n values, same order) and the stale mask
        (n values, 0.0 or 1.0): 8 (3n + 4nN) bytes."""
        ticks = np.concatenate((self.e.reshape(self.n_ticks, -1),
                                self.stale.astype(np.float64)), axis=1)
        return (self.bias.astype("<f8").tobytes() + ticks.astype("<f8").tobytes())

    def write_table(self, path) -> Path:
        """:meth:`table_bytes` into ``path`` (for ``grasp-runner run --tactile-table``)."""
        path = Path(path)
        path.write_bytes(self.table_bytes())
        return path


def tactile_model(params: dict, seed: int) -> TactileModel | None:
    """The run's model, None when its parameters add no error."""
    lost = params.get("tactile_lost_contact", "none")
    m = TactileModel(params.get("tactile_noise_m", 0.0), params.get("tactile_bias_m", 0.0),
                     params.get("tactile_dropout", 0.0), seed,
                     burst_len=params.get("tactile_burst_len", 1),
                     lost_contact=None if lost == "none" else CONTACT_NAMES.index(lost),
                     lost_at_s=params.get("tactile_lost_at_s", 0.0),
                     lost_for_s=params.get("tactile_lost_for_s", LOST_FOR_DEFAULT_S))
    return m if m.active else None


def tick_times(t_end: float, sample_period: float, t0: float = 0.0) -> np.ndarray:
    """t_0 .. t_N of the masters' tick grid (t_k = t0 + k T_s, N by the grid's rule,
    ``blindgrasp_cosim.cosim.n_steps``): the times the hook sees, for :meth:`TactileModel.table`
    of a run not yet made (``sample_period``: the controller's, e.g. the recording's
    ``info["sample_period"]``)."""
    from blindgrasp_cosim.cosim import n_steps

    return np.array([t0 + k * sample_period for k in range(n_steps(t0, sample_period, t_end) + 1)])


def tactile_table(params: dict, seed: int, times) -> TactileTable | None:
    """The table of the run's model (:func:`tactile_model`) over the tick times
    ``times``, None when its parameters add no error."""
    m = tactile_model(params, seed)
    return None if m is None else m.table(times)


#: `tactile_lost_for_s` default: the longest run (`t_end` ≤ 120 s), i.e. to the end
LOST_FOR_DEFAULT_S = 120.0


# -- the knee studies ----------------------------------------------------------------------------

#: the dropout fraction of the burst levels (bursts of L ticks losing half of the samples;
#: L = 1 is the independent dropout at 0.5, the burst curve's first point)
KNEE_BURST_DROPOUT = 0.5
#: the margin ε of both hands: the paper hand's boundary value (study (c) "boundary") and
#: Table II's own ε
KNEE_EPSILON = 1.25
#: run lengths: the paper hand's transient ends at about 9 s (the largest ‖e_p‖ per
#: 0.5 s falls from 0.1 m at 6 s to below 2 cm from 9 s on, β settles at 0.40), the
#: real hand's by 4 s (β within 0.1 % of its final 0.379 from 4 s, ‖e_p‖ within 1 %)
KNEE_T_END_S = {"paper-10x": 10.0, "allegro": 6.0}
#: the lost contact's start is drawn per run, uniform in [0, this] [s]
KNEE_LOST_AT_MAX_S = {"paper-10x": 5.0, "allegro": 3.0}
#: to the end of the run (longer than any KNEE_T_END_S)
KNEE_LOST_WHOLE_S = 10.0

KNEE_GRIDS = {
    # the paper's 10x hand: fingertip radius 0.12 m. The levels are those of the probe
    # (20 seeds a level) near and past its knees, so that 200 seeds a level fit on two
    # cores (every probe run failed from 0.05 m of noise on)
    "paper-10x": {
        "full": {"noise": [0.0, 0.01, 0.0125, 0.015, 0.0175, 0.02, 0.05],
                 "bias": [0.001, 0.002, 0.003, 0.005, 0.01],
                 "dropout": [0.6, 0.8, 0.9, 0.99],
                 "burst": [1, 30, 100, 300],
                 "lost_index_for": [1.0, KNEE_LOST_WHOLE_S],
                 "lost_whole": ["middle", "thumb"]},
        "small": {"noise": [0.0, 0.01, 0.015, 0.02], "bias": [0.005], "dropout": [0.8],
                  "burst": [100], "lost_index_for": [], "lost_whole": ["thumb"]},
    },
    # the real hand at scale 1: fingertip radius 0.012 m
    "allegro": {
        "full": {"noise": [0.0, 0.001, 0.0012, 0.0014, 0.0016, 0.002],
                 "bias": [0.005, 0.006, 0.007, 0.008, 0.01],
                 "dropout": [0.99],
                 "burst": [1000],
                 "lost_index_for": [KNEE_LOST_WHOLE_S],
                 "lost_whole": ["middle", "thumb"]},
        "small": {"noise": [0.0, 0.001, 0.0016, 0.002], "bias": [0.008], "dropout": [0.99],
                  "burst": [1000], "lost_index_for": [], "lost_whole": ["thumb"]},
    },
}
KNEE_SEEDS = {"full": 200, "small": 8}


def knee_spec(hand: str, small: bool = False) -> dict:
    """The knee study of one hand: each error alone, raised past the grasp's breaking
    point, proposed law, ε = 1.25, bonded, ``KNEE_SEEDS`` runs per level. Each run draws
    its own `tactile_lost_at_s` (uniform; used by the lost-contact levels only, so that
    their runs differ) and so has its own seed: ``samples`` runs per level, no replicates."""
    size = "small" if small else "full"
    g = KNEE_GRIDS[hand][size]
    grids = [{"tactile_noise_m": g["noise"]},
             {"tactile_bias_m": g["bias"]},
             {"tactile_dropout": g["dropout"]},
             {"tactile_dropout": [KNEE_BURST_DROPOUT], "tactile_burst_len": g["burst"]}]
    if g["lost_index_for"]:
        grids.append({"tactile_lost_contact": ["index"], "tactile_lost_for_s": g["lost_index_for"]})
    if g["lost_whole"]:
        grids.append({"tactile_lost_contact": g["lost_whole"],
                      "tactile_lost_for_s": [KNEE_LOST_WHOLE_S]})
    short = "paper" if hand == "paper-10x" else "allegro"
    return {"name": f"tactile-knee-{short}" + ("-small" if small else ""),
            "description": f"tactile errors to the breaking point, {hand}, ε = {KNEE_EPSILON}",
            "seed": 29 if hand == "paper-10x" else 31, "samples": KNEE_SEEDS[size],
            "base": {"hand": hand, "law": "proposed", "epsilon": KNEE_EPSILON,
                     "t_end": KNEE_T_END_S[hand]},
            "grid": grids,
            "random": {"tactile_lost_at_s": {"uniform": [0.0, KNEE_LOST_AT_MAX_S[hand]]}}}


def knee_paper(small: bool = False) -> dict:
    return knee_spec("paper-10x", small)


def knee_allegro(small: bool = False) -> dict:
    return knee_spec("allegro", small)


# -- the knee analysis ---------------------------------------------------------------------------


def slipped(df):
    """The slip verdict of each completed row: the one place the knee studies read it.
    ``slipped`` is the campaign's column (on main: some tick with β > μ or tension at a
    valid contact, or the compliant model slipping; with the recount's metrics it is
    the tolerance verdict β > μ(1 + 10⁻³) or tension); a table without it falls back
    to ``time_above_mu_any > 0``. Failed rows (ok = false) give False here: they are
    counted apart, never as slips."""
    ok = df["ok"].astype(bool)
    if "slipped" in df.columns:
        s = df["slipped"].where(ok, False).fillna(False).astype(bool)
    else:
        s = (df["time_above_mu_any"].where(ok, 0.0).fillna(0.0) > 0)
    return s & ok


def wilson(s: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The 95 % Wilson score interval of s successes in n trials ((nan, nan) for n = 0)."""
    if n == 0:
        return float("nan"), float("nan")
    p = s / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def knee_kind(r) -> tuple[str, float, str]:
    """(kind, level, unit) of a knee-study row (its p_ columns)."""
    lost = r.get("p_tactile_lost_contact", "none")
    if isinstance(lost, str) and lost != "none":
        return f"lost {lost}", float(r["p_tactile_lost_for_s"]), "s"
    d = float(r.get("p_tactile_dropout", 0.0) or 0.0)
    if float(r.get("p_tactile_bias_m", 0.0) or 0.0) > 0:
        return "bias", float(r["p_tactile_bias_m"]), "m"
    if d > 0 and (int(r.get("p_tactile_burst_len", 1) or 1) > 1 or d == KNEE_BURST_DROPOUT):
        return "burst", float(r.get("p_tactile_burst_len", 1) or 1), "ticks"
    if d > 0:
        return "dropout", d, "p"
    return "noise", float(r.get("p_tactile_noise_m", 0.0) or 0.0), "m"


KIND_ORDER = ("noise", "bias", "dropout", "burst", "lost index", "lost middle", "lost thumb")


def _law_ticks(df):
    """Per row, the ticks whose ``solver_status`` was a law output (0–2), from
    ``solver_status_hist`` (a JSON object code -> ticks)."""
    import json

    def count(h):
        try:
            d = json.loads(h) if isinstance(h, str) else {}
        except ValueError:
            return 0
        return sum(int(v) for k, v in d.items() if k in ("0", "1", "2"))
    return df["solver_status_hist"].map(count)


def knee_table(df):
    """One row per (kind, level): runs, failed (ok = false, apart), completed, slipped,
    p = slipped / completed with its Wilson interval, p_fail = failed / runs with its
    interval, p_break = (slipped + failed) / runs with its interval, `no_law_output`
    (completed runs whose controller rejected its inputs on every tick but at most the
    first), medians of the final errors (over the other completed runs) and of the
    largest β, Theorem 2's eps0 (median), the completed runs
    with ε ≥ eps0 and how many of them slipped (where the table has eps0), and `knee` /
    `knee_break` on the lowest level of each kind whose interval excludes 0."""
    import pandas as pd

    df = df.copy()
    kl = df.apply(lambda r: knee_kind(r), axis=1, result_type="expand")
    df["kind"], df["level"], df["unit"] = kl[0], kl[1], kl[2]
    df["_slip"] = slipped(df)
    df["_ok"] = df["ok"].astype(bool)
    has_stable = "stable" in df.columns
    # the runs whose controller computed a task error after its first tick: a tick that
    # rejects its inputs (status 2x) keeps task_error at the last committed tick's value
    # (fmu/INTERFACE.md), and before any committed tick at its start value 0, so a run
    # rejected on every tick but at most the first reports a "final error" of 0 (or
    # e(0)) that nothing measured; the error medians leave these runs out
    df["_acted"] = _law_ticks(df) >= 2 if "solver_status_hist" in df.columns else True
    has_eps0 = "eps0" in df.columns and "epsilon_used" in df.columns
    rows = []
    for (kind, level), g in df.groupby(["kind", "level"], sort=False):
        okg = g[g["_ok"]]
        acted = okg[okg["_acted"]]
        n, runs = len(okg), len(g)
        s, f = int(okg["_slip"].sum()), runs - len(okg)
        lo, hi = wilson(s, n)
        flo, fhi = wilson(f, runs)
        blo, bhi = wilson(s + f, runs)
        beta = okg[[c for c in ("max_beta_c1", "max_beta_c2", "max_beta_c3") if c in okg]]
        rec = {"kind": kind, "level": level, "unit": g["unit"].iloc[0], "runs": runs,
               "failed": f, "completed": n, "slipped": s,
               "p": s / n if n else float("nan"), "ci_lo": lo, "ci_hi": hi,
               "p_fail": f / runs if runs else float("nan"), "fail_ci_lo": flo,
               "fail_ci_hi": fhi, "p_break": (s + f) / runs if runs else float("nan"),
               "break_ci_lo": blo, "break_ci_hi": bhi,
               "no_law_output": int((~okg["_acted"]).sum()),
               "final_e_p_median_m": float(acted["final_position_error_m"].median()) if len(acted) else float("nan"),
               "final_e_o_median_rad": float(acted["final_orientation_error_rad"].median()) if len(acted) else float("nan"),
               "max_beta_median": float(beta.max(axis=1).median()) if n else float("nan")}
        if has_stable:
            rec["stable"] = int(okg["stable"].fillna(False).astype(bool).sum())
        if has_eps0:
            # Theorem 2 per level: eps0's median, the completed runs with ε ≥ eps0
            # ("covered") and how many of those slipped
            e0 = okg["eps0"].astype(float)
            cov = np.isfinite(e0) & (okg["epsilon_used"].astype(float) >= e0)
            rec["eps0_median"] = float(e0.median()) if n else float("nan")
            rec["t2_covered"] = int(cov.sum())
            rec["t2_covered_slipped"] = int((cov & okg["_slip"]).sum())
        rows.append(rec)
    t = pd.DataFrame(rows)
    if t.empty:
        return t
    t["_k"] = t["kind"].map(lambda k: KIND_ORDER.index(k) if k in KIND_ORDER else len(KIND_ORDER))
    t = t.sort_values(["_k", "level"]).drop(columns="_k").reset_index(drop=True)
    t["knee"] = False
    t["knee_break"] = False
    for kind, g in t.groupby("kind", sort=False):
        for col, lo in (("knee", "ci_lo"), ("knee_break", "break_ci_lo")):
            hit = g[g[lo] > 0]
            if len(hit):
                t.loc[hit.index[0], col] = True
    return t


def knees(t) -> dict:
    """{kind: (knee level or None, knee_break level or None)} of a :func:`knee_table`."""
    out = {}
    for kind, g in t.groupby("kind", sort=False):
        k = g[g["knee"]]["level"]
        b = g[g["knee_break"]]["level"]
        out[kind] = (float(k.iloc[0]) if len(k) else None, float(b.iloc[0]) if len(b) else None)
    return out


def _fmt_level(level: float, unit: str) -> str:
    if unit == "m":
        return f"{level * 1e3:g} mm"
    if unit == "ticks":
        return f"{level:g}"
    if unit == "s":
        return "to end" if level >= KNEE_LOST_WHOLE_S else f"{level:g} s"
    return f"{level:g}"


def analyse_knee(df, out: Path, stem: str = "tactile_knee") -> str:
    """The knee study's table (``tactile_knee_table.csv``, Markdown) and figure
    (``tactile_knee.png``/``.svg``): per kind, the slip probability of the completed runs
    with its 95 % Wilson interval as error bars (drawn at 0 too), the failed runs' and the
    breakdown's (slip or failed) probabilities beside it, the knee marked; after the
    table, Theorem 2's line over the completed runs (as every study's)."""
    from .figures import _md, _plt, _save

    t = knee_table(df)
    out = Path(out)
    t.to_csv(out / f"{stem}_table.csv", index=False)
    hands = sorted(df["p_hand"].dropna().unique()) if "p_hand" in df else []
    kinds = [k for k in KIND_ORDER if k in set(t["kind"])] + \
        [k for k in dict.fromkeys(t["kind"]) if k not in KIND_ORDER]
    plt = _plt()
    fig, axs = plt.subplots(1, max(1, len(kinds)), figsize=(3.3 * max(1, len(kinds)), 4.2),
                            sharey=True, squeeze=False)
    for ax, kind in zip(axs[0], kinds):
        g = t[t["kind"] == kind].reset_index(drop=True)
        x = np.arange(len(g))
        for dx, (p, lo, hi, label, c, m) in zip((-0.12, 0.0, 0.12), (
                ("p", "ci_lo", "ci_hi", "P(slip | completed)", "C0", "o"),
                ("p_fail", "fail_ci_lo", "fail_ci_hi", "P(failed run)", "C3", "x"),
                ("p_break", "break_ci_lo", "break_ci_hi", "P(slip or failed)", "C2", "s"))):
            y = g[p].to_numpy(float)
            ax.errorbar(x + dx, y, yerr=[y - g[lo].to_numpy(float), g[hi].to_numpy(float) - y],
                        fmt=m, color=c, capsize=3, ms=4, lw=1, label=label)
        for col, c, ls in (("knee", "C0", "--"), ("knee_break", "C2", ":")):
            k = g.index[g[col]]
            if len(k):
                ax.axvline(k[0], color=c, ls=ls, lw=1.0, alpha=0.5, zorder=0)
                ax.annotate("knee" if col == "knee" else "knee (slip or failed)",
                            (k[0], 1.02 if col == "knee" else 0.92), color=c, fontsize=7,
                            ha="center")
        ax.set_xticks(x, [_fmt_level(v, u) for v, u in zip(g["level"], g["unit"])],
                      rotation=60, fontsize=7)
        ax.set_xlim(-0.5, len(g) - 0.5)
        ax.set_ylim(-0.05, 1.1)
        ax.set_title(kind, fontsize=9)
        ax.grid(True, alpha=0.3)
    axs[0][0].set_ylabel("probability (95 % Wilson interval)")
    handles, labels = axs[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=3)
    seeds = int(t["runs"].max()) if len(t) else 0
    fig.suptitle(f"Tactile errors to the breaking point: {', '.join(hands)}, proposed law, "
                 f"ε = {KNEE_EPSILON:g} (bonded), up to {seeds} runs per level", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    _save(fig, out, stem)
    plt.close(fig)
    lines = [f"knees ({', '.join(hands)}): " + "; ".join(
        f"{k}: slip {_fmt_level(a, t[t['kind'] == k]['unit'].iloc[0]) if a is not None else 'none'}"
        f", slip or failed {_fmt_level(b, t[t['kind'] == k]['unit'].iloc[0]) if b is not None else 'none'}"
        for k, (a, b) in knees(t).items()), "", ""]
    cols = [c for c in t.columns if c not in ("fail_ci_lo", "fail_ci_hi")]
    from .theorem2 import theorem2_line

    return "\n".join(lines) + _md(t, cols, {
        "p": ".3f", "ci_lo": ".3f", "ci_hi": ".3f", "p_fail": ".3f", "p_break": ".3f",
        "break_ci_lo": ".3f", "break_ci_hi": ".3f", "final_e_p_median_m": ".3g",
        "final_e_o_median_rad": ".3g", "max_beta_median": ".3g", "level": "g",
        "eps0_median": ".3f"}) + "\n\n" + theorem2_line(df)


KNEE_STUDIES = {"tactile-knee-paper": knee_paper, "tactile-knee-allegro": knee_allegro}
KNEE_ANALYSES = {"tactile-knee-paper": analyse_knee, "tactile-knee-allegro": analyse_knee}
