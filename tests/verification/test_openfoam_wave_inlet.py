"""Waves made at the OpenFOAM inlet (v1912 waveVelocity / waveAlpha), measured at gauges.

* A regular wave in a short flat flume (tests/data/openfoam/wave_flume.yaml: H = 0.1 m,
  T = 1.3 s, h = 0.32 m, L = 2.0 m; StokesII at the inlet, active absorption; 1,950 cells
  of 0.04 m: 2.5 per wave height, 50 per wavelength). At G1, 0.5 m from the inlet, the
  complete zero-up-crossing waves between the end of the ramp and the return of the far
  wall's reflection (t in [1.5, 7.3] s) measured here: mean height 0.0978 m (-2.2 % of the
  target; 0.1008 m, +0.8 %, at 0.02 m cells), period 1.3003 s (+0.02 %), crests 0.023 s
  before StokesII theory (1.8 % of T). Tolerances: height 5 %, period 1 %, phase 5 % of T.
  The case runs in about 6 s (763 steps).
* A solitary wave (tests/data/openfoam/solitary_flume.yaml: H = 0.12 m, h = 0.4 m, 2,200 cells
  of 0.04 m): the inlet imposes the Goring paddle's velocity and level (v1912's solitary
  models are broken in this build). Measured: crests 0.1169, 0.1206, 0.1236 m at 1, 2, 3 m
  from the inlet (-2.6, +0.5, +3.0 %), celerity G1-G3 2.255 m/s against sqrt(g (h + H)) =
  2.259 m/s (-0.2 %), crests 0.06 s after Goring's timing (his crest passes x0 at
  (3.8 + H/h) / (k c), then travels at c). Tolerances: 5 %, 2 %, 0.1 s. 327 steps, 2.2 s.
* The recurve seawall (cases/recurve_wall_2d.yaml) at a very coarse setting (dp = 0.5 m,
  3 s): the inlet at x0 = -45 m makes the highest steady (stream-function) wave, 4.333 m (no
  steady wave of the case's H = 4.5 m exists at T = 7 s in 6.5 m: see
  tests/unit/test_openfoam_waves.py), the run completes and the first gauge sees the
  ramped wave arrive (a smoke test: 3,693 cells, 302 steps, about 6 s).
* Bad wave input exits 2 through the CLI with the YAML key.

All need interFoam on PATH (skipped otherwise; CI installs Debian's openfoam).
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.targets import tolerance

from tsunamicase.caseio import load_case
from tsunamicase.results import read_dataset
from tsunamicase.runner import run_case
from tsunamicase_openfoam.foamdict import read_foam_file
from tsunamicase.wave_records import zero_crossing_waves

pytestmark = [pytest.mark.openfoam,
              pytest.mark.skipif(shutil.which("interFoam") is None,
                                 reason="interFoam not on PATH (apt-get install openfoam)")]

ROOT = Path(__file__).resolve().parents[2]
FLUME = ROOT / "tests" / "data" / "openfoam" / "wave_flume.yaml"
RECURVE = ROOT / "cases" / "recurve_wall_2d.yaml"
HEIGHT_TOL = tolerance("openfoam_inlet_height")  # 0.05, measured -2.2 %
PERIOD_TOL = 0.01  # measured +0.02 %
PHASE_TOL = 0.05  # of a period; measured -1.8 %
WINDOW = (1.5, 7.3)  # after the one-period ramp, before the far wall's reflection is back at G1


@pytest.fixture(scope="module")
def flume(tmp_path_factory):
    out = tmp_path_factory.mktemp("wave_flume")
    outcome = run_case(load_case(FLUME), out, only="openfoam", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    return read_dataset(out / "openfoam.nc"), out


@pytest.mark.xdist_group("openfoam_wave_flume")
def test_flume_size(flume):
    # its cost is measured by `tsunamicase bench --plugin openfoam`, not here (a timed test fails on a loaded machine)
    ds, out = flume
    assert ds.attrs["n_cells"] == 1950 and ds.attrs["status"] == "completed"
    assert read_foam_file(out / "openfoam_case" / "constant" / "waveProperties")["inlet"]["waveModel"] == "StokesII"


@pytest.mark.xdist_group("openfoam_wave_flume")
def test_flume_wave_height_period_and_phase(flume):
    ds, out = flume
    spec = load_case(FLUME).spec.wave.regular_piston
    t = ds.time.values
    waves = zero_crossing_waves(t, ds.elevation.sel(gauge="G1").values, *WINDOW)
    assert len(waves) >= 3
    H = np.mean([w["height"] for w in waves])
    T = np.mean([w["period"] for w in waves])
    assert abs(H / spec.height - 1) < HEIGHT_TOL, f"G1 wave height {H:.4f} m against {spec.height} m"
    assert abs(T / spec.period - 1) < PERIOD_TOL, f"G1 period {T:.4f} s against {spec.period} s"
    # StokesII crests at theta = k x - omega t + phase = 0 (mod 2 pi); phase makes the crest pass x0 at t = 0 mod T
    e = read_foam_file(out / "openfoam_case" / "constant" / "waveProperties")["inlet"]
    k = 2 * math.pi / 2.0099318  # v1912's StokesII wavelength for T = 1.3 s, h = 0.32 m (its log)
    w = 2 * math.pi / spec.period
    for wv in waves:
        lag = (wv["crest_time"] - (k * 0.5 + e["wavePhase"]) / w) / spec.period
        assert abs(lag - round(lag)) < PHASE_TOL


SOLITARY = ROOT / "tests" / "data" / "openfoam" / "solitary_flume.yaml"


def test_solitary_crest_celerity_and_timing(tmp_path):
    outcome = run_case(load_case(SOLITARY), tmp_path, only="openfoam", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    ds = read_dataset(tmp_path / "openfoam.nc")
    assert ds.attrs["n_cells"] == 2200 and ds.attrs["inlet_wave_model"] == "goringInlet"
    w = load_case(SOLITARY).spec.wave.solitary_piston
    c = math.sqrt(9.81 * (w.depth + w.height))
    k = math.sqrt(3 * w.height / (4 * w.depth ** 3))
    t_x0 = (3.8 + w.height / w.depth) / (k * c)  # Goring's crest at the paddle's rest position
    t = ds.time.values
    xs, tc = ds.gauge_position.values[:, 0], []
    for g, x in zip(ds.gauge.values, xs):
        e = ds.elevation.sel(gauge=g).values
        i = int(np.nanargmax(e))
        y0, y1, y2 = e[i - 1], e[i], e[i + 1]
        tc.append(t[i] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) * (t[1] - t[0]))  # parabolic crest time
        assert abs(e[i] / w.height - 1) < 0.05, f"{g}: crest {e[i]:.4f} m"
        assert abs(tc[-1] - (t_x0 + (x - w.x0) / c)) < 0.1
    celerity = (xs[-1] - xs[0]) / (tc[-1] - tc[0])
    assert abs(celerity / c - 1) < 0.02, f"celerity {celerity:.4f} m/s against {c:.4f}"


def test_recurve_smoke_with_the_inlet_wave(tmp_path):
    sets = ["resolution.dp=0.5", "time.end=3.0"]
    outcome = run_case(load_case(RECURVE, sets), tmp_path, only="openfoam", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    ds = read_dataset(tmp_path / "openfoam.nc")
    assert ds.attrs["status"] == "completed"
    e = read_foam_file(tmp_path / "openfoam_case" / "constant" / "waveProperties")["inlet"]
    assert e["waveModel"] == "streamFunction" and 4.3 < e["waveHeight"] < 4.5
    assert np.isfinite(ds.pressure.values).all() and np.isfinite(ds.elevation.values).all()
    # the ramped wave (3 s of a 14 s linear ramp) has reached the gauge 5 m from the inlet: measured
    # max |elevation| 0.155 m at G_paddle (and 0.007 m at G_mid, 20 m out, which it has not reached)
    g = ds.elevation.sel(gauge="G_paddle").values
    assert np.abs(g).max() > 0.05


def test_cli_refuses_irregular_waves_with_the_key(tmp_path):
    from typer.testing import CliRunner

    from tsunamicase.cli import app

    r = CliRunner().invoke(app, ["run", str(ROOT / "cases" / "recurve_wall_irregular_2d.yaml"), "--only", "openfoam",
                                 "--set", "resolution.dp=0.5", "--out", str(tmp_path / "run")])
    assert r.exit_code == 2, r.output
    assert "wave.irregular_piston" in r.output
    assert not (tmp_path / "run").exists()  # refused before anything was written
