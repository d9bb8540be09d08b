"""The WCSPH rate equations (DualSPHysics formulation): the enabled terms composed into one
parallel gather kernel.

``make_rates(dim, kernel_kind, h, *, rho0, c0, gravity, ...)`` returns the jitted function::

    rates(pos, vel, rho, press, mass, kind, slot, segs, acc, drho, mu, xsph)

Inputs (N particles, all sorted by cell as ``CellGrid.build`` prescribes):

* ``pos``, ``vel``: (N, dim) float64; ``rho``, ``press``, ``mass``: (N,) float64;
* ``kind``: (N,) integer, 0 = fluid, 1 = boundary (fixed or moving DBC particle);
* ``slot``: (N,) int64 and ``segs``: (n_occupied, nseg, 2) int64 from ``CellList``.

Outputs (written, never read; no races, each particle sums over its own neighbours):

* ``acc``: (N, dim) dv/dt (gravity included for fluid; exactly 0 for boundary particles);
* ``drho``: (N,) drho/dt, for fluid and boundary particles;
* ``mu``: (N,) max_b |h v_ab.r_ab / (r_ab^2 + eta^2)| (for the Monaghan-Kos time step);
* ``xsph``: (N, dim) XSPH velocity correction (fluid; 0 for boundary); only written when the
  factory got ``xsph=eps``; otherwise pass any array, e.g. ``np.empty((0, dim))``.

The terms, one factory each (r_ab = r_a - r_b, v_ab = v_a - v_b, grad = grad_a W_ab):

* continuity, for every particle (``continuity.py``; a boundary particle's from what moves
  relative to it) [+ density diffusion between fluid particles, ``diffusion.py``]; or the
  Riemann solver's continuity flux (``riemann.py``);
* momentum (fluid a, b = fluid and boundary): the pressure gradient (``momentum.py``) with the
  artificial pressure (``tensile``) and the artificial viscosity (``viscosity.py``) inside it, plus
  laminar + SPS (``viscosity.py``) and gravity; or the Riemann solver's pressure flux in place of
  the pressure gradient;
* XSPH (``xsph.py``).

``make_rates`` builds the list of enabled terms from its arguments (:func:`rate_terms`) and
:func:`compose_rates` folds them into the kernel: a term that is off is not compiled.
"""
from __future__ import annotations

import functools

import numba
import numpy as np
from numba import prange

from ._memo import memoize_factory
from .boundary_force import compose_boundary_force
from .continuity import make_boundary_continuity, make_continuity
from .diffusion import make_diffusion
from .gather import make_gather
from .jit import kernel
from .momentum import make_pressure_gradient, make_tensile
from .riemann import make_riemann_continuity, make_riemann_pressure
from .terms import P_ETA2, P_H, Arrays, Own, TermContext, chain, has_slot, make_pair_record, support2
from .viscosity import make_artificial_viscosity, make_laminar, make_sps
from .xsph import make_xsph


def _gravity_vector(gravity, dim):
    g = np.asarray(gravity, np.float64)
    if g.ndim == 0:
        v = np.zeros(dim)
        v[-1] = -abs(float(g))
        return v
    if g.shape != (dim,):
        raise ValueError(f"gravity must be a scalar or have {dim} components")
    return g.copy()


def rate_terms(ctx: TermContext, *, gvec, alpha=0.01, sps=False, nu=1.0e-6, cs_smag=0.12, blin=0.0066,
               diffusion="fourtakas", delta=0.1, xsph=None, periodic_axis=None, period=None, visc_bound=1.0,
               tensile=None, riemann=None) -> list:
    """The enabled terms, in the order their contributions are added."""
    if sps and ctx.dp is None:
        raise ValueError("sps needs dp (the Smagorinsky filter length)")
    if visc_bound < 0.0:
        raise ValueError("visc_bound must be >= 0")
    artificial_pressure = make_tensile(ctx, tensile) if tensile is not None else None  # (checks eps and dp)
    extras = [artificial_pressure] if tensile else []
    if alpha is not None and alpha != 0.0:
        extras.append(make_artificial_viscosity(ctx, alpha, visc_bound))
    if riemann is not None:  # (eta, hydrostatic): the Riemann fluxes in place of continuity and pressure
        eta, hydrostatic = riemann
        terms = [make_riemann_continuity(ctx, float(-gvec[-1]), hydrostatic), make_riemann_pressure(ctx, eta, extras)]
    else:
        terms = [make_continuity(ctx), make_pressure_gradient(ctx, extras)]
    if sps:
        terms += [make_laminar(ctx, nu, visc_bound),
                  make_sps(ctx, dp=ctx.dp, cs=cs_smag, blin=blin, periodic_axis=periodic_axis, period=period)]
    if diffusion is not None:
        terms.append(make_diffusion(ctx, diffusion, delta, float(-gvec[-1])))
    if xsph is not None and xsph != 0.0:
        terms.append(make_xsph(ctx))
    return terms


