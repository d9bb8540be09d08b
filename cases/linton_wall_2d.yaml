# Solitary wave -> bore -> vertical timber wall, 2-D: THESIS_FACTS case 2 (the thesis' numerical
# flume after Linton et al. 2013, OSU Large Wave Flume; the timber wall's FE model is case
# timber_wall.yaml, loaded by these wall pressures).
#
# Geometry (THESIS_FACTS case 2, numerical flume): 33.6 m long, x = 0 at the paddle's rest position;
# flat bed z = 0 to the toe of a 1:10 slope at x = 5.175 m (paddle 5.175 m from the toe); still
# water h0 = 2.3 m at the paddle; the slope rises to an onshore flat at z = 2.125 m at x = 26.425 m,
# so the onshore area is wet to 0.175 m ("onshore area wet to 0.175 m"). The wall (2.44 m high,
# timber) stands on that flat with its front face at x = 30.8 m. Our choices where the facts are
# silent: the wall position, picked so the water in front of it (still water stops at the wall,
# the flume behind it is dry to 33.6 m) is 38.96 m2 = the quoted 97,400 water particles x dp^2 at
# dp = 0.02 m; and a 0.3 m wall thickness (hydraulically irrelevant, no overtopping; thick enough
# for boundary particles to lie inside it at the CI spacing).
#   Experiment variant (wall just above the still-water line, dry onshore flat, THESIS_FACTS'
#   description of the experiment): raise the flat to 2.32 m:
#     --set bathymetry.profile.2=[28.375,2.32] --set bathymetry.profile.3=[33.6,2.32]
#     --set requests.pressure.0.at=[30.8,2.52] --set requests.pressure.1.at=[30.8,2.96]
# Instruments (distance from the wall -> x = 30.8 - distance): WG3 25.39, WG4 20.72, WG5 18.88,
#   WG6 17.05, WG7 15.21, WG8 13.07, WG9 10.93, WG10 6.89 m; velocity ADV1 17.97 m, ADV2 14.29 m (their
#   elevation is not in the facts: 0.5 m below still water, z = 1.8 m); wall pressure P2 and P5 at
#   0.20 m and 0.64 m above the wall's toe (z = 2.325, 2.765 m, on the front face: the scene snaps
#   their normal to it); a probe panel every dp up the wall front; the force on the wall front
#   (sum of p * dz, N per metre of width).
# Wave: Goring solitary wave, h0 = 2.3 m, stroke limit 1.6 m (the quoted maximum paddle stroke).
#   THESIS_FACTS quotes "best match with H/h0 = 0.9"; Goring's stroke for H/h0 = 0.9 in 2.3 m is
#   5.02 m, three times the 1.6 m maximum stroke of the same paragraph, and the reported ADV2 peak
#   (0.63 m/s, 1.2 m of water there) implies H ~ 0.2-0.25 m. The stroke limit allows at most
#   H = 3 S^2 / (16 h0) = 0.209 m: the default is H = 0.207 m (H/h0 = 0.09, stroke 1.59 m), our
#   reading of "0.9" as a slip for 0.09 (to be confirmed against the thesis). The literal reading:
#     --set wave.solitary_piston.height=2.07 --set wave.solitary_piston.stroke_limit=5.1
#   (validate then warns that H/h0 > 0.78 breaks at the paddle; the paddle travels to x = 5.0 m).
#
# Settings:
#   CI (smoke test): --set resolution.dp=0.1 --set time.end=0.1 (h0/dp = 23, ~3.9k fluid particles).
#   Full resolution (the thesis): dp = 0.02 m (97,494 fluid particles here; the thesis 97,400),
#   time.end = 25 s (the crest leaves the paddle at 6.9 s and the bore reaches the wall near 17 s;
#   the FE load used 20 s).
schema_version: 1
name: linton_wall_2d
description: Solitary wave, bore and vertical wall (Linton et al. 2013 flume, thesis case 2)
dimension: 2
resolution: {dp: 0.02}
time: {end: 25.0, output_interval: 0.01}
fluid: {density: 1000.0, gravity: 9.81}
domain: {tank: {min: [-0.4, 0.0], max: [33.6, 4.8]}}
bathymetry:
  profile: [[-0.4, 0.0], [5.175, 0.0], [26.425, 2.125], [33.6, 2.125]]
water:
  - still: {level: 2.3, x_max: 30.8}
wave:
  solitary_piston: {height: 0.207, depth: 2.3, x0: 0.0, stroke_limit: 1.6}
structures:
  - name: wall
    wall: {x: 30.8, thickness: 0.3, height: 2.44}
requests:
  pressure:
    - {name: P2, at: [30.8, 2.325]}
    - {name: P5, at: [30.8, 2.765]}
    - panel: {structure: wall, face: front}
  elevation:
    - {name: WG3, x: 5.41}
    - {name: WG4, x: 10.08}
    - {name: WG5, x: 11.92}
    - {name: WG6, x: 13.75}
    - {name: WG7, x: 15.59}
    - {name: WG8, x: 17.73}
    - {name: WG9, x: 19.87}
    - {name: WG10, x: 23.91}
  velocity:
    - {name: ADV1, at: [12.83, 1.8]}
    - {name: ADV2, at: [16.51, 1.8]}
  force:
    - {structure: wall, faces: [front]}
solver:
  # coef_h 1.2: with h = 1.0 sqrt(2) dp (25 neighbours) 2-D waves lose ~13 % of their height per metre
  # whatever dp (cases/solitary_flat_2d.yaml, docs/validation/)
  sph: {viscosity: {artificial: 0.01}, density_diffusion: 0.1, coef_h: 1.2}
