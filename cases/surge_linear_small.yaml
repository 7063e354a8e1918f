# Small surge away from resonance, for linear potential theory (Faltinsen & Timokha, "Sloshing",
# 2009: forced surge of a rectangular tank, modal solution). Tank, depth and probe of Yang, Tang &
# Wan section 3.1.1: L 0.8, W 0.35, H 0.5 m, depth 0.25 m, P on the left wall 0.0575 m above the bottom.
# Excitation x = A sin(omega t), A = 0.01 m, omega = 3.772 rad/s = 0.7 omega_1 (omega_1 = 5.389 rad/s).
# Linear theory (steady state, scripts/validate.py): wall elevation 10.4 mm, wave steepness
# k zeta = 0.04; pressure amplitude at P about 87 Pa; plus the free first mode started from rest
# (no damping in the theory), which beats with the forced response. A = 0.002 m would be linear too,
# but its 2 mm and 17 Pa are below what a particle model at these resolutions resolves.
# Gauges at the left wall (x = 0) and 0.1 m from it; probe P at the wall.
# Resolution: the paper's, l0 = 0.005 m, dt = 5e-4 s (a cluster case).
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.005, skin: 0.8}
time: {end: 10.0, dt: 5.0e-4}
motion:
  surge: {amplitude: 0.01, omega: 3.772}
gauges:
  wall: [0.0, 0.175]
  x010: [0.1, 0.175]
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/surge_linear_small, probe_every: 1.0e-3}
ppe: {ksp_rtol: 1.0e-8}
