"""The momentum equation's viscous terms.

* ``make_artificial_viscosity(ctx, alpha, visc_bound)`` (Monaghan 1992), slot ``pressure``:
  Pi_ab = -alpha c0 mu_ab / rho_ab where v_ab . r_ab < 0 (else 0), mu_ab = h v_ab . r_ab /
  (r^2 + eta^2), rho_ab = (rho_a + rho_b)/2, eta^2 = 0.01 h^2;
* ``make_laminar(ctx, nu, visc_bound)`` (Lo & Shao 2002), slot ``force``:
  + sum_b m_b 4 nu (r_ab . grad) / ((rho_a + rho_b)(r^2 + eta^2)) v_ab;
* ``make_sps(ctx, cs, blin, ...)`` (Dalrymple & Rogers 2006, as DualSPHysics), slot ``force``,
  fluid neighbours only: + sum_b m_b (tau_a + tau_b) . grad with tau/rho^2 from the Smagorinsky
  model (Cs = 0.12, blin = 0.0066, filter length dp), computed by its ``prepass`` (a first gather)
  from the velocity gradient (tau = 0 on boundary particles).

``visc_bound`` (DualSPHysics' ViscoBoundFactor, default 1) multiplies the first two for a boundary
neighbour b: 0 takes the wall's shear out and leaves its pressure (a free-slip wall).
"""
from __future__ import annotations

import math

import numba
from numba import prange

from .gather import make_gather
from .jit import kernel
from .terms import P_SUPP2, Term, TermContext


def _wall_factor(ctx: TermContext, visc_bound: float):
    if visc_bound < 0.0:
        raise ValueError("visc_bound must be >= 0")
    SCALE_VB = float(visc_bound) != 1.0  # compiled in only when the wall's viscous terms are scaled
    VB = ctx.param("visc_bound", visc_bound)

    @numba.njit(cache=False, inline="always")
    def factor(a, j):
        # the factor read before the branch: read inside it, it made the rate kernel 18 times slower
        # (146 ms against 8.2 ms, 9,384 particles, visc_bound 0.3; terms.runtime_kernel)
        vb = a.prm[VB]
        vf = 1.0
        if SCALE_VB:
            if a.kind[j] != 0:
                vf = vb
        return vf

    return factor


def make_artificial_viscosity(ctx: TermContext, alpha: float, visc_bound: float = 1.0) -> Term:
    AV2 = ctx.param("alpha_2_c0_h", 2.0 * float(alpha) * float(ctx.c0) * float(ctx.h))
    factor = _wall_factor(ctx, visc_bound)

    @ctx.jit
    def artificial_viscosity(o, p, a):
        # Pi_ab = -alpha c0 mu_ab / rho_ab when v_ab.r_ab < 0 (branch-free)
        return -(factor(a, p.j) * a.prm[AV2] * min(p.dot_rr2, 0.0) / (o.rho + a.rho[p.j]))

    return Term("artificial_viscosity", "pressure", artificial_viscosity)


def make_laminar(ctx: TermContext, nu: float, visc_bound: float = 1.0) -> Term:
    NU4 = ctx.param("4_nu", 4.0 * float(nu))
    factor = _wall_factor(ctx, visc_bound)

    @ctx.jit
    def laminar(o, p, a):
        vt = factor(a, p.j) * a.mass[p.j] * a.prm[NU4] * p.fr * p.r2 * p.inv_r2e / (o.rho + a.rho[p.j])
        return vt * p.dvx, vt * p.dvy, vt * p.dvz

    return Term("laminar", "force", laminar)


