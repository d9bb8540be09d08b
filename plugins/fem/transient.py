"""The transient driver: chooses the step, runs the explicit kernel between outputs and
records displacements, stresses, energies and reactions at every output."""

from __future__ import annotations

import logging
import math
import time as _time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .assembly import Model, element_strains, internal_force
from .beam import beam_stress_extremes
from .explicit import LoadSet, advance, advance_threads, critical_step
from .shell import principal_max

log_ = logging.getLogger("tsunamicase.fem")


@dataclass
class TransientResult:
    time: np.ndarray
    displacement: np.ndarray        # (nt, nn_out, 3)
    stress_top: np.ndarray          # (nt, ns, 3)
    stress_bottom: np.ndarray       # (nt, ns, 3)
    stress_max_principal: np.ndarray  # (nt, ns + nb)
    kinetic: np.ndarray
    strain: np.ndarray
    work: np.ndarray
    reaction: np.ndarray            # (nt, 3)
    load_total: np.ndarray          # (nt, 3)
    dt: float
    n_steps: int
    status: str
    message: str = ""
    steps_info: dict = field(default_factory=dict)
    wall_time_s: float = 0.0


def element_stresses(model: Model, u: np.ndarray):
    """(top (ns, 3), bottom (ns, 3), max principal (ns + nb,)) for displacements u."""
    ns, nb = len(model.Ks), len(model.Kb)
    top = np.zeros((ns, 3))
    bot = np.zeros((ns, 3))
    smax = np.zeros(ns + nb)
    if ns:
        s = element_strains(model.Ss, model.dofs_s, u)
        top, bot = s[:, :3], s[:, 3:]
        smax[:ns] = np.maximum(principal_max(top[:, 0], top[:, 1], top[:, 2]),
                               principal_max(bot[:, 0], bot[:, 1], bot[:, 2]))
    if nb:
        r = element_strains(model.Rb, model.dofs_b, u)
        smax[ns:] = beam_stress_extremes(r, model.beam_E, model.beam_cy, model.beam_cz)[0]
    return top, bot, smax


def choose_step(model: Model, requested: float | None, alpha: float, beta: float, safety: float = 0.9,
                guard: bool = True, power_iters: int = 300, log=None, bound: str = "element") -> tuple[float, dict]:
    """The step to run: ``safety`` times the critical step (``bound``: the element
    eigenvalue bound, or the power-iteration estimate), or the requested one when smaller.
    A requested step above it is reduced with a warning; with ``guard=False`` (tests
    only) the requested step is used as given."""
    log = log or log_
    info = critical_step(model, alpha, beta, power_iters)
    if bound == "power" and power_iters:
        stable = safety * info["dt_power"]
    else:
        stable = safety * min(info["dt_element"], info["dt_power"] if power_iters else math.inf)
    info["dt_stable"] = stable
    if power_iters and info["dt_power"] < info["dt_element"] * (1 - 1e-6):
        log.warning("power iteration found a smaller critical step (%.3e s) than the element bound (%.3e s)",
                    info["dt_power"], info["dt_element"])
    if requested is None:
        return stable, info
    if requested > stable and guard:
        log.warning("requested time step %.4g s exceeds the stable step %.4g s (critical %.4g s, safety %.2f): "
                    "reduced to %.4g s", requested, stable, stable / safety, safety, stable)
        return stable, info
    return requested, info


@dataclass(frozen=True)
class TransientOptions:
    """How a transient run steps and what it records.

    dt: the requested step [s] (None: ``safety`` x the critical step); alpha, beta: Rayleigh
    damping; guard: reduce a requested step above the stable one (False: tests only); power_iters,
    bound: how the critical step is found (:func:`choose_step`); output_nodes: the nodes whose
    displacements are kept (None: all); stresses: record element stresses; blowup: displacement
    [m] taken as divergence (None: 1000 x the model's size); threads: > 1 computes the element
    forces on that many numba threads."""

    dt: float | None = None
    alpha: float = 0.0
    beta: float = 0.0
    safety: float = 0.9
    guard: bool = True
    power_iters: int = 300
    bound: str = "element"
    output_nodes: np.ndarray | None = None
    stresses: bool = True
    blowup: float | None = None
    threads: int | None = None


@dataclass
class Monitor:
    """What the caller sees of a running analysis: ``progress(done, total)``, ``stop() -> bool``, a logger."""

    progress: Callable | None = None
    stop: Callable | None = None
    log: logging.Logger | None = None


