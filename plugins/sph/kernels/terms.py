"""What a physical term of the rate equations is, and how terms are chained into one pair function.

A term is one small factory ``make_*(ctx, ...) -> Term``: a jitted contribution ``fn(o, p, a)`` of
one neighbour pair, and the slot it adds to. The composer (``rates.py``) folds the enabled terms
of each slot, in order, into the pair function that ``gather.make_gather`` loops over, so that a
term that is off is never compiled and one that is on costs what its own arithmetic costs.

The records a contribution reads (namedtuples, by attribute):

* ``o`` (:data:`Own`): the particle a of the sum: ``i``, its velocity ``vx, vy, vz`` (vy = 0 in
  2-D), density ``rho`` and ``prho2`` = P_a / rho_a^2; and the two run's numbers every pair reads,
  ``h`` and ``eta2`` = 0.01 h^2 (read from ``prm`` once per particle: read per pair, they made the
  Riemann configuration's kernel 1.6 times slower);
* ``p`` (:data:`Pair`): the neighbour ``j`` (b) and what every term of the pair shares:
  r_ab = (dx, dy, dz), ``r2`` = |r_ab|^2, ``r``, ``fr`` = (dW/dr)/r (so grad_a W_ab = fr r_ab),
  v_ab = (dvx, dvy, dvz), ``dot`` = v_ab . r_ab, ``inv_r2e`` = 1/(r^2 + eta^2) and ``dot_rr2`` =
  dot inv_r2e;
* ``a`` (:data:`Arrays`): the particle arrays ``pos, vel, rho, mass, kind``, the per-particle
  ``prho2`` and ``vol`` = m/rho, ``aux`` (N, k), the array a term's ``prepass`` filled (the
  SPS stress), or (1, k) unused, and ``prm``, the run's numbers (below).

**The run's numbers are arguments, not constants.** A number a closure holds is a constant of the
compiled code, and a kernel that held h or c0 was compiled again for every scene (6.7 s, the rates;
docs/sph.md, "Compilation"). A term registers each number it needs with ``K = ctx.param(name, value)``
at build time and reads ``a.prm[K]`` in its contribution; the composer passes ``prm`` (``ctx.values``,
in registration order) with the arrays. The kernel functions ``ctx.w(r, prm)`` and ``ctx.f(r, prm)`` read
1/h and their normalisation from the first slots (``P_INV_H``, ``P_W_ALPHA``, ``P_F_C``); ``P_SUPP2``
(2h)^2, ``P_H`` h and ``P_ETA2`` 0.01 h^2 follow. Flags that change which code runs (2-D or 3-D, a
scaled wall factor, gamma = 7) stay compile-time: they are the configuration, compiled once each.

Slots (one accumulator each; contributions are added in the order the terms are listed):

* ``"pressure"``: added to P_a/rho_a^2 + P_b/rho_b^2 before it multiplies -m_b grad_a W_ab (the
  artificial pressure, the artificial viscosity's Pi_ab);
* ``"force"``: a vector (fx, fy, fz) added to dv_a/dt (the pressure gradient, laminar, SPS);
* ``"drho"``: a scalar added to drho_a/dt (continuity, density diffusion);
* ``"xsph"``: a vector added to the XSPH sum.

``fluid_only`` terms take fluid neighbours only (kind 0). ``ctx.jit`` is the decorator of a
contribution (a backend's device function): ``numba.njit(inline="always")`` on the CPU.
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field
from typing import Callable

import numba
import numpy as np

from .smoothing import kernel_alpha, kernel_class

Own = namedtuple("Own", "i vx vy vz rho prho2 h eta2")
Pair = namedtuple("Pair", "j dx dy dz r2 r fr dvx dvy dvz dot inv_r2e dot_rr2")
Arrays = namedtuple("Arrays", "pos vel rho mass kind prho2 vol aux prm")

# the slots every rate function's ``prm`` starts with (``TermContext.for_run``)
P_INV_H, P_W_ALPHA, P_F_C, P_SUPP2, P_H, P_ETA2 = range(6)

SLOTS = ("pressure", "force", "drho", "xsph")
VECTOR_SLOTS = ("force", "xsph")


def cpu_jit(fn):
    """The CPU backend's decorator of a contribution: inlined into the pair loop."""
    return numba.njit(cache=False, inline="always")(fn)


