"""docs/choosing_a_resolution.md: what accuracy costs, measured, for the quantities engineers use.

    python benchmarks/choosing_a_resolution.py [--out runs/choosing] [--workers 2] [--only TITLE ...]

Each quantity is a ``tsunamicase bench`` (a sweep over spacing x boundary x integrator x viscosity,
tsunamicase/bench.py) against an experiment; the page holds, per quantity, the table of every point
(error, wall time with and without compiling, particles) and a paragraph naming the cheapest point
within +-5 % and +-10 %. What is not measured yet is listed as such. Measured on this machine (named
on the page); the points run two at a time on 2 cores, one thread each. ``--only`` reruns the named
quantities and keeps the page's other sections as they are (each says when it was measured).
"""

from __future__ import annotations

import argparse
import datetime as dt
import math
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VISCOSITY = {"artificial": {"artificial": 0.01}, "laminar_sps": {"artificial": None, "laminar_sps": True}}

BUCHNER = ROOT.parent / "shared" / "data" / "buchner_2002_dambreak_wall_pressure" / \
    "trixiparticles_exp_pressure_sensor_P1.csv"
WALL_GRID = {"resolution.dp": [0.04, 0.02, 0.01], "solver.sph.boundary": ["dbc", "mdbc"]}
WALL_SETS = ["time.end=1.2", "solver.sph.shifting=null"]  # as measured, before the case took shifting
WALL_READING = ("Buchner's P1 (z = 0.16 m) on the far wall, impulse over 0.5 s after arrival (compare's "
                "definitions; the case declares the 20 Hz filter). Only the spacing and the wall model are "
                "swept here, without the case's particle shifting (measured before the case took it): the "
                "sound speed, the Riemann fluxes, the sensor and the shifting are measured in "
                "docs/validation/dam_breaks.md. The SPH impact at P1 is too weak at every spacing and with "
                "either wall: with mDBC its impulse converges towards the experiment's as dp shrinks (-65, -44, "
                "-31 %), with DBC it does not (-37, -67, -59 %); use mDBC, and read the P1 impulse as a lower "
                "bound. The wall's total load converges faster than the pressure at one height (the force "
                "impulse with mDBC is within 8 % of the finest run's at dp = 0.02 m).")
# quantity -> (case, overrides, metric, reference CSV or None, time scale, value scale, what the reference is,
#              reading[, grid])
QUANTITIES = {
    "dam-break surge front": (
        "dambreak_2d.yaml", ["time.end=0.4", "references=[]"], "front_position:front:rms",
        ROOT / "data" / "references" / "martin_moyce_1952_n2_a2.25in.csv", 0.100964, 0.2,
        "Martin & Moyce (1952), n^2 = 2; RMS difference of the front over the run, relative to the "
        "experiment's largest front position in that time",
        "Against the experiment the error grows as dp shrinks, for every formulation: the SPH front "
        "converges to the inviscid solution, which runs ahead of the experiment's (its gate release and "
        "bed friction are not modelled; docs/validation/dam_breaks.md). The coarse points come closer "
        "through numerical dissipation, not accuracy: choose the spacing from the first table, the "
        "discretisation error against the finest run of the same formulation, and read the second as the "
        "model's error against this experiment."),
    "Buchner P1 impulse": (
        "dambreak_wall_2d.yaml", WALL_SETS, "pressure:P1:impulse", BUCHNER, math.sqrt(0.6 / 9.81),
        1000 * 9.81 * 0.6, "Buchner (2002) P1, the impulse of the record over the same window", WALL_READING,
        WALL_GRID),
    "Buchner P1 filtered peak": (
        "dambreak_wall_2d.yaml", WALL_SETS, "pressure:P1:peak_filtered", BUCHNER, math.sqrt(0.6 / 9.81),
        1000 * 9.81 * 0.6, "Buchner (2002) P1 after the same 20 Hz filter", WALL_READING, WALL_GRID),
    "wall-force impulse": (
        "dambreak_wall_2d.yaml", WALL_SETS, "force:tank.xmax:impulse", None, 1.0, 1.0,
        "no measured force: the finest run only", "The force on the far wall per metre of width, "
        "the sum of its panel's pressures; its impulse over 0.5 s after arrival.", WALL_GRID),
}
NOT_YET = ["solitary-wave height after travel (solitary_flat_2d)", "a coarse Kleefsman P1 (kleefsman_3d)"]


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import os

    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def answer(rows, tol: float) -> str:
    ok = [r for r in rows if math.isfinite(r.error) and abs(r.error) <= tol and r.status == "completed"]
    if not ok:
        return f"no point of this sweep is within ±{tol:.0%}"
    best = min(ok, key=lambda r: r.wall_time_s)
    return (f"±{tol:.0%}: dp = {best.dp:g} m with {best.formulation} ({best.error:+.1%}, {best.size:,} particles, "
            f"{best.wall_time_s:.0f} s on this machine, {best.wall_time_loop_s:.0f} s without compiling)")


