"""The ``tsunamicase`` command line: a typer app, one module per command group."""

from __future__ import annotations

import typer

from . import bench_cmd, case_cmds, compare_cmd, plugins_cmd, report_cmd, sweep_cmd

# rich_markup_mode None: help texts are shown as written, so that units in brackets ("[s]") stay
app = typer.Typer(help="Tsunami-like bores and storm waves on coastal structures: cases, plans, runs.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False,
                  rich_markup_mode=None, context_settings={"help_option_names": ["-h", "--help"]})


def _version(value: bool) -> None:
    if value:
        from .. import __version__

        typer.echo(f"tsunamicase {__version__}")
        raise typer.Exit()


@app.callback()
def _main(version: bool = typer.Option(False, "--version", "-V", callback=_version, is_eager=True,
                                       help="print the version and exit")) -> None:
    """Tsunami-like bores and storm waves on coastal structures: cases, plans, runs."""


case_cmds.register(app)
plugins_cmd.register(app)
bench_cmd.register(app)
compare_cmd.register(app)
report_cmd.register(app)
sweep_cmd.register(app)


def main() -> None:
    app()
