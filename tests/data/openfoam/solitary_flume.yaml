# A solitary wave in constant depth (OpenFOAM solitary inlet test,
# tests/verification/test_openfoam_wave_inlet.py):
# h0 = 0.4 m, H = 0.12 m (H/h0 = 0.3), Goring's paddle at x0 = 0.1 m (cases/solitary_flat_2d.yaml's wave,
# a shorter tank). The OpenFOAM domain starts at x0 (the inlet, where the paddle's velocity is imposed);
# at dp = 0.04 m: 110 x 20 = 2,200 cells. Gauges 1, 2 and 3 m from the inlet.
schema_version: 1
name: openfoam_solitary_flume
dimension: 2
resolution: {dp: 0.04}
time: {end: 3.2, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-0.7, 0.0], max: [4.5, 0.8]}}
water:
  - still: {level: 0.4}
wave:
  solitary_piston: {height: 0.12, depth: 0.4, x0: 0.1, stroke_limit: 0.8}
requests:
  elevation:
    - {name: G1, x: 1.1}
    - {name: G2, x: 2.1}
    - {name: G3, x: 3.1}
