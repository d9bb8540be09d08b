"""4-node flat shell: Q4 membrane, Mindlin bending with MITC4 transverse shear, drilling.

Local node DOFs are ``[u, v, w, rx, ry, rz]``; the section rotations are
``beta_x = ry``, ``beta_y = -rx`` so that ``u(z) = u + z*beta_x``. Bending strains are
the curvatures ``[d beta_x/dx, d beta_y/dy, d beta_x/dy + d beta_y/dx]``; the transverse
shear strains are interpolated from the covariant strains at the edge mid-points
(Bathe & Dvorkin 1985), which removes shear locking without spurious modes. The
drilling rotation ``rz`` is tied to the in-plane rotation ``(dv/dx - du/dy)/2`` at the
centre by a penalty ``alpha * A66 * area`` (Hughes & Brezzi 1989), plus the same
stiffness on the nodal deviations of ``rz`` from their mean; both vanish for rigid
motions.

Each element may have rigid offsets ``e_i`` from its nodes (``u_i' = u_i + r_i x e_i``):
used for the back sheathing of sheath-stud-sheath panels. All kernels take and return
plain arrays.
"""

from __future__ import annotations

import numpy as np
from numba import njit

XI = np.array([-1.0, 1.0, 1.0, -1.0])
ETA = np.array([-1.0, -1.0, 1.0, 1.0])
G = 1.0 / np.sqrt(3.0)
GP = np.array([[-G, -G], [G, -G], [G, G], [-G, G]])


@njit(cache=True)
def shape(xi, eta):
    """Bilinear shape functions and their natural derivatives at (xi, eta)."""
    N = np.empty(4)
    dxi = np.empty(4)
    deta = np.empty(4)
    for i in range(4):
        N[i] = 0.25 * (1.0 + xi * XI[i]) * (1.0 + eta * ETA[i])
        dxi[i] = 0.25 * XI[i] * (1.0 + eta * ETA[i])
        deta[i] = 0.25 * ETA[i] * (1.0 + xi * XI[i])
    return N, dxi, deta


@njit(cache=True)
def local_frame(X):
    """Rows e1, e2, n of the element frame for corner coordinates X (4, 3)."""
    g1 = 0.5 * (X[1] + X[2] - X[0] - X[3])
    g2 = 0.5 * (X[2] + X[3] - X[0] - X[1])
    n = np.cross(g1, g2)
    n = n / np.sqrt(np.sum(n * n))
    e1 = g1 / np.sqrt(np.sum(g1 * g1))
    e2 = np.cross(n, e1)
    R = np.empty((3, 3))
    R[0], R[1], R[2] = e1, e2, n
    return R


@njit(cache=True)
def _jacobian(x, y, dxi, deta):
    j00 = np.sum(dxi * x)
    j01 = np.sum(dxi * y)
    j10 = np.sum(deta * x)
    j11 = np.sum(deta * y)
    det = j00 * j11 - j01 * j10
    inv = np.empty((2, 2))
    inv[0, 0], inv[0, 1] = j11 / det, -j01 / det
    inv[1, 0], inv[1, 1] = -j10 / det, j00 / det
    return det, inv, j00, j01, j10, j11


@njit(cache=True)
def b_membrane_bending(x, y, xi, eta):
    """B (6, 24) mapping local DOFs to [eps_xx, eps_yy, gam_xy, k_xx, k_yy, k_xy]; detJ."""
    N, dxi, deta = shape(xi, eta)
    det, inv, _, _, _, _ = _jacobian(x, y, dxi, deta)
    B = np.zeros((6, 24))
    for i in range(4):
        dx = inv[0, 0] * dxi[i] + inv[0, 1] * deta[i]
        dy = inv[1, 0] * dxi[i] + inv[1, 1] * deta[i]
        c = 6 * i
        B[0, c] = dx
        B[1, c + 1] = dy
        B[2, c] = dy
        B[2, c + 1] = dx
        B[3, c + 4] = dx
        B[4, c + 3] = -dy
        B[5, c + 4] = dy
        B[5, c + 3] = -dx
    return B, det


@njit(cache=True)
def _covariant_row(x, y, xi, eta, along_xi):
    """Covariant transverse shear strain e_xi (or e_eta) at a point as a 24-row."""
    N, dxi, deta = shape(xi, eta)
    d = dxi if along_xi else deta
    xs = np.sum(d * x)
    ys = np.sum(d * y)
    r = np.zeros(24)
    for i in range(4):
        c = 6 * i
        r[c + 2] = d[i]
        r[c + 4] = N[i] * xs
        r[c + 3] = -N[i] * ys
    return r


@njit(cache=True)
def b_shear_mitc4(x, y, xi, eta):
    """B (2, 24) of the MITC4 transverse shear strains [gam_xz, gam_yz] at (xi, eta)."""
    rA = _covariant_row(x, y, 0.0, 1.0, True)
    rC = _covariant_row(x, y, 0.0, -1.0, True)
    rB = _covariant_row(x, y, -1.0, 0.0, False)
    rD = _covariant_row(x, y, 1.0, 0.0, False)
    exi = 0.5 * (1.0 + eta) * rA + 0.5 * (1.0 - eta) * rC
    eeta = 0.5 * (1.0 + xi) * rD + 0.5 * (1.0 - xi) * rB
    N, dxi, deta = shape(xi, eta)
    det, inv, _, _, _, _ = _jacobian(x, y, dxi, deta)
    Bs = np.empty((2, 24))
    Bs[0] = inv[0, 0] * exi + inv[0, 1] * eeta
    Bs[1] = inv[1, 0] * exi + inv[1, 1] * eeta
    return Bs


