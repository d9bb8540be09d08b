"""Density diffusion (delta-SPH) between fluid particles, variants registered by name.

* ``molteni`` (Molteni & Colagrossi 2009): + 2 delta h c0 sum_b V_b (rho_a - rho_b) (r_ab . grad) /
  (r^2 + eta^2);
* ``fourtakas`` (Fourtakas et al. 2019): - 2 delta h c0 sum_b V_b ((rho_b - rho_a) - rho_ab^H)
  (r_ab . grad) / (r^2 + eta^2), rho_ab^H = rho0 [(1 + rho0 |g| z_ab / B)^(1/gamma) - 1], z_ab =
  z_a - z_b (evaluated by its Taylor series to O(x^4) when |x| < 0.05, x = rho0 |g| z_ab / B).

``make_diffusion(ctx, kind, delta, g)`` builds the named one (slot ``drho``, fluid neighbours only);
``DIFFUSION`` lists the names. A new variant is one ``@diffusion("name")`` factory.
"""
from __future__ import annotations

import numba

from .eos import tait_B
from .terms import Term, TermContext

DIFFUSION: dict = {}


def diffusion(name: str):
    def register(factory):
        DIFFUSION[name] = factory
        return factory
    return register


def make_diffusion(ctx: TermContext, kind: str, delta: float, g: float) -> Term:
    if kind not in DIFFUSION:
        raise ValueError(f"diffusion must be one of {(None, *DIFFUSION)}, got {kind!r}")
    return Term(f"diffusion.{kind}", "drho", DIFFUSION[kind](ctx, float(delta), float(g)), fluid_only=True)


@diffusion("molteni")
def _molteni(ctx, delta, g):
    D2HC = 2.0 * delta * float(ctx.h) * float(ctx.c0)

    @ctx.jit
    def molteni(o, p, a):
        return D2HC * (o.rho - a.rho[p.j]) * p.fr * p.r2 * p.inv_r2e * a.vol[p.j]

    return molteni


@diffusion("fourtakas")
def _fourtakas(ctx, delta, g):
    D2HC = 2.0 * delta * float(ctx.h) * float(ctx.c0)
    RHO0 = float(ctx.rho0)
    DDTGZ = RHO0 * abs(g) / tait_B(RHO0, float(ctx.c0), float(ctx.gamma))
    INV_GAMMA = 1.0 / float(ctx.gamma)
    T2 = INV_GAMMA * (INV_GAMMA - 1.0) / 2.0
    T3 = T2 * (INV_GAMMA - 2.0) / 3.0
    T4 = T3 * (INV_GAMMA - 3.0) / 4.0

    @numba.njit(cache=False)
    def hydro_drho(dz):
        # rho0 [(1 + x)^(1/gamma) - 1], x = rho0 |g| dz / B
        x = DDTGZ * dz
        if abs(x) < 0.05:
            return RHO0 * x * (INV_GAMMA + x * (T2 + x * (T3 + x * T4)))
        return RHO0 * ((1.0 + x) ** INV_GAMMA - 1.0)

    @ctx.jit
    def fourtakas(o, p, a):
        drh = (a.rho[p.j] - o.rho) - hydro_drho(p.dz)
        return -(D2HC * drh * p.fr * p.r2 * p.inv_r2e * a.vol[p.j])

    return fourtakas
