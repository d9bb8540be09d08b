"""Metrics between runs, experiments and design codes.

For every probe common to the compared series (``pressure`` per probe, ``force`` per
surface, ``elevation`` per gauge) and for every run:

* **arrival** -- the first time the low-pass filtered series reaches the threshold
  ``threshold * (filtered peak of the first series)``: one absolute level for all
  runs, stated in the table (default 10 %);
* **peak** -- the largest raw value over the record, and its time;
* **filtered peak** -- the largest value after a zero-phase Butterworth low-pass
  filter (``scipy.signal.butter`` + ``filtfilt``, doubling its order, 4 by default) at
  ``cutoff`` Hz, on the series resampled to a uniform step; raw impact peaks do not
  converge with resolution, filtered peaks and impulses do. The filter is the one the
  case declares (``filter:``, :func:`case_filter`), none if it declares none;
* **impulse** -- the integral of the raw series over the first impact, the window
  ``[arrival, arrival + impulse_window]`` (default 0.5 s), trapezoidal;
* **RMS difference** -- root mean square of ``series - first series`` over a window
  (default: the span common to both), the first series interpolated linearly onto
  the run's times.

The first series is the reference file when one is given, else the first run.
A reference file is a CSV with a time column and one column per probe; dimensionless
data are scaled with ``scale_time`` (seconds per unit) and ``scale_value`` (value
units per unit); a single data column can be assigned to a probe (``ref_probe``).
For Buchner's (2002) P1 (t sqrt(g/H), p/(rho g H), H = 0.6 m):
``--scale-time 0.24731 --scale-value 5886 --ref-probe P1``.

Plugins add their own tables (the manifest's ``compare`` hook, e.g. the design codes beside the
simulated force): :func:`plugin_tables` collects them from the first run directory. A plugin whose
manifest says ``compare_series = false`` keeps its result file out of the series (the design codes'
file repeats the fluid's face force).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .signals import (DEFAULT_CUTOFF_HZ, DEFAULT_IMPULSE_WINDOW_S, DEFAULT_THRESHOLD, Series,  # noqa: F401
                      Settings, first_crossing, first_sample_above, integrate, lowpass, moving_mean,
                      rms_difference, series_metrics, uniform)

KINDS = {"pressure": "probe", "sensor_pressure": "sensor", "force": "surface", "elevation": "gauge",
         "front_position": None}
FRONT = "front"  # the name of the one surge-front series of a run


@dataclass
class Row:
    kind: str
    name: str
    run: str
    units: str
    arrival_s: float
    threshold: float
    peak: float
    t_peak_s: float
    peak_filtered: float
    impulse: float
    rms_diff: float
    filtered: bool

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass
class Comparison:
    settings: Settings
    rows: list[Row] = field(default_factory=list)
    series: dict[tuple[str, str], list[Series]] = field(default_factory=dict)
    tables: list = field(default_factory=list)  # CompareTable from the plugins' compare hooks


# ------------------------------------------------------------------ loading
def _series_free(plugins) -> set[str]:
    return {n for n, p in plugins.items() if not p.compare_series}


def run_datasets(run_dir: Path, plugins=None) -> dict[str, "object"]:
    """The plugin results of a run directory (every <plugin>.nc of a plugin whose results are series),
    by plugin."""
    from .registry import discover
    from .results import read_dataset

    skip = _series_free(discover() if plugins is None else plugins)
    out = {}
    for p in sorted(Path(run_dir).glob("*.nc")):
        if p.stem in skip:
            continue
        out[p.stem] = read_dataset(p)
    return out


def dataset_series(ds, run: str) -> list[Series]:
    out = []
    for kind, dim in KINDS.items():
        if kind not in ds.data_vars or (dim is not None and dim not in ds[kind].dims):
            continue
        t = ds[ds[kind].dims[0]].values.astype(float)  # time, or a sensor's own sensor_time
        units = ds[kind].attrs.get("units", "")
        if dim is None:
            out.append(Series(run, kind, FRONT, t, ds[kind].values.astype(float), units))
            continue
        for name in ds[dim].values:
            v = ds[kind].sel({dim: name}).values.astype(float)
            out.append(Series(run, kind, str(name), t, v, units))
    return out


def read_reference(path: Path, *, scale_time: float = 1.0, scale_value: float = 1.0, ref_probe: str | None = None,
                   kind: str = "pressure", label: str | None = None, units: str = "",
                   time_offset: float = 0.0) -> list[Series]:
    """Series from a CSV: first column time, then one column per probe (header names); time is
    ``column * scale_time + time_offset``. A surge-front record's single column is the front."""
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    header, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in r[:len(header)]] for r in body if len(r) >= len(header)])
    if data.ndim != 2 or data.shape[0] == 0:
        raise ValueError("no rows of numbers")
    t = data[:, 0] * scale_time + time_offset
    cols = header[1:]
    if kind == "front_position" and ref_probe is None and len(cols) == 1:
        ref_probe = FRONT
    if ref_probe is not None and len(cols) != 1:
        raise ValueError(f"--ref-probe needs a reference with one data column, {path} has {cols}")
    label = label or f"reference:{Path(path).name}"
    out = []
    for j, c in enumerate(cols, start=1):
        name = ref_probe if ref_probe is not None else c.strip()
        out.append(Series(label, kind, name, t, data[:, j] * scale_value, units))
    return out


