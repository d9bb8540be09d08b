"""The force the fluid puts on chosen boundary particles (a wave paddle), and the power the moving
boundary puts into the fluid: the reaction of the momentum equation's pair terms.

The pair terms of the force slot are antisymmetric (the pressure gradient with the artificial
pressure and the artificial viscosity inside it, laminar viscosity): what the fluid particle j
gets from the boundary particle b, m_j a_jb, is minus what b would get from j, m_b a_bj. So the
force on the fluid from b is -m_b sum_j a_bj over b's fluid neighbours, computed with b as the
particle of the sum, and the power into the fluid is -sum_b m_b a_b . v_b. Two terms are left
out: a prepass term (the SPS stress, which the boundary particles do not carry) and the scaling of
the viscous terms of fluid-boundary pairs by ``visc_bound`` when it is not 1 (they are then the
unscaled ones: the power is an upper bound of the viscous part).

``compose_boundary_force(ctx, terms, periodic_axis, period)`` returns the jitted::

    power = boundary_power(which, pos, vel, rho, mass, kind, slot, segs)

``which``: the indices of the moving boundary particles; the pressures are the Tait ones of
``rho`` (the rate kernel's; rho0 and B are run-time numbers, terms.py); ``power``: the rate of work on the fluid [W, W m-1 in 2-D].
"""
from __future__ import annotations

import numba
import numpy as np

from .eos import tait_B, tait_pressure
from .gather import make_gather
from .jit import kernel
from .terms import P_ETA2, P_H, Arrays, Own, TermContext, chain, make_pair_record, support2


def compose_boundary_force(ctx: TermContext, terms, periodic_axis=None, period=None):
    own_terms = [t for t in terms if t.prepass is None]
    force_terms = chain(own_terms, "force", ctx.dim)
    pair_of = make_pair_record(ctx)
    THREE, ZA, DIM = ctx.three, ctx.za, ctx.dim
    INV_RHO0 = ctx.param("inv_rho0", 1.0 / ctx.rho0)
    B = ctx.param("tait_B", tait_B(ctx.rho0, ctx.c0, ctx.gamma))
    GAMMA = float(ctx.gamma)
    prm = ctx.prm()

    @numba.njit(cache=False, inline="always")
    def fluid_only(o, j, a):
        return a.kind[j] != 0

    @numba.njit(cache=False, inline="always")
    def pair(acc, o, j, dx, dy, dz, r2, a):
        return force_terms(acc, o, pair_of(o, j, dx, dy, dz, r2, a), a)

    fold = make_gather(pair, DIM, None, periodic_axis, period, skip=fluid_only, support=support2).fold

    @kernel()
    def boundary_power_of(which, pos, vel, rho, mass, kind, slot, segs, prm):
        n = pos.shape[0]
        prho2 = np.empty(n)
        vol = np.empty(n)
        for i in range(n):
            r = rho[i]
            prho2[i] = tait_pressure(r, prm[INV_RHO0], prm[B], GAMMA) / (r * r)
            vol[i] = mass[i] / r
        a = Arrays(pos, vel, rho, mass, kind, prho2, vol, np.empty((1, 1)), prm)
        power = 0.0
        for b in which:
            vy = vel[b, 1] if THREE else 0.0
            o = Own(b, vel[b, 0], vy, vel[b, ZA], rho[b], prho2[b], prm[P_H], prm[P_ETA2])
            ax, ay, az = fold(o, pos[b, 0], pos[b, 1] if THREE else 0.0, pos[b, ZA], segs, slot[b], pos,
                              (0.0, 0.0, 0.0), a)
            # the force on the fluid from b is -m_b a_b; its power -m_b a_b . v_b
            power -= mass[b] * (ax * vel[b, 0] + az * vel[b, ZA] + (ay * vy if THREE else 0.0))
        return power

    def boundary_power(which, pos, vel, rho, mass, kind, slot, segs):
        return boundary_power_of(which, pos, vel, rho, mass, kind, slot, segs, prm)

    return boundary_power
