"""The castellated polyMesh: the grid's cells whose centre lies in the water's space, written directly
as a polyMesh (points, faces, owner, neighbour, boundary) with every face labelled by the patch it lies
on, and read back (:func:`read_polymesh`). Stepped but orthogonal: beds, walls, boxes and section
profiles such as a recurve wall (why orthogonal only: :mod:`mesh`)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .foamdict import loads
from .foamlists import read_list_file
from .grid import INLET, Grid, from_foam, patch_name


@dataclass
class FaceLabeller:
    """Assigns a boundary face (centre, outward normal in OpenFOAM coordinates) to a patch."""

    scene: object
    h: float
    faces: list[tuple[str, object]] = field(default_factory=list)  # (patch, scene Face)

    def __post_init__(self):
        for s in self.scene.structures:
            for fname, f in s.faces.items():
                self.faces.append((patch_name(s.name, fname), f))

    def label(self, c: np.ndarray, n: np.ndarray) -> np.ndarray:
        """Patch names for solid-facing boundary faces (centres c, outward normals n; OpenFOAM coords)."""
        dim = self.scene.dim
        cs, ns = from_foam(c, dim), from_foam(n, dim)
        best = np.full(len(cs), np.inf)
        out = np.array(["walls"] * len(cs), dtype=object)
        for pname, f in self.faces:
            d, fn = _face_distance_normal(f, cs, dim)
            ok = (np.einsum("ij,ij->i", ns, fn) < -0.3) & (d <= 0.75 * self.h) & (d < best)
            out[ok] = pname
            best[ok] = d[ok]
        if self.scene.bed is not None:
            rest = ~np.isfinite(best)
            bz = self.scene.bed_z(cs[:, 0])
            out[rest & (cs[:, -1] <= bz + 0.75 * self.h)] = "bed"
        return out


def _face_distance_normal(f, pts: np.ndarray, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """Distance from points to a scene face and the face's normal nearest each point."""
    if f.kind in ("segment", "polyline"):
        v = f.vertices
        normals = f.extra["normals"]
        dbest = np.full(len(pts), np.inf)
        nbest = np.zeros((len(pts), 2))
        for a, b, nn in zip(v[:-1], v[1:], normals):
            ab = b - a
            t = np.clip(((pts - a) @ ab) / max(ab @ ab, 1e-300), 0, 1)
            d = np.linalg.norm(pts - (a + t[:, None] * ab), axis=1)
            m = d < dbest
            dbest[m] = d[m]
            nbest[m] = nn
        return dbest, nbest
    if f.kind == "quad":
        return f.distance(pts), np.repeat(f.normal[None], len(pts), 0)
    if f.kind == "cylinder":
        c, r = f.extra["center"], f.extra["radius"]
        dxy = pts[:, :2] - c[:2]
        rr = np.maximum(np.linalg.norm(dxy, axis=1), 1e-300)
        z0, z1 = f.extra["z"]
        dz = np.maximum(0, np.maximum(z0 - pts[:, 2], pts[:, 2] - z1))
        n = np.c_[dxy / rr[:, None], np.zeros(len(pts))]
        return np.hypot(np.abs(rr - r), dz), n
    s = f.sample(None if f.kind == "mesh" else 1e9)
    d = np.linalg.norm(pts[:, None, :] - s.points[None], axis=-1)
    k = d.argmin(1)
    return d[np.arange(len(pts)), k], s.normals[k]