@memoize_factory
def make_rates(dim: int, kernel_kind: str = "wendland", h: float = 1.0, *, rho0: float = 1000.0,
               c0: float, gravity=9.81, alpha: float | None = 0.01, sps: bool = False,
               nu: float = 1.0e-6, dp: float | None = None, cs_smag: float = 0.12,
               blin: float = 0.0066, diffusion: str | None = "fourtakas", delta: float = 0.1,
               gamma: float = 7.0, xsph: float | None = None, periodic_axis: int | None = None,
               period: float | None = None, visc_bound: float = 1.0, tensile: float | None = None,
               riemann: tuple[float, bool] | None = None):
    """Build the jitted ``rates`` function with only the enabled terms (see module doc).

    gravity: scalar g (acts as -|g| along the last axis) or a (dim,) vector.
    alpha: artificial viscosity coefficient, None omits the term.
    sps: laminar (nu) + SPS turbulence; needs ``dp`` (the Smagorinsky filter length).
    diffusion: None, "fourtakas" or "molteni", coefficient ``delta``.
    xsph: XSPH epsilon or None.
    visc_bound: factor on the viscous terms of fluid-boundary pairs.
    tensile: Monaghan's (2000) artificial pressure epsilon for negative pressures (0.2 there), None
    omits it; needs ``dp`` (the particle spacing in f_ab = W(r)/W(dp)).
    riemann: (eta, hydrostatic) of the Riemann fluxes (``riemann.py``) in place of the continuity
    equation and the pressure gradient, None for those.
    """
    if dim not in (2, 3):
        raise ValueError("dim must be 2 or 3")
    if periodic_axis is not None and period is None:
        raise ValueError("periodic_axis needs period")
    ctx = TermContext.for_run(dim, kernel_kind, float(h), float(c0), float(rho0), float(gamma), dp)
    gvec = _gravity_vector(gravity, dim)
    terms = rate_terms(ctx, gvec=gvec, alpha=alpha, sps=sps, nu=nu, cs_smag=cs_smag, blin=blin,
                       diffusion=diffusion, delta=delta, xsph=xsph, periodic_axis=periodic_axis, period=period,
                       visc_bound=visc_bound, tensile=tensile, riemann=riemann)
    rates = RateFunction(compose_rates(ctx, terms, gvec, xsph_eps=xsph, periodic_axis=periodic_axis, period=period),
                         ctx.prm())
    # the reaction of the same terms on moving boundary particles (the work of a paddle): built, and
    # compiled, only when a run with a moving boundary asks for it
    rates.boundary_power = functools.cache(lambda: compose_boundary_force(ctx, terms, periodic_axis, period))
    rates.flags = dict(dim=dim, kernel=kernel_kind, h=float(h), viscosity=alpha is not None and alpha != 0.0,
                       sps=bool(sps), diffusion=diffusion, xsph=xsph is not None and xsph != 0.0,
                       periodic_axis=periodic_axis, visc_bound=float(visc_bound),
                       tensile=float(tensile) if tensile else 0.0, riemann=riemann, terms=[t.name for t in terms])
    return rates


class RateFunction:
    """``rates(pos, vel, rho, press, mass, kind, slot, segs, acc, drho, mu, xsph)`` of the module doc: the
    compiled kernel (``.kernel``, which takes the run's numbers ``prm`` as a last argument, terms.py) with
    this run's numbers bound. ``stats`` are the kernel's compilation statistics."""

    def __init__(self, kernel, prm):
        self.kernel = kernel
        self.prm = prm

    def __call__(self, pos, vel, rho, press, mass, kind, slot, segs, acc, drho, mu, xsph):
        self.kernel(pos, vel, rho, press, mass, kind, slot, segs, acc, drho, mu, xsph, self.prm)

    @property
    def stats(self):
        return self.kernel.stats


