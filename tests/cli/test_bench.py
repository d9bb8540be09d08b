"""bench: a sweep over spacing (and formulation) scoring each metric against the finest run of its
formulation (not against itself) or a reference file, next to the wall time (issue 28)."""

from __future__ import annotations

import csv
import math

import pytest
from typer.testing import CliRunner

from tsunamicase.cli import app

pytest.importorskip("distributed")


# four coarse dam-break runs on a LocalCluster: the validation tier
@pytest.mark.validation
@pytest.mark.heavy(40)
def test_bench_scores_against_the_finest_run_of_each_formulation(tmp_path, cases_dir):
    res = CliRunner().invoke(app, ["bench", str(cases_dir / "dambreak_2d.yaml"), "--dp", "0.04,0.02",
                                   "--grid", "solver.sph.cfl=0.2,0.1", "--metric", "front_position:front:final",
                                   "--metric", "front_position:front:rms", "--set", "time.end=0.1",
                                   "--set", "references=[]", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    rows = list(csv.DictReader(open(tmp_path / "bench.csv")))
    assert len(rows) == 8  # 4 points x 2 metrics
    for r in rows:
        if r["dp"] == "0.02":  # each formulation's finest run is its reference, not scored
            assert r["against"] == "finest run (this is it)" and math.isnan(float(r["error"]))
        else:
            cfl = "0.2" if "cfl-0.2" in r["point"] else "0.1"
            assert r["against"] == f"finest run (dp-0.02_cfl-{cfl})"
            assert abs(float(r["error"])) > 0
    final = {r["point"]: float(r["value"]) for r in rows if r["metric"].endswith(":final")}
    coarse = [r for r in rows if r["point"] == "dp-0.04_cfl-0.2" and r["metric"].endswith(":final")][0]
    assert float(coarse["reference"]) == pytest.approx(final["dp-0.02_cfl-0.2"])
    assert float(coarse["error"]) == pytest.approx(final["dp-0.04_cfl-0.2"] / final["dp-0.02_cfl-0.2"] - 1)
    assert all(float(r["wall_time_s"]) >= float(r["wall_time_loop_s"]) for r in rows)
    assert (tmp_path / "bench.png").is_file() and (tmp_path / "sweep.nc").is_file()
    assert "4/4 done" in res.output  # the progress lines


def test_bench_bad_input_exits_2(cases_dir):
    for args in (["--dp", "a,b"], ["--dp", "0.02", "--metric", "pressure:P1"], ["--grid", "solver.sph.cfl=0.2"]):
        res = CliRunner().invoke(app, ["bench", str(cases_dir / "dambreak_2d.yaml"), *args])
        assert res.exit_code == 2, (args, res.output)
