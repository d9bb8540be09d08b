"""MITC4 shell kernels against a plain numpy reference and against patch tests."""

import numpy as np
import pytest

from tsunamicase_fem import shell
from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.bcs import fixed_mask, named_sets
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import rectangle
from tsunamicase_fem.modal import static

STEEL = Material.isotropic(200e9, 0.3, 7850.0)


# ---------------------------------------------------------------- numpy reference
def ref_local_stiffness(x, y, C, Cs, alpha):
    """Textbook MITC4 (Bathe & Dvorkin 1985) written with explicit shape-function matrices."""
    xs, es = np.array([-1.0, 1, 1, -1]), np.array([-1.0, -1, 1, 1])

    def N(a, b):
        return 0.25 * (1 + a * xs) * (1 + b * es)

    def dN(a, b):
        return np.vstack([0.25 * xs * (1 + b * es), 0.25 * es * (1 + a * xs)])   # (2, 4) d/dxi, d/deta

    def jac(a, b):
        return dN(a, b) @ np.c_[x, y]                                          # rows: d(x,y)/dxi, d(x,y)/deta

    def bmb(a, b):
        d = np.linalg.solve(jac(a, b), dN(a, b))                               # (2, 4) d/dx, d/dy
        B = np.zeros((6, 24))
        for i in range(4):
            u, v, rx, ry = 6 * i, 6 * i + 1, 6 * i + 3, 6 * i + 4
            B[0, u], B[1, v], B[2, u], B[2, v] = d[0, i], d[1, i], d[1, i], d[0, i]
            B[3, ry], B[4, rx], B[5, ry], B[5, rx] = d[0, i], -d[1, i], d[1, i], -d[0, i]
        return B

    def gamma_cov(a, b):
        """Covariant shear strains (e_xi, e_eta) at (a, b) of the displacement-based field."""
        J = jac(a, b)
        dn = dN(a, b)
        G = np.zeros((2, 24))
        for i in range(4):
            for k in range(2):
                G[k, 6 * i + 2] = dn[k, i]
                G[k, 6 * i + 4] = N(a, b)[i] * J[k, 0]       # beta_x = ry
                G[k, 6 * i + 3] = -N(a, b)[i] * J[k, 1]      # beta_y = -rx
        return G

    def bs(a, b):
        e_xi = 0.5 * (1 + b) * gamma_cov(0, 1)[0] + 0.5 * (1 - b) * gamma_cov(0, -1)[0]
        e_eta = 0.5 * (1 + a) * gamma_cov(1, 0)[1] + 0.5 * (1 - a) * gamma_cov(-1, 0)[1]
        return np.linalg.solve(jac(a, b), np.vstack([e_xi, e_eta]))

    g = 1 / np.sqrt(3)
    K = np.zeros((24, 24))
    area = 0.0
    for a in (-g, g):
        for b in (-g, g):
            dj = np.linalg.det(jac(a, b))
            B, S = bmb(a, b), bs(a, b)
            K += (B.T @ C @ B + S.T @ Cs @ S) * dj
            area += dj
    d = np.linalg.solve(jac(0, 0), dN(0, 0))
    gvec = np.zeros(24)
    P = np.eye(4) - 0.25
    for i in range(4):
        gvec[6 * i + 5] = 0.25
        gvec[6 * i + 1] -= 0.5 * d[0, i]
        gvec[6 * i] += 0.5 * d[1, i]
    kd = alpha * C[2, 2] * area
    K += kd * np.outer(gvec, gvec)
    rz = np.arange(4) * 6 + 5
    K[np.ix_(rz, rz)] += kd * P
    return K


def _section(t=0.01, offset=0.0):
    sec = ShellSection.single(STEEL, t, offset)
    C, Cs = sec.matrices(np.zeros(1))
    return C[0], Cs[0]


