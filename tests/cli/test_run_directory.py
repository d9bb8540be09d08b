"""What a default run writes (README's run-directory description), how it ends, and what the
commands that read a run directory do with it (issue 30)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tsunamicase.cli import app
from tsunamicase.results import read_dataset

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "cases" / "dambreak_2d.yaml"
SMALL = ["--set", "resolution.dp=0.02", "--set", "time.end=0.1"]

pytestmark = pytest.mark.xdist_group("run_directory")


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """README's case, coarse, run as a user would: figures on, snapshots asked for."""
    out = tmp_path_factory.mktemp("runs") / "dambreak_2d"
    os.environ["TSUNAMICASE_FIGURES"] = "1"
    try:
        res = runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "--set",
                                  "requests.snapshots.interval=0.05"])
    finally:
        os.environ["TSUNAMICASE_FIGURES"] = "0"
    assert res.exit_code == 0, res.output
    return out, res.output


def test_default_run_writes_what_readme_lists(default_run):
    out, _ = default_run
    for name in ("case.yaml", "plan.json", "sph.nc", "log.txt", "figures", "snapshots"):
        assert (out / name).exists(), name
    readme = (ROOT / "README.md").read_text()
    for name in ("case.yaml", "plan.json", "sph.nc", "log.txt", "figures/", "snapshots/", "checkpoint/"):
        assert name in readme, name
    assert {p.name for p in (out / "figures").glob("*.png")} >= {"sph_front_position.png", "sph_diagnostics.png"}


def test_snapshots_form_a_paraview_series_with_physical_times(default_run):
    out, _ = default_run
    pvd = (out / "snapshots" / "sph.pvd").read_text()
    times = [float(t) for t in re.findall(r'timestep="([^"]+)"', pvd)]
    files = re.findall(r'file="([^"]+)"', pvd)
    assert times == pytest.approx([0.0, 0.05, 0.1])
    assert all((out / "snapshots" / f).is_file() for f in files)


def test_run_ends_with_a_summary_in_terminal_and_log(default_run):
    out, output = default_run
    log = (out / "log.txt").read_text()
    for text in ("summary", "wall time", "particles", "mass drift", "max |rho/rho0 - 1|", "front position"):
        assert text in output and text in log, text
    assert "first step (compiles the kernels" in log


def test_result_files_carry_the_run_metadata(default_run):
    out, _ = default_run
    a = read_dataset(out / "sph.nc").attrs
    for key in ("run_date", "run_host", "run_command", "version_python", "version_numpy", "version_numba",
                "version_tsunamicase", "case_dir"):
        assert a.get(key), key
    assert a["wall_time_total_s"] >= a["wall_time_s"]
    # the log's "completed in" is the total the user waited, and says the time loop's too
    log = (out / "log.txt").read_text()
    m = re.search(r"sph completed in ([0-9.]+) s \(set-up and compiling included; time loop ([0-9.]+) s\)", log)
    assert m and float(m.group(1)) == pytest.approx(a["wall_time_total_s"], abs=0.06)
    assert float(m.group(2)) == pytest.approx(a["wall_time_s"], abs=0.06)


def test_compare_sets_the_surge_front_beside_the_shipped_references(default_run):
    out, _ = default_run
    res = runner.invoke(app, ["compare", str(out), "--no-figures"])
    assert res.exit_code == 0, res.output
    assert "compared: front_position front (Martin & Moyce 1952, Koshizuka & Oka 1996, sph)" in res.output
    rows = [ln for ln in res.output.splitlines() if ln.startswith("front_position")]
    assert len(rows) == 3


@pytest.mark.validation  # a run of its own configuration: 20 s of compiling on a fresh clone
def test_compare_of_one_run_keeps_its_series_beside_the_references(tmp_path):
    # the case's references join the comparison; the run's other series stay in it
    out = tmp_path / "wall"
    case = ROOT / "cases" / "dambreak_wall_2d.yaml"
    ref = tmp_path / "front.csv"
    ref.write_text("t,x\n0,1.2\n0.1,1.5\n")
    sets = ["--set", "resolution.dp=0.04", "--set", "time.end=0.1", "--set",
            f"references=[{{file: {ref}, kind: front_position}}]"]
    assert runner.invoke(app, ["run", str(case), "--out", str(out), *sets, "-q"]).exit_code == 0
    res = runner.invoke(app, ["compare", str(out), "--no-figures"])
    assert res.exit_code == 0, res.output
    for name in ("pressure P1", "pressure P2", "force tank.xmax", "front_position front (front.csv"):
        assert name in res.output.replace("reference:", ""), (name, res.output)
    res = runner.invoke(app, ["compare", str(out), "--no-figures", "--probe", "P1"])
    assert res.exit_code == 0 and "pressure P1" in res.output, res.output