@dataclass
class PolyMesh:
    points: np.ndarray
    faces: np.ndarray | list  # (nf, 4) for hexahedral meshes
    owner: np.ndarray
    neighbour: np.ndarray
    patches: dict[str, dict]  # name -> {"type", "nFaces", "startFace"}

    @property
    def n_cells(self) -> int:
        return int(self.owner.max()) + 1 if len(self.owner) else 0

    def _geom(self, idx):
        if isinstance(self.faces, np.ndarray):
            P = self.points[self.faces[idx]]
            c0 = P.mean(1)
            # area vector from the triangles to the centroid estimate
            S = np.zeros((len(idx), 3))
            C = np.zeros((len(idx), 3))
            k = P.shape[1]
            for j in range(k):
                a, b = P[:, j], P[:, (j + 1) % k]
                tri = 0.5 * np.cross(a - c0, b - c0)
                S += tri
                C += np.linalg.norm(tri, axis=1, keepdims=True) * (a + b + c0) / 3
            A = np.linalg.norm(S, axis=1, keepdims=True)
            return C / np.maximum(A, 1e-300), S
        cs, ss = [], []
        for i in idx:
            P = self.points[self.faces[i]]
            c0 = P.mean(0)
            s = np.zeros(3)
            cc = np.zeros(3)
            for j in range(len(P)):
                tri = 0.5 * np.cross(P[j] - c0, P[(j + 1) % len(P)] - c0)
                s += tri
                cc += np.linalg.norm(tri) * (P[j] + P[(j + 1) % len(P)] + c0) / 3
            cs.append(cc / max(np.linalg.norm(s), 1e-300))
            ss.append(s)
        return np.array(cs), np.array(ss)

    def patch_geometry(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Face centres and area vectors (out of the domain) of one patch."""
        p = self.patches[name]
        idx = np.arange(p["startFace"], p["startFace"] + p["nFaces"])
        if len(idx) == 0:
            return np.zeros((0, 3)), np.zeros((0, 3))
        return self._geom(idx)


def read_polymesh(case_dir: Path) -> PolyMesh:
    d = Path(case_dir) / "constant" / "polyMesh"
    pts = read_list_file(d / "points")[1]
    faces = read_list_file(d / "faces")[1]
    owner = read_list_file(d / "owner")[1]
    neighbour = read_list_file(d / "neighbour")[1]
    bnd = _read_boundary(d / "boundary")
    return PolyMesh(pts, faces, owner, neighbour, bnd)


def _read_boundary(path: Path) -> dict[str, dict]:
    from .foamlists import _split_header

    _, body = _split_header(path.read_text())
    m = re.search(r"\d*\s*\(", body)
    inner = body[m.end():body.rindex(")")]
    items = loads("x (" + inner + ");")["x"]
    out = {}
    for name, d in zip(items[0::2], items[1::2]):
        out[str(name)] = {"type": d["type"], "nFaces": int(d["nFaces"]), "startFace": int(d["startFace"])}
    return out


def castellate(scene, grid: Grid, inlet: bool = False) -> tuple[dict, dict]:
    """Active cells, faces, owner/neighbour and patches of the stepped mesh.

    ``inlet``: the x-min end is the wave inlet (patch ``inlet``, type ``patch``).
    Returns (mesh arrays, patch info) ready for :func:`write_polymesh`.
    """
    xs, ys, zs = grid.lines
    nx, ny, nz = grid.shape
    cx, cy, cz = grid.centres()
    X, Y, Z = np.meshgrid(cx, cy, cz, indexing="ij")  # (nx, ny, nz)
    C = np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1)
    inside = scene.inside_solid(from_foam(C, scene.dim)).reshape(nx, ny, nz)
    active = ~inside
    if not active.any():
        raise ValueError("every cell lies inside a structure or below the bed")
    # cell numbering: x fastest, then y, then z (as blockMesh does)
    cid = -np.ones((nx, ny, nz), np.int64)
    order = np.nonzero(active.transpose(2, 1, 0).ravel())[0]  # flat index in (z, y, x) order
    kk, jj, ii = np.unravel_index(order, (nz, ny, nx))
    cid[ii, jj, kk] = np.arange(len(order))
    pid = np.arange((nx + 1) * (ny + 1) * (nz + 1)).reshape(nz + 1, ny + 1, nx + 1).transpose(2, 1, 0)
    PX, PY, PZ = np.meshgrid(xs, ys, zs, indexing="ij")

    def quads(axis, i, j, k):
        """Quad of the face on the + side of cell (i,j,k) along axis, counter-clockwise about +axis."""
        if axis == 0:
            a = i + 1
            return np.stack([pid[a, j, k], pid[a, j + 1, k], pid[a, j + 1, k + 1], pid[a, j, k + 1]], -1)
        if axis == 1:
            b = j + 1
            return np.stack([pid[i, b, k], pid[i, b, k + 1], pid[i + 1, b, k + 1], pid[i + 1, b, k]], -1)
        c = k + 1
        return np.stack([pid[i, j, c], pid[i + 1, j, c], pid[i + 1, j + 1, c], pid[i, j + 1, c]], -1)

    ii, jj, kk = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    own_i, nei_i, q_i = [], [], []
    b_own, b_q, b_ax, b_side = [], [], [], []
    for axis, n_ax in enumerate((nx, ny, nz)):
        sl_lo = [slice(None)] * 3
        sl_hi = [slice(None)] * 3
        sl_lo[axis] = slice(0, n_ax - 1)
        sl_hi[axis] = slice(1, n_ax)
        a = active[tuple(sl_lo)]
        b = active[tuple(sl_hi)]
        I, J, K = ii[tuple(sl_lo)], jj[tuple(sl_lo)], kk[tuple(sl_lo)]
        both = a & b
        q = quads(axis, I[both], J[both], K[both])
        o, n = cid[tuple(sl_lo)][both], cid[tuple(sl_hi)][both]
        own_i.append(o)
        nei_i.append(n)
        q_i.append(q)
        # boundary between active and solid: the active cell owns the face
        m = a & ~b  # + side solid: face normal +axis from owner: keep orientation
        b_own.append(cid[tuple(sl_lo)][m])
        b_q.append(quads(axis, I[m], J[m], K[m]))
        b_ax.append(np.full(m.sum(), axis))
        b_side.append(np.full(m.sum(), 1))
        m = ~a & b  # - side solid: owner is the + cell; reverse the quad so it points -axis
        b_own.append(cid[tuple(sl_hi)][m])
        b_q.append(quads(axis, I[m], J[m], K[m])[:, ::-1])
        b_ax.append(np.full(m.sum(), axis))
        b_side.append(np.full(m.sum(), -1))
        # domain ends
        sl0 = [slice(None)] * 3
        sl0[axis] = 0
        m0 = active[tuple(sl0)]
        I0, J0, K0 = ii[tuple(sl0)][m0], jj[tuple(sl0)][m0], kk[tuple(sl0)][m0]
        idx = [I0, J0, K0]
        idx[axis] = idx[axis] - 1
        b_own.append(cid[tuple(sl0)][m0])
        b_q.append(quads(axis, *idx)[:, ::-1])
        b_ax.append(np.full(m0.sum(), axis))
        b_side.append(np.full(m0.sum(), -2))
        sl1 = [slice(None)] * 3
        sl1[axis] = n_ax - 1
        m1 = active[tuple(sl1)]
        I1, J1, K1 = ii[tuple(sl1)][m1], jj[tuple(sl1)][m1], kk[tuple(sl1)][m1]
        b_own.append(cid[tuple(sl1)][m1])
        b_q.append(quads(axis, I1, J1, K1))
        b_ax.append(np.full(m1.sum(), axis))
        b_side.append(np.full(m1.sum(), 2))
    own = np.concatenate(own_i)
    nei = np.concatenate(nei_i)
    qi = np.concatenate(q_i)
    # upper-triangular order: by owner, then neighbour
    o = np.lexsort((nei, own))
    own, nei, qi = own[o], nei[o], qi[o]
    bo = np.concatenate(b_own)
    bq = np.concatenate(b_q)
    bax = np.concatenate(b_ax)
    bside = np.concatenate(b_side)
    pts_all = np.stack([PX.ravel(order="F"), PY.ravel(order="F"), PZ.ravel(order="F")], 1)
    # pid was laid out with x fastest: flat = i + (nx+1)*(j + (ny+1)*k); ravel(order=F) matches
    Pq = pts_all[bq]
    cen = Pq.mean(1)
    nrm = np.zeros((len(bq), 3))
    nrm[np.arange(len(bq)), bax] = np.sign(bside)
    names = np.empty(len(bq), dtype=object)
    dom = np.abs(bside) == 2
    tank_names = {(0, -2): INLET if inlet else "tank_xmin", (0, 2): "tank_xmax", (1, -2): "tank_ymin",
                  (1, 2): "tank_ymax",
                  (2, -2): "tank_zmin", (2, 2): "atmosphere"}
    for (ax, sd), nm in tank_names.items():
        names[dom & (bax == ax) & (bside == sd)] = nm
    if scene.dim == 2:
        names[bax == 1] = "frontBack"
    solid = ~dom & (bax != 1) if scene.dim == 2 else ~dom
    lab = FaceLabeller(scene, grid.h)
    if solid.any():
        names[solid] = lab.label(cen[solid], nrm[solid])
    order_names = ([INLET if inlet else "tank_xmin", "tank_xmax", "tank_ymin", "tank_ymax", "tank_zmin"]
                   + sorted({n for n in names if n not in tank_names.values() and n != "frontBack"})
                   + ["atmosphere", "frontBack"])
    faces_out = [qi]
    owner_out = [own]
    patches = {}
    start = len(qi)
    for nm in order_names:
        m = names == nm
        if not m.any():
            continue
        sel = np.nonzero(m)[0]
        sel = sel[np.argsort(bo[sel], kind="stable")]
        faces_out.append(bq[sel])
        owner_out.append(bo[sel])
        ptype = "patch" if nm in ("atmosphere", INLET) else "empty" if nm == "frontBack" else "wall"
        patches[nm] = {"type": ptype, "nFaces": int(len(sel)), "startFace": int(start)}
        start += len(sel)
    faces_all = np.concatenate(faces_out)
    owner_all = np.concatenate(owner_out)
    # drop unused points, renumber
    used = np.unique(faces_all)
    remap = -np.ones(len(pts_all), np.int64)
    remap[used] = np.arange(len(used))
    return ({"points": pts_all[used], "faces": remap[faces_all], "owner": owner_all, "neighbour": nei,
             "n_cells": int(len(order))}, patches)


def write_polymesh(case_dir: Path, mesh: dict, patches: dict) -> None:
    d = Path(case_dir) / "constant" / "polyMesh"
    d.mkdir(parents=True, exist_ok=True)
    note = (f"nPoints:{len(mesh['points'])} nCells:{mesh['n_cells']} nFaces:{len(mesh['faces'])} "
            f"nInternalFaces:{len(mesh['neighbour'])}")
    _write_list(d / "points", "vectorField", "points", [f"({p[0]!r} {p[1]!r} {p[2]!r})"
                                                          for p in mesh["points"].tolist()], note)
    _write_list(d / "faces", "faceList", "faces", ["4(" + " ".join(map(str, f)) + ")"
                                                   for f in mesh["faces"].tolist()], note)
    _write_list(d / "owner", "labelList", "owner", list(map(str, mesh["owner"].tolist())), note)
    _write_list(d / "neighbour", "labelList", "neighbour", list(map(str, mesh["neighbour"].tolist())), note)
    items = []
    for nm, p in patches.items():
        body = {"type": p["type"]}
        if p["type"] == "wall":
            body["inGroups"] = ["wall"]
        body["nFaces"] = p["nFaces"]
        body["startFace"] = p["startFace"]
        items += [nm, body]
    from .foamdict import _list_lines, foam_file_text

    lines: list[str] = []
    _list_lines(items, "", lines)
    text = foam_file_text({}, "polyBoundaryMesh", "boundary", "constant/polyMesh")
    head, _, tail = text.rpartition("\n// ")
    (d / "boundary").write_text(head + f"\n{len(patches)}\n" + "\n".join(lines) + "\n\n// " + tail)


def _write_list(path: Path, cls: str, obj: str, items: list[str], note: str) -> None:
    from .foamdict import BANNER, Quoted, dumps

    header = {"version": 2.0, "format": "ascii", "class": cls, "note": Quoted(note),
              "location": Quoted("constant/polyMesh"), "object": obj}
    path.write_text(BANNER + dumps({"FoamFile": header}) + f"\n{len(items)}\n(\n" + "\n".join(items) + "\n)\n")
