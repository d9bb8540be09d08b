# Storm waves on a recurve seawall, 2-D, prototype scale: THESIS_FACTS case 6 (the 1930s concrete
# recurve wall at Anchorsholme, UK), regular waves. Irregular sea: recurve_wall_irregular_2d.yaml.
#
# Geometry. From THESIS_FACTS: the section's elements in order (toe, sloping apron, four terraces, a
#   mild berm, the S-shaped recurve, the promenade about 13.7 m long and 0.51 m below the top);
#   water level about 4.5 m with the terraces inundated; a 1:6.6 slope joining the structure to
#   the sea bed; the paddle 45 m (default), 50 or 75 m from the toe. Every dimension beyond those
#   is OUR plausible choice (the thesis' drawing is not in the facts):
#   - x = 0 at the structure's toe, x < 0 seaward; z = 0 at the flat sea bed (the tank floor).
#   - The toe stands 2.0 m above the sea bed; the 1:6.6 slope runs from x = -13.2 m (z = 0) to the
#     toe (0, 2.0). The water level is 4.5 m above the toe: still water z = 6.5 m, so the paddle
#     works in 6.5 m of water (4.5 m over the sea bed would be too shallow: H = 4.5 m, T = 7 s
#     exceeds Miche's limit 3.5 m there). With the paddle 45 m from the toe the water area is
#     298 m2 (~477k particles at dp = 0.025 m), close to the thesis' 502,083 particles x 98 % water
#     = 492k.
#   - Section (the profile polyline, the solid behind/below it), points as indexed in 'faces':
#       0-1   toe: vertical, 0.6 m (z 2.0-2.6)
#       1-2   sloping apron 1:2.5, 3 m long (to z 3.8)
#       2-10  four terraces: 0.5 m risers, 1.2 m treads (z 4.3, 4.8, 5.3, 5.8; all under water)
#       10-11 mild berm 1:15, 3 m long (x 7.8-10.8, z 5.8-6.0)
#       11-24 the S-shaped recurve, 3.55 m high: leaning back (convex) from the berm, vertical at
#             z 7.8-8.2, then curving seaward (concave) into a bullnose overhanging 1.06 m; the
#             segments 20-24 face downwards (the bullnose underside of the damage criterion)
#       24-28 bullnose lip and crest, top at z = 9.8 m (3.3 m above still water), 1.2 m wide
#       28-30 0.51 m step down to the promenade (z = 9.29 m), 13.7 m long to the tank end (x = 25.4)
# Probes: P1-P13 up the recurve face, at the midpoints of its 13 segments (ON the profile's surface:
#   the scene snaps their normals to the face; see the note on snapping in docs/cases.md), P1 at the
#   berm, P13 under the bullnose lip; a panel every dp on the recurve face; gauges seaward of the
#   toe; a velocity probe 1 m in front of the toe. No requests.force: on a multi-segment face the
#   scene's force is the scalar sum of p * ds (not a resultant); horizontal and vertical loads are
#   sums of p * ds * n from the panel's probe_normal and probe_tributary.
# Waves: regular piston waves H = 4.5 m, T = 7 s (Biesel transfer; stroke 5.65 m, the paddle swings
#   2.83 m either side of x0; Galvin's H/S = kh gives 0.80); ramp-up 2 periods.
#   T = 10 s variant: --set wave.regular_piston.period=10 (stroke 8.43 m).
#   Paddle 50 m / 75 m from the toe: --set wave.regular_piston.x0=-50 (the tank starts at -56 m, room
#     for the backward swing of either period), or
#     --set wave.regular_piston.x0=-75 --set domain.tank.min.0=-81 --set bathymetry.profile.0=[-81,0.0]
#   (validate checks the forward swing against the tank end only: keep x0 - stroke/2 - 4 dp inside
#   the tank start yourself; the backward swing is not checked).
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.25 --set time.end=0.1 (~5k fluid particles; the toe and
#     lip details are below that spacing).
#   Full resolution (the thesis): dp = 0.025 m (476,768 fluid + 15,921 boundary particles here; the
#     thesis 502,083), time.end = 60 s (the thesis ran 30 s to 100 s of physical time).
#   OpenFOAM (coarse): --only openfoam --set resolution.dp=0.25 --set time.end=40 (14,856 cells of
#     0.25 m, stepped orthogonal mesh of the profile; the mesh starts at x0 = -45 m, where the v1912 wave
#     inlet replaces the paddle, with active absorption). H = 4.5 m is above the highest steady wave of
#     T = 7 s in 6.5 m (Fenton's Fourier method reaches 4.333 m; Miche's formula above uses the linear
#     wavelength and overstates the limit): the inlet makes that 4.333 m stream-function wave (log warning).
#     SPH vs OpenFOAM at this setting: docs/validation/. Smoke test: dp = 0.5, time.end = 3.
schema_version: 1
name: recurve_wall_2d
description: Regular storm waves on a recurve seawall (Anchorsholme, thesis case 6)
dimension: 2
resolution: {dp: 0.025}
time: {end: 60.0, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-56.0, 0.0], max: [25.4, 16.0]}}
bathymetry:
  profile: [[-56.0, 0.0], [-13.2, 0.0], [0.0, 2.0], [25.4, 2.0]]
water:
  - still: {level: 6.5}
wave:
  regular_piston: {height: 4.5, period: 7.0, depth: 6.5, x0: -45.0, ramp: 2.0, stroke_limit: 9.0}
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
