"""Studies (h) and (i): the paper's unknowns swept (docs/studies.md, "The unknowns'
criteria"): the palm frame P (with a tangent-axis rule tied to the grasp beside the
palm-fixed one) and the object's offset from the grasp. Each group of runs (one frame
or one offset, one reading, one rule) is judged by study (a)'s rules; this module counts
the verdicts over the groups and draws them. The per-group verdicts come from
:func:`.studies.readings_rows`, passed in by the caller (this module does not import
:mod:`.studies`, which imports it)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .figures import _md, _plt, _save, FAILED_COLOUR
from .tactile import wilson

#: the claims of study (a), in the tables' order
CLAIMS = ("fig6", "fig7a", "fig7b", "fig7b_window", "fig7c")
#: frames of the committed search used by study (h) (0 .. PALM_FRAMES - 1; -1 = the
#: scenario's own)
PALM_FRAMES = 20
#: study (i)'s offsets of the box's centre along the task frame's ρ_y and ρ_z [m]
OFFSETS_Y_M = [-0.4, -0.2, 0.0, 0.2, 0.4]
OFFSETS_Z_M = [-0.08, -0.04, 0.0, 0.04, 0.08]
#: the tangent-axis rules of study (h)
TANGENT_RULES = ["palm", "task_normal"]


def laws_grid(g: dict, eps: list) -> list[dict]:
    """The two grid tables of a readings-style study over the groups of ``g``: the
    conventional laws, and the proposed law over ``eps``."""
    return [dict(g, law=["centroid", "gfo"]), dict(g, law=["proposed"], epsilon=eps)]


def palm_frames_study(eps_grid: list, substeps: int, small: bool = False) -> dict:
    """(h) the palm frames of the seeded search, each with both tangent-axis rules,
    both readings (gravity on; Table I literal), mass scale 10, the three laws (the
    proposed one over ε), 15 s, bonded."""
    frames = [-1, 0, 1] if small else [-1] + list(range(PALM_FRAMES))
    eps = [0.3, 1.5] if small else eps_grid
    g = {"gravity_on": [True, False], "hand_mass_scale": [10.0], "friction_cone": ["pyramid"],
         "palm_frame": frames, "tangent_reference": TANGENT_RULES}
    return {"name": "palm-frames" + ("-small" if small else ""),
            "description": "palm frames of the seeded search x tangent rule x readings x laws, "
                           "15 s, bonded",
            "seed": 43, "base": {"t_end": 15.0, "substeps": substeps}, "grid": laws_grid(g, eps)}


def object_offset_study(eps_grid: list, substeps: int, small: bool = False) -> dict:
    """(i) the box's centre moved along ρ_y and ρ_z from the scenario's p_o, both
    readings, mass scale 10, the three laws (the proposed one over ε), 15 s, bonded."""
    ys = [-0.4, 0.0, 0.4] if small else OFFSETS_Y_M
    zs = [0.0, 0.08] if small else OFFSETS_Z_M
    eps = [0.3, 1.5] if small else eps_grid
    g = {"gravity_on": [True, False], "hand_mass_scale": [10.0], "friction_cone": ["pyramid"],
         "object_offset_y_m": ys, "object_offset_z_m": zs}
    return {"name": "object-offset" + ("-small" if small else ""),
            "description": "the object's offset along rho_y, rho_z x readings x laws, 15 s, bonded",
            "seed": 47, "base": {"t_end": 15.0, "substeps": substeps}, "grid": laws_grid(g, eps)}


#: the group columns of each study: parquet column -> table name
FRAME_KEYS = {"p_gravity_on": "gravity", "p_tangent_reference": "rule", "p_palm_frame": "frame"}
OFFSET_KEYS = {"p_gravity_on": "gravity", "p_object_offset_y_m": "offset_y_m",
               "p_object_offset_z_m": "offset_z_m"}


def _is_baseline(t, kind: str):
    if kind == "frame":
        return t["frame"].astype(int) == -1
    return np.isclose(t["offset_y_m"].astype(float), 0.0) & np.isclose(
        t["offset_z_m"].astype(float), 0.0)


CLAIM_NAMES = {"fig6": "Fig. 6", "fig7a": "Fig. 7a", "fig7b": "Fig. 7b",
               "fig7b_window": "Fig. 7b window", "fig7c": "Fig. 7c (ε = 0.3)"}


def claim_counts(t, kind: str, by: list[str]):
    """Per ``by`` group of the per-group table ``t`` and per claim: the groups (not the
    baseline) where it holds, of those whose runs completed, with the Wilson interval;
    the groups whose run failed; the baseline's verdict. Then one row for the smallest
    ε of 7c (min .. median .. max over the groups where some ε holds; how many have
    none) and one for Theorem 2's counterexamples."""
    import pandas as pd
    rows = []
    for key, g in t.groupby(by, dropna=False):
        key = key if isinstance(key, tuple) else (key,)
        base = g[_is_baseline(g, kind)]
        rest = g[~_is_baseline(g, kind)]
        for c in CLAIMS:
            vals = rest[c]
            done = vals[vals.map(lambda v: isinstance(v, (bool, np.bool_)))]
            k, n = int(done.astype(bool).sum()), len(done)
            lo, hi = wilson(k, n)
            rows.append({**dict(zip(by, key)), "claim": CLAIM_NAMES[c],
                         "holds": f"{k} of {n}" + (f" [{lo:.2f}, {hi:.2f}]" if n else ""),
                         "run_failed": len(vals) - n,
                         "baseline": base[c].iloc[0] if len(base) else "not run"})
        e = rest["smallest_eps_7c"].astype(float)
        fin = e[np.isfinite(e)]
        be = float(base["smallest_eps_7c"].iloc[0]) if len(base) else float("nan")
        rows.append({**dict(zip(by, key)), "claim": "smallest ε with 7c [N]",
                     "holds": (f"{fin.min():g} .. {fin.median():g} .. {fin.max():g}"
                               if len(fin) else "none")
                     + f"; none of the grid in {int((~np.isfinite(e)).sum())} of {len(e)}",
                     "run_failed": "", "baseline": f"{be:g}"})
        rows.append({**dict(zip(by, key)), "claim": "Theorem 2: ε ≥ ε₀ and slipped",
                     "holds": f"{int(rest['t2_slipped'].sum())} runs", "run_failed": "",
                     "baseline": f"{int(base['t2_slipped'].sum())} runs" if len(base) else ""})
    return pd.DataFrame(rows)


