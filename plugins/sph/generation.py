"""Particles from the scene: water on a regular lattice at dp, boundary layers for DBC.

One lattice of cell centres ``lo + (i + 1/2) dp`` covers the tank and, beyond its walls
and floor, as many layers as the kernel support needs. Every lattice site is either
solid (outside the tank, inside a structure, below the bed, behind the paddle) or open.
Open sites inside a water region become fluid particles; solid sites within
``layers`` sites of an open site become boundary particles (DBC). A plane wall that
lies on a lattice face therefore sits exactly half-way between the last boundary layer
and the first fluid layer, as in DualSPHysics' GenCase.

A bathymetry is the exception: on a lattice a slope is a staircase of dp-high steps, and
a thin swash stops on its treads (run-up on 1:19.85 came out at 0.37 of Synolakis'
measurement). The bed's boundary particles are therefore laid in ``layers`` rows
parallel to each segment of the bed line, (k + 1/2) dp under it (:func:`bed_layers`),
and water sites closer than dp/2 to the line are left empty, as the first water layer
of a flat floor lies dp/2 above it. Over a slope the first lattice site left is then dp/2 to
3 dp/2 above the line. A DBC wall holds the water there; mDBC's takes it to dp/2 of its
surface, and the still water sinks into the gap. For mDBC the water columns over the bed are
therefore lowered onto it (:func:`fit_columns_to_bed`).

Initial fluid density is hydrostatic (inverse Tait from the depth below the local water
surface), so the still water starts in equilibrium; boundary particles get the density
of the water column above their position.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from .kernels.eos import hydrostatic_density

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
    vel: np.ndarray | None = None  # initial velocity (an initial wave's); None: at rest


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


def lattice_walls(scene, axes) -> tuple[np.ndarray, np.ndarray]:
    """The tank walls' surfaces as the lattice builds them: half a site beyond the outermost open
    site of each axis. They are the tank's own unless its extent is not a whole number of dp (the
    lattice starts at the min corner, so a max wall moves by up to dp/2; scene validation warns).
    The roof stays the tank's top; a periodic axis keeps the tank's bounds."""
    lo = scene.tank_lo.astype(float).copy()
    hi = scene.tank_hi.astype(float).copy()
    half = 0.5 * scene.dp
    for d in range(scene.dim):
        if d == scene.periodic_axis:
            continue
        a = axes[d][(axes[d] >= scene.tank_lo[d]) & (axes[d] <= scene.tank_hi[d])]
        lo[d] = a.min() - half
        if d < scene.dim - 1:
            hi[d] = a.max() + half
    return lo, hi


def generate(scene, h: float, layers: int, paddle: float | None = None, hydrostatic_c0: float | None = None,
             gamma: float = 7.0, fit_bed: bool = False) -> Particles:
    """All particles of the scene. ``paddle``: x of a piston's face at t = 0 (water only in front).
    ``fit_bed``: lower the water columns over a bathymetry onto it (:func:`fit_columns_to_bed`)."""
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
    near_bed = np.zeros(len(pts), bool)
    if scene.bed is not None:
        # the bed's boundary layers follow its polyline (bed_layers, module doc): no water site
        # closer than dp/2 to the bed line
        near_bed = bed_distance(scene, pts) < 0.5 * dp * (1.0 - 1e-9)
        open_ &= ~near_bed

    # fixed boundary: solid sites within `layers` lattice steps of a site the water could reach
    # (the region behind the paddle counts: the paddle slides over that floor and those walls)
    reach = ~fixed_solid
    near = ndimage.binary_dilation(reach.reshape(shape), structure=np.ones((3,) * dim, bool),
                                   iterations=layers).ravel()
    bnd = fixed_solid & near
    if scene.bed is not None:
        # replaced by the aligned bed layers: every site under the bed line (the floor's included)
        # within the tank's horizontal extent; the side walls keep their lattice columns
        under = below_bed | (pts[:, -1] < lo[-1])
        for d in range(dim - 1):
            if d != scene.periodic_axis:
                under &= (pts[:, d] >= lo[d]) & (pts[:, d] <= hi[d])
        bnd &= ~(under & ~in_struct)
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
    for j, (level, x0, x1) in enumerate(scene.still_water):
        top = level + _wave_eta(scene, j, pts[:, 0])
        m = (pts[:, -1] <= top) & (pts[:, 0] >= x0) & (pts[:, 0] <= x1)
        wet |= m
        surf[m] = np.maximum(surf[m], top[m])
    fluid = wet & open_
    extra = np.zeros((0, dim))
    if fit_bed and scene.bed is not None:
        drop, extra = fit_columns_to_bed(scene, pts, fluid, open_, (below_bed | near_bed) & ~in_struct & ~outside,
                                         surf, shape)
        pts = pts.copy()
        pts[:, -1] -= drop

    keep = fluid | bnd
    out_pos = pts[keep]
    kind = np.where(fluid[keep], FLUID, BOUNDARY).astype(np.int8)
    tags = np.where(fluid[keep], TAG_FLUID, tag[keep]).astype(np.int8)
    rho = np.full(len(out_pos), scene.rho0)
    if hydrostatic_c0 is not None:
        depth_f = np.clip(surf[keep] - out_pos[:, -1], 0.0, None)
        # boundary particles: the water column above them (the highest surface over the same column)
        col_surface = _column_surface(pts, fluid, surf, dim, shape)
        depth_b = np.clip(col_surface[keep] - out_pos[:, -1], 0.0, None)
        depth = np.where(kind == FLUID, depth_f, depth_b)
        rho = hydrostatic_density(depth, scene.rho0, hydrostatic_c0, scene.g, gamma)
    gh = np.where(fluid[keep][:, None], 0.0, ghost[keep])
    n_bnd = int(bnd.sum())
    # particles off the lattice: water added on top of the fitted columns, the bed's aligned layers
    more = [(extra, FLUID, TAG_FLUID, np.zeros_like(extra))]
    if scene.bed is not None:
        bp, bg = bed_layers(scene, layers, axes)
        if scene.structures:
            inside = np.zeros(len(bp), bool)
            for st in scene.structures:
                if st.kind is not None:
                    inside |= st.contains(bp)  # inside a structure on the bed: the structure's own sites
            bp, bg = bp[~inside], bg[~inside]
        more.append((bp, BOUNDARY, TAG_TANK, bg))
        n_bnd += len(bp)
    for p_more, k_more, t_more, g_more in more:
        out_pos = np.concatenate([out_pos, p_more])
        kind = np.concatenate([kind, np.full(len(p_more), k_more, np.int8)])
        tags = np.concatenate([tags, np.full(len(p_more), t_more, np.int8)])
        rho = np.concatenate([rho, _hydrostatic_rho(scene, p_more, hydrostatic_c0, gamma)])
        gh = np.concatenate([gh, g_more])
    mass = np.full(len(out_pos), scene.rho0 * dp ** dim)
    wall_lo, wall_hi = lattice_walls(scene, axes)
    info = {"n_fluid": int(fluid.sum()) + len(extra), "n_boundary": n_bnd, "layers": layers, "wall_lo": wall_lo,
            "wall_hi": wall_hi}
    return Particles(out_pos, kind, rho, mass, tags, gh, info, _initial_velocity(scene, out_pos, kind))


def _wave_eta(scene, j: int, x: np.ndarray) -> np.ndarray:
    """The initial wave's surface above still water ``j`` at x (0 without one)."""
    prof = getattr(scene, "initial_waves", {}).get(j)
    return prof.eta(x) if prof is not None else np.zeros(len(x))


