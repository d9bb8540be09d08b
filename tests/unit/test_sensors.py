"""Sensors (tsunamicase/sensors.py): the face's quadrature, the interval means in time, the scene's
checks, and an SPH run that reads them and resumes exactly."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from tests.helpers.sph_runs import sph_run
from tsunamicase.caseio import CaseError, load_case, load_text
from tsunamicase.results import read_dataset
from tsunamicase.runner import run_case
from tsunamicase.scene import resolve
from tsunamicase.sensors import SensorRecorder, face_layout

ROOT = Path(__file__).resolve().parents[2]


def test_segment_lies_across_the_wall_and_averages_to_its_centre():
    c, n = np.array([3.22, 0.16]), np.array([-1.0, 0.0])
    pts, w = face_layout(c, n, 0.009, dp=0.01)
    assert w.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(pts[:, 0], 3.22)  # on the wall: along its tangent, not its normal
    assert pts[:, 1].min() >= 0.16 - 0.0045 and pts[:, 1].max() <= 0.16 + 0.0045
    np.testing.assert_allclose((pts * w[:, None]).sum(0), c, atol=1e-15)
    # n midpoints at about dp/4 apart: their second moment is the midpoint rule's, d^2/12 (1 - 1/n^2)
    k = len(w)
    assert k == math.ceil(0.009 / 0.0025)
    assert (w * (pts[:, 1] - 0.16) ** 2).sum() == pytest.approx(0.009 ** 2 / 12 * (1 - 1 / k ** 2), rel=1e-12)


def test_disc_has_the_moments_of_a_disc():
    c, n = np.array([0.8245, 0.5, 0.021]), np.array([-1.0, 0.0, 0.0])
    R = 0.0045
    pts, w = face_layout(c, n, 2 * R, dp=0.004)
    d = pts - c
    assert w.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(d @ n, 0.0, atol=1e-15)  # in the face's plane
    assert np.linalg.norm(d, axis=1).max() < R
    np.testing.assert_allclose((d * w[:, None]).sum(0), 0.0, atol=1e-15)
    # equal-area rings at the radius that halves each ring's area: the polar moment is exact
    assert (w * (d ** 2).sum(1)).sum() == pytest.approx(R * R / 2, rel=1e-12)


def f(t):
    return np.sin(2 * np.pi * 3 * t) + t


def interval_mean(b, period):
    a = b - period
    w = 2 * np.pi * 3
    return ((np.cos(w * a) - np.cos(w * b)) / w + (b * b - a * a) / 2) / period


def test_samples_are_the_means_over_their_intervals():
    # steps of random length (up to 0.7 of the 10 ms interval) that straddle the sample times
    ts = np.cumsum(np.random.default_rng(0).uniform(0.0, 7e-3, 400))
    ts = np.concatenate([[0.0], ts[ts < 1.0], [1.0]])
    rec = SensorRecorder(1, 100.0)
    out = [s for t in ts for s in rec.add(t, np.array([f(t)]))]
    T = np.array([o[0] for o in out])
    V = np.array([o[1][0] for o in out])
    np.testing.assert_allclose(T, np.arange(101) * 0.01, atol=1e-12)
    assert V[0] == f(0.0)  # sample 0: the reading at the start
    # the trapezoid on the steps is the only error: measured 1.5e-3 of the signal's amplitude (2)
    assert np.abs(V[1:] - interval_mean(T[1:], 0.01)).max() < 3e-3
    # the impulse of the samples is the impulse of the step values (the averaging moves no load)
    P = np.array([f(t) for t in ts])
    assert V[1:].sum() * 0.01 == pytest.approx(np.trapezoid(P, ts), rel=1e-12)


def test_recorder_state_resumes_bit_for_bit():
    ts = np.linspace(0.0, 0.2, 77)
    a = SensorRecorder(2, 250.0)
    full = [s for t in ts for s in a.add(t, np.array([f(t), 2 * f(t)]))]
    b = SensorRecorder(2, 250.0)
    part = [s for t in ts[:40] for s in b.add(t, np.array([f(t), 2 * f(t)]))]
    c = SensorRecorder(2, 250.0)
    c.restore(b.state())
    part += [s for t in ts[40:] for s in c.add(t, np.array([f(t), 2 * f(t)]))]
    assert len(part) == len(full)
    for (t1, v1), (t2, v2) in zip(full, part):
        assert t1 == t2 and np.array_equal(v1, v2)


BASE = {
    "schema_version": 1, "name": "t", "dimension": 2, "resolution": {"dp": 0.01},
    "time": {"end": 1.0, "output_interval": 0.01},
    "domain": {"tank": {"min": [0, 0], "max": [2, 1]}},
    "water": [{"block": {"min": [0, 0], "max": [0.5, 0.5]}}],
    "requests": {"pressure": [{"name": "P1", "at": [2.0, 0.1], "sensor": {"diameter": 0.009, "rate": 1000}}]},
}


def problems(pressure):
    raw = yaml.safe_load(yaml.safe_dump(BASE))
    raw["requests"]["pressure"] = pressure
    with pytest.raises(CaseError) as ei:
        resolve(load_text(yaml.safe_dump(raw), []))
    return ei.value.problems


def test_sensor_on_a_face_resolves_with_its_face():
    sc = resolve(load_text(yaml.safe_dump(BASE), []))
    ss = sc.sensors
    assert ss.names == ["P1"] and ss.rate == 1000.0 and ss.probe == [0]
    np.testing.assert_allclose(ss.points[:, 0], 2.0)
    np.testing.assert_allclose(ss.normals, [[-1.0, 0.0]] * len(ss.points))


@pytest.mark.parametrize("pressure, key, words", [
    ([{"name": "P1", "at": [1.0, 0.1], "sensor": {"diameter": 0.009, "rate": 1000}}],
     "requests.pressure.0.sensor", "lies on none"),
    ([{"name": "P1", "at": [2.0, 0.002], "sensor": {"diameter": 0.009, "rate": 1000}}],
     "requests.pressure.0.sensor.diameter", "past an edge"),
    ([{"name": "P1", "at": [2.0, 0.1], "sensor": {"diameter": 0.009, "rate": 1000}},
      {"name": "P2", "at": [2.0, 0.2], "sensor": {"diameter": 0.009, "rate": 500}}],
     "requests.pressure.1.sensor.rate", "one rate"),
])
def test_bad_sensor_names_its_key(pressure, key, words):
    probs = problems(pressure)
    assert probs[0][0] == key and words in probs[0][1]


def test_sensor_keys_are_checked():
    raw = yaml.safe_load(yaml.safe_dump(BASE))
    raw["requests"]["pressure"][0]["sensor"] = {"diameter": -1.0, "rate": 1000}
    with pytest.raises(CaseError) as ei:
        load_text(yaml.safe_dump(raw), [])
    assert any(k.startswith("requests.pressure.0") and "diameter" in k for k, _ in ei.value.problems)


EFFECTS = frozenset({"flow.free_surface", "flow.viscosity.artificial", "flow.density_diffusion", "probe.pressure",
                     "probe.sensor"})
SETS = ["resolution.dp=0.02", "time.end=0.1", "time.output_interval=0.01",
        "requests.pressure=[{name: B, at: [0.1, 0.0], sensor: {diameter: 0.05, rate: 400}}]"]


def make_run(tmp, resume=False, stop_at=None):
    return sph_run("dambreak_2d.yaml", SETS, EFFECTS, tmp, resume, stop_at)


@pytest.mark.heavy(15)
def test_sph_sensor_reads_the_column_and_resumes_exactly(tmp_path):
    full = make_run(tmp_path / "a").run()
    s = full.sensor_pressure.sel(sensor="B")
    assert s.attrs["units"] == "Pa" and full.sensor_time.attrs["units"] == "s"
    np.testing.assert_allclose(full.sensor_time.values, np.arange(41) / 400.0, atol=1e-12)
    # under the collapsing column the floor reads the column's weight at first: rho g (H - z_sample)
    # with H = 0.4 m (the column), z_sample = h above the floor; the point probe alike
    z = full.attrs["probe_offset_dp"] * 0.02
    # measured: sensor 3639.3 Pa, point 3639.3 Pa, rho g (H - z) 3646.5 Pa (-0.2 %)
    assert float(s[0]) == pytest.approx(float(full.pressure.sel(probe="B")[0]), rel=0.01)
    assert float(s[0]) == pytest.approx(1000 * 9.81 * (0.4 - z), rel=0.01)
    first = make_run(tmp_path / "b", stop_at=0.045).run()
    assert first.attrs["status"] == "interrupted"
    resumed = make_run(tmp_path / "b", resume=True).run()
    np.testing.assert_array_equal(resumed.sensor_time.values, full.sensor_time.values)
    np.testing.assert_allclose(resumed.sensor_pressure.values, full.sensor_pressure.values, rtol=1e-12, atol=0)
    assert not math.isnan(float(resumed.sensor_pressure.max()))


@pytest.mark.openfoam
@pytest.mark.skipif(shutil.which("interFoam") is None, reason="interFoam not on PATH (apt-get install openfoam)")
def test_openfoam_reads_the_same_sensors(tmp_path):
    # still water 0.4 m deep in interFoam: a sensor under water reads rho g (H - z); one across the
    # surface (0.27-0.43 m) the face's mean, rho g (0.13 m)^2 / 2 / 0.16 m = 518 Pa, where its centre's
    # point would read 490 Pa (-5.4 %). Measured (dp 0.04, 0.3 s): 1959.6 Pa (-0.1 %) and 529.7 Pa
    # (+2.2 %: the interface is a cell thick); 5.6 s.
    sets = ["resolution.dp=0.04", "time.end=0.3", "requests.elevation=[]",
            "requests.pressure=[{name: side, at: [0.8, 0.2], sensor: {diameter: 0.1, rate: 100}}, "
            "{name: surf, at: [0.8, 0.35], sensor: {diameter: 0.16, rate: 100}}]"]
    out = run_case(load_case(ROOT / "cases" / "hydrostatic_2d.yaml", sets), tmp_path, only="openfoam", quiet=True,
                   progress=False)
    assert out.exit_code == 0, out.messages
    ds = read_dataset(tmp_path / "openfoam.nc")
    np.testing.assert_allclose(ds.sensor_time.values, np.arange(31) / 100.0, atol=1e-9)
    late = ds.sensor_pressure.isel(sensor_time=slice(-5, None)).mean("sensor_time")
    assert float(late.sel(sensor="side")) == pytest.approx(1000 * 9.81 * 0.2, rel=0.01)
    assert float(late.sel(sensor="surf")) == pytest.approx(1000 * 9.81 * 0.13 ** 2 / 2 / 0.16, rel=0.03)
