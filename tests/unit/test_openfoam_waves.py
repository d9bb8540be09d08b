"""Waves at the OpenFOAM inlet: the wave model, Fenton's Fourier solution, the dictionaries, the checks.

* ``stream_function`` reproduces the coefficients of v1912's own streamFunction tutorial
  (multiphase/interFoam/laminar/waves/streamFunction: H = 0.1517 m, T = 3.017 s,
  h = 0.4046 m, 10 terms, no Eulerian current): wavelength 6.2832 m and uMean 2.0825 m/s
  to 1e-4 (measured 5.4e-5, 6.6e-6), B_1..3 and E_1..3 to 5e-4 relative (measured B:
  1.6e-5, 1.4e-4, 3.3e-4; E: 5.1e-5, 1.1e-4, 2.8e-4, growing with j as the tutorial's
  printed L = 6.2832 is rounded; its E_N is not halved, ours is: the trigonometric
  interpolant through the nodes).
* The model follows H, T, h; the recurve wall's wave (H 4.5 m, T 7 s, h 6.5 m) has no
  steady solution (higher than the highest wave: Fenton's method reaches 4.333 m with 32
  terms) and the inlet makes the highest stream-function wave found (not v1912's cnoidal,
  whose mean current drains the domain: docs/openfoam.md). The stream-function inlet's
  uMean makes its mean volume flux, as v1912 evaluates it, zero.
* waveProperties and the inlet boundary conditions round-trip through foamdict and carry
  the case's H, T, depth; foamDictionary reads them (skipped without OpenFOAM).
* The solitary inlet (v1912's solitary models are broken in this build) maps the paddle's velocity and
  the level that goes with it onto the inlet faces (boundaryData, counted lists without header).
* Input the plugin cannot write is refused with its YAML key (exit 2 through the CLI).
"""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.scene import resolve
from tsunamicase_openfoam import casewriter as cw
from tsunamicase_openfoam import checks
from tsunamicase_openfoam import mesh as M
from tsunamicase_openfoam import streamfunction as SF
from tsunamicase_openfoam import waves as W
from tsunamicase_openfoam.foamdict import dumps, loads, read_foam_file
from tsunamicase_openfoam.foamlists import read_raw_list, write_raw_list

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
FLUME = ROOT / "tests" / "data" / "openfoam" / "wave_flume.yaml"
needs_foam = pytest.mark.skipif(shutil.which("interFoam") is None or shutil.which("foamDictionary") is None,
                                reason="OpenFOAM not on PATH (apt-get install openfoam)")

# v1912 tutorial streamFunction/constant/waveProperties
TUTORIAL = {"waveLength": 6.2832, "uMean": 2.0825, "Bjs": [8.6669014e-002, 2.4849799e-002, 7.7446850e-003],
            "Ejs": [5.6009609e-002, 3.1638171e-002, 1.5375952e-002]}


def _scene(path, sets=()):
    return resolve(load_case(path, list(sets)))


def test_stream_function_reproduces_the_v1912_tutorial():
    sf = SF.stream_function(0.1517, 3.017, 0.4046, 9.81, n=10, current="eulerian")
    assert sf.wavelength == pytest.approx(TUTORIAL["waveLength"], rel=1e-4)
    assert sf.ubar == pytest.approx(TUTORIAL["uMean"], rel=1e-4)
    assert sf.B[:3] == pytest.approx(TUTORIAL["Bjs"], rel=5e-4)
    assert sf.E[:3] == pytest.approx(TUTORIAL["Ejs"], rel=5e-4)


@pytest.mark.parametrize("current", ["mass_flux", "eulerian"])
def test_stream_function_is_the_wave_asked_for(current):
    H, T, h = 3.0, 7.0, 6.5
    sf = SF.stream_function(H, T, h, current=current)
    theta = np.linspace(0, 2 * np.pi, 2001)[:-1]
    eta = sf.eta(theta)
    assert eta.max() - eta.min() == pytest.approx(H, rel=1e-9)
    assert abs(eta.mean()) < 1e-9 * h  # the mean level is the still level
    assert sf.celerity * T == pytest.approx(sf.wavelength, rel=1e-12)
    key = "c_S" if current == "mass_flux" else "c_E"
    assert abs(sf.info[key]) < 1e-9
    # the free surface is a streamline of the steady flow: zero normal velocity in the wave's frame
    u, w = sf.velocity(theta, h + eta)
    deta = np.gradient(eta, theta) * sf.k  # d eta / dx
    assert np.abs(w - (u - sf.celerity) * deta).max() < 2e-3 * sf.celerity
    # Bernoulli on the surface (wave frame): constant
    bern = 0.5 * ((u - sf.celerity) ** 2 + w ** 2) + sf.g * (h + eta)
    assert bern.std() < 1e-6 * bern.mean()


def test_the_highest_wave_has_no_steady_solution():
    with pytest.raises(ValueError, match="highest steady wave"):
        SF.stream_function(4.5, 7.0, 6.5)


