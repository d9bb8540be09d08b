"""Input checks of the SPH plugin (its manifest's ``check``): what the scene cannot take of
``solver.sph``, as (YAML key, message) pairs, before anything is written. Imports no numba."""

from __future__ import annotations

import numpy as np

from .options import SPHOptions


def check_input(scene, effects, options: dict) -> list[tuple[str, str]]:
    o = SPHOptions.model_validate(options or {})
    out = _damping_problems(scene, o.damping) if "flow.damping_zone" in effects else []
    if "probe.runup" in effects:
        from .runup import resolve_lines

        out += resolve_lines(scene, getattr(scene.spec.requests, "runup", None))[1]
    return out


def _damping_problems(scene, zones) -> list[tuple[str, str]]:
    """A zone's point of the wrong dimension, a zone of no length, one that starts outside the tank."""
    out = []
    for i, z in enumerate(zones):
        key = f"solver.sph.damping.{i}"
        bad = [k for k in ("start", "end") if len(getattr(z, k)) != scene.dim]
        for k in bad:
            out.append((f"{key}.{k}", f"needs {scene.dim} coordinates ({', '.join(scene.axes)}) in this "
                                      f"{scene.dim}-D case, got {len(getattr(z, k))}"))
        if bad:
            continue
        start = np.asarray(z.start, float)
        if np.linalg.norm(np.asarray(z.end, float) - start) <= 0.0:
            out.append((f"{key}.end", "equals start: a zone needs a length along which its strength ramps up"))
        elif scene.tank_lo is not None and not (np.all(start >= scene.tank_lo - 1e-9)
                                                and np.all(start <= scene.tank_hi + 1e-9)):
            out.append((f"{key}.start", f"{z.start} is outside the tank {[float(x) for x in scene.tank_lo]} to "
                                        f"{[float(x) for x in scene.tank_hi]}: the zone would damp nothing"))
    return out
