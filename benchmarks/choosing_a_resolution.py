"""docs/choosing_a_resolution.md: what accuracy costs, measured, for the quantities engineers use.

    python benchmarks/choosing_a_resolution.py [--out runs/choosing] [--workers 2]

Each quantity is a ``tsunamicase bench`` (a sweep over spacing x boundary x integrator x viscosity,
tsunamicase/bench.py) against an experiment; the page holds, per quantity, the table of every point
(error, wall time with and without compiling, particles) and a paragraph naming the cheapest point
within +-5 % and +-10 %. What is not measured yet is listed as such. Measured on this machine (named
on the page); the points run two at a time on 2 cores, one thread each.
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

# quantity -> (case, overrides, metric, reference CSV, time scale, value scale, what the reference is, reading)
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
}
NOT_YET = ["solitary-wave height after travel (solitary_flat_2d)", "Buchner P1 impulse and peak (dambreak_wall_2d)",
           "the wall-force impulse (dambreak_wall_2d)", "a coarse Kleefsman P1 (kleefsman_3d)"]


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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "choosing")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--dp", default="0.02,0.01,0.005", help="spacings [m]")
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "choosing_a_resolution.md")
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
    for title, (case, sets, metric, ref_file, ts, vs, what, reading) in QUANTITIES.items():
        kind, name, _ = metric.split(":")
        ref = read_reference(ref_file, scale_time=ts, scale_value=vs, kind=kind, ref_probe=name)
        out = a.out / Path(case).stem
        rows = bench(ROOT / "cases" / case, grid, [metric], out=out, sets=sets, reference=ref, workers=a.workers,
                     say=say)
        # the same runs (completed points are not rerun) against the finest run of each formulation
        conv = bench(ROOT / "cases" / case, grid, [metric], out=out, sets=sets, workers=a.workers, say=say)
        for rs in (rows, conv):
            rs.sort(key=lambda r: (r.formulation, -r.dp))
        lines += [f"## {title}", "", f"`cases/{case}` with {', '.join(sets)}.", "", reading, "",
                  "Discretisation error (against the finest run of the same formulation): "
                  + "; ".join(answer(conv, t) for t in (0.02, 0.05)) + ".", "",
                  f"Against the reference ({what}): " + "; ".join(answer(rows, t) for t in (0.05, 0.10)) + ".", "",
                  "Against the finest run of each formulation:", "", table(conv), "",
                  f"Against {ref_file.name}:", "", table(rows), ""]
    lines += ["## Not measured yet", "", "These quantities have no sweep on this page yet: " + "; ".join(NOT_YET) +
              ". Their single-resolution checks are in docs/validation/.", ""]
    a.doc.write_text("\n".join(lines))
    print(f"wrote {a.doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
