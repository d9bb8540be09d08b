"""First-order ghost-node density of mDBC (``kernels/ghost.py``) against a numpy reference."""
from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_reference import random_cloud, ref_kernel, sorted_system
from tsunamicase_sph.kernels.ghost import make_ghost_density, solve_small


@pytest.mark.parametrize("n", [3, 4])
def test_solve_small_matches_numpy(n):
    rng = np.random.default_rng(n)
    for _ in range(20):
        a = rng.normal(size=(n, n))
        b = rng.normal(size=n)
        x = b.copy()
        det = solve_small(a.copy(), x)
        np.testing.assert_allclose(det, np.linalg.det(a), rtol=1e-10)
        np.testing.assert_allclose(x, np.linalg.solve(a, b), rtol=1e-9, atol=1e-12)
    assert solve_small(np.zeros((n, n)), np.ones(n)) == 0.0


def _reference(pts, back, pos, rho, mass, kind, h, dim, wet_limit, det_limit):
    """Assemble and solve each ghost's system with numpy: (rho_b, grad, order, |det|)."""
    out, grads, orders, dets = [], [], [], []
    f = kind == 0
    for g, bk in zip(pts, back):
        d = g[None, :] - pos[f]
        r = np.sqrt((d ** 2).sum(1))
        w, dw = ref_kernel("wendland", dim, h, r)
        G = np.where(r[:, None] > 0, (dw / np.where(r > 0, r, 1.0))[:, None] * d, 0.0)
        V = mass[f] / rho[f]
        T = np.concatenate([w[:, None], G], 1)                    # test functions (W, grad W)
        A = np.zeros((dim + 1, dim + 1))
        A[:, 0] = (T * V[:, None]).sum(0)
        A[:, 1:] = -np.einsum("j,jr,jc->rc", V, T, d)
        b = (T * mass[f][:, None]).sum(0)
        det = np.linalg.det(A)
        dets.append(abs(det))
        if A[0, 0] < wet_limit:
            out.append(0.0), grads.append(np.zeros(dim)), orders.append(-1)
        elif abs(det) >= det_limit:
            x = np.linalg.solve(A, b)
            out.append(x[0] + bk @ x[1:]), grads.append(x[1:]), orders.append(1)
        else:
            out.append(b[0] / A[0, 0]), grads.append(np.zeros(dim)), orders.append(0)
    return np.array(out), np.array(grads), np.array(orders), np.array(dets)


@pytest.mark.parametrize("dim", [2, 3])
def test_ghost_density_matches_numpy_and_a_linear_field(dim):
    dp = 0.01
    pos, _, _, _, kind, L = random_cloud(dim, 400 if dim == 2 else 512, dp, seed=5)
    rng = np.random.default_rng(7)
    vol = dp ** dim * rng.uniform(0.9, 1.1, len(pos))
    slope = np.array([30.0, -50.0, 200.0])[-dim:]                  # kg m-4: a linear density field
    rho = 1000.0 + pos @ slope
    mass = rho * vol
    h = 1.3 * dp
    lo, hi = np.full(dim, -.03), np.full(dim, L + .03)
    grid, cl, (sp, sr, sm, sk) = sorted_system(pos, h, lo, hi, None, None, rho, mass, kind)
    # ghosts over the whole block: inside, near the free top and sides (cut supports), far outside
    pts = rng.uniform(0.0, L, (120, dim))
    pts[:20, -1] = L - rng.uniform(0.0, 1.5 * dp, 20)
    pts[0] = np.full(dim, 10.0)
    back = rng.uniform(-1.5 * dp, 0.0, (len(pts), dim))
    ghost = make_ghost_density(dim, "wendland", h)
    P = len(pts)
    ref = _reference(pts, back, sp, sr, sm, sk, h, dim, 0.1, 0.0)
    dets = np.sort(ref[3][ref[2] >= 0])
    det_limit = float(np.sqrt(dets[len(dets) // 2] * dets[len(dets) // 2 + 1]))  # both branches, no tie
    r_ref, g_ref, o_ref, _ = _reference(pts, back, sp, sr, sm, sk, h, dim, 0.1, det_limit)
    rho_out, grad_out, order = np.empty(P), np.empty((P, dim)), np.empty(P, np.int64)
    ghost(pts, back, sp, sr, sm, sk, cl.cell_start, cl.cell_end, grid.lo, grid.inv_cell, grid.ncell, 0.1,
          det_limit, rho_out, grad_out, order)
    np.testing.assert_array_equal(order, o_ref)
    assert (order == 1).sum() > 20 and (order == 0).sum() > 20 and order[0] == -1
    np.testing.assert_allclose(rho_out, r_ref, rtol=1e-11)
    np.testing.assert_allclose(grad_out, g_ref, rtol=1e-7, atol=1e-6)
    # first order is exact for a linear field, whatever the support's cut: rho at the particle
    one = order == 1
    exact = 1000.0 + (pts[one] + back[one]) @ slope
    np.testing.assert_allclose(rho_out[one], exact, rtol=1e-11)
    np.testing.assert_allclose(grad_out[one], np.broadcast_to(slope, grad_out[one].shape), rtol=1e-7)
    # the Shepard fallback is not: it misses the gradient (the test would fail if it were first order)
    zero = order == 0
    assert np.abs(rho_out[zero] - (1000.0 + (pts[zero] + back[zero]) @ slope)).max() > 0.01
