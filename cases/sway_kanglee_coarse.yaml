# Sway sloshing of Yang, Tang & Wan section 3.1.1 (the Kang & Lee 2005 tank), coarse:
# l0 = 0.025 m (10 particle layers of water) so that it runs in minutes on 2 cores.
# The paper's resolution is cases/sway_kanglee.yaml (l0 = 0.005 m, dt = 5e-4 s).
#
# Excitation: x = 0.0575 sin(4.49 t) along the tank length. The paper calls 4.49 rad/s the
# first resonant frequency; linear theory puts the first natural frequency of this tank
# (L 0.8 m, depth 0.25 m) at omega_1 = sqrt(g k tanh(k d)), k = pi/L: 5.39 rad/s, so 4.49 rad/s
# is 0.83 omega_1 (4.49 rad/s is the first mode of a 1.0 m tank at this depth).
#
# time.courant 0.2 (the default) shrinks dt below 2e-3 s while the fastest fluid particle is
# faster than 0.2 l0 / dt = 2.5 m/s: with dt fixed, a splash particle near the ceiling reached
# 6.3 m/s (0.50 l0 per step) at t = 3.79 s in a 1-rank run, past the halo limit of half the skin.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.025, skin: 0.8}
time: {end: 5.0, dt: 2.0e-3}
motion:
  omega: 4.49
  surge: {amplitude: 0.0575}
probes:
  P: [0.0, 0.175, 0.0575]   # left wall, 0.0575 m above the bottom
output: {dir: out/sway_kanglee_coarse, every: 0.05}
# The default scheme (corrected_minimum, the Laplacian at 2.1 l0, the half layer; docs/validation.md,
# stop 21); the paper's is -mps_gradient conservative -mps_re_laplacian 4.01
# -mps_surface_condition particles -mps_repulsion_radius 0 -mps_collision_distance 0.5
mps: {re_gradient: 2.1, gamma: 0.01}
ppe: {ksp_rtol: 1.0e-8}
