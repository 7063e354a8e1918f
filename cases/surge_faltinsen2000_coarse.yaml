# Surge sloshing of Faltinsen, Rognebakke, Lukovsky & Timokha (2000), J. Fluid Mech. 407, Fig. 7: the
# nearest public surge experiment to Yang, Tang & Wan section 3.1.1 (whose Kang & Lee data are not
# public). Data: /work/shared/validation/faltinsen2000-surge-sloshing (digitised wave elevation).
# Tank L 1.73, H 1.15 m, depth 0.6 m; forcing as PySPH sets it up: x = A cos(2 pi t / T), A = 0.032 m,
# T = 1.3 s (omega = 4.8332 rad/s, 1.28 omega_1 with omega_1 = 3.767 rad/s), i.e. tank acceleration
# -A omega^2 cos(omega t) from t = 0 (an impulsive start, as in the reference set-up).
# Wave gauge 0.05 m from the left wall (x = 0). The comparison is 2D: the breadth of the physical tank
# is not in the reference README; 0.2 m here (not verified against the paper), gauge at mid-breadth.
# Resolution: coarse, l0 = 0.04 m (15 layers of water, 5 particles across), dt = 2e-3 s, to run in
# minutes on 2 cores; the gauge column (radius 1.5 l0 = 0.06 m) then reaches the wall.
tank: {length: 1.73, width: 0.2, height: 1.15}
fluid: {depth: 0.6, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.04, skin: 0.8}
time: {end: 5.0, dt: 2.0e-3}
motion:
  surge: {amplitude: 0.032, omega: 4.8332, phase: 90}   # x = A cos(omega t)
gauges:
  left: [0.05, 0.1]
probes:
  P: [0.0, 0.1, 0.5]   # left wall, 0.1 m below the still water (no reference data)
output: {dir: out/surge_faltinsen2000_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
