"""Time integration on plain arrays: a hydrostatic column between DBC walls, hooks, counting."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tsunamicase_sph.integrator import (
    ParticleState, Symplectic, Verlet, make_evaluator, make_integrator,
)
from tsunamicase_sph.kernels import CellGrid, hydrostatic_density, make_interpolator

G = 9.81
RHO0 = 1000.0


def tank_2d(width, height, dp, wall_height, layers=3):
    """Fluid lattice [0, width] x [0, height] (centres at (i + 1/2) dp) inside DBC walls."""
    nx, nz = round(width / dp), round(height / dp)
    x, z = np.meshgrid((np.arange(nx) + 0.5) * dp, (np.arange(nz) + 0.5) * dp, indexing="ij")
    fluid = np.c_[x.ravel(), z.ravel()]
    walls = []
    xs = (np.arange(-layers, nx + layers) + 0.5) * dp
    for k in range(layers):
        walls.append(np.c_[xs, np.full_like(xs, -(k + 0.5) * dp)])
    zs = (np.arange(0, round(wall_height / dp)) + 0.5) * dp
    for k in range(layers):
        walls.append(np.c_[np.full_like(zs, -(k + 0.5) * dp), zs])
        walls.append(np.c_[np.full_like(zs, width + (k + 0.5) * dp), zs])
    bound = np.concatenate(walls)
    pos = np.concatenate([fluid, bound])
    kind = np.r_[np.zeros(len(fluid), np.int8), np.ones(len(bound), np.int8)]
    return pos, kind


def hydrostatic_state(width, height, dp, c0):
    pos, kind = tank_2d(width, height, dp, 1.4 * height)
    n = len(pos)
    depth = np.clip(height - pos[:, 1], 0.0, None)
    rho = hydrostatic_density(depth, RHO0, c0, G)
    mass = np.full(n, RHO0 * dp * dp)
    st = ParticleState(pos, np.zeros((n, 2)), rho, mass, kind,
                       extra={"id": np.arange(n, dtype=np.int64)})
    return st


def solver(width, height, dp, *, scheme="symplectic", coef_h=1.0, alpha=0.01,
           diffusion="fourtakas", shepard_every=0, riemann=None, **kw):
    c0 = 10.0 * math.sqrt(G * height)
    h = coef_h * math.sqrt(2) * dp
    margin = 4 * dp
    grid = CellGrid([-margin, -margin], [width + margin, 1.6 * height + margin], h)
    ev = make_evaluator(grid, kernel="wendland", h=h, rho0=RHO0, c0=c0, gravity=G, alpha=alpha,
                        diffusion=diffusion, shepard=shepard_every > 0, riemann=riemann)
    integ = make_integrator(scheme, ev, h=h, c0=c0, rho0=RHO0, cfl=0.2,
                            shepard_every=shepard_every, **kw)
    return grid, ev, integ, h, c0


# Verlet's leapfrog density update (rho^{n+1} = rho^{n-1} + 2 dt D^n) amplifies the dissipative
# delta-SPH term between recouplings: with Fourtakas diffusion and recoupling every 50 steps this
# column blew up at t = 0.18 s (measured); without diffusion, or recoupling every 10 to 40, it stays
# to 0.6 s. Verlet's default (and solver.sph.verlet_steps') is every 20.
@pytest.mark.parametrize("scheme,t_end,kw", [
    ("symplectic", 0.5, dict(diffusion="fourtakas")),
    ("verlet", 0.3, dict(diffusion=None, recouple=50)),
    ("verlet", 0.3, dict(diffusion="fourtakas", recouple=10)),
    ("verlet", 0.3, dict(diffusion="fourtakas")),
    # the Riemann fluxes alone (kernels/riemann.py: no artificial viscosity, no delta-SPH)
    ("symplectic", 0.5, dict(diffusion=None, alpha=None, riemann=(3.0, True))),
])
def test_hydrostatic_column_stays_at_rest(scheme, t_end, kw):
    W, H, dp = 0.40, 0.25, 0.01          # 1,000 fluid particles
    st = hydrostatic_state(W, H, dp, 10.0 * math.sqrt(G * H))
    grid, ev, integ, h, c0 = solver(W, H, dp, scheme=scheme, shepard_every=30, **kw)
    assert (st.kind == 0).sum() == 1000
    ids0 = st.extra["id"].copy()
    pos0 = st.pos.copy()
    steps = 0
    while st.t < t_end:
        dt = integ.step(st)
        steps += 1
        assert dt > 0
    assert ev.evaluations == integ.evaluations_per_step * steps
    assert ev.particle_evaluations == ev.evaluations * st.n
    for a in (st.pos, st.vel, st.rho):
        assert np.all(np.isfinite(a))
    fl = st.kind == 0
    # boundary particles did not move (and are still attached to their ids after reordering)
    b = ~fl
    np.testing.assert_array_equal(st.pos[b], pos0[st.extra["id"][b]])
    assert sorted(st.extra["id"]) == sorted(ids0)
    # nothing left the tank, velocities stay small compared with sqrt(g H) = 1.57 m/s
    assert st.pos[fl, 0].min() > 0 and st.pos[fl, 0].max() < W and st.pos[fl, 1].min() > 0
    vmax = np.abs(st.vel[fl]).max()
    assert vmax < 0.1 * math.sqrt(G * H), vmax
    # bottom pressure ~ rho g H (loose: DBC walls, 0.5 s only, no time averaging)
    sample, _, _ = make_interpolator(2, "wendland", h)
    cl, press = ev.refresh(st)               # fresh cells + pressure at the final state
    zp = np.array([0.05, 0.10, 0.15])
    pts = np.c_[np.full(3, W / 2), zp]
    p, v, ks = np.empty(3), np.empty((3, 2)), np.empty(3)
    sample(pts, st.pos, st.vel, st.rho, press, st.mass, st.kind, cl.cell_start, cl.cell_end,
           grid.lo, grid.inv_cell, grid.ncell, 0.5, 1.0, p, v, ks, np.empty(3))
    ref = RHO0 * G * (H - zp)
    np.testing.assert_allclose(p, ref, rtol=0.06)
    bottom = press[fl & (st.pos[:, 1] < dp)].mean()
    assert bottom == pytest.approx(RHO0 * G * (H - dp / 2), rel=0.06)


def test_moving_boundary_hook_and_fixed_dt():
    W, H, dp = 0.2, 0.1, 0.01
    st = hydrostatic_state(W, H, dp, 10.0 * math.sqrt(G * H))
    calls = []

    def move(t, state):
        calls.append(t)
        paddle = (state.kind == 1) & (state.pos[:, 0] < 0)
        state.vel[paddle, 0] = 0.01
        state.pos[paddle, 0] = -(np.round(-state.pos[paddle, 0] / dp - 0.5) + 0.5) * dp + 0.01 * t

    grid, ev, integ, h, c0 = solver(W, H, dp, move_boundary=move, dt_fixed=1e-4)
    for _ in range(5):
        assert integ.step(st) == 1e-4
    assert np.allclose(calls, np.repeat(np.arange(1, 6) * 1e-4, 2) - np.tile([5e-5, 0], 5))
    paddle = (st.kind == 1) & (st.pos[:, 0] < 0)
    assert np.allclose(st.vel[paddle, 0], 0.01)
    assert st.step == 5 and st.t == pytest.approx(5e-4)


def test_symplectic_dt_follows_dualsphysics_rule():
    """dt of step n+1 = min(dt_pred, dt_corr) of step n; first step: its predictor's."""
    W, H, dp = 0.2, 0.1, 0.01
    st = hydrostatic_state(W, H, dp, 10.0 * math.sqrt(G * H))
    grid, ev, integ, h, c0 = solver(W, H, dp)
    assert isinstance(integ, Symplectic)
    dt1 = integ.step(st)
    assert dt1 <= 0.2 * h / c0 + 1e-15
    nxt = st.dt
    assert integ.step(st) == nxt


