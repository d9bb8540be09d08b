"""The bore in front of a face from a simulated elevation gauge and velocity probe upstream of it."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .load import (BoreExtractionWarning, BoreProperties, NoBoreError, _check_finite_nonneg, _check_positive, _warn)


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
