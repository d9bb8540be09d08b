# Plate B (0.95 x 0.95 m x 0.9 mm steel, clamped edges, 2.2 % damping) under a uniform
# triangular pressure pulse: 10 Pa rising at once and falling to zero in 10 ms (a blast-like
# positive phase). Small-displacement linear elasticity: keep deflections below the thickness
# (here about 0.1 mm) for the response to mean anything physically.
schema_version: 1
name: plate_b_pulse
description: Plate B under a triangular pressure pulse, explicit transient
dimension: 3
resolution: {dp: 0.05}
time: {end: 0.5, output_interval: 0.001}
structures:
  - name: plate_b
    response:
      model: plate
      plate: {width: 0.95, height: 0.95, thickness: 0.0009, material: steel}
      materials:
        steel: {E: 180.0e9, nu: 0.3, rho: 7850.0}
      mesh: {size: 0.05}
      supports:
        - {where: edges, kind: fixed}
      damping: {ratio: 0.022}
      modes: 4
      load:
        source: pulse
        pulse: {peak: 10.0, duration: 0.01, rise: 0.0}
        fe_faces: [front]
