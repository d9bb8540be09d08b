"""Boundary-particle densities of mDBC: what ``boundary.GhostDensityEvaluator`` writes into ``rho``.

``make_wall_density(rho0, c0, gamma, g)`` returns three jitted functions over the boundary
particles ``idx`` (int64, indices into the (N,) ``rho``), each written in place:

* ``from_ghost(rho, idx, ghost_z, p_ghost, ks, wet)``, zeroth order: the Shepard fluid pressure
  at the ghost node plus the hydrostatic difference down to the particle,
  ``rho[idx[k]] = Tait^-1(max(p_ghost[k] + rho0 g ghost_z[k], 0))``, where ``ghost_z`` is the
  ghost offset's vertical component (the ghost lies above a floor, level with a side wall);
  ``rho0`` where the ghost is dry (kernel sum ``ks[k] < wet``);
* ``from_linear(rho, idx, rho_ghost, order)``, first order: the density the ghost's fit
  extrapolated to the particle, floored at ``rho0``; ``rho0`` where the fit found no fluid
  (``order[k] < 0``);
* ``raise_to_own(rho, idx, z, p_own, ks_own)``, the ``mdbc_own_pressure`` floor (Adami et al.
  2012, with rho0 for the fluid's density and no wall acceleration):
  ``rho[idx[k]] = max(rho[idx[k]], Tait^-1(p_own[k] - rho0 g z[k]))`` where the particle has
  fluid neighbours (``ks_own[k] > 0``) and that pressure is positive; ``p_own`` is the Shepard
  mean of ``p + rho0 g z`` over them and ``z`` the particle's height.

Tait^-1 is ``make_tait``'s ``density``.
"""
from __future__ import annotations

from numba import prange

from ._memo import memoize_factory
from .eos import make_tait
from .jit import kernel


@memoize_factory
def make_wall_density(rho0: float, c0: float, gamma: float = 7.0, g: float = 9.81):
    _, density, _ = make_tait(rho0, c0, gamma)
    RHO0 = float(rho0)
    RHO0_G = RHO0 * float(g)

    @kernel(parallel=True)
    def from_ghost(rho, idx, ghost_z, p_ghost, ks, wet):
        for k in prange(idx.shape[0]):
            if ks[k] < wet:
                rho[idx[k]] = RHO0
                continue
            p = p_ghost[k] + RHO0_G * ghost_z[k]
            rho[idx[k]] = density(p if p > 0.0 else 0.0)

    @kernel(parallel=True)
    def from_linear(rho, idx, rho_ghost, order):
        for k in prange(idx.shape[0]):
            r = rho_ghost[k] if order[k] >= 0 else RHO0
            rho[idx[k]] = r if r > RHO0 else RHO0

    @kernel(parallel=True)
    def raise_to_own(rho, idx, z, p_own, ks_own):
        for k in prange(idx.shape[0]):
            if ks_own[k] <= 0.0:
                continue
            p = p_own[k] - RHO0_G * z[k]
            if p <= 0.0:
                continue
            r = density(p)
            if r > rho[idx[k]]:
                rho[idx[k]] = r

    return from_ghost, from_linear, raise_to_own
