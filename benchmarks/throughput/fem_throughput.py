"""FE throughput: element-steps per second of the explicit kernel on a 50 x 50 shell panel,
and the time of the modal analysis of plate B on a 20 x 20 mesh.

    .venv/bin/python benchmarks/throughput/fem_throughput.py [--steps 2000] [--n 50] [--threads 1 2]

With several threads the element forces are computed in parallel (numba prange) and
scattered serially (``tsunamicase run --threads N``).

One element-step is one element's internal force (K_e u_e, 24 x 24) inside a full
central-difference step (load update, velocity and displacement updates included).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

# the spinning OpenMP layer collapses on a loaded 2-core machine (../shared/STACK.md)
os.environ.setdefault("NUMBA_THREADING_LAYER", "workqueue")

import numpy as np  # noqa: E402

from tsunamicase_fem.assembly import build_model  # noqa: E402
from tsunamicase_fem.bcs import fixed_mask, named_sets  # noqa: E402
from tsunamicase_fem.explicit import LoadSet, advance, advance_threads, critical_step  # noqa: E402
from tsunamicase_fem.loads import column, pressure_pattern  # noqa: E402
from tsunamicase_fem.materials import Material, ShellSection  # noqa: E402
from tsunamicase_fem.mesh import rectangle  # noqa: E402
from tsunamicase_fem.modal import modes  # noqa: E402

STEEL = Material.isotropic(180e9, 0.3, 7850.0)


def panel(n: int, size: float = 1.0, t: float = 0.002):
    m = rectangle(size, size, nx=n, ny=n, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, size, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, t)}, {})
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [(["ymin", "ymax", "zmin", "zmax"], "fixed")], named_sets(m.nodes))
    return mod


def explicit_rate(n: int, steps: int, repeats: int = 3, threads: int = 1) -> dict:
    mod = panel(n)
    d, v = column(*pressure_pattern(mod, np.arange(mod.mesh.n_shells)))
    ls = LoadSet.from_columns([0.0, 1.0], [[1e3], [1e3]], [(d, v)])
    dt = 0.9 * critical_step(mod, power_iters=0)["dt_element"]
    nd = mod.ndof
    minv = np.where(mod.fixed, 0.0, 1.0 / mod.mass)
    state = [np.zeros(nd) for _ in range(4)]
    fe = ls.force(0.0, nd)

    bufs, bufb = np.zeros((len(mod.Ks), 24)), np.zeros((len(mod.Kb), 12))
    if threads > 1:
        import numba

        numba.set_num_threads(threads)

    def go(k):
        u, vh, vp, fi = state
        args = (k, 0.0, dt, u, vh, vp, fe, fi, 0.0, mod.Ks, mod.dofs_s, mod.Kb, mod.dofs_b, minv, 0.0, 0.0,
                ls.times, ls.values, ls.gptr, ls.gidx, ls.gval)
        if threads > 1:
            advance_threads(*args, bufs, bufb)
        else:
            advance(*args)

    go(2)                                   # compile / load from cache
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        go(steps)
        best = min(best, time.perf_counter() - t0)
    ne = mod.n_elements
    return {"elements": ne, "dofs": nd, "steps": steps, "wall_s": best, "element_steps_per_s": ne * steps / best,
            "dt": dt}


def modal_time(n: int = 20, repeats: int = 3) -> tuple[float, np.ndarray]:
    def plate_b():
        m = rectangle(0.95, 0.95, nx=n, ny=n, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, 0.95, 0))
        mod = build_model(m, {"plate": ShellSection.single(STEEL, 0.0009)}, {}, rot_scale=0.0)
        mod.fixed = fixed_mask(mod.ndof, m.nodes, [(["ymin", "ymax", "zmin", "zmax"], "fixed")],
                               named_sets(m.nodes))
        return mod

    modes(plate_b(), 6)
    best, f = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        f, _ = modes(plate_b(), 6)
        best = min(best, time.perf_counter() - t0)
    return best, f


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=50, help="elements per side of the panel")
    ap.add_argument("--steps", type=int, default=2000, help="time steps per repeat")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2], help="thread counts to time")
    a = ap.parse_args()
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load average {load[0]:.2f} (busy machines give lower numbers)")
    for th in a.threads:
        r = explicit_rate(a.n, a.steps, threads=th)
        print(f"explicit: {a.n} x {a.n} shells ({r['elements']} elements, {r['dofs']} DOFs), {r['steps']} steps "
              f"in {r['wall_s']:.3f} s: {r['element_steps_per_s'] / 1e6:.2f} M element-steps/s ({th} thread"
              f"{'s' if th > 1 else ''})")
    t, f = modal_time()
    print(f"modal: plate B 20 x 20, 6 modes in {t:.3f} s (assembly + shift-invert Lanczos): "
          f"{np.array2string(f, precision=3)} Hz")


if __name__ == "__main__":
    main()
