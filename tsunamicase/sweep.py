"""Sweeps: one base case over a grid of key paths (or a list of points), each point an ordinary run,
the points spread over a Dask cluster, the results gathered into one dataset with the sweep's
dimensions.

A sweep file (YAML)::

    name: dambreak_dp_boundary        # runs/<name>/<point>/ and runs/<name>/sweep.nc
    case: ../dambreak_2d.yaml         # the base case, relative to the sweep file
    set: [time.end=0.2]               # overrides of every point (as --set)
    grid:                             # Cartesian product: one dimension per key
      resolution.dp: [0.02, 0.01]
      solver.sph.boundary: [dbc, mdbc]
      aisle=domain.tank.min.1,domain.tank.max.1: [[-1.5, 1.5], [-2.5, 2.5]]   # keys changing together
    # points: [{resolution.dp: 0.02}, {resolution.dp: 0.01, solver.sph.cfl: 0.1}]   (instead of grid)
    plugin: sph                       # whose result file the metrics come from (default: the first)

Each point runs as ``tsunamicase run`` in a subprocess (so a crash or a kill of one point harms no
other, and its peak memory is its own), into ``runs/<sweep>/<point>/``. A point whose results are
complete is skipped on a rerun; one that was interrupted is resumed from its checkpoint; one whose
case text changed since (the base case or the overrides) is run again; one that fails is recorded
with its reason and the others go on. The cluster: a ``distributed.LocalCluster``
sized to the machine (workers x threads per run <= cores), or an existing scheduler's address.

The dataset (``sweep.nc``, with ``sweep.csv`` and ``sweep.md``): per point and measured series
(``series`` = "kind:name", e.g. "pressure:P1", "front_position:front") the compare metrics (arrival,
raw and filtered peak, its time, impulse; :func:`tsunamicase.compare.series_metrics`, each series
against its own filtered peak) and the cost (particles, steps, particle-steps, wall time with and
without the first step's compilation, peak resident memory), with the point's status and message.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import Field, ValidationError, model_validator

from .caseio import CaseError, parse_yaml, validation_problems
from .files import read_case_text
from .plugin_api import Strict

COST = {"n_particles": ("1", "particles (or cells, elements)"), "n_steps": ("1", "time steps"),
        "particle_steps": ("1", "particle-steps (force evaluations of one particle)"),
        "wall_time_s": ("s", "wall time of the point's run, set-up and compiling included"),
        "wall_time_loop_s": ("s", "wall time of the time loop without its first step (compilation)"),
        "compile_time_s": ("s", "wall time of the first step, which holds the kernels' compilation"),
        "process_wall_s": ("s", "wall time of the point's process: start-up, imports and the run"),
        "peak_rss_bytes": ("B", "peak resident memory of the point's process")}
POINT_RECORD = "sweep_point.json"
_NETCDF_LOCK = threading.Lock()  # what the sweep measured of the point's process (kept for reruns)
METRICS = {"arrival_s": "s", "peak": "", "t_peak_s": "s", "peak_filtered": "", "impulse": " s"}


class SweepSpec(Strict):
    name: str = Field(..., pattern=r"^[A-Za-z0-9_.\-]+$", description="sweep name (runs/<name>/)")
    case: str = Field(..., description="base case file, relative to the sweep file")
    set: list[str] = Field(default_factory=list, description="key.path=value overrides of every point")
    grid: dict[str, list[Any]] = Field(default_factory=dict, description="key path -> values (Cartesian)")
    points: list[dict[str, Any]] = Field(default_factory=list, description="explicit points: key path -> value")
    plugin: str | None = Field(None, description="plugin whose result file the metrics come from")

    @model_validator(mode="after")
    def _one(self):
        if bool(self.grid) == bool(self.points):
            raise ValueError("give exactly one of 'grid' or 'points'")
        if any(len(v) == 0 for v in self.grid.values()):
            raise ValueError("every grid key needs at least one value")
        return self


@dataclass
class Point:
    name: str
    values: dict[str, Any]  # grid key (a path, or a compound "a,b") -> value
    index: tuple  # position in the grid (grid sweeps) or (i,) (explicit points)
    sets: list[str] = field(default_factory=list)


def _fmt(v) -> str:
    return yaml.safe_dump(v, default_flow_style=True).strip().removesuffix("...").strip()


def grid_label(key: str) -> str:
    """The short name of a grid key: a compound key's label, else the path's last part."""
    return key.split("=", 1)[0].strip() if "=" in key else key.split(",")[0].split(".")[-1]


def point_name(values: dict[str, Any]) -> str:
    """A folder name from the point's values: the last part of each key and its value."""
    parts = [f"{grid_label(k)}-{_fmt(v) if '=' not in k else _fmt(v[0]) + '..' + _fmt(v[-1])}" for k, v in values.items()]
    return re.sub(r"[^A-Za-z0-9_.\-]+", "_", "_".join(parts)) or "base"


