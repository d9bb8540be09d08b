"""SPHERIC Test 2 (Kleefsman et al. 2005): SPH runs of cases/kleefsman_3d.yaml against the measured series.

    tsunamicase run cases/kleefsman_3d.yaml --set resolution.dp=0.025 --out runs/kleefsman_dp0025
    python benchmarks/figures/kleefsman_compare.py runs/kleefsman_dp0025 [more runs] --figure docs/figures/kleefsman.png

Prints, per run, a markdown table: for the box-front probes P1-P4 the first-impact peak [kPa] and
its time, the arrival time (first sample above 1 kPa), the mean pressure over the quasi-steady
stage 0.6-2.0 s and the RMS difference from the measurement over 0.35-2.0 s; for the gauges
H1-H4 the arrival (first sample above 0.02 m; H4 stands in the reservoir and has none), the
mean depth over 0-2 s and the RMS difference. A shorter run ends every window at its end time,
for both series. The measurement is the official 1 kHz series; the
SPH series is sampled at the case's output interval (5 ms), so its raw peak can miss a spike
shorter than that, and the measured peak is also given as a 5 ms mean.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from tsunamicase.compare import first_sample_above, moving_mean
from tsunamicase.results import read_dataset

DATA = Path(__file__).resolve().parents[3] / "shared" / "data" / "kleefsman_2005_spheric_test2"
PROBES = ["P1", "P2", "P3", "P4"]
GAUGES = ["H1", "H2", "H3", "H4"]
STEADY = (0.6, 2.0)  # s, the quasi-steady loading after the impact
COMPARE_P = (0.35, 2.0)  # s, from just before the impact
COMPARE_H = (0.0, 2.0)


def experiment() -> dict[str, np.ndarray]:
    d = np.loadtxt(DATA / "kleefsman_test2_experiment.csv", delimiter=",", skiprows=1)
    cols = ["time"] + [f"P{i}" for i in range(1, 9)] + GAUGES
    return {c: d[:, i] for i, c in enumerate(cols)}


def window_mean(t: np.ndarray, y: np.ndarray, lo: float, hi: float) -> float:
    sel = (t >= lo) & (t <= hi)
    return float(np.mean(y[sel]))


def rms_difference(t_sim, y_sim, t_exp, y_exp, lo, hi) -> float:
    """RMS of sim - exp on the simulation's samples in [lo, hi] (the measurement interpolated)."""
    sel = (t_sim >= lo) & (t_sim <= min(hi, t_exp[-1]))
    return float(np.sqrt(np.mean((y_sim[sel] - np.interp(t_sim[sel], t_exp, y_exp)) ** 2)))


def compare(ds, exp) -> list[tuple]:
    """Rows (name, quantity values for SPH and measurement) for P1-P4 and H1-H4."""
    t, te = ds.time.values, exp["time"]
    end = float(t[-1])  # every window ends with the run, for both series
    steady, cmp_p, cmp_h = ((lo, min(hi, end)) for lo, hi in (STEADY, COMPARE_P, COMPARE_H))
    n5 = max(1, int(round(0.005 / float(np.median(np.diff(te))))))
    rows = []
    for p in PROBES:
        ys = ds.pressure.sel(probe=p).values
        ye = exp[p]
        first = (t <= 1.0), (te <= 1.0)
        i, j = int(np.argmax(np.where(first[0], ys, -np.inf))), int(np.argmax(np.where(first[1], ye, -np.inf)))
        rows.append((p, {
            "peak_kPa": (ys[i] / 1e3, ye[j] / 1e3, float(np.max(moving_mean(ye, n5)[first[1]])) / 1e3),
            "t_peak_s": (float(t[i]), float(te[j])),
            "arrival_s": (first_sample_above(t, ys, 1e3), first_sample_above(te, ye, 1e3)),
            "steady_kPa": (window_mean(t, ys, *steady) / 1e3, window_mean(te, ye, *steady) / 1e3),
            "rms_kPa": rms_difference(t, ys, te, ye, *cmp_p) / 1e3,
        }))
    for g in GAUGES:
        ys = ds.elevation.sel(gauge=g).values
        ye = exp[g]
        rows.append((g, {
            "arrival_s": (first_sample_above(t, ys, 0.02), first_sample_above(te, ye, 0.02)) if g != "H4" else None,
            "mean_m": (window_mean(t, ys, *cmp_h), window_mean(te, ye, *cmp_h)),
            "rms_m": rms_difference(t, ys, te, ye, *cmp_h),
        }))
    return rows


