"""The grid both meshes share (:func:`plan_grid`), the patch names and the coordinate maps between a
scene (x, z in 2-D) and OpenFOAM (x, y, z)."""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from .options import cell_size

TANK_FACES_2D = ("xmin", "xmax", "zmin")
TANK_FACES_3D = ("xmin", "xmax", "ymin", "ymax", "zmin")


def patch_name(structure: str, face: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]", "_", f"{structure}_{face}")


def to_foam(p: np.ndarray, dim: int) -> np.ndarray:
    """Scene coordinates -> OpenFOAM coordinates ((x, z) -> (x, 0, z) in 2-D)."""
    p = np.atleast_2d(np.asarray(p, float))
    if dim == 3:
        return p.copy()
    return np.stack([p[:, 0], np.zeros(len(p)), p[:, 1]], 1)


def from_foam(p: np.ndarray, dim: int) -> np.ndarray:
    p = np.atleast_2d(np.asarray(p, float))
    return p.copy() if dim == 3 else p[:, [0, 2]]


@dataclass
class Grid:
    """An orthogonal tensor grid (OpenFOAM coordinates), with the segments per axis."""

    dim: int
    lines: list[np.ndarray]  # grid-line coordinates per axis (x, y, z)
    segments: list[list[tuple[float, float, int]]]  # per axis: (start, end, cells)
    h: float
    thickness: float | None  # 2-D: extent in y

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(len(g) - 1 for g in self.lines)

    @property
    def n_cells(self) -> int:
        nx, ny, nz = self.shape
        return nx * ny * nz

    def centres(self) -> list[np.ndarray]:
        return [0.5 * (g[1:] + g[:-1]) for g in self.lines]


def _axis_lines(lo: float, hi: float, breaks: list[float], h: float) -> tuple[np.ndarray, list]:
    """Grid lines from lo to hi through the break points (those closer than h/2 to a kept
    one are dropped), each segment divided into round(length / h) equal cells."""
    kept = [float(lo)]
    for b in sorted({float(b) for b in breaks if lo < b < hi}):
        if b - kept[-1] >= 0.5 * h and hi - b >= 0.5 * h:
            kept.append(b)
    kept.append(float(hi))
    lines, segs = [np.array([kept[0]])], []
    for a, b in zip(kept[:-1], kept[1:]):
        n = max(1, int(round((b - a) / h)))
        segs.append((a, b, n))
        lines.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(lines), segs


INLET = "inlet"


def wave_inlet_x(scene) -> float | None:
    """x of the wave inlet (the paddle's rest position x0), or None without a wave maker."""
    if getattr(scene, "wave", None) is None:
        return None
    return float(scene.wave.spec.x0)


def plan_grid(scene, cells_per_dp: float) -> Grid:
    """The tensor grid for the scene's tank with break lines at structure/water edges.

    With a wave maker the grid starts at the paddle's rest position x0 (the inlet)."""
    dim = scene.dim
    h = cell_size(scene.dp, cells_per_dp)
    lo, hi = to_foam(scene.tank_lo, dim)[0], to_foam(scene.tank_hi, dim)[0]
    x_in = wave_inlet_x(scene)
    if x_in is not None:
        lo[0] = x_in
    breaks: list[list[float]] = [[], [], []]
    for s in scene.structures:
        if s.kind in ("wall", "box") and s.lo is not None:
            for q in (s.lo, s.hi):
                f = to_foam(q, dim)[0]
                for ax in range(3):
                    if dim == 2 and ax == 1:
                        continue
                    breaks[ax].append(float(f[ax]))
    for blo, bhi in scene.water_blocks:
        for q in (blo, bhi):
            f = to_foam(q, dim)[0]
            for ax in (0, 1, 2):
                if not (dim == 2 and ax == 1):
                    breaks[ax].append(float(f[ax]))
    for level, x0, x1 in scene.still_water:
        breaks[2].append(level)
        breaks[0] += [x0, x1]
    lines, segs = [], []
    thickness = None
    for ax in range(3):
        if dim == 2 and ax == 1:
            thickness = h
            lines.append(np.array([-h / 2, h / 2]))
            segs.append([(-h / 2, h / 2, 1)])
            continue
        ln, sg = _axis_lines(lo[ax], hi[ax], breaks[ax], h)
        lines.append(ln)
        segs.append(sg)
    return Grid(dim, lines, segs, h, thickness)


def needs_castellation(scene) -> bool:
    return scene.bed is not None or any(s.kind is not None for s in scene.structures)
