"""SPH interpolation at arbitrary points (probes) and free-surface elevation (gauges).

Values use FLUID particles only, as DualSPHysics' MeasureTool.

``make_interpolator(dim, kernel_kind, h, periodic_axis=None, period=None)`` returns
``(sample_points, kernel_sum_points, elevation)``, all jitted and parallel over points:

* ``sample_points(points, pos, vel, rho, press, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
  kc_limit, open_min, p_out, v_out, ksum_out, solid_out)``: points (P, dim) float64. With
  ``S = sum_b (m_b/rho_b) W(|x - r_b|)`` over the fluid (the kernel sum, written to ksum_out (P,)),
  ``p_out[k] = sum_b P_b W_b (m_b/rho_b) / S`` and ``v_out[k, :]`` likewise (Shepard-normalised),
  or 0 where the point is dry (DualSPHysics' dummy value). One pass over the neighbours also sums
  the BOUNDARY particles, ``S_s`` (written to solid_out (P,)), when ``open_min < 1``: the share of
  the support that solid walls fill. The point is dry where ``S < kc_limit * max(1 - S_s,
  open_min)``: the fluid must fill ``kc_limit`` of what the walls leave open. ``open_min >= 1``
  is DualSPHysics' plain KClimit rule ``S < kc_limit`` (S_s is then not computed, solid_out 0).
  ``p_out`` (P,), ``v_out`` (P, dim) float64.
* ``kernel_sum_points(points, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, out)``:
  S only.
* ``elevation(gauges, z0, z1, dz, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, threshold,
  out)``: gauges (G, dim-1) float64 = the horizontal position (x) or (x, y) of each vertical
  line; z0, z1 (G,) float64 the bottom (bed) and top of the scan; dz the scan step (dp/2).
  S is sampled at z0, z0+dz, ... <= z1; ``out[g]`` (G,) is the top of the lowest wet stretch:
  scanning up from z0, the last sample of the first run of samples with S >= threshold (0.5),
  refined by linear interpolation of S to the crossing with the dry sample above it; z0 when no
  sample is wet; z1 when the stretch reaches the top. Water above a dry gap (a splash crossing
  the line) is not counted, as a wire gauge does not count it.

``lo, inv_cell, ncell`` are ``CellGrid.lo, .inv_cell, .ncell`` and ``reach`` must be the grid's;
``cell_start, cell_end`` are ``CellList.cell_start, .cell_end`` of the current (sorted) particle
arrays. Points outside the grid box are clamped into the edge
cells (correct: distances use true positions).
"""
from __future__ import annotations

import math

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .gather import make_gather
from .jit import kernel
from .smoothing import kernel_class, kernel_alpha


@numba.njit(cache=False, inline="always")
def _last(a):
    """The squared support (2h)^2: the data tuple's last entry."""
    return a[-1]


def make_interpolator(dim: int, kernel_kind: str = "wendland", h: float = 1.0,
                      periodic_axis: int | None = None, period: float | None = None,
                      reach: int = 1):
    """The three functions of the module doc for smoothing length ``h``: the compiled kernels take h's
    constants (1/h, the kernel's normalisation, the squared support (2h)^2) as arguments, so that one compilation
    per (dim, kernel, periodicity, reach) serves every scene (3.5 s and 4.5 s each here, which a kernel
    per h compiled again for every new spacing)."""
    sample, ksum, elev = _compiled(dim, kernel_kind, periodic_axis, period, reach)
    consts = (1.0 / float(h), kernel_alpha(kernel_kind, dim, h), (2.0 * float(h)) ** 2)

    def sample_points(points, pos, vel, rho, press, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
                      kc_limit, open_min, p_out, v_out, ksum_out, solid_out):
        sample(points, pos, vel, rho, press, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, kc_limit,
               open_min, p_out, v_out, ksum_out, solid_out, *consts)

    def kernel_sum_points(points, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, out):
        ksum(points, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, out, *consts)

    def elevation(gauges, z0, z1, dz, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
                  threshold, out):
        elev(gauges, z0, z1, dz, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, threshold,
             out, *consts)

    return sample_points, kernel_sum_points, elevation


