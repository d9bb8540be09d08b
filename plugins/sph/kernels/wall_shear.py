"""Wall shear from the smooth-wall law of the wall, applied at mDBC's ghost nodes (a wall function).

At the particle scale the wall's boundary layer is unresolved: a swash tongue one or two particles
thick slides over a viscous sublayer of a fraction of a millimetre. The wall's viscous terms in
``rates`` (the artificial viscosity's and the laminar term's fluid-boundary pairs) then set a
shear from the velocity difference across dp with a numerical viscosity (alpha h c0 / 8 is about
500 times water's at dp 0.015 m). A wall function replaces them by the shear the law of the wall
gives for the velocity the fluid has at a known distance from the wall.

``make_wall_shear(dim, kernel_kind, h, periodic_axis=None, period=None, reach=1)`` returns the
jitted ``wall_shear(nodes, normal, y, v_wall, area, v_node, ks, wet, nu, rho0, pos, rho, kind,
cell_start, cell_end, lo, inv_cell, ncell, acc, tau_out)``:

* per wall node k (the ghost node of a boundary particle of the first layer): ``nodes`` (K, dim)
  its position, ``normal`` (K, dim) the wall's unit normal into the fluid, ``y`` (K,) its distance
  from the wall surface, ``v_wall`` (K, dim) the wall's velocity, ``area`` (K,) the wall area the
  particle stands for (dp^(dim-1); per metre in 2-D), ``v_node`` (K, dim) and ``ks`` (K,) the
  Shepard fluid velocity and the fluid kernel sum at the node (``make_interpolator``'s
  ``sample_points``);
* U = |u_t|, u_t the tangential part of v_node - v_wall; u_tau solves Spalding's (1961) law
  (``friction_velocity``), tau/rho = u_tau^2, written to ``tau_out[k]`` (0 where ks < wet);
* the force -rho0 u_tau^2 area u_t/U is shared among the fluid particles b around the node by
  V_b W(|r_b - node|) / ks, so that their momentum changes by exactly the wall's shear:
  ``acc[b] += -rho0 u_tau^2 area (u_t/U) W_b / (rho_b ks)``.

The scatter runs serially over the nodes (their shares overlap).
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ._memo import memoize_factory
from .gather import make_gather
from .jit import kernel
from .smoothing import make_kernel

KAPPA = 0.41
B_LOG = 5.2
_EKB = math.exp(-KAPPA * B_LOG)


@numba.njit(cache=True)
def spalding_yplus(uplus):
    """y+ of Spalding's law: u+ + e^(-kappa B) (e^(kappa u+) - 1 - kappa u+ - (kappa u+)^2/2 - (kappa u+)^3/6)."""
    k = KAPPA * uplus
    return uplus + _EKB * (math.exp(k) - 1.0 - k - 0.5 * k * k - k * k * k / 6.0)


@numba.njit(cache=True)
def friction_velocity(U, y, nu):
    """u_tau [m s-1] with U / u_tau = u+ and y u_tau / nu = spalding_yplus(u+), for speed U at distance y.

    U re = U y / nu = u+ y+, and u+ y+(u+) rises monotonically with u+: bisection on u+ in (0, 100].
    """
    if U <= 0.0:
        return 0.0
    re = U * y / nu
    lo = 0.0
    hi = 100.0
    for _ in range(45):  # u+ to 100 / 2^45 = 3e-12
        mid = 0.5 * (lo + hi)
        if mid * spalding_yplus(mid) < re:
            lo = mid
        else:
            hi = mid
    uplus = 0.5 * (lo + hi)
    return U / uplus


@memoize_factory
def make_wall_shear(dim: int, kernel_kind: str = "wendland", h: float = 1.0,
                    periodic_axis: int | None = None, period: float | None = None, reach: int = 1):
    w_ker, _ = make_kernel(kernel_kind, dim, h)
    DIM = dim

    @numba.njit(cache=False, inline="always")
    def solid(own, j, data):
        return data[1][j] != 0

    @numba.njit(cache=False, inline="always")
    def share(acc, own, j, dx, dy, dz, r2, data):
        # own = (c, ut): the node's force coefficient and tangential velocity; scatter into acc[j]
        c, ut = own
        rho, _, acc_out = data
        f = c * w_ker(math.sqrt(r2)) / rho[j]
        for d in range(DIM):
            acc_out[j, d] += f * ut[d]
        return acc

    share_at = make_gather(share, dim, h, periodic_axis, period, reach, skip=solid).fold_at

    @kernel()
    def wall_shear(nodes, normal, y, v_wall, area, v_node, ks, wet, nu, rho0, pos, rho, kind, cell_start,
                   cell_end, lo, inv_cell, ncell, acc, tau_out):
        ut = np.empty(DIM)
        for k in range(nodes.shape[0]):
            tau_out[k] = 0.0
            if ks[k] < wet:
                continue
            un = 0.0
            for d in range(DIM):
                un += (v_node[k, d] - v_wall[k, d]) * normal[k, d]
            U2 = 0.0
            for d in range(DIM):
                ut[d] = v_node[k, d] - v_wall[k, d] - un * normal[k, d]
                U2 += ut[d] * ut[d]
            if U2 <= 0.0:
                continue
            U = math.sqrt(U2)
            u_tau = friction_velocity(U, y[k], nu)
            tau = u_tau * u_tau
            tau_out[k] = tau
            c = -rho0 * tau * area[k] / (U * ks[k])
            share_at((c, ut), nodes[k], cell_start, cell_end, lo, inv_cell, ncell, pos, 0, (rho, kind, acc))

    return wall_shear