def test_compare_refuses_a_reference_that_matches_nothing(default_run, tmp_path):
    out, _ = default_run
    ref = tmp_path / "ref.csv"
    ref.write_text("time,P9\n0,0\n0.1,1\n")
    res = runner.invoke(app, ["compare", str(out), "--reference", str(ref), "--no-figures"])
    assert res.exit_code == 1
    assert "match none of the runs'" in res.output and "front_position front" in res.output


def test_reference_time_offset_shifts_the_record(tmp_path):
    from tsunamicase.compare import read_reference

    ref = tmp_path / "ref.csv"
    ref.write_text("T,Z\n1,1\n2,2\n")
    s = read_reference(ref, scale_time=0.5, scale_value=0.2, kind="front_position", time_offset=0.25)[0]
    assert s.name == "front" and list(s.t) == [0.75, 1.25] and list(s.v) == pytest.approx([0.2, 0.4])


def test_report_writes_markdown_and_html(default_run):
    out, _ = default_run
    res = runner.invoke(app, ["report", str(out)])
    assert res.exit_code == 0, res.output
    md = (out / "report.md").read_text()
    for text in ("## Plan", "## Summary", "## Comparison with the case's references", "## Figures",
                 "figures/sph_front_position.png", "Martin & Moyce 1952"):
        assert text in md, text
    assert "<img src=\"figures/" in (out / "report.html").read_text()


def test_rerun_into_a_run_directory_is_refused_unless_resume_or_overwrite(tmp_path):
    out = tmp_path / "run"
    assert runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q"]).exit_code == 0
    (out / "snapshots").mkdir()
    (out / "snapshots" / "sph_00042.vtk").write_text("stale")
    (out / "notes.txt").write_text("mine")
    res = runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q"])
    assert res.exit_code == 2 and "--overwrite" in res.output and "--resume" in res.output
    res = runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q", "--overwrite"])
    assert res.exit_code == 0, res.output
    assert not (out / "snapshots").exists()  # the stale snapshot went with the earlier run
    assert (out / "notes.txt").read_text() == "mine"  # what is not a run's output stays
    assert (out / "log.txt").read_text().count("starting") == 1  # a new log, not appended


def test_resume_of_a_completed_run_keeps_it_and_without_checkpoint_says_so(tmp_path):
    out = tmp_path / "run"
    assert runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q"]).exit_code == 0
    before = read_dataset(out / "sph.nc")
    res = runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q", "--resume"])
    assert res.exit_code == 0, res.output
    assert "completed in the earlier run, kept" in (out / "log.txt").read_text()
    assert read_dataset(out / "sph.nc").attrs["run_date"] == before.attrs["run_date"]
    (out / "sph.nc").unlink()  # an earlier run that stopped before its first checkpoint
    res = runner.invoke(app, ["run", str(CASE), "--out", str(out), *SMALL, "-q", "--resume"])
    assert res.exit_code == 0, res.output
    assert "no checkpoint" in (out / "log.txt").read_text()


@pytest.mark.validation  # a subprocess run of its own configuration: 17 s on a fresh clone
def test_ctrl_c_is_acknowledged_at_once_and_stops_within_a_step(tmp_path):
    out = tmp_path / "run"
    args = [sys.executable, "-m", "tsunamicase", "run", str(CASE), "--out", str(out), "-q",
            "--set", "resolution.dp=0.01", "--set", "time.end=2.0", "--set", "time.output_interval=0.5"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log = out / "log.txt"
    deadline = time.time() + 300
    while time.time() < deadline and not (log.is_file() and "first step took" in log.read_text()):
        time.sleep(0.1)
    time.sleep(0.5)
    t0 = time.time()
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    took = time.time() - t0
    ds = read_dataset(out / "sph.nc")
    if ds.attrs["status"] == "completed":
        pytest.skip("the run finished before the interrupt arrived")
    assert "stopping at the next step" in stderr
    assert ds.attrs["status"] == "interrupted" and proc.returncode == 1
    # outputs are 0.5 s of flow apart (about 5 s of wall time here), the interrupt came at about
    # t = 0.05 s: it stopped within a step, not at the next output
    assert float(ds.attrs["t_reached"]) < 0.5 - 1e-9, (ds.attrs["t_reached"], took)
    assert list(ds.time.values) == [0.0]
    assert (out / "checkpoint" / "sph_state.npz").is_file()
