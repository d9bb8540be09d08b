"""Particle generation: the bed's boundary layers follow its polyline (no lattice staircase)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

from tsunamicase.caseio import load_case
from tsunamicase.runner import prepare
from tsunamicase_sph.generation import BOUNDARY, FLUID, bed_distance, boundary_layers, generate

CASES = Path(__file__).resolve().parents[2] / "cases"


def _particles(case, sets):
    scene, _ = prepare(load_case(CASES / case, sets))
    h = 1.2 * np.sqrt(scene.dim) * scene.dp
    layers = boundary_layers(h, scene.dp, None)
    paddle = scene.wave.spec.x0 if scene.wave is not None else None
    return scene, layers, generate(scene, h, layers, paddle=paddle, hydrostatic_c0=10.0)


@pytest.mark.parametrize("case, sets", [("runup_synolakis_2d.yaml", ["resolution.dp=0.03"]),
                                        ("linton_wall_2d.yaml", ["resolution.dp=0.1"])])
def test_bed_layers_follow_the_slope(case, sets):
    scene, layers, p = _particles(case, sets)
    dp = scene.dp
    fluid = p.kind == FLUID
    bed = (p.kind == BOUNDARY) & (p.pos[:, 0] > scene.tank_lo[0]) & (p.pos[:, 0] < scene.tank_hi[0]) & \
        (p.pos[:, -1] < scene.bed_z(p.pos[:, 0]))
    # every bed particle sits (k + 1/2) dp under the bed line, k < layers (a staircase would not)
    k = bed_distance(scene, p.pos[bed]) / dp - 0.5
    assert np.allclose(k, np.round(k), atol=0.02)
    assert k.min() > -0.02 and k.max() < layers - 1 + 0.02
    # its ghost is its mirror across the line: the ghost lies as far above the bed as the particle under it
    ghost = p.pos[bed] + p.ghost[bed]
    assert np.allclose(bed_distance(scene, ghost), bed_distance(scene, p.pos[bed]), atol=1e-9)
    assert np.all(ghost[:, -1] > scene.bed_z(ghost[:, 0]) - 1e-9)
    # no two boundary particles closer than dp/2 on the slopes (no duplicates of lattice floor sites)
    pb = p.pos[p.kind == BOUNDARY]
    d, _ = cKDTree(pb).query(pb, k=2)
    assert d[:, 1].min() > 0.5 * dp
    # the water keeps at least dp/2 from the bed line and a full dp from the boundary particles
    assert bed_distance(scene, p.pos[fluid]).min() >= 0.5 * dp - 1e-9
    dfb, _ = cKDTree(pb).query(p.pos[fluid])
    assert dfb.min() >= dp * (1 - 1e-9)


def test_flat_floor_is_the_lattice():
    # a flat bed profile gives the same floor as no profile at all (the aligned layers coincide with the lattice)
    sets = ["resolution.dp=0.05"]
    s0, _, p0 = _particles("hydrostatic_2d.yaml", sets)
    s1, _, p1 = _particles("hydrostatic_2d.yaml", sets + ["bathymetry={profile: [[0.0, 0.0], [0.8, 0.0]]}"])
    assert p0.info["n_fluid"] == p1.info["n_fluid"]
    a = np.unique(np.round(p0.pos / 1e-9).astype(np.int64), axis=0)
    b = np.unique(np.round(p1.pos / 1e-9).astype(np.int64), axis=0)
    assert len(a) == len(p0.pos) and len(b) == len(p1.pos)
    assert np.array_equal(a, b)


@pytest.mark.parametrize("length, wall", [(0.8, 0.8), (0.805, 0.8), (0.815, 0.82)])
def test_tank_walls_where_the_lattice_puts_them(length, wall):
    # the lattice starts at the tank's min corner: a length that is not a whole number of dp (0.02 m)
    # moves the max wall to the nearest site face, and validation warns about it
    loaded = load_case(CASES / "hydrostatic_2d.yaml", ["resolution.dp=0.02", f"domain.tank.max=[{length}, 0.6]",
                                                      "water=[{block: {min: [0.0, 0.0], max: [%g, 0.3]}}]" % length])
    scene, _ = prepare(loaded)
    assert any(k == "domain.tank.max" and "lattice" in m for k, m in scene.warnings) == (wall != length)
    h = 1.2 * np.sqrt(2) * scene.dp
    p = generate(scene, h, boundary_layers(h, scene.dp, None))
    assert p.info["wall_hi"][0] == pytest.approx(wall, abs=1e-12)
    assert p.info["wall_lo"][0] == pytest.approx(0.0, abs=1e-12) and p.info["wall_hi"][1] == 0.6
    fluid = p.kind == FLUID
    # the water fills the tank up to dp/2 from the lattice's wall, whose first layer is dp/2 beyond it
    assert p.pos[fluid, 0].max() == pytest.approx(wall - 0.01, abs=1e-12)
    beyond = p.pos[(p.kind == BOUNDARY) & (p.pos[:, 0] > wall - 1e-9), 0]
    assert beyond.min() == pytest.approx(wall + 0.01, abs=1e-12)


def _columns(scene, pos):
    """Per lattice column of water: x, particle count, lowest particle's height."""
    xs, ix = np.unique(np.round(pos[:, 0], 9), return_inverse=True)
    zmin = np.full(len(xs), np.inf)
    np.minimum.at(zmin, ix, pos[:, -1])
    return xs, np.bincount(ix), zmin


def test_fit_bed_stands_the_water_on_the_slope():
    # the lattice leaves the slope's water dp/2 to 3 dp/2 above the bed line (half a particle short
    # per column on average); fit_bed (mDBC's generation) lowers each column to dp/2 from the line
    # and keeps its count within half a particle of (level - bed) / dp
    scene, layers, lattice = _particles("runup_synolakis_2d.yaml", ["resolution.dp=0.03"])
    dp, h = scene.dp, 1.2 * np.sqrt(2) * scene.dp
    fitted = generate(scene, h, layers, paddle=scene.wave.spec.x0, hydrostatic_c0=10.0, fit_bed=True)
    level = scene.still_water[0][0]
    out = {}
    for name, p in (("lattice", lattice), ("fitted", fitted)):
        fluid = p.pos[p.kind == FLUID]
        xs, count, zmin = _columns(scene, fluid)
        bed = scene.bed_z(xs)
        slope = bed > 1e-9
        gap = bed_distance(scene, np.stack([xs, zmin], axis=1)) / dp
        out[name] = (count - (level - bed) / dp, gap, slope)
        assert bed_distance(scene, fluid).min() >= 0.5 * dp * (1 - 1e-9)
        dfb, _ = cKDTree(p.pos[p.kind == BOUNDARY]).query(fluid)
        assert dfb.min() >= dp * (1 - 1e-9)
        assert p.info["n_fluid"] == len(fluid)
    err, gap, slope = out["lattice"]
    assert gap[slope].max() > 1.4 and err[slope].mean() == pytest.approx(-0.5, abs=0.05)  # measured -0.500
    err, gap, slope = out["fitted"]
    assert np.allclose(gap[slope], 0.5, atol=1e-6)
    assert np.all(np.abs(err[slope]) <= 0.5 + 1e-6) and abs(err[slope].mean()) < 0.05  # measured -0.002
    # the water over the flat part of the bed is the lattice's, to the bit
    flat_l = lattice.pos[(lattice.kind == FLUID) & (lattice.pos[:, 0] < -scene.dp - 5.955)]
    flat_f = fitted.pos[(fitted.kind == FLUID) & (fitted.pos[:, 0] < -scene.dp - 5.955)]
    assert np.array_equal(flat_l, flat_f)
