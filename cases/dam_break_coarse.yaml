# Dam break in the sway tank (L 0.8, W 0.35, H 0.5 m), coarse (l0 = 0.025 m): a water column
# 0.3 m long and 0.4 m high at the left wall falls, runs along the bottom, hits the far wall
# and comes back (in 2D at l0 = 0.003125 m the front reaches the far wall after about 0.25 s:
# cases/dam_break_2d.yaml).
# A stress case of benchmarks/stress.sh (docs/stability.md); the probe sits on the far wall.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {box: [0.0, 0.0, 0.0, 0.3, 0.35, 0.4], density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.025, skin: 0.8}
time: {end: 2.0, dt: 1.0e-3, courant: 0.2}
probes:
  far: [0.8, 0.175, 0.0375]   # right wall, 0.0375 m above the bottom
output: {dir: out/dam_break_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
