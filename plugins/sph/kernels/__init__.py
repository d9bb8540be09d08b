"""Numba kernels of the SPH solver: pure arrays in and out, built by make_* factories.

Every factory captures its constants (dimension, h, coefficients, enabled terms) in a closure
and returns ``numba.njit`` functions (float64, no fastmath, ``cache=False``). Per-particle
arrays: positions/velocities (N, dim) float64 with dim 2 = (x, z) or 3 = (x, y, z), gravity
along the last axis; scalars (N,) float64; ``kind`` (N,) integer, 0 fluid, 1 boundary.

Where to look: the neighbour loop is ``gather.py`` (written once, used by every sum below); the
rate equations are composed in ``rates.py`` from one factory per physical term:
``continuity.py``, ``diffusion.py`` (delta-SPH variants by name), ``momentum.py`` (pressure
gradient, artificial pressure), ``viscosity.py`` (artificial, laminar, SPS) and ``xsph.py``, with
what a term is in ``terms.py``. Point sums: ``interpolate.py`` (probes, gauges), ``ghost.py``
(mDBC's first-order ghost density), ``wall_shear.py`` (the wall function), ``shepard.py``.
"""
import os as _os

# numba's OpenMP layer spins its idle threads; on a shared (loaded) 2-core machine that makes
# 2 threads slower than 1 (measured here: a 1,300-particle rate evaluation 7.7 ms instead of
# 0.37 ms). Passive waiting costs nothing measurable when the machine is idle. Only a default:
# the OpenMP runtime reads it at its first parallel launch, and a user's setting wins.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from .cells import CellGrid, CellList, make_cells, make_wrap
from .eos import hydrostatic_density, make_tait, tait_B
from .interpolate import make_interpolator
from .rates import make_rates
from .shepard import make_shepard
from .smoothing import kernel_alpha, kernel_support, make_kernel
from .timestep import make_timestep

FLUID = 0
BOUNDARY = 1

__all__ = [
    "BOUNDARY", "FLUID", "CellGrid", "CellList", "hydrostatic_density", "kernel_alpha",
    "kernel_support", "make_cells", "make_interpolator", "make_kernel", "make_rates",
    "make_shepard", "make_tait", "make_timestep", "make_wrap", "tait_B",
]
