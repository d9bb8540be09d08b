"""Kleefsman's box face under DBC and mDBC: the post-impact pressure against the distance from the face.

``python benchmarks/figures/kleefsman_wall_model.py cases DIR [--dp 0.04] [--end 1.2]`` writes
DIR/kleefsman_dbc.yaml, DIR/kleefsman_mdbc.yaml and DIR/kleefsman_mdbc1.yaml (mDBC's zeroth- and
first-order ghost density): cases/kleefsman_3d.yaml at that dp and end time with the face probes
P1-P4 only, plus interior probes in front of each at 0.5, 1.5, 2 and 3 smoothing lengths
h = sqrt(3) dp from the face (named P1_o0p5, ...; the face probes themselves sample at h).
``python benchmarks/figures/kleefsman_wall_model.py table RUN...`` prints, per run, the mean pressure over
0.6-1.2 s (clipped to the run) of every probe, next to the measured mean.
docs/validation/ (Kleefsman) holds the result.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import yaml
from kleefsman_compare import experiment, window_mean  # this script's neighbour in benchmarks/

from tsunamicase.results import read_dataset

ROOT = Path(__file__).resolve().parents[2]
FACE_X = 0.8245  # the box face P1-P4 sit on (normal +x)
OFFSETS_H = (0.5, 1.5, 2.0, 3.0)
WINDOW = (0.6, 1.2)  # s


def write_cases(out: Path, dp: float, end: float) -> list[Path]:
    case = yaml.safe_load((ROOT / "cases" / "kleefsman_3d.yaml").read_text())
    h = math.sqrt(3) * dp
    probes = [p for p in case["requests"]["pressure"] if p["name"] in ("P1", "P2", "P3", "P4")]
    for p in list(probes):
        for o in OFFSETS_H:
            name = f"{p['name']}_o{o:g}".replace(".", "p")
            probes.append({"name": name, "at": [round(FACE_X + o * h, 5), p["at"][1], p["at"][2]]})
    case["requests"]["pressure"] = probes
    case["resolution"]["dp"] = dp
    case["time"]["end"] = end
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for wall, order in (("dbc", None), ("mdbc", 0), ("mdbc1", 1)):
        case["solver"]["sph"]["boundary"] = wall[:4] if order is not None else wall
        case["solver"]["sph"].pop("mdbc_order", None)
        if order:
            case["solver"]["sph"]["mdbc_order"] = order
        path = out / f"kleefsman_{wall}.yaml"
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        paths.append(path)
    return paths


def table(runs: list[str]) -> str:
    exp = experiment()
    lines = []
    for run in runs:
        ds = read_dataset(Path(run) / "sph.nc")
        t = ds.time.values
        hi = min(WINDOW[1], float(t[-1]))
        sel = (t >= WINDOW[0]) & (t <= hi)
        wall = f"{ds.attrs.get('boundary', 'dbc')}{ds.attrs.get('mdbc_order', '')}"
        lines.append(f"### {run}: boundary {wall}, dp = {ds.attrs['dp']} m, "
                     f"mean {WINDOW[0]}-{hi:g} s [kPa] (share of negative samples)")
        names = [str(n) for n in ds.probe.values]
        for k in range(1, 5):
            row = [f"P{k} measured {window_mean(exp['time'], exp[f'P{k}'], WINDOW[0], hi) / 1e3:.2f}"]
            for n in names:
                if n == f"P{k}" or n.startswith(f"P{k}_"):
                    v = ds.pressure.sel(probe=n).values[sel]
                    row.append(f"{n} {v.mean() / 1e3:.2f} ({(v < 0).mean():.2f})")
            lines.append(" | ".join(row))
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cases", help="write the DBC and mDBC cases")
    c.add_argument("out", type=Path)
    c.add_argument("--dp", type=float, default=0.04)
    c.add_argument("--end", type=float, default=1.2)
    t = sub.add_parser("table", help="mean post-impact pressure per probe")
    t.add_argument("runs", nargs="+")
    a = ap.parse_args()
    if a.cmd == "cases":
        for p in write_cases(a.out, a.dp, a.end):
            print(p)
    else:
        print(table(a.runs))


if __name__ == "__main__":
    main()
