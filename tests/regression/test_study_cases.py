"""The study cases of issue 4 validate and run end to end at their coarse CI setting.

Each case is validated at its own (full-resolution) setting, then run through
``tsunamicase.runner.run_case`` at the CI setting documented in its header (a very coarse dp and
a tiny time.end: this is a smoke test of the scene, the paddle, the probes and the outputs, not
of the physics; the verification tests judge the physics). The SPH kernels compile once per
(dimension, h, c0): the cases sharing a dp and a depth share their compilation, so the whole
file takes a few minutes on two cores, most of it compiling.

Checked per run: exit code 0, the requested variables exist with the case's probe, gauge,
velocity-probe and surface names, no NaN (the time step is undefined at the first sample), no
fluid particle outside the tank, the fluid mass unchanged.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.results import read_dataset
from tsunamicase.runner import prepare, run_case

CASES = Path(__file__).resolve().parents[2] / "cases"

T_CI = "time.end=0.1"
COARSE_WARNING = "coarser than a tenth of the smallest dimension"  # expected for 3-D structures at CI dp
# expected where a tank is not a whole number of the CI dp (the recurve flume, 81.4 m, is 325.6 dp at 0.25 m)
LATTICE_WARNING = "not a whole number"

# id: (case file, CI --set overrides, names that must appear per coordinate)
RUNS = {
    "runup_nonbreaking": ("runup_synolakis_2d.yaml", ["resolution.dp=0.05", T_CI],
                          {"gauge": ["G_off", "G_x20", "G_x10", "G_x5", "G_x2", "G_x0"]}),
    "runup_breaking": ("runup_synolakis_2d.yaml", ["resolution.dp=0.05", T_CI, "wave.solitary_piston.height=0.09"],
                       {"gauge": ["G_x20", "G_x0"]}),
    "linton_wall": ("linton_wall_2d.yaml", ["resolution.dp=0.1", T_CI],
                    {"gauge": [f"WG{i}" for i in range(3, 11)], "vprobe": ["ADV1", "ADV2"],
                     "probe": ["P2", "P5", "wall.front.000"], "surface": ["wall.front"]}),
    "recurve_regular": ("recurve_wall_2d.yaml", ["resolution.dp=0.25", T_CI],
                        {"probe": [f"P{i}" for i in range(1, 14)] + ["seawall.recurve.000"],
                         "gauge": ["G_paddle", "G_toe"], "vprobe": ["V_toe"]}),
    "recurve_irregular": ("recurve_wall_irregular_2d.yaml", ["resolution.dp=0.25", T_CI],
                          {"probe": [f"P{i}" for i in range(1, 14)], "gauge": ["G_toe"]}),
    # the design codes need the bore at the cube (t ~ 4.5 s): a 0.1 s run has none, so the smoke
    # test drops them (the case's plan with them is checked in test_cases_validate)
    "cube_bore": ("cube_bore_3d.yaml", ["resolution.dp=0.2", T_CI, "requests.design_codes=null"],
                  {"gauge": [f"H{i}" for i in range(1, 8)] + ["B1"], "vprobe": ["U1", "U2", "U_off"],
                   "probe": ["cube.front.000", "cube.top.000"],
                   "surface": ["cube.front", "cube.back", "cube.left", "cube.right", "cube.top"]}),
    "shielding": ("shielding_3d.yaml", ["resolution.dp=0.2", T_CI],
                  {"surface": ["A.front", "B.front", "C.front", "C.right"],
                   "vprobe": ["U_front_01", "U_front_02", "U_gap_01", "U_gap_02", "U_C_01", "U_C_02"]}),
    "cylinder": ("cylinder_3d.yaml", ["resolution.dp=0.2", T_CI],
                 {"gauge": ["WG6", "WG9", "WG10"], "vprobe": ["V1", "V2"], "probe": ["cylinder.side.000"]}),
}

# the documented variants (headers of the case files) must validate too
VARIANTS = {
    "runup_synolakis_2d.yaml": [["wave.solitary_piston.height=0.09"]],
    "linton_wall_2d.yaml": [
        ["bathymetry.profile.2=[28.375,2.32]", "bathymetry.profile.3=[33.6,2.32]",
         "requests.pressure.0.at=[30.8,2.52]", "requests.pressure.1.at=[30.8,2.96]"],
        ["wave.solitary_piston.height=2.07", "wave.solitary_piston.stroke_limit=5.1"],
    ],
    "cube_bore_3d.yaml": [["structures.0.box.yaw_deg=60", "wave.solitary_piston.height=0.1"],
                          ["domain.tank.min.1=-2.5", "domain.tank.max.1=2.5"]],
    "cylinder_3d.yaml": [],
    "shielding_3d.yaml": [["structures.0.box.center=[2.5,-1.5,1.0]", "structures.1.box.center=[2.5,1.5,1.0]",
                           "structures.0.box.yaw_deg=30", "structures.1.box.yaw_deg=30",
                           "structures.2.box.yaw_deg=30"]],
    "recurve_wall_2d.yaml": [["wave.regular_piston.period=10"], ["wave.regular_piston.x0=-50"],
                             ["wave.regular_piston.period=10", "wave.regular_piston.x0=-50"],
                             ["wave.regular_piston.x0=-75", "domain.tank.min.0=-81", "bathymetry.profile.0=[-81,0.0]"]],
    "recurve_wall_irregular_2d.yaml": [["wave.irregular_piston.x0=-50"], ["wave.irregular_piston.seed=1"],
                                       ["wave.irregular_piston.x0=-75", "domain.tank.min.0=-84",
                                        "bathymetry.profile.0=[-84,0.0]"]],
}


@pytest.mark.parametrize("case", sorted(VARIANTS))
def test_cases_validate(case):
    """Each case validates at its own setting without warnings, and so does each documented variant."""
    scene, plan = prepare(load_case(CASES / case))
    allowed = ("H/h0 = 0.9 exceeds 0.78",)  # the literal H/h0 = 0.9 of the Linton variant breaks at the paddle
    assert scene.warnings == [], scene.warnings
    assert scene.paddle_motion is not None and scene.paddle_motion.stroke > 0
    steps = [s.plugin for s in plan.steps]
    assert steps[0] == "sph"
    if load_case(CASES / case).spec.requests.design_codes is not None:
        assert "design_codes" in steps
    for sets in VARIANTS[case]:
        scene, _ = prepare(load_case(CASES / case, sets))
        assert all(any(a in msg for a in allowed) for _, msg in scene.warnings), (sets, scene.warnings)


# the 3-D scenes' smoke runs (about 20 s each, most of it compiling) run in the validation tier: the fast
# tier steps a 3-D scene in tests/stability/test_hard_cases.py (box_3d)
THREE_D = {"cube_bore", "shielding", "cylinder"}


@pytest.mark.heavy(15)
@pytest.mark.parametrize("run_id", [pytest.param(r, marks=pytest.mark.validation) if r in THREE_D else r
                                    for r in RUNS])
def test_case_runs_at_ci_setting(run_id, tmp_path):
    case, sets, names = RUNS[run_id]
    loaded = load_case(CASES / case, sets)
    scene, _ = prepare(loaded)
    assert all(COARSE_WARNING in msg or LATTICE_WARNING in msg for _, msg in scene.warnings), scene.warnings
    outcome = run_case(loaded, tmp_path / run_id, quiet=True, progress=False)
    assert outcome.exit_code == 0, (outcome.statuses, outcome.messages)
    ds = read_dataset(tmp_path / run_id / "sph.nc")
    assert ds.attrs["status"] == "completed"
    assert ds.time.values[-1] == pytest.approx(loaded.spec.time.end)

    req = loaded.spec.requests
    want_vars = {"mass", "n_outside"}
    if req.pressure:
        want_vars |= {"pressure", "probe_position", "probe_normal", "probe_tributary"}
    if req.elevation:
        want_vars.add("elevation")
    if req.velocity:
        want_vars.add("velocity")
    if req.force:
        want_vars.add("force")
    if req.front is not None:
        want_vars.add("front_position")
    assert want_vars <= set(ds.data_vars), want_vars - set(ds.data_vars)

    # names: exactly the scene's, which include the case's named instruments
    if req.pressure:
        assert list(ds.probe.values) == scene.probes.names
        point_names = [p.name for p in req.pressure if hasattr(p, "name")]
        assert set(point_names) <= set(ds.probe.values)
        for p in req.pressure:
            if hasattr(p, "panel"):
                label = f"{p.panel.structure}.{p.panel.face}"
                assert len(scene.surfaces[label]) > 0
                assert sum(str(n).startswith(label + ".") for n in ds.probe.values) == len(scene.surfaces[label])
    if req.elevation:
        assert list(ds.gauge.values) == [g.name for g in req.elevation]
    if req.velocity:
        assert list(ds.vprobe.values) == [v.name for v in req.velocity]
    if req.force:
        assert {f"{f.structure}.{face}" for f in req.force for face in f.faces} <= set(ds.surface.values)
    for coord, expected in names.items():
        assert set(expected) <= set(map(str, ds[coord].values)), (coord, expected)

    for name, var in ds.data_vars.items():
        if var.dtype.kind != "f":
            continue
        vals = var.values[1:] if name == "dt" else var.values  # dt is undefined before the first step
        assert np.isfinite(vals).all(), f"{name} has non-finite values"
    assert int(ds.n_outside.max()) == 0
    if "n_through_walls" in ds:
        assert int(ds.n_through_walls.max()) == 0
    m = ds.mass.values
    assert np.allclose(m, m[0], rtol=1e-12)
    if req.front is not None:
        # the shoreline starts where the bed line lies dp below still water: the top water layer, at
        # d - dp/2, keeps dp/2 from the bed (within one lattice step along the beach)
        x_s0 = float(ds.front_position.values[0])
        dp = loaded.spec.resolution.dp
        assert abs(x_s0 + 19.85 * dp) <= dp
