"""Time integration of the WCSPH equations on plain arrays: symplectic and Verlet (DualSPHysics).

Pieces:

* ``ParticleState``: the arrays (pos, vel, rho, mass, kind, plus ``extra`` per-particle arrays
  such as ids) and the clock (t, step, dt). Every neighbour-list rebuild PERMUTES all of them
  (``reorder``), so always read them through the state, never keep references across a step.
* ``ForceEvaluator``: one "force evaluation" = wrap periodic positions, rebuild the cell list,
  reorder the state by cell, (optionally) Shepard-filter the density, Tait pressure, rates.
  It counts ``evaluations`` and ``particle_evaluations`` (sum of N over evaluations).
* ``Symplectic`` (2 evaluations per step) and ``Verlet`` (1 per step, recoupling every 20):
  ``integrator.step(state) -> dt used``.

Counting (benchmarks, issue 3): one force evaluation of one particle is one particle-step, for
ALL particles (fluid and boundary). A symplectic step therefore costs 2 particle-steps per
particle, a Verlet step 1. ``evaluator.particle_evaluations`` is that count.

The neighbour list is rebuilt (and the particles reordered) before EVERY evaluation, i.e.
twice per symplectic step, as DualSPHysics does; the cell size is exactly 2h, so a stale list
would not be safe. A build + reorder costs a few per cent of a rate evaluation.

Boundary particles (kind 1, DBC): their density evolves by the continuity equation and is
kept >= rho0 (DualSPHysics: it prevents fluid being absorbed by the wall); their position and
velocity are left alone unless ``move_boundary(t, state)`` is given, which must set
``state.pos`` and ``state.vel`` of the moving boundary particles (identify them through an
``extra`` array, e.g. ids) for time t, in place; it is called at t+dt/2 (predictor) and t+dt.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numba
import numpy as np
from numba import prange

from .kernels.cells import CellGrid, CellList, permute_into
from .kernels.eos import make_tait
from .kernels.rates import make_rates
from .kernels.shepard import make_shepard
from .kernels.timestep import make_timestep

_CORE = ("pos", "vel", "rho", "mass", "kind")


@dataclass
class ParticleState:
    """Particle arrays (N particles): pos, vel (N, dim) float64; rho, mass (N,) float64;
    kind (N,) int8 (0 fluid, 1 boundary); ``extra``: name -> (N, ...) arrays permuted with
    the particles (ids, paddle flags, integrator history). ``dt``: the step the integrator will
    use next (None: computed from the first evaluation)."""

    pos: np.ndarray
    vel: np.ndarray
    rho: np.ndarray
    mass: np.ndarray
    kind: np.ndarray
    t: float = 0.0
    step: int = 0
    dt: float | None = None
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        self.pos = np.ascontiguousarray(self.pos, np.float64)
        self.vel = np.ascontiguousarray(self.vel, np.float64)
        self.rho = np.ascontiguousarray(self.rho, np.float64)
        self.mass = np.ascontiguousarray(self.mass, np.float64)
        self.kind = np.ascontiguousarray(self.kind, np.int8)
        n = self.pos.shape[0]
        for name in _CORE:
            if getattr(self, name).shape[0] != n:
                raise ValueError(f"{name} has {getattr(self, name).shape[0]} rows, pos has {n}")

    @property
    def n(self) -> int:
        return self.pos.shape[0]

    @property
    def dim(self) -> int:
        return self.pos.shape[1]

    def reorder(self, perm: np.ndarray) -> None:
        """Permute every per-particle array: ``a <- a[perm]``.

        Parallel, into spare buffers that are swapped in: the arrays held before the call are
        recycled by the next call, so keep no references to them."""
        spare = self.__dict__.setdefault("_spare", {})
        for name in _CORE:
            a = getattr(self, name)
            setattr(self, name, permute_into(a, perm, spare.get(name)))
            spare[name] = a
        for k in list(self.extra):
            a = self.extra[k]
            self.extra[k] = permute_into(a, perm, spare.get("extra:" + k))
            spare["extra:" + k] = a

    def copy(self) -> "ParticleState":
        return ParticleState(self.pos.copy(), self.vel.copy(), self.rho.copy(), self.mass.copy(),
                             self.kind.copy(), self.t, self.step, self.dt,
                             {k: v.copy() for k, v in self.extra.items()})


@dataclass
class Rates:
    """Work/output arrays of one evaluation (valid until the next one)."""

    acc: np.ndarray     # (N, dim)
    drho: np.ndarray    # (N,)
    mu: np.ndarray      # (N,)
    xsph: np.ndarray    # (N, dim) or (0, dim) when XSPH is off
    press: np.ndarray   # (N,) Tait pressure used


class ForceEvaluator:
    """Callable ``evaluate(state, shepard=False) -> Rates`` (see module doc).

    grid: ``CellGrid``; rates: from ``make_rates``; pressure_all: from ``make_tait``;
    shepard: from ``make_shepard`` (needed only if the integrator filters); xsph: whether
    ``rates`` was built with XSPH.
    """

    def __init__(self, grid: CellGrid, rates, pressure_all, *, shepard=None, xsph=False):
        self.grid = grid
        self.rates = rates
        self.pressure_all = pressure_all
        self.shepard = shepard
        self.xsph = bool(xsph)
        self.evaluations = 0
        self.particle_evaluations = 0
        self.cells: CellList | None = None
        self._buf: Rates | None = None
        self._arange = np.zeros(0, np.int64)

    def _buffers(self, n, dim) -> Rates:
        b = self._buf
        if b is None or b.acc.shape != (n, dim):
            b = Rates(np.zeros((n, dim)), np.zeros(n), np.zeros(n),
                      np.zeros((n if self.xsph else 0, dim)), np.zeros(n))
            self._buf = b
            self._arange = np.arange(n, dtype=np.int64)
        return b

    def neighbours(self, state: ParticleState) -> CellList:
        """Wrap periodic positions, rebuild the cell list and reorder ``state`` by cell (a boundary's
        evaluator adds what it sets at each rebuild, e.g. mDBC's ghost densities)."""
        return self.sort_by_cell(state)

    def sort_by_cell(self, state: ParticleState) -> CellList:
        """Wrap periodic positions, rebuild the cell list and reorder ``state`` by cell, nothing else."""
        if self.grid.wrap is not None:
            self.grid.wrap(state.pos)
        cl = self.grid.build(state.pos)
        if cl.perm.shape[0] != self._arange.shape[0] or not np.array_equal(cl.perm, self._arange):
            state.reorder(cl.perm)
        self.cells = cl
        return cl

    def refresh(self, state: ParticleState) -> tuple[CellList, np.ndarray]:
        """For sampling (probes, gauges, outputs) at the CURRENT positions: rebuild the cells,
        reorder ``state`` and return ``(cells, pressure)`` (pressure: (N,) Tait, a buffer
        valid until the next evaluation). After ``integrator.step`` the cells held in
        ``self.cells`` belong to the corrector's positions, not the final ones."""
        b = self._buffers(state.n, state.dim)
        cl = self.neighbours(state)
        self.pressure_all(state.rho, b.press)
        return cl, b.press

    def __call__(self, state: ParticleState, shepard: bool = False) -> Rates:
        b = self._buffers(state.n, state.dim)
        cl = self.neighbours(state)
        if shepard:
            if self.shepard is None:
                raise ValueError("this evaluator has no Shepard filter")
            out = np.empty_like(state.rho)
            self.shepard(state.pos, state.rho, state.mass, state.kind, cl.slot, cl.segs, out)
            state.rho = out
        self.pressure_all(state.rho, b.press)
        self.rates(state.pos, state.vel, state.rho, b.press, state.mass, state.kind,
                   cl.slot, cl.segs, b.acc, b.drho, b.mu, b.xsph)
        self.evaluations += 1
        self.particle_evaluations += state.n
        return b


def make_evaluator(grid: CellGrid, *, kernel: str = "wendland", h: float, rho0: float = 1000.0,
                   c0: float, gamma: float = 7.0, gravity=9.81, alpha: float | None = 0.01,
                   sps: bool = False, nu: float = 1.0e-6, dp: float | None = None,
                   diffusion: str | None = "fourtakas", delta: float = 0.1,
                   xsph: float | None = None, shepard: bool = False,
                   visc_bound: float = 1.0, tensile: float | None = None,
                   riemann: tuple[float, bool] | None = None) -> ForceEvaluator:
    """Build rates/EOS/Shepard kernels with only the enabled terms and wrap them."""
    dim = grid.dim
    rates = make_rates(dim, kernel, h, rho0=rho0, c0=c0, gravity=gravity, alpha=alpha, sps=sps,
                       nu=nu, dp=dp, diffusion=diffusion, delta=delta, gamma=gamma, xsph=xsph,
                       periodic_axis=grid.periodic_axis, period=grid.period, visc_bound=visc_bound,
                       tensile=tensile, riemann=riemann)
    _, _, pressure_all = make_tait(rho0, c0, gamma)
    shep = (make_shepard(dim, kernel, h, grid.periodic_axis, grid.period) if shepard else None)
    return ForceEvaluator(grid, rates, pressure_all, shepard=shep,
                          xsph=xsph is not None and xsph != 0.0)


# ----------------------------------------------------------------------------- update kernels

@numba.njit(cache=True, parallel=True)
def _sym_predict(pos, vel, rho, kind, acc, drho, xsph, vel0, rho0_arr, hdt, rho_min):
    """Save v^n, rho^n; rho += dt/2 drho; fluid: r += dt/2 (v [+ xsph]), v += dt/2 a."""
    n = pos.shape[0]
    dim = pos.shape[1]
    use_x = xsph.shape[0] == n
    for i in prange(n):
        r0 = rho[i]
        rho0_arr[i] = r0
        rn = r0 + hdt * drho[i]
        for d in range(dim):
            vel0[i, d] = vel[i, d]
        if kind[i] == 0:
            for d in range(dim):
                v = vel[i, d]
                if use_x:
                    pos[i, d] += hdt * (v + xsph[i, d])
                else:
                    pos[i, d] += hdt * v
                vel[i, d] = v + hdt * acc[i, d]
        elif rn < rho_min:
            rn = rho_min
        rho[i] = rn


@numba.njit(cache=True, parallel=True)
def _sym_correct(pos, vel, rho, kind, acc, drho, xsph, vel0, rho0_arr, dt, rho_min):
    """v = v^n + dt a; r = r^{n+1/2} + dt/2 (v^{n+1} [+ xsph]);
    rho = rho^n (2 - eps)/(2 + eps), eps = -drho/rho^{n+1/2} dt."""
    n = pos.shape[0]
    dim = pos.shape[1]
    use_x = xsph.shape[0] == n
    hdt = 0.5 * dt
    for i in prange(n):
        eps = -drho[i] / rho[i] * dt
        rn = rho0_arr[i] * (2.0 - eps) / (2.0 + eps)
        if kind[i] == 0:
            for d in range(dim):
                v = vel0[i, d] + dt * acc[i, d]
                if use_x:
                    pos[i, d] += hdt * (v + xsph[i, d])
                else:
                    pos[i, d] += hdt * v
                vel[i, d] = v
        elif rn < rho_min:
            rn = rho_min
        rho[i] = rn


@numba.njit(cache=True, parallel=True)
def _verlet_update(pos, vel, rho, kind, acc, drho, xsph, vel_prev, rho_prev, dt, recouple,
                   rho_min):
    """Verlet (DualSPHysics): v^{n+1} = v^{n-1} + 2dt a, rho likewise; on recoupling steps
    v^{n+1} = v^n + dt a; r^{n+1} = r^n + dt v^n + dt^2/2 a. History arrays get v^n, rho^n."""
    n = pos.shape[0]
    dim = pos.shape[1]
    use_x = xsph.shape[0] == n
    for i in prange(n):
        r_n = rho[i]
        if recouple:
            rn = r_n + dt * drho[i]
        else:
            rn = rho_prev[i] + 2.0 * dt * drho[i]
        rho_prev[i] = r_n
        if kind[i] == 0:
            for d in range(dim):
                v = vel[i, d]
                a = acc[i, d]
                if recouple:
                    vn = v + dt * a
                else:
                    vn = vel_prev[i, d] + 2.0 * dt * a
                dx = dt * v + 0.5 * dt * dt * a
                if use_x:
                    dx += dt * xsph[i, d]
                pos[i, d] += dx
                vel_prev[i, d] = v
                vel[i, d] = vn
        else:
            for d in range(dim):
                vel_prev[i, d] = vel[i, d]
            if rn < rho_min:
                rn = rho_min
        rho[i] = rn


def _history(state: ParticleState, name: str, like: np.ndarray) -> np.ndarray:
    a = state.extra.get(name)
    if a is None or a.shape != like.shape:
        a = like.copy()
        state.extra[name] = a
    return a


INTEGRATORS: dict[str, type["_Integrator"]] = {}


class _Integrator:
    """Base of the schemes; a subclass with a ``name`` registers itself (``INTEGRATORS``).

    ``lands_on_outputs``: the driver may shorten a step to land on an output time (a one-step
    scheme); ``from_options(options)`` gives the scheme's own keywords from ``solver.sph``."""

    name = ""
    evaluations_per_step = 1
    lands_on_outputs = False

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if cls.name:
            INTEGRATORS[cls.name] = cls

    @classmethod
    def from_options(cls, options) -> dict:
        return {}

    def __init__(self, evaluate: Callable, timestep: Callable, *, rho0: float,
                 move_boundary: Callable | None = None, dt_fixed: float | None = None,
                 shepard_every: int = 0):
        self.evaluate = evaluate
        self.timestep = timestep
        self.rho_min = float(rho0)
        self.move_boundary = move_boundary
        self.dt_fixed = dt_fixed
        self.shepard_every = int(shepard_every or 0)
        self.last_dt_parts = (np.nan, np.nan)   # (dt_f, dt_cv) of the last evaluation

    def _shepard_now(self, state):
        return self.shepard_every > 0 and state.step > 0 and state.step % self.shepard_every == 0

    def _dt(self, r, state):
        dt, dtf, dtcv = self.timestep(r.acc, r.mu, state.kind)
        self.last_dt_parts = (dtf, dtcv)
        return dt


class Symplectic(_Integrator):
    """Symplectic position-Verlet scheme, as DualSPHysics (2 force evaluations per step).

    predictor: rho^{n+1/2} = rho^n + dt/2 D^n, v^{n+1/2} = v^n + dt/2 F^n, r^{n+1/2} = r^n + dt/2 v^n;
    corrector (rates at n+1/2): v^{n+1} = v^n + dt F^{n+1/2}, r^{n+1} = r^{n+1/2} + dt/2 v^{n+1},
    rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -(D^{n+1/2}/rho^{n+1/2}) dt.
    The step size is min(dt_predictor, dt_corrector) of the previous step (DualSPHysics); the
    first step uses the predictor's own. ``state.extra`` holds the history ``_sym_vel0``,
    ``_sym_rho0`` (scratch, reordered with the particles). Shepard filtering, when
    ``shepard_every`` > 0, happens in the predictor evaluation of every such step.
    """

    name = "symplectic"
    evaluations_per_step = 2
    lands_on_outputs = True

    def step(self, state: ParticleState) -> float:
        r = self.evaluate(state, shepard=self._shepard_now(state))
        dt_p = self._dt(r, state)
        if self.dt_fixed is not None:
            dt = float(self.dt_fixed)
        else:
            dt = dt_p if state.dt is None else state.dt
        vel0 = _history(state, "_sym_vel0", state.vel)
        rho0 = _history(state, "_sym_rho0", state.rho)
        _sym_predict(state.pos, state.vel, state.rho, state.kind, r.acc, r.drho, r.xsph,
                     vel0, rho0, 0.5 * dt, self.rho_min)
        if self.move_boundary is not None:
            self.move_boundary(state.t + 0.5 * dt, state)
        r = self.evaluate(state)
        dt_c = self._dt(r, state)
        _sym_correct(state.pos, state.vel, state.rho, state.kind, r.acc, r.drho, r.xsph,
                     state.extra["_sym_vel0"], state.extra["_sym_rho0"], dt, self.rho_min)
        state.t += dt
        state.step += 1
        if self.move_boundary is not None:
            self.move_boundary(state.t, state)
        state.dt = min(dt_p, dt_c)
        return dt


class Verlet(_Integrator):
    """Verlet scheme with recoupling every ``recouple`` steps (DualSPHysics, 1 evaluation/step).

    dt is computed from the rates of the same step. History in ``state.extra``:
    ``_ver_vel_prev``, ``_ver_rho_prev``. The first step is a recoupling (Euler) step.
    """

    name = "verlet"
    evaluations_per_step = 1

    def __init__(self, *args, recouple: int = 20, **kw):
        super().__init__(*args, **kw)
        self.recouple = int(recouple)

    @classmethod
    def from_options(cls, options) -> dict:
        return {"recouple": options.verlet_steps}

    def step(self, state: ParticleState) -> float:
        r = self.evaluate(state, shepard=self._shepard_now(state))
        dt = float(self.dt_fixed) if self.dt_fixed is not None else self._dt(r, state)
        fresh = "_ver_vel_prev" not in state.extra
        vp = _history(state, "_ver_vel_prev", state.vel)
        rp = _history(state, "_ver_rho_prev", state.rho)
        recouple = fresh or state.step % self.recouple == 0
        _verlet_update(state.pos, state.vel, state.rho, state.kind, r.acc, r.drho, r.xsph,
                       vp, rp, dt, recouple, self.rho_min)
        state.t += dt
        state.step += 1
        if self.move_boundary is not None:
            self.move_boundary(state.t, state)
        state.dt = dt
        return dt


def make_integrator(scheme: str, evaluate, *, h: float, c0: float, rho0: float = 1000.0,
                    cfl: float = 0.2, **kw):
    """``scheme``: a registered integrator's name ("symplectic", "verlet"); other keywords go to it."""
    if scheme not in INTEGRATORS:
        raise ValueError(f"unknown integrator {scheme!r}; expected one of {sorted(INTEGRATORS)}")
    return INTEGRATORS[scheme](evaluate, make_timestep(h, c0, cfl), rho0=rho0, **kw)