def rule_differences(t):
    """Per reading, per claim: the frames whose verdict differs between the two tangent
    rules (both verdicts known), and how many frames were compared."""
    import pandas as pd
    rows = []
    for grav, g in t.groupby("gravity"):
        a = g[g["rule"] == TANGENT_RULES[0]].set_index("frame")
        b = g[g["rule"] == TANGENT_RULES[1]].set_index("frame")
        common = a.index.intersection(b.index)
        rec = {"gravity": grav, "frames": len(common)}
        for c in CLAIMS + ("smallest_eps_7c",):
            diff, n = [], 0
            for f in common:
                x, y = a.at[f, c], b.at[f, c]
                if c == "smallest_eps_7c":
                    same = (x == y) or (not np.isfinite(x) and not np.isfinite(y))
                    n += 1
                elif isinstance(x, (bool, np.bool_)) and isinstance(y, (bool, np.bool_)):
                    same = bool(x) == bool(y)
                    n += 1
                else:
                    continue
                if not same:
                    diff.append(int(f))
            rec[c] = f"{len(diff)}/{n}" + (f" (frames {', '.join(map(str, diff))})" if diff else "")
        rows.append(rec)
    return pd.DataFrame(rows)


#: the colour of the verdict marks (● holds, ○ fails; × a failed run in FAILED_COLOUR)
VERDICT_COLOUR = "#1f77b4"


def _verdict_handles(plt) -> list:
    """The legend entries of :func:`_verdict_matrix`'s marks."""
    return [plt.Line2D([], [], marker="o", color=VERDICT_COLOUR, ls="none", label="claim holds"),
            plt.Line2D([], [], marker="o", color=VERDICT_COLOUR, mfc="none", ls="none",
                       label="claim fails"),
            plt.Line2D([], [], marker="x", color=FAILED_COLOUR, ls="none", label="run failed")]


def _verdict_matrix(ax, sub, xcol, xs, title):
    """The claims (rows) per group ``xs`` of column ``xcol`` (columns): ● holds, ○ fails,
    × the run failed (a verdict that is not a bool)."""
    for j, c in enumerate(CLAIMS):
        for i, x in enumerate(xs):
            r = sub[sub[xcol] == x]
            v = r[c].iloc[0] if len(r) else "not run"
            if isinstance(v, (bool, np.bool_)):
                ax.plot(i, j, "o", ms=8, mew=1.3, color=VERDICT_COLOUR,
                        mfc=VERDICT_COLOUR if v else "none")
            else:
                ax.plot(i, j, "x", color=FAILED_COLOUR, ms=7, mew=1.5)
    ax.set_yticks(range(len(CLAIMS)), ["Fig. 6", "Fig. 7a", "Fig. 7b", "7b window", "Fig. 7c"])
    ax.set_ylim(-0.6, len(CLAIMS) - 0.4)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.2)


