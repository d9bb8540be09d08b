"""sweep: a 2 x 2 grid of a coarse dam break on a LocalCluster of 2 workers; the combined dataset
equals the single runs'; a rerun recomputes nothing finished; a point that fails is reported and the
others complete (issue 28)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from tsunamicase.cli import app
from tsunamicase.results import read_dataset

pytest.importorskip("distributed")
pytestmark = [pytest.mark.validation, pytest.mark.xdist_group("sweep")]
ROOT = Path(__file__).resolve().parents[2]
runner = CliRunner()


def write_spec(tmp_path, **extra) -> Path:
    spec = {"name": "db", "case": str(ROOT / "cases" / "dambreak_2d.yaml"),
            "set": ["time.end=0.05", "references=[]"], **extra}
    p = tmp_path / "sweep.yaml"
    p.write_text(yaml.safe_dump(spec))
    return p


@pytest.fixture(scope="module")
def grid_sweep(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    spec = write_spec(tmp, grid={"resolution.dp": [0.04, 0.05], "solver.sph.cfl": [0.2, 0.1]})
    res = runner.invoke(app, ["sweep", str(spec), "--out", str(tmp / "out"), "--workers", "2"])
    assert res.exit_code == 0, res.output
    return tmp, spec, res.output


def test_grid_dataset_has_the_sweeps_dimensions_and_the_single_runs_values(grid_sweep):
    tmp, _, output = grid_sweep
    ds = read_dataset(tmp / "out" / "sweep.nc")
    assert dict(ds.sizes) == {"resolution.dp": 2, "solver.sph.cfl": 2, "series": 1}
    assert list(ds["resolution.dp"].values) == [0.04, 0.05] and list(ds["series"].values) == ["front_position:front"]
    assert set(ds.status.values.ravel()) == {"completed"}
    for i, dp in enumerate([0.04, 0.05]):
        for j, cfl in enumerate([0.2, 0.1]):
            run = read_dataset(tmp / "out" / f"dp-{dp:g}_cfl-{cfl:g}" / "sph.nc")
            assert float(ds.peak.values[i, j, 0]) == pytest.approx(float(np.max(run.front_position.values)))
            assert float(ds.n_steps.values[i, j]) == run.attrs["n_steps"]
            assert float(ds.n_particles.values[i, j]) == run.attrs["n_particles"]
    assert np.all(ds.peak_rss_bytes.values > 1e7) and np.all(ds.process_wall_s.values > 0)
    assert "4/4 done" in output and "ETA" in output
    assert (tmp / "out" / "sweep.csv").is_file() and (tmp / "out" / "sweep.md").is_file()


def test_rerun_recomputes_nothing_finished_and_completes_what_is_missing(grid_sweep):
    tmp, spec, _ = grid_sweep
    out = tmp / "out"
    kept = out / "dp-0.04_cfl-0.2" / "sph.nc"
    stamp = kept.stat().st_mtime_ns
    gone = out / "dp-0.05_cfl-0.1"
    for f in gone.iterdir():  # as if the sweep had been stopped before this point ran
        if f.is_file():
            f.unlink()
    res = runner.invoke(app, ["sweep", str(spec), "--out", str(out), "--workers", "2"])
    assert res.exit_code == 0, res.output
    assert res.output.count("skipped (completed in an earlier sweep)") == 3
    assert kept.stat().st_mtime_ns == stamp
    assert read_dataset(gone / "sph.nc").attrs["status"] == "completed"


def test_a_failing_point_is_reported_and_the_others_complete(tmp_path):
    # cfl 5 is refused by the case schema (at most 1): the point exits 2 naming the key
    spec = write_spec(tmp_path, points=[{"solver.sph.cfl": 0.2}, {"solver.sph.cfl": 5}])
    res = runner.invoke(app, ["sweep", str(spec), "--out", str(tmp_path / "out"), "--workers", "2"])
    assert res.exit_code == 1, res.output
    ds = read_dataset(tmp_path / "out" / "sweep.nc")
    assert list(ds.point.values) == ["cfl-0.2", "cfl-5"]
    assert list(ds.status.values) == ["completed", "refused"]
    assert "solver.sph.cfl" in str(ds.message.values[1])
    assert np.isfinite(ds.peak.values[0, 0]) and np.isnan(ds.peak.values[1, 0])


def test_bad_sweep_file_exits_2(tmp_path):
    spec = write_spec(tmp_path)  # neither grid nor points
    res = runner.invoke(app, ["sweep", str(spec)])
    assert res.exit_code == 2 and "grid" in res.output


def test_a_point_whose_case_changed_is_run_again(tmp_path):
    spec = write_spec(tmp_path, points=[{"solver.sph.cfl": 0.2}])
    out = tmp_path / "out"
    assert runner.invoke(app, ["sweep", str(spec), "--out", str(out), "--workers", "1"]).exit_code == 0
    steps = read_dataset(out / "cfl-0.2" / "sph.nc").attrs["n_steps"]
    changed = write_spec(tmp_path, points=[{"solver.sph.cfl": 0.2}], set=["time.end=0.1", "references=[]"])
    res = runner.invoke(app, ["sweep", str(changed), "--out", str(out), "--workers", "1"])
    assert res.exit_code == 0 and "skipped" not in res.output, res.output
    assert read_dataset(out / "cfl-0.2" / "sph.nc").attrs["n_steps"] > steps  # 0.1 s now, not 0.05