def case_references(run_dir: Path) -> list[Series]:
    """The series of the records the case names (``references:``), read relative to the case file's
    folder as the run recorded it (the results' ``case_dir``)."""
    import yaml

    from .results import read_dataset

    results = sorted(Path(run_dir).glob("*.nc"))
    if not results:
        return []
    attrs = read_dataset(results[0]).attrs
    raw = yaml.safe_load(attrs.get("case_yaml", "")) or {}
    base = Path(attrs.get("case_dir", run_dir))
    out = []
    for ref in raw.get("references", []) or []:
        p = Path(ref["file"])
        out += read_reference(p if p.is_absolute() else base / p, scale_time=ref.get("time_scale", 1.0),
                              scale_value=ref.get("value_scale", 1.0), ref_probe=ref.get("series"),
                              kind=ref.get("kind", "pressure"), label=ref.get("label"),
                              time_offset=ref.get("time_offset", 0.0))
    return out


def case_filter(run_dir: Path) -> tuple[float | None, int, bool]:
    """(cutoff [Hz] or None, order, whether the case declares it) of the low-pass filter the run's case
    declares (``filter:``); a case that declares none is compared raw."""
    import yaml

    from .results import read_dataset

    results = sorted(Path(run_dir).glob("*.nc"))
    raw = yaml.safe_load(read_dataset(results[0]).attrs.get("case_yaml", "")) if results else None
    f = (raw or {}).get("filter") if isinstance(raw, dict) else None
    if not isinstance(f, dict):
        return None, 4, False
    return f.get("lowpass_hz"), int(f.get("order", 4)), True


def declared_settings(run_dir: Path, **kw) -> Settings:
    """compare's settings with the filter the run's case declares (none if it declares none)."""
    cutoff, order, _ = case_filter(run_dir)
    return Settings(cutoff_hz=cutoff, order=order, **kw)


def unmatched(reference: list[Series], cmp: "Comparison", probes: list[str] | None = None) -> list[Series]:
    """The reference series (those ``probes`` keeps) that found no run series of the same kind and name."""
    kept = [s for s in reference if not probes or s.name in probes]
    return [s for s in kept if not any(len(ss) > 1 and any(x is s for x in ss) for ss in cmp.series.values())]


def dataset_table(ds, title: str):
    """Every variable of ``ds`` without a time dimension as a row ``{code, value, units, long_name}``
    (one per entry of a 1-D variable, named ``var[label]``): how a plugin's result file is shown when
    it has no table of its own."""
    from .plugin_api import CompareTable

    rows = []
    for name, var in ds.data_vars.items():
        if "time" in var.dims or var.dtype.kind not in "fiu":
            continue
        units = var.attrs.get("units", "")
        long = var.attrs.get("long_name", "")
        if var.ndim == 0:
            rows.append({"code": name, "value": float(var.values), "units": units, "long_name": long})
        elif var.ndim == 1:
            dim = var.dims[0]
            labels = ds[dim].values if dim in ds.coords else range(var.shape[0])
            for lab, val in zip(labels, var.values):
                rows.append({"code": f"{name}[{lab}]", "value": float(val), "units": units, "long_name": long})
    return CompareTable(title, rows, [("code", "code"), ("value", "value"), ("units", "units"),
                                      ("long_name", "description")])


