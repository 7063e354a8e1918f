# SPHERIC Test 10 (lateral impact, water, 1X breadth; Souto-Iglesias, Botia-Vera et al.): the roll
# experiment that Yang, Tang & Wan section 3.1.2 cites, with its own geometry and the measured motion.
# Data: /work/shared/validation/spheric-test10-roll-sloshing (README there).
# Tank L 0.9, B 0.062, H 0.508 m, depth 0.093 m (18.3 %), water at 19 C (998 kg/m^3, 8.96e-7 m^2/s).
# Driven by the measured roll angle (about 4 deg at 3.84 rad/s, from rest) through motion.file:
# cases/data/spheric10_roll_200Hz.csv, made by scripts/make_spheric10_motion.py (5 ms box average
# of the 20 kHz record, 200 Hz). The axis lies at the centre of the tank bottom; in mpslosh's frame
# the roll about the breadth axis is pitch (positive: the left wall, Sensor 1, goes up). The file's
# pitch is minus the measured angle: the measured Sensor-1 pressure shows that a positive measured
# angle lowers the Sensor-1 wall, contrary to the reference README (evidence in the script).
# Sensor 1: left wall, mid-breadth, 0.093 m above the bottom. Measured impacts on it at 2.375,
# 4.067, 5.672, 7.303 s with peaks 3683, 3890, 2663, 7148 Pa; first peak over 100 runs 3710 +- 732 Pa.
# Where the paper's section 3.1.2 differs (cases/roll_delorme.yaml): breadth 0.62 m, axis 0.184 m
# above the bottom, probe 0.0525 m above the bottom, theta = 4 deg sin(3.29 t).
# Resolution: coarse, l0 = 0.0155 m: 4 particles across the breadth, 6 layers of water, dt = 2e-3 s,
# to run in minutes on 2 cores (5 s: the first two impacts); roll_spheric10.yaml is the fine one.
tank: {length: 0.9, width: 0.062, height: 0.508}
fluid: {depth: 0.093, density: 998, viscosity: 8.96e-7}
gravity: 9.81
particles: {spacing: 0.0155, skin: 0.8}
time: {end: 5.0, dt: 2.0e-3}
motion:
  file: data/spheric10_roll_200Hz.csv   # columns time, pitch (deg)
  center: [0.45, 0.031, 0.0]            # centre of the bottom line
probes:
  Sensor1: [0.0, 0.031, 0.093]
output: {dir: out/roll_spheric10_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
