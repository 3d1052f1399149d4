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

from .tactile import KNEE_ANALYSES, KNEE_STUDIES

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
            "grid": [dict(g, law=["centroid", "gfo"]),
                     dict(g, law=["proposed"], epsilon=eps),
                     dict(rotated, law=["centroid", "gfo"]),
                     dict(rotated, law=["proposed"], epsilon=eps)]}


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


STUDIES = {"smoke": smoke, "throughput": throughput, "readings": readings,
           "ts-sweep": ts_sweep, "tactile": tactile, "tactile-boundary": tactile_boundary,
           "torque": torque, **KNEE_STUDIES}


# -- analyses --------------------------------------------------------------------------------


def _md(df, cols, fmt=None):
    fmt = fmt or {}
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        cells = []
        for c in cols:
            v = r[c]
            f = fmt.get(c)
            if f and isinstance(v, (float, np.floating)) and math.isfinite(v):
                cells.append(format(v, f))
            elif isinstance(v, (float, np.floating)):
                cells.append(f"{v:.4g}" if math.isfinite(v) else str(v))
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _law(df):
    return df["p_law"].replace({"conventional-centroid": "centroid", "conventional-gfo": "gfo"})


def analyse_readings(df, out: Path) -> str:
    """Per reading: Fig. 6 (proposed ε = 0.3 errors converge), 7a (centroid β > μ at
    contacts 1 and 2), 7b (gfo β > μ after the step; window: first exceedance at the
    step, t ≤ 0.01 s, and none after 2.61 s + 0.5 s), 7c (proposed ε = 0.3: β ≤ μ and
    no tension at every contact for the whole run), smallest ε of the grid from which
    on (it and every larger grid value) 7c holds."""
    df = df.copy()
    df["law"] = _law(df)
    df["rotation_deg"] = np.round(np.degrees(df["p_tangent_rotation"].astype(float)), 6)
    keys = ["p_gravity_on", "p_hand_mass_scale", "p_friction_cone", "rotation_deg"]
    rows = []
    for key, g in df.groupby(keys, dropna=False):
        rec = dict(zip(["gravity", "mass_scale", "cone", "rotation_deg"], key))
        prop = g[g["law"] == "proposed"].sort_values("p_epsilon")
        cen, gfo = g[g["law"] == "centroid"], g[g["law"] == "gfo"]
        p03 = prop[np.isclose(prop["p_epsilon"].astype(float), PAPER_EPS)]

        def ok1(x):
            return len(x) == 1 and bool(x["ok"].iloc[0])
        rec["fig6"] = bool(p03["converged"].iloc[0]) if ok1(p03) else "run failed"
        if ok1(cen):
            c = cen.iloc[0]
            rec["fig7a"] = bool(c["max_beta_c1"] > c["mu"] and c["max_beta_c2"] > c["mu"])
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
        else:
            rec["fig7b"] = rec["fig7b_window"] = "run failed"
            rec["gfo_above_mu_s"] = rec["gfo_last_above_s"] = float("nan")
        holds = {}
        for _, r in prop.iterrows():
            holds[float(r["p_epsilon"])] = bool(r["ok"] and r["time_above_mu_any"] == 0
                                                and r["finite"])
        rec["fig7c"] = holds.get(PAPER_EPS, "run failed") if ok1(p03) else "run failed"
        rec["prop03_above_mu_s"] = float(p03["time_above_mu_any"].iloc[0]) if ok1(p03) else float("nan")
        eps_sorted = sorted(holds)
        smallest = float("nan")
        for i, e in enumerate(eps_sorted):
            if all(holds[x] for x in eps_sorted[i:]):
                smallest = e
                break
        rec["smallest_eps_7c"] = smallest
        rec["eps_max"] = max(eps_sorted) if eps_sorted else float("nan")
        rec["failed_runs"] = int((~g["ok"]).sum())
        rows.append(rec)
    import pandas as pd
    t = pd.DataFrame(rows)
    t.to_csv(out / "readings_table.csv", index=False)
    # figure: time above μ of the proposed law against ε per reading
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    # colour: the mass scale; line: solid pyramid, dashed exact cone; markers: the
    # pyramid's rotation (o 0°, s 15°, ^ 30°, D 45°)
    scales = sorted(df["p_hand_mass_scale"].dropna().unique())
    cmap = plt.get_cmap("viridis")
    colour = {m: cmap(i / max(len(scales) - 1, 1)) for i, m in enumerate(scales)}
    markers = {0.0: "o", 15.0: "s", 30.0: "^", 45.0: "D"}
    for ax, grav in zip(axs, [True, False]):
        sub = df[(df["law"] == "proposed") & (df["p_gravity_on"] == grav) & df["ok"]]
        for (ms, cone, rot), g in sub.groupby(["p_hand_mass_scale", "p_friction_cone",
                                               "rotation_deg"], dropna=False):
            g = g.sort_values("p_epsilon")
            ls = "--" if cone != "pyramid" else (":" if rot else "-")
            label = f"mass x{ms:g}, {cone}" + (f" {rot:g}°" if rot else "")
            ax.plot(g["p_epsilon"], g["time_above_mu_any"] + 1e-3, ls=ls,
                    marker=markers.get(float(rot), "x"), ms=4,
                    color=colour.get(ms, "k"), label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ε [N]")
        ax.set_title("gravity on (current reading)" if grav else "no gravity (Table I literal)")
        ax.axvline(PAPER_EPS, color="k", lw=0.8, ls=":")
        ax.grid(True, which="both", alpha=0.3)
    axs[0].set_ylabel("time with β > μ or tension, any contact [s] (+1 ms)")
    axs[1].legend(fontsize=7, ncol=2)
    fig.suptitle("Study (a): proposed law, time outside the friction cone vs ε (15 s, bonded)")
    fig.tight_layout()
    fig.savefig(out / "readings.png", dpi=110)
    fig.savefig(out / "readings.svg")
    plt.close(fig)
    cols = ["gravity", "mass_scale", "cone", "rotation_deg", "fig6", "fig7a", "fig7b", "fig7b_window",
            "gfo_above_mu_s", "gfo_last_above_s", "fig7c", "prop03_above_mu_s",
            "smallest_eps_7c", "failed_runs"]
    return _md(t, cols, {"gfo_above_mu_s": ".3f", "gfo_last_above_s": ".3f",
                         "prop03_above_mu_s": ".3f", "smallest_eps_7c": "g"})


def analyse_ts(df, out: Path) -> str:
    """Per T_s: no-slip (β ≤ μ, no tension, whole run), stability (finite and the
    errors converge: final ≤ 5 % of peak, not growing over the last second)."""
    import pandas as pd
    df = df.sort_values(["p_epsilon", "p_sample_period"]).copy()
    df["Ts_ms"] = df["p_sample_period"].astype(float) * 1e3
    df["no_slip"] = df["ok"] & (df["time_above_mu_any"] == 0)
    df["stable"] = df["ok"] & df["finite"] & df["converged"]
    t = df[["p_epsilon", "Ts_ms", "ok", "no_slip", "stable", "time_above_mu_any",
            "final_position_error_m", "final_orientation_error_rad", "peak_position_error_m",
            "solver_nonzero_ticks", "error"]].rename(columns={"p_epsilon": "epsilon"})
    t.to_csv(out / "ts_sweep_table.csv", index=False)
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    for e, g in df.groupby("p_epsilon"):
        okg = g[g["ok"]]
        axs[0].plot(okg["Ts_ms"], okg["time_above_mu_any"] + 1e-3, marker="o", label=f"ε = {e:g}")
        axs[1].plot(okg["Ts_ms"], okg["final_position_error_m"], marker="o", label=f"ε = {e:g} ‖e_p‖")
        axs[1].plot(okg["Ts_ms"], okg["final_orientation_error_rad"], marker="s", ls="--",
                    label=f"ε = {e:g} ‖e_o‖")
        bad = g[~g["stable"]]
        for _, r in bad.iterrows():
            axs[1].axvline(r["Ts_ms"], color="r", alpha=0.25)
    axs[0].set_yscale("log")
    axs[0].set_xlabel("T_s [ms]")
    axs[0].set_ylabel("time with β > μ or tension [s] (+1 ms)")
    axs[1].set_yscale("log")
    axs[1].set_xlabel("T_s [ms]")
    axs[1].set_ylabel("final error [m], [rad] (red: not stable/failed)")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Study (b): sampling time sweep, proposed law (15 s, bonded)")
    fig.tight_layout()
    fig.savefig(out / "ts_sweep.png", dpi=110)
    fig.savefig(out / "ts_sweep.svg")
    plt.close(fig)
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
    return _md(s, list(s.columns)) + "\n\n" + _md(t.drop(columns=["error"]), [c for c in t.columns if c != "error"],
                                                   {"time_above_mu_any": ".3f", "final_position_error_m": ".3g",
                                                    "final_orientation_error_rad": ".3g",
                                                    "peak_position_error_m": ".3g"})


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


def analyse_tactile(df, out: Path) -> str:
    """Per level: slip probability (fraction of seeds with β > μ or tension at some
    tick) with a 95 % Wilson interval, final errors (median, 95th percentile), failed
    runs."""
    import pandas as pd
    df = df.copy()
    lv = df.apply(_level, axis=1, result_type="expand")
    df["kind"], df["level"] = lv[0], lv[1]
    rows = []
    for (k, l), g in df.groupby(["kind", "level"]):
        okg = g[g["ok"]]
        n = len(okg)
        s = int(okg["slipped"].sum())
        lo, hi = _wilson(s, n)
        rows.append({"kind": k, "level": l, "unit": {"noise": "mm σ", "bias": "mm", "dropout": "p"}[k],
                     "runs": len(g), "failed": int((~g["ok"]).sum()), "slip_prob": s / n if n else float("nan"),
                     "ci95_lo": lo, "ci95_hi": hi,
                     "final_e_p_median_m": float(okg["final_position_error_m"].median()),
                     "final_e_p_p95_m": float(okg["final_position_error_m"].quantile(0.95)),
                     "final_e_o_median_rad": float(okg["final_orientation_error_rad"].median()),
                     "max_beta_median": float(okg[["max_beta_c1", "max_beta_c2", "max_beta_c3"]].max(axis=1).median()),
                     "solver_nonzero_ticks_mean": float(okg["solver_nonzero_ticks"].mean())})
    t = pd.DataFrame(rows)
    t.to_csv(out / "tactile_table.csv", index=False)
    plt = _plt()
    fig, axs = plt.subplots(1, 3, figsize=(13, 4))
    for ax, k in zip(axs, ["noise", "bias", "dropout"]):
        base = t[(t["kind"] == "noise") & (t["level"] == 0)]
        sub = pd.concat([base.assign(kind=k), t[t["kind"] == k]]).sort_values("level")
        ax.errorbar(sub["level"], sub["slip_prob"], yerr=[sub["slip_prob"] - sub["ci95_lo"],
                    sub["ci95_hi"] - sub["slip_prob"]], marker="o", capsize=3, label="P(slip)")
        ax.set_ylim(-0.05, 1.05)
        ax.set_xlabel({"noise": "noise σ [mm]", "bias": "bias [mm]", "dropout": "dropout probability"}[k])
        ax.set_ylabel("slip probability (95 % CI)")
        ax2 = ax.twinx()
        ax2.plot(sub["level"], sub["final_e_p_median_m"] * 1e3, "s--", color="C1", label="median final ‖e_p‖")
        ax2.set_ylabel("median final ‖e_p‖ [mm]", color="C1")
        ax.grid(True, alpha=0.3)
        ax.set_title(k)
    eps = ", ".join(f"{e:g}" for e in sorted(df["p_epsilon"].dropna().unique()))
    fig.suptitle(f"Study (c): tactile errors, proposed law ε = {eps} (bonded); seeds per level in the table")
    fig.tight_layout()
    fig.savefig(out / "tactile.png", dpi=110)
    fig.savefig(out / "tactile.svg")
    plt.close(fig)
    return _md(t, list(t.columns), {"slip_prob": ".3f", "ci95_lo": ".3f", "ci95_hi": ".3f",
                                    "final_e_p_median_m": ".3g", "final_e_p_p95_m": ".3g",
                                    "final_e_o_median_rad": ".3g", "max_beta_median": ".3g",
                                    "solver_nonzero_ticks_mean": ".1f"})


def _wilson(s, n, z=1.96):
    if n == 0:
        return float("nan"), float("nan")
    p = s / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def analyse_torque(df, out: Path) -> str:
    """Per torque limit and ε: no slip (β ≤ μ, no tension) and inside (18) with the
    full ε (every tick solver status 0: the QP held (14), (17), (18); status 2 = ε had
    to be reduced, ≥ 10 = the box could not hold). The ε range: grid values where both
    hold."""
    import pandas as pd
    df = df.sort_values(["p_hand", "p_tau_limit", "p_epsilon"]).copy()
    df["no_slip"] = df["ok"] & (df["time_above_mu_any"] == 0)
    df["inside_18"] = df["ok"] & (df["solver_nonzero_ticks"] == 0)
    t = df[["p_hand", "p_tau_limit", "p_epsilon", "ok", "no_slip", "inside_18", "time_above_mu_any",
            "max_abs_tau_Nm", "solver_fallback_ticks", "solver_failed_ticks", "solver_status_hist",
            "final_position_error_m", "object_displacement_m"]].rename(
        columns={"p_hand": "hand", "p_tau_limit": "tau_limit_Nm", "p_epsilon": "epsilon"})
    t.to_csv(out / "torque_table.csv", index=False)
    summ = []
    for (hand, lim), g in df.groupby(["p_hand", "p_tau_limit"]):
        both = g[g["no_slip"] & g["inside_18"]]["p_epsilon"]
        summ.append({"hand": hand, "tau_limit_Nm": lim, "ε with no slip and inside (18)":
                     ", ".join(f"{e:g}" for e in both) or "none"})
    plt = _plt()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    for (hand, lim), g in df.groupby(["p_hand", "p_tau_limit"]):
        okg = g[g["ok"]]
        label = f"{hand}, |τ| ≤ {lim:g} N m"
        ls = "-" if hand == "paper-10x" else "--"
        axs[0].plot(okg["p_epsilon"], okg["time_above_mu_any"] + 1e-3, marker="o", ls=ls,
                    label=label)
        axs[1].plot(okg["p_epsilon"], okg["solver_nonzero_ticks"] / okg["n_ticks"], marker="o",
                    ls=ls, label=label)
    axs[0].set_yscale("log")
    axs[0].set_ylabel("time with β > μ or tension [s] (+1 ms)")
    axs[1].set_ylabel("share of ticks with solver status ≠ 0")
    for ax in axs:
        ax.set_xscale("log")
        ax.set_xlabel("ε [N]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Study (d): ε against the torque box (18), proposed law (bonded)")
    fig.tight_layout()
    fig.savefig(out / "torque.png", dpi=110)
    fig.savefig(out / "torque.svg")
    plt.close(fig)
    s = pd.DataFrame(summ)
    return _md(s, list(s.columns)) + "\n\n" + _md(t, list(t.columns), {"time_above_mu_any": ".3f",
                                                                     "max_abs_tau_Nm": ".3g",
                                                                     "final_position_error_m": ".3g",
                                                                     "object_displacement_m": ".3g"})


def analyse_generic(df, out: Path) -> str:
    cols = [c for c in ["run_id", "ok", "p_law", "p_epsilon", "p_tactile_noise_m", "time_above_mu_any",
                        "final_position_error_m", "wall_s", "error"] if c in df.columns]
    return _md(df.head(40), cols, {"time_above_mu_any": ".3f", "final_position_error_m": ".3g",
                                   "wall_s": ".3f"})


ANALYSES = {"readings": analyse_readings, "ts-sweep": analyse_ts, "tactile": analyse_tactile,
            "tactile-boundary": analyse_tactile, "torque": analyse_torque, **KNEE_ANALYSES}


def analyse(study: str, df, out: Path) -> str:
    fn = ANALYSES.get(study.replace("-small", ""), analyse_generic)
    text = fn(df, out)
    (out / "table.md").write_text(text + "\n")
    return text


def dump(obj) -> str:
    return json.dumps(obj, indent=1, default=str)
