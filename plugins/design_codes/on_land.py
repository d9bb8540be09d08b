"""The Japanese and Hawaiian formulas: Asakura, Okada, Fujima, OCADI, CCH, USACE, Hiroi."""

from __future__ import annotations

from .load import (GAMMA_HIROI, RHO_WATER, BoreProperties, CodeLoad, G, _check_common, _check_positive, _dedupe,
                   _load, _Range, _warn_standing_water, _with_wall)


# --------------------------------------------------------------------------------------
# Japanese and Hawaiian formulas
# --------------------------------------------------------------------------------------


def _triangle_3h(code: str, name: str, factor_text: str, bore, width, rho, g, wall_height, what):
    rng = _Range(code)
    _warn_standing_water(rng, bore, what)
    h = bore.h_j
    notes = [f"h = h_j = {h:g} m; p(z) = rho g (3h - z), 0 <= z <= 3h ({factor_text})"]
    f = 0.5 * rho * g * (3.0 * h) ** 2
    profile = ((0.0, 3.0 * rho * g * h), (3.0 * h, 0.0)) if h > 0 else None
    if profile is not None:
        f, profile = _with_wall(f, profile, wall_height, notes)
    return _load(code, name, f, width, rng, profile=profile, note="; ".join(notes),
                 inputs={"h": h, "rho": rho})


def asakura(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
            wall_height: float | None = None) -> CodeLoad:
    """On-land structure, Asakura et al. (2000): ``F = 1/2 rho g (3 h_j)^2`` per width.

    Hydrostatic pressure of three times the inundation depth, ``p(z) = rho g (3h - z)``
    for ``0 <= z <= 3h``, with ``h = h_j``; on a wall lower than ``3h`` the
    distribution is truncated at the crest.

    Validity: structures on land hit by an overflowing tsunami (dry bed). With
    standing water it warns and takes ``h = h_j`` above the standing level.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    return _triangle_3h("asakura", "On-land, Asakura et al. (2000)", "alpha = 3",
                        bore, width, rho, g, wall_height, "Asakura et al. (2000)")


def okada(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
          wall_height: float | None = None) -> CodeLoad:
    """Okada et al. (2005): three times hydrostatic pressure, ``F = 9 x 1/2 rho g h_j^2``.

    ``p(z) = rho g (3h - z)`` for ``0 <= z <= 3h`` (``h = h_j``), resultant nine times
    the hydrostatic force ``1/2 rho g h^2``; truncated at the crest of a lower wall.

    Validity: non-breaking tsunami on structures on land (dry bed); for a breaking
    tsunami use ``okada_breaking``. Standing water: warns, ``h = h_j``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    return _triangle_3h("okada", "3x hydrostatic, Okada et al. (2005)", "9x hydrostatic resultant",
                        bore, width, rho, g, wall_height, "Okada et al. (2005)")


