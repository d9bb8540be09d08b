# Plate B of Jacinto et al. (2002): 0.95 x 0.95 m x 0.9 mm steel, clamped on all four edges.
# Modal analysis only (no water). Reference frequencies (Hz), experiment / Jacinto FE:
# 7.98 / 8.32, 16.22 / 17.14, 23.70 / 25.23, 27.94 / 31.32 (../shared/THESIS_FACTS.md);
# Leissa (1969) clamped square: lambda = 35.985, 73.394 (x2), 108.22, 131.58, 132.20.
# The thesis meshes: 2.5, 4.7 and 7.5 cm (--set structures.0.response.mesh.size=0.075).
schema_version: 1
name: plate_b_modes
description: Plate B, clamped steel plate, natural modes
dimension: 3
resolution: {dp: 0.025}
time: {end: 1.0, output_interval: 0.001}
structures:
  - name: plate_b
    response:
      model: plate
      plate: {width: 0.95, height: 0.95, thickness: 0.0009, material: steel}
      materials:
        steel: {E: 180.0e9, nu: 0.3, rho: 7850.0}
      mesh: {size: 0.025}
      supports:
        - {where: edges, kind: fixed}
      damping: {ratio: 0.022}
      modes: 6
      load: {source: none}
