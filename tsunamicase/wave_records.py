"""Analysis of wave records (solver-agnostic): individual waves by zero up-crossing, and the incident
and reflected waves from two gauges (Goda & Suzuki 1976).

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


def harmonic(t, eta, period: float, t0: float, t1: float) -> complex:
    """Complex amplitude B of the record's component at ``period`` over [t0, t1]: the least-squares
    fit eta ~ m + Re(B e^{i w t}), w = 2 pi / period (use a whole number of periods)."""
    t = np.asarray(t, float)
    e = np.asarray(eta, float)
    sel = (t >= t0) & (t <= t1) & np.isfinite(e)
    w = 2.0 * np.pi / period
    a = np.column_stack([np.ones(sel.sum()), np.cos(w * t[sel]), np.sin(w * t[sel])])
    (_, c, s), *_ = np.linalg.lstsq(a, e[sel], rcond=None)
    return complex(c, -s)


def incident_reflected(t, eta1, eta2, x1: float, x2: float, k: float, period: float, t0: float, t1: float):
    """(incident, reflected) amplitudes [m] at ``period`` from two gauges at x1 < x2 (Goda & Suzuki 1976):
    eta(x, t) = Re[(a_I e^{-ikx} + a_R e^{ikx}) e^{iwt}], the waves travelling to +x and -x; k the
    wavenumber. Ill-posed where k (x2 - x1) is near a multiple of pi: a quarter wavelength apart is best."""
    if abs(np.sin(k * (x2 - x1))) < 0.1:
        raise ValueError(f"gauges {x2 - x1:.3g} m apart, k dx = {k * (x2 - x1):.3g}: too near a multiple of pi "
                         "to separate the waves (a quarter wavelength apart is best)")
    b = np.array([harmonic(t, eta1, period, t0, t1), harmonic(t, eta2, period, t0, t1)])
    m = np.array([[np.exp(-1j * k * x1), np.exp(1j * k * x1)], [np.exp(-1j * k * x2), np.exp(1j * k * x2)]])
    a_i, a_r = np.linalg.solve(m, b)
    return float(abs(a_i)), float(abs(a_r))