def test_model_follows_the_wave():
    assert W.choose_regular_model(0.1, 1.3, 0.32)[0] == "StokesII"  # the test flume: Ursell 12
    assert W.choose_regular_model(3.0, 7.0, 6.5)[0] == "streamFunction"  # Ursell 28
    model, why, sf = W.choose_regular_model(4.5, 7.0, 6.5)  # the recurve wall: Ursell 42, beyond the highest wave
    assert model == "streamFunction" and "higher than the highest steady wave" in why
    assert 4.3 < sf.height < 4.5 and sf.info["capped_from"] == 4.5  # measured 4.333 m
    assert W.ursell(4.5, 7.0, 6.5) == pytest.approx(42.46, rel=1e-3)


def _written(tmp_path, path, sets=(), options=None):
    sc = _scene(path, sets)
    opts = {"mesh": "castellated", **(options or {})}  # castellated: the polyMesh is written without blockMesh
    info, grid = cw.write_case(sc, tmp_path, opts)
    cw.write_fields_for_mesh(tmp_path, sc, info)
    return sc, info, grid


def test_flume_inlet_dictionaries_round_trip_and_carry_the_wave(tmp_path):
    sc, info, grid = _written(tmp_path, FLUME)
    wp = read_foam_file(tmp_path / "constant" / "waveProperties")
    assert loads(dumps(wp)) == wp
    e = wp[M.INLET]
    w = sc.wave.spec
    assert e["waveModel"] == "StokesII" and e["alpha"] == "alpha.water"
    assert e["waveHeight"] == w.height and e["wavePeriod"] == w.period and e["waterDepthRef"] == w.depth
    assert e["rampTime"] == pytest.approx(w.ramp * w.period) and e["activeAbsorption"] is True
    assert e["wavePhase"] == 0.0  # crest at x0 = 0 when the piston's velocity peaks
    assert info.wave["model"] == "StokesII" and info.wave["x"] == 0.0
    # the mesh starts at the inlet, x0 (the tank behind the paddle is not meshed)
    assert grid.lines[0][0] == w.x0 and sc.tank_lo[0] < w.x0
    pt = M.patch_types(tmp_path)
    assert pt[M.INLET] == "patch" and "tank_xmin" not in pt
    bcs = {f: read_foam_file(tmp_path / "0" / f)["boundaryField"][M.INLET] for f in ("U", "p_rgh", "alpha.water")}
    assert bcs["U"]["type"] == "waveVelocity" and bcs["alpha.water"]["type"] == "waveAlpha"
    assert bcs["p_rgh"]["type"] == "fixedFluxPressure"
    for b in bcs.values():
        assert loads(dumps(b)) == b


def test_recurve_inlet_is_the_highest_steady_wave_at_x0(tmp_path):
    sc, info, grid = _written(tmp_path, CASES / "recurve_wall_2d.yaml", ["resolution.dp=0.5"])
    e = read_foam_file(tmp_path / "constant" / "waveProperties")[M.INLET]
    assert (e["waveModel"], e["wavePeriod"], e["waterDepthRef"], e["rampTime"]) == ("streamFunction", 7.0, 6.5, 14.0)
    sf = SF.stream_function(4.5, 7.0, 6.5, cap=True)
    assert e["waveHeight"] == pytest.approx(sf.height) and e["waveHeight"] < 4.5
    assert info.wave["sf_capped_from"] == 4.5 and info.wave["height"] == e["waveHeight"]
    # uMean: zero mean flux through the inlet as v1912 evaluates it (the crest's flux is cut at the still level:
    # -0.27 m2/s uncorrected, measured), a small change of the uniform velocity
    q = W.inlet_mean_flux(sf)
    assert q < 0 and e["uMean"] == pytest.approx(sf.ubar + q / 6.5)
    assert abs(e["uMean"] - sf.ubar) < 0.01 * sf.celerity
    assert math.cos(2 * math.pi / e["waveLength"] * -45.0 + e["wavePhase"]) == pytest.approx(1.0, abs=1e-12)
    assert grid.lines[0][0] == -45.0


def test_stream_function_entry_and_phase(tmp_path):
    sets = ["wave.regular_piston.height=3.0", "wave.regular_piston.ramp=1"]
    sc, info, _ = _written(tmp_path, CASES / "recurve_wall_2d.yaml", ["resolution.dp=0.5", *sets])
    e = read_foam_file(tmp_path / "constant" / "waveProperties")[M.INLET]
    assert e["waveModel"] == "streamFunction" and len(e["Bjs"]) == len(e["Ejs"]) >= 12
    sf = SF.stream_function(3.0, 7.0, 6.5)
    assert e["waveLength"] == pytest.approx(sf.wavelength)
    assert e["uMean"] == pytest.approx(sf.ubar + W.inlet_mean_flux(sf) / 6.5)
    # crest at x0 = -45 m at t = 0: k x0 + phase = 0 (mod 2 pi)
    k = 2 * math.pi / e["waveLength"]
    assert math.cos(k * -45.0 + e["wavePhase"]) == pytest.approx(1.0, abs=1e-12)


SOLITARY = ROOT / "tests" / "data" / "openfoam" / "solitary_flume.yaml"