def plugin_tables(run_dir: Path, plugins=None) -> list:
    """The tables the plugins add from ``run_dir`` (their manifests' ``compare`` hooks), in plugin order."""
    from .registry import discover

    from .results import RunDir, read_dataset

    out = []
    for name, info in (discover() if plugins is None else plugins).items():
        try:
            out += info.compare_rows(run_dir)
        except ImportError:  # the plugin is not installed here: its file, variable by variable
            path = RunDir(Path(run_dir)).result(name)
            if path.is_file():
                out.append(dataset_table(read_dataset(path), f"{name} ({path.name})"))
    return out


def _table_cells(t) -> tuple[list[str], list[list[str]]]:
    return [h for _, h in t.columns], [[_fmt(r.get(k, math.nan)) for k, _ in t.columns] for r in t.rows]


# ------------------------------------------------------------------ the comparison
def compare(run_dirs: list[Path], reference: list[Series] | None = None, probes: list[str] | None = None,
            settings: Settings | None = None) -> Comparison:
    st = settings or Settings()
    labelled: list[Series] = list(reference or [])
    many = len(run_dirs) > 1
    for rd in run_dirs:
        for plugin, ds in run_datasets(rd).items():
            label = f"{Path(rd).name}:{plugin}" if many else plugin
            labelled += dataset_series(ds, label)
    groups: dict[tuple[str, str], list[Series]] = {}
    for s in labelled:
        if probes and s.name not in probes:
            continue
        groups.setdefault((s.kind, s.name), []).append(s)
    # a series is shown where two runs (or a run and a reference) have it; with a single run every
    # series of that run is, the references beside the ones they match
    refs = {id(s) for s in reference or []}
    runs = {s.run for s in labelled if id(s) not in refs}
    common = {k: v for k, v in groups.items()
              if len({s.run for s in v}) > 1 or (len(runs) <= 1 and any(id(s) not in refs for s in v))}
    cmp = Comparison(st, series=common)
    for (kind, name), ss in common.items():
        units = next((s.units for s in ss if s.units), "")
        for s in ss:
            s.units = s.units or units
        ref = ss[0].valid()
        _, rf, _ = lowpass(ref.t, ref.v, st.cutoff_hz, st.order)
        level = st.threshold * float(rf.max()) if len(rf) else math.nan
        for s in ss:
            m = series_metrics(s, level, st)
            sv = s.valid()
            rms = math.nan if s is ss[0] else rms_difference(sv.t, sv.v, ref.t, ref.v, st.rms_window)
            cmp.rows.append(Row(kind, name, s.run, s.units, m["arrival_s"], level, m["peak"], m["t_peak_s"],
                                m["peak_filtered"], m["impulse"], rms, m["filtered"]))
    if run_dirs:
        cmp.tables = plugin_tables(run_dirs[0])
    return cmp


# ------------------------------------------------------------------ output
COLUMNS = [("kind", "kind"), ("name", "probe"), ("run", "run"), ("arrival_s", "arrival [s]"),
           ("peak", "peak"), ("t_peak_s", "t peak [s]"), ("peak_filtered", "filtered peak"),
           ("impulse", "impulse"), ("rms_diff", "RMS diff"), ("units", "units")]


def _fmt(v) -> str:
    if isinstance(v, float):
        return "-" if not math.isfinite(v) else f"{v:.4g}"
    return str(v)


