# The solitary wave of solitary_flat_2d (H = 0.12 m over h0 = 0.4 m) given as an initial condition
# instead of made by a paddle: surface H sech^2(k (x - xc)) and the depth-averaged velocity
# c eta / (h0 + eta) of the paddle's own theory (tsunamicase.waves.SolitaryProfile), with the
# vertical velocity from continuity. A scene that needs a wave at a structure can start it there
# instead of simulating the flume that makes it. Gauges 1, 2 and 3 m ahead of the crest, as the
# paddle case's are from the paddle; the same resolution and formulation (h0/dp = 20,
# h = 1.2 sqrt(2) dp, mDBC). The crest starts 3.5 m from the tank's start: the wave's effective
# length, 2 (3.8 + H/h0)/k = 6.9 m, is whole. Verified in tests/verification/test_sph_initial_wave.py.
schema_version: 1
name: solitary_initial_2d
description: Solitary wave in constant depth, given at t = 0
dimension: 2
resolution: {dp: 0.02}
time: {end: 1.7, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [10.0, 0.8]}}
water:
  - still: {level: 0.4, solitary: {height: 0.12, crest_x: 3.5}}
requests:
  elevation:
    - {name: G1, x: 4.5}
    - {name: G2, x: 5.5}
    - {name: G3, x: 6.5}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, coef_h: 1.2, boundary: mdbc}