def _initial_velocity(scene, pos: np.ndarray, kind: np.ndarray) -> np.ndarray | None:
    """The fluid's velocity under each initial wave (tsunamicase.waves.SolitaryProfile), None without one."""
    waves = getattr(scene, "initial_waves", {})
    if not waves:
        return None
    vel = np.zeros_like(pos)
    for j, prof in waves.items():
        level, x0, x1 = scene.still_water[j]
        x, z = pos[:, 0], pos[:, -1]
        m = (kind == FLUID) & (x >= x0) & (x <= x1) & (z <= level + prof.eta(x) + scene.dp)
        u, w = prof.velocity(x[m], z[m], scene.bed_z(x[m]))
        vel[m, 0], vel[m, -1] = u, w
    return vel


def fit_columns_to_bed(scene, pts, fluid, open_, under_bed, surf, shape) -> tuple[np.ndarray, np.ndarray]:
    """Lower each lattice column of water that stands on the bed line so that its lowest particle
    lies dp/2 from the line, and give it one particle more on top where that brings the column's
    count nearer to its depth over dp. ``under_bed``: the sites left solid or empty for the bed.
    Returns the downward shift per site (0 elsewhere) and the added particles' positions.

    Over a slope the first lattice site at dp/2 or more from the line is dp/2 to 3 dp/2 above it,
    dp on average, against the dp/2 of a flat floor on the lattice. A wall that takes the fluid to
    dp/2 of its surface (mDBC) lets the water into that space: measured on the run-up flume at
    dp = 0.015 m, the still water fell by 2-4.6 mm over the beach in the first 1.5 s, and the
    set-down it sent along the flume took 5 mm off a 12 mm solitary wave 0.6 m from the paddle.
    Each column keeps a whole number of particles: its count is within half a particle of
    (surface - bed) / dp, where the lattice's was 0 to 1 particle under it."""
    dp = scene.dp
    F = fluid.reshape(shape)
    nz = shape[-1]
    k = np.arange(nz)
    has = F.any(axis=-1)
    k0 = np.argmax(F, axis=-1)
    # the water's contiguous run from its lowest site up
    run = np.logical_and.accumulate(F | (k < k0[..., None]), axis=-1) & (k >= k0[..., None])
    count = run.sum(axis=-1)
    k1 = k0 + count - 1
    below = np.clip(k0 - 1, 0, nz - 1)
    on_bed = has & (k0 > 0) & np.take_along_axis(under_bed.reshape(shape), below[..., None], -1)[..., 0]
    flat = pts.reshape(shape + (pts.shape[1],))
    bottom = np.take_along_axis(flat, k0[..., None, None], axis=-2)[..., 0, :][on_bed]
    # the lowest height in [z0 - dp, z0] at dp/2 or more from the bed line (bisection)
    lo_z, hi_z = bottom[:, -1] - dp, bottom[:, -1].copy()
    probe = bottom.copy()
    for _ in range(40):
        mid = 0.5 * (lo_z + hi_z)
        probe[:, -1] = mid
        ok = bed_distance(scene, probe) >= 0.5 * dp * (1.0 - 1e-9)
        hi_z = np.where(ok, mid, hi_z)
        lo_z = np.where(ok, lo_z, mid)
    s_col = np.zeros(shape[:-1])
    s_col[on_bed] = np.where(bottom[:, -1] - hi_z > 1e-6 * dp, bottom[:, -1] - hi_z, 0.0)  # on the lattice: 0
    drop = np.where(run, s_col[..., None], 0.0)
    # one more particle on top where the column's count falls more than half a particle short
    top = np.take_along_axis(flat, k1[..., None, None], axis=-2)[..., 0, :]
    col_surf = np.take_along_axis(surf.reshape(shape), k1[..., None], -1)[..., 0]
    bed_z = scene.bed_z(top[..., 0].ravel()).reshape(shape[:-1])
    above = np.clip(k1 + 1, 0, nz - 1)
    free_above = (k1 + 1 < nz) & np.take_along_axis(open_.reshape(shape) & ~F, above[..., None], -1)[..., 0]
    add = on_bed & (s_col > 0) & free_above & ((col_surf - bed_z) / dp - count > 0.5)
    extra = top[add].copy()
    extra[:, -1] += dp - s_col[add]
    return drop.ravel(), extra


