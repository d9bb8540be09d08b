"""A ParaView collection (.pvd) of a run's VTK snapshots, with each file's physical time.

A plugin writes its snapshots as ``snapshots/<plugin>_NNNNN.vtk`` with the time in the legacy
header's title line (``... t = <seconds> s``); :func:`write_pvd` lists every such file of the
folder, so a resumed run's collection holds the snapshots of both parts. ParaView opens the
``.pvd`` and shows the physical time of each snapshot (File > Open > snapshots/sph.pvd).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from xml.sax.saxutils import quoteattr

_TIME = re.compile(rb"t = ([-+0-9.eE]+) s")


def title(what: str, t: float) -> str:
    """The header title of a snapshot written at time ``t`` [s] (what :func:`write_pvd` reads)."""
    return f"tsunamicase {what} t = {t!r} s"


def snapshot_time(path: Path) -> float | None:
    with open(path, "rb") as f:
        head = f.read(256).split(b"\n")
    m = _TIME.search(head[1]) if len(head) > 1 else None
    return float(m.group(1)) if m else None


def write_pvd(folder: Path, prefix: str) -> Path:
    """Write ``folder/<prefix>.pvd`` listing ``<prefix>_*.vtk`` with their times; return its path."""
    folder = Path(folder)
    entries = []
    for p in sorted(folder.glob(f"{prefix}_*.vtk")):
        t = snapshot_time(p)
        if t is not None:
            entries.append((t, p.name))
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "  <Collection>"]
    lines += [f'    <DataSet timestep="{t!r}" part="0" file={quoteattr(name)}/>' for t, name in sorted(entries)]
    lines += ["  </Collection>", "</VTKFile>", ""]
    out = folder / f"{prefix}.pvd"
    tmp = out.with_suffix(".pvd.tmp")
    tmp.write_text("\n".join(lines))
    os.replace(tmp, out)
    return out