def load_spec(path: Path) -> tuple[SweepSpec, Path]:
    text, why = read_case_text(Path(path))
    if why:
        raise CaseError([("", why.replace("case file", "sweep file"))])
    try:
        spec = SweepSpec.model_validate(parse_yaml(text, str(path)))
    except ValidationError as err:
        raise CaseError(validation_problems(err)) from None
    case = Path(spec.case)
    case = case if case.is_absolute() else Path(path).parent / case
    if not case.is_file():
        raise CaseError([("case", f"no case file {case}")])
    return spec, case


def _expand(values: dict[str, Any]) -> dict[str, Any]:
    """A compound grid key, "label=a.b,c.d" (keys that change together, e.g. both ends of the tank's
    width; the label names the dimension and the points), takes a list of values, one per key path:
    expand it into its paths."""
    out = {}
    for k, v in values.items():
        paths = [p.strip() for p in k.split("=", 1)[-1].split(",")]
        if len(paths) == 1:
            out[k] = v
        elif not isinstance(v, list) or len(v) != len(paths):
            raise CaseError([(f"grid.{k}", f"a compound key of {len(paths)} paths takes lists of {len(paths)} values, "
                              f"got {v!r}")])
        else:
            out.update(zip(paths, v))
    return out


def points(spec: SweepSpec) -> list[Point]:
    out = []
    if spec.grid:
        keys = list(spec.grid)
        for idx in itertools.product(*(range(len(spec.grid[k])) for k in keys)):
            vals = {k: spec.grid[k][i] for k, i in zip(keys, idx)}
            out.append(Point(point_name(vals), vals, idx))
    else:
        for i, vals in enumerate(spec.points):
            out.append(Point(point_name(vals), dict(vals), (i,)))
    names = [p.name for p in out]
    for p in out:
        if names.count(p.name) > 1:
            p.name = f"{p.name}_{p.index[0]:03d}" if not spec.grid else p.name
        p.sets = list(spec.set) + [f"{k}={_fmt(v)}" for k, v in _expand(p.values).items()]
    return out


def point_state(run_dir: Path) -> str:
    """'completed' (every result file completed), 'partial' (an earlier, unfinished run) or 'new'."""
    if not (run_dir / "case.yaml").is_file() or not (run_dir / "plan.json").is_file():
        return "new"
    steps = [s["plugin"] for s in json.loads((run_dir / "plan.json").read_text()).get("steps", [])]
    from .results import read_dataset

    for plugin in steps:
        f = run_dir / f"{plugin}.nc"
        if not f.is_file():
            return "partial"
        with _NETCDF_LOCK:  # HDF5 is not thread-safe: the LocalCluster's threads read one at a time
            status = read_dataset(f).attrs.get("status")
        if status != "completed":
            return "partial"
    return "completed"


def _stale(rd: Path, case: str, sets: list[str]) -> bool:
    """True when the point's earlier run was of another case text (the base case or the sweep's
    overrides changed since)."""
    from .caseio import load_case

    try:
        return (rd / "case.yaml").read_text() != load_case(case, list(sets)).text
    except (CaseError, OSError):
        return False  # the run itself will say what is wrong


