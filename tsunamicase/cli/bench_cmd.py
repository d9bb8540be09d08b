"""``bench``: a sweep over resolution and formulation, each quantity's error next to its cost."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
import yaml

from ..caseio import CaseError
from ..plan import PlanError
from .common import handle


def _grid(dp: Optional[str], grid: list[str]) -> dict[str, list]:
    out: dict[str, list] = {}
    items = ([f"resolution.dp={dp}"] if dp else []) + list(grid)
    for g in items:
        key, sep, vals = g.partition("=")
        if not sep or not key.strip() or not vals.strip():
            raise CaseError([("--grid", f"expected key.path=v1,v2,..., got {g!r}")])
        try:
            values = [yaml.safe_load(v) for v in vals.split(",") if v.strip()]
        except yaml.YAMLError:
            raise CaseError([("--grid", f"values of {key} are not valid YAML: {vals!r}")]) from None
        if key.strip() == "resolution.dp" and not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                     and v > 0 for v in values):
            raise CaseError([("--dp", "give one or more positive spacings [m], comma-separated")])
        out[key.strip()] = values
    return out


def bench(case: Path = typer.Argument(..., help="case YAML file"),
          dp: Optional[str] = typer.Option(None, "--dp", help="comma-separated particle spacings [m] (short for "
                                           "--grid resolution.dp=...)"),
          grid: Optional[list[str]] = typer.Option(None, "--grid", help="key.path=v1,v2: a dimension of the sweep "
                                                   "(e.g. solver.sph.boundary=dbc,mdbc); repeatable"),
          metric: Optional[list[str]] = typer.Option(None, "--metric", help="kind:name:what, what one of arrival, "
                                                     "peak, peak_filtered, impulse, final, rms (e.g. "
                                                     "pressure:P1:impulse); repeatable"),
          variable: Optional[str] = typer.Option(None, "--variable", help="old form: a series (front_position or "
                                                 "kind:name) scored by its RMS difference"),
          plugin: Optional[str] = typer.Option(None, "--plugin", help="run only this plugin (sph or openfoam)"),
          reference: Optional[Path] = typer.Option(None, "--reference", help="CSV reference (else the finest run "
                                                   "of each formulation)"),
          ref_kind: str = typer.Option("pressure", "--ref-kind", help="what the reference's columns are"),
          scale_time: float = typer.Option(1.0, "--scale-time", help="seconds per reference time unit"),
          scale_value: float = typer.Option(1.0, "--scale-value", help="value units per reference unit"),
          out: Optional[Path] = typer.Option(None, "--out", help="bench folder (default runs/<case>_bench)"),
          set_: Optional[list[str]] = typer.Option(None, "--set", help="override a case key (repeatable)"),
          threads: int = typer.Option(1, "--threads", min=1, help="threads of each run"),
          workers: Optional[int] = typer.Option(None, "--workers", min=1, help="runs at a time (default: cores / "
                                                "threads)")) -> None:
    """Run CASE over a grid of resolutions and formulations and print each metric's error against the
    reference (a file, or the finest run of each formulation) next to the wall time."""
    from ..bench import bench as run_bench
    from ..bench import table
    from ..compare import read_reference

    try:
        g = _grid(dp, grid or [])
        if not g:
            raise CaseError([("--dp", "give the spacings: --dp 0.02,0.01 or --grid resolution.dp=0.02,0.01")])
        metrics = list(metric or [])
        if variable:
            metrics.append(f"{variable}:front:rms" if variable == "front_position" else f"{variable}:rms")
        if not metrics:
            metrics = ["front_position:front:rms"]
        ref = None
        if reference is not None:
            if not reference.is_file():
                raise CaseError([("--reference", f"no file {reference}")])
            kind = metrics[0].split(":")[0]
            name = metrics[0].split(":")[1] if metrics[0].count(":") >= 2 else None
            ref = read_reference(reference, scale_time=scale_time, scale_value=scale_value,
                                 ref_probe=name if kind != "pressure" or ref_kind == kind else None,
                                 kind=kind if kind != "pressure" else ref_kind)
        rows = run_bench(case, g, metrics, out=out, sets=set_ or [], reference=ref, threads=threads,
                         workers=workers, plugin=plugin, say=lambda line: typer.echo(line, err=True))
    except (CaseError, PlanError) as exc:
        handle(exc)
    typer.echo(table(rows))


def register(app: typer.Typer) -> None:
    app.command()(bench)
