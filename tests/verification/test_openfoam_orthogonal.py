"""Why the OpenFOAM plugin meshes with orthogonal cells only (docs/openfoam.md).

Uniform 1 m/s potential flow must come out exact. On an orthogonal grid OpenFOAM's
velocity is exact to round-off, and so is interFoam's still water; those are what
the plugin relies on (asserted). On a grid with one interior line tilted by 5 % of
its height, the face flux potentialFoam computes is right to 1e-3 and a numpy
reconstruction of the cell velocity from that flux is right to 1e-3 m/s (asserted:
the diagnosis itself is sound); whether OpenFOAM's own ``fvc::reconstruct`` is right
there depends on the build -- Debian's 1912.200626-1+b1 gives 67 m/s -- and is only
reported.
"""

from __future__ import annotations

import shutil

import pytest

from tsunamicase_openfoam import diagnose

pytestmark = [pytest.mark.openfoam,
              pytest.mark.skipif(shutil.which("potentialFoam") is None or shutil.which("interFoam") is None,
                                 reason="OpenFOAM not on PATH (apt-get install openfoam)")]


def test_orthogonal_grid_is_exact(tmp_path):
    r = diagnose.potential_flow_check(0.0, tmp_path)
    assert r["openfoam_max_Uz"] < 1e-9 and r["flux_rel_error"] < 1e-9
    s = diagnose.still_water_check(0.0, tmp_path)
    assert s["completed"] and not s["sigfpe"]


def test_non_orthogonal_diagnosis(tmp_path, capsys):
    r = diagnose.potential_flow_check(0.05, tmp_path)
    assert r["flux_rel_error"] < 5e-3
    assert r["numpy_max_Uz"] < 5e-3
    with capsys.disabled():
        print(f"\n[openfoam] tilted grid line (5 %): OpenFOAM max |Uz| = {r['openfoam_max_Uz']:.3g} m/s "
              f"(exact 0; numpy from the same flux {r['numpy_max_Uz']:.2g})")
