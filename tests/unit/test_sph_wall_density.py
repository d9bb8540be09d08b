"""mDBC's boundary densities (``kernels/wall_density.py``) against a plain numpy reference."""
from __future__ import annotations

import numpy as np

from tsunamicase_sph.kernels.wall_density import make_wall_density

RHO0, C0, GAMMA, G = 1000.0, 20.0, 7.0, 9.81
B = C0 ** 2 * RHO0 / GAMMA


def _tait_inv(p):
    return RHO0 * (1.0 + p / B) ** (1.0 / GAMMA)


def _inputs(seed, n=200, m=80):
    rng = np.random.default_rng(seed)
    rho = rng.uniform(990.0, 1030.0, n)
    idx = np.sort(rng.choice(n, m, replace=False)).astype(np.int64)
    return rng, rho, idx


def test_from_ghost_matches_numpy():
    rng, rho, idx = _inputs(1)
    m = idx.shape[0]
    ghost_z = rng.choice([0.0, 0.01, 0.02], m)  # side wall (level), floor (above, 1 or 2 dp)
    p_ghost = rng.uniform(-300.0, 3000.0, m)    # some ghosts in suction: clamped at p = 0
    ks = rng.uniform(0.0, 1.0, m)
    from_ghost, _, _ = make_wall_density(RHO0, C0, GAMMA, G)
    got = rho.copy()
    from_ghost(got, idx, ghost_z, p_ghost, ks, 0.1)
    expect = rho.copy()
    p = np.maximum(p_ghost + RHO0 * G * ghost_z, 0.0)
    expect[idx] = np.where(ks < 0.1, RHO0, _tait_inv(p))
    np.testing.assert_allclose(got, expect, rtol=1e-14)
    assert (ks < 0.1).any() and (p_ghost + RHO0 * G * ghost_z < 0).any()  # both branches exercised
    untouched = np.setdiff1d(np.arange(rho.shape[0]), idx)
    assert np.array_equal(got[untouched], rho[untouched])


def test_from_linear_matches_numpy():
    rng, rho, idx = _inputs(2)
    m = idx.shape[0]
    rho_ghost = rng.uniform(990.0, 1030.0, m)
    order = rng.choice([-1, 0, 1], m).astype(np.int64)
    _, from_linear, _ = make_wall_density(RHO0, C0, GAMMA, G)
    got = rho.copy()
    from_linear(got, idx, rho_ghost, order)
    expect = rho.copy()
    expect[idx] = np.where(order < 0, RHO0, np.maximum(rho_ghost, RHO0))
    np.testing.assert_allclose(got, expect, rtol=1e-15)


def test_raise_to_own_matches_numpy():
    rng, rho, idx = _inputs(3)
    m = idx.shape[0]
    z = rng.uniform(0.0, 0.05, m)
    p_own = rng.uniform(-100.0, 3000.0, m)
    ks_own = rng.choice([0.0, 0.5, 1.0], m)
    _, _, raise_to_own = make_wall_density(RHO0, C0, GAMMA, G)
    got = rho.copy()
    raise_to_own(got, idx, z, p_own, ks_own)
    expect = rho.copy()
    p = p_own - RHO0 * G * z
    own = np.where((ks_own > 0) & (p > 0), _tait_inv(np.maximum(p, 0.0)), 0.0)
    expect[idx] = np.maximum(rho[idx], own)
    np.testing.assert_allclose(got, expect, rtol=1e-14)
    assert (got > rho).any() and (got[idx] == rho[idx]).any()  # some raised, some kept
