# Timber house, Model 2 of the reference study: 3 x 3 x 3 m, walls and flat roof of
# sheath-stud-sheath panels (13 mm plywood both sides, 38 x 140 mm studs at 420 mm, top and
# bottom plates, double end studs on the front and back walls), pinned along the base.
# Transient load: the 3-D SPH face pressures of the cube case (cases/cube_bore_3d.yaml, 0 deg;
# run it first), scaled x3 by Froude similarity (lengths x3, pressures x3, times x sqrt 3) and
# averaged over 10 horizontal layers per wall face (the roof keeps its panels), for 2.6 s from
# 0.2 s before the force first exceeds 2 % of its peak.
# Quasi-static comparison: the CCH load 4.5 rho g h^2 b on the front wall for bore heights
# 0.60 m (H/h0 = 0.3) and 0.96 m (H/h0 = 0.5), prototype scale.
# About 11 min of explicit steps at the default mesh (12 200 elements, dt 1.5e-5 s).
# The study meshed the front wall at 0.05 m and the rest at 0.1 m
# (--set structures.0.response.mesh.loaded_size=0.05); the default meshes 0.1 m everywhere.
# Without the cube run, try: --set structures.0.response.load.source=step
#   --set structures.0.response.load.pressure=10000 --set structures.0.response.duration=0.2
schema_version: 1
name: timber_house
description: Timber house (Model 2) under Froude-scaled 3-D SPH cube pressures and the CCH load
dimension: 3
resolution: {dp: 0.1}
time: {end: 2.6, output_interval: 0.01}
structures:
  - name: house
    response:
      model: house
      house:
        length: 3.0
        width: 3.0
        height: 3.0
        roof: true
        studs: {width: 0.038, depth: 0.140, spacing: 0.42, material: douglas_fir}
        sheathing: {thickness: 0.013, material: plywood, sides: 2}
      materials:
        douglas_fir: {E: 7.0e9, nu: 0.22, rho: 530.0}
        plywood: {E: 7.7e9, nu: 0.22, rho: 750.0}
      mesh: {size: 0.1, loaded_size: 0.1}
      supports:
        - {where: base, kind: pinned}
      damping: {ratio: 0.02}
      modes: 6
      load:
        source: file
        path: ../runs/cube_bore_3d/sph.nc
        surface: cube                 # every face of the scene's structure 'cube' (front, back, left, right, top)
        scale: 3.0
        layers: 10
        auto_start: 0.2               # start 0.2 s (prototype) before the bore reaches the house
        fe_faces: [front]
      duration: 2.6
      quasi_static:
        code: cch
        bore_heights: [0.60, 0.96]
