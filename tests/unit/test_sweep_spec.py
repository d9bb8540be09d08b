"""Sweep files: the shipped one reads, points are named from their values, bad ones name the key."""

from __future__ import annotations

from pathlib import Path

import pytest

from tsunamicase.caseio import CaseError
from tsunamicase.sweep import load_spec, point_name, points

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_sweep_has_its_grid():
    spec, case = load_spec(ROOT / "cases" / "sweeps" / "dambreak_resolution.yaml")
    assert case.resolve() == (ROOT / "cases" / "dambreak_2d.yaml").resolve()
    pts = points(spec)
    assert [p.name for p in pts] == ["dp-0.02_boundary-dbc", "dp-0.02_boundary-mdbc", "dp-0.01_boundary-dbc",
                                     "dp-0.01_boundary-mdbc"]
    assert pts[1].index == (0, 1)
    assert pts[1].sets == ["time.end=0.4", "resolution.dp=0.02", "solver.sph.boundary=mdbc"]


def test_point_names_are_folder_names():
    assert point_name({"structures.0.box.yaw_deg": 30, "wave.solitary_piston.height": 0.5}) == "yaw_deg-30_height-0.5"
    assert "/" not in point_name({"a": "x/y"})


def test_bad_sweep_files_name_the_key(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("name: s\ncase: nowhere.yaml\ngrid: {resolution.dp: [0.1]}\n")
    with pytest.raises(CaseError) as exc:
        load_spec(p)
    assert "case" in str(exc.value)
    p.write_text(f"name: s\ncase: {ROOT / 'cases' / 'dambreak_2d.yaml'}\ngrid: {{resolution.dp: []}}\nextra: 1\n")
    with pytest.raises(CaseError) as exc:
        load_spec(p)
    assert "extra: unknown key" in str(exc.value)


def test_compound_keys_change_together_under_their_label():
    spec, _ = load_spec(ROOT / "cases" / "sweeps" / "cube_orientation.yaml")
    pts = points(spec)
    assert len(pts) == 18  # Table 5.2: yaw x H x aisle
    p = pts[1]
    assert p.name == "yaw_deg-0_height-0.1_aisle--2.5..2.5"
    assert p.sets[-2:] == ["domain.tank.min.1=-2.5", "domain.tank.max.1=2.5"]


def test_compound_key_needs_one_value_per_path(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(f"name: s\ncase: {ROOT / 'cases' / 'dambreak_2d.yaml'}\ngrid: {{'w=a.b,c.d': [[1, 2, 3]]}}\n")
    spec, _ = load_spec(p)
    with pytest.raises(CaseError) as exc:
        points(spec)
    assert "grid.w=a.b,c.d" in str(exc.value)