@pytest.mark.parametrize("offset", [0.0, 0.004])
def test_local_stiffness_matches_numpy_reference(offset):
    x = np.array([-0.52, 0.47, 0.6, -0.4])
    y = np.array([-0.45, -0.5, 0.41, 0.55])
    C, Cs = _section(0.02, offset)
    K = shell.shell_local_stiffness(x, y, C, Cs, 1e-3)
    Kr = ref_local_stiffness(x, y, C, Cs, 1e-3)
    assert np.allclose(K, Kr, rtol=1e-12, atol=1e-12 * np.abs(Kr).max())
    assert np.allclose(K, K.T, atol=1e-9 * np.abs(K).max())


def _global_element(X, t=0.01):
    C, Cs = _section(t)
    Q = np.broadcast_to(C[:3, :3] / t, (1, 3, 3)).copy()
    K, S, R, A = shell.shell_matrices(X[None], np.zeros((1, 4, 3)), C[None], Cs[None], Q, Q,
                                      np.array([t / 2]), np.array([-t / 2]), 1e-3)
    return K[0], S[0], R[0]


def _rigid_modes(X):
    """Six rigid-body motions of the element's nodes (24, 6)."""
    V = np.zeros((24, 6))
    c = X.mean(axis=0)
    for i in range(4):
        r = X[i] - c
        for a in range(3):
            V[6 * i + a, a] = 1.0
            w = np.zeros(3)
            w[a] = 1.0
            V[6 * i:6 * i + 3, 3 + a] = np.cross(w, r)
            V[6 * i + 3 + a, 3 + a] = 1.0
    return V


def test_rigid_body_modes_and_rank_of_a_skewed_element_in_3d():
    rot = np.linalg.qr(np.random.default_rng(1).standard_normal((3, 3)))[0]
    X = np.array([[0.0, 0, 0], [1.1, 0.1, 0], [1.0, 0.9, 0], [-0.1, 1.2, 0]]) @ rot.T + [3.0, -1.0, 2.0]
    K, _, _ = _global_element(X)
    f = K @ _rigid_modes(X)
    assert np.abs(f).max() <= 1e-9 * np.abs(K).max()
    ev = np.linalg.eigvalsh(K)
    assert np.sum(ev < 1e-9 * ev.max()) == 6          # exactly the 6 rigid modes: no spurious mechanism


def test_membrane_patch_test_on_distorted_mesh():
    """Constant strain: an imposed linear displacement field gives exact uniform stresses."""
    m = rectangle(1.0, 1.0, nx=3, ny=3, e1=(1, 0, 0), e2=(0, 1, 0))
    rng = np.random.default_rng(3)
    inner = (m.nodes[:, 0] > 0) & (m.nodes[:, 0] < 1) & (m.nodes[:, 1] > 0) & (m.nodes[:, 1] < 1)
    m.nodes[inner, :2] += rng.uniform(-0.08, 0.08, (inner.sum(), 2))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, 0.01)}, {})
    ex, ey, gxy = 1e-4, -2e-4, 3e-4
    bnd = np.nonzero(~inner)[0]
    u = np.zeros(mod.ndof)
    x, y = m.nodes[:, 0], m.nodes[:, 1]
    u[0::6] = ex * x + 0.5 * gxy * y
    u[1::6] = ey * y + 0.5 * gxy * x
    u[5::6] = 0.0                         # in-plane rotation of the field is zero
    # solve for the interior nodes with the boundary prescribed
    fixed = np.zeros(mod.ndof, bool)
    fixed[(6 * bnd[:, None] + np.arange(6)).ravel()] = True
    fixed[2::6] = fixed[3::6] = fixed[4::6] = True
    mod.fixed = fixed
    K = mod.stiffness()
    free = mod.free
    u[free] = 0.0
    rhs = -(K @ u)[free]
    import scipy.sparse.linalg as spla

    u[free] = spla.spsolve(K[free][:, free].tocsc(), rhs)
    Q = ShellSection.single(STEEL, 0.01).surface_q(np.zeros(1))[0][0]
    sig = Q @ np.array([ex, ey, gxy])
    s = np.einsum("eij,ej->ei", mod.Ss, u[mod.dofs_s])
    # element axes differ on a distorted mesh: rotate the exact stress into each element's axes
    for e in range(len(s)):
        c, sn = mod.frames_s[e, 0, 0], mod.frames_s[e, 0, 1]
        Rm = np.array([[c, sn], [-sn, c]])
        S = Rm @ np.array([[sig[0], sig[2]], [sig[2], sig[1]]]) @ Rm.T
        assert np.allclose(s[e, :3], [S[0, 0], S[1, 1], S[0, 1]], rtol=1e-8, atol=1e-8 * np.abs(sig).max())


