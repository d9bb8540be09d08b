"""First-order ghost-node density for mDBC (English et al. 2021, their eqs. 8-12).

``make_ghost_density(dim, kernel_kind, h, periodic_axis=None, period=None, reach=1)`` returns
``ghost_density(points, back, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
wet_limit, det_limit, rho_out, grad_out, order_out)``, jitted and parallel over the points.

At each ghost node ``g`` (points (P, dim)) the fluid particles ``j`` within 2h give, with
``V_j = m_j / rho_j``, ``W_j = W(|x_g - x_j|)`` and ``G_j = grad_g W_j``, the linear system

    [ sum V W      -sum V W d^T   ] [rho_g   ]   [ sum m W ]
    [ sum V G      -sum V G d^T   ] [grad rho] = [ sum m G ],      d = x_g - x_j,

which a linear density field satisfies exactly (rho_j = rho_g - d . grad rho). With a full
support the matrix is the identity, so its determinant is dimensionless (about 1 there, small
where the fluid covers a thin band of the support). Then, ``back`` (P, dim) being the vector from
the ghost node to its boundary particle:

* ``sum V W < wet_limit``: dry, ``rho_out = 0`` and ``order_out = -1`` (the caller gives rho0);
* ``|det| >= det_limit``: first order, ``rho_out = rho_g + back . grad rho``, ``order_out = 1``;
* otherwise the Shepard density ``sum m W / sum V W``, ``order_out = 0``.

``grad_out`` (P, dim) holds grad rho where the order is 1 and 0 elsewhere. DualSPHysics uses the
same ladder with ``det_limit = 1e-3``. The cell arguments are as in ``interpolate``.
"""
from __future__ import annotations

import math

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .gather import make_gather
from .jit import kernel
from .smoothing import make_kernel


@numba.njit(cache=True)
def solve_small(a, b):
    """Solve a x = b in place for a small dense system (Gaussian elimination, partial pivoting).
    Returns the determinant of ``a``; ``b`` holds x when the determinant is not 0."""
    n = b.shape[0]
    det = 1.0
    for c in range(n):
        p = c
        for r in range(c + 1, n):
            if abs(a[r, c]) > abs(a[p, c]):
                p = r
        if a[p, c] == 0.0:
            return 0.0
        if p != c:
            det = -det
            for k in range(n):
                a[c, k], a[p, k] = a[p, k], a[c, k]
            b[c], b[p] = b[p], b[c]
        det *= a[c, c]
        for r in range(c + 1, n):
            f = a[r, c] / a[c, c]
            for k in range(c, n):
                a[r, k] -= f * a[c, k]
            b[r] -= f * b[c]
    for c in range(n - 1, -1, -1):
        s = b[c]
        for k in range(c + 1, n):
            s -= a[c, k] * b[k]
        b[c] = s / a[c, c]
    return det


@memoize_factory
def make_ghost_density(dim: int, kernel_kind: str = "wendland", h: float = 1.0,
                       periodic_axis: int | None = None, period: float | None = None, reach: int = 1):
    w_ker, f_ker = make_kernel(kernel_kind, dim, h)
    THREE = dim == 3
    ZA = dim - 1
    N = dim + 1

    @numba.njit(cache=False, inline="always")
    def solid(own, j, data):
        return data[2][j] != 0

    @numba.njit(cache=False, inline="always")
    def moments(acc, own, j, dx, dy, dz, r2, data):
        """acc = (a, b, d, grad): the system's matrix and right-hand side, and two scratch vectors."""
        a, b, d, grad = acc
        rho, mass, _ = data
        r = math.sqrt(r2)
        v = mass[j] / rho[j]
        w = w_ker(r)
        fr = f_ker(r)
        d[0] = dx
        d[ZA] = dz
        if THREE:
            d[1] = dy
        for c in range(dim):
            grad[c] = fr * d[c]
        a[0, 0] += v * w
        b[0] += mass[j] * w
        for c in range(dim):
            a[0, 1 + c] -= v * w * d[c]
            a[1 + c, 0] += v * grad[c]
            b[1 + c] += mass[j] * grad[c]
            for e in range(dim):
                a[1 + c, 1 + e] -= v * grad[c] * d[e]
        return acc

    moments_at = make_gather(moments, dim, h, periodic_axis, period, reach, skip=solid).fold_at

    @kernel(parallel=True)
    def ghost_density(points, back, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
                      wet_limit, det_limit, rho_out, grad_out, order_out):
        for k in prange(points.shape[0]):
            a = np.zeros((N, N))
            b = np.zeros(N)
            moments_at(0, points[k], cell_start, cell_end, lo, inv_cell, ncell, pos,
                       (a, b, np.empty(dim), np.empty(dim)), (rho, mass, kind))
            for c in range(dim):
                grad_out[k, c] = 0.0
            shep = a[0, 0]
            if shep < wet_limit or shep <= 0.0:
                rho_out[k] = 0.0
                order_out[k] = -1
                continue
            rho_shep = b[0] / shep
            det = solve_small(a, b)
            if abs(det) >= det_limit:
                r_b = b[0]
                for c in range(dim):
                    grad_out[k, c] = b[1 + c]
                    r_b += back[k, c] * b[1 + c]
                rho_out[k] = r_b
                order_out[k] = 1
            else:
                rho_out[k] = rho_shep
                order_out[k] = 0

    return ghost_density
