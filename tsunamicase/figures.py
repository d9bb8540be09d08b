"""The figures every run writes into figures/: each requested series and the diagnostics.

One PNG per kind of series a result holds (pressure at point probes, face forces, elevation,
velocity, front position, structural response) and one of the run's diagnostics (mass, energy and
the boundaries' work, density deviation, time step), per plugin. Panel probes are summed into the
face forces and are not drawn one by one. ``TSUNAMICASE_FIGURES=0`` turns the figures off (the
test suite does, to save matplotlib's start-up in every small run).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

MAX_LINES = 12
SERIES = {"pressure": "probe", "force": "surface", "elevation": "gauge", "velocity": "vprobe",
          "front_position": None}
DIAGNOSTICS = (("mass", "mass"), ("energy", ("kinetic_energy", "potential_energy", "energy_total",
                                             "work_boundaries")),
               ("density deviation", "density_deviation_max"), ("time step", "dt"))


def enabled() -> bool:
    return os.environ.get("TSUNAMICASE_FIGURES", "1") not in ("0", "false", "no")


def _label(ds, name) -> str:
    u = ds[name].attrs.get("units", "")
    return f"{name.replace('_', ' ')} [{u}]" if u else name


def _names(ds, var, dim):
    names = [str(n) for n in ds[dim].values]
    if var == "pressure" and "probe_surface" in ds:
        names = [n for n, s in zip(names, ds["probe_surface"].values) if not str(s)]
    return names


def _series_figure(plt, ds, var, dim, title):
    t = ds["time"].values
    fig, ax = plt.subplots(figsize=(8, 4.2))
    if dim is None:
        ax.plot(t, ds[var].values, lw=1.2, label=var)
    else:
        names = _names(ds, var, dim)
        if not names:
            plt.close(fig)
            return None
        for n in names[:MAX_LINES]:
            v = ds[var].sel({dim: n}).values
            if v.ndim == 2:  # velocity: one line per component
                for k, ax_name in enumerate(ds["axis"].values):
                    ax.plot(t, v[:, k], lw=1.0, label=f"{n} {ax_name}")
            else:
                ax.plot(t, v, lw=1.0, label=n)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(_label(ds, var))
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def _diagnostics_figure(plt, ds, title):
    panels = [(lab, names if isinstance(names, tuple) else (names,)) for lab, names in DIAGNOSTICS]
    panels = [(lab, [n for n in names if n in ds]) for lab, names in panels]
    panels = [(lab, names) for lab, names in panels if names]
    if not panels:
        return None
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.2 * len(panels)), sharex=True, squeeze=False)
    t = ds["time"].values
    for ax, (lab, names) in zip(axes[:, 0], panels):
        for n in names:
            ax.plot(t, ds[n].values, lw=1.0, label=n.replace("_", " "))
        ax.set_ylabel(f"{lab} [{ds[names[0]].attrs.get('units', '')}]")
        ax.grid(alpha=0.3)
        if len(names) > 1:
            ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title(title)
    fig.tight_layout()
    return fig


def _response_figure(plt, ds, title):
    if "displacement" not in ds or ds["displacement"].ndim != 3:
        return None
    d = np.linalg.norm(np.asarray(ds["displacement"].values, float), axis=-1)
    fig, ax = plt.subplots(figsize=(8, 4.2))
    ax.plot(ds["time"].values, d.max(axis=1), lw=1.2, label="max over nodes")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("displacement magnitude [m]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def plot_result(ds, plugin: str, fig_dir: Path) -> list[Path]:
    """Write the figures of one plugin's result; return their paths."""
    if "time" not in ds.dims or ds.sizes["time"] == 0:
        return []
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir = Path(fig_dir)
    fig_dir.mkdir(parents=True, exist_ok=True)
    figs = []
    for var, dim in SERIES.items():
        if var in ds and "time" in ds[var].dims:
            figs.append((f"{plugin}_{var}", _series_figure(plt, ds, var, dim, f"{plugin}: {var.replace('_', ' ')}")))
    figs.append((f"{plugin}_response", _response_figure(plt, ds, f"{plugin}: structural response")))
    figs.append((f"{plugin}_diagnostics", _diagnostics_figure(plt, ds, f"{plugin}: diagnostics")))
    out = []
    for name, fig in figs:
        if fig is None:
            continue
        p = fig_dir / f"{name}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        out.append(p)
    return out
