"""Damping zones (plugins/sph/damping.py): the velocity factor 1 - dt beta s^2 against numpy, only fluid
particles, nothing before the zone, full strength beyond its end; the zone's input checks; planned only
when a case declares one."""
from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from tsunamicase.caseio import load_case
from tsunamicase.cli import app
from tsunamicase.plan import make_plan
from tsunamicase_sph.damping import DampingZones
from tsunamicase_sph.integrator import ParticleState
from tsunamicase_sph.options import DampingZone

runner = CliRunner()


@pytest.mark.parametrize("dim", [2, 3])
def test_velocity_factor_matches_numpy(dim):
    rng = np.random.default_rng(3)
    n = 400
    pos = rng.uniform(0.0, 4.0, (n, dim))
    vel = rng.normal(size=(n, dim))
    kind = (rng.uniform(size=n) < 0.2).astype(np.int8)
    start, end = [1.0] + [0.5] * (dim - 1), [3.0] + [0.5] * (dim - 1)
    end[-1] = 1.5  # a zone at an angle to the axes
    zones = [DampingZone(start=start, end=end, strength=40.0)]
    st = ParticleState(pos, vel.copy(), np.full(n, 1000.0), np.ones(n), kind)
    dt = 0.004
    DampingZones(zones).apply(st, dt)
    u = np.subtract(end, start) / np.linalg.norm(np.subtract(end, start))
    s = np.clip((pos - start) @ u / np.linalg.norm(np.subtract(end, start)), 0.0, 1.0)
    f = np.where(kind == 0, np.maximum(0.0, 1.0 - dt * 40.0 * s ** 2), 1.0)
    np.testing.assert_allclose(st.vel, vel * f[:, None], rtol=0, atol=1e-15)
    assert np.any((f < 1.0) & (s > 0.0) & (s < 1.0)) and np.any(s == 1.0) and np.any(s == 0.0)


def test_two_zones_multiply_and_a_strong_zone_stops_the_fluid():
    pos = np.array([[0.5, 0.1], [2.5, 0.1], [5.0, 0.1]])
    vel = np.ones((3, 2))
    st = ParticleState(pos, vel.copy(), np.full(3, 1000.0), np.ones(3), np.zeros(3, np.int8))
    zones = [DampingZone(start=[2.0, 0.0], end=[3.0, 0.0], strength=10.0),
             DampingZone(start=[6.0, 0.0], end=[4.0, 0.0], strength=1e6)]  # pointing back: x < 6 damped
    DampingZones(zones).apply(st, 0.01)
    f1 = 1.0 - 0.01 * 10.0 * 0.25
    s2_pos1 = (6.0 - 2.5) / 2.0  # 1.75: beyond its end, full strength -> 0
    assert s2_pos1 > 1.0
    np.testing.assert_allclose(st.vel, [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]], atol=0)
    st = ParticleState(pos, vel.copy(), np.full(3, 1000.0), np.ones(3), np.zeros(3, np.int8))
    DampingZones(zones[:1]).apply(st, 0.01)
    np.testing.assert_allclose(st.vel[:, 0], [1.0, f1, 1.0 - 0.01 * 10.0])


def test_the_zone_is_planned_only_when_declared(cases_dir):
    flume = make_plan(load_case(cases_dir / "regular_flume_2d.yaml").spec)
    why = {e.effect: e.reason for e in flume.effects}
    assert why["flow.damping_zone"] == "solver.sph.damping = [2.2, 0.0] -> [4.2, 0.0] m, 10 s-1"
    assert "flow.damping_zone" not in make_plan(load_case(cases_dir / "recurve_wall_2d.yaml").spec).effect_names
    bare = make_plan(load_case(cases_dir / "regular_flume_2d.yaml", ["solver.sph.damping=[]"]).spec)
    assert "flow.damping_zone" not in bare.effect_names


@pytest.mark.parametrize("zone, key, words", [
    ("{start: [2.2, 0.0, 0.0], end: [4.2, 0.0]}", "solver.sph.damping.0.start", "needs 2 coordinates"),
    ("{start: [2.2, 0.0], end: [2.2, 0.0]}", "solver.sph.damping.0.end", "equals start"),
    ("{start: [9.0, 0.0], end: [12.0, 0.0]}", "solver.sph.damping.0.start", "outside the tank"),
    ("{start: [2.2, 0.0], end: [4.2, 0.0], strength: -1}", "solver.sph.damping.0.strength", ""),
])
def test_a_bad_zone_is_refused_naming_its_key(cases_dir, tmp_path, zone, key, words):
    out = tmp_path / "run"
    res = runner.invoke(app, ["run", str(cases_dir / "regular_flume_2d.yaml"), "--out", str(out),
                              "--set", f"solver.sph.damping=[{zone}]"])
    assert res.exit_code == 2, res.output
    assert key in res.output and words in res.output, res.output
    assert "Traceback" not in res.output and not out.exists()
