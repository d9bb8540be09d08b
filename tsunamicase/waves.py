"""Piston wave-maker trajectories (solver-agnostic): solitary, regular, irregular, replayed.

Each generator returns a :class:`PaddleMotion`: the displacement X(t) [m] and velocity
U(t) [m s-1] of the piston face sampled on a fine time grid, plus what it implies
(stroke, peak velocity, the target wave). Solvers interpolate it (the SPH plugin moves
its paddle particles with it; a moving-wall OpenFOAM case could use the same table).

References:
* Goring, D. G. (1978) Tsunamis - the propagation of long waves onto a shelf, Caltech
  report KH-R-38: the piston follows the depth-averaged particle velocity of the target
  solitary wave, dX/dt = c eta(X, t) / (h + eta(X, t)).
* Biesel & Suquet (1951), Dean & Dalrymple (1991) sec. 6: piston transfer function
  H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh); in shallow water it tends to Galvin's
  (1964) H/S = kh.
* Hasselmann et al. (1973) JONSWAP spectrum with sigma = 0.07 / 0.09, scaled to Hm0.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .dispersion import dispersion_k


@dataclass
class PaddleMotion:
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    info: dict = field(default_factory=dict)

    def __call__(self, t: float) -> tuple[float, float]:
        return float(np.interp(t, self.t, self.x)), float(np.interp(t, self.t, self.u, right=0.0))

    @property
    def stroke(self) -> float:
        return float(self.x.max() - self.x.min())

    @property
    def max_velocity(self) -> float:
        return float(np.abs(self.u).max())


def piston_transfer(kh: np.ndarray | float) -> np.ndarray:
    """H/S of a piston wave maker (Biesel): 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).

    Written with x = 2kh as 2 (1 - e^-x)^2 / (1 - e^-2x + 2x e^-x) (both sides over e^x / 2),
    which neither overflows in deep water (-> 2) nor divides 0 by 0 at kh = 0 (its limit, 0).
    """
    x = 2.0 * np.asarray(kh, float)
    num = 2.0 * np.expm1(-x) ** 2
    den = -np.expm1(-2.0 * x) + 2.0 * x * np.exp(-x)
    return np.divide(num, den, out=np.zeros_like(x), where=den > 0)


def solitary(height: float, depth: float, g: float = 9.81, start: float = 0.0, n: int = 4000) -> PaddleMotion:
    """Goring's (1978) trajectory for a solitary wave of height H over depth h."""
    H, h = float(height), float(depth)
    k = np.sqrt(3.0 * H / (4.0 * h ** 3))
    c = np.sqrt(g * (h + H))
    duration = 2.0 / (k * c) * (3.8 + H / h)  # Goring: the wave's effective period
    tc = duration / 2.0  # the crest passes the paddle's mean position at mid-stroke
    t = np.linspace(0.0, duration, n)
    x = np.zeros(n)
    u = np.zeros(n)

    def vel(tt, xx):
        eta = H / np.cosh(k * (xx - c * (tt - tc))) ** 2
        return c * eta / (h + eta)

    # classical RK4 on the fine grid: smooth right-hand side, error far below dp
    for i in range(n - 1):
        dt = t[i + 1] - t[i]
        k1 = vel(t[i], x[i])
        k2 = vel(t[i] + dt / 2, x[i] + dt * k1 / 2)
        k3 = vel(t[i] + dt / 2, x[i] + dt * k2 / 2)
        k4 = vel(t[i] + dt, x[i] + dt * k3)
        x[i + 1] = x[i] + dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        u[i] = k1
    u[-1] = vel(t[-1], x[-1])
    info = {"kind": "solitary", "height": H, "depth": h, "celerity": float(c), "k": float(k),
            "duration": float(duration), "stroke_theory": float(np.sqrt(16.0 * H * h / 3.0))}
    return _shift(PaddleMotion(t, x, u, info), start)