def make_sps(ctx: TermContext, *, dp: float, cs: float = 0.12, blin: float = 0.0066, periodic_axis=None,
             period=None) -> Term:
    THREE, ZA = ctx.three, ctx.za
    NT = 6 if THREE else 3
    SMAG = ctx.param("smagorinsky_cs_dp_2", (float(cs) * float(dp)) ** 2)
    BLIN = ctx.param("2_3_blin_dp_2", (2.0 / 3.0) * float(blin) * float(dp) ** 2)
    f_ker = ctx.f

    @numba.njit(cache=False, inline="always")
    def support(data):
        return data[4][P_SUPP2]

    @numba.njit(cache=False, inline="always")
    def not_self(o, j, a):
        return j == o[0]

    @numba.njit(cache=False, inline="always")
    def gradient(g, o, j, dx, dy, dz, r2, a):
        # o = (i, vx, vy, vz); g = (gxx, gxy, gxz, gyy, gyz, gzz): sum_b V_b v_ba (x) grad_a W_ab
        gxx, gxy, gxz, gyy, gyz, gzz = g
        pos, vel, rho, mass, prm = a
        fr = f_ker(math.sqrt(r2), prm)
        vol = -mass[j] / rho[j]
        frx = fr * dx
        frz = fr * dz
        dvx = (o[1] - vel[j, 0]) * vol
        dvz = (o[3] - vel[j, ZA]) * vol
        if THREE:
            fry = fr * dy
            dvy = (o[2] - vel[j, 1]) * vol
            gxx += dvx * frx
            gxy += dvx * fry + dvy * frx
            gxz += dvx * frz + dvz * frx
            gyy += dvy * fry
            gyz += dvy * frz + dvz * fry
            gzz += dvz * frz
        else:
            gxx += dvx * frx
            gxz += dvx * frz + dvz * frx
            gzz += dvz * frz
        return gxx, gxy, gxz, gyy, gyz, gzz

    fold = make_gather(gradient, ctx.dim, None, periodic_axis, period, skip=not_self, support=support).fold

    @kernel(parallel=True)
    def sps_stress(pos, vel, rho, mass, kind, slot, segs, tau, prm):
        smag, blin = prm[SMAG], prm[BLIN]
        for i in prange(pos.shape[0]):
            for k in range(NT):
                tau[i, k] = 0.0
            if kind[i] != 0:
                continue
            vyi = vel[i, 1] if THREE else 0.0
            yi = pos[i, 1] if THREE else 0.0
            gxx, gxy, gxz, gyy, gyz, gzz = fold((i, vel[i, 0], vyi, vel[i, ZA]), pos[i, 0], yi, pos[i, ZA], segs,
                                                slot[i], pos, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (pos, vel, rho, mass, prm))
            prr = 2.0 * (gxx * gxx + gyy * gyy + gzz * gzz) + gxy * gxy + gxz * gxz + gyz * gyz
            visc_sps = smag * math.sqrt(prr)
            div_u = gxx + gyy + gzz
            sumsps = -((2.0 / 3.0) * visc_sps * div_u + blin * prr)
            one_rho = 1.0 / rho[i]
            two_v = 2.0 * visc_sps
            if THREE:
                tau[i, 0] = one_rho * (two_v * gxx + sumsps)
                tau[i, 1] = one_rho * (visc_sps * gxy)
                tau[i, 2] = one_rho * (visc_sps * gxz)
                tau[i, 3] = one_rho * (two_v * gyy + sumsps)
                tau[i, 4] = one_rho * (visc_sps * gyz)
                tau[i, 5] = one_rho * (two_v * gzz + sumsps)
            else:
                tau[i, 0] = one_rho * (two_v * gxx + sumsps)
                tau[i, 1] = one_rho * (visc_sps * gxz)
                tau[i, 2] = one_rho * (two_v * gzz + sumsps)

    @ctx.jit
    def sps(o, p, a):
        t, j = a.aux, p.j
        frx = p.fr * p.dx
        frz = p.fr * p.dz
        mj = a.mass[j]
        if THREE:
            fry = p.fr * p.dy
            s_xx = t[o.i, 0] + t[j, 0]
            s_xy = t[o.i, 1] + t[j, 1]
            s_xz = t[o.i, 2] + t[j, 2]
            s_yy = t[o.i, 3] + t[j, 3]
            s_yz = t[o.i, 4] + t[j, 4]
            s_zz = t[o.i, 5] + t[j, 5]
            return (mj * (s_xx * frx + s_xy * fry + s_xz * frz), mj * (s_xy * frx + s_yy * fry + s_yz * frz),
                    mj * (s_xz * frx + s_yz * fry + s_zz * frz))
        s_xx = t[o.i, 0] + t[j, 0]
        s_xz = t[o.i, 1] + t[j, 1]
        s_zz = t[o.i, 2] + t[j, 2]
        return mj * (s_xx * frx + s_xz * frz), 0.0, mj * (s_xz * frx + s_zz * frz)

    return Term("sps", "force", sps, fluid_only=True, prepass=sps_stress, aux_width=NT)

