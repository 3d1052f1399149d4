"""Recorded outputs of a co-simulation: one row per tick, one column per element.

Column names (shared with the Rust runner's CSV): ``time``, ``tick``,
``controller.tau[i]``, ``controller.<output>[i]`` / ``controller.<output>``,
``plant.<output>[i]`` / ``plant.<output>``. Booleans are 0/1, integers as floats.
"""

from __future__ import annotations

import re

import numpy as np

_ARRAY = re.compile(r"^(.*)\[(\d+)\]$")


class Results:
    """``r["plant.q"]`` → (rows, 9) array; ``r["plant.q[0]"]`` → one column;
    ``r["time"]`` → times. ``r.signals()`` lists the signal names.

    ``r.info``: what the run was (``scenario``, ``law``, ``friction_enforced``,
    ``t0``, ``t_end``, ``sample_period``, ``contact_mu``, ``coupling``, and ``plant``:
    ``"fmu"`` or ``"python"`` for a Python plant), as the FMUs (or the Python plant) had
    them after initialisation; empty for results read from a CSV. ``print(r)`` shows
    :meth:`summary`."""

    def __init__(self, columns, data, info=None):
        self.columns = list(columns)
        self.data = np.asarray(data, dtype=float)
        self.info = dict(info or {})
        self._index = {c: i for i, c in enumerate(self.columns)}
        self._arrays = {}
        for i, c in enumerate(self.columns):
            m = _ARRAY.match(c)
            if m:
                self._arrays.setdefault(m.group(1), []).append((int(m.group(2)), i))
        for k in self._arrays:
            self._arrays[k] = [i for _, i in sorted(self._arrays[k])]

    def __len__(self):
        return self.data.shape[0]

    def __contains__(self, name):
        return name in self._index or name in self._arrays

    def __getitem__(self, name):
        if name in self._index:
            return self.data[:, self._index[name]]
        if name in self._arrays:
            return self.data[:, self._arrays[name]]
        raise KeyError(f"no signal {name!r}; signals: {self.signals()}")

    def signals(self):
        out, seen = [], set()
        for c in self.columns:
            m = _ARRAY.match(c)
            s = m.group(1) if m else c
            if s not in seen:
                seen.add(s)
                out.append(s)
        return out

    def to_dict(self):
        """``{signal: array}`` (arrays (rows, size), scalars (rows,))."""
        return {s: self[s].copy() for s in self.signals()}

    def to_structured(self):
        """A numpy structured array, one field per signal (array signals as subarrays)."""
        sigs = self.signals()
        dtype = [(s, float, (self[s].shape[1],)) if self[s].ndim == 2 else (s, float) for s in sigs]
        out = np.zeros(len(self), dtype=dtype)
        for s in sigs:
            out[s] = self[s]
        return out

    def to_csv(self, path):
        """Write the CSV format of the Rust runner (shortest round-trip floats)."""
        import os
        d = os.path.dirname(os.fspath(path))
        if d:
            os.makedirs(d, exist_ok=True)
        with open(path, "w") as f:
            f.write(",".join(self.columns) + "\n")
            for row in self.data:
                f.write(",".join(repr(float(x)) for x in row) + "\n")

    @classmethod
    def from_csv(cls, path):
        with open(path) as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        return cls(header, data)

    def __repr__(self):
        i = self.info
        what = ", ".join(f"{k}={i[k]!r}" for k in ("scenario", "law") if k in i)
        span = (f"t = {_num(self['time'][0])} .. {_num(self['time'][-1])} s"
                if len(self) and "time" in self else "no rows")
        return (f"<Results {what + ', ' if what else ''}{len(self)} ticks, {span}, "
                f"{len(self.signals())} signals>")

    def __str__(self):
        return self.summary()

    def summary(self) -> str:
        """A few lines on the run: what it was, its ticks, and from the recorded
        signals (those present): contacts closed at the last tick, ticks with a
        slipping contact, the largest required friction β against μ, the task error
        at the last tick, ticks on the controller's safe output."""
        i = self.info
        head = []
        if "scenario" in i:
            head.append(f"scenario {i['scenario']!r}")
        if "law" in i:
            head.append(f"law {i['law']!r}")
        if "friction_enforced" in i:
            head.append("friction enforced (contacts may slip or open)" if i["friction_enforced"]
                        else "bonded contacts (friction_enforced = False, the paper's method)")
        lines = ["blindgrasp_cosim.Results" + (": " + ", ".join(head) if head else "")]
        n = len(self)
        if n == 0 or "time" not in self:
            lines.append(f"  {n} rows")
            return "\n".join(lines)
        t = self["time"]
        ticks = f"  {n} ticks, t = {_num(t[0])} .. {_num(t[-1])} s"
        extra = [f"{k} = {_num(i[k])} s" for k in ("sample_period", "t_end") if i.get(k) is not None]
        lines.append(ticks + (f" ({', '.join(extra)})" if extra else "")
                     + f", {len(self.signals())} signals")
        if "plant.contact_valid" in self:
            v = np.atleast_2d(self["plant.contact_valid"].T).T
            lines.append(f"  contacts closed at the last tick: {int(np.sum(v[-1] > 0.5))} of {v.shape[1]}")
        if "plant.slipping" in self:
            s = np.atleast_2d(self["plant.slipping"].T).T
            k = int(np.sum(np.any(s > 0.5, axis=1)))
            lines.append(f"  ticks with a slipping contact: {k} of {n}")
        if "plant.required_friction" in self:
            # beta = +inf where a contact pulls (f_n <= 0 < |f_t|): counted, not maxed,
            # as the paper job's Fig. 7 does
            b = np.atleast_2d(self["plant.required_friction"].T).T
            fin = np.where(np.isfinite(b), b, np.nan)
            per = [np.nanmax(fin[:, j]) if np.any(np.isfinite(fin[:, j])) else np.nan
                   for j in range(b.shape[1])]
            line = ("  required friction beta, max per contact (finite values): "
                    + ", ".join(_num(x) for x in per))
            mu = i.get("contact_mu")
            if mu is not None:
                over = int(np.sum(np.any(b >= mu, axis=1)))
                line += f"; mu = {_num(mu)}: beta >= mu at {over} of {_ticks(n)}"
            tension = int(np.sum(np.any(np.isposinf(b), axis=1)))
            line += f"; beta = inf (tension) at {_ticks(tension)}"
            lines.append(line)
        if "controller.task_error" in self:
            e = self["controller.task_error"][-1]
            if e.shape == (6,):
                lines.append(f"  task error at the last tick: position {_num(np.linalg.norm(e[:3]))} m, "
                             f"orientation {_num(np.linalg.norm(e[3:]))} rad (norms)")
        if "controller.solver_status" in self:
            st = self["controller.solver_status"]
            safe = int(np.sum((st < 0) | (st > 2)))
            lines.append(f"  ticks on the controller's safe output (solver_status not 0-2): {safe} of {n}")
        return "\n".join(lines)

    def at(self, t):
        """Row index of the tick nearest to time t."""
        return int(np.argmin(np.abs(self["time"] - t)))


def _num(x) -> str:
    """A float in 4 significant digits (``inf``, ``nan`` as such)."""
    return f"{float(x):.4g}"


def _ticks(k: int) -> str:
    return f"{k} tick" if k == 1 else f"{k} ticks"
