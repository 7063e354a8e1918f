# Dam break in the x-z plane of the sway tank (L 0.8, H 0.5 m; tank.dimensions 2), l0 = 0.00625 m:
# a water column a = 0.3 m long and H = 0.4 m high at the left wall falls and runs along the dry
# bottom. Its front reaches the far wall after about 0.25 s (0.5 m at a mean 2.0 m/s, half of the
# shallow-water (Ritter) front speed 2 sqrt(g H) = 3.96 m/s, an upper bound on a dry bed).
# benchmarks/convergence.py reads the front and the column's height at the left wall from the field
# output (every 0.01 s) at 0.1, 0.15 and 0.2 s (docs/validation.md, "The dam break against l0").
tank: {dimensions: 2, length: 0.8, width: 0.35, height: 0.5}
fluid: {box: [0.0, 0.0, 0.0, 0.3, 0.35, 0.4], density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.00625}
time: {end: 0.3, dt: 2.5e-4, courant: 0.2}
probes:
  far: [0.8, 0.175, 0.0375]   # right wall, 0.0375 m above the bottom
output: {dir: out/dam_break_2d, every: 0.01, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
