"""The neighbour loop, written once: every kernel that sums over the particles near a particle or a
point folds a small ``pair`` function over them through this module.

``make_gather(pair, dim, h, periodic_axis=None, period=None, reach=1, skip=None, support=None)`` returns a
:class:`Gather` of two jitted functions:

* ``fold(own, x, y, z, segs, c, pos, acc, data) -> acc``: ``acc = pair(acc, own, j, dx, dy, dz, r2,
  data)`` for every candidate ``j`` of the row ``c`` of ``segs`` (``CellList.segs``) within the
  kernel support ``2h`` of the point (x, y, z) (y ignored in 2-D), in index order; (dx, dy, dz) is
  the vector from ``j`` to the point (minimum image along a periodic axis) and ``r2`` its squared
  length. ``skip(own, j, data) -> bool``, when given, passes over a candidate before its distance
  is computed (a particle kind the sum does not take). ``own`` is whatever the caller knows of the
  point (for a particle: its index and the values it reads in every pair); ``acc`` is a number or
  a tuple of numbers, returned updated; ``data`` a tuple of arrays.
* ``fold_at(own, point, cell_start, cell_end, lo, inv_cell, ncell, pos, acc, data) -> acc``: the
  same around an arbitrary ``point`` (dim,) (a probe, a ghost node, a wall node), whose cell and
  candidate ranges it finds first (``CellGrid.lo, .inv_cell, .ncell``, ``CellList.cell_start,
  .cell_end``; ``reach`` must be the grid's).

``h`` None: the squared support (2h)^2 is ``support(data)``, a jitted function of the data, so that the
smoothing length is an argument of the compiled code rather than a constant in it (``interpolate.py``,
``rates.py``).

``pair`` and ``skip`` must be jitted; ``pair`` is inlined into the loop. Factories are memoised on
their arguments, so one ``pair`` function gives one compilation per configuration.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numba
import numpy as np

from ._memo import memoize_factory
from .cells import make_point_search
from .jit import kernel


@dataclass(frozen=True)
class Gather:
    fold: Callable
    fold_at: Callable


@numba.njit(cache=False, inline="always")
def _take_all(own, j, data):
    return False


@numba.njit(cache=False, inline="always")
def _no_support(data):
    return 0.0


@memoize_factory
def make_gather(pair, dim: int, h: float, periodic_axis: int | None = None, period: float | None = None,
                reach: int = 1, skip=None, support=None) -> Gather:
    point_cell, cell_segments, NSEG, separation = make_point_search(dim, periodic_axis, period, reach)
    THREE = dim == 3
    ZA = dim - 1
    # h None: the squared support is support(data) (h an argument of the compiled code, not a constant)
    if (h is None) != (support is not None):
        raise ValueError("give either h or, for a support read at run time, support(data)")
    RUNTIME = h is None
    SUPP2 = 0.0 if RUNTIME else (2.0 * float(h)) ** 2
    support = _no_support if support is None else support
    skip = _take_all if skip is None else skip

    @numba.njit(cache=False, inline="always")
    def fold(own, x, y, z, segs, c, pos, acc, data):
        supp2 = support(data) if RUNTIME else SUPP2
        for s in range(segs.shape[1]):
            for j in range(segs[c, s, 0], segs[c, s, 1]):
                if skip(own, j, data):
                    continue
                dx, dy, dz, r2 = separation(x, y, z, pos, j)
                if r2 >= supp2:
                    continue
                acc = pair(acc, own, j, dx, dy, dz, r2, data)
        return acc

    @kernel()
    def fold_at(own, point, cell_start, cell_end, lo, inv_cell, ncell, pos, acc, data):
        segs = np.empty((1, NSEG, 2), np.int64)
        cell_segments(point_cell(point, lo, inv_cell, ncell), cell_start, cell_end, ncell, segs, 0)
        y = point[1] if THREE else 0.0
        return fold(own, point[0], y, point[ZA], segs, 0, pos, acc, data)

    return Gather(fold, fold_at)
