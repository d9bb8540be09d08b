"""Wave-maker trajectories: Goring's solitary stroke, piston transfer, JONSWAP, replay, refusals."""

from __future__ import annotations

import numpy as np
import pytest

from tsunamicase import waves
from tsunamicase.dispersion import dispersion_k


def test_dispersion_relation():
    k = dispersion_k(7.0, 4.5)
    w = 2 * np.pi / 7.0
    assert w ** 2 == pytest.approx(9.81 * k * np.tanh(k * 4.5), rel=1e-12)


@pytest.mark.parametrize("H,h", [(0.1, 1.0), (0.3, 1.0), (0.5, 1.0)])
def test_goring_stroke_and_velocity(H, h):
    m = waves.solitary(H, h)
    # the total stroke of Goring's piston tends to sqrt(16 H h / 3) (Goring 1978, eq. 5.6) for
    # an infinitely long motion; the truncated trajectory (3.8 + H/h half-widths) reaches > 99 % of it
    S = np.sqrt(16 * H * h / 3)
    assert 0.99 * S <= m.stroke <= S
    # peak paddle velocity: c H / (h + H) at the crest
    c = np.sqrt(9.81 * (h + H))
    assert m.max_velocity == pytest.approx(c * H / (h + H), rel=1e-3)
    assert np.all(np.diff(m.x) >= 0)  # the piston only moves forward


def test_piston_transfer_shallow_limit_is_galvin():
    kh = np.array([0.01, 0.05, 0.1])
    assert np.allclose(waves.piston_transfer(kh), kh, rtol=0.01)  # H/S = kh (Galvin 1964)
    assert waves.piston_transfer(10.0) == pytest.approx(2.0, rel=1e-6)  # deep water: H/S -> 2


def test_regular_stroke_from_transfer():
    m = waves.regular(0.1, 2.0, 0.5, ramp_periods=2, duration=20.0)
    k = dispersion_k(2.0, 0.5)
    assert m.stroke == pytest.approx(0.1 / waves.piston_transfer(k * 0.5), rel=1e-3)
    assert abs(m.x[0]) < 1e-12 and abs(m.u[0]) < 1e-12  # the ramp starts from rest


def test_jonswap_paddle_reproduces_hm0_and_tp():
    hm0, tp, depth, dur = 0.1, 2.0, 0.6, 512.0
    m = waves.irregular(hm0, tp, depth, dur, seed=3, ramp=0.0)
    info = m.info
    f, a_pad = info["frequencies"], info["paddle_amplitudes"]
    # the wave implied by the paddle motion: each paddle component through the transfer function
    k = np.array([dispersion_k(1 / fi, depth) for fi in f])
    # spectrum of the paddle motion itself (FFT of the sampled record), mapped to waves
    x = m.x[:-1]
    dt = m.t[1] - m.t[0]
    X = np.fft.rfft(x) * 2 / len(x)
    fr = np.fft.rfftfreq(len(x), dt)
    amp_pad = np.abs(X)
    kk = np.array([dispersion_k(1 / fi, depth) if fi > 0 else 0.0 for fi in fr])
    wave_amp = amp_pad * np.where(fr > 0, waves.piston_transfer(kk * depth), 0.0)
    m0 = 0.5 * (wave_amp ** 2).sum()
    assert 4 * np.sqrt(m0) == pytest.approx(hm0, rel=0.05)
    df = fr[1] - fr[0]
    fpk = fr[np.argmax(wave_amp)]
    # the peak bin of a single random-phase realisation: within one bin of the spectrum's
    # component nearest fp (deterministic amplitudes, so the peak is the spectral peak)
    assert abs(fpk - 1 / tp) <= max(df, np.diff(f).max())
    assert np.allclose(a_pad * waves.piston_transfer(k * depth), info["amplitudes"])


def test_same_seed_same_motion():
    a = waves.irregular(0.1, 2.0, 0.6, 100.0, seed=7)
    b = waves.irregular(0.1, 2.0, 0.6, 100.0, seed=7)
    c = waves.irregular(0.1, 2.0, 0.6, 100.0, seed=8)
    assert np.array_equal(a.x, b.x) and not np.array_equal(a.x, c.x)


def test_replayed_file(tmp_path):
    t = np.linspace(0, 2, 201)
    np.savetxt(tmp_path / "p.txt", np.c_[t, 0.1 * t ** 2])
    m = waves.from_file(tmp_path / "p.txt")
    assert m(1.0)[0] == pytest.approx(0.1) and m(1.0)[1] == pytest.approx(0.2, rel=1e-3)
    np.savetxt(tmp_path / "bad.txt", np.c_[t[::-1], t])
    with pytest.raises(ValueError):
        waves.from_file(tmp_path / "bad.txt")
