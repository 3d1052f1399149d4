"""The built-in campaigns: ``smoke``, ``throughput`` and the four studies
(``readings``, ``ts-sweep``, ``tactile``, ``torque``), each in a full size and a
``small`` size (the main job's), with its analysis: a Markdown table and a figure.

The criteria each analysis applies are stated in docs/studies.md and in the
docstrings below; they were fixed before the campaigns ran.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .run import SLIP_TOLERANCE
from .tactile import KNEE_ANALYSES, KNEE_STUDIES
from . import unknowns
from .theorem2 import T2_LISTED, _no_slip, _num, theorem2_line, theorem2_summary  # noqa: F401
from .unknowns import laws_grid
from .tactile import wilson as _wilson
from .figures import (_md, _plt, SVG_METADATA, FAILED_COLOUR, FAILED_STEP, SERIES_COLOURS, SERIES_MARKERS, _marker, LOG_FLOOR_S, _failed_strip, _save, _legend_panel, _eps_axis, _series, _failed_marks)  # noqa: F401 (the studies' helpers)

EPS_GRID = [0.3, 0.45, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 3.0]
PAPER_EPS = 0.3
# Fig. 7b: gfo exceeds μ "as the step acts, and between t = 0.29 s and t = 2.61 s"
FIG7B_WINDOW = (0.29, 2.61)
FIG7B_SLACK_S = 0.5  # an exceedance up to 0.5 s after 2.61 s still counts as "in the window"
# RK4 substeps per plant sample period (3 ms) in the studies that run the bonded plant
# near the limits of the sampled loop (light hands, long T_s, the torque box). The
# paper-sim scenario's own one substep per 3 ms is converged for the paper's hand (2 s of
# the proposed law: torques within 1.5e-8 of 16 substeps, relative) but a loop near its
# stability bound amplifies the plant's integration error: at mass scale 2 one substep
# is 3.8e-4 off, four are 1.0e-6 (plant/tests/closed_loop_consistency.rs).
STUDY_SUBSTEPS = 4
# The tangent-axis rotations of study (a) besides 0: 15°, 30°, 45° (the pyramid's
# symmetry makes 45° the largest distinct one).
ROTATIONS_RAD = [math.pi / 12, math.pi / 6, math.pi / 4]


def smoke(small=False):
    return {"name": "smoke", "description": "about 20 short runs: the machinery end to end",
            "seed": 1, "replicates": 2,
            "base": {"t_end": 0.3},
            "grid": [{"law": ["centroid", "gfo"]},
                     {"epsilon": [0.3, 0.6, 1.0, 1.5], "tactile_noise_m": [0.0, 0.002]}]}


def throughput(small=False):
    """≥ 2000 short runs (0.03 s, 11 ticks each: mostly the per-run cost of loading and initialising the two FMUs), a seeded random sample over ε and
    the tactile errors: the scaling figure (1 and 2 workers)."""
    return {"name": "throughput" + ("-small" if small else ""),
            "description": "short runs, random sample: runs/s on 1 and 2 workers",
            "seed": 7, "samples": 40 if small else 2000,
            "base": {"t_end": 0.03},
            "random": {"epsilon": {"uniform": [0.3, 3.0]},
                       "tactile_noise_m": {"uniform": [0.0, 0.005]},
                       "tactile_dropout": {"uniform": [0.0, 0.3]}}}


def readings(small=False):
    """(a) the readings of the paper's unknowns, each with the three laws (the
    proposed one over ε): gravity on/off x the hand's mass scale x the friction model
    (pyramid, exact cone), and the pyramid's tangent axes rotated about the normal
    (15°, 30°, 45°; 0° is the first block) at mass scale 10."""
    if small:
        readings_grid = {"gravity_on": [True, False], "hand_mass_scale": [10.0]}
        eps = [0.3, 1.5]
        cones = ["pyramid"]
        rotated = {"gravity_on": [False], "hand_mass_scale": [10.0],
                   "friction_cone": ["pyramid"], "tangent_rotation": [math.pi / 4]}
    else:
        readings_grid = {"gravity_on": [True, False],
                         "hand_mass_scale": [1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0]}
        eps = EPS_GRID
        cones = ["pyramid", "exact"]
        rotated = {"gravity_on": [True, False], "hand_mass_scale": [10.0],
                   "friction_cone": ["pyramid"], "tangent_rotation": ROTATIONS_RAD}
    g = dict(readings_grid, friction_cone=cones)
    return {"name": "readings" + ("-small" if small else ""),
            "description": "readings of the paper's unknowns x laws x epsilon, 15 s, bonded",
            "seed": 11, "base": {"t_end": 15.0, "substeps": STUDY_SUBSTEPS},
            "grid": laws_grid(g, eps) + laws_grid(rotated, eps)}


MASS_FINE = [2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0]
READINGS_FE_MASSES = [1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0]


def mass_fine(small=False):
    """(f) the hand's mass scale between 2 and 3 in steps of 0.1, gravity on and off,
    pyramid at 0°, the three laws (the proposed one over the ε grid), 15 s, bonded:
    study (a)'s criteria where its readings change most."""
    masses = [2.0, 3.0] if small else MASS_FINE
    eps = [0.3, 1.5] if small else EPS_GRID
    g = {"gravity_on": [True, False], "hand_mass_scale": masses, "friction_cone": ["pyramid"]}
    return {"name": "mass-fine" + ("-small" if small else ""),
            "description": "mass scale 2-3 in steps of 0.1 x laws x epsilon, 15 s, bonded",
            "seed": 37, "base": {"t_end": 15.0, "substeps": STUDY_SUBSTEPS},
            "grid": laws_grid(g, eps)}


