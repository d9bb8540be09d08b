"""The CLI contract: exit codes, messages naming the key, nothing half-written on bad input."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from tsunamicase.cli import app

runner = CliRunner()


def write(tmp_path: Path, raw, name="case.yaml") -> Path:
    p = tmp_path / name
    p.write_text(raw if isinstance(raw, str) else yaml.safe_dump(raw))
    return p


def base(cases_dir):
    return yaml.safe_load((cases_dir / "dambreak_wall_2d.yaml").read_text())


def test_help_everywhere():
    for args in ([], ["validate"], ["plan"], ["run"], ["plugins"]):
        res = runner.invoke(app, args + ["--help"])
        assert res.exit_code == 0, (args, res.output)
        assert "Usage" in res.output


UPSTREAM = {"timber_house.yaml": "cube_bore_3d", "timber_wall.yaml": "linton_wall_2d"}  # load from a run


def test_validate_ok_and_every_case(cases_dir, tmp_path):
    for f in sorted(cases_dir.glob("*.yaml")):
        res = runner.invoke(app, ["validate", str(f)])
        if f.name in UPSTREAM and not (cases_dir.parent / "runs" / UPSTREAM[f.name] / "sph.nc").is_file():
            # the load file is the upstream case's result: refused until that case has run
            assert res.exit_code == 2, (f, res.output)
            assert "structures.0.response.load.path" in res.output and UPSTREAM[f.name] in res.output
            res = runner.invoke(app, ["validate", str(f), "--set",
                                      f"structures.0.response.load.path={cases_dir / 'dambreak_2d.yaml'}"])
        assert res.exit_code == 0, (f, res.output)
        assert "estimate" in res.output, res.output


def test_validate_bad_key_exit_2(tmp_path, cases_dir):
    raw = base(cases_dir)
    raw["resolution"]["dpp"] = 1
    res = runner.invoke(app, ["validate", str(write(tmp_path, raw))])
    assert res.exit_code == 2
    assert "resolution.dpp: unknown key" in res.output
    assert "Traceback" not in res.output


def test_yaml_syntax_error_exit_2(tmp_path):
    res = runner.invoke(app, ["validate", str(write(tmp_path, "name: [oops\n"))])
    assert res.exit_code == 2 and "line" in res.output


def test_run_bad_input_writes_nothing(tmp_path, cases_dir):
    raw = base(cases_dir)
    raw["requests"]["pressure"][0]["at"] = [9.0, 0.1]
    out = tmp_path / "run"
    res = runner.invoke(app, ["run", str(write(tmp_path, raw)), "--out", str(out)])
    assert res.exit_code == 2
    assert "requests.pressure.0.at" in res.output
    assert not out.exists()


def test_set_unknown_path_exit_2(tmp_path, cases_dir):
    res = runner.invoke(app, ["validate", str(cases_dir / "dambreak_2d.yaml"), "--set", "time.ending=3"])
    assert res.exit_code == 2 and "time.ending" in res.output


def test_plan_json(cases_dir):
    res = runner.invoke(app, ["plan", str(cases_dir / "dambreak_2d.yaml"), "--json"])
    assert res.exit_code == 0
    assert '"plugin": "sph"' in res.output


def test_plugins_lists_three():
    res = runner.invoke(app, ["plugins"])
    assert res.exit_code == 0
    for name in ("sph", "fem", "openfoam"):
        assert f"{name} " in res.output


def test_console_script_exit_code(tmp_path):
    res = subprocess.run([sys.executable, "-m", "tsunamicase", "validate", str(tmp_path / "missing.yaml")],
                         capture_output=True, text=True)
    assert res.returncode == 2 and "cannot read" in res.stderr and "Traceback" not in res.stderr


KEYS = ["schema_version", "name", "dimension", "resolution", "time", "fluid", "domain", "water", "requests",
        "solver", "structures"]
values = st.one_of(st.none(), st.booleans(), st.integers(-10**9, 10**9), st.floats(allow_nan=True),
                   st.text(max_size=5), st.lists(st.floats(-1e6, 1e6), max_size=4),
                   st.dictionaries(st.sampled_from(["min", "max", "dp", "x", "level"]), st.floats(-1e3, 1e3),
                                   max_size=3))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(op=st.sampled_from(["drop", "rename", "retype", "extreme"]), key=st.sampled_from(KEYS), value=values,
       sub=st.sampled_from(["", "resolution.dp", "time.end", "domain.tank.max", "water.0.block.max",
                            "requests.pressure.0.at", "requests.pressure.1", "time.output_interval"]))
def test_mutated_cases_never_crash(tmp_path, cases_dir, op, key, value, sub):
    raw = base(cases_dir)
    target, k = raw, key
    if sub:
        *parents, k = sub.split(".")
        for p in parents:
            target = target[int(p)] if isinstance(target, list) else target[p]
    if op == "drop" and isinstance(target, dict):
        target.pop(k, None)
    elif op == "rename" and isinstance(target, dict) and k in target:
        target[k + "_x"] = target.pop(k)
    elif op == "retype":
        if isinstance(target, list):
            target[int(k) if k.isdigit() and int(k) < len(target) else 0] = value
        else:
            target[k] = value
    elif op == "extreme" and isinstance(target, dict):
        target[k] = 1e300 if not isinstance(target.get(k), list) else [1e300] * len(target[k])
    p = write(tmp_path, raw)
    res = runner.invoke(app, ["validate", str(p)])
    assert res.exit_code in (0, 2), res.output
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)


def test_fuzz_script_finds_nothing(capsys):
    # benchmarks/fuzz_cases.py: 100 seeded mutations of the shipped cases through validate (the
    # full 1,000 with first steps: docs/robustness.md): no traceback, none past 60 s
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    try:
        import fuzz_cases
    finally:
        sys.path.pop(0)
    assert fuzz_cases.main(["--n", "100", "--seed", "3"]) == 0
    out = capsys.readouterr().out
    assert "traceback       0" in out and "slow            0" in out
