"""Shepard density filter (zeroth-order density re-initialisation), as DualSPHysics.

``make_shepard(dim, kernel_kind, h, periodic_axis=None, period=None)`` returns jitted
``shepard(pos, rho, mass, kind, slot, segs, rho_out)``: for FLUID a,

    rho_a <- sum_b m_b W_ab / sum_b (m_b / rho_b) W_ab,   b = fluid neighbours of a, self included;

boundary particles are copied unchanged. ``rho_out`` (N,) float64 must not alias ``rho``.
Apply every N steps (the thesis used 30) after a cell build.
"""
from __future__ import annotations

import math

import numba
from numba import prange

from .cells import make_separation
from .smoothing import make_kernel
from ._memo import memoize_factory


@memoize_factory
def make_shepard(dim: int, kernel_kind: str = "wendland", h: float = 1.0,
                 periodic_axis: int | None = None, period: float | None = None):
    w_ker, _ = make_kernel(kernel_kind, dim, h)
    THREE = dim == 3
    ZA = dim - 1
    SUPP2 = (2.0 * float(h)) ** 2
    W0 = w_ker(0.0)
    separation = make_separation(dim, periodic_axis, period)

    @numba.njit(cache=False, parallel=True)
    def shepard(pos, rho, mass, kind, slot, segs, rho_out):
        nseg = segs.shape[1]
        for i in prange(pos.shape[0]):
            if kind[i] != 0:
                rho_out[i] = rho[i]
                continue
            xi = pos[i, 0]
            zi = pos[i, ZA]
            yi = pos[i, 1] if THREE else 0.0
            num = mass[i] * W0
            den = mass[i] / rho[i] * W0
            c = slot[i]
            for s in range(nseg):
                for j in range(segs[c, s, 0], segs[c, s, 1]):
                    if kind[j] != 0 or j == i:
                        continue
                    dx, dy, dz, r2 = separation(xi, yi, zi, pos, j)
                    if r2 >= SUPP2:
                        continue
                    wk = mass[j] * w_ker(math.sqrt(r2))
                    num += wk
                    den += wk / rho[j]
            rho_out[i] = num / den

    return shepard
