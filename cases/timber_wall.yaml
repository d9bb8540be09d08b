# Timber wall, Model 1 of the reference study (after Linton et al. 2013): 3.58 m wide x 2.44 m
# high; Douglas-fir No. 2 studs 38 x 140 mm at 420 mm centres, horizontal members of the same
# section (bottom plate, mid-height blocking, double top plate), double studs at the side ends;
# 13 mm plywood on the seaward face, modelled as fully tied to the frame (rigid offsets).
# Supported at both sides (steel plates on the flume walls): pinned side edges; bottom free.
# Load: the 2-D SPH wall pressures of cases/linton_wall_2d.yaml (run it first), per metre of
# width, applied uniformly across the 3.58 m width, averaged over 24 layers as in the study;
# the 20 s analysis starts 0.5 s before the wall force first exceeds 2 % of its peak.
# The study meshed 0.02 m in the loaded zone over 20 s; the default here is 0.1 m, about 12 min
# of explicit steps on one core (1.5e6 steps of 1500 elements). Finer element heights in the
# loaded zone: --set structures.0.response.mesh.loaded_size=0.02 (with loaded_below: 0.8 m);
# the step falls with the element size. Without the SPH run, try a step load:
#   --set structures.0.response.load.source=step --set structures.0.response.load.pressure=5000
schema_version: 1
name: timber_wall
description: Timber stud wall (Model 1) under the 2-D SPH bore pressures
dimension: 3
resolution: {dp: 0.02}
time: {end: 20.0, output_interval: 0.005}
structures:
  - name: timber_wall
    response:
      model: stud_wall
      stud_wall:
        width: 3.58
        height: 2.44
        studs: {width: 0.038, depth: 0.140, spacing: 0.42, material: douglas_fir}
        sheathing: {thickness: 0.013, material: plywood, sides: 1}
        rails: [0.0, 1.22, 2.44]
        double_ends: true
        double_top: true
      materials:
        douglas_fir: {E: 7.0e9, nu: 0.22, rho: 530.0}
        plywood: {E: 7.7e9, nu: 0.22, rho: 750.0}
      mesh: {size: 0.1, loaded_below: 0.8}
      supports:
        - {where: sides, kind: pinned}
      damping: {ratio: 0.02}
      modes: 6
      load:
        source: file
        path: ../runs/linton_wall_2d/sph.nc
        surface: wall.front
        two_d: true
        layers: 24
        auto_start: 0.5               # start 0.5 s before the bore reaches the wall
        fe_faces: [front]
      duration: 20.0
