"""Buchner P1 read as a point probe and as a sensor, across sound speed and resolution: what the
wall-pressure signal looks like (issue 26, steps 2 and 3; docs/sph.md "Sensors").

    python benchmarks/wall_pressure_signal.py [--out runs/wall_signal] [--workers 2] [--only NAME ...]
                                              [--table-only]

Each configuration is ``cases/dambreak_wall_2d.yaml`` (mDBC) with P1 at z = 0.16 m read both ways:
the point probe at every output (2.5 ms) and a 9 mm sensor (the face of Buchner's transducer) at
``rate`` Hz, each sample the mean over its interval. Metrics in Buchner's units (T = t sqrt(g/H),
P = p / rho g H, H = 0.6 m), as docs/validation/dam_breaks.md defines them: arrival = first P > 0.1,
impulse = integral of P dT over the 2 units after arrival; the 20 Hz low-pass (4th order, zero phase)
gives the filtered peak; "front at wall" the time the surge front comes within 2 dp of the wall;
"ringing" is the RMS of raw minus filtered over those 2 units; "dip" the
lowest value from 0.2 units before arrival to 1 unit after; "dry" the share of the point probe's
outputs over the 2 units that read exactly 0 (the probe's support under the wet limit).
Experiment (trixiparticles_exp_pressure_sensor_P1.csv): arrival 2.49, raw peak 0.88, impulse 1.085.
Prints a Markdown table of every configuration run so far in OUT (``--table-only``: without
running anything) and writes it to OUT/wall_pressure_signal.md; "wall" is the run's own wall time
(set-up, compiling and the time loop), one thread each, two runs at a time on 2 cores.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
G, H, RHO = 9.81, 0.6, 1000.0
EXP = ROOT.parent / "shared" / "data" / "buchner_2002_dambreak_wall_pressure" / \
    "trixiparticles_exp_pressure_sensor_P1.csv"

RIEMANN = ["solver.sph.riemann={}", "solver.sph.viscosity.artificial=null", "solver.sph.density_diffusion=null"]
# name -> (H/dp, sensor rate [Hz], extra --set)
CONFIGS = {
    "dp30_c10_1k": (30, 1000, []),
    "dp30_c10_20k": (30, 20000, []),
    "dp30_c20_1k": (30, 1000, ["solver.sph.coef_sound=20"]),
    "dp30_c40_1k": (30, 1000, ["solver.sph.coef_sound=40"]),
    "dp60_c10_1k": (60, 1000, []),
    "dp60_c20_1k": (60, 1000, ["solver.sph.coef_sound=20"]),
    "dp120_c20_1k": (120, 1000, ["solver.sph.coef_sound=20"]),
    # the low-dissipation Riemann solver (kernels/riemann.py) without artificial viscosity or delta-SPH
    "dp30_riemann_1k": (30, 1000, RIEMANN),
    "dp30_riemann_c20_1k": (30, 1000, RIEMANN + ["solver.sph.coef_sound=20"]),
    "dp60_riemann_1k": (60, 1000, RIEMANN),
    # particle shifting (kernels/shifting.py; Lind et al. 2012 in DualSPHysics' form, A = 2), the case's
    # since 2026-12-25
    "dp30_shift_1k": (30, 1000, ["solver.sph.shifting={}"]),
    "dp30_shift_c20_1k": (30, 1000, ["solver.sph.shifting={}", "solver.sph.coef_sound=20"]),
    "dp60_shift_1k": (60, 1000, ["solver.sph.shifting={}"]),
    "dp60_shift_c20_1k": (60, 1000, ["solver.sph.shifting={}", "solver.sph.coef_sound=20"]),
    "dp120_shift_1k": (120, 1000, ["solver.sph.shifting={}"]),
}


def sets_for(hdp: int, rate: float, extra: list[str]) -> list[str]:
    sensor = f"{{diameter: 0.009, rate: {rate:g}}}"
    return [f"resolution.dp={H / hdp:.6g}", "time.end=1.2",
            f"requests.pressure=[{{name: P1, at: [3.22, 0.16], sensor: {sensor}}}]", "requests.force=[]",
            "solver.sph.shifting=null", *extra]  # the case's shifting only where a row asks for it


def run(name: str, out: Path) -> None:
    hdp, rate, extra = CONFIGS[name]
    args = [sys.executable, "-m", "tsunamicase", "run", str(ROOT / "cases" / "dambreak_wall_2d.yaml"),
            "--out", str(out / name), "--overwrite", "-q", "--threads", "1"]
    for s in sets_for(hdp, rate, extra):
        args += ["--set", s]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)


def lowpass(T, P, fc_units):
    from scipy.signal import butter, filtfilt

    dt = float(np.median(np.diff(T)))
    Tu = np.arange(T[0], T[-1], dt)
    Pu = np.interp(Tu, T, P)
    b, a = butter(4, fc_units / (0.5 / dt))
    return Tu, filtfilt(b, a, Pu)


def metrics(T, P, fc_units, dry_of=None):
    i = int(np.argmax(P > 0.1))
    ta = T[i]
    w = (T >= ta) & (T <= ta + 2.0)
    Tu, Pf = lowpass(T, P, fc_units)
    wf = (Tu >= ta) & (Tu <= ta + 2.0)
    ring = float(np.sqrt(np.mean((np.interp(Tu[wf], T, P) - Pf[wf]) ** 2)))
    d = (T >= ta - 0.2) & (T <= ta + 1.0)
    out = {"arrival": ta, "peak": float(P.max()), "peak_f": float(Pf.max()),
           "impulse": float(np.trapezoid(P[w], T[w])), "ringing": ring, "dip": float(P[d].min())}
    if dry_of is not None:
        out["dry"] = float(np.mean(dry_of[w] == 0.0))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "wall_signal")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--table-only", action="store_true", help="tabulate the runs in OUT, run nothing")
    a = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    import xarray as xr

    if not a.table_only:
        with ThreadPoolExecutor(a.workers) as ex:
            list(ex.map(lambda n: run(n, a.out), a.only or list(CONFIGS)))
    names = [n for n in CONFIGS if (a.out / n / "sph.nc").is_file()]
    scale_t = math.sqrt(G / H)
    fc = 20.0 / scale_t  # 20 Hz in Buchner's time units
    ref = np.loadtxt(EXP, delimiter=",", skiprows=1)
    rows = [("", "", "", metrics(ref[:, 0], ref[:, 1], fc), math.nan, 0)]
    for n in names:
        ds = xr.open_dataset(a.out / n / "sph.nc")
        if ds.attrs["status"] != "completed":
            continue
        wall = float(ds.attrs["wall_time_s"])
        T, P = ds.time.values * scale_t, ds.pressure.sel(probe="P1").values / (RHO * G * H)
        Ts, Ps = ds.sensor_time.values * scale_t, ds.sensor_pressure.sel(sensor="P1").values / (RHO * G * H)
        hdp, rate, extra = CONFIGS[n]
        form = f"H/dp {hdp}, coef_sound {ds.attrs.get('c0', 0) / math.sqrt(G * H):.0f}" + \
            (", Riemann" if ds.attrs.get("riemann_limiter", 0) else "") + \
            (", shifting" if ds.attrs.get("shifting_coefficient", 0) else "")
        fr = ds.front_position.values
        hit = f"{T[int(np.argmax(fr >= 3.22 - 2 * H / hdp))]:.2f}"  # the surge front within 2 dp of the wall
        rows.append((form, "point (2.5 ms)", hit, metrics(T, P, fc, dry_of=P), wall, int(ds.attrs["n_steps"])))
        rows.append((form, f"sensor 9 mm, {rate / 1000:g} kHz", "", metrics(Ts, Ps, fc), wall,
                     int(ds.attrs["n_steps"])))
    head = ("| run | reading | front at wall | arrival | raw peak | 20 Hz peak | impulse | vs exp. | ringing | dip | "
            "dry | wall [s] |")
    lines = [head, "|" + "---|" * 12]
    imp_e = rows[0][3]["impulse"]
    for form, reading, hit, m, wall, _ in rows:
        lines.append(f"| {form or 'Buchner (2002)'} | {reading or 'sensor'} | {hit} | {m['arrival']:.2f} | "
                     f"{m['peak']:.2f} | "
                     f"{m['peak_f']:.2f} | {m['impulse']:.3f} | {m['impulse'] / imp_e - 1:+.0%} | "
                     f"{m['ringing']:.2f} | {m['dip']:.2f} | "
                     f"{format(m['dry'], '.0%') if 'dry' in m else ''} | "
                     f"{'' if math.isnan(wall) else f'{wall:.0f}'} |")
    text = "\n".join(lines)
    print(text)
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "wall_pressure_signal.md").write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
