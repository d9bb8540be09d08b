"""Where a result came from: date, host, versions, the command line and the source's git commit.

Written into every result file's global attributes (``run_*``), so that a netCDF file found later
says what made it without its run directory.
"""

from __future__ import annotations

import datetime as _dt
import functools
import platform
import socket
import subprocess
import sys
from pathlib import Path

from . import __version__


@functools.cache
def _git_commit() -> str:
    """The commit of the tsunamicase checkout ("" when it is not a git checkout), '+dirty' if modified."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        return ""
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=5)
        if head.returncode != 0:
            return ""
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5)
        return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return ""


def _version(module: str) -> str:
    mod = sys.modules.get(module)
    if mod is None:
        try:
            from importlib.metadata import version

            return version(module)
        except Exception:  # not installed
            return ""
    return str(getattr(mod, "__version__", ""))


def run_metadata() -> dict[str, str]:
    """The ``run_*`` attributes: UTC time, host, platform, versions, command line, git commit."""
    meta = {
        "run_date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "run_host": socket.gethostname(),
        "run_platform": platform.platform(),
        "run_command": " ".join([Path(sys.argv[0]).name] + sys.argv[1:]) if sys.argv else "",
        "run_git_commit": _git_commit(),
        "version_tsunamicase": __version__,
        "version_python": platform.python_version(),
    }
    for m in ("numpy", "numba", "xarray", "scipy"):
        v = _version(m)
        if v:
            meta[f"version_{m}"] = v
    return meta
