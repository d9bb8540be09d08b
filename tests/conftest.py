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
