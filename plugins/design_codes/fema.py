"""FEMA P-646 (2008; 2012 2nd ed.): the hydrostatic and the drag force."""

from __future__ import annotations

import math
from typing import Mapping


from .load import (RHO_SEDIMENT_FEMA, RHO_WATER, BoreProperties, CodeLoad, G, _check_common, _check_finite_nonneg,
                   _check_positive, _dedupe, _load, _Range, _warn, _with_wall)


# --------------------------------------------------------------------------------------
# FEMA
# --------------------------------------------------------------------------------------


def fema_hydrostatic(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
                     rho_s: float = RHO_SEDIMENT_FEMA, wall_height: float | None = None) -> CodeLoad:
    """Hydrostatic force, FEMA P-646 (2008; 2012 2nd ed.).

    ``F_h = 1/2 rho_s g b h_max^2`` with ``h_max = h_b`` the total water depth at the face
    and ``rho_s = 1200 kg m-3`` (sea water with sediment). When the wall is lower than the
    water (``wall_height = h_w < h_max``): ``F_h = rho_s g (h_max - h_w/2) b h_w``.
    Pressure: triangular, ``rho_s g (h_max - z)``.

    Validity: quasi-static water on one side of the wall (slowly rising inundation); it
    ignores the flow's momentum, so it is a lower bound for a moving bore. ``rho`` is not
    used (FEMA's ``rho_s`` is); no numeric range is stated by the source.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rho_s = _check_positive("rho_s", rho_s)
    rng = _Range("fema_hydrostatic")
    h = bore.h_b
    notes = [f"h_max = h_b = {h:g} m, rho_s = {rho_s:g} kg/m3"]
    f = 0.5 * rho_s * g * h * h
    profile = _dedupe(((0.0, rho_s * g * h), (h, 0.0))) if h > 0 else None
    if profile is not None:
        f, profile = _with_wall(f, profile, wall_height, notes)
    return _load(
        "fema_hydrostatic",
        "Hydrostatic, FEMA P-646",
        f,
        width,
        rng,
        profile=profile,
        note="; ".join(notes),
        inputs={"h_max": h, "rho_s": rho_s, "g": g},
    )


#: FEMA P-55 drag coefficients by the width/depth ratio ``w/d``: (upper bound, C_d),
#: each bin covering ``(previous upper bound, upper bound]``; above the last: 2.0.
FEMA_DRAG_TABLE: tuple[tuple[float, float], ...] = (
    (12.0, 1.25),
    (20.0, 1.30),
    (32.0, 1.40),
    (40.0, 1.50),
    (80.0, 1.75),
    (120.0, 1.80),
)
FEMA_DRAG_ABOVE_TABLE = 2.00
#: FEMA P-55 drag coefficients of piles (independent of the ratio).
PILE_DRAG_COEFFICIENTS: Mapping[str, float] = {"square": 2.0, "round": 1.2}


def fema_drag_coefficient(width_to_depth: float | None = None, *, pile: str | None = None) -> float:
    """Drag coefficient C_d, FEMA P-55 Coastal Construction Manual (2011), C_d table.

    Piles: ``pile="square"`` -> 2.0, ``pile="round"`` -> 1.2 (the ratio is not used).
    Otherwise by the ratio ``w/d`` of the obstruction's width to the depth it is
    immersed over. The source's bins are integer-bounded (1-12, 13-20, 21-32, 33-40,
    41-80, 81-120, > 120); this function reads them as upper-inclusive intervals on the
    continuous ratio::

        1 <= r <= 12 -> 1.25    12 < r <= 20 -> 1.30    20 < r <= 32  -> 1.40
        32 < r <= 40 -> 1.50    40 < r <= 80 -> 1.75    80 < r <= 120 -> 1.80
        r > 120      -> 2.00

    so every integer ratio gets its table value, ``> 120`` means exactly what it says,
    and a ratio between two bins (12 < r < 13, ...) gets the higher, conservative,
    coefficient of the next bin. ``r < 1`` is outside the table: a
    :class:`DesignCodeRangeWarning` and the first bin's 1.25.
    """
    if pile is not None:
        key = str(pile).lower()
        if key not in PILE_DRAG_COEFFICIENTS:
            raise ValueError(f"pile must be one of {sorted(PILE_DRAG_COEFFICIENTS)}, got {pile!r}")
        return PILE_DRAG_COEFFICIENTS[key]
    if width_to_depth is None:
        raise ValueError("give width_to_depth or pile")
    cd, reason = _drag_table(width_to_depth)
    if reason:
        _warn(f"fema_drag: {reason}")
    return cd


def _drag_table(width_to_depth: float) -> tuple[float, str | None]:
    r = _check_finite_nonneg("width_to_depth", width_to_depth)
    reason = None
    if r < 1.0:
        reason = (f"width/depth ratio {r:g} < 1 is below the FEMA P-55 C_d table (starts at 1); "
                  "using its first bin, C_d = 1.25")
    for upper, cd in FEMA_DRAG_TABLE:
        if r <= upper:
            return cd, reason
    return FEMA_DRAG_ABOVE_TABLE, reason


def fema_drag(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
              velocity: str = "code", flood_depth: float | None = None, wall_height: float | None = None,
              pile: str | None = None, drag_coefficient: float | None = None) -> CodeLoad:
    """Hydrodynamic (drag) force, FEMA P-55 Coastal Construction Manual (2011).

    ``F_d = 1/2 C_d rho V^2 A`` with ``A = b d`` the immersed area normal to the flow; per
    unit width ``1/2 C_d rho V^2 d``, uniform pressure ``1/2 C_d rho V^2`` over ``d``.

    * ``d``: FEMA's design still-water flood depth ``d_s`` at the structure. For a bore
      at a face this is the flow depth there, ``flood_depth`` (default ``bore.h_b``), not
      ``bore.d_s`` (the pre-bore standing water, zero on a dry bed). If the wall is
      lower than the flood (``wall_height < d``) the immersed depth is ``wall_height``.
    * ``V``: ``velocity="code"`` (default): FEMA P-55's upper-bound flood velocity
      ``V = sqrt(g d)``; ``velocity="bore"``: the measured ``bore.v_j``.
    * ``C_d``: ``drag_coefficient`` if given, else :func:`fema_drag_coefficient` of the
      ratio ``width / immersed depth`` (or of ``pile`` = "square"/"round", where
      ``width`` is the pile's width or diameter).

    Validity: the C_d table covers ``w/d >= 1`` (warns below); FEMA P-55 addresses
    coastal (storm) flooding, not impulsive bore fronts, so the drag force is the
    sustained, not the peak, load.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("fema_drag")
    d = bore.h_b if flood_depth is None else _check_finite_nonneg("flood_depth", flood_depth)
    notes = [f"flood depth d = {d:g} m" + (" (h_b)" if flood_depth is None else "")]
    immersed = d
    if wall_height is not None:
        wall_height = _check_positive("wall_height", wall_height)
        if wall_height < d:
            immersed = wall_height
            notes.append(f"wall fully immersed: area uses its height {wall_height:g} m")
    if velocity == "code":
        v = math.sqrt(g * d)
        notes.append(f"V = sqrt(g d) = {v:.4g} m/s")
    elif velocity == "bore":
        v = bore.v_j
        notes.append(f"V = v_j = {v:.4g} m/s")
    else:
        raise ValueError(f"velocity must be 'code' or 'bore', got {velocity!r}")
    if drag_coefficient is not None:
        cd = _check_positive("drag_coefficient", drag_coefficient)
        notes.append(f"C_d = {cd:g} (given)")
    elif pile is not None:
        cd = fema_drag_coefficient(pile=pile)
        notes.append(f"C_d = {cd:g} ({pile} pile)")
    elif immersed == 0.0:
        cd = FEMA_DRAG_TABLE[0][1]  # no water: the force is 0 whatever C_d
    else:
        ratio = width / immersed
        cd, reason = _drag_table(ratio)
        if reason:
            rng.warn(reason)
        notes.append(f"C_d = {cd:g} (w/d = {ratio:.4g})")
    q = 0.5 * cd * rho * v * v
    f = q * immersed
    profile = ((0.0, q), (immersed, q)) if immersed > 0 else None
    return _load(
        "fema_drag",
        "Drag, FEMA P-55",
        f,
        width,
        rng,
        profile=profile,
        note="; ".join(notes),
        inputs={"d": d, "immersed_depth": immersed, "V": v, "C_d": cd, "rho": rho},
    )
