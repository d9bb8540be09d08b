"""``plugins``: the plugins found, their effects, and whether each is available here."""

from __future__ import annotations

import typer


def plugins() -> None:
    """List the plugins found (entry-point group tsunamicase.plugins) and their availability."""
    from ..registry import discover

    for name, info in discover().items():
        missing = info.missing()
        state = "available" if not missing else "NOT available: " + "; ".join(missing)
        typer.echo(f"{name} {info.version}: {state}")
        typer.echo(f"  {info.description}")
        if missing and info.install_hint:
            typer.echo(f"  install: {info.install_hint}")
        typer.echo("  provides: " + ", ".join(info.provides))


def register(app: typer.Typer) -> None:
    app.command()(plugins)
