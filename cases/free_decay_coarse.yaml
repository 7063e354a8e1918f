# Free decay of the first sloshing mode in the tank of Yang, Tang & Wan section 3.1.1 (L 0.8, W 0.35,
# H 0.5 m, depth 0.25 m), coarse (l0 = 0.025 m, dt = 2e-3 s). The tank makes one smooth surge move of
# 0.05 m in 0.6 s (quintic smoothstep, motion.file cases/data/surge_pulse.csv made by
# scripts/make_surge_pulse_motion.py) and then rests; the water sloshes freely. Linear theory:
# omega_1^2 = g k tanh(k d), k = pi / L: omega_1 = 5.389 rad/s, period 1.166 s; scripts/validate.py
# measures the period (and the decay) from the wall gauge and the probe after t = 0.6 s.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.025, skin: 0.8}
time: {end: 6.0, dt: 2.0e-3}
motion:
  file: data/surge_pulse.csv   # columns time, surge (m); 0 ... 10 s
gauges:
  wall: [0.0, 0.175]
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/free_decay_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
