"""SPH and OpenFOAM on the same scene: the dam break on the wall with the cross-check.

``tsunamicase run cases/dambreak_wall_2d.yaml --set resolution.dp=0.02
--set 'requests.crosscheck=[openfoam]' --set solver.openfoam.cells_per_dp=0.6`` runs SPH
(2,601 particles) and then OpenFOAM (2,910 cells) on one scene; here shortened to 1.2 s.
Impulses over [arrival, arrival + 0.5 s] (arrival at 10 % of the OpenFOAM series'
20 Hz-filtered peak), of P1 and of the force on the wall.

Target: within 25 % of each other. Measured on 2026-12-13 with the SPH driver of that
day (no particle shifting): over 1.2 s, P1 -36 %, wall force -15 %; SPH's P1 sat near
1.7-2.0 kPa on the plateau where OpenFOAM and Buchner's measurement give 3.0-3.3 kPa, and
the P1 check was a strict expected failure. With the case's particle shifting (since
2026-12-25, docs/sph.md): P1 1202 against 1394 Pa s (-14 %), wall force 406 against 392 N s/m
(+4 %); both checks pass. On the whole wall profile see docs/validation/dam_breaks.md.
"""

from __future__ import annotations

import shutil

import pytest

from tests.helpers.targets import tolerance

from tsunamicase import compare as C
from tsunamicase.caseio import load_case
from tsunamicase.results import read_dataset
from tsunamicase.runner import run_case

pytestmark = [pytest.mark.openfoam, pytest.mark.slow, pytest.mark.xdist_group("openfoam_vs_sph"), pytest.mark.long(100),
              pytest.mark.skipif(shutil.which("interFoam") is None,
                                 reason="interFoam not on PATH (apt-get install openfoam)")]

SETS = ["resolution.dp=0.02", "requests.crosscheck=[openfoam]", "solver.openfoam.cells_per_dp=0.6", "time.end=1.2",
        "domain.tank.max=[3.22, 1.0]"]  # the tank these numbers were measured on
TOL = tolerance("sph_vs_openfoam_p1")  # 0.25


@pytest.fixture(scope="module")
def impulses(tmp_path_factory):
    from pathlib import Path

    out = tmp_path_factory.mktemp("crosscheck")
    case = Path(__file__).resolve().parents[2] / "cases" / "dambreak_wall_2d.yaml"
    outcome = run_case(load_case(case, SETS), out, quiet=True, progress=False)
    assert outcome.statuses == {"sph": "completed", "openfoam": "completed"}, outcome.messages
    sph, of = read_dataset(out / "sph.nc"), read_dataset(out / "openfoam.nc")
    st = C.Settings(cutoff_hz=20.0, threshold=0.1, impulse_window_s=0.5)
    res = {}
    for kind, dim, name in (("pressure", "probe", "P1"), ("force", "surface", "tank.xmax")):
        s_of = C.Series("openfoam", kind, name, of.time.values, of[kind].sel({dim: name}).values)
        s_sph = C.Series("sph", kind, name, sph.time.values, sph[kind].sel({dim: name}).values)
        _, f, _ = C.lowpass(s_of.t, s_of.v, st.cutoff_hz)
        level = st.threshold * f.max()
        res[name] = (C.series_metrics(s_sph, level, st)["impulse"], C.series_metrics(s_of, level, st)["impulse"])
    return res


def test_wall_force_same_order(impulses, capsys):
    with capsys.disabled():
        print("\n[crosscheck] impulses SPH / OpenFOAM: "
              + ", ".join(f"{k} {a:.0f} / {b:.0f} ({a / b - 1:+.0%})" for k, (a, b) in impulses.items()))
    sph, of = impulses["tank.xmax"]
    assert sph > 0 and of > 0
    assert 0.5 < sph / of < 2.0, f"wall force: SPH {sph:.0f}, OpenFOAM {of:.0f} N s/m"


@pytest.mark.parametrize("name", [
    # measured with mDBC and particle shifting at dp = 0.02 (2026-12-25): P1 -14 %, wall force +4 %;
    # without shifting (2026-12-13) P1 -36 % and the force -15 % (with DBC: -37 to -62 % and -39 %)
    "P1",
    "tank.xmax",
])
def test_impulse_within_tolerance(impulses, name):
    sph, of = impulses[name]
    assert abs(sph / of - 1) <= TOL, f"{name}: SPH {sph:.0f}, OpenFOAM {of:.0f} ({sph / of - 1:+.0%})"
