"""Regular waves for 100 periods in a short flume that absorbs them: cases/regular_flume_2d.yaml (0.2 m of
water, H = 0.03 m, T = 1 s, L = 1.21 m; a damping zone over the last 2 m, plugins/sph/damping.py) at
dp = 0.04 m, the coarsest spacing that still carries the wave (5 particles a depth, 30 a wavelength).

Besides the invariants of ``tests/helpers/stability.py``, in every 10-period window from 10 s on (the
ramp's waves have been to the zone and back by then): the reflected wave under ``KR_MAX`` of the incident
one (two gauges a quarter wavelength apart, ``tsunamicase.wave_records.incident_reflected``), the incident
amplitude within ``STEADY`` of the first window's, and the mean level at G1 within ``LEVEL_DRIFT`` of the
first window's.

Measured (this 2-core machine, one thread, 515 fluid + 552 boundary particles, 107,916 steps, 201 s):
incident amplitude 6.86-7.27 mm in the nine windows (the wave leaves the paddle at 15 mm; at 5 particles
a depth the flume damps it by half before G1), reflected 0.06-0.20 mm (Kr 0.009-0.028), the level at G1
+2.81 mm in the first window and +3.01 mm in the last (0.2 mm, 0.005 dp, in 90 s), |rho/rho0 - 1| 0.0116
at most, energy excess 0.0034 M g d, the paddle's work 37.4 J/m. The breakage: no damping zone
(``solver.sph.damping=[]``), 20 periods: the end wall's reflection reads Kr 0.33-0.65 by 8-20 s.

Too long for the fast tier: 100 periods at the coarsest spacing are 108k steps, 200 s on one core
(a flume's cost per period does not shrink with its size: only with fewer particles a wavelength).
"""
from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.stability import Bounds, broken
from tsunamicase.dispersion import dispersion_k
from tsunamicase.wave_records import incident_reflected

PERIOD, DEPTH, DP = 1.0, 0.2, 0.04
GAUGES = {"G1": 1.0, "G2": 1.3}
FLUME = (f"resolution.dp={DP}", "time.end=100.0", "time.output_interval=0.02")
BOUNDS = Bounds(density=0.018, energy=0.01, height=DEPTH)  # measured 0.0116, 0.0034
KR_MAX = 0.05       # measured 0.028 at most; 0.33-0.65 without the zone
STEADY = 0.10       # incident amplitude against the first window's: measured -0.7 % to +5.2 %
LEVEL_DRIFT = 0.02  # [dp], the still-water bound of the hard-case suite: measured 0.005 dp


def flume_broken(ds, bounds=BOUNDS, window: float = 10.0 * PERIOD, start: float = 10.0) -> list[str]:
    """What broke: the invariants, then the absorption, the wave's steadiness and the level."""
    out = broken(ds, bounds)
    t = ds.time.values
    e1, e2 = (ds.elevation.sel(gauge=g).values for g in GAUGES)
    k = dispersion_k(PERIOD, DEPTH)
    first = None
    for a in np.arange(start, t[-1] - window + 1e-9, window):
        inc, ref = incident_reflected(t, e1, e2, GAUGES["G1"], GAUGES["G2"], k, PERIOD, a, a + window)
        level = float(np.nanmean(e1[(t >= a) & (t <= a + window)]))
        first = first or (inc, level)
        if ref > KR_MAX * inc:
            out.append(f"reflected wave {ref / inc:.3f} of the incident in {a:g}-{a + window:g} s, over {KR_MAX}")
        if abs(inc / first[0] - 1.0) > STEADY:
            out.append(f"incident amplitude {inc * 1e3:.2f} mm in {a:g}-{a + window:g} s, "
                       f"{inc / first[0] - 1.0:+.1%} of the first window's")
        if abs(level - first[1]) > LEVEL_DRIFT * DP:
            out.append(f"level at G1 moved {(level - first[1]) * 1e3:+.2f} mm by {a:g}-{a + window:g} s, "
                       f"over {LEVEL_DRIFT} dp")
    if first is None:
        out.append(f"the run reached {t[-1]:g} s: no {window:g}-s window after {start:g} s")
    return out


@pytest.mark.long(210)
def test_regular_waves_for_100_periods_are_absorbed(tmp_path):
    _, ds = run_cached("regular_flume_2d.yaml", FLUME, str(tmp_path))
    assert flume_broken(ds) == []


@pytest.mark.long(45)
def test_without_its_damping_zone_the_flume_fails_the_check(tmp_path):
    _, ds = run_cached("regular_flume_2d.yaml", FLUME[:1] + ("time.end=20.0", "time.output_interval=0.02",
                                                              "solver.sph.damping=[]"), str(tmp_path))
    problems = flume_broken(ds)
    assert problems and all("reflected" in p or "incident" in p or "level" in p for p in problems), problems
