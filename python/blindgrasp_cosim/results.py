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
    ``r["time"]`` → times. ``r.signals()`` lists the signal names."""

    def __init__(self, columns, data):
        self.columns = list(columns)
        self.data = np.asarray(data, dtype=float)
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

    def at(self, t):
        """Row index of the tick nearest to time t."""
        return int(np.argmin(np.abs(self["time"] - t)))
