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

from ._memo import memoize_factory
from .gather import make_gather
from .jit import kernel
from .smoothing import make_kernel


@memoize_factory
def make_shepard(dim: int, kernel_kind: str = "wendland", h: float = 1.0,
                 periodic_axis: int | None = None, period: float | None = None):
    w_ker, _ = make_kernel(kernel_kind, dim, h)
    THREE = dim == 3
    ZA = dim - 1
    W0 = w_ker(0.0)

    @numba.njit(cache=False, inline="always")
    def other_fluid(own, j, a):
        return a[2][j] != 0 or j == own

    @numba.njit(cache=False, inline="always")
    def pair(acc, own, j, dx, dy, dz, r2, a):
        rho, mass, _ = a
        wk = mass[j] * w_ker(math.sqrt(r2))
        return acc[0] + wk, acc[1] + wk / rho[j]

    fold = make_gather(pair, dim, h, periodic_axis, period, skip=other_fluid).fold

    @kernel(parallel=True)
    def shepard(pos, rho, mass, kind, slot, segs, rho_out):
        for i in prange(pos.shape[0]):
            if kind[i] != 0:
                rho_out[i] = rho[i]
                continue
            yi = pos[i, 1] if THREE else 0.0
            num, den = fold(i, pos[i, 0], yi, pos[i, ZA], segs, slot[i], pos,
                            (mass[i] * W0, mass[i] / rho[i] * W0), (rho, mass, kind))
            rho_out[i] = num / den

    return shepard
