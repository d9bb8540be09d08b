"""Smoothing kernels (Wendland C2 quintic, cubic spline) in 2-D and 3-D, registered by name.

``make_kernel(kind, dim, h)`` returns two jitted scalar functions of the distance ``r``:

* ``w(r)``: the kernel value W(r, h);
* ``f(r)``: ``(dW/dr) / r``, so that ``grad_a W_ab = f(r_ab) * (r_a - r_b)``.

Both kernels have compact support ``2h`` (``q = r/h`` in ``[0, 2]``). The normalisation
constants are DualSPHysics' (Crespo et al. 2015, CPC 187): Wendland
``alpha_D = 7/(4 pi h^2)`` (2-D), ``21/(16 pi h^3)`` (3-D); cubic spline
``alpha_D = 10/(7 pi h^2)`` (2-D), ``1/(pi h^3)`` (3-D). The cubic spline is used without
DualSPHysics' tensile correction.

A kernel is a :class:`SmoothingKernel` subclass with a ``name``: its normalisation, the
coefficient of its gradient and two jitted functions of ``q`` inside the support (the support
test is written once, in ``make_kernel``). ``KINDS`` lists the registered names.
"""
from __future__ import annotations

import math

import numba

from ._memo import memoize_factory
from .jit import kernel

SUPPORT_FACTOR = 2.0  # support radius = SUPPORT_FACTOR * h for every kernel
KERNELS: dict[str, type["SmoothingKernel"]] = {}


class SmoothingKernel:
    """``value(q, alpha)`` = W inside the support; ``gradient(q, c)`` = (dW/dr)/r there, with
    ``c = grad_coefficient(alpha, 1/h^2)``."""

    name = ""

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if cls.name:
            KERNELS[cls.name] = cls

    @staticmethod
    def alpha(dim: int, h: float) -> float:
        raise NotImplementedError


class Wendland(SmoothingKernel):
    # W = a (1 - q/2)^4 (2q + 1); dW/dr = -5 a q (1 - q/2)^3 / h; f = -5 a (1 - q/2)^3 / h^2
    name = "wendland"

    @staticmethod
    def alpha(dim, h):
        return 7.0 / (4.0 * math.pi * h * h) if dim == 2 else 21.0 / (16.0 * math.pi * h**3)

    @staticmethod
    def grad_coefficient(alpha, inv_h2):
        return -5.0 * alpha * inv_h2

    @staticmethod
    @numba.njit(cache=True, inline="always")
    def value(q, alpha):
        t = 1.0 - 0.5 * q
        t2 = t * t
        return alpha * t2 * t2 * (2.0 * q + 1.0)

    @staticmethod
    @numba.njit(cache=True, inline="always")
    def gradient(q, c):
        t = 1.0 - 0.5 * q
        return c * t * t * t


class CubicSpline(SmoothingKernel):
    # W = a (1 - 1.5 q^2 + 0.75 q^3) for q < 1, a 0.25 (2 - q)^3 for 1 <= q < 2
    name = "cubic"

    @staticmethod
    def alpha(dim, h):
        return 10.0 / (7.0 * math.pi * h * h) if dim == 2 else 1.0 / (math.pi * h**3)

    @staticmethod
    def grad_coefficient(alpha, inv_h2):
        return alpha * inv_h2

    @staticmethod
    @numba.njit(cache=True, inline="always")
    def value(q, alpha):
        if q < 1.0:
            return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        t = 2.0 - q
        return alpha * 0.25 * t * t * t

    @staticmethod
    @numba.njit(cache=True, inline="always")
    def gradient(q, c):
        if q < 1.0:
            return c * (-3.0 + 2.25 * q)
        t = 2.0 - q
        return -0.75 * c * t * t / q


KINDS = tuple(KERNELS)


def kernel_class(kind: str) -> type[SmoothingKernel]:
    if kind not in KERNELS:
        raise ValueError(f"unknown kernel {kind!r}; expected one of {KINDS}")
    return KERNELS[kind]


def kernel_alpha(kind: str, dim: int, h: float) -> float:
    """The normalisation constant alpha_D of the kernel."""
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, not {dim!r}")
    return kernel_class(kind).alpha(dim, h)


def kernel_support(h: float) -> float:
    """Support radius (2h) of every kernel here."""
    return SUPPORT_FACTOR * h


@memoize_factory
def make_kernel(kind: str = "wendland", dim: int = 2, h: float = 1.0):
    """Return ``(w, f)``: jitted ``w(r)`` and ``f(r) = (dW/dr)/r`` for the kernel ``kind``.

    ``r`` is a float64 distance >= 0; both return 0 for ``r >= 2h``. ``f`` is finite at r = 0.
    """
    cls = kernel_class(kind)
    alpha = kernel_alpha(kind, dim, h)
    h = float(h)
    inv_h = 1.0 / h
    c_f = cls.grad_coefficient(alpha, 1.0 / (h * h))
    return _within_support(cls.value, alpha, inv_h), _within_support(cls.gradient, c_f, inv_h)


def _within_support(fn, c, inv_h):
    """``k(r) = fn(r/h, c)`` inside the support 2h, 0 outside."""

    @kernel(fastmath=False)
    def k(r):
        q = r * inv_h
        if q >= 2.0:
            return 0.0
        return fn(q, c)

    return k
