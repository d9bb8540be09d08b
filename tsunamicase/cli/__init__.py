"""The ``tsunamicase`` command line: a typer app, one module per command group."""

from __future__ import annotations

import typer

from . import bench_cmd, case_cmds, compare_cmd, plugins_cmd

app = typer.Typer(help="Tsunami-like bores and storm waves on coastal structures: cases, plans, runs.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
case_cmds.register(app)
plugins_cmd.register(app)
bench_cmd.register(app)
compare_cmd.register(app)


def main() -> None:
    app()
