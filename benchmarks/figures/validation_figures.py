"""Figures of docs/validation/ from run directories (rerun the runs named in the report first).

    python benchmarks/figures/validation_figures.py --front DIR[,DIR...] --wall DIR[,DIR...] --out docs/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from tsunamicase.compare import moving_mean
from tsunamicase.results import read_dataset

DATA = Path(__file__).resolve().parents[3] / "shared" / "data"
G = 9.81


def load_csv(p):
    return np.loadtxt(p, delimiter=",", skiprows=1)


def front_figure(dirs, out):
    fig = Figure(figsize=(6, 4.2))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    a = 0.2
    for d in dirs:
        ds = read_dataset(Path(d) / "sph.nc")
        T = ds.time.values * np.sqrt(2 * G / a)
        ax.plot(T, ds.front_position.values / a, label=f"SPH a/dp = {a / ds.attrs['dp']:.0f}")
    mm = load_csv(DATA / "martin_moyce_1952_surge_front/pysph_martin_moyce_n2_a2.25in.csv")
    ko = load_csv(DATA / "koshizuka_oka_1996_surge_front/pysph_koshizuka_oka_MPS_numerical.csv")
    ax.plot(mm[:, 0], mm[:, 1], "ks", label="Martin & Moyce (1952) exp.")
    ax.plot(ko[:, 0], ko[:, 1], "k--", label="Koshizuka & Oka (1996) MPS")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 5)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x_front / a")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "dambreak_front.png", dpi=110)


def wall_figure(dirs, out):
    fig = Figure(figsize=(7, 4.2))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    H = 0.6
    ref = load_csv(DATA / "buchner_2002_dambreak_wall_pressure/trixiparticles_exp_pressure_sensor_P1.csv")
    ax.plot(ref[:, 0], ref[:, 1], "k", lw=1.5, label="Buchner (2002) P1")
    for d in dirs:
        ds = read_dataset(Path(d) / "sph.nc")
        T = ds.time.values * np.sqrt(G / H)
        P = ds.pressure.sel(probe="P1").values / (1000 * G * H)
        k = max(1, int(round(0.02 / float(ds.time[1] - ds.time[0]))))  # 20 ms running mean for legibility
        Ps = moving_mean(P, k)
        ax.plot(T, Ps, lw=1, label=f"SPH {ds.attrs.get('boundary', 'dbc')} H/dp = {H / ds.attrs['dp']:.0f}")
    ax.set_xlim(2, 7.5)
    ax.set_xlabel("T = t sqrt(g/H)")
    ax.set_ylabel("P1 / (rho g H)  (SPH: 20 ms running mean)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "dambreak_wall_P1.png", dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--front", default="")
    ap.add_argument("--wall", default="")
    ap.add_argument("--out", type=Path, default=Path("docs/figures"))
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    if a.front:
        front_figure(a.front.split(","), a.out)
    if a.wall:
        wall_figure(a.wall.split(","), a.out)


if __name__ == "__main__":
    main()
