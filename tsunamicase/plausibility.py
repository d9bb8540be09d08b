"""Physically doubtful input: values a case may give but that are likely a slip (units, exponent).

:func:`check_plausible` returns ``(key, warning)`` pairs; nothing here refuses a case. The ranges
are stated in :data:`RANGES` and cover water in laboratory flumes and at prototype scale: the
project's cases run from a 0.2 m dam-break column to a 56 m flume, with spacings of 2 mm to 0.1 m.
A plugin warns about its own sections (e.g. the FE plugin about moduli) through its ``estimate``.
"""

from __future__ import annotations

import numpy as np

# key -> (low, high, unit, what the range is)
RANGES = {
    "fluid.density": (800.0, 2000.0, "kg m-3", "water is 1000 (fresh) to 1030 (sea); sediment-laden flows reach "
                      "about 2000"),
    "fluid.gravity": (9.7, 9.9, "m s-2", "on Earth g is 9.78 to 9.83"),
    "fluid.kinematic_viscosity": (1e-7, 1e-4, "m2 s-1", "water is about 1e-6 at 20 C"),
    "resolution.dp": (1e-4, 10.0, "m", "SPH spacings of 0.1 mm to 10 m"),
    "domain.tank": (1e-2, 1e4, "m", "tank extents of 1 cm to 10 km"),
    "structures": (1e-3, 1e3, "m", "structure sizes of 1 mm to 1 km"),
}


def _out(key, v, what=None):
    lo, hi, unit, why = RANGES[what or key]
    if v < lo or v > hi:
        return [(key, f"{v:.4g} {unit} is outside the plausible range {lo:g} to {hi:g} {unit} ({why}): check the "
                 "value and its units")]
    return []


def check_plausible(spec, scene) -> list[tuple[str, str]]:
    w = []
    f = spec.fluid
    w += _out("fluid.density", f.density)
    w += _out("fluid.gravity", f.gravity)
    if f.kinematic_viscosity > 0:
        w += _out("fluid.kinematic_viscosity", f.kinematic_viscosity)
    w += _out("resolution.dp", spec.resolution.dp)
    if scene.tank_lo is not None:
        ext = np.asarray(scene.tank_hi) - np.asarray(scene.tank_lo)
        for v in (ext.min(), ext.max()):
            w += _out("domain.tank", float(v))
        if np.any(ext < spec.resolution.dp):
            w.append(("resolution.dp", f"dp = {spec.resolution.dp:g} m exceeds the tank's smallest extent "
                      f"({ext.min():.4g} m)"))
    for i, s in enumerate(scene.structures):
        if s.kind is not None and s.lo is not None:
            size = np.asarray(s.hi) - np.asarray(s.lo)
            for v in (float(size.min()), float(size.max())):
                w += _out(f"structures.{i}.{s.kind}", v, "structures")
    return _unique(w)


def _unique(items):
    seen, out = set(), []
    for it in items:
        if it not in seen:
            seen.add(it)
            out.append(it)
    return out