def previous_sections(doc: Path) -> dict[str, str]:
    """The page's sections by title (what --only leaves as it was)."""
    if not doc.is_file():
        return {}
    parts = doc.read_text().split("\n## ")[1:]
    return {p.split("\n", 1)[0].strip(): ("## " + p).rstrip() + "\n" for p in parts}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "choosing")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--dp", default="0.02,0.01,0.005", help="spacings [m]")
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "choosing_a_resolution.md")
    ap.add_argument("--only", nargs="*", default=None, help="the quantities (section titles) to measure")
    a = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from tsunamicase.bench import bench, table
    from tsunamicase.compare import read_reference

    grid = {"resolution.dp": [float(x) for x in a.dp.split(",")], "solver.sph.boundary": ["dbc", "mdbc"],
            "solver.sph.integrator": ["symplectic", "verlet"], "solver.sph.viscosity": list(VISCOSITY.values())}
    lines = ["# Choosing a resolution: what accuracy costs", "",
             f"Measured {dt.date.today().isoformat()} on {machine()}, by `python "
             "benchmarks/choosing_a_resolution.py` (each point one thread, two at a time; other jobs may have "
             "shared the machine, so read the times to within a factor of about 1.5). Wall time includes "
             "set-up and compiling (the kernels come from the disk cache after a configuration's first run); "
             "the second column of times leaves the first step out. Each table is a `tsunamicase bench` "
             "(docs/sweeps.md).", ""]
    say = lambda line: print(line, file=sys.stderr, flush=True)  # noqa: E731
    kept = previous_sections(a.doc) if a.only else {}
    for title, (case, sets, metric, ref_file, ts, vs, what, reading, *g) in QUANTITIES.items():
        if a.only and title not in a.only:
            if title in kept:
                lines += [kept[title]]
            continue
        qgrid = g[0] if g else grid
        kind, name, _ = metric.split(":")
        out = a.out / Path(case).stem
        rows = []
        if ref_file is not None:
            ref = read_reference(ref_file, scale_time=ts, scale_value=vs, kind=kind, ref_probe=name)
            rows = bench(ROOT / "cases" / case, qgrid, [metric], out=out, sets=sets, reference=ref,
                         workers=a.workers, say=say)
        # the same runs (completed points are not rerun) against the finest run of each formulation
        conv = bench(ROOT / "cases" / case, qgrid, [metric], out=out, sets=sets, workers=a.workers, say=say)
        for rs in (rows, conv):
            rs.sort(key=lambda r: (r.formulation, -r.dp))
        lines += [f"## {title}", "", f"`cases/{case}` with {', '.join(sets)}; measured {dt.date.today()}.", "",
                  reading, "", "Discretisation error (against the finest run of the same formulation): "
                  + "; ".join(answer(conv, t) for t in (0.02, 0.05)) + ".", ""]
        if rows:
            lines += [f"Against the reference ({what}): " + "; ".join(answer(rows, t) for t in (0.05, 0.10)) + ".",
                      ""]
        lines += ["Against the finest run of each formulation:", "", table(conv), ""]
        if rows:
            lines += [f"Against {ref_file.name}:", "", table(rows), ""]
    lines += ["## Not measured yet", "", "These quantities have no sweep on this page yet: " + "; ".join(NOT_YET) +
              ". Their single-resolution checks are in docs/validation/.", ""]
    a.doc.write_text("\n".join(lines))
    print(f"wrote {a.doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
