"""The verification targets of docs/validation/results.toml, by id: the tolerance a test asserts comes
from there, so docs/validation/index.md (generated from the same file) shows what CI checks."""

from __future__ import annotations

import functools
import tomllib
from pathlib import Path

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "validation" / "results.toml"


@functools.lru_cache(maxsize=1)
def rows() -> dict[str, dict]:
    return {r["id"]: r for r in tomllib.loads(RESULTS.read_text())["row"]}


def target(row_id: str) -> dict:
    """The row ``row_id`` (KeyError naming the file when it has none)."""
    try:
        return rows()[row_id]
    except KeyError:
        raise KeyError(f"{RESULTS} has no row '{row_id}'") from None


def tolerance(row_id: str):
    return target(row_id)["tolerance"]
