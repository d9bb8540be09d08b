"""Zero up-crossing analysis of wave records against a synthetic record of known waves."""

import numpy as np
import pytest

from tsunamicase.wave_records import incident_reflected, zero_crossing_waves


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


@pytest.mark.parametrize("a_r", [0.0, 0.013, 0.04])
@pytest.mark.parametrize("dx", [0.19, 0.35])
def test_incident_and_reflected_waves_from_two_gauges(a_r, dx):
    # a partial standing wave of known parts, with noise and a set-up: the two-gauge split recovers them
    k, period, a_i = 8.25, 0.8, 0.02
    w = 2 * np.pi / period
    t = np.arange(0.0, 16.0, 0.01)
    rng = np.random.default_rng(1)

    def eta(x):
        return (0.004 + a_i * np.cos(w * t - k * x + 0.4) + a_r * np.cos(w * t + k * x - 1.1)
                + 0.001 * rng.standard_normal(t.size))

    got_i, got_r = incident_reflected(t, eta(0.6), eta(0.6 + dx), 0.6, 0.6 + dx, k, period, 0.0, 16.0)
    assert got_i == pytest.approx(a_i, abs=2e-4)
    assert got_r == pytest.approx(a_r, abs=2e-4)


def test_two_gauges_half_a_wavelength_apart_are_refused():
    t = np.linspace(0, 8, 801)
    with pytest.raises(ValueError, match="multiple of pi"):
        incident_reflected(t, np.sin(t), np.sin(t), 0.0, np.pi / 8.25, 8.25, 0.8, 0.0, 8.0)
