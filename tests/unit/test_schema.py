"""Schema: round trip, every bad-input class of the core issue, --set overrides."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tsunamicase.caseio import CaseError, load_case, load_text
from tsunamicase.scene import resolve
from tsunamicase.schema import CaseSpec

BASE = {
    "schema_version": 1,
    "name": "t",
    "dimension": 2,
    "resolution": {"dp": 0.01},
    "time": {"end": 1.0, "output_interval": 0.01},
    "domain": {"tank": {"min": [0, 0], "max": [2, 1]}},
    "water": [{"block": {"min": [0, 0], "max": [0.5, 0.5]}}],
    "structures": [{"name": "cube", "box": {"center": [1.5, 0.0], "size": [0.2, 0.2]}}],
    "requests": {"pressure": [{"name": "P1", "at": [2.0, 0.1]},
                              {"panel": {"structure": "cube", "face": "front", "spacing": 0.05}}]},
}


def problems(raw, sets=()):
    with pytest.raises(CaseError) as ei:
        loaded = load_text(yaml.safe_dump(raw), list(sets))
        resolve(loaded)
    return ei.value.problems


def mutate(path, value):
    raw = yaml.safe_load(yaml.safe_dump(BASE))
    node = raw
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node[k]
    if value is KeyError:
        del node[keys[-1]]
    elif isinstance(node, list):
        node[int(keys[-1])] = value
    else:
        node[keys[-1]] = value
    return raw


def test_round_trip():
    spec = CaseSpec.model_validate(BASE)
    again = CaseSpec.model_validate(yaml.safe_load(yaml.safe_dump(spec.model_dump(mode="json"))))
    assert again == spec


def test_valid_base_resolves_with_panel_probes():
    scene = resolve(load_text(yaml.safe_dump(BASE)))
    assert scene.probes.names[0] == "P1"
    # P1 sits on the tank's far wall: its normal points back into the fluid
    assert scene.probes.normal[0].tolist() == [-1.0, 0.0]
    idx = scene.surfaces["cube.front"]
    assert len(idx) == 4  # 0.2 m face at 0.05 m spacing
    assert scene.probes.weight[idx].sum() == pytest.approx(0.2)  # tributary lengths sum to the face


def test_yaml_syntax_error_has_line():
    with pytest.raises(CaseError) as ei:
        load_text("schema_version: 1\nname: [unclosed\n")
    assert "line" in str(ei.value)


@pytest.mark.parametrize("path,value,key", [
    ("bogus", 1, "bogus"),
    ("resolution.dpp", 0.1, "resolution.dpp"),
    ("resolution.dp", "fine", "resolution.dp"),
    ("resolution.dp", -0.01, "resolution.dp"),
    ("resolution.dp", 0, "resolution.dp"),
    ("time.end", 0, "time.end"),
    ("time.end", -1, "time.end"),
    ("dimension", 4, "dimension"),
    ("name", KeyError, "name"),
])
def test_schema_errors_name_the_key(path, value, key):
    probs = problems(mutate(path, value))
    assert any(k == key for k, _ in probs), probs


@pytest.mark.parametrize("option", ["wall_function", "mdbc_own_pressure"])
def test_mdbc_options_need_mdbc(option):
    raw = mutate("solver", {"sph": {option: True}})
    probs = problems(raw)
    assert any(k == "solver.sph" and option in m and "mdbc" in m for k, m in probs), probs
    raw["solver"]["sph"]["boundary"] = "mdbc"
    assert getattr(CaseSpec.model_validate(raw).solver.sph, option)


def test_boundary_factor_is_checked():
    assert problems(mutate("solver", {"sph": {"viscosity": {"boundary_factor": -1}}}))[0][0] == \
        "solver.sph.viscosity.boundary_factor"


def test_tensile_correction_is_checked():
    assert problems(mutate("solver", {"sph": {"tensile_correction": -0.2}}))[0][0] == "solver.sph.tensile_correction"


def test_verlet_steps_is_checked():
    assert problems(mutate("solver", {"sph": {"integrator": "verlet", "verlet_steps": 0}}))[0][0] == \
        "solver.sph.verlet_steps"


def test_water_outside_tank():
    probs = problems(mutate("water.0.block.max", [2.5, 0.5]))
    assert probs[0][0] == "water.0.block" and "outside the tank" in probs[0][1]


def test_structure_outside_domain():
    probs = problems(mutate("structures.0.box.center", [1.95, 0.0]))
    assert probs[0][0] == "structures.0.box" and "outside the domain" in probs[0][1]


def test_probe_outside_domain():
    probs = problems(mutate("requests.pressure.0.at", [2.5, 0.1]))
    assert probs[0][0] == "requests.pressure.0.at"


def test_panel_unknown_structure_and_face():
    probs = problems(mutate("requests.pressure.1.panel.structure", "house"))
    assert probs[0][0] == "requests.pressure.1.panel.structure" and "cube" in probs[0][1]
    probs = problems(mutate("requests.pressure.1.panel.face", "roof"))
    assert probs[0][0] == "requests.pressure.1.panel.face" and "front" in probs[0][1]


def test_dimension_3_with_2d_geometry():
    probs = problems(mutate("dimension", 3))
    assert any("2-D geometry in a 3-D case" in m for _, m in probs)


def test_cylinder_in_2d_is_refused():
    raw = mutate("structures.0", {"name": "c", "cylinder": {"center": [1, 0.5, 0], "radius": 0.1, "height": 0.2}})
    raw["requests"]["pressure"] = raw["requests"]["pressure"][:1]
    probs = problems(raw)
    assert probs[0][0] == "structures.0.cylinder" and "dimension 3" in probs[0][1]


def test_set_overrides_with_type_check():
    loaded = load_text(yaml.safe_dump(BASE), ["resolution.dp=0.02"])
    assert loaded.spec.resolution.dp == 0.02
    probs = problems(BASE, ["resolution.dp=abc"])
    assert probs[0][0] == "resolution.dp"
    probs = problems(BASE, ["resolution.nope=1"])
    assert probs[0][0] == "resolution.nope" and "does not exist" in probs[0][1]
    probs = problems(BASE, ["water.5.block=1"])
    assert probs[0][0].startswith("water.5")


def test_warnings_for_doubtful_input():
    scene = resolve(load_text(yaml.safe_dump(mutate("resolution.dp", 0.05))))
    assert any("coarser than a tenth" in m for _, m in scene.warnings)
    raw = mutate("wave", {"solitary_piston": {"height": 0.45, "depth": 0.5, "x0": 0.0}})
    scene = resolve(load_text(yaml.safe_dump(raw)))
    assert any("McCowan" in m for _, m in scene.warnings)


def test_regular_wave_beyond_breaking_refused():
    raw = mutate("wave", {"regular_piston": {"height": 0.5, "period": 1.0, "depth": 0.5}})
    probs = problems(raw)
    assert probs[0][0] == "wave.regular_piston.height" and "breaking" in probs[0][1]


def test_every_case_file_validates(cases_dir):
    files = sorted(cases_dir.glob("*.yaml"))
    assert files
    for f in files:
        resolve(load_case(f))


def test_point_probes_snap_to_profile_and_cylinder_faces():
    raw = {"schema_version": 1, "name": "p", "dimension": 2, "resolution": {"dp": 0.01}, "time": {"end": 1},
           "domain": {"tank": {"min": [0, 0], "max": [3, 2]}},
           "water": [{"still": {"level": 0.5}}],
           "structures": [{"name": "sea", "profile": {"points": [[1, 0], [2, 1], [2.5, 1]]}}],
           "requests": {"pressure": [{"name": "A", "at": [1.25, 0.25]}]}}
    scene = resolve(load_text(yaml.safe_dump(raw)))
    n = scene.probes.normal[0]
    assert n == pytest.approx(np.array([-1.0, 1.0]) / np.sqrt(2))  # off the segment midpoint, still snapped
    raw3 = {"schema_version": 1, "name": "c", "dimension": 3, "resolution": {"dp": 0.02}, "time": {"end": 1},
            "domain": {"tank": {"min": [0, 0, 0], "max": [3, 2, 1]}},
            "water": [{"block": {"min": [0, 0, 0], "max": [0.5, 2, 0.5]}}],
            "structures": [{"name": "cyl", "cylinder": {"center": [2, 1, 0], "radius": 0.25, "height": 0.5}}],
            "requests": {"pressure": [{"name": "C", "at": [1.75, 1.0, 0.1]}]}}
    scene = resolve(load_text(yaml.safe_dump(raw3)))
    assert scene.probes.normal[0] == pytest.approx([-1.0, 0.0, 0.0])


def test_paddle_backward_swing_must_fit():
    raw = mutate("wave", {"regular_piston": {"height": 0.05, "period": 2.0, "depth": 0.5, "x0": 0.01}})
    probs = problems(raw)
    assert probs[0][0] == "wave.regular_piston.x0" and "swing back" in probs[0][1]


# ---------------------------------------------------------------- the plugins' sections (tsunamicase/sections.py)
def test_a_case_with_plugin_sections_pickles(cases_dir):
    import pickle

    spec = load_case(cases_dir / "cube_bore_3d.yaml").spec  # solver.sph and requests.design_codes
    back = pickle.loads(pickle.dumps(spec))
    assert back == spec and back.requests.design_codes.codes == spec.requests.design_codes.codes


@pytest.mark.parametrize("section", ["solver", "requests"])
def test_an_empty_section_is_refused_with_its_key(section):
    assert any(k == section for k, _ in problems(mutate(section, None)))


def test_plugin_request_errors_name_the_item():
    raw = mutate("requests", {"design_codes": ["cch", "goda"], "crosscheck": ["openfoam", "nope"]})
    keys = [k for k, _ in problems(raw)]
    assert "requests.design_codes.1" in keys and "requests.crosscheck.1" in keys, keys


def test_a_section_the_case_leaves_out_reads_as_its_defaults():
    spec = CaseSpec.model_validate(mutate("solver", {"sph": {"cfl": 0.1}}))
    assert spec.solver.sph.cfl == 0.1 and spec.solver.fem.safety == 0.9  # fem: its model's default
    assert spec.requests.design_codes is None
