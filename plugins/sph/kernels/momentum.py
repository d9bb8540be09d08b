"""The momentum equation's pressure terms: dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + ...)
grad_a W_ab + g.

* ``make_pressure_gradient(ctx, extras)``: slot ``force``; ``extras`` are the terms of slot
  ``pressure`` (added to P_a/rho_a^2 + P_b/rho_b^2 in order: the artificial pressure, the
  artificial viscosity's Pi_ab);
* ``make_tensile(ctx, eps)``: Monaghan's (2000) artificial pressure against the tensile
  instability, slot ``pressure``: (R_a + R_b) (W_ab / W(dp))^4, R = eps |P|/rho^2 where P < 0,
  else 0 (0.2 in his paper; needs ``ctx.dp``). Fluid a, every neighbour b.

Gravity is the composer's (``rates.py``): added once per particle, not per pair.
"""
from __future__ import annotations

from .terms import Term, TermContext, chain, kernel_at_dp


def make_pressure_gradient(ctx: TermContext, extras=()) -> Term:
    more = chain(extras, "pressure")

    @ctx.jit
    def pressure_gradient(o, p, a):
        p_ab = more(o.prho2 + a.prho2[p.j], o, p, a)
        fac = -a.mass[p.j] * p_ab * p.fr
        return fac * p.dx, fac * p.dy, fac * p.dz

    return Term("pressure_gradient", "force", pressure_gradient)


def make_tensile(ctx: TermContext, eps: float) -> Term:
    if eps < 0.0 or ctx.dp is None:
        raise ValueError("tensile needs an epsilon >= 0 and dp")
    EPS_T = ctx.param("tensile_eps", eps)
    INV_WDP = ctx.param("inv_w_dp", 1.0 / kernel_at_dp(ctx))
    w_ker = ctx.w

    @ctx.jit
    def tensile(o, p, a):
        fw = w_ker(p.r, a.prm) * a.prm[INV_WDP]
        fw *= fw
        eps = a.prm[EPS_T]
        return (eps * max(-o.prho2, 0.0) + eps * max(-a.prho2[p.j], 0.0)) * fw * fw

    return Term("tensile", "pressure", tensile)
