"""Throughput of the SPH numerics kernels alone (no scene, no driver): a 2-D dam break.

    .venv/bin/python benchmarks/throughput/sph_kernels_bench.py [--sizes 20000,80000] [--threads 1,2]
                                                     [--steps 40] [--repeats 5] [--reach 1]

Builds a 2-D dam-break lattice (water column 1.2 x 0.6 m at the left end of a 3.22 m tank, three
layers of DBC boundary particles on the bed and the side walls), sized so that fluid + boundary
is about the requested particle count, runs a few symplectic steps to leave the initial lattice,
then times, for each thread count:

* ``rates``: one rate evaluation alone (cells prebuilt) and
* ``eval``: one full force evaluation (cell build, reorder, EOS, rates) at unchanged
  positions (so the reorder is skipped: the identity permutation is detected),
* ``step``: full symplectic steps (2 evaluations + updates + dt),

and prints particle-steps per second. Counting (issue 3): one force evaluation of one particle
(fluid or boundary) is one particle-step, so a symplectic step of N particles is 2N
particle-steps. Medians over ``--repeats``; the machine may be shared, so rerun when quiet.
The last column divides by CPU seconds (all threads) instead of wall seconds: on a loaded
machine it still tells what the code costs (with 1 thread it is the quiet-machine throughput).
Physics as the default case: Wendland, h = sqrt(2) dp, c0 = 10 sqrt(g H), alpha = 0.01,
Fourtakas diffusion delta = 0.1, CFL 0.2.
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numba  # noqa: E402
import numpy as np  # noqa: E402

from tsunamicase_sph.integrator import ParticleState, make_evaluator, make_integrator  # noqa: E402
from tsunamicase_sph.kernels import CellGrid, hydrostatic_density  # noqa: E402

G = 9.81
RHO0 = 1000.0
COL_W, COL_H, TANK_L, TANK_H = 1.2, 0.6, 3.22, 1.0


def dambreak_2d(dp, layers=3):
    nx, nz = round(COL_W / dp), round(COL_H / dp)
    x, z = np.meshgrid((np.arange(nx) + 0.5) * dp, (np.arange(nz) + 0.5) * dp, indexing="ij")
    fluid = np.c_[x.ravel(), z.ravel()]
    nl = round(TANK_L / dp)
    walls = []
    xs = (np.arange(-layers, nl + layers) + 0.5) * dp
    zs = (np.arange(round(TANK_H / dp)) + 0.5) * dp
    for k in range(layers):
        walls.append(np.c_[xs, np.full_like(xs, -(k + 0.5) * dp)])
        walls.append(np.c_[np.full_like(zs, -(k + 0.5) * dp), zs])
        walls.append(np.c_[np.full_like(zs, nl * dp + (k + 0.5) * dp), zs])
    bound = np.concatenate(walls)
    pos = np.concatenate([fluid, bound])
    kind = np.r_[np.zeros(len(fluid), np.int8), np.ones(len(bound), np.int8)]
    return pos, kind


def dp_for(n_target):
    """dp giving about n_target particles (fluid + boundary)."""
    lo, hi = 1e-4, 0.1
    for _ in range(60):
        mid = math.sqrt(lo * hi)
        n = len(dambreak_2d(mid)[0])
        lo, hi = (mid, hi) if n > n_target else (lo, mid)
    return math.sqrt(lo * hi)


def setup(n_target, reach=1):
    dp = dp_for(n_target)
    pos, kind = dambreak_2d(dp)
    n = len(pos)
    c0 = 10.0 * math.sqrt(G * COL_H)
    depth = np.clip(COL_H - pos[:, 1], 0.0, None)
    rho = np.where(kind == 0, hydrostatic_density(depth, RHO0, c0, G), RHO0)
    st = ParticleState(pos, np.zeros((n, 2)), rho, np.full(n, RHO0 * dp * dp), kind)
    h = math.sqrt(2.0) * dp
    m = 4 * dp
    grid = CellGrid([-m, -m], [TANK_L + m, TANK_H + m], h, reach=reach)
    ev = make_evaluator(grid, kernel="wendland", h=h, rho0=RHO0, c0=c0, gravity=G, alpha=0.01,
                        diffusion="fourtakas", delta=0.1)
    integ = make_integrator("symplectic", ev, h=h, c0=c0, rho0=RHO0, cfl=0.2)
    return dp, st, grid, ev, integ


def median_time(fn, repeats, inner):
    """Median wall seconds per call, and median CPU seconds (all threads) per call."""
    ts, cs = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        c = time.process_time()
        for _ in range(inner):
            fn()
        ts.append((time.perf_counter() - t) / inner)
        cs.append((time.process_time() - c) / inner)
    return statistics.median(ts), statistics.median(cs)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="20000,80000")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--steps", type=int, default=40, help="symplectic steps per timing")
    ap.add_argument("--warmup", type=int, default=100, help="steps run before timing")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--reach", type=int, default=1,
                    help="cells of 2h/reach (1: cells of the support 2h)")
    a = ap.parse_args(argv)
    sizes = [int(s) for s in a.sizes.split(",")]
    threads = [int(t) for t in a.threads.split(",")]
    print(f"numba {numba.__version__}, threading layer requested "
          f"{numba.config.THREADING_LAYER}, OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY')}, "
          f"cpus {os.cpu_count()}, load {os.getloadavg()[0]:.2f}, cell reach {a.reach}")
    rows = []
    for n_target in sizes:
        dp, st, grid, ev, integ = setup(n_target, a.reach)
        numba.set_num_threads(max(threads))
        for _ in range(a.warmup):
            integ.step(st)
        if not np.all(np.isfinite(st.pos)):
            sys.exit("diverged during warm-up")
        n = st.n
        for nt in threads:
            numba.set_num_threads(nt)
            b = ev(st)
            cl = ev.cells

            def rates_only():
                ev.rates(st.pos, st.vel, st.rho, b.press, st.mass, st.kind, cl.slot, cl.segs,
                         b.acc, b.drho, b.mu, b.xsph)

            inner = max(3, int(2e6 / n))
            t_r, _ = median_time(rates_only, a.repeats, inner)
            t_e, _ = median_time(lambda: ev(st), a.repeats, inner)
            t_s, c_s = median_time(lambda: integ.step(st), a.repeats, a.steps)
            rows.append((n, dp, nt, t_r, t_e, t_s, c_s))
            print(f"N={n:7d} dp={dp:.5f} threads={nt}: rates {t_r * 1e3:7.2f} ms "
                  f"({n / t_r / 1e6:5.2f} M/s)  eval {t_e * 1e3:7.2f} ms ({n / t_e / 1e6:5.2f} M/s)"
                  f"  symplectic step {t_s * 1e3:7.2f} ms ({2 * n / t_s / 1e6:5.2f} M "
                  f"particle-steps/s; {2 * n / c_s / 1e6:5.2f} M per CPU-second)", flush=True)
    print()
    print("| particles | threads | rates only (M/s) | full evaluation (M/s) | symplectic step "
          "(M particle-steps/s) | step per CPU-second (M) |")
    print("|---|---|---|---|---|---|")
    for n, dp, nt, t_r, t_e, t_s, c_s in rows:
        print(f"| {n} | {nt} | {n / t_r / 1e6:.2f} | {n / t_e / 1e6:.2f} | {2 * n / t_s / 1e6:.2f} "
              f"| {2 * n / c_s / 1e6:.2f} |")


if __name__ == "__main__":
    main()
