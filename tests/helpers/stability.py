"""The invariants a hard case must keep, checked on a run's SPH dataset: a list of what broke.

``broken(ds, bounds)`` returns one line per violated invariant (empty: the run kept them all), so
that a stability test asserts the list is empty and its breakage demonstration asserts it is not:

* the run completed (a guard that stopped it, non-finite or density or dt, is a violation);
* every diagnostic and requested series finite (the time step is undefined at the first sample);
* no fluid particle past a wall (``n_through_walls``), none outside the tank;
* the fluid mass exact (bit for bit: particles are neither made nor lost);
* max |rho/rho0 - 1| of the fluid under ``bounds.density``;
* the time step never under ``bounds.dt_floor`` of the first one;
* the energy budget: kinetic + potential never above the initial energy plus the work of the moving
  boundaries by more than ``bounds.energy`` of the energy scale M g H (fluid mass, gravity, the
  water's height ``bounds.height``): the rest is dissipated, never made.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SERIES = ("pressure", "force", "elevation", "velocity", "front_position", "mass", "kinetic_energy",
          "potential_energy", "energy_total", "work_boundaries", "density_deviation_max")


@dataclass(frozen=True)
class Bounds:
    density: float          # max |rho/rho0 - 1| [1]
    energy: float           # energy excess over E0 + W, as a fraction of M g H [1]
    height: float           # the water's height H for the energy scale [m]
    dt_floor: float = 0.05  # smallest dt / first dt [1]
    g: float = 9.81


def energy_excess(ds, height: float, g: float = 9.81) -> np.ndarray:
    """(E(t) - E(0) - W(t)) / (M g H) at each output."""
    e = ds.energy_total.values
    w = ds.work_boundaries.values
    return (e - e[0] - w) / (float(ds.mass[0]) * g * height)


def broken(ds, b: Bounds) -> list[str]:
    out = []
    if ds.attrs.get("status") != "completed":
        out.append(f"status {ds.attrs.get('status')}: {ds.attrs.get('message', '')}")
    for name in SERIES:
        if name in ds and not np.all(np.isfinite(ds[name].values)):
            out.append(f"non-finite {name}")
    if "dt" in ds and not np.all(np.isfinite(ds.dt.values[1:])):
        out.append("non-finite dt")
    if int(ds.n_through_walls.max()) > 0:
        out.append(f"{int(ds.n_through_walls.max())} fluid particles past a wall")
    if int(ds.n_outside.max()) > 0:
        out.append(f"{int(ds.n_outside.max())} fluid particles outside the tank")
    if float(ds.mass.max()) != float(ds.mass.min()):
        out.append(f"mass changed by {float(ds.mass.max() - ds.mass.min()):.3g} kg")
    dev = float(ds.density_deviation_max.max())
    if dev > b.density:
        out.append(f"max |rho/rho0 - 1| {dev:.4f} over {b.density}")
    dt = ds.dt.values[1:]
    if dt.size and np.nanmin(dt) < b.dt_floor * dt[0]:
        out.append(f"dt fell to {np.nanmin(dt) / dt[0]:.3g} of the first")
    if "energy_total" in ds:
        excess = float(np.nanmax(energy_excess(ds, b.height, b.g)))
        if excess > b.energy:
            out.append(f"energy above E0 + W by {excess:.4f} M g H, over {b.energy}")
    return out
