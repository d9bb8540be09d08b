# SPHERIC Test 2 (Kleefsman et al. 2005): dam break with a box, tank 3.22 x 1 x 1 m.
# Coordinates as in the SPHERIC description: the box-side wall at x = 0, the reservoir
# (1.228 m long, 0.55 m deep) at the far end x = 1.992..3.22 m. The box (0.161 x 0.403 x 0.161 m)
# has its front face (facing the reservoir, +x) at x = 0.8245 m, spanning y = 0.2985..0.7015 m.
# The flow runs towards -x, so the face the bore hits is the box's 'back' face (normal +x);
# P1-P4 sit on it at z = 0.021/0.061/0.101/0.141 m, y = 0.5 (P1-P4 in the experiment are on
# the face centreline); P5-P8 on the top face.
# Gauges: x = 0.496 (H3 in the file, lee of the box), 0.992 (H2), 1.488 (H1), 2.638 (H4, in the
# reservoir), all at y = 0.5; the file's H1/H3 labels are swapped relative to the coordinate list
# (see the caution in ../shared/data/kleefsman_2005_spheric_test2/PROVENANCE.txt): the wetting
# order says file column H1 is the gauge nearest the reservoir, x = 1.488 m. We name the gauges
# by the file's columns.
# Resolution: L/10 (dp = 0.016) is the study's; docs/validation/ documents it to 1.2 s (--set
# time.end=1.2: 347,648 particles, 7,763 steps, 1.5 h of the last 0.5 s on 2 threads, 4 h in all)
# and dp = 0.025 to 1.2 s. CI (tests/verification/test_sph_kleefsman.py): dp = 0.05, time.end = 0.6.
# Boundary: DBC. Its compressed face particles depress the fluid pressure next to the face after
# the impact (0.6-1.2 s means 28-74 % low at dp = 0.025, 25-77 % at L/10). --set solver.sph.boundary=mdbc reads P1/P2
# within 10 % at dp = 0.04 but lets 1.7 % of the mass through the walls by 1.2 s (docs/validation/);
# adding --set solver.sph.mdbc_own_pressure=true reads the same pressures and lets 1.0 % through.
schema_version: 1
name: kleefsman_3d
description: SPHERIC Test 2, dam break with a box
dimension: 3
resolution: {dp: 0.016}
time: {end: 2.0, output_interval: 0.005}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0, 0.0], max: [3.22, 1.0, 1.0]}}
water:
  - block: {min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}
structures:
  - name: box
    box: {center: [0.744, 0.5, 0.0], size: [0.161, 0.403, 0.161]}
requests:
  pressure:
    - {name: P1, at: [0.8245, 0.5, 0.021]}
    - {name: P2, at: [0.8245, 0.5, 0.061]}
    - {name: P3, at: [0.8245, 0.5, 0.101]}
    - {name: P4, at: [0.8245, 0.5, 0.141]}
    - {name: P5, at: [0.7845, 0.5, 0.161]}
    - {name: P6, at: [0.7445, 0.5, 0.161]}
    - {name: P7, at: [0.7045, 0.5, 0.161]}
    - {name: P8, at: [0.6645, 0.5, 0.161]}
  elevation:
    - {name: H3, x: 0.496, y: 0.5}
    - {name: H2, x: 0.992, y: 0.5}
    - {name: H1, x: 1.488, y: 0.5}
    - {name: H4, x: 2.638, y: 0.5}
# filtered peaks and arrivals (compare, bench, sweep) after a 20 Hz zero-phase low-pass, declared here
filter: {lowpass_hz: 20.0}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1}
