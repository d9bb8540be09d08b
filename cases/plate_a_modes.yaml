# Plate A of Jacinto et al. (2002): cantilever 1 m wide x 1.5 m high x 2.1 mm steel, clamped
# at the bottom edge. Modal analysis only. Reference frequencies (Hz), experiment / Jacinto FE /
# thesis FE: 0.72 / 0.74 / 0.7434, - / 2.51 / 2.5090, 4.99 / 4.63 / 4.6330, 7.62 / 8.48 / 8.4787.
# The thesis meshes: 2.5, 5 and 7.5 cm (--set structures.0.response.mesh.size=0.025).
schema_version: 1
name: plate_a_modes
description: Plate A, steel cantilever plate, natural modes
dimension: 3
resolution: {dp: 0.05}
time: {end: 1.0, output_interval: 0.01}
structures:
  - name: plate_a
    response:
      model: plate
      plate: {width: 1.0, height: 1.5, thickness: 0.0021, material: steel}
      materials:
        steel: {E: 180.0e9, nu: 0.3, rho: 7850.0}
      mesh: {size: 0.05}
      supports:
        - {where: bottom, kind: fixed}
      damping: {ratio: 0.006}
      modes: 4
      load: {source: none}
