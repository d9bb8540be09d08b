"""The recurve seawall in SPH and OpenFOAM: per-wave pressures P1-P13 and gauge heights, one figure.

Usage (after the two runs of docs/validation/, "Recurve seawall, SPH and OpenFOAM"):

    python benchmarks/figures/recurve_sph_openfoam.py SPH_RUN_DIR OPENFOAM_RUN_DIR [MORE_RUN_DIRS...] \
        [--after 19] [--cutoff 2] [--png docs/figures/recurve_sph_openfoam.png]

Per run, from its own ``sph.nc`` / ``openfoam.nc`` (the first run is the reference of the ratios):

* gauges: the record after ``--after`` seconds (the ramp of 2 T = 14 s at x0 plus the run
  to the wall) cut into whole periods T; per period the height max - min and the crest
  (max above still water), their means (a zero-crossing count is fragile here: broken
  waves and the reflected wave give secondary crossings);
* pressures: windows one period T long, centred on the solver's own impacts (the largest
  low-pass filtered value of the summed P1-P13 in [after, after + T], then every T: the
  two solvers' waves are not in phase, the v1912 cnoidal inlet has no phase control);
  per window and probe the raw peak, the peak after a 4th-order zero-phase Butterworth
  at ``--cutoff`` Hz (``tsunamicase.compare.lowpass``) and the impulse (integral of p over
  the window); the table gives their means over the complete windows.

Prints a markdown table and writes the PNG (gauge G_toe, P6 and the per-wave peaks along
the recurve face).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import xarray as xr

from tsunamicase.compare import lowpass
from tsunamicase.wave_records import zero_crossing_waves

PROBES = [f"P{i}" for i in range(1, 14)]


def load(run_dir: Path) -> tuple[str, xr.Dataset]:
    for name in ("sph", "openfoam"):
        p = Path(run_dir) / f"{name}.nc"
        if p.is_file():
            return name, xr.load_dataset(p)
    raise SystemExit(f"no sph.nc or openfoam.nc in {run_dir}")


def gauge_stats(ds, after: float, period: float) -> dict[str, dict]:
    t = ds.time.values
    out = {}
    n = int(np.floor((t[-1] - after) / period + 1e-9))
    for g in ds.gauge.values:
        e = ds.elevation.sel(gauge=g).values
        H, crest = [], []
        for i in range(n):
            m = (t >= after + i * period) & (t <= after + (i + 1) * period)
            H.append(np.nanmax(e[m]) - np.nanmin(e[m]))
            crest.append(np.nanmax(e[m]))
        waves = zero_crossing_waves(t, e, after, t[-1])
        out[str(g)] = {"n": n, "H": float(np.mean(H)), "crest": float(np.mean(crest)),
                       "mean": float(np.nanmean(e[t >= after])), "n_zero_crossing": len(waves)}
    return out


def pressure_windows(ds, after: float, period: float, cutoff: float):
    t = ds.time.values
    P = np.nan_to_num(np.stack([ds.pressure.sel(probe=p).values for p in PROBES], 1))
    filt = np.stack([lowpass(t, P[:, i], cutoff)[1] for i in range(P.shape[1])], 1)
    tf = lowpass(t, P[:, 0], cutoff)[0]
    total = filt.sum(1)
    m = (tf >= after) & (tf <= after + period)
    t_star = float(tf[m][np.argmax(total[m])])
    wins = []
    a = t_star - 0.5 * period
    while a + period <= t[-1] + 1e-9:
        wins.append((a, a + period))
        a += period
    rows = []
    for a, b in wins:
        mr = (t >= a) & (t <= b)
        mf = (tf >= a) & (tf <= b)
        rows.append({"window": (a, b), "peak": P[mr].max(0), "filtered": filt[mf].max(0),
                     "impulse": np.trapezoid(P[mr], t[mr], axis=0)})
    return rows, (t, P, tf, filt)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--label", action="append", default=None, help="a label per run (default: the plugin name)")
    ap.add_argument("--after", type=float, default=19.0)
    ap.add_argument("--period", type=float, default=7.0)
    ap.add_argument("--cutoff", type=float, default=2.0)
    ap.add_argument("--png", type=Path,
                    default=Path(__file__).resolve().parents[2] / "docs" / "figures" / "recurve_sph_openfoam.png")
    a = ap.parse_args()
    loaded = [load(r) for r in a.runs]
    labels = a.label or [n for n, _ in loaded]
    data = {lab: ds for lab, (_, ds) in zip(labels, loaded)}
    res = {}
    for name, ds in data.items():
        rows, series = pressure_windows(ds, a.after, a.period, a.cutoff)
        res[name] = {"gauges": gauge_stats(ds, a.after, a.period), "rows": rows, "series": series}
    names = list(data)
    print("cost: " + "; ".join(
        f"{n}: {data[n].attrs.get('n_particles', data[n].attrs.get('n_cells'))} "
        f"{'particles' if 'n_particles' in data[n].attrs else 'cells'}, {data[n].attrs.get('n_steps')} steps, "
        f"{float(data[n].attrs.get('wall_time_s', np.nan)):.0f} s wall, to t = {float(data[n].time[-1]):.2f} s "
        f"({data[n].attrs.get('status')})" for n in names))
    for n in names:
        print(f"{n}: pressure windows " + ", ".join(f"[{w['window'][0]:.2f}, {w['window'][1]:.2f}]"
                                                   for w in res[n]["rows"]))
    print()
    print(f"gauges: per-period windows of {a.period:g} s from {a.after:g} s "
          f"({res[names[0]]['gauges'][str(data[names[0]].gauge.values[0])]['n']} periods)")
    print("| gauge | " + " | ".join(f"{n} H [m] | {n} crest [m] | {n} mean [m]" for n in names) + " | "
          + " | ".join(f"H {n}/{names[0]}" for n in names[1:]) + " |")
    print("|---|" + "---|" * (3 * len(names) + len(names) - 1))
    for g in data[names[0]].gauge.values:
        g = str(g)
        cells = []
        for n in names:
            s = res[n]["gauges"][g]
            cells += [f"{s['H']:.2f}", f"{s['crest']:.2f}", f"{s['mean']:+.2f}"]
        ratios = [res[n]["gauges"][g]["H"] / res[names[0]]["gauges"][g]["H"] for n in names[1:]]
        print(f"| {g} | " + " | ".join(cells) + " | " + " | ".join(f"{r:.2f}" for r in ratios) + " |")
    print()
    print("| probe | " + " | ".join(f"{n} peak [kPa]" for n in names) + " | "
          + " | ".join(f"{n} {a.cutoff:g} Hz peak [kPa]" for n in names) + " | "
          + " | ".join(f"{n} impulse [kPa s]" for n in names) + " | "
          + " | ".join(f"{a.cutoff:g} Hz peak {n}/{names[0]} | impulse {n}/{names[0]}" for n in names[1:]) + " |")
    print("|---|" + "---|" * (3 * len(names) + 2 * (len(names) - 1)))
    means = {n: {k: np.mean([r[k] for r in res[n]["rows"]], 0) for k in ("peak", "filtered", "impulse")}
             for n in names}
    for i, p in enumerate(PROBES):
        v = [means[n]["peak"][i] / 1e3 for n in names] + [means[n]["filtered"][i] / 1e3 for n in names] + \
            [means[n]["impulse"][i] / 1e3 for n in names]
        rr = []
        for n in names[1:]:
            rr += [means[n]["filtered"][i] / means[names[0]]["filtered"][i],
                   means[n]["impulse"][i] / means[names[0]]["impulse"][i]]
        print(f"| {p} | " + " | ".join(f"{x:.1f}" for x in v) + " | " + " | ".join(f"{r:.2f}" for r in rr) + " |")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(9, 9.5))
    palette = ["C0", "C3", "C2", "C1"]
    colors = {n: palette[i % len(palette)] for i, n in enumerate(names)}
    for n, ds in data.items():
        ax[0].plot(ds.time, ds.elevation.sel(gauge="G_toe"), color=colors.get(n), lw=1, label=n)
        t, P, tf, filt = res[n]["series"]
        ax[1].plot(t, P[:, 5] / 1e3, color=colors.get(n), lw=0.5, alpha=0.45)
        ax[1].plot(tf, filt[:, 5] / 1e3, color=colors.get(n), lw=1.4, label=f"{n} ({a.cutoff:g} Hz)")
        z = data[n].probe_position.sel(axis="z").sel(probe=PROBES).values
        ax[2].plot(means[n]["filtered"] / 1e3, z, "o-", color=colors.get(n), label=f"{n} {a.cutoff:g} Hz peak")
        ax[2].plot(means[n]["peak"] / 1e3, z, "x:", color=colors.get(n), label=f"{n} raw peak")
    ax[0].set(ylabel="G_toe elevation [m]", xlabel="t [s]")
    top = max(float(np.nanmax(res[n]["series"][1][:, 5])) for n in names) / 1e3
    ax[1].set(ylabel="P6 [kPa] (raw faint)", xlabel="t [s]", ylim=(-60, 160))
    if top > 160:
        ax[1].text(0.01, 0.92, f"raw peaks up to {top:.0f} kPa (clipped)", transform=ax[1].transAxes, fontsize=8)
    ax[2].set(xlabel="mean per-wave peak pressure [kPa]", ylabel="probe height z [m] (P1 .. P13)")
    for x in ax:
        x.grid(alpha=0.3)
        x.legend(fontsize=8)
    ax[0].set_title("Recurve seawall (case H 4.5 m, T 7 s): SPH piston paddle vs OpenFOAM stream-function inlet "
                    "(H 4.333 m), dp = h = 0.25 m", fontsize=9)
    fig.tight_layout()
    a.png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.png, dpi=110)
    print(f"\nfigure: {a.png}")


if __name__ == "__main__":
    main()
