"""Where the run-up's swash is, from the VTK snapshots of a cases/runup_synolakis_2d.yaml run.

    tsunamicase run cases/runup_synolakis_2d.yaml --out RUN --set 'requests.snapshots={interval: 0.02}' ...
    python benchmarks/figures/runup_swash.py RUN

For every snapshot: the shoreline x_s as the run-up measure takes it (the furthest fluid particle
within 2 dp of the bed line), the fluid cluster that holds it (particles linked when less than
2 dp apart: its size and mean speed up the slope), and the swash's lowest height over the bed
line on the dry beach (x > 0.1 m). Last, the furthest shoreline over the run for other distances
from the bed than the measure's 2 dp, its rise over the bed R as a fraction of the still-water
depth d. The bed is the run's own (its case's bathymetry, ``Scene.bed_z``); heights are taken
along the bed's normal.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import xarray as xr
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from tsunamicase.caseio import load_text
from tsunamicase.scene import resolve


def read_vtk(path: Path) -> dict[str, np.ndarray]:
    """The particles of a snapshot written by tsunamicase_sph.output.write_vtk (2-D: x and z)."""
    raw = path.read_bytes()
    out, i = {}, 0

    def line():
        nonlocal i
        j = raw.index(b"\n", i)
        s, i = raw[i:j].decode(), j + 1
        return s

    while i < len(raw):
        s = line()
        if s.startswith("POINTS"):
            n = int(s.split()[1])
            out["pos"] = np.frombuffer(raw, ">f8", 3 * n, i).reshape(n, 3)[:, [0, 2]]
            i += 24 * n
        elif s.startswith("VERTICES"):
            i += 8 * n
        elif s.startswith("VECTORS"):
            out[s.split()[1]] = np.frombuffer(raw, ">f8", 3 * n, i).reshape(n, 3)[:, [0, 2]]
            i += 24 * n
        elif s.startswith("SCALARS"):
            line()  # LOOKUP_TABLE
            out[s.split()[1]] = np.frombuffer(raw, ">f8", n, i)
            i += 8 * n
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path)
    a = ap.parse_args()
    ds = xr.open_dataset(a.run / "sph.nc")
    dp = float(ds.attrs["dp"])
    scene = resolve(load_text(ds.attrs["case_yaml"]))
    d = scene.still_water[0][0] - float(scene.bed_z(np.array([scene.tank_lo[0]]))[0])
    interval = float(scene.snapshot_interval)
    reach: dict[float, float] = {}
    print("t [s]  x_s [m]  cluster  u [m/s]  swash's lowest height over the dry beach [dp]")
    for f in sorted((a.run / "snapshots").glob("sph_*.vtk")):
        snap = read_vtk(f)
        t = int(f.stem.split("_")[1]) * interval
        fluid = snap["kind"] == 0
        p, v = snap["pos"][fluid], snap["velocity"][fluid]
        bed = scene.bed_z(p[:, 0])
        slope = (scene.bed_z(p[:, 0] + 0.5 * dp) - scene.bed_z(p[:, 0] - 0.5 * dp)) / dp
        height = (p[:, 1] - bed) / np.sqrt(1.0 + slope**2) / dp  # along the bed's normal, in dp
        for k in (1.0, 1.5, 1.8, 2.0, 3.0):
            if np.any(height < k):
                reach[k] = max(reach.get(k, -np.inf), float(p[height < k, 0].max()))
        near = height < 2.0
        if not near.any():
            continue
        tip = int(np.argmax(np.where(near, p[:, 0], -np.inf)))
        pairs = cKDTree(p).query_pairs(2.0 * dp, output_type="ndarray")
        adj = sp.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(p),) * 2)
        _, label = connected_components(adj, directed=False)
        cluster = label == label[tip]
        dry = p[:, 0] > 0.1
        lowest = f"{height[dry].min():.2f}" if dry.any() else "-"
        print(f"{t:5.2f}  {p[tip, 0]:7.3f}  {cluster.sum():7d}  "
              f"{v[cluster, 0].mean():7.2f}  {lowest}")
    x0 = float(ds.front_position.values[0])
    print(f"furthest shoreline by distance from the bed line (rise from x_s(0) = {x0:.3f} m, / d):")
    for k, x in sorted(reach.items()):
        rise = float(scene.bed_z(np.array([x]))[0] - scene.bed_z(np.array([x0]))[0])
        print(f"  within {k:.1f} dp: x = {x:.3f} m, R/d = {rise / d:.3f}")


if __name__ == "__main__":
    main()
