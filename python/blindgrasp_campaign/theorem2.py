"""Theorem 2's check over a study's runs (docs/studies.md, "The recount's criteria"):
which ok runs have ε ≥ eps0, which of those slipped anyway, and the assumptions they
fail; one line per study table, shared by the studies' and the tactile knees' analyses."""
from __future__ import annotations

import re

import numpy as np


def _num(df, col):
    return df[col].astype(float) if col in df else np.full(len(df), np.nan)


def _no_slip(df):
    """No slip: no valid contact above μ (1 + δ) nor in tension, and (friction-enforced
    runs) no contact really slipping, over the whole run."""
    real = _num(df, "slipping_time")
    return (df["ok"].astype(bool) & (_num(df, "time_above_mu_any") == 0)
            & ~(np.nan_to_num(real, nan=0.0) > 0))


def theorem2_line(df) -> str:
    """Theorem 2's claim over the ok runs: the runs with ε >= eps0 (ε the controller's
    effective margin) and which of them still slipped (a counterexample), with the failed
    assumption; expected none where A9 (μ̂ <= μ) holds."""
    okd = df[df["ok"].astype(bool)]
    if "eps0" not in okd or not len(okd):
        return "Theorem 2: no ok run with eps0."
    e0 = okd["eps0"].astype(float)
    covered = okd[np.isfinite(e0) & (okd["epsilon_used"].astype(float) >= e0)]
    slipped = covered[~_no_slip(covered)]
    a9 = int(okd["assumption9"].astype(bool).sum())
    rng = (f"eps0 {e0.min():.3g} .. {e0.max():.3g} N" if np.isfinite(e0).any() else "eps0 NaN")
    text = (f"Theorem 2 (ε ≥ eps0 ⇒ no slip; eps0 = the largest loss of cone margin from a "
            f"plan to the force that acted, recorded instants only): {len(covered)} of "
            f"{len(okd)} ok runs have ε ≥ eps0 ({rng}); {len(slipped)} of them slipped; "
            f"A9 (μ̂ ≤ μ) holds in {a9} of {len(okd)}.")
    if len(slipped) > T2_LISTED:
        text += " " + theorem2_summary(slipped)
    elif len(slipped):
        cases = "; ".join(f"{r['run_id']}: {r.get('theorem2_failed_assumption', '')}"
                          for _, r in slipped.iterrows())
        text += f" Slipped with ε ≥ eps0: {cases}"
    return text


#: up to this many of the runs that slipped with ε ≥ eps0 are listed one by one; more
#: are summarised by their failed assumptions (:func:`theorem2_summary`)
T2_LISTED = 5

_TICKS = re.compile(r" at (\d+) ticks")


def _assumption_kind(item: str) -> tuple[str, int | None]:
    """(the failed assumption with its tick count replaced by ``#``, the tick count or
    None) of one ``;``-separated item of ``theorem2_failed_assumption``."""
    m = _TICKS.search(item)
    return (_TICKS.sub(" at # ticks", item).strip(), int(m.group(1)) if m else None)


def theorem2_summary(slipped) -> str:
    """The runs that slipped with ε ≥ eps0, summarised: how many have no failed
    assumption (Theorem 2's counterexamples), then per failed assumption the number of
    runs that fail it (a run may fail several; tick counts as a range), the number that
    fail it alone, and the first run id as an example."""
    kinds: dict[str, dict] = {}
    none = 0
    for _, r in slipped.iterrows():
        text = str(r.get("theorem2_failed_assumption", "") or "")
        items = [x.strip() for x in text.split(";") if x.strip()]
        items = [x for x in items if not x.startswith("none found")]
        if not items:
            none += 1
            continue
        for x in items:
            k, n = _assumption_kind(x)
            d = kinds.setdefault(k, {"runs": 0, "alone": 0, "ticks": [], "first": r["run_id"]})
            d["runs"] += 1
            d["alone"] += len(items) == 1
            if n is not None:
                d["ticks"].append(n)
    parts = []
    for k, d in sorted(kinds.items(), key=lambda kv: -kv[1]["runs"]):
        if d["ticks"]:
            lo, hi = min(d["ticks"]), max(d["ticks"])
            k = k.replace("#", f"{lo}" if lo == hi else f"{lo}–{hi}")
        parts.append(f"{k}: {d['runs']} runs, {d['alone']} with it alone "
                     f"(e.g. {d['first']})")
    return (f"Of the {len(slipped)} that slipped with ε ≥ eps0, {none} have every assumption "
            f"met (a counterexample); their failed assumptions (a run may fail several): "
            + "; ".join(parts) + ".")
