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
# Resolution: coarse, l0 = 0.02325 m (4 particle layers of water), dt = 2e-3 s: 5 s in about 4 minutes
# on 2 cores; the paper's resolution is roll_delorme.yaml. This l0 fits neither the length
# (38.71 l0) nor the breadth (26.67 l0), and mpslosh warns: the fluid crowds into the 1.7 l0 gaps
# at the far walls, and a still tank put a fluid particle back on a wall 60 times a step (0 times
# with whole multiples of l0). l0 = 0.0155 m fits the breadth (40) and depth (6 layers), but is
# 4 times slower and with time.courant 0.2 stopped at t = 4.25 s on a splash particle (0.55 l0 in
# one step); run it as  -particles_spacing 0.0155 -time_courant 0.1  (docs/validation.md).
tank: {length: 0.9, width: 0.62, height: 0.508}
fluid: {depth: 0.093, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.02325, skin: 0.8}
time: {end: 5.0, dt: 2.0e-3}
motion:
  center: [0.45, 0.31, 0.184]   # the rolling axis O
  pitch: {amplitude: 4, omega: 3.29}
probes:
  P: [0.0, 0.31, 0.0525]        # left wall, 0.0525 m above the bottom
output: {dir: out/roll_delorme_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
