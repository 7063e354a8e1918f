# Roll sloshing of Yang, Tang & Wan section 3.1.2 as the paper states it (tank of Delorme &
# Souto-Iglesias 2007, Fig. 5): L 0.9, W 0.62, H 0.508 m, depth 0.093 m (18.3 %),
# theta = 4 deg sin(3.29 t) (eq. 13) about the breadth axis O, 0.184 m above the bottom line at
# mid-length; probe P on the left wall 0.0525 m above the bottom.
# In mpslosh's tank frame (x along the length, y the breadth) a rotation about the breadth axis is
# pitch; positive pitch raises the left wall (x = 0), where P is.
# Where the paper differs from the experiment it cites (SPHERIC Test 10, cases/roll_spheric10.yaml):
# the breadth there is 0.062 m (0.62 m here reads as a slip), the axis lies at the centre of the
# bottom, the sensor at 0.093 m, and the tank follows the measured angle, about 4 deg at 3.84 rad/s
# (0.85 of the natural period); 3.29 rad/s is about omega_1 = 3.2775 rad/s of linear theory itself.
# Resolution: the paper's, l0 = 0.005 m (the paper: 726 112 particles), dt = 5e-4 s; a cluster case,
# roll_delorme_coarse.yaml runs in minutes. At l0 = 0.005 m the depth is 18.6 layers: the lattice
# fills 18, i.e. 0.090 m of water, 3.2 % short (mpslosh warns at start-up); with the walls that is
# 734 700 particles, close to the paper's count.
tank: {length: 0.9, width: 0.62, height: 0.508}
fluid: {depth: 0.093, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.005, skin: 0.8}
time: {end: 8.0, dt: 5.0e-4}
motion:
  center: [0.45, 0.31, 0.184]   # the rolling axis O
  pitch: {amplitude: 4, omega: 3.29}
probes:
  P: [0.0, 0.31, 0.0525]        # left wall, 0.0525 m above the bottom
output: {dir: out/roll_delorme, probe_every: 1.0e-3}
ppe: {ksp_rtol: 1.0e-8}
