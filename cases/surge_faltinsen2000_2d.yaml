# Surge sloshing of Faltinsen, Rognebakke, Lukovsky & Timokha (2000), J. Fluid Mech. 407, Fig. 7, in
# the x-z plane, as the comparison is made (tank.dimensions 2; PySPH's sloshing_tank_horizontal.py is
# 2D): surge_faltinsen2000.yaml's tank, depth, forcing and gauge (x = A cos(2 pi t / T), A = 0.032 m,
# T = 1.3 s; elevation 0.05 m from the left wall). l0 = 0.01 m: 173 columns, 60 layers, 10 380
# fluid particles; dt up to 1e-3 s (the calm limit 0.26 l0 / sqrt(g d) is 1.1e-3 s), time.courant 0.2
# below it. The convergence study runs it also at 0.02 and 0.04 m (-particles_spacing).
tank: {dimensions: 2, length: 1.73, width: 0.2, height: 1.15}
fluid: {depth: 0.6, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.01, skin: 0.8}
time: {end: 10.0, dt: 1.0e-3}
motion:
  surge: {amplitude: 0.032, omega: 4.8332, phase: 90}   # x = A cos(omega t)
gauges:
  left: [0.05, 0.1]
probes:
  P: [0.0, 0.1, 0.5]   # left wall, 0.1 m below the still water (no reference data)
output: {dir: out/surge_faltinsen2000_2d, probe_every: 1.0e-3, progress_every: 1000}
ppe: {ksp_rtol: 1.0e-8}
