"""A structure face force equals the sum of its panel's p * A (issue 4), on synthetic pressures.

The scene expands a face into a panel of probes with tributary weights (m² in 3-D, m per metre in
2-D); the SPH plugin's measurement (tsunamicase_sph.measure.Measurements) reports the face force
as F = sum_i p_i w_i over the face's probes. Here the SPH interpolation is replaced by a synthetic
hydrostatic field p(z) = rho g max(h - z, 0), so the force must equal the analytic hydrostatic
force within the discretisation error of the panel: the panel is the midpoint rule on cells of
height dz, exact for a pressure linear over each cell; only the cell holding the still-water
line z = h (where p has its kink) errs, by at most rho g b dz^2 / 8 (b: the face width; 1 in 2-D).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tsunamicase.caseio import load_text
from tsunamicase.scene import resolve
from tsunamicase_sph.kernels import CellGrid
from tsunamicase_sph.measure import Measurements

RHO, G = 1000.0, 9.81

BOX_3D = """
schema_version: 1
name: face_force_box
dimension: 3
resolution: {dp: 0.05}
time: {end: 0.1}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0, 0.0], max: [2.0, 1.0, 1.0]}}
water:
  - still: {level: 0.25}
structures:
  - name: cube
    box: {center: [1.0, 0.5, 0.0], size: [0.2, 0.4, 0.3], yaw_deg: 0.0}
requests:
  force:
    - {structure: cube, faces: [front, left, top], spacing: 0.04}
"""

WALL_2D = """
schema_version: 1
name: face_force_wall
dimension: 2
resolution: {dp: 0.02}
time: {end: 0.1}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [2.0, 1.0]}}
water:
  - still: {level: 0.37}
structures:
  - name: wall
    wall: {x: 1.5, thickness: 0.1, height: 0.5}
requests:
  force:
    - {structure: wall, faces: [front]}
"""


def _scene(text, sets=()):
    return resolve(load_text(text, list(sets)))


def _hydrostatic(h):
    def sample(points, pos, vel, rho, press, mass, kind, cell_start, cell_end, lo, inv_cell, ncell, kc, open_min, p, v,
               ks, solid):
        p[:] = RHO * G * np.clip(h - points[:, -1], 0.0, None)
        v[:] = 0.0
        ks[:] = 1.0
        solid[:] = 0.0

    return sample


def _measured_force(scene, h):
    """The SPH plugin's force output for the synthetic field p(z) = rho g (h - z)+."""
    dp = scene.dp
    grid = CellGrid(scene.tank_lo - 4 * dp, scene.tank_hi + 4 * dp, 1.5 * dp)
    m = Measurements(scene, frozenset({"probe.pressure", "load.surface_pressure", "load.surface_force"}), grid,
                     1.5 * dp, "wendland", probe_offset=0.0)
    m.sample = _hydrostatic(h)  # instead of the SPH interpolation: the pressure field is given
    c = 0.5 * (scene.tank_lo + scene.tank_hi)
    state = SimpleNamespace(pos=c[None].copy(), vel=np.zeros((1, scene.dim)), rho=np.full(1, RHO),
                            mass=np.ones(1), kind=np.zeros(1, np.int8))
    out = m(state, np.zeros(1), SimpleNamespace(cell_start=None, cell_end=None), scene.tank_lo, scene.tank_hi)
    return dict(zip(scene.surfaces, out["force"])), out["pressure"]


def _cell_height(scene, label):
    z = np.unique(np.round(scene.probes.position[scene.surfaces[label], -1], 12))
    return float(np.diff(z).min()) if len(z) > 1 else None


@pytest.mark.parametrize("yaw", [0.0, 30.0])
def test_panel_weights_sum_to_the_face_area(yaw):
    scene = _scene(BOX_3D, [f"structures.0.box.yaw_deg={yaw}"])
    w = scene.probes.weight
    assert w[scene.surfaces["cube.front"]].sum() == pytest.approx(0.4 * 0.3, rel=1e-12)
    assert w[scene.surfaces["cube.left"]].sum() == pytest.approx(0.2 * 0.3, rel=1e-12)
    assert w[scene.surfaces["cube.top"]].sum() == pytest.approx(0.2 * 0.4, rel=1e-12)
    face = scene.structure("cube").faces["front"]
    assert face.area == pytest.approx(0.12, rel=1e-12)
    # every probe of the front panel carries the face normal (into the fluid)
    n = scene.probes.normal[scene.surfaces["cube.front"]]
    a = np.deg2rad(yaw)
    np.testing.assert_allclose(n, np.tile([-np.cos(a), -np.sin(a), 0.0], (len(n), 1)), atol=1e-12)


@pytest.mark.parametrize("yaw", [0.0, 30.0])
@pytest.mark.parametrize("h", [0.25, 0.2333, 0.5])
def test_box_face_force_is_sum_of_p_times_area(yaw, h):
    scene = _scene(BOX_3D, [f"structures.0.box.yaw_deg={yaw}"])
    force, p = _measured_force(scene, h)
    w = scene.probes.weight
    for label in ("cube.front", "cube.left"):
        idx = scene.surfaces[label]
        # the plugin's force is exactly the panel sum of p * A
        assert force[label] == pytest.approx(float(np.dot(p[idx], w[idx])), rel=1e-12)
        # ... and that sum is the hydrostatic force within the midpoint rule's error
        b = 0.4 if label == "cube.front" else 0.2
        hw = min(h, 0.3)  # wetted height of the face (0.3 m high)
        exact = RHO * G * b * (h * hw - 0.5 * hw ** 2)
        dz = _cell_height(scene, label)
        assert dz == pytest.approx(0.3 / round(0.3 / 0.04), rel=1e-9)
        bound = RHO * G * b * dz ** 2 / 8.0 if h < 0.3 else 1e-9 * exact  # no kink on a submerged face
        assert abs(force[label] - exact) <= bound * (1 + 1e-9) + 1e-9, (label, force[label], exact, bound)
    # the top face (z = 0.3) is dry unless the water stands above it: p = rho g (h - 0.3)+ over its area
    top = RHO * G * max(h - 0.3, 0.0) * 0.2 * 0.4
    assert force["cube.top"] == pytest.approx(top, rel=1e-9, abs=1e-9)


def test_wall_face_force_per_metre_2d():
    h = 0.37
    scene = _scene(WALL_2D)
    idx = scene.surfaces["wall.front"]
    w = scene.probes.weight[idx]
    assert w.sum() == pytest.approx(0.5, rel=1e-12)  # m per metre of width: the face height
    assert len(idx) == round(0.5 / scene.dp)  # a probe every dp up the wall
    force, p = _measured_force(scene, h)
    assert force["wall.front"] == pytest.approx(float(np.dot(p[idx], w)), rel=1e-12)
    exact = 0.5 * RHO * G * h ** 2  # N per metre
    dz = scene.dp
    assert abs(force["wall.front"] - exact) <= RHO * G * dz ** 2 / 8.0 * (1 + 1e-9)
    # the error is that of the single cell holding the water line, computed exactly
    a = np.floor(h / dz) * dz
    t = h - a
    cell_err = 0.5 * t ** 2 - dz * max(t - 0.5 * dz, 0.0)
    assert exact - force["wall.front"] == pytest.approx(RHO * G * cell_err, rel=1e-6, abs=1e-9)