@dataclass
class SolitaryProfile:
    """A solitary wave at an instant, as an initial condition: the same first-order (Boussinesq)
    theory as the paddle's Goring trajectory. Surface eta = H sech^2(k (x - xc)), k = sqrt(3H/4h^3);
    depth-averaged velocity u = c eta / (h + eta), c = sqrt(g (h + H)), travelling towards +x; the
    vertical velocity from continuity with u uniform over the depth, w = -(z - z_bed) du/dx."""

    height: float
    depth: float
    crest_x: float
    g: float = 9.81

    @property
    def k(self) -> float:
        return float(np.sqrt(3.0 * self.height / (4.0 * self.depth ** 3)))

    @property
    def celerity(self) -> float:
        return float(np.sqrt(self.g * (self.depth + self.height)))

    @property
    def half_length(self) -> float:
        """Half the wave's effective length, (3.8 + H/h)/k (Goring's duration times c, halved)."""
        return (3.8 + self.height / self.depth) / self.k

    def eta(self, x) -> np.ndarray:
        return self.height / np.cosh(self.k * (np.asarray(x, float) - self.crest_x)) ** 2

    def velocity(self, x, z, z_bed) -> tuple[np.ndarray, np.ndarray]:
        """(u, w) at points (x, z) over a bed at z_bed [m s-1]."""
        x = np.asarray(x, float)
        eta = self.eta(x)
        h, c = self.depth, self.celerity
        u = c * eta / (h + eta)
        deta = -2.0 * self.k * eta * np.tanh(self.k * (x - self.crest_x))
        dudx = c * h / (h + eta) ** 2 * deta
        return u, -(np.asarray(z, float) - np.asarray(z_bed, float)) * dudx


def regular(height: float, period: float, depth: float, ramp_periods: float = 2.0, duration: float = 1e4,
            g: float = 9.81, start: float = 0.0) -> PaddleMotion:
    """Sinusoidal piston motion for target height H and period T, with a cosine ramp-up."""
    k = dispersion_k(period, depth, g)
    tf = float(piston_transfer(k * depth))
    S = height / tf
    w = 2 * np.pi / period
    n = int(min(duration, 1e5 * period) / period * 64) + 2
    t = np.linspace(0.0, duration, max(n, 256))
    tr = ramp_periods * period
    ramp = np.where(t < tr, 0.5 * (1 - np.cos(np.pi * t / max(tr, 1e-12))), 1.0)
    dramp = np.where(t < tr, 0.5 * np.pi / max(tr, 1e-12) * np.sin(np.pi * t / max(tr, 1e-12)), 0.0)
    x = 0.5 * S * np.sin(w * t) * ramp
    u = 0.5 * S * (w * np.cos(w * t) * ramp + np.sin(w * t) * dramp)
    L = 2 * np.pi / k
    info = {"kind": "regular", "height": height, "period": period, "depth": depth, "wavelength": float(L),
            "kh": float(k * depth), "transfer_H_over_S": tf, "galvin_H_over_S": float(k * depth),
            "stroke_theory": float(S)}
    return _shift(PaddleMotion(t, x, u, info), start)


def jonswap(f: np.ndarray, hm0: float, tp: float, gamma: float = 3.3) -> np.ndarray:
    """JONSWAP variance density S(f) [m2 s] scaled so that 4 sqrt(m0) = Hm0 (over the given f)."""
    fp = 1.0 / tp
    f = np.asarray(f, float)
    sigma = np.where(f <= fp, 0.07, 0.09)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        shape = f ** -5.0 * np.exp(-1.25 * (fp / f) ** 4) * gamma ** np.exp(-((f - fp) ** 2) / (2 * sigma ** 2 * fp ** 2))
    shape = np.where(f > 0, shape, 0.0)
    df = np.gradient(f) if len(f) > 1 else np.ones(1)
    m0 = float((shape * df).sum())
    return shape * (hm0 / 4.0) ** 2 / m0