def test_solitary_inlet_imposes_the_paddle_velocity(tmp_path):
    """v1912's solitary models are broken in this build; the inlet maps the paddle's U(t) and level."""
    sc, info, _ = _written(tmp_path, SOLITARY)
    assert info.wave["model"] == W.GORING_INLET
    assert not (tmp_path / "constant" / "waveProperties").exists()
    for f in ("U", "alpha.water"):
        bc = read_foam_file(tmp_path / "0" / f)["boundaryField"][M.INLET]
        assert bc["type"] == "timeVaryingMappedFixedValue" and bc["mapMethod"] == "nearest"
        assert loads(dumps(bc)) == bc
    root = tmp_path / "constant" / "boundaryData" / M.INLET
    pts = read_raw_list(root / "points")
    cen, _ = M.read_polymesh(tmp_path).patch_geometry(M.INLET)
    assert np.allclose(pts, cen) and np.allclose(pts[:, 0], 0.1)
    times = sorted((d for d in root.iterdir() if d.is_dir()), key=lambda d: float(d.name))
    assert len(times) == info.wave["table_times"] and float(times[-1].name) > sc.t_end
    # at the paddle's fastest: U on the wet faces, and the wet depth h + eta with U = c eta / (h + eta)
    mo = sc.paddle_motion
    tk = min(times, key=lambda d: abs(float(d.name) - mo.t[np.argmax(mo.u)]))
    U = read_raw_list(tk / "U")
    a = read_raw_list(tk / "alpha.water")
    Up = float(np.interp(float(tk.name), mo.t, mo.u))
    assert np.allclose(U[a > 0, 0], Up) and np.all(U[a == 0] == 0)
    c = math.sqrt(9.81 * 0.52)
    wet = (a * 0.04).sum()
    assert wet == pytest.approx(0.4 + 0.4 * Up / (c - Up), abs=1e-9)
    assert read_raw_list(times[-1] / "U").max() == 0.0  # still after the wave


def test_raw_lists_round_trip(tmp_path):
    v = np.array([[0.1, 0.0, 0.02], [0.1, 0.0, 1.0 / 3.0]])
    write_raw_list(tmp_path / "v", v)
    write_raw_list(tmp_path / "s", [0.0, 0.25, 1.0])
    assert np.array_equal(read_raw_list(tmp_path / "v"), v)
    assert np.array_equal(read_raw_list(tmp_path / "s"), [0.0, 0.25, 1.0])
    assert (tmp_path / "v").read_text().startswith("2\n(")  # counted, no FoamFile header (v1912 refuses one)


@needs_foam
@pytest.mark.openfoam
def test_foamdictionary_reads_wave_properties(tmp_path):
    from tsunamicase_openfoam.runner import foam_env

    _written(tmp_path, FLUME)
    path = tmp_path / "constant" / "waveProperties"
    for entry, want in (("inlet/waveModel", "StokesII"), ("inlet/waveHeight", "0.1"), ("inlet/wavePeriod", "1.3"),
                        ("inlet/waterDepthRef", "0.32"), ("inlet/activeAbsorption", "true")):
        r = subprocess.run(["foamDictionary", "-entry", entry, "-value", str(path)], capture_output=True, text=True,
                           env=foam_env(), timeout=60)
        assert r.returncode == 0, r.stderr
        assert r.stdout.strip() == want


@pytest.mark.parametrize("sets, key", [
    (["wave.regular_piston.start=1.0"], "wave.regular_piston.start"),
    (["wave.regular_piston.depth=6.9"], "wave.regular_piston.depth"),
    (["solver.openfoam.wave_model=Boussinesq"], "solver.openfoam.wave_model"),  # a solitary model, regular wave
    (["requests.elevation=[{name: behind, x: -50.0}]"], "requests.elevation"),
])
def test_bad_wave_input_names_its_key(sets, key):
    sc = _scene(CASES / "recurve_wall_2d.yaml", ["resolution.dp=0.5", *sets])
    loaded = load_case(CASES / "recurve_wall_2d.yaml", ["resolution.dp=0.5", *sets])
    problems = checks.check_input(sc, frozenset(), loaded.spec.solver.openfoam.model_dump())
    assert [k for k, _ in problems] == [key]


def test_v1912_solitary_models_are_refused_with_the_key():
    sc = _scene(SOLITARY, ["solver.openfoam.wave_model=Boussinesq"])
    problems = checks.check_input(sc, frozenset(), {"wave_model": "Boussinesq"})
    assert [k for k, _ in problems] == ["solver.openfoam.wave_model"] and "broken" in problems[0][1]


def test_irregular_waves_are_refused_with_the_key():
    sc = _scene(CASES / "recurve_wall_irregular_2d.yaml", ["resolution.dp=0.5"])
    problems = checks.check_input(sc, frozenset(), {})
    assert problems and problems[0][0] == "wave.irregular_piston"


def test_recurve_case_passes_the_checks():
    sc = _scene(CASES / "recurve_wall_2d.yaml", ["resolution.dp=0.25"])
    assert checks.check_input(sc, frozenset(), {}) == []
