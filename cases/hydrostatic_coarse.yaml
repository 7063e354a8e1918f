# Still water in the sway tank, coarse (l0 = 0.025 m): the CI regression of hydrostatics.
# Checked by scripts/check_run.py: mean probe pressure over 0.3-0.6 s within 3% of
# rho g (d - z) = 1888 Pa, no particle lost.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.025}
time: {end: 0.6, dt: 1.0e-3}
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/hydrostatic_coarse, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
