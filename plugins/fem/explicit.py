"""Explicit central-difference time integration with a lumped mass.

Half-step velocities (Belytschko et al. 2014, box 6.1):

    u_{n+1}     = u_n + dt v_{n+1/2}
    a_{n+1}     = M^-1 (f_ext(t_{n+1}) - K (u_{n+1} + beta v_{n+1/2}))      (element by element)
    v_{n+3/2}   = ((1 - alpha dt/2) v_{n+1/2} + dt a_{n+1}) / (1 + alpha dt/2)

with Rayleigh damping ``C = alpha M + beta K`` (mass part centred, stiffness part lagged
half a step). The stable step of the undamped scheme is ``2 / omega_max``; with damping
``2/omega_max (sqrt(1 + xi^2) - xi)``, xi the damping ratio at omega_max. omega_max is
bounded above by the largest element eigenvalue (Irons & Treharne 1971): that bound
gives the step used; power iteration on the assembled operator checks it.

External loads are ``f_ext(t) = G h(t)``: a sparse pattern matrix G (ndof x P, stored
by column) times load histories h (P tables sampled at ``times``, linear in between,
held beyond the ends).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from .assembly import Model, add_element_forces, internal_force


@dataclass
class LoadSet:
    times: np.ndarray    # (nt,)
    values: np.ndarray   # (nt, P)
    gptr: np.ndarray     # (P + 1,) column pointers of G
    gidx: np.ndarray     # DOF of each entry
    gval: np.ndarray     # value of each entry [N or N m per unit of h]

    @classmethod
    def from_columns(cls, times, values, columns: list[tuple[np.ndarray, np.ndarray]]):
        ptr = np.zeros(len(columns) + 1, np.int64)
        ptr[1:] = np.cumsum([len(c[0]) for c in columns])
        idx = np.concatenate([c[0] for c in columns]).astype(np.int64) if columns else np.zeros(0, np.int64)
        val = np.concatenate([c[1] for c in columns]).astype(float) if columns else np.zeros(0)
        return cls(np.asarray(times, float), np.asarray(values, float).reshape(len(times), -1), ptr, idx, val)

    @classmethod
    def none(cls):
        return cls(np.array([0.0, 1.0]), np.zeros((2, 0)), np.zeros(1, np.int64), np.zeros(0, np.int64), np.zeros(0))

    def force(self, t: float, ndof: int) -> np.ndarray:
        f = np.zeros(ndof)
        _load_vector(t, self.times, self.values, self.gptr, self.gidx, self.gval, f)
        return f

    def pattern(self, ndof: int) -> np.ndarray:
        """G as a dense (ndof, P) array (small problems and tests)."""
        G = np.zeros((ndof, len(self.gptr) - 1))
        for p in range(G.shape[1]):
            s = slice(self.gptr[p], self.gptr[p + 1])
            np.add.at(G[:, p], self.gidx[s], self.gval[s])
        return G


@njit(cache=True)
def _load_vector(t, times, values, gptr, gidx, gval, f):
    """f[:] = G h(t) (f is overwritten)."""
    f[:] = 0.0
    nt = times.size
    if values.shape[1] == 0:
        return
    if t <= times[0]:
        k, w = 0, 0.0
    elif t >= times[nt - 1]:
        k, w = nt - 2, 1.0
    else:
        k = np.searchsorted(times, t) - 1
        w = (t - times[k]) / (times[k + 1] - times[k])
    if nt == 1:
        k, w = 0, 0.0
    for p in range(values.shape[1]):
        h = values[k, p] if nt == 1 else (1.0 - w) * values[k, p] + w * values[k + 1, p]
        if h == 0.0:
            continue
        for j in range(gptr[p], gptr[p + 1]):
            f[gidx[j]] += h * gval[j]


@njit(cache=True, fastmath=True, parallel=True)
def _element_forces_threads(K, dofs, u, buf):
    """buf[e] = K_e u_e for every element, in parallel (no scatter: no races)."""
    ne, n = dofs.shape
    for e in prange(ne):
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += K[e, i, j] * u[dofs[e, j]]
            buf[e, i] = s


@njit(cache=True, fastmath=True)
def _scatter(dofs, buf, f):
    ne, n = dofs.shape
    for e in range(ne):
        for i in range(n):
            f[dofs[e, i]] += buf[e, i]


@njit(cache=True, fastmath=True)
def _advance(nsteps, t, dt, u, vh, vh_prev, fext, fint, work, Ks, ds, Kb, db, minv, alpha, beta,
             times, values, gptr, gidx, gval, threaded, bufs, bufb):
    """The central-difference loop behind :func:`advance` and :func:`advance_threads`."""
    ndof = u.size
    c1 = (1.0 - 0.5 * alpha * dt) / (1.0 + 0.5 * alpha * dt)
    c2 = dt / (1.0 + 0.5 * alpha * dt)
    fnew = np.empty(ndof)
    arg = np.empty(ndof)
    for _ in range(nsteps):
        t += dt
        _load_vector(t, times, values, gptr, gidx, gval, fnew)
        w = 0.0
        for i in range(ndof):
            du = dt * vh[i]
            u[i] += du
            w += 0.5 * (fext[i] + fnew[i]) * du
            fext[i] = fnew[i]
            arg[i] = u[i] + beta * vh[i]
            fint[i] = 0.0
        work += w
        if threaded:
            if ds.shape[0]:
                _element_forces_threads(Ks, ds, arg, bufs)
                _scatter(ds, bufs, fint)
            if db.shape[0]:
                _element_forces_threads(Kb, db, arg, bufb)
                _scatter(db, bufb, fint)
        else:
            add_element_forces(Ks, ds, arg, fint)
            add_element_forces(Kb, db, arg, fint)
        for i in range(ndof):
            vh_prev[i] = vh[i]
            vh[i] = c1 * vh[i] + c2 * minv[i] * (fext[i] - fint[i])
    return t, work


@njit(cache=True, fastmath=True)
def advance(nsteps, t, dt, u, vh, vh_prev, fext, fint, work, Ks, ds, Kb, db, minv, alpha, beta,
            times, values, gptr, gidx, gval):
    """Advance ``nsteps`` steps in place; returns the new time and accumulated external work.

    ``minv`` is the inverse lumped mass with zeros at constrained DOFs; ``fext`` holds
    f_ext at the current time on entry and on exit; ``vh_prev`` ends as v_{n-1/2}.
    """
    return _advance(nsteps, t, dt, u, vh, vh_prev, fext, fint, work, Ks, ds, Kb, db, minv, alpha, beta,
                    times, values, gptr, gidx, gval, False, np.empty((0, 24)), np.empty((0, 12)))


@njit(cache=True, fastmath=True)
def advance_threads(nsteps, t, dt, u, vh, vh_prev, fext, fint, work, Ks, ds, Kb, db, minv, alpha, beta,
                    times, values, gptr, gidx, gval, bufs, bufb):
    """:func:`advance` with the element forces computed on numba's threads (``bufs``,
    ``bufb``: (ne, 24) and (nb, 12) scratch); the scatter stays serial, so the result is
    the serial one to round-off."""
    return _advance(nsteps, t, dt, u, vh, vh_prev, fext, fint, work, Ks, ds, Kb, db, minv, alpha, beta,
                    times, values, gptr, gidx, gval, True, bufs, bufb)


@njit(cache=True)
def element_eig_max(K, me):
    """Largest eigenvalue of M_e^-1/2 K_e M_e^-1/2 for every element (ne,)."""
    ne, n, _ = K.shape
    out = np.empty(ne)
    for e in range(ne):
        s = 1.0 / np.sqrt(me[e])
        A = np.empty((n, n))
        for i in range(n):
            for j in range(n):
                A[i, j] = s[i] * K[e, i, j] * s[j]
        A = 0.5 * (A + A.T)
        out[e] = np.linalg.eigvalsh(A)[-1]
    return out


def power_omega_max(model: Model, iters: int = 300, seed: int = 0, rtol: float = 1e-5) -> float:
    """omega_max [rad s-1] of M^-1 K on the free DOFs by power iteration (Rayleigh quotient)."""
    free = ~model.fixed
    s = np.where(free, 1.0 / np.sqrt(model.mass), 0.0)
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(model.ndof) * free
    x /= np.linalg.norm(x)
    lam_old = 0.0
    lam = 0.0
    for k in range(iters):
        y = s * internal_force(model, s * x)
        lam = float(x @ y)
        x = y / np.linalg.norm(y)
        if k > 20 and abs(lam - lam_old) <= rtol * lam:
            break
        lam_old = lam
    return math.sqrt(max(lam, 0.0))


def damped_step(omega: float, alpha: float, beta: float) -> float:
    xi = 0.5 * (alpha / omega + beta * omega)
    return 2.0 / omega * (math.sqrt(1.0 + xi * xi) - xi)


def critical_step(model: Model, alpha: float = 0.0, beta: float = 0.0, power_iters: int = 300) -> dict:
    """Critical time steps: from element eigenvalues (a guaranteed lower bound of the true
    limit) and from power iteration (an estimate from above), with damping."""
    lam = 0.0
    if len(model.Ks):
        lam = max(lam, float(element_eig_max(model.Ks, model.me_s).max()))
    if len(model.Kb):
        lam = max(lam, float(element_eig_max(model.Kb, model.me_b).max()))
    w_el = math.sqrt(lam)
    w_pw = power_omega_max(model, power_iters) if power_iters else float("nan")
    return {"omega_element": w_el, "omega_power": w_pw, "dt_element": damped_step(w_el, alpha, beta),
            "dt_power": damped_step(w_pw, alpha, beta) if power_iters else float("nan")}


def rayleigh(ratio: float, freqs_hz, kind: str = "rayleigh") -> tuple[float, float]:
    """(alpha, beta) giving ``ratio`` of critical damping: mass-proportional at one
    frequency (``kind='mass'``), or Rayleigh with the ratio at one frequency (minimum
    there: alpha = ratio w, beta = ratio / w) or exactly at two frequencies."""
    w = [2.0 * math.pi * f for f in freqs_hz]
    if ratio == 0.0:
        return 0.0, 0.0
    if kind == "mass":
        if len(w) != 1:
            raise ValueError("mass-proportional damping takes one frequency")
        return 2.0 * ratio * w[0], 0.0
    if len(w) == 1:
        return ratio * w[0], ratio / w[0]
    if len(w) == 2:
        return 2.0 * ratio * w[0] * w[1] / (w[0] + w[1]), 2.0 * ratio / (w[0] + w[1])
    raise ValueError("give one or two frequencies")
