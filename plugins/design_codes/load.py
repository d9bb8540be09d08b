"""What every design-code formula shares: the bore at the face (:class:`BoreProperties`), the load it
returns (:class:`CodeLoad`), the warnings and the small helpers (input checks, pressure profiles).

All inputs and outputs are SI: metres, seconds, kg m-3, m s-2, pascals, newtons per metre of
loaded width and newtons.
"""

from __future__ import annotations

import math
import sys
import warnings
from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np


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
    """warnings.warn, attributed to the first caller outside this package."""
    frame = sys._getframe(0)
    level = 1
    while frame is not None and frame.f_globals.get("__name__", "").startswith(__package__ + "."):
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