@pytest.mark.parametrize("t", [1e-3, 1e-5])
def test_thin_cantilever_is_free_of_shear_locking(t):
    """Span/thickness up to 1e5, 8 x 1 elements, nu = 0: the tip deflection is the exact
    value of linear elements with consistent shear, PL^3/3EI (1 - 1/(4 n^2)), to 1e-3
    (a locking element would be stiffer by orders of magnitude)."""
    mat = Material.isotropic(200e9, 0.0, 7850.0)
    L, b, P, n = 1.0, 0.1, 1e-3, 8
    m = rectangle(L, b, nx=n, ny=1, e1=(1, 0, 0), e2=(0, 1, 0))
    mod = build_model(m, {"plate": ShellSection.single(mat, t)}, {})
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("xmin", "fixed")], named_sets(m.nodes))
    f = np.zeros(mod.ndof)
    tip = np.nonzero(np.isclose(m.nodes[:, 0], L))[0]
    f[6 * tip + 2] = P / len(tip)
    w = static(mod, f)[6 * tip + 2].mean()
    ref = P * L ** 3 / (3 * mat.E * b * t ** 3 / 12)
    assert abs(w / ref - (1 - 1 / (4 * n * n))) < 1e-3


def test_stress_recovery_of_pure_bending():
    """A uniform moment on a cantilever strip: surface stresses +-6M/(b t^2) (exact for MITC4)."""
    L, b, t, M = 1.0, 0.2, 0.01, 10.0
    m = rectangle(L, b, nx=4, ny=2, e1=(1, 0, 0), e2=(0, 1, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, t)}, {})
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("xmin", "fixed")], named_sets(m.nodes))
    tip = np.nonzero(np.isclose(m.nodes[:, 0], L))[0]
    f = np.zeros(mod.ndof)
    ends = np.isclose(m.nodes[tip, 1], 0) | np.isclose(m.nodes[tip, 1], b)
    share = np.where(ends, 0.5, 1.0)
    f[6 * tip + 4] = -M * share / share.sum()     # moment about y: bends the strip towards +z
    u = static(mod, f)
    s = np.einsum("eij,ej->ei", mod.Ss, u[mod.dofs_s])
    expect = 6 * M / (b * t ** 2)
    assert np.allclose(np.abs(s[:, 0]), expect, rtol=0.02)
    assert np.allclose(s[:, 0], -s[:, 3], rtol=1e-9)       # top and bottom opposite


def test_offsets_transform_matches_moved_element():
    """An element with rigid offsets e is stiff like the moved element tied by rigid links."""
    X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    e = np.array([0.0, 0.0, -0.1])
    C, Cs = _section()
    Q = np.broadcast_to(C[:3, :3] / 0.01, (1, 3, 3)).copy()
    z = np.array([0.005])
    Ko, *_ = shell.shell_matrices(X[None], np.broadcast_to(e, (1, 4, 3)).copy(), C[None], Cs[None], Q, Q, z, -z, 1e-3)
    Km, *_ = shell.shell_matrices((X + e)[None], np.zeros((1, 4, 3)), C[None], Cs[None], Q, Q, z, -z, 1e-3)
    T = np.zeros((24, 24))
    for i in range(4):
        T[6 * i:6 * i + 6, 6 * i:6 * i + 6] = np.eye(6)
        T[6 * i:6 * i + 3, 6 * i + 3:6 * i + 6] = -np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    assert np.allclose(Ko[0], T.T @ Km[0] @ T, rtol=1e-10, atol=1e-10 * np.abs(Km).max())
