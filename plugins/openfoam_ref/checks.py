"""Input checks: what the OpenFOAM plugin cannot write for a scene, as (YAML key, message) pairs.

:func:`check_input` is the manifest's ``check`` entry (called before anything runs, so bad
input exits 2 naming its key); :func:`check_scene` holds the wave-inlet checks that
:func:`casewriter.write_case` repeats, and :func:`inlet_depth` the still-water depth at the
inlet both use. Imports only numpy and :mod:`waves`, so the check stays cheap to load.
"""

from __future__ import annotations

import numpy as np

from . import waves as W
from .options import cell_size, cells_per_dp


def _opt(options: dict, key: str, default):
    v = options.get(key, default)
    return default if v is None else v


def check_input(scene, effects, options: dict) -> list[tuple[str, str]]:
    """The manifest's ``check``: what this plugin cannot write, as (YAML key, message).

    Called before anything runs, so bad input exits 2 naming its key."""
    problems: list[tuple[str, str]] = []
    if scene.tank_lo is None:
        problems.append(("domain.tank", "the OpenFOAM plugin needs a tank (domain.tank)"))
        return problems
    for i, w in enumerate(scene.spec.water):
        if w.still is not None and w.still.solitary is not None:
            problems.append((f"water.{i}.still.solitary", "the OpenFOAM plugin does not set an initial wave (its "
                             "alpha and U fields start at rest); give the wave with a paddle (wave: "
                             "solitary_piston) or run this scene with SPH alone"))
    if scene.periodic_axis is not None:
        problems.append(("domain.periodic", "periodic domains are not written for OpenFOAM"))
    return problems + check_scene(scene, dict(options or {}))


def _still_level_at(scene, x: float) -> float | None:
    for level, xa, xb in scene.still_water:
        if xa - 1e-9 <= x <= xb + 1e-9:
            return float(level)
    for lo, hi in scene.water_blocks:
        if lo[0] - 1e-9 <= x <= hi[0] + 1e-9:
            return float(hi[-1])
    return None


def inlet_depth(scene) -> float:
    """Still-water depth over the bed at the inlet (the paddle's rest position)."""
    x0 = float(scene.wave.spec.x0)
    level = _still_level_at(scene, x0)
    return float(level - scene.bed_z(np.array([x0]))[0]) if level is not None else float(scene.wave.spec.depth)


def check_scene(scene, options: dict) -> list[tuple[str, str]]:
    """Problems (YAML key, message) of a scene the OpenFOAM plugin cannot write as asked.

    With a wave maker: the wave kind and its model (``solver.openfoam.wave_model``), a
    delayed start, the still water and the depth at the inlet (the paddle's ``depth``
    must be the water depth at ``x0``: the inlet imposes the wave over the meshed water
    column), and everything the case measures or builds must lie downstream of the
    inlet (the tank behind the paddle is not meshed).
    """
    problems: list[tuple[str, str]] = []
    if scene.wave is None:
        return problems
    kind, w = scene.wave.kind, scene.wave.spec
    key = f"wave.{kind}"
    forced = options.get("wave_model") or "auto"
    if kind == "regular_piston":
        if forced not in ("auto",) + W.REGULAR_MODELS:
            problems.append(("solver.openfoam.wave_model", f"{forced!r} is not a regular-wave model of v1912 "
                             f"({', '.join(W.REGULAR_MODELS)}, or auto) for {key}"))
    elif kind == "solitary_piston":
        if forced != "auto":
            problems.append(("solver.openfoam.wave_model", f"{forced!r} for {key}: v1912's solitary wave models "
                             "(Boussinesq, Grimshaw, McCowan) are broken in this build (their base class reads "
                             "waveAngle before setting it: SIGSEGV / SIGFPE or a garbage x0); leave it auto (the "
                             "inlet then imposes the paddle's own velocity, docs/openfoam.md)"))
    else:
        problems.append((key, "not written for OpenFOAM: the v1912 inlet makes regular_piston and solitary_piston "
                         "waves only (run this case with SPH alone)"))
        return problems
    if w.start > 0:
        problems.append((key + ".start", f"the v1912 inlet starts its wave at t = 0; a delayed start ({w.start} s) "
                         "is not written for OpenFOAM"))
    x0 = float(w.x0)
    level = _still_level_at(scene, x0)
    if level is None:
        problems.append((key + ".x0", f"no still water at the inlet x0 = {x0} m (the OpenFOAM inlet needs water)"))
    else:
        depth = level - float(scene.bed_z(np.array([x0]))[0])
        h_cell = cell_size(scene.dp, cells_per_dp(options))
        if abs(depth - w.depth) > max(0.5 * h_cell, 0.01 * w.depth):
            problems.append((key + ".depth", f"{w.depth} m, but the water at the inlet x0 = {x0} m is {depth:.4g} m "
                             "deep (still level minus bed): the OpenFOAM inlet imposes the wave over that column"))
    for name, p in zip(scene.probes.names, scene.probes.position):
        if p[0] < x0:
            problems.append(("requests.pressure", f"probe {name} at x = {p[0]:.4g} m lies behind the inlet x0 = {x0} "
                             "m (not meshed in OpenFOAM)"))
    for name, p in zip(scene.gauges.names, scene.gauges.position):
        if p[0] < x0:
            problems.append(("requests.elevation", f"gauge {name} at x = {p[0]:.4g} m lies behind the inlet x0 = {x0} "
                             "m (not meshed in OpenFOAM)"))
    for name, p in zip(scene.vprobe_names, scene.vprobe_position):
        if p[0] < x0:
            problems.append(("requests.velocity", f"probe {name} at x = {p[0]:.4g} m lies behind the inlet x0 = "
                             f"{x0} m (not meshed in OpenFOAM)"))
    for i, s in enumerate(scene.structures):
        if s.kind is not None and s.lo is not None and s.lo[0] < x0:
            problems.append((f"structures.{i}", f"{s.name} reaches x = {s.lo[0]:.4g} m, behind the inlet x0 = {x0} m"))
    for label in scene.surfaces:
        if label.startswith("tank.xmin"):
            problems.append(("requests", f"{label}: the tank's x-min wall is the wave inlet in OpenFOAM"))
    return problems
