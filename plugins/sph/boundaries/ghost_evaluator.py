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
The densities are written by ``kernels/wall_density.py``; this module gathers their inputs.

Ghost offsets come from the generation lattice (``generation.ghost_offsets``): the nearest open
lattice site of each solid site gives the normal, the wall surface lies half a site
beyond the last solid one, and the ghost is the particle mirrored across it.

``wall_function=True`` adds the walls' shear by the smooth-wall law of the wall
(``kernels/wall_shear.py``) at the ghost nodes of the first boundary layer (the particles dp/2
under the wall surface; their ghosts lie dp/2 above it), from the Shepard fluid velocity there.
The rates' viscous terms between fluid and boundary particles are then left out by the caller
(``visc_bound=0``), so the wall's shear is counted once.

``own_pressure=True`` (``solver.sph.mdbc_own_pressure``) puts a floor under the boundary particles
within h of the wall surface: at least the pressure their own fluid neighbours give (Shepard
pressure plus the hydrostatic difference, Adami et al. 2012's wall pressure with rho0 and no wall
acceleration). A ghost node deep in the fluid does not see fluid that has reached into the wall
(a thin jet up a wall, water drawn into a corner of three walls); the particles it reaches do. With
pressures from the ghosts alone, a fluid particle inside the wall feels only the hydrostatic
gradient that balances gravity and nothing that pushes it out.
"""

from __future__ import annotations

import numpy as np

from ..integrator import ForceEvaluator
from ..kernels.eos import make_tait
from ..kernels.ghost import make_ghost_density
from ..kernels.interpolate import make_interpolator
from ..kernels.wall_density import make_wall_density
from ..kernels.wall_shear import make_wall_shear

GHOST_WET = 0.1  # kernel sum at the ghost below which the boundary particle is dry (rho0)
DET_LIMIT = 1e-3  # first-order fit's determinant below which the Shepard density is used
FIRST_LAYER = 1.5  # ghost offsets under this many dp: the first layer (offset dp), not corners (1.83 dp)


def _ghost_length(state):
    """|ghost offset| per particle (0 for fluid). Fixed per particle: computed once, kept in
    ``state.extra`` and so permuted (and checkpointed) with the state."""
    if "_ghost_len" not in state.extra:
        state.extra["_ghost_len"] = np.sqrt((state.extra["ghost"] ** 2).sum(axis=1))
    return state.extra["_ghost_len"]


class GhostDensityEvaluator(ForceEvaluator):
    """A ForceEvaluator that sets boundary densities from their ghost nodes after each rebuild."""

    def __init__(self, base: ForceEvaluator, *, dim, kernel, h, rho0, c0, g, gamma=7.0, periodic_axis=None,
                 period=None, order=0, wall_function=False, nu=1.0e-6, dp=None, own_pressure=False):
        self.__dict__.update(base.__dict__)
        if order not in (0, 1):
            raise ValueError(f"mdbc order must be 0 or 1, got {order!r}")
        reach = self.grid.reach
        self.sample, _, _ = make_interpolator(dim, kernel, h, periodic_axis, period, reach)
        self.linear = make_ghost_density(dim, kernel, h, periodic_axis, period, reach) if order == 1 else None
        _, _, self._press = make_tait(rho0, c0, gamma)
        self._from_ghost, self._from_linear, self._raise = make_wall_density(rho0, c0, gamma, g)
        self.rho0, self.g = float(rho0), float(g)
        if wall_function and dp is None:
            raise ValueError("the wall function needs dp")
        self.wall = make_wall_shear(dim, kernel, h, periodic_axis, period, reach) if wall_function else None
        self.nu, self.dp, self.h = float(nu), dp, float(h)
        self.own_pressure = bool(own_pressure)
        self._nodes = None  # the first layer's wall nodes at the last rebuild (see _set_wall_nodes)

    def neighbours(self, state):
        cl = super().neighbours(state)
        ghost = state.extra["ghost"]
        bnd = state.kind != 0
        idx = np.flatnonzero(bnd)
        pts = np.ascontiguousarray(state.pos[bnd] + ghost[bnd])
        g = self.grid
        if self.linear is not None:
            nb = idx.shape[0]
            rho_g, grad, order = np.empty(nb), np.empty((nb, state.dim)), np.empty(nb, np.int64)
            self.linear(pts, np.ascontiguousarray(-ghost[bnd]), state.pos, state.rho, state.mass, state.kind,
                        cl.cell_start, cl.cell_end, g.lo, g.inv_cell, g.ncell, GHOST_WET, DET_LIMIT, rho_g, grad,
                        order)
            self._from_linear(state.rho, idx, rho_g, order)
            if self.own_pressure:
                press = np.empty_like(state.rho)
                self._press(state.rho, press)
                self._raise_to_own(state, cl, press)
            if self.wall is not None:
                self._sample_wall_nodes(state, cl, bnd, pts)
            return cl
        press = np.empty_like(state.rho)
        self._press(state.rho, press)
        nb = pts.shape[0]
        p = np.zeros(nb)
        v = np.zeros((nb, state.dim))
        ks = np.zeros(nb)
        solid = np.zeros(nb)
        # kc_limit 0: every ghost node is "wet" here, _from_ghost applies GHOST_WET itself
        self.sample(pts, state.pos, state.vel, state.rho, press, state.mass, state.kind, cl.cell_start,
                    cl.cell_end, g.lo, g.inv_cell, g.ncell, 0.0, 1.0, p, v, ks, solid)
        self._from_ghost(state.rho, idx, np.ascontiguousarray(ghost[bnd, -1]), p, ks, GHOST_WET)
        if self.own_pressure:
            self._raise_to_own(state, cl, press)
        if self.wall is not None:
            first = self._first_layer(state, bnd)
            self._set_wall_nodes(state, bnd, first, pts[first], v[first], ks[first])
        return cl

    def _raise_to_own(self, state, cl, press):
        """``own_pressure``: no boundary particle within h of the wall surface (half its ghost offset)
        has a pressure under what its own fluid neighbours give: their Shepard pressure plus the
        hydrostatic difference to it (Adami et al. 2012). Deeper particles reach fluid only once it
        has crossed the nearer ones. Leaving them out halves what the floor costs in 3-D: Kleefsman
        at dp 0.05 m, 1.28 times plain mDBC per step over every boundary particle, 1.14 over these."""
        gl = _ghost_length(state)
        idx = np.flatnonzero((state.kind != 0) & (gl > 0.0) & (gl < 2.0 * self.h))
        za = state.dim - 1
        ph = press + self.rho0 * self.g * state.pos[:, za]
        pts = np.ascontiguousarray(state.pos[idx])
        nb = pts.shape[0]
        p, v, ks, solid = np.zeros(nb), np.zeros((nb, state.dim)), np.zeros(nb), np.zeros(nb)
        g = self.grid
        self.sample(pts, state.pos, state.vel, state.rho, ph, state.mass, state.kind, cl.cell_start,
                    cl.cell_end, g.lo, g.inv_cell, g.ncell, 0.0, 1.0, p, v, ks, solid)
        self._raise(state.rho, idx, np.ascontiguousarray(state.pos[idx, za]), p, ks)

    def _first_layer(self, state, bnd):
        """Mask over the boundary particles: those of the first layer (ghost offset about dp)."""
        gl = _ghost_length(state)[bnd]
        return (gl > 0.0) & (gl < FIRST_LAYER * self.dp)

    def _sample_wall_nodes(self, state, cl, bnd, pts):
        """The fluid velocity and kernel sum at the first layer's ghost nodes (the first-order path)."""
        first = self._first_layer(state, bnd)
        nodes = np.ascontiguousarray(pts[first])
        k = nodes.shape[0]
        p, v, ks, solid = np.zeros(k), np.zeros((k, state.dim)), np.zeros(k), np.zeros(k)
        g = self.grid
        self.sample(nodes, state.pos, state.vel, state.rho, state.rho, state.mass, state.kind, cl.cell_start,
                    cl.cell_end, g.lo, g.inv_cell, g.ncell, 0.0, 1.0, p, v, ks, solid)
        self._set_wall_nodes(state, bnd, first, nodes, v, ks)

    def _set_wall_nodes(self, state, bnd, first, nodes, v, ks):
        """The wall function's inputs for this rebuild: the first layer's indices, ghost nodes, unit
        normals, node distances from the wall (half the ghost offset), fluid velocity and kernel sum."""
        idx = np.flatnonzero(bnd)[first]
        off = state.extra["ghost"][idx]
        gl = _ghost_length(state)[idx]
        self._nodes = (idx, np.ascontiguousarray(nodes), off / gl[:, None], 0.5 * gl, np.ascontiguousarray(v), ks)

    def __call__(self, state, shepard=False):
        b = super().__call__(state, shepard)
        if self.wall is None:
            return b
        idx, nodes, normal, y, v, ks = self._nodes
        area = np.full(idx.shape[0], self.dp ** (state.dim - 1))
        tau = np.empty(idx.shape[0])  # tau/rho at each node (not kept)
        cl, g = self.cells, self.grid
        self.wall(nodes, normal, y, np.ascontiguousarray(state.vel[idx]), area, v, ks, GHOST_WET, self.nu, self.rho0,
                  state.pos, state.rho, state.kind, cl.cell_start, cl.cell_end, g.lo, g.inv_cell, g.ncell, b.acc, tau)
        return b
