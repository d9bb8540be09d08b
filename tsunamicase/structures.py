"""Structures resolved from the case: faces with outward normals, an inside test, bounds.

One builder per geometry kind (wall, box, cylinder, profile, stl) and the tank walls.
Every builder returns a :class:`SceneStructure`; solvers sample its faces (boundary
particles, mesh patches) and the scene expands probe panels on them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from .files import MAX_STL_BYTES, data_file
from .geometry import Face, points_in_polygon, polyline_normals, quad_face, read_stl, rot2, segment_face


@dataclass
class SceneStructure:
    name: str
    kind: str | None
    faces: dict[str, Face]
    contains: Callable[[np.ndarray], np.ndarray]
    lo: np.ndarray | None
    hi: np.ndarray | None
    min_size: float
    params: dict[str, Any] = field(default_factory=dict)
    response: Any = None


class GeometryError(ValueError):
    def __init__(self, key: str, msg: str):
        super().__init__(msg)
        self.key = key


def tank_structure(lo, hi) -> SceneStructure:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    dim = len(lo)
    faces = {}
    if dim == 2:
        faces["xmin"] = segment_face("xmin", [lo[0], lo[1]], [lo[0], hi[1]], [1, 0])
        faces["xmax"] = segment_face("xmax", [hi[0], lo[1]], [hi[0], hi[1]], [-1, 0])
        faces["zmin"] = segment_face("zmin", [lo[0], lo[1]], [hi[0], lo[1]], [0, 1])
    else:
        L = hi - lo
        faces["xmin"] = quad_face("xmin", lo, [0, L[1], 0], [0, 0, L[2]], [1, 0, 0])
        faces["xmax"] = quad_face("xmax", [hi[0], lo[1], lo[2]], [0, L[1], 0], [0, 0, L[2]], [-1, 0, 0])
        faces["ymin"] = quad_face("ymin", lo, [L[0], 0, 0], [0, 0, L[2]], [0, 1, 0])
        faces["ymax"] = quad_face("ymax", [lo[0], hi[1], lo[2]], [L[0], 0, 0], [0, 0, L[2]], [0, -1, 0])
        faces["zmin"] = quad_face("zmin", lo, [L[0], 0, 0], [0, L[1], 0], [0, 0, 1])

    def outside(p):
        return np.any((p < lo) | (p > hi), axis=1)

    return SceneStructure("tank", "tank", faces, outside, lo, hi, float((hi - lo).min()))


def build_structure(s, i: int, dim: int, tank_lo, tank_hi, bed_z, base_dir) -> SceneStructure:
    key = f"structures.{i}"
    kind = s.kind
    if kind is None:
        return SceneStructure(s.name, None, {}, lambda p: np.zeros(len(p), bool), None, None, np.inf,
                              response=s.response)
    geom = getattr(s, kind)
    builder = _BUILDERS[kind]
    out = builder(geom, f"{key}.{kind}", dim, tank_lo, tank_hi, bed_z, base_dir)
    out.name, out.response = s.name, s.response
    return out


def _vec(v, n, key, what):
    if len(v) != n:
        axes = "(x, z)" if n == 2 else "(x, y, z)"
        raise GeometryError(key, f"expected {n} components {axes} for {what}, got {len(v)}"
                            + (" (2-D geometry in a 3-D case)" if n == 3 and len(v) == 2 else ""))
    return np.asarray(v, float)


def _wall(g, key, dim, tlo, thi, bed_z, _):
    base = g.base if g.base is not None else float(bed_z(np.array([g.x]))[0])
    x0, x1, z0, z1 = g.x, g.x + g.thickness, base, base + g.height
    if dim == 2:
        lo, hi = np.array([x0, z0]), np.array([x1, z1])
        faces = {"front": segment_face("front", [x0, z0], [x0, z1], [-1, 0]),
                 "back": segment_face("back", [x1, z0], [x1, z1], [1, 0]),
                 "top": segment_face("top", [x0, z1], [x1, z1], [0, 1])}
    else:
        y0 = g.y_min if g.y_min is not None else tlo[1]
        y1 = g.y_max if g.y_max is not None else thi[1]
        lo, hi = np.array([x0, y0, z0]), np.array([x1, y1, z1])
        faces = {"front": quad_face("front", [x0, y0, z0], [0, y1 - y0, 0], [0, 0, z1 - z0], [-1, 0, 0]),
                 "back": quad_face("back", [x1, y0, z0], [0, y1 - y0, 0], [0, 0, z1 - z0], [1, 0, 0]),
                 "top": quad_face("top", [x0, y0, z1], [x1 - x0, 0, 0], [0, y1 - y0, 0], [0, 0, 1])}

    def contains(p):
        return np.all((p >= lo) & (p <= hi), axis=1)

    return SceneStructure("", "wall", faces, contains, lo, hi, float(min(g.thickness, g.height)),
                          {"lo": lo, "hi": hi})


def _box(g, key, dim, *_):
    c = _vec(g.center, dim, key + ".center", "the box centre")
    sz = _vec(g.size, dim, key + ".size", "the box size")
    if dim == 2:
        if g.yaw_deg != 0:
            raise GeometryError(key + ".yaw_deg", "yaw needs dimension 3")
        x0, x1, z0, z1 = c[0] - sz[0] / 2, c[0] + sz[0] / 2, c[1], c[1] + sz[1]
        lo, hi = np.array([x0, z0]), np.array([x1, z1])
        faces = {"front": segment_face("front", [x0, z0], [x0, z1], [-1, 0]),
                 "back": segment_face("back", [x1, z0], [x1, z1], [1, 0]),
                 "top": segment_face("top", [x0, z1], [x1, z1], [0, 1])}

        def contains(p):
            return np.all((p >= lo) & (p <= hi), axis=1)

        return SceneStructure("", "box", faces, contains, lo, hi, float(sz.min()), {"center": c, "size": sz})
    R = rot2(g.yaw_deg)
    ex, ey = np.r_[R[:, 0], 0.0], np.r_[R[:, 1], 0.0]
    ez = np.array([0.0, 0.0, 1.0])
    hx, hy, hz = sz[0] / 2, sz[1] / 2, sz[2]
    base = c.copy()

    def corner(sx, sy, sz_):
        return base + sx * hx * ex + sy * hy * ey + sz_ * hz * ez

    faces = {
        "front": quad_face("front", corner(-1, -1, 0), 2 * hy * ey, hz * ez, -ex),
        "back": quad_face("back", corner(1, -1, 0), 2 * hy * ey, hz * ez, ex),
        "right": quad_face("right", corner(-1, -1, 0), 2 * hx * ex, hz * ez, -ey),
        "left": quad_face("left", corner(-1, 1, 0), 2 * hx * ex, hz * ez, ey),
        "top": quad_face("top", corner(-1, -1, 1), 2 * hx * ex, 2 * hy * ey, ez),
    }
    corners = np.array([corner(a, b, d) for a in (-1, 1) for b in (-1, 1) for d in (0, 1)])

    def contains(p):
        d = p - base
        lx, ly = d @ ex, d @ ey
        return (np.abs(lx) <= hx) & (np.abs(ly) <= hy) & (d[:, 2] >= 0) & (d[:, 2] <= hz)

    return SceneStructure("", "box", faces, contains, corners.min(0), corners.max(0), float(sz.min()),
                          {"center": c, "size": sz, "yaw_deg": g.yaw_deg, "axes": np.array([ex, ey, ez])})


def _cylinder(g, key, dim, *_):
    if dim != 3:
        raise GeometryError(key, "a cylinder needs dimension 3")
    c = np.asarray(g.center, float)
    z = (c[2], c[2] + g.height)
    faces = {"side": Face("side", "cylinder", np.zeros((0, 3)), None,
                          {"center": c, "radius": g.radius, "z": z})}
    faces["top"] = _disc_face("top", c[:2], g.radius, z[1])

    def contains(p):
        r = np.hypot(p[:, 0] - c[0], p[:, 1] - c[1])
        return (r <= g.radius) & (p[:, 2] >= z[0]) & (p[:, 2] <= z[1])

    lo = np.array([c[0] - g.radius, c[1] - g.radius, z[0]])
    hi = np.array([c[0] + g.radius, c[1] + g.radius, z[1]])
    return SceneStructure("", "cylinder", faces, contains, lo, hi, float(min(2 * g.radius, g.height)),
                          {"center": c, "radius": g.radius, "height": g.height})


def _disc_face(name, c, r, z, k=32):
    th = np.linspace(0, 2 * np.pi, k + 1)
    tri = []
    for a, b in zip(th[:-1], th[1:]):
        tri.append([[c[0], c[1], z], [c[0] + r * np.cos(a), c[1] + r * np.sin(a), z],
                    [c[0] + r * np.cos(b), c[1] + r * np.sin(b), z]])
    return Face(name, "mesh", np.array(tri), np.array([0.0, 0.0, 1.0]))


def _profile(g, key, dim, tlo, thi, bed_z, _):
    v = np.asarray(g.points, float)
    x_back = max(float(thi[0]), float(v[:, 0].max())) + 1.0
    z_floor = min(float(tlo[-1]), float(v[:, 1].min())) - 1.0
    poly = np.vstack([v, [[x_back, v[-1, 1]], [x_back, z_floor], [v[0, 0], z_floor]]])

    def inside2(p2):
        return points_in_polygon(p2, poly)

    normals = polyline_normals(v, inside2)
    named = g.faces or {"face": [0, len(v) - 1]}
    faces = {}
    for fname, (i0, i1) in named.items():
        if not (0 <= i0 < i1 < len(v)):
            raise GeometryError(f"{key}.faces.{fname}", f"point indices must satisfy 0 <= first < last < {len(v)}")
        fv, fn = v[i0:i1 + 1], normals[i0:i1]
        if dim == 2:
            faces[fname] = Face(fname, "polyline", fv, fn[0] if len(fn) == 1 else None, {"normals": fn})
        else:
            y0 = g.y_min if g.y_min is not None else tlo[1]
            y1 = g.y_max if g.y_max is not None else thi[1]
            faces[fname] = Face(fname, "strip", fv, None, {"normals": fn, "y": (y0, y1)})
    if dim == 2:
        lo, hi = v.min(0), v.max(0)

        def contains(p):
            return inside2(p)
    else:
        y0 = g.y_min if g.y_min is not None else tlo[1]
        y1 = g.y_max if g.y_max is not None else thi[1]
        lo = np.array([v[:, 0].min(), y0, v[:, 1].min()])
        hi = np.array([v[:, 0].max(), y1, v[:, 1].max()])

        def contains(p):
            return inside2(p[:, [0, 2]]) & (p[:, 1] >= y0) & (p[:, 1] <= y1)
    seg = np.linalg.norm(np.diff(v, axis=0), axis=1)
    return SceneStructure("", "profile", faces, contains, lo, hi, float(max(seg.sum(), 1e-9)),
                          {"points": v, "polygon": poly, "normals": normals})


def _stl(g, key, dim, tlo, thi, bed_z, base_dir):
    if dim != 3:
        raise GeometryError(key, "an STL structure needs dimension 3")
    path, why = data_file(base_dir, g.path, "STL file", MAX_STL_BYTES, "TSUNAMICASE_MAX_STL_BYTES")
    if why:
        raise GeometryError(key + ".path", why)
    try:
        tri = read_stl(path) + np.asarray(g.translate, float)
    except OSError as exc:
        raise GeometryError(key + ".path", f"cannot read STL file {path}: {exc.strerror}") from None
    except ValueError as exc:
        raise GeometryError(key + ".path", f"{path} is not a valid STL file: {exc}") from None
    if not np.all(np.isfinite(tri)):
        raise GeometryError(key + ".path", f"the STL file {path} holds non-finite coordinates")
    if len(tri) == 0:
        raise GeometryError(key + ".path", "the STL file holds no triangles")
    face = Face("all", "mesh", tri)
    lo, hi = tri.reshape(-1, 3).min(0), tri.reshape(-1, 3).max(0)

    def contains(p):
        # ray casting along +x against every triangle (Moller-Trumbore), even-odd
        o = p[:, None, :]
        v0, e1, e2 = tri[None, :, 0], tri[None, :, 1] - tri[None, :, 0], tri[None, :, 2] - tri[None, :, 0]
        d = np.array([1.0, 1e-7, 2e-7])
        h = np.cross(d, e2)
        a = np.einsum("ijk,ijk->ij", e1, h)
        with np.errstate(divide="ignore", invalid="ignore"):
            f = 1.0 / a
            s = o - v0
            u = f * np.einsum("ijk,ijk->ij", s, h)
            q = np.cross(s, e1)
            w = f * (q @ d)
            t = f * np.einsum("ijk,ijk->ij", e2, q)
        hit = (np.abs(a) > 1e-14) & (u >= 0) & (u <= 1) & (w >= 0) & (u + w <= 1) & (t > 0)
        return (hit.sum(1) % 2) == 1

    return SceneStructure("", "stl", {"all": face}, contains, lo, hi, float((hi - lo).min()), {"triangles": tri})


_BUILDERS = {"wall": _wall, "box": _box, "cylinder": _cylinder, "profile": _profile, "stl": _stl}
