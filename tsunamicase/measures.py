"""Measures computed from a run's results, shared by the verification tests and the scripts that
draw the docs' figures (so that both use one definition).

* :func:`shoreline_runup`: the run-up of a wave on a slope from the shoreline's series (the case's
  surge front, ``front_position``): its rise from the still water's shoreline as the wave finds it;
* :func:`fit_near`: a measured table's value at ``x`` by a straight line through its points within
  ``half_width`` of ``x`` (repeated laboratory runs scatter; the fit is their trend).
"""

from __future__ import annotations

import numpy as np


def shoreline_runup(front: np.ndarray, toe_elevation: np.ndarray, slope: float) -> tuple[float, float, int]:
    """(R [m], x_ref [m], index of the maximum): the shoreline's rise from x_ref to its maximum over a
    1:``slope`` beach, R = (max x_s - x_ref) / slope.

    ``front``: the shoreline x_s(t) (the furthest fluid particle along the beach); ``toe_elevation``:
    the elevation at a gauge at the beach's toe, at the same times. x_ref is the lowest shoreline
    between the crest's passage at the toe and the maximum: the still water's shoreline as the wave
    finds it (not x_s(0): a wall's still water may creep up the slope before any wave comes)."""
    xs = np.asarray(front, float)
    i_max = int(np.nanargmax(xs))
    i_toe = int(np.nanargmax(np.asarray(toe_elevation, float)[:i_max + 1]))
    x_ref = float(np.nanmin(xs[i_toe:i_max + 1]))
    return (float(xs[i_max]) - x_ref) / slope, x_ref, i_max


def fit_near(table: np.ndarray, x: float, half_width: float) -> float:
    """The straight-line fit through the rows of ``table`` (columns x, y) with |x_i - x| <= half_width,
    evaluated at x."""
    table = np.asarray(table, float)
    near = np.abs(table[:, 0] - x) <= half_width
    if near.sum() < 2:
        raise ValueError(f"fewer than two points within {half_width} of {x}")
    a, b = np.polyfit(table[near, 0], table[near, 1], 1)
    return float(a * x + b)
