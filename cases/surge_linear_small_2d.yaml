# Small surge away from resonance in the x-z plane (tank.dimensions 2), against linear potential
# theory (Faltinsen & Timokha 2009, forced surge of a rectangular tank): surge_linear_small.yaml's
# tank, depth, motion and gauges at l0 = 0.01 m (80 columns, 25 layers, 2 000 fluid particles;
# the 10 mm wave is one l0), dt 1e-3 s. Surge excites only the modes without y-dependence, so
# 2D's theory is 3D's: wall elevation 10.4 mm, about 87 Pa at P (steady state), plus the free
# first mode started from rest.
tank: {dimensions: 2, length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.01, skin: 0.8}
time: {end: 10.0, dt: 1.0e-3}
motion:
  surge: {amplitude: 0.01, omega: 3.772}
gauges:
  wall: [0.0, 0.175]
  x010: [0.1, 0.175]
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/surge_linear_small_2d, progress_every: 1000}
ppe: {ksp_rtol: 1.0e-8}
