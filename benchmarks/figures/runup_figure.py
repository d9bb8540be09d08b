"""The breaking run-up figure of docs/validation/: R/d against resolution, and the shoreline's climb.

    python benchmarks/figures/runup_figure.py --table benchmarks/figures/data/runup_breaking.csv RUN [RUN ...] \
        --figure docs/figures/runup_breaking.png

RUN: directories of cases/runup_synolakis_2d.yaml runs at H/d = 0.3 (tests/verification/
test_sph_runup.py's ``flume``). For each run the script prints R/d by the test's own measure
(``runup``: the shoreline's rise from the still water's shoreline as the wave finds it, along the
1:19.85 slope), with d/dp, the integrator and the beach's end x (the case's tank), and draws

* left: R/d against d/dp for every run given and every row of ``--table`` (runs whose directories
  are gone; columns d_dp, integrator, beach_end_m, R_d and lower_bound, 1 where the tongue reached
  the beach's end wall and R_d is a bound, as docs/validation/'s tables give them),
  beside the fit to Synolakis' measurements at H/d 0.3 (``tsunamicase.measures.fit_near``, as the test) and the
  issue's 15 % band;
* right: the shoreline's rise over the still water's shoreline, (x_s - x_ref) / 19.85 / d, against
  t sqrt(g/d), for the runs given.
"""

from __future__ import annotations

import argparse
import csv
import tomllib
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

ROOT = Path(__file__).resolve().parents[2]
from tsunamicase.caseio import load_text  # noqa: E402
from tsunamicase.measures import fit_near, shoreline_runup  # noqa: E402
from tsunamicase.results import read_dataset  # noqa: E402

DATA = ROOT.parent / "shared" / "data"
# the CI breaking test's target (docs/validation/results.toml, which the test reads too): the beach, H/d
# and its reference fit's window
TARGET = {r["id"]: r for r in tomllib.loads((ROOT / "docs" / "validation" / "results.toml").read_text())["row"]}[
    "runup_breaking"]
D, SLOPE, HD, HALF_WIDTH = TARGET["depth"], TARGET["slope"], TARGET["hd"], TARGET["half_width"]


def runup(ds):
    """The test's measure: the shoreline's rise over the slope, the toe gauge G_x20 giving the crest's passage."""
    return shoreline_runup(ds.front_position.values, ds.elevation.sel(gauge="G_x20").values, SLOPE)


def lab_runup(data_dir, hd, half_width):
    lab = np.loadtxt(data_dir / "synolakis_1987_solitary_runup_1in19.85/Lab_runup.txt", comments="#")
    return fit_near(lab, hd, half_width)
MARK = {"symplectic": "o", "verlet": "s"}
SHIFT = {"symplectic": -0.4, "verlet": 0.4}  # d/dp offsets that keep the two integrators' markers apart


def run_row(run: Path) -> dict:
    ds = read_dataset(run / "sph.nc")
    case = load_text((run / "case.yaml").read_text())
    R, x_ref, i_max = runup(ds)
    return {"run": run.name, "d_dp": round(D / float(ds.attrs["dp"]), 1), "lower_bound": False,
            "integrator": str(ds.attrs["integrator"]), "beach_end_m": float(case.raw["domain"]["tank"]["max"][0]),
            "R_d": R / D, "x_ref": x_ref, "t_max": float(ds.time[i_max]), "ds": ds}


def table_rows(path: Path) -> list[dict]:
    with path.open() as f:
        return [{"d_dp": float(r["d_dp"]), "integrator": r["integrator"], "beach_end_m": float(r["beach_end_m"]),
                 "R_d": float(r["R_d"]), "lower_bound": r["lower_bound"] == "1"} for r in csv.DictReader(f)]


def by_resolution(rows: list[dict]) -> dict[tuple[str, float], list[float]]:
    """R/d of the runs at each (integrator, d/dp)."""
    out: dict[tuple[str, float], list[float]] = {}
    for r in rows:
        out.setdefault((r["integrator"], r["d_dp"]), []).append(r["R_d"])
    return dict(sorted(out.items()))


def figure(rows: list[dict], runs: list[dict], ref: float, out: Path) -> None:
    fig = Figure(figsize=(11, 4.2))
    FigureCanvasAgg(fig)
    ax, bx = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    for a in (ax, bx):
        a.axhspan(0.85 * ref, 1.15 * ref, color="0.88", label="fit ± 15 %")
        a.axhline(ref, color="k", lw=1.2, label=f"Synolakis (1987), fit at H/d {HD}: {ref:.3f}")
    for integ in MARK:
        sel = [r for r in rows + runs if r["integrator"] == integ]
        if not sel:
            continue
        x = np.array([r["d_dp"] for r in sel]) + SHIFT[integ]
        y = np.array([r["R_d"] for r in sel])
        bound = np.array([r["lower_bound"] for r in sel])
        line, = ax.plot(x[~bound], y[~bound], MARK[integ], mfc="none", label=f"SPH, {integ} (one run a beach)")
        if bound.any():
            ax.plot(x[bound], y[bound], "^", color=line.get_color(), label=f"SPH, {integ}: at least (end wall)")
    for (integ, q), y in by_resolution(rows + runs).items():
        ax.plot(q + SHIFT[integ], np.mean(y), MARK[integ], color="k", ms=4)
    ax.set_xlabel("d / dp")
    ax.set_ylabel("R / d")
    ax.set_title("breaking run-up, H/d 0.3: runs and their means (black)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    for r in runs:
        ds = r["ds"]
        T = ds.time.values * np.sqrt(9.81 / D)
        rise = (ds.front_position.values - r["x_ref"]) / SLOPE / D
        bx.plot(T, rise, lw=1, label=f"d/dp {r['d_dp']:.0f}, {r['integrator']}, beach to {r['beach_end_m']:g} m")
    bx.set_ylim(bottom=-0.05)
    bx.set_xlim(left=25.0)  # the wave reaches the still shoreline at t sqrt(g/d) ~ 31
    bx.set_xlabel("t sqrt(g/d)")
    bx.set_ylabel("(x_s - x_ref) / (19.85 d)")
    bx.set_title("shoreline's rise along the slope", fontsize=9)
    bx.legend(fontsize=7, loc="upper left")
    bx.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="*", type=Path)
    ap.add_argument("--table", type=Path, help="CSV of measured runs whose directories are gone")
    ap.add_argument("--figure", type=Path)
    a = ap.parse_args()
    ref = lab_runup(DATA, HD, HALF_WIDTH)
    runs = [run_row(r) for r in a.runs]
    for r in runs:
        print(f"{r['run']}: d/dp {r['d_dp']:.0f} {r['integrator']} beach to {r['beach_end_m']:g} m: "
              f"R/d {r['R_d']:.3f} ({r['R_d'] / ref - 1:+.1%}) at t = {r['t_max']:.2f} s")
    rows = table_rows(a.table) if a.table else []
    for (integ, q), y in by_resolution(rows + runs).items():
        print(f"{integ} d/dp {q:.0f}: {len(y)} runs, mean R/d {np.mean(y):.3f} ({np.mean(y) / ref - 1:+.1%})")
    if a.figure:
        figure(rows, runs, ref, a.figure)
        print("wrote", a.figure)


if __name__ == "__main__":
    main()
