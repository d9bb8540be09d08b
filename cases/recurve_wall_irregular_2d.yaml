# Irregular storm sea on the recurve seawall, 2-D, prototype scale: THESIS_FACTS case 6, the
# irregular-sea variant of recurve_wall_2d.yaml (same section, probes and gauges; see that file's
# header for the geometry, which beyond THESIS_FACTS is our plausible choice).
#
# Waves: JONSWAP sea from the thesis' SWAN run, Hm0 = 4.62 m, Tp = 9.1 s (gamma 3.3, our choice; the
#   facts give no gamma), about 1000 s of paddle motion (duration 1000 s), seed 0, 256 components,
#   5 s ramp-up. The paddle works in 6.5 m of water 45 m from the toe; the generated record swings
#   from -5.94 m to +6.19 m about x0 (stroke 12.1 m, peak velocity 4.4 m/s), so the tank starts
#   at x = -59 m (room for the backward swing with the paddle 45 m or 50 m from the toe:
#   --set wave.irregular_piston.x0=-50; 75 m: also --set domain.tank.min.0=-84
#   --set bathymetry.profile.0=[-84,0.0]). Another sea state: --set wave.irregular_piston.seed=1.
#   The thesis found lower pressures with this sea than with the regular H = 4.5 m waves.
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.25 --set time.end=0.1 (~5k fluid particles).
#   Full resolution (the thesis): dp = 0.025 m (~477k fluid particles), time.end = 1000 s.
schema_version: 1
name: recurve_wall_irregular_2d
description: Irregular storm sea on a recurve seawall (Anchorsholme, thesis case 6)
dimension: 2
resolution: {dp: 0.025}
time: {end: 1000.0, output_interval: 0.02}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-59.0, 0.0], max: [25.4, 16.0]}}
bathymetry:
  profile: [[-59.0, 0.0], [-13.2, 0.0], [0.0, 2.0], [25.4, 2.0]]
water:
  - still: {level: 6.5}
wave:
  irregular_piston: {hm0: 4.62, tp: 9.1, gamma: 3.3, depth: 6.5, duration: 1000.0, seed: 0,
                     n_components: 256, ramp: 5.0, x0: -45.0, stroke_limit: 13.0}
structures:
  - name: seawall
    profile:
      points: [[0.0, 2.0], [0.0, 2.6], [3.0, 3.8], [3.0, 4.3], [4.2, 4.3], [4.2, 4.8], [5.4, 4.8], [5.4, 5.3],
               [6.6, 5.3], [6.6, 5.8], [7.8, 5.8], [10.8, 6.0], [10.83, 6.3], [10.92, 6.65], [11.06, 7.0],
               [11.18, 7.4], [11.24, 7.8], [11.24, 8.2], [11.19, 8.55], [11.09, 8.85], [10.94, 9.1],
               [10.74, 9.3], [10.53, 9.44], [10.33, 9.52], [10.18, 9.55], [10.18, 9.65], [10.28, 9.76],
               [10.48, 9.8], [11.7, 9.8], [11.7, 9.29], [25.4, 9.29]]
      faces:
        toe: [0, 1]
        apron: [1, 2]
        terraces: [2, 10]
        berm: [10, 11]
        recurve: [11, 24]
        bullnose: [20, 24]
        crest: [24, 28]
        promenade: [29, 30]
requests:
  pressure:
    - {name: P1, at: [10.815, 6.15]}
    - {name: P2, at: [10.875, 6.475]}
    - {name: P3, at: [10.99, 6.825]}
    - {name: P4, at: [11.12, 7.2]}
    - {name: P5, at: [11.21, 7.6]}
    - {name: P6, at: [11.24, 8.0]}
    - {name: P7, at: [11.215, 8.375]}
    - {name: P8, at: [11.14, 8.7]}
    - {name: P9, at: [11.015, 8.975]}
    - {name: P10, at: [10.84, 9.2]}
    - {name: P11, at: [10.635, 9.37]}
    - {name: P12, at: [10.43, 9.48]}
    - {name: P13, at: [10.255, 9.535]}
    - panel: {structure: seawall, face: recurve}
  elevation:
    - {name: G_paddle, x: -40.0}
    - {name: G_mid, x: -25.0}
    - {name: G_slope_toe, x: -13.2}
    - {name: G_slope, x: -6.0}
    - {name: G_toe, x: -1.0}
  velocity:
    - {name: V_toe, at: [-1.0, 4.0]}
solver:
  # coef_h 1.2: with h = 1.0 sqrt(2) dp (25 neighbours) 2-D waves lose ~13 % of their height per metre
  # whatever dp (cases/solitary_flat_2d.yaml, docs/validation/)
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, coef_h: 1.2}
