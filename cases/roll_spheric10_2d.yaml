# SPHERIC Test 10 (lateral impact, water, 1X breadth) in the x-z plane: roll_spheric10.yaml's tank,
# water, measured roll and Sensor 1 with tank.dimensions 2 (the breadth and the probe's y are
# ignored). Souto-Iglesias, Botia-Vera & Bulian (2011, "Repeatability and two-dimensionality of
# model scale sloshing impacts") measured this tank's impacts to be two-dimensional, and
# DualSPHysics's own SPHERIC sloshing example is 2D at dp = 0.002 m, this case's l0: 450 columns,
# 46 layers (0.093 m is 46.5 l0: the lattice holds 1.1 % less water, its level 1 mm low), about
# 20 700 fluid particles. dt up to 3e-4 s (the calm limit 0.26 l0 / sqrt(g d) is 5.4e-4 s), time.courant
# 0.2 below it. 8 s: the four measured impacts (2.375, 4.067, 5.672, 7.303 s) and 0.2 s after
# the last. roll_spheric10_2d_coarse.yaml is the same at 0.004 m.
tank: {dimensions: 2, length: 0.9, width: 0.062, height: 0.508}
fluid: {depth: 0.093, density: 998, viscosity: 8.96e-7}
gravity: 9.81
particles: {spacing: 0.002, skin: 0.8}
time: {end: 8.0, dt: 3.0e-4}
motion:
  file: data/spheric10_roll_200Hz.csv   # columns time, pitch (deg)
  center: [0.45, 0.031, 0.0]            # centre of the bottom line
probes:
  Sensor1: [0.0, 0.031, 0.093]
output: {dir: out/roll_spheric10_2d, probe_every: 1.0e-3, every: 0, progress_every: 2000}
# PPE solved to 1e-6 with PMIS coarsening: 0.82-0.87 of the Pressure stage's time at 1e-8 with HMIS,
# the pressure within 0.003 Pa of a 1e-12 solve after 180 steps (docs/performance.md, "The pressure
# solver's tolerance and coarsening in 2D"). Its impacts against 1e-8's, five runs that differ in
# round-off: docs/validation.md, "SPHERIC Test 10 in 2D at five spacings" (the trade stated there)
ppe: {ksp_rtol: 1.0e-6, pc_hypre_boomeramg_coarsen_type: PMIS}
