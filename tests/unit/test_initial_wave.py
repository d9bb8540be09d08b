"""The solitary initial condition (water[i].still.solitary): the scene's checks, and the particles
the SPH generator makes: the surface and the velocity of the paddle's theory."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from tsunamicase.caseio import CaseError, load_text
from tsunamicase.scene import resolve
from tsunamicase.waves import SolitaryProfile

CASE = """
schema_version: 1
name: ic
dimension: 2
resolution: {dp: 0.01}
time: {end: 0.1, output_interval: 0.01}
domain: {tank: {min: [0.0, 0.0], max: [6.0, 0.5]}}
water:
  - still: {level: 0.2, solitary: {height: 0.06, crest_x: 3.0}}
requests:
  elevation: [{name: G, x: 3.0}]
"""


def scene_with(**solitary):
    raw = yaml.safe_load(CASE)
    raw["water"][0]["still"]["solitary"].update(solitary)
    return resolve(load_text(yaml.safe_dump(raw)))


def test_profile_is_the_paddles_theory():
    p = SolitaryProfile(0.06, 0.2, 3.0)
    assert p.eta(3.0) == pytest.approx(0.06)
    assert p.k == pytest.approx(math.sqrt(3 * 0.06 / (4 * 0.2 ** 3)))
    u, w = p.velocity(np.array([3.0]), np.array([0.1]), np.array([0.0]))
    assert u[0] == pytest.approx(math.sqrt(9.81 * 0.26) * 0.06 / 0.26)  # c eta / (h + eta), as Goring's paddle
    assert w[0] == pytest.approx(0.0, abs=1e-12)  # the crest: du/dx = 0
    # ahead of the crest the water rises: w > 0, growing with height above the bed
    _, w = p.velocity(np.array([3.3, 3.3]), np.array([0.05, 0.15]), np.zeros(2))
    assert 0 < w[0] < w[1]


def test_generated_particles_carry_the_wave():
    from tsunamicase_sph.generation import FLUID, generate

    scene = scene_with()
    dp = scene.dp
    parts = generate(scene, math.sqrt(2) * dp, 3, hydrostatic_c0=20.0)
    fl = parts.kind == FLUID
    x, z = parts.pos[fl, 0], parts.pos[fl, 1]
    prof = scene.initial_waves[0]
    # every column's top particle lies within dp of the surface level + eta
    cols = np.round(x / dp).astype(int)
    top = np.full(cols.max() + 1, -np.inf)
    np.maximum.at(top, cols, z)
    xc = (np.arange(len(top)) + 0.5) * dp
    have = np.isfinite(top)
    surface = 0.2 + prof.eta(xc[have])
    assert np.all(np.abs(top[have] + 0.5 * dp - surface) <= dp)
    # the wave's water beyond the still water's: its volume, the integral of H sech^2(k x), 2 H / k
    extra = fl.sum() - 0.2 / dp * 6.0 / dp
    volume = 2 * 0.06 / prof.k
    assert extra * dp * dp == pytest.approx(volume, rel=0.1)
    u, w = prof.velocity(x, z, np.zeros_like(x))
    np.testing.assert_allclose(parts.vel[fl, 0], u)
    np.testing.assert_allclose(parts.vel[fl, 1], w)
    assert np.all(parts.vel[~fl] == 0.0)


@pytest.mark.parametrize("change, key", [({"height": 0.2}, "water.0.still.solitary.height"),
                                         ({"crest_x": 9.0}, "water.0.still.solitary.crest_x")])
def test_a_broken_or_misplaced_wave_is_refused(change, key):
    with pytest.raises(CaseError) as exc:
        scene_with(**change)
    assert key in str(exc.value)


def test_a_cut_off_wave_warns():
    scene = scene_with(crest_x=0.5)
    assert any(k == "water.0.still.solitary.crest_x" and "cut off" in m for k, m in scene.warnings)


def test_openfoam_refuses_the_initial_wave_naming_the_key():
    from tsunamicase.registry import discover
    from tsunamicase.runner import check_run

    if not discover()["openfoam"].available:
        pytest.skip("OpenFOAM is not installed here")
    raw = yaml.safe_load(CASE)
    raw["requests"]["crosscheck"] = ["openfoam"]
    with pytest.raises(CaseError) as exc:
        check_run(load_text(yaml.safe_dump(raw)))
    assert "water.0.still.solitary" in str(exc.value) and "OpenFOAM" in str(exc.value)
