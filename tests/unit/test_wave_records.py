"""Zero up-crossing analysis of wave records against a synthetic record of known waves."""

import numpy as np
import pytest

from tsunamicase.wave_records import zero_crossing_waves


def test_zero_crossing_waves():
    t = np.linspace(0, 10, 2001)
    eta = 0.3 * np.sin(2 * np.pi * t / 2.0) + 0.05 * np.cos(4 * np.pi * t / 2.0)
    waves = zero_crossing_waves(t, eta, 1.0, 9.0, mean=0.0)
    assert len(waves) == 3
    for w in waves:
        assert w["period"] == pytest.approx(2.0, abs=1e-3)
        assert w["height"] == pytest.approx(eta.max() - eta.min(), rel=1e-3)


def test_zero_crossing_about_given_mean_and_window():
    # a record offset by a set-up of 0.1: about the window mean the waves are found; about zero none
    t = np.linspace(0, 10, 2001)
    eta = 0.1 + 0.05 * np.sin(2 * np.pi * t + 0.3)  # up-crossings at n - 0.048, n = 1..10
    assert len(zero_crossing_waves(t, eta, 0.0, 10.0)) == 9
    assert zero_crossing_waves(t, eta, 0.0, 10.0, mean=0.0) == []
    # too short a window: no wave
    assert zero_crossing_waves(t, eta, 2.0, 2.004) == []
