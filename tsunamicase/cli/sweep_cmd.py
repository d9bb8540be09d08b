"""``sweep``: a base case over a grid of key paths, the points on Dask, one dataset of the results."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from ..caseio import CaseError
from .common import handle


def sweep(spec: Path = typer.Argument(..., help="sweep file (YAML: name, case, set, grid or points)"),
          out: Optional[Path] = typer.Option(None, "--out", help="sweep folder (default runs/<name>/)"),
          scheduler: Optional[str] = typer.Option(None, "--scheduler", help="address of a running Dask scheduler "
                                                  "(default: a LocalCluster on this machine)"),
          workers: Optional[int] = typer.Option(None, "--workers", min=1, help="LocalCluster workers (default: "
                                                "cores / threads)"),
          threads: int = typer.Option(1, "--threads", min=1, help="threads of each point's run")) -> None:
    """Run every point of a sweep (completed points are skipped, interrupted ones resumed) and write
    sweep.nc, sweep.csv and sweep.md: the compare metrics of every series and the cost of every point."""
    from ..sweep import run_sweep

    if not spec.is_file():
        typer.echo(f"{spec}: no sweep file", err=True)
        raise typer.Exit(2)
    try:
        ds = run_sweep(spec, out, scheduler=scheduler, workers=workers, threads=threads,
                       say=lambda line: typer.echo(line, err=True))
    except CaseError as exc:
        handle(exc)
    except KeyboardInterrupt:
        raise typer.Exit(1)
    bad = [str(s) for s in ds["status"].values.ravel() if s not in ("completed",)]
    typer.echo((ds["status"].to_series().to_string()))
    raise typer.Exit(1 if bad else 0)


def register(app: typer.Typer) -> None:
    app.command()(sweep)
