"""Tait equation of state: p = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma.

``make_tait(rho0, c0, gamma=7)`` returns ``(pressure, density, pressure_all)``:

* ``pressure(rho) -> p`` and ``density(p) -> rho`` (inverse, rho = rho0 (1 + p/B)^(1/gamma)),
  jitted scalar functions (usable inside other kernels);
* ``pressure_all(rho, out)``: parallel, ``out[i] = pressure(rho[i])`` for (N,) float64 arrays.

``tait_B(rho0, c0, gamma)`` gives B. ``hydrostatic_density(depth, rho0, c0, g, gamma)`` (numpy)
is the density whose Tait pressure equals rho0 g depth (the usual hydrostatic initialisation).
"""
from __future__ import annotations

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .jit import kernel


def tait_B(rho0: float, c0: float, gamma: float = 7.0) -> float:
    return c0 * c0 * rho0 / gamma


@numba.njit(cache=False, inline="always")
def tait_pressure(rho, inv_rho0, b, gamma):
    """B ((rho/rho0)^gamma - 1), by multiplications where gamma is 7 (a constant where the caller's is)."""
    x = rho * inv_rho0
    if gamma == 7.0:
        x2 = x * x
        return b * (x2 * x2 * x2 * x - 1.0)
    return b * (x**gamma - 1.0)


@memoize_factory
def make_tait(rho0: float, c0: float, gamma: float = 7.0):
    RHO0 = float(rho0)
    INV_RHO0 = 1.0 / RHO0
    G = float(gamma)
    INV_G = 1.0 / G
    B = tait_B(RHO0, float(c0), G)

    @kernel()
    def pressure(rho):
        return tait_pressure(rho, INV_RHO0, B, G)

    @kernel()
    def density(p):
        return RHO0 * (1.0 + p / B) ** INV_G

    @kernel(parallel=True)
    def pressure_all(rho, out):
        for i in prange(rho.shape[0]):
            out[i] = pressure(rho[i])

    return pressure, density, pressure_all


def hydrostatic_density(depth, rho0: float, c0: float, g: float, gamma: float = 7.0):
    """rho such that Tait p(rho) = rho0 * g * depth (depth >= 0 below the free surface)."""
    B = tait_B(rho0, c0, gamma)
    return rho0 * (1.0 + rho0 * abs(g) * np.asarray(depth, np.float64) / B) ** (1.0 / gamma)
