"""Run-up on a wall: how high the water stands up a structure's vertical face, at every output.

``requests.runup: [{name, structure, face, at}]`` (this plugin's request; ``at`` only in 3-D: the
horizontal point (x, y) on the face the line runs up from, default the face's centre). Each run-up
line is a vertical line on the face, dp/2 into the fluid (the first fluid layer's centre, so that a
sheet one particle thick is on it), from the face's foot to its top, sampled every dp/2. A sample is
wet by the probes' rule (measure.py): the fluid kernel sum S_f at least 0.5 of the share of the
support the walls leave open, 0.5 (1 - S_s), so the wall and the floor that cut the support do not
make full water read dry. The reading is the top of the lowest wet stretch, scanning up from the
foot (water above a dry gap is a splash against the face, not run-up), refined linearly between the
last wet and the first dry sample, above the still-water level: ``runup(time, runup_line)`` [m],
NaN where the line is dry; water over the face's top reads the last sample, within dp/2 under it.
``runup_max`` and ``runup_max_time`` are its highest value and when.

The elevation gauges (``requests.elevation``) keep the plain rule S_f >= 0.5: within 2h of a wall
they read low, since the wall holds part of their support (tests/unit/test_sph_runup_lines.py
measures it); a run-up line is what measures at a wall.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydantic import Field

from tsunamicase.plugin_api import Strict


class RunupLine(Strict):
    name: str = Field(..., description="run-up line name")
    structure: str = Field("tank", description="structure name, or 'tank' for the tank walls")
    face: str = Field(..., description="a vertical plane face of it (box: front/back/left/right; wall: front/back; "
                      "tank: xmin/xmax/ymin/ymax)")
    at: list[float] | None = Field(None, description="3-D only: the horizontal point (x, y) on the face the line "
                                   "runs up from [m]; default the face's centre")


RunupLines = list[RunupLine]  # the request's type (manifest.toml)


@dataclass
class Lines:
    """The resolved run-up lines: their samples (L, K, dim), each line's valid samples and foot."""

    names: list[str] = field(default_factory=list)
    foot: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (L, dim) on the face, at its foot
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 2)))  # (L, K, dim)
    count: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  # samples of each line (<= K)
    dz: float = 0.0
    still_level: float = 0.0


def resolve_lines(scene, requests: list[RunupLine] | None) -> tuple[Lines, list[tuple[str, str]]]:
    """The lines of the request on the scene's faces, and the (key, message) of each bad one."""
    dim, dp = scene.dim, scene.dp
    by_name = {s.name: s for s in scene.structures}
    if scene.tank is not None:
        by_name["tank"] = scene.tank
    out, problems, lines = Lines(dz=0.5 * dp, still_level=float(scene.gauges.still_level)), [], []
    seen: set[str] = set()
    for i, ln in enumerate(requests or []):
        key = f"requests.runup.{i}"
        if ln.name in seen:
            problems.append((key + ".name", f"a second run-up line named '{ln.name}': names must differ"))
            continue
        seen.add(ln.name)
        ss = by_name.get(ln.structure)
        if ss is None:
            problems.append((key + ".structure", f"no structure named '{ln.structure}' (have {sorted(by_name)})"))
            continue
        f = ss.faces.get(ln.face)
        if f is None:
            problems.append((key + ".face", f"structure '{ln.structure}' has no face '{ln.face}' (faces: "
                                            f"{sorted(ss.faces)})"))
            continue
        if f.kind not in ("segment", "quad"):
            problems.append((key + ".face", f"face '{ln.face}' is a {f.kind}: a run-up line needs a plane face (a "
                                            "segment in 2-D, a quad in 3-D)"))
            continue
        n = np.asarray(f.sample(None).normals[0], float)
        if abs(n[-1]) > 1e-6:
            problems.append((key + ".face", f"face '{ln.face}' is not vertical (normal {np.round(n, 3).tolist()}): "
                                            "run-up is measured up a vertical face"))
            continue
        v = np.asarray(f.vertices, float)
        z0, z1 = float(v[:, -1].min()), float(v[:, -1].max())
        if dim == 2:
            if ln.at is not None:
                problems.append((key + ".at", "a 2-D run-up line runs up the face itself: leave 'at' out"))
                continue
            foot = np.array([v[0, 0], z0])
        else:
            t = np.array([-n[1], n[0]])  # the face's horizontal tangent
            s = v[:, :2] @ t
            c = v[:, :2].mean(0)
            if ln.at is None:
                h = c
            elif len(ln.at) != 2:
                problems.append((key + ".at", f"needs the 2 horizontal coordinates (x, y), got {len(ln.at)}"))
                continue
            else:
                h = np.asarray(ln.at, float)
                h = c + ((h - c) @ t) * t  # onto the face's plane
                if not s.min() - 1e-9 <= h @ t <= s.max() + 1e-9:
                    problems.append((key + ".at", f"{ln.at} is beyond the face's width"))
                    continue
            foot = np.array([h[0], h[1], z0])
        lines.append((ln.name, foot, n, z0, z1))
    if lines:
        k_max = max(int(np.floor((z1 - z0) / out.dz + 1e-9)) for *_, z0, z1 in lines)
        pts = np.zeros((len(lines), max(k_max, 1), dim))
        count = np.zeros(len(lines), int)
        for li, (name, foot, n, z0, z1) in enumerate(lines):
            k = max(int(np.floor((z1 - z0) / out.dz + 1e-9)), 1)
            pts[li, :, :] = foot + 0.5 * dp * n
            pts[li, :, -1] = z0 + out.dz * (1 + np.minimum(np.arange(pts.shape[1]), k - 1))
            count[li] = k
            out.names.append(name)
        out.foot, out.points, out.count = np.array([ln[1] for ln in lines]), pts, count
    return out, problems


def tops(lines: Lines, margin: np.ndarray) -> np.ndarray:
    """The run-up of each line (L,) [m above still water] from the wet margin of its samples (L, K):
    margin >= 0 wet. The top of the lowest wet stretch, refined linearly to the margin's zero above it."""
    out = np.full(len(lines.names), np.nan)
    for li in range(len(lines.names)):
        m = margin[li, :lines.count[li]]
        wet = np.flatnonzero(m >= 0.0)
        if wet.size == 0:
            continue
        k = wet[0]
        while k + 1 < m.size and m[k + 1] >= 0.0:
            k += 1
        z = lines.points[li, k, -1]
        if k + 1 < m.size:
            z += lines.dz * m[k] / (m[k] - m[k + 1])
        out[li] = z - lines.still_level
    return out


def highest(t: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The highest run-up of each line over the outputs (L,) and its time (L,), NaN for a line never wet."""
    top, when = np.full(r.shape[1], np.nan), np.full(r.shape[1], np.nan)
    for li in range(r.shape[1]):
        ok = np.flatnonzero(np.isfinite(r[:, li]))
        if ok.size:
            k = ok[np.argmax(r[ok, li])]
            top[li], when[li] = r[k, li], t[k]
    return top, when
