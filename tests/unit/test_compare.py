"""compare: metrics on synthetic series with known answers, files, figures and the CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

from tsunamicase import compare as C
from tsunamicase.results import variable, write_dataset


def ramp(t):
    """0 until 1 s, linear to 100 at 1.1 s, 100 until 2 s, then 0."""
    return np.interp(t, [0, 1.0, 1.1, 2.0, 2.0001, 3.0], [0, 0, 100, 100, 0, 0])


def test_arrival_peak_impulse_unfiltered():
    t = np.linspace(0, 3, 3001)
    st = C.Settings(cutoff_hz=None, threshold=0.1, impulse_window_s=0.5)
    m = C.series_metrics(C.Series("a", "pressure", "P", t, ramp(t)), 10.0, st)
    assert m["arrival_s"] == pytest.approx(1.01, abs=1e-9)
    assert m["peak"] == 100.0 and 1.1 - 1e-9 <= m["t_peak_s"] <= 2.0
    # [1.01, 1.51]: ramp 1.01..1.1 from 10 to 100 (4.95) plus plateau 1.1..1.51 (41)
    assert m["impulse"] == pytest.approx(45.95, rel=1e-6)
    assert not m["filtered"]


def test_filtered_peak_removes_the_spike():
    t = np.arange(0, 2, 1e-3)
    v = np.sin(2 * np.pi * 2 * t) + 0.5 * np.sin(2 * np.pi * 60 * t)
    tf, vf, done = C.lowpass(t, v, 10.0)
    assert done
    assert vf.max() == pytest.approx(1.0, abs=0.01)
    assert v.max() > 1.4
    # zero phase: the filtered sine peaks where the sine does (t = 0.125 + k/2)
    k = np.argmax(vf[(tf > 0.5) & (tf < 1.0)])
    assert tf[(tf > 0.5) & (tf < 1.0)][k] == pytest.approx(0.625, abs=2e-3)


def test_filter_skipped_when_sampling_is_too_coarse():
    t = np.arange(0, 1, 0.05)  # 20 Hz sampling: Nyquist 10 Hz
    _, _, done = C.lowpass(t, np.sin(t), 20.0)
    assert not done


def test_rms_difference():
    t = np.linspace(0, 1, 1001)
    a = np.sin(2 * np.pi * t)
    assert C.rms_difference(t, a + 0.3, t, a) == pytest.approx(0.3)
    assert C.rms_difference(t, a + 0.3 * np.sin(2 * np.pi * 5 * t), t, a) == pytest.approx(0.3 / math.sqrt(2),
                                                                                          rel=2e-3)
    assert C.rms_difference(t, a + 0.3 * (t > 0.5), t, a, window=(0.6, 0.9)) == pytest.approx(0.3)


def test_first_crossing_and_integrate():
    t = np.array([0.0, 1.0, 2.0])
    v = np.array([0.0, 10.0, 10.0])
    assert C.first_crossing(t, v, 2.5) == pytest.approx(0.25)
    assert math.isnan(C.first_crossing(t, v, 11.0))
    assert C.integrate(t, v, 0.5, 1.5) == pytest.approx(0.5 * (5 + 10) / 2 + 0.5 * 10)
    assert C.integrate(t, v, 1.5, 9.0) == pytest.approx(5.0)  # clipped at the record's end


def _run(tmp_path, name, shift=0.0, scale=1.0, plugin="sph"):
    t = np.arange(0, 3, 0.0025)
    p = np.stack([ramp(t - shift) * scale, 0.5 * ramp(t - shift) * scale], 1)
    f = (ramp(t - shift) * scale * 2.0)[:, None]
    ds = xr.Dataset({"pressure": variable("pressure", p, 2), "force": variable("force", f, 2)},
                    coords={"time": t, "probe": ["P1", "P2"], "surface": ["tank.xmax"]},
                    attrs={"plugin": plugin, "status": "completed"})
    d = tmp_path / name
    d.mkdir(exist_ok=True)
    write_dataset(ds, d / f"{plugin}.nc")
    return d


def test_compare_runs_and_files(tmp_path):
    a = _run(tmp_path, "a")
    b = _run(tmp_path, "b", shift=0.05, scale=0.9)
    st = C.Settings(cutoff_hz=20.0, threshold=0.1, impulse_window_s=0.5)
    cmp = C.compare([a, b], settings=st)
    rows = {(r.kind, r.name, r.run): r for r in cmp.rows}
    ra, rb = rows[("pressure", "P1", "a:sph")], rows[("pressure", "P1", "b:sph")]
    assert rb.arrival_s - ra.arrival_s == pytest.approx(0.05, abs=0.004)
    assert rb.peak == pytest.approx(90.0) and ra.peak == pytest.approx(100.0)
    assert rb.impulse / ra.impulse == pytest.approx(0.9, rel=0.02)
    assert math.isnan(ra.rms_diff) and rb.rms_diff > 0
    assert ("force", "tank.xmax", "a:sph") in rows
    files = C.write_outputs(cmp, a)
    assert (a / "compare.csv").is_file() and "| pressure | P1 |" in (a / "compare.md").read_text()
    assert any(p.suffix == ".png" and p.stat().st_size > 1000 for p in files)


def test_reference_csv_scaled(tmp_path):
    f = tmp_path / "ref.csv"
    T = np.linspace(0, 12, 241)  # dimensionless time
    f.write_text("time,P1\n" + "\n".join(f"{x},{y}" for x, y in zip(T, ramp(T * 0.25) / 100.0)))
    ref = C.read_reference(f, scale_time=0.25, scale_value=100.0)
    assert ref[0].name == "P1" and ref[0].t[-1] == pytest.approx(3.0)
    assert ref[0].v.max() == pytest.approx(100.0)
    renamed = C.read_reference(f, ref_probe="P2")
    assert renamed[0].name == "P2"
    run = _run(tmp_path, "r")
    cmp = C.compare([run], reference=ref, settings=C.Settings(cutoff_hz=None))
    p1 = [r for r in cmp.rows if r.name == "P1"]
    assert p1[0].run.startswith("reference:") and p1[1].run == "sph"
    assert p1[1].arrival_s == pytest.approx(p1[0].arrival_s, abs=0.02)
    assert p1[0].units == "Pa"  # taken from the run


def _design_rows(d):
    """The rows the design-code plugin adds to compare (its manifest's compare hook)."""
    tables = C.plugin_tables(d)
    return tables[0].rows if tables else []


def test_design_code_rows(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    assert _design_rows(d) == []
    ds = xr.Dataset({"force_per_width": (("code",), np.array([1200.0, 3400.0]), {"units": "N m-1",
                                                                              "long_name": "design force"}),
                     "bore_height": ((), 0.3, {"units": "m"})}, coords={"code": ["osu", "cch"]})
    write_dataset(ds, d / "design_codes.nc")
    rows = _design_rows(d)
    assert {"code": "force_per_width[osu]", "value": 1200.0, "units": "N m-1", "long_name": "design force"} in rows
    assert any(r["code"] == "bore_height" for r in rows)
    _run(tmp_path, "run")
    cmp = C.compare([d])
    assert cmp.tables[0].rows == rows
    assert "Design codes" in C.table_markdown(cmp)


def test_design_code_rows_from_the_plugin_layout(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    codes = ["osu", "fema_drag"]
    ds = xr.Dataset({"design_force": (("code",), np.array([1500.0, 900.0]), {"units": "N m-1"}),
                     "design_force_per_width": (("code",), np.array([1500.0, 900.0]), {"units": "N m-1"}),
                     "ratio_simulated_to_code": (("code",), np.array([0.8, 1.33]), {"units": "1"}),
                     "in_range": (("code",), np.array([1, 0], dtype=np.int8), {"units": "1"}),
                     "range_warnings": (("code",), np.array(["", "Froude out of range"], dtype=object)),
                     "code_name": (("code",), np.array(["OSU", "FEMA drag"], dtype=object)),
                     "force_peak": ((), 1200.0, {"units": "N m-1"})}, coords={"code": codes})
    write_dataset(ds, d / "design_codes.nc")
    rows = _design_rows(d)
    assert [r["code"] for r in rows] == codes and rows[0]["force"] == 1500.0 and rows[1]["in_range"] is False
    _run(tmp_path, "run")
    cmp = C.compare([d])
    md = C.table_markdown(cmp)
    assert "| osu | OSU | 1500 |" in md and "Froude out of range" in md
    assert "simulated / code" in C.table_text(cmp)


def test_cli_compare(tmp_path):
    from tsunamicase.cli import app

    a = _run(tmp_path, "a")
    _run(tmp_path, "a", shift=0.02, plugin="openfoam")
    res = CliRunner().invoke(app, ["compare", str(a), "--probe", "P1", "--cutoff", "20"])
    assert res.exit_code == 0, res.output
    assert "P1" in res.output and "openfoam" in res.output and "Butterworth" in res.output
    assert "P2" not in res.output.split("*")[0]
    assert (a / "compare.md").is_file() and (a / "figures" / "compare_pressure_P1.png").is_file()
    bad = CliRunner().invoke(app, ["compare", str(tmp_path / "nope")])
    assert bad.exit_code == 2


def test_first_sample_above_and_moving_mean():
    t = np.arange(6) * 0.1
    v = np.array([0.0, 0.5, 1.0, 2.0, 1.0, 0.0])
    assert C.first_sample_above(t, v, 1.0) == pytest.approx(0.3)   # strictly above: not the 1.0 at 0.2
    assert math.isnan(C.first_sample_above(t, v, 5.0))
    m = C.moving_mean(v, 3)
    np.testing.assert_allclose(m[1:-1], [(v[k - 1] + v[k] + v[k + 1]) / 3 for k in range(1, 5)])
    assert m[0] == pytest.approx((v[0] + v[1]) / 3)                 # zeros beyond the record
    np.testing.assert_array_equal(C.moving_mean(v, 0), v)           # a window under one sample: the series


def test_the_filter_is_the_cases_and_never_implied(tmp_path):
    # a noisy impact: the filtered peak is the declared filter's, and without one it is the raw peak
    from tsunamicase.cli import app

    t = np.arange(0, 3, 0.0025)
    p = ramp(t - 0.5) + 40.0 * np.sin(2 * np.pi * 150.0 * t) * (t > 0.5)
    for name, case in (("declared", "filter: {lowpass_hz: 20.0}\n"), ("silent", "")):
        ds = xr.Dataset({"pressure": variable("pressure", p[:, None], 2)}, coords={"time": t, "probe": ["P1"]},
                        attrs={"plugin": "sph", "status": "completed", "case_yaml": "name: x\n" + case})
        d = tmp_path / name
        d.mkdir()
        write_dataset(ds, d / "sph.nc")
    assert C.case_filter(tmp_path / "declared")[:2] == (20.0, 4)
    assert C.case_filter(tmp_path / "silent") == (None, 4, False)
    for name, filtered in (("declared", True), ("silent", False)):
        res = CliRunner().invoke(app, ["compare", str(tmp_path / name), "--no-figures"])
        assert res.exit_code == 0, res.output
        row = C.compare([tmp_path / name], settings=C.declared_settings(tmp_path / name)).rows[0]
        assert row.filtered is filtered
        if filtered:
            assert "Butterworth" in res.output and row.peak_filtered < row.peak - 20.0
        else:
            assert "no low-pass filter" in res.output and row.peak_filtered == pytest.approx(row.peak, rel=1e-9)
    # --cutoff overrides what the case declares
    res = CliRunner().invoke(app, ["compare", str(tmp_path / "silent"), "--no-figures", "--cutoff", "20"])
    assert res.exit_code == 0 and "Butterworth" in res.output
