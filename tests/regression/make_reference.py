"""Regenerate the stored regression datasets (only on purpose, after a reviewed change of numerics).

    python tests/regression/make_reference.py
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # run as a script from anywhere
from tests.helpers.regression import CASES, KEEP, REF, run  # noqa: E402

if __name__ == "__main__":
    import tempfile

    REF.mkdir(parents=True, exist_ok=True)
    for name in CASES:
        with tempfile.TemporaryDirectory() as d:
            res, ds = run(name, Path(d) / "run")
            assert res.exit_code == 0, res.output
            ds[[v for v in KEEP if v in ds]].to_netcdf(REF / f"{name}.nc")
            print("wrote", REF / f"{name}.nc")
