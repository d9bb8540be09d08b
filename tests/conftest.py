"""Shared fixtures: paths to the project, its cases and the shared reference data."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"
SHARED = Path(os.environ.get("TSUNAMICASE_SHARED", ROOT.parent / "shared"))
DATA = SHARED / "data"

os.environ.setdefault("NUMBA_THREADING_LAYER", "workqueue")
# runs in tests draw no figures (matplotlib's start-up in every small run); tests/cli/test_run_directory.py
# turns them on to check what a default run writes
os.environ.setdefault("TSUNAMICASE_FIGURES", "0")
# under pytest-xdist every worker is a process: the cores are shared out between the workers'
# numba thread pools (on 2 cores, one thread each), so that -n 2 does not run 4 threads on 2 cores
if "PYTEST_XDIST_WORKER" in os.environ:
    _cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    _workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    os.environ.setdefault("NUMBA_NUM_THREADS", str(max(1, _cores // _workers)))


BEYOND_CI = os.environ.get("TSUNAMICASE_BEYOND_CI", "") == "1"


def pytest_itemcollected(item):
    """A solver run of minutes (``long``) or beyond CI (``beyond_ci``) belongs to the validation tier;
    the marker is added here, before ``-m`` deselects, so that ``-m 'not validation'`` (the default,
    README's test command) leaves them out and ``-m validation`` runs them."""
    if item.get_closest_marker("long") or item.get_closest_marker("beyond_ci"):
        item.add_marker(pytest.mark.validation)


def pytest_collection_modifyitems(config, items):
    """The solver runs of minutes (marker ``long(seconds)``, validation tier) and of tens of seconds
    (``heavy(seconds)``, fast tier) first, longest first, so that under -n 2
    the workers do not end with two of them back to back on one worker; the rest keep their order.
    Runs marked ``beyond_ci(seconds)`` skip unless TSUNAMICASE_BEYOND_CI=1."""
    def cost(item):
        mark = (item.get_closest_marker("long") or item.get_closest_marker("beyond_ci")
                or item.get_closest_marker("heavy"))
        return -float(mark.args[0]) if mark else 0.0
    items.sort(key=cost)
    if not BEYOND_CI:
        for item in items:
            mark = item.get_closest_marker("beyond_ci")
            if mark:
                item.add_marker(pytest.mark.skip(reason=f"a {mark.args[0]:.0f} s run beyond CI's budget: "
                                                        "TSUNAMICASE_BEYOND_CI=1 runs it"))


def have_openfoam() -> bool:
    return shutil.which("interFoam") is not None


requires_openfoam = pytest.mark.skipif(not have_openfoam(), reason="interFoam not on PATH (apt-get install openfoam)")


@pytest.fixture
def cases_dir() -> Path:
    return CASES


@pytest.fixture
def data_dir() -> Path:
    if not DATA.is_dir():
        pytest.skip(f"shared reference data not found at {DATA}")
    return DATA
