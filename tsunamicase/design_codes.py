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
import sys
import warnings
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

__all__ = [
    "BoreExtractionWarning",
    "BoreProperties",
    "CODES",
    "CodeLoad",
    "DesignCodeRangeWarning",
    "FEMA_DRAG_TABLE",
    "NoBoreError",
    "PILE_DRAG_COEFFICIENTS",
    "ROBERTSON_AMPLIFICATION_TABLE",
    "asakura",
    "cch",
    "cross",
    "cross_dry",
    "evaluate",
    "extract_bore",
    "fema_drag",
    "fema_drag_coefficient",
    "fema_hydrostatic",
    "flow_focusing_amplification",
    "fujima",
    "hiroi",
    "ocadi",
    "okada",
    "okada_breaking",
    "osu",
    "usace",
]

RHO_WATER = 1000.0  # kg m-3
G = 9.81  # m s-2
RHO_SEDIMENT_FEMA = 1200.0  # kg m-3, FEMA P-646 fluid density with sediment
GAMMA_HIROI = 10.3e3  # N m-3, unit weight of sea water in Hiroi's formula


class DesignCodeRangeWarning(UserWarning):
    """A design-code formula was evaluated outside the range its source covers."""


class BoreExtractionWarning(UserWarning):
    """The bore properties extracted from a gauge/probe pair are questionable."""


class NoBoreError(ValueError):
    """The elevation gauge never rose above the standing-water level: no bore to extract."""


# --------------------------------------------------------------------------------------
# Data
# --------------------------------------------------------------------------------------


