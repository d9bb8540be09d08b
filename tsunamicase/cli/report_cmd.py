"""``report``: a Markdown and HTML page of a run directory."""

from __future__ import annotations

from pathlib import Path

import typer


def report(run: Path = typer.Argument(..., help="run directory (runs/<name>/)")) -> None:
    """Write RUN/report.md and RUN/report.html: the plan, the summary, the comparison with the case's
    references and the figures."""
    from ..report import write_report

    if not run.is_dir():
        typer.echo(f"{run}: not a run directory", err=True)
        raise typer.Exit(2)
    try:
        md, page = write_report(run)
    except (FileNotFoundError, ValueError, OSError) as exc:
        typer.echo(f"{run}: {exc}", err=True)
        raise typer.Exit(2)
    typer.echo(f"wrote {md} and {page}")


def register(app: typer.Typer) -> None:
    app.command()(report)
