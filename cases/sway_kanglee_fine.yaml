# Sway sloshing of Yang, Tang & Wan section 3.1.1 (the Kang & Lee 2005 tank) at twice the paper's
# resolution: l0 = 0.0025 m, 4 480 000 fluid particles (320 x 140 x 100), dt = 2.5e-4 s (the
# paper's 5e-4 s halved with l0, the same Courant number). A cluster case: scripts/estimate.py
# gives its memory and time (docs/cluster.md); cases/sway_kanglee.yaml is the
# paper's l0 = 0.005 m, cases/sway_kanglee_coarse.yaml runs in minutes.
#
# Tank L 0.8, W 0.35, H 0.5 m, depth 0.25 m (50 %); probe P on the left wall 0.0575 m above the bottom.
# Excitation x = 0.0575 sin(4.49 t) along the length (eq. 12), 0.83 omega_1 (see sway_kanglee.yaml).
# Field output every 0.05 s (about 0.4 GB each); checkpoints every 0.25 s (about 0.35 GB each),
# so that a job cut off by a node failure loses little.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.0025, skin: 0.8}
time: {end: 10.0, dt: 2.5e-4}
motion:
  omega: 4.49
  surge: {amplitude: 0.0575}
probes:
  P: [0.0, 0.175, 0.0575]   # left wall, 0.0575 m above the bottom
output: {dir: out/sway_kanglee_fine, every: 0.05, probe_every: 1.0e-3, checkpoint_every: 0.25}
# The paper's scheme, pinned: the default (stop 21) is validated at the coarse spacings only
mps: {re_gradient: 2.1, re_laplacian: 4.01, gamma: 0.01, gradient: conservative, surface_condition: particles, repulsion_radius: 0, collision_distance: 0.5}
ppe: {ksp_rtol: 1.0e-8}
