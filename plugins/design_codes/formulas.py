"""Semi-empirical tsunami and surge load formulas, for comparison with simulated forces.

Every formula is a small pure function with one calling convention::

    fn(bore: BoreProperties, width: float, rho=1000.0, g=9.81, *, <its own options>) -> CodeLoad

so that a case's ``requests.design_codes: [osu, cross, ...]`` maps straight onto
:data:`CODES`. All inputs and outputs are SI: metres, seconds, kg m-3, m s-2, pascals,
newtons per metre of loaded width and newtons.

The flow at the face is described by :class:`BoreProperties`:

* ``h_j``  bore (jump) height above the standing-water level at the face [m]; on a dry
  bed it is the flow depth;
* ``v_j``  bore velocity towards the face [m s-1];
* ``d_s``  standing-water depth in front of the face before the bore arrives [m], 0 on a
  dry bed;
* ``h_b = d_s + h_j``  the total flow depth at the face [m] (derived).

Each formula's source, equation and range of validity are in its docstring and in
``docs/design_codes.md``. Inputs outside a formula's range never pass silently: the
function warns with :class:`DesignCodeRangeWarning` (and records the reason in
``CodeLoad.range_warnings``); where the formula is undefined there (Cross with no
standing water) the force is NaN. Invalid inputs (negative depth, non-positive width,
non-finite values) raise :class:`ValueError`.

:func:`extract_bore` derives a :class:`BoreProperties` from a simulated elevation gauge and a
velocity probe upstream of the face; :func:`flow_focusing_amplification` gives Robertson
et al.'s amplification by effective wake angle; :func:`evaluate` computes a list of codes.
"""

from __future__ import annotations

import inspect
import math
from typing import Any, Callable, Iterable, Mapping

import numpy as np

# the public API in one place (the formulas live in fema.py, surge.py and on_land.py)
from .bore import EXTRACTION_METHODS, extract_bore  # noqa: F401
from .fema import (FEMA_DRAG_ABOVE_TABLE, FEMA_DRAG_TABLE, PILE_DRAG_COEFFICIENTS,  # noqa: F401
                   fema_drag, fema_drag_coefficient, fema_hydrostatic)
from .load import (RHO_WATER, BoreExtractionWarning, BoreProperties, CodeLoad, DesignCodeRangeWarning,  # noqa: F401
                   G, NoBoreError)
from .on_land import asakura, cch, fujima, hiroi, ocadi, okada, okada_breaking, usace
from .surge import cross, cross_dry, osu


# --------------------------------------------------------------------------------------
# Flow focusing
# --------------------------------------------------------------------------------------

#: Robertson et al. (2013) amplification by effective wake angle [deg]:
#: (angle, symmetric, non-symmetric); 1.0 at and beyond the last point.
ROBERTSON_AMPLIFICATION_TABLE: tuple[tuple[float, float, float], ...] = (
    (0.0, 1.0, 1.0),
    (10.0, 1.0, 1.0),
    (20.0, 1.25, 1.15),
    (35.0, 1.25, 1.15),
    (55.0, 1.0, 1.0),
)


def flow_focusing_amplification(wake_angle_deg: float, *, symmetric: bool = True) -> float:
    """Load amplification by flow focusing, Robertson et al. (2013), by effective wake angle.

    Table points (angle -> symmetric / non-symmetric arrangement): 0 deg -> 1.0,
    10 -> 1.0, 20 -> 1.25 / 1.15, 35 -> 1.25 / 1.15, >= 55 -> 1.0. Between table points
    the factor is interpolated linearly in the angle (e.g. 15 deg -> 1.125 / 1.075,
    45 deg -> 1.125 / 1.075); at and beyond 55 deg it is 1.0.

    ``wake_angle_deg`` must lie in [0, 90] (ValueError otherwise).
    """
    theta = float(wake_angle_deg)
    if not math.isfinite(theta) or theta < 0.0 or theta > 90.0:
        raise ValueError(f"wake_angle_deg must be in [0, 90], got {wake_angle_deg!r}")
    angles = [row[0] for row in ROBERTSON_AMPLIFICATION_TABLE]
    col = 1 if symmetric else 2
    values = [row[col] for row in ROBERTSON_AMPLIFICATION_TABLE]
    return float(np.interp(theta, angles, values, right=values[-1]))


# --------------------------------------------------------------------------------------
# Registry
# --------------------------------------------------------------------------------------

CodeFunction = Callable[..., CodeLoad]

#: registry key -> formula, all called as ``fn(bore, width, rho=..., g=..., **options)``.
CODES: dict[str, CodeFunction] = {
    "fema_hydrostatic": fema_hydrostatic,
    "fema_drag": fema_drag,
    "cross": cross,
    "cross_dry": cross_dry,
    "osu": osu,
    "asakura": asakura,
    "fujima": fujima,
    "ocadi": ocadi,
    "cch": cch,
    "usace": usace,
    "okada": okada,
    "okada_breaking": okada_breaking,
    "hiroi": hiroi,
}


def evaluate(
    codes: Iterable[str],
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    wall_height: float | None = None,
    options: Mapping[str, Mapping[str, Any]] | None = None,
) -> dict[str, CodeLoad]:
    """Evaluate the named codes for one bore and face, in the order given.

    ``wall_height`` (the face's height above the bed) is passed to the codes that use
    it; ``options[code]`` holds extra keywords for one code (e.g.
    ``{"fema_drag": {"velocity": "bore"}}``). Unknown names raise KeyError listing the
    known ones.
    """
    options = dict(options or {})
    names = list(codes)
    unknown = [c for c in list(names) + list(options) if c not in CODES]
    if unknown:
        raise KeyError(f"unknown design code(s) {unknown}; known: {sorted(CODES)}")
    out: dict[str, CodeLoad] = {}
    for name in names:
        fn = CODES[name]
        kw = dict(options.get(name, {}))
        if wall_height is not None and "wall_height" in inspect.signature(fn).parameters:
            kw.setdefault("wall_height", wall_height)
        out[name] = fn(bore, width, rho, g, **kw)
    return out