def readings_fe(small=False):
    """(g) study (a)'s readings with real slip (friction_enforced = true: compliant
    contacts with a Coulomb cap), gravity on and off x the mass scale, pyramid at 0°,
    the three laws (the proposed one over the ε grid), 15 s, the scenario's own
    compliant substeps."""
    masses = [10.0] if small else READINGS_FE_MASSES
    eps = [0.3, 1.5] if small else EPS_GRID
    g = {"gravity_on": [True, False], "hand_mass_scale": masses, "friction_cone": ["pyramid"]}
    return {"name": "readings-fe" + ("-small" if small else ""),
            "description": "the readings with real slip x laws x epsilon, 15 s, friction enforced",
            "seed": 41, "base": {"t_end": 15.0, "friction_enforced": True},
            "grid": laws_grid(g, eps)}


def ts_sweep(small=False):
    ts = [0.001, 0.003, 0.006, 0.01] if small else \
        [0.0005, 0.001, 0.002, 0.003, 0.004, 0.005, 0.00525, 0.0055, 0.00575, 0.006, 0.007,
         0.008, 0.009, 0.010]
    return {"name": "ts-sweep" + ("-small" if small else ""),
            "description": "sampling time sweep of the proposed law, 15 s, bonded",
            "seed": 13, "base": {"t_end": 15.0, "law": "proposed", "substeps": STUDY_SUBSTEPS},
            "grid": {"sample_period": ts, "epsilon": [1.5] if small else [0.3, 1.5]}}


def tactile(small=False, epsilon=1.5, name="tactile"):
    """(c) contact-location noise / bias (0–5 mm) and dropouts, ≥ 200 seeds per level."""
    seeds = 10 if small else 200
    noise = [0.0, 0.001, 0.005] if small else [0.0, 0.0005, 0.001, 0.002, 0.005]
    bias = [0.005] if small else [0.001, 0.002, 0.005]
    drop = [0.3] if small else [0.1, 0.3, 0.6]
    return {"name": name + ("-small" if small else ""),
            "description": "tactile errors: slip probability and final error over seeds",
            "seed": 17, "replicates": seeds,
            "base": {"t_end": 1.0 if small else 2.0, "law": "proposed", "epsilon": epsilon},
            "grid": [{"tactile_noise_m": noise},
                     {"tactile_bias_m": bias},
                     {"tactile_dropout": drop}]}


def tactile_boundary(small=False):
    """(c) again at ε = 1.25, the smallest ε of study (a)'s grid for which Fig. 7c
    holds in the current reading (gravity on, mass scale 10, pyramid): a follow-up
    added after study (a) ran, not a replacement of (c)'s fixed ε = 1.5."""
    return tactile(small, epsilon=1.25, name="tactile-boundary")


ALLEGRO_TAU_MAX_NM = 0.7  # the real hand's spec-sheet joint torque limit


def torque(small=False):
    """(d) ε against the torque box (18) with the real Allegro's 0.7 N m (and the
    drivers' 1 N m clamp, and 10x for the 10x hand's lengths), 15 s, bonded."""
    eps = [0.3, 1.5, 3.0] if small else [0.1, 0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 5.0]
    lim = [0.7, 7.0] if small else [0.7, 1.0, 7.0]
    real = [0.7] if small else [0.7, 1.0]
    # the real hand's range reaches past 5 N (0.43 N m at 5 N): its upper end
    real_eps = eps if small else eps + [7.0, 10.0, 15.0, 20.0]
    return {"name": "torque" + ("-small" if small else ""),
            "description": "epsilon x torque limit: no slip and inside (18)",
            "seed": 19, "base": {"t_end": 5.0 if small else 15.0, "law": "proposed",
                                 "substeps": STUDY_SUBSTEPS},
            "grid": [{"tau_limit": lim, "epsilon": eps},
                     {"hand": ["allegro"], "tau_limit": real, "epsilon": real_eps}]}


def palm_frames(small=False):
    """(h) the palm frames of the seeded search x the tangent-axis rule (unknowns.py)."""
    return unknowns.palm_frames_study(EPS_GRID, STUDY_SUBSTEPS, small)


def object_offset(small=False):
    """(i) the object's offset from the grasp along ρ_y and ρ_z (unknowns.py)."""
    return unknowns.object_offset_study(EPS_GRID, STUDY_SUBSTEPS, small)


STUDIES = {"smoke": smoke, "throughput": throughput, "readings": readings,
           "ts-sweep": ts_sweep, "tactile": tactile, "tactile-boundary": tactile_boundary,
           "torque": torque, "mass-fine": mass_fine, "readings-fe": readings_fe,
           "palm-frames": palm_frames, "object-offset": object_offset, **KNEE_STUDIES}


# -- analyses --------------------------------------------------------------------------------


def _flag(df, col):
    """A boolean column of ok rows (False where the run failed or the column is missing)."""
    if col not in df:
        return df["ok"] & False
    return df["ok"].astype(bool) & df[col].fillna(False).astype(bool)


def _law(df):
    return df["p_law"].replace({"conventional-centroid": "centroid", "conventional-gfo": "gfo"})


def _max_c(r, m):
    return float(np.nanmax([float(r[f"{m}_c{i}"]) for i in (1, 2, 3)]))


