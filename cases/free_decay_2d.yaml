# Free decay of the first sloshing mode in the x-z plane of the tank of Yang, Tang & Wan section
# 3.1.1 (L 0.8, H 0.5 m, depth 0.25 m; tank.dimensions 2), l0 = 0.0125 m (free_decay_coarse.yaml
# is the 3D one at 0.025 m). The tank makes one smooth surge move of 0.05 m in 0.6 s
# (cases/data/surge_pulse.csv) and then rests. Linear theory: the first mode has no y-dependence,
# so 2D has the same omega_1^2 = g k tanh(k d), k = pi / L: omega_1 = 5.389 rad/s, period 1.166 s;
# scripts/validate.py measures the period and the log decrement after t = 0.8 s.
tank: {dimensions: 2, length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.0125, skin: 0.8}
time: {end: 6.0, dt: 1.0e-3}
motion:
  file: data/surge_pulse.csv   # columns time, surge (m); 0 ... 10 s
gauges:
  wall: [0.0, 0.175]
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/free_decay_2d, progress_every: 500}
ppe: {ksp_rtol: 1.0e-8}
