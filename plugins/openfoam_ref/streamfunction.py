"""Steady periodic waves by Fenton's Fourier approximation (the stream-function method).

:func:`stream_function` solves Rienecker & Fenton's (1981) equations (Fenton 1988) for a
wave of height H, period T and depth h and returns a :class:`StreamFunctionWave` with the
``Bjs``/``Ejs`` coefficients v1912's ``streamFunction`` model reads. It starts from the core's
linear dispersion relation (:func:`tsunamicase.dispersion.dispersion_k`); the highest steady
wave it stops at (:func:`breaking_height`, Fenton 1990) lives here, so :mod:`waves` builds on
this module.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from tsunamicase.dispersion import dispersion_k


def breaking_height(period: float, depth: float, g: float = 9.81) -> float:
    """Highest steady wave of period T at depth h [m]: Fenton's (1990) fit to Williams' (1981)
    limits, H_max / h as a function of the wavelength; solved for L with the nonlinear
    dispersion of that limiting wave approximated by the linear L (conservative: the true L
    is longer, the true limit a little higher)."""
    L = 2 * math.pi / dispersion_k(period, depth, g)
    r = L / depth
    return depth * (0.141063 * r + 0.0095721 * r ** 2 + 0.0077829 * r ** 3) / (
        1 + 0.0788340 * r + 0.0317567 * r ** 2 + 0.0093407 * r ** 3)


# ------------------------------------------------------------------ Fenton's Fourier method
@dataclass
class StreamFunctionWave:
    """A steady periodic wave by Fenton's Fourier approximation (dimensional output).

    ``B`` and ``E`` are the dimensionless coefficients v1912's ``streamFunction`` model
    reads (``Bjs``, ``Ejs``): in the fixed frame, with z above the bed,
    u = c - ubar + sqrt(g/k) sum j B_j cosh(j k z)/cosh(j k h) cos(j theta),
    eta - h = (1/k) sum E_j cos(j theta), theta = k x - omega t + phase.
    """

    height: float
    period: float
    depth: float
    g: float
    n: int
    k: float
    wavelength: float
    celerity: float
    ubar: float  # mean fluid speed in the frame of the wave (v1912: uMean)
    current: str  # "eulerian" (c_E = 0) or "mass_flux" (c_S = 0)
    B: np.ndarray
    E: np.ndarray
    eta_nodes: np.ndarray  # surface height above the bed at x = 0 .. L/2 (n + 1 nodes)
    info: dict = field(default_factory=dict)

    def eta(self, theta) -> np.ndarray:
        """Surface elevation above the mean level [m] at phase theta."""
        theta = np.asarray(theta, float)
        j = np.arange(1, self.n + 1)
        return (self.E[None, :] * np.cos(np.multiply.outer(theta.ravel(), j))).sum(1).reshape(theta.shape) / self.k

    def velocity(self, theta, z) -> tuple[np.ndarray, np.ndarray]:
        """(u, w) in the fixed frame at phase theta, height z above the bed."""
        theta, z = np.broadcast_arrays(np.asarray(theta, float), np.asarray(z, float))
        j = np.arange(1, self.n + 1)
        kh = self.k * self.depth
        a = np.multiply.outer(z.ravel(), j) * self.k
        th = np.multiply.outer(theta.ravel(), j)
        s = math.sqrt(self.g / self.k)
        cj = np.cosh(j * kh)
        u = self.celerity - self.ubar + s * (j * self.B * np.cosh(a) / cj * np.cos(th)).sum(1)
        w = s * (j * self.B * np.sinh(a) / cj * np.sin(th)).sum(1)
        return u.reshape(z.shape), w.reshape(z.shape)


def _residual(z: np.ndarray, N: int, H_d: float, tau: float, current: str) -> np.ndarray:
    """Rienecker & Fenton's equations, all in units of k and g (Fenton 1988).

    z = [kd, k eta_0..k eta_N, B_1..B_N, ubar', c', Q', R'] (primes: scaled by sqrt(g/k),
    sqrt(g/k^3), g/k). Collocation at x_m = m L / (2N) from crest (m = 0) to trough (m = N).
    """
    kd = z[0]
    eta = z[1:N + 2]
    B = z[N + 2:2 * N + 2]
    ub, c, Q, R = z[2 * N + 2:2 * N + 6]
    m = np.arange(N + 1)
    j = np.arange(1, N + 1)
    cosjm = np.cos(np.outer(m, j) * math.pi / N)
    sinjm = np.sin(np.outer(m, j) * math.pi / N)
    # sinh(j eta)/cosh(j kd) without overflow: exp(j (eta - kd)) * (1 - exp(-2 j eta)) / (1 + exp(-2 j kd))
    je = np.outer(eta, j)
    jd = j * kd
    S = np.exp(je - jd) * (1 - np.exp(-2 * je)) / (1 + np.exp(-2 * jd))
    C = np.exp(je - jd) * (1 + np.exp(-2 * je)) / (1 + np.exp(-2 * jd))
    psi = -ub * eta + (S * cosjm) @ B + Q
    u = -ub + (C * cosjm) @ (j * B)
    v = (S * sinjm) @ (j * B)
    bern = 0.5 * (u ** 2 + v ** 2) + eta - R
    w = np.ones(N + 1)
    w[0] = w[-1] = 0.5
    mean = (w @ eta) / N - kd
    hgt = eta[0] - eta[-1] - H_d * kd
    per = c * tau * math.sqrt(kd) - 2 * math.pi
    cur = (c - ub) if current == "eulerian" else (c - Q / kd)
    return np.concatenate([psi, bern, [mean, hgt, per, cur]])


def _newton(f, z: np.ndarray, tol: float = 1e-12, max_iter: int = 30) -> tuple[np.ndarray, bool]:
    """Newton's method with a forward-difference Jacobian (Fenton's choice); (z, converged)."""
    with np.errstate(all="ignore"):
        return _newton_loop(f, z, tol, max_iter)


def _newton_loop(f, z, tol, max_iter):
    for _ in range(max_iter):
        r = f(z)
        if not np.all(np.isfinite(r)):
            return z, False
        J = np.empty((len(r), len(z)))
        for i in range(len(z)):
            dz = 1e-7 * max(1.0, abs(z[i]))
            zz = z.copy()
            zz[i] += dz
            J[:, i] = (f(zz) - r) / dz
        try:
            d = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            return z, False
        if not np.all(np.isfinite(d)) or z[0] + d[0] <= 0:
            return z, False
        z = z + d
        if np.abs(d).max() < tol:
            r = f(z)
            return z, bool(np.all(np.isfinite(r)) and np.abs(r).max() < 1e-9)
    return z, False


@functools.lru_cache(maxsize=32)  # the same wave is solved once per process (case writer, checks, tests)
def stream_function(height: float, period: float, depth: float, g: float = 9.81, n: int | None = None,
                    current: str = "mass_flux", cap: bool = False) -> StreamFunctionWave:
    """Solve Fenton's Fourier approximation for the steady wave (H, T, h).

    ``current``: ``"mass_flux"`` (zero mean mass flux, c_S = 0: a closed flume, the
    inlet puts no net volume into the domain) or ``"eulerian"`` (no mean current at a
    fixed point, c_E = 0). ``n`` Fourier terms (default from H / H_break: 12 to 32).
    The height is raised from a small linear wave in steps (Newton from the previous
    solution, extrapolated; the step halves where Newton fails). Raises ValueError when
    no solution is found: the wave is higher than the highest steady wave of that period
    and depth (Williams 1981; about H_break of :func:`breaking_height`); with ``cap`` it
    returns the highest wave reached instead (``height`` is then that wave's, and
    ``info["capped_from"]`` the height asked for).
    """
    H, T, h = float(height), float(period), float(depth)
    hb = breaking_height(T, h, g)
    frac = H / hb
    if n is None:
        n = int(min(32, max(12, round(12 + 30 * max(0.0, frac - 0.3)))))
    N = int(n)
    tau = T * math.sqrt(g / h)
    k0 = dispersion_k(T, h, g)
    kd0 = k0 * h
    H_d = H / h
    kH = 0.05 * H_d * kd0
    eta = kd0 + 0.5 * kH * np.cos(np.arange(N + 1) * math.pi / N)
    B = np.zeros(N)
    B[0] = 0.5 * kH / math.sqrt(math.tanh(kd0))
    c = math.sqrt(math.tanh(kd0))
    z = np.concatenate([[kd0], eta, B, [c, c, c * kd0, 0.5 * c ** 2 + kd0]])
    hd, step = 0.05 * H_d, 0.05 * H_d
    z, ok = _newton(lambda x: _residual(x, N, hd, tau, current), z)
    prev = None
    while ok and hd < H_d:
        target = min(H_d, hd + step)
        guess = z if prev is None else z + (z - prev[0]) * (target - hd) / (hd - prev[1])
        zn, ok_n = _newton(lambda x: _residual(x, N, target, tau, current), guess)
        if ok_n:
            prev, z, hd = (z, hd), zn, target
            step = min(1.5 * step, 0.1 * H_d)
        else:
            step *= 0.5
            if step < 2e-3 * H_d:
                ok = False
    capped = None
    if not ok and cap and hd < H_d:
        capped, H, H_d = H, hd * h, hd
    elif not ok:
        raise ValueError(f"no steady wave of H = {H:.4g} m, T = {T:.4g} s in h = {h:.4g} m (Fenton's Fourier "
                         f"method, {N} terms, reached H = {hd * h:.4g} m): higher than the highest steady wave "
                         f"(about {hb:.3g} m: Williams 1981, Fenton 1990)")
    kd = z[0]
    k = kd / h
    eta = z[1:N + 2]
    B = z[N + 2:2 * N + 2]
    ub, c, Q, R = z[2 * N + 2:2 * N + 6]
    m = np.arange(N + 1)
    j = np.arange(1, N + 1)
    w = np.ones(N + 1)
    w[0] = w[-1] = 0.5
    E = (2.0 / N) * (np.cos(np.outer(j, m) * math.pi / N) @ (w * eta))
    E[-1] *= 0.5
    sg = math.sqrt(g / k)
    info = {"H_over_break": H / hb, "break_height": hb,
            "residual": float(np.abs(_residual(z, N, H_d, tau, current)).max()),
            "last_over_first_E": float(abs(E[-1] / E[0])), "c_E": float((c - ub) * sg), "c_S": float((c - Q / kd) * sg),
            "Q": float(Q * math.sqrt(g / k ** 3)), "R": float(R * g / k), "linear_wavelength": 2 * math.pi / k0,
            "capped_from": capped}
    return StreamFunctionWave(H, T, h, g, N, k, 2 * math.pi / k, c * sg, ub * sg, current, B, E, eta / k, info)
