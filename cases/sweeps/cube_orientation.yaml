# Table 5.2 of the reference study (THESIS_FACTS case 3): the cube's peak face pressure over yaw x
# wave height x aisle width, 3 x 3 x 2 = 18 points (yaw 30 shows the 30- and 60-degree faces: the
# 'front' and 'left' panels). tsunamicase sweep cases/sweeps/cube_orientation.yaml
#
# Spacing: dp = 0.1 m (L/10), half the study's resolution (0.05 m). validate's estimate to 6 s:
# 22,500 fluid + 92,400 boundary particles (aisle D) and 37,500 + 112,400 (aisle 2D), at least 5,425
# steps, 35 and 45 min per point with two threads on these machines; run as two one-thread points at
# a time (throughput 0.45 of 0.6 M particle-steps/s each, benchmarks/RESULTS.md), about 8 h for the 18
# points. At the study's dp = 0.05 m a point is 5.5 h with two threads (aisle D): 4 to 5 days for the
# grid on these 2 cores, the job for a GPU or a cluster (--scheduler).
# The run ends at 6 s: the front-face force peaks at 4.5 s (cube_bore_3d.yaml's header).
# Not run yet: the table of results beside Table 5.2 will go into docs/validation/bores_on_structures.md.
name: cube_orientation
case: ../cube_bore_3d.yaml
set: [resolution.dp=0.1, time.end=6.0]
grid:
  structures.0.box.yaw_deg: [0, 30, 45]
  wave.solitary_piston.height: [0.1, 0.3, 0.5]
  aisle=domain.tank.min.1,domain.tank.max.1: [[-1.5, 1.5], [-2.5, 2.5]]
