"""Tables 5.2 and 5.3 of the reference study (THESIS_FACTS case 3) from cube_bore_3d run directories.

    python benchmarks/figures/cube_tables.py runs/cube_bore_3d [more run dirs ...] [--figure PNG]

For each run: yaw, H/h0 and aisle width read from the run's own case; the peak pressure on each
cube face normalised by rho g h0 (raw, and of its 0.05 s moving mean, model scale; the latter also
over the probes more than h from the face's vertical edges, whose kernel support reaches round the
edge into the flow along the next face),
the face forces, and the wave/bore quantities of Table 5.3 (offshore maximum elevation over the
gauges H1-H7, offshore maximum speed at U_off, onshore bore maximum depth at B1 and speed at U1).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import yaml

from tsunamicase.compare import moving_mean
from tsunamicase.results import read_dataset

THESIS_52 = {  # (aisle in D, H/h0) -> {yaw: P/(rho g h0)}, THESIS_FACTS Table 5.2
    (2, 0.5): {0: 2.913, 30: 1.548, 45: 1.167, 60: 0.672}, (2, 0.3): {0: 2.459, 30: 0.942, 45: 0.537, 60: 0.377},
    (2, 0.1): {0: 0.136, 30: 0.094, 45: 0.096, 60: 0.077}, (1, 0.5): {0: 3.036, 30: 2.018, 45: 1.539, 60: 0.928},
    (1, 0.3): {0: 1.889, 30: 0.747, 45: 0.400, 60: 0.405}, (1, 0.1): {0: 0.293, 30: 0.117, 45: 0.075, 60: 0.087},
}
THESIS_53 = {  # H/h0 -> offshore max elevation, offshore max velocity, bore max height, bore max velocity
    0.5: (0.70, 3.94, 0.32, 5.65), 0.3: (0.40, 2.13, 0.20, 4.05), 0.1: (0.15, 0.68, 0.11, 1.19)}
SMOOTH_S = 0.05  # moving-mean window of the "smoothed" peak [s, model scale]
EXPOSED_DEG = 89.0  # a face whose normal is within this angle of the incoming flow faces it
MARK = {0.5: ("o", "--"), 0.3: ("^", ":"), 0.1: ("v", "-.")}  # H/h0 -> SPH marker, thesis line style


def case_parameters(ds) -> dict:
    case = yaml.safe_load(ds.attrs["case_yaml"])
    sw = case["wave"]["solitary_piston"]
    box = case["structures"][0]["box"]
    tank = case["domain"]["tank"]
    h0 = float(sw["depth"])
    width = float(tank["max"][1]) - float(tank["min"][1])
    aisle = (width - float(box["size"][1])) / 2.0
    return dict(h0=h0, ratio=float(sw["height"]) / h0, yaw=float(box.get("yaw_deg", 0.0)),
                aisle_D=aisle / float(box["size"][0]), rho=float(case.get("fluid", {}).get("density", 1000.0)),
                g=float(case.get("fluid", {}).get("gravity", 9.81)))


def smooth(x, t) -> np.ndarray:
    """The SMOOTH_S moving mean of a series sampled at times t (no overshoot at the impact's rise)."""
    return moving_mean(x, round(SMOOTH_S / (t[1] - t[0])))


def front_force(ds) -> np.ndarray:
    return ds.force.sel(surface=[s for s in ds.surface.values if str(s).endswith("front")][0]).values


def off_edge(ds, sel) -> np.ndarray:
    """Of a vertical face's probes (mask ``sel``), those more than the run's h from its vertical edges:
    there the sample's kernel support reaches round the edge (all of a horizontal face's probes)."""
    n = ds.probe_normal.values[sel].mean(axis=0)
    pos = ds.probe_position.values[sel]
    if abs(n[-1]) > 0.5:
        return np.ones(len(pos), bool)
    s = pos[:, 0] * -n[1] + pos[:, 1] * n[0]  # along the face, horizontally
    cells = np.diff(np.unique(np.round(s, 9)))
    half_cell = 0.5 * float(cells.min()) if cells.size else 0.0
    edge_dist = np.minimum(s - s.min(), s.max() - s) + half_cell
    return edge_dist > float(ds.attrs["h"])


def face_peaks(ds, par) -> dict:
    """Per face: raw peak and 0.05 s-mean peak P/(rho g h0), the 0.05 s-mean peak more than h from
    the vertical edges, and the peak force."""
    t = ds.time.values
    out = {}
    norm = par["rho"] * par["g"] * par["h0"]
    for surf in ds.surface.values:
        sel = ds.probe_surface.values == surf
        p = ds.pressure.values[:, sel]
        filt = np.array([smooth(p[:, j], t).max() for j in range(p.shape[1])])
        inner = off_edge(ds, sel)
        out[str(surf).split(".")[-1]] = (float(p.max()) / norm, float(filt.max()) / norm,
                                         float(filt[inner].max()) / norm if inner.any() else float("nan"),
                                         float(ds.force.sel(surface=surf).values.max()))
    return out


def face_angles(ds) -> dict:
    """Per face, the angle [deg] between its outward normal and the incoming flow's direction (-x)."""
    out = {}
    for surf in ds.surface.values:
        n = ds.probe_normal.values[ds.probe_surface.values == surf].mean(axis=0)
        nx = -n[0] / max(float(np.linalg.norm(n)), 1e-12)
        out[str(surf).split(".")[-1]] = float(np.degrees(np.arccos(np.clip(nx, -1.0, 1.0))))
    return out


def bore_quantities(ds) -> tuple[float, float, float, float]:
    """Offshore max elevation and speed; the onshore bore's depth and speed before the cube's reflection
    reaches B1/U1 (0.5 m in front of the cube): up to 0.1 s after the front-face force passes 2 % of its peak."""
    t = ds.time.values
    off = [str(n) for n in ds.gauge.values if str(n).startswith("H")]
    elev_off = float(ds.elevation.sel(gauge=off).values.max())
    speed = np.linalg.norm(ds.velocity.values, axis=2)
    vp = [str(n) for n in ds.vprobe.values]
    u_off = float(speed[:, vp.index("U_off")].max())
    f = front_force(ds)
    before = t <= (t[int(np.argmax(f >= 0.02 * f.max()))] + 0.1 if f.max() > 0 else t[-1])
    bore_h = float(ds.elevation.sel(gauge="B1").values[before].max())
    u_on = float(speed[before, vp.index("U1")].max())
    return elev_off, u_off, bore_h, u_on


def figure(runs: list, path: Path) -> None:
    """Front-face force (raw and 0.05 s mean) over time per run, and the exposed faces' 0.05 s-mean
    peak P/(rho g h0) against the angle of their normal to the flow, beside Table 5.2.
    ``runs``: (directory, sph dataset, case parameters, face angles, face peaks) per run."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 4.2))
    FigureCanvasAgg(fig)
    ax_f, ax_p = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    thesis_done = set()
    for _, ds, par, angles, peaks in runs:
        t = ds.time.values
        f = front_force(ds)
        label = f"yaw {par['yaw']:g}, H/h0 {par['ratio']:g}"
        line, = ax_f.plot(t, f / 1e3, lw=0.5, alpha=0.4)
        ax_f.plot(t, smooth(f, t) / 1e3, color=line.get_color(), lw=1.5, label=label)
        key = (round(par["aisle_D"]), round(par["ratio"], 1))
        marker, style = MARK.get(key[1], ("o", "--"))
        for face, (_, filt, _, _) in peaks.items():
            if angles[face] < EXPOSED_DEG:
                ax_p.plot(angles[face], filt, marker, color=line.get_color())
        if key in THESIS_52 and key not in thesis_done:
            thesis_done.add(key)
            yaws = sorted(THESIS_52[key])
            ax_p.plot(yaws, [THESIS_52[key][y] for y in yaws], "k" + style, marker="s", mfc="none",
                      label=f"thesis Table 5.2 (aisle {key[0]} D, H/h0 {key[1]:g})")
    ax_f.set(xlabel="t [s]", ylabel="front-face force [kN] (thin: raw, thick: 0.05 s mean)",
             xlim=(4.0, max(float(r[1].time[-1]) for r in runs)))
    ax_f.legend(fontsize=8)
    ax_p.set(xlabel="angle of the face normal to the flow [deg]", ylabel="peak P/(rho g h0), 0.05 s mean")
    ax_p.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--figure", type=Path, default=None, help="also write the comparison figure (PNG) here")
    args = ap.parse_args()
    runs = []
    for d in args.runs:  # each run read and reduced once, for the tables and the figure
        ds = read_dataset(d / "sph.nc")
        par = case_parameters(ds)
        runs.append((d, ds, par, face_angles(ds), face_peaks(ds, par)))
    if args.figure is not None:
        figure(runs, args.figure)
    print("| run | dp | yaw | H/h0 | aisle | face | P/(rho g h0) raw | 0.05 s mean | 0.05 s mean, > h from the edges "
          "| thesis | peak force [N] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    rows53 = []
    for d, ds, par, angles, peaks in runs:
        ref = THESIS_52.get((round(par["aisle_D"]), round(par["ratio"], 1)), {})
        for face, (raw, filt, inner, force) in peaks.items():
            # Table 5.2 is keyed by the angle between the face's normal and the flow (+x): the yawed
            # cube's front face and, at 30-60 deg, the side face turned towards the flow
            thesis = ref.get(int(round(angles[face])), None) if angles[face] < EXPOSED_DEG else None
            print(f"| {d.name} | {ds.attrs['dp']} | {par['yaw']:g} | {par['ratio']:g} | {par['aisle_D']:g} D | {face} "
                  f"| {raw:.3f} | {filt:.3f} | {inner:.3f} | {'' if thesis is None else thesis} | {force:.4g} |")
        rows53.append((d.name, par["ratio"], bore_quantities(ds)))
    print()
    print("| run | H/h0 | offshore max elevation [m] | offshore max speed [m/s] | onshore bore max depth [m] "
          "| onshore bore max speed [m/s] |")
    print("|---|---|---|---|---|---|")
    for name, ratio, q in rows53:
        th = THESIS_53.get(round(ratio, 1))
        cells = [f"{v:.3g}" + (f" ({t})" if th else "") for v, t in zip(q, th or q)]
        print(f"| {name} | {ratio:g} | " + " | ".join(cells) + " |")
    print("\n(thesis values in brackets; thesis dp = 0.05 m)")


if __name__ == "__main__":
    main()
