"""Passive wave absorption: damping zones where the fluid's velocity is reduced each step.

A zone runs along the line from ``start`` to ``end`` (``solver.sph.damping[i]``). A fluid particle at
the fraction ``s`` of that line (its position projected on it: 0 at ``start``, 1 at ``end``, held at 1
beyond ``end``; no damping before ``start``) has its velocity multiplied after every step by

    f = max(0, 1 - dt beta s^2),

the quadratic ramp of Altomare et al. (2017, Coastal Engineering 127, "Long-crested wave generation and
absorption for SPH-based DualSPHysics model"; DualSPHysics' ``damping`` zones, ``redumax`` = beta,
default 10 s-1). The ramp starts at zero strength so that the wave enters the zone without reflecting
off its edge; a zone one to two wavelengths long absorbs most of a regular wave (measured in
docs/validation/waves.md, "Absorbing the far end"). Only fluid particles are damped; the energy they
lose is dissipated, so the energy budget (kinetic + potential <= initial + the paddle's work) still
holds. Imported only when a case declares a zone; ``checks.py`` checks the zones against the scene.
"""
from __future__ import annotations

import numba
import numpy as np
from numba import prange


@numba.njit(cache=True, parallel=True)
def damp_velocities(pos, vel, kind, starts, units, lengths, betas, dt):
    """Multiply each fluid particle's velocity by the product of its zones' factors, in place.

    starts, units: (Z, dim) the zones' start points and unit directions; lengths, betas: (Z,)."""
    n, dim = pos.shape
    nz = starts.shape[0]
    for i in prange(n):
        if kind[i] != 0:
            continue
        f = 1.0
        for z in range(nz):
            s = 0.0
            for d in range(dim):
                s += (pos[i, d] - starts[z, d]) * units[z, d]
            if s <= 0.0:
                continue
            s = min(s / lengths[z], 1.0)
            fz = 1.0 - dt * betas[z] * s * s
            f *= fz if fz > 0.0 else 0.0
        if f < 1.0:
            for d in range(dim):
                vel[i, d] *= f


class DampingZones:
    """The case's zones as arrays; ``apply(state, dt)`` after each step."""

    def __init__(self, zones):
        starts = np.array([z.start for z in zones], np.float64)
        ends = np.array([z.end for z in zones], np.float64)
        span = ends - starts
        self.lengths = np.linalg.norm(span, axis=1)
        self.units = span / self.lengths[:, None]
        self.starts = starts
        self.betas = np.array([z.strength for z in zones], np.float64)

    def apply(self, state, dt: float) -> None:
        damp_velocities(state.pos, state.vel, state.kind, self.starts, self.units, self.lengths, self.betas,
                        float(dt))