def table(name: str, ds, rows) -> str:
    a = ds.attrs
    out = [f"### {name}: dp = {a['dp']} m, {a['n_fluid']} fluid + {a['n_boundary']} boundary particles, "
           f"{a['n_steps']} steps, {float(a['wall_time_s']):.0f} s wall", "",
           "| probe | peak SPH / exp (5 ms mean) [kPa] | t_peak SPH / exp [s] | arrival SPH / exp [s] "
           "| mean 0.6 s-end SPH / exp [kPa] | RMS diff 0.35 s-end [kPa] |", "|---|---|---|---|---|---|"]
    for n, r in rows:
        if n.startswith("P"):
            pk, tp, ar, st = r["peak_kPa"], r["t_peak_s"], r["arrival_s"], r["steady_kPa"]
            out.append(f"| {n} | {pk[0]:.2f} / {pk[1]:.2f} ({pk[2]:.2f}) | {tp[0]:.3f} / {tp[1]:.3f} "
                       f"| {ar[0]:.3f} / {ar[1]:.3f} | {st[0]:.2f} / {st[1]:.2f} | {r['rms_kPa']:.2f} |")
    out += ["", "| gauge | arrival SPH / exp [s] | mean depth 0-end SPH / exp [m] | RMS diff 0-end [m] |",
            "|---|---|---|---|"]
    for n, r in rows:
        if n.startswith("H"):
            ar = "—" if r["arrival_s"] is None else f"{r['arrival_s'][0]:.3f} / {r['arrival_s'][1]:.3f}"
            out.append(f"| {n} | {ar} | {r['mean_m'][0]:.3f} / {r['mean_m'][1]:.3f} | {r['rms_m']:.3f} |")
    return "\n".join(out)


def figure(runs, exp, path: Path) -> None:
    fig = Figure(figsize=(11, 7.5))
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 4, sharex=True)
    end = max(float(ds.time[-1]) for _, ds in runs)
    sel = exp["time"] <= end
    for ax, p in zip(axes[0], PROBES):
        ax.plot(exp["time"][sel], exp[p][sel] / 1e3, "k", lw=0.8, label="measured")
        for name, ds in runs:
            ax.plot(ds.time, ds.pressure.sel(probe=p) / 1e3, lw=1.0, label=f"SPH dp {ds.attrs['dp']} m")
        ax.set_title(p)
        ax.set_ylabel("p [kPa]")
    for ax, g in zip(axes[1], GAUGES):
        ax.plot(exp["time"][sel], exp[g][sel], "k", lw=0.8, label="measured")
        for name, ds in runs:
            ax.plot(ds.time, ds.elevation.sel(gauge=g), lw=1.0, label=f"SPH dp {ds.attrs['dp']} m")
        ax.set_title(g)
        ax.set_ylabel("depth [m]")
        ax.set_xlabel("t [s]")
    axes[0][0].legend(fontsize=8)
    for row in axes:
        for ax in row:
            ax.grid(alpha=0.3)
    fig.suptitle("SPHERIC Test 2 (Kleefsman et al. 2005): box-front pressures P1-P4 and gauges H1-H4")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run directories holding sph.nc")
    ap.add_argument("--figure", type=Path, help="write the P1-P4 / H1-H4 figure here (PNG)")
    args = ap.parse_args()
    exp = experiment()
    runs = [(str(d), read_dataset(d / "sph.nc")) for d in args.runs]
    for name, ds in runs:
        print(table(name, ds, compare(ds, exp)))
        print()
    if args.figure:
        figure(runs, exp, args.figure)
        print("wrote", args.figure)


if __name__ == "__main__":
    main()
