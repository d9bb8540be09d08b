"""Case-level checks of the wave maker: position, depth, and whether the wave can exist."""

from __future__ import annotations

import numpy as np

from .dispersion import dispersion_k
from .waves import motion_for

SOLITARY_BREAKING = 0.78  # McCowan's limit H/h for a solitary wave


def check_wave(wave, lo, hi, dim, problems, warns, g=9.81, base_dir=None, t_end=None):
    """Check the wave maker; return its PaddleMotion (or None when it cannot be made)."""
    kind, w = wave.kind, wave.spec
    key = f"wave.{kind}"
    if lo is not None and not (lo[0] <= w.x0 <= hi[0]):
        problems.append((key + ".x0", f"paddle position {w.x0} m lies outside the tank {lo[0]}..{hi[0]} m"))
    if kind == "solitary_piston" and w.height / w.depth > SOLITARY_BREAKING:
        warns.append((key + ".height", f"H/h0 = {w.height / w.depth:.3g} exceeds {SOLITARY_BREAKING} (McCowan): "
                      "the solitary wave breaks near the paddle"))
    if kind == "regular_piston":
        k = dispersion_k(w.period, w.depth)
        L = 2 * np.pi / k
        hmax = 0.142 * L * np.tanh(k * w.depth)  # Miche's breaking limit
        if w.height > hmax:
            problems.append((key + ".height", f"H = {w.height} m exceeds the breaking limit {hmax:.3g} m "
                             f"(Miche: 0.142 L tanh(kh), L = {L:.3g} m at depth {w.depth} m): this wave cannot be "
                             "generated in that depth"))
    if kind == "irregular_piston":
        k = dispersion_k(w.tp, w.depth)
        L = 2 * np.pi / k
        hmax = 0.142 * L * np.tanh(k * w.depth)
        if w.hm0 > hmax:
            problems.append((key + ".hm0", f"Hm0 = {w.hm0} m exceeds the breaking limit {hmax:.3g} m at depth "
                             f"{w.depth} m for Tp = {w.tp} s"))
        if w.duration < 10 * w.tp:
            warns.append((key + ".duration", "shorter than 10 peak periods: the sea state is poorly sampled"))

    if any(k.startswith(key) for k, _ in problems):
        return None
    try:
        motion = motion_for(wave, g, base_dir, t_end)
    except (OSError, ValueError) as exc:
        problems.append((key + (".path" if kind == "file_piston" else ""), f"cannot make the paddle motion: {exc}"))
        return None
    if w.stroke_limit is not None and motion.stroke > w.stroke_limit:
        problems.append((key + ".stroke_limit", f"the trajectory needs a stroke of {motion.stroke:.4g} m, more than "
                         f"the limit {w.stroke_limit} m"))
    if lo is not None and w.x0 + motion.x.min() < lo[0]:
        problems.append((key + ".x0", f"the paddle would swing back to x = {w.x0 + motion.x.min():.4g} m, behind the "
                         f"tank start {lo[0]} m: move x0 forward by at least {lo[0] - w.x0 - motion.x.min():.4g} m"))
    if lo is not None and w.x0 + motion.x.max() > hi[0]:
        problems.append((key + ".x0", f"the paddle would travel to x = {w.x0 + motion.x.max():.4g} m, beyond the "
                         f"tank end {hi[0]} m"))
    return motion