def irregular(hm0: float, tp: float, depth: float, duration: float, gamma: float = 3.3, seed: int = 0,
              n_components: int = 256, ramp: float = 5.0, g: float = 9.81, start: float = 0.0) -> PaddleMotion:
    """Linear superposition of JONSWAP components through the piston transfer function.

    Component frequencies lie on the grid f_i = i / duration (so the record is periodic and
    its FFT resolves each component exactly) between 0.5 fp and 3 fp; amplitudes
    a_i = sqrt(2 S(f_i) df), phases uniform from ``seed`` (same seed, same motion).
    """
    fp = 1.0 / tp
    df = 1.0 / duration
    i0, i1 = max(1, int(np.floor(0.5 * fp / df))), int(np.ceil(3.0 * fp / df))
    idx = np.unique(np.linspace(i0, i1, min(n_components, i1 - i0 + 1)).round().astype(int))
    f = idx * df
    S = jonswap(f, hm0, tp, gamma)
    width = np.gradient(f) if len(f) > 1 else np.array([df])
    a = np.sqrt(2.0 * S * width)
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0, 2 * np.pi, len(f))
    k = np.array([dispersion_k(1.0 / fi, depth, g) for fi in f])
    stroke_amp = a / piston_transfer(k * depth)  # paddle amplitude per component (H/S = 2a/2s)
    nt = int(duration * 20 * f.max()) + 2
    t = np.linspace(0.0, duration, nt)
    w = 2 * np.pi * f
    arg = np.outer(t, w) + phase
    rmp = np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * t / max(ramp, 1e-12))), 1.0)
    drmp = np.where(t < ramp, 0.5 * np.pi / max(ramp, 1e-12) * np.sin(np.pi * t / max(ramp, 1e-12)), 0.0)
    xs = np.sin(arg) @ stroke_amp
    us = np.cos(arg) @ (stroke_amp * w)
    x, u = xs * rmp, us * rmp + xs * drmp
    info = {"kind": "irregular", "hm0": hm0, "tp": tp, "gamma": gamma, "depth": depth, "seed": seed,
            "n_components": int(len(f)), "frequencies": f, "amplitudes": a, "phases": phase,
            "paddle_amplitudes": stroke_amp}
    return _shift(PaddleMotion(t, x, u, info), start)


def from_file(path, start: float = 0.0) -> PaddleMotion:
    """Replay a measured trajectory: two columns, time [s] and displacement [m]."""
    data = np.loadtxt(path, comments="#", delimiter=None, ndmin=2)
    if data.shape[1] < 2 or len(data) < 2:
        raise ValueError("expected two columns (time [s], displacement [m]) and at least two rows")
    t, x = data[:, 0], data[:, 1]
    if np.any(np.diff(t) <= 0):
        raise ValueError("time must increase strictly")
    x = x - x[0]
    u = np.gradient(x, t)
    return _shift(PaddleMotion(t - t[0], x, u, {"kind": "file", "path": str(path)}), start)


def _shift(m: PaddleMotion, start: float) -> PaddleMotion:
    if start > 0:
        m.t = np.concatenate([[0.0], m.t + start])
        m.x = np.concatenate([[0.0], m.x])
        m.u = np.concatenate([[0.0], m.u])
    return m


def motion_for(wave, g: float = 9.81, base_dir=None, t_end: float | None = None) -> PaddleMotion:
    """The paddle motion a case's ``wave`` block asks for."""
    kind, w = wave.kind, wave.spec
    if kind == "solitary_piston":
        return solitary(w.height, w.depth, g, w.start)
    if kind == "regular_piston":
        dur = (t_end or 100 * w.period) + w.period
        return regular(w.height, w.period, w.depth, w.ramp, dur, g, w.start)
    if kind == "irregular_piston":
        return irregular(w.hm0, w.tp, w.depth, w.duration, w.gamma, w.seed, w.n_components, w.ramp, g, w.start)
    from pathlib import Path

    from .files import data_file

    p, why = data_file(Path(base_dir) if base_dir is not None else Path.cwd(), w.path, "trajectory file",
                       confine=False)
    if why:
        raise ValueError(why)
    return from_file(p, w.start)
