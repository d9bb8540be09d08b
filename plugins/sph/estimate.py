"""What an SPH run will cost, before it starts (the manifest's ``estimate``; imports no numba).

Particles: the water's lattice sites (:func:`tsunamicase.estimate.water_sites`) and the boundary
layers on the tank's floor and walls and round each structure's bounding box. Steps: the resting
time step ``cfl h / c0`` (kernels/timestep.py; the flow shortens it, so the count is a lower bound).
Wall time: from the throughput measured on this project's 2-core machines
(benchmarks/RESULTS.md: 3.0 M particle-steps/s in 2-D and 0.6 M in 3-D with two threads, DBC; the
ghost-node boundary about halves it). Memory: 0.4 GB for the interpreter and compiled kernels plus
340 B per particle in 2-D and 540 B in 3-D (peak resident size of runs whose tank the water fills:
2-D 83k and 326k particles, 312 and 393 MB; Kleefsman 3-D 213k and 732k, 398 and 678 MB), or, when
more, what the generator's lattice over the whole tank takes: 141 B per site in 2-D and 195 B in
3-D (generating a 16 x 6 m tank at dp 5 mm and 2.5 mm, and Kleefsman's at 3 cm). A structure
thinner than dp is refused: no lattice site lies inside it.
"""

from __future__ import annotations

import math

import numpy as np

from tsunamicase.estimate import fmt_bytes, water_sites

from .options import SPHOptions

THROUGHPUT = {2: 3.0e6, 3: 0.6e6}  # particle-steps per second, 2 threads, DBC (benchmarks/RESULTS.md)
GHOST_COST = {"mdbc": 2.0}  # slow-down of a boundary that interpolates at ghost nodes
BASE_BYTES, PARTICLE_BYTES = 0.4e9, {2: 340.0, 3: 540.0}
SNAPSHOT_BYTES = {2: 80.0, 3: 80.0}  # per particle: position, velocity, density, pressure, kind, vertex
LATTICE_BYTES = {2: 141.0, 3: 195.0}  # per lattice site while the particles are generated (measured)


def _boundary_particles(scene, layers: int) -> float:
    dp, dim = scene.dp, scene.dim
    ext = np.asarray(scene.tank_hi, float) - np.asarray(scene.tank_lo, float)
    if dim == 2:
        area = ext[0] + 2 * ext[1]
    else:
        area = ext[0] * ext[1] + 2 * (ext[0] + ext[1]) * ext[2]
    for s in scene.structures:
        if s.kind is None or s.lo is None:
            continue
        e = np.maximum(np.asarray(s.hi, float) - np.asarray(s.lo, float), dp)
        area += 2 * (e[0] + e[-1]) if dim == 2 else 2 * (e[0] * e[1] + e[0] * e[2] + e[1] * e[2])
    return area / dp ** (dim - 1) * layers


def estimate(scene, effects, options: dict) -> dict:
    o = SPHOptions.model_validate(options or {})
    dim, dp = scene.dim, scene.dp
    h = o.coef_h * math.sqrt(dim) * dp
    c0 = o.sound_speed or o.coef_sound * math.sqrt(scene.g * max(scene.max_water_depth(), dp))
    layers = o.boundary_layers or int(math.ceil(2.0 * h / dp - 1e-9))
    fluid = water_sites(scene).sites
    boundary = _boundary_particles(scene, layers) if scene.tank_lo is not None else 0.0
    n = fluid + boundary
    dt = o.cfl * h / c0
    steps = scene.t_end / dt
    evals = 1 if o.integrator == "verlet" else 2
    rate = THROUGHPUT[dim] / GHOST_COST.get(o.boundary, 1.0)
    wall = n * steps * evals / rate
    # the generator lays a lattice over the whole tank (and its boundary layers), water or not
    sites = float(np.prod((np.asarray(scene.tank_hi) - np.asarray(scene.tank_lo)) / dp + 2 * layers + 1))
    memory = BASE_BYTES + max(PARTICLE_BYTES[dim] * n, LATTICE_BYTES[dim] * sites)
    out = {"rows": [("particles", f"{fluid:,.0f} fluid + {boundary:,.0f} boundary ({layers} layers)"),
                    ("time step", f"{dt:.3g} s at rest (h = {h:.3g} m, c0 = {c0:.3g} m/s, CFL {o.cfl:g})"),
                    ("steps", f"at least {steps:,.0f}"),
                    ("memory", f"about {fmt_bytes(memory)}")],
           "wall_s": wall, "memory_bytes": memory, "problems": [], "warnings": []}
    for i, s in enumerate(scene.structures):  # what the lattice cannot hold, the fluid would not see
        if s.kind is not None and s.min_size < dp:
            out["problems"].append((f"structures.{i}.{s.kind}", f"'{s.name}' is {s.min_size:.3g} m across at its "
                                    f"thinnest, under dp = {dp:g} m: the particle lattice holds no site inside "
                                    "it and the SPH fluid would pass through; make resolution.dp smaller"))
    if scene.snapshot_interval and "output.snapshots" in effects:
        n_snap = int(scene.t_end / scene.snapshot_interval) + 1
        out["snapshot_bytes"] = n_snap * n * SNAPSHOT_BYTES[dim]
        out["rows"].append(("snapshots", f"{n_snap:,} VTK files, {fmt_bytes(out['snapshot_bytes'])}"))
    return out
