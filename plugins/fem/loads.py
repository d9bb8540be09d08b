"""Loads on shell faces: pressure fields, point loads that conserve force and moment,
face-to-face mapping of fluid probes, Froude scaling, pulses and the CCH quasi-static load.

A load point (position x, force F) inside a face element is shared among its corners
by the bilinear shape functions at the point's natural coordinates. Since the shape
functions sum to one and interpolate position exactly, the nodal forces have the
point's resultant and moment; when a point falls outside the face (clipped to the
nearest element) or off its plane, the remaining moment ``(x - x_clip) x F`` goes to
the corner rotations, so force and moment are conserved to round-off in every case.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree
from tsunamicase_design_codes.formulas import BoreProperties, cch

from .assembly import Model

Z = np.array([0.0, 0.0, 1.0])


# ---------------------------------------------------------------- face frames
@dataclass
class FaceFrame:
    """Orthonormal frame of a planar face: e1 horizontal (z x n), e2 = n x e1, n outward;
    ``anchor`` is the bottom-centre point (centre along e1, lowest along e2)."""

    n: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    anchor: np.ndarray
    extent1: tuple[float, float]
    extent2: tuple[float, float]

    @classmethod
    def from_points(cls, pts: np.ndarray, normal: np.ndarray) -> "FaceFrame":
        n = np.asarray(normal, float)
        n = n / np.linalg.norm(n)
        e1 = np.cross(Z, n)
        if np.linalg.norm(e1) < 1e-6:
            e1 = np.array([1.0, 0.0, 0.0]) - n[0] * n
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        c = pts.mean(axis=0)
        a1, a2 = (pts - c) @ e1, (pts - c) @ e2
        anchor = c + 0.5 * (a1.min() + a1.max()) * e1 + a2.min() * e2 + 0.0 * n
        anchor = anchor + ((pts - anchor) @ n).mean() * n
        b1, b2 = (pts - anchor) @ e1, (pts - anchor) @ e2
        return cls(n, e1, e2, anchor, (float(b1.min()), float(b1.max())), (float(b2.min()), float(b2.max())))

    def to_local(self, x: np.ndarray) -> np.ndarray:
        d = x - self.anchor
        return np.stack([d @ self.e1, d @ self.e2], axis=-1)

    def to_global(self, st: np.ndarray) -> np.ndarray:
        return self.anchor + st[..., :1] * self.e1 + st[..., 1:2] * self.e2


def embed3(v: np.ndarray) -> np.ndarray:
    """2-D (x, z) vectors as 3-D (x, 0, z); 3-D unchanged."""
    v = np.asarray(v, float)
    if v.shape[-1] == 3:
        return v
    out = np.zeros(v.shape[:-1] + (3,))
    out[..., 0], out[..., 2] = v[..., 0], v[..., 1]
    return out


def fe_face_frame(model: Model, face: str) -> FaceFrame:
    el = model.mesh.face_elements(face)
    if not len(el):
        raise KeyError(f"the FE model has no face '{face}' (faces: {model.mesh.faces})")
    nodes = model.mesh.nodes[np.unique(model.mesh.shells[el])]
    return FaceFrame.from_points(nodes, model.frames_s[el, 2].mean(axis=0))


# ---------------------------------------------------------------- point loads
def _natural_coords(Xe: np.ndarray, p: np.ndarray, R: np.ndarray, iters: int = 12):
    """(xi, eta) of points p (k, 3) in elements Xe (k, 4, 3) with frames R (k, 3, 3)."""
    c = Xe.mean(axis=1)
    x = np.einsum("kij,kj->ki", Xe - c[:, None], R[:, 0])
    y = np.einsum("kij,kj->ki", Xe - c[:, None], R[:, 1])
    px = np.einsum("kj,kj->k", p - c, R[:, 0])
    py = np.einsum("kj,kj->k", p - c, R[:, 1])
    xs, es = np.array([-1.0, 1, 1, -1]), np.array([-1.0, -1, 1, 1])
    xi = np.zeros(len(p))
    eta = np.zeros(len(p))
    for _ in range(iters):
        N = 0.25 * (1 + xi[:, None] * xs) * (1 + eta[:, None] * es)
        dxi = 0.25 * xs * (1 + eta[:, None] * es)
        deta = 0.25 * es * (1 + xi[:, None] * xs)
        rx, ry = (N * x).sum(1) - px, (N * y).sum(1) - py
        j00, j01 = (dxi * x).sum(1), (deta * x).sum(1)
        j10, j11 = (dxi * y).sum(1), (deta * y).sum(1)
        det = j00 * j11 - j01 * j10
        xi -= (j11 * rx - j01 * ry) / det
        eta -= (-j10 * rx + j00 * ry) / det
    return xi, eta


def map_points(model: Model, elements: np.ndarray, points: np.ndarray, forces: np.ndarray, k: int = 8):
    """Nodal forces and moments (dofs, values) equivalent to point forces on ``elements``.

    Returns one (dofs, values) pair per point; their sums conserve each point's force
    and its moment about any origin.
    """
    mesh = model.mesh
    X = mesh.nodes[mesh.shells[elements]]
    tree = cKDTree(X.mean(axis=1))
    kk = min(k, len(elements))
    _, cand = tree.query(points, k=kk)
    cand = cand.reshape(len(points), kk)
    best = np.zeros(len(points), np.int64)
    bxi = np.zeros(len(points))
    beta = np.zeros(len(points))
    bscore = np.full(len(points), np.inf)
    for j in range(kk):
        e = cand[:, j]
        xi, eta = _natural_coords(X[e], points, model.frames_s[elements[e]])
        score = np.maximum(np.abs(xi), np.abs(eta))
        better = score < bscore - 1e-12
        best[better], bxi[better], beta[better], bscore[better] = e[better], xi[better], eta[better], score[better]
    xi, eta = np.clip(bxi, -1, 1), np.clip(beta, -1, 1)
    xs, es = np.array([-1.0, 1, 1, -1]), np.array([-1.0, -1, 1, 1])
    N = 0.25 * (1 + xi[:, None] * xs) * (1 + eta[:, None] * es)           # (k, 4)
    Xb = X[best]
    xc = np.einsum("ki,kij->kj", N, Xb)
    mcorr = np.cross(points - xc, forces)                                   # (k, 3)
    conn = mesh.shells[elements[best]]
    dofs = (6 * conn[:, :, None] + np.arange(6)).reshape(len(points), 24)
    vals = np.concatenate([N[:, :, None] * forces[:, None, :], N[:, :, None] * mcorr[:, None, :]],
                          axis=2).reshape(len(points), 24)
    return dofs, vals, bscore


def resultant(dofs: np.ndarray, vals: np.ndarray, nodes: np.ndarray, origin=np.zeros(3)):
    """Total force and moment about ``origin`` of nodal loads."""
    d = dofs.ravel()
    v = vals.ravel()
    node, comp = d // 6, d % 6
    F = np.array([v[comp == a].sum() for a in range(3)])
    r = nodes[node] - origin
    M = np.zeros(3)
    for a in range(3):
        sel = comp == a
        fvec = np.zeros((sel.sum(), 3))
        fvec[:, a] = v[sel]
        M += np.cross(r[sel], fvec).sum(axis=0)
        M[a] += v[comp == 3 + a].sum()
    return F, M


# ---------------------------------------------------------------- distributed pressures
def pressure_pattern(model: Model, elements: np.ndarray, pfunc=None, order: int = 2):
    """Consistent nodal forces (dofs (k, 24), values (k, 24)) of a pressure p(x) [Pa]
    pushing against the outward normal of ``elements``; ``pfunc(x (m, 3)) -> (m,)``
    (None: 1 Pa). Gauss rule of ``order`` points per direction."""
    mesh = model.mesh
    X = mesh.nodes[mesh.shells[elements]]
    n = model.frames_s[elements, 2]
    g, w = np.polynomial.legendre.leggauss(order)
    xs, es = np.array([-1.0, 1, 1, -1]), np.array([-1.0, -1, 1, 1])
    vals = np.zeros((len(elements), 4, 6))
    for a, wa in zip(g, w):
        for b, wb in zip(g, w):
            N = 0.25 * (1 + a * xs) * (1 + b * es)
            dxi = 0.25 * xs * (1 + b * es)
            deta = 0.25 * es * (1 + a * xs)
            gx = np.einsum("i,kij->kj", dxi, X)
            ge = np.einsum("i,kij->kj", deta, X)
            dA = np.linalg.norm(np.cross(gx, ge), axis=1) * wa * wb
            xq = np.einsum("i,kij->kj", N, X)
            p = np.ones(len(elements)) if pfunc is None else np.asarray(pfunc(xq), float)
            vals[:, :, :3] -= (N[None, :, None] * (p * dA)[:, None, None]) * n[:, None, :]
    dofs = (6 * mesh.shells[elements][:, :, None] + np.arange(6)).reshape(len(elements), 24)
    return dofs, vals.reshape(len(elements), 24)


def column(dofs: np.ndarray, vals: np.ndarray):
    """Sum duplicate DOFs: one sparse column (dofs, values) of the load pattern G."""
    d, inv = np.unique(dofs.ravel(), return_inverse=True)
    v = np.bincount(inv, weights=vals.ravel(), minlength=len(d))
    keep = v != 0.0
    return d[keep], v[keep]


def cch_pressure(bore_height: float, rho: float = 1000.0, g: float = 9.81):
    """The design code's CCH (2000) surge load (``tsunamicase_design_codes``: F = 4.5 rho g h^2 per
    width, acting h above the base) as the one triangle with that resultant and height: zero at
    3 x the resultant's height, p(z) = (2F / (3 z_F)^2) (3 z_F - z) = rho g (3h - z) for 0 <= z <= 3h."""
    load = cch(BoreProperties(h_j=bore_height, v_j=0.0), 1.0, rho, g)
    top = 3.0 * load.centroid_height
    slope = 2.0 * load.force_per_width / (top * top)

    def p(z):
        return slope * np.clip(top - np.asarray(z, float), 0.0, None)
    return p


def triangular_pulse(peak: float, duration: float, rise: float = 0.0, n_after: int = 1):
    """(times, values) of a pulse rising linearly to ``peak`` [Pa] in ``rise`` [s] and
    falling to zero at ``duration`` [s]; zero after."""
    if rise <= 0.0:
        t = np.array([0.0, duration, duration * (1 + 1e-9) + 1e-12])
        v = np.array([peak, 0.0, 0.0])
    else:
        t = np.array([0.0, rise, duration, duration * (1 + 1e-9) + 1e-12])
        v = np.array([0.0, peak, 0.0, 0.0])
    return t, v


def froude(scale: float):
    """Factors (length, pressure, time, force) of Froude similarity with length ratio
    ``scale`` (prototype / model): lengths x s, pressures x s, times x sqrt(s), forces x s^3."""
    return scale, scale, np.sqrt(scale), scale ** 3
