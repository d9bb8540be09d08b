"""Surges over standing water and on a dry bed: Cross (1967) and the OSU (Oregon State) formula."""

from __future__ import annotations

import math


from .load import (BoreProperties, CodeLoad, G, RHO_WATER, _Range, _check_common, _load)


# --------------------------------------------------------------------------------------
# Cross, OSU
# --------------------------------------------------------------------------------------


def cross(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Surge over standing water, Cross (1967), with gravity.

    ``F = 1/2 rho g b (H + h)^2 + rho b H c^2``, ``c^2 / (g h) = [(2H/h + 3)^2 - 1] / 8``,
    with ``H = h_j`` the surge height above the standing water and ``h = d_s`` its depth;
    ``c`` is the bore celerity of the hydraulic-jump relation (``bore.v_j`` is not used).

    Validity: a bore over standing water, ``d_s > 0``. On a dry bed ``c`` is undefined
    (``H/h`` infinite): a :class:`DesignCodeRangeWarning` and NaN; use ``cross_dry``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("cross")
    H, h = bore.h_j, bore.d_s
    if h == 0.0:
        rng.warn("Cross (1967) with standing water needs d_s > 0 (dry bed here); use 'cross_dry'")
        return _load(
            "cross", "Surge, Cross (1967)", math.nan, width, rng,
            note="undefined on a dry bed", inputs={"H": H, "h": h},
        )
    c2 = g * h * ((2.0 * H / h + 3.0) ** 2 - 1.0) / 8.0
    f = 0.5 * rho * g * (H + h) ** 2 + rho * H * c2
    return _load(
        "cross",
        "Surge, Cross (1967)",
        f,
        width,
        rng,
        note=f"H = h_j = {H:g} m, h = d_s = {h:g} m, c = {math.sqrt(c2):.4g} m/s (jump relation)",
        inputs={"H": H, "h": h, "c": math.sqrt(c2), "rho": rho},
    )


def cross_dry(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Surge on a dry bed, Cross (1967): ``F = 1/2 rho g h_b^2 + rho h_b v_j^2`` per width.

    Validity: a dry bed, ``d_s = 0``. With standing water it warns and uses the total
    depth ``h_b = d_s + h_j`` (prefer ``cross``).
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("cross_dry")
    if bore.d_s > 0.0:
        rng.warn(f"dry-bed formula used with d_s = {bore.d_s:g} m of standing water (use 'cross'); "
                 f"h_b = d_s + h_j = {bore.h_b:g} m")
    h, v = bore.h_b, bore.v_j
    f = 0.5 * rho * g * h * h + rho * h * v * v
    return _load(
        "cross_dry",
        "Surge on a dry bed, Cross (1967)",
        f,
        width,
        rng,
        note=f"h_b = {h:g} m, v_j = {v:g} m/s",
        inputs={"h_b": h, "v_j": v, "rho": rho},
    )


def osu(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Bore force on a wall, OSU (Chock et al. 2011; Robertson et al. 2013).

    ``F = 1/2 rho g h_b^2 + rho h_j v_j^2 + rho g^(1/3) (h_j v_j)^(4/3)`` per width: the
    hydrostatic force of the total depth ``h_b = d_s + h_j``, the momentum flux of the
    bore (jump) and a run-up term (``rho g h_c^2`` of the critical depth
    ``h_c = (q^2/g)^(1/3)`` of the bore's discharge ``q = h_j v_j``).

    Validity: fitted to bore experiments in the OSU Large Wave Flume (the sustained bore
    force on a vertical wall); no numeric range is given by the source, so no check.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("osu")
    hb, hj, v = bore.h_b, bore.h_j, bore.v_j
    f = 0.5 * rho * g * hb * hb + rho * hj * v * v + rho * g ** (1.0 / 3.0) * (hj * v) ** (4.0 / 3.0)
    return _load(
        "osu",
        "Bore, OSU (Chock et al. 2011; Robertson et al. 2013)",
        f,
        width,
        rng,
        note=f"h_b = {hb:g} m, h_j = {hj:g} m, v_j = {v:g} m/s",
        inputs={"h_b": hb, "h_j": hj, "v_j": v, "rho": rho},
    )
