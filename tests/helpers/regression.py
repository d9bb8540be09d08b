"""The tiny regression cases (run through the CLI) and where their stored results live."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from tsunamicase.cli import app
from tsunamicase.results import read_dataset

ROOT = Path(__file__).resolve().parents[2]
REF = ROOT / "tests" / "data" / "regression"
CASES = {"dambreak_2d": ["resolution.dp=0.04", "time.end=0.2", "time.output_interval=0.02"],
         "dambreak_wall_2d": ["resolution.dp=0.05", "time.end=0.8", "time.output_interval=0.02"]}
KEEP = ["front_position", "kinetic_energy", "potential_energy", "pressure", "force", "dt"]


def run(name: str, out: Path):
    args = ["run", str(ROOT / "cases" / f"{name}.yaml"), "--out", str(out), "-q"]
    for s in CASES[name]:
        args += ["--set", s]
    res = CliRunner().invoke(app, args)
    return res, read_dataset(out / "sph.nc") if (out / "sph.nc").is_file() else None


