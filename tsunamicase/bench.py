"""Accuracy against cost: a sweep over resolution and formulation, each quantity's error next to
the wall time it took.

``bench(case, grid, metrics)`` runs the sweep (:mod:`tsunamicase.sweep`: one run directory per point,
on Dask) and scores each metric of each point against a reference:

* an experiment or analytic record (``--reference FILE``, read as ``compare`` reads one), labelled
  "reference file"; or, without one,
* the finest run of the same formulation (the smallest ``resolution.dp`` among the points that share
  every other grid value), labelled "finest run"; that run is the reference and is not scored.

A metric is ``kind:name:what`` (``pressure:P1:impulse``, ``force:tank.xmax:peak``,
``front_position:front:rms``, ``elevation:G1:peak_filtered``); ``what`` is one of :data:`WHAT`.
``rms`` is the RMS difference of the series from the reference's over their common span, relative to
the reference's largest magnitude in that span; the others are ``(value - reference) / |reference|``. Wall time is
reported with and without the first step (the kernels' compilation). The table (bench.csv, bench.md)
and a log-log figure of |error| against wall time, one line per formulation and metric, go into the
bench folder.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from .caseio import CaseError
from .compare import Series, Settings, dataset_series, declared_settings, rms_difference, series_metrics
from .results import read_dataset

WHAT = ("arrival", "peak", "peak_filtered", "impulse", "final", "rms")
_KEY = {"arrival": "arrival_s", "peak": "peak", "peak_filtered": "peak_filtered", "impulse": "impulse"}


@dataclass
class BenchRow:
    point: str
    dp: float
    formulation: str  # the point's non-dp grid values
    metric: str
    value: float
    reference: float
    error: float  # relative (see the module doc)
    size: int
    n_steps: int
    wall_time_s: float  # set-up and compiling included
    wall_time_loop_s: float  # without the first step
    status: str
    against: str


def parse_metric(text: str) -> tuple[str, str, str]:
    parts = text.split(":")
    if len(parts) == 2 and parts[0] == "front_position":
        parts = ["front_position", "front", parts[1]]
    if len(parts) != 3 or parts[2] not in WHAT:
        raise CaseError([("--metric", f"expected kind:name:what with what one of {', '.join(WHAT)} (e.g. "
                          f"pressure:P1:impulse, front_position:front:rms), got {text!r}")])
    return parts[0], parts[1], parts[2]


def find_series(series: list[Series], kind: str, name: str) -> Series | None:
    return next((s for s in series if s.kind == kind and s.name == name), None)


def value_of(s: Series, what: str, st: Settings) -> float:
    sv = s.valid()
    if len(sv.t) == 0:
        return math.nan
    if what == "final":
        return float(sv.v[-1])
    return float(series_metrics(sv, None, st)[_KEY[what]])


def score(s: Series | None, ref: Series | None, what: str, st: Settings) -> tuple[float, float, float]:
    """(value, reference value, relative error) of one metric."""
    if s is None or ref is None:
        return math.nan, math.nan, math.nan
    if what == "rms":
        rv, sv = ref.valid(), s.valid()
        span = (rv.t >= sv.t.min()) & (rv.t <= sv.t.max()) if len(sv.t) else np.zeros(len(rv.t), bool)
        scale = float(np.nanmax(np.abs(rv.v[span]))) if span.any() else math.nan  # over the common span
        err = rms_difference(sv.t, sv.v, rv.t, rv.v)
        return err, math.nan, err / scale if scale else math.nan
    v, r = value_of(s, what, st), value_of(ref, what, st)
    return v, r, (v - r) / abs(r) if r else math.nan


def bench(case: Path, grid: dict[str, list], metrics: list[str], *, out: Path | None = None, sets: list[str] = (),
          reference: list[Series] | None = None, threads: int = 1, workers: int | None = None, scheduler=None,
          plugin: str | None = None, say=lambda line: None) -> list[BenchRow]:
    from .sweep import run_sweep

    if "resolution.dp" not in grid:
        raise CaseError([("--grid", "a bench needs resolution.dp among the grid's keys (--dp or "
                          "--grid resolution.dp=...)")])
    parsed = [parse_metric(m) for m in metrics]
    base = Path(out) if out is not None else Path("runs") / (Path(case).stem + "_bench")
    base.mkdir(parents=True, exist_ok=True)
    spec_path = base / "bench_sweep.yaml"
    spec = {"name": base.name, "case": str(Path(case).resolve()), "set": list(sets), "grid": grid}
    if plugin:
        spec["plugin"] = plugin
    spec_path.write_text(yaml.safe_dump(spec, sort_keys=False))
    ds = run_sweep(spec_path, base, scheduler=scheduler, workers=workers, threads=threads, say=say)
    from .sweep import _fmt, grid_label, load_spec, points

    spec, _ = load_spec(spec_path)
    pts = points(spec)
    others = [k for k in grid if k != "resolution.dp"]
    runs = {}
    for p in pts:
        res = sorted((base / p.name).glob("*.nc"))
        runs[p.name] = dataset_series(read_dataset(res[0]), p.name) if res else []
    done = [p for p in pts if runs[p.name]]
    st = declared_settings(base / done[0].name) if done else Settings(cutoff_hz=None)  # the case's filter
    rows = []
    for p in pts:
        form = ", ".join(f"{grid_label(k)}={_fmt(p.values[k])}" for k in others) or "as the case"
        same = [q for q in pts if all(q.values[k] == p.values[k] for k in others)]
        finest = min(same, key=lambda q: q.values["resolution.dp"])
        sel = {d: i for d, i in zip(ds["status"].dims, p.index)}
        for kind, name, what in parsed:
            s = find_series(runs[p.name], kind, name)
            if reference:
                ref, against = find_series(reference, kind, name), "reference file"
            elif finest is p:  # the reference of its formulation: not scored against itself
                ref, against = None, "finest run (this is it)"
            else:
                ref, against = find_series(runs[finest.name], kind, name), f"finest run ({finest.name})"
            v, r, e = score(s, ref, what, st)
            if ref is None and s is not None and what != "rms":
                v = value_of(s, what, st)
            rows.append(BenchRow(p.name, float(p.values["resolution.dp"]), form, f"{kind}:{name}:{what}", v, r, e,
                                 int(np.nan_to_num(float(ds["n_particles"].isel(sel)))),
                                 int(np.nan_to_num(float(ds["n_steps"].isel(sel)))),
                                 float(ds["wall_time_s"].isel(sel)), float(ds["wall_time_loop_s"].isel(sel)),
                                 str(ds["status"].values[p.index]), against))
    write(rows, base)
    return rows


COLUMNS = ["point", "metric", "value", "reference", "error", "size", "n_steps", "wall_time_s", "wall_time_loop_s",
           "status", "against"]


def table(rows: list[BenchRow]) -> str:
    head = ["point", "metric", "value", "reference", "error", "particles/cells", "steps", "wall [s]",
            "wall without compile [s]", "status", "against"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        err = "-" if not math.isfinite(r.error) else f"{r.error:+.2%}"
        lines.append(f"| {r.point} | {r.metric} | {r.value:.4g} | {r.reference:.4g} | {err} | {r.size} | "
                     f"{r.n_steps} | {r.wall_time_s:.2f} | {r.wall_time_loop_s:.2f} | {r.status} | {r.against} |")
    return "\n".join(lines)


def write(rows: list[BenchRow], base: Path) -> None:
    base.mkdir(parents=True, exist_ok=True)
    with open(base / "bench.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(list(BenchRow.__dataclass_fields__))
        for r in rows:
            w.writerow([getattr(r, k) for k in BenchRow.__dataclass_fields__])
    (base / "bench.md").write_text(table(rows) + "\n")
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6, 4.5))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        lines = {}
        for r in rows:
            if math.isfinite(r.error) and r.error != 0 and r.wall_time_s > 0:
                lines.setdefault((r.formulation, r.metric), []).append(r)
        for (form, metric), rs in lines.items():
            rs = sorted(rs, key=lambda r: r.wall_time_s)
            ax.loglog([r.wall_time_s for r in rs], [abs(r.error) for r in rs], "o-", label=f"{metric}, {form}")
            for r in rs:
                ax.annotate(f"dp={r.dp:g}", (r.wall_time_s, abs(r.error)), fontsize=7)
        ax.set_xlabel("wall time [s] (set-up and compiling included)")
        ax.set_ylabel("|relative error|")
        ax.set_title(f"accuracy vs cost (against the {rows[0].against.split(' (')[0] if rows else ''})")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(base / "bench.png", dpi=120)
    except Exception:  # a figure must never lose the table
        pass
