# A tank at rest: water 0.4 m deep in a 0.8 m wide tank. After settling the bottom
# pressure must be rho g H within 2 % and the water must stay still (tests/verification).
# coef_sound 20 (c0 = 20 sqrt(g H), DualSPHysics' usual CoefSound): the weakly compressible
# column's pressure gradient exceeds rho0 g by the kernel's lattice quadrature (0.8 % at
# h = sqrt(2) dp) plus a compressibility term that scales as g H / c0^2 (about 2 % at
# coef_sound 10, a quarter of that at 20). Bottom probe against rho g (H - z): +2.7 % with
# coef_sound 10, +1.0 % with 20 (docs/validation/).
schema_version: 1
name: hydrostatic_2d
description: Still water in a closed tank (hydrostatic verification)
dimension: 2
resolution: {dp: 0.02}
time: {end: 10.0, output_interval: 0.05}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0], max: [0.8, 0.6]}}
water:
  - still: {level: 0.4}
requests:
  pressure:
    - {name: bottom, at: [0.4, 0.0]}
    - {name: mid, at: [0.4, 0.2]}
  elevation:
    - {name: G1, x: 0.4}
solver:
  sph: {viscosity: {artificial: 0.1}, density_diffusion: 0.1, coef_sound: 20}
