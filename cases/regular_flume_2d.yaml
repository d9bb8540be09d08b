# Regular waves in a short wave flume whose far end absorbs them: a piston paddle, two gauges a
# quarter wavelength apart (the incident and reflected waves split from them, Goda & Suzuki 1976:
# tsunamicase.wave_records.incident_reflected) and a damping zone over the last 1.6 wavelengths
# (solver.sph.damping; plugins/sph/damping.py: the velocity reduced by 1 - dt beta s^2 each step,
# Altomare et al. 2017, as DualSPHysics' damping zones).
#
# Waves: H = 0.03 m, T = 1.0 s in 0.2 m of water (linear theory: k = 5.18 rad m-1, L = 1.21 m,
#   kh = 1.04, H/L = 0.025); the Biesel piston transfer gives the stroke; a two-period ramp.
# Gauges: G1 1.0 m from the tank start (0.9 m from the paddle, past its evanescent modes), G2 0.3 m
#   further (k dx = 1.55, close to the best pi/2).
# Damping: from x = 2.2 m (the strength ramps as s^2 from nothing) to the end wall at 4.2 m.
# The stability suite (tests/stability/test_absorbing_flume.py) runs it at dp = 0.04 m for 100 periods.
schema_version: 1
name: regular_flume_2d
description: Regular waves in a flume with an absorbing end
dimension: 2
resolution: {dp: 0.01}
time: {end: 20.0, output_interval: 0.02}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [4.2, 0.4]}}
water:
  - still: {level: 0.2}
wave:
  regular_piston: {height: 0.03, period: 1.0, depth: 0.2, x0: 0.1, ramp: 2.0, stroke_limit: 0.3}
requests:
  elevation:
    - {name: G1, x: 1.0}
    - {name: G2, x: 1.3}
solver:
  # coef_h 1.2: with h = 1.0 sqrt(2) dp 2-D waves lose ~13 % of their height per metre (solitary_flat_2d.yaml);
  # fourtakas_pair: the density diffusion that keeps still water's level (kernels/diffusion.py; with the
  # default fourtakas the level at G1 rose 5.3 mm in 20 s at dp = 0.04 m, with fourtakas_pair 2.8 mm, all
  # of it in the first 8 s)
  sph:
    viscosity: {artificial: 0.01}
    density_diffusion: {kind: fourtakas_pair, delta: 0.1}
    coef_h: 1.2
    damping:
      - {start: [2.2, 0.0], end: [4.2, 0.0], strength: 10.0}
