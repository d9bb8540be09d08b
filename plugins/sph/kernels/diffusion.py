"""Density diffusion (delta-SPH) between fluid particles, variants registered by name.

* ``molteni`` (Molteni & Colagrossi 2009): + 2 delta h c0 sum_b V_b (rho_a - rho_b) (r_ab . grad) /
  (r^2 + eta^2);
* ``fourtakas`` (Fourtakas et al. 2019): - 2 delta h c0 sum_b V_b ((rho_b - rho_a) - rho_ab^H)
  (r_ab . grad) / (r^2 + eta^2), rho_ab^H = rho0 [(1 + rho0 |g| z_ab / B)^(1/gamma) - 1], z_ab =
  z_a - z_b (evaluated by its Taylor series to O(x^4) when |x| < 0.05, x = rho0 |g| z_ab / B).
* ``fourtakas_pair``: Fourtakas' term with rho_ab^H the hydrostatic density difference rho_b - rho_a
  at the pair's own density: rho0 |g| z_ab / c^2(rho_ab), c^2(rho) = c0^2 (rho / rho0)^(gamma - 1) the
  Tait sound speed squared at rho_ab = (rho_a + rho_b) / 2 (the generation's hydrostatic state, p =
  rho0 |g| depth, to O(x^3)). Fourtakas' own rho0 [(1 + x)^(1/gamma) - 1] is that difference at
  rho0, the free surface's: at depth it is (rho / rho0)^(gamma - 1) too steep (1.06 times at the bed
  of still water 0.2 m deep at coef_sound 10, 1.23 at 5), so the term holds the density gradient at
  the surface's and the pressure gradient over the weight: still water rises steadily at constant
  mass (0.14 mm/s at d 0.2 m, dp 0.02 m with the defaults; with this variant a 10-60 s trend of
  0.015 dp, docs/sph_numerics.md). Not the default yet: with it the two run-up verifications fail
  (the breaking wave's maximum comes 0.48 s before the run's end, a particle of the non-breaking
  run leaves the tank), measured 2026-12-22. The pair's form is antisymmetric in a and b.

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
    D2HC = ctx.param("2_delta_h_c0", 2.0 * delta * float(ctx.h) * float(ctx.c0))

    @ctx.jit
    def molteni(o, p, a):
        return a.prm[D2HC] * (o.rho - a.rho[p.j]) * p.fr * p.r2 * p.inv_r2e * a.vol[p.j]

    return molteni


@diffusion("fourtakas")
def _fourtakas(ctx, delta, g):
    D2HC = ctx.param("2_delta_h_c0", 2.0 * delta * float(ctx.h) * float(ctx.c0))
    RHO0 = ctx.param("rho0", ctx.rho0)
    DDTGZ = ctx.param("rho0_g_over_B", float(ctx.rho0) * abs(g) / tait_B(float(ctx.rho0), float(ctx.c0),
                                                                          float(ctx.gamma)))
    INV_GAMMA = 1.0 / float(ctx.gamma)
    T2 = INV_GAMMA * (INV_GAMMA - 1.0) / 2.0
    T3 = T2 * (INV_GAMMA - 2.0) / 3.0
    T4 = T3 * (INV_GAMMA - 3.0) / 4.0

    @numba.njit(cache=False, inline="always")  # of scalars: terms.runtime_kernel says why
    def hydro_drho(dz, ddtgz, rho0):
        # rho0 [(1 + x)^(1/gamma) - 1], x = rho0 |g| dz / B
        x = ddtgz * dz
        if abs(x) < 0.05:
            return rho0 * x * (INV_GAMMA + x * (T2 + x * (T3 + x * T4)))
        return rho0 * ((1.0 + x) ** INV_GAMMA - 1.0)

    @ctx.jit
    def fourtakas(o, p, a):
        drh = (a.rho[p.j] - o.rho) - hydro_drho(p.dz, a.prm[DDTGZ], a.prm[RHO0])
        return -(a.prm[D2HC] * drh * p.fr * p.r2 * p.inv_r2e * a.vol[p.j])

    return fourtakas


@diffusion("fourtakas_pair")
def _fourtakas_pair(ctx, delta, g):
    D2HC = ctx.param("2_delta_h_c0", 2.0 * delta * float(ctx.h) * float(ctx.c0))
    rho0 = float(ctx.rho0)
    INV_RHO0 = ctx.param("inv_rho0", 1.0 / rho0)
    GAMMA = float(ctx.gamma)
    SEVEN = GAMMA == 7.0
    # rho0 |g| / c0^2 = rho0 (rho0 |g| / B) / gamma: the hydrostatic density gradient at rho0
    HYD = ctx.param("rho0_g_over_c0_2", rho0 * (rho0 * abs(g) / tait_B(rho0, float(ctx.c0), GAMMA)) / GAMMA)

    @numba.njit(cache=False, inline="always")  # of scalars: terms.runtime_kernel says why
    def inv_c2_ratio(rho, inv_rho0):
        # c0^2 / c^2(rho) = (rho / rho0)^(1 - gamma)
        r = rho * inv_rho0
        if SEVEN:
            r2 = r * r
            return 1.0 / (r2 * r2 * r2)
        return r ** (1.0 - GAMMA)

    @ctx.jit
    def fourtakas_pair(o, p, a):
        rb = a.rho[p.j]
        drh = (rb - o.rho) - a.prm[HYD] * p.dz * inv_c2_ratio(0.5 * (o.rho + rb), a.prm[INV_RHO0])
        return -(a.prm[D2HC] * drh * p.fr * p.r2 * p.inv_r2e * a.vol[p.j])

    return fourtakas_pair
