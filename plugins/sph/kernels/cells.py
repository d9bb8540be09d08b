"""Cell-linked list: particles binned in cells of size >= 2h/K (K = ``reach``, default 1, i.e.
cells of the kernel support 2h), sorted by cell by a counting sort.

Cells are numbered ``c = k0 + n0 * (k1 + n1 * k2)`` (axis 0 fastest), so the 2K+1 cells
``k0-K .. k0+K`` of one row along axis 0 are consecutive and, once particles are sorted by
cell, their particles form ONE contiguous index range. For every OCCUPIED cell the list keeps
the ``(2K+1)**(dim-1)`` index ranges ("segments") that hold all the candidates of a particle in
that cell (twice as many when axis 0 is periodic, because a row then wraps); ``slot[i]`` is
the row of particle i's cell in ``segs``. A gather loop is::

    k = slot[i]
    for s in range(segs.shape[1]):
        for j in range(segs[k, s, 0], segs[k, s, 1]):
            ...   # candidate j, test r_ij < 2h

Workflow each time neighbours are needed (positions changed)::

    grid = CellGrid(lo, hi, h, periodic_axis=None)
    cl = grid.build(pos)            # reads pos only
    pos = pos[cl.perm]; ...         # permute EVERY per-particle array with cl.perm
    # cl.cell_of / cl.slot are already in the new (sorted) order; cl.segs indexes sorted arrays

Particles outside the box ``[lo, hi)`` are clamped into the edge cells (still correct, since
distances use true positions; the driver counts them as outside). One axis may be periodic
with period ``L``: the cells along it tile ``[lo, lo+L)`` exactly (``n = floor(L K/2h) >= 2K+1``),
rows wrap, and the distance vector must use the minimum image (done in the kernels).
Positions on the periodic axis should be wrapped into ``[lo, lo+L)`` (``make_wrap``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .jit import kernel


@dataclass
class CellList:
    """Result of ``CellGrid.build``. All integer arrays are int64.

    cell_of: (N,) cell index of each particle, in the SORTED order (after applying perm).
    perm: (N,) permutation; ``new_array = old_array[perm]`` sorts by cell (stable).
    cell_start, cell_end: (ncell_total,) range of sorted indices of each cell.
    slot: (N,) row of each (sorted) particle's cell in ``segs``.
    segs: (n_occupied, nseg, 2) candidate index ranges [start, end) of each occupied cell's
      neighbourhood (the kernels' neighbour structure).
    occupied: (n_occupied,) the cell index of each row of ``segs``.
    """

    cell_of: np.ndarray
    perm: np.ndarray
    cell_start: np.ndarray
    cell_end: np.ndarray
    slot: np.ndarray
    segs: np.ndarray
    occupied: np.ndarray


def segment_count(dim: int, periodic_axis: int | None = None, reach: int = 1) -> int:
    """Row segments per cell in ``make_cells``' layout: (2K+1)^(dim-1) rows of 2K+1 cells, each split
    in two where it wraps along a periodic x axis (K = ``reach``)."""
    return (2 * int(reach) + 1) ** (dim - 1) * (2 if periodic_axis == 0 else 1)


@memoize_factory
def make_cells(dim: int, periodic_axis: int | None = None, reach: int = 1):
    """Jitted cell-list builders for ``dim``; returns
    ``(build_cells, build_segments, point_cell, cell_segments)``:

    * ``build_cells(pos, lo, inv_cell, ncell) -> (cell_of_sorted, perm, cell_start, cell_end)``
      with ``pos`` (N, dim) float64, ``lo`` (dim,) float64, ``inv_cell`` (dim,) float64 (1/cell
      size per axis), ``ncell`` (dim,) int64. Counting sort, stable.
    * ``build_segments(cell_start, cell_end, ncell, cell_of_sorted) -> (slot, segs, occupied)``.
    * ``point_cell(x, lo, inv_cell, ncell) -> int`` the (clamped / wrapped) cell of a point ``x``.
    * ``cell_segments(c, cell_start, cell_end, ncell, segs, k)`` fills ``segs[k]`` for cell c
      (any cell, occupied or not: used for probes).

    ``reach`` K: neighbours lie within K cells (cell size >= 2h/K); rows span 2K+1 cells.
    """
    if dim not in (2, 3):
        raise ValueError("dim must be 2 or 3")
    pax = -1 if periodic_axis is None else int(periodic_axis)
    if pax >= dim:
        raise ValueError("periodic_axis out of range")
    DIM = dim
    THREE = dim == 3
    K = int(reach)
    if K < 1:
        raise ValueError("reach must be >= 1")
    W = 2 * K + 1
    NROWS = W ** (dim - 1)
    WRAP0 = pax == 0
    NSEG = segment_count(dim, periodic_axis, K)
    PAX = pax

    @numba.njit(cache=False, inline="always")
    def _axis_index(x, lo, inv, n, d):
        k = int(math.floor((x - lo) * inv)) if x == x else 0
        if d == PAX:
            k = k % n
        elif k < 0:
            k = 0
        elif k >= n:
            k = n - 1
        return k

    @kernel()
    def point_cell(x, lo, inv_cell, ncell):
        c = 0
        stride = 1
        for d in range(DIM):
            k = _axis_index(x[d], lo[d], inv_cell[d], ncell[d], d)
            c += k * stride
            stride *= ncell[d]
        return c

    @kernel(parallel=True)
    def _cell_index(pos, lo, inv_cell, ncell, out):
        for i in prange(pos.shape[0]):
            c = 0
            stride = 1
            for d in range(DIM):
                k = _axis_index(pos[i, d], lo[d], inv_cell[d], ncell[d], d)
                c += k * stride
                stride *= ncell[d]
            out[i] = c

    @kernel()
    def build_cells(pos, lo, inv_cell, ncell):
        n = pos.shape[0]
        ntot = 1
        for d in range(DIM):
            ntot *= ncell[d]
        cell = np.empty(n, np.int64)
        _cell_index(pos, lo, inv_cell, ncell, cell)
        count = np.zeros(ntot, np.int64)
        for i in range(n):
            count[cell[i]] += 1
        cell_start = np.empty(ntot, np.int64)
        cell_end = np.empty(ntot, np.int64)
        acc = 0
        for c in range(ntot):
            cell_start[c] = acc
            acc += count[c]
            cell_end[c] = acc
        fill = cell_start.copy()
        perm = np.empty(n, np.int64)
        cell_sorted = np.empty(n, np.int64)
        for i in range(n):
            c = cell[i]
            k = fill[c]
            perm[k] = i
            cell_sorted[k] = c
            fill[c] = k + 1
        return cell_sorted, perm, cell_start, cell_end

    @kernel()
    def cell_segments(c, cell_start, cell_end, ncell, segs, slot):
        """Fill ``segs[slot, :, :]`` with the candidate ranges of cell ``c``'s neighbourhood."""
        n0 = ncell[0]
        n1 = ncell[1]
        n2 = ncell[2] if THREE else 1
        for s in range(NSEG):
            segs[slot, s, 0] = 0
            segs[slot, s, 1] = 0
        k0 = c % n0
        rest = c // n0
        k1 = rest % n1
        k2 = rest // n1
        for row in range(NROWS):
            o1 = row % W - K
            o2 = row // W - K
            j1 = k1 + o1
            if PAX == 1:
                j1 = j1 % n1
            elif j1 < 0 or j1 >= n1:
                continue
            base = j1 * n0
            if THREE:
                j2 = k2 + o2
                if PAX == 2:
                    j2 = j2 % n2
                elif j2 < 0 or j2 >= n2:
                    continue
                base += j2 * n0 * n1
            if WRAP0:
                s = 2 * row
                x0 = k0 - K
                x1 = k0 + K
                if x0 < 0:
                    segs[slot, s, 0] = cell_start[base]
                    segs[slot, s, 1] = cell_end[base + x1]
                    segs[slot, s + 1, 0] = cell_start[base + n0 + x0]
                    segs[slot, s + 1, 1] = cell_end[base + n0 - 1]
                elif x1 > n0 - 1:
                    segs[slot, s, 0] = cell_start[base + x0]
                    segs[slot, s, 1] = cell_end[base + n0 - 1]
                    segs[slot, s + 1, 0] = cell_start[base]
                    segs[slot, s + 1, 1] = cell_end[base + x1 - n0]
                else:
                    segs[slot, s, 0] = cell_start[base + x0]
                    segs[slot, s, 1] = cell_end[base + x1]
            else:
                x0 = k0 - K if k0 >= K else 0
                x1 = k0 + K if k0 + K < n0 else n0 - 1
                segs[slot, row, 0] = cell_start[base + x0]
                segs[slot, row, 1] = cell_end[base + x1]

    @kernel(parallel=True)
    def build_segments(cell_start, cell_end, ncell, cell_sorted):
        n = cell_sorted.shape[0]
        slot = np.empty(n, np.int64)
        nocc = 0
        prev = -1
        for i in range(n):
            c = cell_sorted[i]
            if c != prev:
                nocc += 1
                prev = c
            slot[i] = nocc - 1
        occ = np.empty(nocc, np.int64)
        for i in range(n):
            occ[slot[i]] = cell_sorted[i]
        segs = np.empty((nocc, NSEG, 2), np.int64)
        for k in prange(nocc):
            cell_segments(occ[k], cell_start, cell_end, ncell, segs, k)
        return slot, segs, occ

    return build_cells, build_segments, point_cell, cell_segments


def make_point_search(dim: int, periodic_axis: int | None = None, period: float | None = None, reach: int = 1):
    """``(point_cell, cell_segments, nseg, separation)``: what a gather around arbitrary points needs
    (probes, ghost nodes, wall nodes), from ``make_cells``, ``segment_count`` and ``make_separation``."""
    _, _, point_cell, cell_segments = make_cells(dim, periodic_axis, reach)
    nseg = segment_count(dim, periodic_axis, reach)
    return point_cell, cell_segments, nseg, make_separation(dim, periodic_axis, period)


@memoize_factory
def make_separation(dim: int, periodic_axis: int | None = None, period: float | None = None):
    """``separation(x, y, z, pos, j) -> (dx, dy, dz, r2)``: the vector from particle ``j`` to the
    point (x, y, z) (y ignored in 2-D, where dy = 0), minimum image along a periodic axis, and its
    squared length. Inlined into the pair loops of rates, Shepard and interpolation."""
    THREE = dim == 3
    ZA = dim - 1
    PERIODIC = periodic_axis is not None
    PAX = int(periodic_axis) if PERIODIC else -1
    PER = float(period) if PERIODIC else 1.0
    INV_PER = 1.0 / PER

    @numba.njit(cache=False, inline="always")
    def separation(x, y, z, pos, j):
        dx = x - pos[j, 0]
        dz = z - pos[j, ZA]
        dy = y - pos[j, 1] if THREE else 0.0
        if PERIODIC:
            if PAX == 0:
                dx -= PER * math.floor(dx * INV_PER + 0.5)
            elif PAX == ZA:
                dz -= PER * math.floor(dz * INV_PER + 0.5)
            else:
                dy -= PER * math.floor(dy * INV_PER + 0.5)
        r2 = dx * dx + dz * dz
        if THREE:
            r2 += dy * dy
        return dx, dy, dz, r2

    return separation


@memoize_factory
def make_wrap(axis: int, lo: float, period: float):
    """Jitted ``wrap(pos)``: in place, maps ``pos[:, axis]`` into ``[lo, lo + period)``."""
    AX = int(axis)
    LO = float(lo)
    L = float(period)

    @kernel(parallel=True)
    def wrap(pos):
        for i in prange(pos.shape[0]):
            x = pos[i, AX] - LO
            if x < 0.0 or x >= L:
                x = x - L * math.floor(x / L)
                if x >= L:
                    x = 0.0
                pos[i, AX] = LO + x

    return wrap


class CellGrid:
    """The cell geometry of a box ``[lo, hi)`` for support ``2h`` and its jitted builders.

    Attributes: ``dim``, ``lo`` (dim,) float64, ``ncell`` (dim,) int64, ``inv_cell`` (dim,)
    float64, ``cell_size`` (dim,) float64, ``periodic_axis`` (int or None), ``period``.
    """

    def __init__(self, lo, hi, h, *, periodic_axis=None, period=None, cell_size=None,
                 reach=1):
        lo = np.asarray(lo, np.float64).copy()
        hi = np.asarray(hi, np.float64).copy()
        dim = lo.shape[0]
        if dim not in (2, 3) or hi.shape != lo.shape:
            raise ValueError("lo and hi must both have 2 or 3 components")
        reach = int(reach)
        if reach < 1:
            raise ValueError("reach must be >= 1")
        size = 2.0 * float(h) / reach if cell_size is None else float(cell_size)
        if size * reach < 2.0 * float(h) * (1.0 - 1e-12):
            raise ValueError("cell size times reach must be at least the kernel support 2h")
        ncell = np.empty(dim, np.int64)
        csize = np.empty(dim, np.float64)
        for d in range(dim):
            if periodic_axis is not None and d == periodic_axis:
                if period is None:
                    raise ValueError("a periodic axis needs its period")
                n = int(math.floor(period / size * (1.0 + 1e-12)))
                if n < 2 * reach + 1:
                    raise ValueError(f"periodic axis needs at least {2 * reach + 1} cells of "
                                     f"size >= 2h/{reach}; period {period} gives {n}")
                ncell[d] = n
                csize[d] = period / n
                hi[d] = lo[d] + period
            else:
                ext = max(hi[d] - lo[d], size)
                ncell[d] = max(1, int(math.ceil(ext / size - 1e-9)))
                csize[d] = size
        self.dim = dim
        self.h = float(h)
        self.lo = lo
        self.hi = hi
        self.ncell = ncell
        self.cell_size = csize
        self.inv_cell = 1.0 / csize
        self.periodic_axis = periodic_axis
        self.period = None if periodic_axis is None else float(period)
        self.ncell_total = int(np.prod(ncell))
        self.reach = reach
        (self._build_cells, self._build_segments, self.point_cell,
         self.cell_segments) = make_cells(dim, periodic_axis, reach)
        self.wrap = (None if periodic_axis is None
                     else make_wrap(periodic_axis, lo[periodic_axis], period))

    def build(self, pos: np.ndarray) -> CellList:
        """Bin ``pos`` (N, dim) float64 and return the sorted cell list (pos is not modified)."""
        cell_of, perm, cs, ce = self._build_cells(pos, self.lo, self.inv_cell, self.ncell)
        slot, segs, occ = self._build_segments(cs, ce, self.ncell, cell_of)
        return CellList(cell_of, perm, cs, ce, slot, segs, occ)

    def outside(self, pos: np.ndarray) -> np.ndarray:
        """Boolean mask of particles outside the box (periodic axis never counts)."""
        m = np.zeros(pos.shape[0], bool)
        for d in range(self.dim):
            if d == self.periodic_axis:
                continue
            m |= (pos[:, d] < self.lo[d]) | (pos[:, d] >= self.hi[d])
        return m


@numba.njit(cache=True, parallel=True)
def permute_1d(src, perm, dst):
    """dst[k] = src[perm[k]] (parallel; dst must not alias src)."""
    for k in prange(perm.shape[0]):
        dst[k] = src[perm[k]]


@numba.njit(cache=True, parallel=True)
def permute_2d(src, perm, dst):
    """dst[k, :] = src[perm[k], :] (parallel; dst must not alias src)."""
    m = src.shape[1]
    for k in prange(perm.shape[0]):
        p = perm[k]
        for d in range(m):
            dst[k, d] = src[p, d]


def permute_into(src: np.ndarray, perm: np.ndarray, dst: np.ndarray | None = None) -> np.ndarray:
    """``src[perm]`` written into ``dst`` (allocated when None or mismatched); returns dst."""
    if dst is None or dst.shape != src.shape or dst.dtype != src.dtype or dst is src:
        dst = np.empty_like(src)
    if src.ndim == 1:
        permute_1d(src, perm, dst)
    elif src.ndim == 2 and src.flags.c_contiguous:
        permute_2d(src, perm, dst)
    else:
        dst[...] = src[perm]
    return dst
