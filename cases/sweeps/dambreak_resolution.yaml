# The dam break's surge front over spacing and boundary: tsunamicase sweep cases/sweeps/dambreak_resolution.yaml
# (4 points, a few minutes on 2 cores). Results: runs/dambreak_resolution/sweep.nc (.csv, .md).
name: dambreak_resolution
case: ../dambreak_2d.yaml
set: [time.end=0.4]
grid:
  resolution.dp: [0.02, 0.01]
  solver.sph.boundary: [dbc, mdbc]
