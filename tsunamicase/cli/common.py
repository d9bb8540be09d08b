"""Shared CLI helpers: loading a case with clean errors (exit 2) and printing warnings."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from ..caseio import CaseError, LoadedCase, load_case
from ..plan import PlanError


def fail(problems: list[tuple[str, str]], code: int = 2):
    for key, msg in problems:
        typer.echo(f"{key}: {msg}" if key else msg, err=True)
    raise typer.Exit(code)


def load_or_exit(path: Path, sets: list[str] | None = None) -> LoadedCase:
    try:
        return load_case(path, sets or [])
    except CaseError as exc:
        fail(exc.problems)


def print_warnings(warnings) -> None:
    for key, msg in warnings:
        print(f"warning: {key}: {msg}", file=sys.stderr)


def handle(exc: Exception):
    if isinstance(exc, CaseError):
        fail(exc.problems)
    if isinstance(exc, PlanError):
        fail([(exc.key, str(exc).split(": ", 1)[-1] if exc.key else str(exc))])
    raise exc
