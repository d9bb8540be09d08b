"""Analysis of wave records (solver-agnostic): individual waves by zero up-crossing.

Used by the verification tests of the SPH paddle and the OpenFOAM inlet, and by the
figures that compare the two solvers' wave trains.
"""

from __future__ import annotations

import numpy as np


def zero_crossing_waves(t, eta, t0: float = -np.inf, t1: float = np.inf, mean: float | None = None):
    """Individual waves of a record by zero up-crossing analysis over [t0, t1].

    The record is taken relative to ``mean`` (default: its mean over the window); a
    wave runs from one up-crossing to the next (crossing times linearly interpolated),
    both inside the window. Returns a list of dicts: start, end, period, crest, trough,
    height (crest - trough), crest_time.
    """
    t = np.asarray(t, float)
    e = np.asarray(eta, float)
    m = (t >= t0) & (t <= t1) & np.isfinite(e)
    t, e = t[m], e[m]
    if len(t) < 3:
        return []
    ref = float(e.mean()) if mean is None else float(mean)
    d = e - ref
    up = np.nonzero((d[:-1] < 0) & (d[1:] >= 0))[0]
    tc = t[up] - d[up] * (t[up + 1] - t[up]) / (d[up + 1] - d[up])
    out = []
    for a, b, ta, tb in zip(up[:-1], up[1:], tc[:-1], tc[1:]):
        seg = slice(a + 1, b + 1)
        k = int(np.argmax(d[seg]))
        out.append({"start": float(ta), "end": float(tb), "period": float(tb - ta), "crest": float(d[seg].max()),
                    "trough": float(d[seg].min()), "height": float(d[seg].max() - d[seg].min()),
                    "crest_time": float(t[seg][k])})
    return out
