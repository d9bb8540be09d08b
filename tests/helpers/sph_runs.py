"""Helpers to run small SPH cases once per test session (results cached on disk per worker)."""

from __future__ import annotations

import functools
from pathlib import Path

from tsunamicase.caseio import load_case
from tsunamicase.plugin_api import RunContext
from tsunamicase.results import read_dataset
from tsunamicase.runner import run_case
from tsunamicase.scene import resolve

ROOT = Path(__file__).resolve().parents[2]


@functools.lru_cache(maxsize=None)
def run_cached(case: str, sets: tuple[str, ...], out: str):
    """Run cases/<case> with the --set overrides into ``out``; return (exit code, sph dataset)."""
    loaded = load_case(ROOT / "cases" / case, list(sets))
    outcome = run_case(loaded, Path(out), quiet=True, progress=False)
    ds = read_dataset(Path(out) / "sph.nc")
    return outcome.exit_code, ds


def sph_run(case: str, sets, effects, out, resume=False, stop_at=None):
    """An SPHRun of cases/<case> with the --set overrides and the given effects into ``out``; with
    ``stop_at`` [s] it asks to stop (as Ctrl-C does) at the first progress report past that time."""
    from tsunamicase_sph.driver import SPHRun

    loaded = load_case(ROOT / "cases" / case, list(sets))
    ctx = RunContext(out_dir=Path(out), options=loaded.spec.solver.sph.model_dump(), resume=resume)
    if stop_at is not None:
        def progress(done, total, text="", _ctx=ctx):
            if done >= stop_at:
                _ctx.request_stop()
        ctx.progress = progress
    return SPHRun(resolve(loaded), frozenset(effects), ctx.options, ctx)
