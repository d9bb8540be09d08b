"""Supports: fixed, pinned, free or chosen DOFs on named node sets or by a box predicate."""

from __future__ import annotations

import numpy as np

DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
KINDS = {"fixed": DOF_NAMES, "clamped": DOF_NAMES, "pinned": DOF_NAMES[:3], "simply_supported": DOF_NAMES[:3],
         "free": ()}


def named_sets(nodes: np.ndarray, extra: dict[str, np.ndarray] | None = None, tol: float = 1e-9) -> dict:
    """Node sets on the bounding box sides (xmin, xmax, ymin, ymax, zmin, zmax) plus ``extra``."""
    lo, hi = nodes.min(axis=0), nodes.max(axis=0)
    scale = max(1.0, float(np.abs(nodes).max()))
    out = {}
    for a, ax in enumerate("xyz"):
        out[f"{ax}min"] = np.nonzero(np.abs(nodes[:, a] - lo[a]) <= tol * scale)[0]
        out[f"{ax}max"] = np.nonzero(np.abs(nodes[:, a] - hi[a]) <= tol * scale)[0]
    out.update(extra or {})
    return out


def select_nodes(nodes: np.ndarray, where, sets: dict[str, np.ndarray], tol: float = 1e-9) -> np.ndarray:
    """Nodes named by ``where``: a set name, a list of names, or a box ``{x: [lo, hi], ...}``."""
    if isinstance(where, str):
        if where not in sets:
            raise KeyError(f"no node set '{where}' (have {sorted(sets)})")
        return np.asarray(sets[where], np.int64)
    if isinstance(where, (list, tuple)):
        return np.unique(np.concatenate([select_nodes(nodes, w, sets, tol) for w in where]))
    mask = np.ones(len(nodes), bool)
    scale = max(1.0, float(np.abs(nodes).max()))
    for a, ax in enumerate("xyz"):
        rng = where.get(ax)
        if rng is None:
            continue
        lo, hi = (rng, rng) if np.isscalar(rng) else rng
        mask &= (nodes[:, a] >= lo - tol * scale) & (nodes[:, a] <= hi + tol * scale)
    return np.nonzero(mask)[0]


def constrained_dofs(kind, nodes_idx: np.ndarray) -> np.ndarray:
    names = KINDS[kind] if isinstance(kind, str) else tuple(kind)
    bad = [n for n in names if n not in DOF_NAMES]
    if bad:
        raise KeyError(f"unknown DOFs {bad} (use {DOF_NAMES})")
    k = np.array([DOF_NAMES.index(n) for n in names], np.int64)
    return (6 * nodes_idx[:, None] + k[None, :]).ravel()


def fixed_mask(ndof: int, nodes: np.ndarray, supports, sets: dict[str, np.ndarray]) -> np.ndarray:
    """Boolean mask of constrained DOFs from ``supports`` = [(where, kind), ...]."""
    mask = np.zeros(ndof, bool)
    for where, kind in supports:
        idx = select_nodes(nodes, where, sets)
        if len(idx) == 0:
            raise ValueError(f"support {where!r} selects no node")
        mask[constrained_dofs(kind, idx)] = True
    return mask
