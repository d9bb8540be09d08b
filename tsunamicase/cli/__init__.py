"""The ``tsunamicase`` command line: a typer app, one module per command group."""

from __future__ import annotations

import typer

from . import case_cmds, plugins_cmd

app = typer.Typer(help="Tsunami-like bores and storm waves on coastal structures: cases, plans, runs.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
case_cmds.register(app)
plugins_cmd.register(app)
try:
    from . import compare_cmd  # noqa: F401  (optional command groups register themselves)

    compare_cmd.register(app)
except ImportError:
    pass


def main() -> None:
    app()