def frames_figure(t, out: Path, stem: str):
    """Two rows per reading: the claims' verdicts per frame under each rule, and the
    smallest ε from which 7c holds per frame (both rules; ▲ at the top: no ε of the grid
    holds)."""
    plt = _plt()
    gravs = [g for g in (True, False) if (t["gravity"] == g).any()]
    frames = sorted(t["frame"].astype(int).unique())
    fig, axs = plt.subplots(3, len(gravs), figsize=(6.2 * len(gravs), 9.5), squeeze=False,
                            gridspec_kw={"height_ratios": [1, 1, 1.2]})
    labels = ["own" if f == -1 else str(f) for f in frames]
    colours = {"palm": "#1f77b4", "task_normal": "#2ca02c"}
    for col, grav in enumerate(gravs):
        reading = "gravity on" if grav else "no gravity (Table I literal)"
        for row, rule in enumerate(TANGENT_RULES):
            sub = t[(t["gravity"] == grav) & (t["rule"] == rule)]
            _verdict_matrix(axs[row][col], sub, "frame", frames, f"{reading}, rule {rule}")
            axs[row][col].set_xticks(range(len(frames)), labels, fontsize=7)
        ax = axs[2][col]
        eps_max = 1.0
        for k, rule in enumerate(TANGENT_RULES):
            sub = t[(t["gravity"] == grav) & (t["rule"] == rule)].set_index("frame")
            e = np.array([float(sub.at[f, "smallest_eps_7c"]) if f in sub.index else np.nan
                          for f in frames])
            if np.isfinite(e).any():
                eps_max = max(eps_max, float(np.nanmax(e)))
            x = np.arange(len(frames)) + (k - 0.5) * 0.25
            ax.plot(x, e, "os"[k], color=colours[rule], ls="none", mfc="none", mew=1.4,
                    label=f"rule {rule}")
            none = ~np.isfinite(e)
            ax.plot(x[none], np.full(none.sum(), 1.04), "^", color=colours[rule], ms=7,
                    transform=ax.get_xaxis_transform(), clip_on=False, label="_none")
        ax.set_xticks(range(len(frames)), labels, fontsize=7)
        ax.set_xlabel("palm frame (own = the scenario's; k = search frame k)")
        ax.set_ylabel("smallest ε of the grid with 7c holding [N]")
        ax.set_ylim(0.0, max(3.2, 1.07 * eps_max))
        ax.grid(True, alpha=0.3)
    axs[2][0].plot([], [], "^", color="0.3", label="no ε of the grid holds (▲ above the axes)")
    handles = _verdict_handles(plt)
    h2, l2 = axs[2][0].get_legend_handles_labels()
    fig.legend(handles + h2, [h.get_label() for h in handles] + l2, loc="lower center",
               ncol=3, fontsize=8, frameon=False)
    fig.suptitle("Study (h): the paper's claims over the palm frames of the seeded search "
                 "(mass x10, bonded, 15 s)")
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    _save(fig, out, stem)
    plt.close(fig)


def offsets_figure(t, out: Path, stem: str):
    """Per reading: the smallest ε from which 7c holds over the (ρ_y, ρ_z) offsets as a
    grid of numbers, and the claims' verdicts per offset."""
    plt = _plt()
    gravs = [g for g in (True, False) if (t["gravity"] == g).any()]
    ys = sorted(t["offset_y_m"].astype(float).unique())
    zs = sorted(t["offset_z_m"].astype(float).unique())
    fig, axs = plt.subplots(2, len(gravs), figsize=(6.2 * len(gravs), 8.5), squeeze=False)
    pts = [(y, z) for z in zs for y in ys]
    for col, grav in enumerate(gravs):
        reading = "gravity on" if grav else "no gravity (Table I literal)"
        sub = t[t["gravity"] == grav].copy()
        sub["pt"] = list(zip(sub["offset_y_m"].astype(float), sub["offset_z_m"].astype(float)))
        ax = axs[0][col]
        for _, r in sub.iterrows():
            e = float(r["smallest_eps_7c"])
            txt = f"{e:g}" if np.isfinite(e) else "none"
            nf = int(r["failed_runs"])
            if nf:
                txt += f"\n({nf} failed)"
            ax.text(r["offset_y_m"], r["offset_z_m"], txt, ha="center", va="center", fontsize=9,
                    bbox={"boxstyle": "round", "fc": "white" if np.isfinite(e) else "0.85",
                          "ec": "0.5"})
        ax.set_xlim(min(ys) - 0.12, max(ys) + 0.12)
        ax.set_ylim(min(zs) - 0.03, max(zs) + 0.03)
        ax.set_xticks(ys)
        ax.set_yticks(zs)
        ax.set_xlabel("offset along ρ_y (the box's long axis) [m]")
        ax.set_ylabel("offset along ρ_z [m]")
        ax.set_title(f"{reading}: smallest ε of the grid with 7c holding [N]\n"
                     "(a failed run counts as not holding)", fontsize=10)
        ax.grid(True, alpha=0.2)
        _verdict_matrix(axs[1][col], sub, "pt", pts, f"{reading}: the claims per offset")
        axs[1][col].set_xticks(range(len(pts)), [f"{y:+.1f}, {z:+.2f}" for y, z in pts],
                               fontsize=7, rotation=90)
        axs[1][col].set_xlabel("offset (ρ_y, ρ_z) [m]")
    handles = _verdict_handles(plt)
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle("Study (i): the paper's claims over the object's offset (mass x10, bonded, 15 s)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    _save(fig, out, stem)
    plt.close(fig)


def summary_text(counts, kind: str, group_text: str, extra: str = "") -> str:
    by = ["gravity", "rule"] if kind == "frame" else ["gravity"]
    cols = by + ["claim", "holds", "run_failed", "baseline"]
    return (f"Counts over the {group_text}: holding of completed, with the 95 % Wilson "
            "interval; the groups whose run failed; the baseline's verdict:\n\n"
            + _md(counts, cols) + extra)
