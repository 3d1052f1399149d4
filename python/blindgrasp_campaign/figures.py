"""Tables and figures of the studies: the Markdown table writer and the plotting
helpers every study's figure shares (matplotlib on the Agg backend, reproducible SVG,
legends outside the axes, failed runs as marks in a strip of their own, never bridged).
Used by :mod:`.studies` and :mod:`.tactile`; imports neither."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np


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
    matplotlib.rcParams["svg.hashsalt"] = "blindgrasp-studies"  # reproducible SVG ids
    return plt


#: reproducible SVGs (no creation date in the file)
SVG_METADATA = {"Date": None}
#: the colour of the legend's "run failed" entry (the marks take their series' colour)
FAILED_COLOUR = "k"
#: the height of one row of failed-run marks, in axes fractions
FAILED_STEP = 0.035
#: data-series colours: no red (red is not used at all, "not stable" is grey)
SERIES_COLOURS = ["#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#e377c2",
                  "#7f7f7f", "#bcbd22", "#393b79", "#d62728", "#ff9896"]
#: markers of the series of a panel (with decreasing sizes, so that coinciding series stay
#: visible: an open large marker around a smaller one)
SERIES_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "<", ">", "*"]


def _marker(j):
    return {"marker": SERIES_MARKERS[j % len(SERIES_MARKERS)], "ms": max(10 - 1.6 * j, 3.5),
            "mfc": "none", "mew": 1.4}


#: the offset that lets a time of 0 show on a log axis
LOG_FLOOR_S = 1e-3


def _failed_strip(ax) -> None:
    """Lower the y limit of a panel with failed-run marks so that the marks sit in a strip
    of their own below every data point."""
    n = getattr(ax, "_failed_runs_marked", 0)
    if not n:
        return
    f = FAILED_STEP * (n + 1)
    lo, hi = ax.get_ylim()
    log = ax.get_yscale() == "log"
    a, b = (math.log10(lo), math.log10(hi)) if log else (lo, hi)
    a2 = (a - f * b) / (1 - f)
    ax.set_ylim(10 ** a2 if log else a2, hi)


def _save(fig, out: Path, stem: str) -> None:
    for ax in fig.axes:
        _failed_strip(ax)
    fig.savefig(out / f"{stem}.png", dpi=110, bbox_inches="tight")
    fig.savefig(out / f"{stem}.svg", bbox_inches="tight", metadata=SVG_METADATA)


def _legend_panel(fig, axs, where="right", ncol=1):
    """One legend for every series of ``axs`` (deduplicated by label), outside the axes."""
    handles, labels = [], []
    for ax in np.atleast_1d(axs).ravel():
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels and not lab.startswith("_"):
                handles.append(h)
                labels.append(lab)
    from matplotlib.lines import Line2D
    failed = any(getattr(ax, "_failed_runs_marked", 0) for ax in np.atleast_1d(axs).ravel())
    handles.append(Line2D([], [], ls="none", marker="x", color=FAILED_COLOUR, mew=2))
    labels.append("run failed: x in the bottom strip, in its series' colour (one row per series)"
                  if failed
                  else "run failed (x in a bottom strip): none here")
    if where == "right":
        fig.legend(handles, labels, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8,
                   ncol=ncol, frameon=False)
    else:
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=8,
                   ncol=ncol, frameon=False)


def _eps_axis(ax, values):
    """A log ε axis with its ticks at the grid's values, written plainly (0.3, not 3×10⁻¹)."""
    import matplotlib.ticker as mticker
    ax.set_xscale("log")
    vals = sorted({float(v) for v in values if np.isfinite(float(v)) and float(v) > 0})
    if vals:
        ax.xaxis.set_major_locator(mticker.FixedLocator(vals))
        ax.xaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(mticker.NullFormatter())
        ax.tick_params(axis="x", labelsize=7 if len(vals) > 8 else 9)


def _series(ax, x, y, ok, mark_failed=True, **kw):
    """A line through the ok points only (NaN breaks the line at a failed run: never
    bridged), and an 'x' in the series' colour at the bottom edge of the axes for each
    failed run."""
    x = np.asarray(x, float)
    ok = np.asarray(ok, bool)
    y = np.where(ok, np.asarray(y, float), np.nan)
    line, = ax.plot(x, y, **kw)
    if mark_failed:
        _failed_marks(ax, x[~ok], line.get_color())
    return line


def _failed_marks(ax, xs, colour=FAILED_COLOUR):
    """x marks in a strip at the bottom of the panel (:func:`_failed_strip`, below every
    data point); each further series with failed runs one row higher (a column of x where
    several series failed at the same x)."""
    if len(xs):
        import matplotlib.transforms as mtransforms
        level = getattr(ax, "_failed_runs_marked", 0)
        tr = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
        mark, = ax.plot(xs, np.full(len(xs), FAILED_STEP * (level + 0.5)), ls="none", marker="x", ms=7,
                        mew=2.2, color=colour, transform=tr, clip_on=False, label="_run failed",
                        zorder=5)
        mark.set_gid("failed-run")
        ax._failed_runs_marked = level + 1
