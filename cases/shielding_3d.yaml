# Three cubes, shielding and focusing, 3-D: THESIS_FACTS case 5.
#
# Geometry: the beach and land of cube_bore_3d.yaml (THESIS_FACTS case 3: h0 = D = 1 m offshore over
#   a flat bed, our 1:5 beach from x = -5 m to the shoreline x = 0, dry land at z = 1 m; origin at
#   the shoreline), with three 1 m cubes on the land: A and B side by side in front (footprint
#   centres x = 2.5 m, i.e. front faces 2D from the shoreline as in case 3, y = -d_AB/2 and +d_AB/2),
#   C behind the gap (centre x = 4.5 m: front-to-rear centre spacing 2D, y = 0). Our choices where
#   the facts are silent: the tank 6 m wide (y = -3 .. 3: an aisle of at least D beside A and B at
#   d_AB = 3D) and 17 m long (x = -10 .. 7: the rear wall 2D behind C); the paddle's rest position
#   x0 = -9.2 m as in case 3.
# Parameters (written out as explicit structures; change them with --set):
#   d_AB (centre-to-centre of A and B) = 2D by default (A at y = -1, B at y = +1);
#     d_AB = 3D: --set structures.0.box.center=[2.5,-1.5,1.0] --set structures.1.box.center=[2.5,1.5,1.0]
#   yaw 0 by default; 30 deg (all three cubes, about their footprint centres):
#     --set structures.0.box.yaw_deg=30 --set structures.1.box.yaw_deg=30 --set structures.2.box.yaw_deg=30
#   H/h0 = 0.5 (--set wave.solitary_piston.height=... as in case 3).
# Probes: panels at 0.05 m on every face of C and on the front faces of A and B; forces on C's
#   front and right faces (at yaw 30 the 'front' face is C's 30-deg face) and on A's and B's fronts;
#   velocity probes 0.1 m and 0.2 m above the land (z = 1.1, 1.2) in front of the group
#   (x = 1.2), in the A-B gap (x = 2.5) and in front of C (x = 3.6), all on y = 0, with gauges at the
#   same three places; offshore gauges H1-H7 as in case 3.
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.2 --set time.end=0.1 (~5k fluid particles; validate
#     warns that dp is coarser than a tenth of a cube: expected at this spacing).
#   Full resolution (as case 3 in the thesis): dp = 0.05 m (320,400 fluid and 585,456 boundary
#     particles), time.end = 8 s.
schema_version: 1
name: shielding_3d
description: Three cubes, shielding and focusing (thesis case 5)
dimension: 3
resolution: {dp: 0.05}
time: {end: 8.0, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-10.0, -3.0, 0.0], max: [7.0, 3.0, 5.0]}}
bathymetry:
  profile: [[-10.0, 0.0], [-5.0, 0.0], [0.0, 1.0], [7.0, 1.0]]
water:
  - still: {level: 1.0}
wave:
  solitary_piston: {height: 0.5, depth: 1.0, x0: -9.2, stroke_limit: 2.0}
structures:
  - name: A
    box: {center: [2.5, -1.0, 1.0], size: [1.0, 1.0, 1.0], yaw_deg: 0.0}
  - name: B
    box: {center: [2.5, 1.0, 1.0], size: [1.0, 1.0, 1.0], yaw_deg: 0.0}
  - name: C
    box: {center: [4.5, 0.0, 1.0], size: [1.0, 1.0, 1.0], yaw_deg: 0.0}
requests:
  pressure:
    - panel: {structure: A, face: front, spacing: 0.05}
    - panel: {structure: B, face: front, spacing: 0.05}
    - panel: {structure: C, face: front, spacing: 0.05}
    - panel: {structure: C, face: right, spacing: 0.05}
    - panel: {structure: C, face: left, spacing: 0.05}
    - panel: {structure: C, face: back, spacing: 0.05}
    - panel: {structure: C, face: top, spacing: 0.05}
  elevation:
    - {name: H1, x: -1.0, y: 0.0}
    - {name: H2, x: -2.0, y: 0.0}
    - {name: H3, x: -3.0, y: 0.0}
    - {name: H4, x: -4.0, y: 0.0}
    - {name: H5, x: -5.0, y: 0.0}
    - {name: H6, x: -6.0, y: 0.0}
    - {name: H7, x: -7.0, y: 0.0}
    - {name: G_front, x: 1.2, y: 0.0}
    - {name: G_gap, x: 2.5, y: 0.0}
    - {name: G_C, x: 3.6, y: 0.0}
  velocity:
    - {name: U_front_01, at: [1.2, 0.0, 1.1]}
    - {name: U_front_02, at: [1.2, 0.0, 1.2]}
    - {name: U_gap_01, at: [2.5, 0.0, 1.1]}
    - {name: U_gap_02, at: [2.5, 0.0, 1.2]}
    - {name: U_C_01, at: [3.6, 0.0, 1.1]}
    - {name: U_C_02, at: [3.6, 0.0, 1.2]}
  force:
    - {structure: A, faces: [front], spacing: 0.05}
    - {structure: B, faces: [front], spacing: 0.05}
    - {structure: C, faces: [front, right], spacing: 0.05}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1}