@njit(cache=True)
def drilling_stiffness(x, y, kd):
    """Drilling penalty (24, 24) for penalty stiffness kd [N m rad-2]."""
    B, det = b_membrane_bending(x, y, 0.0, 0.0)
    g = np.zeros(24)
    for i in range(4):
        c = 6 * i
        g[c + 5] = 0.25
        # omega = (dv/dx - du/dy) / 2 ; B[0, c] = dN/dx, B[1, c+1] = dN/dy
        g[c + 1] -= 0.5 * B[0, c]
        g[c] += 0.5 * B[1, c + 1]
    K = kd * np.outer(g, g)
    for i in range(4):
        for j in range(4):
            K[6 * i + 5, 6 * j + 5] += kd * ((1.0 if i == j else 0.0) - 0.25)
    return K


@njit(cache=True)
def shell_local_stiffness(x, y, C, Cs, drill_alpha):
    """Element stiffness (24, 24) in the element frame; x, y local corner coordinates."""
    K = np.zeros((24, 24))
    area = 0.0
    for g in range(4):
        xi, eta = GP[g, 0], GP[g, 1]
        B, det = b_membrane_bending(x, y, xi, eta)
        Bs = b_shear_mitc4(x, y, xi, eta)
        K += (B.T @ C @ B + Bs.T @ Cs @ Bs) * det
        area += det
    K += drilling_stiffness(x, y, drill_alpha * C[2, 2] * area)
    return K


@njit(cache=True)
def skew(e):
    S = np.zeros((3, 3))
    S[0, 1], S[0, 2] = -e[2], e[1]
    S[1, 0], S[1, 2] = e[2], -e[0]
    S[2, 0], S[2, 1] = -e[1], e[0]
    return S


@njit(cache=True)
def node_transform(R, offsets, nn):
    """T (6nn, 6nn): element-frame DOFs at the offset points from global node DOFs.

    Rows: local [u v w rx ry rz] per node; u_point = u_node + r_node x e = u - [e]x r.
    """
    T = np.zeros((6 * nn, 6 * nn))
    for i in range(nn):
        c = 6 * i
        Se = skew(offsets[i])
        RS = R @ Se
        for a in range(3):
            for b in range(3):
                T[c + a, c + b] = R[a, b]
                T[c + 3 + a, c + 3 + b] = R[a, b]
                T[c + a, c + 3 + b] = -RS[a, b]
    return T


@njit(cache=True)
def local_coords(X, R):
    c = np.zeros(3)
    for i in range(4):
        c += 0.25 * X[i]
    x = np.empty(4)
    y = np.empty(4)
    for i in range(4):
        d = X[i] - c
        x[i] = np.sum(d * R[0])
        y[i] = np.sum(d * R[1])
    return x, y


@njit(cache=True)
def shell_matrices(X, offsets, C, Cs, Qtop, Qbot, ztop, zbot, drill_alpha):
    """Global-frame stiffness (n, 24, 24), stress recovery (n, 6, 24), frames, areas.

    X (n, 4, 3) node coordinates, offsets (n, 4, 3), C (n, 6, 6) ABD, Cs (n, 2, 2),
    Qtop/Qbot (n, 3, 3) surface plane-stress matrices, ztop/zbot (n,) surface heights.
    Stress rows: [sxx, syy, sxy] on the top (+normal) surface then the bottom one, in
    the element frame, at the element centre.
    """
    n = X.shape[0]
    K = np.empty((n, 24, 24))
    S = np.empty((n, 6, 24))
    frames = np.empty((n, 3, 3))
    areas = np.empty(n)
    for e in range(n):
        P = X[e] + offsets[e]
        R = local_frame(P)
        x, y = local_coords(P, R)
        Kl = shell_local_stiffness(x, y, C[e], Cs[e], drill_alpha)
        T = node_transform(R, offsets[e], 4)
        K[e] = T.T @ Kl @ T
        B, det = b_membrane_bending(x, y, 0.0, 0.0)
        Bt = B[:3] + ztop[e] * B[3:]
        Bb = B[:3] + zbot[e] * B[3:]
        Sl = np.empty((6, 24))
        Sl[:3] = Qtop[e] @ Bt
        Sl[3:] = Qbot[e] @ Bb
        S[e] = Sl @ T
        frames[e] = R
        areas[e] = 4.0 * det
    return K, S, frames, areas


def shell_lumped_mass(areas, offsets, mass_per_area, rotary_per_area, rot_scale):
    """Lumped mass (n, 24) per element: translations A m/4; rotations A/4 (I + s m A/12)
    plus the parallel-axis terms of offset nodes."""
    n = areas.shape[0]
    mn = areas * mass_per_area / 4.0
    In = areas / 4.0 * (rotary_per_area + rot_scale * mass_per_area * areas / 12.0)
    M = np.empty((n, 4, 6))
    M[:, :, :3] = mn[:, None, None]
    e2 = offsets ** 2
    M[:, :, 3:] = In[:, None, None] + mn[:, None, None] * (e2.sum(axis=2)[:, :, None] - e2)
    return M.reshape(n, 24)


@njit(cache=True)
def principal_max(sxx, syy, sxy):
    c = 0.5 * (sxx + syy)
    r = np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)
    return c + r