def analyse_readings(df, out: Path, stem: str = "readings") -> str:
    """Per reading: Fig. 6 (proposed ε = 0.3 errors converge), 7a (centroid β > μ (1 + δ)
    at contacts 1 and 2), 7b (gfo above μ (1 + δ) after the step; window: first exceedance
    at the step, t ≤ 0.01 s, and none after 2.61 s + 0.5 s; its last time above 1.01 μ
    beside it), 7c (proposed ε = 0.3: no contact above μ (1 + δ) nor in tension for the
    whole run), smallest ε of the grid from which on (it and every larger grid value) 7c
    holds; eps0 beside ε; then the laws' rows with the graded over-μ times."""
    df = _readings_frame(df)
    t, lt = readings_rows(df, READINGS_KEYS)
    t.to_csv(out / f"{stem}_table.csv", index=False)
    lt.to_csv(out / f"{stem}_laws_table.csv", index=False)
    _readings_figure(df, out, stem)
    return _readings_text(df, t, lt, list(READINGS_KEYS.values()))


#: study (a)'s groups: column -> name in the tables
READINGS_KEYS = {"p_gravity_on": "gravity", "p_hand_mass_scale": "mass_scale",
                 "p_friction_cone": "cone", "rotation_deg": "rotation_deg"}


def _readings_frame(df):
    df = df.copy()
    df["law"] = _law(df)
    df["rotation_deg"] = np.round(np.degrees(df["p_tangent_rotation"].astype(float)), 6)
    df["no_slip"] = _no_slip(df)
    return df


def readings_rows(df, keys: dict):
    """Study (a)'s verdicts per group of ``keys`` (column -> name): the table of the
    claims and the laws' rows (``df`` from :func:`_readings_frame`)."""
    import pandas as pd
    names = list(keys.values())
    keys = list(keys)
    rows, law_rows = [], []
    for key, g in df.groupby(keys, dropna=False):
        rec = dict(zip(names, key))
        prop = g[g["law"] == "proposed"].sort_values("p_epsilon")
        cen, gfo = g[g["law"] == "centroid"], g[g["law"] == "gfo"]
        p03 = prop[np.isclose(prop["p_epsilon"].astype(float), PAPER_EPS)]

        def ok1(x):
            return len(x) == 1 and bool(x["ok"].iloc[0])
        rec["fig6"] = bool(p03["converged"].iloc[0]) if ok1(p03) else "run failed"
        if ok1(cen):
            c = cen.iloc[0]
            lim = c["mu"] * (1 + SLIP_TOLERANCE)
            rec["fig7a"] = bool(c["max_beta_c1"] > lim and c["max_beta_c2"] > lim)
        else:
            rec["fig7a"] = "run failed"
        if ok1(gfo):
            r = gfo.iloc[0]
            above = r["time_above_mu_any"] > 0
            rec["fig7b"] = bool(above)
            rec["fig7b_window"] = bool(above and r["first_above_mu_any"] <= 0.01
                                       and r["last_above_mu_any"] <= FIG7B_WINDOW[1] + FIG7B_SLACK_S)
            rec["gfo_above_mu_s"] = float(r["time_above_mu_any"])
            rec["gfo_last_above_s"] = float(r["last_above_mu_any"])
            rec["gfo_last_above_1pct_s"] = float(r["last_above_mu_1pct_any"])
        else:
            rec["fig7b"] = rec["fig7b_window"] = "run failed"
            rec["gfo_above_mu_s"] = rec["gfo_last_above_s"] = float("nan")
            rec["gfo_last_above_1pct_s"] = float("nan")
        holds = {float(r["p_epsilon"]): bool(r["no_slip"]) for _, r in prop.iterrows()}
        rec["fig7c"] = holds.get(PAPER_EPS, "run failed") if ok1(p03) else "run failed"
        rec["prop03_above_mu_s"] = float(p03["time_above_mu_any"].iloc[0]) if ok1(p03) else float("nan")
        rec["prop03_eps0"] = float(p03["eps0"].iloc[0]) if ok1(p03) else float("nan")
        eps_sorted = sorted(holds)
        smallest = float("nan")
        for i, e in enumerate(eps_sorted):
            if all(holds[x] for x in eps_sorted[i:]):
                smallest = e
                break
        rec["smallest_eps_7c"] = smallest
        okp = prop[prop["ok"].astype(bool)]
        e0 = okp["eps0"].astype(float) if len(okp) else pd.Series(dtype=float)
        rec["eps0_max"] = float(e0.max()) if len(e0) else float("nan")
        cov = okp[np.isfinite(e0) & (okp["p_epsilon"].astype(float) >= e0)]
        rec["t2_covered"] = len(cov)
        rec["t2_slipped"] = int((~cov["no_slip"]).sum())
        rec["failed_runs"] = int((~g["ok"].astype(bool)).sum())
        rows.append(rec)
        for law, sub in (("centroid", cen), ("gfo", gfo), ("proposed 0.3", p03)):
            lr = dict(zip(names, key), law=law)
            if ok1(sub):
                r = sub.iloc[0]
                lr.update({"eps_used": float(r["epsilon_used"]), "eps0": float(r["eps0"]),
                           "above_mu_s": float(r["time_above_mu_any"]),
                           "raw_s": float(r["time_above_mu_raw_any"]),
                           "gt_0.1pct_s": float(r["time_above_mu_0p1pct_any"]),
                           "gt_1pct_s": float(r["time_above_mu_1pct_any"]),
                           "gt_5pct_s": float(r["time_above_mu_5pct_any"]),
                           "tension_s": float(r["tension_time_any"]),
                           "max_excess": _max_c(r, "max_excess"), "stable": bool(r["stable"])})
            else:
                lr.update({"eps_used": float("nan"), "eps0": float("nan"), "above_mu_s": "run failed"})
            law_rows.append(lr)
    return pd.DataFrame(rows), pd.DataFrame(law_rows)


