"""Particle shifting: after each step, fluid particles move a little down the gradient of the
particle concentration, so that the lattice stays even where the flow would bunch or tear it.

Fick's law (Lind et al. 2012, J. Comput. Phys. 231) with the coefficient of Skillen et al. (2013) in
DualSPHysics' form (its ``Shifting`` section):

    dr_a = -A h |v_a| dt grad C_a,      grad C_a = sum_b V_b grad_a W_ab,   V_b = m_b / rho_b,

b every neighbour, fluid and boundary (DualSPHysics' ``full`` mode: the wall particles fill the
support, so a particle beside a wall is not pushed into it), A = 2 (DualSPHysics' ShiftCoef -2).
Near the free surface the support is cut off and grad C points out of the water; there the shift
is scaled down by the divergence of position, div r_a = -sum_b V_b r_ab . grad_a W_ab (``dim`` in a
full support):

    dr_a <- dr_a (div r_a - T) / (dim - T)   where div r_a >= T,   0 where div r_a < T,

T the free-surface threshold (DualSPHysics' ShiftTFS: 1.5 in 2-D, 2.75 in 3-D). A shift longer
than ``max_shift`` (0.1 dp, DualSPHysics' cap) is cut to it. The shift is a position correction
only: velocity, density and mass are left alone, so the mass stays exact.

``make_shifting(dim, kernel_kind, periodic_axis=None, period=None)`` returns the jitted
``shift(pos, vel, rho, mass, kind, slot, segs, prm, coef_dt, threshold, max_shift, disp)``: ``prm``
the runtime kernel's numbers (``terms.TermContext.for_run(...).prm()``), ``coef_dt`` = A h dt,
``disp`` (N, dim) scratch (it holds the shifts on return). Call it on cell-sorted arrays
(``ForceEvaluator.neighbours``). Compiled once per (dim, kernel, periodicity).
"""
from __future__ import annotations

import math
from collections import namedtuple

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .gather import make_gather
from .jit import kernel
from .terms import kernel_numbers, runtime_kernel, support2

# DualSPHysics' free-surface thresholds of div r (ShiftTFS)
FREE_SURFACE_THRESHOLD = {2: 1.5, 3: 2.75}


# what the pair reads: the neighbours' density and mass, the runtime kernel's numbers (``support2``
# reads the support from ``prm`` as the rates' gathers do)
Data = namedtuple("Data", "rho mass prm")


@memoize_factory
def make_shifting(dim: int, kernel_kind: str = "wendland", periodic_axis: int | None = None,
                  period: float | None = None):
    _, f_ker = runtime_kernel(kernel_kind)
    THREE = dim == 3
    ZA = dim - 1

    @numba.njit(cache=False, inline="always")
    def pair(acc, own, j, dx, dy, dz, r2, data):
        # V_b (dW/dr)/r: grad_a W_ab = fr r_ab, (dx, dy, dz) = r_a - r_b
        fv = f_ker(math.sqrt(r2), data.prm) * data.mass[j] / data.rho[j]
        return acc[0] + fv * dx, acc[1] + fv * dy, acc[2] + fv * dz, acc[3] - fv * r2

    fold = make_gather(pair, dim, None, periodic_axis, period, support=support2).fold

    @kernel(parallel=True)
    def shift(pos, vel, rho, mass, kind, slot, segs, prm, coef_dt, threshold, max_shift, disp):
        n = pos.shape[0]
        data = Data(rho, mass, prm)
        full = float(dim) - threshold
        for i in prange(n):
            for d in range(dim):
                disp[i, d] = 0.0
            if kind[i] != 0:
                continue
            yi = pos[i, 1] if THREE else 0.0
            gx, gy, gz, divr = fold(i, pos[i, 0], yi, pos[i, ZA], segs, slot[i], pos, (0.0, 0.0, 0.0, 0.0), data)
            if divr < threshold:
                continue
            speed2 = vel[i, 0] * vel[i, 0] + vel[i, ZA] * vel[i, ZA]
            if THREE:
                speed2 += vel[i, 1] * vel[i, 1]
            u = -coef_dt * math.sqrt(speed2) * (divr - threshold) / full
            sx, sy, sz = u * gx, u * gy, u * gz
            length = math.sqrt(sx * sx + sy * sy + sz * sz)
            if length > max_shift:
                c = max_shift / length
                sx, sy, sz = c * sx, c * sy, c * sz
            disp[i, 0] = sx
            disp[i, ZA] = sz
            if THREE:
                disp[i, 1] = sy
        for i in prange(n):
            for d in range(dim):
                pos[i, d] += disp[i, d]

    return shift


class ParticleShifting:
    """The shift of the module doc for one run: ``apply(state, cells, dt)`` after each step, ``cells`` the
    cell list of the state's current order and positions (``ForceEvaluator.neighbours``).

    coefficient: A [1]; threshold: T of div r (None: DualSPHysics' 1.5 in 2-D, 2.75 in 3-D); max_shift [m]."""

    def __init__(self, dim: int, kernel_kind: str, h: float, *, coefficient: float = 2.0,
                 threshold: float | None = None, max_shift: float, periodic_axis=None, period=None):
        self.kernel = make_shifting(dim, kernel_kind, periodic_axis, period)
        self.prm = np.array(list(kernel_numbers(kernel_kind, dim, h).values()), np.float64)
        self.h, self.coefficient = float(h), float(coefficient)
        self.threshold = float(FREE_SURFACE_THRESHOLD[dim] if threshold is None else threshold)
        if not 0.0 <= self.threshold < dim:
            raise ValueError(f"the free-surface threshold must be in [0, {dim}), got {self.threshold}")
        self.max_shift = float(max_shift)
        self.disp = np.zeros((0, dim))

    def apply(self, state, cells, dt: float) -> None:
        if self.disp.shape != state.pos.shape:
            self.disp = np.zeros_like(state.pos)
        self.kernel(state.pos, state.vel, state.rho, state.mass, state.kind, cells.slot, cells.segs, self.prm,
                    self.coefficient * self.h * float(dt), self.threshold, self.max_shift, self.disp)
