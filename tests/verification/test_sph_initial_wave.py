"""A solitary wave given as an initial condition (cases/solitary_initial_2d.yaml: H = 0.12 m over
h0 = 0.4 m, the paddle case's wave and resolution, started 3.5 m from the tank's start) against the
same first-order theory as the paddle: crest height at gauges 1, 2 and 3 m ahead, celerity
sqrt(g (h0 + H)) from when the front passes H/2, and the shape over the crest. Tolerances:
docs/validation/results.toml (rows solitary_initial_*), set from the measurement written beside
them; a wave started without its velocity splits in two of H/2 (-50 %)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.targets import tolerance
from tests.helpers.waves import solitary_errors

H, H0 = 0.12, 0.4


# Beyond CI's 45 minutes (issue 29): .ci/run's validation tier took 3,356 s on 2 cores with it
# (2026-12-22, 15911e3, where it passed in 236 s); TSUNAMICASE_BEYOND_CI=1 runs it. The paddle-made
# solitary wave of test_sph_waves.py, which CI runs, checks the same theory.
@pytest.mark.beyond_ci(240)
def test_initial_solitary_wave_travels_as_theory(tmp_path):
    code, ds = run_cached("solitary_initial_2d.yaml", (), str(tmp_path))
    assert code == 0
    dh, dc, prof = solitary_errors(ds, H, H0)
    # measured (h0/dp 20, coef_h 1.2, mDBC): heights +5.1 / +2.4 / -1.3 %, celerity -0.6 %, shape
    # 7.5 / 10.9 / 6.4 % of H (the paddle-made wave: +0.2 / +0.9 / -1.6 %, -1.5 %, 6.1 / 5.8 / 3.8 %)
    assert np.all(np.abs(dh) <= tolerance("solitary_initial_height")), dh
    assert abs(dc) <= tolerance("solitary_initial_celerity"), dc
    assert np.all(prof <= tolerance("solitary_initial_shape")), prof
    assert int(ds.n_outside.max()) == 0 and int(ds.n_through_walls.max()) == 0
    assert float(ds.mass.max() - ds.mass.min()) == 0.0