def _readings_text(df, t, lt, names) -> str:
    cols = names + ["fig6", "fig7a", "fig7b", "fig7b_window",
            "gfo_above_mu_s", "gfo_last_above_s", "gfo_last_above_1pct_s", "fig7c",
            "prop03_above_mu_s", "prop03_eps0", "smallest_eps_7c", "eps0_max", "t2_covered",
            "t2_slipped", "failed_runs"]
    f3 = {c: ".3f" for c in ("gfo_above_mu_s", "gfo_last_above_s", "gfo_last_above_1pct_s",
                             "prop03_above_mu_s", "prop03_eps0", "eps0_max")}
    lcols = [c for c in names + ["law", "eps_used", "eps0",
                         "above_mu_s", "raw_s", "gt_0.1pct_s", "gt_1pct_s", "gt_5pct_s",
                         "tension_s", "max_excess", "stable"] if c in lt]
    lf = {c: ".3f" for c in ("eps0", "above_mu_s", "raw_s", "gt_0.1pct_s", "gt_1pct_s",
                             "gt_5pct_s", "tension_s")}
    lf.update(eps_used="g", max_excess=".3g")
    return (_md(t, cols, dict(f3, smallest_eps_7c="g")) + "\n\n" + theorem2_line(df)
            + "\n\nThe laws' rows (centroid, gfo, proposed ε = 0.3): time above μ (1 + δ) or in "
            "tension (above_mu_s), with no tolerance (raw_s), above 1.001 μ, 1.01 μ, 1.05 μ, in "
            "tension, and max β − μ over the contacts:\n\n" + _md(lt, lcols, lf))


def _readings_figure(df, out, stem):
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    # colour: the mass scale; line: solid pyramid, dashed exact cone, dotted rotated
    # pyramid; markers: the pyramid's rotation (o 0°, s 15°, ^ 30°, D 45°)
    scales = sorted(df["p_hand_mass_scale"].dropna().astype(float).unique())
    colour = {m: SERIES_COLOURS[i % len(SERIES_COLOURS)] for i, m in enumerate(scales)}
    markers = {0.0: "o", 15.0: "s", 30.0: "^", 45.0: "D"}
    for ax, grav in zip(axs, [True, False]):
        sub = df[(df["law"] == "proposed") & (df["p_gravity_on"] == grav)]
        for (ms, cone, rot), g in sub.groupby(["p_hand_mass_scale", "p_friction_cone",
                                               "rotation_deg"], dropna=False):
            g = g.sort_values("p_epsilon")
            ls = "--" if cone != "pyramid" else (":" if rot else "-")
            label = f"mass x{ms:g}, {cone}" + (f" {rot:g}°" if rot else "")
            # the pyramid's open markers are larger than the exact cone's filled ones, so
            # that coinciding series stay visible
            pyr = cone == "pyramid"
            _series(ax, g["p_epsilon"], _num(g, "time_above_mu_any") + LOG_FLOOR_S, g["ok"],
                    ls=ls, marker=markers.get(float(rot), "v"), ms=7 if pyr else 3.5,
                    mfc="none" if pyr else None, color=colour.get(float(ms), "0.3"), label=label)
        _eps_axis(ax, df["p_epsilon"].dropna())
        ax.set_yscale("log")
        ax.set_xlabel("ε [N]")
        ax.set_title("gravity on (current reading)" if grav else "no gravity (Table I literal)")
        ax.axvline(PAPER_EPS, color="0.4", lw=0.8, ls=":", label=f"paper's ε = {PAPER_EPS:g}")
        ax.grid(True, which="both", alpha=0.3)
    axs[0].set_ylabel("time above μ(1+δ) or in tension, any contact [s]\n(+1 ms so that 0 shows)")
    _legend_panel(fig, axs)
    study = "(f)" if stem.startswith("mass_fine") else "(a)"
    fig.suptitle(f"Study {study}: proposed law, time outside the friction cone vs ε (15 s, bonded)")
    fig.tight_layout()
    _save(fig, out, stem)
    plt.close(fig)


def analyse_ts(df, out: Path, stem: str = "ts_sweep") -> str:
    """Per T_s: no slip (no valid contact above μ (1 + δ) nor in tension, whole run),
    stable (ok, every signal but β finite, contacts valid at the end, the task error's
    largest value over the last quarter within that of the three quarters before, or
    1 mm / 0.01 rad;
    β = +inf in tension is not instability), converged (stricter, separate: final error
    ≤ 5 % of peak, not growing over the last second); eps0 beside ε."""
    import pandas as pd
    df = df.sort_values(["p_epsilon", "p_sample_period"]).copy()
    df["Ts_ms"] = df["p_sample_period"].astype(float) * 1e3
    if not np.isfinite(df["Ts_ms"]).any():
        raise ValueError("no run sets sample_period: not a T_s sweep")
    df["no_slip"] = _no_slip(df)
    df["stable"] = _flag(df, "stable")
    df["converged"] = _flag(df, "converged")
    t = df[["p_epsilon", "Ts_ms", "ok", "no_slip", "stable", "converged", "eps0",
            "time_above_mu_any", "tension_time_any", "final_position_error_m",
            "final_orientation_error_rad", "peak_position_error_m", "solver_nonzero_ticks",
            "error"]].rename(columns={"p_epsilon": "epsilon"})
    t.to_csv(out / f"{stem}_table.csv", index=False)
    _ts_figure(df, out, stem)
    summ = []
    for e, g in df.groupby("p_epsilon"):
        g = g.sort_values("Ts_ms")
        slip = g[~g["no_slip"]]["Ts_ms"]
        unst = g[~g["stable"]]["Ts_ms"]
        summ.append({"epsilon": e,
                     "largest T_s, no slip at it and below [ms]": _largest_prefix(g, "no_slip"),
                     "first T_s with slip [ms]": slip.min() if len(slip) else float("nan"),
                     "largest T_s, stable at it and below [ms]": _largest_prefix(g, "stable"),
                     "first T_s not stable [ms]": unst.min() if len(unst) else float("nan")})
    s = pd.DataFrame(summ)
    return (_md(s, list(s.columns)) + "\n\n" + theorem2_line(df) + "\n\n"
            + _md(t.drop(columns=["error"]), [c for c in t.columns if c != "error"],
                  {"eps0": ".3f", "time_above_mu_any": ".3f", "tension_time_any": ".3f",
                   "final_position_error_m": ".3g", "final_orientation_error_rad": ".3g",
                   "peak_position_error_m": ".3g"}))


