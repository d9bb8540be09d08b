"""From a mesh and its sections to element matrices, a lumped mass and sparse K.

The :class:`Model` keeps the element stiffness matrices in global axes (so the time
loop computes ``f_int = sum_e K_e u_e`` element by element without a global
matrix), their DOF maps, the lumped mass vector and the stress recovery matrices.
Node DOFs are ``6 * node + [ux, uy, uz, rx, ry, rz]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from numba import njit

from .beam import beam_lumped_mass, beam_matrices
from .materials import BeamSection, ShellSection
from .mesh import Mesh
from .shell import shell_lumped_mass, shell_matrices


@dataclass
class Model:
    mesh: Mesh
    ndof: int
    Ks: np.ndarray            # (ns, 24, 24)
    dofs_s: np.ndarray        # (ns, 24)
    Ss: np.ndarray            # (ns, 6, 24) surface stresses at the centre
    frames_s: np.ndarray      # (ns, 3, 3)
    areas: np.ndarray         # (ns,)
    Kb: np.ndarray            # (nb, 12, 12)
    dofs_b: np.ndarray        # (nb, 12)
    Rb: np.ndarray            # (nb, 5, 12) axial strain and end curvatures
    lengths: np.ndarray       # (nb,)
    beam_E: np.ndarray
    beam_cy: np.ndarray
    beam_cz: np.ndarray
    mass: np.ndarray          # (ndof,) lumped
    me_s: np.ndarray          # (ns, 24) element lumped masses (for the critical step)
    me_b: np.ndarray          # (nb, 12)
    fixed: np.ndarray = field(default=None)   # (ndof,) bool
    char_length: np.ndarray = field(default=None)  # (ns,) smallest side of each shell
    rot_scale: float = 1.0

    @property
    def n_elements(self) -> int:
        return len(self.Ks) + len(self.Kb)

    @property
    def free(self) -> np.ndarray:
        return np.nonzero(~self.fixed)[0]

    def stiffness(self) -> sp.csr_matrix:
        """Global stiffness (ndof x ndof), assembled once (modal and static analyses)."""
        rows, cols, vals = [], [], []
        for K, d in ((self.Ks, self.dofs_s), (self.Kb, self.dofs_b)):
            if len(K):
                n = d.shape[1]
                rows.append(np.repeat(d, n, axis=1).ravel())
                cols.append(np.tile(d, (1, n)).ravel())
                vals.append(K.ravel())
        if not rows:
            return sp.csr_matrix((self.ndof, self.ndof))
        A = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                          shape=(self.ndof, self.ndof)).tocsr()
        A.sum_duplicates()
        return A

    def with_mass(self, rot_scale: float) -> "Model":
        """A copy with rotary inertia scaled by ``rot_scale`` (0: physical)."""
        import copy

        m = copy.copy(self)
        m.me_s, m.me_b, m.mass = _masses(self, rot_scale)
        m.rot_scale = rot_scale
        return m


def element_dofs(conn: np.ndarray) -> np.ndarray:
    return (6 * conn[:, :, None] + np.arange(6)).reshape(len(conn), 6 * conn.shape[1]).astype(np.int64)


def shell_frames(X: np.ndarray) -> np.ndarray:
    g1 = 0.5 * (X[:, 1] + X[:, 2] - X[:, 0] - X[:, 3])
    g2 = 0.5 * (X[:, 2] + X[:, 3] - X[:, 0] - X[:, 1])
    n = np.cross(g1, g2)
    n /= np.linalg.norm(n, axis=1)[:, None]
    e1 = g1 / np.linalg.norm(g1, axis=1)[:, None]
    return np.stack([e1, np.cross(n, e1), n], axis=1)


def build_model(mesh: Mesh, shell_sections: dict[str, ShellSection], beam_sections: dict[str, BeamSection],
                drill_alpha: float = 1e-3, rot_scale: float = 1.0, beam_shear: float = 5.0 / 6.0) -> Model:
    """Element matrices for every shell and beam of ``mesh``; sections by name.

    ``beam_shear`` is the beams' shear correction factor (0: Euler-Bernoulli beams)."""
    nn = mesh.n_nodes
    ns, nb = mesh.n_shells, mesh.n_beams
    X = mesh.nodes[mesh.shells] + mesh.shell_offsets if ns else np.zeros((0, 4, 3))
    frames = shell_frames(X) if ns else np.zeros((0, 3, 3))
    C = np.zeros((ns, 6, 6))
    Cs = np.zeros((ns, 2, 2))
    Qt = np.zeros((ns, 3, 3))
    Qb = np.zeros((ns, 3, 3))
    zt = np.zeros(ns)
    zb = np.zeros(ns)
    for k, name in enumerate(mesh.sections):
        sel = np.nonzero(mesh.shell_section == k)[0]
        if not len(sel):
            continue
        if name not in shell_sections:
            raise KeyError(f"no shell section named '{name}' (have {sorted(shell_sections)})")
        sec = shell_sections[name]
        d = np.array([L.material.direction for L in sec.layers[:1]][0], float)
        ang = np.arctan2(frames[sel] [:, 1] @ d, frames[sel][:, 0] @ d)
        C[sel], Cs[sel] = sec.matrices(ang)
        Qt[sel], Qb[sel] = sec.surface_q(ang)
        zt[sel], zb[sel] = sec.z_top, sec.z_bottom
    Ks, Ss, fr, areas = shell_matrices(X, mesh.shell_offsets, C, Cs, Qt, Qb, zt, zb, float(drill_alpha)) \
        if ns else (np.zeros((0, 24, 24)), np.zeros((0, 6, 24)), frames, np.zeros(0))
    bsec = [None] * nb
    for k, name in enumerate(mesh.sections):
        sel = np.nonzero(mesh.beam_section == k)[0]
        if len(sel) and name not in beam_sections:
            raise KeyError(f"no beam section named '{name}' (have {sorted(beam_sections)})")
        for i in sel:
            bsec[i] = beam_sections[name]
    arr = lambda f: np.array([f(b) for b in bsec], float)  # noqa: E731
    E = arr(lambda b: b.material.E1)
    Gm = arr(lambda b: b.material.G12)
    if nb:
        Kb, Rb, bfr, lengths = beam_matrices(mesh.nodes[mesh.beams[:, 0]], mesh.nodes[mesh.beams[:, 1]],
                                             mesh.beam_offsets, mesh.beam_orient, E, Gm, arr(lambda b: b.A),
                                             arr(lambda b: b.Iy), arr(lambda b: b.Iz), arr(lambda b: b.J),
                                             float(beam_shear))
    else:
        Kb, Rb, bfr, lengths = np.zeros((0, 12, 12)), np.zeros((0, 5, 12)), np.zeros((0, 3, 3)), np.zeros(0)
    side = np.linalg.norm(np.diff(np.concatenate([X, X[:, :1]], axis=1), axis=1), axis=2).min(axis=1) \
        if ns else np.zeros(0)
    model = Model(mesh=mesh, ndof=6 * nn, Ks=Ks, dofs_s=element_dofs(mesh.shells), Ss=Ss, frames_s=fr, areas=areas,
                  Kb=Kb, dofs_b=element_dofs(mesh.beams), Rb=Rb, lengths=lengths, beam_E=E,
                  beam_cy=arr(lambda b: b.cy), beam_cz=arr(lambda b: b.cz), mass=np.zeros(6 * nn),
                  me_s=np.zeros((ns, 24)), me_b=np.zeros((nb, 12)), fixed=np.zeros(6 * nn, bool),
                  char_length=side, rot_scale=rot_scale)
    model._shell_sections = shell_sections  # for the mass
    model._bsec = bsec
    model._bframes = bfr
    model.me_s, model.me_b, model.mass = _masses(model, rot_scale)
    return model


