"""SPH solitary-wave run-up on a 1:19.85 beach against Synolakis' (1987) measurements.

cases/runup_synolakis_2d.yaml (d = 0.3 m) in a shortened flume: the paddle stands far enough
before the beach toe for the wave to be fully formed there (its half length to 0.05 H is 3.8 m
at H/d = 0.04 and 1.2 m at H/d = 0.3), and the beach ends past the largest run-up. The maximum
run-up R is the rise of the shoreline x_s (the furthest fluid particle within 2 dp of the bed)
along the slope: R = (max_t x_s - x_ref) / 19.85, x_ref the still water's shoreline just before
the wave reaches it (see ``runup``). The reference is Lab_runup.txt's R/d at the run's H/d, by a
straight line fitted to the measurements within +-0.01 (non-breaking) or +-0.05 (breaking) of it:
the measurements scatter by about 10 % between repeated and neighbouring runs. Tolerance 15 % (the
issue's). Both rows with the Verlet integrator (one force evaluation a step, half the symplectic
scheme's; solver.sph.verlet_steps): in CI the non-breaking wave H/d = 0.04 at d/dp = 20 with mDBC,
the wall function and a sound speed of 7 sqrt(g d) (NON_BREAKING); beyond CI (its 1,773 s did not
fit the 45 minutes) the breaking wave H/d = 0.3 at d/dp = 30 with its swash held together (TENSILE)
on the 6 m beach. Both pass (2026-12-22). The breaking run-up
is one favourable draw from a spread wider than the tolerance: the same run on beaches ending at
4, 5, 7 and 8 m reads at least +29 %, +34.1 %, +20.8 % and -0.6 % (see BREAKING). Nor is it a
converged one: at d/dp = 40 the same formulation overshoots by 39 % and 52 % (6 m and 5 m beaches).
The symplectic scheme's d/dp = 30 mean over four beaches is +4.7 %, but it costs twice as much, and
at d/dp = 40 it overshoots too, by 18.6-31.1 % on the 5, 6 and 7 m beaches. With
TSUNAMICASE_BEYOND_CI=1 also: the breaking wave with the symplectic scheme at d/dp = 30 (passes) and at
d/dp = 20 with DBC alone (a strict expected failure, +16.4 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.targets import target
from tsunamicase.measures import fit_near, shoreline_runup

D = target("runup_breaking")["depth"]  # 0.3 m
SLOPE = target("runup_breaking")["slope"]  # 1:19.85
TOE = -SLOPE * D  # -5.955 m


def flume(height: float, flat: float, dp: float, end: float, x_end: float) -> tuple[str, ...]:
    """--set overrides: the paddle ``flat`` metres before the toe, the beach up to ``x_end``."""
    x0 = TOE - flat
    lo = x0 - 0.1
    return (f"resolution.dp={dp}", f"time.end={end}", f"wave.solitary_piston.height={height}",
            f"wave.solitary_piston.x0={x0}", f"domain.tank.min=[{lo}, 0.0]", f"domain.tank.max=[{x_end}, 0.8]",
            f"bathymetry.profile=[[{lo}, 0.0], [{TOE}, 0.0], [{x_end}, {D + x_end / SLOPE}]]",
            f"requests.elevation=[{{name: G_x20, x: {TOE}}}, {{name: G_x0, x: 0.0}}]")


# The non-breaking wave's run-up needs the bed's shear of a smooth wall: mDBC and its wall function
# (docs/validation/, "The walls' shear"). With the formulation's default shear (alpha's, between
# fluid and boundary particles) the film stops at R/d 0.052 with DBC (-67 %) and 0.078 with mDBC
# (-50 %); at d/dp = 40 DBC reaches 0.078 (6,821 s). With the wall function, 0.169 (+8.1 %) at
# d/dp = 20; but that is a 1,539 s run, which with the breaking one (then 544 s in CI) did not fit
# CI's 30 minutes on 2 cores. Cheaper flumes were tried: the paddle 2.5 m before the toe (1,067 s)
# brings the wave to the toe 12 % high (13.4 mm), and R/d 0.147 is -16 % for that wave's H/d;
# d/dp = 15 (699 s) lets a particle out of the tank at 6.5-7.8 s.
WALL_FUNCTION = ("solver.sph.boundary=mdbc", "solver.sph.wall_function=true")

# What CI affords (with the symplectic scheme; Verlet, below, halves it again): the time step is
# bound by the sound speed (dt = 0.2 h / c0), and the case's c0 = 10 sqrt(g d) = 17.2 m/s is 21
# times this wave's fastest water, the shoreline at up to 0.83 m/s. At 7 sqrt(g d) (12.0 m/s, 14
# times it; the bed's still water 2 % over rho0 instead of 1 %) the run takes 1.41 times fewer
# steps: R/d 0.149 (-4.6 %), 833 s on one thread beside another run; on the beach to x = 4 m 0.152
# (-2.8 %) (docs/validation/). The test's run ends at 13.5 s, 0.68 s after that 14 s run's maximum
# (12.82 s).
NON_BREAKING = WALL_FUNCTION + ("solver.sph.coef_sound=7",)

# The breaking wave with its swash held together (Monaghan's artificial pressure, docs/validation/):
# R/d 0.405 (-25.5 %) at d/dp = 20 in the d/dp-20 flume, 0.491 (-9.5 %) at d/dp = 30 (1,368 s on two
# threads); the d/dp-30 test runs on the 6 m beach of the d/dp-30 rows without the correction. At
# d/dp = 25 (1,136-1,153 s on one thread, twice the d/dp-20 run) the 4 m and 6 m beaches read 0.455
# (-16.3 %) and 0.637 (+17.3 %): neither is within 15 %. With the symplectic scheme the d/dp-30
# runs cost about twice what CI has left for the breaking wave; with Verlet (below) they fit.
TENSILE = ("solver.sph.tensile_correction=0.2",)

# The Verlet scheme at its default recoupling (every 20 steps; every 50 diverges on this flume,
# docs/sph_numerics.md). The non-breaking run with it: R/d 0.153 (-2.4 %) in 379 s on one thread
# beside another run, 32,897 steps, against 0.149 (-4.6 %) in 833 s and 34,485 steps with the
# symplectic scheme (two evaluations a step); the density deviation at most 2.55 %.
VERLET = ("solver.sph.integrator=verlet",)

# The breaking wave at d/dp = 30 with the correction and Verlet, on the beyond-CI test's 6 m beach:
# R/d 0.508 (-6.5 %) at 8.84 s, 681 s on one thread beside another run, 53,559 steps; the symplectic
# scheme read 0.583 (+7.4 %) there. On other beaches (the bed particles' phase along the slope
# changes with its length) Verlet reads 0.728 (+34.1 %) ending at 5 m, 0.656 (+20.8 %) at 7 m and
# 0.540 (-0.6 %, but a 5.3 % density deviation in one output) at 8 m, and at 4 m the tongue reached
# the end wall (3.97 m at 7.78 s; R/d at least 0.701, +29 %): a mean of at least 0.627 (+15.4 %)
# over the five. The same bore, 0.0908-0.0910 m at the toe, sends its swash up the beach at 1.3 to
# 2.1 m/s (x_s from 6.0 to 6.2 s): where a broken bore's swash stops is chaotic at this resolution.
# This test is one favourable draw. The 6 m beach stays the test's as it was chosen before any of
# these ran; docs/validation/ has the spread. It is no converged agreement either: at d/dp = 40
# (dp 0.0075 m, 3,398 s on one thread on a machine half as fast) the 6 m and 5 m beaches read 0.756
# (+39.2 %, a 5.9 % density deviation) and 0.827 (+52.3 %), the swash leaving the shoreline at
# 1.78 and 1.95 m/s (docs/validation/, "Finer: d/dp 40"). The symplectic scheme at d/dp = 30 on the
# 5 m and 7 m beaches reads 0.657 (+20.9 %) and 0.542 (-0.3 %) (3,047-3,115 s on that machine); its mean over
# four beaches is 0.568 (+4.7 %), Verlet's on the same four at least 0.648. At d/dp = 40 the symplectic
# scheme reads 0.676 (+24.5 %), 0.644 (+18.6 %) and 0.712 (+31.1 %) on the 6, 5 and 7 m beaches
# (5,104-5,130 s on one thread, 2,350 s on two): the breaking run-up rises with resolution through the measurement
# whichever the integrator.
BREAKING = TENSILE + VERLET

# The breaking row is beyond CI's 45 minutes (issue 29): .ci/run's validation tier took 3,356 s on 2
# cores with it (2026-12-22, 15911e3, where it passed in 1,773 s, the tier's longest run);
# TSUNAMICASE_BEYOND_CI=1 runs it. It is one favourable draw (BREAKING above), not a converged
# agreement, so CI's time goes to the non-breaking row.
# id: (the target in docs/validation/results.toml: H/d, the half width of the H/d window of the
# reference fit, the tolerance; overrides; marks)
RUNS = {
    "0.04": ("runup_non_breaking", flume(0.012, 4.0, 0.015, 13.5, 3.0) + NON_BREAKING + VERLET, pytest.mark.long(990)),
    "0.3": ("runup_breaking", flume(0.09, 2.0, 0.01, 10.0, 6.0) + BREAKING, pytest.mark.beyond_ci(1780)),
    "0.3-d30-tensile": ("runup_breaking", flume(0.09, 2.0, 0.01, 10.0, 6.0) + TENSILE, pytest.mark.beyond_ci(1400)),
    "0.3-d20": ("runup_breaking_d20", flume(0.09, 2.0, 0.015, 10.0, 4.0), pytest.mark.beyond_ci(550)),
}


def runup(ds) -> tuple[float, float, int]:
    """(R, x_ref, index of the maximum): the shoreline's rise over the slope (``measures.shoreline_runup``,
    the toe gauge G_x20 giving the crest's passage).

    x_ref is the lowest shoreline between the crest's passage at the toe gauge G_x20 and the
    maximum: the still water's shoreline as the wave finds it. Not x = 0: the lattice's water ends
    19.85 dp short of it (its top layer keeps dp/2 from the bed). Not x_s(0): with mDBC's wall the
    still water's edge creeps up the slope before any wave comes (measured at dp 0.015: from -0.31 m
    to -0.06 m within 2.5 s, 0.042 d of R if it were counted; with no wall shear, to +0.13 m); with
    DBC it stays (2 mm), and x_ref is x_s(0).
    """
    return shoreline_runup(ds.front_position.values, ds.elevation.sel(gauge="G_x20").values, SLOPE)


def lab_runup(data_dir, hd: float, half_width: float) -> float:
    lab = np.loadtxt(data_dir / "synolakis_1987_solitary_runup_1in19.85/Lab_runup.txt", comments="#")
    return fit_near(lab, hd, half_width)


# Measured at d/dp = 20 (dp = 0.015 m), H/d = 0.3, against the fit's 0.543 (runs of 365-660 s
# single-threaded): R/d = 0.632 (+16.4 %) with DBC and alpha = 0.01, the case's formulation; 0.243
# (-55 %) with alpha = 0.1 (the study's value); 0.670 (+23 %) with laminar + SPS and no alpha; 0.419
# (-23 %) with mDBC before its water columns were fitted to the bed, 0.388 (-28.5 %) after. The
# swash's stopping point is set by the numerical friction of a tongue one particle thick, not by the
# wave (it reaches the toe at 0.0901 m against 0.09 m): no setting here
# is within the 15 % except by tuning alpha to the measurement. Before the piston's motion
# counted in the floor particles' continuity (rates.py), R/d was 0.602 (+10.9 %): the floor at
# the paddle's foot fell to rho0 and let the stroke's water down into it (docs/validation/).
# The number is one draw from a spread: the same wave on a beach ending at 5, 6 or 7 m instead of
# 4 m (which shifts the slope's boundary particles along it, by up to 0.44 dp at the shoreline)
# runs up to 0.676, 0.556 and 0.597 (0.615 +- 0.05 over the four); at d/dp = 30, 0.679 (+25 %).
# This flume stays the test's, as it is deterministic; moving the beach's end until it passes would
# pick a draw. What the +16 % is (docs/validation/): a clump of seven particles, under DBC's wall
# pressure 1.8-2 dp over the bed, gliding up the last 2.7 m at g sin(beta). With Monaghan's
# artificial pressure (solver.sph.tensile_correction=0.2) the swash holds together and R/d is 0.405
# (-25.5 %; 0.390 and 0.431 on the 6 and 7 m beaches).
RUNUP_OUT_OF_TOLERANCE = {"0.3-d20": "breaking run-up R/d +16 % at d/dp = 20 (limit 15 %): docs/validation/"}


@pytest.mark.parametrize("run", [pytest.param(k, marks=RUNS[k][2]) for k in RUNS])
def test_runup_against_synolakis(run, data_dir, tmp_path):
    row, sets, _ = RUNS[run]
    hd, half_width, tol = target(row)["hd"], target(row)["half_width"], target(row)["tolerance"]
    code, ds = run_cached("runup_synolakis_2d.yaml", sets, str(tmp_path))
    assert code == 0
    # the run stayed physical: no particle left the tank or passed a wall at any output, the mass
    # stayed, the density stayed bounded (measured: n_outside 0 throughout, deviation at most 3.4 %
    # breaking in CI, 4.1 % at d/dp 20, 2.6 % non-breaking)
    assert int(ds.n_outside.max()) == 0
    assert int(ds.n_through_walls.max()) == 0
    assert float(ds.mass[-1]) == float(ds.mass[0])
    assert float(ds.density_deviation_max.max()) < 0.05
    R, _, i_max = runup(ds)
    # the shoreline has turned back at least 0.5 s before the run ends: the maximum is inside the run
    assert float(ds.time[-1] - ds.time[i_max]) >= 0.5
    ref = lab_runup(data_dir, hd, half_width)
    within = abs(R / D / ref - 1.0) <= tol
    # a strict expected failure for the run-up alone (the checks above must hold): once it passes,
    # this fails until RUNUP_OUT_OF_TOLERANCE is emptied
    if run in RUNUP_OUT_OF_TOLERANCE:
        assert not within, f"R/d {R / D:.3f} is now within 15 % of {ref:.3f}: drop RUNUP_OUT_OF_TOLERANCE"
        pytest.xfail(f"{RUNUP_OUT_OF_TOLERANCE[run]} (R/d {R / D:.3f} against {ref:.3f})")
    assert within, (R / D, ref)


@pytest.mark.long(60)
@pytest.mark.parametrize("wall_function", [False, True], ids=["alpha_shear", "wall_function"])
def test_mdbc_still_water_over_the_beach_stays_level(wall_function, tmp_path):
    # mDBC takes the water to dp/2 of the bed line; generation stands the water columns there
    # (generation.fit_columns_to_bed). Without it the still water sank into the lattice's gap over the
    # slope and the set-down ran along the flume. The test's flume at dp = 0.03 m, no wave, 2 s; the
    # level 2 m before the toe, measured: -0.56 to +1.43 mm fitted, down to -4.9 mm with the lattice's
    # columns (DBC on the lattice: -0.9 to +0.4 mm). The gauges on the slope itself read each
    # column's half-particle rounding (up to +-9.6 mm at dp 0.03), so the flat part is the measure.
    # With the wall function (the non-breaking run-up's wall): -0.61 to +1.42 mm, 46 s.
    sets = flume(0.012, 4.0, 0.03, 2.0, 3.0)[:-1] + ("wave=null", "solver.sph.boundary=mdbc",
                                                     "requests.elevation=[{name: G_flat, x: -8.0}]")
    if wall_function:
        sets += ("solver.sph.wall_function=true",)
    code, ds = run_cached("runup_synolakis_2d.yaml", sets, str(tmp_path))
    assert code == 0
    eta = ds.elevation.sel(gauge="G_flat").values
    assert np.all(np.isfinite(eta))
    assert np.abs(eta).max() <= 0.002, np.abs(eta).max()
    assert int(ds.n_outside.max()) == 0 and int(ds.n_through_walls.max()) == 0
    assert float(ds.mass[-1]) == float(ds.mass[0])
    assert float(ds.density_deviation_max.max()) < 0.02  # measured 1.05 %