def _ts_figure(df, out, stem):
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.4))
    for j, (e, g) in enumerate(df.groupby("p_epsilon")):
        col = SERIES_COLOURS[j % len(SERIES_COLOURS)]  # colour = ε, nothing else
        ok = g["ok"].astype(bool)
        ms = max(8 - 2.5 * j, 3.5)  # coinciding series: a large marker around a smaller one
        _series(axs[0], g["Ts_ms"], _num(g, "time_above_mu_any") + LOG_FLOOR_S, ok, marker="o",
                ms=ms, mfc="none", mew=1.4, color=col, label=f"ε = {e:g}")
        _series(axs[1], g["Ts_ms"], _num(g, "final_position_error_m"), ok, marker="o", ms=ms,
                color=col, label=f"ε = {e:g}")
        _series(axs[1], g["Ts_ms"], _num(g, "final_orientation_error_rad"), ok, marker="s",
                ms=ms, ls="--", color=col, mfc="none", label=f"_ε = {e:g} e_o",
                mark_failed=False)  # the e_p series of the same runs marks them
        bad = g[ok & ~g["stable"]]
        if len(bad):
            import matplotlib.transforms as mtransforms
            tr = mtransforms.blended_transform_factory(axs[1].transData, axs[1].transAxes)
            axs[1].plot(bad["Ts_ms"], np.ones(len(bad)), ls="none", marker="v", ms=8,
                        color=col, mec="k", transform=tr, clip_on=False,
                        label=f"not stable, ε = {e:g} (▼ at the top edge)")
    axs[1].plot([], [], "k-o", label="final ‖e_p‖ [m] (solid, filled)")
    axs[1].plot([], [], "k--s", mfc="none", label="final ‖e_o‖ [rad] (dashed, open)")
    axs[0].set_yscale("log")
    axs[0].set_xlabel("T_s [ms]")
    axs[0].set_ylabel("time above μ(1+δ) or in tension [s]\n(+1 ms so that 0 shows)")
    axs[1].set_yscale("log")
    axs[1].set_xlabel("T_s [ms]")
    axs[1].set_ylabel("final error [m] or [rad] (log)")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
    _legend_panel(fig, axs)
    fig.suptitle("Study (b): sampling time sweep, proposed law (15 s, bonded)")
    fig.tight_layout()
    _save(fig, out, stem)
    plt.close(fig)


def _largest_prefix(g, col):
    best = float("nan")
    for _, r in g.iterrows():
        if not r[col]:
            break
        best = r["Ts_ms"]
    return best


def _level(r):
    if r["p_tactile_bias_m"] and float(r["p_tactile_bias_m"]) > 0:
        return "bias", float(r["p_tactile_bias_m"]) * 1e3
    if r["p_tactile_dropout"] and float(r["p_tactile_dropout"]) > 0:
        return "dropout", float(r["p_tactile_dropout"])
    return "noise", float(r["p_tactile_noise_m"]) * 1e3


def analyse_tactile(df, out: Path, stem: str = "tactile") -> str:
    """Per level: slip probability (fraction of seeds with a valid contact above μ (1 + δ)
    or in tension at some tick) with a 95 % Wilson interval, final errors (median, 95th
    percentile), eps0 (median), failed runs."""
    import pandas as pd
    df = df.copy()
    lv = df.apply(_level, axis=1, result_type="expand")
    df["kind"], df["level"] = lv[0], lv[1]
    rows = []
    for (k, l), g in df.groupby(["kind", "level"]):
        okg = g[g["ok"].astype(bool)]
        n = len(okg)
        s = int(okg["slipped"].astype(bool).sum())
        lo, hi = _wilson(s, n)
        rows.append({"kind": k, "level": l, "unit": {"noise": "mm σ", "bias": "mm", "dropout": "p"}[k],
                     "runs": len(g), "failed": int((~g["ok"].astype(bool)).sum()),
                     "slip_prob": s / n if n else float("nan"),
                     "ci95_lo": lo, "ci95_hi": hi,
                     "final_e_p_median_m": float(okg["final_position_error_m"].median()),
                     "final_e_p_p95_m": float(okg["final_position_error_m"].quantile(0.95)),
                     "final_e_o_median_rad": float(okg["final_orientation_error_rad"].median()),
                     "max_beta_median": float(okg[["max_beta_c1", "max_beta_c2", "max_beta_c3"]].max(axis=1).median()),
                     "eps0_median": float(okg["eps0"].astype(float).median()),
                     "solver_nonzero_ticks_mean": float(okg["solver_nonzero_ticks"].mean())})
    t = pd.DataFrame(rows)
    t.to_csv(out / f"{stem}_table.csv", index=False)
    _tactile_figure(df, t, out, stem)
    return _md(t, list(t.columns), {"slip_prob": ".3f", "ci95_lo": ".3f", "ci95_hi": ".3f",
                                    "final_e_p_median_m": ".3g", "final_e_p_p95_m": ".3g",
                                    "final_e_o_median_rad": ".3g", "max_beta_median": ".3g",
                                    "eps0_median": ".3f",
                                    "solver_nonzero_ticks_mean": ".1f"}) + "\n\n" + theorem2_line(df)