def settings_text(st: Settings) -> list[str]:
    filt = (f"order-{st.order} zero-phase Butterworth low-pass (filtfilt) at {st.cutoff_hz:g} Hz"
            if st.cutoff_hz else "no low-pass filter (the case declares none, filter.lowpass_hz, and no --cutoff)")
    rms = (f"[{st.rms_window[0]:g}, {st.rms_window[1]:g}] s" if st.rms_window
           else "the time span common to the run and the first series")
    return [f"arrival: first time the filtered series reaches {st.threshold:g} x the first series' filtered peak "
            "(the 'threshold' column, in the variable's units)",
            f"filtered peak: {filt}; series resampled to their median step first",
            f"impulse: integral of the raw series over [arrival, arrival + {st.impulse_window_s:g} s] "
            "(units x s)",
            f"RMS diff: against the first series of each probe, over {rms}"]


def table_markdown(cmp: Comparison) -> str:
    lines = ["# Comparison", ""] + [f"- {s}" for s in settings_text(cmp.settings)] + [""]
    lines.append("| " + " | ".join(h for _, h in COLUMNS) + " |")
    lines.append("|" + "---|" * len(COLUMNS))
    for r in cmp.rows:
        d = r.as_dict()
        lines.append("| " + " | ".join(_fmt(d[k]) for k, _ in COLUMNS) + " |")
    for t in cmp.tables:
        head, body = _table_cells(t)
        lines += ["", f"## {t.title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(b) + " |" for b in body]
    return "\n".join(lines) + "\n"


def table_text(cmp: Comparison) -> str:
    heads = [h for _, h in COLUMNS]
    body = [[_fmt(r.as_dict()[k]) for k, _ in COLUMNS] for r in cmp.rows]
    w = [max(len(h), *(len(b[i]) for b in body)) if body else len(h) for i, h in enumerate(heads)]
    out = ["  ".join(h.ljust(w[i]) for i, h in enumerate(heads))]
    out += ["  ".join(c.ljust(w[i]) for i, c in enumerate(b)) for b in body]
    for t in cmp.tables:
        head, body = _table_cells(t)
        w2 = [max(len(h), *(len(b[i]) for b in body)) if body else len(h) for i, h in enumerate(head)]
        out += ["", f"{t.title}:", "  ".join(h.ljust(w2[i]) for i, h in enumerate(head))]
        out += ["  ".join(c.ljust(w2[i]) for i, c in enumerate(b)) for b in body]
    out += [""] + [f"* {s}" for s in settings_text(cmp.settings)]
    return "\n".join(out)


def write_csv(cmp: Comparison, path: Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    keys = [k for k in Row.__dataclass_fields__]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        for r in cmp.rows:
            d = r.as_dict()
            w.writerow([d[k] for k in keys])
        for t in cmp.tables:
            head, body = _table_cells(t)
            w.writerow([])
            w.writerow([t.title] + head)
            for b in body:
                w.writerow([""] + b)


def plot(cmp: Comparison, fig_dir: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir = Path(fig_dir)
    fig_dir.mkdir(parents=True, exist_ok=True)
    out = []
    st = cmp.settings
    for (kind, name), ss in cmp.series.items():
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for i, s in enumerate(ss):
            s = s.valid()
            c = f"C{i}"
            ax.plot(s.t, s.v, color=c, lw=0.6, alpha=0.5, label=f"{s.run} (raw)")
            tf, vf, filt = lowpass(s.t, s.v, st.cutoff_hz, st.order)
            if filt:
                ax.plot(tf, vf, color=c, lw=1.6, label=f"{s.run} ({st.cutoff_hz:g} Hz low-pass)")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"{kind} [{ss[0].units}]" if ss[0].units else kind)
        ax.set_title(f"{kind} at {name}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        p = fig_dir / f"compare_{kind}_{name}.png".replace("/", "_")
        fig.savefig(p, dpi=110)
        plt.close(fig)
        out.append(p)
    return out


def write_outputs(cmp: Comparison, run_dir: Path, figures: bool = True) -> list[Path]:
    run_dir = Path(run_dir)
    written = [run_dir / "compare.csv", run_dir / "compare.md"]
    write_csv(cmp, written[0])
    written[1].write_text(table_markdown(cmp))
    if figures:
        written += plot(cmp, run_dir / "figures")
    return written