def _within_support(fn):
    """``k(r, inv_h, c) = fn(r / h, c)`` inside the support 2h, 0 outside."""

    @numba.njit(cache=False, inline="always")
    def k(r, inv_h, c):
        q = r * inv_h
        if q >= 2.0:
            return 0.0
        return fn(q, c)

    return k


def runtime_kernel(kind: str):
    """``(w(r, prm), f(r, prm))``: the kernel ``kind``'s W and (dW/dr)/r with 1/h and the normalisations
    read from ``prm`` (slots ``P_INV_H``, ``P_W_ALPHA``, ``P_F_C``); 0 outside the support.

    The helper inlined into the pair loop takes scalars: the first version, which read the normalisation from
    the array after its support test, made the rate kernel 9 times slower (59 ms against 6.5 ms for 9,384
    particles, one thread); reading both numbers first and passing them on runs as fast as with the
    constants compiled in."""
    cls = kernel_class(kind)
    w_of, f_of = _within_support(cls.value), _within_support(cls.gradient)

    @numba.njit(cache=False, inline="always")
    def w(r, prm):
        return w_of(r, prm[P_INV_H], prm[P_W_ALPHA])

    @numba.njit(cache=False, inline="always")
    def f(r, prm):
        return f_of(r, prm[P_INV_H], prm[P_F_C])

    return w, f


def kernel_numbers(kind: str, dim: int, h: float) -> dict:
    """The numbers every runtime kernel function reads, in their slots' order (``P_INV_H`` .. ``P_ETA2``):
    1/h, W's and (dW/dr)/r's normalisations, the squared support (2h)^2, h and eta^2 = 0.01 h^2."""
    h = float(h)
    alpha = kernel_alpha(kind, dim, h)
    return {"inv_h": 1.0 / h, "w_alpha": alpha, "f_c": kernel_class(kind).grad_coefficient(alpha, 1.0 / (h * h)),
            "supp2": (2.0 * h) ** 2, "h": h, "eta2": 0.01 * h * h}


@numba.njit(cache=False, inline="always")
def support2(a):
    """The squared support (2h)^2 of a rate function's arrays: the gathers' runtime support test."""
    return a.prm[P_SUPP2]


@dataclass(frozen=True)
class TermContext:
    """What every term may read when it is built (``rates.make_rates``): the run's numbers (h, c0, rho0,
    gamma, dp) for the Python-side arithmetic of the numbers it registers with :meth:`param`, and the
    runtime kernel functions ``w(r, prm)``, ``f(r, prm)``. Build it with :meth:`for_run`."""

    dim: int
    h: float
    c0: float
    rho0: float
    gamma: float
    dp: float | None
    kernel_kind: str
    w: Callable          # jitted W(r, prm)
    f: Callable          # jitted (dW/dr)/r (r, prm)
    jit: Callable = field(default=cpu_jit)
    values: dict = field(default_factory=dict)  # name -> value, in slot order: the rate function's prm

    @classmethod
    def for_run(cls, dim, kind, h, c0, rho0, gamma, dp):
        w, f = runtime_kernel(kind)
        ctx = cls(dim, float(h), float(c0), float(rho0), float(gamma), dp, kind, w, f)
        for name, v in kernel_numbers(kind, dim, h).items():
            ctx.param(name, v)
        return ctx

    def param(self, name: str, value: float) -> int:
        """The slot of ``prm`` that holds ``value`` (registered once per name; a second registration
        must give the same value)."""
        if name in self.values:
            if float(self.values[name]) != float(value):
                raise ValueError(f"parameter {name} registered twice with {self.values[name]} and {value}")
        else:
            self.values[name] = float(value)
        return list(self.values).index(name)

    def prm(self) -> np.ndarray:
        return np.array(list(self.values.values()), np.float64)

    @property
    def three(self) -> bool:
        return self.dim == 3

    @property
    def za(self) -> int:
        return self.dim - 1

    @property
    def eta2(self) -> float:
        return 0.01 * self.h * self.h