def _masses(model: Model, rot_scale: float):
    mesh = model.mesh
    ns, nb = mesh.n_shells, mesh.n_beams
    mA = np.zeros(ns)
    IA = np.zeros(ns)
    for k, name in enumerate(mesh.sections):
        sel = mesh.shell_section == k
        if sel.any():
            sec = model._shell_sections[name]
            mA[sel], IA[sel] = sec.mass_per_area(), sec.rotary_per_area()
    me_s = shell_lumped_mass(model.areas, mesh.shell_offsets, mA, IA, rot_scale) if ns else np.zeros((0, 24))
    if nb:
        b = model._bsec
        arr = lambda f: np.array([f(x) for x in b], float)  # noqa: E731
        me_b = beam_lumped_mass(model.lengths, model._bframes, mesh.beam_offsets, arr(lambda x: x.material.rho),
                                arr(lambda x: x.A), arr(lambda x: x.Iy), arr(lambda x: x.Iz), rot_scale)
    else:
        me_b = np.zeros((0, 12))
    M = np.bincount(model.dofs_s.ravel(), weights=me_s.ravel(), minlength=model.ndof).astype(float)
    if nb:
        M += np.bincount(model.dofs_b.ravel(), weights=me_b.ravel(), minlength=model.ndof)
    return me_s, me_b, M


@njit(cache=True, fastmath=True)
def add_element_forces(K, dofs, u, f):
    """f += sum_e K_e u_e (element by element)."""
    ne, n = dofs.shape
    ue = np.empty(n)
    for e in range(ne):
        d = dofs[e]
        for i in range(n):
            ue[i] = u[d[i]]
        Ke = K[e]
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += Ke[i, j] * ue[j]
            f[d[i]] += s


def internal_force(model: Model, u: np.ndarray) -> np.ndarray:
    f = np.zeros(model.ndof)
    if len(model.Ks):
        add_element_forces(model.Ks, model.dofs_s, u, f)
    if len(model.Kb):
        add_element_forces(model.Kb, model.dofs_b, u, f)
    return f


@njit(cache=True)
def element_strains(R, dofs, u):
    """Recovery rows (ne, k) = R_e @ u_e for every element."""
    ne, k, n = R.shape
    out = np.empty((ne, k))
    for e in range(ne):
        d = dofs[e]
        for i in range(k):
            s = 0.0
            for j in range(n):
                s += R[e, i, j] * u[d[j]]
            out[e, i] = s
    return out