def run_point(case: str, run_dir: str, sets: list[str], threads: int, only: str | None = None) -> dict:
    """Run one point as ``tsunamicase run`` in a subprocess (a Dask task). Returns what happened."""
    rd = Path(run_dir)
    state = point_state(rd)
    if state != "new" and _stale(rd, case, sets):  # an earlier run of another case or other values: redo it
        state = "stale"
    record = rd / POINT_RECORD
    if state == "completed":
        earlier = json.loads(record.read_text()) if record.is_file() else {}
        return {**earlier, "status": "skipped", "message": "completed in an earlier sweep", "wall_s": 0.0,
                "process_wall_s": earlier.get("wall_s", math.nan), "peak_rss_bytes":
                earlier.get("peak_rss_bytes", math.nan)}
    cmd = [sys.executable, "-m", "tsunamicase", "run", case, "--out", str(rd), "-q", "--threads", str(threads)]
    cmd += [a for s in sets for a in ("--set", s)]
    if only:
        cmd += ["--only", only]
    if state == "partial":
        cmd.append("--resume")
    elif state == "stale":
        cmd.append("--overwrite")
    t0 = time.perf_counter()
    rd.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryFile("w+") as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, text=True)
        _, wstatus, usage = os.wait4(proc.pid, 0)  # this child's own peak memory (ru_maxrss, kB on Linux)
        proc.returncode = code = os.waitstatus_to_exitcode(wstatus)
        err.seek(0)
        tail = err.read().strip().splitlines()
    rss = float(usage.ru_maxrss) * 1024.0
    status = {0: "completed", 2: "refused"}.get(code, "failed")
    msg = "" if code == 0 else (tail[-1] if tail else f"exit code {code}")
    wall = time.perf_counter() - t0
    out = {"status": status, "message": msg, "peak_rss_bytes": rss, "wall_s": wall, "process_wall_s": wall,
           "resumed": state == "partial"}
    if rd.is_dir():
        record.write_text(json.dumps(out) + "\n")
    return out


def point_metrics(run_dir: Path, plugin: str | None) -> tuple[dict, dict]:
    """({series: metrics}, cost) of a finished point, read from its result file."""
    from .compare import dataset_series, declared_settings, series_metrics
    from .results import RunDir, read_dataset

    res = RunDir(run_dir).results()
    if not res:
        return {}, {}
    name = plugin if plugin in res else next(iter(res))
    ds = read_dataset(res[name])
    st = declared_settings(run_dir)  # the filter the case declares, none if it declares none
    out = {}
    for s in dataset_series(ds, name):
        sv = s.valid()
        if len(sv.t) < 2:
            continue
        out[f"{s.kind}:{s.name}"] = series_metrics(sv, None, st)  # against its own filtered peak
    a = ds.attrs
    wall = float(a.get("wall_time_total_s", a.get("wall_time_s", math.nan)))
    first = float(a.get("first_step_s", 0.0))
    cost = {"n_particles": float(a.get("n_particles", a.get("n_cells", a.get("n_elements", math.nan)))),
            "n_steps": float(a.get("n_steps", math.nan)), "particle_steps": float(a.get("particle_steps", math.nan)),
            "wall_time_s": wall, "wall_time_loop_s": float(a.get("wall_time_s", math.nan)) - first,
            "compile_time_s": first}
    return out, cost


def run_sweep(spec_path: Path, out: Path | None = None, *, scheduler: str | None = None, workers: int | None = None,
              threads: int = 1, say=lambda line: None):
    """Run every point of the sweep on Dask and gather the dataset (also written to the sweep folder)."""
    spec, case = load_spec(spec_path)
    pts = points(spec)
    root = Path(out) if out is not None else Path("runs") / spec.name
    root.mkdir(parents=True, exist_ok=True)
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise CaseError([("--scheduler", "sweeps run on Dask: pip install 'tsunamicase[dask]'")]) from None
    cores = os.cpu_count() or 1
    n_workers = workers or max(1, cores // max(1, threads))
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:  # the points are subprocesses: threads of one process are enough to drive them
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=False, dashboard_address=None)
        client = Client(cluster)
    say(f"sweep {spec.name}: {len(pts)} points on {'scheduler ' + scheduler if scheduler else f'{n_workers} workers'}"
        f" x {threads} thread(s) -> {root}")
    results: dict[str, dict] = {}
    t0 = time.perf_counter()
    futures: dict = {}
    try:
        futures = {client.submit(run_point, str(case.resolve()), str(root / p.name), p.sets, threads, spec.plugin,
                                 key=f"{spec.name}-{p.name}", pure=False): p for p in pts}
        done_wall = []
        for fut in as_completed(futures):
            p = futures[fut]
            try:
                r = fut.result()
            except Exception as exc:  # the task itself failed (not the run): recorded, the others go on
                r = {"status": "failed", "message": f"{type(exc).__name__}: {exc}", "peak_rss_bytes": math.nan,
                     "wall_s": math.nan}
            results[p.name] = r
            if r["status"] != "skipped" and math.isfinite(r["wall_s"]):
                done_wall.append(r["wall_s"])
            n_done = len(results)
            failed = sum(1 for x in results.values() if x["status"] in ("failed", "refused"))
            left = len(pts) - n_done
            eta = (np.median(done_wall) * left / n_workers) if done_wall and left else 0.0
            say(f"[{n_done}/{len(pts)} done, {min(left, n_workers)} running, {failed} failed] {p.name}: {r['status']}"
                f"{' (' + r['message'] + ')' if r['message'] else ''}, {r['wall_s']:.1f} s; ETA {eta:.0f} s")
    except KeyboardInterrupt:
        say("sweep interrupted: the finished points are kept; rerun to complete (interrupted points resume)")
        for fut in list(futures):
            fut.cancel()
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    ds = gather(spec, pts, root, results)
    write_outputs(ds, root)
    say(f"sweep {spec.name}: {len(pts)} points in {time.perf_counter() - t0:.1f} s -> {root / 'sweep.nc'}")
    return ds


