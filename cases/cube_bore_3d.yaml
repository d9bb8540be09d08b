# Bore on a discrete cube, 3-D: the orientation study of THESIS_FACTS case 3 (Table 5.2 face
# pressures, Table 5.3 wave and bore).
#
# Geometry (THESIS_FACTS case 3; origin at the shoreline, x onshore, y across, z up):
#   tank 15 m long (x = -10 .. 5), 5 m high; D = 1 m; offshore still water h0 = D = 1 m over a flat
#   bed (z = 0), a sloping beach up to the shoreline (x = 0, z = 1 m), then flat dry land at z = 1 m
#   to the rear wall (x = 5 m). The cube (1 x 1 x 1 m) stands on the land 2D from the shoreline
#   (front face at x = 2 m at yaw 0, footprint centre x = 2.5 m) and 2D from the rear wall. Our
#   choices where the facts are silent: a 1:5 beach (toe at x = -5 m), the paddle's rest position
#   x0 = -9.2 m (0.8 m of tank behind it: room for the piston's boundary layers at the CI spacing).
#   The thesis' paddle is 3D = 3 m high; ours spans the tank height (the water never reaches 3 m).
#   Aisle width (cube to side wall): D by default (tank y = -1.5 .. 1.5, 3 m wide, cube centred on
#   y = 0); aisle 2D (5 m wide): --set domain.tank.min.1=-2.5 --set domain.tank.max.1=2.5.
# Parameters: yaw --set structures.0.box.yaw_deg=30 (0, 30, 45, 60; about the footprint centre;
#   counter-clockwise seen from above: at 30 deg the 'front' face is the 30-deg face, the 'left' face
#   the 60-deg one);
#   H/h0 --set wave.solitary_piston.height=0.3 (0.1, 0.3, 0.5; h0 = 1 m so height = H/h0).
# Probes: panels on every cube face (front, back, left, right, top) at 0.05 m spacing (cell-centred:
#   the first row 0.025 m above the land; the thesis' first probe is 0.05 m up); force on the front
#   face (sum p A); gauges H1-H7 offshore at 1 m spacing from 1 m off the shoreline (x = -1 .. -7) on
#   the centreline; onshore gauge B1 and velocity probes U1/U2 0.1 and 0.2 m above the land, 0.5 m
#   in front of the cube (the bore height and velocity of Table 5.3 and the design codes); U_off at
#   mid-depth under H7 (offshore velocity). The thesis' side-wall probes (0.2-0.25 m) are left out;
#   add them with {panel: {structure: tank, face: ymin, spacing: 0.25}}.
# Design codes: FEMA hydrostatic, Cross (dry bed), OSU, Asakura, Fujima, CCH from the bore at
#   B1 / U1, beside the simulated front-face force.
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.2 --set time.end=0.1 (h0/dp = 5, ~2.5k fluid particles;
#     validate warns that dp is coarser than a tenth of the cube: expected at this spacing).
#   Coarse study run (docs/validation/, and the load of cases/timber_house.yaml):
#     --set resolution.dp=0.1 --set domain.tank.max.2=2.5 --set time.end=6.0 (78k particles, 40 min
#     single-threaded; the front-face force peaks at 4.5 s). No particle passes a wall since DBC's
#     continuity counts the piston moving past the floor and side walls (docs/validation/).
#   Full resolution (the thesis): dp = 0.05 m (L/20; 160,200 fluid and 383,216 boundary particles at
#     aisle D, ~267k fluid at 2D; the 5 m tall walls hold most of the boundary particles:
#     --set domain.tank.max.2=2.5 leaves 224k if the splash stays below 2.5 m), time.end = 12 s
#     (the H/h0 = 0.5 bore reaches the cube near 4.5 s; H/h0 = 0.1 is a longer wave: its crest
#     leaves the paddle at 6.4 s).
schema_version: 1
name: cube_bore_3d
description: Bore on a cube, orientation study (thesis case 3)
dimension: 3
resolution: {dp: 0.05}
time: {end: 12.0, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-10.0, -1.5, 0.0], max: [5.0, 1.5, 5.0]}}
bathymetry:
  profile: [[-10.0, 0.0], [-5.0, 0.0], [0.0, 1.0], [5.0, 1.0]]
water:
  - still: {level: 1.0}
wave:
  solitary_piston: {height: 0.5, depth: 1.0, x0: -9.2, stroke_limit: 2.0}
structures:
  - name: cube
    box: {center: [2.5, 0.0, 1.0], size: [1.0, 1.0, 1.0], yaw_deg: 0.0}
requests:
  pressure:
    - panel: {structure: cube, face: front, spacing: 0.05}
    - panel: {structure: cube, face: back, spacing: 0.05}
    - panel: {structure: cube, face: left, spacing: 0.05}
    - panel: {structure: cube, face: right, spacing: 0.05}
    - panel: {structure: cube, face: top, spacing: 0.05}
  elevation:
    - {name: H1, x: -1.0, y: 0.0}
    - {name: H2, x: -2.0, y: 0.0}
    - {name: H3, x: -3.0, y: 0.0}
    - {name: H4, x: -4.0, y: 0.0}
    - {name: H5, x: -5.0, y: 0.0}
    - {name: H6, x: -6.0, y: 0.0}
    - {name: H7, x: -7.0, y: 0.0}
    - {name: B1, x: 1.5, y: 0.0}
  velocity:
    - {name: U1, at: [1.5, 0.0, 1.1]}
    - {name: U2, at: [1.5, 0.0, 1.2]}
    - {name: U_off, at: [-7.0, 0.0, 0.5]}
  force:
    - {structure: cube, faces: [front], spacing: 0.05}
  design_codes:
    codes: [fema_hydrostatic, cross_dry, osu, asakura, fujima, cch]
    structure: cube
    face: front
    gauge: B1
    velocity_probe: U1
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1}