def bed_polyline(scene) -> np.ndarray:
    """(x, z) vertices of the bed across the tank: the profile's vertices inside it and its two ends,
    at the scene's bed_z (the profile clipped to the floor, held flat beyond its ends)."""
    lo, hi = float(scene.tank_lo[0]), float(scene.tank_hi[0])
    xs = np.unique(np.concatenate([[lo, hi], scene.bed[(scene.bed[:, 0] > lo) & (scene.bed[:, 0] < hi), 0]]))
    return np.stack([xs, scene.bed_z(xs)], axis=1)


def bed_layers(scene, layers: int, axes) -> tuple[np.ndarray, np.ndarray]:
    """Boundary particles under the bed line: on each segment, sites (i + 1/2) ds along it (ds = its
    length over the nearest whole number of dp) at (k + 1/2) dp below it, k < layers; in 3-D
    repeated at the lattice's y sites inside the tank. Returns positions and ghost offsets (the
    mirror across the segment)."""
    dp, dim = scene.dp, scene.dim
    poly = bed_polyline(scene)
    pos, ghost = [], []
    for (xa, za), (xb, zb) in zip(poly[:-1], poly[1:]):
        t = np.array([xb - xa, zb - za])
        length = float(np.hypot(*t))
        t /= length
        up = np.array([-t[1], t[0]])  # the normal into the water
        n_along = max(1, int(round(length / dp)))
        s = (np.arange(n_along) + 0.5) * (length / n_along)
        d = (np.arange(layers) + 0.5) * dp
        S, Dd = np.meshgrid(s, d, indexing="ij")
        p = np.array([xa, za]) + S.ravel()[:, None] * t - Dd.ravel()[:, None] * up
        pos.append(p)
        ghost.append(2.0 * Dd.ravel()[:, None] * up)
    p2, g2 = np.concatenate(pos), np.concatenate(ghost)
    if dim == 2:
        return p2, g2
    ys = axes[1]
    if scene.periodic_axis != 1:
        ys = ys[(ys >= scene.tank_lo[1]) & (ys <= scene.tank_hi[1])]
    ny, nb = len(ys), len(p2)
    p3 = np.zeros((nb * ny, 3))
    g3 = np.zeros((nb * ny, 3))
    p3[:, 0] = np.repeat(p2[:, 0], ny)
    p3[:, 2] = np.repeat(p2[:, 1], ny)
    p3[:, 1] = np.tile(ys, nb)
    g3[:, 0] = np.repeat(g2[:, 0], ny)
    g3[:, 2] = np.repeat(g2[:, 1], ny)
    return p3, g3


