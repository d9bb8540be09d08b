# A tiny 2-D scene for the OpenFOAM parser tests (recorded with record.py): dam break over a
# flat then sloping bed towards a wall, castellated mesh (dp = 0.05 m: 557 cells).
schema_version: 1
name: openfoam_wallbed
dimension: 2
resolution: {dp: 0.05}
time: {end: 0.4, output_interval: 0.01}
domain: {tank: {min: [0.0, 0.0], max: [2.0, 0.8]}}
bathymetry: {profile: [[0, 0], [0.8, 0.0], [1.6, 0.2], [2.0, 0.2]]}
water:
  - block: {min: [0.0, 0.0], max: [0.6, 0.5]}
structures:
  - name: wall
    wall: {x: 1.7, thickness: 0.1, height: 0.3}
requests:
  pressure:
    - {name: W1, at: [1.7, 0.3]}
    - {name: B1, at: [0.0, 0.1]}
    - {name: mid, at: [0.3, 0.25]}
    - {panel: {structure: wall, face: front}}
  force:
    - {structure: wall, faces: [front]}
    - {structure: tank, faces: [xmin]}
  elevation:
    - {name: G1, x: 0.3}
    - {name: G2, x: 1.2}
  front: {axis: x}
