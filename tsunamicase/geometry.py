"""Solver-agnostic geometry of structures and tank walls: faces, normals, areas, inside tests.

Conventions: 2-D coordinates are (x, z), 3-D (x, y, z); z is up, gravity acts along -z.
A face's ``normal`` points from the solid into the fluid. In 2-D a face is a segment
(or a polyline) and its ``area`` is a length [m]; in 3-D it is a planar polygon (or
a cylinder's side) and its area is in m².
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Samples:
    """Points on a face with their outward normals and tributary weights (m² in 3-D, m in 2-D)."""

    points: np.ndarray
    normals: np.ndarray
    weights: np.ndarray


@dataclass
class Face:
    name: str
    kind: str  # "segment" (2-D), "polyline" (2-D), "quad" (3-D), "strip" (3-D extruded polyline), "cylinder"
    vertices: np.ndarray  # segment/polyline: (k, 2); quad: (4, 3) counter-clockwise seen from the fluid
    normal: np.ndarray | None = None  # planar faces only
    extra: dict = field(default_factory=dict)

    @property
    def area(self) -> float:
        return float(self.sample(None).weights.sum())

    @property
    def centroid(self) -> np.ndarray:
        s = self.sample(None)
        return (s.points * s.weights[:, None]).sum(0) / s.weights.sum()

    def sample(self, spacing: float | None) -> Samples:
        """Cell-centred points at about ``spacing`` (None: one point per segment/face)."""
        if self.kind in ("segment", "polyline"):
            return _sample_polyline(self.vertices, self.extra["normals"], spacing)
        if self.kind == "quad":
            return _sample_quad(self.vertices, self.normal, spacing)
        if self.kind == "strip":
            return _sample_strip(self.vertices, self.extra["normals"], self.extra["y"], spacing)
        if self.kind == "cylinder":
            return _sample_cylinder(self.extra["center"], self.extra["radius"], self.extra["z"], spacing)
        if self.kind == "mesh":
            tri = self.vertices
            c = tri.mean(axis=1)
            n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            a = 0.5 * np.linalg.norm(n, axis=1)
            return Samples(c, n / np.maximum(2 * a, 1e-300)[:, None], a)
        raise ValueError(self.kind)

    def distance(self, pts: np.ndarray) -> np.ndarray:
        """Distance from points to the face (exact for segments, polylines, quads, strips, cylinders)."""
        if self.kind in ("segment", "polyline"):
            return np.min([_dist_segment(pts, a, b) for a, b in zip(self.vertices[:-1], self.vertices[1:])], axis=0)
        if self.kind == "quad":
            return _dist_quad(pts, self.vertices, self.normal)
        if self.kind == "strip":
            y0, y1 = self.extra["y"]
            d2 = np.min([_dist_segment(pts[:, [0, 2]], a, b) for a, b in zip(self.vertices[:-1], self.vertices[1:])],
                        axis=0)
            dy = np.maximum(0.0, np.maximum(y0 - pts[:, 1], pts[:, 1] - y1))
            return np.hypot(d2, dy)
        if self.kind == "cylinder":
            c, r, (z0, z1) = self.extra["center"], self.extra["radius"], self.extra["z"]
            dr = np.abs(np.hypot(pts[:, 0] - c[0], pts[:, 1] - c[1]) - r)
            dz = np.maximum(0.0, np.maximum(z0 - pts[:, 2], pts[:, 2] - z1))
            return np.hypot(dr, dz)
        s = self.sample(None)
        return np.linalg.norm(pts[:, None, :] - s.points[None], axis=-1).min(axis=1)

    def normal_at(self, p: np.ndarray) -> np.ndarray:
        """Unit normal (into the fluid) at the face point nearest to ``p``."""
        if self.normal is not None:
            return self.normal
        if self.kind in ("polyline", "strip"):
            q = p if self.kind == "polyline" else p[[0, 2]]
            d = [_dist_segment(q[None], a, b)[0] for a, b in zip(self.vertices[:-1], self.vertices[1:])]
            n = self.extra["normals"][int(np.argmin(d))]
            return n if self.kind == "polyline" else np.array([n[0], 0.0, n[1]])
        if self.kind == "cylinder":
            c = self.extra["center"]
            v = np.array([p[0] - c[0], p[1] - c[1], 0.0])
            return v / max(np.linalg.norm(v), 1e-300)
        s = self.sample(None)
        return s.normals[int(np.argmin(np.linalg.norm(s.points - p, axis=1)))]


def _n_cells(length: float, spacing: float | None) -> int:
    if spacing is None:
        return 1
    return max(1, int(round(length / spacing)))


def _sample_polyline(v, normals, spacing) -> Samples:
    pts, nrm, w = [], [], []
    for a, b, n in zip(v[:-1], v[1:], normals):
        length = float(np.linalg.norm(b - a))
        if length == 0:
            continue
        k = _n_cells(length, spacing)
        t = (np.arange(k) + 0.5) / k
        pts.append(a + t[:, None] * (b - a))
        nrm.append(np.repeat(n[None], k, 0))
        w.append(np.full(k, length / k))
    return Samples(np.vstack(pts), np.vstack(nrm), np.concatenate(w))


def _sample_quad(v, normal, spacing) -> Samples:
    o, e1, e2 = v[0], v[1] - v[0], v[3] - v[0]
    l1, l2 = np.linalg.norm(e1), np.linalg.norm(e2)
    k1, k2 = _n_cells(l1, spacing), _n_cells(l2, spacing)
    s = (np.arange(k1) + 0.5) / k1
    t = (np.arange(k2) + 0.5) / k2
    S, T = np.meshgrid(s, t, indexing="ij")
    pts = o + S.reshape(-1, 1) * e1 + T.reshape(-1, 1) * e2
    n = len(pts)
    return Samples(pts, np.repeat(normal[None], n, 0), np.full(n, l1 * l2 / (k1 * k2)))


def _sample_strip(v2, normals2, yr, spacing) -> Samples:
    s2 = _sample_polyline(v2, normals2, spacing)
    ky = _n_cells(yr[1] - yr[0], spacing)
    ys = yr[0] + (np.arange(ky) + 0.5) * (yr[1] - yr[0]) / ky
    pts = np.array([[p[0], y, p[1]] for y in ys for p in s2.points])
    nrm = np.array([[n[0], 0.0, n[1]] for _ in ys for n in s2.normals])
    w = np.tile(s2.weights * (yr[1] - yr[0]) / ky, ky)
    return Samples(pts, nrm, w)


def _sample_cylinder(c, r, zr, spacing) -> Samples:
    ka = _n_cells(2 * np.pi * r, spacing)
    kz = _n_cells(zr[1] - zr[0], spacing)
    th = (np.arange(ka) + 0.5) * 2 * np.pi / ka
    zs = zr[0] + (np.arange(kz) + 0.5) * (zr[1] - zr[0]) / kz
    TH, Z = np.meshgrid(th, zs, indexing="ij")
    TH, Z = TH.ravel(), Z.ravel()
    nrm = np.stack([np.cos(TH), np.sin(TH), np.zeros_like(TH)], 1)
    pts = np.stack([c[0] + r * np.cos(TH), c[1] + r * np.sin(TH), Z], 1)
    return Samples(pts, nrm, np.full(len(pts), 2 * np.pi * r * (zr[1] - zr[0]) / (ka * kz)))


def _dist_segment(p, a, b):
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0, 1)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def _dist_quad(p, v, n):
    o, e1, e2 = v[0], v[1] - v[0], v[3] - v[0]
    d = p - o
    s = np.clip(d @ e1 / (e1 @ e1), 0, 1)
    t = np.clip(d @ e2 / (e2 @ e2), 0, 1)
    q = o + s[:, None] * e1 + t[:, None] * e2
    return np.linalg.norm(p - q, axis=1)


def polyline_normals(v: np.ndarray, inside) -> np.ndarray:
    """Per-segment unit normals of a 2-D polyline, pointing away from the solid ``inside(points)``."""
    t = v[1:] - v[:-1]
    n = np.stack([t[:, 1], -t[:, 0]], 1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    mid = 0.5 * (v[1:] + v[:-1])
    eps = 1e-6 * max(1.0, float(np.abs(v).max()))
    flip = inside(mid + eps * n)
    n[flip] *= -1
    return n


def points_in_polygon(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule for 2-D points (N, 2) against a closed polygon (M, 2); vectorised."""
    x, y = pts[:, 0][:, None], pts[:, 1][:, None]
    x1, y1 = poly[:, 0][None], poly[:, 1][None]
    x2, y2 = np.roll(poly[:, 0], -1)[None], np.roll(poly[:, 1], -1)[None]
    cond = (y1 > y) != (y2 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return (np.count_nonzero(cond & (x < xc), axis=1) % 2) == 1


def quad(o, e1, e2, normal) -> np.ndarray:
    """Quad vertices from a corner and two edges; ordered o, o+e1, o+e1+e2, o+e2."""
    o, e1, e2 = map(np.asarray, (o, e1, e2))
    return np.array([o, o + e1, o + e1 + e2, o + e2], dtype=float)


def segment_face(name, a, b, normal) -> Face:
    v = np.array([a, b], dtype=float)
    n = np.asarray(normal, dtype=float)
    return Face(name, "segment", v, n, {"normals": n[None]})


def quad_face(name, o, e1, e2, normal) -> Face:
    return Face(name, "quad", quad(o, e1, e2, normal), np.asarray(normal, dtype=float))


def rot2(yaw_deg: float) -> np.ndarray:
    a = np.deg2rad(yaw_deg)
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def read_stl(path) -> np.ndarray:
    """Triangles (n, 3, 3) from an ASCII or binary STL file."""
    data = open(path, "rb").read()
    if data[:5].lower() == b"solid" and b"facet" in data[:1000]:
        verts = [list(map(float, ln.split()[1:4])) for ln in data.decode(errors="replace").splitlines()
                 if ln.strip().startswith("vertex")]
        return np.array(verts, dtype=float).reshape(-1, 3, 3)
    if len(data) < 84:
        raise ValueError(f"{len(data)} bytes: too short for a binary STL header")
    n = int(np.frombuffer(data[80:84], dtype="<u4")[0])
    if len(data) < 84 + n * 50:
        raise ValueError(f"the header announces {n} facets but the file holds {(len(data) - 84) // 50}")
    rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    return np.frombuffer(data[84:84 + n * 50], dtype=rec)["v"].astype(float)