@memoize_factory
def _compiled(dim: int, kernel_kind: str, periodic_axis: int | None, period: float | None, reach: int):
    value = kernel_class(kernel_kind).value
    THREE = dim == 3
    ZA = dim - 1
    REACH = int(reach)

    @kernel()
    def _check_grid(inv_cell, supp2):
        supp = math.sqrt(supp2)
        for d in range(inv_cell.shape[0]):
            if REACH / inv_cell[d] < supp * (1.0 - 1e-12):
                raise ValueError("cell size x reach < 2h: build the interpolator with the "
                                 "grid's reach")

    @numba.njit(cache=False, inline="always")
    def w_ker(r2, a):
        """W at squared distance r2 inside the support (the gather tested it), a's last three entries
        (1/h, alpha, (2h)^2)."""
        return value(math.sqrt(r2) * a[-3], a[-2])

    @numba.njit(cache=False, inline="always")
    def solid_unless_wanted(want_solid, j, a):
        return a[4][j] != 0 and not want_solid

    @numba.njit(cache=False, inline="always")
    def sample_pair(acc, want_solid, j, dx, dy, dz, r2, a):
        """acc = (S over the fluid, sum P W V over the fluid, S over the boundary, sum v W V over the fluid)."""
        ksum, psum, ssum, v0, v1, v2 = acc
        vel, rho, press, mass, kind = a[0], a[1], a[2], a[3], a[4]
        wv = w_ker(r2, a) * mass[j] / rho[j]
        if kind[j] != 0:
            return ksum, psum, ssum + wv, v0, v1, v2
        v0 += vel[j, 0] * wv
        v1 += vel[j, 1] * wv
        if THREE:
            v2 += vel[j, 2] * wv
        return ksum + wv, psum + press[j] * wv, ssum, v0, v1, v2

    @numba.njit(cache=False, inline="always")
    def solid(own, j, a):
        return a[2][j] != 0

    @numba.njit(cache=False, inline="always")
    def fluid_sum_pair(acc, own, j, dx, dy, dz, r2, a):
        return acc + w_ker(r2, a) * a[1][j] / a[0][j]

    sample_at = make_gather(sample_pair, dim, None, periodic_axis, period, reach, skip=solid_unless_wanted,
                            support=_last).fold_at
    fluid_sum_at = make_gather(fluid_sum_pair, dim, None, periodic_axis, period, reach, skip=solid,
                               support=_last).fold_at

    @kernel(parallel=True)
    def sample_points(points, pos, vel, rho, press, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
                      kc_limit, open_min, p_out, v_out, ksum_out, solid_out, inv_h, alpha, supp2):
        _check_grid(inv_cell, supp2)
        want_solid = open_min < 1.0
        for k in prange(points.shape[0]):
            ksum, psum, ssum, v0, v1, v2 = sample_at(want_solid, points[k], cell_start, cell_end, lo, inv_cell,
                                                     ncell, pos, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
                                                     (vel, rho, press, mass, kind, inv_h, alpha, supp2))
            ksum_out[k] = ksum
            solid_out[k] = ssum
            limit = kc_limit * max(1.0 - ssum, open_min) if want_solid else kc_limit
            if ksum >= limit and ksum > 0.0:
                p_out[k] = psum / ksum
                v_out[k, 0] = v0 / ksum
                v_out[k, 1] = v1 / ksum
                if THREE:
                    v_out[k, 2] = v2 / ksum
            else:
                p_out[k] = 0.0
                for d in range(pos.shape[1]):
                    v_out[k, d] = 0.0

    @kernel(parallel=True)
    def kernel_sum_points(points, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, out, inv_h,
                          alpha, supp2):
        _check_grid(inv_cell, supp2)
        for k in prange(points.shape[0]):
            out[k] = fluid_sum_at(0, points[k], cell_start, cell_end, lo, inv_cell, ncell, pos, 0.0,
                                  (rho, mass, kind, inv_h, alpha, supp2))

    @kernel(parallel=True)
    def elevation(gauges, z0, z1, dz, pos, rho, mass, kind, cell_start, cell_end, lo, inv_cell, ncell,
                  threshold, out, inv_h, alpha, supp2):
        _check_grid(inv_cell, supp2)
        ng = gauges.shape[0]
        nz = 1
        for g in range(ng):
            m = int(math.floor((z1[g] - z0[g]) / dz + 1e-9)) + 1
            if m > nz:
                nz = m
        ks = np.zeros((ng, nz))
        for t in prange(ng * nz):
            g = t // nz
            k = t % nz
            z = z0[g] + k * dz
            if z > z1[g] + 1e-12 * dz:
                ks[g, k] = -1.0
                continue
            p = np.empty(pos.shape[1])
            p[0] = gauges[g, 0]
            if THREE:
                p[1] = gauges[g, 1]
            p[ZA] = z
            ks[g, k] = fluid_sum_at(0, p, cell_start, cell_end, lo, inv_cell, ncell, pos, 0.0,
                                    (rho, mass, kind, inv_h, alpha, supp2))
        for g in range(ng):
            k = 0  # up to the first wet sample (the bed's own sample may read just under the threshold)
            while k < nz and ks[g, k] >= 0.0 and ks[g, k] < threshold:
                k += 1
            top = -1
            if k < nz and ks[g, k] >= threshold:
                top = k  # then up to the last wet sample of that stretch: water above a dry gap is a splash
                while top + 1 < nz and ks[g, top + 1] >= threshold:
                    top += 1
            if top < 0:
                out[g] = z0[g]
            elif top == nz - 1 or ks[g, top + 1] < 0.0:
                out[g] = min(z0[g] + top * dz, z1[g])
            else:
                a = ks[g, top]
                b = ks[g, top + 1]
                out[g] = z0[g] + dz * (top + (a - threshold) / (a - b))

    return sample_points, kernel_sum_points, elevation
