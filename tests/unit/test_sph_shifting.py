"""Particle shifting (kernels/shifting.py): the shift against a brute-force sum of its formula, with the
free-surface ramp and the cap; a particle beside a hole moves into it; an even lattice stays put; and the
option is planned only when a case asks for it."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.plan import make_plan
from tsunamicase_sph.integrator import ParticleState
from tsunamicase_sph.kernels import CellGrid, make_kernel
from tsunamicase_sph.kernels.shifting import FREE_SURFACE_THRESHOLD, ParticleShifting


def _shifted(pos, vel, rho, mass, kind, h, dt, **kw):
    dim = pos.shape[1]
    grid = CellGrid(pos.min(axis=0) - h, pos.max(axis=0) + h, h)
    st = ParticleState(pos.copy(), vel.copy(), rho.copy(), mass.copy(), kind.copy(), extra={"id": np.arange(len(pos))})
    cl = grid.build(st.pos)
    st.reorder(cl.perm)
    ParticleShifting(dim, "wendland", h, **kw).apply(st, cl, dt)
    out = np.empty_like(pos)
    out[st.extra["id"]] = st.pos
    return out


def _brute(pos, vel, rho, mass, kind, h, dt, coefficient, threshold, max_shift):
    dim = pos.shape[1]
    _, f = make_kernel("wendland", dim, h)
    out = pos.copy()
    for a in np.flatnonzero(kind == 0):
        r_ab = pos[a] - pos
        r = np.sqrt((r_ab ** 2).sum(axis=1))
        fv = np.array([f(x) for x in r]) * mass / rho
        grad = (fv[:, None] * r_ab).sum(axis=0)
        divr = -(fv * r ** 2).sum()
        if divr < threshold:
            continue
        s = -coefficient * h * np.linalg.norm(vel[a]) * dt * (divr - threshold) / (dim - threshold) * grad
        length = np.linalg.norm(s)
        if length > max_shift:
            s *= max_shift / length
        out[a] += s
    return out


@pytest.mark.parametrize("dim", [2, 3])
def test_shift_matches_its_formula_summed_by_brute_force(dim):
    rng = np.random.default_rng(5)
    dp = 0.02
    h = math.sqrt(dim) * dp
    side = 8 if dim == 2 else 9
    axes = [np.arange(side) * dp] * dim
    pos = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, dim)
    pos += rng.uniform(-0.2, 0.2, pos.shape) * dp  # a disordered block: shifts inside, ramps at its faces
    n = len(pos)
    vel = rng.normal(size=(n, dim))
    rho = 1000.0 * (1.0 + rng.uniform(-0.01, 0.01, n))
    mass = np.full(n, 1000.0 * dp ** dim)
    kind = (rng.uniform(size=n) < 0.15).astype(np.int8)
    kw = dict(coefficient=2.0, threshold=FREE_SURFACE_THRESHOLD[dim], max_shift=1e-4)
    dt = 2e-3
    got = _shifted(pos, vel, rho, mass, kind, h, dt, **kw)
    want = _brute(pos, vel, rho, mass, kind, h, dt, **kw)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-15)
    moved = np.linalg.norm(got - pos, axis=1)
    assert np.all(moved[kind != 0] == 0.0)
    # some shifts were cut to the cap, some were not, and the block's surface has unshifted particles
    assert np.any(np.isclose(moved, 1e-4, rtol=1e-12)) and np.any((moved > 0) & (moved < 0.99e-4))
    assert np.any((kind == 0) & (moved == 0.0))


def test_a_particle_beside_a_hole_moves_into_it_and_an_even_lattice_stays():
    dp = 0.02
    h = math.sqrt(2) * dp
    ij = np.stack(np.meshgrid(np.arange(15), np.arange(15), indexing="ij"), -1).reshape(-1, 2)
    pos = ij * dp
    n = len(pos)
    vel = np.tile([1.0, 0.0], (n, 1))
    rho, mass, kind = np.full(n, 1000.0), np.full(n, 1000.0 * dp * dp), np.zeros(n, np.int8)
    kw = dict(coefficient=2.0, threshold=1.5, max_shift=0.1 * dp)
    even = _shifted(pos, vel, rho, mass, kind, h, 1e-3, **kw)
    inner = np.all((ij >= 3) & (ij <= 11), axis=1)  # full support
    assert np.abs(even - pos)[inner].max() < 1e-9 * dp
    hole = np.flatnonzero((ij[:, 0] == 7) & (ij[:, 1] == 7))[0]
    keep = np.arange(n) != hole
    p2 = pos[keep]
    got = _shifted(p2, vel[keep], rho[keep], mass[keep], kind[keep], h, 1e-3, **kw)
    right = np.flatnonzero(np.all(ij[keep] == (8, 7), axis=1))[0]
    left = np.flatnonzero(np.all(ij[keep] == (6, 7), axis=1))[0]
    assert got[right, 0] - p2[right, 0] < -1e-4 * dp  # towards the hole, to the left
    assert got[left, 0] - p2[left, 0] > 1e-4 * dp
    assert abs(got[right, 1] - p2[right, 1]) < 1e-12


def test_shifting_is_planned_only_when_asked(cases_dir):
    assert "flow.particle_shifting" not in make_plan(load_case(cases_dir / "dambreak_2d.yaml").spec).effect_names
    case = cases_dir / "dambreak_wall_2d.yaml"  # the case asks for it
    assert "flow.particle_shifting" in make_plan(load_case(case).spec).effect_names
    assert "flow.particle_shifting" not in make_plan(load_case(case, ["solver.sph.shifting=null"]).spec).effect_names
    plan = make_plan(load_case(cases_dir / "dambreak_2d.yaml", ["solver.sph.shifting={coefficient: 1.5}"]).spec)
    assert "flow.particle_shifting" in plan.effect_names
