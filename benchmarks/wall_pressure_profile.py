"""The impulse profile up the far wall of Buchner's dam break, SPH against OpenFOAM on the same scene
(issue 26: "within 15 % of OpenFOAM's at every height", 0.02-0.30 m every 0.02 m).

    python benchmarks/wall_pressure_profile.py [--out runs/wall_profile] [--hdp 30] [--workers 2]
                                               [--only NAME ...] [--table-only]

Each run is ``cases/dambreak_wall_2d.yaml`` at dp = 0.6 m / hdp to 1.2 s with point probes Z02 .. Z30
on the wall (x = 3.22 m, z = 0.02 .. 0.30 m); OpenFOAM (``--only openfoam``, cells_per_dp 0.6 as in
tests/verification/test_openfoam_vs_sph.py, and 1 and 2) on the same scene is the reference
(``--ref``, default the 0.6 run). Per height, as that
test does (tsunamicase.signals): the arrival is where the 20 Hz filtered OpenFOAM series first reaches
10 % of its filtered peak (one level for both solvers), the impulse the raw series' integral over 0.5 s
from each series' own arrival. Prints a Markdown table (impulse per height, SPH / OpenFOAM - 1) and
writes it to OUT/wall_pressure_profile.md, with the worst and mean |deviation| over the heights and
the impulse summed over them (a stand-in for the wall-force impulse below 0.31 m); "wall" is each
run's own wall time, one thread each.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
H = 0.6
HEIGHTS = [round(0.02 * k, 2) for k in range(1, 16)]
# name -> (plugin to run, extra --set)
CONFIGS = {
    "openfoam": ("openfoam", ["requests.crosscheck=[openfoam]", "solver.openfoam.cells_per_dp=0.6"]),
    "openfoam_cpd1": ("openfoam", ["requests.crosscheck=[openfoam]", "solver.openfoam.cells_per_dp=1"]),
    "openfoam_cpd2": ("openfoam", ["requests.crosscheck=[openfoam]", "solver.openfoam.cells_per_dp=2"]),
    "sph": ("sph", ["solver.sph.shifting=null"]),
    "sph_shift": ("sph", ["solver.sph.shifting={}"]),
    "sph_shift_c20": ("sph", ["solver.sph.shifting={}", "solver.sph.coef_sound=20"]),
    "sph_c20": ("sph", ["solver.sph.shifting=null", "solver.sph.coef_sound=20"]),
}


def probes() -> str:
    return "[" + ", ".join(f"{{name: Z{round(z * 100):02d}, at: [3.22, {z}]}}" for z in HEIGHTS) + "]"


def run(name: str, out: Path, hdp: int) -> None:
    plugin, extra = CONFIGS[name]
    args = [sys.executable, "-m", "tsunamicase", "run", str(ROOT / "cases" / "dambreak_wall_2d.yaml"),
            "--out", str(out / name), "--overwrite", "-q", "--threads", "1", "--only", plugin]
    for s in [f"resolution.dp={H / hdp:.6g}", "time.end=1.2", f"requests.pressure={probes()}",
              "requests.force=[]", *extra]:
        args += ["--set", s]
    print(f"[{name}] start", flush=True)
    r = subprocess.run(args, capture_output=True, text=True)
    print(f"[{name}] exit {r.returncode}", flush=True)
    if r.returncode:
        print(r.stdout[-2000:], r.stderr[-2000:])


def wall_time(ds) -> float:
    for k in ("wall_time_total_s", "wall_time_s"):
        if k in ds.attrs:
            return float(ds.attrs[k])
    return float("nan")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "wall_profile")
    ap.add_argument("--hdp", type=int, default=30)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--ref", default="openfoam", help="the run the others are scored against")
    ap.add_argument("--table-only", action="store_true", help="tabulate the runs in OUT, run nothing")
    a = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from tsunamicase.results import read_dataset
    from tsunamicase.signals import Series, Settings, lowpass, series_metrics

    if not a.table_only:
        with ThreadPoolExecutor(a.workers) as ex:
            list(ex.map(lambda n: run(n, a.out, a.hdp), a.only or list(CONFIGS)))
    files = {n: a.out / n / ("openfoam.nc" if CONFIGS[n][0] == "openfoam" else "sph.nc") for n in CONFIGS}
    ds = {n: read_dataset(f) for n, f in files.items() if f.is_file()}
    if a.ref not in ds:
        print(f"no run {a.ref} in", a.out)
        return 1
    st = Settings(cutoff_hz=20.0, threshold=0.1, impulse_window_s=0.5)
    names = [f"Z{round(z * 100):02d}" for z in HEIGHTS]
    imp: dict[str, list[float]] = {}
    for n, d in ds.items():
        imp[n] = []
        for p in names:
            of = ds[a.ref]
            s_of = Series("openfoam", "pressure", p, of.time.values, of.pressure.sel(probe=p).values)
            _, f, _ = lowpass(s_of.t, s_of.v, st.cutoff_hz)
            s = Series(n, "pressure", p, d.time.values, d.pressure.sel(probe=p).values)
            imp[n].append(series_metrics(s, st.threshold * float(np.max(f)), st)["impulse"])
    ref = np.array(imp[a.ref])
    head = "| z [m] | " + " | ".join(f"{n} [Pa s]" if n == a.ref else n for n in ds) + " |"
    lines = [f"H/dp {a.hdp}; the other columns: impulse / {a.ref}'s - 1", "", head,
             "|" + "---|" * (len(ds) + 1)]
    for k, z in enumerate(HEIGHTS):
        cells = [f"{ref[k]:.0f}" if n == a.ref else f"{imp[n][k] / ref[k] - 1:+.0%}" for n in ds]
        lines.append(f"| {z:.2f} | " + " | ".join(cells) + " |")
    dev = {n: np.array(imp[n]) / ref - 1 for n in ds if n != a.ref}
    # the sum over the heights stands in for the wall-force impulse below 0.31 m
    for label, f in (("worst", lambda d: np.max(np.abs(d))), ("mean of \\|dev\\|", lambda d: np.mean(np.abs(d))),
                     ("sum over the heights", lambda d: np.sum(ref * d) / np.sum(ref))):
        cells = ["" if n == a.ref else (f"{f(dev[n]):+.0%}" if label.startswith("sum") else f"{f(dev[n]):.0%}")
                 for n in ds]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines.append("| wall [s] | " + " | ".join(f"{wall_time(d):.0f}" for d in ds.values()) + " |")
    text = "\n".join(lines)
    print(text)
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "wall_pressure_profile.md").write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
