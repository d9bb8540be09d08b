"""The SPH run: set-up from the scene, the time loop, outputs, checkpoints, divergence guard.

The numerics live in ``kernels/`` and ``integrator.py``; this module only wires them:
particles from ``generation``, kernels built with only the terms the plan enabled,
measurements from ``measure``, the dataset from ``output``.

Output times are hit exactly with the symplectic integrator (the step before an
output is shortened to land on it); with Verlet the first step past an output time is
sampled. A non-finite position, velocity or density stops the run at once with
``status=diverged``; so does a fluid density outside rho0 (1 +- ``density_guard``) and a time
step below ``dt_floor`` x the starting step. Where a paddle moves, its work on the fluid is
accumulated every step (``work_boundaries``, the energy budget's input; kernels/boundary_force.py);
where the case declares damping zones their velocity factor follows every step (damping.py), and
where it asks for particle shifting the shift does (kernels/shifting.py). The
full state is checkpointed 30 s of wall time after the start, then at wall-clock intervals, on
interruption (checked every step) and (the last good output's state) on divergence; ``--resume``
continues from it bit for bit.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

import numba
import numpy as np

from tsunamicase.plugin_api import STATUS_COMPLETED, STATUS_DIVERGED, STATUS_INTERRUPTED
from tsunamicase.sensors import SensorRecorder
from tsunamicase.vtk_series import write_pvd

from .boundaries import make_boundary
from .generation import TAG_PADDLE, boundary_layers, generate
from .integrator import INTEGRATORS, ParticleState, make_evaluator, make_integrator
from .kernels.cells import CellGrid
from .measure import Measurements
from .options import SPHOptions
from .output import build_dataset, write_vtk

CHECKPOINT = "sph_state.npz"
FIRST_CHECKPOINT_S = 30.0  # wall seconds to the first checkpoint; then time.checkpoint_wall_interval


NONFINITE, DENSITY = 1, 2  # what check_state found


@numba.njit(cache=True)
def check_state(pos, vel, rho, kind, rho_lo, rho_hi):
    """(index, what) of the first particle with a non-finite position, velocity or density
    (NONFINITE), or a fluid particle whose density is outside [rho_lo, rho_hi] (DENSITY); (-1, 0)."""
    n, d = pos.shape
    for i in range(n):
        r = rho[i]
        if not math.isfinite(r):
            return i, NONFINITE
        for k in range(d):
            if not (math.isfinite(pos[i, k]) and math.isfinite(vel[i, k])):
                return i, NONFINITE
        if kind[i] == 0 and (r < rho_lo or r > rho_hi):
            return i, DENSITY
    return -1, 0


class SPHRun:
    def __init__(self, scene, effects: frozenset[str], options: dict, ctx):
        self.scene, self.effects, self.ctx = scene, effects, ctx
        self.opts = o = SPHOptions.model_validate(options or {})
        self.boundary = make_boundary(o)
        dim, dp = scene.dim, scene.dp
        if ctx.threads:
            numba.set_num_threads(min(int(ctx.threads), numba.config.NUMBA_NUM_THREADS))
        self.h = o.coef_h * math.sqrt(dim) * dp
        self.hmax = max(scene.max_water_depth(), dp)
        self.c0 = o.sound_speed or o.coef_sound * math.sqrt(scene.g * self.hmax)
        layers = boundary_layers(self.h, dp, o.boundary_layers)
        self.motion = None
        paddle_x0 = None
        if "flow.wave_paddle" in effects and scene.wave is not None:
            from .paddle import make_motion

            self.motion = make_motion(scene.wave, scene)
            paddle_x0 = scene.wave.spec.x0
        # mDBC takes the water to dp/2 of the bed line: start it there (generation.fit_columns_to_bed)
        parts = generate(scene, self.h, layers, paddle=paddle_x0, hydrostatic_c0=self.c0,
                         fit_bed=self.boundary.fit_bed)
        self.info = parts.info
        lo = scene.tank_lo - layers * dp
        hi = scene.tank_hi + layers * dp
        hi[-1] = scene.tank_hi[-1] + 0.5 * (scene.tank_hi[-1] - scene.tank_lo[-1])  # room for splashes
        pax = scene.periodic_axis
        period = None
        if pax is not None:
            lo[pax], hi[pax] = scene.tank_lo[pax], scene.tank_hi[pax]
            period = float(scene.tank_hi[pax] - scene.tank_lo[pax])
        self.grid = CellGrid(lo, hi, self.h, periodic_axis=pax, period=period)
        diff = o.diffusion() if "flow.density_diffusion" in effects else None
        alpha = o.viscosity.artificial if "flow.viscosity.artificial" in effects else None
        sps = "flow.viscosity.laminar_sps" in effects
        self.evaluator = make_evaluator(
            self.grid, kernel=o.kernel, h=self.h, rho0=scene.rho0, c0=self.c0, gravity=scene.g, alpha=alpha,
            sps=sps, nu=scene.nu, dp=dp, diffusion=diff.kind if diff else None, delta=diff.delta if diff else 0.0,
            xsph=o.xsph, shepard=o.shepard_every > 0,
            visc_bound=self.boundary.viscous_factor(),
            tensile=o.tensile_correction if "flow.tensile_correction" in effects else None,
            riemann=(o.riemann.limiter, o.riemann.hydrostatic) if "flow.riemann" in effects else None)
        self.evaluator = self.boundary.wrap(self.evaluator, self)
        self.integrator = make_integrator(o.integrator, self.evaluator, h=self.h, c0=self.c0, rho0=scene.rho0,
                                          cfl=o.cfl, move_boundary=self._move if self.motion else None,
                                          shepard_every=o.shepard_every,
                                          **INTEGRATORS[o.integrator].from_options(o))
        extra = {"id": np.arange(len(parts.pos)), "tag": parts.tag}
        extra.update(self.boundary.extra_arrays(parts))
        if self.motion is not None:
            extra["x_rest"] = parts.pos[:, 0].copy()
        vel = parts.vel if parts.vel is not None else np.zeros_like(parts.pos)  # an initial wave's, or at rest
        self.state = ParticleState(parts.pos, vel, parts.rho, parts.mass, parts.kind, extra=extra)
        offset = o.probe_offset if o.probe_offset is not None else self.h / dp
        self.probe_offset = offset
        self.measure = Measurements(scene, effects, self.grid, self.h, o.kernel, offset, o.probe_wet_threshold)
        self.recorder = SensorRecorder(self.measure.n_sensor, scene.sensors.rate) if self.measure.n_sensor else None
        n_out = int(math.floor(scene.t_end / scene.output_interval + 1e-9))
        self.times = np.arange(n_out + 1) * scene.output_interval
        self.rho_lo = scene.rho0 * (1.0 - o.density_guard)
        self.rho_hi = scene.rho0 * (1.0 + o.density_guard)
        # the work of the moving boundaries on the fluid (the energy budget), only where one moves
        self.power = self.evaluator.rates.boundary_power() if self.motion is not None else None
        self.work = 0.0  # J (J m-1 in 2-D), trapezoidal in time over the steps
        self.power_last = 0.0
        self.series: dict[str, list] = {}
        self.k = 0  # next output index
        self.wall_before = 0.0
        self.snap_k = 0
        self.dt_start = None  # the first step's natural dt: the dt_floor guard's reference
        self.damping = None
        if "flow.damping_zone" in effects:
            from .damping import DampingZones

            self.damping = DampingZones(o.damping)
        self.shifting = None
        if "flow.particle_shifting" in effects:
            from .kernels.shifting import ParticleShifting

            sh = o.shifting
            self.shifting = ParticleShifting(dim, o.kernel, self.h, coefficient=sh.coefficient,
                                             threshold=sh.free_surface, max_shift=sh.max_shift * dp,
                                             periodic_axis=pax, period=period)

    # ------------------------------------------------------------------ hooks
    def _move(self, t, state):
        X, U = self.motion(t)
        m = state.extra["tag"] == TAG_PADDLE
        state.pos[m, 0] = state.extra["x_rest"][m] + X
        state.vel[m, 0] = U

    def _add_work(self, st, dt_prev):
        """Accumulate the work of the moving boundaries on the fluid over the last step: the power
        from the reaction of the pair forces (kernels/boundary_force.py) at the new state, with the
        last evaluation's cells (the particles moved by under a dt's travel since)."""
        cl = self.evaluator.cells
        which = np.flatnonzero(st.extra["tag"] == TAG_PADDLE)
        p = self.power(which, st.pos, st.vel, st.rho, st.mass, st.kind, cl.slot, cl.segs)
        self.work += 0.5 * (p + self.power_last) * dt_prev
        self.power_last = p

    # ------------------------------------------------------------------ outputs
    def _sample(self):
        st = self.state
        cells = self.evaluator.neighbours(st)
        press = np.empty_like(st.rho)
        self.evaluator.pressure_all(st.rho, press)
        vals = self.measure(st, press, cells, self.info["wall_lo"], self.info["wall_hi"])
        vals["dt"] = np.array(st.dt if st.dt is not None else np.nan)
        vals["energy_total"] = vals["kinetic_energy"] + vals["potential_energy"]
        vals["work_boundaries"] = np.array(self.work)
        vals["time"] = np.array(self.times[self.k])
        for k, v in vals.items():
            self.series.setdefault(k, []).append(v)
        if self.scene.snapshot_interval and "output.snapshots" in self.effects:
            if self.times[self.k] + 1e-12 >= self.snap_k * self.scene.snapshot_interval:
                write_vtk(self.ctx.snapshot_dir / f"sph_{self.snap_k:05d}.vtk", st.pos,
                          {"velocity": st.vel, "density": st.rho, "pressure": press, "kind": st.kind},
                          t=float(self.times[self.k]))
                self.snap_k += 1
        self.k += 1

    def _read_sensors(self):
        """The sensors' face averages now, into their recorder (after every step, tsunamicase/sensors.py),
        with the cells of the step's last evaluation (the particles moved by under a step's travel since,
        as in ``_add_work``; the kernel at the support's edge weighs what that misses) and the pressure of
        the final density."""
        st = self.state
        cells = self.evaluator.cells if self.evaluator.cells is not None else self.evaluator.neighbours(st)
        press = np.empty_like(st.rho)
        self.evaluator.pressure_all(st.rho, press)
        for t, v in self.recorder.add(st.t, self.measure.sensors(st, press, cells)):
            self.series.setdefault("sensor_time", []).append(np.array(t))
            self.series.setdefault("sensor_pressure", []).append(v)

    def dataset(self, status: str, message: str = "", wall: float = 0.0):
        st = self.state
        attrs = {
            "plugin": "sph", "status": status, "message": message, "n_particles": int(st.n),
            "n_fluid": self.info["n_fluid"], "n_boundary": self.info["n_boundary"], "n_steps": int(st.step),
            "particle_steps": int(self.evaluator.particle_evaluations), "wall_time_s": float(wall),
            "first_step_s": float(getattr(self, "first_step_s", 0.0)),
            "h": self.h, "c0": self.c0, "kernel": self.opts.kernel, "integrator": self.opts.integrator,
            "boundary": self.opts.boundary,
            "boundary_layers": self.info["layers"], "probe_offset_dp": self.probe_offset, "t_reached": float(st.t), "threads": numba.get_num_threads(),
        }
        attrs.update(self.boundary.attributes())
        attrs["viscosity_boundary_factor"] = self.boundary.viscous_factor()
        attrs["tensile_correction"] = float(self.opts.tensile_correction or 0.0)
        attrs["shifting_coefficient"] = self.shifting.coefficient if self.shifting is not None else 0.0
        attrs["riemann_limiter"] = float(self.opts.riemann.limiter) if "flow.riemann" in self.effects else 0.0
        return build_dataset(self.scene, self.series, attrs, runup=self.measure.runup)

    # ------------------------------------------------------------------ checkpoints
    def _ckpt_path(self) -> Path:
        return self.ctx.checkpoint_dir / CHECKPOINT

    def save_checkpoint(self, state: ParticleState, k: int, series: dict, wall: float, work=None, sensor=None):
        """``work``: (work, last power) at ``state``, ``sensor`` its sensors' recorder (default: the run's now)."""
        work, power_last = work if work is not None else (self.work, self.power_last)
        p = self._ckpt_path()
        p.parent.mkdir(parents=True, exist_ok=True)
        arrays = {"pos": state.pos, "vel": state.vel, "rho": state.rho, "mass": state.mass, "kind": state.kind,
                  "clock": np.array([state.t, state.step, np.nan if state.dt is None else state.dt, k, wall,
                                     self.evaluator.particle_evaluations, self.snap_k, work, power_last,
                                     np.nan if self.dt_start is None else self.dt_start])}
        arrays.update({f"extra__{n}": a for n, a in state.extra.items()})
        arrays.update({f"series__{n}": np.asarray(v) for n, v in series.items()})
        if self.recorder is not None:
            arrays["sensor_state"] = sensor if sensor is not None else self.recorder.state()
        tmp = p.with_name(p.name + ".tmp.npz")
        np.savez(tmp, **arrays)
        os.replace(tmp, p)

    def load_checkpoint(self) -> bool:
        p = self._ckpt_path()
        if not p.is_file():
            return False
        z = np.load(p)
        clock = z["clock"]
        t, step, dt, k, wall, pe, snap_k = clock[:7]
        # a checkpoint written before the energy budget (7 entries) resumes with the work at 0
        self.work, self.power_last = (float(clock[7]), float(clock[8])) if clock.size > 7 else (0.0, 0.0)
        # the step the dt_floor guard compares with (a checkpoint before it was kept: the resumed run's first)
        self.dt_start = float(clock[9]) if clock.size > 9 and math.isfinite(clock[9]) else None
        extra = {n[7:]: z[n] for n in z.files if n.startswith("extra__")}
        self.state = ParticleState(z["pos"], z["vel"], z["rho"], z["mass"], z["kind"], float(t), int(step),
                                   None if math.isnan(dt) else float(dt), extra)
        self.series = {n[8:]: list(z[n]) for n in z.files if n.startswith("series__")}
        if self.recorder is not None and "sensor_state" in z.files:
            self.recorder.restore(z["sensor_state"])
        self.k, self.wall_before, self.snap_k = int(k), float(wall), int(snap_k)
        self.evaluator.particle_evaluations = int(pe)
        return True

    # ------------------------------------------------------------------ time loop
    def run(self):
        ctx, scene = self.ctx, self.scene
        log = ctx.log
        resumed = ctx.resume and self.load_checkpoint()
        if ctx.resume and not resumed:
            log.warning("sph: --resume, but no checkpoint in %s (the earlier run stopped before its first one): "
                        "starting from t = 0", ctx.checkpoint_dir)
        log.info("sph: %d particles (%d fluid, %d boundary, %d layers), dp = %g m, h = %.4g m, c0 = %.4g m/s%s",
                 self.state.n, self.info["n_fluid"], self.info["n_boundary"], self.info["layers"], scene.dp, self.h,
                 self.c0, f", resumed at t = {self.state.t:.6g} s" if resumed else "")
        if not resumed:
            self._sample()
            if self.recorder is not None:
                self._read_sensors()
        t0 = time.perf_counter()
        next_ckpt = t0 + min(FIRST_CHECKPOINT_S, scene.checkpoint_wall_interval)
        ctx.progress(self.state.t, scene.t_end, "compiling kernels (first run only: they are cached on disk)")
        log.info("sph: first step (compiles the kernels unless they are in the disk cache)")
        good = self._last_good()
        first_step_s = None
        lands = self.integrator.lands_on_outputs
        status, message = STATUS_COMPLETED, ""
        n_times = len(self.times)
        while self.k < n_times:
            st = self.state
            t_next = self.times[self.k]
            if lands and st.dt is not None:
                remaining = t_next - st.t
                if remaining <= 1e-9 * st.dt:
                    self._after_output(None)
                    continue
                if remaining < st.dt:
                    st.dt = remaining
            t_before = st.t
            self.integrator.step(st)
            if self.shifting is not None:
                self.shifting.apply(st, self.evaluator.sort_by_cell(st), st.t - t_before)
            if self.damping is not None:
                self.damping.apply(st, st.t - t_before)
            if first_step_s is None:
                first_step_s = time.perf_counter() - t0  # includes the kernels' JIT compilation
                log.info("sph: first step took %.1f s", first_step_s)
                ctx.progress(st.t, scene.t_end, f"t = {st.t:.4g} s")
            bad, what = check_state(st.pos, st.vel, st.rho, st.kind, self.rho_lo, self.rho_hi)
            if bad >= 0:
                status = STATUS_DIVERGED
                message = self._describe(bad, st) if what == NONFINITE else self._describe_density(bad, st)
                break
            if self.power is not None:
                self._add_work(st, dt_prev=st.t - t_before)
            if self.recorder is not None:
                self._read_sensors()
            dtf, dtcv = self.integrator.last_dt_parts
            dt_nat = self.opts.cfl * min(dtf, dtcv)
            if self.dt_start is None:
                self.dt_start = dt_nat
            elif dt_nat < self.opts.dt_floor * self.dt_start:
                status = STATUS_DIVERGED
                message = (f"time step fell to {dt_nat:.3g} s, under {self.opts.dt_floor:g} of the starting "
                           f"{self.dt_start:.3g} s, at t = {st.t:.6g} s (step {st.step})")
                break
            if st.t >= t_next - 1e-9 * (st.dt or 1.0):
                self._sample()
                good = self._last_good()
                ctx.progress(st.t, scene.t_end, f"t = {st.t:.4g} s")
                now = time.perf_counter()
                if now >= next_ckpt:
                    wall = self.wall_before + now - t0
                    self.save_checkpoint(st, self.k, self.series, wall)
                    ctx.flush(self.dataset("interrupted", "partial results (run in progress)", wall))
                    next_ckpt = now + scene.checkpoint_wall_interval
            if ctx.stop_requested():  # every step: Ctrl-C stops within one step, between outputs too
                status, message = STATUS_INTERRUPTED, f"interrupted at t = {st.t:.6g} s"
                break
        wall = self.wall_before + time.perf_counter() - t0
        self.first_step_s = first_step_s or 0.0
        if status == STATUS_DIVERGED:
            log.error("sph diverged: %s", message)
            gstate, gk, gseries, gwork, gsensor = good
            self.save_checkpoint(gstate, gk, gseries, wall, gwork, gsensor)
            self.series = gseries
        elif status == STATUS_INTERRUPTED:
            self.save_checkpoint(self.state, self.k, self.series, wall)
        if self.snap_k:
            write_pvd(ctx.snapshot_dir, "sph")  # ParaView's series of the snapshots, with their physical times
        return self.dataset(status, message, wall)

    def _last_good(self):
        """What a diverging run falls back to: the state, output index, series, work and sensors now."""
        return (self.state.copy(), self.k, {k: list(v) for k, v in self.series.items()},
                (self.work, self.power_last), self.recorder.state() if self.recorder is not None else None)

    def _after_output(self, _):
        self._sample()

    def _describe_density(self, i, st) -> str:
        where = ", ".join(f"{a} = {x:.4g}" for a, x in zip(self.scene.axes, st.pos[i]))
        dev = st.rho[i] / self.scene.rho0 - 1.0
        return (f"density of fluid particle {int(st.extra['id'][i])} at {where} m is {st.rho[i]:.6g} kg m-3 "
                f"(rho/rho0 - 1 = {dev:+.3g}, beyond solver.sph.density_guard {self.opts.density_guard:g}) at "
                f"t = {st.t:.6g} s (step {st.step}); last data kept up to t = {self.times[max(self.k - 1, 0)]:.6g} s")

    def _describe(self, i, st) -> str:
        what = "density" if not math.isfinite(st.rho[i]) else (
            "position" if not np.all(np.isfinite(st.pos[i])) else "velocity")
        kind = "fluid" if st.kind[i] == 0 else "boundary"
        return (f"non-finite {what} of {kind} particle {int(st.extra['id'][i])} at t = {st.t:.6g} s "
                f"(step {st.step}); last finite data kept up to t = {self.times[max(self.k - 1, 0)]:.6g} s")
