"""What a run will cost before it starts: the water on the particle lattice, the sampled outputs,
each plan step's own estimate (its manifest's ``estimate`` hook), and what cannot run.

``validate`` prints the table; ``run`` refuses the same problems before anything is written.
Every number here is an estimate from the scene's geometry and, for wall time, from throughput
measured on this project's machines (each plugin says which); none is a promise.

What is refused (``problems``): a case whose water fills no lattice site at its ``dp``, sampled
series or snapshots that would need more memory or disk than :data:`MAX_OUTPUT_BYTES` (override
with ``TSUNAMICASE_MAX_OUTPUT_BYTES``), and a run that needs more memory than the machine has
(``TSUNAMICASE_MAX_MEMORY_BYTES`` overrides the machine's size). What is warned about: a structure
that takes water out of an initial block of water (the particles there are not made), and values
outside the ranges :mod:`tsunamicase.plausibility` states.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np

from .files import limit

MAX_OUTPUT_BYTES = 8_000_000_000  # sampled series held in memory plus VTK snapshots on disk
SAMPLE_POINTS = 20_000  # lattice sites probed per water region to count water and overlaps


@dataclass
class Estimate:
    rows: list[tuple[str, str]] = field(default_factory=list)  # (quantity, value with unit)
    problems: list[tuple[str, str]] = field(default_factory=list)
    warnings: list[tuple[str, str]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    wall_s: float = 0.0
    series_bytes: float = 0.0  # the sampled series, held in memory through a run
    plugin_bytes: float = 0.0  # the largest step's own (the steps run one after another)
    memory_key: str = "resolution.dp"  # what the largest step says to change when memory runs short
    memory_hint: str = "make resolution.dp larger or the domain smaller"

    @property
    def memory_bytes(self) -> float:
        return self.series_bytes + self.plugin_bytes

    def add(self, other: dict) -> None:
        self.rows += list(other.get("rows", []))
        self.problems += list(other.get("problems", []))
        self.warnings += list(other.get("warnings", []))
        self.notes += list(other.get("notes", []))
        self.wall_s += float(other.get("wall_s", 0.0))
        mem = float(other.get("memory_bytes", 0.0))
        if mem > self.plugin_bytes:  # the largest step names what to change
            self.plugin_bytes = mem
            self.memory_key = other.get("memory_key", self.memory_key)
            self.memory_hint = other.get("memory_hint", self.memory_hint)

    def table(self) -> str:
        w = max((len(k) for k, _ in self.rows), default=8)
        return "\n".join(f"  {k:<{w}}  {v}" for k, v in self.rows)


@dataclass
class WaterCount:
    sites: float  # lattice sites of water at dp (fluid particles a particle method makes)
    removed: dict[tuple[str, str], float]  # (structure name, water key) -> water sites inside it (left out)


def _regions(scene):
    """(lo, hi, key, is_water) of each initial water region's bounding box; is_water None for a block."""
    dim = scene.dim
    keys = [f"water.{i}.{'block' if w.block is not None else 'still'}" for i, w in enumerate(scene.spec.water)]
    blocks = [k for k in keys if k.endswith(".block")]
    stills = [k for k in keys if k.endswith(".still")]
    out = []
    for key, (lo, hi) in zip(blocks, scene.water_blocks):
        out.append((np.asarray(lo, float), np.asarray(hi, float), key, None))
    for key, (level, x0, x1) in zip(stills, scene.still_water):
        bed_lo = float(scene.bed_z(np.linspace(x0, x1, 400)).min())
        lo = np.array([x0] + ([scene.tank_lo[1]] if dim == 3 else []) + [bed_lo])
        hi = np.array([x1] + ([scene.tank_hi[1]] if dim == 3 else []) + [level])

        def is_water(p, _level=level):
            return (p[:, -1] < _level) & (p[:, -1] > scene.bed_z(p[:, 0]))

        out.append((lo, hi, key, is_water))
    return out


def water_sites(scene) -> WaterCount:
    """Count the water's lattice sites at dp, and those inside each structure, from at most
    SAMPLE_POINTS sites per region (exact where the region has fewer, scaled otherwise)."""
    dp, dim = scene.dp, scene.dim
    total, removed = 0.0, {}
    for lo, hi, region, is_water in _regions(scene):
        n_axis = np.maximum(np.floor((hi - lo) / dp + 1e-9), 0.0)
        n_sites = float(np.prod(n_axis))
        if n_sites < 1:
            continue
        stride = max(1.0, (n_sites / SAMPLE_POINTS) ** (1.0 / dim))
        axes = [lo[d] + (np.arange(max(1, int(n_axis[d] / stride))) + 0.5) * (hi[d] - lo[d]) /
                max(1, int(n_axis[d] / stride)) for d in range(dim)]
        pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, dim)
        scale = n_sites / len(pts)
        wet = is_water(pts) if is_water is not None else np.ones(len(pts), bool)
        free = wet.copy()
        for s in scene.structures:
            if s.kind is None:
                continue
            near = wet & np.all((pts >= s.lo) & (pts <= s.hi), axis=1)  # its bounding box first
            inside = np.zeros(len(pts), bool)
            if near.any():
                inside[near] = s.contains(pts[near])
            if inside.any():
                removed[(s.name, region)] = removed.get((s.name, region), 0.0) + inside.sum() * scale
            free &= ~inside
        total += free.sum() * scale
    return WaterCount(total, removed)


