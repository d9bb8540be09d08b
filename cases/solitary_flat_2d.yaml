# A solitary wave made by a piston paddle (Goring 1978) travelling over constant depth
# h0 = 0.4 m (verification of wave generation and propagation). Gauges 2, 4 and 6 m from
# the paddle. The crest passes the paddle's mid-stroke at about 1.5 s; celerity theory
# sqrt(g (h0 + H)). H/h0 = 0.3 here; the test runs 0.1 too (--set wave.solitary_piston.height=0.04).
# CI resolution dp = 0.02 m (h0/dp = 20); study resolution dp = 0.01 m.
schema_version: 1
name: solitary_flat_2d
description: Solitary wave in constant depth
dimension: 2
resolution: {dp: 0.02}
time: {end: 4.5, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [9.0, 0.8]}}
water:
  - still: {level: 0.4}
wave:
  solitary_piston: {height: 0.12, depth: 0.4, x0: 0.1, stroke_limit: 0.8}
requests:
  elevation:
    - {name: G1, x: 2.1}
    - {name: G2, x: 4.1}
    - {name: G3, x: 6.1}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1}
