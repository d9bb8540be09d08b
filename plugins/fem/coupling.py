"""One-way coupling: fluid probe pressures (or a file, a pulse, a design formula) as FE loads.

Each fluid face is matched to an FE face by their frames (:class:`FaceFrame`): a probe at
in-face coordinates (s1, s2) from the fluid face's bottom-centre anchor loads the FE
face at (scale*s1, scale*s2) from the FE face's anchor, pushing along the FE face's
inward normal. A 3-D probe's tributary square, and a 2-D probe's strip across the FE
face (2-D pressures are per metre of width, applied uniformly across it), are split
into load points about one element apart; each point goes to the nodes by
:func:`loads.map_points`, which conserves force and moment exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .explicit import LoadSet
from .loads import FaceFrame, cch_pressure, column, embed3, fe_face_frame, map_points, pressure_pattern


@dataclass
class Probes:
    """Fluid pressures on one face, in fluid coordinates (3-D; 2-D data embedded at y = 0)."""

    times: np.ndarray          # (nt,)
    pressure: np.ndarray       # (nt, P) [Pa]
    position: np.ndarray       # (P, 3)
    normal: np.ndarray         # (P, 3)
    tributary: np.ndarray      # (P,) m2, or m in 2-D
    two_d: bool
    frame: FaceFrame | None = None


@dataclass
class Loading:
    loads: LoadSet
    duration: float | None
    description: str
    info: dict = field(default_factory=dict)


def _grid_points(frame: FaceFrame, c1, c2, w1, w2, h):
    """Midpoints of a k1 x k2 split of the rectangle centred (c1, c2), size w1 x w2 (FE frame)."""
    k1, k2 = max(1, math.ceil(w1 / h - 1e-9)), max(1, math.ceil(w2 / h - 1e-9))
    a = c1 + w1 * ((np.arange(k1) + 0.5) / k1 - 0.5)
    b = c2 + w2 * ((np.arange(k2) + 0.5) / k2 - 0.5)
    A, B = np.meshgrid(a, b, indexing="ij")
    return frame.to_global(np.stack([A.ravel(), B.ravel()], axis=-1))


def probe_columns(model, fe_face: str, pr: Probes, scale: float = 1.0, layers: int | None = None):
    """Load-pattern columns (one per probe or per layer) and the per-column pressure factor.

    Returns (columns [(dofs, values)], weights (P or L, P) mapping probe pressures to
    column histories, info dict).
    """
    el = model.mesh.face_elements(fe_face)
    fr = fe_face_frame(model, fe_face)
    h = float(np.median(model.char_length[el]))
    width = fr.extent1[1] - fr.extent1[0]
    c1 = 0.5 * (fr.extent1[0] + fr.extent1[1])
    local = pr.frame.to_local(pr.position)                   # (P, 2) fluid in-face coordinates
    cols, out_frac, total = [], 0.0, 0.0
    if layers and abs(fr.n[2]) > 0.5:
        layers = None             # horizontal bands only make sense on walls: a roof keeps its probes
    if layers:
        top = pr.frame.extent2[1]
        edges = np.linspace(0.0, top, layers + 1)
        band = np.clip(np.searchsorted(edges, local[:, 1], side="right") - 1, 0, layers - 1)
        W = np.zeros((layers, len(local)))
        for b in range(layers):
            sel = band == b
            if not sel.any():
                continue
            a = pr.tributary[sel]
            W[b, sel] = a / a.sum()
            s2 = scale * 0.5 * (edges[b] + edges[b + 1])
            hgt = scale * (edges[b + 1] - edges[b])
            pts = _grid_points(fr, c1, s2, width, hgt, h)
            area = (scale * a.sum() * width) if pr.two_d else scale ** 2 * a.sum()
            cols.append(_column(model, el, pts, -fr.n * area / len(pts)))
        keep = W.sum(axis=1) > 0
        return [c for c in cols], W[keep], {"layers": int(keep.sum()), "h": h}
    for p in range(len(local)):
        if pr.two_d:
            pts = _grid_points(fr, c1, scale * local[p, 1], width, scale * pr.tributary[p], h)
            area = scale * pr.tributary[p] * width
        else:
            s = math.sqrt(pr.tributary[p])
            pts = _grid_points(fr, scale * local[p, 0], scale * local[p, 1], scale * s, scale * s, h)
            area = scale ** 2 * pr.tributary[p]
        d, v, score = _column(model, el, pts, -fr.n * area / len(pts), with_score=True)
        cols.append((d, v))
        out_frac += area * float((score > 1 + 1e-6).mean())
        total += area
    return cols, np.eye(len(local)), {"outside_fraction": out_frac / max(total, 1e-300), "h": h}


def _column(model, el, pts, force_each, with_score=False):
    F = np.broadcast_to(force_each, pts.shape).copy()
    d, v, score = map_points(model, el, pts, F)
    c = column(d, v)
    return (c[0], c[1], score) if with_score else c


def fluid_loading(model, pr_by_face: dict[str, Probes], scale: float = 1.0, layers: int | None = None,
                  time_shift: float = 0.0, log=None, auto_start: float | None = None) -> Loading:
    """LoadSet from fluid pressures on several faces (FE face name -> probes).

    ``auto_start`` [s, FE time]: start the analysis that long before the total applied
    force first exceeds 2 % of its peak (the quiet approach of the bore is skipped)."""
    cols, hist, times, info = [], [], None, {}
    for fe_face, pr in pr_by_face.items():
        c, W, inf = probe_columns(model, fe_face, pr, scale, layers)
        cols += c
        hist.append(pr.pressure @ W.T * scale)
        t = (pr.times - time_shift) * math.sqrt(scale)
        if times is not None and (len(t) != len(times) or not np.allclose(t, times)):
            raise ValueError("the loaded faces have different output times")
        times = t
        info[fe_face] = inf
        if log is not None and inf.get("outside_fraction", 0) > 1e-3:
            log.warning("fem: %.1f %% of the load on face '%s' falls outside the FE face (clipped, moment kept)",
                        100 * inf["outside_fraction"], fe_face)
    values = np.concatenate(hist, axis=1)
    if auto_start is not None:
        g = np.array([[np.sum(v[d % 6 == a]) for a in range(3)] for d, v in cols])    # (P, 3) force per unit h
        F = np.linalg.norm(values @ g, axis=1)
        if F.max() > 0:
            first = int(np.argmax(F > 0.02 * F.max()))
            shift = times[first] - auto_start
            times = times - shift
            info["auto_start_shift_s"] = float(shift)
            if log is not None:
                log.info("fem: the load starts at %.4g s (FE time of the data): analysis from %.4g s", times[first]
                         + shift, shift)
    keep = times >= 0.0
    if not keep.all() and keep.any():
        first = np.argmax(keep)
        keep[max(first - 1, 0)] = True
    ls = LoadSet.from_columns(times[keep], values[keep], cols)
    dur = float(times[keep][-1])
    return Loading(ls, dur, f"fluid pressures on {sorted(pr_by_face)}, scale {scale}", info)


def uniform_loading(model, faces, times, values, description) -> Loading:
    el = np.concatenate([model.mesh.face_elements(f) for f in faces])
    if not len(el):
        raise KeyError(f"the FE model has no face among {faces} (faces: {model.mesh.faces})")
    d, v = column(*pressure_pattern(model, el))
    return Loading(LoadSet.from_columns(times, np.asarray(values, float)[:, None], [(d, v)]), None, description)


def design_patterns(model, faces, design) -> list[tuple[str, np.ndarray, float]]:
    """(label, load vector, nominal total force [N]) per bore height of a design load."""
    out = []
    for h in design.bore_heights:
        f = np.zeros(model.ndof)
        for face in faces:
            el = model.mesh.face_elements(face)
            fr = fe_face_frame(model, face)
            p = cch_pressure(h, design.density, design.gravity)
            d, v = pressure_pattern(model, el, lambda x: p((x - fr.anchor) @ fr.e2), order=8)
            np.add.at(f, d.ravel(), v.ravel())
            width = fr.extent1[1] - fr.extent1[0]
        out.append((f"{design.code}_h{h:g}", f, 4.5 * design.density * design.gravity * h * h * width))
    return out


# ---------------------------------------------------------------- sources
def probes_from_dataset(ds, surfaces: list[str] | None, two_d: bool | None = None) -> dict[str, Probes]:
    """Probes per surface from a results dataset (pressure, probe_position, ...).

    ``surfaces``: 'structure.face' names, or structure names meaning all their faces
    (None: every surface in the dataset)."""
    surf = np.asarray(ds["probe_surface"].values).astype(str)
    pos = embed3(np.asarray(ds["probe_position"].values, float))
    is2d = (ds["probe_position"].shape[1] == 2) if two_d is None else two_d
    nrm = embed3(np.asarray(ds["probe_normal"].values, float)) if "probe_normal" in ds else None
    trib = np.asarray(ds["probe_tributary"].values, float)
    p = np.asarray(ds["pressure"].transpose("time", "probe").values, float)
    t = np.asarray(ds["time"].values, float)
    have = sorted(set(surf) - {""})
    wanted = []
    for s in surfaces or have:
        wanted += [s] if "." in s else [h for h in have if h.split(".", 1)[0] == s]
    out = {}
    for s in wanted:
        sel = np.nonzero(surf == s)[0]
        if not len(sel):
            raise KeyError(f"no probes on surface '{s}' (have {sorted(set(surf) - {''})})")
        n = nrm[sel].mean(axis=0) if nrm is not None else np.array([-1.0, 0, 0])
        out[s] = Probes(t, np.nan_to_num(p[:, sel]), pos[sel], np.broadcast_to(n, (len(sel), 3)), trib[sel], is2d)
    return out


def probes_from_csv(path: Path, heights: list[float]) -> Probes:
    """A CSV of time and one pressure column per height (2-D, per metre of width)."""
    data = np.loadtxt(path, delimiter=",", comments="#", skiprows=_header_rows(path))
    t, p = data[:, 0], data[:, 1:]
    z = np.asarray(heights, float)
    if p.shape[1] != len(z):
        raise ValueError(f"{path}: {p.shape[1]} pressure columns but {len(z)} heights")
    edges = np.r_[0.0, 0.5 * (z[1:] + z[:-1]), z[-1] + 0.5 * (z[-1] - z[-2]) if len(z) > 1 else 2 * z[0]]
    pos = np.zeros((len(z), 3))
    pos[:, 2] = z
    return Probes(t, p, pos, np.tile([-1.0, 0, 0], (len(z), 1)), np.diff(edges), True,
                  FaceFrame(np.array([-1.0, 0, 0]), np.array([0, -1.0, 0]), np.array([0, 0, 1.0]), np.zeros(3),
                            (0.0, 0.0), (0.0, float(edges[-1]))))


def _header_rows(path: Path) -> int:
    n = 0
    for line in Path(path).read_text().splitlines():
        s = line.strip()
        if not s or s.startswith("#"):
            n += 1
            continue
        try:
            [float(x) for x in s.split(",")]
            return n
        except ValueError:
            n += 1
    return n


def frame_for(pr: Probes, scene_face=None, anchor=None) -> FaceFrame:
    """Fluid face frame: from the scene face, else from the probes (and an anchor if given)."""
    if scene_face is not None:
        verts = embed3(np.asarray(scene_face.vertices, float).reshape(-1, scene_face.vertices.shape[-1]))
        n = embed3(np.asarray(scene_face.normal if scene_face.normal is not None else pr.normal.mean(0), float))
        fr = FaceFrame.from_points(verts, n)
    else:
        n = pr.normal.mean(axis=0)
        cell = pr.tributary if pr.two_d else np.sqrt(pr.tributary)
        fr = FaceFrame.from_points(pr.position, n)
        loc = fr.to_local(pr.position)
        lo = loc[:, 1] - 0.5 * cell
        fr = FaceFrame(fr.n, fr.e1, fr.e2, fr.anchor + lo.min() * fr.e2, fr.extent1,
                       (0.0, float((loc[:, 1] + 0.5 * cell).max() - lo.min())))
    if anchor is not None:
        a = embed3(np.asarray(anchor, float))
        fr = FaceFrame(fr.n, fr.e1, fr.e2, a, fr.extent1, fr.extent2)
    return fr