def gather(spec: SweepSpec, pts: list[Point], root: Path, results: dict[str, dict]):
    """The sweep's dataset: dimensions the grid's keys (or 'point'), then 'series' for the metrics."""
    import xarray as xr

    if spec.grid:
        dims = [k.split("=", 1)[0].strip() if "=" in k else k for k in spec.grid]
        coords = {d: [_fmt(v) if not isinstance(v, (int, float)) or isinstance(v, bool) else v for v in vals]
                  for d, vals in zip(dims, spec.grid.values())}
        shape = tuple(len(v) for v in spec.grid.values())
    else:
        dims, coords, shape = ["point"], {"point": [p.name for p in pts]}, (len(pts),)
    per_point = {p.name: point_metrics(root / p.name, spec.plugin) for p in pts}
    series = sorted({s for m, _ in per_point.values() for s in m})
    data = {k: np.full(shape + (len(series),), np.nan) for k in METRICS}
    cost = {k: np.full(shape, np.nan) for k in COST}
    status = np.full(shape, "", dtype=object)
    message = np.full(shape, "", dtype=object)
    for p in pts:
        metrics, c = per_point[p.name]
        r = results.get(p.name, {"status": "not run", "message": ""})
        st = r["status"] if r["status"] != "skipped" else point_state(root / p.name)
        status[p.index], message[p.index] = st, r.get("message", "")
        for j, sname in enumerate(series):
            for k in METRICS:
                data[k][p.index + (j,)] = metrics.get(sname, {}).get(k, np.nan)
        for k in COST:
            cost[k][p.index] = r.get(k, np.nan) if k in ("peak_rss_bytes", "process_wall_s") else c.get(k, np.nan)
    vars_ = {k: (dims + ["series"], v, {"long_name": k.replace("_", " "), "units": METRICS[k].strip() or
                                         "units of the series"}) for k, v in data.items()}
    vars_.update({k: (dims, v, {"units": COST[k][0], "long_name": COST[k][1]}) for k, v in cost.items()})
    vars_["status"] = (dims, status)
    vars_["message"] = (dims, message)
    coords["series"] = series
    return xr.Dataset(vars_, coords=coords, attrs={"sweep": spec.name, "case": spec.case, "plugin": spec.plugin or "",
                                                    "set": " ".join(spec.set)})


def write_outputs(ds, root: Path) -> list[Path]:
    from .results import write_dataset

    paths = [root / "sweep.nc", root / "sweep.csv", root / "sweep.md"]
    write_dataset(ds, paths[0])
    df = ds.drop_vars(["status", "message"]).to_dataframe()
    df.to_csv(paths[1])
    dims = [d for d in ds["status"].dims]
    lines = ["| " + " | ".join(dims + ["status"] + list(COST)) + " |", "|" + "---|" * (len(dims) + 1 + len(COST))]
    for idx in np.ndindex(ds["status"].shape):
        sel = {d: i for d, i in zip(dims, idx)}
        row = [str(ds[d].values[i]) for d, i in sel.items()] + [str(ds["status"].values[idx])]
        row += [f"{float(ds[k].isel(sel)):.4g}" for k in COST]
        lines.append("| " + " | ".join(row) + " |")
    paths[2].write_text("\n".join(lines) + "\n")
    return paths
