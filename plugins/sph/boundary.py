"""Boundary-particle density by ghost nodes (``boundary: mdbc``), after English et al. (2021).

Plain DBC evolves a boundary particle's density by the continuity equation. After a
violent impact the wall particles keep the density the impact gave them while the
fluid draws back, so the wall repels the fluid across a gap of 2-3 dp and the fluid
next to it reads a pressure far below what the wall feels (measured on
dambreak_wall_2d: wall particles at 4.5 rho g H next to fluid at 0.3 rho g H).

mDBC mirrors every boundary particle across the wall surface into the fluid (its
*ghost node*), interpolates the fluid there and gives the boundary particle that
state. Here the Shepard-normalised fluid pressure at the ghost node, plus the
hydrostatic difference between the ghost and the particle, sets the particle's
density through the inverse Tait equation (dry ghosts: rho0). That is the zeroth-order
(Shepard) variant, ``mdbc_order: 0``. ``mdbc_order: 1`` is English et al.'s first-order one
(``kernels/ghost.py``): the density and its gradient at the ghost from a kernel-corrected linear
fit, extrapolated back to the particle, falling back to the Shepard density where the fluid
fills too thin a band of the ghost's support (DualSPHysics' determinant limit, 1e-3). Both
clamp the particle's pressure at 0 (density >= rho0), as DBC's wall does not pull the fluid.

Ghost offsets come from the generation lattice (``generation.ghost_offsets``): the nearest open
lattice site of each solid site gives the normal, the wall surface lies half a site
beyond the last solid one, and the ghost is the particle mirrored across it.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import prange

from .integrator import ForceEvaluator
from .kernels.eos import make_tait
from .kernels.ghost import make_ghost_density
from .kernels.interpolate import make_interpolator

GHOST_WET = 0.1  # kernel sum at the ghost below which the boundary particle is dry (rho0)
DET_LIMIT = 1e-3  # first-order fit's determinant below which the Shepard density is used


@numba.njit(cache=True, parallel=True)
def _set_boundary_density(rho, kind, pos, ghost, p_ghost, ks, rho0, g, B, inv_gamma, wet):
    za = pos.shape[1] - 1
    m = 0
    for i in range(kind.shape[0]):
        if kind[i] != 0:
            m += 1
    idx = np.empty(m, np.int64)
    m = 0
    for i in range(kind.shape[0]):
        if kind[i] != 0:
            idx[m] = i
            m += 1
    for k in prange(m):
        i = idx[k]
        if ks[k] < wet:
            rho[i] = rho0
            continue
        p = p_ghost[k] + rho0 * g * ghost[i, za]  # the ghost lies above (floor) or level (side wall)
        if p < 0.0:
            p = 0.0
        rho[i] = rho0 * (1.0 + p / B) ** inv_gamma


@numba.njit(cache=True, parallel=True)
def _set_boundary_density_linear(rho, idx, rho_ghost, order, rho0):
    for k in prange(idx.shape[0]):
        r = rho_ghost[k] if order[k] >= 0 else rho0
        rho[idx[k]] = r if r > rho0 else rho0


class GhostDensityEvaluator(ForceEvaluator):
    """A ForceEvaluator that sets boundary densities from their ghost nodes after each rebuild."""

    def __init__(self, base: ForceEvaluator, *, dim, kernel, h, rho0, c0, g, gamma=7.0, periodic_axis=None,
                 period=None, order=0):
        self.__dict__.update(base.__dict__)
        if order not in (0, 1):
            raise ValueError(f"mdbc order must be 0 or 1, got {order!r}")
        reach = self.grid.reach
        self.sample, _, _ = make_interpolator(dim, kernel, h, periodic_axis, period, reach)
        self.linear = make_ghost_density(dim, kernel, h, periodic_axis, period, reach) if order == 1 else None
        _, _, self._press = make_tait(rho0, c0, gamma)
        self.rho0, self.g = float(rho0), float(g)
        self.B = c0 ** 2 * rho0 / gamma
        self.inv_gamma = 1.0 / gamma

    def neighbours(self, state):
        cl = super().neighbours(state)
        ghost = state.extra["ghost"]
        bnd = state.kind != 0
        pts = np.ascontiguousarray(state.pos[bnd] + ghost[bnd])
        g = self.grid
        if self.linear is not None:
            idx = np.flatnonzero(bnd)
            nb = idx.shape[0]
            rho_g, grad, order = np.empty(nb), np.empty((nb, state.dim)), np.empty(nb, np.int64)
            self.linear(pts, np.ascontiguousarray(-ghost[bnd]), state.pos, state.rho, state.mass, state.kind,
                        cl.cell_start, cl.cell_end, g.lo, g.inv_cell, g.ncell, GHOST_WET, DET_LIMIT, rho_g, grad,
                        order)
            _set_boundary_density_linear(state.rho, idx, rho_g, order, self.rho0)
            return cl
        press = np.empty_like(state.rho)
        self._press(state.rho, press)
        nb = pts.shape[0]
        p = np.zeros(nb)
        v = np.zeros((nb, state.dim))
        ks = np.zeros(nb)
        solid = np.zeros(nb)
        # kc_limit 0: every ghost node is "wet" here, _set_boundary_density applies GHOST_WET itself
        self.sample(pts, state.pos, state.vel, state.rho, press, state.mass, state.kind, cl.cell_start,
                    cl.cell_end, g.lo, g.inv_cell, g.ncell, 0.0, 1.0, p, v, ks, solid)
        _set_boundary_density(state.rho, state.kind, state.pos, ghost, p, ks, self.rho0, self.g, self.B,
                              self.inv_gamma, GHOST_WET)
        return cl