def compose_rates(ctx: TermContext, terms, gvec, *, xsph_eps=None, periodic_axis=None, period=None):
    """The parallel rate kernel of ``terms`` (see the module doc for its arguments; ``prm``, the run's
    numbers, follows them)."""
    pre = [t for t in terms if t.prepass is not None]
    if len(pre) > 1:
        raise ValueError(f"at most one term may have a prepass, got {[t.name for t in pre]}")
    PREPASS = pre[0].prepass if pre else None
    HAS_PRE = PREPASS is not None
    NAUX = pre[0].aux_width if pre else 1
    DIM, THREE, ZA = ctx.dim, ctx.three, ctx.za
    GX = ctx.param("gx", float(gvec[0]))
    GY = ctx.param("gy", float(gvec[1]) if THREE else 0.0)
    GZ = ctx.param("gz", float(gvec[ZA]))
    XSPH = has_slot(terms, "xsph")
    EPS = ctx.param("xsph_eps", float(xsph_eps) if XSPH else 0.0)
    drho_terms = chain(terms, "drho")
    force_terms = chain(terms, "force", DIM)
    xsph_terms = chain(terms, "xsph", DIM)

    pair_of = make_pair_record(ctx)

    @numba.njit(cache=False, inline="always")
    def fluid_pair(acc, o, j, dx, dy, dz, r2, a):
        dr, mumax, ax, ay, az, sx, sy, sz = acc
        p = pair_of(o, j, dx, dy, dz, r2, a)
        dr = drho_terms(dr, o, p, a)
        m_ab = o.h * abs(p.dot_rr2)
        if m_ab > mumax:
            mumax = m_ab
        ax, ay, az = force_terms((ax, ay, az), o, p, a)
        sx, sy, sz = xsph_terms((sx, sy, sz), o, p, a)
        return dr, mumax, ax, ay, az, sx, sy, sz

    fluid = make_gather(fluid_pair, ctx.dim, None, periodic_axis, period, support=support2).fold
    skip_fixed, boundary_pair = make_boundary_continuity(ctx)
    boundary = make_gather(boundary_pair, ctx.dim, None, periodic_axis, period, skip=skip_fixed,
                           support=support2).fold

    @kernel(parallel=True)
    def rates(pos, vel, rho, press, mass, kind, slot, segs, acc, drho, mu, xsph_out, prm):
        n = pos.shape[0]
        if HAS_PRE:
            aux = np.empty((n, NAUX))
            PREPASS(pos, vel, rho, mass, kind, slot, segs, aux, prm)
        else:
            aux = np.empty((1, NAUX))
        # per-particle P/rho^2 and volume m/rho: one division each instead of one per pair
        prho2 = np.empty(n)
        vol = np.empty(n)
        for i in prange(n):
            r_i = rho[i]
            prho2[i] = press[i] / (r_i * r_i)
            vol[i] = mass[i] / r_i
        a = Arrays(pos, vel, rho, mass, kind, prho2, vol, aux, prm)
        gx, gy, gz, eps, h, eta2 = prm[GX], prm[GY], prm[GZ], prm[EPS], prm[P_H], prm[P_ETA2]
        for i in prange(n):
            xi = pos[i, 0]
            zi = pos[i, ZA]
            yi = pos[i, 1] if THREE else 0.0
            o = Own(i, vel[i, 0], vel[i, 1] if THREE else 0.0, vel[i, ZA], rho[i], prho2[i], h, eta2)
            if kind[i] != 0:
                dr, mumax = boundary(o, xi, yi, zi, segs, slot[i], pos, (0.0, 0.0), a)
                drho[i] = dr
                mu[i] = mumax
                for d in range(DIM):
                    acc[i, d] = 0.0
                    if XSPH:
                        xsph_out[i, d] = 0.0
                continue
            # fluid particle: every neighbour (self included: all its terms vanish, r_ab = 0)
            dr, mumax, ax, ay, az, sx, sy, sz = fluid(o, xi, yi, zi, segs, slot[i], pos,
                                                      (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), a)
            drho[i] = dr
            mu[i] = mumax
            acc[i, 0] = ax + gx
            acc[i, ZA] = az + gz
            if THREE:
                acc[i, 1] = ay + gy
            if XSPH:
                xsph_out[i, 0] = eps * sx
                xsph_out[i, ZA] = eps * sz
                if THREE:
                    xsph_out[i, 1] = eps * sy

    return rates