def _check_finite_nonneg(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if value < 0.0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return value


def _check_positive(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


@dataclass(frozen=True)
class BoreProperties:
    """The flow at a structure's face that the design-code formulas take as input.

    Attributes:
        h_j: bore (jump) height above the standing-water level at the face [m]; on a
            dry bed (``d_s = 0``) this is the flow depth.
        v_j: bore velocity towards the face [m s-1], >= 0.
        d_s: standing-water depth in front of the face before the bore [m]; 0 on a dry bed.
        t_arrival, t_h, t_v: when extracted by :func:`extract_bore`: the bore's arrival
            at the gauge, the time of ``h_j`` and the time of ``v_j`` [s]; else None.
        window: when extracted: the (start, end) of the impact window used [s].
        method: when extracted: the extraction method used.

    ``h_b`` (property) is the total flow depth ``d_s + h_j`` [m].
    """

    h_j: float
    v_j: float
    d_s: float = 0.0
    t_arrival: float | None = None
    t_h: float | None = None
    t_v: float | None = None
    window: tuple[float, float] | None = None
    method: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "h_j", _check_finite_nonneg("h_j", self.h_j))
        object.__setattr__(self, "v_j", _check_finite_nonneg("v_j", self.v_j))
        object.__setattr__(self, "d_s", _check_finite_nonneg("d_s", self.d_s))

    @property
    def h_b(self) -> float:
        """Total flow depth at the face, ``d_s + h_j`` [m]."""
        return self.d_s + self.h_j

    @property
    def dry_bed(self) -> bool:
        """True when there is no standing water in front of the face."""
        return self.d_s == 0.0

    @classmethod
    def from_depth(cls, h_b: float, v_j: float, d_s: float = 0.0) -> "BoreProperties":
        """Build from the total flow depth ``h_b`` [m] (``h_j = h_b - d_s``)."""
        h_b = _check_finite_nonneg("h_b", h_b)
        d_s = _check_finite_nonneg("d_s", d_s)
        if h_b < d_s:
            raise ValueError(f"h_b ({h_b}) must be >= d_s ({d_s})")
        return cls(h_j=h_b - d_s, v_j=v_j, d_s=d_s)

    def froude(self, g: float = G) -> float:
        """Froude number ``v_j / sqrt(g h_b)`` of the flow at the face (inf for h_b = 0)."""
        if self.h_b == 0.0:
            return math.inf if self.v_j > 0 else 0.0
        return self.v_j / math.sqrt(g * self.h_b)


Profile = tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class CodeLoad:
    """One design code's load on a face.

    Attributes:
        code: the registry key (``"osu"``, ``"cross"``, ...).
        name: the formula's name and source, for tables and legends.
        force_per_width: horizontal force per metre of loaded width [N m-1] (NaN where the
            formula is undefined for these inputs, with a range warning).
        total_force: ``force_per_width * width`` [N].
        width: loaded width used [m].
        pressure_profile: the pressure distribution up the face where the source gives
            one, as vertices ``((z, p), ...)`` with ``z`` [m] above the bed (increasing)
            and ``p`` [Pa]; piecewise linear between vertices and zero outside
            ``[z_first, z_last]``. Its integral equals ``force_per_width``. None where
            the source gives only a resultant.
        centroid_height: height of the resultant above the bed [m], where known.
        note: how the inputs were used (which height, which velocity, truncation...).
        inputs: the input values the formula used, by name (SI).
        range_warnings: the reasons of every :class:`DesignCodeRangeWarning` raised.
    """

    code: str
    name: str
    force_per_width: float
    total_force: float
    width: float
    pressure_profile: Profile | None = None
    centroid_height: float | None = None
    note: str = ""
    inputs: Mapping[str, float] = field(default_factory=dict, hash=False)
    range_warnings: tuple[str, ...] = ()

    @property
    def in_range(self) -> bool:
        """True when the formula was evaluated inside its range of validity."""
        return not self.range_warnings

    def pressure_at(self, z: float | np.ndarray) -> float | np.ndarray:
        """Pressure [Pa] at height ``z`` [m] above the bed (0 outside the profile).

        Raises ValueError when this code gives no pressure distribution.
        """
        if self.pressure_profile is None:
            raise ValueError(f"{self.code}: the source gives no pressure distribution")
        zs = np.array([v[0] for v in self.pressure_profile], dtype=float)
        ps = np.array([v[1] for v in self.pressure_profile], dtype=float)
        zq = np.asarray(z, dtype=float)
        out = np.interp(zq, zs, ps, left=0.0, right=0.0)
        out = np.where((zq < zs[0]) | (zq > zs[-1]), 0.0, out)
        return float(out) if np.ndim(out) == 0 else out

    def scaled(self, factor: float, reason: str) -> "CodeLoad":
        """This load multiplied by ``factor`` (e.g. a flow-focusing amplification)."""
        factor = _check_finite_nonneg("factor", factor)
        profile = (
            None
            if self.pressure_profile is None
            else tuple((z, p * factor) for z, p in self.pressure_profile)
        )
        note = f"{self.note}; x{factor:g} ({reason})" if self.note else f"x{factor:g} ({reason})"
        return replace(
            self,
            force_per_width=self.force_per_width * factor,
            total_force=self.total_force * factor,
            pressure_profile=profile,
            note=note,
        )


# --------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------


def _warn(message: str, category: type[Warning] = DesignCodeRangeWarning) -> None:
    """warnings.warn, attributed to the first caller outside this module."""
    frame = sys._getframe(0)
    level = 1
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame = frame.f_back
        level += 1
    warnings.warn(message, category, stacklevel=level)


class _Range:
    """Collects range-of-validity problems of one evaluation and warns for each."""

    def __init__(self, code: str) -> None:
        self.code = code
        self.reasons: list[str] = []

    def warn(self, reason: str) -> None:
        msg = f"{self.code}: {reason}"
        self.reasons.append(msg)
        _warn(msg, DesignCodeRangeWarning)


def _check_common(bore: BoreProperties, width: float, rho: float, g: float) -> tuple[float, float, float]:
    if not isinstance(bore, BoreProperties):
        raise TypeError(f"bore must be a BoreProperties, got {type(bore).__name__}")
    return _check_positive("width", width), _check_positive("rho", rho), _check_positive("g", g)


def _profile_force(profile: Profile) -> float:
    """Integral of a piecewise-linear pressure profile [N m-1]."""
    f = 0.0
    for (z0, p0), (z1, p1) in zip(profile[:-1], profile[1:]):
        f += 0.5 * (p0 + p1) * (z1 - z0)
    return f


def _profile_centroid(profile: Profile) -> float | None:
    """Height of the resultant of a piecewise-linear pressure profile [m]."""
    f = 0.0
    m = 0.0
    for (z0, p0), (z1, p1) in zip(profile[:-1], profile[1:]):
        dz = z1 - z0
        f += 0.5 * (p0 + p1) * dz
        # moment of a trapezoid about z = 0: integral of z p(z) dz, p linear on [z0, z1]
        m += dz * (p0 * (2 * z0 + z1) + p1 * (z0 + 2 * z1)) / 6.0
    return m / f if f > 0 else None


def _truncate(profile: Profile, top: float) -> Profile:
    """The part of ``profile`` below ``z = top`` (a wall shorter than the loaded height)."""
    out: list[tuple[float, float]] = []
    for (z0, p0), (z1, p1) in zip(profile[:-1], profile[1:]):
        if not out:
            out.append((z0, p0))
        if z1 <= top:
            out.append((z1, p1))
        else:
            if z0 < top:
                p_top = p0 + (p1 - p0) * (top - z0) / (z1 - z0)
                out.append((top, p_top))
            break
    return tuple(out)


def _dedupe(profile: Sequence[tuple[float, float]]) -> Profile:
    """Drop repeated vertices (e.g. the standing-water segment when d_s = 0)."""
    out = [profile[0]]
    for z, p in profile[1:]:
        if (z, p) != out[-1]:
            out.append((z, p))
    return tuple((float(z), float(p)) for z, p in out)


def _load(
    code: str,
    name: str,
    force_per_width: float,
    width: float,
    rng: _Range,
    *,
    profile: Profile | None = None,
    centroid: float | None = None,
    note: str = "",
    inputs: Mapping[str, float] | None = None,
) -> CodeLoad:
    if profile is not None and len(profile) < 2:
        profile = None
    if centroid is None and profile is not None:
        centroid = _profile_centroid(profile)
    return CodeLoad(
        code=code,
        name=name,
        force_per_width=float(force_per_width),
        total_force=float(force_per_width) * width,
        width=width,
        pressure_profile=profile,
        centroid_height=centroid,
        note=note,
        inputs=dict(inputs or {}),
        range_warnings=tuple(rng.reasons),
    )


def _with_wall(
    closed_form: float,
    profile: Profile,
    wall_height: float | None,
    notes: list[str],
) -> tuple[float, Profile]:
    """Truncate a profile at the wall crest; the force is then the truncated integral."""
    if wall_height is None:
        return closed_form, profile
    wall_height = _check_positive("wall_height", wall_height)
    if wall_height >= profile[-1][0]:
        return closed_form, profile
    cut = _truncate(profile, wall_height)
    notes.append(
        f"pressure distribution truncated at the wall crest z = {wall_height:g} m "
        f"(it reaches z = {profile[-1][0]:g} m)"
    )
    return _profile_force(cut), cut


def _warn_standing_water(rng: _Range, bore: BoreProperties, what: str) -> None:
    if bore.d_s > 0.0:
        rng.warn(
            f"{what} is an on-land (dry-bed) formula; here d_s = {bore.d_s:g} m of standing "
            f"water: h is taken as the bore height above it, h_j = {bore.h_j:g} m"
        )


# --------------------------------------------------------------------------------------
# FEMA
# --------------------------------------------------------------------------------------


def fema_hydrostatic(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    rho_s: float = RHO_SEDIMENT_FEMA,
    wall_height: float | None = None,
) -> CodeLoad:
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


def fema_drag(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    velocity: str = "code",
    flood_depth: float | None = None,
    wall_height: float | None = None,
    pile: str | None = None,
    drag_coefficient: float | None = None,
) -> CodeLoad:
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


def asakura(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    wall_height: float | None = None,
) -> CodeLoad:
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


def okada(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    wall_height: float | None = None,
) -> CodeLoad:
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


def ocadi(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    wall_height: float | None = None,
) -> CodeLoad:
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


def cch(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    wall_height: float | None = None,
) -> CodeLoad:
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


def hiroi(
    bore: BoreProperties,
    width: float,
    rho: float = RHO_WATER,
    g: float = G,
    *,
    gamma: float | None = GAMMA_HIROI,
    coefficient: float = 1.3,
    extent: float = 1.25,
    wall_height: float | None = None,
) -> CodeLoad:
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


# --------------------------------------------------------------------------------------
# Bore extraction
# --------------------------------------------------------------------------------------

EXTRACTION_METHODS = ("max", "front", "momentum")


def extract_bore(
    time: Sequence[float] | np.ndarray,
    elevation_series: Sequence[float] | np.ndarray,
    velocity_series: Sequence[float] | np.ndarray,
    *,
    method: str = "max",
    bed_level: float = 0.0,
    wet_threshold: float | None = None,
    window: float | None = None,
    direction: Sequence[float] | None = None,
) -> BoreProperties:
    """Bore properties from an elevation gauge and a velocity probe upstream of the face.

    Inputs (all sampled at ``time`` [s], strictly increasing):

    * ``elevation_series`` [m]: the gauge's free-surface elevation above the still-water
      level (the results' ``elevation`` variable); NaN is read as "no water" (dry).
    * ``velocity_series`` [m s-1]: the probe's velocity, shape (n,) for the component
      towards the face already, or (n, k) vectors, projected on ``direction``
      (default the +x axis); NaN samples (probe dry) are ignored.
    * ``bed_level`` [m]: the bed's elevation at the gauge above the still-water level
      (negative under water, positive on dry land). The standing-water depth is
      ``d_s = max(0, -bed_level)`` and the depth ``h(t) = max(0, eta(t) - bed_level)``.

    The rule:

    1. Rise above the standing water: ``r(t) = h(t) - d_s``.
    2. Wet threshold: ``wet_threshold`` [m] if given, else 5 % of ``max r``. If ``max r``
       is not > 0 there is no bore: :class:`NoBoreError`.
    3. Impact window: from the first sample with ``r > threshold`` (``t_arrival``) to
       the last sample of that first contiguous run above the threshold, cut at
       ``t_arrival + window`` when ``window`` [s] is given. Give a ``window`` when the
       gauge stays wet past the first impact (standing water, or a reflected bore
       coming back from the face): for a gauge a distance L upstream of a reflecting
       face, about ``2 L / sqrt(g h_b)`` excludes the reflected bore.
    4. Within the window, with ``u(t)`` the velocity towards the face:

       * ``method="max"`` (default): ``h_j = max r``, ``v_j = max u`` (independent maxima,
         as the reference study reports onshore bore height and velocity);
       * ``method="front"``: ``h_j = max r``; ``v_j = max u`` on the rising limb, from
         ``t_arrival`` to the time of ``max r`` (the velocity of the bore front);
       * ``method="momentum"``: the sample of maximum momentum flux ``h(t) u(t)^2``
         (FEMA P-646's ``(h u^2)_max``); ``h_j = r`` and ``v_j = u`` there.

    ``v_j`` is never negative: a window whose flow is all away from the face gives
    ``v_j = 0`` with a :class:`BoreExtractionWarning` (check ``direction``).
    Returns a :class:`BoreProperties` with ``t_arrival``, ``t_h``, ``t_v``, ``window``
    and ``method`` filled in. Pure numpy; linear in the number of samples.
    """
    if method not in EXTRACTION_METHODS:
        raise ValueError(f"method must be one of {EXTRACTION_METHODS}, got {method!r}")
    t = np.asarray(time, dtype=float)
    eta = np.asarray(elevation_series, dtype=float)
    vel = np.asarray(velocity_series, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError("time must be a 1-D array of at least 2 samples")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("time must be finite and strictly increasing")
    if eta.shape != t.shape:
        raise ValueError(f"elevation_series has shape {eta.shape}, time {t.shape}")
    if vel.ndim == 1:
        if vel.shape != t.shape:
            raise ValueError(f"velocity_series has shape {vel.shape}, time {t.shape}")
        if direction is not None:
            raise ValueError("direction applies to vector velocities of shape (n, k)")
        u = vel
    elif vel.ndim == 2 and vel.shape[0] == t.size:
        k = vel.shape[1]
        e = np.zeros(k)
        if direction is None:
            e[0] = 1.0
        else:
            e = np.asarray(direction, dtype=float)
            if e.shape != (k,) or not np.all(np.isfinite(e)) or np.linalg.norm(e) == 0:
                raise ValueError(f"direction must be a non-zero vector of length {k}")
            e = e / np.linalg.norm(e)
        u = vel @ e
    else:
        raise ValueError(f"velocity_series must have shape (n,) or (n, k) with n = {t.size}")
    bed_level = float(bed_level)
    if not math.isfinite(bed_level):
        raise ValueError("bed_level must be finite")

    d_s = max(0.0, -bed_level)
    depth = np.where(np.isfinite(eta), np.maximum(eta - bed_level, 0.0), 0.0)
    rise = depth - d_s
    r_max = float(np.max(rise))
    if not r_max > 0.0:
        raise NoBoreError("the gauge never rises above the standing-water level: no bore")
    thr = 0.05 * r_max if wet_threshold is None else _check_finite_nonneg("wet_threshold", wet_threshold)
    wet = rise > thr
    if not np.any(wet):
        raise NoBoreError(f"the gauge never rises more than wet_threshold = {thr:g} m")
    i0 = int(np.argmax(wet))
    dry_after = np.flatnonzero(~wet[i0:])
    i1 = i0 + (int(dry_after[0]) - 1 if dry_after.size else t.size - 1 - i0)
    if window is not None:
        window = _check_positive("window", window)
        i1 = min(i1, int(np.searchsorted(t, t[i0] + window, side="right")) - 1)
    sl = slice(i0, i1 + 1)
    tw, rw, hw, uw = t[sl], rise[sl], depth[sl], u[sl]
    if not np.any(np.isfinite(uw)):
        raise ValueError("the velocity probe has no finite sample in the impact window")

    ih = int(np.argmax(rw))
    if method == "max":
        h_j = float(rw[ih])
        iv = int(np.nanargmax(uw))
        v_j = float(uw[iv])
    elif method == "front":
        h_j = float(rw[ih])
        seg = uw[: ih + 1]
        if not np.any(np.isfinite(seg)):
            raise ValueError("the velocity probe has no finite sample on the bore front")
        iv = int(np.nanargmax(seg))
        v_j = float(seg[iv])
    else:  # momentum
        flux = np.where(np.isfinite(uw), hw * np.maximum(uw, 0.0) ** 2, -np.inf)
        iv = int(np.argmax(flux))
        ih = iv
        h_j = float(rw[iv])
        v_j = float(uw[iv])
    if v_j < 0.0:
        _warn(
            f"the velocity towards the face is negative throughout the window (max {v_j:g} m/s); "
            "v_j set to 0: check the probe's direction",
            BoreExtractionWarning,
        )
        v_j = 0.0
    return BoreProperties(
        h_j=max(h_j, 0.0),
        v_j=v_j,
        d_s=d_s,
        t_arrival=float(t[i0]),
        t_h=float(tw[ih]),
        t_v=float(tw[iv]),
        window=(float(t[i0]), float(t[i1])),
        method=method,
    )
