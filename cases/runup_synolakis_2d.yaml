# Solitary-wave run-up on a 1:19.85 plane beach (Synolakis 1987, JFM 185:523; NTHMP benchmark 4).
# Source: ../shared/data/synolakis_1987_solitary_runup_1in19.85/ (PROVENANCE.txt; Lab_runup.txt: 77
# measured R/d, breaking for H/d > 0.045; profile_*.txt: free-surface snapshots). Not a case of
# the thesis (THESIS_FACTS has no run-up case); it verifies the shoaling and run-up that make the
# bores of THESIS_FACTS cases 2 and 3.
#
# Geometry (Synolakis' set-up, x measured here onshore from the initial shoreline, i.e. minus his x):
#   still-water depth d = 0.3 m (his H/d = 0.0185 runs had d ~ 30 cm; the H/d = 0.3 ones ~ 15 cm:
#   R/d depends on H/d only, Froude scaling); flat bed z = 0, beach toe at x = -X0 = -19.85 d =
#   -5.955 m, shoreline at x = 0 (z = d = 0.3), the beach runs on to x = 5 m (z = 0.5519 m, above the
#   largest run-up R/d ~ 0.55 of H/d = 0.3). The piston paddle (Goring 1978) rests at x0 = -14 m,
#   8.045 m before the toe: the solitary wave's half length to eta = 0.05 H (Synolakis' L =
#   arccosh(sqrt 20) / sqrt(3H/4d) d = 5.5 m at H/d = 0.0185, 1.2 m at 0.3) lies between the paddle
#   and the toe when the crest leaves the paddle, so the wave is fully formed before it shoals.
#   Gauges by Synolakis' x/d: G_off (paddle side of the flat), G_x20 (the toe), G_x10, G_x5, G_x2,
#   G_x0 (the initial shoreline; it reads the run-up depth over the beach there).
# Waves: H/d = 0.0185 (non-breaking, H = 5.55 mm, stroke 0.094 m) by default;
#   breaking H/d = 0.3: --set wave.solitary_piston.height=0.09 (stroke 0.379 m).
#
# Run-up (not an elevation gauge): requests.front {axis: x} reports front_position x_s(t), the
#   largest x of the fluid particles within 2 dp of the bed, i.e. the shoreline. The maximum run-up
#   is the shoreline's rise along the slope, R = (max_t x_s - x_ref) / 19.85, from the still water's
#   shoreline x_ref as the wave finds it (the lowest x_s between the crest's passage at the toe and
#   the maximum; tests/verification/test_sph_runup.py, runup). Not from x = 0: the lattice's water
#   keeps dp/2 from the bed, so its top layer, at d - dp/2, ends where the bed is at d - dp (x_s(0)
#   ~ -19.85 dp). Not from x_s(0) either: with mdbc the still water's edge creeps up the slope
#   before the wave comes (0.25 m at dp 0.015); with dbc it stays. Compare R/d with Lab_runup.txt.
#   The bed's shear decides where the thin swash stops: the non-breaking wave needs mDBC with the
#   smooth-wall law of the wall, --set solver.sph.boundary=mdbc --set solver.sph.wall_function=true
#   (R/d within 8 % at d/dp 20; the default DBC with alpha's shear at the wall: -67 %; CI's test adds
#   --set solver.sph.coef_sound=7 --set solver.sph.integrator=verlet, 2.2 times faster, R/d -2.4 %);
#   the breaking wave overshoots with it (docs/validation/). The breaking wave's CI test: d/dp 30
#   (dp 0.01), --set solver.sph.tensile_correction=0.2 --set solver.sph.integrator=verlet, R/d -6.5 %
#   on its beach, one draw from about +-20 % over beach lengths; at d/dp 40 the same run overshoots
#   by 39-52 %, and 19-31 % with the symplectic scheme (docs/validation/: no converged agreement).
#   The bed's boundary particles follow the slope (a lattice staircase of dp steps every 19.85 dp
#   held the swash on its treads and gave R/d = 0.20 instead of ~0.55 at H/d = 0.3).
#
# Settings:
#   CI (smoke test, tests/regression/test_study_cases.py): --set resolution.dp=0.05 --set time.end=0.1
#     (d/dp = 6, ~1.3k fluid particles; seconds).
#   Verification / full resolution (our choice; the thesis has no run-up study): dp = 0.005 m
#     (d/60, 132,270 fluid particles), time.end = 25 s (maximum run-up near t ~ 17-18 s for
#     H/d = 0.0185, ~11 s for H/d = 0.3). The non-breaking wave is only ~1 dp high at dp = 0.005:
#     H/d = 0.0185 needs dp <= 0.0025 (~540k particles) to carry H over several particles.
schema_version: 1
name: runup_synolakis_2d
description: Solitary wave run-up on a 1:19.85 beach (Synolakis 1987)
dimension: 2
resolution: {dp: 0.005}
time: {end: 25.0, output_interval: 0.02}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-14.3, 0.0], max: [5.0, 0.8]}}
bathymetry:
  profile: [[-14.3, 0.0], [-5.955, 0.0], [5.0, 0.551889]]
water:
  - still: {level: 0.3}
wave:
  solitary_piston: {height: 0.00555, depth: 0.3, x0: -14.0, stroke_limit: 0.5}
requests:
  elevation:
    - {name: G_off, x: -11.0}
    - {name: G_x20, x: -5.955}
    - {name: G_x10, x: -3.0}
    - {name: G_x5, x: -1.5}
    - {name: G_x2, x: -0.6}
    - {name: G_x0, x: 0.0}
  front: {axis: x}
solver:
  # coef_h 1.2: with h = 1.0 sqrt(2) dp (25 neighbours) 2-D waves lose ~13 % of their height per metre
  # whatever dp (cases/solitary_flat_2d.yaml, docs/validation/)
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, coef_h: 1.2}
