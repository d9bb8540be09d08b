"""SPH numerics kernels against plain numpy references (brute force O(N^2), ~200 particles)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from tests.helpers.sph_reference import pair_geometry, random_cloud, ref_kernel, ref_rates, sorted_system
from tsunamicase_sph.kernels import (
    CellGrid, hydrostatic_density, make_interpolator, make_kernel, make_rates,
    make_shepard, make_tait, make_timestep, tait_B,
)

KINDS = ["wendland", "cubic"]
RNG = np.random.default_rng(12345)


# ----------------------------------------------------------------------------- references

@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [2, 3])
def test_kernel_matches_reference_and_integrates_to_one(kind, dim):
    h = 0.013
    w, f = make_kernel(kind, dim, h)
    r = np.linspace(0, 2.2 * h, 301)
    wr, dwr = ref_kernel(kind, dim, h, r)
    np.testing.assert_allclose([w(x) for x in r], wr, rtol=1e-13, atol=1e-12 * wr.max())
    fr = np.array([f(x) for x in r[1:]])
    np.testing.assert_allclose(fr * r[1:], dwr[1:], rtol=1e-12, atol=1e-9 * abs(dwr).max())
    assert np.isfinite(f(0.0))
    # f = (dW/dr)/r against a finite difference of w
    x = np.linspace(0.05 * h, 1.95 * h, 50)
    eps = 1e-7 * h
    fd = np.array([(w(t + eps) - w(t - eps)) / (2 * eps) for t in x]) / x
    np.testing.assert_allclose([f(t) for t in x], fd, rtol=1e-5, atol=1e-6 * abs(fd).max())
    # radial integral: 2 pi int W r dr (2-D), 4 pi int W r^2 dr (3-D)
    shell = (lambda t: 2 * math.pi * t) if dim == 2 else (lambda t: 4 * math.pi * t * t)
    tot = integrate.quad(lambda t: w(t) * shell(t), 0, 2 * h, points=[h], epsabs=1e-13)[0]
    assert tot == pytest.approx(1.0, abs=1e-9)


LATTICE_TOL = {1.3: 1.2e-2, 1.5: 6e-3, 2.0: 1.5e-3}


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("h_over_dp", [1.3, 1.5, 2.0])
def test_kernel_lattice_sum_and_gradient_symmetry(kind, dim, h_over_dp):
    dp = 0.01
    h = h_over_dp * dp
    w, f = make_kernel(kind, dim, h)
    k = np.arange(-5, 6)
    lat = np.stack(np.meshgrid(*([k] * dim), indexing="ij"), -1).reshape(-1, dim) * dp
    x0 = np.full(dim, 0.37 * dp)         # an off-lattice point too
    for centre in (np.zeros(dim), x0):
        rv = centre - lat
        r = np.sqrt((rv**2).sum(1))
        s = sum(w(t) for t in r) * dp**dim
        # measured: |sum - 1| <= 1.0e-2, 5.1e-3, 1.2e-3 at h/dp = 1.3, 1.5, 2.0
        assert s == pytest.approx(1.0, abs=LATTICE_TOL[h_over_dp])
    # gradient: grad_a W_ab = -grad_b W_ba, and sum over the symmetric lattice vanishes
    rv = -lat
    r = np.sqrt((rv**2).sum(1))
    g_ab = np.array([f(t) for t in r])[:, None] * rv
    g_ba = np.array([f(t) for t in r])[:, None] * (-rv)
    np.testing.assert_array_equal(g_ab, -g_ba)
    assert np.abs(g_ab.sum(0)).max() < 1e-9 * np.abs(g_ab).max()
    # the kernel-gradient moment: sum (r_b - r_a) x grad_a W V_b = identity
    mom = np.einsum("bi,bj->ij", lat, g_ab) * dp**dim
    np.testing.assert_allclose(mom, np.eye(dim), atol=3 * LATTICE_TOL[h_over_dp])  # measured <= 2.6e-2 at 1.3


def test_unknown_kernel_rejected():
    with pytest.raises(ValueError):
        make_kernel("gaussian", 2, 1.0)
    with pytest.raises(ValueError):
        make_kernel("wendland", 1, 1.0)


# ----------------------------------------------------------------------------- cells

@pytest.mark.parametrize("reach", [1, 2])
@pytest.mark.parametrize("dim,pax", [(2, None), (3, None), (2, 0), (2, 1), (3, 1), (3, 0), (3, 2)])
def test_cell_list_finds_all_the_neighbours_once(dim, pax, reach):
    rng = np.random.default_rng(7)
    h = 0.05
    lo = np.zeros(dim)
    hi = np.full(dim, 0.7)
    period = 0.7 if pax is not None else None
    n = 400 if dim == 2 else 900
    pos = rng.uniform(-0.1, 0.8, (n, dim))
    if pax is not None:
        pos[:, pax] = rng.uniform(0, period, n)
    grid = CellGrid(lo, hi, h, periodic_axis=pax, period=period, reach=reach)
    cl = grid.build(pos)
    assert sorted(cl.perm) == list(range(n))
    sp = pos[cl.perm]
    # cell_of is sorted, consistent with cell_start/end
    assert np.all(np.diff(cl.cell_of) >= 0)
    for c in np.unique(cl.cell_of):
        idx = np.nonzero(cl.cell_of == c)[0]
        assert cl.cell_start[c] == idx[0] and cl.cell_end[c] == idx[-1] + 1
    d, r2 = pair_geometry(sp, pax, period)
    near = r2 < (2 * h) ** 2
    for i in range(n):
        k = cl.slot[i]
        assert cl.occupied[k] == cl.cell_of[i]
        cand = np.concatenate([np.arange(s, e) for s, e in cl.segs[k]])
        assert len(cand) == len(set(cand)), "a candidate appears twice"
        truth = set(np.nonzero(near[i])[0])
        assert truth <= set(cand), f"missed neighbours of {i}"
    out = grid.outside(pos)
    ref = np.zeros(n, bool)
    for ax in range(dim):
        if ax != pax:
            ref |= (pos[:, ax] < 0) | (pos[:, ax] >= 0.7)
    np.testing.assert_array_equal(out, ref)


def test_cell_grid_rejects_short_period_and_wraps():
    with pytest.raises(ValueError):
        CellGrid([0, 0], [1, 1], 0.2, periodic_axis=0, period=1.0)   # 2 cells of 0.4
    g = CellGrid([0, 0], [1, 1], 0.1, periodic_axis=0, period=1.0)
    p = np.array([[-0.25, 0.5], [1.25, 0.5], [0.5, 0.5], [1.0, 0.2]])
    g.wrap(p)
    np.testing.assert_allclose(p[:, 0], [0.75, 0.25, 0.5, 0.0])


# ----------------------------------------------------------------------------- EOS

def test_tait_pressure_and_inverse():
    rho0, c0 = 1000.0, 24.0
    pressure, density, pressure_all = make_tait(rho0, c0)
    B = c0**2 * rho0 / 7
    assert tait_B(rho0, c0) == pytest.approx(B)
    rho = np.linspace(990, 1030, 41)
    out = np.empty_like(rho)
    pressure_all(rho, out)
    np.testing.assert_allclose(out, B * ((rho / rho0) ** 7 - 1), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose([density(p) for p in out], rho, rtol=1e-13)
    p5, d5, _ = make_tait(rho0, c0, gamma=5.0)
    assert p5(1010.0) == pytest.approx(c0**2 * rho0 / 5 * (1.01**5 - 1), rel=1e-12)
    depth = np.array([0.0, 0.3, 1.0])
    rh = hydrostatic_density(depth, rho0, c0, 9.81)
    np.testing.assert_allclose([pressure(x) for x in rh], rho0 * 9.81 * depth, rtol=1e-10,
                               atol=1e-9)


# ----------------------------------------------------------------------------- rates

CONFIGS = [
    dict(alpha=0.1, sps=False, diffusion=None, xsph=None),
    dict(alpha=None, sps=False, diffusion=None, xsph=None),
    dict(alpha=0.01, sps=False, diffusion="fourtakas", xsph=None),
    dict(alpha=0.05, sps=False, diffusion="molteni", xsph=0.5),
    dict(alpha=None, sps=True, diffusion="fourtakas", xsph=None),
    dict(alpha=0.1, sps=False, diffusion=None, xsph=None, visc_bound=0.0),
    dict(alpha=0.01, sps=True, diffusion="fourtakas", xsph=None, visc_bound=0.3),
    dict(alpha=0.01, sps=False, diffusion="fourtakas", xsph=None, tensile=0.2),
    dict(alpha=0.01, sps=False, diffusion="fourtakas_pair", xsph=None),
    dict(alpha=None, sps=False, diffusion=None, xsph=None, riemann=(3.0, True)),
]


# In 3-D (where the y components are compiled too) every configuration but three whose terms others
# hold (1: none of them; 4: SPS and Fourtakas, in 6; 5: a boundary factor, in 6); in 2-D the default
# one (index 2) and the one with the most terms (6) in the fast tier; the rest in the validation tier.
# Each is a compilation of its own (10-16 s on 2 cores), and the 2-D and 3-D kernels differ only in the
# components compiled.
FAST_2D = (2, 6)
VALIDATION_3D = (1, 4, 5)
RATE_CASES = [pytest.param(dim, cfg, id=f"{'-'.join(f'{k}={v}' for k, v in cfg.items())}-{dim}",
                           marks=() if (dim == 3 and i not in VALIDATION_3D) or (dim == 2 and i in FAST_2D)
                           else pytest.mark.validation)
              for i, cfg in enumerate(CONFIGS) for dim in (2, 3)]


@pytest.mark.parametrize("dim, cfg", RATE_CASES)
def test_rates_match_bruteforce(dim, cfg):
    dp = 0.01
    n = 200 if dim == 2 else 216
    pos, vel, rho, mass, kind, L = random_cloud(dim, n, dp, seed=dim)
    h = 1.2 * math.sqrt(dim) * dp if dim == 2 else 1.3 * dp
    kk = "cubic" if cfg["alpha"] == 0.05 else "wendland"
    rho0, c0, gamma = 1000.0, 15.0, 7.0
    _, _, pall = make_tait(rho0, c0, gamma)
    grid, cl, (sp, sv, sr, sm, sk) = sorted_system(pos, h, np.full(dim, -0.02),
                                                   np.full(dim, L + 0.02), None, None,
                                                   vel, rho, mass, kind)
    press = np.empty(len(sp))
    pall(sr, press)
    g = np.zeros(dim)
    g[-1] = -9.81
    rates = make_rates(dim, kk, h, rho0=rho0, c0=c0, gravity=9.81, nu=1e-3, dp=dp, delta=0.1,
                       **cfg)
    N = len(sp)
    acc = np.full((N, dim), np.nan)
    drho = np.full(N, np.nan)
    mu = np.full(N, np.nan)
    xs = np.full((N, dim), np.nan) if cfg["xsph"] else np.empty((0, dim))
    rates(sp, sv, sr, press, sm, sk, cl.slot, cl.segs, acc, drho, mu, xs)
    ra, rd, rm, rx = ref_rates(sp, sv, sr, press, sm, sk, dim=dim, kk=kk, h=h, rho0=rho0, c0=c0,
                               g=g, nu=1e-3, dp=dp, gamma=gamma, delta=0.1, **cfg)
    sa = np.abs(ra - g).max()
    np.testing.assert_allclose(acc, ra, rtol=1e-9, atol=1e-10 * sa)
    np.testing.assert_allclose(drho, rd, rtol=1e-9, atol=1e-10 * np.abs(rd).max())
    np.testing.assert_allclose(mu, rm, rtol=1e-12, atol=1e-14)
    assert np.all(acc[sk == 1] == 0.0)
    if cfg["xsph"]:
        np.testing.assert_allclose(xs, rx, rtol=1e-9, atol=1e-10 * np.abs(rx).max())


# the 3-D case in the fast tier, the 2-D one (a compilation of 16 s) in the validation tier
@pytest.mark.parametrize("dim,pax", [pytest.param(2, 0, marks=pytest.mark.validation), (3, 1)])
def test_rates_periodic_minimum_image(dim, pax):
    dp = 0.01
    n = 200 if dim == 2 else 216
    pos, vel, rho, mass, kind, L = random_cloud(dim, n, dp, seed=5)
    side = round(n ** (1 / dim))
    period = side * dp
    pos[:, pax] = np.mod(pos[:, pax], period)
    h = 1.3 * dp if dim == 2 else 0.99 * dp      # >= 3 cells of 2h along the period
    rho0, c0 = 1000.0, 15.0
    _, _, pall = make_tait(rho0, c0)
    lo = np.full(dim, -0.02)
    lo[pax] = 0.0
    grid, cl, (sp, sv, sr, sm, sk) = sorted_system(pos, h, lo, np.full(dim, L + 0.02), pax,
                                                   period, vel, rho, mass, kind)
    press = np.empty(len(sp))
    pall(sr, press)
    cfg = dict(alpha=0.1, sps=True, diffusion="fourtakas", xsph=0.3)
    rates = make_rates(dim, "wendland", h, rho0=rho0, c0=c0, gravity=9.81, nu=1e-3, dp=dp,
                       periodic_axis=pax, period=period, **cfg)
    N = len(sp)
    acc, drho, mu, xs = np.zeros((N, dim)), np.zeros(N), np.zeros(N), np.zeros((N, dim))
    rates(sp, sv, sr, press, sm, sk, cl.slot, cl.segs, acc, drho, mu, xs)
    g = np.zeros(dim)
    g[-1] = -9.81
    ra, rd, rm, rx = ref_rates(sp, sv, sr, press, sm, sk, dim=dim, kk="wendland", h=h, rho0=rho0,
                               c0=c0, g=g, nu=1e-3, dp=dp, gamma=7.0, delta=0.1, pax=pax,
                               period=period, **cfg)
    np.testing.assert_allclose(acc, ra, rtol=1e-9, atol=1e-10 * np.abs(ra - g).max())
    np.testing.assert_allclose(drho, rd, rtol=1e-9, atol=1e-10 * np.abs(rd).max())
    np.testing.assert_allclose(mu, rm, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(xs, rx, rtol=1e-9, atol=1e-10 * np.abs(rx).max())


@pytest.mark.parametrize("tensile", [None, 0.2])
def test_rates_momentum_conserved_between_fluid_particles(tensile):
    """Pressure + viscosity (+ artificial pressure) forces are pairwise antisymmetric: sum m a = M g."""
    dim, dp = 2, 0.01
    pos, vel, rho, mass, kind, L = random_cloud(dim, 200, dp, seed=3)
    kind[:] = 0
    h = 1.3 * dp
    grid, cl, (sp, sv, sr, sm, sk) = sorted_system(pos, h, [-0.02, -0.02], [L + .02, L + .02],
                                                   None, None, vel, rho, mass, kind)
    _, _, pall = make_tait(1000.0, 15.0)
    press = np.empty(len(sp))
    pall(sr, press)
    rates = make_rates(2, "wendland", h, c0=15.0, alpha=0.1, diffusion="molteni", tensile=tensile, dp=dp)
    N = len(sp)
    acc, drho, mu = np.zeros((N, 2)), np.zeros(N), np.zeros(N)
    rates(sp, sv, sr, press, sm, sk, cl.slot, cl.segs, acc, drho, mu, np.empty((0, 2)))
    tot = (sm[:, None] * acc).sum(0)
    np.testing.assert_allclose(tot, [0.0, -9.81 * sm.sum()], atol=1e-9 * np.abs(sm[:, None] * acc).sum())


def test_make_rates_rejects_bad_options():
    with pytest.raises(ValueError):
        make_rates(2, "wendland", 0.01, c0=10.0, diffusion="bogus")
    with pytest.raises(ValueError):
        make_rates(2, "wendland", 0.01, c0=10.0, sps=True)          # no dp
    with pytest.raises(ValueError):
        make_rates(2, "wendland", 0.01, c0=10.0, periodic_axis=0)   # no period
    with pytest.raises(ValueError):
        make_rates(2, "wendland", 0.01, c0=10.0, visc_bound=-1.0)
    with pytest.raises(ValueError):
        make_rates(2, "wendland", 0.01, c0=10.0, tensile=0.2)        # no dp


# ----------------------------------------------------------------------------- dt, Shepard

def test_timestep_matches_numpy():
    rng = np.random.default_rng(1)
    n = 1000
    acc = rng.normal(0, 20, (n, 2))
    mu = np.abs(rng.normal(0, 1, n))
    kind = (rng.uniform(size=n) < 0.2).astype(np.int8)
    acc[kind == 1] = 1e6      # boundary accelerations must not count
    h, c0, cfl = 0.014, 20.0, 0.2
    dt, dtf, dtcv = make_timestep(h, c0, cfl)(acc, mu, kind)
    a = np.sqrt((acc[kind == 0] ** 2).sum(1)).max()
    assert dtf == pytest.approx(math.sqrt(h / a), rel=1e-14)
    assert dtcv == pytest.approx(h / (c0 + mu.max()), rel=1e-14)
    assert dt == pytest.approx(cfl * min(dtf, dtcv), rel=1e-14)


@pytest.mark.parametrize("dim", [2, 3])
def test_shepard_matches_numpy(dim):
    dp = 0.01
    pos, vel, rho, mass, kind, L = random_cloud(dim, 200 if dim == 2 else 216, dp, seed=9)
    h = 1.3 * dp
    grid, cl, (sp, sr, sm, sk) = sorted_system(pos, h, np.full(dim, -.02), np.full(dim, L + .02),
                                               None, None, rho, mass, kind)
    out = np.empty_like(sr)
    make_shepard(dim, "wendland", h)(sp, sr, sm, sk, cl.slot, cl.segs, out)
    _, r2 = pair_geometry(sp)
    w, _ = ref_kernel("wendland", dim, h, np.sqrt(r2))
    fl = sk == 0
    w = w * fl[None, :]
    ref = (w * sm[None, :]).sum(1) / (w * (sm / sr)[None, :]).sum(1)
    np.testing.assert_allclose(out[fl], ref[fl], rtol=1e-12)
    np.testing.assert_array_equal(out[~fl], sr[~fl])


# ----------------------------------------------------------------------------- interpolation

@pytest.mark.parametrize("dim", [2, 3])
def test_point_interpolation_matches_numpy(dim):
    dp = 0.01
    pos, vel, rho, mass, kind, L = random_cloud(dim, 200 if dim == 2 else 216, dp, seed=11)
    h = 1.3 * dp
    lo, hi = np.full(dim, -.02), np.full(dim, L + .02)
    grid, cl, (sp, sv, sr, sm, sk) = sorted_system(pos, h, lo, hi, None, None, vel, rho, mass,
                                                   kind)
    press = np.random.default_rng(0).uniform(0, 1000, len(sp))
    rng = np.random.default_rng(2)
    pts = rng.uniform(-0.01, L + 0.01, (80, dim))
    pts[0] = np.full(dim, 10.0)            # far outside: dry
    sample, ksum_fn, _ = make_interpolator(dim, "wendland", h)
    P = len(pts)
    p_out, v_out, ks, solid = np.empty(P), np.empty((P, dim)), np.empty(P), np.empty(P)
    # open_min 1: DualSPHysics' plain rule (dry where S < 0.5), the boundary sum not computed
    sample(pts, sp, sv, sr, press, sm, sk, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell, grid.ncell, 0.5,
           1.0, p_out, v_out, ks, solid)
    assert np.all(solid == 0.0)
    d = pts[:, None, :] - sp[None, :, :]
    w, _ = ref_kernel("wendland", dim, h, np.sqrt((d**2).sum(-1)))
    wv = w * ((sk == 0) * sm / sr)[None, :]
    S = wv.sum(1)
    np.testing.assert_allclose(ks, S, rtol=1e-12, atol=1e-15)
    wet = S >= 0.5
    assert wet.sum() > 5 and (~wet).sum() > 3
    np.testing.assert_allclose(p_out[wet], (wv @ press)[wet] / S[wet], rtol=1e-11)
    np.testing.assert_allclose(v_out[wet], (wv @ sv)[wet] / S[wet][:, None], rtol=1e-10,
                               atol=1e-13)
    assert np.all(p_out[~wet] == 0) and np.all(v_out[~wet] == 0)
    ks2 = np.empty(P)
    ksum_fn(pts, sp, sr, sm, sk, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell, grid.ncell, ks2)
    np.testing.assert_allclose(ks2, S, rtol=1e-12, atol=1e-15)
    # the boundary particles' kernel sum (the solid share of a probe's support)
    assert (sk != 0).sum() > 10
    Sb = (w * ((sk != 0) * sm / sr)[None, :]).sum(1)
    assert (Sb > 0).sum() > 5
    # open_min 0.5: the same pass sums the boundary particles and the limit is 0.5 max(1 - Sb, 0.5)
    sample(pts, sp, sv, sr, press, sm, sk, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell, grid.ncell, 0.5,
           0.5, p_out, v_out, ks, solid)
    np.testing.assert_allclose(solid, Sb, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(ks, S, rtol=1e-12, atol=1e-15)
    wet2 = S >= 0.5 * np.maximum(1.0 - Sb, 0.5)
    assert (wet2 & ~wet).sum() > 0                     # points the plain rule reads dry turn wet
    np.testing.assert_allclose(p_out[wet2], (wv @ press)[wet2] / S[wet2], rtol=1e-11)
    assert np.all(p_out[~wet2] == 0) and np.all(v_out[~wet2] == 0)


@pytest.mark.parametrize("dim", [2, 3])
def test_elevation_of_a_still_lattice(dim):
    """Particles fill [0, W]^(dim-1) x [0, H] on a lattice at dp: the 0.5 crossing is at ~H."""
    dp = 0.02
    H = 0.30 if dim == 2 else 0.2
    W = 0.6 if dim == 2 else 0.3
    nx, nz = round(W / dp), round(H / dp)
    axes = [(np.arange(nx) + 0.5) * dp] * (dim - 1) + [(np.arange(nz) + 0.5) * dp]
    pos = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, dim)
    n = len(pos)
    rho = np.full(n, 1000.0)
    mass = np.full(n, 1000.0 * dp**dim)
    kind = np.zeros(n, np.int8)
    h = math.sqrt(dim) * dp
    grid, cl, (sp, sr, sm, sk) = sorted_system(pos, h, np.full(dim, -0.1), np.full(dim, W + .1),
                                               None, None, rho, mass, kind)
    _, _, elevation = make_interpolator(dim, "wendland", h)
    gauges = np.array([[W / 2] * (dim - 1), [W / 3] * (dim - 1), [W + 0.5] * (dim - 1)])
    z0 = np.zeros(3)
    z1 = np.array([0.5, 0.5, 0.5])
    out = np.empty(3)
    elevation(gauges, z0, z1, dp / 2, sp, sr, sm, sk, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell,
              grid.ncell, 0.5, out)
    assert out[0] == pytest.approx(H, abs=0.1 * dp)
    assert out[1] == pytest.approx(H, abs=0.1 * dp)
    assert out[2] == 0.0       # dry gauge: the bed


def test_interpolator_refuses_a_grid_with_another_reach():
    grid = CellGrid([0, 0], [1, 1], 0.05, reach=2)
    pos = np.random.default_rng(4).uniform(0, 1, (100, 2))
    cl = grid.build(pos)
    pos = pos[cl.perm]
    one, kind = np.ones(100), np.zeros(100, np.int8)
    out = np.empty(3)
    pts = np.full((3, 2), 0.5)
    _, ksum, _ = make_interpolator(2, "wendland", 0.05)
    with pytest.raises(ValueError):
        ksum(pts, pos, one, one, kind, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell,
             grid.ncell, out)
    _, ksum2, _ = make_interpolator(2, "wendland", 0.05, reach=2)
    ksum2(pts, pos, one, one, kind, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell,
          grid.ncell, out)
    assert np.all(out > 0)


def test_elevation_ignores_a_splash_above_a_dry_gap():
    """A still layer H deep and a detached blob higher up on the same line: the gauge reads the layer
    (the top of the lowest wet stretch), not the blob; with the blob alone over a dry bed it reads the
    blob's top (the lowest wet stretch is then the blob)."""
    dim, dp = 2, 0.02
    H, W = 0.2, 0.6
    layer = np.stack(np.meshgrid((np.arange(round(W / dp)) + 0.5) * dp, (np.arange(round(H / dp)) + 0.5) * dp,
                                 indexing="ij"), -1).reshape(-1, dim)
    blob = np.stack(np.meshgrid(W / 2 + (np.arange(6) - 2.5) * dp, 0.5 + (np.arange(4) + 0.5) * dp,
                                indexing="ij"), -1).reshape(-1, dim)  # z 0.5 .. 0.58, over the gauge
    h = math.sqrt(dim) * dp
    _, _, elevation = make_interpolator(dim, "wendland", h)
    reads = {}
    for name, pos in {"layer": layer, "both": np.vstack([layer, blob]), "blob": blob}.items():
        n = len(pos)
        rho, mass, kind = np.full(n, 1000.0), np.full(n, 1000.0 * dp ** dim), np.zeros(n, np.int8)
        grid, cl, (sp, sr, sm, sk) = sorted_system(pos, h, np.full(dim, -0.1), np.full(dim, 1.0), None, None,
                                                   rho, mass, kind)
        out = np.empty(1)
        elevation(np.array([[W / 2]]), np.zeros(1), np.array([0.9]), dp / 2, sp, sr, sm, sk, cl.cell_start,
                  cl.cell_end, grid.lo, grid.inv_cell, grid.ncell, 0.5, out)
        reads[name] = out[0]
    assert reads["layer"] == pytest.approx(H, abs=0.1 * dp)
    assert reads["both"] == reads["layer"]
    assert reads["blob"] == pytest.approx(0.58, abs=0.5 * dp)
