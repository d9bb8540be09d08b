"""SPH throughput: particle-steps per second of the full solver on dam breaks, 1 and 2 threads.

Counting: one force evaluation of one particle (fluid or boundary) is one particle-step.
The symplectic scheme evaluates forces twice per time step, so one symplectic step of N
particles counts 2 N particle-steps (the Verlet scheme counts N). The timed loop is the
solver's own: neighbour-list rebuild and reordering, EOS, rates, integration, boundary
update, non-finite guard; measurements and output are not in it.

Each (case, threads) runs in a fresh process (numba's thread count is fixed per process);
the kernels are compiled and warmed up by a few steps before timing; the median of
``--repeat`` timed blocks is reported.

    python benchmarks/throughput/sph_throughput.py [--steps 100] [--repeat 3] [--write benchmarks/RESULTS.md]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# (label, case file, dp): dp chosen to give about 20k, 80k (2-D) and 100k (3-D) particles
CASES = [
    ("2-D dam break ~20k", "dambreak_wall_2d.yaml", 0.0062),
    ("2-D dam break ~80k", "dambreak_wall_2d.yaml", 0.003),
    ("3-D dam break ~100k", "kleefsman_3d.yaml", 0.027),
]


def worker(case: str, dp: float, steps: int, repeat: int, boundary: str = "dbc") -> dict:
    import numba

    from tsunamicase.caseio import load_case
    from tsunamicase.plugin_api import RunContext
    from tsunamicase.scene import resolve
    from tsunamicase_sph.driver import SPHRun

    loaded = load_case(ROOT / "cases" / case, [f"resolution.dp={dp}", "requests={}", f"solver.sph.boundary={boundary}"])
    scene = resolve(loaded)
    effects = frozenset({"flow.free_surface", "flow.viscosity.artificial", "flow.density_diffusion"})
    run = SPHRun(scene, effects, loaded.spec.solver.sph.model_dump(), RunContext(out_dir=Path("/tmp/tc_bench")))
    st, integ, ev = run.state, run.integrator, run.evaluator
    for _ in range(3):  # compile and warm up
        integ.step(st)
    times = []
    for _ in range(repeat):
        pe0 = ev.particle_evaluations
        t0 = time.perf_counter()
        for _ in range(steps):
            integ.step(st)
        times.append((time.perf_counter() - t0, ev.particle_evaluations - pe0))
    times.sort()
    wall, pe = times[len(times) // 2]
    return {"particles": int(st.n), "steps": steps, "wall_s": wall, "particle_steps": pe,
            "rate": pe / wall, "threads": numba.get_num_threads()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--cases", default=None, help="comma-separated indices into CASES (default all)")
    ap.add_argument("--write", type=Path, default=None, help="write the table as Markdown to this file")
    ap.add_argument("--boundary", default="dbc", choices=["dbc", "mdbc"], help="boundary model timed")
    ap.add_argument("--worker", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        print(json.dumps(worker(a.worker[0], float(a.worker[1]), a.steps, a.repeat, a.boundary)))
        return
    rows = []
    chosen = CASES if a.cases is None else [CASES[int(i)] for i in a.cases.split(",")]
    for label, case, dp in chosen:
        for th in [int(x) for x in a.threads.split(",")]:
            env = {**os.environ, "NUMBA_NUM_THREADS": str(th)}
            out = subprocess.run([sys.executable, __file__, "--steps", str(a.steps), "--repeat", str(a.repeat),
                                  "--boundary", a.boundary, "--worker", case, str(dp)], capture_output=True, text=True, env=env, check=True)
            r = json.loads(out.stdout.strip().splitlines()[-1])
            r["label"] = label
            rows.append(r)
            print(f"{label:22s} threads {r['threads']}: {r['particles']:>7d} particles, {r['steps']} steps, "
                  f"{r['wall_s']:.2f} s, {r['rate'] / 1e6:.2f} M particle-steps/s", flush=True)
    if a.write:
        lines = ["| case | threads | particles | steps | wall s | M particle-steps/s |", "|---|---|---|---|---|---|"]
        for r in rows:
            lines.append(f"| {r['label']} | {r['threads']} | {r['particles']} | {r['steps']} | {r['wall_s']:.2f} | "
                         f"{r['rate'] / 1e6:.2f} |")
        machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"
        a.write.write_text("\n".join(lines) + f"\n\nMachine: {machine}\n")


if __name__ == "__main__":
    main()
