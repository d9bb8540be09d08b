"""mDBC's ``mdbc_own_pressure`` floor (``boundary.GhostDensityEvaluator``) against a numpy reference.

With the floor on, every boundary particle b within h of the wall surface (half its ghost offset) with
fluid neighbours gets
rho_b = max(rho_b(ghost), Tait^-1(p_b)), p_b = sum_f (p_f + rho0 g z_f) V_f W_bf / sum_f V_f W_bf - rho0 g z_b,
where rho_b(ghost) is what the ghost node gives without it (zeroth or first order); particles with no
fluid neighbour keep it.
"""
from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_reference import random_cloud, ref_kernel
from tsunamicase_sph.boundaries.ghost_evaluator import GhostDensityEvaluator
from tsunamicase_sph.integrator import ParticleState, make_evaluator
from tsunamicase_sph.kernels.cells import CellGrid

RHO0, C0, G, GAMMA = 1000.0, 20.0, 9.81, 7.0
B = C0 ** 2 * RHO0 / GAMMA


def _state(dim, seed):
    dp = 0.01
    pos, vel, rho, mass, kind, L = random_cloud(dim, 400 if dim == 2 else 512, dp, seed=seed)
    rng = np.random.default_rng(seed + 1)
    # a pressure spot in the fluid next to the floor: some fluid pushes harder than the ghosts see
    centre = pos.mean(0)
    centre[-1] = 2.5 * dp
    spot = np.exp(-(((pos - centre) / (3 * dp)) ** 2).sum(1))
    rho = np.where(kind == 0, rho * (1 + 0.05 * spot * rng.uniform(0.5, 1.5, len(pos))), rho)
    ghost = np.zeros_like(pos)
    # mirrored well above the boundary layer (so the ghosts miss the spot), half of them within h of the wall
    ghost[:, -1] = np.where(kind != 0, 2 * (1.5 * dp - pos[:, -1]) + rng.choice([1.0, 3.0], len(pos)) * dp, 0.0)
    st = ParticleState(pos.copy(), vel, rho, mass, kind, extra={"id": np.arange(len(pos)), "ghost": ghost})
    return st, dp, L


def _evaluator(dim, dp, L, own, order):
    h = 1.3 * dp
    grid = CellGrid(np.full(dim, -0.05), np.full(dim, L + 0.05), h)
    base = make_evaluator(grid, h=h, rho0=RHO0, c0=C0, gravity=G, dp=dp)
    return GhostDensityEvaluator(base, dim=dim, kernel="wendland", h=h, rho0=RHO0, c0=C0, g=G, order=order,
                                 dp=dp, own_pressure=own), h


def _by_id(st, name):
    out = np.empty_like(getattr(st, name))
    out[st.extra["id"]] = getattr(st, name)
    return out


@pytest.mark.parametrize("order", [0, 1])
@pytest.mark.parametrize("dim", [2, 3])
def test_own_pressure_floor_matches_numpy(dim, order):
    results = {}
    for own in (False, True):
        st, dp, L = _state(dim, seed=3)
        ev, h = _evaluator(dim, dp, L, own, order)
        ev.neighbours(st)
        results[own] = _by_id(st, "rho")
    st, dp, L = _state(dim, seed=3)
    pos, rho, mass, kind = st.pos, st.rho, st.mass, st.kind
    f = kind == 0
    press = B * ((rho / RHO0) ** GAMMA - 1)
    expect = results[False].copy()
    raised = 0
    near = np.abs(st.extra["ghost"][:, -1]) < 2 * h  # the particles within h of the wall surface
    assert 0 < near[~f].sum() < (~f).sum()
    for b in np.flatnonzero(~f & near):
        r = np.sqrt(((pos[f] - pos[b]) ** 2).sum(1))
        w, _ = ref_kernel("wendland", dim, h, r)
        vw = mass[f] / rho[f] * w
        if vw.sum() <= 0:
            continue
        p = (vw * (press[f] + RHO0 * G * pos[f, -1])).sum() / vw.sum() - RHO0 * G * pos[b, -1]
        if p > 0:
            r_own = RHO0 * (1 + p / B) ** (1 / GAMMA)
            if r_own > expect[b]:
                expect[b] = r_own
                raised += 1
    assert raised >= 3  # the test exercises the floor (raised: 4 and 3 in 2-D, 17 and 13 in 3-D, order 0 and 1)
    np.testing.assert_allclose(results[True], expect, rtol=1e-12)
    np.testing.assert_array_equal(results[True][f], results[False][f])  # fluid untouched
