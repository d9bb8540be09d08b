"""The continuity equation: drho_a/dt = sum_b m_b v_ab . grad_a W_ab.

* ``make_continuity(ctx)``: the fluid particle's sum over every neighbour (slot ``drho``);
* ``make_boundary_continuity(ctx)``: a boundary particle's (DBC), as ``(skip, pair)`` for
  ``gather.make_gather``: every neighbour that moves relative to it, fluid and, unlike
  DualSPHysics' DBC (fluid only), a moving boundary past a fixed one. With fluid only, the floor
  and wall particles next to an advancing piston lose the fluid it pushes away without gaining the
  piston that takes its place, fall to rho0 (zero pressure) and let the compressed water at the
  piston's foot and edges through (measured in a 3-D piston flume at h0/dp = 10: 34 particles past
  a wall by 3.2 s). Its accumulator is ``(drho, mu)``, mu = max_b h |v_ab . r_ab| / (r^2 + eta^2)
  for the time step.
"""
from __future__ import annotations

import math

import numba

from .terms import Term, TermContext


def make_continuity(ctx: TermContext) -> Term:
    @ctx.jit
    def continuity(o, p, a):
        return a.mass[p.j] * p.dot * p.fr

    return Term("continuity", "drho", continuity)


def make_boundary_continuity(ctx: TermContext):
    THREE, ZA = ctx.three, ctx.za
    f_ker = ctx.f

    @numba.njit(cache=False, inline="always")
    def skip(o, j, a):
        # a boundary moving with this one (or both fixed): v_ab = 0
        return a.kind[j] != 0 and a.vel[j, 0] == o.vx and a.vel[j, ZA] == o.vz and (
            not THREE or a.vel[j, 1] == o.vy)

    @numba.njit(cache=False, inline="always")
    def pair(acc, o, j, dx, dy, dz, r2, a):
        dr, mumax = acc
        fr = f_ker(math.sqrt(r2), a.prm)
        dot = (o.vx - a.vel[j, 0]) * dx + (o.vz - a.vel[j, ZA]) * dz
        if THREE:
            dot += (o.vy - a.vel[j, 1]) * dy
        dr += a.mass[j] * dot * fr
        m_ab = o.h * abs(dot) / (r2 + o.eta2)
        if m_ab > mumax:
            mumax = m_ab
        return dr, mumax

    return skip, pair