def _tactile_figure(df, t, out, stem):
    import pandas as pd
    plt = _plt()
    fig, axs = plt.subplots(2, 3, figsize=(13, 6.4), sharex="col")
    for j, k in enumerate(["noise", "bias", "dropout"]):
        ax, ax2 = axs[0, j], axs[1, j]
        base = t[(t["kind"] == "noise") & (t["level"] == 0)]
        sub = pd.concat([base.assign(kind=k), t[t["kind"] == k]]).drop_duplicates("level")
        sub = sub.sort_values("level")
        x = sub["level"].to_numpy(float)
        p, lo, hi = (sub[c].to_numpy(float) for c in ("slip_prob", "ci95_lo", "ci95_hi"))
        ax.fill_between(x, lo, hi, color=SERIES_COLOURS[0], alpha=0.2, lw=0,
                        label="95 % Wilson interval (band and bars)")
        ax.errorbar(x, p, yerr=[p - lo, hi - p], marker="o", capsize=5, capthick=1.5,
                    elinewidth=2, color=SERIES_COLOURS[0], label="P(slip) over the seeds")
        if np.isfinite(hi).any():
            zero = np.nan_to_num(p, nan=1.0) == 0
            what = (f"P(slip) = 0 at every level; 95 % upper bound {np.nanmin(hi):.2g}–{np.nanmax(hi):.2g}"
                    if zero.all() else
                    f"P(slip) {np.nanmin(p):.2g}–{np.nanmax(p):.2g}; 95 % bounds "
                    f"{np.nanmin(lo):.2g}–{np.nanmax(hi):.2g}")
            ax.text(0.02, 0.96, what, transform=ax.transAxes, fontsize=7.5, va="top")
        # the axis from 0 up to a little above the largest upper bound (at most 1): an
        # interval near 0 stays visible; the scale is in the label
        top = min(1.0, max(0.05, 1.3 * float(np.nanmax(hi)))) if np.isfinite(hi).any() else 1.0
        ax.set_ylim(-0.04 * top, top)
        ax.set_ylabel(f"slip probability (axis 0–{top:.2g})")
        ax.grid(True, alpha=0.3)
        ax.set_title(k)
        for _, r in sub[sub["failed"] > 0].iterrows():
            ax.annotate(f"{int(r['failed'])} failed", (r["level"], 1.0), fontsize=7,
                        ha="center", va="bottom")
        med = sub["final_e_p_median_m"].to_numpy(float) * 1e3
        ax2.plot(x, med, "s-", color=SERIES_COLOURS[1], label="median final ‖e_p‖ over the seeds")
        ax2.set_ylim(0, max(np.nanmax(med) * 1.15, 1e-6) if np.isfinite(med).any() else 1.0)
        if np.isfinite(med).any() and np.nanmin(med) > 0:
            rel = (np.nanmax(med) - np.nanmin(med)) / np.nanmin(med)
            ax2.text(0.02, 0.05, f"range {np.nanmin(med):.3g}–{np.nanmax(med):.3g} mm "
                     f"(+{100 * rel:.1f} %)", transform=ax2.transAxes, fontsize=8)
        ax2.set_ylabel("median final ‖e_p‖ [mm] (from 0)")
        ax2.set_xlabel({"noise": "noise σ [mm]", "bias": "bias [mm]", "dropout": "dropout probability"}[k])
        ax2.grid(True, alpha=0.3)
    _legend_panel(fig, axs, where="below", ncol=3)
    eps = ", ".join(f"{e:g}" for e in sorted(df["p_epsilon"].dropna().astype(float).unique()))
    fig.suptitle(f"Study (c): tactile errors, proposed law ε = {eps} (bonded); seeds per level in the table")
    fig.tight_layout()
    _save(fig, out, stem)
    plt.close(fig)




def analyse_torque(df, out: Path, stem: str = "torque") -> str:
    """Per torque limit and ε: no slip (no valid contact above μ (1 + δ) nor in tension)
    and inside (18) with the full ε (every tick solver status 0: the QP held (14), (17),
    (18); status 2 = ε had to be reduced, ≥ 10 = the box could not hold). The ε range:
    grid values where both hold. eps0 beside ε."""
    import pandas as pd
    df = df.sort_values(["p_hand", "p_tau_limit", "p_epsilon"]).copy()
    df["no_slip"] = _no_slip(df)
    df["inside_18"] = df["ok"].astype(bool) & (_num(df, "solver_nonzero_ticks") == 0)
    t = df[["p_hand", "p_tau_limit", "p_epsilon", "eps0", "ok", "no_slip", "inside_18",
            "time_above_mu_any", "tension_time_any", "max_abs_tau_Nm", "solver_fallback_ticks",
            "solver_failed_ticks", "solver_status_hist", "final_position_error_m",
            "object_displacement_m"]].rename(
        columns={"p_hand": "hand", "p_tau_limit": "tau_limit_Nm", "p_epsilon": "epsilon"})
    t.to_csv(out / f"{stem}_table.csv", index=False)
    summ = []
    for (hand, lim), g in df.groupby(["p_hand", "p_tau_limit"]):
        both = g[g["no_slip"] & g["inside_18"]]["p_epsilon"]
        summ.append({"hand": hand, "tau_limit_Nm": lim, "ε with no slip and inside (18)":
                     ", ".join(f"{e:g}" for e in both) or "none"})
    _torque_figure(df, out, stem)
    s = pd.DataFrame(summ)
    return (_md(s, list(s.columns)) + "\n\n" + theorem2_line(df) + "\n\n"
            + _md(t, list(t.columns), {"eps0": ".3f", "time_above_mu_any": ".3f",
                                       "tension_time_any": ".3f", "max_abs_tau_Nm": ".3g",
                                       "final_position_error_m": ".3g",
                                       "object_displacement_m": ".3g"}))