def test_verlet_default_recoupling_is_the_case_default():
    # the integrator's own default and solver.sph.verlet_steps' are one number (20, see above)
    from tsunamicase_sph.options import SPHOptions
    grid, ev, integ, h, c0 = solver(0.2, 0.1, 0.01, scheme="verlet")
    assert integ.recouple == SPHOptions().verlet_steps == 20


def test_verlet_recouples():
    W, H, dp = 0.2, 0.1, 0.01
    st = hydrostatic_state(W, H, dp, 10.0 * math.sqrt(G * H))
    grid, ev, integ, h, c0 = solver(W, H, dp, scheme="verlet", recouple=3)
    assert isinstance(integ, Verlet) and integ.recouple == 3
    for _ in range(7):
        integ.step(st)
    assert np.all(np.isfinite(st.rho)) and "_ver_vel_prev" in st.extra


def test_make_integrator_rejects_unknown():
    grid = CellGrid([0, 0], [1, 1], 0.014)
    ev = make_evaluator(grid, h=0.014, c0=10.0)
    with pytest.raises(ValueError):
        make_integrator("rk4", ev, h=0.014, c0=10.0)


def test_periodic_still_layer_stays_at_rest():
    """A still water layer over a DBC bed, periodic along x: positions wrap, nothing moves."""
    L, H, dp = 0.2, 0.1, 0.01
    nx, nz = round(L / dp), round(H / dp)
    x, z = np.meshgrid((np.arange(nx) + 0.5) * dp, (np.arange(nz) + 0.5) * dp, indexing="ij")
    xb, zb = np.meshgrid((np.arange(nx) + 0.5) * dp, -(np.arange(3) + 0.5) * dp, indexing="ij")
    pos = np.r_[np.c_[x.ravel(), z.ravel()], np.c_[xb.ravel(), zb.ravel()]]
    kind = np.r_[np.zeros(x.size, np.int8), np.ones(xb.size, np.int8)]
    c0 = 10.0 * math.sqrt(G * H)
    rho = hydrostatic_density(np.clip(H - pos[:, 1], 0, None), RHO0, c0, G)
    st = ParticleState(pos, np.zeros_like(pos), rho, np.full(len(pos), RHO0 * dp * dp), kind,
                       extra={"id": np.arange(len(pos))})
    x0 = pos[:, 0].copy()
    h = math.sqrt(2) * dp
    grid = CellGrid([0.0, -4 * dp], [L, 2 * H], h, periodic_axis=0, period=L)
    ev = make_evaluator(grid, h=h, c0=c0, gravity=G, alpha=0.01)
    integ = make_integrator("symplectic", ev, h=h, c0=c0)
    u = 0.3
    st.vel[kind == 0, 0] = u               # a uniform drift: must wrap around, not pile up
    for _ in range(300):
        integ.step(st)
    fl = st.kind == 0
    assert np.all(np.isfinite(st.pos)) and st.pos[:, 0].min() >= 0 and st.pos[:, 0].max() < L
    assert st.t * u > 0.1 * L
    wrapped = st.pos[fl, 0] < x0[st.extra["id"][fl]] - L / 2
    assert wrapped.sum() > 0.05 * fl.sum()
    assert np.abs(st.vel[fl, 0] - u).max() < 0.1 * u
    assert np.abs(st.vel[fl, 1]).max() < 0.05 * u
    # the layer keeps its thickness: no particle escaped upward or through the bed
    assert st.pos[fl, 1].min() > 0 and st.pos[fl, 1].max() < H + dp
