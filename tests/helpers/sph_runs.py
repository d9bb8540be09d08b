"""Helpers to run small SPH cases once per test session (results cached on disk per worker)."""

from __future__ import annotations

import functools
from pathlib import Path

from tsunamicase.caseio import load_case
from tsunamicase.results import read_dataset
from tsunamicase.runner import run_case

ROOT = Path(__file__).resolve().parents[2]


@functools.lru_cache(maxsize=None)
def run_cached(case: str, sets: tuple[str, ...], out: str):
    """Run cases/<case> with the --set overrides into ``out``; return (exit code, sph dataset)."""
    loaded = load_case(ROOT / "cases" / case, list(sets))
    outcome = run_case(loaded, Path(out), quiet=True, progress=False)
    ds = read_dataset(Path(out) / "sph.nc")
    return outcome.exit_code, ds
