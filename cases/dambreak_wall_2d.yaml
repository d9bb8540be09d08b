# Zhou et al. (1999) / Buchner (2002) dam break against a vertical wall: column H = 0.6 m,
# width 2H = 1.2 m, tank 5.366H = 3.22 m long. Wall pressure probes P1 (z = 0.16 m) and
# P2 (z = 0.584 m) on the far wall, as in ../shared/data/buchner_2002_dambreak_wall_pressure.
# CI: --set resolution.dp=0.02 (H/dp = 30); default H/dp = 60.
# Boundary: mdbc (ghost-node wall density). Classic DBC leaves the wall particles compressed after
# the impact and the fluid next to them reads far too low (docs/validation/: P1 impulse -58 % with
# DBC, -40 % with mDBC at H/dp = 60); --set solver.sph.boundary=dbc for the classic model.
schema_version: 1
name: dambreak_wall_2d
description: Dam break impact on the far wall (Buchner 2002)
dimension: 2
resolution: {dp: 0.01}
time: {end: 2.0, output_interval: 0.0025}
fluid: {density: 1000.0, gravity: 9.81}
# The tank is 2 m high: its roof is open and the run-up jet on the far wall rises above 1 m (with a
# 1 m tank a splash particle flew over the wall and fell outside it).
domain: {tank: {min: [0.0, 0.0], max: [3.22, 2.0]}}
water:
  - block: {min: [0.0, 0.0], max: [1.2, 0.6]}
requests:
  pressure:
    # each also read as a 9 mm sensor (docs/sph.md, "Sensors"): sensor_pressure is what compares with
    # the experiment; Buchner's sampling rate is not in our sources, 1 kHz is Kleefsman's
    - {name: P1, at: [3.22, 0.16], sensor: {diameter: 0.009, rate: 1000}}
    - {name: P2, at: [3.22, 0.584], sensor: {diameter: 0.009, rate: 1000}}
  force:
    - {structure: tank, faces: [xmax]}
  front: {axis: x}
# filtered peaks and arrivals (compare, bench, sweep) after a 20 Hz zero-phase low-pass, declared here
filter: {lowpass_hz: 20.0}
# Particle shifting (docs/sph.md): keeps the sheet running up the wall evenly spaced; measured in
# docs/validation/dam_breaks.md, it takes the P1 impulse from -47 % to -32 % of Buchner's at H/dp 30 and
# from -39 % to -22 % at H/dp 60; -4 % at H/dp 120 (--set solver.sph.shifting=null for the run without it).
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, boundary: mdbc, shifting: {}}
