"""What the SPH run measures at each output: probes, gauges, front, diagnostics.

Only the measurements the plan enabled are built (no interpolator without probes).

Where a wall probe sits: the scene gives each face probe its point ON the face and the
face's normal into the fluid. With DBC the boundary particles' own pressure is an
artefact of the wall model, and the fluid keeps a gap of about dp to 1.5 dp from the
wall, so a point on the face would see a kernel support that is mostly empty (its
Shepard sum is below the wet threshold and it reads "dry" in full water). The probe
therefore samples ``probe_offset`` dp into the fluid along the normal, by default one
smoothing length h (1.41 dp in 2-D, 1.73 dp in 3-D): there most of the support is fluid
and the Shepard-normalised value is not dominated by the wall-adjacent layer. Values
come from fluid particles only, as DualSPHysics' MeasureTool. A probe with no face (an
interior point) samples where it is. The hydrostatic verification measures the offset's
effect: the reading equals rho g (H - z_sample) within its tolerance.

When is a point wet: DualSPHysics' rule, a fluid kernel sum S_f >= 0.5, assumes the support
is open water. A probe near a second solid surface (the bottom row of a face panel, a
fraction of h above the bed; Kleefsman's P1 at 0.021 m) has part of its support inside
that solid, so S_f stays under 0.5 in full water and the point would read dry for ever
(Linton's lowest wall probe at dp = 0.1). So the limit is taken on the share of the support
the fluid can fill: wet when S_f >= 0.5 (1 - S_s), S_s the kernel sum of the boundary
particles (which fill the solid on the same lattice) at the point, and 1 - S_s no less
than 0.5 (both sums in one neighbour pass: ``sample_points`` in kernels/interpolate.py). In
open water S_s = 0 and the rule is DualSPHysics'. Velocity probes follow the same rule. Water
thinner than the kernel's radius 2h stays unresolved: its support is cut by the bed and the free
surface (the cube's bore at dp = 0.1 is 2.8 dp deep; its faces' bottom 0.1 m still read dry).
"""

from __future__ import annotations

import numpy as np

from .kernels.interpolate import make_interpolator

KC_LIMIT = 0.5  # DualSPHysics' KClimit: a point with a kernel sum below this is dry (p = 0)
OPEN_SHARE_MIN = 0.5  # the open share 1 - S_s taken no lower than this (a probe is not inside a wall)
SURFACE_THRESHOLD = 0.5  # kernel sum defining the free surface along a gauge line


