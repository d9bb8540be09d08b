"""Assembly and time-integration kernels against plain numpy references."""

import numpy as np
import pytest

from tsunamicase_fem.assembly import add_element_forces, build_model, element_strains, internal_force
from tsunamicase_fem.bcs import fixed_mask, named_sets, select_nodes
from tsunamicase_fem.explicit import LoadSet, _load_vector, advance, element_eig_max, power_omega_max, rayleigh
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import grid_coords, rectangle, wall_panel

STEEL = Material.isotropic(180e9, 0.3, 7850.0)


def _plate(nx=4, ny=3, t=0.002):
    m = rectangle(0.8, 0.6, nx=nx, ny=ny, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, 0.8, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, t)}, {})
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("zmin", "fixed")], named_sets(m.nodes))
    return mod


def test_element_forces_equal_global_sparse_product():
    mod = _plate()
    u = np.random.default_rng(0).standard_normal(mod.ndof)
    assert np.allclose(internal_force(mod, u), mod.stiffness() @ u, rtol=1e-12, atol=1e-6)
    f = np.zeros(mod.ndof)
    add_element_forces(mod.Ks, mod.dofs_s, u, f)
    ref = np.zeros(mod.ndof)
    np.add.at(ref, mod.dofs_s, np.einsum("eij,ej->ei", mod.Ks, u[mod.dofs_s]))
    assert np.allclose(f, ref, rtol=1e-12, atol=1e-6)
    s = element_strains(mod.Ss, mod.dofs_s, u)
    assert np.allclose(s, np.einsum("eij,ej->ei", mod.Ss, u[mod.dofs_s]))


def test_lumped_mass_totals():
    mod = build_model(rectangle(0.8, 0.6, nx=4, ny=3), {"plate": ShellSection.single(STEEL, 0.002)}, {},
                      rot_scale=0.0)
    M = mod.mass.reshape(-1, 6)
    assert np.allclose(M[:, :3].sum(axis=0), 7850 * 0.002 * 0.48)
    assert np.isclose(M[:, 3].sum(), 7850 * 0.002 ** 3 / 12 * 0.48)


def test_load_vector_interpolates_and_holds():
    times = np.array([0.0, 1.0, 3.0])
    vals = np.array([[0.0, 1.0], [2.0, 1.0], [4.0, -1.0]])
    ls = LoadSet.from_columns(times, vals, [(np.array([0, 3]), np.array([1.0, 2.0])),
                                            (np.array([3]), np.array([10.0]))])
    for t in (-1.0, 0.0, 0.5, 1.0, 2.2, 3.0, 7.0):
        h = np.array([np.interp(t, times, vals[:, p]) for p in range(2)])
        f = np.zeros(5)
        _load_vector(t, ls.times, ls.values, ls.gptr, ls.gidx, ls.gval, f)
        assert np.allclose(f, ls.pattern(5) @ h)


def ref_central_difference(K, M, fixed, f, dt, n, alpha=0.0, beta=0.0):
    minv = np.where(fixed, 0.0, 1.0 / M)
    u = np.zeros(len(M))
    vh = 0.5 * dt * minv * f
    for _ in range(n):
        u = u + dt * vh
        a = minv * (f - K @ (u + beta * vh))
        vh = ((1 - 0.5 * alpha * dt) * vh + dt * a) / (1 + 0.5 * alpha * dt)
    return u, vh


@pytest.mark.parametrize("alpha,beta", [(0.0, 0.0), (30.0, 1e-6)])
def test_advance_matches_numpy_central_difference(alpha, beta):
    mod = _plate()
    K = mod.stiffness().toarray()
    f = np.zeros(mod.ndof)
    f[2::6] = 1.0
    f[mod.fixed] = 0.0
    ls = LoadSet.from_columns([0.0, 1.0], [[1.0], [1.0]], [(np.nonzero(f)[0], f[f != 0])])
    dt, n = 2e-6, 200
    u_ref, vh_ref = ref_central_difference(K, mod.mass, mod.fixed, f, dt, n, alpha, beta)
    minv = np.where(mod.fixed, 0.0, 1.0 / mod.mass)
    u, vh, vp, fi = np.zeros(mod.ndof), 0.5 * dt * minv * f, np.zeros(mod.ndof), np.zeros(mod.ndof)
    fe = f.copy()
    advance(n, 0.0, dt, u, vh, vp, fe, fi, 0.0, mod.Ks, mod.dofs_s, mod.Kb, mod.dofs_b, minv, alpha, beta,
            ls.times, ls.values, ls.gptr, ls.gidx, ls.gval)
    assert np.allclose(u, u_ref, rtol=1e-9, atol=1e-12 * np.abs(u_ref).max())
    assert np.allclose(vh, vh_ref, rtol=1e-9, atol=1e-12 * np.abs(vh_ref).max())


