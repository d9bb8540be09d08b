# A regular wave in a short flat 2-D flume (OpenFOAM wave-inlet test,
# tests/verification/test_openfoam_wave_inlet.py):
# h = 0.32 m, T = 1.3 s (L = 2.0 m, kh = 1.0), H = 0.1 m (H/L = 0.05, Ursell 12: StokesII at the inlet).
# The OpenFOAM domain starts at the paddle's rest position x0 = 0 (the inlet); the tank behind it is
# room for the SPH paddle's backward swing. At dp = 0.04 m: 150 x 13 = 1,950 cells (8 in the depth,
# 2.5 per wave height, 50 per wavelength). The far wall reflects: the gauge G1 (0.5 m from the inlet)
# sees the incident wave alone until about 7.3 s (the reflection travels 11.5 m at c = 1.55 m/s).
schema_version: 1
name: openfoam_wave_flume
dimension: 2
resolution: {dp: 0.04}
time: {end: 7.5, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-0.2, 0.0], max: [6.0, 0.52]}}
water:
  - still: {level: 0.32}
wave:
  regular_piston: {height: 0.1, period: 1.3, depth: 0.32, x0: 0.0, ramp: 1.0}
requests:
  elevation:
    - {name: G1, x: 0.5}
    - {name: G2, x: 1.5}
