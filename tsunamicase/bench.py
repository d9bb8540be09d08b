"""Accuracy against cost: one case at several resolutions, error next to wall time.

``bench(case, dps)`` runs the case once per particle spacing (``--set resolution.dp``,
optionally only one plugin), then compares one measured series with a reference: a CSV
file (as ``tsunamicase compare`` reads it) or, without one, the finest run. The error is
the RMS difference over the span common to both, and the same relative to the
reference's largest magnitude. Wall time excludes the first step of an SPH run (it holds
the kernels' just-in-time compilation). The table (bench.csv, bench.md) and a log-log figure of
error against wall time go into the bench directory.
"""

from __future__ import annotations

import csv
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .caseio import load_case
from .compare import Series, dataset_series, rms_difference
from .results import read_dataset
from .runner import run_case


@dataclass
class BenchRow:
    dp: float
    plugin: str
    size: int  # particles or cells or elements
    n_steps: int
    wall_time_s: float
    status: str
    rms_error: float
    rel_error: float


def pick_series(ds, variable: str, run: str) -> Series:
    """``front_position`` or ``kind:name`` (pressure:P1, force:tank.xmax, elevation:G1)."""
    if ":" not in variable:
        if variable not in ds:
            raise KeyError(f"{variable} not in the results (have {sorted(ds.data_vars)})")
        return Series(run, variable, variable, ds.time.values.astype(float), ds[variable].values.astype(float))
    kind, name = variable.split(":", 1)
    for s in dataset_series(ds, run):
        if s.kind == kind and s.name == name:
            return s
    raise KeyError(f"no {kind} series named {name} in the results")


def bench(case: Path, dps: list[float], variable: str, *, plugin: str = "sph", out: Path | None = None,
          sets: list[str] = (), reference: list[Series] | None = None, threads: int | None = None,
          say=lambda line: None) -> list[BenchRow]:
    """``say(line)`` hears of each run as it starts and ends (the CLI prints it). A bench directory
    is rerun from scratch (its runs are overwritten)."""
    base = Path(out) if out is not None else Path("runs") / (Path(case).stem + "_bench")
    runs = []
    for i, dp in enumerate(dps, 1):
        loaded = load_case(case, list(sets) + [f"resolution.dp={dp}"])
        rd = base / f"dp_{dp:g}"
        say(f"bench: run {i}/{len(dps)}, dp = {dp:g} m -> {rd}")
        t0 = time.perf_counter()
        outcome = run_case(loaded, rd, only=plugin, threads=threads, overwrite=True, quiet=True, progress=False)
        ds = read_dataset(rd / f"{plugin}.nc")
        say(f"bench: run {i}/{len(dps)} {outcome.statuses.get(plugin, '?')} in {time.perf_counter() - t0:.1f} s "
            f"({ds.attrs.get('n_particles', ds.attrs.get('n_cells', '?'))} particles or cells)")
        runs.append((dp, ds))
    ref = reference[0] if reference else None
    if ref is None:
        fine = min(runs, key=lambda r: r[0])
        ref = pick_series(fine[1], variable, f"dp={fine[0]:g}")
    rows = []
    scale = float(np.nanmax(np.abs(ref.v))) if len(ref.v) else math.nan
    for dp, ds in runs:
        s = pick_series(ds, variable, f"dp={dp:g}").valid()
        err = rms_difference(s.t, s.v, ref.t, ref.v)
        size = int(ds.attrs.get("n_particles", ds.attrs.get("n_cells", ds.attrs.get("n_elements", 0))))
        # wall time without the first step's just-in-time compilation (SPH), when the plugin reports it
        wall = float(ds.attrs.get("wall_time_s", 0)) - float(ds.attrs.get("first_step_s", 0))
        rows.append(BenchRow(dp, plugin, size, int(ds.attrs.get("n_steps", 0)), wall,
                             str(ds.attrs.get("status", "")), err, err / scale if scale else math.nan))
    write(rows, base, variable, "reference file" if reference else "finest run")
    return rows


def table(rows: list[BenchRow]) -> str:
    lines = ["| dp [m] | plugin | particles/cells | steps | wall [s] | status | RMS error | relative |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r.dp:g} | {r.plugin} | {r.size} | {r.n_steps} | {r.wall_time_s:.2f} | {r.status} | "
                     f"{r.rms_error:.4g} | {r.rel_error:.3%} |")
    return "\n".join(lines)


def write(rows: list[BenchRow], base: Path, variable: str, against: str) -> None:
    base.mkdir(parents=True, exist_ok=True)
    with open(base / "bench.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(list(BenchRow.__dataclass_fields__))
        for r in rows:
            w.writerow([getattr(r, k) for k in BenchRow.__dataclass_fields__])
    (base / "bench.md").write_text(f"Error of `{variable}` against the {against}.\n\n" + table(rows) + "\n")
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        fig = Figure(figsize=(5, 4))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        ok = [r for r in rows if r.rms_error > 0 and math.isfinite(r.rms_error)]
        ax.loglog([r.wall_time_s for r in ok], [r.rel_error for r in ok], "o-")
        for r in ok:
            ax.annotate(f"dp={r.dp:g}", (r.wall_time_s, r.rel_error))
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(f"relative RMS error of {variable}")
        ax.set_title(f"accuracy vs cost (against the {against})")
        fig.tight_layout()
        fig.savefig(base / "bench.png", dpi=120)
    except Exception:  # a figure must never lose the table
        pass
