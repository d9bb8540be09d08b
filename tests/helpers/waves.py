"""Solitary-wave measures shared by the wave verification tests."""

from __future__ import annotations

import numpy as np


def crest(t, eta):
    """Time and height of the crest: the largest sample refined by a parabola through its neighbours."""
    i = int(np.argmax(eta))
    if 0 < i < len(eta) - 1:
        a, b, c = eta[i - 1], eta[i], eta[i + 1]
        den = a - 2.0 * b + c
        off = 0.5 * (a - c) / den if den != 0.0 else 0.0
        return t[i] + off * (t[1] - t[0]), b - 0.25 * (a - c) * off
    return t[i], eta[i]


def front_time(t, eta, level):
    """First time the rising front reaches ``level`` (linear between samples)."""
    i = int(np.argmax(eta >= level))
    return float(t[i - 1] + (level - eta[i - 1]) / (eta[i] - eta[i - 1]) * (t[i] - t[i - 1]))


def solitary_errors(ds, H, h0, g=9.81):
    """(height errors at the gauges, celerity error, profile errors) of a solitary wave of height H
    over depth h0 against first-order theory; the celerity from when the front passes H/2."""
    t = ds.time.values
    x = ds.gauge_position.values[:, 0]
    c_th = np.sqrt(g * (h0 + H))
    k = np.sqrt(3.0 * H / (4.0 * h0 ** 3))
    heights, profile, tc = [], [], []  # tc: when the front passes H/2 (the flat crest's time is ill-defined)
    for j in range(len(x)):
        eta = ds.elevation.values[:, j]
        t_peak, h = crest(t, eta)
        heights.append(h)
        tc.append(front_time(t, eta, 0.5 * H))
        shape = H / np.cosh(k * c_th * (t - t_peak)) ** 2
        over = shape > 0.5 * H
        profile.append(np.abs(eta[over] - shape[over]).max() / H)
    celerity = np.polyfit(tc, x, 1)[0]
    return np.array(heights) / H - 1.0, celerity / c_th - 1.0, np.array(profile)
