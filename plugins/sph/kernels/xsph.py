"""XSPH (Monaghan 1989): the velocity correction eps sum_b (m_b / rho_ab) v_ba W_ab, fluid
neighbours only; the particle moves with v + the correction (``integrator.py``). Slot ``xsph``;
the composer multiplies the sum by eps.
"""
from __future__ import annotations

from .terms import Term, TermContext


def make_xsph(ctx: TermContext) -> Term:
    w_ker = ctx.w

    @ctx.jit
    def xsph(o, p, a):
        wf = a.mass[p.j] * w_ker(p.r, a.prm) / (0.5 * (o.rho + a.rho[p.j]))
        return -(wf * p.dvx), -(wf * p.dvy), -(wf * p.dvz)

    return Term("xsph", "xsph", xsph, fluid_only=True)
