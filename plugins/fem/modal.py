"""Natural modes from the sparse stiffness and the lumped mass; linear static solves."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .assembly import Model


def modes(model: Model, n_modes: int, K: sp.csr_matrix | None = None, mass: np.ndarray | None = None,
          shift: float = -1.0):
    """The ``n_modes`` lowest natural frequencies [Hz] and mass-normalised mode shapes.

    Shift-invert Lanczos (``eigsh``) about ``shift`` [rad2 s-2]; a negative shift keeps
    ``K - shift M`` positive definite, so free (unsupported) structures work too.
    Returns ``(frequency (n,), shapes (n, ndof))``.
    """
    K = model.stiffness() if K is None else K
    m = model.mass if mass is None else mass
    free = model.free
    Kf = K[free][:, free].tocsc()
    Mf = sp.diags(m[free]).tocsc()
    k = min(n_modes, len(free) - 2)
    lu = factor((Kf - shift * Mf).tocsc())
    op = spla.LinearOperator(Kf.shape, matvec=lu.solve, dtype=float)
    lam, vec = spla.eigsh(Kf, k=k, M=Mf, sigma=shift, which="LM", OPinv=op)
    order = np.argsort(lam)
    lam, vec = lam[order], vec[:, order]
    freq = np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi)
    shapes = np.zeros((k, model.ndof))
    shapes[:, free] = vec.T
    return freq, shapes


def factor(A: sp.csc_matrix):
    """Sparse LU of a symmetric positive definite matrix: SuperLU with the minimum-degree
    ordering of A + A^T and diagonal pivots (about 2-5x faster than the default COLAMD on
    shell models: 2.2 s instead of 5.4 s for the 33k-DOF timber wall)."""
    return spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))


def distinct(freqs: np.ndarray, rtol: float = 1e-4) -> np.ndarray:
    """Frequencies with (numerically) repeated values kept once."""
    out: list[float] = []
    for f in np.sort(freqs):
        if not out or f > out[-1] * (1.0 + rtol):
            out.append(float(f))
    return np.array(out)


def static(model: Model, f: np.ndarray, K: sp.csr_matrix | None = None) -> np.ndarray:
    """Displacements (ndof,) under the static load ``f`` (ndof,) or loads (ndof, k)."""
    K = model.stiffness() if K is None else K
    free = model.free
    lu = factor(K[free][:, free].tocsc())
    u = np.zeros(f.shape)
    u[free] = lu.solve(np.ascontiguousarray(f[free]))
    return u
