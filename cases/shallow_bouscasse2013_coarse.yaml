# Shallow-water sloshing of Bouscasse, Antuono, Colagrossi & Lugni (2013), Int. J. Nonlinear Sci.
# Numer. Simul. 14(2) 123-138, Fig. 19, Series 5 (large-amplitude sway, small depth): bores that run
# between the walls and break on them. Data: /work/shared/validation/bouscasse2013-shallow-sloshing
# (measured wave elevation 0.05 m from the wall over t/T 8.55-11.0, digitised for PySPH);
# scripts/validate.py family shallow_bouscasse2013 (RMS at the digitised points, lag, crests).
# Set-up as PySPH's st_bouscasse.py (pypr/pysph) gives it: 2D (tank.dimensions 2, the x-z plane; the
# width and the gauge's y are ignored), L 1 m, depth h = 0.03 L = 0.03 m, tank height 0.2 m (PySPH's
# 0.2 L; the bores' run-up has 0.17 m above the still water; the paper's tank height not checked).
# Forcing along the length: A = 2.333 h = 0.07 m, omega = 1.231 omega_1 = 2.0949 rad/s, omega_1^2 =
# g k tanh(k h), k = pi/L (omega_1 = 1.7018 rad/s), T = 2.9993 s. Sign: PySPH works in the tank frame
# (its walls stand still) and adds A omega^2 sin(omega t) along +x to the fluid's acceleration: that
# is the inertial force -X'', so its tank moves X = +A sin(omega t) (the reference README's
# x = -A sin(omega t) takes that force for the tank's acceleration). mpslosh's tank-frame force is
# -X'' too: surge {amplitude 0.07, phase 0} is PySPH's forcing. A 1D nonlinear shallow-water check
# with this sign puts the bores at the gauge 0.05 s after the measured ones over t/T 8.55-11
# (correlation 0.97); with X = -A sin(omega t) they come half a period off.
# Start: mpslosh starts the fluid at rest in the tank frame (the force rises from 0; X'(0) = A omega,
# fluid and tank together). PySPH gives its fluid -A omega relative to the walls at t = 0 (at rest in
# the earth frame while the tank moves at A omega), so that without walls it would swing about the
# tank with no mean drift. The bores damp the start-up: in the shallow-water check the two starts
# differ in the first two periods (first crest at the gauge 0.037 m against 0.040 m) and agree
# within 1 mm from the third on, so over t/T 8.55-11 they give the same record.
# Wave gauge 0.05 m from the left wall, x = 0.05 (PySPH's probe: 0.05 m from its x_min wall, with the
# force along +x as above). The experiment's breadth, water temperature and how its motion
# started (a ramp?) are not in the reference README and were not checked against the paper.
# Resolution: coarse, l0 = 0.003 m: 10 layers of water, 333 columns (the length is 333.3 l0: mpslosh
# shares the misfit between the walls and notes it; 0.1 % less water, the still level 0.03 mm low),
# about 3 300 fluid particles; dt up to 4e-4 s (the calm limit 0.26 l0 / sqrt(g d) is 1.4e-3 s), time.courant
# 0.2 below that above 1.5 m/s; 33.5 s (11.17 T: the last measured crest, 10.87 T, and a quarter
# period after it), about 84 000 steps. shallow_bouscasse2013.yaml is the fine one.
tank: {dimensions: 2, length: 1.0, width: 0.1, height: 0.2}
fluid: {depth: 0.03, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.003, skin: 0.8}
time: {end: 33.5, dt: 4.0e-4, courant: 0.2}
motion:
  surge: {amplitude: 0.07, omega: 2.0949, phase: 0}   # X = A sin(omega t): PySPH's +A omega^2 sin(omega t) on the fluid
gauges:
  left: [0.05, 0.05]   # 0.05 m from the left wall; y ignored in 2D
output: {dir: out/shallow_bouscasse2013_coarse, every: 0}
ppe: {ksp_rtol: 1.0e-8}
