"""Meshes of shells and beams: structured rectangles, stud-wall panels, a house, gmsh.

A :class:`Mesh` is plain arrays. Shell corners run counter-clockwise about the
element normal; ``shell_offsets`` are rigid offsets from the nodes to the shell's
corners (non-zero for the back sheathing of sheath-stud-sheath panels);
``beam_offsets`` put a beam's axis off its nodes (studs behind the sheathing).
Sections, groups and faces are referred to by index into the name lists.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Mesh:
    nodes: np.ndarray
    shells: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.int64))
    shell_offsets: np.ndarray = field(default_factory=lambda: np.zeros((0, 4, 3)))
    shell_section: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    shell_group: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    shell_face: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    beams: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    beam_offsets: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 3)))
    beam_orient: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    beam_section: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    beam_group: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    sections: list[str] = field(default_factory=list)
    groups: list[str] = field(default_factory=list)
    faces: list[str] = field(default_factory=list)

    @property
    def n_nodes(self) -> int:
        return len(self.nodes)

    @property
    def n_shells(self) -> int:
        return len(self.shells)

    @property
    def n_beams(self) -> int:
        return len(self.beams)

    def face_elements(self, name: str) -> np.ndarray:
        if name not in self.faces:
            return np.zeros(0, np.int64)
        return np.nonzero(self.shell_face == self.faces.index(name))[0]

    def section_index(self, name: str) -> int:
        if name not in self.sections:
            self.sections.append(name)
        return self.sections.index(name)

    def group_index(self, name: str) -> int:
        if name not in self.groups:
            self.groups.append(name)
        return self.groups.index(name)

    def face_index(self, name: str) -> int:
        if name not in self.faces:
            self.faces.append(name)
        return self.faces.index(name)


def grid_coords(length: float, h: float, breaks=()) -> np.ndarray:
    """Coordinates 0..length with every break point, intervals subdivided to <= h."""
    pts = np.unique(np.round(np.r_[0.0, length, [b for b in breaks if 0.0 <= b <= length]], 12))
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(np.ceil((b - a) / h - 1e-9)))
        out.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(out)


def merge_nodes(mesh: Mesh, tol: float = 1e-9) -> Mesh:
    """Merge coincident nodes (within ``tol``) and renumber the elements."""
    key = np.round(mesh.nodes / tol).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    new_index = rank[inverse.ravel()]
    mesh.nodes = mesh.nodes[np.sort(first)]
    mesh.shells = new_index[mesh.shells]
    mesh.beams = new_index[mesh.beams]
    return mesh


def rectangle(width: float, height: float, nx: int | None = None, ny: int | None = None, h: float | None = None,
              origin=(0.0, 0.0, 0.0), e1=(1.0, 0.0, 0.0), e2=(0.0, 1.0, 0.0), s=None, r=None,
              section: str = "plate", group: str = "plate", face: str = "front") -> Mesh:
    """A structured ``width x height`` shell rectangle, normal e1 x e2.

    Give ``nx, ny`` (element counts), or ``h`` (size), or the coordinate arrays ``s, r``.
    """
    if s is None:
        s = np.linspace(0.0, width, nx + 1) if nx else grid_coords(width, h)
    if r is None:
        r = np.linspace(0.0, height, ny + 1) if ny else grid_coords(height, h)
    s, r = np.asarray(s, float), np.asarray(r, float)
    o, a, b = (np.asarray(v, float) for v in (origin, e1, e2))
    S, R = np.meshgrid(s, r, indexing="ij")
    nodes = o + S.reshape(-1, 1) * a + R.reshape(-1, 1) * b
    ns, nr = len(s), len(r)
    idx = np.arange(ns * nr).reshape(ns, nr)
    quads = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1).reshape(-1, 4)
    m = Mesh(nodes=nodes)
    m.shells = quads
    m.shell_offsets = np.zeros((len(quads), 4, 3))
    m.shell_section = np.full(len(quads), m.section_index(section))
    m.shell_group = np.full(len(quads), m.group_index(group))
    m.shell_face = np.full(len(quads), m.face_index(face))
    return m


def append(base: Mesh, other: Mesh) -> Mesh:
    """Concatenate ``other`` into ``base`` (node indices shifted, names unified)."""
    off = base.n_nodes

    def remap(arr, names_o, names_b, adder):
        lut = np.array([adder(n) for n in names_o] or [0], np.int64)
        return np.where(arr >= 0, lut[np.maximum(arr, 0)], -1) if len(arr) else arr

    base.nodes = np.vstack([base.nodes, other.nodes])
    base.shells = np.vstack([base.shells, other.shells + off])
    base.shell_offsets = np.concatenate([base.shell_offsets, other.shell_offsets])
    base.shell_section = np.r_[base.shell_section, remap(other.shell_section, other.sections, base.sections,
                                                         base.section_index)].astype(np.int64)
    base.shell_group = np.r_[base.shell_group, remap(other.shell_group, other.groups, base.groups,
                                                     base.group_index)].astype(np.int64)
    base.shell_face = np.r_[base.shell_face, remap(other.shell_face, other.faces, base.faces,
                                                   base.face_index)].astype(np.int64)
    base.beams = np.vstack([base.beams, other.beams + off])
    base.beam_offsets = np.concatenate([base.beam_offsets, other.beam_offsets])
    base.beam_orient = np.vstack([base.beam_orient, other.beam_orient])
    base.beam_section = np.r_[base.beam_section, remap(other.beam_section, other.sections, base.sections,
                                                       base.section_index)].astype(np.int64)
    base.beam_group = np.r_[base.beam_group, remap(other.beam_group, other.groups, base.groups,
                                                   base.group_index)].astype(np.int64)
    return base


def empty_mesh() -> Mesh:
    return Mesh(nodes=np.zeros((0, 3)))


def stud_panel(width: float, height: float, s: np.ndarray, r: np.ndarray, studs, rails, *,
               origin, e1, e2, sheath_thickness: float, stud_depth: float, back_sheathing: bool,
               face: str, double_studs=(), double_rails=()) -> Mesh:
    """A sheathing-on-studs panel; the node plane is the outer sheathing mid-plane.

    ``s`` (along e1, width) and ``r`` (along e2, height) are the grid coordinates,
    which must contain every stud position (``studs``, along s) and rail position
    (``rails``, along r). The outer sheathing (face ``face``, normal e1 x e2, the
    loaded side) is meshed on the grid; studs run along e2 and rails along e1,
    both as beams offset behind the sheathing by half its thickness plus half the
    stud depth. With ``back_sheathing`` a second sheet lies behind the studs; its
    corners on stud or rail lines are the outer nodes with a rigid offset through the
    stud, the others are its own nodes. Section names: ``sheathing``, ``stud``,
    ``stud_double``, ``rail``, ``rail_double``.
    """
    e1, e2 = np.asarray(e1, float), np.asarray(e2, float)
    n = np.cross(e1, e2)
    m = rectangle(width, height, s=s, r=r, origin=origin, e1=e1, e2=e2, section="sheathing",
                  group="sheathing", face=face)
    ns, nr = len(s), len(r)
    idx = np.arange(ns * nr).reshape(ns, nr)
    si = {float(np.round(v, 9)): i for i, v in enumerate(s)}
    ri = {float(np.round(v, 9)): j for j, v in enumerate(r)}
    off = -n * (0.5 * sheath_thickness + 0.5 * stud_depth)
    beams, secs, grps = [], [], []
    stud_cols = [si[float(np.round(v, 9))] for v in studs]
    rail_rows = [ri[float(np.round(v, 9))] for v in rails]
    dbl_s = {si[float(np.round(v, 9))] for v in double_studs}
    dbl_r = {ri[float(np.round(v, 9))] for v in double_rails}
    for i in stud_cols:
        for j in range(nr - 1):
            beams.append((idx[i, j], idx[i, j + 1]))
            secs.append("stud_double" if i in dbl_s else "stud")
            grps.append("stud")
    for j in rail_rows:
        for i in range(ns - 1):
            beams.append((idx[i, j], idx[i + 1, j]))
            secs.append("rail_double" if j in dbl_r else "rail")
            grps.append("rail")
    if beams:
        m.beams = np.array(beams, np.int64)
        m.beam_offsets = np.broadcast_to(off, (len(beams), 2, 3)).copy()
        m.beam_orient = np.broadcast_to(n, (len(beams), 3)).copy()
        m.beam_section = np.array([m.section_index(x) for x in secs], np.int64)
        m.beam_group = np.array([m.group_index(x) for x in grps], np.int64)
    if back_sheathing:
        back_off = -n * (sheath_thickness + stud_depth)
        linked = np.zeros((ns, nr), bool)
        linked[stud_cols, :] = True
        linked[:, rail_rows] = True
        linked[[0, -1], :] = True          # panel edges: tied to the outer frame
        linked[:, [0, -1]] = True
        own = ~linked
        new_ids = -np.ones((ns, nr), np.int64)
        new_ids[own] = m.n_nodes + np.arange(own.sum())
        m.nodes = np.vstack([m.nodes, m.nodes[idx[own]] + back_off])
        node_of = np.where(own, new_ids, idx)
        quads = np.stack([node_of[:-1, :-1], node_of[1:, :-1], node_of[1:, 1:], node_of[:-1, 1:]],
                         axis=-1).reshape(-1, 4)
        lk = np.stack([linked[:-1, :-1], linked[1:, :-1], linked[1:, 1:], linked[:-1, 1:]], axis=-1).reshape(-1, 4)
        offs = np.where(lk[..., None], back_off, 0.0)
        k = len(quads)
        m.shells = np.vstack([m.shells, quads])
        m.shell_offsets = np.concatenate([m.shell_offsets, offs])
        m.shell_section = np.r_[m.shell_section, np.full(k, m.section_index("sheathing"))]
        m.shell_group = np.r_[m.shell_group, np.full(k, m.group_index("sheathing_inner"))]
        m.shell_face = np.r_[m.shell_face, np.full(k, -1)]
    return m


def stud_positions(width: float, spacing: float, ends: bool = True, min_gap: float | None = None) -> list[float]:
    """Studs every ``spacing`` from s = 0, plus one at the far end (a stud closer than
    ``min_gap``, default spacing/4, to the far end is left out: the end stud takes its
    place and no sliver of elements is needed); without ``ends`` the two end studs are
    left out (a neighbouring panel provides them)."""
    gap = 0.25 * spacing if min_gap is None else min_gap
    inner = [p for p in np.arange(0.0, width - 1e-9, spacing) if p < width - gap]
    pos = inner + [width]
    if not ends:
        pos = [p for p in pos if 1e-9 < p < width - 1e-9]
    return [float(np.round(p, 9)) for p in pos]


def wall_panel(width, height, h, *, spacing, sheath_thickness, stud_depth, rails, back_sheathing=False,
               double_ends=True, double_top=True, face="front", h_fine=None, fine_below=None) -> Mesh:
    """A stud wall in the y-z plane at x = 0: width along +y, height along +z, loaded face
    normal -x. ``h_fine`` below ``fine_below`` (m above the base) refines the loaded zone."""
    studs = stud_positions(width, spacing)
    s = grid_coords(width, h, studs)
    if h_fine is not None and fine_below is not None:
        r = np.unique(np.r_[grid_coords(min(fine_below, height), h_fine, [x for x in rails if x <= fine_below]),
                            fine_below + grid_coords(height - fine_below, h,
                                                     [x - fine_below for x in rails if x >= fine_below])])
        r = r[r <= height + 1e-12]
    else:
        r = grid_coords(height, h, rails)
    m = stud_panel(width, height, s, r, studs, rails, origin=(0.0, 0.0, 0.0), e1=(0.0, -1.0, 0.0),
                   e2=(0.0, 0.0, 1.0), sheath_thickness=sheath_thickness, stud_depth=stud_depth,
                   back_sheathing=back_sheathing, face=face,
                   double_studs=(0.0, width) if double_ends else (),
                   double_rails=(height,) if double_top else ())
    m.nodes[:, 1] += width       # e1 = -y from y = width: the panel spans y in [0, width]
    return m


def house(length, width, height, *, h, h_front, spacing, sheath_thickness, stud_depth, back_sheathing=True,
          roof=True, face_names=None) -> Mesh:
    """Four walls and a flat roof: x in [0, length] (flow direction), y in [0, width],
    z in [0, height]; the node planes are the outer sheathing planes. The front wall
    (x = 0, normal -x) and the grid directions it spans (y, z) use ``h_front``.

    Face names default to the box faces of the scene: front (-x), back (+x), right (-y),
    left (+y), top (the roof).
    """
    fn = {"front": "front", "back": "back", "right": "right", "left": "left", "top": "top"}
    fn.update(face_names or {})
    xs = stud_positions(length, spacing)          # global x of the studs of the side walls and the roof joists
    ys = stud_positions(width, spacing)           # global y of the studs of the front and back walls
    gx = grid_coords(length, h, xs)
    gy = grid_coords(width, h_front, ys)
    gz = grid_coords(height, h_front, [])
    X = np.array([1.0, 0, 0])
    Y = np.array([0, 1.0, 0])
    Z = np.array([0, 0, 1.0])
    kw = dict(sheath_thickness=sheath_thickness, stud_depth=stud_depth, back_sheathing=back_sheathing)
    rails = [0.0, height]

    def inner(v, L):
        return [p for p in v if 1e-9 < p < L - 1e-9]

    rev = lambda L, v: sorted(float(np.round(L - p, 9)) for p in v)  # noqa: E731
    panels = [
        # name, origin, e1, e2, s coords (along e1), r coords, studs (s), rails, double end studs
        ("front", (0, width, 0), -Y, Z, width - gy[::-1], gz, rev(width, ys), rails, True),
        ("back", (length, 0, 0), Y, Z, gy, gz, ys, rails, True),
        ("right", (0, 0, 0), X, Z, gx, gz, inner(xs, length), rails, False),
        ("left", (length, width, 0), -X, Z, length - gx[::-1], gz, rev(length, inner(xs, length)), rails, False),
    ]
    m = empty_mesh()
    for name, o, a, b, s, r, studs, rl, dbl in panels:
        L = s[-1]
        p = stud_panel(L, height, s, r, studs, rl, origin=o, e1=a, e2=b, face=fn[name],
                       double_studs=(0.0, L) if dbl else (), double_rails=(height,), **kw)
        append(m, p)
    if roof:
        p = stud_panel(length, width, gx, gy, inner(xs, length), [], origin=(0, 0, height), e1=X, e2=Y,
                       face=fn["top"], **kw)
        append(m, p)
    return merge_nodes(m, tol=1e-7)


def from_gmsh(path: str, section: str = "plate", group: str = "plate", face: str = "front") -> Mesh:
    """Quadrilateral shells from a gmsh .msh file (4-node quads only)."""
    import gmsh

    gmsh.initialize(interruptible=False)
    try:
        gmsh.open(str(path))
        tags, coords, _ = gmsh.model.mesh.getNodes()
        nodes = coords.reshape(-1, 3)
        lut = {int(t): i for i, t in enumerate(tags)}
        types, _, conn = gmsh.model.mesh.getElements(2)
        quads = [np.array([lut[int(t)] for t in c]).reshape(-1, 4) for ty, c in zip(types, conn) if ty == 3]
        if not quads:
            raise ValueError(f"{path}: no 4-node quadrilaterals (recombine the surface mesh)")
    finally:
        gmsh.finalize()
    m = Mesh(nodes=nodes)
    q = np.vstack(quads)
    m.shells = q
    m.shell_offsets = np.zeros((len(q), 4, 3))
    m.shell_section = np.full(len(q), m.section_index(section))
    m.shell_group = np.full(len(q), m.group_index(group))
    m.shell_face = np.full(len(q), m.face_index(face))
    return m
