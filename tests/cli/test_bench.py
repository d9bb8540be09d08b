"""bench: one case at two resolutions gives a table of error against the finest run and cost."""

from __future__ import annotations

import csv

import pytest

from typer.testing import CliRunner

from tsunamicase.cli import app


# two dam-break runs (16 s cold, most of it compiling): the validation tier
@pytest.mark.validation
@pytest.mark.heavy(18)
def test_bench_two_resolutions(tmp_path, cases_dir):
    res = CliRunner().invoke(app, ["bench", str(cases_dir / "dambreak_2d.yaml"), "--dp", "0.04,0.02",
                                   "--set", "time.end=0.1", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    rows = list(csv.DictReader(open(tmp_path / "bench.csv")))
    assert [float(r["dp"]) for r in rows] == [0.04, 0.02]
    assert float(rows[1]["rms_error"]) == 0.0  # the finest run is the reference
    assert float(rows[0]["rms_error"]) > 0.0
    assert int(rows[1]["size"]) > int(rows[0]["size"])
    assert (tmp_path / "bench.png").is_file()
    assert "bench: run 1/2, dp = 0.04 m" in res.output and "bench: run 2/2 completed in" in res.output
    # a second bench into the same directory reruns it (its runs are overwritten, not refused)
    res = CliRunner().invoke(app, ["bench", str(cases_dir / "dambreak_2d.yaml"), "--dp", "0.04",
                                   "--set", "time.end=0.05", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output


def test_bench_bad_dp(cases_dir):
    res = CliRunner().invoke(app, ["bench", str(cases_dir / "dambreak_2d.yaml"), "--dp", "a,b"])
    assert res.exit_code == 2 and "--dp" in res.output
