# A solitary wave made by a piston paddle (Goring 1978) travelling over constant depth
# h0 = 0.4 m (verification of wave generation and propagation). Gauges 1, 2 and 3 m from the
# paddle's rest position. Celerity theory sqrt(g (h0 + H)). H/h0 = 0.3 here; the verification test
# (tests/verification/test_sph_waves.py) runs H/h0 = 0.1 too:
#   --set wave.solitary_piston.height=0.04 --set time.end=4.6 (a longer wave: its crest passes the
#   paddle later).
# Resolution: dp = 0.02 m (h0/dp = 20) with h = 1.2 sqrt(2) dp is the CI and verification setting.
# The smoothing length matters more than dp here: with h = 1.0 sqrt(2) dp (about 25 neighbours) the
# crest loses 8 % of its height in the first 2 m at h0/dp = 20, and a regular wave loses about 13 %
# per metre at h0/dp = 20 and 40 alike (too few neighbours: spurious vorticity damps the wave, as
# Colagrossi et al. 2013 found for gravity waves); with coef_h = 1.2 (about 36 neighbours) the
# H/h0 = 0.3 crest no longer decays (+0.2 / +0.9 / -1.6 % at 1, 2, 3 m) and the regular wave is
# within 4 % at 1 m and 7 % at 2 m (docs/validation/). mDBC: chosen when, with DBC, one fluid
# particle was squeezed under the floor surface at the paddle's foot during the stroke (by 1e-4 m,
# never past the boundary particles). That came from the floor particles' continuity ignoring the
# piston (rates.py, fixed since); the verification numbers are mDBC's.
# The tank is 6 m: the wave's leading tail (eta > 1 % H, 2.5 m ahead of the crest at H/h0 = 0.3)
# reaches the end wall only after the crest has passed the last gauge.
schema_version: 1
name: solitary_flat_2d
description: Solitary wave in constant depth
dimension: 2
resolution: {dp: 0.02}
time: {end: 3.6, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [6.0, 0.8]}}
water:
  - still: {level: 0.4}
wave:
  solitary_piston: {height: 0.12, depth: 0.4, x0: 0.1, stroke_limit: 0.8}
requests:
  elevation:
    - {name: G1, x: 1.1}
    - {name: G2, x: 2.1}
    - {name: G3, x: 3.1}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, coef_h: 1.2, boundary: mdbc}
