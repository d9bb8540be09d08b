"""``validate``, ``plan`` and ``run``: thin over caseio, scene, plan and runner."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from ..caseio import CaseError
from ..plan import PlanError, explain
from .common import handle, load_or_exit, print_warnings

CaseArg = typer.Argument(..., help="case YAML file", exists=False)
SetOpt = typer.Option(None, "--set", help="override a case key: key.path=value (YAML value); repeatable")


def validate(case: Path = CaseArg, set_: Optional[list[str]] = SetOpt) -> None:
    """Check a case: its keys, its scene, its plan and what the run will cost. Exit 0, or exit 2
    listing every problem as key.path: message."""
    from ..runner import check_run

    loaded = load_or_exit(case, set_)
    try:
        scene, p, est = check_run(loaded)
    except (CaseError, PlanError) as exc:
        handle(exc)
    print_warnings(scene.warnings + est.warnings)
    for note in scene.notes + est.notes:
        typer.echo(f"note: {note}")
    typer.echo(f"{case}: valid ({loaded.spec.dimension}-D, dp = {loaded.spec.resolution.dp} m; steps: "
               f"{', '.join(s.plugin for s in p.steps)})")
    typer.echo("estimate (from the scene's geometry and this project's measured throughput):")
    typer.echo(est.table())


def plan(case: Path = CaseArg, json_: bool = typer.Option(False, "--json", help="print the plan as JSON"),
         only: Optional[str] = typer.Option(None, "--only", help="plan only this plugin's steps"),
         set_: Optional[list[str]] = SetOpt) -> None:
    """Show the effects, their providers and the ordered steps, and why each is there."""
    from ..runner import prepare

    loaded = load_or_exit(case, set_)
    try:
        scene, p = prepare(loaded, only)
    except (CaseError, PlanError) as exc:
        handle(exc)
    print_warnings(scene.warnings)
    typer.echo(json.dumps(p.to_dict(), indent=2) if json_ else explain(p))


def run(case: Path = CaseArg,
        out: Optional[Path] = typer.Option(None, "--out", help="run directory (default runs/<name>/)"),
        set_: Optional[list[str]] = SetOpt,
        only: Optional[str] = typer.Option(None, "--only", help="run only this plugin (e.g. openfoam)"),
        threads: Optional[int] = typer.Option(None, "--threads", min=1, help="worker threads"),
        resume: bool = typer.Option(False, "--resume", help="continue the earlier run in the run directory from "
                                    "its checkpoint"),
        overwrite: bool = typer.Option(False, "--overwrite", help="replace an earlier run's files in the run "
                                       "directory"),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar; log to file only")) -> None:
    """Run the case's plan and write the run directory; exit 0 ok, 1 run failed, 2 bad input."""
    from ..runner import run_case

    loaded = load_or_exit(case, set_)
    if resume and overwrite:
        handle(CaseError([("--overwrite", "give --resume or --overwrite, not both")]))
    try:
        outcome = run_case(loaded, out, only=only, threads=threads, resume=resume, overwrite=overwrite, quiet=quiet)
    except (CaseError, PlanError) as exc:
        handle(exc)
    typer.echo("\n".join(outcome.summary))
    for plugin, status in outcome.statuses.items():
        msg = outcome.messages.get(plugin, "")
        typer.echo(f"{plugin}: {status}{': ' + msg if msg else ''}", err=status != "completed")
    typer.echo(f"results in {outcome.run_dir.root}")
    raise typer.Exit(outcome.exit_code)


def register(app: typer.Typer) -> None:
    app.command()(validate)
    app.command()(plan)
    app.command()(run)
