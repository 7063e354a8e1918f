# Sway sloshing of Yang, Tang & Wan section 3.1.1 (the Kang & Lee 2005 experiment) at the paper's
# resolution: l0 = 0.005 m, dt = 5e-4 s (the paper: 750 793 particles, 537 579 of them fluid; this
# lattice has 560 000 fluid particles). A cluster case; cases/sway_kanglee_coarse.yaml runs in minutes.
#
# Tank L 0.8, W 0.35, H 0.5 m, depth 0.25 m (50 %); probe P on the left wall 0.0575 m above the bottom.
# Excitation x = 0.0575 sin(4.49 t) along the length (eq. 12). The paper calls 4.49 rad/s the first
# resonant frequency; linear theory puts the first natural frequency of this tank at
# omega_1 = sqrt(g k tanh(k d)), k = pi/L: 5.39 rad/s, so 4.49 rad/s is 0.83 omega_1.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.005, skin: 0.8}
time: {end: 5.0, dt: 5.0e-4}
motion:
  omega: 4.49
  surge: {amplitude: 0.0575}
probes:
  P: [0.0, 0.175, 0.0575]   # left wall, 0.0575 m above the bottom
output: {dir: out/sway_kanglee, probe_every: 1.0e-3}
# The paper's scheme, pinned: the default (stop 21) is validated at the coarse spacings only
mps: {re_gradient: 2.1, re_laplacian: 4.01, gamma: 0.01, gradient: conservative, surface_condition: particles, repulsion_radius: 0, collision_distance: 0.5}
ppe: {ksp_rtol: 1.0e-8}