def bed_distance(scene, pts: np.ndarray) -> np.ndarray:
    """Distance [m] from each point to the bed polyline in the (x, z) plane."""
    poly = bed_polyline(scene)
    px, pz = pts[:, 0], pts[:, -1]
    best = np.full(len(pts), np.inf)
    for (xa, za), (xb, zb) in zip(poly[:-1], poly[1:]):
        tx, tz = xb - xa, zb - za
        u = np.clip(((px - xa) * tx + (pz - za) * tz) / (tx * tx + tz * tz), 0.0, 1.0)
        best = np.minimum(best, np.hypot(px - xa - u * tx, pz - za - u * tz))
    return best


def _hydrostatic_rho(scene, pts: np.ndarray, c0: float | None, gamma: float) -> np.ndarray:
    """Density under the initial water surface over each point (inverse Tait; rho0 without c0)."""
    if c0 is None:
        return np.full(len(pts), scene.rho0)
    depth = np.clip(_water_surface(scene, pts[:, 0]) - pts[:, -1], 0.0, None)
    return hydrostatic_density(depth, scene.rho0, c0, scene.g, gamma)


def _water_surface(scene, x: np.ndarray) -> np.ndarray:
    """The highest initial water level over each x (-inf where there is no water above it)."""
    surf = np.full(len(x), -np.inf)
    for blo, bhi in scene.water_blocks:
        m = (x >= blo[0]) & (x <= bhi[0])
        surf[m] = np.maximum(surf[m], bhi[-1])
    for j, (level, x0, x1) in enumerate(scene.still_water):
        m = (x >= x0) & (x <= x1)
        surf[m] = np.maximum(surf[m], level + _wave_eta(scene, j, x[m]))
    return surf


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
