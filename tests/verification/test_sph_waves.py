"""SPH piston waves against theory: a solitary wave (Goring 1978) and regular waves in constant depth.

Solitary wave (cases/solitary_flat_2d.yaml, h0 = 0.4 m, h0/dp = 20, h = 1.2 sqrt(2) dp, mDBC; the
case header says why this smoothing length): the crest height at three
gauges 1, 2 and 3 m from the paddle against the target H, the celerity against sqrt(g (h0 + H)),
and the time series over the crest against H sech^2(k c (t - t_c)), k = sqrt(3 H / (4 h0^3)).
Regular waves (the same depth and dp in a 5 m tank, Biesel piston transfer, a one-period ramp): the
mean zero-up-crossing height 0.6 m from the paddle after the ramp and before the end wall's
reflection returns, against the target. Tolerances are the
issue's (5 % height, 3 % celerity, 10 % profile; 10 % regular height); the measured values are
written beside each (docs/validation/ has the tables).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.waves import solitary_errors
from tests.helpers.targets import tolerance
from tsunamicase.wave_records import zero_crossing_waves
from tsunamicase.dispersion import dispersion_k

G = 9.81
H0 = 0.4


SOLITARY_RUNS = {0.3: (), 0.1: ("wave.solitary_piston.height=0.04", "time.end=4.6")}


# H/h0 0.1 is beyond CI's 45 minutes (issue 29): .ci/run's validation tier took 3,356 s on 2 cores with
# it (2026-12-22, 15911e3, where 0.3 passed in 341 s and 0.1 in 326 s); TSUNAMICASE_BEYOND_CI=1 runs it.
# one test per H/h0 holding all its checks: under pytest-xdist each test may land on another worker,
# and a run shared by several tests would be made once per worker
@pytest.mark.parametrize("ratio", [pytest.param(0.3, marks=pytest.mark.long(350)),
                                   pytest.param(0.1, marks=pytest.mark.beyond_ci(330))])
def test_solitary_wave(ratio, tmp_path):
    code, ds = run_cached("solitary_flat_2d.yaml", SOLITARY_RUNS[ratio], str(tmp_path))
    assert code == 0
    # the crest passed the last gauge at least 0.2 s before the run ends
    assert float(ds.time[-1] - ds.time[int(np.argmax(ds.elevation.values[:, -1]))]) >= 0.2
    dh, dc, prof = solitary_errors(ds, ratio * H0, H0)
    # measured (h0/dp = 20, coef_h 1.2, mDBC): H/h0 = 0.3: heights +0.2/+0.9/-1.6 %, celerity -1.5 %,
    #   profile 6.1/5.8/3.8 %; H/h0 = 0.1: heights +4.8/+3.5/+2.8 %, celerity -0.8 %, profile 6.1/5.1/5.9 %
    assert np.all(np.abs(dh) <= tolerance("solitary_height")), dh
    assert abs(dc) <= tolerance("solitary_celerity"), dc
    assert np.all(prof <= 0.10), prof
    # and the run stayed physical
    assert int(ds.n_outside.max()) == 0
    assert int(ds.n_through_walls.max()) == 0
    assert float(ds.mass.max() - ds.mass.min()) == 0.0
    assert float(ds.density_deviation_max.max()) < 0.03


REGULAR = dict(height=0.06, period=1.2, ramp=1.0)  # kh = 1.30 at h0 = 0.4 m, H/L = 0.031
X_WALL = 5.0  # the tank's end wall [m]
X_GAUGE = 0.7  # 0.6 m from the paddle: the first evanescent mode (k1 = 6.7 /m) has decayed to 2 % there


def regular_window(x_gauge, x0, x_wall, period, ramp, group_speed):
    """Time window at a gauge with full-height waves: after the ramp's end has arrived (plus one
    period) and before the end wall's reflection, travelling at the group speed, returns."""
    start = ramp * period + (x_gauge - x0) / group_speed + period
    end = ((x_wall - x0) + (x_wall - x_gauge)) / group_speed
    return start, end


# Beyond CI's 45 minutes (issue 29): .ci/run's validation tier took 3,356 s on 2 cores with it
# (2026-12-22, 15911e3, where it passed in 657 s); TSUNAMICASE_BEYOND_CI=1 runs it. In CI the regular
# waves of tests/stability/test_absorbing_flume.py run 100 periods, for stability, not height.
@pytest.mark.beyond_ci(660)
def test_regular_wave_height_after_ramp(tmp_path):
    w = REGULAR
    sets = (f"wave={{regular_piston: {{height: {w['height']}, period: {w['period']}, depth: {H0}, x0: 0.1, "
            f"ramp: {w['ramp']}, stroke_limit: 0.8}}}}", "time.end=7.5", f"domain.tank.max=[{X_WALL}, 0.8]",
            f"requests.elevation=[{{name: G06, x: {X_GAUGE}}}]")
    code, ds = run_cached("solitary_flat_2d.yaml", sets, str(tmp_path))
    assert code == 0
    k = dispersion_k(w["period"], H0)
    c = 2 * np.pi / w["period"] / k
    cg = 0.5 * c * (1 + 2 * k * H0 / np.sinh(2 * k * H0))
    a, b = regular_window(X_GAUGE, 0.1, X_WALL, w["period"], w["ramp"], cg)  # 2.94-8.21 s, the run ends at 7.5 s
    t = ds.time.values
    heights = np.array([wave["height"] for wave in zero_crossing_waves(t, ds.elevation.sel(gauge="G06").values, a, b)])
    assert len(heights) >= 3
    # measured (h0/dp = 20, coef_h 1.2, mDBC): 59.0/58.5/62.3 mm, mean -0.1 % (317 s single-threaded); the
    # former test, a 6 m tank, a two-period ramp and 9 s, read 59.6/59.7/60.2 mm here (-0.3 %) in 470 s
    # (with coef_h 1.0 the same run gave -15 %, and -16 % at h0/dp = 40: too few neighbours damp the wave)
    assert abs(heights.mean() / w["height"] - 1.0) <= tolerance("regular_height"), heights
