"""Variable time step after Monaghan & Kos (1999), as DualSPHysics.

``make_timestep(h, c0, cfl)`` returns ``timestep(acc, mu, kind) -> (dt, dt_f, dt_cv)``:

* dt_f  = min over FLUID a of sqrt(h / |acc_a|)         (acc (N, dim) float64, gravity included)
* dt_cv = min over all a of h / (c0 + mu_a)               (mu (N,) = max_b |h v_ab.r_ab/(r^2+eta^2)|)
* dt    = cfl * min(dt_f, dt_cv)

Parallel reductions (chunked, no races). With no fluid particle dt_f = inf. h, c0 and cfl are the
jitted reduction's arguments, not constants compiled into it: one compilation (about 4 s here, in
the disk cache after the first) serves every scene, where a kernel per (h, c0) recompiled for each.
"""
from __future__ import annotations

import math

import numba
import numpy as np
from numba import prange

_NCHUNK = 64


@numba.njit(cache=True, parallel=True)
def timestep_of(acc, mu, kind, h, c0, cfl):
    """(dt, dt_f, dt_cv) of the module doc."""
    n = acc.shape[0]
    dim = acc.shape[1]
    amax = np.zeros(_NCHUNK)
    mumax = np.zeros(_NCHUNK)
    step = (n + _NCHUNK - 1) // _NCHUNK
    for k in prange(_NCHUNK):
        a_loc = 0.0
        m_loc = 0.0
        for i in range(k * step, min(n, (k + 1) * step)):
            if mu[i] > m_loc:
                m_loc = mu[i]
            if kind[i] == 0:
                a2 = 0.0
                for d in range(dim):
                    a2 += acc[i, d] * acc[i, d]
                if a2 > a_loc:
                    a_loc = a2
        amax[k] = a_loc
        mumax[k] = m_loc
    a2max = amax.max()
    dt_f = math.sqrt(h / math.sqrt(a2max)) if a2max > 0.0 else np.inf
    dt_cv = h / (c0 + mumax.max())
    return cfl * min(dt_f, dt_cv), dt_f, dt_cv


def make_timestep(h: float, c0: float, cfl: float = 0.2):
    H, C0, CFL = float(h), float(c0), float(cfl)

    def timestep(acc, mu, kind):
        return timestep_of(acc, mu, kind, H, C0, CFL)

    return timestep