class _Record:
    """The outputs of a run, one row per output time."""

    def __init__(self, model: Model, out_nodes: np.ndarray, nt: int, stresses: bool):
        ns, nb = len(model.Ks), len(model.Kb)
        self.model, self.out_nodes, self.stresses = model, out_nodes, stresses
        self.fixed_idx = np.nonzero(model.fixed)[0]
        self.rec = {
            "time": np.zeros(nt), "u": np.zeros((nt, len(out_nodes), 3)), "top": np.zeros((nt, ns, 3)),
            "bot": np.zeros((nt, ns, 3)), "smax": np.zeros((nt, ns + nb)), "ke": np.zeros(nt), "se": np.zeros(nt),
            "w": np.zeros(nt), "r": np.zeros((nt, 3)), "f": np.zeros((nt, 3)),
        }

    def __call__(self, k, t, work, u, vh, vh_prev, fext):
        model, rec = self.model, self.rec
        nn, ndof = model.mesh.n_nodes, model.ndof
        rec["time"][k] = t
        rec["u"][k] = u.reshape(nn, 6)[self.out_nodes, :3]
        if self.stresses:
            a, b, c = element_stresses(model, u)
            rec["top"][k], rec["bot"][k], rec["smax"][k] = a, b, c
        v = 0.5 * (vh + vh_prev)
        rec["ke"][k] = 0.5 * float(np.sum(model.mass * v * v * (~model.fixed)))
        fu = internal_force(model, u)
        rec["se"][k] = 0.5 * float(u @ fu)
        rec["w"][k] = work
        react = np.zeros(ndof)
        react[self.fixed_idx] = fu[self.fixed_idx] - fext[self.fixed_idx]
        rec["r"][k] = react.reshape(nn, 6)[:, :3].sum(axis=0)
        rec["f"][k] = fext.reshape(nn, 6)[:, :3].sum(axis=0)

    def result(self, keep: int, **kw) -> TransientResult:
        rec = self.rec
        return TransientResult(
            time=rec["time"][:keep], displacement=rec["u"][:keep], stress_top=rec["top"][:keep],
            stress_bottom=rec["bot"][:keep], stress_max_principal=rec["smax"][:keep], kinetic=rec["ke"][:keep],
            strain=rec["se"][:keep], work=rec["w"][:keep], reaction=rec["r"][:keep], load_total=rec["f"][:keep],
            **kw)


def _element_kernel(model: Model, threads: int | None):
    """The explicit kernel: serial, or the element forces on ``threads`` numba threads."""
    if threads is None or threads <= 1:
        return advance
    import numba

    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    bufs, bufb = np.zeros((len(model.Ks), 24)), np.zeros((len(model.Kb), 12))

    def kernel(*a):
        return advance_threads(*a, bufs, bufb)
    return kernel


def run_transient(model: Model, load: LoadSet, duration: float, output_interval: float,
                  options: TransientOptions = TransientOptions(), monitor: Monitor | None = None) -> TransientResult:
    """Integrate from rest over ``duration`` [s], recording every ``output_interval`` [s] (central
    differences, the explicit kernel of :mod:`explicit`)."""
    o, mon = options, monitor or Monitor()
    log = mon.log or log_
    t_wall = _time.perf_counter()
    step, info = choose_step(model, o.dt, o.alpha, o.beta, o.safety, o.guard, o.power_iters, log, o.bound)
    n_sub = max(1, math.ceil(output_interval / step - 1e-9))
    step = output_interval / n_sub
    n_out = max(1, math.ceil(duration / output_interval - 1e-9))
    log.info("fem: %d elements, %d DOFs, dt = %.4g s (critical %.4g s by elements, %.4g s by power iteration), "
             "%d steps", model.n_elements, model.ndof, step, info["dt_element"], info["dt_power"], n_sub * n_out)
    nn = model.mesh.n_nodes
    out_nodes = np.arange(nn) if o.output_nodes is None else np.asarray(o.output_nodes)
    ndof = model.ndof
    minv = np.where(model.fixed, 0.0, 1.0 / model.mass)
    u = np.zeros(ndof)
    vh = np.zeros(ndof)
    vh_prev = np.zeros(ndof)
    fint = np.zeros(ndof)
    fext = load.force(0.0, ndof)
    vh[:] = 0.5 * step * minv * fext
    vh_prev[:] = -vh
    size = float(np.ptp(model.mesh.nodes, axis=0).max())
    blowup = o.blowup if o.blowup is not None else 1e3 * max(size, 1.0)
    record = _Record(model, out_nodes, n_out + 1, o.stresses)
    t, work = 0.0, 0.0
    record(0, 0.0, 0.0, u, vh, vh_prev, fext)
    status, message, done = "completed", "", 0
    kernel = _element_kernel(model, o.threads)
    for k in range(1, n_out + 1):
        t_new, work = kernel(n_sub, t, step, u, vh, vh_prev, fext, fint, work, model.Ks, model.dofs_s, model.Kb,
                             model.dofs_b, minv, o.alpha, o.beta, load.times, load.values, load.gptr, load.gidx,
                             load.gval)
        t = k * output_interval
        umax = float(np.abs(u).max()) if ndof else 0.0
        if not np.isfinite(umax) or umax > blowup:
            status = "diverged"
            bad = int(np.argmax(~np.isfinite(u) | (np.abs(u) > blowup)))
            message = (f"displacement {'non-finite' if not np.isfinite(umax) else f'{umax:.3g} m'} at node "
                       f"{bad // 6} DOF {bad % 6} at t = {t:.6g} s (dt = {step:.4g} s)")
            log.error("fem diverged: %s", message)
            break
        record(k, t, work, u, vh, vh_prev, fext)
        done = k
        if mon.progress is not None:
            mon.progress(t, n_out * output_interval)
        if mon.stop is not None and mon.stop():
            status = "interrupted"
            break
    return record.result(done + 1, dt=step, n_steps=done * n_sub, status=status, message=message, steps_info=info,
                         wall_time_s=_time.perf_counter() - t_wall)
