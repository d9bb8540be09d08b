"""The wall function (``kernels/wall_shear.py``): Spalding's law and the shear's scatter against numpy."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tests.helpers.sph_reference import random_cloud, ref_kernel, sorted_system
from tsunamicase_sph.kernels.wall_shear import KAPPA, B_LOG, friction_velocity, make_wall_shear, spalding_yplus

NU = 1.0e-6


def test_friction_velocity_meets_the_sublayer_and_the_log_law():
    # viscous sublayer (y+ << 5): u+ = y+, so u_tau^2 = nu U / y
    U, y = 1.0e-4, 1.0e-3
    assert friction_velocity(U, y, NU) ** 2 == pytest.approx(NU * U / y, rel=1e-4)
    # log layer (y+ >> 30): U / u_tau = ln(y+)/kappa + B within Spalding's 0.2 % there
    for U, y in [(1.0, 0.0075), (3.0, 0.02), (0.3, 0.05)]:
        ut = friction_velocity(U, y, NU)
        yp = y * ut / NU
        assert yp > 100
        assert U / ut == pytest.approx(math.log(yp) / KAPPA + B_LOG, rel=0.003)
        # and it solves Spalding's law itself to round-off
        assert spalding_yplus(U / ut) == pytest.approx(yp, rel=1e-10)
    assert friction_velocity(0.0, 0.01, NU) == 0.0


def _reference(nodes, normal, y, vw, area, vn, ks, wet, rho0, pos, rho, kind, h, dim):
    acc = np.zeros_like(pos)
    tau = np.zeros(len(nodes))
    f = kind == 0
    for k in range(len(nodes)):
        if ks[k] < wet:
            continue
        u = vn[k] - vw[k]
        ut = u - (u @ normal[k]) * normal[k]
        U = np.linalg.norm(ut)
        # u_tau from Spalding's law by scipy-free Newton on u+ (independent of the kernel's bisection)
        re = U * y[k] / NU
        up = 10.0
        for _ in range(200):
            g = up * spalding_yplus(up) - re
            dg = (spalding_yplus(up * (1 + 1e-7)) * up * (1 + 1e-7) - up * spalding_yplus(up)) / (up * 1e-7)
            up -= g / dg
        tau[k] = (U / up) ** 2
        r = np.sqrt(((pos - nodes[k]) ** 2).sum(1))
        w, _ = ref_kernel("wendland", dim, h, r)
        w = np.where(f & (r < 2 * h), w, 0.0)
        acc += (-rho0 * tau[k] * area[k] / (U * ks[k]) * w / rho)[:, None] * ut[None, :]
    return acc, tau


@pytest.mark.parametrize("dim", [2, 3])
def test_wall_shear_matches_numpy_and_transfers_the_wall_force(dim):
    dp = 0.01
    pos, vel, rho, mass, kind, L = random_cloud(dim, 300 if dim == 2 else 512, dp, seed=3)
    h = 1.2 * math.sqrt(dim) * dp
    lo, hi = np.full(dim, -0.03), np.full(dim, L + 0.03)
    grid, cl, (sp, sv, sr, sm, sk) = sorted_system(pos, h, lo, hi, None, None, vel, rho, mass, kind)
    rng = np.random.default_rng(11)
    K = 40
    nodes = rng.uniform(3 * dp, L - 2 * dp, (K, dim))  # inside the fluid, above the boundary layer
    normal = rng.normal(size=(K, dim))
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    y = rng.uniform(0.3, 1.0, K) * dp
    vw = rng.normal(0.0, 0.05, (K, dim))
    vn = rng.normal(0.0, 0.5, (K, dim))
    area = np.full(K, dp ** (dim - 1))
    # the kernel sum of the fluid at each node, as make_interpolator gives it
    f = sk == 0
    ks = np.array([(np.where(f, ref_kernel("wendland", dim, h, np.sqrt(((sp - q) ** 2).sum(1)))[0], 0.0)
                    * sm / sr).sum() for q in nodes])
    ks[:5] = 0.05  # dry: no shear
    wet, rho0 = 0.1, 1000.0
    shear = make_wall_shear(dim, "wendland", h, None, None, grid.reach)
    acc = np.zeros_like(sp)
    tau = np.full(K, np.nan)
    shear(nodes, normal, y, vw, area, vn, ks, wet, NU, rho0, sp, sr, sk, cl.cell_start, cl.cell_end, grid.lo,
          grid.inv_cell, grid.ncell, acc, tau)
    ra, rt = _reference(nodes, normal, y, vw, area, vn, ks, wet, rho0, sp, sr, sk, h, dim)
    np.testing.assert_allclose(tau, rt, rtol=1e-9)
    assert np.all(tau[:5] == 0.0) and np.all(tau[5:] > 0.0)
    np.testing.assert_allclose(acc, ra, rtol=1e-10, atol=1e-12 * np.abs(ra).max())
    assert np.all(acc[sk != 0] == 0.0)
    # the fluid's momentum changes by exactly the walls' shear force, -rho0 tau A along u_t
    u = vn - vw
    ut = u - (u * normal).sum(1)[:, None] * normal
    F = -(rho0 * rt * area / np.linalg.norm(ut, axis=1))[5:, None] * ut[5:]
    np.testing.assert_allclose((sm[:, None] * acc).sum(0), F.sum(0), rtol=1e-9, atol=1e-12 * np.abs(F).sum())
