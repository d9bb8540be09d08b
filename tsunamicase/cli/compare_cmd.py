"""``compare``: metrics table and overlay figures across runs, experiments and design codes."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def compare(
    dirs: list[Path] = typer.Argument(..., help="run directories (each holding <plugin>.nc files)"),
    reference: Optional[Path] = typer.Option(None, "--reference", help="CSV: a time column, then one column "
                                             "per probe (header names); it becomes the first series"),
    scale_time: float = typer.Option(1.0, "--scale-time", help="seconds per unit of the reference's time column "
                                     "(Buchner: sqrt(H/g) = 0.24731)"),
    scale_value: float = typer.Option(1.0, "--scale-value", help="units per unit of the reference's values "
                                      "(Buchner: rho g H = 5886 Pa)"),
    ref_probe: Optional[str] = typer.Option(None, "--ref-probe", help="probe the reference's single data "
                                            "column is compared with (default: match column names)"),
    ref_kind: str = typer.Option("pressure", "--ref-kind", help="pressure, sensor_pressure, force, elevation or "
                                 "front_position"),
    time_offset: float = typer.Option(0.0, "--time-offset", help="added to the reference's scaled time [s]"),
    probe: Optional[list[str]] = typer.Option(None, "--probe", help="compare only these probes/surfaces/gauges; "
                                              "repeatable"),
    cutoff: Optional[float] = typer.Option(None, "--cutoff", help="low-pass cutoff for the filtered peaks and "
                                           "arrivals [Hz]; default: the case's filter.lowpass_hz (none if it "
                                           "declares none); 0: none"),
    threshold: float = typer.Option(0.1, "--threshold", help="arrival threshold as a fraction of the first "
                                    "series' filtered peak"),
    impulse_window: float = typer.Option(0.5, "--impulse-window", help="impulse over [arrival, arrival + this] [s]"),
    rms_window: Optional[str] = typer.Option(None, "--rms-window", help="RMS window 'a,b' in s (default: the "
                                             "common time span)"),
    no_figures: bool = typer.Option(False, "--no-figures", help="skip the PNG figures"),
) -> None:
    """For each common probe: arrival, peak, filtered peak, impulse and RMS difference; a table on stdout,
    compare.csv and compare.md in the first run directory, overlay figures in its figures/."""
    from ..compare import (KINDS, Settings, case_filter, case_references, dataset_series, read_reference,
                           run_datasets, table_text, unmatched, write_outputs)
    from ..compare import compare as run_compare

    for d in dirs:
        if not Path(d).is_dir():
            typer.echo(f"{d}: not a run directory", err=True)
            raise typer.Exit(2)
    if ref_kind not in KINDS:
        typer.echo(f"--ref-kind: expected one of {', '.join(KINDS)}, got {ref_kind!r}", err=True)
        raise typer.Exit(2)
    window = None
    if rms_window:
        try:
            a, b = (float(x) for x in rms_window.split(","))
            window = (a, b)
        except ValueError:
            typer.echo(f"--rms-window: expected 'a,b' in seconds, got {rms_window!r}", err=True)
            raise typer.Exit(2)
    ref, from_case = None, False
    if reference is not None:
        if not reference.is_file():
            typer.echo(f"--reference: no file {reference}", err=True)
            raise typer.Exit(2)
        try:
            ref = read_reference(reference, scale_time=scale_time, scale_value=scale_value, ref_probe=ref_probe,
                                 kind=ref_kind, time_offset=time_offset)
        except (ValueError, IndexError, UnicodeDecodeError) as exc:
            typer.echo(f"--reference: cannot read {reference}: {exc}", err=True)
            raise typer.Exit(2)
    else:  # the records the case names (references:)
        try:
            ref = case_references(dirs[0]) or None
            from_case = ref is not None
        except (OSError, ValueError, IndexError, KeyError) as exc:
            typer.echo(f"references: cannot read the case's reference records: {exc}", err=True)
            raise typer.Exit(2)
    order = 4
    if cutoff is None:  # the filter is the case's, declared; never implied
        declared = [case_filter(d) for d in dirs]
        cutoff, order, _ = declared[0]
        if any(f[:2] != declared[0][:2] for f in declared[1:]):
            typer.echo(f"warning: the runs' cases declare different filters; using the first's "
                       f"({cutoff or 'none'} Hz, {dirs[0]}); --cutoff sets one", err=True)
    st = Settings(cutoff_hz=cutoff if cutoff else None, order=order, threshold=threshold,
                  impulse_window_s=impulse_window, rms_window=window)
    cmp = run_compare(list(dirs), ref, list(probe) if probe else None, st)
    kept = [s for s in ref or [] if not probe or s.name in probe]
    missing = unmatched(ref or [], cmp, list(probe) if probe else None)
    if kept and len(missing) == len(kept):
        have = sorted({f"{s.kind} {s.name}" for d in dirs for ds in run_datasets(d).values()
                       for s in dataset_series(ds, "")})
        how = ("the case's references.N.series and references.N.kind" if from_case else "--ref-probe or --ref-kind")
        typer.echo(f"the reference's series ({', '.join(f'{s.kind} {s.name}' for s in kept)}) match none of the "
                   f"runs' ({', '.join(have) or 'none'}): name the run's series with {how}", err=True)
        raise typer.Exit(1)
    if not cmp.rows:
        typer.echo("no common probes, surfaces or gauges to compare", err=True)
        raise typer.Exit(1)
    for s in missing:
        typer.echo(f"warning: reference {s.run}: {s.kind} {s.name} matches no run series; left out", err=True)
    typer.echo("compared: " + "; ".join(f"{kind} {name} ({', '.join(s.run for s in ss)})"
                                        for (kind, name), ss in cmp.series.items()))
    typer.echo(table_text(cmp))
    written = write_outputs(cmp, dirs[0], figures=not no_figures)
    typer.echo(f"wrote {', '.join(str(p) for p in written[:2])}"
               + (f" and {len(written) - 2} figures in {dirs[0] / 'figures'}" if len(written) > 2 else ""))


def register(app: typer.Typer) -> None:
    app.command()(compare)
