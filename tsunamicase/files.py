"""Reading what a case names: the case file itself and the data files it points at.

Every refusal is a :class:`~tsunamicase.caseio.CaseError`-style ``(key, message)`` pair, so that the
CLI exits 2 with the reason and no traceback. What is refused:

* a case file that is not a regular file, is larger than :data:`MAX_CASE_BYTES`, holds NUL bytes
  (a binary file) or bytes that are not UTF-8;
* a data file (an STL surface, a paddle trajectory, a load file) that is not a regular file or is
  larger than its limit; an STL surface also when it lies outside the case's folder and every
  allowed data folder.

Allowed data folders: the case file's folder and everything under it, and each folder named in
the environment variable ``TSUNAMICASE_DATA_PATH`` (separated like ``PATH``). The limits come from
``TSUNAMICASE_MAX_CASE_BYTES``, ``TSUNAMICASE_MAX_STL_BYTES`` and ``TSUNAMICASE_MAX_DATA_BYTES`` when
set.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

MAX_CASE_BYTES = 1_000_000  # a case is a page of YAML; the largest shipped one is ~4 kB
MAX_STL_BYTES = 1_000_000  # ~20,000 binary facets: far more than a building's surface needs
MAX_DATA_BYTES = 8_000_000_000  # trajectories, load records, upstream results (as large as a run writes)


def limit(name: str, default: int) -> int:
    v = os.environ.get(name)
    try:
        return int(float(v)) if v else default
    except ValueError:
        return default


def allowed_folders(base_dir: Path) -> list[Path]:
    dirs = [Path(base_dir).resolve()]
    for d in os.environ.get("TSUNAMICASE_DATA_PATH", "").split(os.pathsep):
        if d.strip():
            dirs.append(Path(d).expanduser().resolve())
    return dirs


def _size_text(n: float) -> str:
    return f"{n / 1e6:.3g} MB" if n >= 1e5 else f"{n:.0f} bytes"


def regular_file_problem(p: Path, max_bytes: int, what: str, env: str) -> str | None:
    """Why ``p`` cannot be read as a ``what`` (None when it can): missing, not a regular file, too large."""
    try:
        st = os.stat(p)
    except OSError as exc:
        return f"cannot read {what} {p}: {exc.strerror}"
    if not stat.S_ISREG(st.st_mode):
        return f"{what} {p} is not a regular file"
    if st.st_size > max_bytes:
        return (f"{what} {p} is {_size_text(st.st_size)}, over the limit of {_size_text(max_bytes)} "
                f"(raise it with {env})")
    return None


def read_case_text(p: Path) -> tuple[str | None, str | None]:
    """(text, None) or (None, why it cannot be read as a case file)."""
    why = regular_file_problem(p, limit("TSUNAMICASE_MAX_CASE_BYTES", MAX_CASE_BYTES), "case file",
                               "TSUNAMICASE_MAX_CASE_BYTES")
    if why:
        return None, why
    data = p.read_bytes()
    if b"\x00" in data:
        return None, f"case file {p} is a binary file (it holds NUL bytes), not YAML text"
    try:
        return data.decode("utf-8"), None
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        return None, (f"case file {p} is not UTF-8 text: byte 0x{data[exc.start]:02x} on line {line} "
                      "(save it as UTF-8)")


def data_file(base_dir: Path, path: str, what: str, max_bytes: int = MAX_DATA_BYTES,
              env: str = "TSUNAMICASE_MAX_DATA_BYTES", confine: bool = True) -> tuple[Path | None, str | None]:
    """(resolved path, None) or (None, why): a data file a case reads, relative to the case's folder.
    ``confine``: it must lie under an allowed folder (geometry the case is built from; an upstream
    run's results, which live in ``runs/``, are not confined)."""
    p = Path(path).expanduser()
    if not p.is_absolute():
        p = Path(base_dir) / p
    real = p.resolve()
    folders = allowed_folders(base_dir)
    if confine and not any(real == d or d in real.parents for d in folders):
        return None, (f"{what} {p} lies outside the case's folder {folders[0]}; put it there or name its folder "
                      "in TSUNAMICASE_DATA_PATH")
    why = regular_file_problem(real, limit(env, max_bytes), what, env)
    return (None, why) if why else (real, None)
