"""Tiny cases end to end through the CLI, compared with stored results (tests/data/regression).

The stored files come from ``tests/regression/make_reference.py`` (the cases: ``tests/helpers/regression.py``);
a change of numerics that moves them must be deliberate: rerun that script and say why in the commit. Tolerance: the solver is
deterministic (per-particle gather sums, no atomics), so results repeat to round-off; 1e-8
relative leaves room for a different thread count or CPU.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.regression import CASES, KEEP, REF, run


@pytest.mark.parametrize("name", sorted(CASES))
def test_matches_stored_results(name, tmp_path):
    ref_path = REF / f"{name}.nc"
    if not ref_path.is_file():
        pytest.fail(f"stored reference {ref_path} missing: run tests/regression/make_reference.py")
    res, ds = run(name, tmp_path / "run")
    assert res.exit_code == 0, res.output
    from tsunamicase.results import read_dataset

    ref = read_dataset(ref_path)
    for v in KEEP:
        if v in ref:
            scale = float(np.nanmax(np.abs(ref[v].values))) or 1.0
            np.testing.assert_allclose(ds[v].values, ref[v].values, rtol=1e-8, atol=1e-8 * scale, err_msg=v)
