# Martin & Moyce (1952) collapse of a water column, n^2 = 2 (height 2a, width a), a = 0.2 m.
# Compared with ../shared/data/martin_moyce_1952_surge_front in tests/verification.
# CI: --set resolution.dp=0.01 (a/dp = 20); default a/dp = 40; finer: 0.0025 (a/dp = 80).
schema_version: 1
name: dambreak_2d
description: Martin & Moyce dam break, surge front on a dry bed
dimension: 2
resolution: {dp: 0.005}
time: {end: 0.4, output_interval: 0.005}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [1.6, 0.6]}}
water:
  - block: {min: [0.0, 0.0], max: [0.2, 0.4]}
requests:
  front: {axis: x}
solver:
  sph: {kernel: wendland, integrator: symplectic, cfl: 0.2, coef_sound: 10, coef_h: 1.0,
        viscosity: {artificial: 0.01}, density_diffusion: 0.1}
# the surge front beside the experiments: `tsunamicase compare runs/dambreak_2d` (data/references/)
references:
  - {file: ../data/references/martin_moyce_1952_n2_a2.25in.csv, kind: front_position, label: Martin & Moyce 1952,
     time_scale: 0.100964, value_scale: 0.2}
  - {file: ../data/references/koshizuka_oka_1996_exp.csv, kind: front_position, label: Koshizuka & Oka 1996,
     time_scale: 0.100964, value_scale: 0.2}
