"""Run-up lines (plugins/sph/runup.py): still water stands at its level up every wall, in 2-D and 3-D;
a dam break's run-up on the far wall starts when the surge arrives; bad input names its key.

Measured (2026-12-25, cases/hydrostatic_2d.yaml at rest): the run-up lines read within 0.018 dp of
the still-water level at dp 0.04 m (2-D, 0.3 s; 3-D, 0.2 s, 0.017 dp) and within 0.02 dp at dp 0.02 m
(2-D, 0.5 s), while an elevation gauge dp/2 from the wall reads 5.8 mm (0.29 dp, 2-D, dp 0.02 m) and
18.4 mm (0.46 dp, 3-D, dp 0.04 m) low: the wall holds part of the gauge's support (the run-up line's
wet rule counts it). Bound: STILL of dp.
"""
from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from tests.helpers.sph_runs import run_cached
from tsunamicase.cli import app

STILL = 0.1  # [dp]: measured 0.018 dp at most, 0.29-0.46 dp for a plain gauge at the wall
CASE = "hydrostatic_2d.yaml"
TANK_3D = ("dimension=3", "resolution.dp=0.04", "domain.tank={min: [0, 0, 0], max: [0.48, 0.32, 0.4]}",
           "water=[{still: {level: 0.2}}]", "requests.pressure=[]",
           "requests.elevation=[{name: G1, x: 0.24, y: 0.16}, {name: Gw, x: 0.46, y: 0.16}]")


def test_still_water_stands_at_its_level_up_the_walls_2d(tmp_path):
    code, ds = run_cached(CASE, ("resolution.dp=0.04", "time.end=0.3",
                                 "requests.runup=[{name: R0, face: xmin}, {name: R1, face: xmax}]"), str(tmp_path))
    assert code == 0
    r = ds.runup.values
    assert ds.runup.attrs["units"] == "m" and list(ds.runup_line.values) == ["R0", "R1"]
    assert np.all(np.isfinite(r)) and np.abs(r).max() <= STILL * 0.04, np.abs(r).max()
    assert ds.runup_position.values[:, 0].tolist() == [0.0, 0.8]
    assert np.allclose(ds.runup_max.values, np.nanmax(r, axis=0))


def test_still_water_stands_at_its_level_up_the_walls_3d(tmp_path):
    code, ds = run_cached(CASE, TANK_3D + ("time.end=0.2", "requests.runup=[{name: R0, face: xmin}, "
                                           "{name: R1, face: ymax, at: [0.1, 0.3]}]"), str(tmp_path))
    assert code == 0
    r = ds.runup.values
    assert np.all(np.isfinite(r)) and np.abs(r).max() <= STILL * 0.04, np.abs(r).max()
    # 'at' is put on the face's plane: y = 0.32 for the ymax wall
    assert np.allclose(ds.runup_position.values, [[0.0, 0.16, 0.0], [0.1, 0.32, 0.0]])


def test_the_dam_break_runs_up_the_far_wall_after_it_arrives(tmp_path):
    code, ds = run_cached("dambreak_wall_2d.yaml", ("resolution.dp=0.05", "time.end=0.9", "requests.pressure=[]",
                                                    "requests.force=[]", "requests.runup=[{name: R, face: xmax}]"),
                          str(tmp_path))
    assert code == 0
    r, t = ds.runup.sel(runup_line="R").values, ds.time.values
    front = ds.front_position.values
    arrived = front >= 3.22 - 2 * 0.05
    first = t[np.argmax(arrived)]
    # dry before the surge gets to the wall, wet from soon after; the run-up sheet climbs the wall
    assert np.all(np.isnan(r[t < first - 0.05]))
    assert np.all(np.isfinite(r[t > first + 0.05]))
    # measured 0.32 m at 0.725 s; a line that missed the sheet would read the bore's depth, under 0.1 m
    assert float(ds.runup_max.sel(runup_line="R")) > 0.16
    assert float(ds.runup_max_time.sel(runup_line="R")) > first


@pytest.mark.parametrize("runup, key", [
    ("[{name: R, structure: house, face: xmax}]", "requests.runup.0.structure"),
    ("[{name: R, face: ymax}]", "requests.runup.0.face"),
    ("[{name: R, face: zmin}]", "requests.runup.0.face"),  # the floor is not a vertical face
    ("[{name: R, face: xmax, at: [3.0, 0.1]}]", "requests.runup.0.at"),  # no 'at' in 2-D
    ("[{name: R, face: xmax, height: 1}]", "requests.runup.0.height"),
    ("[{name: R, face: xmax}, {name: R, face: xmin}]", "requests.runup.1.name"),
])
def test_bad_runup_lines_name_their_key(runup, key, cases_dir):
    res = CliRunner().invoke(app, ["validate", str(cases_dir / "dambreak_wall_2d.yaml"), "--set",
                                   f"requests.runup={runup}"])
    assert res.exit_code == 2, res.output
    assert key in res.output


def test_a_3d_line_off_the_face_names_at(cases_dir):
    sets = [x for s in TANK_3D + ("requests.runup=[{name: R, face: ymax, at: [0.9, 0.32]}]",) for x in ("--set", s)]
    res = CliRunner().invoke(app, ["validate", str(cases_dir / CASE), *sets])
    assert res.exit_code == 2, res.output
    assert "requests.runup.0.at" in res.output and "beyond the face" in res.output