def _torque_figure(df, out, stem):
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.4))
    for j, ((hand, lim), g) in enumerate(df.groupby(["p_hand", "p_tau_limit"])):
        label = f"{hand}, |τ| ≤ {lim:g} N m"
        ls = "-" if hand == "paper-10x" else "--"
        col = SERIES_COLOURS[j % len(SERIES_COLOURS)]
        ok = g["ok"].astype(bool)
        _series(axs[0], g["p_epsilon"], _num(g, "time_above_mu_any") + LOG_FLOOR_S, ok,
                ls=ls, color=col, label=label, **_marker(j))
        _series(axs[1], g["p_epsilon"], _num(g, "solver_nonzero_ticks") / _num(g, "n_ticks"), ok,
                ls=ls, color=col, label=label, **_marker(j))
    axs[0].set_yscale("log")
    axs[0].set_ylabel("time above μ(1+δ) or in tension [s]\n(+1 ms so that 0 shows)")
    axs[1].set_ylabel("share of ticks with solver status ≠ 0")
    axs[1].set_ylim(-0.02, 1.02)
    for ax in axs:
        _eps_axis(ax, df["p_epsilon"].dropna())
        ax.set_xlabel("ε [N]")
        ax.grid(True, which="both", alpha=0.3)
    _legend_panel(fig, axs)
    fig.suptitle("Study (d): ε against the torque box (18), proposed law (bonded)")
    fig.tight_layout()
    _save(fig, out, stem)
    plt.close(fig)


def analyse_generic(df, out: Path, stem: str = "generic") -> str:
    cols = [c for c in ["run_id", "ok", "p_law", "p_epsilon", "p_tactile_noise_m", "time_above_mu_any",
                        "final_position_error_m", "wall_s", "error"] if c in df.columns]
    return _md(df.head(40), cols, {"time_above_mu_any": ".3f", "final_position_error_m": ".3g",
                                   "wall_s": ".3f"})


def analyse_readings_fe(df, out: Path, stem: str = "readings_fe") -> str:
    """Study (g), real slip: per reading, whether the centroid law and gfo slip (some
    contact slipping, `slipping_time` > 0) and keep the box (every contact valid at the
    end), whether the proposed law at ε = 0.3 has no slip and keeps it (Fig. 7c with
    real slip), the smallest ε of the grid from which on the proposed law has no slip
    and keeps the box, and ε₀ of the ε = 0.3 run. Failed runs are named."""
    import pandas as pd
    df = df.copy()
    df["law"] = _law(df)
    df["no_slip"] = _no_slip(df)
    held = df["ok"].astype(bool) & df["contacts_valid_at_end"].fillna(False).astype(bool)
    df["held"] = held
    df["ok_7c"] = df["no_slip"] & df["held"]
    rows = []
    for key, g in df.groupby(["p_gravity_on", "p_hand_mass_scale"], dropna=False):
        rec = {"gravity": key[0], "mass_scale": key[1]}
        for law in ("centroid", "gfo"):
            x = g[g["law"] == law]
            if len(x) == 1 and bool(x["ok"].iloc[0]):
                r = x.iloc[0]
                rec[f"{law}_slip_s"] = float(r["slipping_time"])
                rec[f"{law}_held"] = bool(r["held"])
            else:
                rec[f"{law}_slip_s"], rec[f"{law}_held"] = float("nan"), "run failed"
        prop = g[g["law"] == "proposed"].sort_values("p_epsilon")
        p03 = prop[np.isclose(prop["p_epsilon"].astype(float), PAPER_EPS)]
        if len(p03) == 1 and bool(p03["ok"].iloc[0]):
            r = p03.iloc[0]
            rec["fig7c_real"] = bool(r["ok_7c"])
            rec["prop03_slip_s"] = float(r["slipping_time"])
            rec["prop03_held"] = bool(r["held"])
            rec["prop03_eps0"] = float(r["eps0"])
        else:
            rec["fig7c_real"] = rec["prop03_held"] = "run failed"
            rec["prop03_slip_s"] = rec["prop03_eps0"] = float("nan")
        holds = {float(r["p_epsilon"]): bool(r["ok_7c"]) for _, r in prop.iterrows()}
        eps_sorted = sorted(holds)
        rec["smallest_eps_real"] = next((e for i, e in enumerate(eps_sorted)
                                         if all(holds[x] for x in eps_sorted[i:])), float("nan"))
        rec["failed_runs"] = int((~g["ok"].astype(bool)).sum())
        rows.append(rec)
    t = pd.DataFrame(rows)
    t.to_csv(out / f"{stem}_table.csv", index=False)
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    masses = sorted(df["p_hand_mass_scale"].dropna().astype(float).unique())
    colour = {m: SERIES_COLOURS[i % len(SERIES_COLOURS)] for i, m in enumerate(masses)}
    for ax, grav in zip(axs, (True, False)):
        sub = df[(df["law"] == "proposed") & (df["p_gravity_on"] == grav)]
        for m, g in sub.groupby("p_hand_mass_scale"):
            g = g.sort_values("p_epsilon")
            col = colour[float(m)]
            ok = g["ok"].astype(bool)
            y = np.where(ok, g["slipping_time"].astype(float), np.nan) + 1e-3
            ax.plot(g["p_epsilon"].astype(float), y, marker="o", color=col, label=f"mass x{m:g}")
            lost = g[ok & ~g["held"]]
            ax.plot(lost["p_epsilon"].astype(float), np.full(len(lost), 20.0), "v", color=col,
                    ms=7, label="_lost")
            _failed_marks(ax, g.loc[~ok, "p_epsilon"].astype(float).to_numpy(), col)
        _eps_axis(ax, df["p_epsilon"].dropna())
        ax.set_yscale("log")
        ax.set_ylim(1e-4, 40)
        ax.set_xlabel("ε [N]")
        ax.set_title("gravity on" if grav else "no gravity (Table I literal)")
        ax.grid(True, which="both", alpha=0.3)
    axs[0].plot([], [], "v", color="0.3", ms=7, label="box lost: ▼ at the top, in the series' colour")
    axs[0].set_ylabel("real slip time, any contact [s] (+1 ms so that 0 shows)")
    _legend_panel(fig, axs)
    fig.suptitle("Study (g): proposed law with real slip (friction enforced), 15 s")
    _save(fig, out, stem)
    plt.close(fig)
    cols = ["gravity", "mass_scale", "centroid_slip_s", "centroid_held", "gfo_slip_s", "gfo_held",
            "fig7c_real", "prop03_slip_s", "prop03_held", "prop03_eps0", "smallest_eps_real",
            "failed_runs"]
    f3 = {c: ".3f" for c in ("centroid_slip_s", "gfo_slip_s", "prop03_slip_s", "prop03_eps0")}
    return _md(t, cols, dict(f3, smallest_eps_real="g")) + "\n\n" + theorem2_line(df)


