"""What is measured on one series: the low-pass filter, the arrival, raw and filtered peaks, the
impulse and the RMS difference (tsunamicase.compare sets them side by side across runs; bench and
sweep score them). The definitions are in :mod:`tsunamicase.compare`'s docstring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

DEFAULT_CUTOFF_HZ = 20.0
DEFAULT_THRESHOLD = 0.1
DEFAULT_IMPULSE_WINDOW_S = 0.5


@dataclass
class Series:
    run: str
    kind: str
    name: str
    t: np.ndarray
    v: np.ndarray
    units: str = ""

    def valid(self) -> "Series":
        m = np.isfinite(self.t) & np.isfinite(self.v)
        o = np.argsort(self.t[m], kind="stable")
        return Series(self.run, self.kind, self.name, self.t[m][o], self.v[m][o], self.units)


@dataclass
class Settings:
    cutoff_hz: float | None = DEFAULT_CUTOFF_HZ
    threshold: float = DEFAULT_THRESHOLD
    impulse_window_s: float = DEFAULT_IMPULSE_WINDOW_S
    rms_window: tuple[float, float] | None = None
    order: int = 4


def uniform(t: np.ndarray, v: np.ndarray, dt: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The series linearly resampled to a uniform step (the median step unless given)."""
    t, v = np.asarray(t, float), np.asarray(v, float)
    if len(t) < 2:
        return t, v
    dt = dt or float(np.median(np.diff(t)))
    if dt <= 0:
        dt = (t[-1] - t[0]) / max(len(t) - 1, 1)
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    tu = t[0] + dt * np.arange(n)
    return tu, np.interp(tu, t, v)


def lowpass(t: np.ndarray, v: np.ndarray, cutoff_hz: float | None, order: int = 4
            ) -> tuple[np.ndarray, np.ndarray, bool]:
    """Zero-phase Butterworth low-pass (filtfilt) on the uniformly resampled series.

    Returns (t, filtered v, whether it was filtered): a series too short or sampled
    too coarsely for the cutoff (Nyquist <= cutoff) is returned resampled, unfiltered.
    """
    from scipy.signal import butter, filtfilt

    tu, vu = uniform(t, v)
    if cutoff_hz is None or len(tu) < 3:
        return tu, vu, False
    fs = 1.0 / (tu[1] - tu[0])
    wn = cutoff_hz / (0.5 * fs)
    if wn >= 1.0:
        return tu, vu, False
    b, a = butter(order, wn)
    padlen = 3 * max(len(a), len(b))
    if len(vu) <= padlen:
        return tu, vu, False
    return tu, filtfilt(b, a, vu), True


def first_crossing(t: np.ndarray, v: np.ndarray, level: float) -> float:
    """First time v reaches level (linear between samples); nan if never."""
    above = np.nonzero(v >= level)[0]
    if len(above) == 0:
        return math.nan
    k = int(above[0])
    if k == 0:
        return float(t[0])
    v0, v1 = v[k - 1], v[k]
    f = (level - v0) / (v1 - v0) if v1 != v0 else 0.0
    return float(t[k - 1] + f * (t[k] - t[k - 1]))


def first_sample_above(t: np.ndarray, v: np.ndarray, level: float) -> float:
    """Time of the first sample strictly above level (no interpolation); nan if none."""
    above = np.nonzero(np.asarray(v) > level)[0]
    return float(t[above[0]]) if above.size else math.nan


def moving_mean(v: np.ndarray, n: int) -> np.ndarray:
    """Centred running mean over n samples, same length (the first and last n/2 samples are averaged
    with zeros beyond the record)."""
    n = max(int(n), 1)
    return np.convolve(v, np.ones(n) / n, mode="same")


def integrate(t: np.ndarray, v: np.ndarray, a: float, b: float) -> float:
    """Trapezoidal integral of the piecewise-linear series over [a, b] (clipped to the record)."""
    if not (np.isfinite(a) and np.isfinite(b)) or len(t) < 2:
        return math.nan
    a, b = max(a, t[0]), min(b, t[-1])
    if b <= a:
        return 0.0
    inner = (t > a) & (t < b)
    tt = np.concatenate([[a], t[inner], [b]])
    vv = np.concatenate([[np.interp(a, t, v)], v[inner], [np.interp(b, t, v)]])
    return float(np.trapezoid(vv, tt))


def rms_difference(t: np.ndarray, v: np.ndarray, t_ref: np.ndarray, v_ref: np.ndarray,
                   window: tuple[float, float] | None = None) -> float:
    a = max(t[0], t_ref[0])
    b = min(t[-1], t_ref[-1])
    if window is not None:
        a, b = max(a, window[0]), min(b, window[1])
    m = (t >= a) & (t <= b)
    if b <= a or m.sum() == 0:
        return math.nan
    d = v[m] - np.interp(t[m], t_ref, v_ref)
    return float(np.sqrt(np.mean(d * d)))


def series_metrics(s: Series, level: float | None, st: Settings) -> dict:
    """Arrival, raw and filtered peak, its time and impulse of ``s``; arrival at ``level``, or with
    None at the threshold fraction of the series' own filtered peak (a series without a reference)."""
    s = s.valid()
    tf, vf, filtered = lowpass(s.t, s.v, st.cutoff_hz, st.order)
    if level is None:
        level = st.threshold * float(np.nanmax(vf)) if len(vf) else math.nan
    arrival = first_crossing(tf, vf, level)
    k = int(np.argmax(s.v)) if len(s.v) else 0
    return {"arrival_s": arrival, "peak": float(s.v[k]) if len(s.v) else math.nan,
            "t_peak_s": float(s.t[k]) if len(s.t) else math.nan,
            "peak_filtered": float(vf.max()) if len(vf) else math.nan,
            "impulse": integrate(s.t, s.v, arrival, arrival + st.impulse_window_s), "filtered": filtered}
