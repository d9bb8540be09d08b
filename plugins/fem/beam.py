"""2-node 3-D Timoshenko beam (exact two-node stiffness, Przemieniecki 1968) with rigid
end offsets.

Local axes: x along the beam, z the section depth direction (given by an orientation
vector), y = z x x. Node DOFs ``[u, v, w, rx, ry, rz]``; bending in x-y uses ``Iz`` and
``rz``, bending in x-z uses ``Iy`` and ``ry`` (``ry = -dw/dx`` in the Euler-Bernoulli
limit). Shear flexibility ``phi = 12 E I / (kappa G A L^2)`` matters for deep studs cut
into short elements: without it the transverse stiffness 12EI/L^3 of a 140 mm deep stud
in 25 mm elements would set a critical step several times smaller. An offset ``e`` puts
the beam axis at ``node + e`` (studs behind the sheathing mid-plane).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .shell import node_transform


@njit(cache=True)
def beam_frame(xa, xb, orient):
    d = xb - xa
    L = np.sqrt(np.sum(d * d))
    ex = d / L
    ez = orient - np.sum(orient * ex) * ex
    ez = ez / np.sqrt(np.sum(ez * ez))
    ey = np.cross(ez, ex)
    R = np.empty((3, 3))
    R[0], R[1], R[2] = ex, ey, ez
    return R, L


@njit(cache=True)
def beam_local_stiffness(L, E, G, A, Iy, Iz, J, kappa=5.0 / 6.0):
    k = np.zeros((12, 12))
    pz = 12.0 * E * Iz / (kappa * G * A * L * L) if kappa > 0 else 0.0
    py = 12.0 * E * Iy / (kappa * G * A * L * L) if kappa > 0 else 0.0
    a = E * A / L
    k[0, 0] = k[6, 6] = a
    k[0, 6] = k[6, 0] = -a
    t = G * J / L
    k[3, 3] = k[9, 9] = t
    k[3, 9] = k[9, 3] = -t
    # x-y plane (v, rz)
    q = E * Iz / (1.0 + pz)
    b1, b2, b3, b4 = 12 * q / L ** 3, 6 * q / L ** 2, (4 + pz) * q / L, (2 - pz) * q / L
    k[1, 1] = k[7, 7] = b1
    k[1, 7] = k[7, 1] = -b1
    k[1, 5] = k[5, 1] = k[1, 11] = k[11, 1] = b2
    k[7, 5] = k[5, 7] = k[7, 11] = k[11, 7] = -b2
    k[5, 5] = k[11, 11] = b3
    k[5, 11] = k[11, 5] = b4
    # x-z plane (w, ry)
    q = E * Iy / (1.0 + py)
    c1, c2, c3, c4 = 12 * q / L ** 3, 6 * q / L ** 2, (4 + py) * q / L, (2 - py) * q / L
    k[2, 2] = k[8, 8] = c1
    k[2, 8] = k[8, 2] = -c1
    k[2, 4] = k[4, 2] = k[2, 10] = k[10, 2] = -c2
    k[8, 4] = k[4, 8] = k[8, 10] = k[10, 8] = c2
    k[4, 4] = k[10, 10] = c3
    k[4, 10] = k[10, 4] = c4
    return k


@njit(cache=True)
def beam_local_recovery(L, k, E, Iy, Iz):
    """Rows: axial strain, then the curvatures (v'', w'') at end a and at end b (5, 12),
    from the end moments of the local stiffness ``k`` (M / EI)."""
    r = np.zeros((5, 12))
    r[0, 0], r[0, 6] = -1.0 / L, 1.0 / L
    r[1] = -k[5] / (E * Iz)
    r[2] = k[4] / (E * Iy)
    r[3] = k[11] / (E * Iz)
    r[4] = -k[10] / (E * Iy)
    return r


@njit(cache=True)
def beam_matrices(Xa, Xb, offsets, orient, E, G, A, Iy, Iz, J, kappa):
    """Global-frame stiffness (n, 12, 12), recovery (n, 5, 12), frames and lengths.

    Xa, Xb (n, 3) node coordinates, offsets (n, 2, 3), orient (n, 3), section arrays (n,);
    ``kappa`` the shear correction (0: Euler-Bernoulli).
    """
    n = Xa.shape[0]
    K = np.empty((n, 12, 12))
    Rc = np.empty((n, 5, 12))
    frames = np.empty((n, 3, 3))
    lengths = np.empty(n)
    for e in range(n):
        R, L = beam_frame(Xa[e] + offsets[e, 0], Xb[e] + offsets[e, 1], orient[e])
        T = node_transform(R, offsets[e], 2)
        kl = beam_local_stiffness(L, E[e], G[e], A[e], Iy[e], Iz[e], J[e], kappa)
        K[e] = T.T @ kl @ T
        Rc[e] = beam_local_recovery(L, kl, E[e], Iy[e], Iz[e]) @ T
        frames[e] = R
        lengths[e] = L
    return K, Rc, frames, lengths


def beam_lumped_mass(lengths, frames, offsets, rho, A, Iy, Iz, rot_scale):
    """Lumped mass (n, 12): m/2 per end; rotary inertia diag(Iy+Iz, Iy, Iz) rho L/2 (plus
    ``rot_scale * A L^2/12`` on the bending axes) rotated to global axes (diagonal kept),
    plus the parallel-axis terms of the offsets."""
    n = lengths.shape[0]
    m = rho * A * lengths / 2.0
    loc = np.zeros((n, 3))
    loc[:, 0] = rho * (Iy + Iz) * lengths / 2.0
    loc[:, 1] = rho * (Iy + rot_scale * A * lengths ** 2 / 12.0) * lengths / 2.0
    loc[:, 2] = rho * (Iz + rot_scale * A * lengths ** 2 / 12.0) * lengths / 2.0
    glob = np.einsum("nki,nk->ni", frames ** 2, loc)     # diag of R^T diag(loc) R
    M = np.empty((n, 2, 6))
    M[:, :, :3] = m[:, None, None]
    e2 = offsets ** 2
    M[:, :, 3:] = glob[:, None, :] + m[:, None, None] * (e2.sum(axis=2)[:, :, None] - e2)
    return M.reshape(n, 12)


def beam_stress_extremes(strains, E, cy, cz):
    """Max tensile and max compressive fibre stress (..., n) from recovery rows (..., n, 5)."""
    eps = strains[..., 0]
    bend = np.maximum(cy * np.abs(strains[..., 1]) + cz * np.abs(strains[..., 2]),
                      cy * np.abs(strains[..., 3]) + cz * np.abs(strains[..., 4]))
    return E * (eps + bend), E * (eps - bend)
