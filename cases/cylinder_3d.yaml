# Solitary wave on a vertical circular cylinder, 3-D: THESIS_FACTS case 4 (after Zhang 2009; the
# experiment in the 48.8 x 26.5 x 2.1 m OSU Tsunami Wave Basin).
#
# Geometry (THESIS_FACTS case 4): numerical basin 16 x 10 x 2.5 m (x = 0 .. 16 along the waves,
#   y = 0 .. 10, z up); still water 0.6 m; cylinder diameter 1.22 m, height 1 m (surface-piercing).
#   Our choices where the facts are silent: a flat bed over the whole basin (the thesis' "over six
#   million particles" at dp = 0.02 m suggests about half the floor was wet, i.e. a beach we do not
#   know: this case holds ~12 million fluid particles at dp = 0.02); the cylinder on the basin's
#   centreline 9 m from the paddle (centre x = 10, y = 5); the paddle's rest position x0 = 1.0 m
#   (room behind it for the piston's boundary layers at the CI spacing).
# Wave: Goring solitary wave H/h0 = 0.6 (H = 0.36 m); the quoted paddle stroke 1.11 m reached in
#   2.5 s agrees with Goring's trajectory (stroke 1.07 m over 2.56 s); stroke limit 1.11 m.
# Probes: a panel on the cylinder's side face at 0.05 m spacing (rings of 77 probes every 0.05 m of
#   height, the first 0.025 m above the bed; the thesis had sensor rings, positions not in the
#   facts). Gauges: WG6 2 m in front of the cylinder's centre, WG9 beside it (1.5 m to the side),
#   WG10 1.8 m behind it (the facts give WG10's distance only; WG6/WG9 positions are ours); velocity
#   probes V1 (under WG6) and V2 (under WG9) at mid-depth.
#   No requests.force: on a curved face the scene's force is the scalar sum of p * A over the side
#   (not a resultant); the in-line force is F_x = -sum_i p_i A_i n_x,i from the panel's pressure,
#   probe_normal and probe_tributary in sph.nc.
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.2 --set time.end=0.1 (h0/dp = 3, ~11k fluid particles;
#     validate warns that dp is coarser than a tenth of the cylinder: expected at this spacing).
#   Full resolution (the thesis): dp = 0.02 m, time.end = 8 s (the crest leaves the paddle at
#     1.3 s and passes the cylinder near 4.3 s; the wave reflected from the far wall returns near 8 s).
schema_version: 1
name: cylinder_3d
description: Solitary wave on a circular cylinder (Zhang 2009, thesis case 4)
dimension: 3
resolution: {dp: 0.02}
time: {end: 8.0, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [0.0, 0.0, 0.0], max: [16.0, 10.0, 2.5]}}
water:
  - still: {level: 0.6}
wave:
  solitary_piston: {height: 0.36, depth: 0.6, x0: 1.0, stroke_limit: 1.11}
structures:
  - name: cylinder
    cylinder: {center: [10.0, 5.0, 0.0], radius: 0.61, height: 1.0}
requests:
  pressure:
    - panel: {structure: cylinder, face: side, spacing: 0.05}
  elevation:
    - {name: WG6, x: 8.0, y: 5.0}
    - {name: WG9, x: 10.0, y: 6.5}
    - {name: WG10, x: 11.8, y: 5.0}
  velocity:
    - {name: V1, at: [8.0, 5.0, 0.3]}
    - {name: V2, at: [10.0, 6.5, 0.3]}
solver:
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1}
