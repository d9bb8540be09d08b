"""OpenFOAM meshes and case files written from scenes (no OpenFOAM needed).

The meshes must be orthogonal (the reason is in docs/openfoam.md), closed, in
OpenFOAM's upper-triangular face order, with the patches the probes and forces use.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.scene import resolve
from tsunamicase_openfoam import casewriter as cw
from tsunamicase_openfoam import mesh as M
from tsunamicase_openfoam import sampling
from tsunamicase_openfoam.foamdict import read_foam_file

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "openfoam"


def _scene(path, *sets):
    return resolve(load_case(path, list(sets)))


def _check_polymesh(pm: M.PolyMesh):
    nc = pm.n_cells
    ni = len(pm.neighbour)
    # upper-triangular: owner < neighbour, sorted by owner then neighbour
    assert np.all(pm.owner[:ni] < pm.neighbour)
    key = pm.owner[:ni].astype(np.int64) * (nc + 1) + pm.neighbour
    assert np.all(np.diff(key) > 0)
    cen, S = pm._geom(np.arange(len(pm.faces)))
    # orthogonal, axis-aligned faces only
    n = S / np.linalg.norm(S, axis=1, keepdims=True)
    assert np.allclose(np.sort(np.abs(n), axis=1)[:, :2], 0.0, atol=1e-12)
    # every cell closed: sum of outward area vectors = 0
    tot = np.zeros((nc, 3))
    np.add.at(tot, pm.owner, S)
    np.add.at(tot, pm.neighbour, -S[:ni])
    assert np.abs(tot).max() < 1e-12
    # internal faces point from owner to neighbour: build cell centres from faces
    counts = np.zeros(nc)
    cc = np.zeros((nc, 3))
    np.add.at(cc, pm.owner, cen)
    np.add.at(counts, pm.owner, 1)
    np.add.at(cc, pm.neighbour, cen[:ni])
    np.add.at(counts, pm.neighbour, 1)
    cc /= counts[:, None]
    d = cc[pm.neighbour] - cc[pm.owner[:ni]]
    assert np.all(np.einsum("ij,ij->i", d, S[:ni]) > 0)
    # boundary faces point out of their cell
    b = np.arange(ni, len(pm.faces))
    assert np.all(np.einsum("ij,ij->i", cen[b] - cc[pm.owner[b]], S[b]) > 0)


def test_box_tank_blockmesh_dict():
    sc = _scene(ROOT / "cases" / "dambreak_wall_2d.yaml", "resolution.dp=0.02", "solver.openfoam.cells_per_dp=0.6",
                "domain.tank.max=[3.22, 1.0]")  # the 1 m tank this size was set for
    grid = M.plan_grid(sc, 0.6)
    # break lines at the water block's edges: x = 1.2, z = 0.6
    assert any(abs(x - 1.2) < 1e-12 for x in grid.lines[0]) and any(abs(z - 0.6) < 1e-12 for z in grid.lines[2])
    assert grid.n_cells <= 3000
    d = M.block_mesh_dict(grid)
    assert sum(np.prod(b[2]) for b in d["blocks"]) == grid.n_cells
    names = d["boundary"][0::2]
    assert names == ["tank_xmin", "tank_xmax", "tank_zmin", "frontBack", "atmosphere"]
    assert d["boundary"][names.index("frontBack") * 2 + 1]["type"] == "empty"


def test_castellated_mesh_is_orthogonal_and_closed(tmp_path):
    sc = _scene(DATA / "wallbed.yaml")
    kind, grid = M.write_mesh(tmp_path, sc, 1.0)
    assert kind == "castellated"
    pm = M.read_polymesh(tmp_path)
    _check_polymesh(pm)
    assert set(pm.patches) == {"tank_xmin", "tank_xmax", "tank_zmin", "bed", "wall_front", "wall_back", "wall_top",
                               "atmosphere", "frontBack"}
    # the wall's front patch: exactly the wetted front face x = 1.7, from the stepped bed to z = base + 0.3
    cen, S = pm.patch_geometry("wall_front")
    assert np.allclose(cen[:, 0], 1.7) and np.all(S[:, 0] > 0)
    assert cen[:, 2].max() < sc.structure("wall").hi[1]
    # no cell centre inside the solid
    assert pm.n_cells == 564


def test_castellated_3d_box(tmp_path):
    sc = _scene(ROOT / "cases" / "kleefsman_3d.yaml", "resolution.dp=0.1")
    kind, grid = M.write_mesh(tmp_path, sc, 1.0)
    pm = M.read_polymesh(tmp_path)
    _check_polymesh(pm)
    for face in ("front", "back", "left", "right", "top"):
        assert f"box_{face}" in pm.patches
    assert "frontBack" not in pm.patches and "tank_ymin" in pm.patches


def test_bracket_interpolation_weights():
    cen = np.array([[3.22, 0.01], [3.22, 0.03], [3.22, 0.05], [3.22, 0.07]])
    n = np.array([-1.0, 0.0])
    assert sampling._bracket_2d(cen, np.array([3.22, 0.04]), n, 0.02) == [(1, pytest.approx(0.5)),
                                                                         (2, pytest.approx(0.5))]
    assert sampling._bracket_2d(cen, np.array([3.22, 0.035]), n, 0.02) == [(1, pytest.approx(0.75)),
                                                                          (2, pytest.approx(0.25))]
    assert sampling._bracket_2d(cen, np.array([3.22, 0.05]), n, 0.02) == [(2, 1.0)]
    assert sampling._bracket_2d(cen, np.array([3.22, 0.0]), n, 0.02) == [(0, 1.0)]  # beyond the end: nearest


def test_bracket_interpolation_3d():
    ys, zs = np.meshgrid([0.35, 0.45, 0.55, 0.65], [0.05, 0.15, 0.25], indexing="ij")
    cen = np.stack([np.full(ys.size, 1.0), ys.ravel(), zs.ravel()], 1)
    n = np.array([-1.0, 0.0, 0.0])
    picks = dict(sampling._bracket_3d(cen, np.array([1.0, 0.5, 0.1]), n, 0.1))
    assert sum(picks.values()) == pytest.approx(1.0)
    assert np.allclose(sum(w * cen[j] for j, w in picks.items()), [1.0, 0.5, 0.1])
    # below the last row along z: the edge row, still interpolated along y
    picks = dict(sampling._bracket_3d(cen, np.array([1.0, 0.4, 0.01]), n, 0.1))
    assert np.allclose(sum(w * cen[j] for j, w in picks.items()), [1.0, 0.4, 0.05])
    # a face not aligned with the grid: the nearest face
    assert sampling._bracket_3d(cen, np.array([1.0, 0.3, 0.06]), np.array([-0.7, 0.7, 0.0]), 0.1) == [(0, 1.0)]


def test_recurve_profile_castellated(tmp_path):
    sc = _scene(DATA / "recurve.yaml")
    kind, grid = M.write_mesh(tmp_path, sc, 1.0)
    pm = M.read_polymesh(tmp_path)
    _check_polymesh(pm)
    for face in ("slope", "berm", "wall", "lip"):
        assert pm.patches[f"seawall_{face}"]["nFaces"] > 0, face
    # the lip folds back seaward: its patch reaches x < 2.6 above z = 0.6, facing down/seaward
    cen, S = pm.patch_geometry("seawall_lip")
    assert cen[:, 0].min() < 2.5 and cen[:, 2].min() >= 0.58
    assert np.all((S[:, 0] > 0) | (S[:, 2] > 0))


def test_case_files(tmp_path):
    sc = _scene(ROOT / "cases" / "dambreak_wall_2d.yaml", "resolution.dp=0.04")
    info, grid = cw.write_case(sc, tmp_path, {"max_co": 0.4})
    cd = read_foam_file(tmp_path / "system" / "controlDict")
    assert cd["maxCo"] == 0.4 and cd["endTime"] == 2.0 and cd["adjustTimeStep"] is True
    tp = read_foam_file(tmp_path / "constant" / "transportProperties")
    assert tp["water"]["rho"] == 1000.0 and tp["phases"] == ["water", "air"]
    g = read_foam_file(tmp_path / "constant" / "g")
    assert g["value"] == [0.0, 0.0, -9.81]
    sf = read_foam_file(tmp_path / "system" / "setFieldsDict")
    box = sf["regions"][1]["box"]
    assert box[0][0] == 0.0 and box[1][0] == 1.2 and box[1][2] == 0.6
    assert (tmp_path / "system" / "blockMeshDict").is_file() and info.mesh_kind == "blockmesh"


def test_functions_place_probes_on_faces(tmp_path):
    sc = _scene(DATA / "wallbed.yaml")
    info, grid = cw.write_case(sc, tmp_path, {})
    cw.write_fields_for_mesh(tmp_path)
    info = sampling.write_functions(sc, tmp_path, {}, info, grid)
    fos = read_foam_file(tmp_path / "system" / "controlDict")["functions"]
    assert fos["pressure_wall_front"]["type"] == "patchProbes" and fos["pressure_wall_front"]["patch"] == "wall_front"
    assert fos["force_wall_front"]["patches"] == ["wall_front"]
    assert fos["elevation"]["fields"] == ["alpha.water"]
    # the panels of wall.front sit exactly on face centres: one sample each, weight 1
    for pr in info.probes:
        if pr["surface"] == "wall.front":
            assert len(pr["samples"]) == 1 and pr["samples"][0][2] == 1.0
    u = read_foam_file(tmp_path / "0" / "U")
    assert u["boundaryField"]["atmosphere"]["type"] == "pressureInletOutletVelocity"
    assert u["boundaryField"]["frontBack"] == {"type": "empty"}


def test_unwritable_waves_are_refused_with_the_key(tmp_path):
    """Regular and solitary piston waves become an inlet (tests/unit/test_openfoam_waves.py); the
    others are refused naming the YAML key (the planner's check does the same before a run)."""
    sc = _scene(ROOT / "cases" / "recurve_wall_irregular_2d.yaml", "resolution.dp=0.5")
    with pytest.raises(ValueError, match="wave.irregular_piston"):
        cw.write_case(sc, tmp_path, {})


def test_wave_mesh_starts_at_the_inlet_and_stays_orthogonal(tmp_path):
    sc = _scene(ROOT / "cases" / "recurve_wall_2d.yaml", "resolution.dp=0.5")
    kind, grid = M.write_mesh(tmp_path, sc, 1.0)
    pm = M.read_polymesh(tmp_path)
    _check_polymesh(pm)
    assert kind == "castellated" and grid.lines[0][0] == sc.wave.spec.x0
    cen, S = pm.patch_geometry(M.INLET)
    assert pm.patches[M.INLET]["type"] == "patch" and np.allclose(cen[:, 0], -45.0)
    assert np.allclose(S[:, 0] / np.linalg.norm(S, axis=1), -1.0)  # facing out of the domain, -x
    assert cen[:, 2].min() == pytest.approx(0.25) and "tank_xmin" not in pm.patches
