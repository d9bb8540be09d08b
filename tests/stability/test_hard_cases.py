"""Hard cases stay stable: each coarse enough for the fast tier, each asserting the invariants of
``tests/helpers/stability.py`` with bounds set from measurement (the numbers in ``HARD``), each shown
to fail on a deliberately broken solver (``test_breakage_breaks_the_check``, validation tier).

The cases (dp coarse, times cut so that the hard moment happens inside the run), and the breakage
that must fail each one (measured: what it broke):

* ``box_3d``: a 3-D dam break into Kleefsman's sharp-cornered box, the water started 0.4 m from it.
  Broken by one boundary layer in place of four: 30 particles leave the tank, the mass drops 6.5 kg;
* ``corner_2d``: a 2-D dam break into the corner between the floor and a 0.15 m step. Broken by
  neither density diffusion nor viscosity: |rho/rho0 - 1| 0.204, over 0.15 (at dp 0.01 the density
  guard stopped it at 0.38 s, -0.302 in the sheet thrown off the step);
* ``breaking_dry_beach``: a solitary wave H/h0 0.5 breaking on Synolakis' 1:19.85 beach and running
  up it dry as a thin film, from a piston at the stroke speed that wave needs (0.7 m/s). Broken by a
  sound speed of 2 sqrt(g h): the guard stops it at 0.8 s, a particle through the paddle;
* ``bullnose_jet``: a bore 8 m high up the terraces of the Anchorsholme recurve wall, thrown back by
  its bullnose. Broken by a Courant number of 1 (0.2 by default): the density guard stops it at step 810 (with
  the density diffusion fourtakas_pair: |rho/rho0 - 1| 0.179, over the bound).

The measured values are in each entry's comment (this 2-core machine, one thread, the kernels
compiled, the default density diffusion; the bounds about 1.5 times the measured density deviation,
the energy excess under 0.01 against 0.0028 at most). The FE's hard cases are in test_fem_hard_cases.py.
"""
from __future__ import annotations

import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.stability import Bounds, broken

KLEEFSMAN_NEAR = ("resolution.dp=0.06", "time.end=0.5", "time.output_interval=0.01",
                  "domain.tank.min=[0.4, 0.2, 0.0]", "domain.tank.max=[1.8, 0.8, 0.7]",
                  "water=[{block: {min: [1.2, 0.2, 0.0], max: [1.8, 0.8, 0.55]}}]",
                  "requests.elevation=[]")
CORNER = ("resolution.dp=0.015", "time.end=0.8", "time.output_interval=0.01", "domain.tank.max=[1.6, 1.5]",
          "structures=[{name: step, box: {center: [1.0, 0.0], size: [0.2, 0.15]}}]")
D = 0.3
TOE = -19.85 * D
BREAKING = ("resolution.dp=0.04", "time.end=5.0", "time.output_interval=0.02",
            "wave.solitary_piston.height=0.15", f"wave.solitary_piston.x0={TOE - 1.5}",
            f"domain.tank.min=[{TOE - 1.6}, 0.0]", "domain.tank.max=[5.0, 0.8]",
            f"bathymetry.profile=[[{TOE - 1.6}, 0.0], [{TOE}, 0.0], [5.0, {D + 5.0 / 19.85}]]",
            f"requests.elevation=[{{name: G_toe, x: {TOE}}}]")
BULLNOSE = ("resolution.dp=0.2", "time.end=3.0", "time.output_interval=0.02", "wave=null",
            "domain.tank.min=[-9.0, 0.0]", "bathymetry.profile=[[-9.0, 0.0], [0.0, 2.0], [25.4, 2.0]]",
            "water=[{block: {min: [-8.8, 0.0], max: [-1.0, 8.0]}}]",
            "requests.elevation=[]", "requests.velocity=[]")

# id: (case file, --set overrides, bounds, (breakage name, its --set overrides))
HARD = {
    # measured: 7,122 particles (900 fluid), 742 steps, 21 s; |rho/rho0 - 1| 0.070 at the impact,
    # energy excess 0.0028, dt down to 0.55 of the first
    "box_3d": ("kleefsman_3d.yaml", KLEEFSMAN_NEAR, Bounds(density=0.11, energy=0.01, height=0.55),
               ("no boundary layers to hold the water", ("solver.sph.boundary_layers=1",))),
    # measured: 1,350 particles (351 fluid), 4,163 steps, 4 s; 0.104, 0.0017, 0.60
    "corner_2d": ("dambreak_2d.yaml", CORNER, Bounds(density=0.15, energy=0.01, height=0.4),
                  ("no density diffusion, no viscosity",
                   ("solver.sph.density_diffusion=null", "solver.sph.viscosity.artificial=null"))),
    # measured: 2,115 particles (683 fluid), 6,764 steps, 13 s; 0.025, 0.0005 (the paddle's work
    # 304 J/m), 0.87
    "breaking_dry_beach": ("runup_synolakis_2d.yaml", BREAKING, Bounds(density=0.045, energy=0.01, height=D),
                           ("a sound speed of 2 sqrt(g h)", ("solver.sph.coef_sound=2",))),
    # measured: 2,704 particles (1,361 fluid), 4,623 steps, 14 s; 0.063, 0.0004, 0.62
    "bullnose_jet": ("recurve_wall_2d.yaml", BULLNOSE, Bounds(density=0.095, energy=0.01, height=8.0),
                     ("Courant number 1", ("solver.sph.cfl=1.0",))),
}


@pytest.mark.heavy(25)
@pytest.mark.parametrize("name", list(HARD))
def test_hard_case_keeps_its_invariants(name, tmp_path):
    case, sets, bounds, _ = HARD[name]
    _, ds = run_cached(case, sets, str(tmp_path))
    assert broken(ds, bounds) == []


@pytest.mark.validation
@pytest.mark.parametrize("name", list(HARD))
def test_breakage_breaks_the_check(name, tmp_path):
    case, sets, bounds, (why, breakage) = HARD[name]
    _, ds = run_cached(case, sets + breakage, str(tmp_path))
    assert broken(ds, bounds), f"{name} with {why} kept every invariant"
