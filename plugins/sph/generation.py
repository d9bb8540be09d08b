"""Particles from the scene: water on a regular lattice at dp, boundary layers for DBC.

One lattice of cell centres ``lo + (i + 1/2) dp`` covers the tank and, beyond its walls
and floor, as many layers as the kernel support needs. Every lattice site is either
solid (outside the tank, inside a structure, below the bed, behind the paddle) or open.
Open sites inside a water region become fluid particles; solid sites within
``layers`` sites of an open site become boundary particles (DBC). A plane wall that
lies on a lattice face therefore sits exactly half-way between the last boundary layer
and the first fluid layer, as in DualSPHysics' GenCase.

Initial fluid density is hydrostatic (inverse Tait from the depth below the local water
surface), so the still water starts in equilibrium; boundary particles get the density
of the water column above their position.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

FLUID, BOUNDARY = 0, 1


@dataclass
class Particles:
    pos: np.ndarray
    kind: np.ndarray  # 0 fluid, 1 boundary
    rho: np.ndarray
    mass: np.ndarray
    tag: np.ndarray  # 0 fluid, 1 tank/bed, 2 structure, 3 paddle (moving)
    ghost: np.ndarray  # offset from each boundary particle to its mirror across the wall (0 for fluid)
    info: dict = field(default_factory=dict)


TAG_FLUID, TAG_TANK, TAG_STRUCTURE, TAG_PADDLE = 0, 1, 2, 3


def boundary_layers(h: float, dp: float, requested: int | None) -> int:
    """Layers needed so a fluid particle at the wall sees a full kernel support (2h)."""
    return requested if requested is not None else int(math.ceil(2.0 * h / dp - 1e-9))


def lattice_box(scene, layers: int, paddle_x0: float | None):
    dp = scene.dp
    lo = scene.tank_lo.astype(float).copy()
    hi = scene.tank_hi.astype(float).copy()
    dim = scene.dim
    glo = lo - layers * dp
    ghi = hi + layers * dp
    ghi[-1] = hi[-1]  # open roof
    if scene.periodic_axis is not None:
        glo[scene.periodic_axis] = lo[scene.periodic_axis]
        ghi[scene.periodic_axis] = hi[scene.periodic_axis]
    n = np.maximum(np.round((ghi - glo) / dp).astype(int), 1)
    axes = [glo[d] + (np.arange(n[d]) + 0.5) * dp for d in range(dim)]
    return glo, n, axes


def generate(scene, h: float, layers: int, paddle: float | None = None, hydrostatic_c0: float | None = None,
             gamma: float = 7.0) -> Particles:
    """All particles of the scene. ``paddle``: x of a piston's face at t = 0 (water only in front)."""
    dp, dim = scene.dp, scene.dim
    lo, hi = scene.tank_lo, scene.tank_hi
    glo, n, axes = lattice_box(scene, layers, None)
    grids = np.meshgrid(*axes, indexing="ij")
    pts = np.stack([g.ravel() for g in grids], axis=1)
    shape = tuple(n)

    outside = np.zeros(len(pts), bool)
    for d in range(dim):
        if d == scene.periodic_axis:
            continue
        outside |= (pts[:, d] < lo[d]) | (pts[:, d] > hi[d])
    below_bed = pts[:, -1] < scene.bed_z(pts[:, 0]) if scene.bed is not None else np.zeros(len(pts), bool)
    in_struct = np.zeros(len(pts), bool)
    for s in scene.structures:
        if s.kind is not None:
            in_struct |= s.contains(pts)
    behind_paddle = np.zeros(len(pts), bool)
    if paddle is not None:
        behind_paddle = pts[:, 0] < paddle
    fixed_solid = outside | below_bed | in_struct
    open_ = ~(fixed_solid | behind_paddle)

    # fixed boundary: solid sites within `layers` lattice steps of a site the water could reach
    # (the region behind the paddle counts: the paddle slides over that floor and those walls)
    reach = ~fixed_solid
    near = ndimage.binary_dilation(reach.reshape(shape), structure=np.ones((3,) * dim, bool),
                                   iterations=layers).ravel()
    bnd = fixed_solid & near
    tag = np.full(len(pts), -1, np.int8)
    tag[bnd] = TAG_TANK
    tag[bnd & in_struct] = TAG_STRUCTURE
    if paddle is not None:
        # the piston: `layers` sites behind its face, across the whole tank height
        pad = behind_paddle & ~fixed_solid & (pts[:, 0] >= paddle - layers * dp)
        bnd |= pad
        tag[pad] = TAG_PADDLE
    ghost = ghost_offsets(fixed_solid.reshape(shape), dp)
    if paddle is not None:
        ghost[pad] = 0.0
        ghost[pad, 0] = 2.0 * (paddle - pts[pad, 0])

    # water
    wet = np.zeros(len(pts), bool)
    surf = np.full(len(pts), -np.inf)  # local water surface for the hydrostatic density
    for blo, bhi in scene.water_blocks:
        m = np.all((pts >= blo) & (pts <= bhi), axis=1)
        wet |= m
        surf[m] = np.maximum(surf[m], bhi[-1])
    for level, x0, x1 in scene.still_water:
        m = (pts[:, -1] <= level) & (pts[:, 0] >= x0) & (pts[:, 0] <= x1)
        wet |= m
        surf[m] = np.maximum(surf[m], level)
    fluid = wet & open_

    keep = fluid | bnd
    out_pos = pts[keep]
    kind = np.where(fluid[keep], FLUID, BOUNDARY).astype(np.int8)
    tags = np.where(fluid[keep], TAG_FLUID, tag[keep]).astype(np.int8)
    rho = np.full(len(out_pos), scene.rho0)
    if hydrostatic_c0 is not None:
        B = hydrostatic_c0 ** 2 * scene.rho0 / gamma
        depth_f = np.clip(surf[keep] - out_pos[:, -1], 0.0, None)
        # boundary particles: the water column above them (the highest surface over the same column)
        col_surface = _column_surface(pts, fluid, surf, dim, shape)
        depth_b = np.clip(col_surface[keep] - out_pos[:, -1], 0.0, None)
        depth = np.where(kind == FLUID, depth_f, depth_b)
        rho = scene.rho0 * (1.0 + scene.rho0 * scene.g * depth / B) ** (1.0 / gamma)
    mass = np.full(len(out_pos), scene.rho0 * dp ** dim)
    info = {"n_fluid": int(fluid.sum()), "n_boundary": int(bnd.sum()), "layers": layers}
    gh = np.where(fluid[keep][:, None], 0.0, ghost[keep])
    return Particles(out_pos, kind, rho, mass, tags, gh, info)


def ghost_offsets(solid_grid: np.ndarray, dp: float) -> np.ndarray:
    """Per lattice site (flattened), the offset to its mirror image across the nearest wall surface."""
    dist, idx = ndimage.distance_transform_edt(solid_grid, return_indices=True)
    shape = solid_grid.shape
    here = np.indices(shape)
    vec = (idx - here).reshape(len(shape), -1).T.astype(float)  # to the nearest open site, in sites
    n = np.linalg.norm(vec, axis=1)
    unit = np.divide(vec, n[:, None], out=np.zeros_like(vec), where=n[:, None] > 0)
    d_surface = np.maximum(n - 0.5, 0.0) * dp
    return unit * (2.0 * d_surface)[:, None]


def _column_surface(pts, fluid, surf, dim, shape):
    """Per lattice site, the water surface of the nearest wet site in the same vertical column."""
    s = np.where(fluid, surf, -np.inf).reshape(shape)
    col = s.max(axis=-1, keepdims=True)
    # spread sideways by a few sites so wall columns see the water next to them
    for ax in range(dim - 1):
        col = ndimage.maximum_filter1d(col, size=9, axis=ax, mode="nearest")
    return np.broadcast_to(col, shape).ravel()
