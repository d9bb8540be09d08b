"""Stage 2 of the case: the probes placed on the mesh and controlDict's function objects.

:func:`write_functions` (run once constant/polyMesh exists) picks the sampling faces or
cell centres of every pressure probe (:func:`_bracket_2d`, :func:`_bracket_3d`,
:func:`_cell_weights`), the alpha.water columns of the gauges and the surge front, and
the forces objects of planar surfaces; it rewrites controlDict with the patchProbes,
probes and forces objects and saves the plan (``tsunamicase.json``, :class:`caseinfo.CaseInfo`)
that :mod:`parser` reads. The pressure convention is in :mod:`casewriter`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import mesh as M
from .caseinfo import CaseInfo
from .casewriter import control_dict
from .foamdict import Quoted, write_foam_file


def _bracket_2d(cen: np.ndarray, p: np.ndarray, n: np.ndarray, h: float) -> list[tuple[int, float]]:
    """Faces (index, weight) whose linear interpolation gives the value at p on a 2-D patch.

    cen: face centres (x, z); p: probe (x, z); n: normal of the face at p. Faces are the
    ones lying within h/2 of the line through p along the face; the two that bracket p
    along the face are interpolated linearly; a probe beyond the last face takes it.
    """
    t = np.array([n[1], -n[0]]) if np.linalg.norm(n) > 0 else np.array([0.0, 1.0])
    d = cen - p
    s = d @ t
    off = np.abs(d @ (n if np.linalg.norm(n) > 0 else np.array([1.0, 0.0])))
    near = np.nonzero(off <= 0.5 * h + 1e-9 * max(1.0, h))[0]
    dist = np.linalg.norm(d, axis=1)
    if len(near) == 0:
        return [(int(dist.argmin()), 1.0)]
    j0 = near[np.abs(s[near]).argmin()]
    if abs(s[j0]) <= 1e-9 * max(1.0, h) or len(near) < 2:
        return [(int(j0), 1.0)]
    below = near[s[near] < 0]
    above = near[s[near] > 0]
    if len(below) == 0 or len(above) == 0:
        return [(int(j0), 1.0)]
    a = below[s[below].argmax()]
    b = above[s[above].argmin()]
    if s[b] - s[a] > 2.5 * h:  # a gap in the patch (the face is split): nearest only
        return [(int(j0), 1.0)]
    w = float(-s[a] / (s[b] - s[a]))
    return [(int(a), 1.0 - w), (int(b), w)]


def _bracket_3d(cen: np.ndarray, p: np.ndarray, n: np.ndarray, h: float) -> list[tuple[int, float]]:
    """Faces (index, weight) interpolating bilinearly to p on a grid-aligned 3-D patch.

    For a face whose normal lies along a grid axis the patch faces near p form a grid in
    the two other axes: the four faces around p get bilinear weights. Otherwise, or when
    one of the four is missing (an edge or a gap), the nearest face alone.
    """
    dist = np.linalg.norm(cen - p, axis=1)
    nearest = [(int(dist.argmin()), 1.0)]
    nn = np.abs(np.asarray(n, float))
    if len(nn) != 3 or nn.max() < 0.999:
        return nearest
    ax = int(nn.argmax())
    others = [a for a in range(3) if a != ax]
    tol = 1e-9 * max(1.0, h)
    near = np.nonzero(np.abs(cen[:, ax] - p[ax]) <= 0.5 * h + tol)[0]
    if len(near) == 0:
        return nearest
    brackets = []
    for a in others:
        c = np.unique(np.round(cen[near, a], 12))
        lo, hi = c[c <= p[a] + tol], c[c >= p[a] - tol]
        if len(lo) == 0 or len(hi) == 0:  # beyond the patch's last faces along this axis: take the edge row
            edge = float(hi.min() if len(lo) == 0 else lo.max())
            brackets.append([(edge, 1.0)])
            continue
        c0, c1 = float(lo.max()), float(hi.min())
        if c1 - c0 > 2.5 * h:
            return nearest
        t = 0.0 if c1 - c0 < tol else (p[a] - c0) / (c1 - c0)
        brackets.append([(c0, 1.0 - t), (c1, t)] if c1 - c0 >= tol else [(c0, 1.0)])
    out: dict[int, float] = {}
    for c0, w0 in brackets[0]:
        for c1, w1 in brackets[1]:
            if w0 * w1 <= 1e-12:
                continue
            on = (np.abs(cen[near, others[0]] - c0) < tol + 1e-9) & (np.abs(cen[near, others[1]] - c1) < tol + 1e-9)
            m = near[on]
            if len(m) == 0:
                return nearest
            j = int(m[0])
            out[j] = out.get(j, 0.0) + w0 * w1
    return list(out.items()) or nearest


def _sample_plan(scene, pm: M.PolyMesh, info: CaseInfo):
    """Per scene probe: which sampling locations on which patch, with weights."""
    dim = scene.dim
    walls = [n for n, p in pm.patches.items() if p["type"] == "wall"]
    geo = {n: pm.patch_geometry(n) for n in walls}
    per_patch: dict[str, list[list[float]]] = {}
    interior: list[list[float]] = []
    probes = []
    for i, name in enumerate(scene.probes.names):
        p = scene.probes.position[i]
        nrm = scene.probes.normal[i]
        label = scene.probes.surface[i]
        pf = M.to_foam(p, dim)[0]
        meta = {"normal": np.asarray(nrm, float).tolist(), "weight": float(scene.probes.weight[i]),
                "surface": label}
        if np.linalg.norm(nrm) == 0 or not walls:
            interior.append(pf.tolist())
            probes.append({"name": name, "samples": [["interior", len(interior) - 1, 1.0]], "z": float(pf[2]),
                           "position": pf.tolist(), "sampled": [pf.tolist()], **meta})
            continue
        samples, sampled, patch = _wall_samples(p, nrm, label, geo, per_patch, info.h, dim)
        probes.append({"name": name, "samples": samples, "z": float(pf[2]), "position": pf.tolist(),
                       "sampled": sampled, "patch": patch, **meta})
    sensors = []
    ss = scene.sensors
    for k, name in enumerate(ss.names):  # each face point sampled as its probe is, weighted by its area
        i = ss.probe[k]
        samples, sampled = [], []
        for j in np.flatnonzero(ss.owner == k):
            smp, loc, _ = _wall_samples(ss.points[j], ss.normals[j], scene.probes.surface[i], geo, per_patch,
                                        info.h, dim)
            samples += [[fo, col, w * float(ss.weight[j])] for fo, col, w in smp]
            sampled += loc
        sensors.append({"name": name, "samples": samples, "sampled": sampled,
                        "position": M.to_foam(scene.probes.position[i], dim)[0].tolist(),
                        "diameter": float(ss.diameter[k])})
    info.sensors, info.sensor_rate = sensors, ss.rate
    return per_patch, interior, probes, geo


def _wall_samples(p, nrm, label, geo, per_patch, h, dim):
    """(samples [[fo, column, weight]], sampled locations, patch) of a point on a wall: the patch faces
    around it (the face's own patch where the probe names one, else the nearest wall patch)."""
    pf = M.to_foam(p, dim)[0]
    patch = None
    if label:
        struct, face = label.split(".", 1)
        cand = M.patch_name(struct, face) if struct != "tank" else f"tank_{face}"
        if cand in geo and len(geo[cand][0]):
            patch = cand
    if patch is None:  # nearest wall face of any wall patch
        best = np.inf
        for n_, (c, _) in geo.items():
            if len(c) == 0:
                continue
            d = np.linalg.norm(c - pf, axis=1).min()
            if d < best:
                best, patch = d, n_
    cen, S = geo[patch]
    if dim == 2:
        picks = _bracket_2d(M.from_foam(cen, 2), p, nrm, h)
    else:
        picks = _bracket_3d(cen, pf, nrm, h)
    locs = per_patch.setdefault(patch, [])
    samples, sampled = [], []
    for j, w in picks:
        loc = cen[j].tolist()
        if loc in locs:
            col = locs.index(loc)
        else:
            locs.append(loc)
            col = len(locs) - 1
        samples.append([f"pressure_{patch}", col, w])
        sampled.append(loc)
    return samples, sampled, patch


def _cell_weights(grid: M.Grid, p: np.ndarray, active) -> list[tuple[list[float], float]]:
    """Cell centres around a point (OpenFOAM coords) and their multilinear weights.

    Axes with a single cell (the 2-D y layer) take that cell. A centre inside a solid
    (``active(centre)`` False) is dropped and the remaining weights renormalised.
    """
    per_axis = []
    for ax, c in enumerate(grid.centres()):
        if len(c) == 1:
            per_axis.append([(c[0], 1.0)])
            continue
        k = int(np.clip(np.searchsorted(c, p[ax]) - 1, 0, len(c) - 2))
        t = float(np.clip((p[ax] - c[k]) / (c[k + 1] - c[k]), 0.0, 1.0))
        per_axis.append([(c[k], 1.0 - t), (c[k + 1], t)])
    out = []
    for a in per_axis[0]:
        for b in per_axis[1]:
            for d in per_axis[2]:
                w = a[1] * b[1] * d[1]
                if w > 1e-12:
                    out.append(([float(a[0]), float(b[0]), float(d[0])], w))
    keep = [(loc, w) for loc, w in out if active(np.array([loc]))[0]]
    if not keep:
        keep = [max(out, key=lambda x: x[1])]
    tot = sum(w for _, w in keep)
    return [(loc, w / tot) for loc, w in keep]


def write_functions(scene, case_dir: Path, options: dict, info: CaseInfo, grid: M.Grid) -> CaseInfo:
    """Place the probes on the mesh and write controlDict's function objects."""
    case_dir = Path(case_dir)
    pm = M.read_polymesh(case_dir)
    info.n_cells = pm.n_cells
    per_patch, interior, probes, geo = _sample_plan(scene, pm, info)

    def active(pts):
        return ~scene.inside_solid(M.from_foam(pts, scene.dim))

    every_step = {"writeControl": "timeStep", "writeInterval": 1}
    fos: dict = {}
    for patch, locs in per_patch.items():
        fos[f"pressure_{patch}"] = {"type": "patchProbes", "libs": [Quoted("libsampling.so")], "patch": patch,
                                    "fields": ["p"], "probeLocations": locs, **every_step}
    # interior probes: multilinear interpolation between the surrounding cell centres
    int_locs: list[list[float]] = []
    for pr in probes:
        if pr["samples"][0][0] != "interior":
            continue
        samples, sampled = [], []
        for loc, w in _cell_weights(grid, np.array(pr["position"]), active):
            if loc not in int_locs:
                int_locs.append(loc)
            samples.append(["pressure_interior", int_locs.index(loc), w])
            sampled.append(loc)
        pr["samples"], pr["sampled"] = samples, sampled
    if int_locs:
        fos["pressure_interior"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["p"],
                                    "probeLocations": int_locs, **every_step}
    info.probes = probes
    # gauges: alpha.water at every cell centre of the vertical column through the gauge;
    # the water depth is sum(alpha * dz) (interfaceHeight is not in v1912)
    gauges = []
    g_locs: list[list[float]] = []
    if len(scene.gauges.names):
        xc, yc, zc = grid.centres()
        zl = grid.lines[2]
        dz = np.diff(zl)
        for k, gname in enumerate(scene.gauges.names):
            x = scene.gauges.position[k]
            p3 = np.array([x[0], 0.0 if scene.dim == 2 else x[1], zc[0]])
            columns = []
            for loc, w in _cell_weights(grid, p3, lambda pts: np.ones(len(pts), bool)):
                if loc[2] != zc[0] and len(zc) > 1:
                    continue  # only the horizontal weights (the column's foot)
                col = np.stack([np.full(len(zc), loc[0]), np.full(len(zc), loc[1]), zc], 1)
                wet = active(col)
                cols = []
                for q in np.nonzero(wet)[0]:
                    g_locs.append(col[q].tolist())
                    cols.append(len(g_locs) - 1)
                base = float(zl[np.nonzero(wet)[0][0]]) if wet.any() else float(zl[-1])
                columns.append({"cols": cols, "dz": dz[wet].tolist(), "base": base, "w": w, "x": loc[0],
                                "y": loc[1]})
            tot = sum(c["w"] for c in columns)
            for c in columns:
                c["w"] /= tot
            gauges.append({"name": gname, "columns": columns, "position": np.asarray(x, float).tolist(),
                           "still_level": float(scene.gauges.still_level)})
        fos["elevation"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["alpha.water"],
                            "probeLocations": g_locs, **every_step}
    info.gauges = gauges
    # surge front: alpha.water in the lowest fluid cell of every column; the front is the
    # outer face of the farthest column with alpha >= 0.5 (cell-size resolution), in the
    # direction the water runs (away from the side of the tank holding the water blocks)
    info.front = None
    if scene.front_axis is not None:
        ax = 0 if scene.front_axis == 0 else 1
        xc, yc, zc = grid.centres()
        lines = grid.lines[ax]
        half = {float(c): 0.5 * (b - a) for a, b, c in zip(lines[:-1], lines[1:], grid.centres()[ax])}
        mid = 0.5 * (float(scene.tank_lo[scene.front_axis]) + float(scene.tank_hi[scene.front_axis]))
        wc = [0.5 * (lo[scene.front_axis] + hi[scene.front_axis]) for lo, hi in scene.water_blocks]
        sign = -1.0 if wc and np.mean(wc) > mid else 1.0
        locs, along = [], []
        ys = yc if scene.dim == 3 else yc[:1]
        for x in xc:
            for y in ys:
                col = np.stack([np.full(len(zc), x), np.full(len(zc), y), zc], 1)
                wet = np.nonzero(active(col))[0]
                if len(wet):
                    locs.append(col[wet[0]].tolist())
                    c = float(x if ax == 0 else y)
                    along.append(c + sign * half[c])
        if locs:
            fos["front"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["alpha.water"],
                            "probeLocations": locs, **every_step}
            start = [float(lo[scene.front_axis] if sign < 0 else hi[scene.front_axis])
                     for lo, hi in scene.water_blocks]
            info.front = {"axis": int(scene.front_axis), "along": along, "sign": sign,
                          "start": (min(start) if sign < 0 else max(start)) if start else float(along[0])}
    # surfaces: planar faces with their own patch use the forces object; others sum panel probes
    surfaces = []
    for label, idx in scene.surfaces.items():
        struct, face = label.split(".", 1)
        sface = scene.structure(struct).faces[face]
        patch = M.patch_name(struct, face) if struct != "tank" else f"tank_{face}"
        planar = sface.normal is not None and patch in geo and len(geo[patch][0]) > 0
        if planar:
            cen, S = geo[patch]
            inward = -M.to_foam(np.asarray(sface.normal, float)[None], scene.dim)[0]
            inward /= np.linalg.norm(inward)
            corr = (info.rho_air * info.g * (cen[:, 2:3] * S)).sum(0)  # N: gauge correction, + to the FO force
            fos[f"force_{patch}"] = {"type": "forces", "libs": [Quoted("libforces.so")], "patches": [patch],
                                     "rho": "rho", "p": "p", "U": "U", "CofR": [0.0, 0.0, 0.0], **every_step}
            surfaces.append({"label": label, "method": "forces", "fo": f"force_{patch}", "direction": inward.tolist(),
                             "air_correction": corr.tolist(), "patch": patch})
        else:
            surfaces.append({"label": label, "method": "panels", "probes": [int(i) for i in idx],
                             "weights": [float(scene.probes.weight[i]) for i in idx]})
    info.surfaces = surfaces
    cd = control_dict(scene, options, fos or None)
    write_foam_file(case_dir / "system" / "controlDict", cd, obj="controlDict", location="system")
    info.save(case_dir)
    return info