def test_element_eigenvalue_bound_and_power_iteration():
    mod = _plate()
    lam = element_eig_max(mod.Ks, mod.me_s)
    for e in (0, 5):
        s = 1 / np.sqrt(mod.me_s[e])
        assert np.isclose(lam[e], np.linalg.eigvalsh(s[:, None] * mod.Ks[e] * s[None])[-1], rtol=1e-10)
    free = mod.free
    K = mod.stiffness().toarray()[np.ix_(free, free)]
    s = 1 / np.sqrt(mod.mass[free])
    w_true = np.sqrt(np.linalg.eigvalsh(s[:, None] * K * s[None])[-1])
    w_pow = power_omega_max(mod, iters=2000, rtol=1e-12)
    assert w_pow <= w_true * (1 + 1e-9) and w_pow > 0.99 * w_true
    assert np.sqrt(lam.max()) >= w_true * (1 - 1e-9)          # Irons: the element bound is an upper bound


def test_rayleigh_coefficients():
    a, b = rayleigh(0.02, [2.0, 10.0])
    for f in (2.0, 10.0):
        w = 2 * np.pi * f
        assert np.isclose(0.5 * (a / w + b * w), 0.02)
    a, b = rayleigh(0.05, [3.0], "mass")
    assert b == 0 and np.isclose(a / (2 * 2 * np.pi * 3.0), 0.05)
    a, b = rayleigh(0.05, [3.0])
    assert np.isclose(0.5 * (a / (6 * np.pi) + b * 6 * np.pi), 0.05)


def test_grid_and_selections():
    g = grid_coords(3.58, 0.05, [0.0, 0.42, 3.36, 3.58])
    assert np.isclose(g[-1], 3.58) and np.all(np.diff(g) <= 0.05 + 1e-12) and np.any(np.isclose(g, 3.36))
    m = wall_panel(1.0, 0.8, 0.1, spacing=0.4, sheath_thickness=0.01, stud_depth=0.1, rails=[0.0, 0.8],
                   back_sheathing=True)
    assert m.n_beams > 0 and len(m.face_elements("front")) == m.n_shells // 2
    box = select_nodes(m.nodes, {"y": [0.0, 0.0]}, {})
    assert np.allclose(m.nodes[box, 1], 0.0)


def test_threaded_advance_matches_serial():
    from tsunamicase_fem.explicit import advance_threads

    mod = _plate(nx=6, ny=5)
    f = np.zeros(mod.ndof)
    f[2::6] = 1.0
    f[mod.fixed] = 0.0
    ls = LoadSet.from_columns([0.0, 1.0], [[1.0], [2.0]], [(np.nonzero(f)[0], f[f != 0])])
    minv = np.where(mod.fixed, 0.0, 1.0 / mod.mass)
    out = []
    for threaded in (False, True):
        u, vh, vp, fi = np.zeros(mod.ndof), 0.5 * 2e-6 * minv * f, np.zeros(mod.ndof), np.zeros(mod.ndof)
        args = (150, 0.0, 2e-6, u, vh, vp, f.copy(), fi, 0.0, mod.Ks, mod.dofs_s, mod.Kb, mod.dofs_b, minv, 10.0,
                0.0, ls.times, ls.values, ls.gptr, ls.gidx, ls.gval)
        if threaded:
            advance_threads(*args, np.zeros((len(mod.Ks), 24)), np.zeros((0, 12)))
        else:
            advance(*args)
        out.append(u)
    assert np.allclose(out[0], out[1], rtol=1e-12, atol=1e-14 * np.abs(out[0]).max())
