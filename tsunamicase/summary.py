"""The summary every run ends with: cost, conservation and the peaks of what the case asked for.

:func:`summarize` reads the result datasets (the results contract's names) and returns the lines
of a table; the runner prints it and writes it to log.txt.
"""

from __future__ import annotations

import numpy as np

MAX_ROWS = 12  # per kind of series; a face's panel probes are summed into its force, not listed


def _peak(da) -> tuple[float, float]:
    v = np.asarray(da.values, float)
    if v.size == 0 or not np.isfinite(v).any():
        return float("nan"), float("nan")
    i = int(np.nanargmax(np.abs(v)))
    return float(v[i]), float(da["time"].values[i])


def _series_rows(ds) -> list[tuple[str, str]]:
    rows = []
    kinds = (("pressure", "probe", "pressure"), ("force", "surface", "force"), ("elevation", "gauge", "elevation"))
    for var, dim, label in kinds:
        if var not in ds or ds[var].sizes.get("time", 0) == 0:
            continue
        names = [str(n) for n in ds[dim].values]
        if var == "pressure" and "probe_surface" in ds:  # panels are summed in the face forces
            names = [n for n, s in zip(names, ds["probe_surface"].values) if not str(s)]
        unit = ds[var].attrs.get("units", "")
        for n in names[:MAX_ROWS]:
            v, t = _peak(ds[var].sel({dim: n}))
            text = f"{v:.4g} {unit} at t = {t:.4g} s" if v != 0 else f"0 {unit} throughout (not reached)"
            rows.append((f"peak {label} {n}", text))
        if len(names) > MAX_ROWS:
            rows.append((f"peak {label}", f"... and {len(names) - MAX_ROWS} more in the result file"))
    if "front_position" in ds and ds["front_position"].size:
        fp = ds["front_position"]
        rows.append(("front position", f"{float(fp.values[-1]):.4g} m at t = {float(fp['time'].values[-1]):.4g} s"))
    if "displacement" in ds and ds["displacement"].size:
        d = np.linalg.norm(np.asarray(ds["displacement"].values, float), axis=-1)
        i = np.unravel_index(int(np.nanargmax(d)), d.shape)
        rows.append(("peak displacement", f"{d[i]:.4g} m at t = {float(ds['time'].values[i[0]]):.4g} s"))
    if "stress_max_principal" in ds and ds["stress_max_principal"].size:
        s = np.asarray(ds["stress_max_principal"].values, float)
        i = np.unravel_index(int(np.nanargmax(s)), s.shape)
        rows.append(("peak principal stress", f"{s[i]:.4g} Pa at t = {float(ds['time'].values[i[0]]):.4g} s"))
    return rows


def summarize(datasets: dict, statuses: dict) -> list[str]:
    """Lines of the run's summary: one block per plugin."""
    lines = ["summary"]
    for plugin, ds in datasets.items():
        a = ds.attrs
        rows = [("status", f"{statuses.get(plugin, a.get('status', '?'))}"
                 + (f": {a['message']}" if a.get("message") else ""))]
        total, loop = a.get("wall_time_total_s"), a.get("wall_time_s")
        if total is not None and loop is not None and float(loop) > float(total):  # a resumed run
            rows.append(("wall time", f"{float(total):.1f} s this session, set-up and compiling included (time "
                         f"loop {float(loop):.1f} s over all sessions)"))
        elif total is not None:
            extra = f" (time loop {float(loop):.1f} s)" if loop is not None and total != loop else ""
            rows.append(("wall time", f"{float(total):.1f} s including set-up and compiling{extra}"))
        elif loop is not None:
            rows.append(("wall time", f"{float(loop):.1f} s"))
        if "n_particles" in a:
            rows.append(("particles", f"{a['n_particles']:,} ({a.get('n_fluid', 0):,} fluid, "
                         f"{a.get('n_boundary', 0):,} boundary)"))
        if "n_steps" in a:
            rows.append(("steps", f"{a['n_steps']:,} to t = {float(a.get('t_reached', np.nan)):.4g} s"))
        if "mass" in ds and ds["mass"].size > 1 and float(ds["mass"].values[0]) != 0:
            m = np.asarray(ds["mass"].values, float)
            rows.append(("mass drift", f"{m[-1] / m[0] - 1:+.3g}"))
        if "density_deviation_max" in ds and ds["density_deviation_max"].size:
            rows.append(("max |rho/rho0 - 1|", f"{float(np.nanmax(ds['density_deviation_max'].values)):.4g}"))
        rows += _series_rows(ds)
        w = max(len(k) for k, _ in rows)
        lines.append(f"  {plugin}")
        lines += [f"    {k:<{w}}  {v}" for k, v in rows]
    return lines
