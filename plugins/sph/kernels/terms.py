"""What a physical term of the rate equations is, and how terms are chained into one pair function.

A term is one small factory ``make_*(ctx, ...) -> Term``: a jitted contribution ``fn(o, p, a)`` of
one neighbour pair, and the slot it adds to. The composer (``rates.py``) folds the enabled terms
of each slot, in order, into the pair function that ``gather.make_gather`` loops over, so that a
term that is off is never compiled and one that is on costs what its own arithmetic costs.

The records a contribution reads (namedtuples, by attribute):

* ``o`` (:data:`Own`): the particle a of the sum: ``i``, its velocity ``vx, vy, vz`` (vy = 0 in
  2-D), density ``rho`` and ``prho2`` = P_a / rho_a^2;
* ``p`` (:data:`Pair`): the neighbour ``j`` (b) and what every term of the pair shares:
  r_ab = (dx, dy, dz), ``r2`` = |r_ab|^2, ``r``, ``fr`` = (dW/dr)/r (so grad_a W_ab = fr r_ab),
  v_ab = (dvx, dvy, dvz), ``dot`` = v_ab . r_ab, ``inv_r2e`` = 1/(r^2 + eta^2) and ``dot_rr2`` =
  dot inv_r2e;
* ``a`` (:data:`Arrays`): the particle arrays ``pos, vel, rho, mass, kind``, the per-particle
  ``prho2`` and ``vol`` = m/rho, and ``aux`` (N, k), the array a term's ``prepass`` filled (the
  SPS stress), or (1, k) unused.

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

Own = namedtuple("Own", "i vx vy vz rho prho2")
Pair = namedtuple("Pair", "j dx dy dz r2 r fr dvx dvy dvz dot inv_r2e dot_rr2")
Arrays = namedtuple("Arrays", "pos vel rho mass kind prho2 vol aux")

SLOTS = ("pressure", "force", "drho", "xsph")
VECTOR_SLOTS = ("force", "xsph")


def cpu_jit(fn):
    """The CPU backend's decorator of a contribution: inlined into the pair loop."""
    return numba.njit(cache=False, inline="always")(fn)


@dataclass(frozen=True)
class TermContext:
    """The constants every term may read; built once per rate function (``rates.make_rates``)."""

    dim: int
    h: float
    c0: float
    rho0: float
    gamma: float
    dp: float | None
    w: Callable          # jitted W(r)
    f: Callable          # jitted (dW/dr)/r
    jit: Callable = field(default=cpu_jit)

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
    THREE, ZA, ETA2 = ctx.three, ctx.za, ctx.eta2
    f_ker = ctx.f

    @numba.njit(cache=False, inline="always")
    def pair_of(o, j, dx, dy, dz, r2, a):
        r = math.sqrt(r2)
        fr = f_ker(r)
        dvx = o.vx - a.vel[j, 0]
        dvz = o.vz - a.vel[j, ZA]
        dot = dvx * dx + dvz * dz
        dvy = 0.0
        if THREE:
            dvy = o.vy - a.vel[j, 1]
            dot += dvy * dy
        inv_r2e = 1.0 / (r2 + ETA2)
        return Pair(j, dx, dy, dz, r2, r, fr, dvx, dvy, dvz, dot, inv_r2e, dot * inv_r2e)

    return pair_of


def has_slot(terms, slot: str) -> bool:
    return any(t.slot == slot for t in terms)


def kernel_at_dp(ctx: TermContext) -> float:
    """W(dp): the kernel at the particle spacing (the artificial pressure's reference)."""
    return float(ctx.w(float(ctx.dp)))

