# A recurve seawall section in a small 2-D flume (OpenFOAM mesh tests): dam-break bore onto
# a sloping toe, a vertical face and a seaward-curving lip (the profile folds back in x).
schema_version: 1
name: openfoam_recurve
dimension: 2
resolution: {dp: 0.04}
time: {end: 1.0, output_interval: 0.01}
domain: {tank: {min: [0.0, 0.0], max: [3.0, 1.0]}}
water:
  - block: {min: [0.0, 0.0], max: [0.8, 0.5]}
structures:
  - name: seawall
    profile:
      points: [[2.0, 0.0], [2.5, 0.3], [2.6, 0.3], [2.6, 0.6], [2.56, 0.7], [2.48, 0.76], [2.4, 0.78]]
      faces: {slope: [0, 1], berm: [1, 2], wall: [2, 3], lip: [3, 6]}
requests:
  pressure:
    - {name: R1, at: [2.6, 0.45]}
    - {panel: {structure: seawall, face: wall}}
    - {panel: {structure: seawall, face: lip}}
  force:
    - {structure: seawall, faces: [wall, lip]}