def outputs(scene) -> tuple[int, int]:
    """(number of sampled outputs, values per output) of the fluid series the scene asks for."""
    n_out = int(math.floor(scene.t_end / scene.output_interval + 1e-9)) + 1
    per = 12 + len(scene.probes.names) + len(scene.gauges.names) + scene.dim * len(scene.vprobe_names)
    per += len(scene.surfaces) + (1 if scene.front_axis is not None else 0)
    return n_out, per


def core_estimate(scene) -> Estimate:
    est = Estimate()
    n_out, per = outputs(scene)
    series = 8.0 * n_out * per
    est.rows.append(("outputs", f"{n_out:,} samples of {per} values every {scene.output_interval:g} s "
                     f"({fmt_bytes(series)})"))
    cap = limit("TSUNAMICASE_MAX_OUTPUT_BYTES", MAX_OUTPUT_BYTES)
    if series > cap:
        est.problems.append(("time.output_interval", f"time.end / time.output_interval = {n_out:,} samples of "
                             f"{per} values: {fmt_bytes(series)} of series, over the limit of {fmt_bytes(cap)}; "
                             "raise time.output_interval or shorten time.end (limit: "
                             "TSUNAMICASE_MAX_OUTPUT_BYTES)"))
    if scene.has_water and scene.tank_lo is not None:
        wc = water_sites(scene)
        est.rows.append(("water", f"{wc.sites:,.0f} lattice sites at dp = {scene.dp:g} m"))
        if wc.sites < 1:
            est.problems.append(("resolution.dp", f"the water fills no lattice site at dp = {scene.dp:g} m: "
                                 "dp is larger than the water body; make dp smaller"))
        unit = "m³" if scene.dim == 3 else "m² per metre"
        for (name, region), n in wc.removed.items():
            i = next(k for k, s in enumerate(scene.structures) if s.name == name)
            text = (f"structure '{name}' overlaps {region}: about {n:,.0f} water particles "
                    f"({n * scene.dp ** scene.dim:.3g} {unit}) inside it are not made")
            if region.endswith(".block"):  # a block of water is given whole: taking part of it is likely a slip
                est.warnings.append((f"structures.{i}", text))
            else:  # a structure standing in still water displaces it, as it should
                est.notes.append(text)
    est.series_bytes = series
    return est


def plan_estimate(scene, plan, loaded, registry) -> Estimate:
    """The core's estimate plus each plan step's (its manifest's ``estimate`` hook)."""
    est = core_estimate(scene)
    for step in plan.steps:
        opts = getattr(loaded.spec.solver, step.plugin, None)
        part = registry[step.plugin].estimate_run(scene, frozenset(step.effects),
                                                  opts.model_dump() if opts is not None else {})
        part = dict(part)
        part["rows"] = [(f"{step.plugin}: {k}", v) for k, v in part.get("rows", [])]
        est.add(part)
        snap = float(part.get("snapshot_bytes", 0.0))
        cap = limit("TSUNAMICASE_MAX_OUTPUT_BYTES", MAX_OUTPUT_BYTES)
        if snap > cap:
            est.problems.append(("requests.snapshots.interval", f"the {step.plugin} snapshots would take "
                                 f"{fmt_bytes(snap)} of disk, over the limit of {fmt_bytes(cap)}; raise the interval"))
    ram = limit("TSUNAMICASE_MAX_MEMORY_BYTES", int(physical_memory()))
    if ram and est.memory_bytes > ram:
        est.problems.append((est.memory_key, f"the run needs about {fmt_bytes(est.memory_bytes)} of memory, more "
                             f"than the {fmt_bytes(ram)} this machine has: {est.memory_hint} (an estimate; "
                             "TSUNAMICASE_MAX_MEMORY_BYTES overrides the limit)"))
    if est.wall_s > 0:
        est.rows.append(("wall time", f"about {fmt_duration(est.wall_s)} on this machine class (2 cores)"))
    return est


def physical_memory() -> float:
    """Bytes of physical memory of this machine (0 where the system does not say)."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 0.0


def fmt_bytes(n: float) -> str:
    if not math.isfinite(n):
        return "an unbounded amount"
    for unit, f in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= f:
            return f"{n / f:.3g} {unit}"
    return f"{n:.0f} B"


def fmt_duration(s: float) -> str:
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.0f} min"
    if s < 172800:
        return f"{s / 3600:.1f} h"
    return f"{s / 86400:.1f} days"


