"""What the design-code plugin shows: its figure and its rows in ``tsunamicase compare`` (the
manifest's ``compare`` hook, :func:`compare_tables`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from tsunamicase.compare import dataset_table
from tsunamicase.plugin_api import CompareTable
from tsunamicase.results import RunDir, read_dataset


def plot_design_codes(out: xr.Dataset, path: Path) -> Path:
    """Simulated face force with each code's prediction as a horizontal line; the bore extraction below."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = Figure(figsize=(8.0, 7.5), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax_f, ax_h, ax_u = fig.subplots(3, 1, sharex=True, gridspec_kw={"height_ratios": [2.2, 1, 1]})
    t = out["time"].values
    units = out["design_force"].attrs["units"]
    label = out.attrs.get("surface", "")
    if "force" in out:
        ax_f.plot(t, out["force"].values[:, 0], color="k", lw=1.0, label=f"simulated ({out.attrs.get('fluid_plugin')})")
        if np.isfinite(out["force_peak"].values):
            ax_f.plot([float(out["force_peak_time"])], [float(out["force_peak"])], "kv", ms=6)
    colors = [f"C{i}" for i in range(10)]
    for i, c in enumerate(out["code"].values):
        f = float(out["design_force"].sel(code=c))
        if not np.isfinite(f):
            continue
        flag = "" if int(out["in_range"].sel(code=c)) else " (out of range)"
        ax_f.axhline(f, color=colors[i % 10], ls="--", lw=1.2, label=f"{c}: {f:.4g} {units}{flag}")
    ax_f.set_ylabel(f"force [{units}]")
    ax_f.set_title(f"{label}: simulated force and design-code predictions")
    ax_f.legend(fontsize=7, loc="upper left")
    w0, w1 = out.attrs["window_start"], out.attrs["window_end"]
    for ax in (ax_f, ax_h, ax_u):
        ax.axvspan(w0, w1, color="0.9", zorder=0)
        ax.grid(alpha=0.3)
    ax_h.plot(t, out["gauge_elevation"].values, color="C0", lw=1.0)
    # h_j is the rise above the standing water: on land (bed above still water) the gauge's
    # elevation at h_j is h_j + the bed's height above still water
    ax_h.axhline(float(out["h_j"]) + max(0.0, float(out.attrs.get("gauge_bed_level", 0.0))), color="C0", ls=":",
                 lw=1)
    ax_h.set_ylabel("elevation [m]")
    ax_h.set_title(f"gauge {out.attrs['gauge']}: h_j = {float(out['h_j']):.4g} m, d_s = {float(out['d_s']):.4g} m "
                   "(shaded: impact window)", fontsize=9)
    ax_u.plot(t, out["probe_velocity"].values, color="C1", lw=1.0)
    ax_u.axhline(float(out["v_j"]), color="C1", ls=":", lw=1)
    ax_u.set_ylabel("velocity [m/s]")
    ax_u.set_xlabel("time [s]")
    ax_u.set_title(f"velocity probe {out.attrs['velocity_probe']}: v_j = {float(out['v_j']):.4g} m/s", fontsize=9)
    fig.savefig(path, dpi=120)
    return path


def _str(v) -> str:
    v = v.item() if hasattr(v, "item") else v
    return v.decode() if isinstance(v, bytes) else str(v)


def design_code_table(ds: xr.Dataset) -> list[dict]:
    """One row per code of a ``design_codes.nc`` dataset, for compare's table.

    Keys: ``code``, ``name``, ``force`` (design force over the loaded width, in
    ``force_units``: N, N m-1 in 2-D), ``force_per_width`` [N m-1], ``ratio`` (simulated
    peak / code), ``simulated_peak`` (same units as ``force``), ``force_units``,
    ``in_range`` (bool), ``warnings`` (text).
    """
    if "design_force" not in ds:
        return []
    units = str(ds["design_force"].attrs.get("units", "N"))
    peak = float(ds["force_peak"].values) if "force_peak" in ds else math.nan
    rows = []
    for i, c in enumerate(ds["code"].values):
        rows.append({
            "code": _str(c),
            "name": _str(ds["code_name"].values[i]) if "code_name" in ds else _str(c),
            "force": float(ds["design_force"].values[i]),
            "force_per_width": float(ds["design_force_per_width"].values[i]),
            "ratio": float(ds["ratio_simulated_to_code"].values[i]),
            "simulated_peak": peak,
            "force_units": units,
            "in_range": bool(int(ds["in_range"].values[i])) if "in_range" in ds else True,
            "warnings": _str(ds["range_warnings"].values[i]) if "range_warnings" in ds else "",
        })
        rows[-1]["range"] = "yes" if rows[-1]["in_range"] else "no: " + rows[-1]["warnings"]
    return rows


def design_code_rows(run_dir) -> list[dict]:
    """:func:`design_code_table` of ``<run_dir>/design_codes.nc``; [] when the run has none."""
    path = RunDir(Path(run_dir)).result("design_codes")
    if not path.is_file():
        return []
    return design_code_table(read_dataset(path))


COLUMNS = [("code", "code"), ("name", "formula"), ("force", "design force [{u}]"),
           ("force_per_width", "per width [N m-1]"), ("simulated_peak", "simulated peak [{u}]"),
           ("ratio", "simulated / code"), ("range", "in range")]


def compare_tables(run_dir) -> list[CompareTable]:
    """The manifest's ``compare`` hook: the design codes of ``<run_dir>/design_codes.nc`` beside the
    simulated peak; a file of another layout is shown variable by variable."""
    path = RunDir(Path(run_dir)).result("design_codes")
    if not path.is_file():
        return []
    ds = read_dataset(path)
    rows = design_code_table(ds)
    title = f"Design codes ({path.name})"
    if not rows:
        return [dataset_table(ds, title)]
    u = rows[0]["force_units"]
    return [CompareTable(title, rows, [(k, h.format(u=u)) for k, h in COLUMNS])]