@dataclass(frozen=True)
class Term:
    """One physical term: ``fn(o, p, a)`` adds to ``slot`` (see the module doc).

    ``prepass(pos, vel, rho, mass, kind, slot, segs, aux)``, when given, fills ``aux`` (N,
    ``aux_width``) before the pair loop (a first gather, e.g. the SPS stress); at most one term of
    a rate function has one.
    """

    name: str
    slot: str
    fn: Callable
    fluid_only: bool = False
    prepass: Callable | None = None
    aux_width: int = 0

    def __post_init__(self):
        if self.slot not in SLOTS:
            raise ValueError(f"term {self.name}: slot must be one of {SLOTS}, got {self.slot!r}")


# ------------------------------------------------------------------ chaining contributions
@numba.njit(cache=False, inline="always")
def _same(acc, o, p, a):
    return acc


@numba.njit(cache=False, inline="always")
def _add1(acc, c):
    return acc + c


@numba.njit(cache=False, inline="always")
def _add3(acc, c):
    return (acc[0] + c[0], acc[1] + c[1], acc[2] + c[2])


@numba.njit(cache=False, inline="always")
def _add_xz(acc, c):
    # 2-D: the y component stays 0 (and its arithmetic is not compiled)
    return (acc[0] + c[0], acc[1], acc[2] + c[2])


def _step(term: Term, dim: int):
    fn = term.fn
    add = (_add3 if dim == 3 else _add_xz) if term.slot in VECTOR_SLOTS else _add1
    if term.fluid_only:
        @numba.njit(cache=False, inline="always")
        def step(acc, o, p, a):
            if a.kind[p.j] == 0:
                return add(acc, fn(o, p, a))
            return acc
    else:
        @numba.njit(cache=False, inline="always")
        def step(acc, o, p, a):
            return add(acc, fn(o, p, a))
    return step


def _then(first, second):
    @numba.njit(cache=False, inline="always")
    def both(acc, o, p, a):
        return second(first(acc, o, p, a), o, p, a)
    return both


def chain(terms, slot: str, dim: int = 3):
    """``step(acc, o, p, a) -> acc``: the contributions of ``terms`` in ``slot``, added in order (vector
    slots: (x, y, z), y left alone in 2-D)."""
    out = _same
    for t in terms:
        if t.slot == slot:
            out = _then(out, _step(t, dim))
    return out


def make_pair_record(ctx: TermContext):
    """``pair_of(o, j, dx, dy, dz, r2, a) -> Pair``: what every term of the pair (a = ``o``, b = ``j``)
    shares, computed once per pair (see :data:`Pair`)."""
    THREE, ZA = ctx.three, ctx.za
    f_ker = ctx.f

    @numba.njit(cache=False, inline="always")
    def pair_of(o, j, dx, dy, dz, r2, a):
        r = math.sqrt(r2)
        fr = f_ker(r, a.prm)
        dvx = o.vx - a.vel[j, 0]
        dvz = o.vz - a.vel[j, ZA]
        dot = dvx * dx + dvz * dz
        dvy = 0.0
        if THREE:
            dvy = o.vy - a.vel[j, 1]
            dot += dvy * dy
        inv_r2e = 1.0 / (r2 + o.eta2)
        return Pair(j, dx, dy, dz, r2, r, fr, dvx, dvy, dvz, dot, inv_r2e, dot * inv_r2e)

    return pair_of


def has_slot(terms, slot: str) -> bool:
    return any(t.slot == slot for t in terms)


def kernel_at_dp(ctx: TermContext) -> float:
    """W(dp): the kernel at the particle spacing (the artificial pressure's reference)."""
    return float(ctx.w(float(ctx.dp), ctx.prm()))

