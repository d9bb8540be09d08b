"""What a new user met in the first hour (issue 30), each reproduced and now handled: validate
refuses what cannot run and warns on doubtful values, bad files exit 2 without a traceback, and
the CLI has --version, -h and help texts that keep their bracketed units."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from tsunamicase.cli import app

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"


def invoke(*args):
    res = runner.invoke(app, [str(a) for a in args])
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert "Traceback" not in res.output
    return res


def case_file(tmp_path: Path, name: str, edit=None, text: str | None = None) -> Path:
    raw = yaml.safe_load((CASES / name).read_text())
    for ref in raw.get("references", []):  # the copy lives elsewhere: point at the shipped records
        ref["file"] = str((CASES / ref["file"]).resolve())
    if edit is not None:
        edit(raw)
    p = tmp_path / "case.yaml"
    p.write_text(text if text is not None else yaml.safe_dump(raw, sort_keys=False))
    return p


def refused(res, key: str):
    assert res.exit_code == 2, res.output
    assert key in res.output, res.output


# ---------------------------------------------------------------- validate refuses what cannot run
def test_fine_panel_spacing_is_refused_at_once(tmp_path):
    def edit(raw):
        raw["requests"]["pressure"][0]["panel"]["spacing"] = 0.0005  # was > 60 s and 1.8 GB

    t0 = time.perf_counter()
    res = invoke("validate", case_file(tmp_path, "shielding_3d.yaml", edit))
    assert time.perf_counter() - t0 < 20
    refused(res, "requests.pressure.0.panel.spacing")
    assert "dp/4" in res.output


def test_boolean_dp_is_refused(tmp_path):
    refused(invoke("validate", CASES / "dambreak_2d.yaml", "--set", "resolution.dp=true"), "resolution.dp")


def test_duplicate_key_is_refused(tmp_path):
    text = (CASES / "dambreak_2d.yaml").read_text() + "\nresolution: {dp: 0.5}\n"
    res = invoke("validate", case_file(tmp_path, "dambreak_2d.yaml", text=text))
    refused(res, "resolution: given twice")


def test_dp_larger_than_the_water_is_refused(tmp_path):
    res = invoke("validate", CASES / "dambreak_2d.yaml", "--set", "resolution.dp=1.0")
    refused(res, "resolution.dp")
    assert "no lattice site" in res.output


def test_output_memory_over_the_limit_is_refused(tmp_path):
    res = invoke("validate", CASES / "dambreak_2d.yaml", "--set", "time.end=1e9")  # MemoryError for 1.46 TiB
    refused(res, "time.output_interval")
    assert "over the limit" in res.output


def test_wave_paddle_without_water_is_refused(tmp_path):
    def edit(raw):
        raw["water"] = []
        raw["requests"] = {}

    refused(invoke("validate", case_file(tmp_path, "solitary_flat_2d.yaml", edit)), "wave")


def test_empty_plan_is_refused(tmp_path):
    def edit(raw):
        raw["structures"] = []

    res = invoke("validate", case_file(tmp_path, "timber_wall.yaml", edit))
    refused(res, "nothing to compute")
    res = invoke("run", case_file(tmp_path, "timber_wall.yaml", edit), "--out", tmp_path / "run")
    refused(res, "nothing to compute")
    assert not (tmp_path / "run").exists()


def test_missing_load_file_is_refused_naming_the_upstream_case(tmp_path):
    def edit(raw):
        raw["structures"][0]["response"]["load"]["path"] = "runs/nowhere/sph.nc"

    res = invoke("validate", case_file(tmp_path, "timber_wall.yaml", edit))
    refused(res, "structures.0.response.load.path")
    assert "'nowhere'" in res.output


def test_structure_thinner_than_dp_is_refused(tmp_path):
    res = invoke("validate", CASES / "cube_bore_3d.yaml", "--set", "structures.0.box.size=[1e-300, 1e-300, 1e-300]")
    refused(res, "structures.0.box")


# ---------------------------------------------------------------- validate warns on doubtful values
@pytest.mark.parametrize("sets, key", [
    (["fluid.density=1e300"], "fluid.density"),
    (["fluid.gravity=9.81e6"], "fluid.gravity"),
])
def test_implausible_fluid_values_warn(sets, key):
    res = invoke("validate", CASES / "dambreak_2d.yaml", *[a for s in sets for a in ("--set", s)])
    assert res.exit_code == 0, res.output
    assert f"warning: {key}" in res.output and "plausible range" in res.output


def test_implausible_structural_values_warn(tmp_path):
    other = CASES / "dambreak_2d.yaml"  # any existing file stands in for the upstream run's result
    res = invoke("validate", CASES / "timber_wall.yaml", "--set", f"structures.0.response.load.path={other}",
                 "--set", "structures.0.response.materials.douglas_fir.E=1e30",
                 "--set", "structures.0.response.stud_wall.studs.spacing=420000")
    assert res.exit_code == 0, res.output
    assert "warning: structures.0.response.materials.douglas_fir.E" in res.output
    assert "no stud between its ends" in res.output


def test_structure_overlapping_a_water_block_warns(tmp_path):
    def edit(raw):
        raw["structures"] = [{"name": "block", "box": {"center": [0.1, 0.0], "size": [0.1, 0.1]}}]

    res = invoke("validate", case_file(tmp_path, "dambreak_2d.yaml", edit))
    assert res.exit_code == 0, res.output
    # the box covers 0.1 x 0.1 m of the 0.2 x 0.4 m column: 400 sites at dp 0.005
    assert "warning: structures.0: structure 'block' overlaps water.0.block: about 400 water particles" in res.output


def test_validate_prints_the_estimate():
    res = invoke("validate", CASES / "dambreak_2d.yaml")
    assert res.exit_code == 0
    for word in ("sph: particles", "3,200 fluid", "sph: steps", "sph: memory", "wall time"):
        assert word in res.output, res.output


# ---------------------------------------------------------------- files that are not case files
def test_binary_and_non_utf8_files_exit_2(tmp_path):
    b = tmp_path / "binary.yaml"
    b.write_bytes(bytes(range(256)) * 4)
    refused(invoke("validate", b), "binary file")
    t = tmp_path / "latin1.yaml"
    t.write_bytes((CASES / "dambreak_2d.yaml").read_bytes().replace(b"Martin", b"Mart\xefn"))
    refused(invoke("validate", t), "not UTF-8 text")


def test_deep_nesting_exits_2(tmp_path):
    p = tmp_path / "deep.yaml"
    p.write_text("name: x\nx: " + "[" * 5000 + "]" * 5000 + "\n")
    refused(invoke("validate", p), "nesting deeper than")


def test_large_case_file_exits_2_at_once(tmp_path):
    p = tmp_path / "big.yaml"
    p.write_text((CASES / "dambreak_2d.yaml").read_text() + "# " + "x" * 50_000_000 + "\n")
    t0 = time.perf_counter()
    refused(invoke("validate", p), "over the limit")
    assert time.perf_counter() - t0 < 5  # was 87 s


def test_alias_bomb_exits_2(tmp_path):
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 8)]
    p = tmp_path / "bomb.yaml"
    p.write_text("\n".join(lines) + "\nname: bomb\n")
    refused(invoke("validate", p), "aliases are expanded")


@pytest.mark.parametrize("target", ["/etc/passwd", "/dev/zero"])
def test_stl_outside_the_case_folder_or_not_a_file_exits_2(tmp_path, target):
    def edit(raw):
        raw["structures"] = [{"name": "mesh", "stl": {"path": target}}]

    t0 = time.perf_counter()
    res = invoke("validate", case_file(tmp_path, "cube_bore_3d.yaml", edit))
    refused(res, "structures.0.stl.path")
    assert time.perf_counter() - t0 < 20


def test_stl_that_is_not_an_stl_or_too_large_exits_2(tmp_path, monkeypatch):
    (tmp_path / "junk.stl").write_bytes(b"\x01" * 200)

    def edit(raw):
        raw["structures"] = [{"name": "mesh", "stl": {"path": "junk.stl"}}]

    res = invoke("validate", case_file(tmp_path, "cube_bore_3d.yaml", edit))
    refused(res, "not a valid STL")
    monkeypatch.setenv("TSUNAMICASE_MAX_STL_BYTES", "100")
    res = invoke("validate", case_file(tmp_path, "cube_bore_3d.yaml", edit))
    refused(res, "TSUNAMICASE_MAX_STL_BYTES")


# ---------------------------------------------------------------- the command line itself
def test_version_and_short_help():
    res = invoke("--version")
    assert res.exit_code == 0 and res.output.startswith("tsunamicase ")
    for args in ([], ["validate"], ["run"], ["compare"], ["bench"], ["report"]):
        res = invoke(*args, "-h")
        assert res.exit_code == 0 and "Usage" in res.output, (args, res.output)


def test_help_keeps_bracketed_words():
    res = invoke("compare", "--help")
    # rich read "[arrival, arrival + this]" as markup and printed "impulse over   "
    assert "impulse over [arrival, arrival + this] [s]" in " ".join(res.output.split())


def test_yaml_merge_keys_still_read_and_nested_duplicates_name_their_path(tmp_path):
    from tsunamicase.caseio import CaseError, parse_yaml

    assert parse_yaml("base: &b {dp: 0.01}\nresolution:\n  <<: *b\n  dp: 0.02\n")["resolution"] == {"dp": 0.02}
    with pytest.raises(CaseError) as exc:
        parse_yaml("resolution:\n  dp: 1\n  dp: 2\n")
    assert "resolution.dp: given twice in one mapping (lines 2 and 3)" in str(exc.value)


def test_memory_limit_refuses_and_can_be_raised(monkeypatch):
    monkeypatch.setenv("TSUNAMICASE_MAX_MEMORY_BYTES", "1e8")  # under the interpreter's own 0.4 GB
    res = invoke("validate", CASES / "dambreak_2d.yaml")
    refused(res, "resolution.dp")
    assert "TSUNAMICASE_MAX_MEMORY_BYTES" in res.output
    monkeypatch.setenv("TSUNAMICASE_MAX_MEMORY_BYTES", "1e12")
    assert invoke("validate", CASES / "dambreak_2d.yaml").exit_code == 0


def test_structural_model_too_large_for_the_machine_is_refused():
    # found by the fuzz: plate B 95 km high (a scaled height) meshed at 25 mm took the machine's memory
    res = invoke("validate", CASES / "plate_b_modes.yaml", "--set", "structures.0.response.plate.height=95000")
    refused(res, "structures.0.response.mesh.size")
    res = invoke("validate", CASES / "plate_b_modes.yaml")
    assert res.exit_code == 0 and "fem: plate_b: elements  about 1,444 shells" in res.output


@pytest.mark.parametrize("change, key", [
    ("structures.0.response.load.fe_faces=[x]", "structures.0.response.load.fe_faces.0"),
    ("structures.0.response.supports.0.where=[]", "structures.0.response.supports.0.where"),
    ("structures.0.response.supports.0.where=x", "structures.0.response.supports.0.where"),
])
def test_structural_model_the_mesh_cannot_take_is_refused(change, key):
    # found by the fuzz: validate accepted them and the FE run failed (exit 1) on a face or node set
    res = invoke("validate", CASES / "plate_b_pulse.yaml", "--set", change)
    refused(res, key)


def test_missing_reference_record_is_refused():
    res = invoke("validate", CASES / "dambreak_2d.yaml", "--set", "references=[{file: nowhere.csv, kind: front_position}]")
    refused(res, "references.0.file")
