"""What the steps of scene resolution share: the case, the tank, the bed and the problems found,
and the small checks they all use (a vector of the case's dimension, a point inside a box)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .caseio import LoadedCase
from .structures import GeometryError, SceneStructure

MAX_CELLS_PER_AXIS = 1e6


def vec(v, dim, key, what="a position"):
    if len(v) != dim:
        extra = " (2-D geometry in a 3-D case)" if dim == 3 and len(v) == 2 else ""
        axes = "(x, z)" if dim == 2 else "(x, y, z)"
        raise GeometryError(key, f"expected {dim} components {axes} for {what}, got {len(v)}{extra}")
    return np.asarray(v, float)


def inside(p, lo, hi, tol):
    return bool(np.all(p >= lo - tol) and np.all(p <= hi + tol))


@dataclass
class Resolving:
    """What the steps of :func:`_resolve` share: the case, the tank, the bed and the problems found."""

    case: LoadedCase
    problems: list
    warns: list
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None
    tank: SceneStructure | None = None
    bed: np.ndarray | None = None
    waves: dict = field(default_factory=dict)  # index into still water -> SolitaryProfile at t = 0

    @property
    def s(self):
        return self.case.spec

    @property
    def dim(self) -> int:
        return self.s.dimension

    @property
    def dp(self) -> float:
        return self.s.resolution.dp

    @property
    def tol(self) -> float:
        return 1e-9 * max(1.0, self.dp)

    def bed_z(self, x):
        x = np.asarray(x, float)
        floor = self.lo[-1] if self.lo is not None else 0.0
        if self.bed is None:
            return np.full(x.shape, floor)
        return np.maximum(np.interp(x, self.bed[:, 0], self.bed[:, 1]), floor)
