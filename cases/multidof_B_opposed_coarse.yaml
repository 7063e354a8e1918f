# Case B with the pitch opposed to the surge (pitch phase 180 deg), beside cases/multidof_B_coarse.yaml.
# Why: Table 1 gives pitch 4 deg with no sign convention. The paper explains Case B's weak
# sloshing by the two motions offsetting: "when the tank moves to right ... left acceleration of
# the fluid owing to the left rotation of the tank". In mpslosh's convention (positive pitch is
# right-handed about +y: the left wall, x = 0, goes up) surge +0.02 sin and pitch +4 sin push the
# water the same way (the inertial force -x'' and the downhill slope both point to the right wall
# at t = T/4): measured at l0 = 0.025 m, Case B's mean period peak at P was 1.22 times Case A's.
# With the phase 180 deg the tilt opposes the surge, the reading the paper's text gives.
# Multi-DOF sloshing, Case B of Yang, Tang & Wan section 3.2, Table 1:
#   surge 0.02 m + pitch 4 deg,
# every DOF A sin(omega t) with omega = 4.49 rad/s (0.83 of omega_1 = 5.39 rad/s of linear theory);
# the paper finds the pressure at P about 20 % of Case A's, with a phase shift (Fig. 9).
# Tank and probe of section 3.1.1: L 0.8, W 0.35, H 0.5 m, depth 0.25 m, P on the left wall 0.0575 m
# above the bottom. The paper gives no rotation centre: mpslosh's default, the tank centre
# (0.4, 0.175, 0.25), which is also the centre of the still free surface.
# Resolution: coarse, l0 = 0.025 m (10 particle layers of water), dt = 2e-3 s, to run in minutes
# on 2 cores; the paper's resolution is multidof_B.yaml.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.025, skin: 0.8}
time: {end: 5.0, dt: 2.0e-3}
motion:
  omega: 4.49
  surge: {amplitude: 0.02}
  pitch: {amplitude: 4, phase: 180}   # deg, about y (the breadth axis), opposed to the surge
probes:
  P: [0.0, 0.175, 0.0575]   # left wall, 0.0575 m above the bottom
output: {dir: out/multidof_B_opposed_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