class Measurements:
    def __init__(self, scene, effects, grid, h, kernel_kind, probe_offset, wet_threshold=KC_LIMIT):
        self.kc_limit = float(wet_threshold)
        self.scene = scene
        self.grid = grid
        self.dim = scene.dim
        want_p = bool({"probe.pressure", "load.surface_pressure", "load.surface_force"} & effects)
        self.n_probe = len(scene.probes.names) if want_p else 0
        self.n_sensor = len(scene.sensors) if "probe.sensor" in effects else 0
        self.n_vprobe = len(scene.vprobe_names) if "probe.velocity" in effects else 0
        self.n_gauge = len(scene.gauges.names) if "probe.elevation" in effects else 0
        self.front = "probe.front" in effects and scene.front_axis is not None
        self.want_force = "load.surface_force" in effects and bool(scene.surfaces)
        self.runup = None
        if "probe.runup" in effects:
            from .runup import resolve_lines

            self.runup, _ = resolve_lines(scene, getattr(scene.spec.requests, "runup", None))
        self.sample = self.elev = None
        if self.n_probe or self.n_vprobe or self.n_gauge or self.n_sensor or self.runup is not None:
            self.sample, _, self.elev = make_interpolator(scene.dim, kernel_kind, h, grid.periodic_axis, grid.period)
        pr = scene.probes
        self.points = (pr.position + probe_offset * scene.dp * pr.normal) if self.n_probe else np.zeros((0, self.dim))
        # a sensor's face points sample where the face probes do: probe_offset dp into the fluid
        self.sensor_points = np.ascontiguousarray(scene.sensors.points + probe_offset * scene.dp
                                                  * scene.sensors.normals) if self.n_sensor else np.zeros((0, self.dim))
        self.front_sign = 1.0
        if self.front:
            ax = scene.front_axis
            cen = np.mean([0.5 * (lo[ax] + hi[ax]) for lo, hi in scene.water_blocks]) if scene.water_blocks else \
                scene.tank_lo[ax]
            self.front_sign = 1.0 if cen - scene.tank_lo[ax] <= scene.tank_hi[ax] - cen else -1.0
        if self.n_gauge:
            g = scene.gauges
            self.g_z0 = np.ascontiguousarray(g.bed, float)
            self.g_z1 = np.full(self.n_gauge, float(scene.tank_hi[-1]))
            self.g_pos = np.ascontiguousarray(g.position, float)
        self.surface_names = list(scene.surfaces) if self.want_force else []

    def _sample_wet(self, pts, state, press, cells, sums: bool = False):
        """Shepard-normalised pressure (P,) and velocity (P, dim) at pts, 0 where the point is dry; with
        ``sums`` also the fluid and the boundary kernel sums (P,) of the wet rule."""
        g = self.grid
        n = pts.shape[0]
        p, v, ks, solid = np.zeros(n), np.zeros((n, self.dim)), np.zeros(n), np.zeros(n)
        self.sample(pts, state.pos, state.vel, state.rho, press, state.mass, state.kind, cells.cell_start,
                    cells.cell_end, g.lo, g.inv_cell, g.ncell, self.kc_limit, OPEN_SHARE_MIN, p, v, ks, solid)
        return (p, v, ks, solid) if sums else (p, v)

    def _runup(self, state, press, cells) -> np.ndarray:
        """Each run-up line's reading (runup.py), from the probes' wet rule at its samples."""
        from .runup import tops

        ln = self.runup
        *_, ks, solid = self._sample_wet(np.ascontiguousarray(ln.points.reshape(-1, self.dim)), state, press, cells,
                                         sums=True)
        margin = ks - self.kc_limit * np.maximum(1.0 - solid, OPEN_SHARE_MIN)
        return tops(ln, margin.reshape(ln.points.shape[:2]))

    def sensors(self, state, press, cells) -> np.ndarray:
        """Each sensor's pressure averaged over its face (S,), its dry points reading 0."""
        ss = self.scene.sensors
        p, _ = self._sample_wet(self.sensor_points, state, press, cells)
        return np.bincount(ss.owner, weights=p * ss.weight, minlength=self.n_sensor)

    def __call__(self, state, press, cells, tank_lo, tank_hi) -> dict[str, np.ndarray]:
        out: dict[str, np.ndarray] = {}
        g = self.grid
        if self.n_probe:
            p, _ = self._sample_wet(self.points, state, press, cells)
            out["pressure"] = p
            if self.want_force:
                w = self.scene.probes.weight
                out["force"] = np.array([np.dot(p[idx], w[idx]) for idx in self.scene.surfaces.values()])
        if self.n_vprobe:
            _, v = self._sample_wet(np.ascontiguousarray(self.scene.vprobe_position, float), state, press, cells)
            out["velocity"] = v
        if self.n_gauge:
            z = np.zeros(self.n_gauge)
            self.elev(self.g_pos, self.g_z0, self.g_z1, 0.5 * self.scene.dp, state.pos, state.rho, state.mass,
                      state.kind, cells.cell_start, cells.cell_end, g.lo, g.inv_cell, g.ncell, SURFACE_THRESHOLD, z)
            out["elevation"] = z - self.scene.gauges.still_level
        if self.runup is not None:
            out["runup"] = self._runup(state, press, cells)
        fl = state.kind == 0
        pos, vel, m = state.pos[fl], state.vel[fl], state.mass[fl]
        if self.front:
            ax = self.scene.front_axis
            near_bed = pos[:, -1] - self.scene.bed_z(pos[:, 0]) < 2.0 * self.scene.dp
            xs = pos[near_bed, ax] * self.front_sign
            out["front_position"] = np.array(self.front_sign * xs.max() if xs.size else np.nan)
        # outside: beyond the tank's geometric surfaces (roof included); through a wall: past the centres
        # of the first boundary layer (half a dp behind the surface), where a DBC wall's position ends,
        # and below the walls' top (the roof is open: a splash that flies over a wall is outside only)
        half = 0.5 * self.scene.dp
        outside = (pos[:, -1] < tank_lo[-1]) | (pos[:, -1] > tank_hi[-1])
        through = pos[:, -1] < tank_lo[-1] - half
        for d in range(self.dim - 1):
            if d == g.periodic_axis:
                continue
            outside |= (pos[:, d] < tank_lo[d]) | (pos[:, d] > tank_hi[d])
            through |= ((pos[:, d] < tank_lo[d] - half) | (pos[:, d] > tank_hi[d] + half)) & (pos[:, -1] <= tank_hi[-1])
        out["mass"] = np.array(m[~outside].sum())
        out["kinetic_energy"] = np.array(0.5 * (m * (vel ** 2).sum(1)).sum())
        out["potential_energy"] = np.array((m * self.scene.g * pos[:, -1]).sum())
        out["density_deviation_max"] = np.array(np.abs(state.rho[fl] / self.scene.rho0 - 1.0).max()
                                                if fl.any() else 0.0)
        out["n_outside"] = np.array(int(outside.sum()))
        out["n_through_walls"] = np.array(int(through.sum()))
        return out
