"""``bench``: one case at several resolutions, error against a reference next to wall time."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from ..caseio import CaseError
from ..plan import PlanError
from .common import handle


def bench(case: Path = typer.Argument(..., help="case YAML file"),
          dp: str = typer.Option(..., "--dp", help="comma-separated particle spacings [m], e.g. 0.02,0.01"),
          plugin: str = typer.Option("sph", "--plugin", help="plugin to run (sph or openfoam)"),
          variable: str = typer.Option("front_position", "--variable",
                                       help="series compared: front_position or kind:name (pressure:P1)"),
          reference: Optional[Path] = typer.Option(None, "--reference", help="CSV reference (else the finest run)"),
          scale_time: float = typer.Option(1.0, "--scale-time", help="seconds per reference time unit"),
          scale_value: float = typer.Option(1.0, "--scale-value", help="value units per reference unit"),
          out: Optional[Path] = typer.Option(None, "--out", help="bench directory (default runs/<case>_bench)"),
          set_: Optional[list[str]] = typer.Option(None, "--set", help="override a case key (repeatable)"),
          threads: Optional[int] = typer.Option(None, "--threads", min=1, help="worker threads")) -> None:
    """Run CASE at each dp and print error against the reference next to wall time."""
    from ..bench import bench as run_bench
    from ..bench import table
    from ..compare import read_reference

    try:
        dps = [float(x) for x in dp.split(",") if x.strip()]
    except ValueError:
        typer.echo(f"--dp: expected comma-separated numbers, got {dp!r}", err=True)
        raise typer.Exit(2)
    if not dps or any(d <= 0 for d in dps):
        typer.echo("--dp: give one or more positive spacings", err=True)
        raise typer.Exit(2)
    ref = None
    if reference is not None:
        kind, _, name = variable.partition(":")
        ref = read_reference(reference, scale_time=scale_time, scale_value=scale_value,
                             ref_probe=name or kind, kind=kind if name else variable)
    try:
        rows = run_bench(case, dps, variable, plugin=plugin, out=out, sets=set_ or [], reference=ref, threads=threads,
                         say=lambda line: typer.echo(line, err=True))
    except (CaseError, PlanError) as exc:
        handle(exc)
    except KeyError as exc:
        typer.echo(f"--variable: {exc.args[0]}", err=True)
        raise typer.Exit(2)
    typer.echo(table(rows))


def register(app: typer.Typer) -> None:
    app.command()(bench)