def okada_breaking(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Okada et al. (2005), breaking tsunami: ``F = 11 x 1/2 rho g h_j^2`` per width.

    Only the resultant (eleven times the hydrostatic force) is implemented; no
    pressure distribution is returned.

    Validity: breaking tsunami on structures on land (dry bed). Standing water: warns,
    ``h = h_j``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("okada_breaking")
    _warn_standing_water(rng, bore, "Okada et al. (2005)")
    h = bore.h_j
    f = 11.0 * 0.5 * rho * g * h * h
    return _load("okada_breaking", "Breaking, 11x hydrostatic, Okada et al. (2005)", f, width, rng,
                 note=f"h = h_j = {h:g} m; 11x hydrostatic resultant", inputs={"h": h, "rho": rho})


def fujima(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Fujima et al. (2009): ``F = 1.3 rho h_j v_j^2`` per width.

    Drag-type formula in the inundation depth ``h_j`` and velocity ``v_j`` of the flow
    at the structure.

    Validity: structures on land (dry bed). Standing water: warns, uses ``h_j``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("fujima")
    _warn_standing_water(rng, bore, "Fujima et al. (2009)")
    h, v = bore.h_j, bore.v_j
    f = 1.3 * rho * h * v * v
    return _load("fujima", "Fujima et al. (2009)", f, width, rng,
                 note=f"h = h_j = {h:g} m, v = v_j = {v:g} m/s", inputs={"h": h, "v": v, "rho": rho})


def ocadi(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
          wall_height: float | None = None) -> CodeLoad:
    """Bore over still water, OCADI (2009) (Tanimoto's tsunami pressure).

    ``F = 3.3 rho g h_j^2 + 2.2 rho g h_j d_s`` per width: pressure ``p1 = 2.2 rho g h_j``
    uniform over the standing water ``0 <= z <= d_s`` and decreasing linearly to zero at
    ``3 h_j`` above the still-water level; truncated at the crest of a lower wall.

    Validity: an upright structure in still water (``d_s > 0``) hit by a non-breaking
    tsunami bore. On a dry bed it warns (the formula reduces to ``3.3 rho g h_j^2``).
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("ocadi")
    h, d = bore.h_j, bore.d_s
    if d == 0.0:
        rng.warn("OCADI (2009) is for a bore over still water; dry bed here (d_s = 0)")
    notes = [f"a_I = h_j = {h:g} m above still water, d_s = {d:g} m"]
    p1 = 2.2 * rho * g * h
    f = 3.3 * rho * g * h * h + 2.2 * rho * g * h * d
    profile = _dedupe(((0.0, p1), (d, p1), (d + 3.0 * h, 0.0))) if h > 0 else None
    if profile is not None:
        f, profile = _with_wall(f, profile, wall_height, notes)
    return _load("ocadi", "Bore over still water, OCADI (2009)", f, width, rng, profile=profile,
                 note="; ".join(notes), inputs={"h_j": h, "d_s": d, "p1": p1, "rho": rho})


def cch(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
        wall_height: float | None = None) -> CodeLoad:
    """Surge force, City and County of Honolulu Building Code (CCH 2000).

    ``F_s = 4.5 rho g h^2 b`` (``= 1/2 rho g h^2 b + 4 rho g h^2 b``), ``h = h_j`` the
    surge height, acting ``h`` above the base. Only the resultant is given.

    Validity: walls on land at least ``3h`` high (CCH 2000, restated in FEMA P-646); with a
    lower ``wall_height`` it warns (lower walls need a pressure distribution instead).
    Standing water: warns, ``h = h_j``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("cch")
    _warn_standing_water(rng, bore, "CCH (2000)")
    h = bore.h_j
    if wall_height is not None:
        wall_height = _check_positive("wall_height", wall_height)
        if wall_height < 3.0 * h:
            rng.warn(f"CCH surge force is for walls at least 3h = {3 * h:g} m high; wall is {wall_height:g} m")
    f = 4.5 * rho * g * h * h
    return _load("cch", "Surge, CCH (2000)", f, width, rng, centroid=h if h > 0 else None,
                 note=f"h = h_j = {h:g} m; resultant at h above the base", inputs={"h": h, "rho": rho})


def usace(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G) -> CodeLoad:
    """Surge force, USACE (after Cross 1967 / Camfield 1980): ``F = 4.5 rho g h_j^2`` per width.

    Only the resultant is given. Validity: surges on land (dry bed); standing water:
    warns, ``h = h_j``.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("usace")
    _warn_standing_water(rng, bore, "USACE")
    h = bore.h_j
    f = 4.5 * rho * g * h * h
    return _load("usace", "Surge, USACE (Cross; Camfield)", f, width, rng,
                 note=f"h = h_j = {h:g} m", inputs={"h": h, "rho": rho})


def hiroi(bore: BoreProperties, width: float, rho: float = RHO_WATER, g: float = G, *,
          gamma: float | None = GAMMA_HIROI, coefficient: float = 1.3, extent: float = 1.25,
          wall_height: float | None = None) -> CodeLoad:
    """Uniform wave pressure, Hiroi (1919): ``p = 1.3 gamma H_w``, ``gamma = 10.3 kN m-3``.

    ``H_w = h_j`` (wave height above still water). The pressure is uniform from the bed
    to ``extent x H_w`` above the still-water level (Hiroi's 1.25 H_w), i.e. over
    ``0 <= z <= d_s + 1.25 h_j``, truncated at the crest of a lower wall; per width
    ``F = p (d_s + 1.25 h_j)``. ``gamma=None`` uses ``rho g`` instead of sea water's
    10.3 kN m-3. The coefficient 1.3 is the reference study's; the breakwater form
    commonly quoted (e.g. Goda 2000) uses 1.5 (``coefficient=1.5``).

    Validity: upright breakwaters standing in water (``d_s > 0``); on a dry bed it warns.
    """
    width, rho, g = _check_common(bore, width, rho, g)
    rng = _Range("hiroi")
    gam = rho * g if gamma is None else _check_positive("gamma", gamma)
    coefficient = _check_positive("coefficient", coefficient)
    extent = _check_positive("extent", extent)
    if bore.d_s == 0.0:
        rng.warn("Hiroi (1919) is for breakwaters standing in water; dry bed here (d_s = 0)")
    H = bore.h_j
    p = coefficient * gam * H
    top = bore.d_s + extent * H
    notes = [f"H_w = h_j = {H:g} m, p = {coefficient:g} gamma H_w uniform over 0 <= z <= {top:g} m"]
    f = p * top
    profile = ((0.0, p), (top, p)) if (H > 0 and top > 0) else None
    if profile is not None:
        f, profile = _with_wall(f, profile, wall_height, notes)
    return _load("hiroi", "Uniform pressure, Hiroi (1919)", f, width, rng, profile=profile,
                 note="; ".join(notes), inputs={"H_w": H, "gamma": gam, "p": p})