def _analyse_unknown(df, out: Path, stem: str, kind: str) -> str:
    """(h), (i): study (a)'s verdicts per frame or offset (and rule, reading), then the
    counts over the groups, the rules compared (h), the figure."""
    keys = unknowns.FRAME_KEYS if kind == "frame" else unknowns.OFFSET_KEYS
    df = _readings_frame(df)
    t, lt = readings_rows(df, keys)
    t.to_csv(out / f"{stem}_table.csv", index=False)
    lt.to_csv(out / f"{stem}_laws_table.csv", index=False)
    by = ["gravity", "rule"] if kind == "frame" else ["gravity"]
    counts = unknowns.claim_counts(t, kind, by)
    counts.to_csv(out / f"{stem}_counts.csv", index=False)
    extra = ""
    if kind == "frame":
        unknowns.frames_figure(t, out, stem)
        diff = unknowns.rule_differences(t)
        extra = ("\n\nFrames whose verdict differs between the rules palm and task_normal:\n\n"
                 + _md(diff, list(diff.columns)))
        group_text = "palm frames of the search (not the scenario's own)"
    else:
        unknowns.offsets_figure(t, out, stem)
        group_text = "offsets other than (0, 0)"
    cols = list(keys.values()) + ["fig6", "fig7a", "fig7b", "fig7b_window", "fig7c",
                                  "gfo_last_above_1pct_s", "prop03_eps0", "smallest_eps_7c",
                                  "t2_slipped", "failed_runs"]
    return (unknowns.summary_text(counts, kind, group_text, extra) + "\n\n"
            + theorem2_line(df) + f"\n\nPer group (the laws' rows: {stem}_laws_table.csv):\n\n"
            + _md(t, cols, {"gfo_last_above_1pct_s": ".3f", "prop03_eps0": ".3f",
                            "smallest_eps_7c": "g"}))


def analyse_palm_frames(df, out: Path, stem: str = "palm_frames") -> str:
    return _analyse_unknown(df, out, stem, "frame")


def analyse_object_offset(df, out: Path, stem: str = "object_offset") -> str:
    return _analyse_unknown(df, out, stem, "offset")


ANALYSES = {"readings": analyse_readings, "mass-fine": analyse_readings,
            "palm-frames": analyse_palm_frames, "object-offset": analyse_object_offset,
            "readings-fe": analyse_readings_fe, "ts-sweep": analyse_ts, "tactile": analyse_tactile,
            "tactile-boundary": analyse_tactile, "torque": analyse_torque, **KNEE_ANALYSES}


def study_key(name: str) -> str:
    """The analysis key of a study or campaign name (``readings-small`` -> ``readings``)."""
    return name[:-len("-small")] if name.endswith("-small") else name


def figure_stem(study: str) -> str:
    """The file stem of a study's figure and tables (``ts-sweep`` -> ``ts_sweep``)."""
    return study_key(study).replace("-", "_")


def analyse(study: str, df, out: Path) -> str:
    key = study_key(study)
    fn = ANALYSES.get(key, analyse_generic)
    text = fn(df, out, figure_stem(key))
    (out / "table.md").write_text(text + "\n")
    return text


def dump(obj) -> str:
    return json.dumps(obj, indent=1, default=str)
