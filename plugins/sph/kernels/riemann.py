"""Pressure and continuity fluxes from a low-dissipation Riemann solver (Zhang, Hu & Adams 2017,
"A weakly compressible SPH method based on a low-dissipation Riemann solver", J. Comput. Phys.
335, 605-620), in its linearised acoustic form: the one-dimensional Riemann problem along each pair's line,
with e_ab = r_ab / r, states (rho, U = v . e_ab, P) of a and b and the reference sound speed c0:

* closing speed  dU = (v_b - v_a) . e_ab = -v_ab . r_ab / r (> 0 where the pair closes);
* P* = (P_a + P_b) / 2 + beta rho_ab dU / 2, beta = min(eta max(dU, 0), c0): the dissipation acts
  only in compression and is limited by the closing speed (eta = 3 in the paper), so a pair that
  moves apart or slides past feels the mean pressure alone;
* v* = (v_a + v_b) / 2 + (P_b - P_a) / (2 rho_ab c0) e_ab.

``make_riemann_pressure(ctx, eta, extras)``, slot ``force``: dv_a/dt = -sum_b m_b (2 P* / (rho_a
rho_b) + extras) grad_a W_ab, in place of the pressure gradient (``momentum.py``; ``extras`` are the
terms of slot ``pressure``, e.g. the artificial pressure, added as there).

``make_riemann_continuity(ctx, g, hydrostatic)``, slot ``drho``: drho_a/dt = 2 rho_a sum_b V_b (v_a -
v*) . grad_a W_ab = rho_a sum_b V_b fr (v_ab . r_ab - dP r / (rho_ab c0)), in place of the continuity
equation and the density diffusion (its dP term is a density diffusion whose coefficient is r c0, a
delta-SPH delta of about r / 2h). With ``hydrostatic`` the pressure difference is taken without its
hydrostatic part, dP = (P_b - P_a) - rho0 |g| z_ab, as Fourtakas et al. (2019) do for delta-SPH:
still water then keeps the density its weight gives it instead of diffusing it towards uniform.

Both read every neighbour (fluid and boundary: a wall particle's pressure is its boundary model's,
its velocity the wall's). With no artificial viscosity and no density diffusion this is the scheme
of the paper; either may be added (they are separate terms).
"""
from __future__ import annotations

from .terms import Term, TermContext, chain


def make_riemann_pressure(ctx: TermContext, eta: float, extras=()) -> Term:
    if eta <= 0.0:
        raise ValueError("the Riemann limiter eta must be > 0")
    ETA, C0 = ctx.param("riemann_eta", eta), ctx.param("c0", ctx.c0)
    more = chain(extras, "pressure")

    @ctx.jit
    def riemann_pressure(o, p, a):
        eta, c0 = a.prm[ETA], a.prm[C0]  # read before any return (terms.runtime_kernel says why)
        if p.r == 0.0:
            return 0.0, 0.0, 0.0
        rb = a.rho[p.j]
        pa = o.prho2 * o.rho * o.rho
        pb = a.prho2[p.j] * rb * rb
        du = -p.dot / p.r
        beta = min(max(eta * du, 0.0), c0)
        pstar = 0.5 * (pa + pb) + 0.25 * beta * (o.rho + rb) * du
        p_ab = more(2.0 * pstar / (o.rho * rb), o, p, a)
        fac = -a.mass[p.j] * p_ab * p.fr
        return fac * p.dx, fac * p.dy, fac * p.dz

    return Term("riemann_pressure", "force", riemann_pressure)


def make_riemann_continuity(ctx: TermContext, g: float, hydrostatic: bool = True) -> Term:
    C0 = ctx.param("c0", ctx.c0)
    RHO0G = ctx.param("riemann_rho0_g", float(ctx.rho0) * abs(float(g)) if hydrostatic else 0.0)

    @ctx.jit
    def riemann_continuity(o, p, a):
        rb = a.rho[p.j]
        dp = a.prho2[p.j] * rb * rb - o.prho2 * o.rho * o.rho - a.prm[RHO0G] * p.dz
        return o.rho * a.vol[p.j] * p.fr * (p.dot - 2.0 * dp * p.r / ((o.rho + rb) * a.prm[C0]))

    return Term("riemann_continuity", "drho", riemann_continuity)
